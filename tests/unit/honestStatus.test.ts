/**
 * A stop says what it is (the core's half of the app's honest status): a compromise only with
 * evidence of a stationary point with a nonzero residual (stallEvidence.ts), else "stalled"; a
 * diverged run names the iteration it keeps.
 */
import { describe, expect, test } from 'vitest';
import {
  COMPROMISE_REACH,
  Problem,
  STATIONARY_COSINE,
  createOptimizer,
  presetById,
  runToStop,
} from '../../src/core/index.ts';
import type { Optimizer, Scenario } from '../../src/core/index.ts';

function run(scenario: Scenario): { problem: Problem; optimizer: Optimizer } {
  const problem = new Problem(scenario);
  const optimizer = createOptimizer(problem, problem.initialControls(), scenario.optimizer);
  runToStop(optimizer);
  return { problem, optimizer };
}

const preset = (id: string): Scenario => presetById(id)!.scenario();

describe('a stop is called a compromise only with evidence', () => {
  test('L-BFGS at the two-bounces kink is stalled, not a compromise: Gauss-Newton meets the keyframe', () => {
    const s = preset('two-bounces');
    s.optimizer.method = 'lbfgs';
    const { optimizer: o } = run(s);
    expect(o.stopReason).toBe('stalled');
    expect(o.compromise).toBeNull();
    expect(o.objective).toBeCloseTo(0.0754569, 6);
    expect(o.stopDetail).toMatch(/^stalled at iteration 7: the L-BFGS line search stalled/);
    expect(o.stopDetail).toMatch(/This is no compromise/);
    expect(o.stopDetail).not.toMatch(/cannot all be met/);
    // The linearized residuals reach (nearly) zero from the stalled iterate, and r is far from
    // orthogonal to J's range.
    expect(o.stallEvidence!.solved).toBe(true);
    expect(o.stallEvidence!.linearizedObjective).toBeLessThan(1e-20);
    expect(o.stallEvidence!.cosine).toBeGreaterThan(0.1);
    const gn = run(preset('two-bounces')).optimizer;
    expect(gn.stopReason).toBe('converged');
    expect(gn.objective).toBeLessThan(1e-20);
  });

  test('GD with a line search on two bounces also stalls (not a compromise)', () => {
    const s = preset('two-bounces');
    s.optimizer.method = 'gd-line-search';
    s.optimizer.maxIterations = 1000;
    const { optimizer: o } = run(s);
    expect(o.stopReason).toBe('stalled');
    expect(o.stopDetail).not.toMatch(/stationary point/);
  });

  test('a target out of reach of explicit Euler with drag: the stall is a compromise (r is orthogonal to J)', () => {
    const s = preset('drag');
    s.keyframes = [{ step: 40, position: [20, 0], velocity: null, weight: 1 }];
    s.optimizer.method = 'gauss-newton';
    s.optimizer.maxIterations = 500;
    const { optimizer: o } = run(s);
    expect(o.stopReason).toBe('converged');
    // One keyframe: named out of reach, not "the keyframes cannot all be met at once".
    expect(o.compromise).toBe('reach');
    expect(o.stopDetail).toMatch(/to a compromise \(the keyframe is out of reach from here: /);
    expect(o.stopDetail).toMatch(/Gauss-Newton stalled/);
    // Stationary by the cosine although the linear model, along J's nearly singular direction, reaches 2e-11.
    expect(o.stallEvidence!.cosine).toBeLessThan(STATIONARY_COSINE);
    expect(o.stallEvidence!.linearizedObjective).toBeLessThan(1e-6);
  });

  test('the egg into a cup: Gauss-Newton stalls where the linear model removes under 10 %: the effort compromise', () => {
    const { optimizer: o } = run(preset('egg-cup'));
    expect(o.stopReason).toBe('converged');
    expect(o.compromise).toBe('effort');
    const e = o.stallEvidence!;
    expect(e.solved).toBe(true);
    expect(e.cosine).toBeGreaterThan(STATIONARY_COSINE);
    expect(e.linearizedObjective).toBeGreaterThan((1 - COMPROMISE_REACH) * o.objective);
  });

  test('a vanished gradient above zero is a compromise as before (the compromise preset, rope hang)', () => {
    const c = run(preset('compromise')).optimizer;
    expect(c.stopReason).toBe('converged');
    expect(c.compromise).toBe('keyframes');
    expect(c.stallEvidence).toBeNull();
  });

  test('a restart clears the evidence', () => {
    const s = preset('two-bounces');
    s.optimizer.method = 'lbfgs';
    const { problem, optimizer: o } = run(s);
    expect(o.stallEvidence).not.toBeNull();
    o.restart(problem.initialControls());
    expect(o.stallEvidence).toBeNull();
    expect(o.stopReason).toBeNull();
  });
});

describe('a diverged run names the iterate it keeps', () => {
  test('the unstable preset diverges at iteration 9 and keeps iteration 0', () => {
    const { optimizer: o } = run(preset('unstable'));
    expect(o.stopReason).toBe('diverged');
    expect(o.iteration).toBe(9);
    expect(o.shownIteration).toBe(0);
    expect(o.objective).toBeCloseTo(100.84, 10);
  });

  test('a converging run shows its last iteration', () => {
    const { optimizer: o } = run(preset('lecture'));
    expect(o.shownIteration).toBe(o.iteration);
  });
});
