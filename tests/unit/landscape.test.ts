/**
 * The loss landscape's numbers (src/core/landscape.ts, contours.ts): grid values against direct
 * simulation and against the lecture's closed form phi = (9 u1 - 16)² + (9 u2 - 352.8)², the Hessian
 * of the lecture (2 J^T J = 162 I, so lambda_max = 162 and the limit 2/162 = 1/81), the grid's cost
 * bound, slice directions and coordinates with many controls, and the contour lines' positions.
 */
import { describe, expect, test } from 'vitest';
import {
  LANDSCAPE_MAX_SIDE,
  LANDSCAPE_MAX_STEPS,
  Problem,
  StabilityEstimator,
  controlPlane,
  gridCoordinate,
  isolines,
  landscapeRows,
  landscapeSide,
  lectureScenario,
  logLevels,
  planeCoordinates,
  planeHessian,
  pointOnPlane,
  presetById,
  simulate,
  sliceDirections,
  symmetricEigen2,
} from '../../src/core/index.ts';
import type { LandscapeGrid, LandscapePlane } from '../../src/core/index.ts';

/** The lecture's objective by hand: x_9 = 9 u1, y_9 = 9 u2 - 9.8 * 36, target (16, 0). */
const lecturePhi = (u1: number, u2: number): number => (9 * u1 - 16) ** 2 + (9 * u2 - 9.8 * 36) ** 2;

describe('landscape grid', () => {
  test('the lecture plane: each grid value is phi(u1, u2) by direct simulation and by the closed form', () => {
    const p = new Problem(lectureScenario());
    const grid: LandscapeGrid = { a0: 0.5, a1: 2.5, b0: 38, b1: 41, side: 7 };
    const out = new Float64Array(grid.side * grid.side);
    const steps = landscapeRows(p, controlPlane(), grid, out, new Float64Array(2), 0, grid.side);
    expect(steps).toBe(7 * 7 * 9);
    const direct = new Problem(lectureScenario());
    for (let j = 0; j < 7; j++) {
      for (let i = 0; i < 7; i++) {
        const u1 = gridCoordinate(0.5, 2.5, 7, i);
        const u2 = gridCoordinate(38, 41, 7, j);
        const x = simulate(direct, Float64Array.of(u1, u2));
        const byHand = (x[36]! - 16) ** 2 + (x[37]! - 0) ** 2;
        expect(out[j * 7 + i]).toBe(byHand);
        expect(out[j * 7 + i]).toBeCloseTo(lecturePhi(u1, u2), 9);
      }
    }
    // The corners and the lecture's start (1, 40), a grid point: phi = 100.84.
    expect(gridCoordinate(0.5, 2.5, 7, 0)).toBe(0.5);
    expect(gridCoordinate(0.5, 2.5, 7, 6)).toBe(2.5);
    const start: LandscapeGrid = { a0: 0, a1: 2, b0: 39, b1: 41, side: 3 };
    const at = new Float64Array(9);
    landscapeRows(p, controlPlane(), start, at, new Float64Array(2), 0, 3);
    expect(at[1 * 3 + 1]).toBeCloseTo(100.84, 10);
  });

  test('rows can be computed in slices: the same numbers as one pass', () => {
    const p = new Problem(lectureScenario());
    const grid: LandscapeGrid = { a0: 1, a1: 2, b0: 38.5, b1: 40, side: 11 };
    const whole = new Float64Array(121);
    landscapeRows(p, controlPlane(), grid, whole, new Float64Array(2), 0, 11);
    const sliced = new Float64Array(121);
    let steps = 0;
    for (let r = 0; r < 11; r += 4)
      steps += landscapeRows(p, controlPlane(), grid, sliced, new Float64Array(2), r, Math.min(11, r + 4));
    expect(Array.from(sliced)).toEqual(Array.from(whole));
    expect(steps).toBe(121 * 9);
  });

  test('cost bound: side² N never exceeds 2e7 steps; fine grids for short horizons, coarser for long ones', () => {
    expect(landscapeSide(9)).toBe(LANDSCAPE_MAX_SIDE);
    expect(landscapeSide(100_000)).toBe(14);
    expect(14 * 14 * 100_000).toBeLessThanOrEqual(LANDSCAPE_MAX_STEPS);
    expect(15 * 15 * 100_000).toBeGreaterThan(LANDSCAPE_MAX_STEPS);
    for (const n of [1, 9, 40, 1000, 5000, 12_345, 50_000, 100_000]) {
      const side = landscapeSide(n);
      expect(side).toBeGreaterThanOrEqual(9);
      expect(side * side * n).toBeLessThanOrEqual(LANDSCAPE_MAX_STEPS);
    }
    // Off (0) when even the coarsest grid would exceed the budget.
    expect(landscapeSide(1e6)).toBe(0);
    expect(landscapeSide(9, 9 * 8 * 8)).toBe(0);
  });
});

describe('the Hessian in the plane', () => {
  test('the lecture: H = 2 J^T J = 162 I (J = 9 I), lambda_max = 162, limit 2/162 = 1/81', () => {
    const p = new Problem(lectureScenario());
    const u = Float64Array.of(1, 40);
    const h = planeHessian(
      p,
      u,
      Float64Array.of(1, 0),
      Float64Array.of(0, 1),
      new Float64Array(1 * 2),
      new Float64Array(2),
      new Float64Array(3),
    );
    expect(Array.from(h)).toEqual([162, 0, 162]);
    const e = symmetricEigen2(h[0]!, h[1]!, h[2]!, new Float64Array(4));
    expect(e[0]).toBe(162);
    expect(e[1]).toBe(162);
    expect(2 / e[0]!).toBeCloseTo(1 / 81, 15);
    // The same as the app's power-iteration estimate.
    expect(new StabilityEstimator(p).limit(u)).toBeCloseTo(1 / 81, 14);
    // Finite differences of phi agree: d²phi/du1² = 2 * 81 = 162.
    const h0 = 1e-3;
    const second = (lecturePhi(1 + h0, 40) - 2 * lecturePhi(1, 40) + lecturePhi(1 - h0, 40)) / (h0 * h0);
    expect(second).toBeCloseTo(162, 5);
  });

  test('symmetric 2 x 2 eigen-decomposition: A v = lambda v for both pairs, lambda1 >= lambda2', () => {
    for (const [h11, h12, h22] of [
      [3, 1, 2],
      [1, 0, 5],
      [-2, 4, 7],
      [2, -3, 2],
    ] as const) {
      const e = symmetricEigen2(h11, h12, h22, new Float64Array(4));
      const [l1, l2, c, s] = [e[0]!, e[1]!, e[2]!, e[3]!];
      expect(l1).toBeGreaterThanOrEqual(l2);
      expect(h11 * c + h12 * s).toBeCloseTo(l1 * c, 12);
      expect(h12 * c + h22 * s).toBeCloseTo(l1 * s, 12);
      expect(h11 * -s + h12 * c).toBeCloseTo(l2 * -s, 12);
      expect(h12 * -s + h22 * c).toBeCloseTo(l2 * c, 12);
      expect(l1 + l2).toBeCloseTo(h11 + h22, 12);
      expect(l1 * l2).toBeCloseTo(h11 * h22 - h12 * h12, 12);
    }
  });
});

describe('slice mode (more than two controls)', () => {
  test('directions from the last two steps are orthonormal and span them', () => {
    const s1 = Float64Array.of(1, 2, 0, -1);
    const s2 = Float64Array.of(0, 1, 1, 0);
    const d1 = new Float64Array(4);
    const d2 = new Float64Array(4);
    expect(sliceDirections(s1, s2, Float64Array.of(1, 1, 1, 1), d1, d2)).toBe('last two steps');
    const dot = (a: Float64Array, b: Float64Array): number => a.reduce((acc, v, i) => acc + v * b[i]!, 0);
    expect(dot(d1, d1)).toBeCloseTo(1, 14);
    expect(dot(d2, d2)).toBeCloseTo(1, 14);
    expect(dot(d1, d2)).toBeCloseTo(0, 14);
    // d1 is s1's direction; s2 = (s2.d1) d1 + (s2.d2) d2 exactly (it lies in the plane).
    for (let j = 0; j < 4; j++) expect(d1[j]).toBeCloseTo(s1[j]! / Math.sqrt(6), 14);
    const a = dot(s2, d1);
    const b = dot(s2, d2);
    for (let j = 0; j < 4; j++) expect(a * d1[j]! + b * d2[j]!).toBeCloseTo(s2[j]!, 14);
  });

  test('parallel steps fall back to the gradient, then to a control axis; nothing at all gives null', () => {
    const d1 = new Float64Array(3);
    const d2 = new Float64Array(3);
    const s = Float64Array.of(1, 1, 0);
    expect(sliceDirections(s, Float64Array.of(2, 2, 0), Float64Array.of(0, 0, 1), d1, d2)).toBe(
      'last step and gradient',
    );
    expect(Array.from(d2)).toEqual([0, 0, 1]);
    expect(sliceDirections(null, null, Float64Array.of(0, 3, 4), d1, d2)).toBe('gradient and a control axis');
    expect(Array.from(d1)).toEqual([0, 0.6, 0.8]);
    expect(Array.from(d2)).toEqual([1, 0, 0]);
    expect(sliceDirections(null, null, new Float64Array(3), d1, d2)).toBeNull();
  });

  test('a slice through an iterate of the god-forces preset: the origin is the iterate, values are phi there', () => {
    const scenario = presetById('god-forces')!.scenario();
    const p = new Problem(scenario);
    const nu = p.nu;
    expect(nu).toBeGreaterThan(2);
    const u = p.initialControls();
    const g = new Float64Array(nu);
    p.valueAndGradient(u, g);
    const plane: LandscapePlane = { origin: u, d1: new Float64Array(nu), d2: new Float64Array(nu) };
    const step = g.map((v) => -0.001 * v);
    expect(sliceDirections(step, null, g, plane.d1, plane.d2)).toBe('last step and a control axis');
    const grid: LandscapeGrid = { a0: -1, a1: 1, b0: -1, b1: 1, side: 5 };
    const out = new Float64Array(25);
    const cost = landscapeRows(p, plane, grid, out, new Float64Array(nu), 0, 5);
    expect(cost).toBe(25 * scenario.steps);
    // The centre of the grid is the iterate itself.
    expect(out[2 * 5 + 2]).toBe(p.value(u));
    // Every value is phi at origin + a d1 + b d2, simulated directly.
    const direct = new Problem(scenario);
    const w = new Float64Array(nu);
    for (let j = 0; j < 5; j++)
      for (let i = 0; i < 5; i++)
        expect(out[j * 5 + i]).toBe(
          direct.value(pointOnPlane(w, plane, gridCoordinate(-1, 1, 5, i), gridCoordinate(-1, 1, 5, j))),
        );
    // Along -gradient phi first falls (the slice's d1 axis is the descent direction).
    const c = new Float64Array(2);
    planeCoordinates(u, 0, plane, c, 0);
    expect(Array.from(c)).toEqual([0, 0]);
    expect(out[2 * 5 + 3]!).toBeLessThan(out[2 * 5 + 2]!);
  });
});

describe('contour lines', () => {
  test('the circle phi = r² is found at radius r, closed, within the grid resolution', () => {
    const n = 41;
    const values = new Float64Array(n * n);
    const at = (i: number): number => -2 + (4 * i) / (n - 1);
    for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) values[j * n + i] = at(i) ** 2 + at(j) ** 2;
    const lines = isolines(values, n, n, 1);
    expect(lines.starts.length).toBe(2); // one polyline
    const count = lines.starts[1]! - lines.starts[0]!;
    expect(count).toBeGreaterThan(40);
    for (let k = 0; k < count; k++) {
      const x = -2 + (4 * lines.xy[2 * k]!) / (n - 1);
      const y = -2 + (4 * lines.xy[2 * k + 1]!) / (n - 1);
      expect(Math.abs(Math.hypot(x, y) - 1)).toBeLessThan(0.01);
    }
    // Closed: the last point repeats the first.
    expect(lines.xy[2 * (count - 1)]).toBe(lines.xy[0]);
    expect(lines.xy[2 * (count - 1) + 1]).toBe(lines.xy[1]);
  });

  test('a line across the grid is open and ends on the border; a linear field is cut exactly', () => {
    const nx = 5;
    const ny = 4;
    const values = new Float64Array(nx * ny);
    for (let j = 0; j < ny; j++) for (let i = 0; i < nx; i++) values[j * nx + i] = i; // phi = i
    const lines = isolines(values, nx, ny, 2.25);
    expect(lines.starts).toEqual([0, 4]);
    for (let k = 0; k < 4; k++) expect(lines.xy[2 * k]).toBeCloseTo(2.25, 14);
    const ys = [0, 1, 2, 3].map((k) => lines.xy[2 * k + 1]!).sort();
    expect(ys).toEqual([0, 1, 2, 3]);
  });

  test('the reused scratch leaves no trace: the same lines again after other grids and levels', () => {
    const n = 21;
    const values = new Float64Array(n * n);
    for (let j = 0; j < n; j++)
      for (let i = 0; i < n; i++) values[j * n + i] = (i - 10) ** 2 + (j - 9.5) ** 2;
    const first = isolines(values, n, n, 30);
    isolines(Float64Array.of(0, 1, 2, 0, 1, 2), 3, 2, 0.5);
    isolines(values, n, n, 50);
    expect(isolines(values, n, n, 30)).toEqual(first);
  });

  test('cells with a non-finite corner are skipped; no level, no line', () => {
    const values = Float64Array.of(0, 1, 0, NaN, 1, 0, 0, 1, 0);
    const lines = isolines(values, 3, 3, 0.5);
    for (const v of lines.xy) expect(Number.isFinite(v)).toBe(true);
    expect(isolines(new Float64Array(9), 3, 3, 0.5).starts).toEqual([0]);
  });

  test('log levels: every half decade within 6 decades of the top, coarser when many', () => {
    expect(logLevels(-1, 2.2)).toEqual([-1, -0.5, 0, 0.5, 1, 1.5, 2]);
    expect(logLevels(-300, 2)).toEqual([-4, -3.5, -3, -2.5, -2, -1.5, -1, -0.5, 0, 0.5, 1, 1.5]);
    expect(logLevels(0, NaN)).toEqual([]);
    // A narrow range gets finer levels: at least 6.
    expect(logLevels(4.27, 4.31)).toEqual([4.27, 4.275, 4.28, 4.285, 4.29, 4.295, 4.3, 4.305]);
    expect(logLevels(1, 2)).toEqual([1, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8, 1.9]);
  });
});
