/**
 * Benchmark of the smoke (issue 22, `npm run bench`). Prints figures, asserts nothing.
 *
 * 1. One value + gradient by the adjoint of "Puff to ring" (n = 64, N = 60, per-face forces: 483,840
 *    controls) through the generic Problem (what the worker and the CLI run), beside a plain
 *    hand-written loop of the same arithmetic (one function, locals; the forward and backward sweeps
 *    with every advection, divergence and gradient loop written out, the pressure solve called as the
 *    grid's exact solver, a library call in both). Goals: at most 80 ms, and at most 1.5x the plain loop.
 * 2. Linearity in n²·N: the same gradient at N = 60 and N = 600 (x10 work), and at n = 40 and n = 128
 *    (x10.2 work). Goal: x10 work costs at most x12.
 * 3. DiffTaichi's task (n = 110, N = 100, initial velocity, 6 Jacobi sweeps): one value + gradient.
 *    Goal: at most 300 ms. Timed first, before any other smoke has run in this process (as a worker that
 *    opens the preset from a link), and again at the end, after the exact-projection cases: V8 compiles
 *    the kernels with the type feedback of the first scenario it runs, and code compiled on a 64 × 64
 *    exact-projection run makes every kernel of this task 1.6-1.9 times slower (each alike; not GC and
 *    not memory: allocating and dropping the same buffers first does not slow it, nor does keeping them).
 *    Both figures are printed.
 * 4. The step's kernels one by one at n = 64, in µs per call: where a step's time goes.
 *
 * Times are this process's CPU time (process.cpuUsage, bench/pairedTiming.ts), so the load of other
 * processes on the shared cores does not count; ratios are measured in interleaved pairs (A B, B A, ...).
 */
import { loadavg } from 'node:os';
import { Problem } from '../src/core/problem.ts';
import { presetById } from '../src/core/scenario.ts';
import type { Scenario } from '../src/core/scenario.ts';
import { loadSystems } from '../src/core/systems/index.ts';
import type { SmokeModel } from '../src/core/systems/smoke/model.ts';
import { SmokeGrid } from '../src/core/systems/smoke/grid.ts';
import type { PairedRatio } from './pairedTiming.ts';
import { pairedRatio, timePerCall } from './pairedTiming.ts';

const SAMPLE_MS = 300;
let sink = 0;

const ms = (ns: number): string => (ns / 1e6).toFixed(1);
const ratioText = (r: PairedRatio, pairs: number): string =>
  `${r.ratio.toFixed(2)} (${r.lo.toFixed(2)}-${r.hi.toFixed(2)} over ${pairs} pairs)`;

/** "Puff to ring" at n cells and N steps (dt = 1/N). */
function ringScenario(n: number, N: number): Scenario {
  const s = presetById('smoke-ring')!.scenario();
  return {
    ...s,
    steps: N,
    dt: 1 / N,
    params: { ...s.params, cells: n },
    keyframes: [{ ...s.keyframes[0]!, step: N }],
  };
}

/** Controls that make a flow worth advecting (a swirl, of the size an optimised run reaches). */
function swirl(p: Problem): Float64Array {
  const u = p.initialControls();
  for (let j = 0; j < u.length; j++) u[j] = 3 * Math.sin(0.37 * j) * Math.cos(0.011 * j);
  return u;
}

function problemGradient(p: Problem): () => void {
  const u = swirl(p);
  const g = new Float64Array(p.nu);
  return () => {
    p.trajectoryHeld = false;
    sink += p.valueAndGradient(u, g);
  };
}

/**
 * φ = ‖ρ_N − ρ*‖² / n² + λ ‖u‖² and its gradient for per-face forces, walls, the exact projection, no
 * buoyancy, no blur: the arithmetic of grid.ts and model.ts for this scenario, written out by hand.
 */
function makePlainGradient(p: Problem): { run: () => void; grad: Float64Array; value: () => number } {
  const m = p.model as SmokeModel;
  const g = m.grid;
  const s = p.scenario;
  const n = g.n,
    n1 = n + 1,
    N = s.steps,
    dt = s.dt,
    dtn = dt * n,
    lambda = s.effort;
  const nx = g.nx,
    nvel = g.nvel,
    vo = g.vo,
    ro = g.ro,
    cells = g.cells,
    nf = g.faces.length;
  const solver = new SmokeGrid(n, dt, 0, 0);
  const x = new Float64Array(nx * (N + 1));
  x.set(p.startState);
  const target = m.keyframeTerms(s.keyframes).targetImage(new Float64Array(cells), 0, s.keyframes[0]!);
  const s1 = new Float64Array(nvel),
    w3 = new Float64Array(nvel),
    lv = new Float64Array(nvel),
    lw = new Float64Array(nvel),
    lr = new Float64Array(cells),
    lr2 = new Float64Array(cells),
    div = new Float64Array(cells),
    phi = new Float64Array(cells);
  const u = swirl(p);
  const grad = new Float64Array(u.length);

  /** s1 = u_i + dt a_i on the interior faces. */
  const forces = (xo: number, ao: number): void => {
    for (let r = 0; r < nvel; r++) s1[r] = x[xo + r]!;
    let q = ao;
    for (let j = 0; j < n; j++) for (let i = 1; i < n; i++) s1[j * n1 + i]! += dt * u[q++]!;
    for (let j = 1; j < n; j++) for (let i = 0; i < n; i++) s1[vo + j * n + i]! += dt * u[q++]!;
  };
  /** out[oo ..] = P w (w, out velocity-sized at offsets 0 and oo). */
  const project = (out: Float64Array, oo: number, w: Float64Array): void => {
    for (let j = 0; j < n; j++)
      for (let i = 0; i < n; i++) {
        const ul = i > 0 ? w[j * n1 + i]! : 0,
          ur = i < n - 1 ? w[j * n1 + i + 1]! : 0;
        const vb = j > 0 ? w[vo + j * n + i]! : 0,
          vt = j < n - 1 ? w[vo + (j + 1) * n + i]! : 0;
        div[j * n + i] = ur - ul + vt - vb;
      }
    solver.solvePressure(phi, div);
    for (let j = 0; j < n; j++) {
      out[oo + j * n1] = 0;
      for (let i = 1; i < n; i++)
        out[oo + j * n1 + i] = w[j * n1 + i]! - (phi[j * n + i]! - phi[j * n + i - 1]!);
      out[oo + j * n1 + n] = 0;
    }
    for (let i = 0; i < n; i++) {
      out[oo + vo + i] = 0;
      out[oo + vo + n * n + i] = 0;
    }
    for (let j = 1; j < n; j++)
      for (let i = 0; i < n; i++)
        out[oo + vo + j * n + i] = w[vo + j * n + i]! - (phi[j * n + i]! - phi[(j - 1) * n + i]!);
  };

  let last = 0;
  const run = (): void => {
    // Forward.
    for (let it = 0; it < N; it++) {
      const xo = nx * it,
        xn = xo + nx;
      forces(xo, nf * it);
      for (let j = 0; j < n; j++) {
        w3[j * n1] = 0;
        w3[j * n1 + n] = 0;
        for (let i = 1; i < n; i++) {
          const vy =
            0.25 *
            (s1[vo + j * n + i - 1]! +
              s1[vo + j * n + i]! +
              s1[vo + (j + 1) * n + i - 1]! +
              s1[vo + (j + 1) * n + i]!);
          const gx = Math.min(Math.max(i - dtn * s1[j * n1 + i]!, 0), n),
            gy = Math.min(Math.max(j - dtn * vy, 0), n - 1);
          const i0 = Math.min(gx | 0, n - 1),
            j0 = Math.min(gy | 0, n - 2);
          const fx = gx - i0,
            fy = gy - j0,
            a = j0 * n1 + i0;
          w3[j * n1 + i] =
            (1 - fx) * ((1 - fy) * s1[a]! + fy * s1[a + n1]!) +
            fx * ((1 - fy) * s1[a + 1]! + fy * s1[a + n1 + 1]!);
        }
      }
      for (let i = 0; i < n; i++) {
        w3[vo + i] = 0;
        w3[vo + n * n + i] = 0;
      }
      for (let j = 1; j < n; j++)
        for (let i = 0; i < n; i++) {
          const ux =
            0.25 *
            (s1[(j - 1) * n1 + i]! + s1[(j - 1) * n1 + i + 1]! + s1[j * n1 + i]! + s1[j * n1 + i + 1]!);
          const gx = Math.min(Math.max(i - dtn * ux, 0), n - 1),
            gy = Math.min(Math.max(j - dtn * s1[vo + j * n + i]!, 0), n);
          const i0 = Math.min(gx | 0, n - 2),
            j0 = Math.min(gy | 0, n - 1);
          const fx = gx - i0,
            fy = gy - j0,
            a = vo + j0 * n + i0;
          w3[vo + j * n + i] =
            (1 - fx) * ((1 - fy) * s1[a]! + fy * s1[a + n]!) +
            fx * ((1 - fy) * s1[a + 1]! + fy * s1[a + n + 1]!);
        }
      project(x, xn, w3);
      for (let j = 0; j < n; j++)
        for (let i = 0; i < n; i++) {
          const ux = 0.5 * (x[xn + j * n1 + i]! + x[xn + j * n1 + i + 1]!),
            vy = 0.5 * (x[xn + vo + j * n + i]! + x[xn + vo + (j + 1) * n + i]!);
          const gx = Math.min(Math.max(i - dtn * ux, 0), n - 1),
            gy = Math.min(Math.max(j - dtn * vy, 0), n - 1);
          const i0 = Math.min(gx | 0, n - 2),
            j0 = Math.min(gy | 0, n - 2);
          const fx = gx - i0,
            fy = gy - j0,
            a = xo + ro + j0 * n + i0;
          x[xn + ro + j * n + i] =
            (1 - fx) * ((1 - fy) * x[a]! + fy * x[a + n]!) + fx * ((1 - fy) * x[a + 1]! + fy * x[a + n + 1]!);
        }
    }
    // Objective and the final adjoint.
    let f = 0;
    const xN = nx * N;
    for (let c = 0; c < cells; c++) {
      const e = x[xN + ro + c]! - target[c]!;
      f += (e * e) / cells;
      lr[c] = (2 * e) / cells;
    }
    for (let q = 0; q < u.length; q++) f += lambda * u[q]! * u[q]!;
    lv.fill(0);
    // Backward.
    for (let it = N - 1; it >= 0; it--) {
      const xo = nx * it,
        xn = xo + nx;
      lr2.fill(0);
      for (let j = 0; j < n; j++)
        for (let i = 0; i < n; i++) {
          const gbar = lr[j * n + i]!;
          if (gbar === 0) continue;
          const ux = 0.5 * (x[xn + j * n1 + i]! + x[xn + j * n1 + i + 1]!),
            vy = 0.5 * (x[xn + vo + j * n + i]! + x[xn + vo + (j + 1) * n + i]!);
          let gx = i - dtn * ux,
            gy = j - dtn * vy,
            sx = 1,
            sy = 1;
          if (gx < 0 || gx > n - 1) {
            gx = gx < 0 ? 0 : n - 1;
            sx = 0;
          }
          if (gy < 0 || gy > n - 1) {
            gy = gy < 0 ? 0 : n - 1;
            sy = 0;
          }
          const i0 = Math.min(gx | 0, n - 2),
            j0 = Math.min(gy | 0, n - 2);
          const fx = gx - i0,
            fy = gy - j0,
            a = j0 * n + i0,
            r = xo + ro + a;
          lr2[a]! += (1 - fx) * (1 - fy) * gbar;
          lr2[a + 1]! += fx * (1 - fy) * gbar;
          lr2[a + n]! += (1 - fx) * fy * gbar;
          lr2[a + n + 1]! += fx * fy * gbar;
          const gX =
            -0.5 * dtn * gbar * sx * ((1 - fy) * (x[r + 1]! - x[r]!) + fy * (x[r + n + 1]! - x[r + n]!));
          const gY =
            -0.5 * dtn * gbar * sy * ((1 - fx) * (x[r + n]! - x[r]!) + fx * (x[r + n + 1]! - x[r + 1]!));
          lv[j * n1 + i]! += gX;
          lv[j * n1 + i + 1]! += gX;
          lv[vo + j * n + i]! += gY;
          lv[vo + (j + 1) * n + i]! += gY;
        }
      project(lv, 0, lv);
      forces(xo, nf * it);
      lw.fill(0);
      for (let j = 0; j < n; j++)
        for (let i = 1; i < n; i++) {
          const gbar = lv[j * n1 + i]!;
          if (gbar === 0) continue;
          const va = j * n + i - 1,
            vb = (j + 1) * n + i - 1;
          const vy = 0.25 * (s1[vo + va]! + s1[vo + va + 1]! + s1[vo + vb]! + s1[vo + vb + 1]!);
          let gx = i - dtn * s1[j * n1 + i]!,
            gy = j - dtn * vy,
            sx = 1,
            sy = 1;
          if (gx < 0 || gx > n) {
            gx = gx < 0 ? 0 : n;
            sx = 0;
          }
          if (gy < 0 || gy > n - 1) {
            gy = gy < 0 ? 0 : n - 1;
            sy = 0;
          }
          const i0 = Math.min(gx | 0, n - 1),
            j0 = Math.min(gy | 0, n - 2);
          const fx = gx - i0,
            fy = gy - j0,
            a = j0 * n1 + i0;
          lw[a]! += (1 - fx) * (1 - fy) * gbar;
          lw[a + 1]! += fx * (1 - fy) * gbar;
          lw[a + n1]! += (1 - fx) * fy * gbar;
          lw[a + n1 + 1]! += fx * fy * gbar;
          const gX =
            -dtn * gbar * sx * ((1 - fy) * (s1[a + 1]! - s1[a]!) + fy * (s1[a + n1 + 1]! - s1[a + n1]!));
          const gY =
            -0.25 *
            dtn *
            gbar *
            sy *
            ((1 - fx) * (s1[a + n1]! - s1[a]!) + fx * (s1[a + n1 + 1]! - s1[a + 1]!));
          lw[j * n1 + i]! += gX;
          lw[vo + va]! += gY;
          lw[vo + va + 1]! += gY;
          lw[vo + vb]! += gY;
          lw[vo + vb + 1]! += gY;
        }
      for (let j = 1; j < n; j++)
        for (let i = 0; i < n; i++) {
          const gbar = lv[vo + j * n + i]!;
          if (gbar === 0) continue;
          const ua = (j - 1) * n1 + i,
            ub = j * n1 + i;
          const ux = 0.25 * (s1[ua]! + s1[ua + 1]! + s1[ub]! + s1[ub + 1]!);
          let gx = i - dtn * ux,
            gy = j - dtn * s1[vo + j * n + i]!,
            sx = 1,
            sy = 1;
          if (gx < 0 || gx > n - 1) {
            gx = gx < 0 ? 0 : n - 1;
            sx = 0;
          }
          if (gy < 0 || gy > n) {
            gy = gy < 0 ? 0 : n;
            sy = 0;
          }
          const i0 = Math.min(gx | 0, n - 2),
            j0 = Math.min(gy | 0, n - 1);
          const fx = gx - i0,
            fy = gy - j0,
            a = vo + j0 * n + i0;
          lw[a]! += (1 - fx) * (1 - fy) * gbar;
          lw[a + 1]! += fx * (1 - fy) * gbar;
          lw[a + n]! += (1 - fx) * fy * gbar;
          lw[a + n + 1]! += fx * fy * gbar;
          const gX =
            -0.25 * dtn * gbar * sx * ((1 - fy) * (s1[a + 1]! - s1[a]!) + fy * (s1[a + n + 1]! - s1[a + n]!));
          const gY =
            -dtn * gbar * sy * ((1 - fx) * (s1[a + n]! - s1[a]!) + fx * (s1[a + n + 1]! - s1[a + 1]!));
          lw[vo + j * n + i]! += gY;
          lw[ua]! += gX;
          lw[ua + 1]! += gX;
          lw[ub]! += gX;
          lw[ub + 1]! += gX;
        }
      // ā_i = dt lw on the faces + 2 λ a_i; the velocity's adjoint goes on as lw, the density's as lr2.
      let q = nf * it;
      for (let j = 0; j < n; j++)
        for (let i = 1; i < n; i++) {
          grad[q] = dt * lw[j * n1 + i]! + 2 * lambda * u[q]!;
          q++;
        }
      for (let j = 1; j < n; j++)
        for (let i = 0; i < n; i++) {
          grad[q] = dt * lw[vo + j * n + i]! + 2 * lambda * u[q]!;
          q++;
        }
      lv.set(lw);
      lr.set(lr2);
    }
    last = f;
    sink += f + grad[0]!;
  };
  return { run, grad, value: () => last };
}

/** ns per value + gradient of DiffTaichi's task (a fresh Problem each time). */
function difftaichiTime(): number {
  return timePerCall(problemGradient(new Problem(presetById('smoke-difftaichi')!.scenario())), SAMPLE_MS, 5);
}

async function main(): Promise<void> {
  await loadSystems();
  // Before anything else runs a smoke kernel (see the file's comment, 3.).
  const difftaichiFirst = difftaichiTime();
  const [l1, l5] = loadavg();
  console.log(
    `\nSmoke benchmark (issue 22). Load average ${l1!.toFixed(2)} (1 min), ${l5!.toFixed(2)} (5 min); CPU time.`,
  );

  // Both sides compute the same numbers: check before timing.
  {
    const p = new Problem(ringScenario(16, 8));
    const g = new Float64Array(p.nu);
    const f = p.valueAndGradient(swirl(p), g);
    const plain = makePlainGradient(p);
    plain.run();
    let diff = 0,
      norm = 0;
    for (let j = 0; j < p.nu; j++) {
      diff = Math.max(diff, Math.abs(g[j]! - plain.grad[j]!));
      norm = Math.max(norm, Math.abs(g[j]!));
    }
    const df = Math.abs(f - plain.value()) / f;
    console.log(
      `   check at n = 16, N = 8: value differs by ${df.toExponential(1)} (relative), gradient by ${(diff / norm).toExponential(1)}`,
    );
    if (df > 1e-12 || diff > 1e-10 * norm) throw new Error('the plain loop and the Problem disagree');
  }

  console.log('\n1. Value + gradient, "Puff to ring", n = 64, N = 60, forces (483,840 controls)');
  const p64 = new Problem(ringScenario(64, 60));
  const problem = problemGradient(p64);
  const plain = makePlainGradient(p64);
  const r = pairedRatio(plain.run, problem, 7, SAMPLE_MS);
  console.log(
    `   Problem.valueAndGradient ${ms(r.nsB)} ms (fastest ${ms(r.minB)}; goal <= 80), plain loop ${ms(r.nsA)} ms; ratio ${ratioText(r, 7)} (goal <= 1.5)`,
  );

  console.log('\n2. Linearity in n²·N (goal: x10 work costs <= x12)');
  const pN = new Problem(ringScenario(64, 600));
  const rN = pairedRatio(problem, problemGradient(pN), 5, SAMPLE_MS);
  console.log(
    `   N 60 -> 600 at n = 64: ${ms(rN.nsA)} -> ${ms(rN.nsB)} ms, x${rN.ratio.toFixed(2)} (${rN.lo.toFixed(2)}-${rN.hi.toFixed(2)})`,
  );
  const p40 = new Problem(ringScenario(40, 60)),
    p128 = new Problem(ringScenario(128, 60));
  const rn = pairedRatio(problemGradient(p40), problemGradient(p128), 5, SAMPLE_MS);
  console.log(
    `   n 40 -> 128 at N = 60 (x10.24): ${ms(rn.nsA)} -> ${ms(rn.nsB)} ms, x${rn.ratio.toFixed(2)} (${rn.lo.toFixed(2)}-${rn.hi.toFixed(2)})`,
  );

  console.log("\n3. DiffTaichi's task: n = 110, N = 100, initial velocity, 6 Jacobi sweeps");
  console.log(
    `   value + gradient ${ms(difftaichiFirst)} ms, timed first in this process (goal <= 300); ${ms(difftaichiTime())} ms now, after the cases above`,
  );
  const pt = new Problem(presetById('smoke-difftaichi')!.scenario());
  const pe = new Problem({
    ...presetById('smoke-difftaichi')!.scenario(),
    params: { ...pt.scenario.params, projection: 'exact' },
  });
  console.log(
    `   the same with the exact projection: ${ms(timePerCall(problemGradient(pe), SAMPLE_MS, 5))} ms`,
  );

  console.log(
    '\n4. The kernels at n = 64, µs per call (forward step: advect u, project, advect ρ; the adjoint the reverse)',
  );
  const g = (p64.model as SmokeModel).grid;
  const gj = new SmokeGrid(64, 1 / 60, 0, 6);
  const w = Float64Array.from({ length: g.nvel }, (_, i) => 2 * Math.sin(0.3 * i));
  const o = new Float64Array(g.nvel),
    rho = Float64Array.from({ length: g.cells }, (_, i) => Math.cos(0.1 * i)),
    ro = new Float64Array(g.cells);
  const us = (fn: () => void): string => (timePerCall(fn, 100, 5) / 1e3).toFixed(0);
  console.log(
    `   advect u ${us(() => g.advectVelocity(o, 0, w, 0))}, adjoint ${us(() => g.advectVelocityAdjoint(o, 0, w, 0, w, 0))}`,
  );
  console.log(
    `   project (exact) ${us(() => g.project(o, 0, w, 0))}, adjoint ${us(() => g.projectAdjoint(o, 0, w, 0))}; 6 Jacobi sweeps ${us(() => gj.project(o, 0, w, 0))}, adjoint ${us(() => gj.projectAdjoint(o, 0, w, 0))}`,
  );
  console.log(
    `   advect ρ ${us(() => g.advectDensity(ro, 0, rho, 0, w, 0))}, adjoint ${us(() => g.advectDensityAdjoint(ro, 0, o, 0, rho, 0, w, 0, rho, 0))}`,
  );
  if (sink === 42) console.log('');
}

void main();
