/**
 * Gradient descent with a fixed step, the lecture's method: u_{k+1} = u_k - eta * dphi/du(u_k).
 * On a quadratic objective with Hessian H it is stable exactly when eta < 2 / lambda_max(H)
 * (see stability.ts); the lecture's example has H = 2 * 81 I, so its limit is 1/81 and its step 0.01
 * overshoots every iteration (factor 1 - 1.62 = -0.62 on the error) yet converges.
 */
import type { Problem } from '../problem.ts';
import type { StopCriteria } from './optimizer.ts';
import { Optimizer } from './optimizer.ts';

export interface GradientDescentOptions {
  /** Step size eta, > 0. */
  stepSize: number;
}

export class GradientDescent extends Optimizer {
  readonly method = 'gd';
  readonly stepSize: number;

  constructor(
    problem: Problem,
    u0: Float64Array,
    options: GradientDescentOptions,
    criteria: Partial<StopCriteria> = {},
  ) {
    super(problem, u0, criteria);
    this.stepSize = options.stepSize;
  }

  /** The base step leaves the copy of u_k and its gradient to update(), which reads them anyway. */
  protected override readonly copiesPrevious = false;

  protected update(): number {
    const { u, gradient, stepSize, previousU, previousGradient } = this;
    for (let j = 0; j < u.length; j++) {
      const uj = u[j]!,
        gj = gradient[j]!;
      previousU[j] = uj;
      previousGradient[j] = gj;
      u[j] = uj - stepSize * gj;
    }
    return this.evaluate();
  }
}
