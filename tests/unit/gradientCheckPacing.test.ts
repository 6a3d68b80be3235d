/**
 * The worker's gradient cross-checks are paced by their own cost (shapeCache.ts GradientChecks): a
 * check that costs several evaluations (the smoke's, along one direction: a tangent pass and a few
 * simulations) waits gradientCheckCostFactor times that cost, not just gradientCheckIntervalMs, so
 * the checks cannot take most of the worker's time. A cheap check keeps the 250 ms interval.
 * The clock is fake: it advances `costMs` while a check runs (between its two readings), so a check
 * "costs" what the test says.
 */
import { describe, expect, it } from 'vitest';
import { Problem, createOptimizer, lectureScenario } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import { smokeScenario } from '../../src/core/systems/smoke/presets.ts';
import { newRun } from '../../src/worker/run.ts';
import { SOLVER_SETTINGS } from '../../src/worker/settings.ts';
import { GradientChecks } from '../../src/worker/shapeCache.ts';

/** When each update of the checks recomputed them, on frames every `frameMs` for `totalMs`. */
function checkTimes(s: Scenario, costMs: number, frameMs: number, totalMs: number): number[] {
  const problem = new Problem(s);
  const optimizer = createOptimizer(problem, problem.initialControls(), s.optimizer);
  const run = newRun(1, problem, optimizer, 4, 100);
  let clock = 0;
  let reads = 0;
  // Every second reading of the clock is the end of a check: it has cost costMs by then.
  const now = (): number => (reads++ % 2 === 1 ? (clock += costMs) : clock);
  const checks = new GradientChecks(SOLVER_SETTINGS, now);
  const times: number[] = [];
  for (let t = 0; t <= totalMs; t += frameMs) {
    clock = Math.max(clock, t);
    const before = checks.checks;
    checks.update(run, clock);
    if (checks.checks !== before) times.push(t);
    run.framesSent++;
  }
  return times;
}

describe('the gradient cross-checks are paced by their cost', () => {
  it('a 300 ms check (the smoke at n = 64) waits 20 times its cost, 6 s, not 250 ms', () => {
    const s = smokeScenario({
      name: 'small smoke',
      steps: 6,
      params: { cells: 10 },
      start: [0.45, 0.5],
      keyframes: [{ step: 6, position: [0.6, 0.5], velocity: null, weight: 1, shape: 'puff' }],
    });
    const times = checkTimes(s, 300, 200, 20_000);
    expect(SOLVER_SETTINGS.gradientCheckCostFactor).toBe(20);
    expect(times.length).toBeGreaterThan(1);
    for (let k = 1; k < times.length; k++) expect(times[k]! - times[k - 1]!).toBeGreaterThanOrEqual(6000);
    // And the checks of a slow shape still refresh: at most 6 s and one frame apart.
    for (let k = 1; k < times.length; k++) expect(times[k]! - times[k - 1]!).toBeLessThanOrEqual(6600);
  });

  it('a cheap check (the lecture, a fraction of a ms) keeps the 250 ms interval', () => {
    const times = checkTimes(lectureScenario(), 0.01, 50, 2000);
    expect(times[0]).toBe(0);
    for (let k = 1; k < times.length; k++) expect(times[k]! - times[k - 1]!).toBe(250);
  });
});
