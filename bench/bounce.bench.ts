/**
 * Benchmark of the bouncing ball (`npm run bench`, issue 11): nanoseconds per timestep of one value +
 * gradient (simulate, then one adjoint sweep for the gradient by the initial velocity and every
 * per-step god force) through the System's kernels (src/core/systems/bounce.ts), beside a plain
 * hand-written loop doing the same arithmetic (time of impact on a floor: the step's parabola, its
 * downward root, the reflection, and the backward pass replaying each step). Goal: the kernels within
 * 1.5x of the plain loop. Also the naive mode and the full scene (walls, ledge, drag, friction) for
 * scale. Prints figures, asserts nothing.
 *
 * Ratios are measured interleaved (as bench/core.bench.ts): samples of the two sides alternate
 * (A B, B A, ...), each pair gives one ratio, and the median ratio is printed with the lowest and
 * highest pair, so a load that comes and goes on a shared machine hits both sides alike; and each
 * sample is this process's CPU time, not wall-clock time.
 */
import type { Model } from '../src/core/system.ts';
import { BOUNCE, MAX_CONTACTS } from '../src/core/systems/bounce.ts';

const SAMPLE_MS = 30;
const PAIRS = 9;
let sink = 0;

const median = (xs: number[]): number => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)]!;

/**
 * This process's CPU time in ms (user + system). Six sessions share two cores here: wall-clock
 * samples include the time the scheduler gave to others (spreads of 100x were seen), CPU time does not.
 */
function cpuMs(): number {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
}

function calibrate(fn: () => void): number {
  let reps = 1;
  for (;;) {
    const t0 = cpuMs();
    for (let r = 0; r < reps; r++) fn();
    const ms = cpuMs() - t0;
    if (ms >= SAMPLE_MS / 2) return Math.max(1, Math.round((reps * SAMPLE_MS) / ms));
    reps *= 2;
  }
}

function sample(fn: () => void, reps: number): number {
  const t0 = cpuMs();
  for (let r = 0; r < reps; r++) fn();
  return ((cpuMs() - t0) * 1e6) / reps;
}

/** time(b) / time(a) over interleaved pairs: median, spread, and each side's median ns per call. */
function pairedRatio(
  a: () => void,
  b: () => void,
): { ratio: number; lo: number; hi: number; nsA: number; nsB: number } {
  const repsA = calibrate(a),
    repsB = calibrate(b);
  const ratios: number[] = [],
    nsA: number[] = [],
    nsB: number[] = [];
  for (let k = 0; k < PAIRS; k++) {
    let ta: number, tb: number;
    if (k % 2 === 0) {
      ta = sample(a, repsA);
      tb = sample(b, repsB);
    } else {
      tb = sample(b, repsB);
      ta = sample(a, repsA);
    }
    nsA.push(ta);
    nsB.push(tb);
    ratios.push(tb / ta);
  }
  return {
    ratio: median(ratios),
    lo: Math.min(...ratios),
    hi: Math.max(...ratios),
    nsA: median(nsA),
    nsB: median(nsB),
  };
}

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
 * friction, no walls): per step A = a + [0, -g], u0 = v - ½ dt A, the floor's downward root on the
 * parabola, the reflection u_y <- -e u_y, the rest of the step; backwards each step is replayed into a
 * small tape and its adjoint taken (the statements of bounce.ts's adjoint, specialised to the floor).
 */
function makePlainRun(n: number): () => void {
  const x = new Float64Array(4 * (n + 1));
  const forces = forcesFor(n);
  const g = new Float64Array(2 + 2 * n);
  const tapeT = new Float64Array(MAX_CONTACTS);
  const tapeUy = new Float64Array(MAX_CONTACTS);
  let nc = 0,
    lastH = 0,
    lastUx = 0,
    lastUy = 0,
    rest = false;
  // One TOI step from x[o..] with force (ax, ay) into x[o + 4..] (when write), the contacts in the tape.
  const replay = (o: number, ax: number, ay: number, write: boolean): void => {
    const accY = ay - G;
    let qx = x[o]!,
      qy = x[o + 1]!;
    let ux = x[o + 2]! - 0.5 * DT * ax,
      uy = x[o + 3]! - 0.5 * DT * accY;
    let h = DT;
    nc = 0;
    rest = false;
    for (;;) {
      const f0 = qy - FLOOR;
      let t = -1;
      if (accY === 0) {
        if (uy < 0) {
          const r = -f0 / uy;
          if (r >= 0 && r < h) t = r;
        }
      } else {
        const disc = uy * uy - 2 * accY * f0;
        if (disc >= 0) {
          const q = -0.5 * (uy + (uy >= 0 ? Math.sqrt(disc) : -Math.sqrt(disc)));
          if (q === 0) {
            if (f0 === 0 && accY < 0) rest = true;
          } else {
            const r1 = (2 * q) / accY,
              r2 = f0 / q;
            const lo = r1 < r2 ? r1 : r2,
              hi = r1 < r2 ? r2 : r1;
            if (lo >= 0 && lo < h && uy + accY * lo < 0) t = lo;
            else if (hi >= 0 && hi < h && uy + accY * hi < 0) t = hi;
          }
        }
      }
      if (rest || t < 0) break;
      if (nc === MAX_CONTACTS) {
        rest = true;
        break;
      }
      qx += ux * t + 0.5 * ax * t * t;
      qy = FLOOR;
      ux += ax * t;
      uy += accY * t;
      tapeT[nc] = t;
      tapeUy[nc] = uy;
      uy = -E * uy;
      h -= t;
      nc++;
    }
    lastH = h;
    lastUx = ux;
    lastUy = uy;
    if (!write) return;
    x[o + 4] = qx + ux * h + 0.5 * ax * h * h;
    x[o + 5] = rest ? qy : qy + uy * h + 0.5 * accY * h * h;
    x[o + 6] = ux + ax * h + 0.5 * DT * ax;
    x[o + 7] = (rest ? 0 : uy + accY * h) + 0.5 * DT * accY;
  };
  return () => {
    x.set(START);
    for (let i = 0; i < n; i++) replay(4 * i, forces[2 * i]!, forces[2 * i + 1]!, true);
    const rx = x[4 * n]! - TARGET[0],
      ry = x[4 * n + 1]! - TARGET[1];
    const lqx = 2 * rx; // the x position's adjoint is constant: no floor contact moves x's adjoint
    let lqy = 2 * ry,
      lvx = 0,
      lvy = 0;
    for (let i = n - 1; i >= 0; i--) {
      const ax = forces[2 * i]!,
        accY = forces[2 * i + 1]! - G;
      replay(4 * i, ax, forces[2 * i + 1]!, false);
      let lux = lvx,
        luy = lvy;
      let lAx = 0.5 * DT * lvx,
        lAy = 0.5 * DT * lvy;
      let lh = 0;
      const h = lastH,
        half = 0.5 * h * h;
      lAx += half * lqx + h * lux;
      lh += (lastUx + ax * h) * lqx + ax * lux;
      lux += h * lqx;
      if (!rest) {
        lAy += half * lqy + h * luy;
        lh += (lastUy + accY * h) * lqy + accY * luy;
        luy += h * lqy;
      } else {
        luy = 0;
      }
      for (let k = nc - 1; k >= 0; k--) {
        const t = tapeT[k]!,
          ucy = tapeUy[k]!,
          halfT = 0.5 * t * t;
        const ucx = lastUx; // no friction: u_x is not changed by a floor contact
        const lcy = -E * luy,
          lcx = lux;
        lqy = 0;
        const lt = ucx * lqx + ax * lcx + accY * lcy - lh;
        lAx += halfT * lqx + t * lcx;
        lAy += t * lcy;
        lux = t * lqx + lcx;
        luy = lcy;
        const c = -lt / ucy;
        lqy += c;
        luy += t * c;
        lAy += halfT * c;
      }
      lAx -= 0.5 * DT * lux;
      lAy -= 0.5 * DT * luy;
      g[2 + 2 * i] = lAx;
      g[3 + 2 * i] = lAy;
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
