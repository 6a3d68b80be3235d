// The readout's gradient check names its case (src/core/checkVerdict.ts): each case from evidence with
// real numbers, including the lecture at its optimum (round-off) and the boundary of FD's resolution.
import { describe, expect, test } from 'vitest';
import {
  BOUNCE,
  CHECK_TOLERANCE,
  DirectionalCheck,
  Problem,
  SliceComputation,
  centralDifferencesAlong,
  checkCaseText,
  contactCounterOf,
  createOptimizer,
  presetById,
  summarizeSlice,
  classifyGradientCheck,
  fdRoundOff,
  fdStencilChangesContacts,
  physicalParams,
  usesNaiveContacts,
  lectureScenario,
  pointMass,
} from '../../src/core/index.ts';
import type { CheckEvidence } from '../../src/core/index.ts';

const base: CheckEvidence = {
  analyticDifference: 1e-13,
  fdDifference: 3e-9,
  scale: 180,
  objective: 100.84,
  fdStep: 2.4e-4,
  contactChangeInStencil: false,
  naiveContacts: false,
};

describe('classifyGradientCheck', () => {
  test('differences within 1e-4 agree', () => {
    expect(CHECK_TOLERANCE).toBe(1e-4);
    expect(classifyGradientCheck(base)).toBe('agree');
    expect(classifyGradientCheck({ ...base, fdDifference: 1e-4 })).toBe('agree');
  });

  test('FD round-off near a stationary point: below 100 eps max(1, phi) / h in absolute terms', () => {
    // 100 * 2.22e-16 * 100.84 / 2.4e-4 = 9.33e-9.
    expect(fdRoundOff(100.84, 2.4e-4)).toBeCloseTo(9.329e-9, 11);
    // Near the optimum phi = 0.5, |u| <= 1 (h = 6e-6): FD resolves 100 * 2.22e-16 / 6e-6 = 3.7e-9. With
    // |g| floored at 1e-6, a relative 2e-3 is an absolute 2e-9: round-off.
    expect(fdRoundOff(0.5, 6e-6)).toBeCloseTo(3.7007e-9, 12);
    const e = { ...base, objective: 0.5, fdStep: 6e-6, scale: 1e-6, fdDifference: 2e-3 };
    expect(classifyGradientCheck(e)).toBe('round-off');
    // The same relative difference at |g| = 180 is 0.9 absolute: not round-off.
    expect(classifyGradientCheck({ ...e, scale: 180 })).toBe('disagreement');
  });

  test('a contact change inside the stencil comes before round-off and the naive mode', () => {
    const e = { ...base, fdDifference: 0.3, contactChangeInStencil: true, naiveContacts: true };
    expect(classifyGradientCheck(e)).toBe('contact-in-stencil');
  });

  test('the naive contact mode: adjoint = forward, both differ from FD away from jumps', () => {
    expect(classifyGradientCheck({ ...base, fdDifference: 0.05, naiveContacts: true })).toBe(
      'naive-contacts',
    );
    expect(
      classifyGradientCheck({ ...base, fdDifference: 0.05, analyticDifference: null, naiveContacts: true }),
    ).toBe('naive-contacts');
    // Without the naive mode the same numbers are a real disagreement.
    expect(classifyGradientCheck({ ...base, fdDifference: 0.05 })).toBe('disagreement');
  });

  test('forward and adjoint disagreeing beyond round-off is a real disagreement, whatever else', () => {
    const e = {
      ...base,
      analyticDifference: 1e-2,
      fdDifference: 0.3,
      contactChangeInStencil: true,
      naiveContacts: true,
    };
    expect(classifyGradientCheck(e)).toBe('disagreement');
    expect(classifyGradientCheck({ ...base, analyticDifference: NaN })).toBe('disagreement');
    // Tiny in absolute terms (a stationary point): round-off.
    expect(classifyGradientCheck({ ...base, analyticDifference: 1e-3, scale: 1e-8 })).toBe('round-off');
  });

  test('every case has words', () => {
    for (const c of [
      'agree',
      'round-off',
      'contact-in-stencil',
      'fd-truncation',
      'naive-contacts',
      'disagreement',
    ] as const)
      expect(checkCaseText(c).length).toBeGreaterThan(10);
    expect(checkCaseText('contact-in-stencil')).toMatch(/stencil/);
  });

  test('on the lecture at its optimum the FD difference is round-off, not a mismatch', () => {
    const p = new Problem({ ...lectureScenario(), gradient: 'forward' });
    const u = Float64Array.of(16 / 9, 39.2);
    const g = new Float64Array(2);
    const fd = new Float64Array(2);
    const phi = p.valueAndGradient(u, g, 'forward');
    p.valueAndGradient(u, fd, 'fd');
    const scale = Math.max(1e-6 * Math.max(1, phi), Math.abs(g[0]!), Math.abs(g[1]!));
    const diff = Math.max(Math.abs(g[0]! - fd[0]!), Math.abs(g[1]! - fd[1]!));
    const h = 6e-6 * 39.2;
    const c = classifyGradientCheck({
      ...base,
      objective: phi,
      scale,
      fdDifference: diff / scale,
      fdStep: h,
    });
    expect(['agree', 'round-off']).toContain(c);
    expect(diff).toBeLessThanOrEqual(fdRoundOff(phi, h));
  });
});

describe("FD's truncation error is never blamed on a right derivative (the rope whip converged)", () => {
  // Issue 19: at L-BFGS's optimum of the whip the adjoint's slope is ~1e-10 and FD's h² truncation
  // ~1e-7; the readout said 'a real disagreement' and the lab 'analytic-vs-fd' at s = 0.
  const s = presetById('rope-whip')!.scenario();
  const p = new Problem(s);
  const o = createOptimizer(p, p.initialControls(), s.optimizer);
  while (o.stopReason === null && o.iteration < 200) o.step();
  const u = Float64Array.from(o.u);
  const g = new Float64Array(p.nu);
  const phi = p.valueAndGradient(u, g, 'adjoint');
  const check = new DirectionalCheck(p);
  const d = check.along;
  let uInf = 0,
    g2 = 0,
    gd = 0;
  for (let j = 0; j < p.nu; j++) {
    uInf = Math.max(uInf, Math.abs(u[j]!));
    g2 += g[j]! ** 2;
    gd += g[j]! * d[j]!;
  }
  const h = 6e-6 * Math.max(1, uInf);

  test('the check: h and 2h say truncation, and the case is fd-truncation, not disagreement', () => {
    expect(o.stopReason).toBe('converged');
    const scale = Math.max(Math.sqrt(g2), 1e-6 * Math.max(1, phi)) * Math.sqrt(p.nu);
    const fdDifference = check.relativeDifference(u, g, 'fd', 1e-6 * Math.max(1, phi));
    expect(fdDifference).toBeGreaterThan(CHECK_TOLERANCE);
    const evidence = {
      ...base,
      analyticDifference: check.relativeDifference(u, g, 'forward', 1e-6),
      fdDifference,
      scale,
      objective: phi,
      fdStep: h,
    };
    expect(classifyGradientCheck(evidence)).toBe('disagreement'); // what it said before
    const { h1, h2 } = centralDifferencesAlong(p, u, d, h, new Float64Array(p.nu));
    // D(2h) - D(h) = 3 (D(h) - f'): the h² law.
    expect(Math.abs(h2 - gd) / Math.abs(h1 - gd)).toBeCloseTo(4, 0);
    const fdTruncation = { difference: Math.abs(gd - h1), estimate: Math.abs(h2 - h1) };
    expect(classifyGradientCheck({ ...evidence, fdTruncation })).toBe('fd-truncation');
    // A wrong gradient (off by the FD difference itself) is still a disagreement.
    expect(
      classifyGradientCheck({
        ...evidence,
        fdTruncation: { difference: 10 * fdTruncation.estimate, estimate: fdTruncation.estimate },
      }),
    ).toBe('disagreement');
  });

  test('the lab: the sample at s = 0 is fd-truncation, none is analytic-vs-fd', () => {
    const slice = new SliceComputation(p, contactCounterOf(p, p.model), u, { kind: 'gradient' }).run();
    const summary = summarizeSlice(slice);
    expect(summary.agreement[(slice.samples - 1) / 2]).toBe('fd-truncation');
    expect(summary.counts['analytic-vs-fd']).toBe(0);
    expect(summary.counts['adjoint-vs-forward']).toBe(0);
  });
});

describe('FD stencil and contacts', () => {
  test('a count change within ±h along an axis or a direction is found; none elsewhere', () => {
    const p = new Problem(lectureScenario());
    // A test-only count: 1 when v_y is above 39.2 (any function of the last simulated u will do).
    let last: Float64Array = new Float64Array(2);
    const counter = (u: Float64Array): number => {
      last = u;
      return u[1]! > 39.2 ? 1 : 0;
    };
    const scratch = new Float64Array(2);
    const h = 6e-6 * 39.2;
    expect(fdStencilChangesContacts(p, counter, Float64Array.of(1, 39.2 + h / 2), null, scratch)).toBe(true);
    expect(fdStencilChangesContacts(p, counter, Float64Array.of(1, 39.2 + 3 * h), null, scratch)).toBe(false);
    const d = Float64Array.of(1, -1);
    expect(fdStencilChangesContacts(p, counter, Float64Array.of(1, 39.2 + h / 2), d, scratch)).toBe(true);
    expect(fdStencilChangesContacts(p, counter, Float64Array.of(1, 39.2 - 3 * h), d, scratch)).toBe(false);
    expect(last.length).toBe(2);
  });

  test('the naive mode is a contact-handling choice set to its naive value', () => {
    expect(usesNaiveContacts(BOUNCE, { restitution: 0.8, contact: 'naive' })).toBe(true);
    expect(usesNaiveContacts(BOUNCE, { restitution: 0.8, contact: 'toi' })).toBe(false);
    expect(usesNaiveContacts(BOUNCE, undefined)).toBe(false);
    // The descriptor, not the word: a system without a contact-handling choice is never naive.
    expect(usesNaiveContacts(pointMass, { restitution: 0.8, contact: 'naive' })).toBe(false);
  });
});

describe('the naive mode against the motion', () => {
  test('FD of its own phi agrees, FD of the time-of-impact motion does not: naive-contacts', () => {
    const e = { ...base, naiveContacts: true, motionDifference: 0.3 };
    expect(classifyGradientCheck(e)).toBe('naive-contacts');
    expect(classifyGradientCheck({ ...e, motionDifference: 1e-7 })).toBe('agree');
    expect(classifyGradientCheck({ ...e, naiveContacts: false })).toBe('agree');
  });

  test('the physical parameters replace naive by toi', () => {
    expect(physicalParams(BOUNCE, { contact: 'naive', restitution: 0.8 })).toEqual({
      contact: 'toi',
      restitution: 0.8,
    });
    expect(physicalParams(BOUNCE, { contact: 'toi' })).toBeNull();
  });
});
