/**
 * Gradient descent with momentum: the step keeps a running sum of past gradients, so it speeds up
 * along directions where the gradient keeps its sign and damps the sign-flipping oscillation the
 * lecture's table shows. With g_k = dphi/du(u_k), step eta and coefficient beta in [0, 1):
 *
 *   v_{k+1} = beta v_k + g_k                               (v_0 = 0)
 *   heavy ball (Polyak):  u_{k+1} = u_k - eta v_{k+1}
 *   Nesterov (default):   u_{k+1} = u_k - eta (g_k + beta v_{k+1})
 *
 * The Nesterov form is the "look-ahead" method rewritten so the gradient is taken at the iterate
 * itself (the form PyTorch's SGD uses with nesterov = true): one gradient per iteration, and the
 * reported u_k is the point where phi and g were evaluated.
 *
 * On a quadratic with Hessian eigenvalue lambda, heavy ball is stable when eta lambda < 2 (1 + beta),
 * Nesterov when eta lambda < 2 (1 + beta) / (1 + 2 beta); beta = 0 is fixed-step descent (limit 2).
 */
import type { Problem } from '../problem.ts';
import type { StopCriteria } from './optimizer.ts';
import { Optimizer } from './optimizer.ts';

export type MomentumVariant = 'nesterov' | 'heavy-ball';

export interface MomentumOptions {
  /** Step size eta (the scenario's stepSize), > 0. */
  stepSize: number;
  /** Momentum coefficient beta in [0, 1) (the scenario's momentum). */
  momentum: number;
  /** Default 'nesterov'. */
  variant?: MomentumVariant;
}

export class Momentum extends Optimizer {
  readonly method = 'momentum';
  readonly stepSize: number;
  readonly momentum: number;
  readonly variant: MomentumVariant;
  /** The velocity v_k: the beta-discounted sum of past gradients. */
  readonly velocity: Float64Array;

  constructor(
    problem: Problem,
    u0: Float64Array,
    options: MomentumOptions,
    criteria: Partial<StopCriteria> = {},
  ) {
    super(problem, u0, criteria);
    if (!(options.stepSize > 0)) throw new RangeError(`stepSize must be > 0, got ${options.stepSize}`);
    if (!(options.momentum >= 0 && options.momentum < 1))
      throw new RangeError(`momentum must be in [0, 1), got ${options.momentum}`);
    this.stepSize = options.stepSize;
    this.momentum = options.momentum;
    this.variant = options.variant ?? 'nesterov';
    this.velocity = new Float64Array(problem.nu);
  }

  protected override resetMethodState(): void {
    this.velocity.fill(0);
  }

  protected update(): number {
    const { u, gradient, velocity, stepSize: eta, momentum: beta } = this;
    const nesterov = this.variant === 'nesterov';
    for (let j = 0; j < u.length; j++) {
      const g = gradient[j]!;
      const v = beta * velocity[j]! + g;
      velocity[j] = v;
      u[j]! -= eta * (nesterov ? g + beta * v : v);
    }
    return this.evaluate();
  }
}
