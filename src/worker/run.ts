/**
 * One run of the solver worker: a compiled problem, its optimizer and the per-run scratch and
 * bookkeeping every part of the loop reads (frame building, credit, recall, the caches). A run is
 * made by `configure` (solver.ts) and replaced whole by the next one; a retarget (only targets moved)
 * reuses the previous run's problem, optimizer and scratch under a new runId.
 */
import { DirectionalCheck, StabilityEstimator, hasLesson } from '../core/index.ts';
import type { Optimizer, Problem } from '../core/index.ts';
import { IterationArcs } from './iterationArcs.ts';

export interface Run {
  runId: number;
  problem: Problem;
  optimizer: Optimizer;
  stability: StabilityEstimator;
  /** Checks along one direction, for methods too costly to run in full. */
  directional: DirectionalCheck;
  /** Scratch gradient (nu) for cross-checks and calibration. */
  scratchGradient: Float64Array;
  /** The arcs of this run's first iterations (the Trajectories figure). */
  arcs: IterationArcs;
  /** Scratch for forwardSensitivities, grown on demand. */
  sensitivityScratch: Float64Array;
  /** Bumped by every change the UI has not seen; a frame is due while version !== sentVersion. */
  version: number;
  sentVersion: number;
  framesSent: number;
  /** The iteration last pushed to the history (so a no-op step is not recorded twice). */
  recordedIteration: number;
  /**
   * A warm-started run playing at full speed sends its first frame only after some work: its
   * iteration 0 is the previous run's iterate, which the UI already shows. Without this, a drag that
   * replaces the run every display frame would show nothing but unimproved starting guesses.
   */
  holdFirstFrame: boolean;
  /** Made by a retarget (only targets moved since the run before: a drag move); slices are short then. */
  retargeted: boolean;
  /** Whether the run has had its hold's race against a cold start (holdRace.ts): at most one per run. */
  raced: boolean;
  /** When the run was configured (the solver's clock, ms). */
  startedAt: number;
  /** When the run sent its first frame past its start (iteration > 0 or stopped), -1 before. */
  progressSentAt: number;
  /**
   * Whether the run records its first iterations' arcs (IterationArcs: the lesson's Trajectories
   * figure, for the problems that have a lesson): each costs a simulation, which on the rope at
   * M = 32, N = 1,000 is a tenth of a drag move's work for a figure nobody can see.
   */
  recordsArcs: boolean;
}

/** A fresh run of a new problem (its bookkeeping is set by configure before the first slice). */
export function newRun(
  runId: number,
  problem: Problem,
  optimizer: Optimizer,
  figureIterations: number,
  figurePoints: number,
): Run {
  return {
    runId,
    problem,
    optimizer,
    stability: new StabilityEstimator(problem),
    directional: new DirectionalCheck(problem),
    scratchGradient: new Float64Array(problem.nu),
    arcs: new IterationArcs(problem, figureIterations, figurePoints),
    sensitivityScratch: new Float64Array(0),
    version: 1,
    sentVersion: 0,
    framesSent: 0,
    recordedIteration: 0,
    holdFirstFrame: false,
    retargeted: false,
    raced: false,
    startedAt: 0,
    progressSentAt: -1,
    recordsArcs: hasLesson(problem),
  };
}

/**
 * Whether r is a drag move's run too young to check: during a drag the UI replaces the run every
 * display frame, and the cross-checks and the stability estimate (several gradients' worth each, more
 * than a display frame on the rope at M = 32, N = 1,000) would only delay the frame the pointer waits
 * for, on the same problem shape as the last estimate. They resume once a run has lasted the
 * interval or has stopped (the drag's last run converging).
 */
export function followingDrag(r: Run, t: number, intervalMs: number): boolean {
  return r.retargeted && r.optimizer.stopReason === null && t - r.startedAt < intervalMs;
}
