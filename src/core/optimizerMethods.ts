/**
 * The optimizers as the app and the CLI describe them: one descriptor per method (OPTIMIZERS), with
 * its names (the menu's, the status line's, the header sentence's, the lesson's), what its step size
 * means, the step size proposed for it, its words for a divergence and the stability gauge's note.
 * The views read this table and never branch on a method's id.
 *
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
import { formatSignificant } from './numberFormat.ts';
import type { OptimizerMethod } from './scenarioTypes.ts';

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

/** One optimizer as the app shows it. */
export interface OptimizerDescriptor {
  readonly id: OptimizerMethod;
  /** The optimizer menu's label, e.g. 'Fixed-step GD'. */
  readonly label: string;
  /** Its name in the status line and the banners, e.g. 'fixed-step GD'. */
  readonly name: string;
  /** The header sentence's subject ('Gradient descent chooses …'). */
  readonly subject: string;
  /** Its name written out in the lesson's update step. */
  readonly longName: string;
  /** The step-size field's label and help for this method; `used` false: it takes no step size. */
  readonly stepSize: { readonly label: string; readonly help: string; readonly used: boolean };
  /** Whether it reads the momentum coefficient β (the field shows only then). */
  readonly usesMomentum: boolean;
  /**
   * Whether it is the lecture's fixed step u ← u − η dφ/du, so that the stability limit 2/λmax applies
   * to its step size as such (the gauge, the readout's limit, the lesson's next iterate).
   */
  readonly fixedStep: boolean;
  /**
   * What a stalled run of it is offered: another method to go on with, or null for a nudge of the
   * controls (the method that solves the linearized problem itself).
   */
  readonly stallRemedy: OptimizerMethod | null;
  /** What going on with this method does, for the stall remedy's note ('' when nothing to add). */
  readonly switchNote: string;
  /** What its proposed step size is, in the stall banner's words ('half the limit'). */
  readonly proposalWords: string;
  /** The step size proposed for it, or null when it takes none or the limit is unknown. */
  proposeStepSize(c: StepContext): StepProposal | null;
  /** Why a run with step `stepSize` diverged, in its own terms, or '' when it has nothing to say. */
  divergenceAdvice(stepSize: number, c: StepContext): string;
  /** The stability gauge's note: why the fixed-step limit does not apply as such ('' when it does). */
  gaugeNote(limit: number | null, beta: number): string;
}

const round2 = (v: number): number => Number(v.toPrecision(2));
const show = (v: number): string => String(Number(v.toPrecision(3)));
const known = (L: number | null): L is number => L !== null && L > 0 && Number.isFinite(L);
/** Half the stability limit, for a method whose step is a trial or a fixed step. */
const halfLimit =
  (note: (L: number) => string) =>
  (c: StepContext): StepProposal | null =>
    known(c.limit) ? { stepSize: round2(c.limit / 2), note: note(c.limit) } : null;
const none = (): '' => '';

const GD: OptimizerDescriptor = {
  id: 'gd',
  label: 'Fixed-step GD',
  name: 'fixed-step GD',
  subject: 'Gradient descent',
  longName: 'fixed-step gradient descent',
  stepSize: {
    label: 'GD step size',
    help: 'Gradient-descent step: u ← u − step · dφ/du (the lecture uses 0.01)',
    used: true,
  },
  usesMomentum: false,
  fixedStep: true,
  stallRemedy: 'gauss-newton',
  switchNote: '',
  proposalWords: 'half the limit',
  proposeStepSize: halfLimit(
    (L) =>
      `Proposed for fixed-step GD: half the stability limit 2/λmax = ${show(L)} (smooth convergence, no overshoot).`,
  ),
  divergenceAdvice: (stepSize, c) =>
    known(c.limit) && stepSize > c.limit
      ? `The step size ${show(stepSize)} is above this problem’s stability limit ${show(c.limit)}: lower it, or press Reset.`
      : '',
  gaugeNote: none,
};

const LINE_SEARCH: OptimizerDescriptor = {
  id: 'gd-line-search',
  label: 'GD + line search',
  name: 'GD + line search',
  subject: 'Gradient descent',
  longName: 'gradient descent with a backtracking line search',
  stepSize: {
    label: 'Initial trial step',
    help: 'Line search: the first iteration tries this step, later ones grow the last accepted one; it is halved until φ falls enough (Armijo)',
    used: true,
  },
  usesMomentum: false,
  fixedStep: false,
  stallRemedy: 'gauss-newton',
  switchNote: '',
  proposalWords: 'half the limit',
  proposeStepSize: halfLimit(
    (L) =>
      `Proposed first trial step: half the stability limit 2/λmax = ${show(L)}; the line search then tries twice its last step and halves it until the objective drops.`,
  ),
  divergenceAdvice: none,
  gaugeNote: () =>
    'The line search halves a step that would not lower φ, so it cannot diverge: no limit to respect.',
};

const MOMENTUM: OptimizerDescriptor = {
  id: 'momentum',
  label: 'Momentum (Nesterov)',
  name: 'Nesterov momentum',
  subject: 'Gradient descent',
  longName: 'Nesterov momentum',
  stepSize: {
    label: 'Step size (learning rate)',
    help: 'Nesterov momentum: v ← β v + dφ/du; u ← u − step · (dφ/du + β v)',
    used: true,
  },
  usesMomentum: true,
  fixedStep: false,
  stallRemedy: 'gauss-newton',
  switchNote: '',
  proposalWords: 'half the limit',
  proposeStepSize(c) {
    if (!known(c.limit)) return null;
    const limit = momentumStabilityLimit(c.limit, c.momentum);
    return {
      stepSize: round2(limit / 2),
      note: `Proposed for Nesterov momentum: half its stability limit 2(1+β)/((1+2β)λmax) = ${show(limit)} at β = ${c.momentum} (fixed-step GD's is ${show(c.limit)}).`,
    };
  },
  divergenceAdvice(stepSize, c) {
    if (!known(c.limit))
      return `Nesterov momentum adds up past steps (β = ${c.momentum}): lower the step size or β.`;
    const limit = momentumStabilityLimit(c.limit, c.momentum);
    return stepSize > limit
      ? `Nesterov momentum with β = ${c.momentum} is stable only below 2(1+β)/((1+2β)λmax) = ${show(limit)}, less than fixed-step GD’s ${show(c.limit)} because it adds up past steps; the step size ${show(stepSize)} is above it.`
      : `The step size ${show(stepSize)} is below Nesterov momentum’s limit ${show(limit)} at this iterate, so the problem’s curvature changed along the way: lower the step size or β.`;
  },
  gaugeNote: (limit, beta) =>
    limit === null
      ? 'With momentum the limit moves to 2(1 + β)/((1 + 2β) λmax) for Nesterov.'
      : `With Nesterov momentum β = ${formatSignificant(beta, 4)} the limit moves to 2(1 + β)/((1 + 2β) λmax) = ${formatSignificant(momentumStabilityLimit(limit, beta), 5)}.`,
};

const ADAM: OptimizerDescriptor = {
  id: 'adam',
  label: 'Adam',
  name: 'Adam',
  subject: 'Adam',
  longName: 'Adam',
  stepSize: {
    label: 'Learning rate',
    help: 'Adam: each component moves by about this much per iteration, scaled by its gradient history',
    used: true,
  },
  usesMomentum: false,
  fixedStep: false,
  stallRemedy: 'gauss-newton',
  switchNote: '',
  proposalWords: 'a tenth of the distance to the optimum',
  proposeStepSize(c) {
    if (!known(c.limit)) return null;
    let gmax = 0;
    for (let j = 0; j < c.gradient.length; j++) gmax = Math.max(gmax, Math.abs(c.gradient[j]!));
    const distance = (gmax * c.limit) / 2;
    if (!(distance > 0) || !Number.isFinite(distance)) return null;
    return {
      stepSize: round2(distance / 10),
      note: `Proposed learning rate for Adam, in the controls' units: a tenth of the estimated distance to the optimum max|g|/λmax = ${show(distance)} (Adam moves each control by about η per iteration).`,
    };
  },
  divergenceAdvice: (stepSize) =>
    `Adam moves each control by about η = ${show(stepSize)} per iteration whatever the gradient’s size (η is a length in the controls’ units): that overshoots here.`,
  gaugeNote: () =>
    'Adam scales each component’s step by its gradient history: the fixed-step limit does not apply.',
};

const GAUSS_NEWTON: OptimizerDescriptor = {
  id: 'gauss-newton',
  label: 'Gauss–Newton / LM',
  name: 'Gauss–Newton / LM',
  subject: 'Gauss–Newton',
  longName: 'Gauss–Newton / Levenberg–Marquardt',
  stepSize: {
    label: 'Step size (unused)',
    help: 'Gauss–Newton solves for its own step (damped by Levenberg–Marquardt); this value is not used',
    used: false,
  },
  usesMomentum: false,
  fixedStep: false,
  stallRemedy: null,
  switchNote: 'it solves the linearized problem',
  proposalWords: 'half the limit',
  proposeStepSize: () => null,
  divergenceAdvice: none,
  gaugeNote: () => 'Gauss–Newton solves for its step (damped when needed): no step size, no limit.',
};

const LBFGS: OptimizerDescriptor = {
  id: 'lbfgs',
  label: 'L-BFGS (quasi-Newton)',
  name: 'L-BFGS',
  subject: 'L-BFGS',
  longName: 'L-BFGS (a quasi-Newton method with a Wolfe line search)',
  stepSize: {
    label: 'First trial step',
    help: 'L-BFGS: the first line search tries this step along −dφ/du (2φ/|dφ/du|² if 1000× off that); later ones try the quasi-Newton step 1 (strong Wolfe conditions)',
    used: true,
  },
  usesMomentum: false,
  fixedStep: false,
  stallRemedy: 'gauss-newton',
  switchNote: '',
  proposalWords: 'half the limit',
  proposeStepSize: halfLimit(
    (L) =>
      `Proposed first trial step of L-BFGS's first line search: half the stability limit 2/λmax = ${show(L)}; later iterations try the quasi-Newton step first.`,
  ),
  divergenceAdvice: none,
  gaugeNote: () =>
    'L-BFGS learns the curvature from its last 8 steps and line-searches each step (strong Wolfe), so it cannot diverge: no limit to respect.',
};

/** Every optimizer by id, in the menu's order (the scenario format's OPTIMIZER_METHODS). */
export const OPTIMIZERS: Readonly<Record<OptimizerMethod, OptimizerDescriptor>> = {
  gd: GD,
  'gd-line-search': LINE_SEARCH,
  momentum: MOMENTUM,
  adam: ADAM,
  'gauss-newton': GAUSS_NEWTON,
  lbfgs: LBFGS,
};

/** The descriptor of the optimizer with this id (a frame's or a lesson's method text), or undefined. */
export function optimizerById(id: string): OptimizerDescriptor | undefined {
  return Object.hasOwn(OPTIMIZERS, id) ? OPTIMIZERS[id as OptimizerMethod] : undefined;
}

/** The step size proposed for `method`, or null when it takes none or the limit is unknown. */
export function proposeStepSize(method: OptimizerMethod, c: StepContext): StepProposal | null {
  return OPTIMIZERS[method].proposeStepSize(c);
}

/**
 * Why a run of `method` with step `stepSize` diverged, in that method's own terms (one or two
 * sentences for the divergence banner), or '' when there is nothing method-specific to say.
 */
export function divergenceAdvice(method: OptimizerMethod, stepSize: number, c: StepContext): string {
  return OPTIMIZERS[method].divergenceAdvice(stepSize, c);
}
