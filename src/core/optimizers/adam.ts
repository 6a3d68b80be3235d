/**
 * Adam (Kingma and Ba, 2015): momentum on the gradient plus a per-control step scaled by a running
 * estimate of the gradient's magnitude, so every control moves about `learningRate` per iteration
 * at first whatever the scale of its derivative. With g_k = dphi/du(u_k), k counted from 1:
 *
 *   m_k = beta1 m_{k-1} + (1 - beta1) g          (first moment, m_0 = 0)
 *   v_k = beta2 v_{k-1} + (1 - beta2) g^2        (second moment, elementwise, v_0 = 0)
 *   m̂ = m_k / (1 - beta1^k),  v̂ = v_k / (1 - beta2^k)   (bias correction for the zero start)
 *   u_k = u_{k-1} - learningRate m̂ / (sqrt(v̂) + epsilon)
 *
 * The learning rate is in the controls' units (m/s for the initial velocity, m/s^2 for forces), not
 * in units of 1/Hessian like the other methods' step sizes; near the minimum v̂ decays slowly
 * (beta2 = 0.999), so the step shrinks with the gradient and Adam settles instead of oscillating.
 */
import type { Problem } from '../problem.ts';
import type { StopCriteria } from './optimizer.ts';
import { Optimizer } from './optimizer.ts';

export interface AdamOptions {
  /** Learning rate (the scenario's stepSize), > 0, in the controls' units. */
  learningRate: number;
  /** First-moment decay beta1 in [0, 1). Default 0.9. */
  beta1?: number;
  /** Second-moment decay beta2 in [0, 1). Default 0.999. */
  beta2?: number;
  /** Added to sqrt(v̂) so a zero gradient gives a zero step. Default 1e-8. */
  epsilon?: number;
}

export const ADAM_DEFAULTS = { beta1: 0.9, beta2: 0.999, epsilon: 1e-8 } as const;

export class Adam extends Optimizer {
  readonly method = 'adam';
  readonly learningRate: number;
  readonly beta1: number;
  readonly beta2: number;
  readonly epsilon: number;
  /** First and second moment estimates m_k, v_k. */
  readonly firstMoment: Float64Array;
  readonly secondMoment: Float64Array;
  /** beta1^k and beta2^k, kept as running products. */
  private beta1Power = 1;
  private beta2Power = 1;

  constructor(
    problem: Problem,
    u0: Float64Array,
    options: AdamOptions,
    criteria: Partial<StopCriteria> = {},
  ) {
    super(problem, u0, criteria);
    const o = { ...ADAM_DEFAULTS, ...options };
    if (!(o.learningRate > 0)) throw new RangeError(`learningRate must be > 0, got ${o.learningRate}`);
    if (!(o.beta1 >= 0 && o.beta1 < 1)) throw new RangeError(`beta1 must be in [0, 1), got ${o.beta1}`);
    if (!(o.beta2 >= 0 && o.beta2 < 1)) throw new RangeError(`beta2 must be in [0, 1), got ${o.beta2}`);
    if (!(o.epsilon > 0)) throw new RangeError(`epsilon must be > 0, got ${o.epsilon}`);
    this.learningRate = o.learningRate;
    this.beta1 = o.beta1;
    this.beta2 = o.beta2;
    this.epsilon = o.epsilon;
    this.firstMoment = new Float64Array(problem.nu);
    this.secondMoment = new Float64Array(problem.nu);
  }

  protected override resetMethodState(): void {
    this.firstMoment.fill(0);
    this.secondMoment.fill(0);
    this.beta1Power = this.beta2Power = 1;
  }

  protected update(): number {
    const { u, gradient, firstMoment: m, secondMoment: v, beta1, beta2, epsilon } = this;
    this.beta1Power *= beta1;
    this.beta2Power *= beta2;
    const c1 = 1 / (1 - this.beta1Power);
    const c2 = 1 / (1 - this.beta2Power);
    const lr = this.learningRate;
    for (let j = 0; j < u.length; j++) {
      const g = gradient[j]!;
      const mj = beta1 * m[j]! + (1 - beta1) * g;
      const vj = beta2 * v[j]! + (1 - beta2) * g * g;
      m[j] = mj;
      v[j] = vj;
      u[j]! -= (lr * (mj * c1)) / (Math.sqrt(vj * c2) + epsilon);
    }
    return this.evaluate();
  }
}
