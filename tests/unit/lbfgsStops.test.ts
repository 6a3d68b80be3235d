/**
 * L-BFGS stops when it should and starts where it should (src/core/optimizers/lbfgs.ts): with the
 * gradient test out of reach by round-off it stops after a probe of two trials, saying so, instead of
 * spending two line searches of 30 trials on differences of round-off, and where the steps only
 * promise less than round-off but gain it (a stiff rope) it goes on; and its first trial along -g is 2 phi / |g|^2
 * (the zero-residual parabola's minimizer) when the scenario's step size is 1000 times off that scale,
 * so the first search on the rope's hang needs one evaluation instead of six. Counts are bounded above.
 */
import { describe, expect, test } from 'vitest';
import { Problem, createOptimizer, presetById, runToStop } from '../../src/core/index.ts';
import type { Scenario, Lbfgs } from '../../src/core/index.ts';

const preset = (id: string): Scenario => presetById(id)!.scenario();

/** Runs L-BFGS to its stop; returns it and the evaluations made after its last accepted step. */
function lbfgs(s: Scenario): { o: Lbfgs; afterLast: number; firstSearch: number } {
  s.optimizer = { ...s.optimizer, method: 'lbfgs' };
  const problem = new Problem(s);
  const o = createOptimizer(problem, problem.initialControls(), s.optimizer) as Lbfgs;
  let atLast = 0;
  let firstSearch = 0;
  runToStop(o, (q) => {
    if (q.iteration === 1) firstSearch = (q as Lbfgs).lastSearch.evaluations;
    atLast = q.evaluations;
  });
  return { o, afterLast: o.evaluations - atLast, firstSearch };
}

describe('L-BFGS stops when no step can lower phi beyond round-off', () => {
  test('the point mass with forces and effort 0.05 (a compromise): a probe of 2 evaluations, then the stop', () => {
    const s = preset('god-forces');
    s.controls = 'forces';
    s.effort = 0.05;
    const { o, afterLast } = lbfgs(s);
    // Before the round-off stop: 122 evaluations, the last 60 after the last accepted step (iteration
    // 13) in two line searches that compared round-off. Now the quasi-Newton step's predicted decrease
    // |g^T d| and the steepest-descent model's gamma |g|^2 are below 1e-10 phi there, so the search is
    // a probe of 2 trials; neither flattens the slope nor lowers phi beyond round-off, and it stops.
    expect(afterLast).toBeLessThanOrEqual(2);
    expect(o.evaluations).toBeLessThanOrEqual(20);
    // One probe passed before: iteration 13's step promised 3.1e-13 and gained 2.0e-13 (Wolfe).
    expect(o.roundOffProbesPassed).toBe(1);
    expect(o.stopReason).toBe('converged');
    expect(o.compromise).toBe('effort');
    expect(o.stopDetail).toMatch(
      /^converged at iteration \d+ to a compromise \(the effort term .*\): no step can lower the objective beyond round-off: the quasi-Newton step predicts a decrease of at most \S+, below the objective's round-off \S+ \(1e-10 of 240\.209\), and [12] evaluations? along it found no step that flattens the slope or lowers the objective by more, so the gradient test \|g\| = \S+ is out of reach$/,
    );
    // The same optimum as the gradient test's stop, to round-off.
    expect(Math.abs(o.objective - 240.20941299806367)).toBeLessThan(1e-8);
  });

  test('a stiff rope (M = 32, N = 1,000, forces) whose steps promise less than round-off goes on', () => {
    // The hang at 32 particles, keyed on the middle one at four times: 64,000 controls, curvatures
    // orders of magnitude apart. At iteration 80 the quasi-Newton step predicted 8.8e-10 against
    // phi's round-off 5.0e-9 (1e-10 of 50.45), and the stop on that prediction alone called it
    // "out of reach by round-off" with |g| = 32 while the Gauss-Newton model reaches 0.197. The probe
    // finds a Wolfe point there (and at every later such step): the run goes on to its limit.
    const hang = preset('rope-hang');
    const s: Scenario = {
      ...hang,
      steps: 1000,
      params: { ...hang.params, particles: 32 },
      keyframes: [250, 500, 750, 1000].map((step) => ({ ...hang.keyframes[0]!, step, body: 15 })),
      optimizer: { ...hang.optimizer, maxIterations: 120 },
    };
    const { o } = lbfgs(s);
    expect(o.stopDetail).not.toMatch(/round-off/);
    expect(o.stopReason).toBe('iteration-limit');
    expect(o.iteration).toBe(120);
    expect(o.roundOffProbesPassed).toBeGreaterThan(0);
    // Below where the early stop left it (50.45276868).
    expect(o.objective).toBeLessThan(50.4525);
  });

  test('a stop at a kink is still a stall, not round-off, and found in a few trials (two bounces)', () => {
    const { o, afterLast } = lbfgs(preset('two-bounces'));
    expect(o.stopReason).toBe('stalled');
    expect(o.stopDetail).not.toMatch(/round-off/);
    // Before: 60 evaluations after the last accepted step (iteration 7), each search shrinking its
    // step to 1e-24 while phi rose by 2.7e-3 t along the quasi-Newton direction and 6.3e-3 t along
    // -g, straight: a slope that jumps at t = 0+. Two rises 100 times apart at the same rate per unit
    // step end each search (KINK_SHRINK): 9 evaluations, 52 in all (was 103).
    expect(afterLast).toBeLessThanOrEqual(10);
    expect(o.evaluations).toBeLessThanOrEqual(55);
    expect(o.stopDetail).toMatch(/rises in proportion to the step down to \S+, .* \(a kink at this point\)/);
  });
});

describe("L-BFGS's first trial: the scenario's step, or 2 phi / |g|^2 when that is 1000 times off", () => {
  test('the rope hang (0.01 against t* = 2660): the first line search takes 1 evaluation, not 6', () => {
    const { o, firstSearch } = lbfgs(preset('rope-hang'));
    expect(firstSearch).toBeLessThanOrEqual(2);
    expect(o.stopReason).toBe('converged');
    // Its last forty steps promise less than 1e-10 of phi and each gains what it promised (strong
    // Wolfe at the first trial): the gradient test is within reach, and it is what stops the run.
    expect(o.stopDetail).toMatch(/the gradient vanished/);
    expect(o.roundOffProbesPassed).toBeGreaterThan(0);
    expect(o.evaluations).toBeLessThanOrEqual(180);
  });

  test('a step within the range is the first trial as given (the rope whip: 0.01 against t* = 2.07)', () => {
    const { o, firstSearch } = lbfgs(preset('rope-whip'));
    expect(firstSearch).toBe(3);
    expect(o.iteration).toBe(18);
    expect(o.objective).toBeLessThan(1e-18);
  });
});
