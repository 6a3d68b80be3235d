/**
 * The one protocol between the UI (main thread) and the solver worker: typed messages both ways,
 * tagged unions handled by exhaustive switches. The UI imports this file as types only.
 *
 * Flow:
 *  - The UI sends `configure` with a fresh `runId` whenever the scenario changes (a drag move, a
 *    field edit, a preset). The worker drops whatever it was doing and starts a new run, warm-started
 *    from `warmStart` when given. Frames carry their runId; the UI ignores frames of older runs. The
 *    latest request wins: nothing queues.
 *  - Frames are flow-controlled by credit: the worker sends a frame only when the UI has acknowledged
 *    the previous one (`ack`, sent after the UI drew it in requestAnimationFrame), and at most one per
 *    display interval however many iterations ran in between. So a slow UI never builds a queue.
 *  - Buffers in frames (Float64Array) are fresh copies and are transferred, not cloned.
 *  - Checkpoints: a frame of a streaming run above 8,192 controls carries only some of them, so the
 *    worker also sends every control of such a run (`checkpoint`) every few seconds and whenever it
 *    stops or pauses. The page keeps the newest full copy (a checkpoint or an unthinned frame), and a
 *    fresh worker after a failure resumes from it: nothing the optimizer gained is lost.
 *  - Progress: during long work (one evaluation can take a good part of a second at the largest
 *    sizes LIMITS accepts, and an optimizer step many evaluations) the worker sends `progress` at
 *    most every progressIntervalMs while nothing else goes out, so the page can tell a slow worker
 *    from a dead one (src/ui/watchdog.ts).
 *  - The page checks the shape of every message it receives (src/ui/workerMessages.ts), as the worker
 *    validates `configure`: a malformed message is a worker fault (banner, restart), never a throw.
 *  - No number on the wire is non-finite: a value that overflowed (or is NaN) is sent as the overflow
 *    sentinel ±Number.MAX_VALUE, which the UI shows as "overflow" and never plots.
 */
import type { ConcreteGradientMethod } from '../core/problem.ts';
import type { Scenario, ValidationError } from '../core/scenario.ts';
import type { Compromise, StopReason } from '../core/optimizers/optimizer.ts';
import type { LessonNumbers } from '../core/lesson.ts';
import type { BodyLayout, Contact } from '../core/system.ts';
import type { ContactChange, SliceDirection, SliceSummary } from '../core/slice.ts';
import type { CheckCase } from '../core/checkVerdict.ts';

/** All the contacts of a trajectory when a frame carries a selection of them (Frame.contactTotals). */
export interface ContactTotals {
  count: number;
  /** Steps whose contacts reached the model's cap per step. */
  capped: number;
}

/**
 * How to read a trajectory: x_i = trajectory[nx i .. nx i + nx - 1], and where each body's position and
 * velocity sit in a state. The UI draws from this, never from a literal 4 (src/core/system.ts).
 */
export interface StateLayout {
  nx: number;
  bodies: BodyLayout[];
  /** The body a keyframe without `body` addresses (the model's defaultBody: the rope's tip); absent: 0. */
  defaultBody?: number;
  /**
   * Present for a system whose state is a field of side × side cells (the smoke): the frame's
   * `trajectory` then holds only the bodies' components (nx is the wire's, not the model's) and
   * `field` the cells at the steps the page shows.
   */
  field?: { side: number };
}

/** Which steps of a field the page shows (`field` message): the frames carry those only. */
export interface FieldRequest {
  /** The steps drawn (the time slider's and the keyframes'), or 'all' while the motion plays. */
  steps: number[] | 'all';
  /** The step whose wind arrows are drawn, or null when the arrows are off. */
  arrowStep: number | null;
}

/**
 * A field system's cells at the shown steps, quantized to bytes: cell value v is stored as
 * round(255 min(max(v, 0), max) / max) (a colour map has 256 levels; the colour bar reads `max`).
 * Bytes: side² per step, plus 16 m² for the arrows.
 */
export interface FieldFrame {
  side: number;
  /** Ascending steps whose cells `cells` holds, side² bytes each (cell (i, j) at j side + i). */
  steps: Int32Array;
  cells: Uint8Array;
  /** The largest cell value over the whole trajectory (at least 1e-12): the colour bar's top. */
  max: number;
  /** The wind of step `arrowStep` on an arrowSide² lattice (Model.field.arrows), or empty. */
  arrowStep: number;
  arrowSide: number;
  arrows: Float64Array;
}

/** Which block of the sensitivity table the UI shows: controls col0..col0+ncols-1 at steps step0..step1-1. */
export interface SensitivityWindow {
  col0: number;
  ncols: number;
  step0: number;
  /** Exclusive end; clipped to N + 1. */
  step1: number;
}

/** What the lesson panel asks of every frame (src/core/lesson.ts computes it). */
export interface LessonRequest {
  /** Timestep whose update and matrices the panel shows (under the pointer), or null for the first keyframe's step. */
  focusStep: number | null;
  /** Whether frames carry the predicted arc of the last step (the main chart's dashed `predicted` trace). */
  predicted: boolean;
}

/** The first-order prediction x_i(u_{k-1}) + (dx_i/du) (u_k - u_{k-1}) of the current iterate's arc. */
export interface PredictedArc {
  /** The iteration k - 1 it was made at; the frame's iteration k is the re-simulated arc it predicts. */
  fromIteration: number;
  /**
   * N + 1 states, flat with the frame's stride layout.nx (the point mass: [x, y, xdot, ydot]); at the
   * frame's trajectorySteps when it has them.
   */
  trajectory: Float64Array;
  /** max_i |predicted p_i - re-simulated p_i| in m. */
  maxGap: number;
  /** True when the model is linear in u (no drag): the prediction is then exact up to round-off. */
  linearModel: boolean;
  /** What makes the model nonlinear in u, in plain words (the core's Model.nonlinearity), or ''. */
  nonlinearity: string;
}

/** The arc of one early iteration of the run, for the slide's "Trajectories" figure. */
export interface IterationArc {
  iteration: number;
  /** Positions [x, y] of steps 0, stride, 2 stride, ..., and always N (thinned when N is large). */
  positions: Float64Array;
  stride: number;
}

/** Iterations per second, or 'max' for as fast as the worker goes. */
export type Speed = number | 'max';

export type ToWorker =
  | {
      type: 'configure';
      runId: number;
      scenario: Scenario;
      /**
       * Controls to start from (warm start after a drag), or null for the scenario's initial guess, or
       * 'previous': from the iterate of the run the worker has now (when it has as many controls and
       * did not diverge; else the initial guess), which saves sending 200,002 controls per drag move.
       */
      warmStart: Float64Array | 'previous' | null;
      /** Whether the run iterates on its own (play) or waits for `step`. */
      playing: boolean;
      speed: Speed;
      /** Sensitivity block to include in frames, or null when the table is hidden. */
      sensitivities: SensitivityWindow | null;
    }
  | { type: 'play' }
  | { type: 'pause' }
  /** Exactly one iteration of the current run (pauses first). */
  | { type: 'step' }
  | { type: 'speed'; speed: Speed }
  | { type: 'sensitivities'; window: SensitivityWindow | null }
  /** What the lesson panel needs in frames (kept across runs), or null when it needs nothing. */
  | { type: 'lesson'; request: LessonRequest | null }
  /** The UI drew frame `frameId`; the worker may send the next. */
  | { type: 'ack'; frameId: number }
  /**
   * Recompute iterate `iteration` of run `runId` from the controls the worker kept (the history
   * scrubber): answered by `recalled`. Latest wins: a newer request replaces one not yet answered.
   */
  | {
      type: 'recall';
      runId: number;
      iteration: number;
      requestId: number;
      /** Sensitivity block to include, or null when the table is hidden. */
      sensitivities: SensitivityWindow | null;
    }
  /** Whether the loss landscape is on screen (it is computed only then). */
  | { type: 'landscape'; on: boolean }
  /** The discontinuity lab's request (computed only while `on`; the latest requestId wins). */
  | { type: 'slice'; request: SliceRequest }
  /** Which steps of a field system the page draws (kept across runs). */
  | { type: 'field'; request: FieldRequest };

/** What the discontinuity lab asks for (src/worker/sliceJob.ts). */
export interface SliceRequest {
  /** Whether the lab is on screen: slices are computed only then. */
  on: boolean;
  /** Along the gradient at the current iterate, or along one control. */
  direction: SliceDirection;
  /** The range's multiplier (1: the automatic range; 2: twice as wide). */
  zoom: number;
  /** Increases with every change of the request: a result answers the newest. */
  requestId: number;
}

/** One keyframe's state at the current iterate. */
export interface KeyframeReport {
  /** Position error |p - p̂| in m. */
  positionError: number;
  /** The keyframe's weighted term in the objective. */
  term: number;
}

/** A cross-check of the gradient: the largest relative difference between the chosen method and another. */
export interface GradientCheck {
  method: ConcreteGradientMethod;
  /** Full check: max_j |g_j - other_j| / max_j |g_j|. Directional: |g.d - dphi[d]| / (|g| |d|). */
  maxRelativeDifference: number;
  /** True when the other method was too costly in full and was compared along one direction d. */
  directional: boolean;
}

export interface Frame {
  type: 'frame';
  runId: number;
  frameId: number;
  /** Updates this run has made (0 = the run's starting guess). */
  iteration: number;
  /**
   * Iteration of the iterate this frame carries: `iteration`, except after a divergence, where the
   * run keeps (and sends) its best iterate, an earlier one (the core's Optimizer.shownIteration).
   */
  shownIteration: number;
  /** Controls u at this iterate (length nu; only some of them when `thinnedControls` is present). */
  controls: Float64Array;
  /**
   * Present when the worker thinned a long control vector (more than 8,192 controls, in the frames of
   * a streaming run; src/core/thin.ts THIN_CONTROLS_ABOVE): `controls` and `gradient` then hold the
   * entries at these control indices only (ascending: the first ones, the initial-state controls, the
   * inputs at the force arrows' steps, the table window's columns); `count` is nu and
   * `gradientMaxAbs` is max_j |g_j| over all nu. Absent: both hold every control. A frame of a stopped
   * or paused run is never thinned. Read them through src/ui/frameStates.ts.
   */
  thinnedControls?: { indices: Int32Array; count: number; gradientMaxAbs: number };
  /** Trajectory x_0..x_N, flat with stride layout.nx (the point mass: [x, y, xdot, ydot] per step). */
  trajectory: Float64Array;
  /**
   * Present when the worker thinned a long trajectory (more than 4,096 states, src/worker/frameTrajectory.ts):
   * the ascending steps whose states `trajectory` holds (state j is x_{trajectorySteps[j]}). Every
   * keyframe's step, each contact's step and the next, and the table window's rows are among them.
   * Absent: `trajectory` holds every step. Read it through src/ui/frameStates.ts.
   */
  trajectorySteps?: Int32Array;
  /** The state's size and body layout, for reading `trajectory`. */
  layout: StateLayout;
  /**
   * Contacts (bounces) along this trajectory, in step order; empty for systems without contacts. At
   * most WIRE_CONTACTS (src/core/thin.ts), evenly spread, when there are more: `contactTotals` then
   * counts them all.
   */
  contacts: Contact[];
  /** Present when `contacts` is a selection: how many contacts, and capped ones, the trajectory has. */
  contactTotals?: ContactTotals;
  objective: number;
  gradient: Float64Array;
  gradientNorm: number;
  /** Objective and gradient norm of every iteration since the previous frame, in order (for the convergence chart). */
  historyIterations: Float64Array;
  historyObjective: Float64Array;
  historyGradientNorm: Float64Array;
  /**
   * Why the run stopped, or null while it goes on. 'stalled': the method found no lower objective
   * where the linearized residuals still reach far lower (not a compromise, optimizer.ts).
   */
  stop: StopReason | null;
  stopDetail: string;
  /** A converged run that stays above zero: what keeps it there (the core's Optimizer.compromise), else null. */
  compromise: Compromise;
  /**
   * A stalled run's lowest objective of the linearized residuals from its iterate (the Gauss-Newton
   * model, the core's StallEvidence), else null.
   */
  linearizedObjective: number | null;
  playing: boolean;
  keyframes: KeyframeReport[];
  gradientMethod: ConcreteGradientMethod;
  /** Mean wall time of one value + gradient evaluation in ms. */
  evaluationMs: number;
  /** Cross-checks against the other methods (when affordable), or empty. */
  gradientChecks: GradientCheck[];
  /** What the checks' differences mean (src/core/checkVerdict.ts): 'agree' when there are none. */
  checkCase: CheckCase;
  /** Fixed-step GD stability limit 2 / lambda_max at this iterate, or null when not computed. */
  stabilityLimit: number | null;
  /**
   * Timestep stability of the simulation itself: the model's stability number along this trajectory
   * (Model.stabilityNumber; the point mass: the largest c |v - w| dt, 0 without drag; above 1/2
   * explicit Euler overshoots, above 1 it blows up), 0 for a model without one. Finite on the wire:
   * a blown-up simulation is sent as Number.MAX_VALUE.
   */
  stabilityNumber: number;
  /** What the stability number measures, in plain symbols (Model.stabilityLabel: 'c·|v − w|·dt'), or ''. */
  stabilityLabel: string;
  /**
   * Worker iterations per second over the last second while the run streams (playing, not stopped);
   * 0 otherwise: a paused or stepped run has no rate (the UI then shows none).
   */
  iterationsPerSecond: number;
  /** The requested sensitivity block: [((i - step0) * ncols + jj) * nx + r] = dx_i[r]/du_{col0+jj}; or null. */
  sensitivities: { window: SensitivityWindow; values: Float64Array } | null;
  /**
   * The lesson panel's numbers at this iterate (src/core/lesson.ts): null when no lesson is requested,
   * absent when not recomputed for this frame (large N at full speed: the previous ones still hold).
   */
  lesson?: LessonNumbers | null;
  /** The prediction of this iterate's arc from the previous iterate (null at iteration 0 or when off; absent as for `lesson`). */
  predicted?: PredictedArc | null;
  /** Arcs of the run's first iterations not sent before (the Trajectories figure); absent or empty when none is new. */
  iterationArcs?: IterationArc[];
  /** Oldest iteration of this run the worker can still `recall` (it keeps the last ones' controls). */
  recallFrom: number;
  /** A field system's cells at the shown steps (layout.field present), else absent. */
  field?: FieldFrame;
}

/** An earlier iterate of a run, recomputed from its kept controls (the answer to `recall`). */
export interface Recalled {
  type: 'recalled';
  runId: number;
  requestId: number;
  iteration: number;
  /** The iterate's numbers, as in a Frame; null when the iteration is no longer kept. */
  iterate: {
    controls: Float64Array;
    trajectory: Float64Array;
    /** As Frame.trajectorySteps. */
    trajectorySteps?: Int32Array;
    layout: StateLayout;
    contacts: Contact[];
    /** As Frame.contactTotals. */
    contactTotals?: ContactTotals;
    objective: number;
    gradient: Float64Array;
    gradientNorm: number;
    keyframes: KeyframeReport[];
    sensitivities: Frame['sensitivities'];
    /** The lesson panel's numbers at this iterate, when the UI shows a lesson (else null). */
    lesson: LessonNumbers | null;
    /** As Frame.field. */
    field?: FieldFrame;
  } | null;
  /** Oldest iteration still kept. */
  recallFrom: number;
}

/**
 * The loss landscape around a run's iterates (src/core/landscape.ts): phi over the plane
 * u(a, b) = origin + a d1 + b d2 sampled on a grid, its contour lines of log10 phi, the run's iterates
 * in (a, b), and the Hessian's eigen-directions at the current iterate. 'plane': the two controls
 * themselves (a = u1, b = u2); 'slice': through the current iterate along two orthonormal directions
 * (more than two controls); 'off': `note` says why.
 */
export interface LandscapeFrame {
  type: 'landscape';
  runId: number;
  mode: 'plane' | 'slice' | 'off';
  /** Why it is off, or which directions span the slice ('last two steps', ...). */
  note: string;
  /** Iteration of the iterate the slice and the Hessian are at. */
  iteration: number;
  /** Names of the a and b axes: the controls' short names (plane) or 'd1', 'd2' (slice). */
  axes: [string, string];
  /** The grid: side x side points over [a0, a1] x [b0, b1]. */
  a0: number;
  a1: number;
  b0: number;
  b1: number;
  side: number;
  /** log10 phi at grid point (i, j): [j side + i] (finite: floored at -300). */
  logPhi: Float64Array;
  /** Contour levels of log10 phi. */
  levels: Float64Array;
  /** Contour polylines in (a, b): polyline p is the points lineStarts[p] .. lineStarts[p+1]-1 of lineXY. */
  lineXY: Float64Array;
  lineStarts: Int32Array;
  /** Level index (into `levels`) of each polyline. */
  lineLevel: Int32Array;
  /** The run's kept iterates in (a, b), oldest first; the first is iteration pathFrom. */
  path: Float64Array;
  pathFrom: number;
  /** The plane's Hessian 2 J^T J at the current iterate: eigenvalues lambda1 >= lambda2, (c, s) the unit eigenvector of lambda1 in (a, b). */
  hessian: { lambda1: number; lambda2: number; c: number; s: number } | null;
  /** Fixed-step GD stability limit 2 / lambda_max (exact in 'plane' mode; the run's estimate in 'slice'). */
  stabilityLimit: number | null;
  /** Model steps the grid cost (side² N, at most LANDSCAPE_MAX_STEPS) and its wall time in ms. */
  gridSteps: number;
  computeMs: number;
  /**
   * A slice's plane in the controls, u(a, b) = origin + a d1 + b d2 (d1, d2 orthonormal), so the page
   * can give a point of the chart its u (the probe, a step-size path projected into the slice); null
   * in 'plane' mode (a = u1, b = u2), when off, and above LANDSCAPE_PLANE_MAX_CONTROLS controls.
   */
  plane: { origin: Float64Array; d1: Float64Array; d2: Float64Array } | null;
}

/** The most controls a slice's plane is sent with (three vectors of them per landscape message). */
export const LANDSCAPE_PLANE_MAX_CONTROLS = 20_000;

/**
 * The discontinuity lab's slice (src/core/slice.ts): phi along u(s) = u0 + s d through iteration
 * `iteration` of run `runId`, s over [-halfWidth, halfWidth], with the adjoint's, the forward's and
 * central FD's slopes dphi/ds, the contact count at each sample, and the located count changes.
 * Non-finite values are sent as the overflow sentinel ±Number.MAX_VALUE.
 */
export interface SliceFrame {
  type: 'sliceResult';
  runId: number;
  requestId: number;
  iteration: number;
  /** The direction asked for, and the one used: 'axis' when the gradient was zero (d = e_controlIndex). */
  direction: SliceDirection;
  directionUsed: 'gradient' | 'control' | 'axis';
  controlIndex: number;
  /** The control's short name (v0x, a12y, …) when d follows one, else ''. */
  controlName: string;
  /** Why the request was not followed as asked (a control that no longer exists), else ''. */
  note: string;
  phi0: number;
  gradientNorm: number;
  /** g(u0).d and the bottom s* of the Gauss-Newton parabola along d (NaN on the wire as MAX_VALUE). */
  slope0: number;
  sBottom: number;
  halfWidth: number;
  /** Bisection tolerance in s. */
  tolerance: number;
  s: Float64Array;
  phi: Float64Array;
  adjointSlope: Float64Array;
  forwardSlope: Float64Array;
  fdSlope: Float64Array;
  fdStep: Float64Array;
  contacts: Int32Array;
  stencilCrossesChange: Uint8Array;
  changes: ContactChange[];
  changesTruncated: boolean;
  /** Whether the system reports contacts at all (false: counts are 0 by construction). */
  hasContacts: boolean;
  /** Whether the contacts are handled naively (reflect at the end of the step). */
  naiveContacts: boolean;
  /**
   * With naive contacts: phi of the physical (time-of-impact) motion at each sample, whose finite
   * differences `fdSlope` then are (the naive gradient is compared with the motion it stands for).
   */
  referencePhi: Float64Array | null;
  summary: SliceSummary;
  /** Model steps and wall time the slice cost. */
  modelSteps: number;
  computeMs: number;
}

/**
 * Every control of the run's iterate `iteration` (never thinned; all finite), transferred: what a
 * fresh worker resumes from when this one fails while its frames carry only some controls.
 */
export interface Checkpoint {
  type: 'checkpoint';
  runId: number;
  iteration: number;
  /** phi at these controls (what the resumed run starts at). */
  objective: number;
  controls: Float64Array;
}

/**
 * The worker is alive and busy: sent from inside long work (an optimizer step of many evaluations, a
 * frame's checks) when nothing else went to the page for SOLVER_SETTINGS.progressIntervalMs. It
 * answers nothing and needs no ack; the page's watchdog tells "slow" (these keep coming) from "dead"
 * (silence) by it, and the status line says the solver is slow instead of restarting it.
 */
export interface Progress {
  type: 'progress';
  /** The run being worked on (the latest configure's). */
  runId: number;
  /** Time since the worker last sent a frame or an answer, in ms. */
  busyMs: number;
  /** Mean wall time of one value + gradient in ms at this problem's shape (0 before it is known). */
  evaluationMs: number;
}

export type FromWorker =
  | Frame
  | Checkpoint
  | Progress
  | Recalled
  | LandscapeFrame
  | SliceFrame
  /** The scenario of `runId` was rejected; the worker keeps running the last good one. */
  | { type: 'invalid'; runId: number; errors: ValidationError[] }
  /** An unexpected failure inside the worker (a bug): reported, never silent. */
  | { type: 'error'; runId: number; message: string };

/** The overflow sentinel's magnitude: a wire number with |v| = OVERFLOW stands for ±Infinity or NaN. */
export const OVERFLOW = Number.MAX_VALUE;

/**
 * v if finite, else the overflow sentinel ±OVERFLOW (NaN -> +OVERFLOW): the guard that keeps
 * non-finite numbers off the wire. The UI reads |v| = OVERFLOW as "overflowed", never as a value.
 */
export function finite(v: number): number {
  if (Number.isFinite(v)) return v;
  return v < 0 ? -OVERFLOW : OVERFLOW;
}

/** Applies `finite` to every entry of a buffer in place (a fresh copy for the wire); returns it. */
export function finiteArray(a: Float64Array): Float64Array {
  for (let i = 0; i < a.length; i++) if (!Number.isFinite(a[i]!)) a[i] = finite(a[i]!);
  return a;
}

/** The part of a MessagePort / worker scope the handler needs, so it runs in Node over a MessageChannel. */
export interface PortLike {
  postMessage(message: FromWorker, transfer?: Transferable[]): void;
}

/** Buffers of a frame, for the transfer list. */
export function frameTransferables(f: Frame): ArrayBuffer[] {
  const list: ArrayBufferView[] = [
    f.controls,
    f.trajectory,
    f.gradient,
    f.historyIterations,
    f.historyObjective,
    f.historyGradientNorm,
  ];
  if (f.sensitivities) list.push(f.sensitivities.values);
  if (f.predicted) list.push(f.predicted.trajectory);
  if (f.trajectorySteps) list.push(f.trajectorySteps);
  if (f.thinnedControls) list.push(f.thinnedControls.indices);
  for (const a of f.iterationArcs ?? []) list.push(a.positions);
  return list.map((a) => a.buffer as ArrayBuffer);
}

/** Buffers of a landscape frame, for the transfer list. */
export function landscapeTransferables(f: LandscapeFrame): ArrayBuffer[] {
  return [f.logPhi, f.levels, f.lineXY, f.lineStarts, f.lineLevel, f.path].map(
    (a) => a.buffer as ArrayBuffer,
  );
}

/** Buffers of a slice, for the transfer list. */
export function sliceTransferables(f: SliceFrame): ArrayBuffer[] {
  return [
    f.s,
    f.phi,
    f.adjointSlope,
    f.forwardSlope,
    f.fdSlope,
    f.fdStep,
    f.contacts,
    f.stencilCrossesChange,
    ...(f.referencePhi ? [f.referencePhi] : []),
  ].map((a) => a.buffer as ArrayBuffer);
}

/** Buffers of a recalled iterate, for the transfer list. */
export function recalledTransferables(r: Recalled): ArrayBuffer[] {
  const it = r.iterate;
  if (!it) return [];
  const list: ArrayBufferView[] = [it.controls, it.trajectory, it.gradient];
  if (it.sensitivities) list.push(it.sensitivities.values);
  if (it.trajectorySteps) list.push(it.trajectorySteps);
  return list.map((a) => a.buffer as ArrayBuffer);
}
