/**
 * L-BFGS (src/core/optimizers/lbfgs.ts) against numbers that can be worked out: the lecture's quadratic
 * (Hessian 162 I, optimum u* = (16/9, 39.2)), the Rosenbrock function (minimum at (1, 1)), the two-loop
 * recursion against the BFGS matrix built explicitly from the same pairs, and the strong Wolfe
 * conditions asserted at every accepted step.
 */
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  Lbfgs,
  LbfgsMemory,
  Problem,
  StrongWolfeSearch,
  createOptimizer,
  cubicMinimizer,
  dotAt,
  lectureScenario,
  runToStop,
} from '../../src/core/index.ts';
import type { LineSearchRecord, Problem as ProblemType } from '../../src/core/index.ts';

const C1 = 1e-4;
const C2 = 0.9;

/** Both strong Wolfe conditions of one accepted step (N&W eq. 3.7). */
function expectWolfe(r: Readonly<LineSearchRecord>): void {
  expect(r.wolfe).toBe(true);
  expect(r.slope0).toBeLessThan(0);
  expect(r.step).toBeGreaterThan(0);
  expect(r.phi).toBeLessThanOrEqual(r.phi0 + C1 * r.step * r.slope0);
  expect(Math.abs(r.slope)).toBeLessThanOrEqual(-C2 * r.slope0);
}

/**
 * A Problem-like objective for tests: the optimizer base class reads nu, valueAndGradient, value and
 * (for a compromise stop only) the objective's keyframes; a test function has none of those.
 */
function fakeProblem(nu: number, f: (u: Float64Array, g: Float64Array) => number): ProblemType {
  const scratch = new Float64Array(nu);
  return {
    nu,
    valueAndGradient: f,
    value: (u: Float64Array) => f(u, scratch),
    objective: { count: 0, stepOf: new Int32Array(0), keyframeTerm: () => 0, positionError: () => 0 },
    x: new Float64Array(0),
  } as unknown as ProblemType;
}

/** Rosenbrock in n dimensions: sum_i 100 (u_{i+1} - u_i^2)^2 + (1 - u_i)^2, minimum 0 at (1, ..., 1). */
function rosenbrock(u: Float64Array, g: Float64Array): number {
  const n = u.length;
  g.fill(0);
  let f = 0;
  for (let i = 0; i + 1 < n; i++) {
    const a = u[i + 1]! - u[i]! * u[i]!;
    const b = 1 - u[i]!;
    f += 100 * a * a + b * b;
    g[i]! += -400 * a * u[i]! - 2 * b;
    g[i + 1]! += 200 * a;
  }
  return f;
}

function bfgsMatrix(n: number, pairs: { s: number[]; y: number[] }[]): number[] {
  const last = pairs[pairs.length - 1]!;
  const dot = (a: number[], b: number[]): number => a.reduce((t, v, i) => t + v * b[i]!, 0);
  const gamma = dot(last.s, last.y) / dot(last.y, last.y);
  let h = Array.from({ length: n * n }, (_, k) => (Math.floor(k / n) === k % n ? gamma : 0));
  for (const { s, y } of pairs) {
    const rho = 1 / dot(y, s);
    // H <- (I - rho s y^T) H (I - rho y s^T) + rho s s^T
    const v = Array.from(
      { length: n * n },
      (_, k) => (Math.floor(k / n) === k % n ? 1 : 0) - rho * y[Math.floor(k / n)]! * s[k % n]!,
    );
    const hv = Array.from({ length: n * n }, (_, k) => {
      const i = Math.floor(k / n),
        j = k % n;
      let t = 0;
      for (let q = 0; q < n; q++) t += h[i * n + q]! * v[q * n + j]!;
      return t;
    });
    h = Array.from({ length: n * n }, (_, k) => {
      const i = Math.floor(k / n),
        j = k % n;
      let t = 0;
      for (let q = 0; q < n; q++) t += v[q * n + i]! * hv[q * n + j]!; // V^T (H V)
      return t + rho * s[i]! * s[j]!;
    });
  }
  return h;
}

describe('L-BFGS on the lecture (a quadratic in 2 unknowns, Hessian 162 I)', () => {
  test('reaches phi < 1e-20 in at most 3 iterations, every step satisfying the strong Wolfe conditions', () => {
    const s = lectureScenario();
    s.optimizer = { ...s.optimizer, method: 'lbfgs' };
    const problem = new Problem(s);
    const optimizer = createOptimizer(problem, problem.initialControls(), s.optimizer, {
      objectiveTolerance: 1e-20,
    });
    expect(optimizer).toBeInstanceOf(Lbfgs);
    const lbfgs = optimizer as Lbfgs;
    const records: LineSearchRecord[] = [];
    const result = runToStop(optimizer, (o) => {
      if (o.iteration > 0) records.push({ ...lbfgs.lastSearch });
    });
    expect(result.stop).toBe('converged');
    expect(result.objective).toBeLessThan(1e-20);
    expect(result.iterations).toBeLessThanOrEqual(3);
    expect(result.controls[0]).toBeCloseTo(16 / 9, 10);
    expect(result.controls[1]).toBeCloseTo(39.2, 10);
    expect(records.length).toBe(result.iterations);
    for (const r of records) expectWolfe(r);
    // The first trial t = 0.01 along -g already satisfies both conditions on the parabola
    // f(t) = phi0 (1 - 162 t)^2: f'(0.01) = -0.62 f'(0), |0.62| <= c2 = 0.9. Its pair gives H = 162^-1 I
    // (the exact inverse Hessian), so the second step t = 1 lands on u*.
    expect(records[0]!.step).toBe(0.01);
    expect(result.iterations).toBe(2);
    expect(records[1]!.step).toBe(1);
  });

  test('the stored pair makes H the inverse Hessian: the second step is exactly t = 1', () => {
    const s = lectureScenario();
    s.optimizer = { ...s.optimizer, method: 'lbfgs', stepSize: 1e-4 };
    const problem = new Problem(s);
    const o = new Lbfgs(
      problem,
      Float64Array.from([1, 40]),
      { initialStep: 1e-4 },
      { objectiveTolerance: 0 },
    );
    o.step();
    // Along -g, f'(t) = (1 - 162 t) f'(0): at 1e-4 still 0.984 f'(0), too steep for c2 = 0.9, so the
    // search extrapolates; the cubic's minimizer 1/162 lies beyond 10 t, so the clamp 10 t = 1e-3 is
    // tried next, where f' = 0.838 f'(0) passes.
    expectWolfe(o.lastSearch);
    expect(o.lastSearch.evaluations).toBe(2);
    expect(o.lastSearch.step).toBeCloseTo(1e-3, 15);
    expect(o.memory.count).toBe(1);
    o.step();
    expect(o.lastSearch.step).toBe(1);
    expect(o.objective).toBeLessThan(1e-20);
  });

  test('restart (a retargeted drag) forgets the curvature pairs and converges again', () => {
    const s = lectureScenario();
    s.optimizer = { ...s.optimizer, method: 'lbfgs' };
    const problem = new Problem(s);
    const o = new Lbfgs(problem, problem.initialControls(), { initialStep: 0.01 });
    runToStop(o);
    expect(o.memory.count).toBeGreaterThan(0);
    const moved = { ...s, keyframes: [{ ...s.keyframes[0]!, position: [20, 5] as [number, number] }] };
    expect(problem.retarget(moved)).toBe(true);
    o.restart(null);
    expect(o.memory.count).toBe(0);
    const r = runToStop(o);
    expect(r.stop).toBe('converged');
    expect(r.objective).toBeLessThan(1e-18);
    // x_9 = 9 u (start 0, dt 1, gravity 9.8: y_9 = 9 u2 - 352.8): u* = (20/9, (5 + 352.8) / 9).
    expect(r.controls[0]).toBeCloseTo(20 / 9, 9);
    expect(r.controls[1]).toBeCloseTo(357.8 / 9, 9);
  });
});

describe('L-BFGS on the Rosenbrock function', () => {
  test('2-D from (-1.2, 1): converges to (1, 1) with the strong Wolfe conditions at every step', () => {
    const problem = fakeProblem(2, rosenbrock);
    const o = new Lbfgs(problem, Float64Array.from([-1.2, 1]), { initialStep: 1e-3 }, { maxIterations: 200 });
    let wolfeSteps = 0;
    const r = runToStop(o, (opt) => {
      if (opt.iteration === 0) return;
      expectWolfe(o.lastSearch);
      wolfeSteps++;
    });
    expect(r.stop).toBe('converged');
    expect(wolfeSteps).toBe(r.iterations);
    expect(r.controls[0]).toBeCloseTo(1, 7);
    expect(r.controls[1]).toBeCloseTo(1, 7);
    // Quasi-Newton speed: gradient descent needs thousands of iterations here.
    expect(r.iterations).toBeLessThan(60);
  });

  test('10-D from (-1.2, 1, -1.2, 1, ...): converges to (1, ..., 1)', () => {
    const problem = fakeProblem(10, rosenbrock);
    const u0 = Float64Array.from({ length: 10 }, (_, i) => (i % 2 === 0 ? -1.2 : 1));
    const o = new Lbfgs(problem, u0, { initialStep: 1e-3 }, { maxIterations: 500 });
    const r = runToStop(o);
    expect(r.stop).toBe('converged');
    for (const v of r.controls) expect(v).toBeCloseTo(1, 6);
  });

  test('a trial where the objective is not finite is shrunk, not taken', () => {
    // A bowl |u - 3|^2 that is NaN beyond |u| > 10 (a simulation that overflows): the first trial
    // step 100 along -g lands far outside.
    const wall = (u: Float64Array, g: Float64Array): number => {
      let f = 0,
        r = 0;
      for (let j = 0; j < u.length; j++) {
        r += u[j]! * u[j]!;
        f += (u[j]! - 3) ** 2;
        g[j] = 2 * (u[j]! - 3);
      }
      return r > 100 ? NaN : f;
    };
    const o = new Lbfgs(fakeProblem(2, wall), Float64Array.from([-5, 5]), { initialStep: 100 });
    const r = runToStop(o);
    expect(r.stop).toBe('converged');
    expect(r.controls[0]).toBeCloseTo(3, 8);
    expect(r.controls[1]).toBeCloseTo(3, 8);
  });
});

describe('the two-loop recursion', () => {
  /** n x n row-major BFGS inverse-Hessian from pairs (oldest first), H_0 = gamma I (newest pair). */

  const pairArb = (n: number) =>
    fc.record({
      s: fc.array(fc.double({ min: -1, max: 1, noNaN: true }), { minLength: n, maxLength: n }),
      // y = (I + D) s + small noise keeps y^T s > 0 (D diagonal in [0, 4]).
      d: fc.array(fc.double({ min: 0, max: 4, noNaN: true }), { minLength: n, maxLength: n }),
      e: fc.array(fc.double({ min: -0.05, max: 0.05, noNaN: true }), { minLength: n, maxLength: n }),
    });

  test('equals H g for the explicit BFGS matrix of the same pairs (random pairs, memory wrapping around)', () => {
    const n = 4;
    fc.assert(
      fc.property(
        fc.array(pairArb(n), { minLength: 1, maxLength: 7 }),
        fc.array(fc.double({ min: -2, max: 2, noNaN: true }), { minLength: n, maxLength: n }),
        fc.integer({ min: 1, max: 5 }),
        (raw, g, capacity) => {
          const pairs = raw
            .map(({ s, d, e }) => ({ s, y: s.map((v, i) => v * (1 + d[i]!) + e[i]! * Math.abs(v)) }))
            .filter(({ s, y }) => {
              const ys = s.reduce((t, v, i) => t + v * y[i]!, 0);
              const ss = Math.hypot(...s),
                yy = Math.hypot(...y);
              return ys > 1e-6 && ss > 1e-3 && yy > 1e-3;
            });
          fc.pre(pairs.length > 0);
          const memory = new LbfgsMemory(n, capacity);
          const zero = new Float64Array(n);
          for (const p of pairs)
            expect(memory.push(zero, Float64Array.from(p.s), zero, Float64Array.from(p.y))).toBe(true);
          const kept = pairs.slice(-capacity);
          expect(memory.count).toBe(kept.length);
          const h = bfgsMatrix(n, kept);
          const out = memory.apply(new Float64Array(n), Float64Array.from(g));
          const scale = Math.max(1, ...h.map(Math.abs)) * Math.max(1, ...g.map(Math.abs));
          for (let i = 0; i < n; i++) {
            let hg = 0;
            for (let j = 0; j < n; j++) hg += h[i * n + j]! * g[j]!;
            expect(Math.abs(out[i]! - hg)).toBeLessThanOrEqual(1e-10 * scale);
          }
          // In place (out = q) gives the same.
          const inPlace = Float64Array.from(g);
          memory.apply(inPlace, inPlace);
          for (let i = 0; i < n; i++) expect(inPlace[i]).toBe(out[i]);
        },
      ),
      { numRuns: 200 },
    );
  });

  test('a pair with y^T s <= 0 is skipped (H stays positive definite)', () => {
    const memory = new LbfgsMemory(2, 3);
    const zero = new Float64Array(2);
    expect(memory.push(zero, Float64Array.from([1, 0]), zero, Float64Array.from([-1, 0]))).toBe(false);
    expect(memory.count).toBe(0);
    expect(memory.push(zero, Float64Array.from([1, 0]), zero, Float64Array.from([2, 0]))).toBe(true);
    expect(memory.count).toBe(1);
  });
});

describe('the strong Wolfe line search', () => {
  test('the cubic through a quadratic is exact: f(t) = (t - 3)^2 from ends 0 and 10', () => {
    const f = (t: number): number => (t - 3) ** 2;
    const d = (t: number): number => 2 * (t - 3);
    expect(cubicMinimizer(0, f(0), d(0), 10, f(10), d(10))).toBeCloseTo(3, 12);
    expect(cubicMinimizer(10, f(10), d(10), 0, f(0), d(0))).toBeCloseTo(3, 12);
    // A true cubic f = t^3 - 6 t^2 (minimizer 4) from ends 1 and 5.
    const g = (t: number): number => t ** 3 - 6 * t * t;
    const dg = (t: number): number => 3 * t * t - 12 * t;
    expect(cubicMinimizer(1, g(1), dg(1), 5, g(5), dg(5))).toBeCloseTo(4, 12);
  });

  test('a failed search tells a jump (steps resolvable above round-off) from round-off (none are)', () => {
    // f jumps by 2 just right of u = 0, where f = 1 and f' = -2: along d = +1 no step lowers f. With
    // c1 = 1e-4 a trial t resolves when 1e-4 t 2 > 1e-10 (LBFGS_ROUND_OFF |f(0)|), i.e. t > 5e-7.
    const jump = {
      valueAndGradient(u: Float64Array, g: Float64Array): number {
        const e = u[0]! - 1;
        g[0] = 2 * e;
        return e * e + (u[0]! > 0 ? 2 : 0);
      },
    };
    const search = new StrongWolfeSearch(1);
    const d = Float64Array.from([1]);
    expect(search.search(jump, Float64Array.from([0]), d, 1, -2, 0.01)).toBe(false);
    expect(search.record.smallestResolvedStep).toBeGreaterThan(5e-7);
    expect(search.record.smallestResolvedStep).toBeLessThan(0.01);
    // A flat f whose slope -1e-20 is below round-off: no trial up to t = 1 resolves (1e-24 << 1e-10).
    const flat = {
      valueAndGradient(_u: Float64Array, g: Float64Array): number {
        g[0] = -1e-20;
        return 1;
      },
    };
    expect(search.search(flat, Float64Array.from([0]), d, 1, -1e-20, 1)).toBe(false);
    expect(search.record.smallestResolvedStep).toBe(0);
  });

  test('on random 1-D problems every accepted step satisfies both conditions', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.1, max: 100, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: 1e-4, max: 1e3, noNaN: true }),
        (curvature, quartic, t1) => {
          // f(u) = curvature (u - 1)^2 / 2 + |quartic| (u - 1)^4, searched from u = 0 along d = +1.
          const q = Math.abs(quartic);
          const f = {
            valueAndGradient(u: Float64Array, g: Float64Array): number {
              const e = u[0]! - 1;
              g[0] = curvature * e + 4 * q * e ** 3;
              return (curvature * e * e) / 2 + q * e ** 4;
            },
          };
          const search = new StrongWolfeSearch(1);
          const u = Float64Array.from([0]);
          const g0 = new Float64Array(1);
          const phi0 = f.valueAndGradient(u, g0);
          const d = Float64Array.from([1]);
          expect(search.search(f, u, d, phi0, g0[0]!, t1)).toBe(true);
          expectWolfe(search.record);
          expect(search.point[0]).toBe(search.record.step);
        },
      ),
      { numRuns: 300 },
    );
  });
});

describe('dotAt (the two-loop recursion dot product, four partial sums)', () => {
  test('equals the plain sum up to round-off for every length mod 4 and any offset', () => {
    const a = Float64Array.from({ length: 64 }, (_, j) => Math.sin(1.3 * j) * 10 ** ((j % 7) - 3));
    const b = Float64Array.from({ length: 57 }, (_, j) => Math.cos(0.7 * j) + 0.25);
    for (const n of [0, 1, 2, 3, 4, 5, 6, 7, 8, 31, 57])
      for (const ao of [0, 1, 3, 7]) {
        let plain = 0;
        let scale = 0;
        for (let j = 0; j < n; j++) {
          plain += a[ao + j]! * b[j]!;
          scale += Math.abs(a[ao + j]! * b[j]!);
        }
        expect(Math.abs(dotAt(a, ao, b, n) - plain)).toBeLessThanOrEqual(4 * n * Number.EPSILON * scale);
      }
    // Exact where every partial sum is exact: small integers.
    expect(dotAt(Float64Array.of(9, 1, 2, 3, 4, 5), 1, Float64Array.of(1, 2, 3, 4, 5), 5)).toBe(55);
  });
});

/**
 * n in 1..9 and up to 14 curvature pairs s, y = (I + diag(d)) s (so y^T s > 0, as the Wolfe conditions
 * guarantee), each with a gradient g to multiply; pairs with |s| <= 1e-2 are dropped.
 */
const curvaturePairs = fc
  .integer({ min: 1, max: 9 })
  .chain((n) => {
    const vector = (min: number, max: number) =>
      fc.array(fc.double({ min, max, noNaN: true }), { minLength: n, maxLength: n });
    return fc.record({
      n: fc.constant(n),
      raw: fc.array(fc.record({ s: vector(-3, 3), d: vector(0, 4), g: vector(-2, 2) }), {
        minLength: 1,
        maxLength: 14,
      }),
    });
  })
  .map(({ n, raw }) => ({
    n,
    pairs: raw
      .map(({ s, d, g }) => ({ s, y: s.map((v, i) => v * (1 + d[i]!)), g }))
      .filter(({ s }) => Math.hypot(...s) > 1e-2),
  }));

describe('the compact product (memory 8, Byrd-Nocedal-Schnabel) against the BFGS matrix and the two-loop recursion', () => {
  test('equal up to round-off for random pairs, with the memory wrapping around and out = q', () => {
    fc.assert(
      fc.property(curvaturePairs, ({ n, pairs }) => {
        fc.pre(pairs.length > 0);
        const g = pairs[0]!.g;
        const memory = new LbfgsMemory(n, 8);
        expect(memory.compact).toBe(true);
        const zero = new Float64Array(n);
        for (const p of pairs) memory.push(zero, Float64Array.from(p.s), zero, Float64Array.from(p.y));
        const kept = pairs.slice(-8);
        expect(memory.count).toBe(kept.length);
        const h = bfgsMatrix(n, kept);
        const compact = memory.apply(new Float64Array(n), Float64Array.from(g));
        const twoLoop = memory.applyTwoLoop(new Float64Array(n), Float64Array.from(g));
        const scale = Math.max(1, ...h.map(Math.abs)) * Math.max(1, ...g.map(Math.abs));
        for (let i = 0; i < n; i++) {
          let hg = 0;
          for (let j = 0; j < n; j++) hg += h[i * n + j]! * g[j]!;
          expect(Math.abs(compact[i]! - hg)).toBeLessThanOrEqual(1e-9 * scale);
          expect(Math.abs(compact[i]! - twoLoop[i]!)).toBeLessThanOrEqual(1e-9 * scale);
        }
        const inPlace = Float64Array.from(g);
        memory.apply(inPlace, inPlace);
        for (let i = 0; i < n; i++) expect(inPlace[i]).toBe(compact[i]);
      }),
      { numRuns: 300 },
    );
  });

  test('a product after every push (the new column summed in its passes) equals pushes then one product, bit for bit', () => {
    fc.assert(
      fc.property(curvaturePairs, ({ n, pairs }) => {
        fc.pre(pairs.length > 0);
        const zero = new Float64Array(n);
        const interleaved = new LbfgsMemory(n, 8);
        const batched = new LbfgsMemory(n, 8);
        const out = new Float64Array(n);
        for (const p of pairs) {
          interleaved.push(zero, Float64Array.from(p.s), zero, Float64Array.from(p.y));
          batched.push(zero, Float64Array.from(p.s), zero, Float64Array.from(p.y));
          interleaved.apply(out, Float64Array.from(p.g));
          // Against the two-loop recursion at every step (a wrong column would show at once).
          const twoLoop = interleaved.applyTwoLoop(new Float64Array(n), Float64Array.from(p.g));
          const scale = Math.max(1, ...out.map(Math.abs), ...twoLoop.map(Math.abs));
          for (let i = 0; i < n; i++)
            expect(Math.abs(out[i]! - twoLoop[i]!)).toBeLessThanOrEqual(1e-8 * scale);
        }
        const g = Float64Array.from(pairs[pairs.length - 1]!.g);
        const a = interleaved.apply(new Float64Array(n), g);
        const b = batched.apply(new Float64Array(n), g);
        expect(Array.from(a)).toEqual(Array.from(b));
      }),
      { numRuns: 200 },
    );
  });

  test('a skipped pair leaves no trace in the product (its slot is zeroed, even when it held non-finite numbers)', () => {
    const memory = new LbfgsMemory(3, 8);
    const zero = new Float64Array(3);
    expect(memory.push(zero, Float64Array.of(1, 0, 0), zero, Float64Array.of(2, 0, 0))).toBe(true);
    expect(memory.push(zero, Float64Array.of(0, 1, 0), zero, Float64Array.of(0, Infinity, 0))).toBe(false);
    const out = memory.apply(new Float64Array(3), Float64Array.of(1, 1, 1));
    // One pair s = e1, y = 2 e1: gamma = 1/2, and H e1 = e1 / 2 exactly, H e2 = gamma e2.
    expect(Array.from(out)).toEqual([0.5, 0.5, 0.5]);
  });
});
