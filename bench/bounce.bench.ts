/**
 * Benchmark of the bouncing ball (`npm run bench`, issue 11): nanoseconds per timestep of one value +
 * gradient (simulate, then one adjoint sweep for the gradient by the initial velocity and every
 * per-step god force) through the System's kernels (src/core/systems/bounce.ts), beside a plain
 * hand-written loop doing the same arithmetic (time of impact on a floor: the step's straight stretch,
 * the impact time, the reflection, and the backward pass replaying each step). Goal: the kernels within
 * 1.5x of the plain loop. Also the naive mode and the full scene (walls, ledge, drag, friction) for
 * scale. Prints figures, asserts nothing.
 *
 * Ratios are measured interleaved (as bench/core.bench.ts): samples of the two sides alternate
 * (A B, B A, ...), each pair gives one ratio, and the median ratio is printed with the lowest and
 * highest pair, so a load that comes and goes on a shared machine hits both sides alike; and each
 * sample is this process's CPU time, not wall-clock time.
 */
import type { Model } from '../src/core/system.ts';
import type { PairedRatio } from './pairedTiming.ts';
import { pairedRatio as pairedRatioAt } from './pairedTiming.ts';
import { BOUNCE, MAX_CONTACTS } from '../src/core/systems/bounce.ts';

const SAMPLE_MS = 30;
const PAIRS = 9;
let sink = 0;

/** time(b) / time(a) over interleaved pairs (bench/pairedTiming.ts). */
const pairedRatio = (a: () => void, b: () => void): PairedRatio => pairedRatioAt(a, b, PAIRS, SAMPLE_MS);

/** The scene: a ball thrown over a floor for 8 s in N steps, bouncing about once a second. */
let DT = 0.01;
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

/** Value + gradient through the model's sweeps: φ = |p_N - p̂|², gradient into g (2 + 2N). */
function makeKernelRun(m: Model, n: number): () => void {
  const x = new Float64Array(4 * (n + 1));
  const forces = forcesFor(n);
  const l = new Float64Array(4);
  const g = new Float64Array(2 + 2 * n);
  return () => {
    x.set(START);
    m.simulateSweep(x, 0, n, forces, 0, 2);
    const rx = x[4 * n]! - TARGET[0],
      ry = x[4 * n + 1]! - TARGET[1];
    l[0] = 2 * rx;
    l[1] = 2 * ry;
    l[2] = 0;
    l[3] = 0;
    m.adjointSweep(l, 0, g, 2, x, forces, 0, 2, 0, n);
    g[0] = l[2]!;
    g[1] = l[3]!;
    sink += rx * rx + ry * ry + g[0] + g[n]!;
  };
}

/**
 * The same value + gradient written out by hand for a floor with time of impact (no drag, no
 * friction, no walls): per step the straight stretch p + t v to the floor, the impact time
 * t = (floor - y) / v_y, the reflection v_y <- -e v_y of the velocity at impact, the rest of the step;
 * backwards each step is replayed into a small tape and its adjoint taken (the statements of
 * bounce.ts's adjoint, specialised to the floor). A step that cannot reach the floor is a plain Euler
 * step both ways, as in the kernels' sweeps.
 */
function makePlainRun(n: number): () => void {
  const x = new Float64Array(4 * (n + 1));
  const forces = forcesFor(n);
  const g = new Float64Array(2 + 2 * n);
  const tapeT = new Float64Array(MAX_CONTACTS);
  const tapeVx = new Float64Array(MAX_CONTACTS);
  const tapeVy = new Float64Array(MAX_CONTACTS);
  const tapeJ = new Float64Array(MAX_CONTACTS);
  let nc = 0,
    lastH = 0,
    lastVx = 0,
    lastVy = 0;
  // One TOI step from x[o..] with force (ax, ay) into x[o + 4..] (when write), the contacts in the tape.
  const replay = (o: number, ax: number, ay: number, write: boolean): void => {
    const accY = ay - G;
    let qx = x[o]!,
      qy = x[o + 1]!,
      vx = x[o + 2]!,
      vy = x[o + 3]!;
    let h = DT;
    nc = 0;
    while (nc < MAX_CONTACTS) {
      const f0 = qy - FLOOR;
      if (vy >= 0 || f0 < 0) break;
      const t = -f0 / vy;
      if (t >= h) break;
      tapeT[nc] = t;
      tapeVx[nc] = vx;
      tapeVy[nc] = vy;
      qx += t * vx;
      qy = FLOOR;
      vx += t * ax;
      vy += t * accY;
      const j = vy < 0 ? -E : 1; // reflect, or it only touched
      tapeJ[nc] = j;
      vy *= j;
      h -= t;
      nc++;
    }
    lastH = h;
    lastVx = vx;
    lastVy = vy;
    if (!write) return;
    x[o + 4] = qx + h * vx;
    x[o + 5] = qy + h * vy;
    x[o + 6] = vx + h * ax;
    x[o + 7] = vy + h * accY;
  };
  /** Whether the step from x[o..] reaches the floor (the same test as replay's first stretch). */
  const reaches = (o: number): boolean => {
    const f0 = x[o + 1]! - FLOOR,
      vy = x[o + 3]!;
    return vy < 0 && f0 >= 0 && -f0 / vy < DT;
  };
  return () => {
    x.set(START);
    for (let i = 0; i < n; i++) {
      const o = 4 * i;
      if (reaches(o)) replay(o, forces[2 * i]!, forces[2 * i + 1]!, true);
      else {
        x[o + 4] = x[o]! + DT * x[o + 2]!;
        x[o + 5] = x[o + 1]! + DT * x[o + 3]!;
        x[o + 6] = x[o + 2]! + DT * forces[2 * i]!;
        x[o + 7] = x[o + 3]! + DT * (forces[2 * i + 1]! - G);
      }
    }
    const rx = x[4 * n]! - TARGET[0],
      ry = x[4 * n + 1]! - TARGET[1];
    const lqx = 2 * rx; // the x position's adjoint is constant: a floor contact never zeroes it
    let lqy = 2 * ry,
      lvx = 0,
      lvy = 0;
    for (let i = n - 1; i >= 0; i--) {
      const ax = forces[2 * i]!,
        accY = forces[2 * i + 1]! - G;
      if (!reaches(4 * i)) {
        // No impact: the Euler step's adjoint (no drag).
        g[2 + 2 * i] = DT * lvx;
        g[3 + 2 * i] = DT * lvy;
        lvx += DT * lqx;
        lvy += DT * lqy;
        continue;
      }
      replay(4 * i, ax, forces[2 * i + 1]!, false);
      const h = lastH;
      const lh = lastVx * lqx + lastVy * lqy + ax * lvx + accY * lvy;
      let lax = h * lvx,
        lay = h * lvy;
      let lux = lvx + h * lqx,
        luy = lvy + h * lqy;
      for (let k = nc - 1; k >= 0; k--) {
        const t = tapeT[k]!,
          vx = tapeVx[k]!,
          vy = tapeVy[k]!;
        const lcy = tapeJ[k]! * luy,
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
      g[2 + 2 * i] = lax;
      g[3 + 2 * i] = lay;
      lvx = lux;
      lvy = luy;
    }
    g[0] = lvx;
    g[1] = lvy;
    sink += rx * rx + ry * ry + g[0] + g[n]!;
  };
}

/** The plain loop computes what the kernels compute (checked before timing). */
function agree(n: number): number {
  const m = BOUNCE.compile({ dt: DT, controls: 'both', params: { restitution: E } });
  const x = new Float64Array(4 * (n + 1));
  x.set(START);
  m.simulateSweep(x, 0, n, forcesFor(n), 0, 2);
  return m.contacts!(x, forcesFor(n), 0, 2, n).length;
}

function main(): void {
  console.log('Bouncing ball (issue 11): ns per timestep of value + gradient (simulate + adjoint)');
  console.log(`  ${PAIRS} interleaved pairs of ${SAMPLE_MS} ms samples; goal: kernels / plain loop <= 1.5`);
  for (const n of [1000, 10000]) {
    DT = 8 / n;
    const floorOnly = BOUNCE.compile({ dt: DT, controls: 'both', params: { restitution: E } });
    const kernels = makeKernelRun(floorOnly, n);
    const plain = makePlainRun(n);
    // Same numbers on both sides before they are timed.
    const check = (): [number, number] => {
      const before = sink;
      kernels();
      const a = sink - before;
      plain();
      return [a, sink - before - a];
    };
    const [ka, pa] = check();
    if (Math.abs(ka - pa) > 1e-9 * Math.abs(ka)) throw new Error(`plain loop disagrees: ${ka} vs ${pa}`);
    const r = pairedRatio(plain, kernels);
    console.log(
      `  N = ${n} (${agree(n)} bounces), TOI, floor: kernels ${(r.nsB / n).toFixed(1)} ns/step, plain ${(r.nsA / n).toFixed(1)} ns/step, ratio ${r.ratio.toFixed(2)} (${r.lo.toFixed(2)}-${r.hi.toFixed(2)} over ${PAIRS} pairs)`,
    );
  }
  const n = 10000;
  DT = 8 / n;
  const naive = makeKernelRun(
    BOUNCE.compile({ dt: DT, controls: 'both', params: { restitution: E, contact: 'naive' } }),
    n,
  );
  const full = makeKernelRun(
    BOUNCE.compile({
      dt: DT,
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
  const nr = pairedRatio(naive, full);
  console.log(
    `  N = ${n}: naive mode ${(nr.nsA / n).toFixed(1)} ns/step; TOI with walls, ledge, drag and friction ${(nr.nsB / n).toFixed(1)} ns/step`,
  );
  if (sink === 42) console.log('');
}

main();
