/**
 * Gradient descent with Armijo backtracking line search: the lecture's update u <- u - t g along
 * g = dphi/du(u), but with the step t chosen each iteration so the objective surely falls:
 *
 *   t = min(growth * t_{k-1}, maxStep)      (t_0 = initialStep: the scenario's stepSize)
 *   while not [phi(u - t g) <= phi(u) - c1 t |g|^2 and phi(u - t g) < phi(u)]:
 *       t <- shrink * t                                                  (at most maxHalvings times)
 *
 * The sufficient-decrease (Armijo) condition with c1 > 0 means an accepted step never raises phi, so
 * unlike fixed-step descent this cannot diverge: a step above the stability limit 2 / lambda_max is
 * simply halved until it is below it. Growing the trial from the last accepted step lets t recover
 * after a short step and keeps the number of trials per iteration near 2 on smooth problems.
 *
 * Trials cost one simulation each (phi only, counted in `objectiveEvaluations`); the accepted point
 * costs one value+gradient evaluation (counted in `evaluations`). When no trial within maxHalvings
 * lowers phi (round-off near a minimum, a kink, or a gradient that is wrong), the run stops with a
 * stopDetail saying the line search stalled and keeps the current iterate: 'converged' or 'stalled'
 * as the base class decides (optimizer.ts, stallEvidence.ts).
 */
import type { Problem } from '../problem.ts';
import type { StopCriteria } from './optimizer.ts';
import { Optimizer } from './optimizer.ts';

export interface LineSearchOptions {
  /** First trial step t_0 (the scenario's stepSize), > 0. */
  initialStep: number;
  /** Factor from the last accepted step to the next iteration's first trial, >= 1. Default 2. */
  growth?: number;
  /** Factor applied to a rejected trial step, in (0, 1). Default 0.5. */
  shrink?: number;
  /** Armijo sufficient-decrease constant c1, in (0, 1). Default 1e-4. */
  sufficientDecrease?: number;
  /** Most step reductions in one iteration before it counts as stalled. Default 60 (0.5^60 ≈ 1e-18). */
  maxHalvings?: number;
  /** Largest trial step. Default Infinity. */
  maxStep?: number;
}

export const LINE_SEARCH_DEFAULTS = {
  growth: 2,
  shrink: 0.5,
  sufficientDecrease: 1e-4,
  maxHalvings: 60,
  maxStep: Infinity,
} as const;

export class LineSearchDescent extends Optimizer {
  readonly method = 'gd-line-search';
  readonly initialStep: number;
  readonly growth: number;
  readonly shrink: number;
  readonly sufficientDecrease: number;
  readonly maxHalvings: number;
  readonly maxStep: number;
  /** The step t accepted in the last iteration (0 before the first). */
  lastStep = 0;
  /** Trial steps rejected in the last iteration. */
  lastHalvings = 0;
  /** Objective-only evaluations (one simulation each) made by the line search so far. */
  objectiveEvaluations = 0;
  /** The accepted trial point u - t g, found by `step()` before the base class calls `update()`. */
  private readonly trial: Float64Array;

  constructor(
    problem: Problem,
    u0: Float64Array,
    options: LineSearchOptions,
    criteria: Partial<StopCriteria> = {},
  ) {
    super(problem, u0, criteria);
    const o = { ...LINE_SEARCH_DEFAULTS, ...options };
    if (!(o.initialStep > 0)) throw new RangeError(`initialStep must be > 0, got ${o.initialStep}`);
    if (!(o.growth >= 1)) throw new RangeError(`growth must be >= 1, got ${o.growth}`);
    if (!(o.shrink > 0 && o.shrink < 1)) throw new RangeError(`shrink must be in (0, 1), got ${o.shrink}`);
    if (!(o.sufficientDecrease > 0 && o.sufficientDecrease < 1))
      throw new RangeError(`sufficientDecrease must be in (0, 1), got ${o.sufficientDecrease}`);
    this.initialStep = o.initialStep;
    this.growth = o.growth;
    this.shrink = o.shrink;
    this.sufficientDecrease = o.sufficientDecrease;
    this.maxHalvings = Math.max(0, Math.floor(o.maxHalvings));
    this.maxStep = o.maxStep;
    this.trial = new Float64Array(problem.nu);
  }

  protected override resetMethodState(): void {
    this.lastStep = 0;
    this.lastHalvings = 0;
  }

  /** A retarget keeps the last accepted step (the next search starts from growth times it). */
  protected override retargetMethodState(): void {
    this.lastHalvings = 0;
  }

  /** Searches from the current iterate; null when `trial` holds an accepted point, else why it stalled. */
  protected override prepareStep(): string | null {
    if (this.search()) return null;
    return (
      `the line search stalled (no step down to ` +
      `${this.lastStep.toPrecision(3)} lowered the objective ${this.objective.toPrecision(6)})`
    );
  }

  /** Backtracking from the trial step; true when `trial` holds an accepted point. Allocation-free. */
  private search(): boolean {
    const { u, gradient, trial } = this;
    const phi0 = this.objective;
    let gg = 0;
    for (let j = 0; j < gradient.length; j++) gg += gradient[j]! * gradient[j]!;
    let t = this.lastStep > 0 ? Math.min(this.growth * this.lastStep, this.maxStep) : this.initialStep;
    for (let h = 0; h <= this.maxHalvings; h++) {
      for (let j = 0; j < u.length; j++) trial[j] = u[j]! - t * gradient[j]!;
      const phi = this.problem.value(trial);
      this.objectiveEvaluations++;
      // Armijo: phi(u - t g) <= phi(u) - c1 t |g|^2, and a strict decrease (near round-off c1 t |g|^2
      // vanishes next to phi, and a step that changes nothing must not count as progress). NaN fails
      // both tests, so a non-finite trial shrinks the step too.
      if (phi <= phi0 - this.sufficientDecrease * t * gg && phi < phi0) {
        this.lastStep = t;
        this.lastHalvings = h;
        return true;
      }
      if (h < this.maxHalvings) t *= this.shrink;
    }
    this.lastStep = t;
    this.lastHalvings = this.maxHalvings;
    return false;
  }

  /** u <- the accepted trial point; the gradient there costs one value+gradient evaluation. */
  protected update(): number {
    this.u.set(this.trial);
    return this.evaluate();
  }
}
