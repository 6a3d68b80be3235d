/**
 * Reading a frame's states by timestep. A frame holds every state x_0..x_N, or, at large N, only the
 * states at `trajectorySteps` (the worker thins a long trajectory: src/worker/frameTrajectory.ts), among
 * them every keyframe's step and the table's rows. Views read states through these helpers, never as
 * `trajectory[4 * step]`, so both kinds of frame work. The stride is the frame's layout.nx (4 for the
 * point mass). Pure, no DOM.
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
