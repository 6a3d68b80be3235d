// Gradients on random scenarios (fast-check): forward sensitivities and the adjoint agree to 1e-10
// relative, both agree with central finite differences to 1e-6, for every control mode, with and
// without drag; the stored sensitivities match finite differences of the trajectory; and the
// least-squares products satisfy grad = 2 J^T r and <J v, w> = <v, J^T w>.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  NX,
  Problem,
  forwardSensitivities,
  gradientFromSensitivities,
  lectureScenario,
  simulate,
  validateProblem,
} from '../../src/core/index.ts';
import type { ControlMode, Scenario } from '../../src/core/index.ts';
import { relDiff } from './arrays.ts';

const finite = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
const pair = (m: number) => fc.tuple(finite(-m, m), finite(-m, m));

/** Random but physically sane scenarios: moderate speeds, and c |v| dt small so drag stays stable. */
const scenarioArb = (
  modes: ControlMode[],
  withDrag: boolean,
): fc.Arbitrary<{ scenario: Scenario; seed: number }> =>
  fc.integer({ min: 1, max: 30 }).chain((steps) =>
    fc
      .record({
        dt: finite(0.01, 0.5),
        gravity: finite(-20, 20),
        drag: withDrag ? finite(0.001, 0.2) : fc.constant(0),
        wind: pair(5),
        position: pair(10),
        velocity: pair(10),
        controls: fc.constantFrom(...modes),
        effort: fc.oneof(fc.constant(0), finite(0.001, 2)),
        keyframes: fc.array(
          fc.record({
            step: fc.integer({ min: 0, max: steps }),
            position: pair(30),
            velocity: fc.option(pair(10), { nil: null }),
            weight: finite(0.1, 10),
          }),
          { minLength: 1, maxLength: 3 },
        ),
        seed: fc.integer({ min: 1, max: 1000 }),
      })
      .map((r) => ({
        seed: r.seed,
        scenario: {
          ...lectureScenario(),
          steps,
          dt: r.dt,
          params: { gravity: r.gravity, drag: r.drag, wind: r.wind },
          start: { position: r.position, velocity: r.velocity },
          controls: r.controls,
          effort: r.effort,
          keyframes: r.keyframes,
        },
      })),
  );

/** Controls near the initial guess, perturbed deterministically so forces are nonzero. */
function someControls(p: Problem, seed: number): Float64Array {
  const u = p.initialControls();
  for (let j = 0; j < u.length; j++) u[j]! += Math.sin(seed * 0.37 + j * 1.3);
  return u;
}

function gradient(s: Scenario, u: Float64Array, method: 'forward' | 'adjoint' | 'fd'): Float64Array {
  const p = new Problem(s, method);
  const g = new Float64Array(p.nu);
  p.valueAndGradient(u, g);
  return g;
}

describe.each([
  ['without drag', false],
  ['with drag and wind', true],
] as const)('gradients %s', (_name, withDrag) => {
  const modes: ControlMode[] = ['initial-velocity', 'forces', 'both'];

  test.each(modes)('%s: forward = adjoint to 1e-10, both = central FD to 1e-6', (mode) => {
    fc.assert(
      fc.property(scenarioArb([mode], withDrag), ({ scenario, seed }) => {
        const u = someControls(new Problem(scenario, 'adjoint'), seed);
        const fwd = gradient(scenario, u, 'forward');
        const adj = gradient(scenario, u, 'adjoint');
        const fd = gradient(scenario, u, 'fd');
        // Forward against adjoint: purely relative to the gradient's size.
        expect(relDiff(fwd, adj)).toBeLessThanOrEqual(1e-10);
        // Against finite differences: their round-off is about eps * phi / h, so near a stationary
        // point (tiny gradient, phi > 0) the comparison is relative to that floor too.
        const phi = new Problem(scenario, 'adjoint').value(u);
        const fdFloor = 1e-3 * Math.max(1, phi);
        expect(relDiff(fwd, fd, fdFloor)).toBeLessThanOrEqual(1e-6);
        expect(relDiff(adj, fd, fdFloor)).toBeLessThanOrEqual(1e-6);
      }),
      { numRuns: 60, seed: withDrag ? 11 : 12 },
    );
  });
});

describe('forward sensitivities', () => {
  test('stored dx_i/du match central differences of the trajectory, and give the gradient', () => {
    fc.assert(
      fc.property(scenarioArb(['initial-velocity', 'both'], true), ({ scenario, seed }) => {
        const p = new Problem(scenario, 'forward');
        const u = someControls(p, seed);
        const sens = forwardSensitivities(p, u);
        const n = p.steps;
        for (let j = 0; j < Math.min(p.nu, 6); j++) {
          const h = 1e-6 * Math.max(1, Math.abs(u[j]!));
          const up = Float64Array.from(u);
          const um = Float64Array.from(u);
          up[j]! += h;
          um[j]! -= h;
          const xp = Float64Array.from(simulate(p, up));
          const xm = Float64Array.from(simulate(p, um));
          for (let i = 0; i <= n; i++) {
            for (let r = 0; r < NX; r++) {
              const fd = (xp[NX * i + r]! - xm[NX * i + r]!) / (2 * h);
              const an = sens[NX * (i * p.nu + j) + r]!;
              expect(Math.abs(an - fd)).toBeLessThanOrEqual(1e-5 * (1 + Math.abs(fd)));
            }
          }
        }
        const fromTable = gradientFromSensitivities(p, u, forwardSensitivities(p, u), new Float64Array(p.nu));
        const g = new Float64Array(p.nu);
        p.valueAndGradient(u, g);
        expect(relDiff(fromTable, g, 1e-9)).toBeLessThanOrEqual(1e-12);
      }),
      { numRuns: 40, seed: 3 },
    );
  });

  test('a column window equals the same columns of the full sensitivities', () => {
    const s: Scenario = {
      ...lectureScenario(),
      steps: 12,
      controls: 'both',
      params: { gravity: 9.8, drag: 0.05, wind: [0, 0] },
      dt: 0.2,
    };
    const p = new Problem(s);
    const u = someControls(p, 5);
    const all = forwardSensitivities(p, u);
    const part = forwardSensitivities(p, u, 5, 3);
    for (let i = 0; i <= p.steps; i++)
      for (let jj = 0; jj < 3; jj++)
        for (let r = 0; r < NX; r++)
          expect(part[NX * (i * 3 + jj) + r]).toBe(all[NX * (i * p.nu + 5 + jj) + r]);
  });
});

describe('least-squares products', () => {
  test('grad = 2 J^T r, and <J v, w> = <v, J^T w>', () => {
    fc.assert(
      fc.property(scenarioArb(['initial-velocity', 'forces', 'both'], true), ({ scenario, seed }) => {
        const p = new Problem(scenario, 'adjoint');
        const u = someControls(p, seed);
        const g = new Float64Array(p.nu);
        p.valueAndGradient(u, g);
        const r = p.residuals(u, new Float64Array(p.residualCount));
        const jtr = p.residualVjp(r, new Float64Array(p.nu));
        for (let j = 0; j < p.nu; j++)
          expect(Math.abs(2 * jtr[j]! - g[j]!)).toBeLessThanOrEqual(1e-10 * (1 + Math.abs(g[j]!)));
        let phi = 0;
        for (const v of r) phi += v * v;
        expect(Math.abs(phi - p.value(u))).toBeLessThanOrEqual(1e-12 * (1 + phi));
        const v = Float64Array.from({ length: p.nu }, (_, j) => Math.cos(j + seed));
        const w = Float64Array.from({ length: p.residualCount }, (_, j) => Math.sin(2 * j + seed));
        p.value(u);
        const jv = p.residualJvp(v, new Float64Array(p.residualCount));
        const jtw = p.residualVjp(w, new Float64Array(p.nu));
        let a = 0;
        let b = 0;
        for (let j = 0; j < p.residualCount; j++) a += jv[j]! * w[j]!;
        for (let j = 0; j < p.nu; j++) b += v[j]! * jtw[j]!;
        expect(Math.abs(a - b)).toBeLessThanOrEqual(1e-9 * (1 + Math.abs(a)));
      }),
      { numRuns: 60, seed: 9 },
    );
  });
});

describe('gradient method choice', () => {
  test('auto picks the adjoint when controls outnumber objective terms, forward otherwise', () => {
    const base = lectureScenario();
    expect(new Problem({ ...base, gradient: 'auto' }).gradientMethod).toBe('adjoint'); // 2 controls > 1 keyframe
    const three = {
      ...base,
      gradient: 'auto' as const,
      keyframes: [0, 1, 2].map((k) => ({ ...base.keyframes[0]!, step: k + 5 })),
    };
    expect(new Problem(three).gradientMethod).toBe('forward'); // 2 controls < 3 keyframes
    expect(new Problem({ ...base, controls: 'forces', gradient: 'auto' }).gradientMethod).toBe('adjoint');
    expect(new Problem(base).gradientMethod).toBe('forward'); // the lecture preset asks for forward
  });

  test('forward sensitivities refuse a problem too large for them, naming the field', () => {
    const errors = validateProblem({
      ...lectureScenario(),
      steps: 100_000,
      controls: 'forces',
      gradient: 'forward',
    });
    expect(errors.map((e) => e.field)).toEqual(['gradient']);
    expect(errors[0]!.message).toMatch(
      /is 'forward' \(forward sensitivities\), which costs one pass per control/,
    );
  });
});

test('sensitivities up to a last step equal the first rows of the full ones', () => {
  const s: Scenario = {
    ...lectureScenario(),
    steps: 30,
    dt: 0.1,
    params: { gravity: 9.8, drag: 0.1, wind: [0, 0] },
    controls: 'both',
  };
  const p = new Problem(s);
  const u = someControls(p, 2);
  const all = forwardSensitivities(p, u, 3, 4);
  const part = forwardSensitivities(p, u, 3, 4, new Float64Array(11 * 4 * NX), 10);
  expect(Array.from(part)).toEqual(Array.from(all.subarray(0, 11 * 4 * NX)));
  expect(() => forwardSensitivities(p, u, 0, 2, undefined, 31)).toThrow(RangeError);
});
