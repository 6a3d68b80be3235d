// The lesson panel's numbers and the predicted arc (src/core/lesson.ts): the lecture's iteration 1
// to the printed digit (objective 38.762896, chain rule 2 · 4.34 · 9 = 78.12, the matrices of the
// slides), the recursion the panel writes out, the gradient shares adding up to the gradient, and
// the first-order prediction against a re-simulation (exact without drag) and finite differences.
import { describe, expect, test } from 'vitest';
import {
  ArcPrediction,
  GradientDescent,
  Problem,
  lectureScenario,
  lessonNumbers,
  lessonStep,
  maxPositionGap,
  presetById,
  simulate,
} from '../../src/core/index.ts';

import type { LessonNumbers, Scenario } from '../../src/core/index.ts';

/** The point mass's one body: positions at components 0 and 1 of the stride-4 state. */
const POINT_BODY = { x: 0, y: 1 };

/** The lesson at the lecture's iteration `k` (fixed-step GD from (1, 40)). */
function lectureLesson(
  k: number,
  focusStep: number | null = null,
): { lesson: LessonNumbers; problem: Problem } {
  const problem = new Problem(lectureScenario());
  const gd = new GradientDescent(problem, problem.initialControls(), { stepSize: 0.01 });
  for (let i = 0; i < k; i++) gd.step();
  const lesson = lessonNumbers(problem, gd.u, {
    iteration: gd.iteration,
    focusStep,
    gradient: gd.gradient,
    method: 'gd',
    stepSize: 0.01,
    previousControls: k > 0 ? gd.previousU : null,
    stabilityLimit: 2 / 162,
  });
  return { lesson, problem };
}

/** A row-major r x c matrix as rows. */
const rows = (m: number[], c: number): number[][] =>
  Array.from({ length: m.length / c }, (_, r) => m.slice(r * c, r * c + c));

describe('the lecture at iteration 1', () => {
  const { lesson } = lectureLesson(1);

  test('the objective term: (20.34 − 16)² + (−4.464 − 0)² = 38.762896', () => {
    expect(lesson.step).toBe(9);
    const kf = lesson.keyframes[0]!;
    expect(kf.step).toBe(9);
    expect(kf.state[0]).toBeCloseTo(20.34, 12);
    expect(kf.state[1]).toBeCloseTo(-4.464, 12);
    expect(kf.target.slice(0, 2)).toEqual([16, 0]);
    expect(kf.term).toBeCloseTo(38.762896, 10);
    expect(lesson.objective).toBeCloseTo(38.762896, 10);
    expect(lesson.effortTerm).toBe(0);
  });

  test('the matrices of the slides: dx_0/du, dx_i/dx_{i-1}, and dx_9/du = [[9,0],[0,9],[1,0],[0,1]]', () => {
    expect(rows(lesson.initialSensitivity, 2)).toEqual([
      [0, 0],
      [0, 0],
      [1, 0],
      [0, 1],
    ]);
    expect(rows(lesson.stateJacobian, 4)).toEqual([
      [1, 0, 1, 0],
      [0, 1, 0, 1],
      [0, 0, 1, 0],
      [0, 0, 0, 1],
    ]);
    expect(rows(lesson.sensitivity, 2)).toEqual([
      [9, 0],
      [0, 9],
      [1, 0],
      [0, 1],
    ]);
    expect(rows(lesson.previousSensitivity, 2)).toEqual([
      [8, 0],
      [0, 8],
      [1, 0],
      [0, 1],
    ]);
    expect(lesson.explicitSensitivity).toEqual(new Array(8).fill(0));
    expect(lesson.inputJacobian).toBeNull();
    expect(lesson.columnNames).toEqual(['v0x', 'v0y']);
  });

  test('the chain rule worked to numbers: 2 · 4.34 · 9 = 78.12 and 2 · (−4.464) · 9 = −80.352', () => {
    const kf = lesson.keyframes[0]!;
    expect(kf.sensitivity[0]).toBe(9); // dx_9/du_1
    expect(kf.sensitivity[3]).toBe(9); // dy_9/du_2
    expect(kf.gradient[0]).toBeCloseTo(2 * 4.34 * 9, 10);
    expect(kf.gradient[1]).toBeCloseTo(2 * -4.464 * 9, 10);
    expect(lesson.gradient[0]).toBeCloseTo(78.12, 10);
    expect(lesson.gradient[1]).toBeCloseTo(-80.352, 10);
  });

  test('the update: u ← u − 0.01 ∇φ gives the next row (1.4788, 39.50752); the factor 1 − 0.01 · 162 = −0.62', () => {
    expect(lesson.controls[0]).toBeCloseTo(2.26, 12);
    expect(lesson.controls[1]).toBeCloseTo(38.704, 12);
    expect(lesson.previousControls).toEqual([1, 40]);
    expect(lesson.nextControls![0]).toBeCloseTo(1.4788, 12);
    expect(lesson.nextControls![1]).toBeCloseTo(39.50752, 12);
    expect(lesson.lambdaMax).toBeCloseTo(162, 9);
    expect(lesson.stabilityFactor).toBeCloseTo(-0.62, 9);
  });

  test('the worked step x_8 → x_9: positions advance with the old velocity, the velocity by −g dt', () => {
    const { previousState: a, state: b } = lesson;
    expect(a[0]! + lesson.dt * a[2]!).toBeCloseTo(b[0]!, 12);
    expect(a[1]! + lesson.dt * a[3]!).toBeCloseTo(b[1]!, 12);
    expect(a[3]! + lesson.dt * lesson.gravityAcceleration[1]!).toBeCloseTo(b[3]!, 12);
    expect(lesson.gravityAcceleration).toEqual([0, -9.8]);
    expect(lesson.dragAcceleration).toEqual([0, 0]);
  });
});

test('the focus step is clamped to 1..N and defaults to the first keyframe', () => {
  const p = new Problem(lectureScenario());
  expect(lessonStep(p, null)).toBe(9);
  expect(lessonStep(p, 0)).toBe(1);
  expect(lessonStep(p, 4)).toBe(4);
  expect(lessonStep(p, 99)).toBe(9);
  expect(rows(lectureLesson(1, 4).lesson.sensitivity, 2)[0]).toEqual([4, 0]);
});

/** A scenario with drag, both kinds of control, an effort term and three keyframes (one with a velocity). */
function rich(): Scenario {
  return {
    ...presetById('god-forces')!.scenario(),
    params: { gravity: 9.8, drag: 0.03, wind: [-2, 1] },
    effort: 0.01,
  };
}

test('the recursion the panel writes out holds: dx_i/du = (dx_i/dx_{i-1}) dx_{i-1}/du + ∂x_i/∂u (drag, forces)', () => {
  for (const controls of ['both', 'forces'] as const) {
    const s = { ...rich(), controls };
    const p = new Problem(s);
    const u = p.initialControls();
    for (let j = 0; j < u.length; j++) u[j] = u[j]! + 0.3 * Math.sin(j);
    const g = new Float64Array(p.nu);
    p.valueAndGradient(u, g);
    const l = lessonNumbers(p, u, {
      iteration: 3,
      focusStep: 25,
      gradient: g,
      method: 'gauss-newton',
      stepSize: 0.01,
      previousControls: null,
      stabilityLimit: null,
    });
    expect(l.step).toBe(25);
    expect(l.drag).toBe(0.03);
    // The drag block is there: the velocity rows of dx_i/dx_{i-1} differ from the lecture's.
    expect(l.stateJacobian[10]).not.toBe(1);
    const n = l.columns.length;
    for (let r = 0; r < 4; r++)
      for (let jj = 0; jj < n; jj++) {
        let v = l.explicitSensitivity[r * n + jj]!;
        for (let c = 0; c < 4; c++) v += l.stateJacobian[r * 4 + c]! * l.previousSensitivity[c * n + jj]!;
        expect(l.sensitivity[r * n + jj]).toBeCloseTo(v, 12);
      }
    if (controls === 'forces') {
      // The shown controls are the force a_24 acting on x_25: its explicit part is dt on the velocity.
      expect(l.columnNames).toEqual(['a24x', 'a24y']);
      expect(l.explicitSensitivity).toEqual([0, 0, 0, 0, s.dt, 0, 0, s.dt]);
      expect(l.inputJacobian).toEqual([0, 0, 0, 0, s.dt, 0, 0, s.dt]);
    }
    // The chain rule's shares (each keyframe, the effort term) add up to the gradient.
    for (let jj = 0; jj < n; jj++) {
      let sum = l.effortGradient[jj]!;
      for (const k of l.keyframes) sum += k.gradient[jj]!;
      expect(sum).toBeCloseTo(g[l.columns[jj]!]!, 9);
    }
    // phi = sum of the keyframe terms + the effort term.
    expect(l.keyframes.reduce((a, k) => a + k.term, 0) + l.effortTerm).toBeCloseTo(l.objective, 10);
    expect(l.nextControls).toBeNull();
  }
});

describe('the predicted arc x(u) + (dx/du) Δu', () => {
  test('is the re-simulated arc on the lecture (linear in u) to 1e-9, for the first six steps of GD', () => {
    const p = new Problem(lectureScenario());
    const gd = new GradientDescent(p, p.initialControls(), { stepSize: 0.01 });
    const pred = new ArcPrediction(p);
    for (let k = 0; k < 6; k++) {
      gd.step();
      const predicted = pred.predict(gd.previousU, gd.u).slice();
      const actual = simulate(p, gd.u);
      expect(maxPositionGap(predicted, actual, 4, POINT_BODY)).toBeLessThan(1e-9);
      for (let i = 0; i < actual.length; i++) expect(Math.abs(predicted[i]! - actual[i]!)).toBeLessThan(1e-9);
    }
  });

  test('is exact with per-step forces and no drag (still linear in u)', () => {
    const s: Scenario = { ...rich(), params: { ...rich().params, drag: 0 } };
    const p = new Problem(s);
    const u0 = p.initialControls();
    const u1 = u0.map((v, j) => v + Math.cos(3 * j));
    const predicted = new ArcPrediction(p).predict(u0, u1).slice();
    expect(maxPositionGap(predicted, simulate(p, u1), 4, POINT_BODY)).toBeLessThan(1e-9);
  });

  test('with drag: matches central finite differences of the simulation, and misses by O(|Δu|²)', () => {
    const p = new Problem(rich());
    const u = p.initialControls();
    const d = u.map((_, j) => Math.sin(1.3 * j + 0.2));
    const pred = new ArcPrediction(p);
    const at = (h: number): Float64Array => u.map((v, j) => v + h * d[j]!);
    // (pred(u, u + h d) - x(u)) / h = J d exactly; central differences give J d + O(h²).
    const h = 1e-4;
    const jd = pred.predict(u, at(1)).slice();
    const base = simulate(p, u).slice();
    for (let i = 0; i < jd.length; i++) jd[i] = jd[i]! - base[i]!;
    const plus = simulate(p, at(h)).slice();
    const minus = simulate(p, at(-h)).slice();
    let scale = 0;
    for (let i = 0; i < jd.length; i++) scale = Math.max(scale, Math.abs(jd[i]!));
    for (let i = 0; i < jd.length; i++) {
      const fd = (plus[i]! - minus[i]!) / (2 * h);
      expect(Math.abs(fd - jd[i]!)).toBeLessThan(1e-6 * scale);
    }
    // The miss of the prediction against the re-simulation is second order: a quarter for half the step.
    const gap = (s: number): number =>
      maxPositionGap(pred.predict(u, at(s)).slice(), simulate(p, at(s)), 4, POINT_BODY);
    const big = gap(1);
    const half = gap(0.5);
    expect(big).toBeGreaterThan(1e-3); // visibly different with drag
    expect(big / half).toBeGreaterThan(3.6);
    expect(big / half).toBeLessThan(4.4);
  });

  test('leaves the trajectory of the starting controls in the problem', () => {
    const p = new Problem(lectureScenario());
    const u0 = p.initialControls();
    new ArcPrediction(p).predict(u0, Float64Array.from([2, 30]));
    expect(p.x[4 * 9 + 1]).toBeCloseTo(7.2, 12);
  });
});
