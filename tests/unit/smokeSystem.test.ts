/**
 * The smoke system through the System seam: the step's tangent and adjoint (dot-product test), the
 * sweeps against the per-step kernels, the adjoint gradient against central differences along random
 * directions in every control mode and projection, forward sensitivities against the adjoint, the
 * density keyframe terms (blurred or not), the limits' refusals, and a golden L-BFGS run.
 */
import { describe, expect, it } from 'vitest';
import { Problem } from '../../src/core/problem.ts';
import { validateProblem } from '../../src/core/problemShape.ts';
import { parseScenario } from '../../src/core/scenario.ts';
import { presetById } from '../../src/core/systems/index.ts';
import type { Scenario } from '../../src/core/scenario.ts';
import { createOptimizer, runToStop } from '../../src/core/optimizers/minimize.ts';
import type { Lbfgs } from '../../src/core/optimizers/lbfgs.ts';
import { lectureScenario } from '../../src/core/index.ts';
import { SMOKE, SMOKE_MAX_BYTES } from '../../src/core/systems/smoke/smoke.ts';
import type { SmokeModel } from '../../src/core/systems/smoke/model.ts';
import { smokeScenario } from '../../src/core/systems/smoke/presets.ts';
import { drawShape } from '../../src/core/systems/smoke/targets.ts';
import { relDiffNumber as relDiff } from './arrays.ts';

function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return (((t ^ (t >>> 14)) >>> 0) / 4294967296) * 2 - 1;
  };
}
const random = (len: number, r: () => number, scale = 1): Float64Array =>
  Float64Array.from({ length: len }, () => scale * r());
const dot = (a: Float64Array, b: Float64Array): number => a.reduce((s, x, i) => s + x * b[i]!, 0);

/** A small smoke scenario (n = 10, N = 6) for derivative checks. */
function small(over: Partial<Scenario> & { params?: Record<string, number | string> } = {}): Scenario {
  const s = smokeScenario({
    name: 'small',
    steps: 6,
    params: { cells: 10, ...over.params },
    start: [0.45, 0.5],
    controls: over.controls ?? 'forces',
    effort: 1e-3,
    keyframes: [
      { step: 3, position: [0.55, 0.5], velocity: null, weight: 0.7, shape: 'puff' },
      { step: 6, position: [0.5, 0.55], velocity: null, weight: 1, shape: 'ring' },
    ],
  });
  const parsed = parseScenario({ ...s, ...over, params: s.params });
  if (!parsed.ok) throw new Error(JSON.stringify(parsed.errors));
  return parsed.scenario;
}

const CASES: { name: string; controls: Scenario['controls']; params: Record<string, number | string> }[] = [
  { name: 'forces, exact projection', controls: 'forces', params: {} },
  {
    name: 'forces, 6 Jacobi sweeps, buoyancy, blur',
    controls: 'forces',
    params: { projection: 'jacobi', buoyancy: 2, blur: 0.1 },
  },
  {
    name: 'forces, a density source and smoothness in time',
    controls: 'forces',
    params: { sourceRate: 3, sourceX: 0.4, sourceY: 0.45, sourceRadius: 0.15, smoothness: 2e-4 },
  },
  {
    name: 'wind basis k = 2, smoothness in time',
    controls: 'wind',
    params: { windLattice: 2, smoothness: 0.05 },
  },
  { name: 'wind basis k = 3', controls: 'wind', params: { windLattice: 3, buoyancy: -1 } },
  { name: 'initial velocity, exact', controls: 'initial-velocity', params: { blur: 0.05 } },
  {
    name: 'forces, periodic, exact, buoyancy',
    controls: 'forces',
    params: { boundary: 'periodic', buoyancy: 1.5 },
  },
  { name: 'wind basis k = 2, periodic', controls: 'wind', params: { boundary: 'periodic', windLattice: 2 } },
  {
    name: 'initial velocity, periodic, 4 Jacobi sweeps',
    controls: 'initial-velocity',
    params: { boundary: 'periodic', projection: 'jacobi', jacobiSweeps: 4 },
  },
  {
    name: 'initial velocity, 5 Jacobi sweeps',
    controls: 'initial-velocity',
    params: { projection: 'jacobi', jacobiSweeps: 5 },
  },
];

describe('smoke system', () => {
  it('is registered with its parameter table, control modes and target shapes', () => {
    const parsed = parseScenario({
      version: 2,
      system: 'smoke',
      keyframes: [{ step: 9, position: [0.5, 0.5] }],
    });
    expect(parsed.ok).toBe(true);
    if (!parsed.ok) return;
    expect(parsed.scenario.params.cells).toBe(64);
    // Without `controls` a scenario takes the lecture's initial velocity, which the smoke offers too.
    expect(parsed.scenario.controls).toBe('initial-velocity');
    expect(SMOKE.controlModes[0]!.id).toBe('forces');
    expect(SMOKE.targetShapes?.map((t) => t.value)).toContain('letter-A');
    // What the predicted arc's note says makes the model nonlinear: advection, not drag or springs.
    expect(new Problem(small()).model.nonlinearity).toMatch(/^advection: /);
  });

  for (const c of CASES) {
    it(`${c.name}: <J v, w> = <v, Jᵀ w> for one step (1e-12), sweeps equal the per-step kernels`, () => {
      const s = small({ controls: c.controls, params: c.params });
      const p = new Problem(s);
      const m = p.model as SmokeModel;
      const r = rng(7);
      const nx = m.nx,
        na = m.na;
      const x = random(nx, r, 0.8);
      const a = random(Math.max(na, 1), r, 3);
      const dx = random(nx, r),
        da = random(Math.max(na, 1), r);
      const l = random(nx, r);
      const jv = new Float64Array(nx);
      m.stepTangent(jv, 0, x, 0, a, 0, dx, 0, na > 0 ? da : null, 0);
      const lx = new Float64Array(nx),
        la = new Float64Array(Math.max(na, 1));
      m.stepAdjoint(lx, 0, na > 0 ? la : null, 0, x, 0, a, 0, l, 0);
      const lhs = dot(jv, l);
      const rhs = dot(dx, lx) + (na > 0 ? dot(da, la) : 0);
      expect(relDiff(lhs, rhs)).toBeLessThan(1e-12);
      // Sweeps: two steps through simulateSweep / tangentSweep / adjointSweep against step kernels.
      const traj = new Float64Array(3 * nx);
      traj.set(x);
      const inputs = random(Math.max(2 * na, 1), r, 2);
      const stride = na;
      m.simulateSweep(traj, 0, 2, inputs, 0, stride);
      const one = m.step(new Float64Array(nx), 0, x, 0, inputs, 0);
      const two = m.step(new Float64Array(nx), 0, one, 0, inputs, stride);
      expect(Array.from(traj.subarray(2 * nx))).toEqual(Array.from(two));
      const t = Float64Array.from(dx);
      const das = random(Math.max(2 * na, 1), r);
      m.tangentSweep(t, 0, traj, inputs, 0, stride, 0, 2, na > 0 ? das : null, 0);
      const t1 = m.stepTangent(new Float64Array(nx), 0, traj, 0, inputs, 0, dx, 0, na > 0 ? das : null, 0);
      const t2 = m.stepTangent(
        new Float64Array(nx),
        0,
        traj,
        nx,
        inputs,
        stride,
        t1,
        0,
        na > 0 ? das : null,
        na,
      );
      for (let q = 0; q < nx; q++) expect(t[q]).toBeCloseTo(t2[q]!, 13);
      const ls = Float64Array.from(l);
      const outA = new Float64Array(Math.max(2 * na, 1));
      m.adjointSweep(ls, 0, na > 0 ? outA : null, 0, traj, inputs, 0, stride, 0, 2);
      // <tangent of two steps, l> = <dx, λ_0> + <da, ā>
      const rhs2 = dot(dx, ls) + (na > 0 ? dot(das, outA) : 0);
      expect(relDiff(dot(t2, l), rhs2)).toBeLessThan(1e-12);
    });

    it(`${c.name}: the adjoint gradient matches central differences along random directions (1e-6)`, () => {
      const s = small({ controls: c.controls, params: c.params });
      const p = new Problem(s, 'adjoint');
      const r = rng(11);
      const u = random(p.nu, r, c.controls === 'initial-velocity' ? 0.4 : 4);
      const g = new Float64Array(p.nu);
      p.valueAndGradient(u, g);
      for (let trial = 0; trial < 3; trial++) {
        const d = random(p.nu, r);
        const eps = 1e-6;
        const up = u.map((v, j) => v + eps * d[j]!),
          um = u.map((v, j) => v - eps * d[j]!);
        const fd = (p.value(up) - p.value(um)) / (2 * eps);
        expect(relDiff(fd, dot(g, d))).toBeLessThan(1e-6);
      }
    });
  }

  it('forward sensitivities equal the adjoint gradient (1e-10) where the cost rule allows them', () => {
    const s = small({ controls: 'wind', params: { windLattice: 2 } });
    const pf = new Problem(s, 'forward'),
      pa = new Problem(s, 'adjoint');
    const u = random(pf.nu, rng(3), 2);
    const gf = new Float64Array(pf.nu),
      ga = new Float64Array(pa.nu);
    const ff = pf.valueAndGradient(u, gf),
      fa = pa.valueAndGradient(u, ga);
    expect(relDiff(ff, fa)).toBeLessThan(1e-14);
    for (let j = 0; j < pf.nu; j++) expect(Math.abs(gf[j]! - ga[j]!)).toBeLessThan(1e-10 * Math.hypot(...ga));
  });

  it('Gauss-Newton products: <J v, w> = <v, Jᵀ w> over the density residuals', () => {
    const s = small({ params: { blur: 0.08 } });
    const p = new Problem(s, 'adjoint');
    const r = rng(5);
    const u = random(p.nu, r, 2);
    p.residuals(u, new Float64Array(p.residualCount));
    const v = random(p.nu, r),
      w = random(p.residualCount, r);
    const jv = p.residualJvp(v, new Float64Array(p.residualCount));
    const jtw = p.residualVjp(w, new Float64Array(p.nu));
    expect(relDiff(dot(jv, w), dot(v, jtw))).toBeLessThan(1e-12);
    // phi = |r|^2
    const res = p.residuals(u, new Float64Array(p.residualCount));
    expect(relDiff(dot(res, res), p.value(u))).toBeLessThan(1e-13);
  });

  it('the smoothness term is μ Σ ‖a_{i+1} − a_i‖², and Gauss-Newton sees it as residuals', () => {
    const mu = 0.03;
    const p0 = new Problem(small({ params: {} })),
      p1 = new Problem(small({ params: { smoothness: mu } }));
    const u = random(p0.nu, rng(21), 2);
    const na = (p0.model as SmokeModel).na;
    let sum = 0;
    for (let j = 0; j + na < u.length; j++) sum += (u[j + na]! - u[j]!) ** 2;
    expect(relDiff(p1.value(u) - p0.value(u), mu * sum)).toBeLessThan(1e-12);
    expect(p1.residualCount - p0.residualCount).toBe(na * 5);
    const res = p1.residuals(u, new Float64Array(p1.residualCount));
    expect(relDiff(dot(res, res), p1.value(u))).toBeLessThan(1e-13);
    const r = rng(22);
    const v = random(p1.nu, r),
      w = random(p1.residualCount, r);
    const jv = p1.residualJvp(v, new Float64Array(p1.residualCount));
    const jtw = p1.residualVjp(w, new Float64Array(p1.nu));
    expect(relDiff(dot(jv, w), dot(v, jtw))).toBeLessThan(1e-12);
    // The forward sensitivities' gradient carries it too.
    const s = small({ controls: 'wind', params: { windLattice: 2, smoothness: mu } });
    const pf = new Problem(s, 'forward'),
      pa = new Problem(s, 'adjoint');
    const uw = random(pf.nu, rng(23), 2);
    const gf = new Float64Array(pf.nu),
      ga = new Float64Array(pa.nu);
    pf.valueAndGradient(uw, gf);
    pa.valueAndGradient(uw, ga);
    for (let j = 0; j < pf.nu; j++) expect(Math.abs(gf[j]! - ga[j]!)).toBeLessThan(1e-10 * Math.hypot(...ga));
  });

  it('the source adds dt s χ of density per step: at rest, ρ_N = ρ_0 + N dt s χ', () => {
    const s = small({ params: { sourceRate: 4, sourceX: 0.3, sourceY: 0.6, sourceRadius: 0.2 } });
    const p = new Problem(s),
      q = new Problem(small({ params: {} }));
    const u = new Float64Array(p.nu);
    p.value(u);
    q.value(u);
    const m = p.model as SmokeModel;
    const chi = new Float64Array(100);
    drawShape(chi, 0, 10, 'puff', 0.3, 0.6, 0.2);
    const N = s.steps,
      o = m.nx * N + m.grid.ro;
    let mass = 0;
    for (let c = 0; c < 100; c++) {
      expect(p.x[o + c]! - q.x[o + c]!).toBeCloseTo(N * s.dt * 4 * chi[c]!, 12);
      mass += chi[c]!;
    }
    expect(mass).toBeGreaterThan(5); // the disk covers cells
  });

  it('a keyframe term is w ‖ρ − ρ*‖² / n² and its mismatch the RMS difference', () => {
    const s = small({ params: {} });
    const p = new Problem(s);
    const u = new Float64Array(p.nu);
    p.value(u);
    const k = 1,
      step = s.keyframes[k]!.step,
      n = 10;
    const model = p.model as SmokeModel;
    const rho = p.x.subarray(model.nx * step + model.grid.ro, model.nx * (step + 1));
    const target = new Float64Array(n * n);
    // The ring target, drawn independently through the objective's terms.
    const terms = model.keyframeTerms(s.keyframes);
    terms.targetImage(target, k, s.keyframes[k]!);
    let sum = 0;
    for (let c = 0; c < n * n; c++) sum += (rho[c]! - target[c]!) ** 2;
    expect(p.objective.keyframeTerm(k, p.x)).toBeCloseTo((1 * sum) / (n * n), 14);
    expect(p.keyframeErrors()[k]).toBeCloseTo(Math.sqrt(sum / (n * n)), 14);
  });

  it('refuses a run whose memory would pass SMOKE_MAX_BYTES, with the sizes in the message', () => {
    const s = small({ params: { cells: 128 } });
    const big = { ...s, steps: 2000, keyframes: [{ ...s.keyframes[0]!, step: 2000 }] };
    const errors = validateProblem(big);
    expect(errors).toHaveLength(1);
    expect(errors[0]!.field).toBe('steps');
    expect(errors[0]!.message).toMatch(/MB/);
    expect(errors[0]!.message).toContain(`${Math.round(SMOKE_MAX_BYTES / 1e6)} MB`);
  });

  it('refuses bad smoke input with one clear message each', () => {
    const base = small();
    const bad = (patch: Record<string, unknown>): string[] => {
      const r = parseScenario({ ...base, ...patch });
      return r.ok ? [] : r.errors.map((e) => `${e.field} ${e.message}`);
    };
    expect(bad({ params: { ...base.params, cells: 7 } })).toEqual([
      expect.stringMatching(/^params\.cells must be .*8.*128/),
    ]);
    expect(bad({ params: { ...base.params, cells: 200 } })).toHaveLength(1);
    expect(bad({ keyframes: [{ step: 6, position: [0.5, 0.5], shape: 'blob' }] })).toEqual([
      expect.stringMatching(/^keyframes\[0\]\.shape must be one of puff, ring/),
    ]);
    expect(bad({ controls: 'both' })).toEqual([
      expect.stringMatching(/^controls must be one of forces, wind/),
    ]);
    // A shape on a system without shapes.
    const pm = parseScenario({
      version: 2,
      system: 'point-mass',
      keyframes: [{ step: 9, position: [1, 1], shape: 'ring' }],
    });
    expect(pm.ok).toBe(false);
  });

  it("the five presets parse and compile; DiffTaichi's task is n = 110, N = 100, initial velocity, 6 Jacobi sweeps", () => {
    for (const id of ['smoke-move', 'smoke-ring', 'smoke-split', 'smoke-letter', 'smoke-difftaichi']) {
      const preset = presetById(id);
      expect(preset, id).toBeDefined();
      const parsed = parseScenario(JSON.parse(JSON.stringify(preset!.scenario())));
      expect(parsed.ok, id).toBe(true);
      expect(validateProblem(preset!.scenario()), id).toEqual([]);
    }
    const dt = presetById('smoke-difftaichi')!.scenario();
    expect([dt.params.cells, dt.steps, dt.controls, dt.params.projection, dt.params.jacobiSweeps]).toEqual([
      110,
      100,
      'initial-velocity',
      'jacobi',
      6,
    ]);
  });

  it("the smoke's L-BFGS line search asks c₂ = 0.3 of the slope (the system's lbfgsCurvature), the others' 0.9", () => {
    expect(SMOKE.lbfgsCurvature).toBe(0.3);
    const s = small();
    const p = new Problem(s);
    const o = createOptimizer(p, p.initialControls(), { ...s.optimizer, maxIterations: 12 }) as Lbfgs;
    const ratios: number[] = [];
    while (o.step() === null) {
      const r = o.lastSearch;
      if (r.wolfe) ratios.push(Math.abs(r.slope) / Math.abs(r.slope0));
    }
    expect(ratios.length).toBeGreaterThan(5);
    for (const q of ratios) expect(q).toBeLessThanOrEqual(0.3);
    // The lecture keeps the default: its second step is the exact quasi-Newton one, accepted at t = 1.
    const lecture = lectureScenario();
    const lp = new Problem(lecture);
    const lo = createOptimizer(lp, lp.initialControls(), { ...lecture.optimizer, method: 'lbfgs' }) as Lbfgs;
    expect(lp.system.lbfgsCurvature).toBeUndefined();
    lo.step();
    lo.step();
    expect(lo.lastSearch.step).toBe(1);
  });

  it(
    'golden: "Puff to ring" on a 24 × 24 grid over 24 steps falls from 0.0711 to below 0.0054 in 25 L-BFGS iterations',
    { timeout: 60_000 },
    () => {
      const ring = presetById('smoke-ring')!.scenario();
      const s: Scenario = {
        ...ring,
        steps: 24,
        dt: 1 / 24,
        params: { ...ring.params, cells: 24 },
        keyframes: [{ ...ring.keyframes[0]!, step: 24 }],
      };
      const p = new Problem(s);
      const u0 = p.initialControls();
      expect(p.value(u0)).toBeCloseTo(0.0711, 4);
      const result = runToStop(createOptimizer(p, u0, { ...s.optimizer, maxIterations: 25 }));
      expect(result.iterations).toBe(25);
      expect(result.objective).toBeLessThan(0.0054);
      expect(result.objective).toBeGreaterThan(0.0053);
    },
  );
  // The other four presets at the golden size (24 × 24 cells, 24 steps, 25 L-BFGS iterations): each
  // falls by the stated factor (Node; the full-size figures are the bench's and docs/model.md's).
  for (const [id, start, below, above] of [
    ['smoke-move', 0.032, 0.002, 0.0019],
    ['smoke-split', 0.07076, 0.0027, 0.0025],
    ['smoke-letter', 0.0445, 0.0075, 0.0073],
    ['smoke-difftaichi', 0.05471, 0.0073, 0.0072],
  ] as const) {
    it(
      `golden: ${id} on a 24 × 24 grid over 24 steps falls from ${start} to below ${below} in 25 L-BFGS iterations`,
      { timeout: 60_000 },
      () => {
        const base = presetById(id)!.scenario();
        const s: Scenario = {
          ...base,
          steps: 24,
          dt: 1 / 24,
          params: { ...base.params, cells: 24 },
          keyframes: [{ ...base.keyframes[0]!, step: 24 }],
        };
        const p = new Problem(s);
        const u0 = p.initialControls();
        expect(p.value(u0)).toBeCloseTo(start, 4);
        const result = runToStop(createOptimizer(p, u0, { ...s.optimizer, maxIterations: 25 }));
        expect(result.iterations).toBe(25);
        expect(result.objective).toBeLessThan(below);
        expect(result.objective).toBeGreaterThan(above);
      },
    );
  }
});
