/**
 * The test and benchmark hook, `window.__stc` (main.ts): the page's state as plain numbers (the shown
 * frame's arc, controls and stop, the targets, the worker's health), the metrics, and fault injection
 * for the browser tests. Read-only over the store, except the faults.
 */
import { cloneScenario } from '../core/index.ts';
import type { Scenario } from '../core/index.ts';
import type { Checkpoint, ToWorker } from '../worker/protocol.ts';
import type { Metrics } from './metrics.ts';
import type { SolverClient } from './solverClient.ts';
import { bodyX, bodyY, stateCount } from './stateLayout.ts';
import type { AppStore } from './store.ts';

/** The test and benchmark hook (window.__stc). */
export interface DebugHook {
  state(): {
    runId: number;
    /** The run of the shown frame (null before one): below runId while a superseded run's frame is shown. */
    frameRunId: number | null;
    /**
     * Whether the shown frame is the current run's. While it is not (a retarget's superseded run,
     * drawn until the new run has a frame), `stop` is null and the numbers are for the targets that run
     * had: a test that waits for a result waits for `current` too.
     */
    current: boolean;
    iteration: number | null;
    objective: number | null;
    controls: number[];
    gradient: number[];
    targets: { step: number; x: number; y: number; pinned: boolean }[];
    /** Each keyframe's position error |p - p̂| in m at the current iterate (the worker's report). */
    residuals: number[];
    arc: number[][];
    /** The timestep of each arc point when the worker thinned the trajectory (large N), else null. */
    arcSteps: number[] | null;
    playing: boolean;
    speed: number | 'max';
    /** Whether the worker was iterating on its own when it sent the drawn frame (null before one). */
    workerPlaying: boolean | null;
    stop: string | null;
    stopDetail: string;
    /** The typed compromise reason of the current frame (Frame.compromise). */
    compromise: string | null;
    scenario: Scenario;
    /** Solver workers started so far (1 + automatic and user restarts). */
    workersStarted: number;
    /** The worker status line's text, or '' when all is well. */
    workerStatus: string;
    /** The failure banner's text ('' when hidden). */
    workerProblem: string;
    /** The worker's newest checkpoint the page holds (protocol.ts), or null. */
    checkpoint: { runId: number; iteration: number; objective: number; count: number } | null;
  };
  metrics: Metrics;
  /**
   * Fault injection for the browser tests: kill the worker as a crash would, send it any message, or
   * hand the page any message as if the worker had sent it.
   */
  faults: { terminateWorker(): void; sendRaw(message: unknown): void; receiveRaw(message: unknown): void };
}

/** The hook for tests and the benchmark: what the page shows, read from the store. */
export function debugHook(
  store: AppStore,
  metrics: Metrics,
  solver: SolverClient,
  checkpoint: () => Checkpoint | null,
): DebugHook {
  return {
    state: () => {
      const f = store.frame;
      const arc: number[][] = [];
      // Body 0's positions (the ball), read through the frame's layout.
      if (f)
        for (let i = 0, n1 = stateCount(f.trajectory, f.layout); i < n1; i++)
          arc.push([bodyX(f.trajectory, f.layout, 0, i), bodyY(f.trajectory, f.layout, 0, i)]);
      const current = f !== null && !store.frameSuperseded;
      return {
        runId: store.runId,
        frameRunId: f ? f.runId : null,
        current,
        iteration: f ? f.iteration : null,
        objective: f ? f.objective : null,
        controls: f ? Array.from(f.controls) : [],
        gradient: f ? Array.from(f.gradient) : [],
        arcSteps: f?.trajectorySteps ? Array.from(f.trajectorySteps) : null,
        targets: store.scenario.keyframes.map((k) => ({
          step: k.step,
          x: k.position[0],
          y: k.position[1],
          pinned: k.pinned === true,
        })),
        residuals: f ? f.keyframes.map((r) => r.positionError) : [],
        arc,
        playing: store.playing,
        speed: store.speed,
        workerPlaying: f ? f.playing : null,
        stop: f && current ? f.stop : null,
        stopDetail: f ? f.stopDetail : '',
        compromise: f && current ? f.compromise : null,
        scenario: cloneScenario(store.scenario),
        workersStarted: solver.started,
        workerStatus: store.workerStatus?.text ?? '',
        workerProblem: store.workerProblem,
        checkpoint: (() => {
          const c = checkpoint();
          return c
            ? { runId: c.runId, iteration: c.iteration, objective: c.objective, count: c.controls.length }
            : null;
        })(),
      };
    },
    metrics,
    faults: {
      terminateWorker: () => solver.terminate(),
      sendRaw: (message) => solver.send(message as ToWorker),
      receiveRaw: (message) => solver.deliver(message),
    },
  };
}
