/**
 * A chain of bodies (a rope's particles) read from a trajectory through its layout: the polyline of
 * every body at one timestep, which timestep the time slider shows, and at which timesteps the faint
 * "ghost" chains are drawn. Pure functions (no DOM), so Node tests import them; the main chart and the
 * time slider (src/ui/views/chainTraces.ts, timeSlider.ts) draw with them.
 */
import type { StateLayout } from '../worker/protocol.ts';

/** The polyline of every body at step i, in body order; empty when i is outside the trajectory. */
export function chainAt(
  traj: ArrayLike<number>,
  layout: StateLayout,
  i: number,
): { x: number[]; y: number[] } {
  const x: number[] = [];
  const y: number[] = [];
  const states = layout.nx > 0 ? Math.floor(traj.length / layout.nx) : 0;
  if (!Number.isInteger(i) || i < 0 || i >= states) return { x, y };
  const o = layout.nx * i;
  for (const b of layout.bodies) {
    x.push(traj[o + b.x]!);
    y.push(traj[o + b.y]!);
  }
  return { x, y };
}

/** Whether a layout is a chain worth drawing as one (more than one body). */
export const isChain = (layout: StateLayout | null | undefined): boolean =>
  layout !== null && layout !== undefined && layout.bodies.length > 1;

/**
 * The timestep the slider shows: the chosen one (clamped to 0..N), or, before any choice, the first
 * keyframe's step (where the chain should be), else N.
 */
export function shownTimestep(
  chosen: number | null,
  steps: number,
  keyframes: readonly { step: number }[],
): number {
  const n = Math.max(0, Math.floor(steps));
  const step = chosen ?? keyframes[0]?.step ?? n;
  return Math.min(n, Math.max(0, Math.round(step)));
}

/** `count` ghost timesteps evenly spread over 0..N (0 and N included), without `except` and repeats. */
export function ghostTimesteps(steps: number, count: number, except: number): number[] {
  const out: number[] = [];
  if (count < 2 || steps < 1) return out;
  for (let g = 0; g < count; g++) {
    const i = Math.round((g * steps) / (count - 1));
    if (i !== except && !out.includes(i)) out.push(i);
  }
  return out;
}

/**
 * The timestep a playing slider shows `elapsedMs` after it started at `fromStep`: the motion at its
 * own speed (one step per dt seconds), stopping at N.
 */
export function playedTimestep(fromStep: number, elapsedMs: number, dt: number, steps: number): number {
  if (!(dt > 0)) return steps;
  return Math.min(steps, fromStep + Math.floor(elapsedMs / 1000 / dt));
}

/** Ghost chains drawn (including the ends 0 and N). */
export const CHAIN_GHOSTS = 5;

/**
 * Which states of a frame the chart draws as chains: `shown`, the time slider's (its chosen step, else
 * the first keyframe's, else N; clamped to what the frame holds and to N), and `ghosts`, CHAIN_GHOSTS
 * spread over the frame without `shown`. Indices of the frame's states (its step for a whole arc). The
 * chain traces draw these and a press is tested against these (src/ui/chainHit.ts), so what is drawn
 * is what can be grabbed.
 */
export function chainStates(
  traj: ArrayLike<number>,
  layout: StateLayout,
  scenario: { steps: number; keyframes: readonly { step: number }[] },
  chosen: number | null,
): { shown: number; ghosts: number[] } {
  const last = (layout.nx > 0 ? Math.floor(traj.length / layout.nx) : 0) - 1;
  const shown = shownTimestep(chosen, Math.min(last, scenario.steps), scenario.keyframes);
  return { shown, ghosts: ghostTimesteps(last, CHAIN_GHOSTS, shown) };
}
