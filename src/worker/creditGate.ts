/**
 * The solver worker's flow control of frames: credit and the frame interval.
 *
 * Credit. At most one frame is outstanding: the next goes only after the UI's `ack` of the previous
 * frameId. A new run sets an unacknowledged frame of an older run aside once (its credit is owed to
 * the UI's next display frame, so a drag's new run would otherwise wait a whole display frame for it
 * before its own first frame could go): the new run may then send while that one is still in flight,
 * but only while nothing else is set aside, so at most two frames are ever unacknowledged, one of
 * them an older run's. Credit is never simply reset by a new run (frames would pile up in a drag).
 *
 * Interval. After a run's first frame, at most one frame per `frameIntervalMs`; while the run
 * iterates, also at least `frameCostFactor` times what the last frame cost to build, so building
 * frames never takes more than about a third of the worker's time.
 */
import type { SolverSettings } from './settings.ts';

export class CreditGate {
  /** frameId awaiting its ack, or null when the UI has credit for one frame; and its run. */
  private outstanding: number | null = null;
  private outstandingRunId = 0;
  /** An older run's frame set aside by a newer run while still awaiting its ack (at most one). */
  private superseded: number | null = null;
  private nextFrameId = 1;
  /** When the last frame went (solver clock, ms). */
  lastFrameTime = -Infinity;
  /** What the last frame took to build, in ms (see frameCostFactor). */
  private lastBuildMs = 0;

  constructor(private readonly settings: SolverSettings) {}

  /** Whether the UI has credit for a frame now. */
  get hasCredit(): boolean {
    return this.outstanding === null;
  }

  /** Least time between two frames in ms; `iterating`: the run plays and has not stopped. */
  intervalMs(iterating: boolean): number {
    // Only while the run iterates: paused or stopped, no iteration waits behind a frame.
    return iterating
      ? Math.max(this.settings.frameIntervalMs, this.settings.frameCostFactor * this.lastBuildMs)
      : this.settings.frameIntervalMs;
  }

  /** When (solver clock) the interval after the last frame ends. */
  intervalEnd(iterating: boolean): number {
    return this.lastFrameTime + this.intervalMs(iterating);
  }

  /** The id of the next frame. */
  takeFrameId(): number {
    return this.nextFrameId++;
  }

  /** Frame `frameId` of run `runId` goes at t: the credit is taken (before posting, so a port that answers synchronously cannot double-send). */
  sent(frameId: number, runId: number, t: number): void {
    this.outstanding = frameId;
    this.outstandingRunId = runId;
    this.lastFrameTime = t;
  }

  /** The frame just posted took `ms` to build. */
  built(ms: number): void {
    this.lastBuildMs = ms;
  }

  /** The UI acknowledged `frameId`. */
  ack(frameId: number): void {
    if (frameId === this.outstanding) this.outstanding = null;
    else if (frameId === this.superseded) this.superseded = null;
  }

  /** Run `runId` starts: an older run's frame in flight no longer holds its first frame (header: Credit). */
  newRun(runId: number): void {
    if (this.outstanding !== null && this.outstandingRunId < runId && this.superseded === null) {
      this.superseded = this.outstanding;
      this.outstanding = null;
    }
  }
}
