/**
 * L-BFGS: a quasi-Newton method that builds an approximation of the inverse Hessian from the last m
 * steps s_k = u_{k+1} - u_k and gradient changes y_k = g_{k+1} - g_k, without ever forming a matrix
 * (Nocedal & Wright, Numerical Optimization, 2nd ed., alg. 7.4 and 7.5). Plain gradient descent on a
 * rope (thousands of controls, springs that make the curvature differ by orders of magnitude between
 * directions) needs a step below 2 / lambda_max and then crawls along the flat directions; L-BFGS
 * learns the curvature along the directions it has walked and rescales them.
 *
 * Direction, by the two-loop recursion (alg. 7.4), d = -H g with H the BFGS matrix built from
 * H_0 = gamma I, gamma = s^T y / y^T y of the newest pair, updated with each stored pair oldest first:
 *   q = g;  for k = newest..oldest: a_k = rho_k s_k^T q, q -= a_k y_k        (rho_k = 1 / y_k^T s_k)
 *   r = gamma q;  for k = oldest..newest: b = rho_k y_k^T r, r += (a_k - b) s_k;   d = -r.
 * Cost 4 m nu multiply-adds, no allocation (the pairs live in two m x nu ring buffers).
 *
 * Step length, by a line search satisfying the strong Wolfe conditions (alg. 3.5 with zoom, alg. 3.6)
 * on f(t) = phi(u + t d), f'(t) = g(u + t d)^T d:
 *   sufficient decrease  f(t) <= f(0) + c1 t f'(0)         (c1 = 1e-4)
 *   curvature            |f'(t)| <= c2 |f'(0)|              (c2 = 0.9, the usual quasi-Newton value)
 * The curvature condition guarantees y^T s = t (f'(t) - f'(0)) > 0, so every accepted pair keeps H
 * positive definite and the next direction is a descent direction. Trial steps inside a bracket come
 * from the cubic interpolating f and f' at both ends (N&W eq. 3.59), safeguarded to the middle 80 %
 * of the bracket (bisection when the cubic has no minimizer there or a value is not finite). The
 * first trial is t = 1 (the quasi-Newton step, accepted near a minimum: superlinear convergence);
 * with no pairs yet (the first iteration, after a restart) the direction is -g and the first trial is
 * the scenario's step size, as for gd-line-search, unless it is off the scale t* = 2 phi / |g|^2 by
 * more than a factor FIRST_TRIAL_RANGE: then t* (the minimizer of the parabola through phi with
 * slope -|g|^2 and minimum 0), as L-BFGS-B scales its first trial by 1 / |g|.
 *
 * On the lecture (phi quadratic with Hessian 2·81 I) the first search interpolates the exact minimizer
 * along -g; the pair it leaves gives gamma = 1/162, H = Hessian^-1, and the next step is exact.
 *
 * Every trial costs one value + gradient evaluation (counted in `evaluations`): f'(t) is needed for
 * the curvature condition and makes the cubic interpolation exact on quadratics. The accepted trial's
 * gradient is kept, so the update itself costs nothing more. When no step satisfying the conditions is
 * found within maxEvaluations, the search falls back to the best trial that lowered phi; with none, the
 * memory is dropped and steepest descent tried once (where both directions' predicted gains are below
 * phi's round-off the search is a short probe instead, see prepareStep); if that fails too the run
 * stops as 'converged',
 * keeping the current iterate, and says why: a stationary point up to round-off when the gradient's
 * predicted decrease over the smallest trial is below phi's round-off, else that phi is not smooth
 * there (a kink or a well narrower than the smallest trial step, where a smooth model would go on).
 */
import type { Problem } from '../problem.ts';
import type { StopCriteria } from './optimizer.ts';
import { Optimizer } from './optimizer.ts';

/**
 * The relative round-off taken for phi when the line search stalls: 1e-10, far above one ulp
 * (2.2e-16) times the steps summed (N <= 10^5), so "round-off" is claimed only when the gradient's
 * predicted decrease is truly below what the sums can resolve.
 */
export const LBFGS_ROUND_OFF = 1e-10;

/**
 * How far the scenario's first trial step may be from the scale t* = 2 phi / |g|^2 before t* is
 * tried instead: a factor 1000 either way. Extrapolation grows a trial at most tenfold per
 * evaluation, so a step 1000 times too small costs three or more evaluations before it brackets
 * anything (the rope's hang: 0.01 against t* = 2660, six evaluations); one 1000 times too large
 * lands where phi is not the parabola any more.
 */
export const FIRST_TRIAL_RANGE = 1000;

/**
 * Trials a line search may make when both models predict a gain below phi's round-off (see
 * Lbfgs.prepareStep): a prediction that small is not yet evidence, since a stiff problem's
 * quasi-Newton steps can promise little and still gain it, but where phi is at round-off a full
 * search would spend its 30 trials, and the steepest-descent retry's, comparing last digits.
 */
export const ROUND_OFF_PROBE = 2;

/**
 * A kink along the search direction: two trials where phi rose (beyond round-off), the smaller step
 * at most 1/KINK_SHRINK of the larger, whose rise per unit step (f(t) - f(0)) / t is still at least
 * half the larger's, and the slope at the smaller one within half of that rate (phi straight and
 * rising on [0+, t]). For a smooth phi that rate tends to the slope f'(0) < 0 as t shrinks:
 * (f(t) - f(0)) / t = f'(0) + (f''/2) t + ..., so a rise at t_a, f'(0) + (f''/2) t_a > 0, has shrunk
 * to 0.99 f'(0) + 0.01 of itself at t_a / 100, below zero. Where the slope jumps at t = 0+ (a contact
 * that appears, a bounce that moves to another step) the rate tends to the jumped slope, positive, and
 * no smaller step will lower phi, so the search ends there instead of shrinking the step to round-off.
 */
export const KINK_SHRINK = 100;

/** What the line search needs of an objective: phi(u), with dphi/du written into `gradient`. */
export interface SmoothObjective {
  valueAndGradient(u: Float64Array, gradient: Float64Array): number;
}

export interface LbfgsOptions {
  /**
   * First trial step when no curvature pairs are stored (the scenario's stepSize), > 0; replaced by
   * t* = 2 phi / |g|^2 when it is off that scale by more than FIRST_TRIAL_RANGE (see Lbfgs).
   */
  initialStep: number;
  /** Pairs kept, m >= 1. Default 8. */
  memory?: number;
  /** Sufficient-decrease constant c1, in (0, c2). Default 1e-4. */
  sufficientDecrease?: number;
  /** Curvature constant c2, in (c1, 1). Default 0.9. */
  curvature?: number;
  /** Most value + gradient evaluations in one line search. Default 30. */
  maxEvaluations?: number;
}

export const LBFGS_DEFAULTS = {
  memory: 8,
  sufficientDecrease: 1e-4,
  curvature: 0.9,
  maxEvaluations: 30,
} as const;

/** One line search's numbers, for the readout and the tests (which assert the Wolfe conditions). */
export interface LineSearchRecord {
  /** f(0) = phi(u_k) and f'(0) = g_k^T d (< 0). */
  phi0: number;
  slope0: number;
  /** The accepted step t and f(t), f'(t) there. */
  step: number;
  phi: number;
  slope: number;
  /** Evaluations this search made. */
  evaluations: number;
  /** True when t satisfies both strong Wolfe conditions (false: the best-decrease fallback). */
  wolfe: boolean;
  /**
   * The smallest trial step t whose first-order decrease c1 t |f'(0)| is above phi's round-off
   * (LBFGS_ROUND_OFF |f(0)|), 0 when no trial was that large: below it a failed trial says nothing.
   */
  smallestResolvedStep: number;
  /** The trial step where a kink at t = 0+ was recognised (see KINK_SHRINK), 0 when none was. */
  kinkStep: number;
}

/**
 * A strong Wolfe line search (N&W alg. 3.5 / 3.6) with its buffers, allocated once for n unknowns.
 * `search` leaves the accepted point in `point`, its gradient in `pointGradient`, and the numbers in
 * `record`.
 */
export class StrongWolfeSearch {
  readonly point: Float64Array;
  readonly pointGradient: Float64Array;
  readonly record: LineSearchRecord = {
    phi0: 0,
    slope0: 0,
    step: 0,
    phi: 0,
    slope: 0,
    evaluations: 0,
    wolfe: false,
    smallestResolvedStep: 0,
    kinkStep: 0,
  };
  /** Total evaluations made by every search. */
  evaluations = 0;
  /** Sufficient-decrease constant c1 (Armijo). */
  readonly c1: number;
  private readonly c2: number;
  private readonly maxEvaluations: number;
  /** This search's budget: maxEvaluations, or a probe's smaller one (see `search`). */
  private budget = 0;
  /** The trials of this search where phi rose beyond round-off: their steps and rises per unit step. */
  private readonly roseSteps: Float64Array;
  private readonly roseExcessRates: Float64Array;
  private roseCount = 0;
  // The current search (fields rather than locals so `try_` can update them without allocating).
  private f!: SmoothObjective;
  private u!: Float64Array;
  private d!: Float64Array;
  private phi0 = 0;
  private slope0 = 0;
  private count = 0;
  /** The lowest trial that satisfied sufficient decrease (the fallback), and its values. */
  private bestStep = 0;
  private bestPhi = Infinity;
  /** Values at the last trial. */
  private lastPhi = 0;
  private lastSlope = 0;
  private lastStep = 0;

  constructor(
    n: number,
    c1: number = LBFGS_DEFAULTS.sufficientDecrease,
    c2: number = LBFGS_DEFAULTS.curvature,
    maxEvaluations: number = LBFGS_DEFAULTS.maxEvaluations,
  ) {
    if (!(c1 > 0 && c1 < c2 && c2 < 1))
      throw new RangeError(`need 0 < c1 < c2 < 1, got c1 = ${c1}, c2 = ${c2}`);
    if (!(maxEvaluations >= 2)) throw new RangeError(`maxEvaluations must be >= 2, got ${maxEvaluations}`);
    this.point = new Float64Array(n);
    this.pointGradient = new Float64Array(n);
    this.c1 = c1;
    this.c2 = c2;
    this.maxEvaluations = Math.floor(maxEvaluations);
    this.roseSteps = new Float64Array(this.maxEvaluations + 1);
    this.roseExcessRates = new Float64Array(this.maxEvaluations + 1);
  }

  /**
   * Searches along d from u (phi0 = phi(u), slope0 = g(u)^T d < 0) starting with the trial t1 > 0,
   * with at most `budget` evaluations (maxEvaluations unless smaller, at least 1).
   * Returns true when `point` holds an accepted point (strong Wolfe, or else the best trial below
   * phi0), false when no trial lowered phi.
   */
  search(
    f: SmoothObjective,
    u: Float64Array,
    d: Float64Array,
    phi0: number,
    slope0: number,
    t1: number,
    budget: number = this.maxEvaluations,
  ): boolean {
    this.budget = Math.max(1, Math.min(this.maxEvaluations, Math.floor(budget)));
    this.f = f;
    this.u = u;
    this.d = d;
    this.phi0 = phi0;
    this.slope0 = slope0;
    this.count = 0;
    this.bestStep = 0;
    this.bestPhi = Infinity;
    const r = this.record;
    r.phi0 = phi0;
    r.slope0 = slope0;
    r.wolfe = false;
    r.smallestResolvedStep = 0;
    r.kinkStep = 0;
    this.roseCount = 0;
    if (!(slope0 < 0) || !(t1 > 0)) return this.finish();
    // Alg. 3.5: widen [tPrev, t] until it brackets a Wolfe point or t is one.
    let tPrev = 0,
      phiPrev = phi0,
      slopePrev = slope0;
    let t = t1;
    for (;;) {
      this.try_(t);
      if (r.kinkStep > 0) return this.finish();
      const phi = this.lastPhi,
        slope = this.lastSlope;
      if (!(phi <= phi0 + this.c1 * t * slope0) || (this.count > 1 && phi >= phiPrev))
        return this.zoom(tPrev, phiPrev, slopePrev, t, phi, slope);
      if (Math.abs(slope) <= -this.c2 * slope0) return this.accept();
      if (slope >= 0) return this.zoom(t, phi, slope, tPrev, phiPrev, slopePrev);
      if (this.count >= this.budget) return this.finish();
      // Still going down steeply: extrapolate, by the cubic's minimizer when it lies beyond t
      // (clamped to [2t, 10t]), else 4t.
      const c = cubicMinimizer(tPrev, phiPrev, slopePrev, t, phi, slope);
      const next = Number.isFinite(c) && c > t ? Math.min(Math.max(c, 2 * t), 10 * t) : 4 * t;
      tPrev = t;
      phiPrev = phi;
      slopePrev = slope;
      t = next;
    }
  }

  /**
   * Alg. 3.6: lo satisfies sufficient decrease and has the lowest phi seen in the bracket; the bracket
   * [lo, hi] (either order) contains a strong Wolfe point because slopeLo (hi - lo) < 0.
   */
  private zoom(
    lo: number,
    phiLo: number,
    slopeLo: number,
    hi: number,
    phiHi: number,
    slopeHi: number,
  ): boolean {
    while (this.count < this.budget) {
      const a = Math.min(lo, hi),
        b = Math.max(lo, hi),
        width = b - a;
      // Round-off: the bracket no longer separates representable steps.
      if (!(width > 1e-15 * b)) break;
      let t = cubicMinimizer(lo, phiLo, slopeLo, hi, phiHi, slopeHi);
      if (!(t >= a + 0.1 * width && t <= b - 0.1 * width)) {
        // Outside the safe middle (or not finite): clamp a finite cubic step, bisect otherwise.
        t = Number.isFinite(t) ? Math.min(Math.max(t, a + 0.1 * width), b - 0.1 * width) : a + 0.5 * width;
      }
      this.try_(t);
      if (this.record.kinkStep > 0) break;
      const phi = this.lastPhi,
        slope = this.lastSlope;
      if (!(phi <= this.phi0 + this.c1 * t * this.slope0) || phi >= phiLo) {
        hi = t;
        phiHi = phi;
        slopeHi = slope;
      } else {
        if (Math.abs(slope) <= -this.c2 * this.slope0) return this.accept();
        if (slope * (hi - lo) >= 0) {
          hi = lo;
          phiHi = phiLo;
          slopeHi = slopeLo;
        }
        lo = t;
        phiLo = phi;
        slopeLo = slope;
      }
    }
    return this.finish();
  }

  /** Evaluates the trial u + t d into point / pointGradient; phi and slope go to lastPhi / lastSlope. */
  private try_(t: number): void {
    const { u, d, point, pointGradient } = this;
    for (let j = 0; j < u.length; j++) point[j] = u[j]! + t * d[j]!;
    const phi = this.f.valueAndGradient(point, pointGradient);
    const slope = dotAt(pointGradient, 0, d, d.length);
    this.count++;
    this.evaluations++;
    this.lastStep = t;
    const r = this.record;
    if (
      this.c1 * t * -this.slope0 > LBFGS_ROUND_OFF * Math.abs(this.phi0) &&
      (r.smallestResolvedStep === 0 || t < r.smallestResolvedStep)
    )
      r.smallestResolvedStep = t;
    const roundOff = LBFGS_ROUND_OFF * Math.abs(this.phi0);
    if (Number.isFinite(phi) && phi - this.phi0 > roundOff && r.kinkStep === 0) {
      // phi rose: by as much per unit step as at a trial KINK_SHRINK times longer (KINK_SHRINK)?
      const rate = (phi - this.phi0) / t;
      // And phi is straight there, the slope at t its mean rise over [0, t]: a ramp from t = 0+, not
      // a smooth phi that oscillates on a scale below t (a stiff rope's).
      const straight = slope > 0 && Math.abs(slope - rate) <= 0.5 * rate;
      for (let k = 0; k < this.roseCount; k++)
        if (straight && this.roseSteps[k]! >= KINK_SHRINK * t && rate >= 0.5 * this.roseExcessRates[k]!)
          r.kinkStep = t;
      if (this.roseCount < this.roseSteps.length) {
        this.roseSteps[this.roseCount] = t;
        this.roseExcessRates[this.roseCount] = rate;
        this.roseCount++;
      }
    }
    this.lastPhi = Number.isFinite(phi) && Number.isFinite(slope) ? phi : NaN;
    this.lastSlope = Number.isFinite(slope) ? slope : NaN;
    if (phi < this.bestPhi && phi < this.phi0 && Number.isFinite(slope)) {
      this.bestPhi = phi;
      this.bestStep = t;
    }
  }

  /** The last trial satisfies both conditions: it is the result (already in point / pointGradient). */
  private accept(): boolean {
    const r = this.record;
    r.step = this.lastStep;
    r.phi = this.lastPhi;
    r.slope = this.lastSlope;
    r.evaluations = this.count;
    r.wolfe = true;
    return true;
  }

  /** Out of evaluations: fall back to the lowest trial below phi0 (re-evaluated), or report failure. */
  private finish(): boolean {
    const r = this.record;
    r.wolfe = false;
    if (this.bestStep > 0 && this.bestPhi < this.phi0) {
      if (this.lastStep !== this.bestStep) this.try_(this.bestStep);
      r.step = this.lastStep;
      r.phi = this.lastPhi;
      r.slope = this.lastSlope;
      r.evaluations = this.count;
      return this.lastPhi < this.phi0;
    }
    r.step = 0;
    r.phi = this.phi0;
    r.slope = this.slope0;
    r.evaluations = this.count;
    return false;
  }
}

/**
 * Minimizer of the cubic matching f and f' at a and b (N&W eq. 3.59), or NaN when the cubic has no
 * real minimizer (or a value is not finite). Symmetric in its two ends.
 */
export function cubicMinimizer(a: number, fa: number, da: number, b: number, fb: number, db: number): number {
  const d1 = da + db - (3 * (fa - fb)) / (a - b);
  const disc = d1 * d1 - da * db;
  if (!(disc >= 0)) return NaN;
  const d2 = Math.sign(b - a) * Math.sqrt(disc);
  const t = b - ((b - a) * (db + d2 - d1)) / (db - da + 2 * d2);
  return Number.isFinite(t) ? t : NaN;
}

/**
 * sum_j a[ao + j] b[j] for j < n, in four interleaved partial sums: one running sum waits for each
 * add to finish before the next (an FP add's latency), four keep the multiply-adds flowing, which
 * makes the two-loop recursion's 2 m dot products over 64,000 controls ~15 % faster here. Summed
 * ((s0 + s1) + (s2 + s3)) at the end; the order differs from a plain loop's only in round-off.
 */
export function dotAt(a: Float64Array, ao: number, b: Float64Array, n: number): number {
  let s0 = 0,
    s1 = 0,
    s2 = 0,
    s3 = 0;
  let j = 0;
  for (; j + 3 < n; j += 4) {
    s0 += a[ao + j]! * b[j]!;
    s1 += a[ao + j + 1]! * b[j + 1]!;
    s2 += a[ao + j + 2]! * b[j + 2]!;
    s3 += a[ao + j + 3]! * b[j + 3]!;
  }
  for (; j < n; j++) s0 += a[ao + j]! * b[j]!;
  return s0 + s1 + (s2 + s3);
}

/** The memory the compact product is specialised for (the default, LBFGS_DEFAULTS.memory). */
export const COMPACT_MEMORY = 8;

/**
 * out[k] = sum_j m[k n + j] q[qo + j] for the 8 vectors of an 8-slot buffer, in one pass over j: eight
 * independent running sums keep the multiply-adds flowing where eight separate dot products each wait
 * on their own sum (bench/core.bench.ts). Slots not yet filled hold zeros or
 * an old pair: the caller ignores their sums.
 */
function dots8(m: Float64Array, q: Float64Array, qo: number, n: number, out: Float64Array): void {
  const o1 = n,
    o2 = 2 * n,
    o3 = 3 * n,
    o4 = 4 * n,
    o5 = 5 * n,
    o6 = 6 * n,
    o7 = 7 * n;
  let a0 = 0,
    a1 = 0,
    a2 = 0,
    a3 = 0,
    a4 = 0,
    a5 = 0,
    a6 = 0,
    a7 = 0;
  for (let j = 0; j < n; j++) {
    const x = q[qo + j]!;
    a0 += m[j]! * x;
    a1 += m[o1 + j]! * x;
    a2 += m[o2 + j]! * x;
    a3 += m[o3 + j]! * x;
    a4 += m[o4 + j]! * x;
    a5 += m[o5 + j]! * x;
    a6 += m[o6 + j]! * x;
    a7 += m[o7 + j]! * x;
  }
  out[0] = a0;
  out[1] = a1;
  out[2] = a2;
  out[3] = a3;
  out[4] = a4;
  out[5] = a5;
  out[6] = a6;
  out[7] = a7;
}

/**
 * dots8 of m with two vectors at once, in one pass over m: outA[k] = m_k . a[ao ..], outB[k] = m_k . b.
 * The product after a new pair needs both S^T y_new (R's new column, deferred from push) and S^T q:
 * one pass loads each of the 8 x n entries once for two multiply-adds, where two passes load it twice,
 * and the passes are bound by those loads, not by the arithmetic (docs/performance.md has the figures).
 * Each sum runs over j in order, as in dots8: the same numbers bit for bit.
 */
function dots8Twice(
  m: Float64Array,
  a: Float64Array,
  ao: number,
  b: Float64Array,
  n: number,
  outA: Float64Array,
  outB: Float64Array,
): void {
  const o1 = n,
    o2 = 2 * n,
    o3 = 3 * n,
    o4 = 4 * n,
    o5 = 5 * n,
    o6 = 6 * n,
    o7 = 7 * n;
  let a0 = 0,
    a1 = 0,
    a2 = 0,
    a3 = 0,
    a4 = 0,
    a5 = 0,
    a6 = 0,
    a7 = 0;
  let b0 = 0,
    b1 = 0,
    b2 = 0,
    b3 = 0,
    b4 = 0,
    b5 = 0,
    b6 = 0,
    b7 = 0;
  for (let j = 0; j < n; j++) {
    const x = a[ao + j]!,
      z = b[j]!;
    const m0 = m[j]!,
      m1 = m[o1 + j]!,
      m2 = m[o2 + j]!,
      m3 = m[o3 + j]!;
    a0 += m0 * x;
    b0 += m0 * z;
    a1 += m1 * x;
    b1 += m1 * z;
    a2 += m2 * x;
    b2 += m2 * z;
    a3 += m3 * x;
    b3 += m3 * z;
    const m4 = m[o4 + j]!,
      m5 = m[o5 + j]!,
      m6 = m[o6 + j]!,
      m7 = m[o7 + j]!;
    a4 += m4 * x;
    b4 += m4 * z;
    a5 += m5 * x;
    b5 += m5 * z;
    a6 += m6 * x;
    b6 += m6 * z;
    a7 += m7 * x;
    b7 += m7 * z;
  }
  outA[0] = a0;
  outA[1] = a1;
  outA[2] = a2;
  outA[3] = a3;
  outA[4] = a4;
  outA[5] = a5;
  outA[6] = a6;
  outA[7] = a7;
  outB[0] = b0;
  outB[1] = b1;
  outB[2] = b2;
  outB[3] = b3;
  outB[4] = b4;
  outB[5] = b5;
  outB[6] = b6;
  outB[7] = b7;
}

/** out[j] += sum_k c[k] m[k n + j] over the 8 slots of an 8-slot buffer, in one pass (alias-safe for out). */
function combine8(m: Float64Array, c: Float64Array, n: number, out: Float64Array): void {
  const c0 = c[0]!,
    c1 = c[1]!,
    c2 = c[2]!,
    c3 = c[3]!,
    c4 = c[4]!,
    c5 = c[5]!,
    c6 = c[6]!,
    c7 = c[7]!;
  const o1 = n,
    o2 = 2 * n,
    o3 = 3 * n,
    o4 = 4 * n,
    o5 = 5 * n,
    o6 = 6 * n,
    o7 = 7 * n;
  for (let j = 0; j < n; j++) {
    // Two partial sums, so each j waits on four adds rather than eight.
    const a = c0 * m[j]! + c1 * m[o1 + j]! + (c2 * m[o2 + j]! + c3 * m[o3 + j]!);
    const b = c4 * m[o4 + j]! + c5 * m[o5 + j]! + (c6 * m[o6 + j]! + c7 * m[o7 + j]!);
    out[j]! += a + b;
  }
}

/**
 * The L-BFGS memory: up to m pairs (s, y) in ring buffers, and the product r = H q with H the L-BFGS
 * matrix of the stored pairs and H_0 = gamma I.
 *
 * With the default memory of 8 the product uses the compact representation (Byrd, Nocedal & Schnabel
 * 1994, thm. 2.2; N&W eq. 7.24 for B), which is the same matrix:
 *   H = gamma I + [S  gamma Y] [ R^-T (D + gamma Y^T Y) R^-1   -R^-T ] [ S^T       ]
 *                              [ -R^-1                          0    ] [ gamma Y^T ]
 * with S, Y the pairs as columns (oldest first), R the upper triangle of S^T Y (R_kl = s_k^T y_l,
 * k <= l) and D its diagonal. So, with a = S^T q, b = Y^T q, v = R^-1 a and
 * p = R^-T ((D + gamma Y^T Y) v - gamma b):   H q = gamma q + S p - gamma Y v.
 * Two passes over the pairs for the eight dot products each (dots8) and two for the sums (combine8),
 * against 4 m dependent passes for the two-loop recursion, which were the largest part of a drag
 * move's L-BFGS iteration on the rope's 64,000 controls (docs/performance.md). R and Y^T Y are kept up to
 * date with each new pair: its column (S^T y_new, Y^T y_new) needs one more pass over the pairs, which
 * push leaves to the next product, where it shares the pass of the product's own dot products
 * (dots8Twice; a second push first completes the column on its own). Other memories use the two-loop
 * recursion (alg. 7.4), which is also the reference the compact product is tested against.
 * Allocation-free after construction.
 */
export class LbfgsMemory {
  readonly capacity: number;
  readonly n: number;
  /** s_k at s[n slot ..], y_k at y[n slot ..]; slot = (first + k) mod capacity for the k-th oldest. */
  private readonly s: Float64Array;
  private readonly y: Float64Array;
  private readonly rho: Float64Array;
  private readonly alpha: Float64Array;
  /** y_k^T y_k of each stored pair (for H_0's scale gamma). */
  private readonly yy: Float64Array;
  /**
   * The compact form's small matrices, by slot (capacity x capacity, only with COMPACT_MEMORY):
   * sy[k capacity + l] = s_k^T y_l for pair k stored before (or as) pair l; yyMatrix the same for
   * y_k^T y_l (symmetric). And its scratch: per-slot sums and coefficients.
   */
  private readonly sy: Float64Array;
  private readonly yyMatrix: Float64Array;
  private readonly sums: Float64Array;
  private readonly sums2: Float64Array;
  private readonly coefficients: Float64Array;
  private readonly v: Float64Array;
  /** Whether the compact product is used (capacity COMPACT_MEMORY). */
  readonly compact: boolean;
  /** Pairs stored, and the slot of the oldest. */
  count = 0;
  private first = 0;
  /** The slot of the newest pair while its column of R and Y^T Y is not yet computed, else -1. */
  private pendingSlot = -1;
  /** That pair's own s^T y and y^T y, as push summed them. */
  private pendingYs = 0;
  private pendingYy = 0;
  /** Scratch: y_new's sums, per slot, while the pending column is completed with a product's. */
  private readonly columnSums: Float64Array;
  private readonly columnSums2: Float64Array;

  constructor(n: number, capacity: number) {
    if (!(capacity >= 1 && Number.isInteger(capacity)))
      throw new RangeError(`memory must be a whole number >= 1, got ${capacity}`);
    this.n = n;
    this.capacity = capacity;
    this.s = new Float64Array(n * capacity);
    this.y = new Float64Array(n * capacity);
    this.rho = new Float64Array(capacity);
    this.alpha = new Float64Array(capacity);
    this.yy = new Float64Array(capacity);
    this.compact = capacity === COMPACT_MEMORY;
    const small = this.compact ? capacity * capacity : 0;
    this.sy = new Float64Array(small);
    this.yyMatrix = new Float64Array(small);
    this.sums = new Float64Array(capacity);
    this.sums2 = new Float64Array(capacity);
    this.coefficients = new Float64Array(capacity);
    this.v = new Float64Array(capacity);
    this.columnSums = new Float64Array(capacity);
    this.columnSums2 = new Float64Array(capacity);
  }

  clear(): void {
    this.count = 0;
    this.first = 0;
    this.pendingSlot = -1;
  }

  /**
   * Stores the pair s = uNext - u, y = gNext - g, dropping the oldest when full. A pair with
   * y^T s <= 1e-12 |y| |s| is skipped (it would make H indefinite or blow up rho); returns false then.
   */
  push(u: Float64Array, uNext: Float64Array, g: Float64Array, gNext: Float64Array): boolean {
    const n = this.n;
    if (this.pendingSlot >= 0) {
      // Two pushes without a product between them: the earlier pair's column on its own.
      const o = n * this.pendingSlot;
      dots8(this.s, this.y, o, n, this.columnSums);
      dots8(this.y, this.y, o, n, this.columnSums2);
      this.writePendingColumn(this.columnSums, this.columnSums2);
    }
    const slot = this.count < this.capacity ? (this.first + this.count) % this.capacity : this.first;
    const o = n * slot;
    const { s, y } = this;
    let ys = 0,
      ss = 0,
      yy = 0;
    for (let j = 0; j < n; j++) {
      const sj = uNext[j]! - u[j]!;
      const yj = gNext[j]! - g[j]!;
      s[o + j] = sj;
      y[o + j] = yj;
      ys += yj * sj;
      ss += sj * sj;
      yy += yj * yj;
    }
    if (!(ys > 1e-12 * Math.sqrt(ss * yy))) {
      // Not committed (overwritten next time); zeroed, since the compact product's sums run over
      // every slot (with coefficient 0 for the empty ones, and 0 times a non-finite entry is NaN).
      s.fill(0, o, o + n);
      y.fill(0, o, o + n);
      return false;
    }
    this.rho[slot] = 1 / ys;
    this.yy[slot] = yy;
    if (this.count < this.capacity) this.count++;
    else this.first = (this.first + 1) % this.capacity;
    // The new column of R and Y^T Y comes with the next product (writePendingColumn).
    if (this.compact) {
      this.pendingSlot = slot;
      this.pendingYs = ys;
      this.pendingYy = yy;
    }
    return true;
  }

  /**
   * Writes the pending pair's column: R's (s_k^T y_new for every stored k, the new pair's own s^T y
   * included) and the row and column of Y^T Y, from sums[k] = s_k . y_new and sums2[k] = y_k . y_new
   * by slot; other slots' sums are stale and never read.
   */
  private writePendingColumn(sums: Float64Array, sums2: Float64Array): void {
    const slot = this.pendingSlot;
    const c = this.capacity;
    for (let k = 0; k < c; k++) {
      this.sy[k * c + slot] = sums[k]!;
      this.yyMatrix[k * c + slot] = this.yyMatrix[slot * c + k] = sums2[k]!;
    }
    // Exactly the committed pair's own numbers on the diagonal (the pass summed in another order).
    this.sy[slot * c + slot] = this.pendingYs;
    this.yyMatrix[slot * c + slot] = this.pendingYy;
    this.pendingSlot = -1;
  }

  /** The compact product (see the class comment); count >= 1 and capacity COMPACT_MEMORY. */
  private applyCompact(out: Float64Array, q: Float64Array): Float64Array {
    const { n, s, y, capacity: c, count, first, sy, yyMatrix: yyM, sums: a, sums2: b, v } = this;
    const p = this.coefficients;
    // a = S^T q, b = Y^T q, by slot; with the newest pair's column of R and Y^T Y in the same passes.
    if (this.pendingSlot >= 0) {
      const o = n * this.pendingSlot;
      dots8Twice(s, y, o, q, n, this.columnSums, a);
      dots8Twice(y, y, o, q, n, this.columnSums2, b);
      this.writePendingColumn(this.columnSums, this.columnSums2);
    } else {
      dots8(s, q, 0, n, a);
      dots8(y, q, 0, n, b);
    }
    const newest = (first + count - 1) % c;
    const gamma = 1 / (this.rho[newest]! * this.yy[newest]!);
    // v = R^-1 a (back substitution, newest first), in chronological order k -> slot (first + k) mod c.
    for (let k = count - 1; k >= 0; k--) {
      const sk = (first + k) % c;
      let t = a[sk]!;
      for (let l = k + 1; l < count; l++) {
        const sl = (first + l) % c;
        t -= sy[sk * c + sl]! * v[sl]!;
      }
      v[sk] = t / sy[sk * c + sk]!;
    }
    // p = R^-T ((D + gamma Y^T Y) v - gamma b) (forward substitution, oldest first).
    for (let k = 0; k < count; k++) {
      const sk = (first + k) % c;
      let w = sy[sk * c + sk]! * v[sk]! - gamma * b[sk]!;
      for (let l = 0; l < count; l++) {
        const sl = (first + l) % c;
        w += gamma * yyM[sk * c + sl]! * v[sl]!;
      }
      for (let l = 0; l < k; l++) {
        const sl = (first + l) % c;
        w -= sy[sl * c + sk]! * p[sl]!;
      }
      p[sk] = w / sy[sk * c + sk]!;
    }
    // H q = gamma q + S p - gamma Y v; unfilled slots get coefficient 0.
    for (let k = count; k < c; k++) {
      const sk = (first + k) % c;
      p[sk] = 0;
      v[sk] = 0;
    }
    for (let k = 0; k < c; k++) v[k] = -gamma * v[k]!;
    for (let j = 0; j < n; j++) out[j] = gamma * q[j]!;
    combine8(s, p, n, out);
    combine8(y, v, n, out);
    return out;
  }

  /** H_0's scale gamma = s^T y / y^T y of the newest pair (N&W eq. 7.20); 1 with no pairs. */
  scale(): number {
    if (this.count === 0) return 1;
    const newest = (this.first + this.count - 1) % this.capacity;
    return 1 / (this.rho[newest]! * this.yy[newest]!);
  }

  /** out = H q (out may be q). With no pairs, H = I. Returns out. */
  apply(out: Float64Array, q: Float64Array): Float64Array {
    if (this.compact && this.count > 0) return this.applyCompact(out, q);
    return this.applyTwoLoop(out, q);
  }

  /** out = H q by the two-loop recursion, N&W alg. 7.4 (out may be q). */
  applyTwoLoop(out: Float64Array, q: Float64Array): Float64Array {
    const { n, s, y, rho, alpha, capacity, count, first } = this;
    if (out !== q) for (let j = 0; j < n; j++) out[j] = q[j]!;
    if (count === 0) return out;
    for (let k = count - 1; k >= 0; k--) {
      const slot = (first + k) % capacity;
      const o = n * slot;
      const a = dotAt(s, o, out, n) * rho[slot]!;
      alpha[slot] = a;
      for (let j = 0; j < n; j++) out[j]! -= a * y[o + j]!;
    }
    // H_0 = gamma I with gamma = s^T y / y^T y of the newest pair (N&W eq. 7.20), y^T y kept by push.
    const newestSlot = (first + count - 1) % capacity;
    const gamma = 1 / (rho[newestSlot]! * this.yy[newestSlot]!);
    for (let j = 0; j < n; j++) out[j]! *= gamma;
    for (let k = 0; k < count; k++) {
      const slot = (first + k) % capacity;
      const o = n * slot;
      const c = alpha[slot]! - dotAt(y, o, out, n) * rho[slot]!;
      for (let j = 0; j < n; j++) out[j]! += c * s[o + j]!;
    }
    return out;
  }
}

export class Lbfgs extends Optimizer {
  readonly method = 'lbfgs';
  readonly initialStep: number;
  /** The first trial of the last search made with no curvature pairs (for the stall message). */
  private steepestTrial = 0;
  readonly memory: LbfgsMemory;
  readonly lineSearch: StrongWolfeSearch;
  /** The last search's numbers (step, f, f' at both ends); valid once iteration > 0. */
  get lastSearch(): Readonly<LineSearchRecord> {
    return this.lineSearch.record;
  }
  /** Times the memory was dropped because its direction failed (not counting restarts). */
  memoryResets = 0;
  /** Round-off probes that found a step and let the run go on (see prepareStep). */
  roundOffProbesPassed = 0;
  /** The search direction d of the last iteration. */
  private readonly direction: Float64Array;
  private readonly objectiveFunction: SmoothObjective;

  constructor(
    problem: Problem,
    u0: Float64Array,
    options: LbfgsOptions,
    criteria: Partial<StopCriteria> = {},
  ) {
    super(problem, u0, criteria);
    const o = { ...LBFGS_DEFAULTS, ...options };
    if (!(o.initialStep > 0)) throw new RangeError(`initialStep must be > 0, got ${o.initialStep}`);
    this.initialStep = o.initialStep;
    const nu = problem.nu;
    this.memory = new LbfgsMemory(nu, o.memory);
    this.lineSearch = new StrongWolfeSearch(nu, o.sufficientDecrease, o.curvature, o.maxEvaluations);
    this.direction = new Float64Array(nu);
    // The problem's own gradient method (its default argument), whatever it is.
    this.objectiveFunction = { valueAndGradient: (u, g) => problem.valueAndGradient(u, g) };
  }

  protected override resetMethodState(): void {
    this.memory.clear();
  }

  /** A retarget keeps the curvature pairs: y_k = g(u_k+1) - g(u_k) does not depend on the targets for a model linear in u. */
  protected override retargetMethodState(): void {}

  /**
   * Direction and line search; null when the line search holds an accepted point, else why it stopped.
   *
   * Before searching along the quasi-Newton direction d = -H g, the decrease any step can bring is
   * estimated: the model phi(u + t d) ~ phi + t g^T d + (t^2 / 2) d^T B d with B = H^-1 has its
   * minimum at t = 1, where it lies |g^T d| / 2 below phi, and steepest descent's model gains at most
   * gamma |g|^2. When both are at or below phi's round-off (LBFGS_ROUND_OFF |phi|), the search is a
   * probe of ROUND_OFF_PROBE trials: a small prediction alone is no proof (a stiff problem's
   * quasi-Newton step may promise 1e-11 of phi, gain it, and the next promise much more), so the run
   * goes on when the probe finds a strong Wolfe point (the slope flattened, which round-off in phi
   * does not fake, since the slope comes from the gradient) or lowers phi by more than the round-off.
   * Otherwise it stops there: no step lowers phi beyond round-off, the gradient test is out of
   * reach, and the full search's 30 trials and the steepest-descent retry's are never spent on
   * comparing last digits. That is the stop L-BFGS-B makes on a relative decrease below ftol, with
   * evidence from phi itself.
   */
  protected override prepareStep(): string | null {
    for (let attempt = 0; attempt < 2; attempt++) {
      const { direction, gradient } = this;
      this.memory.apply(direction, gradient);
      let slope = 0;
      for (let j = 0; j < direction.length; j++) {
        direction[j] = -direction[j]!;
        slope += direction[j]! * gradient[j]!;
      }
      // Both models predict a gain below phi's round-off: search, but only ROUND_OFF_PROBE trials.
      const roundOff = LBFGS_ROUND_OFF * Math.abs(this.objective);
      const probe =
        this.memory.count > 0 &&
        slope < 0 &&
        -slope <= roundOff &&
        this.memory.scale() * this.gradientNorm * this.gradientNorm <= roundOff;
      let t1 = 1;
      if (this.memory.count === 0) {
        // Steepest descent (d = -g), with no curvature known. The natural scale of a first step is
        // the one that would take phi to zero if phi were the parabola along -g with phi's value,
        // its slope -|g|^2 and minimum 0 (the keyframes met), f(t) = phi (1 - t / t*)^2:
        // t* = 2 phi / |g|^2 (for phi = |r|^2 with r linear in u and g an eigenvector of J^T J, the
        // exact minimizer; where phi's minimum along the line is above zero it overshoots and the
        // zoom's cubic brings it back). The scenario's step is tried when within FIRST_TRIAL_RANGE
        // of t*, else t* (L-BFGS-B scales its first trial the same way, by 1 / |g|).
        const scale = (2 * this.objective) / (this.gradientNorm * this.gradientNorm);
        t1 = this.initialStep;
        if (
          scale > 0 &&
          Number.isFinite(scale) &&
          !(t1 * FIRST_TRIAL_RANGE >= scale && t1 <= scale * FIRST_TRIAL_RANGE)
        )
          t1 = scale;
        this.steepestTrial = t1;
      }
      const evaluationsBefore = this.lineSearch.evaluations;
      const found =
        slope < 0 &&
        t1 > 0 &&
        Number.isFinite(t1) &&
        this.lineSearch.search(
          this.objectiveFunction,
          this.u,
          direction,
          this.objective,
          slope,
          t1,
          probe ? ROUND_OFF_PROBE : undefined,
        );
      this.evaluations += this.lineSearch.evaluations - evaluationsBefore;
      if (probe) {
        // A probe goes on when its step is a Wolfe point (the slope flattened as a smooth phi's
        // does: the prediction was small, not the gain's resolution) or lowered phi beyond round-off.
        const r = this.lineSearch.record;
        if (found && (r.wolfe || this.objective - r.phi > roundOff)) {
          this.roundOffProbesPassed++;
          return null;
        }
        return (
          `no step can lower the objective beyond round-off: the quasi-Newton step predicts a ` +
          `decrease of at most ${(-slope).toPrecision(3)}, below the objective's round-off ` +
          `${roundOff.toPrecision(3)} (${LBFGS_ROUND_OFF} of ${this.objective.toPrecision(6)}), and ` +
          `${r.evaluations} evaluation${r.evaluations === 1 ? '' : 's'} along it found no step that ` +
          `flattens the slope or lowers the objective by more, so the gradient test ` +
          `|g| = ${this.gradientNorm.toPrecision(3)} is out of reach`
        );
      }
      if (found) return null;
      if (this.memory.count === 0) break; // steepest descent failed as well
      // The curvature pairs led nowhere (round-off near the minimum, or the objective changed):
      // forget them and try steepest descent once.
      this.memory.clear();
      this.memoryResets++;
    }
    // The problem's trajectory is the last trial's; the base class re-simulates the current iterate.
    // Stationary up to round-off, or not smooth? Along -g a smooth phi drops by t |g|^2 (1 - O(t)) for
    // small steps t. The search tried steps down to t_res whose predicted drop c1 t_res |g|^2 is above
    // phi's round-off; when none of them lowered phi, phi is not smooth on that scale (a kink, or a
    // well narrower than t_res |g| in u), which is not the same as g vanishing. Only when no trial was
    // resolvable (|g| tiny) is this a stationary point up to round-off.
    const tRes = this.lineSearch.record.smallestResolvedStep;
    const kink = this.lineSearch.record.kinkStep;
    const where =
      kink > 0
        ? `the objective is not smooth here: |g| = ${this.gradientNorm.toPrecision(3)}, yet it rises ` +
          `in proportion to the step down to ${kink.toPrecision(3)}, where a smooth objective ` +
          `falls along a downhill slope (a kink at this point)`
        : tRes > 0
          ? `the objective is not smooth here: |g| = ${this.gradientNorm.toPrecision(3)}, yet no step ` +
            `down to ${tRes.toPrecision(3)} (predicted to lower it by ` +
            `${(this.lineSearch.c1 * tRes * this.gradientNorm * this.gradientNorm).toPrecision(3)}) did`
          : 'a stationary point up to round-off';
    return (
      `the L-BFGS line search stalled (no step along the steepest-descent direction from ` +
      `${this.steepestTrial.toPrecision(3)} lowered the objective ${this.objective.toPrecision(6)}; ` +
      `${where})`
    );
  }

  /** u <- the accepted point (its gradient came with it); stores the new curvature pair. */
  protected update(): number {
    const { u, gradient, lineSearch } = this;
    this.memory.push(u, lineSearch.point, gradient, lineSearch.pointGradient);
    u.set(lineSearch.point);
    gradient.set(lineSearch.pointGradient);
    return lineSearch.record.phi;
  }
}
