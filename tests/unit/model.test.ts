// The point-mass model's kernels against the lecture's matrices and against central finite
// differences, including drag at zero relative velocity, plus the kernels' aliasing contract.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  BOTH_MODE,
  ControlLayout,
  FORCES_MODE,
  INITIAL_VELOCITY_MODE,
  PointMass2D,
} from '../../src/core/index.ts';

const lecture = new PointMass2D({ dt: 1, gravity: 9.8, drag: 0, wind: [0, 0] });
/** The per-step input the kernels are given where it does not matter (the point mass's Jacobians do not read it). */
const ZERO_INPUT = new Float64Array(2);

/** Central-difference Jacobian (4 x m, row-major) of f at z. */
function fdJacobian(f: (z: Float64Array) => Float64Array, z: Float64Array, h = 1e-6): Float64Array {
  const m = z.length;
  const out = new Float64Array(4 * m);
  for (let c = 0; c < m; c++) {
    const zp = Float64Array.from(z);
    const zm = Float64Array.from(z);
    zp[c]! += h;
    zm[c]! -= h;
    const fp = f(zp);
    const fm = f(zm);
    for (let r = 0; r < 4; r++) out[r * m + c] = (fp[r]! - fm[r]!) / (2 * h);
  }
  return out;
}

const finite = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });

describe('the lecture matrices', () => {
  test('dx_i/dx_{i-1} = [[1,0,dt,0],[0,1,0,dt],[0,0,1,0],[0,0,0,1]] (dt = 1)', () => {
    const j = lecture.stepJacobianX(new Float64Array(16), new Float64Array([3, 4, 5, 6]), 0);
    expect(Array.from(j)).toEqual([1, 0, 1, 0, 0, 1, 0, 1, 0, 0, 1, 0, 0, 0, 0, 1]);
  });

  test('dx_0/du = [[0,0],[0,0],[1,0],[0,1]] for initial-velocity controls', () => {
    const layout = new ControlLayout(INITIAL_VELOCITY_MODE, 9, lecture);
    const col = new Float64Array(8);
    layout.initialStateColumn(col, 0, 0);
    layout.initialStateColumn(col, 4, 1);
    expect(Array.from(col)).toEqual([0, 0, 1, 0, 0, 0, 0, 1]);
  });

  test("one step is the lecture's x + [xdot dt, ydot dt, 0, -9.8 dt]", () => {
    const out = lecture.step(
      new Float64Array(4),
      0,
      new Float64Array([0, 0, 1, 40]),
      0,
      new Float64Array(2),
      0,
    );
    expect(Array.from(out)).toEqual([1, 40, 1, 40 - 9.8]);
  });

  test('dS/da puts dt on the velocity rows', () => {
    const m = new PointMass2D({ dt: 0.5, gravity: 9.8, drag: 0.3, wind: [1, 2] });
    expect(Array.from(m.stepJacobianU(new Float64Array(8)))).toEqual([0, 0, 0, 0, 0.5, 0, 0, 0.5]);
  });
});

describe('analytic Jacobians equal central finite differences', () => {
  const params = fc.record({
    dt: finite(0.01, 1),
    gravity: finite(-20, 20),
    drag: finite(0, 2),
    wind: fc.tuple(finite(-10, 10), finite(-10, 10)),
  });
  const state = fc.tuple(finite(-50, 50), finite(-50, 50), finite(-20, 20), finite(-20, 20));
  const input = fc.tuple(finite(-5, 5), finite(-5, 5));

  test('dS/dx and dS/da with drag and wind', () => {
    fc.assert(
      fc.property(params, state, input, (p, xs, as) => {
        const m = new PointMass2D(p);
        const x = Float64Array.from(xs);
        const a = Float64Array.from(as);
        const jx = m.stepJacobianX(new Float64Array(16), x, 0);
        const fdx = fdJacobian((z) => m.step(new Float64Array(4), 0, z, 0, a, 0), x);
        const ja = m.stepJacobianU(new Float64Array(8));
        const fda = fdJacobian((z) => m.step(new Float64Array(4), 0, x, 0, z, 0), a);
        // Central differences err by O(h^2) where smooth and by c h dt at r = 0 (|r| r has a kink in its second derivative).
        for (let i = 0; i < 16; i++)
          expect(Math.abs(jx[i]! - fdx[i]!)).toBeLessThanOrEqual(2e-6 * (1 + Math.abs(fdx[i]!)));
        for (let i = 0; i < 8; i++)
          expect(Math.abs(ja[i]! - fda[i]!)).toBeLessThanOrEqual(1e-7 * (1 + Math.abs(fda[i]!)));
      }),
      { numRuns: 200, seed: 20261214 },
    );
  });

  test('at zero velocity relative to the wind the drag Jacobian is zero, as its limit is', () => {
    const m = new PointMass2D({ dt: 0.1, gravity: 9.8, drag: 0.7, wind: [3, -2] });
    const x = new Float64Array([1, 2, 3, -2]);
    const jx = m.stepJacobianX(new Float64Array(16), x, 0);
    const fdx = fdJacobian((z) => m.step(new Float64Array(4), 0, z, 0, new Float64Array(2), 0), x, 1e-7);
    for (let i = 0; i < 16; i++) expect(jx[i]).toBeCloseTo(fdx[i]!, 6);
    expect(jx[10]).toBe(1);
    expect(jx[15]).toBe(1);
    expect(jx[11]).toBe(0);
  });

  test('stepTangent = J_x dx + J_a da and stepAdjoint = (J_x^T l, J_a^T l)', () => {
    fc.assert(
      fc.property(params, state, state, input, state, (p, xs, dxs, das, ls) => {
        const m = new PointMass2D(p);
        const x = Float64Array.from(xs);
        const jx = m.stepJacobianX(new Float64Array(16), x, 0);
        const ja = m.stepJacobianU(new Float64Array(8));
        const dx = Float64Array.from(dxs);
        const da = Float64Array.from(das);
        const t = m.stepTangent(new Float64Array(4), 0, x, 0, ZERO_INPUT, 0, dx, 0, da, 0);
        const l = Float64Array.from(ls);
        const outL = new Float64Array(4);
        const outA = new Float64Array(2);
        m.stepAdjoint(outL, 0, outA, 0, x, 0, ZERO_INPUT, 0, l, 0);
        for (let r = 0; r < 4; r++) {
          let want = 0;
          for (let c = 0; c < 4; c++) want += jx[r * 4 + c]! * dx[c]!;
          for (let c = 0; c < 2; c++) want += ja[r * 2 + c]! * da[c]!;
          expect(t[r]).toBeCloseTo(want, 9);
          let wantL = 0;
          for (let c = 0; c < 4; c++) wantL += jx[c * 4 + r]! * l[c]!;
          expect(outL[r]).toBeCloseTo(wantL, 9);
        }
        for (let c = 0; c < 2; c++) {
          let wantA = 0;
          for (let r = 0; r < 4; r++) wantA += ja[r * 2 + c]! * l[r]!;
          expect(outA[c]).toBeCloseTo(wantA, 9);
        }
      }),
      { numRuns: 200, seed: 7 },
    );
  });
});

describe('kernels are alias-safe, use offsets and return out', () => {
  const m = new PointMass2D({ dt: 0.2, gravity: 9.8, drag: 0.1, wind: [1, 0] });

  test('step in place equals step into a fresh array, at an offset', () => {
    const buf = new Float64Array([9, 9, 1, 2, 3, 4, 9]);
    const a = new Float64Array([0, 0.5, -0.5]);
    const want = m.step(new Float64Array(4), 0, buf, 2, a, 1);
    const ret = m.step(buf, 2, buf, 2, a, 1);
    expect(ret).toBe(buf);
    expect(Array.from(buf.subarray(2, 6))).toEqual(Array.from(want));
    expect(buf[0]).toBe(9);
    expect(buf[6]).toBe(9);
  });

  test('stepTangent with out = dx and stepAdjoint with outL = l', () => {
    const x = new Float64Array([0, 0, 3, 4]);
    const dx = new Float64Array([1, -1, 0.5, 2]);
    const want = m.stepTangent(new Float64Array(4), 0, x, 0, ZERO_INPUT, 0, dx, 0, null, 0);
    m.stepTangent(dx, 0, x, 0, ZERO_INPUT, 0, dx, 0, null, 0);
    expect(Array.from(dx)).toEqual(Array.from(want));
    const l = new Float64Array([1, 2, 3, 4]);
    const wantL = new Float64Array(4);
    m.stepAdjoint(wantL, 0, null, 0, x, 0, ZERO_INPUT, 0, l, 0);
    m.stepAdjoint(l, 0, null, 0, x, 0, ZERO_INPUT, 0, l, 0);
    expect(Array.from(l)).toEqual(Array.from(wantL));
  });
});

describe('sweep kernels equal the per-step kernels', () => {
  test.each([0, 0.3])(
    'drag %f: simulateSweep = repeated step, tangentSweep = repeated stepTangent, adjointSweep = repeated stepAdjoint',
    (drag) => {
      const m = new PointMass2D({ dt: 0.05, gravity: 9.8, drag, wind: [2, -1] });
      const n = 25;
      const inputs = Float64Array.from({ length: 2 * n + 3 }, (_, i) => Math.sin(i));
      const a = new Float64Array(4 * (n + 1));
      a.set([1, 2, 3, 4]);
      const b = Float64Array.from(a);
      m.simulateSweep(a, 0, n, inputs, 3, 2);
      for (let i = 0; i < n; i++) m.step(b, 4 * (i + 1), b, 4 * i, inputs, 3 + 2 * i);
      expect(Array.from(a)).toEqual(Array.from(b));
      // Partial sweeps compose.
      const c = Float64Array.from(a);
      m.simulateSweep(c, 10, n, inputs, 3, 2);
      expect(Array.from(c)).toEqual(Array.from(a));

      const t1 = new Float64Array([9, 0.5, -1, 2, 3]);
      const t2 = Float64Array.from(t1);
      m.tangentSweep(t1, 1, a, inputs, 3, 2, 4, n, null, 0);
      for (let i = 4; i < n; i++) m.stepTangent(t2, 1, a, 4 * i, inputs, 3 + 2 * i, t2, 1, null, 0);
      for (let r = 0; r < 5; r++) expect(t1[r]).toBeCloseTo(t2[r]!, 12);
      // With a per-step input direction (stride 2, offset 3), as J v uses it.
      m.tangentSweep(t1, 1, a, inputs, 3, 2, 2, n, inputs, 3);
      for (let i = 2; i < n; i++) m.stepTangent(t2, 1, a, 4 * i, inputs, 3 + 2 * i, t2, 1, inputs, 3 + 2 * i);
      for (let r = 0; r < 5; r++) expect(t1[r]).toBeCloseTo(t2[r]!, 12);

      const l1 = new Float64Array([0.5, -1, 2, 3]);
      const l2 = Float64Array.from(l1);
      const ga = new Float64Array(2 * n);
      const gb = new Float64Array(2 * n);
      m.adjointSweep(l1, 0, ga, 0, a, inputs, 3, 2, 3, n);
      for (let i = n - 1; i >= 3; i--) m.stepAdjoint(l2, 0, gb, 2 * i, a, 4 * i, inputs, 3 + 2 * i, l2, 0);
      for (let r = 0; r < 4; r++) expect(l1[r]).toBeCloseTo(l2[r]!, 12);
      for (let j = 0; j < 2 * n; j++) expect(ga[j]).toBeCloseTo(gb[j]!, 12);
    },
  );
});

test('control names follow the layout of u in every mode', () => {
  expect([0, 1, 2, 3].map((j) => new ControlLayout(BOTH_MODE, 5, lecture).shortName(j))).toEqual([
    'v0x',
    'v0y',
    'a0x',
    'a0y',
  ]);
  expect([0, 1, 10, 11].map((j) => new ControlLayout(FORCES_MODE, 6, lecture).shortName(j))).toEqual([
    'a0x',
    'a0y',
    'a5x',
    'a5y',
  ]);
  expect([0, 1].map((j) => new ControlLayout(INITIAL_VELOCITY_MODE, 9, lecture).shortName(j))).toEqual([
    'v0x',
    'v0y',
  ]);
});
