/**
 * Gauss-Newton / Levenberg-Marquardt for the least-squares objective phi = |r(u)|^2 (objective.ts).
 * Linearizing the residuals, r(u + du) ≈ r + J du with J = dr/du, gives the model
 * |r + J du|^2 + mu |du|^2, minimized by
 *
 *   (J^T J + mu I) du = -J^T r,        J^T r = dphi/du / 2 (the gradient is 2 J^T r),
 *
 * which is solved matrix-free by conjugate gradients: each CG iteration applies J^T J p + mu p with
 * one tangent pass J p and one adjoint pass J^T (J p) (leastSquares.ts), two O(N) passes whatever the
 * number of controls, so it serves per-step forces (nu = 2N + 2, N up to 1e5). CG runs at most
 * min(nu, maxCgIterations) iterations and stops when |residual| <= cgTolerance |J^T r|; started from
 * du = 0 on a singular J^T J (more controls than residuals, mu = 0) it gives the minimum-norm step.
 *
 * Damping (Levenberg, D = I, since diag(J^T J) would cost nu products): mu starts at 0, pure
 * Gauss-Newton. The step is tried: if phi(u + du) < phi(u) it is accepted and mu <- mu / 3 (set to 0
 * once below dampingFloor times the curvature scale); otherwise it is rejected, mu is raised
 * (from 0 to initialDamping times the curvature scale rho = |J g|^2 / |g|^2, else times 4) and the
 * step re-solved, within the same iteration, at most maxRejections times. Large mu turns the step
 * into a short gradient step, so a decrease is found unless u is stationary up to round-off; if none
 * is, the run stops with a stopDetail saying it stalled: 'converged' or 'stalled' as the base class
 * decides (optimizer.ts, stallEvidence.ts).
 *
 * The lecture's example is linear with J = 9 I: one CG iteration solves 81 du = -9 r exactly, so the
 * first step lands on the target (phi ~ 1e-29) and the run converges in one iteration.
 */
import type { Problem } from '../problem.ts';
import type { StopCriteria } from './optimizer.ts';
import { Optimizer } from './optimizer.ts';

export interface GaussNewtonOptions {
  /** Most CG iterations per solve (also capped at nu). Default 100. */
  maxCgIterations?: number;
  /**
   * Most model steps one solve may spend (each CG iteration costs a J v and a J^T w pass, 2N steps);
   * caps the CG iterations at large N (never below 5). Truncated CG from 0 still gives a descent
   * direction (an inexact Gauss-Newton step), and it keeps one iteration near a tenth of a second at
   * N = 100,000 so the worker stays responsive. Default 4e6.
   */
  maxCgSteps?: number;
  /** CG stops when |(J^T J + mu I) du + J^T r| <= cgTolerance |J^T r|. Default 1e-12. */
  cgTolerance?: number;
  /** mu when damping first turns on, relative to the curvature scale rho. Default 1e-3. */
  initialDamping?: number;
  /** Factor raising mu after a rejected step. Default 4. */
  dampingIncrease?: number;
  /** Factor lowering mu after an accepted step. Default 3. */
  dampingDecrease?: number;
  /** mu below dampingFloor * rho becomes 0 (pure Gauss-Newton again). Default 1e-9. */
  dampingFloor?: number;
  /** Most rejected steps in one iteration before it counts as stalled. Default 30 (4^30 ≈ 1e18). */
  maxRejections?: number;
}

export const GAUSS_NEWTON_DEFAULTS: Required<GaussNewtonOptions> = {
  maxCgIterations: 100,
  maxCgSteps: 4e6,
  cgTolerance: 1e-12,
  initialDamping: 1e-3,
  dampingIncrease: 4,
  dampingDecrease: 3,
  dampingFloor: 1e-9,
  maxRejections: 30,
};

export class GaussNewton extends Optimizer {
  readonly method = 'gauss-newton';
  readonly options: Readonly<Required<GaussNewtonOptions>>;
  /** The damping mu (0 = pure Gauss-Newton). */
  damping = 0;
  /** Curvature scale rho = |J g|^2 / |g|^2 from the last solve (units of J^T J). */
  curvatureScale = 0;
  /** CG iterations of the last iteration's solves, and in total. */
  lastCgIterations = 0;
  cgIterations = 0;
  /** Steps rejected in the last iteration. */
  lastRejections = 0;
  /** Objective-only evaluations of trial points (one simulation each). */
  objectiveEvaluations = 0;
  /** Products J v and J^T w so far (one O(N) pass each). */
  jacobianProducts = 0;

  // Buffers, allocated once: step du, CG residual s, direction p, A p (nu each), J p (m), trial point.
  private readonly du: Float64Array;
  private readonly cgResidual: Float64Array;
  private readonly direction: Float64Array;
  private readonly product: Float64Array;
  private readonly jp: Float64Array;
  private readonly trial: Float64Array;
  private readonly maxCg: number;

  constructor(
    problem: Problem,
    u0: Float64Array,
    options: GaussNewtonOptions = {},
    criteria: Partial<StopCriteria> = {},
  ) {
    super(problem, u0, criteria);
    const o = { ...GAUSS_NEWTON_DEFAULTS, ...options };
    if (!(o.dampingIncrease > 1))
      throw new RangeError(`dampingIncrease must be > 1, got ${o.dampingIncrease}`);
    if (!(o.dampingDecrease > 1))
      throw new RangeError(`dampingDecrease must be > 1, got ${o.dampingDecrease}`);
    if (!(o.initialDamping > 0)) throw new RangeError(`initialDamping must be > 0, got ${o.initialDamping}`);
    this.options = o;
    const nu = problem.nu;
    this.du = new Float64Array(nu);
    this.cgResidual = new Float64Array(nu);
    this.direction = new Float64Array(nu);
    this.product = new Float64Array(nu);
    this.jp = new Float64Array(problem.residualCount);
    this.trial = new Float64Array(nu);
    const byWork = Math.max(5, Math.floor(o.maxCgSteps / (2 * Math.max(1, problem.steps))));
    this.maxCg = Math.max(1, Math.min(nu, Math.floor(o.maxCgIterations), byWork));
  }

  protected override resetMethodState(): void {
    this.damping = 0;
    this.curvatureScale = 0;
    this.lastCgIterations = 0;
    this.lastRejections = 0;
  }

  /** A retarget keeps the damping mu and the curvature scale (J does not depend on the targets). */
  protected override retargetMethodState(): void {
    this.lastCgIterations = 0;
    this.lastRejections = 0;
  }

  /** Searches from the current iterate; null when `trial` holds an accepted point, else why it stalled. */
  protected override prepareStep(): string | null {
    if (this.search()) return null;
    return (
      `Gauss-Newton stalled (${this.lastRejections} damped ` +
      `steps, up to mu = ${this.damping.toPrecision(3)}, none lowered the objective ` +
      `${this.objective.toPrecision(6)})`
    );
  }

  /** Solve, try, and re-damp until phi falls; true when `trial` holds the accepted point. */
  private search(): boolean {
    const { u, du, trial } = this;
    const o = this.options;
    const phi0 = this.objective;
    this.problem.value(u); // J products need u's trajectory in the problem (cheap next to CG)
    this.objectiveEvaluations++;
    this.lastCgIterations = 0;
    for (let rejections = 0; ; rejections++) {
      this.lastRejections = rejections;
      this.solve(this.damping);
      for (let j = 0; j < u.length; j++) trial[j] = u[j]! + du[j]!;
      const phi = this.problem.value(trial);
      this.objectiveEvaluations++;
      if (phi < phi0) {
        // Accepted: trust the linear model more next time.
        this.damping /= o.dampingDecrease;
        if (this.damping < o.dampingFloor * this.curvatureScale) this.damping = 0;
        return true;
      }
      if (rejections >= o.maxRejections) return false;
      // Rejected (or not finite): damp more, which shortens the step and turns it towards -g.
      this.damping =
        this.damping === 0
          ? o.initialDamping * (this.curvatureScale > 0 ? this.curvatureScale : 1)
          : this.damping * o.dampingIncrease;
      this.problem.value(u); // back to u's trajectory for the next solve
      this.objectiveEvaluations++;
    }
  }

  /**
   * du <- CG solution of (J^T J + mu I) du = b, b = -J^T r = -g / 2, from du = 0, at the trajectory
   * in the problem (u's). Also sets curvatureScale from the first CG product. Allocation-free.
   */
  private solve(mu: number): void {
    const { du, cgResidual: s, direction: p, product: ap, jp, gradient } = this;
    const problem = this.problem;
    const n = du.length;
    let ss = 0;
    for (let j = 0; j < n; j++) {
      const b = -0.5 * gradient[j]!;
      du[j] = 0;
      s[j] = b;
      p[j] = b;
      ss += b * b;
    }
    const stop = this.options.cgTolerance * this.options.cgTolerance * ss; // on |s|^2
    for (let it = 0; it < this.maxCg && ss > stop; it++) {
      problem.residualJvp(p, jp);
      problem.residualVjp(jp, ap);
      this.jacobianProducts += 2;
      this.lastCgIterations++;
      this.cgIterations++;
      let pp = 0;
      let pap = 0;
      for (let j = 0; j < n; j++) {
        ap[j]! += mu * p[j]!;
        pp += p[j]! * p[j]!;
        pap += p[j]! * ap[j]!;
      }
      // p_0 = -g/2, so the first Rayleigh quotient is |J g|^2 / |g|^2: the curvature along -g.
      if (it === 0) this.curvatureScale = pp > 0 ? pap / pp - mu : 0;
      if (!(pap > 0) || !Number.isFinite(pap)) break; // no curvature left along p (or overflow)
      const alpha = ss / pap;
      let ssNext = 0;
      for (let j = 0; j < n; j++) {
        du[j]! += alpha * p[j]!;
        const sj = s[j]! - alpha * ap[j]!;
        s[j] = sj;
        ssNext += sj * sj;
      }
      const beta = ssNext / ss;
      ss = ssNext;
      for (let j = 0; j < n; j++) p[j] = s[j]! + beta * p[j]!;
    }
  }

  /** u <- the accepted trial point; the gradient there costs one value+gradient evaluation. */
  protected update(): number {
    this.u.set(this.trial);
    return this.evaluate();
  }
}
