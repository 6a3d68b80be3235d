// The specialised paths of the core's speed work (issue 9 §5, issue 11 benchmark) give bit-identical
// results to the general paths, on random scenarios (fast-check):
// - forwardGradientInitialState and adjointGradientInitialState (Problem.initialStateOnly: u holds
//   only x_0 components) against the general forwardGradient, adjointGradient and Objective.value, for the point mass with and without drag, the
//   bouncing ball and the rope, with keyframes in any order, repeated steps and target velocities;
// - phi of the adjoint and forward gradients (the effort's squares summed in the gradient's pass)
//   against Objective.value, in every control mode;
// - the optimizer's step (cached stop thresholds, one pass for |grad| and the finiteness of u) against
//   the stop rules written out: |grad| is norm2 of the gradient bit for bit every iteration, and a
//   run stops exactly where the rules of optimizer.ts say.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  GradientDescent,
  Problem,
  adjointGradient,
  adjointGradientInitialState,
  bankShotScenario,
  forwardGradient,
  forwardGradientInitialState,
  lectureScenario,
  norm2,
  parseScenario,
} from '../../src/core/index.ts';
import type { ControlMode, Scenario } from '../../src/core/index.ts';

const finite = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
const pair = (m: number) => fc.tuple(finite(-m, m), finite(-m, m));

/** Random point-mass scenarios: any keyframe steps (unsorted, repeated), with or without velocities. */
const pointMassArb = (modes: ControlMode[], withDrag: boolean): fc.Arbitrary<Scenario> =>
  fc.integer({ min: 1, max: 25 }).chain((steps) =>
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
          { minLength: 1, maxLength: 4 },
        ),
      })
      .map((r): Scenario => ({
        ...lectureScenario(),
        steps,
        dt: r.dt,
        params: { gravity: r.gravity, drag: r.drag, wind: r.wind },
        start: { position: r.position, velocity: r.velocity },
        controls: r.controls,
        effort: r.effort,
        keyframes: r.keyframes,
        gradient: 'forward',
      })),
  );

/** Controls near the scenario's start, moved by a random offset (so x_0 is not always the start's). */
const offsetArb = fc.array(finite(-3, 3), { minLength: 64, maxLength: 64 });

function controlsOf(p: Problem, offset: readonly number[]): Float64Array {
  const u = p.initialControls();
  for (let j = 0; j < u.length; j++) u[j]! += offset[j % offset.length]!;
  return u;
}

/** Object.is entry by entry (tells +0 from -0 and compares NaN with itself). */
function sameBits(a: ArrayLike<number>, b: ArrayLike<number>): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return false;
  return true;
}

/** The special paths against the general ones: phi, gradient, the trajectory left in x, l_0. */
function expectSpecialPathsEqual(p: Problem, u: Float64Array): void {
  expect(p.initialStateOnly).toBe(true);
  const gSpecial = new Float64Array(p.nu);
  const gGeneral = new Float64Array(p.nu);
  const phiSpecial = forwardGradientInitialState(p, u, gSpecial);
  const xSpecial = Float64Array.from(p.x);
  const phiGeneral = forwardGradient(p, u, gGeneral);
  expect(Object.is(phiSpecial, phiGeneral)).toBe(true);
  expect(Object.is(phiSpecial, p.objective.value(p.x, u, p.layout))).toBe(true);
  expect(sameBits(gSpecial, gGeneral)).toBe(true);
  expect(sameBits(xSpecial, p.x)).toBe(true);
  // And Problem picks it for forward sensitivities.
  const gProblem = new Float64Array(p.nu);
  expect(Object.is(p.valueAndGradient(u, gProblem, 'forward'), phiGeneral)).toBe(true);
  expect(sameBits(gProblem, gGeneral)).toBe(true);
  // The adjoint's path of its own against the general adjoint, likewise.
  const aSpecial = new Float64Array(p.nu);
  const aGeneral = new Float64Array(p.nu);
  const phiAdjointSpecial = adjointGradientInitialState(p, u, aSpecial);
  const lSpecial = Float64Array.from(p.adjointState);
  const phiAdjointGeneral = adjointGradient(p, u, aGeneral);
  expect(Object.is(phiAdjointSpecial, phiAdjointGeneral)).toBe(true);
  expect(Object.is(phiAdjointSpecial, phiGeneral)).toBe(true);
  expect(sameBits(aSpecial, aGeneral)).toBe(true);
  expect(sameBits(lSpecial, p.adjointState)).toBe(true);
  expect(sameBits(xSpecial, p.x)).toBe(true);
  expect(Object.is(p.valueAndGradient(u, gProblem, 'adjoint'), phiAdjointGeneral)).toBe(true);
  expect(sameBits(gProblem, aGeneral)).toBe(true);
}

describe('forward/adjointGradientInitialState are the general forward and adjoint gradients, bit for bit', () => {
  for (const withDrag of [false, true]) {
    test(`point mass ${withDrag ? 'with' : 'without'} drag, random scenarios`, () => {
      fc.assert(
        fc.property(pointMassArb(['initial-velocity'], withDrag), offsetArb, (s, offset) => {
          const p = new Problem(s);
          expectSpecialPathsEqual(p, controlsOf(p, offset));
        }),
        { numRuns: 150 },
      );
    });
  }

  test('the lecture example: phi 100.84 and gradient (-126, 129.6) at the start', () => {
    const p = new Problem(lectureScenario());
    const g = new Float64Array(2);
    const phi = forwardGradientInitialState(p, p.initialControls(), g);
    expect(phi).toBeCloseTo(100.84, 10);
    expect(g[0]).toBeCloseTo(-126, 10);
    expect(g[1]).toBeCloseTo(129.6, 10);
    expectSpecialPathsEqual(p, p.initialControls());
  });

  test('the bouncing ball (bank shot, initial velocity), random launches', () => {
    const base = {
      ...bankShotScenario(),
      controls: 'initial-velocity' as const,
      gradient: 'forward' as const,
    };
    fc.assert(
      fc.property(offsetArb, (offset) => {
        const p = new Problem(base);
        expectSpecialPathsEqual(p, controlsOf(p, offset));
      }),
      { numRuns: 60 },
    );
  });

  test('the rope (initial velocity of every particle), two keyframes on two bodies, random starts', () => {
    const s = parseScenario({
      version: 2,
      system: 'rope',
      steps: 15,
      dt: 0.01,
      params: {
        particles: 4,
        stiffness: 400,
        damping: 0.6,
        airDrag: 0.1,
        integrator: 'symplectic',
        angle: -60,
      },
      start: { position: [0, 0], velocity: [0.3, -0.2] },
      controls: 'initial-velocity',
      effort: 0,
      // Listed out of step order on purpose: phi still sums them in list order.
      keyframes: [
        { step: 15, position: [0.5, -0.4], velocity: [0.1, 0], weight: 1 },
        { step: 6, position: [0.2, -0.3], velocity: null, weight: 2, body: 1 },
      ],
      gradient: 'forward',
    });
    if (!s.ok) throw new Error(s.errors.map((e) => e.message).join('; '));
    fc.assert(
      fc.property(offsetArb, (offset) => {
        const p = new Problem(s.scenario);
        expectSpecialPathsEqual(
          p,
          controlsOf(
            p,
            offset.map((v) => v / 10),
          ),
        );
      }),
      { numRuns: 40 },
    );
  });

  test('a problem with per-step forces does not take it', () => {
    expect(new Problem({ ...lectureScenario(), controls: 'both' }).initialStateOnly).toBe(false);
    expect(new Problem({ ...lectureScenario(), controls: 'forces' }).initialStateOnly).toBe(false);
  });
});

describe('phi of the gradient methods is Objective.value, bit for bit', () => {
  for (const method of ['adjoint', 'forward'] as const) {
    test(`${method}, every control mode, effort on and off`, () => {
      fc.assert(
        fc.property(
          pointMassArb(['initial-velocity', 'forces', 'both'], true),
          fc.boolean(),
          offsetArb,
          (s, drag, offset) => {
            const p = new Problem(drag ? s : { ...s, params: { ...s.params, drag: 0 } }, method);
            const u = controlsOf(p, offset);
            const g = new Float64Array(p.nu);
            const phi = p.valueAndGradient(u, g, method);
            expect(Object.is(phi, p.objective.value(p.x, u, p.layout))).toBe(true);
          },
        ),
        { numRuns: 150 },
      );
    });
  }
});

/**
 * The optimizer's stop rules (optimizer.ts) written out plainly, replayed beside a run: after each
 * step the run must have stopped exactly when these say so, for the reason they give.
 */
function expectedStop(opt: GradientDescent): 'diverged' | 'converged' | 'iteration-limit' | null {
  const c = opt.criteria;
  if (!Number.isFinite(opt.objective)) return 'diverged';
  if (opt.objective > c.divergenceFactor * Math.max(opt.initialObjective, 1)) return 'diverged';
  if (opt.objective <= c.objectiveTolerance) return 'converged';
  if (opt.gradientNorm <= c.gradientTolerance * Math.max(1, opt.initialGradientNorm)) return 'converged';
  if (opt.iteration >= c.maxIterations) return 'iteration-limit';
  return null;
}

describe('the optimizer step with cached thresholds follows its stop rules', () => {
  test('random lecture variants and settings: |grad| = norm2(gradient) bit for bit, stops where the rules say', () => {
    fc.assert(
      fc.property(
        pointMassArb(['initial-velocity', 'both'], false),
        finite(1e-4, 0.05),
        fc.constantFrom(1e-18, 1e-6, 1e-2),
        fc.constantFrom(1e-10, 1e-4, 1e-2),
        fc.constantFrom(1e6, 10, 2),
        fc.integer({ min: 1, max: 200 }),
        (s, stepSize, objectiveTolerance, gradientTolerance, divergenceFactor, maxIterations) => {
          const p = new Problem(s);
          const opt = new GradientDescent(
            p,
            p.initialControls(),
            { stepSize },
            { objectiveTolerance, gradientTolerance, divergenceFactor, maxIterations },
          );
          for (let k = 0; k < maxIterations + 2 && opt.stopReason === null; k++) {
            const reason = opt.step();
            if (reason === null) {
              expect(Object.is(opt.gradientNorm, norm2(opt.gradient))).toBe(true);
              expect(expectedStop(opt)).toBe(null);
            } else if (reason !== 'diverged') {
              expect(expectedStop(opt)).toBe(reason);
            }
          }
          expect(opt.stopReason).not.toBe(null);
        },
      ),
      { numRuns: 120 },
    );
  });

  test('a step to a non-finite control stops as diverged, keeping the best finite iterate', () => {
    // eta = 1e306 sends u to about 1e308 * 126 = Infinity in one step.
    const p = new Problem(lectureScenario());
    const opt = new GradientDescent(p, p.initialControls(), { stepSize: 1e306 });
    expect(opt.step()).toBe('diverged');
    expect(opt.iteration).toBe(0);
    expect(Number.isFinite(opt.u[0]!) && Number.isFinite(opt.u[1]!)).toBe(true);
    expect(opt.objective).toBeCloseTo(100.84, 10);
  });

  test('restart recomputes the thresholds from the new start', () => {
    const p = new Problem(lectureScenario());
    // Built at the lecture's start: phi_0 = 100.84, so divergence would be phi > 2 * 100.84.
    const opt = new GradientDescent(p, p.initialControls(), { stepSize: 0.03 }, { divergenceFactor: 2 });
    expect(opt.initialObjective).toBeCloseTo(100.84, 10);
    // Restarted 1 cm/s off the optimum (1.7777..., 39.2): phi_0 = 0.0081, so the limit is 2 * max(phi_0,
    // 1) = 2. eta = 0.03 multiplies the error by 1 - 162 eta = -3.86 per step (phi by 14.9): 0.12,
    // 1.80, then 26.8 > 2 at iteration 3, far below the stale limit 201.68.
    opt.restart(Float64Array.of(1.7777777777777777 + 0.01, 39.2));
    expect(opt.initialObjective).toBeCloseTo(0.0081, 8);
    expect(opt.step()).toBe(null);
    expect(opt.step()).toBe(null);
    expect(opt.step()).toBe('diverged');
    expect(opt.stopDetail).toMatch(/^diverged at iteration 3: the objective grew from 0\.00810000 to 26\.79/);
  });
});
