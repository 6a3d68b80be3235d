// Fixed-step gradient descent on the lecture's example: the overshooting-but-converging regime of
// step 0.01, divergence above the stability limit 1/81 with the last finite iterate kept, the
// iteration limit, and the stability estimator against the exact Gauss-Newton eigenvalue.
import { describe, expect, test } from 'vitest';
import {
  GradientDescent,
  NX,
  Problem,
  StabilityEstimator,
  createOptimizer,
  lectureScenario,
  runToStop,
} from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';

function lectureGd(stepSize: number, criteria = {}): GradientDescent {
  const p = new Problem(lectureScenario());
  return new GradientDescent(p, p.initialControls(), { stepSize }, criteria);
}

describe('step 0.01 (the lecture)', () => {
  test('the gradient changes sign every iteration and the objective still falls', () => {
    const gd = lectureGd(0.01);
    let previousGradient = Float64Array.from(gd.gradient);
    let previousObjective = gd.objective;
    for (let k = 1; k <= 20; k++) {
      expect(gd.step()).toBeNull();
      expect(Math.sign(gd.gradient[0]!)).toBe(-Math.sign(previousGradient[0]!));
      expect(Math.sign(gd.gradient[1]!)).toBe(-Math.sign(previousGradient[1]!));
      // The error shrinks by |1 - 0.01 * 162| = 0.62 per step, the objective by 0.3844.
      expect(gd.objective / previousObjective).toBeCloseTo(0.62 * 0.62, 7);
      previousGradient = Float64Array.from(gd.gradient);
      previousObjective = gd.objective;
    }
  });

  test('converges onto the target', () => {
    const gd = lectureGd(0.01);
    const result = runToStop(gd);
    expect(result.stop).toBe('converged');
    const x = gd.problem.x;
    expect(Math.abs(x[NX * 9]! - 16)).toBeLessThan(1e-8);
    expect(Math.abs(x[NX * 9 + 1]!)).toBeLessThan(1e-8);
    // The exact answer: x_9 = 9 u1 = 16, y_9 = 9 u2 - 9.8 * 36 = 0.
    expect(result.controls[0]).toBeCloseTo(16 / 9, 9);
    expect(result.controls[1]).toBeCloseTo((9.8 * 36) / 9, 9);
  });

  test('the iteration limit stops a run and says so', () => {
    const result = runToStop(lectureGd(0.01, { maxIterations: 3 }));
    expect(result.stop).toBe('iteration-limit');
    expect(result.iterations).toBe(3);
    expect(result.objective).toBeCloseTo(5.7277357563, 9);
  });
});

describe('above the stability limit', () => {
  test('step 1/81 - 1e-4 converges, step 1/81 + 1e-4 diverges', () => {
    expect(runToStop(lectureGd(1 / 81 - 1e-4, { maxIterations: 20000 })).stop).toBe('converged');
    expect(runToStop(lectureGd(1 / 81 + 1e-4, { maxIterations: 20000 })).stop).toBe('diverged');
  });

  test('step 0.02 reports diverged with the iteration, keeping a finite iterate', () => {
    const gd = lectureGd(0.02);
    const result = runToStop(gd);
    expect(result.stop).toBe('diverged');
    // The objective grows by (1 - 0.02 * 162)^2 = 5.0176 per step: past 1e6 x after 9 steps.
    expect(result.iterations).toBe(9);
    expect(result.detail).toMatch(/diverged at iteration 9/);
    expect(result.objective).toBeCloseTo(100.84, 10); // the best iterate: the initial guess (1, 40)
    expect(Number.isFinite(result.objective)).toBe(true);
    for (const v of result.controls) expect(Number.isFinite(v)).toBe(true);
    for (const v of gd.problem.x) expect(Number.isFinite(v)).toBe(true);
  });

  test('when the objective overflows, the best iterate of the run is restored', () => {
    const gd = lectureGd(0.02, { divergenceFactor: Infinity, maxIterations: 100000 });
    const result = runToStop(gd);
    expect(result.stop).toBe('diverged');
    expect(result.detail).toMatch(/non-finite; kept the best iterate, iteration 0 /);
    // phi grows by 5.0176 per step from phi_0 = 100.84 (u = (1, 40)): the initial guess is the best.
    expect(result.objective).toBeCloseTo(100.84, 10);
    expect(Array.from(result.controls)).toEqual([1, 40]);
    for (const v of result.controls) expect(Number.isFinite(v)).toBe(true);
    // The problem's trajectory is that of the kept iterate.
    expect(gd.problem.value(gd.u)).toBe(result.objective);
  });
});

describe('stability limit', () => {
  test('is 1/81 on the lecture example', () => {
    const p = new Problem(lectureScenario());
    expect(new StabilityEstimator(p).limit(p.initialControls())).toBeCloseTo(1 / 81, 12);
  });

  test('matches the exact largest eigenvalue of 2 J^T J with drag', () => {
    const s: Scenario = {
      ...lectureScenario(),
      dt: 0.25,
      steps: 36,
      params: { gravity: 9.8, drag: 0.05, wind: [-3, 1] },
    };
    const p = new Problem(s);
    const u = p.initialControls();
    p.value(u);
    // Build J (m x 2) column by column from J e_j, then the 2x2 matrix 2 J^T J and its top eigenvalue.
    const m = p.residualCount;
    const cols = [0, 1].map((j) =>
      p.residualJvp(Float64Array.from([j === 0 ? 1 : 0, j === 1 ? 1 : 0]), new Float64Array(m)),
    );
    const dot = (a: Float64Array, b: Float64Array) => a.reduce((s2, v, i) => s2 + v * b[i]!, 0);
    const a = 2 * dot(cols[0]!, cols[0]!);
    const b = 2 * dot(cols[0]!, cols[1]!);
    const d = 2 * dot(cols[1]!, cols[1]!);
    const lambdaMax = (a + d) / 2 + Math.sqrt(((a - d) / 2) ** 2 + b * b);
    expect(new StabilityEstimator(p).largestEigenvalue(u, 60)).toBeCloseTo(lambdaMax, 6);
  });
});

describe('compromise', () => {
  test('two keyframes that disagree converge to their midpoint and say it is a compromise', () => {
    const s: Scenario = {
      ...lectureScenario(),
      keyframes: [
        { step: 9, position: [16, 0], velocity: null, weight: 1 },
        { step: 9, position: [20, 10], velocity: null, weight: 1 },
      ],
    };
    const p = new Problem(s);
    const gd = new GradientDescent(p, p.initialControls(), { stepSize: 0.005 });
    const result = runToStop(gd);
    expect(result.stop).toBe('converged');
    expect(gd.isCompromise()).toBe(true);
    expect(result.detail).toMatch(/compromise/);
    // The optimum puts x_9 at the midpoint (18, 5): each keyframe misses by sqrt(4 + 25).
    expect(p.x[NX * 9]).toBeCloseTo(18, 6);
    expect(p.x[NX * 9 + 1]).toBeCloseTo(5, 6);
    const errors = p.keyframeErrors();
    expect(errors[0]).toBeCloseTo(Math.sqrt(29), 6);
    expect(errors[1]).toBeCloseTo(Math.sqrt(29), 6);
    expect(result.objective).toBeCloseTo(58, 6);
  });

  test('the lecture is not a compromise', () => {
    const gd = lectureGd(0.01);
    runToStop(gd);
    expect(gd.isCompromise()).toBe(false);
  });
});

describe('compromise and divergence wording across optimizers', () => {
  const compromise = (): Scenario => ({
    ...lectureScenario(),
    keyframes: [
      { step: 9, position: [16, 0], velocity: null, weight: 1 },
      { step: 9, position: [20, 10], velocity: null, weight: 1 },
    ],
  });

  test('a stalled line search at a compromise says so', () => {
    const p = new Problem(compromise());
    const r = runToStop(
      createOptimizer(p, p.initialControls(), { ...compromise().optimizer, method: 'gd-line-search' }),
    );
    expect(r.stop).toBe('converged');
    expect(r.detail).toMatch(/to a compromise \(the keyframes cannot all be met at once/);
    expect(r.objective).toBeCloseTo(58, 6);
  });

  test('when the effort term dominates, the message names it', () => {
    const s: Scenario = {
      ...lectureScenario(),
      controls: 'forces',
      effort: 10,
      gradient: 'adjoint',
      optimizer: { ...lectureScenario().optimizer, method: 'gauss-newton' },
    };
    const p = new Problem(s);
    const r = runToStop(createOptimizer(p, p.initialControls(), s.optimizer));
    expect(r.stop).toBe('converged');
    expect(r.detail).toMatch(/the effort term .* outweighs the keyframe misses/);
  });

  test('Adam started next to the optimum does not read its first step as divergence', () => {
    const p = new Problem(lectureScenario());
    const near = Float64Array.from([16 / 9 + 1e-7, 39.2 - 1e-7]);
    const r = runToStop(
      createOptimizer(p, near, {
        ...lectureScenario().optimizer,
        method: 'adam',
        stepSize: 0.1,
        maxIterations: 5000,
      }),
    );
    expect(r.stop).toBe('converged');
    expect(r.objective).toBeLessThan(1e-6);
  });
});

test('a keyframe at step 0 away from the start is explained as such', () => {
  const s: Scenario = {
    ...lectureScenario(),
    keyframes: [{ step: 0, position: [16, 0], velocity: null, weight: 1 }],
  };
  const p = new Problem(s);
  const r = runToStop(new GradientDescent(p, p.initialControls(), { stepSize: 0.01 }));
  expect(r.stop).toBe('converged');
  expect(r.iterations).toBe(0);
  expect(r.detail).toMatch(
    /keyframe 1 is at step 0 and asks to move the start position, which no control changes/,
  );
});
