/**
 * The rope's kernels (src/core/systems/rope/rope.ts) against finite differences and each other, for both
 * integrators and every control mode: tangent = central FD of `step`, adjoint = transpose of the
 * tangent (the dot-product test), sweeps = per-step kernels bit for bit, aliasing, forward gradient =
 * adjoint gradient to 1e-10, the stability number's limit, and the energy of the undamped symplectic
 * rope bounded over 10,000 steps.
 */
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import type { RopeModel } from '../../src/core/systems/rope/model.ts';
import { ROPE_PHYSICS } from '../../src/core/systems/rope/model.ts';
import {
  ROPE,
  ropeConstants,
  ropeExplicitStableDt,
  ropeStabilityNumber,
  ropeStabilityWarning,
} from '../../src/core/systems/rope/rope.ts';
import type { ControlMode } from '../../src/core/scenario.ts';
import type { ParamValues } from '../../src/core/system.ts';

type Mode = ControlMode;
const MODES: readonly Mode[] = ['hand', 'forces', 'initial-velocity'];
const INTEGRATORS = ['symplectic', 'explicit'] as const;

function rope(params: ParamValues, dt: number, controls: Mode): RopeModel {
  return ROPE_PHYSICS.compile({ dt, params, controls }) as RopeModel;
}

/** A seeded generator (mulberry32) for the states of the property tests. */
function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A bent rope: the initial line, every particle moved by up to 30 % of l, random velocities. */
function randomState(m: RopeModel, rnd: () => number): Float64Array {
  const x = new Float64Array(m.nx);
  m.initialState(x, 0, [0.3, 1.2], [0.5, -0.2]);
  const l = m.constants.restLength;
  for (let j = 0; j < m.particles; j++) {
    x[4 * j]! += 0.3 * l * (rnd() - 0.5);
    x[4 * j + 1]! += 0.3 * l * (rnd() - 0.5);
    x[4 * j + 2] = 2 * (rnd() - 0.5);
    x[4 * j + 3] = 2 * (rnd() - 0.5);
  }
  return x;
}

const randomVector = (n: number, rnd: () => number): Float64Array =>
  Float64Array.from({ length: n }, () => 2 * rnd() - 1);

const dot = (a: Float64Array, b: Float64Array): number => a.reduce((t, v, i) => t + v * b[i]!, 0);

const settingsArb = fc.record({
  particles: fc.integer({ min: 2, max: 6 }),
  integrator: fc.constantFrom(...INTEGRATORS),
  mode: fc.constantFrom(...MODES),
  anchor: fc.constantFrom('pinned', 'free'),
  damping: fc.constantFrom(0, 0.7),
  airDrag: fc.constantFrom(0, 0.4),
  seed: fc.integer(),
});

function modelOf(s: {
  particles: number;
  integrator: string;
  mode: Mode;
  anchor: string;
  damping: number;
  airDrag: number;
}): RopeModel {
  return rope(
    {
      particles: s.particles,
      integrator: s.integrator,
      anchor: s.anchor,
      damping: s.damping,
      airDrag: s.airDrag,
      stiffness: 300,
      mass: 0.1,
    },
    0.01,
    s.mode,
  );
}

describe('rope kernels: tangent and adjoint', () => {
  test('the tangent equals central finite differences of step (both integrators, every mode)', () => {
    fc.assert(
      fc.property(settingsArb, (s) => {
        const m = modelOf(s);
        const rnd = random(s.seed);
        const x = randomState(m, rnd);
        const a = randomVector(m.na, rnd);
        const dx = randomVector(m.nx, rnd);
        const da = randomVector(m.na, rnd);
        const t = m.stepTangent(new Float64Array(m.nx), 0, x, 0, a, 0, dx, 0, da, 0);
        const h = 1e-6;
        const plus = m.step(
          new Float64Array(m.nx),
          0,
          x.map((v, i) => v + h * dx[i]!),
          0,
          a.map((v, i) => v + h * da[i]!),
          0,
        );
        const minus = m.step(
          new Float64Array(m.nx),
          0,
          x.map((v, i) => v - h * dx[i]!),
          0,
          a.map((v, i) => v - h * da[i]!),
          0,
        );
        const scale = Math.max(1, ...Array.from(t, Math.abs));
        for (let r = 0; r < m.nx; r++) {
          const fd = (plus[r]! - minus[r]!) / (2 * h);
          expect(Math.abs(t[r]! - fd)).toBeLessThan(1e-6 * scale);
        }
      }),
      { numRuns: 150 },
    );
  });

  test('the adjoint is the tangent transposed: <l, J v> = <J^T l, v> to 1e-12', () => {
    fc.assert(
      fc.property(settingsArb, (s) => {
        const m = modelOf(s);
        const rnd = random(s.seed);
        const x = randomState(m, rnd);
        const a = randomVector(m.na, rnd);
        const dx = randomVector(m.nx, rnd);
        const da = randomVector(m.na, rnd);
        const l = randomVector(m.nx, rnd);
        const jv = m.stepTangent(new Float64Array(m.nx), 0, x, 0, a, 0, dx, 0, da, 0);
        const lx = new Float64Array(m.nx);
        const la = new Float64Array(m.na);
        m.stepAdjoint(lx, 0, la, 0, x, 0, a, 0, l, 0);
        const left = dot(l, jv);
        const right = dot(lx, dx) + dot(la, da);
        const scale = Math.max(1, Math.abs(left), dot(l, l), dot(jv, jv));
        expect(Math.abs(left - right)).toBeLessThan(1e-12 * scale);
        // 'initial-velocity' has no per-step controls, but its god-force input still has a column
        // (zero forces): its adjoint is the forces' one.
      }),
      { numRuns: 150 },
    );
  });

  test('a null input direction is a zero one; the outA null adjoint gives the same state adjoint', () => {
    const m = rope({ particles: 5, damping: 0.5 }, 0.01, 'forces');
    const rnd = random(7);
    const x = randomState(m, rnd);
    const a = randomVector(m.na, rnd);
    const dx = randomVector(m.nx, rnd);
    const t0 = m.stepTangent(new Float64Array(m.nx), 0, x, 0, a, 0, dx, 0, null, 0);
    const t1 = m.stepTangent(new Float64Array(m.nx), 0, x, 0, a, 0, dx, 0, new Float64Array(m.na), 0);
    expect(Array.from(t0)).toEqual(Array.from(t1));
    const l = randomVector(m.nx, rnd);
    const l0 = new Float64Array(m.nx);
    const l1 = new Float64Array(m.nx);
    m.stepAdjoint(l0, 0, null, 0, x, 0, a, 0, l, 0);
    m.stepAdjoint(l1, 0, new Float64Array(m.na), 0, x, 0, a, 0, l, 0);
    expect(Array.from(l0)).toEqual(Array.from(l1));
  });
});

describe('rope kernels: offsets, aliasing, sweeps', () => {
  for (const integrator of INTEGRATORS)
    for (const mode of MODES)
      test(`${integrator}, ${mode}: in place = out of place, offsets respected`, () => {
        const m = rope({ particles: 4, integrator, damping: 0.3, airDrag: 0.2 }, 0.01, mode);
        const rnd = random(11);
        const x = randomState(m, rnd);
        const a = randomVector(m.na, rnd);
        const dx = randomVector(m.nx, rnd);
        const da = randomVector(m.na, rnd);
        const l = randomVector(m.nx, rnd);
        const step = m.step(new Float64Array(m.nx), 0, x, 0, a, 0);
        const inPlace = Float64Array.from(x);
        expect(m.step(inPlace, 0, inPlace, 0, a, 0)).toBe(inPlace);
        expect(Array.from(inPlace)).toEqual(Array.from(step));
        // Offsets: the same state and input 3 and 5 entries into longer arrays.
        const xs = new Float64Array(m.nx + 3);
        xs.set(x, 3);
        const as = new Float64Array(m.na + 5);
        as.set(a, 5);
        const out = new Float64Array(m.nx + 2);
        m.step(out, 2, xs, 3, as, 5);
        expect(Array.from(out.subarray(2))).toEqual(Array.from(step));
        const tangent = m.stepTangent(new Float64Array(m.nx), 0, x, 0, a, 0, dx, 0, da, 0);
        const tIn = Float64Array.from(dx);
        m.stepTangent(tIn, 0, x, 0, a, 0, tIn, 0, da, 0);
        expect(Array.from(tIn)).toEqual(Array.from(tangent));
        const lOut = new Float64Array(m.nx);
        const aOut = new Float64Array(m.na);
        m.stepAdjoint(lOut, 0, aOut, 0, x, 0, a, 0, l, 0);
        const lIn = Float64Array.from(l);
        const aIn = new Float64Array(m.na);
        m.stepAdjoint(lIn, 0, aIn, 0, x, 0, a, 0, lIn, 0);
        expect(Array.from(lIn)).toEqual(Array.from(lOut));
        expect(Array.from(aIn)).toEqual(Array.from(aOut));
      });

  for (const integrator of INTEGRATORS)
    for (const mode of MODES)
      test(`${integrator}, ${mode}: the three sweeps equal the per-step kernels`, () => {
        const m = rope({ particles: 5, integrator, damping: 0.4 }, 0.01, mode);
        const rnd = random(3);
        const N = 12;
        const { nx, na } = m;
        const stride = mode === 'initial-velocity' ? 0 : na;
        const inputs =
          mode === 'initial-velocity' ? new Float64Array(na) : randomVector(N * na, rnd).map((v) => 0.3 * v);
        const x = new Float64Array(nx * (N + 1));
        x.set(randomState(m, rnd));
        m.simulateSweep(x, 0, N, inputs, 0, stride);
        const y = new Float64Array(nx * (N + 1));
        y.set(x.subarray(0, nx));
        for (let i = 0; i < N; i++) m.step(y, nx * (i + 1), y, nx * i, inputs, stride * i);
        expect(Array.from(x)).toEqual(Array.from(y));

        // Tangent over steps 3..9 at offset 2 of a longer buffer, with input directions.
        const da = randomVector(N * na, rnd);
        const start = randomVector(nx, rnd);
        const swept = new Float64Array(nx + 2);
        swept.set(start, 2);
        m.tangentSweep(swept, 2, x, inputs, 0, stride, 3, 9, da, 0);
        const byStep = Float64Array.from(start);
        for (let i = 3; i < 9; i++)
          m.stepTangent(byStep, 0, x, nx * i, inputs, stride * i, byStep, 0, da, na * i);
        expect(Array.from(swept.subarray(2))).toEqual(Array.from(byStep));

        // Adjoint backwards over 9..3 with every step's input adjoint.
        const l0 = randomVector(nx, rnd);
        const lSweep = Float64Array.from(l0);
        const aSweep = new Float64Array(N * na);
        m.adjointSweep(lSweep, 0, aSweep, 0, x, inputs, 0, stride, 3, 9);
        const lStep = Float64Array.from(l0);
        const aStep = new Float64Array(N * na);
        for (let i = 8; i >= 3; i--)
          m.stepAdjoint(lStep, 0, aStep, na * i, x, nx * i, inputs, stride * i, lStep, 0);
        expect(Array.from(lSweep)).toEqual(Array.from(lStep));
        expect(Array.from(aSweep)).toEqual(Array.from(aStep));
      });
});

/**
 * phi(u) = sum_k w_k |p_{body_k}(x_{step_k}) - target_k|^2 + lambda sum_i |a_i|^2 for a rope, and its
 * gradient by the adjoint and by forward sensitivities, built by hand from the kernels (the way the
 * generic Problem does it).
 */
interface Goal {
  step: number;
  body: number;
  target: [number, number];
  weight: number;
}

class RopeObjective {
  readonly nu: number;
  readonly x: Float64Array;
  readonly inputs: Float64Array;
  readonly stride: number;
  constructor(
    readonly m: RopeModel,
    readonly steps: number,
    readonly goals: Goal[],
    readonly effort: number,
    readonly mode: Mode,
  ) {
    this.nu = mode === 'initial-velocity' ? m.velocityIndices.length : steps * m.na;
    this.x = new Float64Array(m.nx * (steps + 1));
    this.stride = mode === 'initial-velocity' ? 0 : m.na;
    this.inputs = new Float64Array(mode === 'initial-velocity' ? m.na : steps * m.na);
  }

  private simulate(u: Float64Array): void {
    const { m, x } = this;
    m.initialState(x, 0, [0, 0], [0.4, 0.1]);
    if (this.mode === 'initial-velocity') m.velocityIndices.forEach((c, j) => (x[c] = u[j]!));
    else this.inputs.set(u);
    m.simulateSweep(x, 0, this.steps, this.inputs, 0, this.stride);
  }

  value(u: Float64Array): number {
    this.simulate(u);
    let phi = 0;
    for (const g of this.goals) {
      const b = this.m.bodies[g.body]!;
      const o = this.m.nx * g.step;
      phi += g.weight * ((this.x[o + b.x]! - g.target[0]) ** 2 + (this.x[o + b.y]! - g.target[1]) ** 2);
    }
    if (this.mode !== 'initial-velocity') phi += this.effort * dot(u, u);
    return phi;
  }

  /** The adjoint: one backward pass, keyframe terms seeded at their steps. */
  adjointGradient(u: Float64Array, grad: Float64Array): number {
    const phi = this.value(u);
    const { m, x } = this;
    const l = new Float64Array(m.nx);
    const ga = new Float64Array(this.steps * m.na);
    for (let i = this.steps; i >= 0; i--) {
      for (const g of this.goals) {
        if (g.step !== i) continue;
        const b = m.bodies[g.body]!;
        l[b.x]! += 2 * g.weight * (x[m.nx * i + b.x]! - g.target[0]);
        l[b.y]! += 2 * g.weight * (x[m.nx * i + b.y]! - g.target[1]);
      }
      if (i > 0) m.adjointSweep(l, 0, ga, 0, x, this.inputs, 0, this.stride, i - 1, i);
    }
    if (this.mode === 'initial-velocity') m.velocityIndices.forEach((c, j) => (grad[j] = l[c]!));
    else for (let j = 0; j < this.nu; j++) grad[j] = ga[j]! + 2 * this.effort * u[j]!;
    return phi;
  }

  /** Forward sensitivities: one tangent pass per control. */
  forwardGradient(u: Float64Array, grad: Float64Array): number {
    const phi = this.value(u);
    const { m, x } = this;
    const dx = new Float64Array(m.nx);
    const da = new Float64Array(this.steps * m.na);
    const stops = [...new Set(this.goals.map((g) => g.step))].sort((p, q) => p - q);
    for (let j = 0; j < this.nu; j++) {
      dx.fill(0);
      da.fill(0);
      if (this.mode === 'initial-velocity') dx[m.velocityIndices[j]!] = 1;
      else da[j] = 1;
      let d = 0;
      let at = 0;
      for (const stop of stops) {
        m.tangentSweep(
          dx,
          0,
          x,
          this.inputs,
          0,
          this.stride,
          at,
          stop,
          this.mode === 'initial-velocity' ? null : da,
          0,
        );
        at = stop;
        for (const g of this.goals) {
          if (g.step !== stop) continue;
          const b = m.bodies[g.body]!;
          d +=
            2 *
            g.weight *
            ((x[m.nx * stop + b.x]! - g.target[0]) * dx[b.x]! +
              (x[m.nx * stop + b.y]! - g.target[1]) * dx[b.y]!);
        }
      }
      grad[j] = d + (this.mode === 'initial-velocity' ? 0 : 2 * this.effort * u[j]!);
    }
    return phi;
  }
}

describe('rope gradients: forward = adjoint = finite differences', () => {
  for (const integrator of INTEGRATORS)
    for (const mode of MODES)
      test(`${integrator}, ${mode}: forward and adjoint agree to 1e-10, central FD to 1e-6`, () => {
        const M = 4;
        const N = 15;
        const m = rope({ particles: M, integrator, damping: 0.6, airDrag: 0.1, stiffness: 400 }, 0.01, mode);
        const goals: Goal[] = [
          { step: 6, body: 1, target: [0.2, -0.3], weight: 2 },
          { step: N, body: M - 1, target: [0.5, -0.4], weight: 1 },
        ];
        const f = new RopeObjective(m, N, goals, 0.01, mode);
        const rnd = random(5);
        const u =
          mode === 'initial-velocity'
            ? randomVector(f.nu, rnd)
            : randomVector(f.nu, rnd).map((v) => (mode === 'hand' ? 0.05 * v : 2 * v));
        const adj = new Float64Array(f.nu);
        const fwd = new Float64Array(f.nu);
        const phiA = f.adjointGradient(u, adj);
        const phiF = f.forwardGradient(u, fwd);
        expect(phiA).toBe(phiF);
        const scale = Math.max(...Array.from(adj, Math.abs));
        expect(scale).toBeGreaterThan(1e-6); // a real gradient, not zeros
        for (let j = 0; j < f.nu; j++) expect(Math.abs(adj[j]! - fwd[j]!)).toBeLessThan(1e-10 * scale);
        const h = 1e-6;
        for (let j = 0; j < f.nu; j += Math.max(1, Math.floor(f.nu / 12))) {
          const up = Float64Array.from(u);
          up[j]! += h;
          const down = Float64Array.from(u);
          down[j]! -= h;
          const fd = (f.value(up) - f.value(down)) / (2 * h);
          expect(Math.abs(fd - adj[j]!)).toBeLessThan(1e-6 * Math.max(1, scale));
        }
      });
});

describe('rope stability and energy', () => {
  test('the stability number: dt sqrt(k/m) undamped (dt omega_max / 2 with omega_max = 2 sqrt(k/m))', () => {
    const c = ropeConstants({ stiffness: 600, mass: 0.1, damping: 0, airDrag: 0 });
    expect(ropeStabilityNumber(c, 0.01)).toBeCloseTo(0.01 * Math.sqrt(6000), 14);
    // Explicit: the growth per step's bound sqrt(1 - b dt + 4 k dt^2 / m) = sqrt(1 + 2.4).
    expect(ropeStabilityNumber({ ...c, integrator: 'explicit' }, 0.01)).toBeCloseTo(Math.sqrt(3.4), 14);
    // Damped: sqrt(k dt^2/m + 2 c dt/m + b dt/2) = sqrt(0.6 + 0.1 + 0.001).
    expect(ropeStabilityNumber({ ...c, damping: 0.5, airDrag: 0.2 }, 0.01)).toBeCloseTo(Math.sqrt(0.701), 14);
  });

  test('explicit Euler: S bounds the growth a step; a rope at rest at the defaults explodes and S says so', () => {
    // Issue 19: at the table's defaults (k = 600 N/m, m = 0.1 kg, c = 0.5 N s/m, b = 0, dt = 0.01 s)
    // the explicit rope at rest left the hang by 7e9 m in 100 steps while S read 0.77.
    const params = { integrator: 'explicit' as const };
    const m = rope(params, 0.01, 'forces');
    const s = m.stabilityNumber(new Float64Array(0), 0);
    expect(s).toBeGreaterThan(1);
    expect(m.stabilityLabel).toBe('the growth per step');
    const x = new Float64Array(m.nx),
      rest = new Float64Array(m.nx);
    m.initialState(x, 0, [0, 0], [0, 0]);
    const zero = new Float64Array(m.na);
    // Settle the symplectic twin to rest first, then perturb by 1e-9 m and run explicit Euler.
    const settle = rope({}, 0.01, 'forces');
    settle.initialState(rest, 0, [0, 0], [0, 0]);
    for (let i = 0; i < 3000; i++) settle.step(rest, 0, rest, 0, zero, 0);
    x.set(rest);
    for (let j = 1; j < m.particles; j++) x[4 * j] = x[4 * j]! + 1e-9 * Math.sin(j);
    for (let i = 0; i < 100; i++) m.step(x, 0, x, 0, zero, 0);
    let off = 0;
    for (let j = 0; j < m.particles; j++)
      off = Math.max(off, Math.hypot(x[4 * j]! - rest[4 * j]!, x[4 * j + 1]! - rest[4 * j + 1]!));
    expect(off).toBeGreaterThan(1e-3); // grew by more than 1e6
    expect(off).toBeLessThan(1e-9 * 16 * s ** 100); // and no faster than S allows
    // The hang preset's rope at dt = 0.01291: its stretching mode grows 1.22x a step (the sensitivities'
    // growth in the issue); the old number read 0.500.
    const hang = ropeConstants({ stiffness: 150, damping: 1, mass: 0.1, integrator: 'explicit' });
    const gamma = 40,
      omega2 = 6000,
      dt = 0.01291;
    expect(Math.sqrt(1 - gamma * dt + omega2 * dt * dt)).toBeCloseTo(1.218, 3);
    expect(ropeStabilityNumber(hang, dt)).toBeGreaterThanOrEqual(1.218);
  });

  test('explicit Euler with air drag: below the proposed dt a disturbed rope settles, above it it grows', () => {
    const params = { integrator: 'explicit' as const, airDrag: 4, damping: 0.5, stiffness: 600, mass: 0.1 };
    const c = ropeConstants(params);
    const stable = ropeExplicitStableDt(c); // b m / (4 k) = 1/6000 s
    expect(stable).toBeCloseTo((4 * 0.1) / 2400, 14);
    expect(ropeStabilityNumber(c, 0.9 * stable)).toBeLessThanOrEqual(1);
    expect(ropeStabilityNumber(c, 1.1 * stable)).toBeGreaterThan(1);
    expect(ropeExplicitStableDt({ ...c, airDrag: 0 })).toBe(0);
    const run = (dt: number): number => {
      const m = rope(params, dt, 'forces');
      const x = new Float64Array(m.nx);
      m.initialState(x, 0, [0, 0], [0, 0]);
      const rnd = random(7);
      for (let j = 1; j < m.particles; j++) x[4 * j + 2] = 1e-3 * (rnd() - 0.5);
      const zero = new Float64Array(m.na);
      for (let i = 0; i < 20_000; i++) m.step(x, 0, x, 0, zero, 0);
      let v = 0;
      for (let j = 0; j < m.particles; j++) v = Math.max(v, Math.abs(x[4 * j + 2]!));
      return v;
    };
    expect(run(0.9 * stable)).toBeLessThan(1e-3);
  });

  test('the warning before an unstable explicit rope: the growth, and symplectic Euler or a smaller dt', () => {
    expect(ropeStabilityWarning({}, 0.01)).toBeNull(); // symplectic
    const noDrag = ropeStabilityWarning({ integrator: 'explicit' }, 0.01)!;
    expect(noDrag.message).toMatch(
      /^Explicit Euler is unstable on this rope: a small disturbance can grow 1\.84× a step/,
    );
    expect(noDrag.message).toContain('No dt makes it stable without air drag');
    expect(noDrag.remedies).toEqual([
      { label: 'Use symplectic Euler', params: { integrator: 'symplectic' } },
    ]);
    const drag = ropeStabilityWarning({ integrator: 'explicit', airDrag: 4 }, 0.01)!;
    expect(drag.remedies[1]).toEqual({ label: 'Use dt = 0.00016 s', dt: 0.00016 });
    expect(ropeStabilityWarning({ integrator: 'explicit', airDrag: 4 }, 0.00016)).toBeNull();
    expect(ROPE.stabilityWarning?.({ integrator: 'explicit' }, 0.01)).toEqual(noDrag);
  });

  test('symplectic Euler is stable just below its limit S = 1 and blows up just above it (M = 32, pinned, undamped)', () => {
    // Small vibrations about the hanging equilibrium: the linear regime the limit is derived for
    // (the springs are stretched, so their transverse stiffness k (1 - l/L) stays below k).
    const run = (dt: number): number => {
      const m = rope({ particles: 32, stiffness: 600, mass: 0.1, damping: 0 }, dt, 'forces');
      const x = new Float64Array(m.nx);
      m.initialState(x, 0, [0, 0], [0, 0]);
      const rnd = random(99);
      for (let j = 1; j < m.particles; j++) x[4 * j + 3] = 1e-3 * (rnd() - 0.5);
      const zero = new Float64Array(m.na);
      let biggest = 0;
      for (let i = 0; i < 4000; i++) {
        m.step(x, 0, x, 0, zero, 0);
        for (let j = 0; j < m.particles; j++) {
          const v = Math.abs(x[4 * j + 3]!);
          biggest = Number.isFinite(v) ? Math.max(biggest, v) : Infinity;
        }
      }
      return biggest;
    };
    const limit = 1 / Math.sqrt(6000); // S = dt sqrt(k/m) = 1
    expect(run(0.95 * limit)).toBeLessThan(0.01);
    expect(run(1.05 * limit)).toBeGreaterThan(1e6);
  });

  test('undamped symplectic Euler: the energy stays in a band of 3 % of the kinetic energy over 10,000 steps, no drift', () => {
    // A pinned rope (M = 16, k = 600 N/m, m = 0.1 kg, l = 0.25 m) released at rest 60 degrees below the
    // horizontal swings for 100 s at dt = 0.01 s. Why the bound: symplectic Euler exactly conserves a
    // modified energy; for a mode (v^2 + w^2 x^2) / 2 it is (v^2 + w^2 x^2 - dt w^2 x v) / 2, so E
    // oscillates about it within dt w times the energy in that mode, and never drifts. The motion is a
    // swing of the 3.75 m rope, w about 2 rad/s: dt w = 0.02, so a band of 3 % of the largest kinetic
    // energy, staying the width it had in the first 1,000 steps. Explicit Euler on the same rope blows up.
    const track = (integrator: 'symplectic' | 'explicit') => {
      const m = rope(
        { particles: 16, stiffness: 600, mass: 0.1, damping: 0, airDrag: 0, angle: -60, integrator },
        0.01,
        'forces',
      );
      const x = new Float64Array(m.nx);
      m.initialState(x, 0, [0, 0], [0, 0]);
      const zero = new Float64Array(m.na);
      const e0 = m.energy(x, 0);
      let low = e0,
        high = e0,
        firstBand = 0,
        kinetic = 0,
        first = 0,
        last = 0;
      for (let i = 1; i <= 10_000; i++) {
        m.step(x, 0, x, 0, zero, 0);
        const e = m.energy(x, 0);
        if (!Number.isFinite(e)) return null;
        low = Math.min(low, e);
        high = Math.max(high, e);
        if (i === 1000) firstBand = high - low;
        if (i <= 1000) first += e / 1000;
        if (i > 9000) last += e / 1000;
        let k = 0;
        for (let j = 0; j < m.particles; j++) k += 0.05 * (x[4 * j + 2]! ** 2 + x[4 * j + 3]! ** 2);
        kinetic = Math.max(kinetic, k);
      }
      return { band: high - low, firstBand, kinetic, drift: Math.abs(last - first) };
    };
    const s = track('symplectic')!;
    expect(s.kinetic).toBeGreaterThan(3); // it really swings (measured 4.1 J)
    expect(s.band).toBeLessThan(0.03 * s.kinetic);
    expect(s.band).toBeLessThan(1.5 * s.firstBand);
    expect(s.drift).toBeLessThan(1e-3 * s.kinetic);
    expect(track('explicit')).toBeNull();
  });

  test('a rope hanging from a pinned end starts in equilibrium: one step moves nothing', () => {
    const m = rope({ particles: 8, damping: 0.5 }, 0.01, 'forces');
    const x = new Float64Array(m.nx);
    m.initialState(x, 0, [1, 2], [0, 0]);
    const next = m.step(new Float64Array(m.nx), 0, x, 0, new Float64Array(m.na), 0);
    for (let r = 0; r < m.nx; r++) expect(Math.abs(next[r]! - x[r]!)).toBeLessThan(1e-12);
    // The top spring carries the 7 particles below: stretch 7 m g / k = 7 * 0.1 * 9.8 / 600.
    expect(x[1]! - x[5]!).toBeCloseTo(0.25 + (7 * 0.98) / 600, 12);
  });

  test('the held end follows the hand: position A + a_i, velocity from the move', () => {
    const m = rope({ particles: 3 }, 0.02, 'hand');
    expect(m.nx).toBe(14);
    expect(m.na).toBe(2);
    const x = new Float64Array(m.nx);
    m.initialState(x, 0, [1, 2], [0, 0]);
    const next = m.step(new Float64Array(m.nx), 0, x, 0, Float64Array.from([0.1, -0.05]), 0);
    expect(next[0]).toBeCloseTo(1.1, 15);
    expect(next[1]).toBeCloseTo(1.95, 15);
    expect(next[2]).toBeCloseTo(0.1 / 0.02, 12);
    expect(next[3]).toBeCloseTo(-0.05 / 0.02, 12);
    expect(next[12]).toBe(1);
    expect(next[13]).toBe(2);
    expect(m.bodies[0]!.name).toBe('hand');
    expect(m.bodies[2]!.name).toBe('tip');
    expect(m.defaultBody).toBe(2);
  });

  test('the layout: 4 state components per particle; velocity controls skip the anchored particle', () => {
    const pinned = rope({ particles: 3 }, 0.01, 'initial-velocity');
    expect(Array.from(pinned.velocityIndices)).toEqual([6, 7, 10, 11]);
    const free = rope({ particles: 3, anchor: 'free' }, 0.01, 'initial-velocity');
    expect(Array.from(free.velocityIndices)).toEqual([2, 3, 6, 7, 10, 11]);
    expect(free.na).toBe(6);
    expect(free.bodies.map((b) => b.x)).toEqual([0, 4, 8]);
    expect(() => rope({ particles: 1 }, 0.01, 'forces')).toThrow(/particles/);
    expect(() => rope({ particles: 129 }, 0.01, 'forces')).toThrow(/particles/);
  });
});
