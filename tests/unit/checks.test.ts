// The size-independent checks: directional gradient checks (forward by one tangent pass, finite
// differences by two simulations) and the drag step number c |v - w| dt of explicit Euler.
import { describe, expect, test } from 'vitest';
import {
  DirectionalCheck,
  NX,
  Problem,
  stabilityNumber,
  lectureScenario,
  simulate,
} from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';

const forces: Scenario = {
  ...lectureScenario(),
  steps: 2000,
  dt: 0.005,
  params: { gravity: 9.8, drag: 0.05, wind: [-3, 1] },
  controls: 'both',
  effort: 0.01,
  gradient: 'adjoint',
  keyframes: [
    { step: 700, position: [3, 20], velocity: null, weight: 1 },
    { step: 2000, position: [9, 2], velocity: [0, -1], weight: 2 },
  ],
};

describe('directional gradient check', () => {
  test('agrees with the adjoint gradient along its direction, forward to 1e-12 and fd to 1e-7', () => {
    const p = new Problem(forces);
    const u = p.initialControls();
    for (let j = 0; j < u.length; j++) u[j]! += 0.3 * Math.sin(j);
    const g = new Float64Array(p.nu);
    p.valueAndGradient(u, g);
    const check = new DirectionalCheck(p);
    expect(check.relativeDifference(u, g, 'forward')).toBeLessThan(1e-12);
    expect(check.relativeDifference(u, g, 'fd')).toBeLessThan(1e-7);
  });

  test('catches a wrong gradient', () => {
    const p = new Problem(forces);
    const u = p.initialControls();
    const g = new Float64Array(p.nu);
    p.valueAndGradient(u, g);
    const check = new DirectionalCheck(p);
    // Drop the effort term's 2 lambda a from one force (what a forgotten explicit term would do).
    g[100]! *= 1.5;
    g[101]! += 1;
    // One wrong component of 4002 is diluted along a direction, yet stands far above the 1e-12 and
    // 1e-7 that a right gradient gives.
    expect(check.relativeDifference(u, g, 'forward')).toBeGreaterThan(1e-6);
    expect(check.relativeDifference(u, g, 'fd')).toBeGreaterThan(1e-6);
  });

  test('leaves the trajectory of u in the problem', () => {
    const p = new Problem(lectureScenario());
    const u = p.initialControls();
    const g = new Float64Array(2);
    p.valueAndGradient(u, g);
    new DirectionalCheck(p).relativeDifference(u, g, 'fd');
    expect(p.x[NX * 9]).toBe(9);
  });
});

describe('drag step number c |v - w| dt', () => {
  test('is zero without drag and matches the largest relative speed with it', () => {
    const p = new Problem(lectureScenario());
    simulate(p, p.initialControls());
    expect(stabilityNumber(p)).toBe(0);
    const q = new Problem({ ...lectureScenario(), params: { gravity: 9.8, drag: 0.001, wind: [0, 0] } });
    simulate(q, q.initialControls());
    // The fastest state before the last step is the start, |v_0| = |(1, 40)|.
    expect(stabilityNumber(q)).toBeCloseTo(0.001 * Math.hypot(1, 40) * 1, 12);
  });

  test('above 1 the explicit Euler simulation blows up, below 1/2 it settles', () => {
    const unstable = new Problem({
      ...lectureScenario(),
      steps: 30,
      params: { gravity: 9.8, drag: 0.05, wind: [0, 0] },
    });
    simulate(unstable, unstable.initialControls());
    expect(stabilityNumber(unstable)).toBe(Infinity);
    const early = new Problem({
      ...lectureScenario(),
      steps: 1,
      params: { gravity: 9.8, drag: 0.05, wind: [0, 0] },
      keyframes: [{ step: 1, position: [16, 0], velocity: null, weight: 1 }],
    });
    simulate(early, early.initialControls());
    expect(stabilityNumber(early)).toBeCloseTo(0.05 * Math.hypot(1, 40), 12); // 2.0: above 1 from the start
    const last = unstable.x[NX * 30 + 3]!;
    expect(!Number.isFinite(last) || Math.abs(last) > 1e6).toBe(true);
    const stable = new Problem({
      ...lectureScenario(),
      steps: 30,
      dt: 0.2,
      params: { gravity: 9.8, drag: 0.05, wind: [0, 0] },
    });
    simulate(stable, stable.initialControls());
    expect(stabilityNumber(stable)).toBeLessThan(0.5);
    // Terminal velocity sqrt(g / c) = 14 m/s bounds the fall speed.
    expect(Math.abs(stable.x[NX * 30 + 3]!)).toBeLessThan(Math.sqrt(9.8 / 0.05) + 1e-9);
  });
});
