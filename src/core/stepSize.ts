/**
 * Step sizes per optimizer, from the stability limit L = 2 / lambda_max of fixed-step descent
 * (stability.ts; lambda_max is the largest eigenvalue of the Gauss-Newton Hessian 2 JᵀJ):
 *
 *   gd              u <- u - eta g                 stable for eta < L; proposed L / 2 (smooth, no overshoot)
 *   gd-line-search  first trial step eta, then twice the last accepted step, halved until Armijo holds;
 *                   proposed L / 2 (a trial at L itself is accepted on a bowl yet barely damps the
 *                   overshoot, factor 1 - L lambda_max = -1: 400 iterations on the lecture against 5)
 *   momentum        Nesterov, v <- beta v + g, u <- u - eta (g + beta v): on a bowl with eigenvalue lambda
 *                   the iteration matrix [[1 - h(1+beta), -h beta²/lambda], [lambda, beta]] (h = eta lambda)
 *                   has both roots inside the unit circle iff h < 2(1+beta)/(1+2beta) (Jury's test:
 *                   1 + trace + det = 2 + 2beta - h(1 + 2beta) > 0), so eta < L (1+beta)/(1+2beta);
 *                   proposed half of that. At beta = 0.9 the limit is 0.68 L: the lecture's 0.01 is above it.
 *   adam            each control moves by about eta per iteration whatever the gradient's size, so eta is a
 *                   length in the controls' units: proposed a tenth of the distance to the optimum along the
 *                   steepest control, max_j |g_j| / lambda_max = max_j |g_j| L / 2 (a Newton step on the bowl).
 *   gauss-newton    takes no step size.
 *   lbfgs           the first line search's first trial only (later searches try the quasi-Newton step
 *                   1 first), so the same proposal as gd-line-search: L / 2, which the cubic zoom refines.
 * Proposals are rounded to two significant digits (a number people can read and type).
 */
import type { OptimizerMethod } from './scenario.ts';

/** Nesterov momentum's stability limit on a bowl: L (1 + beta) / (1 + 2 beta). */
export function momentumStabilityLimit(limit: number, beta: number): number {
  return (limit * (1 + beta)) / (1 + 2 * beta);
}

/** What a proposal is computed from: the frame's stability limit and gradient, the scenario's beta. */
export interface StepContext {
  /** Fixed-step stability limit L = 2 / lambda_max at the current iterate, or null when not computed. */
  limit: number | null;
  /** Momentum coefficient beta. */
  momentum: number;
  /** dphi/du at the current iterate. */
  gradient: ArrayLike<number>;
}

export interface StepProposal {
  stepSize: number;
  /** One sentence: where the number comes from. */
  note: string;
}

const round2 = (v: number): number => Number(v.toPrecision(2));
const show = (v: number): string => String(Number(v.toPrecision(3)));

/** The step size proposed for `method`, or null when it takes none or the limit is unknown. */
export function proposeStepSize(method: OptimizerMethod, c: StepContext): StepProposal | null {
  const L = c.limit;
  if (method === 'gauss-newton' || L === null || !(L > 0) || !Number.isFinite(L)) return null;
  switch (method) {
    case 'gd':
      return {
        stepSize: round2(L / 2),
        note: `Proposed for fixed-step GD: half the stability limit 2/λmax = ${show(L)} (smooth convergence, no overshoot).`,
      };
    case 'gd-line-search':
      return {
        stepSize: round2(L / 2),
        note: `Proposed first trial step: half the stability limit 2/λmax = ${show(L)}; the line search then tries twice its last step and halves it until the objective drops.`,
      };
    case 'lbfgs':
      return {
        stepSize: round2(L / 2),
        note: `Proposed first trial step of L-BFGS's first line search: half the stability limit 2/λmax = ${show(L)}; later iterations try the quasi-Newton step first.`,
      };
    case 'momentum': {
      const limit = momentumStabilityLimit(L, c.momentum);
      return {
        stepSize: round2(limit / 2),
        note: `Proposed for Nesterov momentum: half its stability limit 2(1+β)/((1+2β)λmax) = ${show(limit)} at β = ${c.momentum} (fixed-step GD's is ${show(L)}).`,
      };
    }
    case 'adam': {
      let gmax = 0;
      for (let j = 0; j < c.gradient.length; j++) gmax = Math.max(gmax, Math.abs(c.gradient[j]!));
      const distance = (gmax * L) / 2;
      if (!(distance > 0) || !Number.isFinite(distance)) return null;
      return {
        stepSize: round2(distance / 10),
        note: `Proposed learning rate for Adam, in the controls' units: a tenth of the estimated distance to the optimum max|g|/λmax = ${show(distance)} (Adam moves each control by about η per iteration).`,
      };
    }
  }
}

/**
 * Why a run of `method` with step `stepSize` diverged, in that method's own terms (one or two
 * sentences for the divergence banner), or '' when there is nothing method-specific to say.
 */
export function divergenceAdvice(method: OptimizerMethod, stepSize: number, c: StepContext): string {
  const L = c.limit;
  const known = L !== null && L > 0 && Number.isFinite(L);
  switch (method) {
    case 'gd':
      return known && stepSize > L
        ? `The step size ${show(stepSize)} is above this problem’s stability limit ${show(L)}: lower it, or press Reset.`
        : '';
    case 'momentum': {
      if (!known)
        return `Nesterov momentum adds up past steps (β = ${c.momentum}): lower the step size or β.`;
      const limit = momentumStabilityLimit(L, c.momentum);
      return stepSize > limit
        ? `Nesterov momentum with β = ${c.momentum} is stable only below 2(1+β)/((1+2β)λmax) = ${show(limit)}, less than fixed-step GD’s ${show(L)} because it adds up past steps; the step size ${show(stepSize)} is above it.`
        : `The step size ${show(stepSize)} is below Nesterov momentum’s limit ${show(limit)} at this iterate, so the problem’s curvature changed along the way: lower the step size or β.`;
    }
    case 'adam':
      return `Adam moves each control by about η = ${show(stepSize)} per iteration whatever the gradient’s size (η is a length in the controls’ units): that overshoots here.`;
    case 'gd-line-search':
    case 'gauss-newton':
    case 'lbfgs':
      return '';
  }
}
