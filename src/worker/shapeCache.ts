/**
 * What the solver worker remembers per problem shape, across runs: two problems with the same steps,
 * controls, gradient method, system and parameters cost the same per evaluation and have the same
 * stability limit near the same iterate, so a drag (a new run per display frame, only targets
 * moving) keeps the timing, the gradient cross-checks and the stability estimate of the run before
 * instead of paying for them again on every move. Each cache notices a new shape by `shapeKey`.
 *
 *  - EvaluationCost: the mean wall time of one value + gradient (Frame.evaluationMs, and how often the
 *    loop reads the clock), calibrated once per shape and refined by every timed slice.
 *  - GradientChecks: the chosen method against the others (Frame.gradientChecks and checkCase), at
 *    most every gradientCheckIntervalMs.
 *  - StabilityLimit: the fixed-step limit 2 / lambda_max (Frame.stabilityLimit), paced by its cost.
 */
import { checkCaseOf } from './checkCase.ts';
import type { CheckCase, ConcreteGradientMethod, Problem } from '../core/index.ts';
import type { GradientCheck } from './protocol.ts';
import type { Run } from './run.ts';
import { followingDrag } from './run.ts';
import type { SolverSettings } from './settings.ts';

/** Problems with the same cost per evaluation (so evaluation timings and checks carry over). */
export function shapeKey(p: Problem): string {
  return `${p.steps}|${p.scenario.controls}|${p.gradientMethod}|${p.system.id}|${JSON.stringify(p.scenario.params)}`;
}

const GRADIENT_METHODS: readonly ConcreteGradientMethod[] = ['forward', 'adjoint', 'fd'];

/** Mean cost of one value + gradient, accumulated per problem shape. */
export class EvaluationCost {
  private shape = '';
  private timeMs = 0;
  private count = 0;

  constructor(
    private readonly settings: SolverSettings,
    private readonly now: () => number,
  ) {}

  /** Mean wall time of one evaluation in ms (0 before any). */
  get meanMs(): number {
    return this.count > 0 ? this.timeMs / this.count : 0;
  }

  /**
   * Times value + gradient when the problem shape is new. The optimizer's constructor made `evals`
   * evaluations in `constructorMs`; when that was too short to read on a coarse clock, time a loop of
   * evaluations for about `calibrationMs` instead (cost bounded by that, once per shape).
   */
  calibrate(r: Run, constructorMs: number, evals: number): void {
    const key = shapeKey(r.problem);
    if (key === this.shape) return;
    this.shape = key;
    this.timeMs = Math.max(0, constructorMs);
    this.count = Math.max(1, evals);
    if (this.timeMs >= this.settings.calibrationMs) return;
    const u = r.optimizer.u;
    const g = r.scratchGradient;
    const t0 = this.now();
    let t = t0;
    let n = 0;
    while (t - t0 < this.settings.calibrationMs && n < this.settings.calibrationMaxEvaluations) {
      r.problem.valueAndGradient(u, g);
      n++;
      t = this.now();
    }
    this.timeMs = t - t0;
    this.count = n;
  }

  /** A timed slice: `evaluations` evaluations took `ms`. */
  add(ms: number, evaluations: number): void {
    this.timeMs += ms;
    this.count += evaluations;
  }
}

/**
 * The gradient cross-checks: the last results, kept across runs of one shape, paced by their cost.
 * A check costs a full pass per control (small problems: microseconds) or, along one direction, a
 * tangent pass and a few simulations: at n = 64, N = 60 the smoke's checks cost about three of its
 * evaluations, so at a fixed interval they would take twice the optimizer's time (one check per
 * iteration). They wait at least gradientCheckCostFactor times their own last cost.
 */
export class GradientChecks {
  private shape = '';
  checks: GradientCheck[] = [];
  checkCase: CheckCase = 'agree';
  private lastTime = -Infinity;
  /** What the last checks cost, ms (0 before any of this shape). */
  private lastMs = 0;

  constructor(
    private readonly settings: SolverSettings,
    private readonly now: () => number,
  ) {}

  /** Recomputes the checks when due: a run's first frame on a new shape, then every interval. */
  update(r: Run, t: number): void {
    const settings = this.settings;
    if (followingDrag(r, t, settings.gradientCheckIntervalMs)) return;
    const key = shapeKey(r.problem);
    if (key !== this.shape) this.lastMs = 0;
    // A field's first frame goes without them: on its large problems they cost a few evaluations
    // (seconds on a loaded machine) before the page sees anything; they follow at the interval.
    const first = r.framesSent === 0 && key !== this.shape && r.problem.model.field === undefined;
    const interval = Math.max(
      settings.gradientCheckIntervalMs,
      settings.gradientCheckCostFactor * this.lastMs,
    );
    if (!first && t - this.lastTime < interval) return;
    const t0 = this.now();
    this.checks = this.compute(r);
    const o = r.optimizer;
    this.checkCase = checkCaseOf(
      r.problem,
      o.u,
      o.gradient,
      o.objective,
      this.checks,
      1e-6 * Math.max(1, Math.abs(o.objective)),
      r.directional,
      r.scratchGradient,
    );
    this.lastMs = this.now() - t0;
    this.shape = key;
    this.lastTime = t;
  }

  /** max_j |g_chosen - g_other| / max(max_j |g_chosen|, 1e-300) for the other methods, when affordable. */
  private compute(r: Run): GradientCheck[] {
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
      if (method !== 'adjoint' && p.steps * p.nu > this.settings.gradientCheckMaxCost) {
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
  }
}

/** The fixed-step stability limit: the last estimate, kept across runs of one shape, paced by its cost. */
export class StabilityLimit {
  private shape = '';
  /** 2 / lambda_max at a recent iterate, or null when not computed (or not affordable). */
  limit: number | null = null;
  private lastTime = -Infinity;
  private lastMs = 0;

  constructor(
    private readonly settings: SolverSettings,
    private readonly now: () => number,
  ) {}

  update(r: Run, t: number): void {
    const settings = this.settings;
    const key = shapeKey(r.problem);
    if (key !== this.shape) {
      this.shape = key;
      this.limit = null;
      this.lastMs = 0;
    }
    const iterations = settings.stabilityIterations;
    const p = r.problem;
    // A field (the smoke) is skipped too: a step of it costs as much as thousands of a body's, and
    // its optimizer (L-BFGS) has no fixed step the limit would bound.
    if (
      p.model.nx * (p.steps + 1) * (2 * iterations + 1) > settings.stabilityMaxStates ||
      p.model.field !== undefined
    ) {
      this.limit = null;
      return;
    }
    if (followingDrag(r, t, settings.stabilityIntervalMs)) return;
    const atStart = r.framesSent === 0 && this.lastMs <= settings.stabilityFastMs;
    const interval = Math.max(settings.stabilityIntervalMs, settings.stabilityCostFactor * this.lastMs);
    if (!atStart && t - this.lastTime < interval) return;
    const t0 = this.now();
    const limit = r.stability.limit(r.optimizer.u, iterations);
    const t1 = this.now();
    this.lastMs = t1 - t0;
    this.lastTime = t1;
    this.limit = Number.isFinite(limit) && limit > 0 ? limit : null;
  }
}
