/**
 * The optimizers of the core against numbers worked out by hand: on the lecture's example
 * (linear residual r = (9 u1 - 16, 9 u2 - 352.8), J = 9 I, Hessian 162 I, optimum u* = (16/9, 39.2)),
 * on the drag preset (a target that cannot be reached: the optimum is a compromise) and a reachable
 * variant of it, and on per-step god forces (linear without drag, so Gauss-Newton's one step is the
 * optimum the others are measured against).
 */
import { describe, expect, test } from 'vitest';
import {
  allFinite,
  Adam,
  GaussNewton,
  GradientDescent,
  Lbfgs,
  LineSearchDescent,
  Momentum,
  Problem,
  StabilityEstimator,
  createOptimizer,
  lectureScenario,
  presetById,
  runToStop,
} from '../../src/core/index.ts';
import type {
  OptimizeResult,
  Optimizer,
  OptimizerSettings,
  Scenario,
  StopCriteria,
} from '../../src/core/index.ts';

const U_STAR = [16 / 9, 39.2];

function solve(
  scenario: Scenario,
  settings: Partial<OptimizerSettings>,
  criteria: Partial<StopCriteria> = {},
): { problem: Problem; optimizer: Optimizer; result: OptimizeResult; objectives: number[] } {
  const problem = new Problem(scenario);
  const optimizer = createOptimizer(
    problem,
    problem.initialControls(),
    { ...scenario.optimizer, ...settings },
    criteria,
  );
  const objectives: number[] = [];
  const result = runToStop(optimizer, (o) => objectives.push(o.objective));
  return { problem, optimizer, result, objectives };
}

function expectMonotone(objectives: number[]): void {
  for (let k = 1; k < objectives.length; k++) expect(objectives[k]!).toBeLessThanOrEqual(objectives[k - 1]!);
}

/**
 * The drag preset's physics (drag 0.02, wind (-5, 0), dt 0.25, 40 steps, start (10, 25)) with the target
 * (40, 0) at step 40, which explicit Euler cannot reach: the optimum is a compromise. (The preset
 * itself puts the keyframe at step 20, where it is reachable.)
 */
const dragScenario = (): Scenario => {
  const s = presetById('drag')!.scenario();
  return { ...s, keyframes: [{ step: 40, position: [40, 0], velocity: null, weight: 1 }] };
};
/**
 * The god-forces preset's layout ('both' controls, keyframes at steps 20, 40 and 60, the last with a
 * velocity) with effort 0.01, where the effort term dominates the optimum (the numbers below).
 */
const forcesScenario = (): Scenario => ({ ...presetById('god-forces')!.scenario(), effort: 0.01 });

describe('fixed-step gradient descent against the stability limit 1/81', () => {
  test('the stability estimator gives 2 / lambda_max = 2 / 162 = 1/81 on the lecture', () => {
    const p = new Problem(lectureScenario());
    const estimator = new StabilityEstimator(p);
    expect(estimator.largestEigenvalue(p.initialControls())).toBeCloseTo(162, 10);
    expect(estimator.limit(p.initialControls())).toBeCloseTo(1 / 81, 14);
  });

  test('step 0.0123 < 1/81 converges (error factor 1 - 0.0123 * 162 = -0.9926 per iteration)', () => {
    const { result } = solve(lectureScenario(), { method: 'gd', stepSize: 0.0123, maxIterations: 5000 });
    expect(result.stop).toBe('converged');
    expect(result.objective).toBeLessThan(1e-18);
    expect(result.controls[0]).toBeCloseTo(U_STAR[0]!, 8);
    expect(result.controls[1]).toBeCloseTo(U_STAR[1]!, 8);
  });

  test('step 0.0124 > 1/81 diverges (factor -1.0088), keeping the best iterate, not the blown-up one', () => {
    const { result } = solve(lectureScenario(), { method: 'gd', stepSize: 0.0124, maxIterations: 5000 });
    expect(result.stop).toBe('diverged');
    // |1 - 0.0124 * 162| = 1.0088 > 1: phi grows every step from phi_0 = 100.84, so the best is the start.
    expect(result.detail).toMatch(
      /grew from 100\.840 to [0-9.e+]+; kept the best iterate, iteration 0 \(objective 100\.840\)/,
    );
    expect(result.objective).toBe(100.83999999999963);
    expect(Array.from(result.controls)).toEqual([1, 40]);
    expect(allFinite(result.controls)).toBe(true);
  });
});

describe('Gauss-Newton / Levenberg-Marquardt', () => {
  test('reaches the lecture target in exactly one iteration', () => {
    const { problem, optimizer, result } = solve(lectureScenario(), { method: 'gauss-newton' });
    expect(optimizer).toBeInstanceOf(GaussNewton);
    expect(result.stop).toBe('converged');
    expect(result.iterations).toBe(1);
    expect(result.objective).toBeLessThan(1e-18);
    expect(Math.abs(problem.x[4 * 9]! - 16)).toBeLessThan(1e-9);
    expect(Math.abs(problem.x[4 * 9 + 1]! - 0)).toBeLessThan(1e-9);
    expect(result.controls[0]).toBeCloseTo(U_STAR[0]!, 12);
    expect(result.controls[1]).toBeCloseTo(U_STAR[1]!, 12);
    const gn = optimizer as GaussNewton;
    expect(gn.lastCgIterations).toBe(1); // A = 81 I: one CG iteration is exact
    expect(gn.damping).toBe(0);
    expect(gn.lastRejections).toBe(0);
  });

  test('per-step forces (linear residuals): one iteration to the least-squares optimum', () => {
    const { result, optimizer } = solve(forcesScenario(), { method: 'gauss-newton' });
    expect(result.stop).toBe('converged');
    expect(result.iterations).toBe(1);
    // The optimum balances the keyframes against the effort 0.01 sum |a_i|^2; it is a stationary point.
    expect(result.objective).toBeCloseTo(53.83088524, 6);
    expect(result.gradientNorm).toBeLessThan(1e-10 * optimizer.initialGradientNorm);
  });

  test('per-step forces at N = 100,000 (nu = 200,002): one iteration, a few CG iterations', () => {
    const base = forcesScenario();
    const n = 100_000;
    const scenario: Scenario = {
      ...base,
      steps: n,
      dt: (base.dt * base.steps) / n,
      keyframes: base.keyframes.map((k) => ({ ...k, step: Math.round((k.step * n) / base.steps) })),
    };
    const { result, optimizer } = solve(scenario, { method: 'gauss-newton', maxIterations: 3 });
    expect(optimizer.problem.nu).toBe(2 * n + 2);
    expect(result.stop).toBe('converged');
    expect(result.iterations).toBe(1);
    expect(result.gradientNorm).toBeLessThan(1e-10 * optimizer.initialGradientNorm);
    expect((optimizer as GaussNewton).cgIterations).toBeLessThan(20);
  });

  test('drag (nonlinear): reaches the reachable target (40, 0) at step 20 in a few iterations', () => {
    const s = dragScenario();
    s.keyframes = [{ ...s.keyframes[0]!, step: 20 }];
    const { result, objectives } = solve(s, { method: 'gauss-newton' });
    expect(result.stop).toBe('converged');
    expect(result.objective).toBeLessThan(1e-18);
    expect(result.iterations).toBeLessThanOrEqual(8);
    expectMonotone(objectives);
  });

  test('drag, unreachable target: rejects and damps, never raises phi, stops stalled at a compromise', () => {
    const s = dragScenario();
    s.keyframes = [{ ...s.keyframes[0]!, position: [20, 0] }];
    const { result, objectives, optimizer } = solve(s, { method: 'gauss-newton', maxIterations: 500 });
    expectMonotone(objectives);
    expect(result.stop).toBe('converged');
    expect(result.detail).toMatch(/stalled/);
    expect(result.objective).toBeCloseTo(4683.01, 1);
    expect(result.gradientNorm).toBeLessThan(1e-8 * optimizer.initialGradientNorm);
  });
});

describe('gradient descent with Armijo line search', () => {
  test('lecture: first step is the table (trial 0.01 accepted), then never increases, converges', () => {
    const { result, objectives, optimizer } = solve(lectureScenario(), { method: 'gd-line-search' });
    expect(optimizer).toBeInstanceOf(LineSearchDescent);
    expect(objectives[0]).toBeCloseTo(100.84, 10);
    expect(objectives[1]).toBeCloseTo(38.762896, 10);
    expectMonotone(objectives);
    expect(result.stop).toBe('converged');
    expect(result.objective).toBeLessThan(1e-18);
    expect(result.controls[0]).toBeCloseTo(U_STAR[0]!, 8);
    // Each later iteration tries 2 * 0.01 (factor 1 - 3.24: rejected), then 0.01: 2 trials.
    const ls = optimizer as LineSearchDescent;
    expect(ls.lastStep).toBe(0.01);
    expect(ls.evaluations).toBe(result.iterations + 1);
    expect(ls.objectiveEvaluations).toBe(1 + 2 * (result.iterations - 1));
  });

  test('an absurd first trial step is halved instead of diverging', () => {
    const { result, objectives } = solve(lectureScenario(), { method: 'gd-line-search', stepSize: 1e6 });
    expectMonotone(objectives);
    expect(result.stop).toBe('converged');
    expect(result.objective).toBeLessThan(1e-18);
  });

  test('drag preset (target (40, 0) at step 40 is out of reach): monotone descent to a stationary compromise', () => {
    const { result, objectives, problem } = solve(
      dragScenario(),
      { method: 'gd-line-search', maxIterations: 5000 },
      { gradientTolerance: 1e-8 },
    );
    expectMonotone(objectives);
    expect(objectives[0]).toBeCloseTo(18067.69434, 4);
    expect(result.stop).toBe('converged');
    expect(result.detail).toMatch(/gradient vanished/);
    // The discrete model cannot bring the ball back to y = 0 at t = 10 s: a residual of 75.7 m stays.
    expect(result.objective).toBeCloseTo(5729.4523, 3);
    expect(problem.keyframeErrors()[0]).toBeCloseTo(75.693, 2);
  });

  test('drag, reachable target (40, 0) at step 20: small objective', () => {
    const s = dragScenario();
    s.keyframes = [{ ...s.keyframes[0]!, step: 20 }];
    const { result, objectives } = solve(s, { method: 'gd-line-search' });
    expectMonotone(objectives);
    expect(result.stop).toBe('converged');
    expect(result.objective).toBeLessThan(1e-15);
  });

  test("per-step forces ('both', effort 0.01, 3 keyframes): within 1e-3 of Gauss-Newton's optimum", () => {
    const { result, objectives } = solve(forcesScenario(), { method: 'gd-line-search', maxIterations: 3000 });
    expectMonotone(objectives);
    expect(objectives[0]).toBeCloseTo(19400.99, 1);
    expect(result.objective).toBeGreaterThanOrEqual(53.83088524 - 1e-6);
    expect((result.objective - 53.83088524) / 53.83088524).toBeLessThan(1e-3);
  });

  test('round-off stall: with the tolerances off it stops "converged" (stalled), keeping the iterate', () => {
    const p = new Problem(lectureScenario());
    const ls = new LineSearchDescent(
      p,
      p.initialControls(),
      { initialStep: 0.01 },
      { objectiveTolerance: 0, gradientTolerance: 0, maxIterations: 10_000 },
    );
    const result = runToStop(ls);
    expect(result.stop).toBe('converged');
    expect(result.detail).toMatch(/line search stalled/);
    expect(result.iterations).toBeLessThan(200);
    expect(result.objective).toBeLessThan(1e-24);
    const kept = Float64Array.from(ls.u);
    expect(ls.step()).toBe('converged');
    expect(ls.u).toEqual(kept);
  });
});

describe('momentum', () => {
  test('Nesterov (eta 0.005, beta 0.5) reaches 1e-6 on the lecture in 9 iterations', () => {
    const { result, optimizer } = solve(
      lectureScenario(),
      { method: 'momentum', stepSize: 0.005, momentum: 0.5, maxIterations: 100 },
      { objectiveTolerance: 1e-6 },
    );
    expect(optimizer).toBeInstanceOf(Momentum);
    expect((optimizer as Momentum).variant).toBe('nesterov');
    expect(result.stop).toBe('converged');
    expect(result.iterations).toBe(9);
    expect(result.objective).toBeLessThan(1e-6);
  });

  test('heavy ball (eta 0.001, beta 0.9) also converges; first step equals GD (v_1 = g_0)', () => {
    const p = new Problem(lectureScenario());
    const hb = new Momentum(
      p,
      p.initialControls(),
      { stepSize: 0.001, momentum: 0.9, variant: 'heavy-ball' },
      { objectiveTolerance: 1e-6, maxIterations: 1000 },
    );
    hb.step();
    expect(hb.u[0]).toBeCloseTo(1 + 0.001 * 126, 12);
    expect(hb.u[1]).toBeCloseTo(40 - 0.001 * 129.6, 12);
    const result = runToStop(hb);
    expect(result.stop).toBe('converged');
    expect(result.objective).toBeLessThan(1e-6);
  });

  test('an absurd step (1, beta 0.9) diverges with finite controls', () => {
    const { result } = solve(lectureScenario(), { method: 'momentum', stepSize: 1, momentum: 0.9 });
    expect(result.stop).toBe('diverged');
    expect(allFinite(result.controls)).toBe(true);
  });
});

describe('Adam', () => {
  test('learning rate 0.1 reaches 1e-6 on the lecture within 1000 iterations; first step is lr * sign(g)', () => {
    const p = new Problem(lectureScenario());
    const adam = new Adam(p, p.initialControls(), { learningRate: 0.1 }, { objectiveTolerance: 1e-6 });
    adam.step();
    // k = 1: m̂ = g, v̂ = g^2, so the step is lr g / (|g| + 1e-8) ≈ lr sign(g).
    expect(adam.u[0]).toBeCloseTo(1 + 0.1, 8);
    expect(adam.u[1]).toBeCloseTo(40 - 0.1, 8);
    const result = runToStop(adam);
    expect(result.stop).toBe('converged');
    expect(result.iterations).toBeLessThan(1000);
    expect(result.objective).toBeLessThan(1e-6);
    expect(result.controls[0]).toBeCloseTo(U_STAR[0]!, 3);
    expect(result.controls[1]).toBeCloseTo(U_STAR[1]!, 3);
  });

  test('createOptimizer builds Adam with the scenario step as its learning rate', () => {
    const { optimizer, result } = solve(
      lectureScenario(),
      { method: 'adam', stepSize: 0.05 },
      { objectiveTolerance: 1e-6 },
    );
    expect(optimizer).toBeInstanceOf(Adam);
    expect((optimizer as Adam).learningRate).toBe(0.05);
    expect(result.stop).toBe('converged');
  });
});

describe('every optimizer', () => {
  const methods: OptimizerSettings['method'][] = [
    'gd',
    'gd-line-search',
    'momentum',
    'adam',
    'gauss-newton',
    'lbfgs',
  ];

  test.each(methods)('%s is deterministic: two runs give identical numbers', (method) => {
    const settings = { method, stepSize: method === 'adam' ? 0.1 : 0.005, momentum: 0.5, maxIterations: 50 };
    const a = solve(forcesScenario(), settings);
    const b = solve(forcesScenario(), settings);
    expect(a.result.iterations).toBe(b.result.iterations);
    expect(a.objectives).toEqual(b.objectives);
    expect(Array.from(a.result.controls)).toEqual(Array.from(b.result.controls));
  });

  test.each(methods)('%s reuses its buffers across steps', (method) => {
    const p = new Problem(forcesScenario());
    const o = createOptimizer(p, p.initialControls(), {
      method,
      stepSize: method === 'adam' ? 0.1 : 0.001,
      momentum: 0.5,
      maxIterations: 20,
    });
    const { u, gradient } = o;
    const x = p.x;
    for (let k = 0; k < 5 && o.stopReason === null; k++) o.step();
    expect(o.u).toBe(u);
    expect(o.gradient).toBe(gradient);
    expect(p.x).toBe(x);
    expect(o.iteration).toBeGreaterThan(0);
  });

  test('gd and momentum: a step so large the objective overflows restores the last finite iterate', () => {
    for (const method of ['gd', 'momentum'] as const) {
      const { result } = solve(lectureScenario(), { method, stepSize: 1e300, momentum: 0.5 });
      expect(result.stop).toBe('diverged');
      expect(allFinite(result.controls)).toBe(true);
      expect(Number.isFinite(result.objective)).toBe(true);
    }
  });

  test('createOptimizer maps each method to its class', () => {
    const classes = [GradientDescent, LineSearchDescent, Momentum, Adam, GaussNewton, Lbfgs];
    methods.forEach((method, i) => {
      const p = new Problem(lectureScenario());
      const o = createOptimizer(p, p.initialControls(), { ...lectureScenario().optimizer, method });
      expect(o).toBeInstanceOf(classes[i]!);
      expect(o.method).toBe(method);
    });
  });
});
