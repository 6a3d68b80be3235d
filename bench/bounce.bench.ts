/**
 * Benchmark of the bouncing ball (`npm run bench`, issue 11): nanoseconds per timestep of one value +
 * gradient (simulate, then one adjoint sweep for the gradient by the initial velocity and every
 * per-step god force) through the System's kernels (src/core/systems/bounce/bounce.ts), beside a plain
 * hand-written loop doing the same arithmetic (time of impact on a floor: the step's straight stretch,
 * the impact time, the reflection, and the backward pass replaying each step). Goal: the kernels within
 * 1.5x of the plain loop. Also the naive mode and the full scene (walls, ledge, drag, friction) for
 * scale. Prints figures, asserts nothing.
 *
 * Ratios are measured interleaved (as bench/core.bench.ts): samples of the two sides alternate
 * (A B, B A, ...), each pair gives one ratio, and the median ratio is printed with the lowest and
 * highest pair, so a load that comes and goes on a shared machine hits both sides alike; and each
 * sample is this process's CPU time, not wall-clock time.
 *
 * Both sides are timed the same way, so that neither can be compiled for one set of arrays: each is
 * a top-level function that gets every array and number as an argument (kernelValueAndGradient,
 * plainValueAndGradient), called by a small closure per N, and both give the same gradient bit for
 * bit before they are timed. An earlier plain loop was a closure over its arrays and the scene's
 * numbers; V8 compiles the first closure made from a function (while it is the only one) with its
 * captured context as constants, so whichever N was timed first got a plain loop that knew its
 * arrays, and every later N a slower one that read them (and its bookkeeping) through the context:
 * in the order 1,000 then 10,000 it took 8.1-8.3 ns/step at N = 1,000 and 17.0-18.5 at 10,000 (ratios
 * 1.59-1.70 and 0.68-0.74: "meets the goal at 10,000" was that), at N = 1,000 timed twice 8.3 then
 * 17.4, and in the order 10,000 then 1,000 the other way round (11.6 then 24.7). The kernels are
 * methods of a class, reading their arrays from arguments, and did not change with the order
 * (12.4-14.0 ns/step). Written with arguments (and, like the kernels' sweeps, the state carried in
 * locals from step to step), the plain loop takes 8.9-10.6 ns/step at either N in either order
 * (BENCH_BOUNCE_N=10000,1000 times them in another order, to check this).
 */
import type { Model } from '../src/core/system.ts';
import type { PairedRatio } from './pairedTiming.ts';
import { pairedRatio as pairedRatioAt } from './pairedTiming.ts';
import { BOUNCE, MAX_CONTACTS } from '../src/core/systems/bounce/bounce.ts';
import { BOUNCE_PHYSICS } from '../src/core/systems/bounce/model.ts';
import { Problem } from '../src/core/problem.ts';
import type { Scenario } from '../src/core/scenario.ts';
import { defaultParams } from '../src/core/params.ts';
import { loadSystems } from '../src/core/systems/index.ts';

// The bouncing ball's description is a chunk of its own: registered before Problem reads the registry.
await loadSystems();

const SAMPLE_MS = 30;
const PAIRS = 9;
let sink = 0;

/** time(b) / time(a) over interleaved pairs (bench/pairedTiming.ts). */
const pairedRatio = (a: () => void, b: () => void): PairedRatio => pairedRatioAt(a, b, PAIRS, SAMPLE_MS);

/** The scene: a ball thrown over a floor for 8 s in N steps, bouncing about once a second. */
const G = 9.8,
  E = 0.95,
  FLOOR = 0;
const START = [0, 2, 3, 4] as const;
const TARGET = [10, 1] as const;

/** Forces of a gentle, fixed pattern (so every step has a different input). */
function forcesFor(n: number): Float64Array {
  const f = new Float64Array(2 * n);
  for (let i = 0; i < n; i++) {
    f[2 * i] = 0.3 * Math.sin((10 * i) / n);
    f[2 * i + 1] = 0.3 * Math.cos((13 * i) / n);
  }
  return f;
}

/**
 * Value + gradient through the model's sweeps: simulate into x, φ = |p_N - p̂|², its gradient into
 * grad (2 + 2N) by one adjoint sweep; returns φ + grad[0] + grad[n] (what the bench keeps).
 */
function kernelValueAndGradient(
  m: Model,
  x: Float64Array,
  forces: Float64Array,
  l: Float64Array,
  grad: Float64Array,
  n: number,
  targetX: number,
  targetY: number,
): number {
  x.set(START);
  m.simulateSweep(x, 0, n, forces, 0, 2);
  const rx = x[4 * n]! - targetX,
    ry = x[4 * n + 1]! - targetY;
  l[0] = 2 * rx;
  l[1] = 2 * ry;
  l[2] = 0;
  l[3] = 0;
  m.adjointSweep(l, 0, grad, 2, x, forces, 0, 2, 0, n);
  grad[0] = l[2]!;
  grad[1] = l[3]!;
  return rx * rx + ry * ry + grad[0] + grad[n]!;
}

/**
 * Scratch of the plain loop: contact k's (t, vx, vy, j) at [4k .. 4k + 3] (j = -e, or 1 when it only
 * touched), then the last stretch's (h, vx, vy) and the contact count at [4 MAX_CONTACTS ..].
 */
const PLAIN_TAPE = 4 * MAX_CONTACTS + 4;

/**
 * One TOI step of the plain loop from x[o..] with force (ax, ay) (the statements of bounce.ts's
 * replay, specialised to the floor): the contacts and the last stretch into `tape`, and x_{i+1} into
 * x[o + 4..] when `write`.
 */
function plainReplay(
  x: Float64Array,
  o: number,
  ax: number,
  ay: number,
  tape: Float64Array,
  write: boolean,
  dt: number,
  g: number,
  e: number,
  floor: number,
): void {
  const accY = ay - g;
  let qx = x[o]!,
    qy = x[o + 1]!,
    vx = x[o + 2]!,
    vy = x[o + 3]!;
  let h = dt,
    nc = 0;
  while (nc < MAX_CONTACTS) {
    const f0 = qy - floor;
    if (vy >= 0 || f0 < 0) break;
    const t = -f0 / vy;
    if (t >= h) break;
    const r = 4 * nc;
    tape[r] = t;
    tape[r + 1] = vx;
    tape[r + 2] = vy;
    qx += t * vx;
    qy = floor;
    vx += t * ax;
    vy += t * accY;
    const j = vy < 0 ? -e : 1; // reflect, or it only touched
    tape[r + 3] = j;
    vy *= j;
    h -= t;
    nc++;
  }
  const last = 4 * MAX_CONTACTS;
  tape[last] = h;
  tape[last + 1] = vx;
  tape[last + 2] = vy;
  tape[last + 3] = nc;
  if (!write) return;
  x[o + 4] = qx + h * vx;
  x[o + 5] = qy + h * vy;
  x[o + 6] = vx + h * ax;
  x[o + 7] = vy + h * accY;
}

/**
 * Value + gradient written out by hand: simulate into x, φ = |p_N - p̂|², its gradient by the initial
 * velocity into grad[0..1] and by each step's force into grad[2 + 2i ..]; returns φ + grad[0] +
 * grad[n] (what the bench keeps). Every array and number comes in as an argument (see the file's
 * head comment).
 */
function plainValueAndGradient(
  x: Float64Array,
  forces: Float64Array,
  grad: Float64Array,
  tape: Float64Array,
  n: number,
  dt: number,
  g: number,
  e: number,
  floor: number,
  targetX: number,
  targetY: number,
): number {
  const last = 4 * MAX_CONTACTS;
  x.set(START);
  let px = x[0]!,
    py = x[1]!,
    vx = x[2]!,
    vy = x[3]!;
  for (let i = 0; i < n; i++) {
    const o = 4 * i;
    const f0 = py - floor;
    // Whether the step reaches the floor (replay's first test); if not, a plain Euler step.
    if (vy < 0 && f0 >= 0 && -f0 / vy < dt) {
      plainReplay(x, o, forces[2 * i]!, forces[2 * i + 1]!, tape, true, dt, g, e, floor);
      px = x[o + 4]!;
      py = x[o + 5]!;
      vx = x[o + 6]!;
      vy = x[o + 7]!;
    } else {
      px = px + dt * vx;
      py = py + dt * vy;
      vx = vx + dt * forces[2 * i]!;
      vy = vy + dt * (forces[2 * i + 1]! - g);
      x[o + 4] = px;
      x[o + 5] = py;
      x[o + 6] = vx;
      x[o + 7] = vy;
    }
  }
  const rx = x[4 * n]! - targetX,
    ry = x[4 * n + 1]! - targetY;
  const lqx = 2 * rx; // the x position's adjoint is constant: a floor contact never zeroes it
  let lqy = 2 * ry,
    lvx = 0,
    lvy = 0;
  for (let i = n - 1; i >= 0; i--) {
    const o = 4 * i;
    const f0 = x[o + 1]! - floor,
      vy0 = x[o + 3]!;
    if (!(vy0 < 0 && f0 >= 0 && -f0 / vy0 < dt)) {
      // No impact: the Euler step's adjoint (no drag).
      grad[2 + 2 * i] = dt * lvx;
      grad[3 + 2 * i] = dt * lvy;
      lvx += dt * lqx;
      lvy += dt * lqy;
      continue;
    }
    const ax = forces[2 * i]!,
      accY = forces[2 * i + 1]! - g;
    plainReplay(x, o, ax, forces[2 * i + 1]!, tape, false, dt, g, e, floor);
    const h = tape[last]!;
    const lh = tape[last + 1]! * lqx + tape[last + 2]! * lqy + ax * lvx + accY * lvy;
    let lax = h * lvx,
      lay = h * lvy;
    let lux = lvx + h * lqx,
      luy = lvy + h * lqy;
    for (let k = tape[last + 3]! - 1; k >= 0; k--) {
      const r = 4 * k;
      const t = tape[r]!,
        vx = tape[r + 1]!,
        vy = tape[r + 2]!;
      const lcy = tape[r + 3]! * luy,
        lcx = lux;
      lqy = 0;
      const lt = vx * lqx + ax * lcx + accY * lcy - lh;
      lax += t * lcx;
      lay += t * lcy;
      lux = t * lqx + lcx;
      const c = -lt / vy;
      lqy += c;
      luy = lcy + t * c;
    }
    grad[2 + 2 * i] = lax;
    grad[3 + 2 * i] = lay;
    lvx = lux;
    lvy = luy;
  }
  grad[0] = lvx;
  grad[1] = lvy;
  return rx * rx + ry * ry + grad[0] + grad[n]!;
}

/** The first index where a and b differ (Object.is: signed zeros and NaN count), or -1. */
function firstDifference(a: Float64Array, b: Float64Array): number {
  if (a.length !== b.length) return 0;
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return i;
  return -1;
}

/** Bounces in the trajectory of the bench's scene at N steps (for the printout). */
function bounces(n: number): number {
  const m = BOUNCE_PHYSICS.compile({ dt: 8 / n, controls: 'both', params: { restitution: E } });
  const x = new Float64Array(4 * (n + 1));
  x.set(START);
  m.simulateSweep(x, 0, n, forcesFor(n), 0, 2);
  return m.contacts!(x, forcesFor(n), 0, 2, n).length;
}

/** The timed call of the kernels' value + gradient for model m at N = n (its own arrays). */
function kernelRun(m: Model, n: number): { run: () => void; grad: Float64Array } {
  const x = new Float64Array(4 * (n + 1));
  const forces = forcesFor(n);
  const l = new Float64Array(4);
  const grad = new Float64Array(2 + 2 * n);
  const run = (): void => {
    sink += kernelValueAndGradient(m, x, forces, l, grad, n, TARGET[0], TARGET[1]);
  };
  return { run, grad };
}

/** The timed call of the plain loop at N = n (its own arrays, the same scene). */
function plainRun(n: number): { run: () => void; grad: Float64Array } {
  const x = new Float64Array(4 * (n + 1));
  const forces = forcesFor(n);
  const grad = new Float64Array(2 + 2 * n);
  const tape = new Float64Array(PLAIN_TAPE);
  const dt = 8 / n;
  const run = (): void => {
    sink += plainValueAndGradient(x, forces, grad, tape, n, dt, G, E, FLOOR, TARGET[0], TARGET[1]);
  };
  return { run, grad };
}

/**
 * The bench's scene as a scenario, for Problem.valueAndGradient (the path the app's worker and the CLI
 * take): the start's velocity and every step's force free, one keyframe at step N, no effort term,
 * the adjoint gradient. Its φ and gradient are the kernels' (checked bit for bit).
 */
function sceneScenario(n: number): Scenario {
  return {
    name: 'bounce bench',
    system: 'bounce',
    steps: n,
    dt: 8 / n,
    params: { ...defaultParams(BOUNCE), restitution: E },
    start: { position: [START[0], START[1]], velocity: [START[2], START[3]] },
    controls: 'both',
    effort: 0,
    keyframes: [{ step: n, position: [TARGET[0], TARGET[1]], velocity: null, weight: 1 }],
    optimizer: { method: 'gd', stepSize: 0.01, momentum: 0, maxIterations: 1 },
    gradient: 'adjoint',
  };
}

/** The timed call of Problem.valueAndGradient at the scene's controls (u = [v_0, a_0, ..., a_{N-1}]). */
function problemRun(n: number): { run: () => void; grad: Float64Array } {
  const p = new Problem(sceneScenario(n));
  const u = new Float64Array(p.nu);
  u[0] = START[2];
  u[1] = START[3];
  u.set(forcesFor(n), 2);
  const grad = new Float64Array(p.nu);
  const run = (): void => {
    sink += p.valueAndGradient(u, grad) + grad[0]! + grad[n]!;
  };
  return { run, grad };
}

/** The step counts timed, in this order (BENCH_BOUNCE_N=10000,1000 reverses it, to check the order does not matter). */
const STEP_COUNTS = (process.env.BENCH_BOUNCE_N ?? '1000,10000').split(',').map(Number);

function main(): void {
  console.log('Bouncing ball (issue 11): ns per timestep of value + gradient (simulate + adjoint)');
  console.log(`  ${PAIRS} interleaved pairs of ${SAMPLE_MS} ms samples; goal: kernels / plain loop <= 1.5`);
  for (const n of STEP_COUNTS) {
    const floorOnly = BOUNCE_PHYSICS.compile({ dt: 8 / n, controls: 'both', params: { restitution: E } });
    const kernels = kernelRun(floorOnly, n);
    const plain = plainRun(n);
    // The same numbers on both sides, bit for bit, before they are timed.
    kernels.run();
    plain.run();
    const j = firstDifference(plain.grad, kernels.grad);
    if (j >= 0)
      throw new Error(`plain loop disagrees at gradient entry ${j}: ${plain.grad[j]} vs ${kernels.grad[j]}`);
    const problem = problemRun(n);
    problem.run();
    const pj = firstDifference(problem.grad, kernels.grad);
    if (pj >= 0)
      throw new Error(
        `Problem disagrees at gradient entry ${pj}: ${problem.grad[pj]} vs ${kernels.grad[pj]}`,
      );
    const r = pairedRatio(plain.run, kernels.run);
    const rp = pairedRatio(plain.run, problem.run);
    console.log(
      `  N = ${n} (${bounces(n)} bounces), TOI, floor: kernels ${(r.nsB / n).toFixed(1)} ns/step, plain ${(r.nsA / n).toFixed(1)} ns/step, ratio ${r.ratio.toFixed(2)} (${r.lo.toFixed(2)}-${r.hi.toFixed(2)} over ${PAIRS} pairs)`,
    );
    console.log(
      `    through Problem.valueAndGradient: ${(rp.nsB / n).toFixed(1)} ns/step, ratio ${rp.ratio.toFixed(2)} (${rp.lo.toFixed(2)}-${rp.hi.toFixed(2)})`,
    );
  }
  const n = 10000;
  const dt = 8 / n;
  const naive = kernelRun(
    BOUNCE_PHYSICS.compile({ dt, controls: 'both', params: { restitution: E, contact: 'naive' } }),
    n,
  );
  const full = kernelRun(
    BOUNCE_PHYSICS.compile({
      dt,
      controls: 'both',
      params: {
        restitution: E,
        friction: 0.2,
        drag: 0.05,
        wind: [1, 0],
        walls: 'both',
        leftWall: -2,
        rightWall: 12,
        ledge: 'on',
        ledgeHeight: 1,
        ledgeLeft: 4,
        ledgeWidth: 3,
      },
    }),
    n,
  );
  const nr = pairedRatio(naive.run, full.run);
  console.log(
    `  N = ${n}: naive mode ${(nr.nsA / n).toFixed(1)} ns/step; TOI with walls, ledge, drag and friction ${(nr.nsB / n).toFixed(1)} ns/step`,
  );
  if (sink === 42) console.log('');
}

main();
