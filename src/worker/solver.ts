/**
 * The solver behind the Web Worker: it owns the optimization loop of the current run and streams
 * frames to the UI (protocol.ts). It takes a port-like object instead of touching `self`, so the same
 * code runs in the browser worker (solver.worker.ts) and in Node tests over a MessageChannel.
 *
 * Loop. The optimizer advances in time slices of about `sliceMs` of work; between slices the solver
 * yields (scheduler.ts: a MessageChannel self-post, no 4 ms clamp) so `configure`, `pause` and `ack`
 * get in. At speed 'max' a slice runs as many iterations as fit; at a numeric speed r (iterations per
 * second) iteration k of the pacing clock is due at t_start + k / r and the worker sleeps in between.
 *
 * Frames. Flow control by credit (creditGate.ts): at most one frame is outstanding, at most one per
 * frame interval after a run's first. A frame (frameBuilder.ts) holds the newest state plus the
 * history of every iteration since the previous frame of the run (history.ts), so the convergence
 * chart misses none. Anything the UI has not seen yet (an iteration, the stop, a step, play/pause, a
 * new table window) marks the run dirty and is sent as soon as credit allows. Buffers are fresh
 * copies, transferred. The UI must ack every frame it receives, also frames of older runs it does
 * not draw.
 *
 * Runs. `configure` with a new runId replaces the run at once (latest wins: the old run is dropped
 * between two slices, nothing queues). The scenario is validated there, once: an invalid one is
 * answered with `invalid` and the last good run keeps going untouched. What carries over between
 * runs of one problem shape (evaluation cost, cross-checks, stability limit) is in shapeCache.ts.
 *
 * Progress. A slice ends between iterations, and one iteration can be many evaluations, each up to
 * what LIMITS.maxEvaluationStates allows (a good part of a second at the largest sizes): so the
 * problem calls `progress` after every sweep, which sends a `progress` message when the work in
 * progress has gone on for progressIntervalMs with nothing sent. The page's watchdog then knows the
 * worker is slow, not dead.
 *
 * History and landscape. The controls of the run's last iterates are kept in a preallocated ring
 * (iterateRing.ts), so `recall` recomputes any of them on request (recallJob.ts) and the loss
 * landscape (landscapeJob.ts, computed in slices after the frame, only while the UI shows it) draws
 * the run's path.
 *
 * This file is the loop and the message switch (`handle`). The hot loop (`iterate`) allocates
 * nothing: the optimizer's step is allocation-free and the history goes into growable Float64Arrays
 * reused between frames. Copies are made only when a frame is sent.
 */
import { Problem, allFinite, createOptimizer, validateProblem } from '../core/index.ts';
import { THIN_CONTROLS_ABOVE } from '../core/thin.ts';
import type { Optimizer, Scenario, ValidationError } from '../core/index.ts';
import { CreditGate } from './creditGate.ts';
import { FrameBuilder } from './frameBuilder.ts';
import { History, RateMeter } from './history.ts';
import { HoldRace } from './holdRace.ts';
import { IterateRing } from './iterateRing.ts';
import { LANDSCAPE_SETTINGS, LandscapeJob } from './landscapeJob.ts';
import { LessonFrames } from './lessonFrame.ts';
import type { FromWorker, PortLike, Speed, ToWorker } from './protocol.ts';
import {
  finite,
  frameTransferables,
  landscapeTransferables,
  recalledTransferables,
  sliceTransferables,
} from './protocol.ts';
import { RecallJob } from './recallJob.ts';
import type { Run } from './run.ts';
import { newRun } from './run.ts';
import type { Cancel, ScheduleFn } from './scheduler.ts';
import { createDefaultScheduler } from './scheduler.ts';
import { SOLVER_SETTINGS } from './settings.ts';
import type { SolverSettings } from './settings.ts';
import { EvaluationCost } from './shapeCache.ts';
import { SLICE_SETTINGS, SliceJob } from './sliceJob.ts';

export { SOLVER_SETTINGS } from './settings.ts';
export type { SolverSettings } from './settings.ts';
export { clipWindow } from './frameBuilder.ts';

export interface SolverOptions {
  /** Clock in ms (default performance.now); tests pass a fake one. */
  now?: () => number;
  /** How to yield and wait (default: MessageChannel self-post, setTimeout for delays). */
  schedule?: ScheduleFn;
  /** Overrides of SOLVER_SETTINGS. */
  settings?: Partial<SolverSettings>;
  /**
   * The clock of `progress` messages (ms), or null for none. Default: performance.now when `now` is
   * not given, else none, so that a test's fake clock (often one that advances at every reading)
   * is not read after every sweep; a test of progress passes one.
   */
  progressNow?: (() => number) | null;
  /**
   * Called at the start of every slice, before any work on the current run: the worker's inbox
   * (inbox.ts) hands over a pending configure there, so a run a newer configure replaces gets no more
   * work.
   */
  beforeSlice?: () => void;
}

export interface Solver {
  /** Handles one message from the UI. Never throws: failures are posted as `error`. */
  handle(msg: ToWorker): void;
  /**
   * Whether a newer configure may replace the current run now: always, except while a run retargeted
   * by a drag move iterates and has not finished its first iteration since (inbox.ts).
   */
  mayReplaceRun(): boolean;
  /** Stops all work and releases timers; later messages are ignored. */
  dispose(): void;
}

/** Whether a speed is usable: 'max' or a finite positive number of iterations per second. */
function validSpeed(s: Speed): boolean {
  return s === 'max' || (typeof s === 'number' && Number.isFinite(s) && s > 0);
}

const SPEED_ERROR: ValidationError = {
  field: 'speed',
  message: `must be 'max' or a positive number of iterations per second`,
};

function messageOf(e: unknown): string {
  if (e instanceof Error) return e.message || e.name;
  return String(e);
}

export function createSolver(port: PortLike, options: SolverOptions = {}): Solver {
  const settings: SolverSettings = { ...SOLVER_SETTINGS, ...options.settings };
  const now = options.now ?? (() => performance.now());
  const defaultScheduler = options.schedule ? null : createDefaultScheduler();
  const schedule: ScheduleFn = options.schedule ?? defaultScheduler!.schedule;

  // ---- State of the solver (one current run at most). ----
  let run: Run | null = null;
  /** The current run's scenario (its targets as they are now), for the hold's race. */
  let scenario: Scenario | null = null;
  /** runId of the latest configure (valid or not), for error messages. */
  let lastRunId = 0;
  let playing = false;
  let speed: Speed = 'max';
  /** Pacing clock of a numeric speed: when the next iteration is due, in ms. */
  let nextIterationTime = 0;
  let totalIterations = 0;
  let disposed = false;
  const history = new History(settings.maxHistory);
  const meter = new RateMeter(settings.rateWindowMs);
  const ring = new IterateRing(settings.recallIterations, settings.recallMaxDoubles);
  /** The lesson panel's request and its per-frame numbers (lessonFrame.ts). */
  const lesson = new LessonFrames(now);
  const credit = new CreditGate(settings);
  const cost = new EvaluationCost(settings, now);
  const builder = new FrameBuilder(settings, now, lesson);
  const recall = new RecallJob(ring, builder, lesson);
  const landscape = new LandscapeJob(ring, now, LANDSCAPE_SETTINGS);
  /** The discontinuity lab's slices (sliceJob.ts), only while the lab is on screen. */
  const slices = new SliceJob(now, SLICE_SETTINGS);
  /** A drag's resting run against a cold start (holdRace.ts). */
  const race = new HoldRace(settings);

  /** The iterate of the last checkpoint (run and iteration), and when it went (solver clock, ms). */
  let checkpointRunId = -1;
  let checkpointIteration = -1;
  let lastCheckpointTime = -Infinity;

  // The one pending wake-up of the loop.
  let scheduledAt = Infinity;
  let cancelScheduled: Cancel | null = null;

  const progressNow =
    options.progressNow !== undefined ? options.progressNow : options.now ? null : () => performance.now();
  /** On progressNow's clock: when the worker last posted anything, and anything but `progress` (ms). */
  let lastPostTime = progressNow?.() ?? 0;
  let lastAnswerTime = lastPostTime;
  /** When the work in progress (a pump or a message's handling) began; Infinity between them. */
  let workStart = Infinity;

  const post = (msg: FromWorker, transfer?: ArrayBuffer[]): void => {
    if (transfer) port.postMessage(msg, transfer);
    else port.postMessage(msg);
    if (progressNow === null) return;
    lastPostTime = progressNow();
    if (msg.type !== 'progress') lastAnswerTime = lastPostTime;
  };

  /**
   * Called after every sweep of the current problem (Problem.onSweep): when the work in progress has
   * gone on for progressIntervalMs with nothing sent meanwhile, tells the page the worker is alive
   * and busy (protocol.ts, Progress). Idle time between slices never counts.
   */
  const progress = (): void => {
    if (progressNow === null) return;
    const t = progressNow();
    if (t - Math.max(workStart, lastPostTime) < settings.progressIntervalMs) return;
    post({
      type: 'progress',
      runId: lastRunId,
      busyMs: finite(t - lastAnswerTime),
      evaluationMs: finite(cost.meanMs),
    });
  };

  const fail = (e: unknown): void => {
    // Stop iterating and drop the pending frame so a bug cannot repeat in a tight loop; the next
    // configure starts afresh.
    playing = false;
    if (run) run.sentVersion = run.version;
    try {
      post({ type: 'error', runId: lastRunId, message: messageOf(e) });
    } catch {
      // The port itself failed; nothing left to tell.
    }
  };

  /** Whether the current run iterates on its own now (playing and not stopped). */
  const iterating = (): boolean => playing && run !== null && run.optimizer.stopReason === null;

  const iterationDelayMs = (): number => (typeof speed === 'number' ? 1000 / speed : 0);

  // ---- The hot loop: one iteration, allocation-free. ----
  const iterate = (r: Run): void => {
    const o = r.optimizer;
    o.step();
    if (o.iteration !== r.recordedIteration) {
      r.recordedIteration = o.iteration;
      history.push(o.iteration, o.objective, o.gradientNorm);
      ring.push(o.iteration, o.u);
      race.record(o.iteration, o.objective);
      totalIterations++;
      if (r.recordsArcs && r.arcs.wants(o.iteration)) r.arcs.record(o.iteration, o.u);
    }
  };

  /** Until when (solver clock, ms) the run waits for the next drag move (dragWaitMs); -Infinity: it does not. */
  const dragWaitEnd = (r: Run): number =>
    r.retargeted && r.progressSentAt >= 0 ? r.progressSentAt + settings.dragWaitMs : -Infinity;

  /**
   * The rival's slice of the hold's race (holdRace.ts): when it does better than the run, it becomes
   * the run, its iterate recorded as the run's next iteration.
   */
  const raceSlice = (r: Run, deadline: number): void => {
    if (race.slice(r, now, deadline) !== 'won') return;
    const c = race.promote(r);
    const o = c.optimizer;
    run = c;
    history.push(o.iteration, o.objective, o.gradientNorm);
    ring.push(o.iteration, o.u);
    totalIterations++;
  };

  /** One slice of work on the current run (when playing). */
  const work = (): void => {
    const r = run;
    if (!r || !playing || r.optimizer.stopReason !== null) {
      if (r?.optimizer.stopReason != null) race.reset();
      return;
    }
    const o = r.optimizer;
    const t0 = now();
    if (t0 < dragWaitEnd(r)) return;
    // End the slice early when the display interval runs out while the UI has credit, so the frame
    // leaves at once instead of up to a slice late (which would miss the UI's next animation frame).
    let deadline = t0 + (r.retargeted ? settings.dragSliceMs : settings.sliceMs);
    if (credit.hasCredit && r.framesSent > 0)
      deadline = Math.min(deadline, Math.max(t0, credit.intervalEnd(iterating())));
    if (scenario !== null) race.maybeStart(r, scenario, speed === 'max', t0, progress);
    if (speed === 'max' && race.takeTurn()) {
      raceSlice(r, deadline);
      return;
    }
    const evals0 = o.evaluations;
    let steps = 0;
    if (speed === 'max') {
      // Read the clock every `batch` iterations, about every 2 µs of work.
      const meanMs = cost.meanMs;
      const batch = meanMs > 0 ? Math.max(1, Math.min(64, Math.round(0.002 / meanMs))) : 1;
      while (steps < settings.maxIterationsPerSlice) {
        iterate(r);
        steps++;
        if (o.stopReason !== null) break;
        if (steps % batch === 0 && now() >= deadline) break;
      }
    } else {
      const dt = iterationDelayMs();
      // After a stall (a long slice elsewhere, a suspended tab) forget the debt beyond one slice
      // instead of bursting to catch up.
      if (nextIterationTime < t0 - settings.sliceMs - dt) nextIterationTime = t0 - dt;
      let t = t0;
      while (t >= nextIterationTime && steps < settings.maxIterationsPerSlice) {
        iterate(r);
        steps++;
        nextIterationTime += dt;
        if (o.stopReason !== null) break;
        t = now();
        if (t >= deadline) break;
      }
    }
    if (steps === 0) return;
    const t1 = now();
    // Only slices long enough to time: browsers coarsen performance.now() to 0.1 ms outside
    // cross-origin isolation, so a paced slice of one short iteration would read as 0 or 100 µs.
    if (t1 - t0 >= settings.calibrationMs) cost.add(t1 - t0, o.evaluations - evals0);
    meter.record(t1, totalIterations);
    r.version++;
  };

  /** Sends the current run's state when something is unseen and credit allows. */
  const trySendFrame = (): void => {
    const r = run;
    if (!r || !credit.hasCredit || r.version === r.sentVersion) return;
    const t = now();
    if (r.framesSent > 0 && t - credit.lastFrameTime < credit.intervalMs(iterating())) return;
    const o = r.optimizer;
    if (r.framesSent === 0 && r.holdFirstFrame && playing && o.iteration === 0 && o.stopReason === null)
      return;
    const { frame, buildStart } = builder.frame(r, t, {
      frameId: credit.takeFrameId(),
      playing,
      evaluationMs: cost.meanMs,
      iterationsPerSecond: meter.rate(t, totalIterations),
      recallFrom: ring.oldest,
      history,
    });
    // Take the credit before posting, so a port that answers synchronously cannot double-send.
    credit.sent(frame.frameId, r.runId, t);
    r.sentVersion = r.version;
    r.framesSent++;
    if (r.progressSentAt < 0 && (o.iteration > 0 || o.stopReason !== null)) r.progressSentAt = t;
    post(frame, frameTransferables(frame));
    credit.built(now() - buildStart);
  };

  /**
   * Sends every control of the current iterate when its frames are thinned (above
   * THIN_CONTROLS_ABOVE controls) and the page's newest full copy is out of date: at most every
   * checkpointIntervalMs while the run iterates, at once when it has stopped or is paused (protocol.ts).
   */
  const trySendCheckpoint = (): void => {
    const r = run;
    if (!r || r.problem.nu <= THIN_CONTROLS_ABOVE) return;
    const o = r.optimizer;
    if (r.runId === checkpointRunId && o.iteration === checkpointIteration) return;
    if (!allFinite(o.u)) return;
    const t = now();
    if (iterating() && t - lastCheckpointTime < settings.checkpointIntervalMs) return;
    checkpointRunId = r.runId;
    checkpointIteration = o.iteration;
    lastCheckpointTime = t;
    const controls = o.u.slice();
    post(
      {
        type: 'checkpoint',
        runId: r.runId,
        iteration: o.iteration,
        objective: finite(o.objective),
        controls,
      },
      [controls.buffer],
    );
  };

  /** Answers the newest `recall`, if one waits. */
  const answerRecall = (): void => {
    const reply = recall.answer(run);
    if (reply) post(reply, recalledTransferables(reply));
  };

  /** A slice of the landscape's work after the frame; posts its message when one is ready. */
  const pumpLandscape = (): void => {
    const msg = landscape.pump(run, builder.stabilityLimit);
    if (msg) post(msg, landscapeTransferables(msg));
    const slice = slices.pump(run);
    if (slice) post(slice, sliceTransferables(slice));
  };

  // ---- Scheduling: one pending wake-up, moved earlier when needed. ----
  const pump = (): void => {
    scheduledAt = Infinity;
    cancelScheduled = null;
    if (disposed) return;
    options.beforeSlice?.();
    workStart = progressNow?.() ?? Infinity;
    try {
      answerRecall();
      work();
      trySendFrame();
      trySendCheckpoint();
      pumpLandscape();
    } catch (e) {
      fail(e);
    }
    workStart = Infinity;
    reschedule();
  };

  const reschedule = (): void => {
    if (disposed) return;
    const r = run;
    if (!r) return;
    const t = now();
    let delay = Infinity;
    if (playing && r.optimizer.stopReason === null)
      delay = Math.max(speed === 'max' ? 0 : nextIterationTime - t, dragWaitEnd(r) - t, 0);
    if (r.version !== r.sentVersion && credit.hasCredit)
      delay = Math.min(delay, r.framesSent === 0 ? 0 : Math.max(0, credit.intervalEnd(iterating()) - t));
    if (recall.waiting) delay = 0;
    delay = Math.min(delay, landscape.wakeDelay(r, t), slices.wakeDelay(r, t));
    if (delay === Infinity) return;
    const at = t + delay;
    if (cancelScheduled !== null && scheduledAt <= at) return;
    if (cancelScheduled !== null) cancelScheduled();
    scheduledAt = at;
    cancelScheduled = schedule(pump, delay);
  };

  // ---- Messages. ----

  /**
   * A new run. The scenario is validated here, the worker's trust boundary, and only here: the
   * Problem and the optimizer built from it assume a valid scenario.
   */
  const configure = (msg: Extract<ToWorker, { type: 'configure' }>): void => {
    lastRunId = msg.runId;
    const errors: ValidationError[] = validateProblem(msg.scenario);
    if (!validSpeed(msg.speed)) errors.push(SPEED_ERROR);
    if (errors.length > 0) {
      post({ type: 'invalid', runId: msg.runId, errors });
      return;
    }
    const previous = run;
    const warm = msg.warmStart;
    // The iterate of the run in progress, for a 'previous' warm start (read before it is restarted).
    const previousUsable =
      warm === 'previous' &&
      previous !== null &&
      previous.optimizer.stopReason !== 'diverged' &&
      allFinite(previous.optimizer.u);
    let r: Run;
    let warmUsable: boolean;
    const t0 = now();
    if (previous !== null && previous.problem.retarget(msg.scenario)) {
      // Only targets moved (a drag): the same Problem, optimizer and scratch, restarted in place, so
      // a drag move allocates nothing proportional to N (200,002 controls at N = 100,000).
      const u0 =
        warm instanceof Float64Array && warm.length === previous.problem.nu && allFinite(warm) ? warm : null;
      warmUsable = u0 !== null || previousUsable;
      previous.optimizer.restart(
        u0 ?? (previousUsable ? null : previous.problem.initialControls()),
        warmUsable ? 'curvature' : 'nothing',
      );
      r = { ...previous, runId: msg.runId, retargeted: true };
      r.arcs.reset();
    } else {
      const problem = new Problem(msg.scenario);
      problem.onSweep = progress;
      const fromPrevious =
        previousUsable && previous.optimizer.u.length === problem.nu ? previous.optimizer.u : null;
      const sent =
        warm instanceof Float64Array && warm.length === problem.nu && allFinite(warm) ? warm : null;
      warmUsable = (sent ?? fromPrevious) !== null;
      const u0 = sent ?? fromPrevious ?? problem.initialControls();
      const optimizer: Optimizer = createOptimizer(problem, u0, msg.scenario.optimizer);
      r = newRun(msg.runId, problem, optimizer, settings.figureIterations, settings.figurePoints);
    }
    const optimizer = r.optimizer;
    const t1 = now();
    r.version = 1;
    r.sentVersion = 0;
    r.framesSent = 0;
    r.recordedIteration = optimizer.iteration;
    r.holdFirstFrame = warmUsable && msg.playing && msg.speed === 'max';
    r.startedAt = t1;
    r.progressSentAt = -1;
    cost.calibrate(r, t1 - t0, optimizer.evaluations);
    if (r.recordsArcs) r.arcs.record(optimizer.iteration, optimizer.u);
    r.raced = false;
    run = r;
    scenario = msg.scenario;
    race.reset();
    race.record(optimizer.iteration, optimizer.objective);
    credit.newRun(r.runId);
    playing = msg.playing;
    speed = msg.speed;
    builder.tableWindow = msg.sensitivities;
    history.count = 0;
    history.push(optimizer.iteration, optimizer.objective, optimizer.gradientNorm);
    ring.reset(r.problem.nu);
    ring.push(optimizer.iteration, optimizer.u);
    nextIterationTime = now() + iterationDelayMs();
    meter.record(now(), totalIterations);
    trySendFrame();
  };

  const handle = (msg: ToWorker): void => {
    if (disposed) return;
    workStart = progressNow?.() ?? Infinity;
    try {
      switch (msg.type) {
        case 'configure':
          configure(msg);
          break;
        case 'play':
          if (!playing) {
            playing = true;
            nextIterationTime = now() + iterationDelayMs();
            if (run) run.version++;
          }
          break;
        case 'pause':
          if (playing) {
            playing = false;
            if (run) run.version++;
          }
          break;
        case 'step':
          playing = false;
          if (run) {
            if (run.optimizer.stopReason === null) iterate(run);
            run.version++;
          }
          break;
        case 'speed':
          if (!validSpeed(msg.speed)) {
            post({ type: 'invalid', runId: lastRunId, errors: [SPEED_ERROR] });
            break;
          }
          speed = msg.speed;
          nextIterationTime = now() + iterationDelayMs();
          break;
        case 'sensitivities':
          builder.tableWindow = msg.window;
          if (run) run.version++;
          break;
        case 'lesson':
          lesson.request = msg.request;
          lesson.invalidate();
          if (run) run.version++;
          break;
        case 'ack':
          credit.ack(msg.frameId);
          break;
        case 'recall':
          recall.request(msg);
          break;
        case 'landscape':
          landscape.on = msg.on;
          break;
        case 'slice':
          slices.request = msg.request;
          break;
        case 'field':
          builder.fieldRequest = msg.request;
          if (run) run.version++;
          break;
        default: {
          const unknown: never = msg;
          throw new Error(`unknown message ${JSON.stringify(unknown)}`);
        }
      }
      trySendFrame();
      trySendCheckpoint();
    } catch (e) {
      fail(e);
    }
    workStart = Infinity;
    reschedule();
  };

  return {
    handle,
    mayReplaceRun: (): boolean =>
      run === null || !run.retargeted || !iterating() || run.optimizer.iteration > 0,
    dispose(): void {
      disposed = true;
      if (cancelScheduled) cancelScheduled();
      cancelScheduled = null;
      run = null;
      defaultScheduler?.dispose();
    },
  };
}
