/**
 * Benchmark of the rope (issue 12, `npm run bench`). Prints figures, asserts nothing.
 *
 * 1. Value + gradient by the adjoint at M = 32 particles, N = 1,000 steps, per-step god forces on every
 *    particle (2 M N = 64,000 controls), one keyframe on the tip at step N and the effort term, through
 *    the rope's Model kernels (simulateSweep, adjointSweep: what the generic Problem calls), beside a
 *    plain hand-written loop doing the same arithmetic (one function, locals, no calls). Goals: at most
 *    1.5x the plain loop and at most 2 ms.
 * 2. Linearity in M·N: the same gradient at M·N and 10 M·N (N x10 at M = 32; M x8 at N = 1,000).
 *    Goal: M·N x10 costs at most x12.
 * 3. Forward sensitivities: one tangent pass per control. Measured in full where it still runs
 *    (M = 8, N = 100: 1,600 controls), and projected at M = 32, N = 1,000 from the measured cost of one
 *    tangent pass there times 64,000 passes.
 *
 * Times are this process's CPU time (process.cpuUsage), so the load of the other processes on the
 * shared cores does not count. Ratios are measured in interleaved pairs (A B, B A, ...), each pair one ratio, the median printed
 * with its spread, so a load that comes and goes on the shared machine hits both sides alike.
 */
import { ROPE_PHYSICS } from '../src/core/systems/rope/model.ts';
import type { RopeModel } from '../src/core/systems/rope/model.ts';
import type { PairedRatio } from './pairedTiming.ts';
import { calibrate, median, pairedRatio as pairedRatioAt, sample } from './pairedTiming.ts';

const SAMPLE_MS = 40;
let sink = 0;

/** time(b) / time(a) from interleaved pairs of samples (bench/pairedTiming.ts). */
const pairedRatio = (a: () => void, b: () => void, pairs = 9, sampleMs = SAMPLE_MS): PairedRatio =>
  pairedRatioAt(a, b, pairs, sampleMs);

const ratioText = (r: PairedRatio): string =>
  `${r.ratio.toFixed(2)} (${r.lo.toFixed(2)}-${r.hi.toFixed(2)} over 9 pairs)`;
const ms = (ns: number): string => (ns / 1e6).toFixed(3);

/** The benchmark's rope: default parameters (k 600 N/m, m 0.1 kg, l 0.25 m, c 0.5 N s/m), pinned, symplectic. */
function ropeModel(M: number): RopeModel {
  return ROPE_PHYSICS.compile({ dt: 0.01, params: { particles: M }, controls: 'forces' }) as RopeModel;
}

const TARGET: readonly [number, number] = [2, -1];
const EFFORT = 1e-4;

/**
 * phi = |p_tip(N) - target|^2 + lambda |u|^2 and its gradient by the adjoint, through the Model's
 * kernels: what the generic Problem does for this scenario (one simulateSweep, one adjointSweep).
 */
function makeKernelGradient(m: RopeModel, N: number) {
  const { nx, na } = m;
  const x = new Float64Array(nx * (N + 1));
  const l = new Float64Array(nx);
  const tip = m.bodies[m.defaultBody]!;
  return (u: Float64Array, grad: Float64Array): number => {
    m.initialState(x, 0, [0, 0], [0, 0]);
    m.simulateSweep(x, 0, N, u, 0, na);
    const o = nx * N;
    const ex = x[o + tip.x]! - TARGET[0],
      ey = x[o + tip.y]! - TARGET[1];
    let phi = ex * ex + ey * ey;
    l.fill(0);
    l[tip.x] = 2 * ex;
    l[tip.y] = 2 * ey;
    m.adjointSweep(l, 0, grad, 0, x, u, 0, na, 0, N);
    for (let j = 0; j < u.length; j++) {
      phi += EFFORT * u[j]! * u[j]!;
      grad[j]! += 2 * EFFORT * u[j]!;
    }
    return phi;
  };
}

/**
 * The same value and gradient written out by hand: a pinned, symplectic, damped chain, forward into a
 * flat trajectory, backward with the adjoint of every acceleration in a scratch array. The arithmetic
 * of rope.ts without the Model's method calls, fields and mode branches.
 */
function makePlainGradient(M: number, N: number) {
  const dt = 0.01,
    k = 600,
    rest = 0.25,
    c = 0.5,
    g = 9.8,
    invM = 1 / 0.1;
  const nx = 4 * M;
  const x = new Float64Array(nx * (N + 1));
  const l = new Float64Array(nx);
  const acc = new Float64Array(2 * M);
  const init = ropeModel(M);
  return (u: Float64Array, grad: Float64Array): number => {
    init.initialState(x, 0, [0, 0], [0, 0]);
    for (let i = 0; i < N; i++) {
      const xo = nx * i,
        ao = 2 * M * i;
      for (let j = 0; j < M; j++) {
        acc[2 * j] = u[ao + 2 * j]!;
        acc[2 * j + 1] = u[ao + 2 * j + 1]! - g;
      }
      for (let s = 0; s + 1 < M; s++) {
        const q = xo + 4 * s;
        const dx = x[q + 4]! - x[q]!,
          dy = x[q + 5]! - x[q + 1]!;
        const L = Math.sqrt(dx * dx + dy * dy);
        const nx_ = dx / L,
          ny_ = dy / L;
        const f =
          (k * (L - rest) + c * (nx_ * (x[q + 6]! - x[q + 2]!) + ny_ * (x[q + 7]! - x[q + 3]!))) * invM;
        acc[2 * s]! += f * nx_;
        acc[2 * s + 1]! += f * ny_;
        acc[2 * s + 2]! -= f * nx_;
        acc[2 * s + 3]! -= f * ny_;
      }
      const on = xo + nx;
      x[on] = x[xo]!;
      x[on + 1] = x[xo + 1]!;
      x[on + 2] = 0;
      x[on + 3] = 0;
      for (let j = 1; j < M; j++) {
        const q = 4 * j;
        const vx = x[xo + q + 2]! + dt * acc[2 * j]!,
          vy = x[xo + q + 3]! + dt * acc[2 * j + 1]!;
        x[on + q] = x[xo + q]! + dt * vx;
        x[on + q + 1] = x[xo + q + 1]! + dt * vy;
        x[on + q + 2] = vx;
        x[on + q + 3] = vy;
      }
    }
    const t = nx * N + 4 * (M - 1);
    const ex = x[t]! - TARGET[0],
      ey = x[t + 1]! - TARGET[1];
    let phi = ex * ex + ey * ey;
    l.fill(0);
    l[4 * (M - 1)] = 2 * ex;
    l[4 * (M - 1) + 1] = 2 * ey;
    for (let i = N - 1; i >= 0; i--) {
      const xo = nx * i,
        ao = 2 * M * i;
      l[2] = 0;
      l[3] = 0;
      acc[0] = 0;
      acc[1] = 0;
      for (let j = 1; j < M; j++) {
        const q = 4 * j;
        const tx = l[q + 2]! + dt * l[q]!,
          ty = l[q + 3]! + dt * l[q + 1]!;
        l[q + 2] = tx;
        l[q + 3] = ty;
        acc[2 * j] = dt * tx;
        acc[2 * j + 1] = dt * ty;
      }
      for (let j = 0; j < 2 * M; j++) grad[ao + j] = acc[j]!;
      for (let s = 0; s + 1 < M; s++) {
        const q = xo + 4 * s;
        const dx = x[q + 4]! - x[q]!,
          dy = x[q + 5]! - x[q + 1]!;
        const L = Math.sqrt(dx * dx + dy * dy);
        const nx_ = dx / L,
          ny_ = dy / L;
        const mx = (acc[2 * s]! - acc[2 * s + 2]!) * invM,
          my = (acc[2 * s + 1]! - acc[2 * s + 3]!) * invM;
        const nMu = nx_ * mx + ny_ * my;
        const pmx = mx - nMu * nx_,
          pmy = my - nMu * ny_;
        const along = 1 - rest / L;
        const wx = x[q + 6]! - x[q + 2]!,
          wy = x[q + 7]! - x[q + 3]!;
        const nW = nx_ * wx + ny_ * wy;
        const cl = c / L;
        const bx = k * (nMu * nx_ + along * pmx) + cl * (nMu * (wx - nW * nx_) + nW * pmx),
          by = k * (nMu * ny_ + along * pmy) + cl * (nMu * (wy - nW * ny_) + nW * pmy);
        const wbx = c * nMu * nx_,
          wby = c * nMu * ny_;
        const r = 4 * s;
        l[r + 6]! += wbx;
        l[r + 7]! += wby;
        l[r + 2]! -= wbx;
        l[r + 3]! -= wby;
        l[r + 4]! += bx;
        l[r + 5]! += by;
        l[r]! -= bx;
        l[r + 1]! -= by;
      }
    }
    for (let j = 0; j < u.length; j++) {
      phi += EFFORT * u[j]! * u[j]!;
      grad[j]! += 2 * EFFORT * u[j]!;
    }
    return phi;
  };
}

/** Forward sensitivities: one tangent pass per control (the only term is at step N). */
function makeForwardGradient(m: RopeModel, N: number) {
  const { nx, na } = m;
  const x = new Float64Array(nx * (N + 1));
  const dx = new Float64Array(nx);
  const da = new Float64Array(N * na);
  const tip = m.bodies[m.defaultBody]!;
  return (u: Float64Array, grad: Float64Array): number => {
    m.initialState(x, 0, [0, 0], [0, 0]);
    m.simulateSweep(x, 0, N, u, 0, na);
    const o = nx * N;
    const ex = x[o + tip.x]! - TARGET[0],
      ey = x[o + tip.y]! - TARGET[1];
    let phi = ex * ex + ey * ey;
    for (let j = 0; j < u.length; j++) {
      dx.fill(0);
      da[j] = 1;
      // Control j acts from step floor(j / na) on: the tangent is zero before.
      const from = Math.floor(j / na);
      m.tangentSweep(dx, 0, x, u, 0, na, from, N, da, 0);
      da[j] = 0;
      grad[j] = 2 * (ex * dx[tip.x]! + ey * dx[tip.y]!) + 2 * EFFORT * u[j]!;
      phi += EFFORT * u[j]! * u[j]!;
    }
    return phi;
  };
}

function controlsFor(M: number, N: number): Float64Array {
  // A small smooth push, so the rope moves (a rope at rest would make the springs' sums trivial).
  const u = new Float64Array(2 * M * N);
  for (let i = 0; i < N; i++)
    for (let j = 0; j < M; j++) u[2 * M * i + 2 * j] = 0.5 * Math.sin(0.01 * i + 0.1 * j);
  return u;
}

console.log(
  'Rope benchmark (issue 12): default rope, pinned, symplectic Euler, dt 0.01 s, per-step forces\n',
);

// 1. The adjoint against the plain loop at M = 32, N = 1,000.
{
  const M = 32,
    N = 1000;
  const u = controlsFor(M, N);
  const gK = new Float64Array(u.length);
  const gP = new Float64Array(u.length);
  const kernel = makeKernelGradient(ropeModel(M), N);
  const plain = makePlainGradient(M, N);
  const phiK = kernel(u, gK);
  const phiP = plain(u, gP);
  let diff = 0,
    size = 0;
  for (let j = 0; j < u.length; j++) {
    diff = Math.max(diff, Math.abs(gK[j]! - gP[j]!));
    size = Math.max(size, Math.abs(gK[j]!));
  }
  console.log(`1. value + gradient by the adjoint, M = ${M}, N = ${N} (${u.length} controls)`);
  console.log(
    `   same numbers: phi ${phiK.toPrecision(10)} vs ${phiP.toPrecision(10)}, max |grad diff| / max |grad| = ${(diff / size).toExponential(1)}`,
  );
  const r = pairedRatio(
    () => (sink += plain(u, gP)),
    () => (sink += kernel(u, gK)),
  );
  console.log(`   plain loop ${ms(r.nsA)} ms, rope kernels ${ms(r.nsB)} ms (goal <= 2 ms)`);
  console.log(`   kernels / plain = ${ratioText(r)} (goal <= 1.5)\n`);
}

// 2. Linearity in M·N.
{
  console.log('2. linearity in M·N (goal: M·N x10 costs <= x12)');
  const pairs: [number, number, number, number][] = [
    [32, 100, 32, 1000],
    [32, 1000, 32, 10000],
    [16, 1000, 128, 1250],
  ];
  for (const [m1, n1, m2, n2] of pairs) {
    const u1 = controlsFor(m1, n1),
      u2 = controlsFor(m2, n2);
    const g1 = new Float64Array(u1.length),
      g2 = new Float64Array(u2.length);
    const a = makeKernelGradient(ropeModel(m1), n1);
    const b = makeKernelGradient(ropeModel(m2), n2);
    const r = pairedRatio(
      () => (sink += a(u1, g1)),
      () => (sink += b(u2, g2)),
    );
    const factor = (m2 * n2) / (m1 * n1);
    console.log(
      `   M ${m1}, N ${n1} (${ms(r.nsA)} ms) -> M ${m2}, N ${n2} (${ms(r.nsB)} ms): M·N x${factor.toFixed(0)} costs x${ratioText(r)}`,
    );
  }
  console.log('');
}

// 3. Forward sensitivities: measured where they run, projected at M = 32, N = 1,000.
{
  const M = 8,
    N = 100;
  const m = ropeModel(M);
  const u = controlsFor(M, N);
  const gF = new Float64Array(u.length),
    gA = new Float64Array(u.length);
  const forward = makeForwardGradient(m, N);
  const adjoint = makeKernelGradient(m, N);
  forward(u, gF);
  adjoint(u, gA);
  let diff = 0,
    size = 0;
  for (let j = 0; j < u.length; j++) {
    diff = Math.max(diff, Math.abs(gF[j]! - gA[j]!));
    size = Math.max(size, Math.abs(gA[j]!));
  }
  const r = pairedRatio(
    () => (sink += adjoint(u, gA)),
    () => (sink += forward(u, gF)),
    5,
  );
  console.log(`3. forward sensitivities (one tangent pass per control)`);
  console.log(
    `   measured at M = ${M}, N = ${N} (${u.length} controls): forward ${ms(r.nsB)} ms, adjoint ${ms(r.nsA)} ms, forward / adjoint = ${ratioText(r)}; agree to ${(diff / size).toExponential(1)}`,
  );
  // One full tangent pass at M = 32, N = 1,000, times 64,000 controls (each pass costs on average half
  // of that, since control j starts at its own step; the projection counts the average).
  const M2 = 32,
    N2 = 1000;
  const m2 = ropeModel(M2);
  const x = new Float64Array(m2.nx * (N2 + 1));
  const u2 = controlsFor(M2, N2);
  m2.initialState(x, 0, [0, 0], [0, 0]);
  m2.simulateSweep(x, 0, N2, u2, 0, m2.na);
  const dx = new Float64Array(m2.nx);
  const da = new Float64Array(N2 * m2.na);
  da[0] = 1;
  const reps = calibrate(() => m2.tangentSweep(dx, 0, x, u2, 0, m2.na, 0, N2, da, 0), SAMPLE_MS);
  const samples: number[] = [];
  for (let s = 0; s < 7; s++)
    samples.push(sample(() => m2.tangentSweep(dx, 0, x, u2, 0, m2.na, 0, N2, da, 0), reps));
  const pass = median(samples);
  const projected = (pass / 2) * u2.length;
  const adjoint2 = makeKernelGradient(m2, N2);
  const gA2 = new Float64Array(u2.length);
  const repsA = calibrate(() => (sink += adjoint2(u2, gA2)), SAMPLE_MS);
  const adjointNs: number[] = [];
  for (let s = 0; s < 7; s++) adjointNs.push(sample(() => (sink += adjoint2(u2, gA2)), repsA));
  console.log(
    `   projected at M = ${M2}, N = ${N2} (${u2.length} controls): one tangent pass ${ms(pass)} ms; ${u2.length} passes of on average N/2 steps = ${(projected / 1e9).toFixed(1)} s per gradient, against the adjoint's ${ms(median(adjointNs))} ms (x${(projected / median(adjointNs)).toExponential(1)})`,
  );
}

if (sink === 42) console.log('');
