/**
 * Evidence that a stop is a compromise, not a stall. A run that stops with phi clearly above zero is
 * a compromise only at a stationary point with a nonzero residual: phi = |r|^2, and at such a point
 * r is orthogonal to every direction the controls can move it in (J^T r = 0, the normal equations
 * of Gauss-Newton), so the linearized residuals r + J du cannot do better than |r|^2. Away from one
 * (a line search stalled at a kink, or in a well narrower than its smallest step) the linear model
 * still reaches far below phi, and the stop is a stall: nothing says the keyframes cannot be met.
 *
 * Two tests, either of which is evidence. The first is the cosine between r and the range of J
 * (MINPACK's gtol): small when J^T r is small next to |J| |r|. The second solves the Gauss-Newton normal equations J^T J du = -J^T r matrix-free by conjugate
 * gradients from du = 0 (each iteration one tangent pass J p and one adjoint pass J^T (J p),
 * leastSquares.ts) and reads the model's lowest objective |r + J du|^2. CG lowers the model at every
 * iteration; when it has converged, the stop is a compromise if the model stays above
 * (1 - COMPROMISE_REACH) phi. At its work bound it is no evidence either way, and the stop is called a
 * stall, never a compromise (the model value found is then an upper bound on the model's minimum).
 */
import type { Problem } from '../problem.ts';

/**
 * The largest fraction of phi the linearized residuals may still remove for the stop to count as a
 * compromise: 10 %. At a stationary point the fraction is 0 up to round-off; a stall at a kink gives
 * about 1 (the bounce's two-bounces preset under L-BFGS: the model reaches 6e-31 from 0.075); the
 * egg-into-a-cup optimum, where contacts bend phi near the effort/miss balance, gives 1.6 %.
 */
export const COMPROMISE_REACH = 0.1;

/**
 * The cosine |J^T r| / (|J| |r|) at or below which the point counts as stationary with a nonzero
 * residual whatever the model says: 1e-4. The model's own minimum is no evidence where J is nearly
 * singular, as at the edge of the reachable set (the drag preset's unreachable target: cosine 1e-8,
 * yet a huge step along J's tiny singular direction takes the linear model to 2e-11); a stall at a
 * kink keeps a cosine of order 1e-2 (two bounces under L-BFGS: 0.035).
 */
export const STATIONARY_COSINE = 1e-4;

/** CG on J^T J stops at |J^T J du + J^T r| <= CG_TOLERANCE |J^T r| (converged). */
const CG_TOLERANCE = 1e-6;
/** Most CG iterations of one test, and most model steps (2N per iteration) it may spend. */
const MAX_CG_ITERATIONS = 100;
const MAX_CG_STEPS = 4e6;

export interface StallEvidence {
  /** The linearized model's lowest objective |r + J du|^2 found (an upper bound on its minimum). */
  linearizedObjective: number;
  /** True when CG converged on the normal equations (the bound is the model's minimum). */
  solved: boolean;
  /**
   * |J^T r| / (|J| |r|), the cosine between r and the directions the controls move it in (MINPACK's
   * gtol test), with |J| estimated from below, so never below the true cosine: 0 at a stationary point.
   */
  cosine: number;
  /**
   * True when the stop is a compromise: the cosine is at most STATIONARY_COSINE, or CG solved the
   * normal equations and the model stays above (1 - COMPROMISE_REACH) phi.
   */
  compromise: boolean;
}

/** Scratch buffers of the test, allocated on a problem's first test and reused (one set per optimizer). */
export class StallTest {
  private readonly r: Float64Array;
  private readonly jp: Float64Array;
  private readonly du: Float64Array;
  private readonly s: Float64Array;
  private readonly p: Float64Array;
  private readonly ap: Float64Array;

  constructor(problem: Problem) {
    const nu = problem.nu;
    this.r = new Float64Array(problem.residualCount);
    this.jp = new Float64Array(problem.residualCount);
    this.du = new Float64Array(nu);
    this.s = new Float64Array(nu);
    this.p = new Float64Array(nu);
    this.ap = new Float64Array(nu);
  }

  /**
   * The evidence at u (leaves u's trajectory in the problem). Allocation-free. The model's objective
   * at the CG iterate du follows each step: |r + J du|^2 falls by alpha (s.s) for the residual s
   * before the step (alpha = s.s / p.Ap); the value reported is measured at the end.
   */
  evaluate(problem: Problem, u: Float64Array): StallEvidence {
    const { r, jp, du, s, p, ap } = this;
    problem.residuals(u, r);
    let phi = 0;
    for (let i = 0; i < r.length; i++) phi += r[i]! * r[i]!;
    problem.residualVjp(r, s); // J^T r
    const n = du.length;
    let ss = 0;
    for (let j = 0; j < n; j++) {
      const b = -s[j]!;
      s[j] = b;
      p[j] = b;
      du[j] = 0;
      ss += b * b;
    }
    const stop = CG_TOLERANCE * CG_TOLERANCE * ss;
    const byWork = Math.max(5, Math.floor(MAX_CG_STEPS / (2 * Math.max(1, problem.steps))));
    const most = Math.min(n, MAX_CG_ITERATIONS, byWork);
    const floor = (1 - COMPROMISE_REACH) * phi;
    let model = phi;
    const gradient = Math.sqrt(ss); // |J^T r|
    let curvature = 0; // the largest Rayleigh quotient p.Ap / p.p seen: a lower bound on |J|^2
    let solved = !(ss > stop) || ss === 0;
    for (let it = 0; it < most && !solved; it++) {
      problem.residualJvp(p, jp);
      problem.residualVjp(jp, ap);
      let pap = 0;
      let pp = 0;
      for (let j = 0; j < n; j++) {
        pap += p[j]! * ap[j]!;
        pp += p[j]! * p[j]!;
      }
      if (pap > curvature * pp) curvature = pap / pp;
      if (!(pap > 0)) {
        // No curvature along p: J p = 0, so the model is flat there and cannot fall any further.
        solved = true;
        break;
      }
      const alpha = ss / pap;
      model -= alpha * ss;
      let next = 0;
      for (let j = 0; j < n; j++) {
        du[j]! += alpha * p[j]!;
        s[j]! -= alpha * ap[j]!;
        next += s[j]! * s[j]!;
      }
      const beta = next / ss;
      ss = next;
      for (let j = 0; j < n; j++) p[j] = s[j]! + beta * p[j]!;
      if (!(ss > stop) || it + 1 === n) solved = true;
    }
    // The tracked value loses digits to cancellation near zero: measure |r + J du|^2 once (one pass).
    problem.residualJvp(du, jp);
    let linearizedObjective = 0;
    for (let i = 0; i < r.length; i++) linearizedObjective += (r[i]! + jp[i]!) ** 2;
    if (!Number.isFinite(linearizedObjective)) linearizedObjective = Math.max(0, model);
    // |J^T r| / (|J| |r|) with |J| from below: never smaller than the true cosine.
    const cosine = phi > 0 && curvature > 0 ? gradient / Math.sqrt(curvature * phi) : gradient > 0 ? 1 : 0;
    return {
      linearizedObjective,
      solved,
      cosine,
      compromise: cosine <= STATIONARY_COSINE || (solved && linearizedObjective >= floor),
    };
  }
}
