/**
 * Measurements of the running app for the e2e tests and the UI benchmark (bench/ui.bench.ts), exposed
 * as `window.__stc`: per drawn frame its time and the main-thread work it took, and per drag move the
 * latency to the first drawn frame whose arc meets the moved target. Cheap enough to stay on always.
 */
import { indexOfStep } from '../core/thin.ts';
import { ON_TARGET_TOLERANCE } from './settings.ts';
import type { StateLayout } from '../worker/protocol.ts';
import { bodyIndex, bodyPosition } from './stateLayout.ts';

/**
 * Most records kept per series, the oldest dropped first: about a minute of frames at 60 per second,
 * far more than a benchmark's 3-second drag reads, and bounded over a 90-minute class.
 */
export const MAX_RECORDS = 4096;

/** Appends v to a series, dropping the oldest record when it is full. */
function record(series: number[], v: number): void {
  if (series.length >= MAX_RECORDS) series.shift();
  series.push(v);
}

interface Move {
  time: number;
  x: number;
  y: number;
  step: number;
  /** The body the moved keyframe addresses (index into the layout's bodies). */
  body: number;
  /** Runs up to this id started before the move; only a later run can answer it. */
  runIdBefore: number;
  done: boolean;
}

export class Metrics {
  /** rAF timestamps of drawn frames (ms, performance.now clock). */
  frameTimes: number[] = [];
  /** Main-thread work per drawn frame (ms): applying frames, Plotly calls, DOM updates. */
  frameWork: number[] = [];
  /** Worker frames received, and drawn. */
  framesReceived = 0;
  framesDrawn = 0;
  /**
   * Drawn frames that showed an iterate not drawn before (another run or iteration than the last
   * drawn frame's): how often the arc on screen really changes, beside framesDrawn.
   */
  newIteratesDrawn = 0;
  private lastDrawnRun = -1;
  private lastDrawnIteration = -1;
  /** Latency (ms) from a drag move to the first drawn frame on that move's target. */
  dragLatencies: number[] = [];
  movesRecorded = 0;
  /** Worker iterations per second, as the worker reported in each drawn frame. */
  workerRates: number[] = [];
  private lastMove: Move | null = null;
  /** Milestones of the page load, in ms since navigation (performance.now), or null until reached:
   * the chart library loaded, the main chart first drawn, the worker's first frame received. */
  chartsLoaded: number | null = null;
  firstChartDrawn: number | null = null;
  firstWorkerFrame: number | null = null;

  reset(): void {
    this.frameTimes = [];
    this.frameWork = [];
    this.framesReceived = 0;
    this.framesDrawn = 0;
    this.newIteratesDrawn = 0;
    this.lastDrawnRun = -1;
    this.lastDrawnIteration = -1;
    this.dragLatencies = [];
    this.movesRecorded = 0;
    this.workerRates = [];
    this.lastMove = null;
  }

  move(time: number, x: number, y: number, step: number, runIdBefore: number, body = 0): void {
    this.movesRecorded++;
    this.lastMove = { time, x, y, step, body, runIdBefore, done: false };
  }

  /** Records a drawn frame; `trajectory`, its `layout` and `runId` are the frame's, `now` is performance.now(). */
  drawn(
    rafTime: number,
    work: number,
    now: number,
    runId: number,
    trajectory: Float64Array | null,
    layout: StateLayout | null,
    rate: number,
    trajectorySteps?: Int32Array,
    iteration = -1,
  ): void {
    this.framesDrawn++;
    if (runId !== this.lastDrawnRun || iteration !== this.lastDrawnIteration) this.newIteratesDrawn++;
    this.lastDrawnRun = runId;
    this.lastDrawnIteration = iteration;
    record(this.frameTimes, rafTime);
    record(this.frameWork, work);
    if (rate > 0) record(this.workerRates, rate);
    const m = this.lastMove;
    if (!m || m.done || !trajectory || runId <= m.runIdBefore) return;
    // A thinned trajectory (large N) holds every keyframe's step, so the moved one's too.
    const j = trajectorySteps ? indexOfStep(trajectorySteps, m.step) : m.step;
    const p = layout ? bodyPosition(trajectory, layout, bodyIndex(layout, m.body), j) : null;
    if (!p) return;
    const [px, py] = p;
    if (Math.hypot(px - m.x, py - m.y) <= ON_TARGET_TOLERANCE) {
      m.done = true;
      record(this.dragLatencies, now - m.time);
    }
  }
}
