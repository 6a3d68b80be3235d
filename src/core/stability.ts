/**
 * The stability limit of fixed-step gradient descent. Near a minimum phi ≈ phi* + 1/2 e^T H e, and one
 * step e <- (I - eta H) e shrinks every component exactly when |1 - eta lambda| < 1 for every
 * eigenvalue lambda of H, i.e. eta < 2 / lambda_max. We estimate lambda_max of the Gauss-Newton matrix
 * H ≈ 2 J^T J (exact for the lecture's linear model; for drag it drops second-order model terms) by
 * power iteration with matrix-free products J v and J^T w (leastSquares.ts), so it costs two O(N)
 * passes per power iteration for any number of controls.
 *
 * The lecture's example: J = dr/du = 9 I, so H = 162 I and the limit is 2/162 = 1/81 ≈ 0.0123.
 */
import type { Problem } from './problem.ts';
import { simulate } from './simulate.ts';

export class StabilityEstimator {
  private readonly problem: Problem;
  private readonly v: Float64Array;
  private readonly jv: Float64Array;

  constructor(problem: Problem) {
    this.problem = problem;
    this.v = new Float64Array(problem.nu);
    this.jv = new Float64Array(problem.residualCount);
  }

  /**
   * lambda_max of 2 J^T J at u, by `iterations` power iterations from a fixed start (so results
   * repeat). Leaves the trajectory of u in the problem. Allocation-free.
   */
  largestEigenvalue(u: Float64Array, iterations = 30): number {
    const p = this.problem;
    const { v, jv } = this;
    simulate(p, u);
    // A start vector with a component along every control, deterministic.
    for (let j = 0; j < v.length; j++) v[j] = 1 + 0.5 * Math.sin(1.7 * j + 0.3);
    let lambda = 0;
    for (let it = 0; it < iterations; it++) {
      let vv = 0;
      for (let j = 0; j < v.length; j++) vv += v[j]! * v[j]!;
      const scale = 1 / Math.sqrt(vv);
      if (!Number.isFinite(scale)) return 0;
      for (let j = 0; j < v.length; j++) v[j]! *= scale;
      p.residualJvp(v, jv);
      let jj = 0;
      for (let r = 0; r < jv.length; r++) jj += jv[r]! * jv[r]!;
      const next = 2 * jj; // Rayleigh quotient v^T (2 J^T J) v with |v| = 1
      p.residualVjp(jv, v); // v <- J^T J v (direction only)
      if (Math.abs(next - lambda) <= 1e-12 * Math.abs(next)) return next;
      lambda = next;
    }
    return lambda;
  }

  /** The largest stable fixed step 2 / lambda_max at u (Infinity when the objective is flat). */
  limit(u: Float64Array, iterations = 30): number {
    const lambda = this.largestEigenvalue(u, iterations);
    return lambda > 0 ? 2 / lambda : Infinity;
  }
}
