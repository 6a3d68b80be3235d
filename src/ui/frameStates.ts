/**
 * Reading a frame's states by timestep. A frame holds every state x_0..x_N, or, at large N, only the
 * states at `trajectorySteps` (the worker thins a long trajectory: src/worker/frameTrajectory.ts), among
 * them every keyframe's step and the table's rows. Views read states through these helpers, never as
 * `trajectory[4 * step]`, so both kinds of frame work. The stride is the frame's layout.nx (4 for the
 * point mass). Pure, no DOM.
 *
 * The same for the controls: a streaming run's frame above 8,192 controls holds only the controls and
 * gradient entries the page reads (`thinnedControls`, src/worker/frameTrajectory.ts `wireControls`);
 * views read them with `controlCountOf`, `controlAt`, `gradientAt` and `stepGradient`.
 */
import { indexOfStep, nearestIndexOfStep } from '../core/thin.ts';

/** What these helpers need of a frame (or of a recalled iterate). */
export interface FrameStates {
  trajectory: Float64Array;
  trajectorySteps?: Int32Array;
  layout?: { nx: number };
}

const strideOf = (f: FrameStates): number => f.layout?.nx ?? 4;

/** Number of states the frame holds. */
export function heldStates(f: FrameStates): number {
  return Math.floor(f.trajectory.length / strideOf(f));
}

/** The timestep of the frame's state j. */
export function stepOfState(f: FrameStates, j: number): number {
  return f.trajectorySteps ? f.trajectorySteps[j]! : j;
}

/** Index j of step's state in the frame, or -1 when the frame does not hold it. */
export function stateIndexOf(f: FrameStates, step: number): number {
  if (f.trajectorySteps) return indexOfStep(f.trajectorySteps, step);
  return Number.isInteger(step) && step >= 0 && step < heldStates(f) ? step : -1;
}

/** Index j of the held state whose step is nearest to `step` (itself when held); -1 when none. */
export function nearestStateIndex(f: FrameStates, step: number): number {
  if (f.trajectorySteps) return nearestIndexOfStep(f.trajectorySteps, step);
  const n = heldStates(f);
  return n === 0 ? -1 : Math.max(0, Math.min(n - 1, Math.round(step)));
}

/** Component r of x_step, or NaN when the frame does not hold that step. */
export function stateAt(f: FrameStates, step: number, r: number): number {
  const j = stateIndexOf(f, step);
  return j < 0 ? NaN : f.trajectory[strideOf(f) * j + r]!;
}

/** What the control helpers need of a frame (or of a recalled iterate). */
export interface FrameControls {
  controls: Float64Array;
  gradient: Float64Array;
  thinnedControls?: { indices: Int32Array; count: number; gradientMaxAbs: number };
}

/** The number of controls nu of the iterate (the frame may hold fewer). */
export function controlCountOf(f: FrameControls): number {
  return f.thinnedControls ? f.thinnedControls.count : f.controls.length;
}

/** Whether the frame holds every control (a stopped run's frame, or a small problem's). */
export function holdsAllControls(f: FrameControls): boolean {
  return f.thinnedControls === undefined;
}

/** Index of control j in the frame's arrays (j itself in a whole frame), or -1 when thinned away. */
function controlIndexOf(f: Pick<FrameControls, 'thinnedControls'>, j: number): number {
  return f.thinnedControls ? indexOfStep(f.thinnedControls.indices, j) : j;
}

/** Control u_j of the iterate, or NaN when the frame does not hold it. */
export function controlAt(f: Pick<FrameControls, 'controls' | 'thinnedControls'>, j: number): number {
  const k = controlIndexOf(f, j);
  return k < 0 ? NaN : (f.controls[k] ?? NaN);
}

/** Gradient entry dφ/du_j of the iterate, or NaN when the frame does not hold it. */
export function gradientAt(f: Pick<FrameControls, 'gradient' | 'thinnedControls'>, j: number): number {
  const k = controlIndexOf(f, j);
  return k < 0 ? NaN : (f.gradient[k] ?? NaN);
}

/**
 * A gradient for the step-size proposal (src/core/optimizerMethods.ts reads only max_j |g_j|): the whole one,
 * or, from a thinned frame, the one entry max |g_j| that the worker measured over all of them.
 */
export function stepGradient(f: FrameControls): Float64Array {
  return f.thinnedControls ? Float64Array.of(f.thinnedControls.gradientMaxAbs) : f.gradient;
}
