/**
 * Builds what the solver worker sends about an iterate: the frame of the current run's newest
 * iterate (with the gradient cross-checks, the stability limit, the table's sensitivity block, the
 * lesson's extras and the history since the last frame) and the numbers of a recalled iterate.
 * Every buffer it returns is a fresh copy with non-finite entries replaced by the wire's overflow
 * sentinel (protocol.ts), ready to be transferred. The trajectory of the iterate is simulated last,
 * because the checks, the estimate and the extras may leave another one in the problem's buffer.
 */
import { forwardSensitivities, simulate, stabilityNumber } from '../core/index.ts';
import { decimateContacts } from '../core/thin.ts';
import type { WireContacts } from '../core/thin.ts';
import type { Contact, Problem } from '../core/index.ts';
import { DEFAULT_FIELD_REQUEST, fieldFrame, fieldWire } from './fieldFrame.ts';
import { atWireSteps, wireControls, wireTrajectory } from './frameTrajectory.ts';
import type { WireTrajectory } from './frameTrajectory.ts';
import type { History } from './history.ts';
import type { LessonFrames } from './lessonFrame.ts';
import type {
  FieldRequest,
  Frame,
  KeyframeReport,
  Recalled,
  SensitivityWindow,
  StateLayout,
} from './protocol.ts';
import { finite, finiteArray } from './protocol.ts';
import type { Run } from './run.ts';
import type { SolverSettings } from './settings.ts';
import { GradientChecks, StabilityLimit } from './shapeCache.ts';

/** What a frame reports besides the run itself: the loop's state when it is built. */
export interface FrameContext {
  frameId: number;
  playing: boolean;
  /** Mean wall time of one value + gradient in ms. */
  evaluationMs: number;
  iterationsPerSecond: number;
  /** Oldest iteration the worker can still recall. */
  recallFrom: number;
  /** The history since the last frame (emptied into this one). */
  history: History;
}

/** The fields a recalled iterate carries (Recalled.iterate). */
export type RecalledIterate = NonNullable<Recalled['iterate']>;

/** The frame's reading guide for the trajectory: state size and bodies, from the compiled model. */
function stateLayout(p: Problem): StateLayout {
  return { nx: p.model.nx, bodies: p.model.bodies.map((b) => ({ ...b })), defaultBody: p.model.defaultBody };
}

/**
 * The contacts along the trajectory in p.x (simulated last), from the model, as the wire carries
 * them: at most WIRE_CONTACTS, evenly spread, with the totals when there are more (thin.ts); none
 * for a model without contacts.
 */
function contactsOf(p: Problem): WireContacts<Contact> {
  const found = p.model.contacts?.(p.x, p.inputs, p.inputOffset, p.inputStride, p.steps) ?? [];
  const wire = decimateContacts(found);
  return { ...wire, contacts: wire.contacts.map((c) => ({ ...c, x: finite(c.x), y: finite(c.y) })) };
}

/** Each keyframe's error and term along the trajectory in p.x. */
function keyframeReports(p: Problem): KeyframeReport[] {
  const keyframes: KeyframeReport[] = [];
  for (let k = 0; k < p.objective.count; k++) {
    keyframes.push({
      positionError: finite(p.objective.positionError(k, p.x)),
      term: finite(p.objective.keyframeTerm(k, p.x)),
    });
  }
  return keyframes;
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

export class FrameBuilder {
  /** The gradient cross-checks and the stability limit, kept across runs of one shape (shapeCache.ts). */
  readonly checks: GradientChecks;
  readonly stability: StabilityLimit;
  /** The sensitivity block the UI shows, or null when the table is hidden. */
  tableWindow: SensitivityWindow | null = null;
  /** The steps of a field system the page draws (the `field` message). */
  fieldRequest: FieldRequest = DEFAULT_FIELD_REQUEST;

  constructor(
    settings: SolverSettings,
    private readonly now: () => number,
    private readonly lesson: LessonFrames,
  ) {
    this.checks = new GradientChecks(settings, now);
    this.stability = new StabilityLimit(settings, now);
  }

  /** The stability limit of the last estimate (null when none). */
  get stabilityLimit(): number | null {
    return this.stability.limit;
  }

  /** The table's block dx_i/du_j at u (the run's iterate by default), or null when the table is hidden. */
  sensitivityBlock(
    r: Run,
    u: Float64Array = r.optimizer.u,
    window: SensitivityWindow | null = this.tableWindow,
  ): Frame['sensitivities'] {
    const p = r.problem;
    // A field's table would be nx = 12,416 rows per step: the page shows none for it.
    if (window === null || p.model.field !== undefined) return null;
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
  }

  /**
   * The frame of r's newest iterate at time t (the checks and the estimate updated when due).
   * Returns it with the clock reading at which its paced-by-cost part began (`buildStart`).
   */
  frame(r: Run, t: number, c: FrameContext): { frame: Frame; buildStart: number } {
    const p = r.problem;
    const o = r.optimizer;
    this.checks.update(r, t);
    this.stability.update(r, t);
    const stabilityLimit = this.stability.limit;
    // The checks and the stability estimate pace themselves; the rest is the cost of every frame.
    const buildStart = this.now();
    const sensitivities = this.sensitivityBlock(r);
    const field = p.model.field;
    // A field has no lesson (its numbers and predicted arc are the bodies', and would cost a tangent pass).
    const lessonExtras = field ? {} : this.lesson.extras(p, o, stabilityLimit, c.playing, t);
    // Last: the trajectory of the iterate itself (optimizers and the extras may leave another in x).
    simulate(p, o.u);
    const keyframes = keyframeReports(p);
    const h = c.history.take();
    const { contacts, totals } = contactsOf(p);
    // Thinned at large N, keeping each carried contact's step and the next (the chart marks them); a
    // field's frame carries its bodies' components and the cells at the shown steps only.
    const fieldWired = field ? fieldWire(p, field) : null;
    const wire: WireTrajectory = fieldWired ?? wireTrajectory(p, sensitivities?.window ?? null, contacts);
    if (lessonExtras.predicted)
      lessonExtras.predicted.trajectory = atWireSteps(lessonExtras.predicted.trajectory, p.model.nx, wire);
    // Thinned above 8,192 controls while the run streams (a stopped or paused run sends them all).
    const streaming = c.playing && o.stopReason === null;
    const u = wireControls(p, o.u, o.gradient, wire, sensitivities?.window ?? null, streaming);
    const frame: Frame = {
      type: 'frame',
      runId: r.runId,
      frameId: c.frameId,
      iteration: o.iteration,
      shownIteration: o.shownIteration,
      controls: finiteArray(u.controls),
      ...(u.thinnedControls ? { thinnedControls: u.thinnedControls } : {}),
      trajectory: finiteArray(wire.trajectory),
      ...(wire.trajectorySteps ? { trajectorySteps: wire.trajectorySteps } : {}),
      layout: fieldWired?.layout ?? stateLayout(p),
      contacts,
      ...(totals ? { contactTotals: totals } : {}),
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
      playing: c.playing,
      keyframes,
      gradientMethod: p.gradientMethod,
      evaluationMs: finite(c.evaluationMs),
      gradientChecks: this.checks.checks,
      checkCase: this.checks.checkCase,
      stabilityLimit,
      stabilityNumber: finite(stabilityNumber(p)),
      stabilityLabel: p.model.stabilityLabel ?? '',
      // A rate only while the run streams: paused or stepped, iterations come when asked for (a Step
      // per click), and a count of them per window is no speed of the solver.
      iterationsPerSecond: streaming ? finite(c.iterationsPerSecond) : 0,
      sensitivities,
      recallFrom: c.recallFrom,
      ...(field ? { field: fieldFrame(p, field, this.fieldRequest) } : {}),
      ...lessonExtras,
      // Only for a UI that shows a lesson (recorded always, so none is missed when it starts asking).
      ...(this.lesson.request !== null ? { iterationArcs: r.arcs.take() } : {}),
    };
    return { frame, buildStart };
  }

  /**
   * The numbers of iterate u of r's problem (a recalled one): objective, gradient, arc, keyframes,
   * the table's block in `window`, and the lesson's numbers computed by `lessonAt` (called after the
   * gradient, before the arc is simulated).
   */
  iterate(
    r: Run,
    u: Float64Array,
    window: SensitivityWindow | null,
    lessonAt: (gradient: Float64Array) => RecalledIterate['lesson'],
  ): RecalledIterate {
    const p = r.problem;
    const gradient = new Float64Array(p.nu);
    const objective = p.valueAndGradient(u, gradient);
    let gg = 0;
    for (let j = 0; j < gradient.length; j++) gg += gradient[j]! * gradient[j]!;
    const sensitivities = this.sensitivityBlock(r, u, window);
    const lesson = lessonAt(gradient);
    simulate(p, u); // last: the arc of the recalled iterate
    const keyframes = keyframeReports(p);
    const { contacts, totals } = contactsOf(p);
    const field = p.model.field;
    const fieldWired = field ? fieldWire(p, field) : null;
    const wire: WireTrajectory = fieldWired ?? wireTrajectory(p, sensitivities?.window ?? null, contacts);
    return {
      controls: finiteArray(u),
      trajectory: finiteArray(wire.trajectory),
      ...(wire.trajectorySteps ? { trajectorySteps: wire.trajectorySteps } : {}),
      ...(field ? { field: fieldFrame(p, field, this.fieldRequest) } : {}),
      layout: fieldWired?.layout ?? stateLayout(p),
      contacts,
      ...(totals ? { contactTotals: totals } : {}),
      objective: finite(objective),
      gradient: finiteArray(gradient),
      gradientNorm: finite(Math.sqrt(gg)),
      keyframes,
      sensitivities,
      lesson,
    };
  }
}
