/**
 * The rope through the generic Problem (src/core/problem.ts) and the registry: forward sensitivities =
 * adjoint to 1e-10 and = central finite differences, for both integrators and every control mode;
 * `auto` picks the adjoint; forward sensitivities are refused where they would cost 64,000 passes;
 * every preset is a valid scenario file; and a golden run of the "crack the whip" preset with L-BFGS.
 */
import { describe, expect, test } from 'vitest';
import {
  Problem,
  PRESETS,
  ROPE_PRESETS,
  createOptimizer,
  parseScenario,
  presetById,
  resolveGradientMethod,
  runToStop,
  systemById,
  validateProblem,
} from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';

/** A small rope scenario (M = 4, N = 15) with two keyframes, one with a velocity. */
function smallRope(
  controls: 'hand' | 'forces' | 'initial-velocity',
  integrator: 'symplectic' | 'explicit',
): Scenario {
  const r = parseScenario({
    version: 2,
    system: 'rope',
    steps: 15,
    dt: 0.01,
    params: { particles: 4, stiffness: 400, damping: 0.6, airDrag: 0.1, integrator, angle: -60 },
    start: { position: [0, 0], velocity: [0.3, -0.2] },
    controls,
    effort: 0.01,
    keyframes: [
      { step: 6, position: [0.2, -0.3], velocity: null, weight: 2, body: 1 },
      { step: 15, position: [0.5, -0.4], velocity: [0.1, 0], weight: 1 },
    ],
    gradient: 'adjoint',
  });
  if (!r.ok) throw new Error(JSON.stringify(r.errors));
  return r.scenario;
}

describe('the rope through Problem', () => {
  for (const integrator of ['symplectic', 'explicit'] as const)
    for (const controls of ['hand', 'forces', 'initial-velocity'] as const)
      test(`${integrator}, ${controls}: forward = adjoint to 1e-10, = central FD to 1e-6`, () => {
        const p = new Problem(smallRope(controls, integrator));
        expect(p.model.nx).toBe(controls === 'hand' ? 18 : 16);
        const u = p.initialControls();
        for (let j = 0; j < u.length; j++)
          u[j]! += (controls === 'hand' ? 0.02 : 0.5) * Math.sin(1.7 * j + 0.3);
        const adjoint = new Float64Array(p.nu);
        const forward = new Float64Array(p.nu);
        const fd = new Float64Array(p.nu);
        const phiA = p.valueAndGradient(u, adjoint, 'adjoint');
        const phiF = p.valueAndGradient(u, forward, 'forward');
        p.valueAndGradient(u, fd, 'fd');
        expect(phiF).toBe(phiA);
        const scale = Math.max(...Array.from(adjoint, Math.abs));
        expect(scale).toBeGreaterThan(1e-3);
        for (let j = 0; j < p.nu; j++) {
          expect(Math.abs(forward[j]! - adjoint[j]!)).toBeLessThan(1e-10 * scale);
          expect(Math.abs(fd[j]! - adjoint[j]!)).toBeLessThan(1e-6 * scale);
        }
        expect(p.nu).toBe(controls === 'initial-velocity' ? 6 : controls === 'hand' ? 30 : 120);
      });

  test("'auto' picks the adjoint for every rope preset; forward sensitivities are refused at M = 32, N = 1,000", () => {
    for (const preset of ROPE_PRESETS) {
      const s = preset.scenario();
      expect(s.gradient).toBe('auto');
      expect(resolveGradientMethod(s)).toBe('adjoint');
      expect(new Problem(s).gradientMethod).toBe('adjoint');
    }
    const big: Scenario = {
      ...presetById('rope-hang')!.scenario(),
      steps: 1000,
      params: { ...presetById('rope-hang')!.scenario().params, particles: 32 },
      keyframes: [{ step: 1000, position: [1, -2], velocity: null, weight: 1, body: 31 }],
    };
    expect(new Problem(big).nu).toBe(64_000);
    expect(resolveGradientMethod(big)).toBe('adjoint');
    const refused = validateProblem({ ...big, gradient: 'forward' });
    expect(refused.map((e) => e.field)).toEqual(['gradient']);
    expect(refused[0]!.message).toMatch(/6\.4e\+7 exceeds 2e\+7/);
  });

  test('the presets are registered, valid scenario files that round-trip, and address real particles', () => {
    expect(systemById('rope')?.title).toBe('Rope');
    for (const id of ['rope-whip', 'rope-lasso', 'rope-hang']) {
      const preset = presetById(id)!;
      expect(PRESETS).toContain(preset);
      const s = preset.scenario();
      const back = parseScenario(JSON.parse(JSON.stringify({ version: 2, ...s })));
      expect(back.ok).toBe(true);
      if (back.ok) expect(back.scenario).toEqual(s);
      expect(validateProblem(s)).toEqual([]);
    }
    // A particle index past the rope's end is refused at the keyframe, saying how many there are.
    const s = presetById('rope-whip')!.scenario();
    s.keyframes[0]!.body = 16;
    expect(validateProblem(s)).toEqual([
      {
        field: 'keyframes[0].body',
        message: 'must be a whole body index from 0 to 15 (rope has 16 bodies), got 16',
      },
    ]);
  });
});

describe('golden run: "crack the whip" with L-BFGS', () => {
  test('the hanging rope (tip at -4.534 m) is whipped to (2.5, 0.5) at step 120 in 18 iterations', () => {
    const s = presetById('rope-whip')!.scenario();
    const p = new Problem(s);
    expect(p.model.nx).toBe(66);
    expect(p.nu).toBe(240);
    const o = createOptimizer(p, p.initialControls(), s.optimizer);
    const objectives: number[] = [];
    const r = runToStop(o, (q) => objectives.push(q.objective));
    // Iteration 0: the rope hangs at rest in equilibrium (the hand holds still), so x_120 = x_0 and
    // the tip is at y = -(15 * 0.25 + 0.1 * 9.8 / 150 * (15 + 14 + ... + 1)) = -4.534 m:
    // phi_0 = 2.5^2 + 5.034^2 = 31.591156.
    expect(objectives[0]).toBeCloseTo(31.591156, 10);
    // The next iterates of this machine's run (IEEE doubles, so any machine's): a golden record. (The
    // L-BFGS product's order of summation moves the fifth by ~1e-9 relative: recorded with the
    // compact product, memory 8.)
    const golden = [
      19.556396696407596, 15.462808688214619, 6.284054742932906, 1.1200386585153952, 0.0680513199617131,
    ];
    for (let k = 0; k < golden.length; k++) expect(objectives[k + 1]! / golden[k]! - 1).toBeCloseTo(0, 9);
    expect(r.stop).toBe('converged');
    expect(r.iterations).toBe(18);
    expect(r.objective).toBeLessThan(1e-20);
    const nx = p.model.nx;
    const tip = p.model.bodies[15]!;
    expect(p.x[nx * 120 + tip.x]).toBeCloseTo(2.5, 10);
    expect(p.x[nx * 120 + tip.y]).toBeCloseTo(0.5, 10);
    // Half-way, the tip swings up past the hand (golden), and the hand is 0.66 m to the left.
    expect(p.x[nx * 60 + tip.x]).toBeCloseTo(0.49653354991494664, 9);
    expect(p.x[nx * 60 + tip.y]).toBeCloseTo(0.9967850326987673, 9);
    expect(r.controls[120]).toBeCloseTo(-0.6620756313398353, 9);
    expect(r.controls[121]).toBeCloseTo(-0.22160793887769392, 9);
    // Every step was a strong Wolfe step found in few evaluations.
    expect(o.evaluations).toBeLessThanOrEqual(30);
  });
});
