// The bouncing ball's kernels (src/core/systems/bounce/bounce.ts) on the Model alone: per-step tangent and
// adjoint against central finite differences of `step` at random states with one or two contacts in
// the step, the sweeps against the per-step kernels, forward = adjoint on whole trajectories, the
// time-of-impact gradient against finite differences of φ, the naive mode's wrong gradient on a
// documented case, energy conservation across bounces, and the aliasing contract.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import type { Model, ParamValues } from '../../src/core/system.ts';
import { MAX_CONTACTS } from '../../src/core/systems/bounce/bounce.ts';
import { BOUNCE_PHYSICS } from '../../src/core/systems/bounce/model.ts';

const compile = (dt: number, params: ParamValues): Model =>
  BOUNCE_PHYSICS.compile({ dt, params, controls: 'both' });

/** Uniform numbers in [min, max] (fc.double leans towards tiny magnitudes, which hides bounces). */
const finite = (min: number, max: number) =>
  fc.integer({ min: 0, max: 1 << 30 }).map((k) => min + ((max - min) * k) / (1 << 30));

/** One step's contacts as text (surfaces in order): equal texts mean no contact appeared or vanished. */
function stepSignature(m: Model, z: readonly number[]): string {
  const x = new Float64Array(8);
  x.set(z.slice(0, 4));
  const a = Float64Array.from(z.slice(4, 6));
  m.step(x, 4, x, 0, a, 0);
  return m.contacts!(x, a, 0, 0, 1)
    .map((c) => c.surface)
    .join(',');
}

/** S(z) for z = [x (4), a (2)]. */
function stepOf(m: Model, z: readonly number[]): Float64Array {
  return m.step(
    new Float64Array(4),
    0,
    Float64Array.from(z.slice(0, 4)),
    0,
    Float64Array.from(z.slice(4, 6)),
    0,
  );
}

/** A scene with floor at 0, a right wall at x = 3 and a ledge at height 0.25 over [2.6, 2.8]. */
const cornerScene = fc.record({
  dt: finite(0.05, 0.2),
  contact: fc.constantFrom('toi', 'naive'),
  restitution: finite(0.2, 1),
  friction: fc.constantFrom(0, 0.3),
  drag: fc.constantFrom(0, 0.1),
  ledge: fc.constantFrom('off', 'on'),
});

const cornerState = fc.tuple(
  finite(2.5, 2.99), // x, m
  finite(0.001, 0.5), // y, m
  finite(-4, 6), // vx, m/s
  finite(-8, 2), // vy, m/s
  finite(-2, 2), // ax, m/s²
  finite(-2, 2), // ay
);

function cornerModel(s: {
  dt: number;
  contact: string;
  restitution: number;
  friction: number;
  drag: number;
  ledge: string;
}): Model {
  return compile(s.dt, {
    contact: s.contact,
    restitution: s.restitution,
    friction: s.friction,
    drag: s.drag,
    wind: [0.5, -0.25],
    walls: 'right',
    rightWall: 3,
    ledge: s.ledge,
    ledgeHeight: 0.25,
    ledgeLeft: 2.6,
    ledgeWidth: 0.2,
  });
}

/** True when no contact appears or vanishes within ±1e-4 of z along any coordinate. */
function awayFromContactChanges(m: Model, z: readonly number[]): boolean {
  const sig = stepSignature(m, z);
  for (let j = 0; j < 6; j++) {
    for (const h of [1e-4, -1e-4]) {
      const zz = z.slice();
      zz[j]! += h;
      if (stepSignature(m, zz) !== sig) return false;
    }
  }
  return true;
}

describe('one step: tangent and adjoint = central finite differences of step', () => {
  test('random states near a floor, a wall and a ledge (both contact modes), FD step 1e-6', () => {
    let withContacts = 0;
    fc.assert(
      fc.property(cornerScene, cornerState, (scene, state) => {
        const m = cornerModel(scene);
        const z = state.slice();
        fc.pre(awayFromContactChanges(m, z));
        if (stepSignature(m, z) !== '') withContacts++;
        const h = 1e-6;
        const x = Float64Array.from(z.slice(0, 4));
        const a = Float64Array.from(z.slice(4, 6));
        for (let j = 0; j < 6; j++) {
          const zp = z.slice(),
            zm = z.slice();
          zp[j]! += h;
          zm[j]! -= h;
          const fp = stepOf(m, zp),
            fm = stepOf(m, zm);
          const dx = new Float64Array(4),
            da = new Float64Array(2);
          if (j < 4) dx[j] = 1;
          else da[j - 4] = 1;
          const tangent = m.stepTangent(new Float64Array(4), 0, x, 0, a, 0, dx, 0, da, 0);
          for (let r = 0; r < 4; r++) {
            const fd = (fp[r]! - fm[r]!) / (2 * h);
            expect(Math.abs(fd - tangent[r]!)).toBeLessThanOrEqual(1e-6 * (1 + Math.abs(tangent[r]!)));
          }
        }
        // Adjoint: <l, J dz> = <Jᵀ l, dz> for every unit dz, i.e. the adjoint is the tangent's transpose.
        const l = Float64Array.of(0.3, -1.2, 0.7, 2.1);
        const outL = new Float64Array(4),
          outA = new Float64Array(2);
        m.stepAdjoint(outL, 0, outA, 0, x, 0, a, 0, l, 0);
        for (let j = 0; j < 6; j++) {
          const dx = new Float64Array(4),
            da = new Float64Array(2);
          if (j < 4) dx[j] = 1;
          else da[j - 4] = 1;
          const t = m.stepTangent(new Float64Array(4), 0, x, 0, a, 0, dx, 0, da, 0);
          const lt = l[0]! * t[0]! + l[1]! * t[1]! + l[2]! * t[2]! + l[3]! * t[3]!;
          const adj = j < 4 ? outL[j]! : outA[j - 4]!;
          expect(Math.abs(lt - adj)).toBeLessThanOrEqual(1e-12 * (1 + Math.abs(lt)));
        }
      }),
      { numRuns: 300 },
    );
    // The property must have seen bounces, not only free flight.
    expect(withContacts).toBeGreaterThan(100);
  });

  test('a step holding two contacts (floor, then the right wall) has the exact FD derivative', () => {
    const m = compile(0.1, {
      restitution: 0.7,
      friction: 0.1,
      drag: 0.05,
      wind: [1, 0],
      walls: 'both',
      leftWall: -1,
      rightWall: 3,
    });
    const z = [2.9, 0.05, 4, -3, 0.3, -0.2];
    expect(stepSignature(m, z)).toBe('floor,right wall');
    const x = Float64Array.from(z.slice(0, 4)),
      a = Float64Array.from(z.slice(4));
    const h = 1e-6;
    for (let j = 0; j < 6; j++) {
      const zp = z.slice(),
        zm = z.slice();
      zp[j]! += h;
      zm[j]! -= h;
      const fp = stepOf(m, zp),
        fm = stepOf(m, zm);
      const dx = new Float64Array(4),
        da = new Float64Array(2);
      if (j < 4) dx[j] = 1;
      else da[j - 4] = 1;
      const t = m.stepTangent(new Float64Array(4), 0, x, 0, a, 0, dx, 0, da, 0);
      for (let r = 0; r < 4; r++) expect(t[r]!).toBeCloseTo((fp[r]! - fm[r]!) / (2 * h), 7);
    }
  });

  test('the god force does not move a step’s first impact, but changes what follows it', () => {
    // A ball 0.2 m over the floor, velocity (2, -1) m/s, dt = 0.5: the path p + t v (old velocity)
    // reaches the floor at t_c = 0.2 s, whatever the god force (dτ/da = 0 for a first impact). The
    // push before the impact is reflected with the velocity: dv_y'/da_y = -e t_c + (dt - t_c).
    const e = 0.5,
      dt = 0.5;
    const m = compile(dt, { restitution: e });
    const z = [0, 0.2, 2, -1, 0, 0];
    const x = Float64Array.from(z.slice(0, 4));
    const contactAt = (ay: number): number => {
      const xs = new Float64Array(8);
      xs.set(x);
      const a = Float64Array.of(0, ay);
      m.step(xs, 4, xs, 0, a, 0);
      return m.contacts!(xs, a, 0, 0, 1)[0]!.fraction;
    };
    expect(contactAt(0)).toBeCloseTo(0.4, 14);
    expect(contactAt(-1)).toBe(contactAt(0));
    const t = m.stepTangent(
      new Float64Array(4),
      0,
      x,
      0,
      new Float64Array(2),
      0,
      new Float64Array(4),
      0,
      Float64Array.of(0, 1),
      0,
    );
    expect(t[3]!).toBeCloseTo(-e * 0.2 + (dt - 0.2), 12);
    const h = 1e-6;
    const fd = (stepOf(m, [0, 0.2, 2, -1, 0, h])[3]! - stepOf(m, [0, 0.2, 2, -1, 0, -h])[3]!) / (2 * h);
    expect(t[3]!).toBeCloseTo(fd, 7);
  });
});

describe('aliasing and offsets', () => {
  const m = compile(0.1, { restitution: 0.9, friction: 0.2, drag: 0.1 });
  const z = [0.5, 0.02, 1.5, -2, 0.1, 0.3];
  test('step, stepTangent and stepAdjoint may write over their input', () => {
    const x = Float64Array.from([9, 9, ...z.slice(0, 4)]);
    const a = Float64Array.from([7, ...z.slice(4)]);
    const ref = stepOf(m, z);
    expect(m.step(x, 2, x, 2, a, 1)).toBe(x);
    expect(Array.from(x.subarray(2))).toEqual(Array.from(ref));
    expect(x[0]).toBe(9);

    const xs = Float64Array.from(z.slice(0, 4));
    const as = Float64Array.from(z.slice(4));
    const dx = Float64Array.of(0, 0.1, 0.2, -0.3, 0.4);
    const da = Float64Array.of(0.5, -0.6);
    const want = m.stepTangent(new Float64Array(4), 0, xs, 0, as, 0, dx, 1, da, 0);
    expect(m.stepTangent(dx, 1, xs, 0, as, 0, dx, 1, da, 0)).toBe(dx);
    expect(Array.from(dx.subarray(1))).toEqual(Array.from(want));

    const l = Float64Array.of(1, -2, 3, -4);
    const wantL = new Float64Array(4),
      wantA = new Float64Array(2);
    m.stepAdjoint(wantL, 0, wantA, 0, xs, 0, as, 0, l, 0);
    const outA = new Float64Array(3);
    m.stepAdjoint(l, 0, outA, 1, xs, 0, as, 0, l, 0);
    expect(Array.from(l)).toEqual(Array.from(wantL));
    expect(Array.from(outA.subarray(1))).toEqual(Array.from(wantA));
    expect(stepSignature(m, z)).toBe('floor');
  });
});

/** A random trajectory setting: walls on both sides, a ledge, per-step forces. */
const trajectoryCase = fc.record({
  contact: fc.constantFrom('toi', 'naive'),
  dt: finite(0.03, 0.1),
  steps: fc.integer({ min: 20, max: 80 }),
  px: finite(-1, 1),
  py: finite(0.5, 4),
  vx: finite(-3, 6),
  vy: finite(-5, 8),
  restitution: finite(0.3, 1),
  drag: fc.constantFrom(0, 0.05),
  forceScale: fc.constantFrom(0, 1),
  seed: fc.integer({ min: 1, max: 1e6 }),
});

type TrajectoryCase = {
  contact: string;
  dt: number;
  steps: number;
  px: number;
  py: number;
  vx: number;
  vy: number;
  restitution: number;
  drag: number;
  forceScale: number;
  seed: number;
};

function trajectoryModel(c: TrajectoryCase): Model {
  return compile(c.dt, {
    contact: c.contact,
    restitution: c.restitution,
    drag: c.drag,
    wind: [1, 0],
    walls: 'both',
    leftWall: -2,
    rightWall: 5,
    ledge: 'on',
    ledgeHeight: 1,
    ledgeLeft: 2,
    ledgeWidth: 2,
  });
}

/** Pseudo-random forces in [-s, s] (a small LCG, so a case repeats). */
function forcesOf(c: TrajectoryCase): Float64Array {
  const f = new Float64Array(2 * c.steps);
  let r = c.seed;
  for (let i = 0; i < f.length; i++) {
    r = (r * 1103515245 + 12345) % 2147483648;
    f[i] = c.forceScale * ((r / 2147483648) * 4 - 2);
  }
  return f;
}

const TARGET = [2.5, 1.5] as const;

/**
 * φ(u) = |p_N - p̂|² + 0.1 |v_N|² with controls u = [vx0, vy0, a_0, ..., a_{N-1}], its trajectory,
 * and the contacts' steps and surfaces as text.
 */
function objective(
  m: Model,
  c: TrajectoryCase,
  u: Float64Array,
): { phi: number; x: Float64Array; sig: string } {
  const n = c.steps;
  const x = new Float64Array(4 * (n + 1));
  x.set([c.px, c.py, u[0]!, u[1]!]);
  const forces = u.subarray(2);
  m.simulateSweep(x, 0, n, forces, 0, 2);
  const o = 4 * n;
  const rx = x[o]! - TARGET[0],
    ry = x[o + 1]! - TARGET[1];
  const phi = rx * rx + ry * ry + 0.1 * (x[o + 2]! ** 2 + x[o + 3]! ** 2);
  const sig = m.contacts!(x, forces, 0, 2, n)
    .map((k) => `${k.step}:${k.surface}`)
    .join(' ');
  return { phi, x, sig };
}

/** The adjoint gradient of `objective` (one backward sweep). */
function adjointGradient(m: Model, c: TrajectoryCase, u: Float64Array): Float64Array {
  const n = c.steps;
  const { x } = objective(m, c, u);
  const o = 4 * n;
  const l = Float64Array.of(
    2 * (x[o]! - TARGET[0]),
    2 * (x[o + 1]! - TARGET[1]),
    0.2 * x[o + 2]!,
    0.2 * x[o + 3]!,
  );
  const g = new Float64Array(2 + 2 * n);
  m.adjointSweep(l, 0, g, 2, x, u.subarray(2), 0, 2, 0, n);
  g[0] = l[2]!;
  g[1] = l[3]!;
  return g;
}

/** dφ[d] by one forward (tangent) sweep. */
function forwardDerivative(m: Model, c: TrajectoryCase, u: Float64Array, d: Float64Array): number {
  const n = c.steps;
  const { x } = objective(m, c, u);
  const dx = Float64Array.of(0, 0, d[0]!, d[1]!);
  m.tangentSweep(dx, 0, x, u.subarray(2), 0, 2, 0, n, d.subarray(2), 0);
  const o = 4 * n;
  return (
    2 * (x[o]! - TARGET[0]) * dx[0]! +
    2 * (x[o + 1]! - TARGET[1]) * dx[1]! +
    0.2 * x[o + 2]! * dx[2]! +
    0.2 * x[o + 3]! * dx[3]!
  );
}

function direction(len: number, seed: number): Float64Array {
  const d = new Float64Array(len);
  let r = seed * 7 + 3;
  for (let i = 0; i < len; i++) {
    r = (r * 1103515245 + 12345) % 2147483648;
    d[i] = (r / 2147483648) * 2 - 1;
  }
  return d;
}

const dot = (a: Float64Array, b: Float64Array): number => {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += a[i]! * b[i]!;
  return s;
};

function controlsOf(c: TrajectoryCase): Float64Array {
  const u = new Float64Array(2 + 2 * c.steps);
  u[0] = c.vx;
  u[1] = c.vy;
  u.set(forcesOf(c), 2);
  return u;
}

describe('whole trajectories', () => {
  test('the sweeps equal the per-step kernels bit for bit', () => {
    fc.assert(
      fc.property(trajectoryCase, (c) => {
        const m = trajectoryModel(c);
        const n = c.steps;
        const u = controlsOf(c);
        const forces = u.subarray(2);
        const x = new Float64Array(4 * (n + 1));
        x.set([c.px, c.py, c.vx, c.vy]);
        m.simulateSweep(x, 0, n, forces, 0, 2);
        const y = new Float64Array(4 * (n + 1));
        y.set(x.subarray(0, 4));
        for (let i = 0; i < n; i++) m.step(y, 4 * i + 4, y, 4 * i, forces, 2 * i);
        expect(Array.from(y)).toEqual(Array.from(x));

        const d = direction(2 + 2 * n, c.seed);
        const dx = Float64Array.of(0.1, -0.2, d[0]!, d[1]!);
        const dy = Float64Array.from(dx);
        m.tangentSweep(dx, 0, x, forces, 0, 2, 0, n, d.subarray(2), 0);
        for (let i = 0; i < n; i++) m.stepTangent(dy, 0, x, 4 * i, forces, 2 * i, dy, 0, d, 2 + 2 * i);
        expect(Array.from(dy)).toEqual(Array.from(dx));

        const l = Float64Array.of(0.3, -0.7, 1.1, 0.2);
        const l2 = Float64Array.from(l);
        const ga = new Float64Array(2 * n),
          gb = new Float64Array(2 * n);
        m.adjointSweep(l, 0, ga, 0, x, forces, 0, 2, 0, n);
        for (let i = n - 1; i >= 0; i--) m.stepAdjoint(l2, 0, gb, 2 * i, x, 4 * i, forces, 2 * i, l2, 0);
        expect(Array.from(l2)).toEqual(Array.from(l));
        expect(Array.from(gb)).toEqual(Array.from(ga));
      }),
      { numRuns: 60 },
    );
  });

  test('the floor-only, drag-free sweeps (loops of their own) equal the per-step kernels bit for bit', () => {
    fc.assert(
      fc.property(trajectoryCase, (c) => {
        const m = compile(c.dt, { contact: c.contact, restitution: c.restitution });
        const n = c.steps;
        const u = controlsOf(c);
        const forces = u.subarray(2);
        const x = new Float64Array(4 * (n + 1));
        x.set([c.px, c.py, c.vx, c.vy]);
        m.simulateSweep(x, 0, n, forces, 0, 2);
        const y = new Float64Array(4 * (n + 1));
        y.set(x.subarray(0, 4));
        for (let i = 0; i < n; i++) m.step(y, 4 * i + 4, y, 4 * i, forces, 2 * i);
        expect(Array.from(y)).toEqual(Array.from(x));

        const d = direction(2 + 2 * n, c.seed);
        const dx = Float64Array.of(0.1, -0.2, d[0]!, d[1]!);
        const dy = Float64Array.from(dx);
        m.tangentSweep(dx, 0, x, forces, 0, 2, 0, n, d.subarray(2), 0);
        for (let i = 0; i < n; i++) m.stepTangent(dy, 0, x, 4 * i, forces, 2 * i, dy, 0, d, 2 + 2 * i);
        expect(Array.from(dy)).toEqual(Array.from(dx));

        const l = Float64Array.of(0.3, -0.7, 1.1, 0.2);
        const l2 = Float64Array.from(l);
        const ga = new Float64Array(2 * n),
          gb = new Float64Array(2 * n);
        m.adjointSweep(l, 0, ga, 0, x, forces, 0, 2, 0, n);
        for (let i = n - 1; i >= 0; i--) m.stepAdjoint(l2, 0, gb, 2 * i, x, 4 * i, forces, 2 * i, l2, 0);
        expect(Array.from(l2)).toEqual(Array.from(l));
        expect(Array.from(gb)).toEqual(Array.from(ga));
      }),
      { numRuns: 60 },
    );
  });

  test('forward = adjoint to 1e-10 (both contact modes, all controls)', () => {
    let bounced = 0;
    fc.assert(
      fc.property(trajectoryCase, (c) => {
        const m = trajectoryModel(c);
        const u = controlsOf(c);
        if (objective(m, c, u).sig !== '') bounced++;
        const g = adjointGradient(m, c, u);
        const d = direction(u.length, c.seed);
        const fwd = forwardDerivative(m, c, u, d);
        const adj = dot(g, d);
        expect(Math.abs(fwd - adj)).toBeLessThanOrEqual(1e-10 * Math.max(1, Math.abs(fwd)));
      }),
      { numRuns: 100 },
    );
    expect(bounced).toBeGreaterThan(50);
  });

  test('time of impact: the gradient = central FD of φ to 1e-6 away from contact changes', () => {
    let bounced = 0;
    fc.assert(
      fc.property(trajectoryCase, (raw) => {
        const c = { ...raw, contact: 'toi' };
        const m = trajectoryModel(c);
        const u = controlsOf(c);
        const d = direction(u.length, c.seed);
        const at = (s: number): ReturnType<typeof objective> => {
          const v = Float64Array.from(u);
          for (let i = 0; i < v.length; i++) v[i]! += s * d[i]!;
          return objective(m, c, v);
        };
        const base = at(0);
        // Away from a change in the contacts (their steps and surfaces), well beyond the FD step.
        fc.pre(at(1e-5).sig === base.sig && at(-1e-5).sig === base.sig);
        if (base.sig !== '') bounced++;
        const h = 1e-6;
        const fd = (at(h).phi - at(-h).phi) / (2 * h);
        // ... and where FD itself is accurate: near rest a ball makes many tiny bounces and the
        // slopes grow to hundreds, so h³ terms matter; FD at 10 h must agree with FD at h.
        const fd10 = (at(10 * h).phi - at(-10 * h).phi) / (20 * h);
        fc.pre(Math.abs(fd10 - fd) <= 1e-7 * Math.max(1, Math.abs(fd)));
        const adj = dot(adjointGradient(m, c, u), d);
        expect(Math.abs(fd - adj)).toBeLessThanOrEqual(1e-6 * Math.max(1, Math.abs(adj)));
      }),
      { numRuns: 100 },
    );
    expect(bounced).toBeGreaterThan(40);
  });
});

describe('the naive contact mode: the derivative of what it computes, not of the motion', () => {
  // The documented case (docs/model.md, "Contacts: the bouncing ball"): a ball thrown from (0, 2) m
  // with velocity (1, 0) m/s, dt = 0.1 s, e = 1, no drag, lands on the floor in step 6 (at 90 % of
  // it) and is scored at step 10 against the target (1.5, 1.5): φ = |p_10 - p̂|², by v_y.
  const dt = 0.1,
    n = 10;
  const zero = new Float64Array(2);
  const phiOf = (m: Model, vy: number): { phi: number; x: Float64Array } => {
    const x = new Float64Array(4 * (n + 1));
    x.set([0, 2, 1, vy]);
    m.simulateSweep(x, 0, n, zero, 0, 0);
    const rx = x[4 * n]! - 1.5,
      ry = x[4 * n + 1]! - 1.5;
    return { phi: rx * rx + ry * ry, x };
  };
  const slopes = (m: Model, vy: number): { adjoint: number; forward: number } => {
    const { x } = phiOf(m, vy);
    const rx = x[4 * n]! - 1.5,
      ry = x[4 * n + 1]! - 1.5;
    const l = Float64Array.of(2 * rx, 2 * ry, 0, 0);
    m.adjointSweep(l, 0, null, 0, x, zero, 0, 0, 0, n);
    const dx = Float64Array.of(0, 0, 0, 1);
    m.tangentSweep(dx, 0, x, zero, 0, 0, 0, n, null, 0);
    return { adjoint: l[3]!, forward: 2 * rx * dx[0]! + 2 * ry * dx[1]! };
  };
  const toi = compile(dt, { restitution: 1, contact: 'toi' });
  const naive = compile(dt, { restitution: 1, contact: 'naive' });
  const fd = (m: Model, vy: number, h = 1e-6): number =>
    (phiOf(m, vy + h).phi - phiOf(m, vy - h).phi) / (2 * h);

  test('both modes bounce once, in step 6', () => {
    for (const m of [toi, naive]) {
      const c = m.contacts!(phiOf(m, 0).x, zero, 0, 0, n);
      expect(c.map((k) => [k.step, k.surface])).toEqual([[6, 'floor']]);
    }
    expect(toi.contacts!(phiOf(toi, 0).x, zero, 0, 0, n)[0]!.fraction).toBeCloseTo(0.901, 3);
  });

  test('naive: adjoint = its own forward to 1e-10, and = FD of its own φ (what it computes)', () => {
    const s = slopes(naive, 0);
    expect(Math.abs(s.adjoint - s.forward)).toBeLessThan(1e-10);
    expect(s.adjoint).toBeCloseTo(0.1648, 10);
    expect(Math.abs(fd(naive, 0) - s.adjoint)).toBeLessThan(1e-6);
  });

  test('naive: its gradient differs from FD of the true (time-of-impact) motion by more than 1e-2, with the wrong sign', () => {
    // The FD that makes the point is that of the physical motion: the TOI trajectory, whose own
    // gradient matches it to 1e-6. Throwing a little upwards makes the ball land later, so it has
    // less time to rise again before step 10 and ends lower, nearer the target below it (y_10 = 1.77
    // > 1.5): dφ/dvy = -0.219. The naive step keeps the whole step's position (below the floor) and
    // only flips the velocity, so raising vy raises the ball after the bounce too, away from the
    // target: dφ/dvy = +0.165, the wrong sign.
    const truth = fd(toi, 0);
    expect(Math.abs(slopes(toi, 0).adjoint - truth)).toBeLessThan(1e-6);
    expect(truth).toBeCloseTo(-0.21937, 4);
    const naiveSlope = slopes(naive, 0).adjoint;
    expect(Math.abs(naiveSlope - truth)).toBeGreaterThan(1e-2);
    expect(Math.sign(naiveSlope)).toBe(-Math.sign(truth));
  });
});

describe('energy (e = 1, no drag, no god force)', () => {
  const dt = 0.05,
    g = 9.8,
    n = 400;
  const run = (contact: string): { x: Float64Array; m: Model } => {
    const m = compile(dt, { restitution: 1, contact, walls: 'both', leftWall: -3, rightWall: 4 });
    const x = new Float64Array(4 * (n + 1));
    x.set([0, 3, 2.3, 1.7]);
    m.simulateSweep(x, 0, n, new Float64Array(2), 0, 0);
    return { x, m };
  };
  const energy = (x: Float64Array, i: number): number =>
    0.5 * (x[4 * i + 2]! ** 2 + x[4 * i + 3]! ** 2) + g * x[4 * i + 1]!;

  test('time of impact: a bounce adds nothing to explicit Euler’s own drift, to round-off', () => {
    // A stretch of length h changes E = ½|v|² + g y by exactly ½ g² h² (Δ½v_y² = -g h v_y + ½ g² h²,
    // Δ g y = g h v_y); an elastic impact keeps |v| at the surface. So over step i, with its impacts
    // at times t_1 < t_2 < ... (from the contacts), E_{i+1} - E_i = ½ g² Σ h_k² over its stretches.
    const { x, m } = run('toi');
    const contacts = m.contacts!(x, new Float64Array(2), 0, 0, n);
    expect(contacts.filter((c) => c.surface === 'floor').length).toBeGreaterThanOrEqual(5);
    expect(contacts.filter((c) => c.surface !== 'floor').length).toBeGreaterThanOrEqual(3);
    let bounceSteps = 0;
    for (let i = 0; i < n; i++) {
      const times = contacts.filter((c) => c.step === i).map((c) => c.fraction * dt);
      if (times.length > 0) bounceSteps++;
      let drift = 0,
        t0 = 0;
      for (const t of [...times, dt]) {
        drift += 0.5 * g * g * (t - t0) ** 2;
        t0 = t;
      }
      const e0 = energy(x, 0);
      expect(Math.abs(energy(x, i + 1) - energy(x, i) - drift)).toBeLessThan(1e-12 * e0);
    }
    expect(bounceSteps).toBeGreaterThanOrEqual(8);
  });

  test('naive: every floor bounce ends the step below the floor', () => {
    const { x, m } = run('naive');
    const floorSteps = m.contacts!(x, new Float64Array(2), 0, 0, n).filter((c) => c.surface === 'floor');
    expect(floorSteps.length).toBeGreaterThanOrEqual(5);
    for (const c of floorSteps) expect(x[4 * (c.step + 1) + 1]!).toBeLessThan(0);
    // ... while time of impact never leaves the free side.
    const toi = run('toi').x;
    for (let i = 0; i <= n; i++) expect(toi[4 * i + 1]!).toBeGreaterThanOrEqual(0);
  });
});

describe('contacts and resting', () => {
  test('a ball dropped with e = 0 comes to rest on the floor and stays there', () => {
    const m = compile(0.05, { restitution: 0 });
    const n = 100;
    const x = new Float64Array(4 * (n + 1));
    x.set([0, 1, 1, 0]);
    m.simulateSweep(x, 0, n, new Float64Array(2), 0, 0);
    for (let i = 0; i <= n; i++) expect(x[4 * i + 1]!).toBeGreaterThanOrEqual(0);
    expect(x[4 * n + 1]).toBe(0);
    // It keeps sliding at 1 m/s (no friction): x_N = N dt.
    expect(x[4 * n]!).toBeCloseTo(5, 10);
  });

  test('a corner: floor and wall in one step, and the ball never leaves the box', () => {
    const m = compile(0.2, { restitution: 0.9, walls: 'both', leftWall: 0, rightWall: 1 });
    const n = 200;
    const x = new Float64Array(4 * (n + 1));
    x.set([0.5, 0.5, 7, -3]);
    m.simulateSweep(x, 0, n, new Float64Array(2), 0, 0);
    for (let i = 0; i <= n; i++) {
      expect(x[4 * i]!).toBeGreaterThanOrEqual(0);
      expect(x[4 * i]!).toBeLessThanOrEqual(1);
      expect(x[4 * i + 1]!).toBeGreaterThanOrEqual(0);
    }
    const perStep = new Map<number, number>();
    for (const c of m.contacts!(x, new Float64Array(2), 0, 0, n))
      perStep.set(c.step, (perStep.get(c.step) ?? 0) + 1);
    expect(Math.max(...perStep.values())).toBeGreaterThanOrEqual(2);
    expect(Math.max(...perStep.values())).toBeLessThanOrEqual(MAX_CONTACTS);
  });

  test('the ledge is a solid block on the floor: its top, its sides, and the floor beside it', () => {
    const m = compile(0.1, { restitution: 0.5, ledge: 'on', ledgeHeight: 1, ledgeLeft: 2, ledgeWidth: 2 });
    const surfaces = (px: number, py: number, vx: number, vy: number, n: number): string[] => {
      const x = new Float64Array(4 * (n + 1));
      x.set([px, py, vx, vy]);
      const a = new Float64Array(2);
      m.simulateSweep(x, 0, n, a, 0, 0);
      for (let i = 0; i <= n; i++) {
        const inside = x[4 * i]! > 2 && x[4 * i]! < 4 && x[4 * i + 1]! < 1 - 1e-12;
        expect(inside).toBe(false); // never inside the block
      }
      return m.contacts!(x, a, 0, 0, n).map((c) => c.surface);
    };
    expect(surfaces(3, 2, 0, 0, 10)[0]).toBe('ledge'); // falls onto its top
    expect(surfaces(0, 0.9, 10, 0, 6)[0]).toBe('ledge side'); // thrown at its left side
    expect(surfaces(6, 0.9, -10, 0, 6)[0]).toBe('ledge side'); // and at its right side
    expect(surfaces(5, 2, 0, 0, 10)[0]).toBe('floor'); // beside it
  });
});

describe('the contacts-per-step cap never lets the ball through a surface', () => {
  // Issue 19's repro: walls 0.1 m apart, e = 1, 10 m/s, dt 0.1: 10 wall contacts in step 0, more than
  // MAX_CONTACTS. Before the cap rested the ball, step 0 ended at x = 0.2, outside the box.
  const box = () => compile(0.1, { restitution: 1, walls: 'both', leftWall: -0.05, rightWall: 0.05 });

  test('walls 0.1 m apart at 10 m/s: the ball rests at its last contact, and the contact says so', () => {
    const m = box();
    const x = new Float64Array(4 * 4);
    x.set([0, 5, 10, 0]);
    const a = new Float64Array(2);
    m.simulateSweep(x, 0, 3, a, 0, 0);
    for (let i = 0; i <= 3; i++) {
      expect(x[4 * i]!).toBeGreaterThanOrEqual(-0.05);
      expect(x[4 * i]!).toBeLessThanOrEqual(0.05);
    }
    expect(x[4]).toBe(-0.05); // the 8th contact is at the left wall
    expect([x[6], x[7]]).toEqual([0, 0]);
    const contacts = m.contacts!(x, a, 0, 0, 3);
    const step0 = contacts.filter((c) => c.step === 0);
    expect(step0).toHaveLength(MAX_CONTACTS);
    expect(step0.map((c) => c.capped ?? false)).toEqual([
      ...new Array<boolean>(MAX_CONTACTS - 1).fill(false),
      true,
    ]);
    expect(contacts.filter((c) => c.capped)).toHaveLength(1);
  });

  test('the capped step: tangent = central FD of step, adjoint = its transpose', () => {
    const m = box();
    const z = [0.01, 5, 10, 0.5, 0.3, -0.2];
    const h = 1e-7;
    const x = Float64Array.from(z.slice(0, 4));
    const a = Float64Array.from(z.slice(4, 6));
    const l = Float64Array.of(0.3, -1.2, 0.7, 2.1);
    const outL = new Float64Array(4),
      outA = new Float64Array(2);
    m.stepAdjoint(outL, 0, outA, 0, x, 0, a, 0, l, 0);
    for (let j = 0; j < 6; j++) {
      const zp = z.slice(),
        zm = z.slice();
      zp[j]! += h;
      zm[j]! -= h;
      const fp = stepOf(m, zp),
        fm = stepOf(m, zm);
      const dx = new Float64Array(4),
        da = new Float64Array(2);
      if (j < 4) dx[j] = 1;
      else da[j - 4] = 1;
      const t = m.stepTangent(new Float64Array(4), 0, x, 0, a, 0, dx, 0, da, 0);
      for (let r = 0; r < 4; r++)
        expect(Math.abs((fp[r]! - fm[r]!) / (2 * h) - t[r]!)).toBeLessThanOrEqual(
          1e-6 * (1 + Math.abs(t[r]!)),
        );
      const lt = l[0]! * t[0]! + l[1]! * t[1]! + l[2]! * t[2]! + l[3]! * t[3]!;
      expect(Math.abs(lt - (j < 4 ? outL[j]! : outA[j - 4]!))).toBeLessThanOrEqual(
        1e-12 * (1 + Math.abs(lt)),
      );
    }
  });

  test('property: random scenes, speeds and forces; no step ends inside or beyond a surface', () => {
    let capped = 0;
    fc.assert(
      fc.property(
        fc.record({
          dt: finite(0.01, 0.3),
          restitution: finite(0, 1),
          friction: fc.constantFrom(0, 0.4),
          drag: fc.constantFrom(0, 0.05),
          walls: fc.constantFrom('none', 'left', 'right', 'both'),
          gap: finite(0.01, 3), // the box's width, m
          ledge: fc.constantFrom('off', 'on'),
          ledgeHeight: finite(0.05, 2),
          ledgeLeft: finite(-1, 1),
          ledgeWidth: finite(0.01, 2),
          speed: finite(0, 300), // m/s
          angle: finite(0, 2 * Math.PI),
          height: finite(0, 5), // above the floor or the ledge, m
          force: finite(0, 50), // m/s², per-step god forces up to this
          seed: fc.integer({ min: 1, max: 1 << 30 }),
        }),
        (c) => {
          // (Explicit drag is itself unstable for c |v| dt > 2: keep it well inside.)
          fc.pre(c.drag * (c.speed + c.force * 10) * c.dt < 0.5);
          const left = -c.gap / 2,
            right = c.gap / 2;
          const m = compile(c.dt, {
            restitution: c.restitution,
            friction: c.friction,
            drag: c.drag,
            walls: c.walls,
            leftWall: left,
            rightWall: right,
            ledge: c.ledge,
            ledgeHeight: c.ledgeHeight,
            ledgeLeft: c.ledgeLeft,
            ledgeWidth: c.ledgeWidth,
          });
          const hasLeft = c.walls === 'left' || c.walls === 'both',
            hasRight = c.walls === 'right' || c.walls === 'both';
          const ledgeRight = c.ledgeLeft + c.ledgeWidth;
          // A start on the free side: in the box, above the ledge when over it.
          const x0 = hasLeft || hasRight ? 0 : c.ledgeLeft - 0.5;
          const overLedge = c.ledge === 'on' && x0 >= c.ledgeLeft && x0 <= ledgeRight;
          const n = 60;
          const x = new Float64Array(4 * (n + 1));
          x.set([
            x0,
            (overLedge ? c.ledgeHeight : 0) + c.height,
            c.speed * Math.cos(c.angle),
            c.speed * Math.sin(c.angle),
          ]);
          const inputs = new Float64Array(2 * n);
          let r = c.seed;
          for (let k = 0; k < 2 * n; k++) {
            r = (r * 1103515245 + 12345) % 2147483648;
            inputs[k] = c.force * (2 * (r / 2147483648) - 1);
          }
          m.simulateSweep(x, 0, n, inputs, 0, 2);
          for (let i = 0; i <= n; i++) {
            const px = x[4 * i]!,
              py = x[4 * i + 1]!;
            expect(py).toBeGreaterThanOrEqual(0);
            if (hasLeft) expect(px).toBeGreaterThanOrEqual(left);
            if (hasRight) expect(px).toBeLessThanOrEqual(right);
            if (c.ledge === 'on')
              expect(px > c.ledgeLeft && px < ledgeRight && py < c.ledgeHeight).toBe(false);
          }
          capped += m.contacts!(x, inputs, 0, 2, n).filter((k) => k.capped).length;
        },
      ),
      { numRuns: 400 },
    );
    expect(capped).toBeGreaterThan(0); // the cap was exercised
  });
});
