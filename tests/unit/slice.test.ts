// The discontinuity lab's slice (src/core/slice.ts): on the lecture phi along any direction is an
// exact parabola (the model is linear in u, J = 9 I), so every sample and all three slopes have closed
// forms; with a test-only model that implements the optional `contacts` kernel the contact-count
// changes sit at known controls (a floor line y = 0 the ball passes through: state i is below it
// exactly when v_y < 4.9 (i - 1)), and bisection must locate each to its tolerance.
import { describe, expect, test } from 'vitest';
import {
  PointMass2D,
  Problem,
  SliceComputation,
  contactCounterOf,
  contactKey,
  lectureScenario,
  parseScenario,
  sliceSampleCount,
  summarizeSlice,
} from '../../src/core/index.ts';
import type { Contact } from '../../src/core/index.ts';

/** The lecture at iteration 0: u0 = (1, 40), x_9 = (9, 7.2), r = (-7, 7.2), g = 18 r = (-126, 129.6). */
const U0 = Float64Array.of(1, 40);
const G0: [number, number] = [-126, 129.6];
const PHI0 = 49 + 51.84;

describe('slice on the lecture (phi is a quadratic in u)', () => {
  const p = new Problem(lectureScenario());
  const slice = new SliceComputation(p, null, U0, { kind: 'gradient' }).run();
  const norm = Math.hypot(...G0);

  test('the direction is the normalized gradient, and the range adapts to the bowl', () => {
    expect(slice.directionUsed).toBe('gradient');
    expect(slice.d[0]).toBeCloseTo(G0[0] / norm, 14);
    expect(slice.d[1]).toBeCloseTo(G0[1] / norm, 14);
    expect(slice.gradientNorm).toBeCloseTo(norm, 10);
    expect(slice.phi0).toBeCloseTo(PHI0, 10);
    // d²phi/ds² = 2 |J d|² = 2 * 81 exactly; the bottom at s* = -|g| / 162.
    expect(slice.curvature).toBeCloseTo(162, 9);
    expect(slice.sBottom).toBeCloseTo(-norm / 162, 10);
    // W = max(2 |s*|, 0.1 (1 + 40)) = max(2.2315, 4.1) = 4.1.
    expect(slice.halfWidth).toBeCloseTo(4.1, 12);
    expect(slice.samples).toBe(41);
    expect(slice.s[20]).toBe(0);
    expect(slice.s[0]).toBeCloseTo(-4.1, 12);
    expect(slice.s[40]).toBeCloseTo(4.1, 12);
  });

  test('phi(s) = 100.84 + |g| s + 81 s² at every sample', () => {
    for (let k = 0; k < slice.samples; k++) {
      const s = slice.s[k]!;
      const exact = PHI0 + norm * s + 81 * s * s;
      expect(Math.abs(slice.phi[k]! - exact)).toBeLessThan(1e-9 * Math.max(1, exact));
    }
  });

  test('adjoint, forward and FD slopes all equal |g| + 162 s to 1e-6', () => {
    for (let k = 0; k < slice.samples; k++) {
      const exact = norm + 162 * slice.s[k]!;
      const scale = Math.max(1, Math.abs(exact));
      expect(Math.abs(slice.adjointSlope[k]! - exact) / scale).toBeLessThan(1e-6);
      expect(Math.abs(slice.forwardSlope[k]! - exact) / scale).toBeLessThan(1e-6);
      expect(Math.abs(slice.fdSlope[k]! - exact) / scale).toBeLessThan(1e-6);
      expect(slice.contacts[k]).toBe(0);
      expect(slice.stencilCrossesChange[k]).toBe(0);
    }
    expect(slice.changes).toEqual([]);
    const summary = summarizeSlice(slice);
    expect(summary.counts.agree).toBe(41);
    expect(summary.worstAdjointFd).toBeLessThan(1e-6);
    expect(summary.worstAdjointForward).toBeLessThan(1e-10);
  });

  test('the cost is bounded: 3 passes of setup plus 6 per sample', () => {
    expect(slice.modelSteps).toBe((3 + 6 * 41) * 9);
    expect(slice.phase).toBe('done');
  });

  test('along one control: d = e_2, phi(s) = phi0 + 129.6 s + 81 s²', () => {
    const c = new SliceComputation(p, null, U0, { kind: 'control', index: 1 }).run();
    expect(Array.from(c.d)).toEqual([0, 1]);
    expect(c.controlIndex).toBe(1);
    for (let k = 0; k < c.samples; k++) {
      const s = c.s[k]!;
      expect(c.phi[k]).toBeCloseTo(PHI0 + 129.6 * s + 81 * s * s, 9);
      expect(c.adjointSlope[k]).toBeCloseTo(129.6 + 162 * s, 9);
    }
  });

  test('a zero gradient falls back to the first control axis; a missing control is refused', () => {
    const star = Float64Array.of(16 / 9, 39.2); // the lecture's optimum: phi = 0, g = 0 up to round-off
    const c = new SliceComputation(p, null, star, { kind: 'gradient' });
    expect(c.phi0).toBeLessThan(1e-20);
    // Either the round-off gradient's direction or, when it is exactly zero, e_1.
    expect(Math.hypot(c.d[0]!, c.d[1]!)).toBeCloseTo(1, 14);
    expect(c.halfWidth).toBeCloseTo(0.1 * (1 + 39.2), 12);
    expect(() => new SliceComputation(p, null, U0, { kind: 'control', index: 2 })).toThrow(/control 2/);
    expect(() => new SliceComputation(p, null, [1, 2, 3], { kind: 'gradient' })).toThrow(/u0 has 3/);
  });

  test('zoom scales the range; the sample count follows N within the budget', () => {
    const c = new SliceComputation(p, null, U0, { kind: 'gradient' }, { zoom: 0.25 });
    expect(c.halfWidth).toBeCloseTo(4.1 / 4, 12);
    expect(sliceSampleCount(9)).toBe(41);
    expect(sliceSampleCount(100_000)).toBe(33);
    expect(sliceSampleCount(10_000_000)).toBe(9);
  });
});

/**
 * A test-only model implementing the optional `contacts` kernel: the lecture's point mass with a floor
 * line y = 0 it passes through (no bounce, so phi stays the lecture's); a contact for every state
 * x_1..x_N below the line. With dt = 1, y_i = v_y i - 4.9 i (i - 1), so state i is below exactly when
 * v_y < 4.9 (i - 1): the count changes at v_y = 4.9 (i - 1), i.e. 34.3 (i = 8) and 39.2 (i = 9).
 */
class FloorLine extends PointMass2D {
  contacts(x: Float64Array, _inputs: Float64Array, _io: number, _stride: number, steps: number): Contact[] {
    const out: Contact[] = [];
    for (let i = 1; i <= steps; i++)
      if (x[4 * i + 1]! < 0)
        out.push({ step: i - 1, fraction: 1, body: 0, surface: 'floor line', x: x[4 * i]!, y: 0 });
    return out;
  }
}

describe('contact changes along a slice (test-only model with contacts)', () => {
  const scenario = lectureScenario();
  const p = new Problem(scenario);
  const params = { dt: 1, gravity: 9.8, drag: 0, wind: [0, 0] as const };
  const counter = contactCounterOf(p, new FloorLine(params))!;

  test('the counter reads the trajectory the last evaluation left', () => {
    p.value(Float64Array.of(1, 40));
    expect(counter(Float64Array.of(1, 40))).toBe(0);
    p.value(Float64Array.of(1, 30));
    expect(counter(Float64Array.of(1, 30))).toBe(2); // v_y = 30 < 34.3 and < 39.2: states 8 and 9
    expect(contactCounterOf(p, new PointMass2D(params))).toBeNull();
  });

  test('both changes are located to the bisection tolerance, counts written', () => {
    // v_y from 30 to 50 (s = v_y - 40), 9 samples: the changes fall in different sample intervals.
    const c = new SliceComputation(
      p,
      counter,
      U0,
      { kind: 'control', index: 1 },
      { halfWidth: 10, samples: 9 },
    );
    c.run();
    expect(c.tolerance).toBeCloseTo(2e-6, 15);
    expect(Array.from(c.contacts)).toEqual([2, 2, 1, 1, 0, 0, 0, 0, 0]);
    expect(c.changes.length).toBe(2);
    const [a, b] = c.changes;
    expect(a!.countLeft).toBe(2);
    expect(a!.countRight).toBe(1);
    expect(b!.countLeft).toBe(1);
    expect(b!.countRight).toBe(0);
    for (const [ch, vy] of [
      [a!, 34.3],
      [b!, 39.2],
    ] as const) {
      expect(ch.sRight - ch.sLeft).toBeLessThanOrEqual(c.tolerance);
      expect(ch.sLeft).toBeLessThanOrEqual(vy - 40 + 1e-12);
      expect(ch.sRight).toBeGreaterThanOrEqual(vy - 40 - 1e-12);
      // phi is the lecture's (the floor line does not act): continuous, no kink.
      expect(Math.abs(ch.phiRight - ch.phiLeft)).toBeLessThan(1e-3);
    }
    const summary = summarizeSlice(c);
    expect(summary.changes.map((ch) => ch.kind)).toEqual(['smooth', 'smooth']);
    expect(summary.changes[0]!.s).toBeCloseTo(-5.7, 5);
    expect(summary.changes[1]!.s).toBeCloseTo(-0.8, 5);
  });

  test('two changes inside one sample interval are both found', () => {
    // 3 samples: v_y = 30, 40, 50; [30, 40] holds both changes.
    const c = new SliceComputation(
      p,
      counter,
      U0,
      { kind: 'control', index: 1 },
      { halfWidth: 10, samples: 3 },
    );
    c.run();
    expect(Array.from(c.contacts)).toEqual([2, 0, 0]);
    expect(c.changes.map((ch) => [ch.countLeft, ch.countRight])).toEqual([
      [2, 1],
      [1, 0],
    ]);
    expect(c.changes[0]!.sLeft).toBeLessThanOrEqual(-5.7 + 1e-12);
    expect(c.changes[0]!.sRight).toBeGreaterThanOrEqual(-5.7 - 1e-12);
    expect(c.changes[1]!.sRight - c.changes[1]!.sLeft).toBeLessThanOrEqual(c.tolerance);
    expect(c.changes[1]!.sLeft).toBeLessThanOrEqual(-0.8 + 1e-12);
    expect(c.changes[1]!.sRight).toBeGreaterThanOrEqual(-0.8 - 1e-12);
    // Bisection cost: about log2(10 / 2e-6) = 22 iterations per change, one simulation each.
    expect(c.modelSteps).toBeLessThan((3 + 6 * 3 + 2 * (24 + 4)) * 9);
  });

  test('an FD stencil that straddles a change is flagged', () => {
    // A sample exactly at v_y = 39.2 + h/2 has its minus point below the change.
    const h = 6e-6 * 39.2;
    const u = Float64Array.of(1, 39.2 + h / 2);
    const c = new SliceComputation(
      p,
      counter,
      u,
      { kind: 'control', index: 1 },
      { halfWidth: 1, samples: 3 },
    );
    c.run();
    expect(c.contacts[1]).toBe(0);
    expect(c.stencilCrossesChange[1]).toBe(1);
    expect(summarizeSlice(c).agreement[1]).toBe('stencil');
  });
});

describe('summarizeSlice classifies samples and changes', () => {
  const base = {
    s: Float64Array.of(0, 1, 2, 3),
    samples: 4,
    phi: Float64Array.of(1, 1, 1, 1),
    adjointSlope: Float64Array.of(1, 2, 3, 4),
    forwardSlope: Float64Array.of(1, 2, 3, 4.1),
    fdSlope: Float64Array.of(1, 2.5, 3, 4.1),
    fdStep: Float64Array.of(1e-5, 1e-5, 1e-5, 1e-5),
    stencilCrossesChange: Uint8Array.of(0, 0, 1, 0),
    changes: [
      {
        sLeft: 0,
        sRight: 1e-6,
        countLeft: 0,
        countRight: 1,
        phiLeft: 1,
        phiRight: 2,
        slopeLeft: 1,
        slopeRight: 1,
      },
      {
        sLeft: 1,
        sRight: 1 + 1e-6,
        countLeft: 1,
        countRight: 2,
        phiLeft: 1,
        phiRight: 1 + 1e-6,
        slopeLeft: 1,
        slopeRight: -1,
      },
      {
        sLeft: 2,
        sRight: 2 + 1e-6,
        countLeft: 2,
        countRight: 1,
        phiLeft: 1,
        phiRight: 1,
        slopeLeft: 1,
        slopeRight: 1,
      },
    ],
  };
  test('agree, analytic-vs-fd, stencil, adjoint-vs-forward; jump, kink, smooth', () => {
    const s = summarizeSlice(base);
    expect(s.agreement).toEqual(['agree', 'analytic-vs-fd', 'stencil', 'adjoint-vs-forward']);
    expect(s.counts).toEqual({
      agree: 1,
      'analytic-vs-fd': 1,
      stencil: 1,
      'adjoint-vs-forward': 1,
      'fd-truncation': 0,
    });
    expect(s.worstAdjointFd).toBeCloseTo(0.5 / 2.5, 12);
    expect(s.worstAdjointForward).toBeCloseTo(0.1 / 4.1, 12);
    expect(s.changes.map((c) => c.kind)).toEqual(['jump', 'kink', 'smooth']);
    expect(s.changes[0]!.jump).toBe(1);
  });
});

describe('a reference simulation for FD (what a naive-contact gradient is compared with)', () => {
  test('FD measures the reference; adjoint and forward the differentiated simulation', () => {
    // The differentiated simulation: the lecture (g = 9.8). The reference: g = 10, whose phi along
    // v0y is (x9 - 16)² + (9 v_y - 360)² at v_x = 1: slope 18 (9 v_y - 360) per unit v_y.
    const p = new Problem(lectureScenario());
    const ref = new Problem({ ...lectureScenario(), params: { ...lectureScenario().params, gravity: 10 } });
    const c = new SliceComputation(
      p,
      null,
      U0,
      { kind: 'control', index: 1 },
      { samples: 5, reference: { problem: ref, counter: null } },
    ).run();
    for (let k = 0; k < 5; k++) {
      const vy = 40 + c.s[k]!;
      expect(c.adjointSlope[k]).toBeCloseTo(18 * (9 * vy - 352.8), 8);
      expect(c.forwardSlope[k]).toBeCloseTo(18 * (9 * vy - 352.8), 8);
      expect(c.fdSlope[k]).toBeCloseTo(18 * (9 * vy - 360), 5);
      expect(c.referencePhi![k]).toBeCloseTo(49 + (9 * vy - 360) ** 2, 8);
    }
    // 0.1 (1 + 40) = 4.1 half-width: the slopes differ by 18 * 7.2 = 129.6 everywhere.
    expect(summarizeSlice(c).counts['analytic-vs-fd']).toBe(5);
    // 7 passes a sample, and 2 more where FD disagrees (FD with 2h: its truncation, 0 on a quadratic).
    expect(c.modelSteps).toBe((3 + 9 * 5) * 9);
    expect(
      () =>
        new SliceComputation(
          p,
          null,
          U0,
          { kind: 'gradient' },
          { reference: { problem: new Problem({ ...lectureScenario(), controls: 'both' }), counter: null } },
        ),
    ).toThrow(/reference simulation has 20 controls/);
  });
});

describe('contactKey', () => {
  test('equal for the same contacts; changes when one moves into the next step or to another surface', () => {
    const c = (step: number, surface = 'floor'): Contact => ({
      step,
      fraction: 0.5,
      body: 0,
      surface,
      x: 0,
      y: 0,
    });
    expect(contactKey([c(3), c(9)])).toBe(contactKey([{ ...c(3), fraction: 0.9 }, c(9)]));
    expect(contactKey([c(3), c(9)])).not.toBe(contactKey([c(4), c(9)]));
    expect(contactKey([c(3)])).not.toBe(contactKey([c(3, 'right wall')]));
    expect(contactKey([])).toBe(0);
  });
});

describe('an impact crossing a step boundary is a marked kink (the contact count stays 1)', () => {
  // Issue 19's repro: the ball lands exactly at the end of a step at the iterate, so the adjoint there
  // is the one-sided slope (-0.0084 along v0y) while central FD straddles the kink (-0.2065).
  const parsed = parseScenario({
    version: 2,
    system: 'bounce',
    steps: 12,
    dt: 0.1,
    params: { restitution: 0.8 },
    start: { position: [0, 2.058], velocity: [1, 0] },
    controls: 'initial-velocity',
    keyframes: [{ step: 12, position: [1.5, 0.5], velocity: null, weight: 1 }],
  });
  if (!parsed.ok) throw new Error(JSON.stringify(parsed.errors));
  const p = new Problem(parsed.scenario);
  const u0 = p.initialControls();

  test('along v0y: the kink at s = 0 is located, its FD sample is flagged, and nothing is blamed', () => {
    const slice = new SliceComputation(
      p,
      contactCounterOf(p, p.model),
      u0,
      { kind: 'control', index: 1 },
      {
        halfWidth: 0.5,
      },
    ).run();
    const summary = summarizeSlice(slice);
    const atZero = summary.changes.filter((ch) => Math.abs(ch.s) < 1e-3);
    expect(atZero).toHaveLength(1);
    expect(atZero[0]).toMatchObject({ countLeft: 1, countRight: 1, kind: 'kink' });
    const k0 = (slice.samples - 1) / 2;
    expect(slice.adjointSlope[k0]).toBeCloseTo(-0.0084267, 6);
    expect(slice.fdSlope[k0]).toBeCloseTo(-0.2065, 3);
    expect(slice.stencilCrossesChange[k0]).toBe(1);
    expect(summary.counts['analytic-vs-fd']).toBe(0);
    expect(summary.counts['adjoint-vs-forward']).toBe(0);
    // The slope changes across it: -0.40 on the far side against -0.0084 (landing in the next step).
    const ch = slice.changes.find((c) => Math.abs(0.5 * (c.sLeft + c.sRight)) < 1e-3)!;
    expect(Math.abs(ch.slopeRight - ch.slopeLeft)).toBeGreaterThan(0.3);
  });
});
