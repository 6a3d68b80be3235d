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
 * Frames. Flow control by credit: at most one frame is outstanding (the next goes only after the UI's
 * `ack` of the previous frameId), and after a run's first frame at most one per `frameIntervalMs`
 * however many iterations ran. A frame holds the newest state plus the history of every iteration
 * since the previous frame of the run, so the convergence chart misses none. Anything the UI has not
 * seen yet (an iteration, the stop, a step, play/pause, a new table window) marks the run dirty and
 * is sent as soon as credit allows. Buffers are fresh copies, transferred. The UI must ack every
 * frame it receives, also frames of older runs it does not draw. A new run sets an unacknowledged
 * frame of an older run aside once (its credit is owed to the UI's next display frame, so a drag's
 * new run would otherwise wait a whole display frame for it before its own first frame could go):
 * the new run may then send while that one is still in flight, but only while nothing else is set
 * aside, so at most two frames are ever unacknowledged, one of them an older run's. Credit is never
 * simply reset by a new run (frames would pile up during a drag).
 *
 * Runs. `configure` with a new runId replaces the run at once (latest wins: the old run is dropped
 * between two slices, nothing queues). An invalid scenario is answered with `invalid` and the last
 * good run keeps going untouched.
 *
 * History and landscape. The controls of the run's last iterates are kept in a preallocated ring
 * (iterateRing.ts), so `recall` recomputes any of them on request (latest wins: answered at the next
 * wake-up, a newer request replacing an unanswered one) and the loss landscape (landscapeJob.ts,
 * computed in slices after the frame, only while the UI shows it) draws the run's path.
 *
 * The hot loop (`iterate`) allocates nothing: the optimizer's step is allocation-free and the history
 * goes into growable Float64Arrays reused between frames. Copies are made only when a frame is sent.
 */
import {
  DirectionalCheck,
  MAX_FORWARD_COST,
  Problem,
  ScenarioError,
  StabilityEstimator,
  createOptimizer,
  stabilityNumber,
  forwardSensitivities,
  lessonNumbers,
  hasLesson,
  simulate,
  validateProblem,
} from '../core/index.ts';
import type {
  CheckCase,
  ConcreteGradientMethod,
  Contact,
  Optimizer,
  ValidationError,
} from '../core/index.ts';
import type {
  Frame,
  FromWorker,
  GradientCheck,
  KeyframeReport,
  PortLike,
  Recalled,
  SensitivityWindow,
  Speed,
  StateLayout,
  ToWorker,
} from './protocol.ts';
import {
  frameTransferables,
  landscapeTransferables,
  recalledTransferables,
  sliceTransferables,
} from './protocol.ts';
import { IterateRing } from './iterateRing.ts';
import { atWireSteps, wireControls, wireTrajectory } from './frameTrajectory.ts';
import { LANDSCAPE_SETTINGS, LandscapeJob } from './landscapeJob.ts';
import { SLICE_SETTINGS, SliceJob } from './sliceJob.ts';
import { checkCaseOf } from './checkCase.ts';
import type { Cancel, ScheduleFn } from './scheduler.ts';
import { IterationArcs } from './iterationArcs.ts';
import { LessonFrames, sanitize } from './lessonFrame.ts';
import { createDefaultScheduler } from './scheduler.ts';

/** Tuning of the solver loop, each with its unit and why it has that value. */
export const SOLVER_SETTINGS = {
  /** Work per slice in ms: half a 60 Hz display frame, so a message waits at most about this long. */
  sliceMs: 8,
  /**
   * Work per slice in ms for a run retargeted from the one before (a drag): the next drag move's
   * `configure` waits for the slice in progress, and that wait is the chart's lag behind the pointer
   * (at least one iteration still runs per slice: 5-6 ms on the rope at M = 32, N = 1,000).
   */
  dragSliceMs: 2,
  /**
   * How long in ms a run retargeted from the one before (a drag move) waits, after the frame that
   * shows its first progress, for the next drag move before it iterates on. The UI sends the next
   * move as soon as that frame arrives (or at its next animation frame), so iterating meanwhile only
   * makes that move wait for an iteration in progress (5-8 ms on the rope at M = 32, N = 1,000 in
   * the browser: configure -> frame took two iterations instead of one) and takes the core the
   * page's drawing shares. One display frame and a half: when no move comes in that time the
   * pointer rests, and the run goes on at full speed.
   */
  dragWaitMs: 25,
  /** Least time between two frames of a run in ms: one 60 Hz display frame (16.7 ms), a little less
   * so a frame acknowledged in the next requestAnimationFrame is never held back a whole frame. */
  frameIntervalMs: 16,
  /** Frames wait at least this many times what the last one cost to build (copies of u, x and the
   * gradient, the simulation of the iterate; the checks pace themselves), so building frames takes at most about a
   * third of the worker's time: at N = 100,000 with per-step forces a frame costs ~15 ms here, and
   * frames every 16 ms left ~10% of the time for iterating (3.7 it/s against the core's 38). */
  frameCostFactor: 3,
  /** Least time between two gradient cross-checks in ms (they cost two extra gradients). */
  gradientCheckIntervalMs: 250,
  /** A cross-check by forward sensitivities or finite differences is skipped above this N * nu
   * (they cost one pass per control; 1e6 tangent steps take a few ms). */
  gradientCheckMaxCost: MAX_FORWARD_COST / 20,
  /** Least time between two stability-limit estimates in ms. */
  stabilityIntervalMs: 500,
  /** Power iterations of one stability estimate (the lecture's example converges in 1; 20 is plenty
   * for a leading eigenvalue that stands apart). */
  stabilityIterations: 20,
  /** Skip the stability estimate (null) above this many model steps, N * (2 * iterations + 1):
   * each power iteration is a J v and a J^T w pass of N steps (N = 100,000: about 0.1 s in all). */
  stabilityMaxSteps: 1e7,
  /** The periodic estimate waits at least this many times its own last cost, so it takes at most
   * 1/20 of the worker's time at large N. */
  stabilityCostFactor: 20,
  /** A stability estimate at a run's start is skipped (the last value kept) when the previous one
   * took longer than this many ms, so fast drags on long horizons stay fluid; the periodic one runs. */
  stabilityFastMs: 2,
  /** Wall time in ms spent timing value + gradient at a new problem shape (for evaluationMs). */
  calibrationMs: 1,
  /** Most evaluations of that calibration (the lecture's takes about 0.2 µs, so 1 ms is ~5000). */
  calibrationMaxEvaluations: 20_000,
  /** Most iterations in one slice, so a frozen (fake) clock cannot hang the loop. */
  maxIterationsPerSlice: 1 << 20,
  /** Most history entries kept between two frames (3 doubles each); beyond, every other entry is
   * dropped (only reached when the UI does not acknowledge, e.g. a hidden tab). */
  maxHistory: 1 << 20,
  /** Window of iterationsPerSecond in ms. */
  rateWindowMs: 1000,
  /** Iterates whose controls are kept for `recall` and the landscape's path (the scrubber's reach). */
  recallIterations: 2048,
  /** At most this many doubles (32 MB) for them: with 200,002 controls that is the last 20 iterates. */
  recallMaxDoubles: 1 << 22,
  /** Iterations 0..figureIterations-1 of a run are kept for the "Trajectories" figure (the slide shows ~6). */
  figureIterations: 12,
  /** Most positions per arc of that figure (a line of 2000 points is smooth at any N). */
  figurePoints: 2000,
};

export type SolverSettings = typeof SOLVER_SETTINGS;

export interface SolverOptions {
  /** Clock in ms (default performance.now); tests pass a fake one. */
  now?: () => number;
  /** How to yield and wait (default: MessageChannel self-post, setTimeout for delays). */
  schedule?: ScheduleFn;
  /** Overrides of SOLVER_SETTINGS. */
  settings?: Partial<SolverSettings>;
}

export interface Solver {
  /** Handles one message from the UI. Never throws: failures are posted as `error`. */
  handle(msg: ToWorker): void;
  /** Stops all work and releases timers; later messages are ignored. */
  dispose(): void;
}

/** Growable history of (iteration, objective, gradient norm), emptied into each frame. */
class History {
  iterations: Float64Array = new Float64Array(64);
  objective: Float64Array = new Float64Array(64);
  gradientNorm: Float64Array = new Float64Array(64);
  count = 0;
  constructor(private readonly limit: number) {}

  push(iteration: number, objective: number, gradientNorm: number): void {
    if (this.count === this.iterations.length) this.makeRoom();
    const n = this.count++;
    this.iterations[n] = iteration;
    this.objective[n] = finite(objective);
    this.gradientNorm[n] = finite(gradientNorm);
  }

  /** Doubles the buffers (amortized O(1), rare), or past the limit keeps every other entry. */
  private makeRoom(): void {
    const n = this.count;
    if (n < this.limit) {
      const grow = (a: Float64Array): Float64Array => {
        const b = new Float64Array(Math.min(2 * a.length, this.limit));
        b.set(a);
        return b;
      };
      this.iterations = grow(this.iterations);
      this.objective = grow(this.objective);
      this.gradientNorm = grow(this.gradientNorm);
      return;
    }
    let w = 0;
    for (let r = 0; r < n; r += 2, w++) {
      this.iterations[w] = this.iterations[r]!;
      this.objective[w] = this.objective[r]!;
      this.gradientNorm[w] = this.gradientNorm[r]!;
    }
    this.count = w;
  }

  /** Fresh copies of the entries since the last take, and empties the history. */
  take(): { iterations: Float64Array; objective: Float64Array; gradientNorm: Float64Array } {
    const n = this.count;
    this.count = 0;
    return {
      iterations: this.iterations.slice(0, n),
      objective: this.objective.slice(0, n),
      gradientNorm: this.gradientNorm.slice(0, n),
    };
  }
}

/**
 * Iterations per second over the last window: a ring of (time, cumulative iterations) samples, at
 * least `minGapMs` apart so the ring of 256 always spans more than the window.
 */
class RateMeter {
  private readonly times = new Float64Array(256);
  private readonly counts = new Float64Array(256);
  private size = 0;
  private head = 0; // index of the newest sample
  constructor(
    private readonly windowMs: number,
    private readonly minGapMs = 5,
  ) {}

  record(timeMs: number, cumulative: number): void {
    if (this.size > 0 && timeMs - this.times[this.head]! < this.minGapMs) return;
    this.head = (this.head + 1) % 256;
    this.times[this.head] = timeMs;
    this.counts[this.head] = cumulative;
    if (this.size < 256) this.size++;
  }

  /** Iterations in (t - window, t] per second. */
  rate(timeMs: number, cumulative: number): number {
    if (this.size === 0) return 0;
    const start = timeMs - this.windowMs;
    // Newest sample at or before the window start; else the oldest sample and a shorter window.
    let idx = -1;
    for (let s = 0; s < this.size; s++) {
      const i = (this.head - s + 256) % 256;
      if (this.times[i]! <= start) {
        idx = i;
        break;
      }
    }
    // Over the time those iterations really took: a sample long before the window start (a pause,
    // steps seconds apart) would otherwise count all its later iterations as the window's.
    if (idx >= 0)
      return ((cumulative - this.counts[idx]!) * 1000) / Math.max(this.windowMs, timeMs - this.times[idx]!);
    const oldest = (this.head - this.size + 1 + 256) % 256;
    const span = timeMs - this.times[oldest]!;
    return span > 0 ? ((cumulative - this.counts[oldest]!) * 1000) / span : 0;
  }
}

interface Run {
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

const GRADIENT_METHODS: readonly ConcreteGradientMethod[] = ['forward', 'adjoint', 'fd'];

/** The frame's reading guide for the trajectory: state size and bodies, from the compiled model. */
function stateLayout(p: Problem): StateLayout {
  return { nx: p.model.nx, bodies: p.model.bodies.map((b) => ({ ...b })), defaultBody: p.model.defaultBody };
}

/** The contacts along the trajectory in p.x (simulated last), from the model; none for a model without contacts. */
function contactsOf(p: Problem): Contact[] {
  const found = p.model.contacts?.(p.x, p.inputs, p.inputOffset, p.inputStride, p.steps) ?? [];
  return found.map((c) => ({ ...c, x: finite(c.x), y: finite(c.y) }));
}

/**
 * v if finite, else the overflow sentinel ±Number.MAX_VALUE (NaN -> +MAX_VALUE): the guard that keeps
 * non-finite numbers off the wire. The UI reads |v| = MAX_VALUE as "overflowed" (never as a value).
 */
function finite(v: number): number {
  if (Number.isFinite(v)) return v;
  return v < 0 ? -Number.MAX_VALUE : Number.MAX_VALUE;
}

/** Applies `finite` to every entry of a (copied) buffer; returns it. */
function finiteArray(a: Float64Array): Float64Array {
  for (let i = 0; i < a.length; i++) if (!Number.isFinite(a[i]!)) a[i] = finite(a[i]!);
  return a;
}

function allFinite(a: Float64Array): boolean {
  for (let i = 0; i < a.length; i++) if (!Number.isFinite(a[i]!)) return false;
  return true;
}

/** An integer in [lo, hi] from an untrusted number (NaN -> lo). */
function clampInt(v: number, lo: number, hi: number): number {
  const n = Math.floor(v);
  if (!(n >= lo)) return lo;
  return n > hi ? hi : n;
}

/** The sensitivity window clipped to valid controls (0..nu-1) and steps (0..N). */
export function clipWindow(w: SensitivityWindow, nu: number, steps: number): SensitivityWindow {
  const col0 = clampInt(w.col0, 0, Math.max(0, nu - 1));
  const ncols = clampInt(w.ncols, 0, nu - col0);
  const step0 = clampInt(w.step0, 0, steps);
  const step1 = clampInt(w.step1, step0, steps + 1);
  return { col0, ncols, step0, step1 };
}

/** Whether a speed is usable: 'max' or a finite positive number of iterations per second. */
function validSpeed(s: Speed): boolean {
  return s === 'max' || (typeof s === 'number' && Number.isFinite(s) && s > 0);
}

/** Problems with the same cost per evaluation (so evaluation timings and checks carry over). */
function shapeKey(p: Problem): string {
  return `${p.steps}|${p.scenario.controls}|${p.gradientMethod}|${p.system.id}|${JSON.stringify(p.scenario.params)}`;
}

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
  /** runId of the latest configure (valid or not), for error messages. */
  let lastRunId = 0;
  let playing = false;
  let speed: Speed = 'max';
  /** The sensitivity block the UI shows, or null when the table is hidden. */
  let tableWindow: SensitivityWindow | null = null;
  /** The lesson panel's request and its per-frame numbers (lessonFrame.ts). */
  const lesson = new LessonFrames(now);
  /** frameId awaiting its ack, or null when the UI has credit for one frame; and its run. */
  let outstanding: number | null = null;
  let outstandingRunId = 0;
  /** An older run's frame set aside by a newer run while still awaiting its ack (at most one: see above). */
  let supersededOutstanding: number | null = null;
  let nextFrameId = 1;
  let lastFrameTime = -Infinity;
  /** Pacing clock of a numeric speed: when the next iteration is due, in ms. */
  let nextIterationTime = 0;
  let totalIterations = 0;
  let disposed = false;
  const history = new History(settings.maxHistory);
  const meter = new RateMeter(settings.rateWindowMs);
  const ring = new IterateRing(settings.recallIterations, settings.recallMaxDoubles);
  const landscape = new LandscapeJob(ring, now, LANDSCAPE_SETTINGS);
  /** The discontinuity lab's slices (sliceJob.ts), only while the lab is on screen. */
  const slices = new SliceJob(now, SLICE_SETTINGS);
  /** The newest unanswered `recall` (latest wins). */
  let pendingRecall: Extract<ToWorker, { type: 'recall' }> | null = null;

  // Mean cost of one value + gradient, accumulated per problem shape.
  let evalShape = '';
  let evalTimeMs = 0;
  let evalCount = 0;
  // Gradient cross-checks and stability limit: the last results, kept across runs of one shape.
  let checkShape = '';
  let checks: GradientCheck[] = [];
  let checkCase: CheckCase = 'agree';
  let lastCheckTime = -Infinity;
  let stabilityShape = '';
  let stabilityLimit: number | null = null;
  let lastStabilityTime = -Infinity;
  let lastStabilityMs = 0;

  // The one pending wake-up of the loop.
  let scheduledAt = Infinity;
  let cancelScheduled: Cancel | null = null;

  const post = (msg: FromWorker, transfer?: ArrayBuffer[]): void => {
    if (transfer) port.postMessage(msg, transfer);
    else port.postMessage(msg);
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

  /** What the last frame took to build, in ms (see frameCostFactor). */
  let lastFrameBuildMs = 0;
  // Only while the run iterates: paused or stopped, no iteration waits behind a frame.
  const frameIntervalMs = (): number =>
    playing && run !== null && run.optimizer.stopReason === null
      ? Math.max(settings.frameIntervalMs, settings.frameCostFactor * lastFrameBuildMs)
      : settings.frameIntervalMs;

  const iterationDelayMs = (): number => (typeof speed === 'number' ? 1000 / speed : 0);

  // ---- The hot loop: one iteration, allocation-free. ----
  const iterate = (r: Run): void => {
    const o = r.optimizer;
    o.step();
    if (o.iteration !== r.recordedIteration) {
      r.recordedIteration = o.iteration;
      history.push(o.iteration, o.objective, o.gradientNorm);
      ring.push(o.iteration, o.u);
      totalIterations++;
      if (r.recordsArcs && r.arcs.wants(o.iteration)) r.arcs.record(o.iteration, o.u);
    }
  };

  /** Until when (solver clock, ms) the run waits for the next drag move (dragWaitMs); -Infinity: it does not. */
  const dragWaitEnd = (r: Run): number =>
    r.retargeted && r.progressSentAt >= 0 ? r.progressSentAt + settings.dragWaitMs : -Infinity;

  /** One slice of work on the current run (when playing). */
  const work = (): void => {
    const r = run;
    if (!r || !playing || r.optimizer.stopReason !== null) return;
    const o = r.optimizer;
    const t0 = now();
    if (t0 < dragWaitEnd(r)) return;
    // End the slice early when the display interval runs out while the UI has credit, so the frame
    // leaves at once instead of up to a slice late (which would miss the UI's next animation frame).
    let deadline = t0 + (r.retargeted ? settings.dragSliceMs : settings.sliceMs);
    if (outstanding === null && r.framesSent > 0)
      deadline = Math.min(deadline, Math.max(t0, lastFrameTime + frameIntervalMs()));
    const evals0 = o.evaluations;
    let steps = 0;
    if (speed === 'max') {
      // Read the clock every `batch` iterations, about every 2 µs of work.
      const meanMs = evalCount > 0 ? evalTimeMs / evalCount : 0;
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
    if (t1 - t0 >= settings.calibrationMs) {
      evalTimeMs += t1 - t0;
      evalCount += o.evaluations - evals0;
    }
    meter.record(t1, totalIterations);
    r.version++;
  };

  // ---- Frame extras, computed only when a frame is sent. ----

  /** max_j |g_chosen - g_other| / max(max_j |g_chosen|, 1e-300) for the other methods, when affordable. */
  const computeChecks = (r: Run): GradientCheck[] => {
    const p = r.problem;
    const g = r.optimizer.gradient;
    const u = r.optimizer.u;
    const out: GradientCheck[] = [];
    // Near a stationary point |g| -> 0 while the methods' round-off stays at the size of phi's terms
    // (finite differences: about eps phi / h). The floor 1e-6 max(1, phi) keeps the check from
    // dividing round-off by zero there; away from it the check is relative to the gradient itself.
    const floor = 1e-6 * Math.max(1, Math.abs(r.optimizer.objective));
    let scale = floor;
    for (let j = 0; j < g.length; j++) scale = Math.max(scale, Math.abs(g[j]!));
    for (const method of GRADIENT_METHODS) {
      if (method === p.gradientMethod) continue;
      if (method !== 'adjoint' && p.steps * p.nu > settings.gradientCheckMaxCost) {
        // Too costly in full (one pass per control): compare along one direction instead, O(N).
        const rel = r.directional.relativeDifference(u, g, method, floor);
        if (Number.isFinite(rel)) out.push({ method, maxRelativeDifference: rel, directional: true });
        continue;
      }
      const other = r.scratchGradient;
      p.valueAndGradient(u, other, method);
      let diff = 0;
      for (let j = 0; j < g.length; j++) diff = Math.max(diff, Math.abs(g[j]! - other[j]!));
      const rel = diff / scale;
      if (Number.isFinite(rel)) out.push({ method, maxRelativeDifference: rel, directional: false });
    }
    return out;
  };

  /**
   * Whether r is a drag move's run too young to check: during a drag the UI replaces the run every
   * display frame, and the cross-checks and the stability estimate (several gradients' worth each: an
   * estimate is ~20 ms on the rope at M = 32, N = 1,000) would only delay the frame the pointer waits
   * for, on the same problem shape as the last estimate. They resume once a run has lasted the
   * interval or has stopped (the drag's last run converging).
   */
  const followingDrag = (r: Run, t: number, intervalMs: number): boolean =>
    r.retargeted && r.optimizer.stopReason === null && t - r.startedAt < intervalMs;

  const updateChecks = (r: Run, t: number): void => {
    if (followingDrag(r, t, settings.gradientCheckIntervalMs)) return;
    const key = shapeKey(r.problem);
    const first = r.framesSent === 0 && key !== checkShape;
    if (!first && t - lastCheckTime < settings.gradientCheckIntervalMs) return;
    checks = computeChecks(r);
    const o = r.optimizer;
    checkCase = checkCaseOf(
      r.problem,
      o.u,
      o.gradient,
      o.objective,
      checks,
      1e-6 * Math.max(1, Math.abs(o.objective)),
      r.directional,
      r.scratchGradient,
    );
    checkShape = key;
    lastCheckTime = t;
  };

  const updateStability = (r: Run, t: number): void => {
    const key = shapeKey(r.problem);
    if (key !== stabilityShape) {
      stabilityShape = key;
      stabilityLimit = null;
      lastStabilityMs = 0;
    }
    const iterations = settings.stabilityIterations;
    if (r.problem.steps * (2 * iterations + 1) > settings.stabilityMaxSteps) {
      stabilityLimit = null;
      return;
    }
    if (followingDrag(r, t, settings.stabilityIntervalMs)) return;
    const atStart = r.framesSent === 0 && lastStabilityMs <= settings.stabilityFastMs;
    const interval = Math.max(settings.stabilityIntervalMs, settings.stabilityCostFactor * lastStabilityMs);
    if (!atStart && t - lastStabilityTime < interval) return;
    const t0 = now();
    const limit = r.stability.limit(r.optimizer.u, iterations);
    const t1 = now();
    lastStabilityMs = t1 - t0;
    lastStabilityTime = t1;
    stabilityLimit = Number.isFinite(limit) && limit > 0 ? limit : null;
  };

  const sensitivityBlock = (
    r: Run,
    u: Float64Array = r.optimizer.u,
    window: SensitivityWindow | null = tableWindow,
  ): Frame['sensitivities'] => {
    if (window === null) return null;
    const p = r.problem;
    const w = clipWindow(window, p.nu, p.steps);
    if (w.ncols === 0 || w.step1 === w.step0) return { window: w, values: new Float64Array(0) };
    // Only steps up to the window's last row are propagated.
    const nx = p.model.nx;
    const need = w.step1 * w.ncols * nx;
    if (r.sensitivityScratch.length < need) r.sensitivityScratch = new Float64Array(need);
    forwardSensitivities(p, u, w.col0, w.ncols, r.sensitivityScratch, w.step1 - 1);
    // Stored [(i * ncols + jj) * nx + r]; the window's rows i = step0..step1-1 are contiguous.
    const values = r.sensitivityScratch.slice(w.step0 * w.ncols * nx, w.step1 * w.ncols * nx);
    return { window: w, values: finiteArray(values) };
  };

  /** Sends the current run's state when something is unseen and credit allows. */
  const trySendFrame = (): void => {
    const r = run;
    if (!r || outstanding !== null || r.version === r.sentVersion) return;
    const t = now();
    if (r.framesSent > 0 && t - lastFrameTime < frameIntervalMs()) return;
    const o = r.optimizer;
    if (r.framesSent === 0 && r.holdFirstFrame && playing && o.iteration === 0 && o.stopReason === null)
      return;
    const p = r.problem;
    updateChecks(r, t);
    updateStability(r, t);
    // The checks and the stability estimate pace themselves; the rest is the cost of every frame.
    const buildStart = now();
    const sensitivities = sensitivityBlock(r);
    const lessonExtras = lesson.extras(p, o, stabilityLimit, playing, t);
    // Last: the trajectory of the iterate itself (optimizers and the extras may leave another in x).
    simulate(p, o.u);
    const keyframes: KeyframeReport[] = [];
    for (let k = 0; k < p.objective.count; k++) {
      keyframes.push({
        positionError: finite(p.objective.positionError(k, p.x)),
        term: finite(p.objective.keyframeTerm(k, p.x)),
      });
    }
    const h = history.take();
    const contacts = contactsOf(p);
    // Thinned at large N, keeping every contact's step and the next (the chart marks them).
    const wire = wireTrajectory(p, sensitivities?.window ?? null, contacts);
    if (lessonExtras.predicted)
      lessonExtras.predicted.trajectory = atWireSteps(lessonExtras.predicted.trajectory, p.model.nx, wire);
    // Thinned above 8,192 controls while the run streams (a stopped or paused run sends them all).
    const streaming = playing && o.stopReason === null;
    const u = wireControls(p, o.u, o.gradient, wire, sensitivities?.window ?? null, streaming);
    const frame: Frame = {
      type: 'frame',
      runId: r.runId,
      frameId: nextFrameId++,
      iteration: o.iteration,
      shownIteration: o.shownIteration,
      controls: finiteArray(u.controls),
      ...(u.thinnedControls ? { thinnedControls: u.thinnedControls } : {}),
      trajectory: finiteArray(wire.trajectory),
      ...(wire.trajectorySteps ? { trajectorySteps: wire.trajectorySteps } : {}),
      layout: stateLayout(p),
      contacts,
      objective: finite(o.objective),
      gradient: finiteArray(u.gradient),
      gradientNorm: finite(o.gradientNorm),
      historyIterations: h.iterations,
      historyObjective: h.objective,
      historyGradientNorm: h.gradientNorm,
      stop: o.stopReason,
      stopDetail: o.stopDetail,
      compromise: o.stopReason === 'converged' ? o.compromise : null,
      linearizedObjective:
        o.stopReason === 'stalled' && o.stallEvidence ? finite(o.stallEvidence.linearizedObjective) : null,
      playing,
      keyframes,
      gradientMethod: p.gradientMethod,
      evaluationMs: evalCount > 0 ? finite(evalTimeMs / evalCount) : 0,
      gradientChecks: checks,
      checkCase,
      stabilityLimit,
      stabilityNumber: finite(stabilityNumber(p)),
      stabilityLabel: p.model.stabilityLabel ?? '',
      // A rate only while the run streams: paused or stepped, iterations come when asked for (a Step
      // per click), and a count of them per window is no speed of the solver.
      iterationsPerSecond: streaming ? finite(meter.rate(t, totalIterations)) : 0,
      sensitivities,
      recallFrom: ring.oldest,
      ...lessonExtras,
      // Only for a UI that shows a lesson (recorded always, so none is missed when it starts asking).
      ...(lesson.request !== null ? { iterationArcs: r.arcs.take() } : {}),
    };
    // Take the credit before posting, so a port that answers synchronously cannot double-send.
    outstanding = frame.frameId;
    outstandingRunId = r.runId;
    lastFrameTime = t;
    r.sentVersion = r.version;
    r.framesSent++;
    if (r.progressSentAt < 0 && (o.iteration > 0 || o.stopReason !== null)) r.progressSentAt = t;
    post(frame, frameTransferables(frame));
    lastFrameBuildMs = now() - buildStart;
  };

  /** Answers the newest `recall`: the kept iterate recomputed (objective, gradient, arc, table block). */
  const answerRecall = (): void => {
    const q = pendingRecall;
    pendingRecall = null;
    if (!q) return;
    const r = run;
    const current = r !== null && r.runId === q.runId;
    const reply: Recalled = {
      type: 'recalled',
      runId: q.runId,
      requestId: q.requestId,
      iteration: q.iteration,
      iterate: null,
      recallFrom: current ? ring.oldest : 0,
    };
    if (r && current && ring.has(q.iteration)) {
      const p = r.problem;
      const u = ring.view(q.iteration).slice();
      const gradient = new Float64Array(p.nu);
      const objective = p.valueAndGradient(u, gradient);
      let gg = 0;
      for (let j = 0; j < gradient.length; j++) gg += gradient[j]! * gradient[j]!;
      const sensitivities = sensitivityBlock(r, u, q.sensitivities);
      // The lesson's numbers at this iterate too, so the panel follows the scrubber (its update step
      // compares with the iterate before, when that one is still kept).
      const req = lesson.request;
      const settings = p.scenario.optimizer;
      const lessonAt =
        req === null || !hasLesson(p)
          ? null
          : sanitize(
              lessonNumbers(p, u, {
                iteration: q.iteration,
                focusStep: req.focusStep,
                gradient,
                method: settings.method,
                stepSize: settings.stepSize,
                previousControls:
                  q.iteration > 0 && ring.has(q.iteration - 1) ? ring.view(q.iteration - 1).slice() : null,
                stabilityLimit,
              }),
            );
      simulate(p, u); // last: the arc of the recalled iterate
      const keyframes: KeyframeReport[] = [];
      for (let k = 0; k < p.objective.count; k++) {
        keyframes.push({
          positionError: finite(p.objective.positionError(k, p.x)),
          term: finite(p.objective.keyframeTerm(k, p.x)),
        });
      }
      const contacts = contactsOf(p);
      const wire = wireTrajectory(p, sensitivities?.window ?? null, contacts);
      reply.iterate = {
        controls: finiteArray(u),
        trajectory: finiteArray(wire.trajectory),
        ...(wire.trajectorySteps ? { trajectorySteps: wire.trajectorySteps } : {}),
        layout: stateLayout(p),
        contacts,
        objective: finite(objective),
        gradient: finiteArray(gradient),
        gradientNorm: finite(Math.sqrt(gg)),
        keyframes,
        sensitivities,
        lesson: lessonAt,
      };
    }
    post(reply, recalledTransferables(reply));
  };

  /** A slice of the landscape's work after the frame; posts its message when one is ready. */
  const pumpLandscape = (): void => {
    const msg = landscape.pump(run, stabilityLimit);
    if (msg) post(msg, landscapeTransferables(msg));
    const slice = slices.pump(run);
    if (slice) post(slice, sliceTransferables(slice));
  };

  // ---- Scheduling: one pending wake-up, moved earlier when needed. ----
  const pump = (): void => {
    scheduledAt = Infinity;
    cancelScheduled = null;
    if (disposed) return;
    try {
      answerRecall();
      work();
      trySendFrame();
      pumpLandscape();
    } catch (e) {
      fail(e);
    }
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
    if (r.version !== r.sentVersion && outstanding === null)
      delay = Math.min(delay, r.framesSent === 0 ? 0 : Math.max(0, lastFrameTime + frameIntervalMs() - t));
    if (pendingRecall !== null) delay = 0;
    delay = Math.min(delay, landscape.wakeDelay(r, t), slices.wakeDelay(r, t));
    if (delay === Infinity) return;
    const at = t + delay;
    if (cancelScheduled !== null && scheduledAt <= at) return;
    if (cancelScheduled !== null) cancelScheduled();
    scheduledAt = at;
    cancelScheduled = schedule(pump, delay);
  };

  // ---- Messages. ----

  const configure = (msg: Extract<ToWorker, { type: 'configure' }>): void => {
    lastRunId = msg.runId;
    const errors: ValidationError[] = validateProblem(msg.scenario);
    if (!validSpeed(msg.speed))
      errors.push({ field: 'speed', message: `must be 'max' or a positive number of iterations per second` });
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
      let problem: Problem;
      try {
        problem = new Problem(msg.scenario);
      } catch (e) {
        if (e instanceof ScenarioError) {
          post({ type: 'invalid', runId: msg.runId, errors: e.errors });
          return;
        }
        throw e;
      }
      const fromPrevious =
        previousUsable && previous.optimizer.u.length === problem.nu ? previous.optimizer.u : null;
      const sent =
        warm instanceof Float64Array && warm.length === problem.nu && allFinite(warm) ? warm : null;
      warmUsable = (sent ?? fromPrevious) !== null;
      const u0 = sent ?? fromPrevious ?? problem.initialControls();
      let optimizer: Optimizer;
      try {
        optimizer = createOptimizer(problem, u0, msg.scenario.optimizer);
      } catch (e) {
        // Validation passed, so what remains is the optimizer itself (e.g. a method not built yet).
        post({
          type: 'invalid',
          runId: msg.runId,
          errors: [{ field: 'optimizer.method', message: messageOf(e) }],
        });
        return;
      }
      r = {
        runId: msg.runId,
        problem,
        optimizer,
        stability: new StabilityEstimator(problem),
        directional: new DirectionalCheck(problem),
        scratchGradient: new Float64Array(problem.nu),
        arcs: new IterationArcs(problem, settings.figureIterations, settings.figurePoints),
        sensitivityScratch: new Float64Array(0),
        version: 1,
        sentVersion: 0,
        framesSent: 0,
        recordedIteration: 0,
        holdFirstFrame: false,
        retargeted: false,
        startedAt: 0,
        progressSentAt: -1,
        recordsArcs: hasLesson(problem),
      };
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
    calibrate(r, t1 - t0, optimizer.evaluations);
    if (r.recordsArcs) r.arcs.record(optimizer.iteration, optimizer.u);
    run = r;
    // The older run's frame in flight no longer holds the new run's first frame (header: Frames).
    if (outstanding !== null && outstandingRunId < r.runId && supersededOutstanding === null) {
      supersededOutstanding = outstanding;
      outstanding = null;
    }
    playing = msg.playing;
    speed = msg.speed;
    tableWindow = msg.sensitivities;
    history.count = 0;
    history.push(optimizer.iteration, optimizer.objective, optimizer.gradientNorm);
    ring.reset(r.problem.nu);
    ring.push(optimizer.iteration, optimizer.u);
    nextIterationTime = now() + iterationDelayMs();
    meter.record(now(), totalIterations);
    trySendFrame();
  };

  /**
   * Times value + gradient when the problem shape is new. The optimizer's constructor made `evals`
   * evaluations in `constructorMs`; when that was too short to read on a coarse clock, time a loop of
   * evaluations for about `calibrationMs` instead (cost bounded by that, once per shape).
   */
  const calibrate = (r: Run, constructorMs: number, evals: number): void => {
    const key = shapeKey(r.problem);
    if (key === evalShape) return;
    evalShape = key;
    evalTimeMs = Math.max(0, constructorMs);
    evalCount = Math.max(1, evals);
    if (evalTimeMs >= settings.calibrationMs) return;
    const u = r.optimizer.u;
    const g = r.scratchGradient;
    const t0 = now();
    let t = t0;
    let n = 0;
    while (t - t0 < settings.calibrationMs && n < settings.calibrationMaxEvaluations) {
      r.problem.valueAndGradient(u, g);
      n++;
      t = now();
    }
    evalTimeMs = t - t0;
    evalCount = n;
  };

  const handle = (msg: ToWorker): void => {
    if (disposed) return;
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
            post({
              type: 'invalid',
              runId: lastRunId,
              errors: [
                { field: 'speed', message: `must be 'max' or a positive number of iterations per second` },
              ],
            });
            break;
          }
          speed = msg.speed;
          nextIterationTime = now() + iterationDelayMs();
          break;
        case 'sensitivities':
          tableWindow = msg.window;
          if (run) run.version++;
          break;
        case 'lesson':
          lesson.request = msg.request;
          lesson.invalidate();
          if (run) run.version++;
          break;
        case 'ack':
          if (msg.frameId === outstanding) outstanding = null;
          else if (msg.frameId === supersededOutstanding) supersededOutstanding = null;
          break;
        case 'recall':
          pendingRecall = msg;
          break;
        case 'landscape':
          landscape.on = msg.on;
          break;
        case 'slice':
          slices.request = msg.request;
          break;
        default: {
          const unknown: never = msg;
          throw new Error(`unknown message ${JSON.stringify(unknown)}`);
        }
      }
      trySendFrame();
    } catch (e) {
      fail(e);
    }
    reschedule();
  };

  return {
    handle,
    dispose(): void {
      disposed = true;
      if (cancelScheduled) cancelScheduled();
      cancelScheduled = null;
      run = null;
      defaultScheduler?.dispose();
    },
  };
}
