/**
 * The trajectory and the controls a frame carries: the whole of it up to THIN_ABOVE_STATES states, else only
 * the states the UI draws and reads, at the steps src/core/thin.ts chooses (min/max per body and bucket,
 * about THIN_POINTS of them) plus every keyframe's step, each contact's step and the step after, and the
 * rows of the sensitivity table's window. At N = 100,000 that is ~2,100 states (67 kB) instead of
 * 100,001 (3.2 MB) per frame; the UI reads a step's state through `trajectorySteps` (src/ui/frameStates.ts).
 * Likewise the controls and the gradient of a streaming run above THIN_CONTROLS_ABOVE controls: only
 * the entries the page reads (`wireControls`), about 90 of 200,002 at N = 100,000 with god forces.
 */
import type { Problem } from '../core/index.ts';
import type { Contact } from '../core/system.ts';
import {
  FORCE_ARROWS,
  THIN_ABOVE_STATES,
  THIN_CONTROLS_ABOVE,
  forceArrowSteps,
  gatherStates,
  thinnedControlIndices,
  thinnedSteps,
} from '../core/thin.ts';
import type { Frame, SensitivityWindow } from './protocol.ts';
import { OVERFLOW, finite } from './protocol.ts';

/**
 * States kept by thinning besides the forced ones: the chart draws at most 2,000 arc points
 * (src/ui/settings.ts MAX_ARC_POINTS), so about as many reach every extreme the plot can show.
 */
export const THIN_POINTS = 2048;

/** A frame's trajectory and, when it was thinned, the steps of its states (ascending). */
export interface WireTrajectory {
  trajectory: Float64Array;
  trajectorySteps?: Int32Array;
}

/**
 * The trajectory in p.x (the caller simulated the iterate) as a frame sends it, before the finite guard:
 * a fresh copy of all of it, or of the chosen states with their steps.
 */
export function wireTrajectory(
  p: Problem,
  window: SensitivityWindow | null,
  contacts: readonly Contact[],
): WireTrajectory {
  const states = p.steps + 1;
  if (states <= THIN_ABOVE_STATES) return { trajectory: p.x.slice() };
  const keep: number[] = [];
  for (let k = 0; k < p.objective.count; k++) keep.push(p.objective.stepOf[k]!);
  for (const c of contacts) keep.push(c.step, c.step + 1);
  if (window !== null) {
    const last = Math.min(window.step1, states);
    for (let i = Math.max(0, window.step0); i < last; i++) keep.push(i);
  }
  const nx = p.model.nx;
  const steps = thinnedSteps(p.x, nx, p.model.bodies, states, THIN_POINTS, keep);
  return { trajectory: gatherStates(p.x, nx, steps), trajectorySteps: steps };
}

/** Another trajectory of the same problem (the predicted arc) at the steps of `wire`. */
export function atWireSteps(x: Float64Array, nx: number, wire: WireTrajectory): Float64Array {
  return wire.trajectorySteps ? gatherStates(x, nx, wire.trajectorySteps) : x;
}

/** A frame's controls and gradient: fresh copies of all of them, or of the entries the page reads. */
export type WireControls = Pick<Frame, 'controls' | 'gradient' | 'thinnedControls'>;

/**
 * The controls u and gradient g of an iterate as a frame sends them, before the finite guard: whole
 * copies when there are at most THIN_CONTROLS_ABOVE controls or `streaming` is false (a stopped or
 * paused run: the page may export the table or restart a worker from them), else the entries at
 * `thinnedControlIndices` (the first ones, the initial-state controls, the inputs at the force
 * arrows' steps of the trajectory in `wire`, the table's columns) with nu and max |g_j|.
 */
export function wireControls(
  p: Problem,
  u: Float64Array,
  gradient: Float64Array,
  wire: WireTrajectory,
  window: SensitivityWindow | null,
  streaming: boolean,
): WireControls {
  const c = p.layout;
  if (!streaming || c.nu <= THIN_CONTROLS_ABOVE) return { controls: u.slice(), gradient: gradient.slice() };
  // A field's wind arrows come in its field frame: none of its inputs are drawn from the controls.
  const arrows =
    p.model.field !== undefined
      ? new Int32Array(0)
      : forceArrowSteps(p.steps, FORCE_ARROWS, wire.trajectorySteps ?? null);
  const indices = thinnedControlIndices(
    {
      nu: c.nu,
      velocityOffset: c.velocityOffset,
      velocityCount: p.model.field !== undefined ? 0 : c.velocityIndices.length,
      forceOffset: c.forceOffset,
      na: c.na,
    },
    arrows,
    window,
  );
  let gradientMaxAbs = 0;
  for (let j = 0; j < gradient.length; j++) {
    const a = Math.abs(gradient[j]!);
    if (a > gradientMaxAbs) gradientMaxAbs = a;
    else if (!Number.isFinite(a)) {
      // The wire's overflow sentinel (protocol.ts `finite`), as the whole gradient would carry.
      gradientMaxAbs = OVERFLOW;
      break;
    }
  }
  gradientMaxAbs = finite(gradientMaxAbs);
  return {
    controls: gatherStates(u, 1, indices),
    gradient: gatherStates(gradient, 1, indices),
    thinnedControls: { indices, count: c.nu, gradientMaxAbs },
  };
}
