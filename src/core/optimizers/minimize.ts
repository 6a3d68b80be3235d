/**
 * The script-like optimization loop: build the optimizer a scenario names, iterate until it stops,
 * and return a typed result. Used by the CLI and the tests; the worker drives `step()` itself.
 */
import type { Problem } from '../problem.ts';
import type { OptimizerSettings } from '../scenario.ts';
import { Adam } from './adam.ts';
import { GaussNewton } from './gaussNewton.ts';
import { GradientDescent } from './gradientDescent.ts';
import { Lbfgs } from './lbfgs.ts';
import { LineSearchDescent } from './lineSearch.ts';
import { Momentum } from './momentum.ts';
import type { Optimizer, StopCriteria, StopReason } from './optimizer.ts';

export interface OptimizeResult {
  /** Final controls (after divergence: the best iterate of the run). */
  controls: Float64Array;
  objective: number;
  gradient: Float64Array;
  gradientNorm: number;
  /** Updates made. */
  iterations: number;
  stop: StopReason;
  detail: string;
}

/**
 * Builds the optimizer named by the settings, starting at u0. What the settings mean per method:
 *   gd              stepSize = fixed step eta (stable below 2 / lambda_max, see stability.ts)
 *   gd-line-search  stepSize = first trial step; later trials start at twice the last accepted step
 *   momentum        stepSize = eta, momentum = beta (Nesterov form, momentum.ts)
 *   adam            stepSize = learning rate (controls' units per iteration), beta1 0.9, beta2 0.999
 *   gauss-newton    neither: it solves for its step (Levenberg-Marquardt damping starts at 0)
 *   lbfgs           stepSize = first trial step of the first line search (later ones try the
 *                   quasi-Newton step 1 first); memory 8, strong Wolfe c1 = 1e-4, c2 = 0.9 or the
 *                   system's lbfgsCurvature
 * maxIterations is the iteration limit of every method (one iteration = one accepted update).
 */
export function createOptimizer(
  problem: Problem,
  u0: Float64Array,
  settings: OptimizerSettings,
  criteria: Partial<StopCriteria> = {},
): Optimizer {
  const stop = { maxIterations: settings.maxIterations, ...criteria };
  switch (settings.method) {
    case 'gd':
      return new GradientDescent(problem, u0, { stepSize: settings.stepSize }, stop);
    case 'gd-line-search':
      return new LineSearchDescent(problem, u0, { initialStep: settings.stepSize }, stop);
    case 'momentum':
      return new Momentum(
        problem,
        u0,
        { stepSize: settings.stepSize, momentum: settings.momentum, variant: 'nesterov' },
        stop,
      );
    case 'adam':
      return new Adam(problem, u0, { learningRate: settings.stepSize }, stop);
    case 'gauss-newton':
      return new GaussNewton(problem, u0, {}, stop);
    case 'lbfgs':
      return new Lbfgs(
        problem,
        u0,
        {
          initialStep: settings.stepSize,
          ...(problem.system.lbfgsCurvature !== undefined
            ? { curvature: problem.system.lbfgsCurvature }
            : {}),
        },
        stop,
      );
  }
}

/**
 * Runs `optimizer` to its stop. `onIteration` sees iteration 0 (the initial guess) and every
 * iteration after it, with the optimizer's live buffers (copy what you keep).
 */
export function runToStop(optimizer: Optimizer, onIteration?: (o: Optimizer) => void): OptimizeResult {
  onIteration?.(optimizer);
  while (optimizer.stopReason === null) {
    const before = optimizer.iteration;
    optimizer.step();
    if (optimizer.iteration !== before) onIteration?.(optimizer);
  }
  return {
    controls: Float64Array.from(optimizer.u),
    objective: optimizer.objective,
    gradient: Float64Array.from(optimizer.gradient),
    gradientNorm: optimizer.gradientNorm,
    iterations: optimizer.iteration,
    stop: optimizer.stopReason,
    detail: optimizer.stopDetail,
  };
}
