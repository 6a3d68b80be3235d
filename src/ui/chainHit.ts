/**
 * What a press on the main chart grabs: the nearest drawn point within a hit radius in pixels, either
 * a point of a body's arc (any step of the bodies the keyframes address) or a particle of a drawn chain
 * (the time slider's chain or a ghost chain, a rope's). Pure functions of the frame, the plot's
 * geometry and a pixel (relative to the graph div), no DOM, so Node tests give exact numbers; the
 * target handles (src/ui/views/targetHandles.ts) call them on press, hover and touchstart.
 *
 * Distance is in screen pixels: a data point (x, y) sits at px = left + (x - x0) sx,
 * py = top + (y1 - y) sy with sx = width / (x1 - x0), sy = height / (y1 - y0) px per metre, and the
 * point hit is the one with the least (dx² + dy²) within radius²; on a tie the earlier one tested wins
 * (the arc before the chains, the shown chain before the ghosts, lower body index first).
 */
import type { PlotGeometry } from './plotlyAxes.ts';
import type { FrameStates } from './frameStates.ts';
import { stepOfState } from './frameStates.ts';
import type { StateLayout } from '../worker/protocol.ts';

/** A frame as the hit test reads it: its states, their steps when thinned, and its layout. */
export type HitFrame = FrameStates & { layout: StateLayout };

/** The point a press grabs: which body, at which timestep, and how far from the pixel (px). */
export interface ChainHit {
  body: number;
  step: number;
  distancePx: number;
  /** 'arc': a point of a body's arc; 'chain': a particle of a drawn chain. */
  kind: 'arc' | 'chain';
  /** Where the point is, in m. */
  x: number;
  y: number;
}

/** Whether pixel (px, py) lies in the plot area (presses on the axes or margins grab nothing). */
export function insidePlot(g: PlotGeometry, px: number, py: number): boolean {
  return px >= g.left && px <= g.left + g.width && py >= g.top && py <= g.top + g.height;
}

/** The running best of a search: the squared radius, the squared distance and where. */
interface Best {
  r2: number;
  d2: number;
  body: number;
  state: number;
}

/** Tests body b at state j against the best so far (strictly nearer wins). */
function consider(
  best: Best,
  traj: ArrayLike<number>,
  layout: StateLayout,
  g: PlotGeometry,
  px: number,
  py: number,
  b: number,
  j: number,
): void {
  const o = layout.nx * j;
  const body = layout.bodies[b]!;
  const x = traj[o + body.x]!;
  const y = traj[o + body.y]!;
  const dx = g.left + ((x - g.x0) * g.width) / (g.x1 - g.x0) - px;
  const dy = g.top + ((g.y1 - y) * g.height) / (g.y1 - g.y0) - py;
  const d2 = dx * dx + dy * dy; // NaN (an undrawable point) never passes the comparisons
  if (d2 <= best.r2 && d2 < best.d2) {
    best.d2 = d2;
    best.body = b;
    best.state = j;
  }
}

/** The hit a search found, or null. */
function found(frame: HitFrame, best: Best, kind: ChainHit['kind']): ChainHit | null {
  if (best.body < 0) return null;
  const o = frame.layout.nx * best.state;
  const b = frame.layout.bodies[best.body]!;
  return {
    body: best.body,
    step: stepOfState(frame, best.state),
    distancePx: Math.sqrt(best.d2),
    kind,
    x: frame.trajectory[o + b.x]!,
    y: frame.trajectory[o + b.y]!,
  };
}

const held = (f: HitFrame): number => (f.layout.nx > 0 ? Math.floor(f.trajectory.length / f.layout.nx) : 0);

/**
 * The nearest particle of the drawn chains to pixel (px, py) within `radiusPx`: every body of the
 * frame at each of the `states` (indices of the frame's states: the shown chain first, then the
 * ghosts, as bodyChain.ts `chainStates` gives them), or null. Its step is the state's own timestep.
 */
export function nearestChainParticle(
  frame: HitFrame,
  states: readonly number[],
  g: PlotGeometry,
  px: number,
  py: number,
  radiusPx: number,
): ChainHit | null {
  if (!insidePlot(g, px, py) || frame.layout.bodies.length < 2) return null;
  const best: Best = { r2: radiusPx * radiusPx, d2: Infinity, body: -1, state: -1 };
  const n = held(frame);
  for (const j of states) {
    if (!Number.isInteger(j) || j < 0 || j >= n) continue;
    for (let b = 0; b < frame.layout.bodies.length; b++)
      consider(best, frame.trajectory, frame.layout, g, px, py, b, j);
  }
  return found(frame, best, 'chain');
}

/**
 * The nearest point of the arcs of `bodies` (every held state of each) to pixel (px, py) within
 * `radiusPx`, or null.
 */
export function nearestArcPoint(
  frame: HitFrame,
  bodies: readonly number[],
  g: PlotGeometry,
  px: number,
  py: number,
  radiusPx: number,
): ChainHit | null {
  if (!insidePlot(g, px, py)) return null;
  const best: Best = { r2: radiusPx * radiusPx, d2: Infinity, body: -1, state: -1 };
  const n = held(frame);
  for (const b of bodies) {
    if (b < 0 || b >= frame.layout.bodies.length) continue;
    for (let j = 0; j < n; j++) consider(best, frame.trajectory, frame.layout, g, px, py, b, j);
  }
  return found(frame, best, 'arc');
}

/**
 * What a press at (px, py) grabs: the nearer of the arc's point and the chains' particle (the arc on
 * a tie: its keyframes exist already), or null when neither is within `radiusPx`.
 */
export function pressTarget(
  frame: HitFrame,
  arcBodies: readonly number[],
  chainStates: readonly number[],
  g: PlotGeometry,
  px: number,
  py: number,
  radiusPx: number,
): ChainHit | null {
  const arc = nearestArcPoint(frame, arcBodies, g, px, py, radiusPx);
  const chain = nearestChainParticle(frame, chainStates, g, px, py, radiusPx);
  if (arc && chain) return chain.distancePx < arc.distancePx ? chain : arc;
  return arc ?? chain;
}
