// The bouncing ball's fast paths (src/core/systems/bounce/bounce.ts) against its general code, bit for bit
// (Object.is on every number: signed zeros and NaN count): the floor-only, drag-free sweeps
// (simulateFloorSweep, adjointFloorSweep) against the per-step kernels and against the general sweeps
// of the same scene with walls too far away to be reached, at any floor height and gravity, and with
// adjoint seeds that include ±0, ±Infinity, NaN and numbers so large that the backward pass
// overflows; and the sweeps' test for a step that meets no surface (`free`) at the ledge's corners,
// where a straight path meets its top or a side exactly at an end (random trajectories through walls
// and the ledge are in bounce.test.ts, "the sweeps equal the per-step kernels bit for bit").
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import type { Model } from '../../src/core/system.ts';
import { BOUNCE_PHYSICS } from '../../src/core/systems/bounce/model.ts';

/** Uniform numbers in [min, max] (fc.double leans towards tiny magnitudes, which hides bounces). */
const finite = (min: number, max: number) =>
  fc.integer({ min: 0, max: 1 << 30 }).map((k) => min + ((max - min) * k) / (1 << 30));

/** An adjoint seed entry: ordinary, or one of the numbers where s + 0·x is not s. */
const seedEntry = fc.oneof(
  finite(-3, 3),
  fc.constantFrom(0, -0),
  fc.constantFrom(Infinity, -Infinity, NaN, 1e308, -1e308, 5e-324, -5e-324),
);

const floorCase = fc.record({
  dt: finite(0.01, 0.1),
  steps: fc.integer({ min: 10, max: 120 }),
  floor: fc.oneof(fc.constant(0), finite(-2, 2)),
  gravity: fc.oneof(fc.constant(9.8), finite(-20, 20)),
  restitution: finite(0, 1),
  px: finite(-1, 1),
  height: finite(0, 4), // start above the floor, m
  vx: finite(-3, 6),
  vy: finite(-8, 8),
  forceScale: fc.constantFrom(0, 1, 30),
  seed: fc.integer({ min: 1, max: 1e6 }),
  l: fc.tuple(seedEntry, seedEntry, seedEntry, seedEntry),
  withForceAdjoint: fc.boolean(),
  split: finite(0, 1), // where a sweep over part of the steps ends
});
type FloorCase = typeof floorCase extends fc.Arbitrary<infer C> ? C : never;

/** The floor-only, drag-free TOI model (its sweeps take the loops of their own), and the same scene
 * with walls a billion metres away (its sweeps take the general loops, the walls never reached). */
function models(c: FloorCase): { fast: Model; general: Model } {
  const params = { restitution: c.restitution, floor: c.floor, gravity: c.gravity };
  return {
    fast: BOUNCE_PHYSICS.compile({ dt: c.dt, controls: 'both', params }),
    general: BOUNCE_PHYSICS.compile({
      dt: c.dt,
      controls: 'both',
      params: { ...params, walls: 'both', leftWall: -1e9, rightWall: 1e9 },
    }),
  };
}

/** Pseudo-random forces in [-s, s] (a small LCG, so a case repeats). */
function forcesOf(c: FloorCase): Float64Array {
  const f = new Float64Array(2 * c.steps);
  let r = c.seed;
  for (let i = 0; i < f.length; i++) {
    r = (r * 1103515245 + 12345) % 2147483648;
    f[i] = c.forceScale * ((r / 2147483648) * 2 - 1);
  }
  return f;
}

/** The first index where a and b differ by Object.is, or -1. */
function firstDifference(a: Float64Array, b: Float64Array): number {
  if (a.length !== b.length) return 0;
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return i;
  return -1;
}

/** The trajectory of model m for case c (simulateSweep). */
function trajectory(m: Model, c: FloorCase, forces: Float64Array): Float64Array {
  const x = new Float64Array(4 * (c.steps + 1));
  x.set([c.px, c.floor + c.height, c.vx, c.vy]);
  m.simulateSweep(x, 0, c.steps, forces, 0, 2);
  return x;
}

/** The adjoint sweep of m over steps [from, to) at trajectory x: l_from and the force adjoints (at offset 3). */
function adjoint(
  m: Model,
  c: FloorCase,
  x: Float64Array,
  forces: Float64Array,
  from: number,
  to: number,
): { l: Float64Array; outA: Float64Array } {
  const l = Float64Array.from(c.l);
  const outA = new Float64Array(3 + 2 * c.steps).fill(-7);
  m.adjointSweep(l, 0, c.withForceAdjoint ? outA : null, 3, x, forces, 0, 2, from, to);
  return { l, outA };
}

/** The same by the per-step adjoint kernel (replay and the adjoint of the replayed step). */
function adjointByStep(
  m: Model,
  c: FloorCase,
  x: Float64Array,
  forces: Float64Array,
  from: number,
  to: number,
): { l: Float64Array; outA: Float64Array } {
  const l = Float64Array.from(c.l);
  const outA = new Float64Array(3 + 2 * c.steps).fill(-7);
  for (let i = to - 1; i >= from; i--)
    m.stepAdjoint(l, 0, c.withForceAdjoint ? outA : null, 3 + 2 * i, x, 4 * i, forces, 2 * i, l, 0);
  return { l, outA };
}

describe('the floor-only, drag-free sweeps equal the general code bit for bit', () => {
  test('simulateFloorSweep = the general simulateSweep = the per-step kernel, at any floor and gravity', () => {
    let bounced = 0;
    fc.assert(
      fc.property(floorCase, (c) => {
        const { fast, general } = models(c);
        const forces = forcesOf(c);
        const x = trajectory(fast, c, forces);
        expect(firstDifference(x, trajectory(general, c, forces))).toBe(-1);
        const y = new Float64Array(x.length);
        y.set(x.subarray(0, 4));
        for (let i = 0; i < c.steps; i++) fast.step(y, 4 * i + 4, y, 4 * i, forces, 2 * i);
        expect(firstDifference(x, y)).toBe(-1);
        if (fast.contacts!(x, forces, 0, 2, c.steps).length > 0) bounced++;
      }),
      { numRuns: 150 },
    );
    // The property must have seen bounces, not only free flight.
    expect(bounced).toBeGreaterThan(50);
  });

  test('adjointFloorSweep = the general adjointSweep = the per-step kernel, with seeds at ±0, ±Infinity, NaN and overflow', () => {
    let special = 0;
    fc.assert(
      fc.property(floorCase, (c) => {
        const { fast, general } = models(c);
        const forces = forcesOf(c);
        const x = trajectory(fast, c, forces);
        const mid = Math.floor(c.split * c.steps);
        for (const [from, to] of [
          [0, c.steps],
          [mid, c.steps],
          [0, mid],
        ] as const) {
          const a = adjoint(fast, c, x, forces, from, to);
          const b = adjoint(general, c, x, forces, from, to);
          const s = adjointByStep(fast, c, x, forces, from, to);
          expect(firstDifference(a.l, b.l)).toBe(-1);
          expect(firstDifference(a.outA, b.outA)).toBe(-1);
          expect(firstDifference(a.l, s.l)).toBe(-1);
          expect(firstDifference(a.outA, s.outA)).toBe(-1);
        }
        if (c.l.some((v) => v === 0 || !Number.isFinite(v) || Math.abs(v) > 1e300)) special++;
      }),
      { numRuns: 200 },
    );
    expect(special).toBeGreaterThan(50);
  });

  test('a zero position adjoint, and an adjoint that overflows, keep the free step as written', () => {
    // Free flight well above the floor: every step is a free step.
    const c: FloorCase = {
      dt: 0.05,
      steps: 40,
      floor: 0,
      gravity: 9.8,
      restitution: 0.8,
      px: 0,
      height: 100,
      vx: 1,
      vy: 1,
      forceScale: 0,
      seed: 1,
      l: [-0, 1, -0, 0],
      withForceAdjoint: true,
      split: 0.5,
    };
    const { fast } = models(c);
    const forces = forcesOf(c);
    const x = trajectory(fast, c, forces);
    // l_p = (-0, 1), l_v = (-0, +0): the free step as written gives l_vx + (dt (-0) + 0 (dt (-0)) +
    // 0 (dt (+0))) = -0 + ((-0 + -0) + +0) = +0, where l_vx + dt l_px would stay -0.
    const a = adjoint(fast, c, x, forces, 0, c.steps);
    expect(Object.is(a.l[2], 0)).toBe(true);
    const s = adjointByStep(fast, c, x, forces, 0, c.steps);
    expect(firstDifference(a.l, s.l)).toBe(-1);
    expect(firstDifference(a.outA, s.outA)).toBe(-1);
    // The velocity adjoint grows by dt l_p = 5e306 a step and overflows to Infinity; from the step
    // after, 0 (dt Infinity) = NaN makes it NaN (l_v + dt l_p would have stayed Infinity).
    const big: FloorCase = { ...c, l: [1e308, 1e308, 1e308, 1e308] };
    const o = adjoint(fast, big, x, forces, 0, c.steps);
    expect(Number.isNaN(o.l[2])).toBe(true);
    const os = adjointByStep(fast, big, x, forces, 0, c.steps);
    expect(firstDifference(o.l, os.l)).toBe(-1);
    expect(firstDifference(o.outA, os.outA)).toBe(-1);
  });
});

/**
 * The three sweeps of m over n steps from x0 (zero forces) against the per-step kernels, Object.is
 * on every number; returns the contacts' surfaces.
 */
function sweepsAgainstSteps(m: Model, x0: readonly number[], n: number): string[] {
  const forces = new Float64Array(2 * n);
  const x = new Float64Array(4 * (n + 1));
  x.set(x0);
  m.simulateSweep(x, 0, n, forces, 0, 2);
  const y = new Float64Array(x.length);
  y.set(x0);
  for (let i = 0; i < n; i++) m.step(y, 4 * i + 4, y, 4 * i, forces, 2 * i);
  expect(firstDifference(x, y)).toBe(-1);
  const d = Float64Array.of(0.3, -0.2, 0.7, 1.1);
  const da = new Float64Array(2 * n).fill(0.5);
  const dx = Float64Array.from(d),
    dy = Float64Array.from(d);
  m.tangentSweep(dx, 0, x, forces, 0, 2, 0, n, da, 0);
  for (let i = 0; i < n; i++) m.stepTangent(dy, 0, x, 4 * i, forces, 2 * i, dy, 0, da, 2 * i);
  expect(firstDifference(dx, dy)).toBe(-1);
  const l = Float64Array.of(0.3, -0.7, 1.1, 0.2),
    l2 = Float64Array.from(l);
  const ga = new Float64Array(2 * n),
    gb = new Float64Array(2 * n);
  m.adjointSweep(l, 0, ga, 0, x, forces, 0, 2, 0, n);
  for (let i = n - 1; i >= 0; i--) m.stepAdjoint(l2, 0, gb, 2 * i, x, 4 * i, forces, 2 * i, l2, 0);
  expect(firstDifference(l, l2)).toBe(-1);
  expect(firstDifference(ga, gb)).toBe(-1);
  return m.contacts!(x, forces, 0, 2, n).map((c) => c.surface);
}

describe('a step that meets no surface (the sweeps take it as plain Euler) is decided exactly', () => {
  // dt = 1/4 s, a ledge on a floor at y = -1 reaching y = 1 over x = 2..4: dyadic numbers, so each
  // path below meets a ledge's corner exactly, with no rounding.
  const ledgeScene = (gravity: number): Model =>
    BOUNCE_PHYSICS.compile({
      dt: 0.25,
      controls: 'both',
      params: {
        gravity,
        restitution: 0.5,
        floor: -1,
        ledge: 'on',
        ledgeHeight: 1,
        ledgeLeft: 2,
        ledgeWidth: 2,
        walls: 'both',
        leftWall: -8,
        rightWall: 8,
      },
    });

  test('a path that meets the ledge at a corner or at an end of a side is a contact, in every sweep', () => {
    const m = ledgeScene(0);
    // The top at its right end: from (3.5, 1.5) at (4, -4) m/s, at t = 1/8 s, x = 4.
    expect(sweepsAgainstSteps(m, [3.5, 1.5, 4, -4], 2)[0]).toBe('ledge');
    // The top at its left end (and the left side at its top, at the same moment).
    expect(sweepsAgainstSteps(m, [1.5, 1.5, 4, -4], 2)[0]).toBe('ledge');
    // The left side at the floor's height, sliding along the floor.
    expect(sweepsAgainstSteps(m, [1.5, -1, 4, 0], 2)[0]).toBe('ledge side');
    // The right side at the top's height, from the right (the top's right end at the same moment).
    expect(sweepsAgainstSteps(m, [4.5, 1.5, -4, -4], 2)[0]).toBe('ledge');
    // The right side at its top end, moving up (it meets no top from below).
    expect(sweepsAgainstSteps(m, [4.5, 0.5, -4, 4], 1)).toEqual(['ledge side']);
    // The right side just below its top, and the left wall's and the right wall's planes.
    expect(sweepsAgainstSteps(m, [4.5, 0.5, -4, 0], 2)[0]).toBe('ledge side');
    expect(sweepsAgainstSteps(m, [-7.5, 0, -2, 0], 2)[0]).toBe('left wall');
    expect(sweepsAgainstSteps(m, [7.5, 0, 2, 0], 2)[0]).toBe('right wall');
  });

  test('a path that passes a corner by one step of round-off is free, in every sweep', () => {
    const m = ledgeScene(0);
    // Just right of the top's right end; just above the right side's top end (moving up).
    expect(sweepsAgainstSteps(m, [3.5 + 2 ** -40, 1.5, 4, -4], 2)).toEqual([]);
    expect(sweepsAgainstSteps(m, [4.5, 0.5 + 2 ** -40, -4, 4], 1)).toEqual([]);
  });

  test('with gravity and drag, through walls and the ledge, the sweeps equal the kernels', () => {
    const m = BOUNCE_PHYSICS.compile({
      dt: 0.05,
      controls: 'both',
      params: {
        restitution: 0.9,
        drag: 0.05,
        wind: [1, -0.5],
        floor: 0,
        ledge: 'on',
        ledgeHeight: 1,
        ledgeLeft: 2,
        ledgeWidth: 1.5,
        walls: 'both',
        leftWall: -1,
        rightWall: 5,
      },
    });
    const surfaces = sweepsAgainstSteps(m, [0, 3, 4, 2], 400);
    for (const s of ['floor', 'ledge', 'ledge side', 'left wall', 'right wall'])
      expect(surfaces).toContain(s);
  });
});
