/**
 * Checks that stay affordable at any size, for the app's live displays.
 *
 * Directional gradient check. A full check of the gradient g by forward sensitivities or finite
 * differences costs one pass per control, too much with per-step forces at large N. Along one
 * direction d both cost O(N):
 *   forward:  dphi(u)[d] = 2 r . (J d)                      (one tangent pass, phi = |r|^2)
 *   fd:       dphi(u)[d] ≈ (phi(u + h d) - phi(u - h d)) / 2h  (two simulations)
 * and the check reports |g . d - dphi[d]| / (|g| |d|), the error relative to the largest value g . d
 * can take (Cauchy-Schwarz), so a direction nearly orthogonal to g does not inflate it. The direction
 * is fixed pseudo-random (+-1 entries), so results repeat.
 *
 * Timestep stability of the simulation: the model's own stability number (Model.stabilityNumber), a
 * dimensionless number that exceeds 1 when the time discretization itself is unstable along the
 * trajectory (the point mass: the largest c |v_i - w| dt, src/core/systems/pointMass/pointMass.ts).
 */
import type { Problem } from './problem.ts';
import { simulate } from './simulate.ts';
import { DEFAULT_FD_STEP } from './finiteDifference.ts';

/**
 * The model's stability number along the trajectory in p.x (0 for a model that has none, Infinity once
 * the trajectory holds a non-finite state it reads).
 */
export function stabilityNumber(p: Problem): number {
  return p.stabilityNumber();
}

export class DirectionalCheck {
  private readonly problem: Problem;
  private readonly direction: Float64Array;
  private readonly trial: Float64Array;
  private readonly residual: Float64Array;
  private readonly jd: Float64Array;

  /** The fixed +-1 direction d the check compares along (read-only for callers). */
  get along(): Float64Array {
    return this.direction;
  }

  constructor(problem: Problem) {
    this.problem = problem;
    const nu = problem.nu;
    this.direction = new Float64Array(nu);
    // A fixed +-1 pattern (a simple LCG's sign bits): every control takes part.
    let seed = 12345;
    for (let j = 0; j < nu; j++) {
      seed = (seed * 1103515245 + 12345) & 0x7fffffff;
      this.direction[j] = seed & 0x4000 ? 1 : -1;
    }
    this.trial = new Float64Array(nu);
    this.residual = new Float64Array(problem.residualCount);
    this.jd = new Float64Array(problem.residualCount);
  }

  /**
   * |g . d - dphi(u)[d]| / (max(|g|, floor) |d|) with dphi[d] by `method`. Leaves u's trajectory in
   * the problem. Allocation-free.
   */
  relativeDifference(u: Float64Array, g: Float64Array, method: 'forward' | 'fd', floor = 0): number {
    const p = this.problem;
    const d = this.direction;
    let gd = 0;
    let gg = 0;
    for (let j = 0; j < d.length; j++) {
      gd += g[j]! * d[j]!;
      gg += g[j]! * g[j]!;
    }
    // |g| is floored (near a stationary point round-off would otherwise be divided by ~0).
    const scale = Math.max(Math.sqrt(gg), floor) * Math.sqrt(d.length);
    let other: number;
    if (method === 'forward') {
      p.residuals(u, this.residual);
      p.residualJvp(d, this.jd);
      other = 0;
      for (let r = 0; r < this.jd.length; r++) other += 2 * this.residual[r]! * this.jd[r]!;
    } else {
      let umax = 0;
      for (let j = 0; j < u.length; j++) umax = Math.max(umax, Math.abs(u[j]!));
      const h = DEFAULT_FD_STEP * Math.max(1, umax);
      const t = this.trial;
      for (let j = 0; j < u.length; j++) t[j] = u[j]! + h * d[j]!;
      const plus = p.value(t);
      for (let j = 0; j < u.length; j++) t[j] = u[j]! - h * d[j]!;
      const minus = p.value(t);
      other = (plus - minus) / (2 * h);
      simulate(p, u);
    }
    return Math.abs(gd - other) / Math.max(scale, 1e-300);
  }
}
