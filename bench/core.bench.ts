/**
 * Benchmark of the numeric core (`npm run bench`). Prints figures, asserts nothing.
 *
 * 1. Issue 2, raised by issue 9 §5: the lecture example, gradient-descent iterations per second
 *    (simulate + forward sensitivities + gradient + update) through the project's optimizer step
 *    (GradientDescent with stop criteria that never fire), beside a plain hand-written loop over
 *    Float64Arrays doing the same arithmetic. Goal: the project at least 0.7 of the plain loop's rate.
 *    The project does a little more per iteration than the loop, on purpose, and the figure includes
 *    it: the stop checks (|grad| with its square root, the finiteness of phi, the gradient and u, the
 *    divergence and convergence thresholds), the history the app reads (u_{k-1} and its gradient, the
 *    best iterate when phi rises) and the keyframe weight w. The plain loop is left as it was
 *    (issue 2's baseline), so the figure stays comparable with earlier runs.
 * 2. Issue 4: nanoseconds per timestep of one value+gradient for N = 10 .. 1e5, by forward
 *    sensitivities, the adjoint and central finite differences, without and with drag, beside a plain
 *    hand-written adjoint loop; also the adjoint with per-step forces ('both' controls). Goals: the
 *    adjoint within 1.5x of the plain loop from N = 1000 up, and linear (t(1e5) <= 12 t(1e4)).
 *
 * 3. Issue 7: what the lesson panel adds to a frame, in ns per timestep: the predicted arc (one
 *    simulation + one tangent pass, ArcPrediction.predict) and the lesson's numbers (lessonNumbers: a
 *    simulation + two sensitivity sweeps), beside one adjoint value + gradient, with drag and per-step
 *    forces. The worker recomputes them while playing only after 20 times their cost (lessonFrame.ts).
 *
 * 4. Issue 11: the point mass through the System seam against today's kernels: the sweeps
 *    (simulateSweep, tangentSweep, adjointSweep) of the Model the registry compiles, called through
 *    the `Model` interface, against a frozen copy of the kernels as they were before the seam
 *    (bench/legacy/pointMassV1.ts), and one adjoint value + gradient of today's Problem against a
 *    frozen copy of the old driver (bench/legacy/adjointV1.ts). Goal: within 5 % (ratio <= 1.05).
 *
 * Every figure is the median of several timed samples after a warm-up; a sample repeats the call
 * until it lasts SAMPLE_MS of this process's CPU time (not wall time: see clockMs in bench/pairedTiming.ts), and the load
 * average is printed at the start. Every ratio is measured interleaved (issue 9 §5): samples of the two sides
 * alternate (A B, B A, A B, ...), each pair gives one ratio, and the median of those ratios is printed
 * with their spread (lowest and highest pair), so a load that comes and goes on a shared machine hits
 * both sides of a pair alike instead of one figure only. The whole run takes about 30-40 s.
 */
import { loadavg } from 'node:os';
import type { PairedRatio } from './pairedTiming.ts';
import { median, pairedRatio as pairedRatioAt, timePerCall as timePerCallAt } from './pairedTiming.ts';
import type { ConcreteGradientMethod, Scenario } from '../src/core/index.ts';
import type { Model } from '../src/core/index.ts';
import { POINT_MASS_PHYSICS } from '../src/core/index.ts';
import { PointMass2D as LegacyPointMass } from './legacy/pointMassV1.ts';
import { legacyAdjointGradient, legacyProblem } from './legacy/adjointV1.ts';
import {
  ArcPrediction,
  GradientDescent,
  Problem,
  lectureScenario,
  lessonNumbers,
  numberParam,
  pairParam,
} from '../src/core/index.ts';

/** Length of one timed sample in ms: long enough that timer resolution and GC noise average out. */
const SAMPLE_MS = 30;

/** Results are folded into this so the JIT cannot drop the work. */
let sink = 0;

/** Timed samples of a figure that is no ratio (the median is printed). */
const SAMPLES = 7;

const timePerCall = (fn: () => void, samples = SAMPLES, sampleMs = SAMPLE_MS): number =>
  timePerCallAt(fn, sampleMs, samples);
const pairedRatio = (a: () => void, b: () => void, pairs = 9, sampleMs = SAMPLE_MS): PairedRatio =>
  pairedRatioAt(a, b, pairs, sampleMs);

/** "0.78 (0.71-0.83 over 9 pairs)". */
const ratioText = (r: { ratio: number; lo: number; hi: number }, pairs = 9): string =>
  `${r.ratio.toFixed(2)} (${r.lo.toFixed(2)}-${r.hi.toFixed(2)} over ${pairs} pairs)`;

const fmt = (v: number, digits = 3): string =>
  v >= 100 ? v.toFixed(0) : v >= 10 ? v.toFixed(1) : v.toPrecision(digits);

// ---------------------------------------------------------------------------------------------------
// 1. Gradient-descent iterations per second on the lecture example
// ---------------------------------------------------------------------------------------------------

/**
 * The lecture's GD, written out by hand over Float64Arrays: simulate N Euler steps into x, propagate
 * the two sensitivity columns (rolling, as the core does), take the gradient 2 (p_N - p̂) . dp_N/du
 * and update u <- u - eta grad. Same arithmetic as the core's forwardGradient + GradientDescent.
 */
function makePlainLectureGd(s: Scenario): (iterations: number) => void {
  const n = s.steps;
  const dt = s.dt;
  const g = numberParam(s.params, 'gravity');
  const tx = s.keyframes[0]!.position[0];
  const ty = s.keyframes[0]!.position[1];
  const eta = s.optimizer.stepSize;
  const x = new Float64Array(4 * (n + 1));
  const sens = new Float64Array(8); // two columns [dpx, dpy, dvx, dvy]
  const grad = new Float64Array(2);
  const u = Float64Array.from(s.start.velocity);
  return (iterations: number) => {
    for (let it = 0; it < iterations; it++) {
      x[0] = s.start.position[0];
      x[1] = s.start.position[1];
      x[2] = u[0]!;
      x[3] = u[1]!;
      for (let i = 0; i < n; i++) {
        const o = 4 * i;
        x[o + 4] = x[o]! + dt * x[o + 2]!;
        x[o + 5] = x[o + 1]! + dt * x[o + 3]!;
        x[o + 6] = x[o + 2]!;
        x[o + 7] = x[o + 3]! - dt * g;
      }
      sens.fill(0);
      sens[2] = 1;
      sens[7] = 1;
      for (let i = 0; i < n; i++) {
        for (let j = 0; j < 2; j++) {
          const o = 4 * j;
          sens[o] = sens[o]! + dt * sens[o + 2]!;
          sens[o + 1] = sens[o + 1]! + dt * sens[o + 3]!;
        }
      }
      const ex = x[4 * n]! - tx;
      const ey = x[4 * n + 1]! - ty;
      const phi = ex * ex + ey * ey;
      grad[0] = 2 * ex * sens[0]! + 2 * ey * sens[1]!;
      grad[1] = 2 * ex * sens[4]! + 2 * ey * sens[5]!;
      u[0] = u[0]! - eta * grad[0];
      u[1] = u[1]! - eta * grad[1];
      sink += phi;
    }
  };
}

function benchLectureGd(): void {
  const s = lectureScenario();
  const problem = new Problem(s);
  // Stop criteria that never fire: the run is as long as the benchmark wants. GD converges to the
  // exact target here, but the objective stays a tiny positive number (checked below), so it goes on.
  const optimizer = new GradientDescent(
    problem,
    problem.initialControls(),
    { stepSize: s.optimizer.stepSize },
    { maxIterations: 1e12, objectiveTolerance: 0, gradientTolerance: 0 },
  );
  const BATCH = 1000;
  const project = (): void => {
    for (let k = 0; k < BATCH; k++) optimizer.step();
    sink += optimizer.objective;
  };
  // The same run with the adjoint gradient (the 'auto' choice for 2 controls and 1 keyframe), for comparison.
  const adjointProblem = new Problem({ ...s, gradient: 'adjoint' });
  const adjointOptimizer = new GradientDescent(
    adjointProblem,
    adjointProblem.initialControls(),
    { stepSize: s.optimizer.stepSize },
    { maxIterations: 1e12, objectiveTolerance: 0, gradientTolerance: 0 },
  );
  const projectAdjoint = (): void => {
    for (let k = 0; k < BATCH; k++) adjointOptimizer.step();
    sink += adjointOptimizer.objective;
  };
  projectAdjoint();
  const plainLoop = makePlainLectureGd(s);
  const plain = (): void => plainLoop(BATCH);
  project();
  plain();
  // Rates: project / plain = time(plain) / time(project), per interleaved pair.
  const vsPlain = pairedRatio(project, plain, 9, 100);
  const adjointVsPlain = pairedRatio(projectAdjoint, plain, 9, 100);
  const projectNs = vsPlain.nsA / BATCH;
  const plainNs = vsPlain.nsB / BATCH;
  console.log('1. Lecture example: gradient-descent iterations per second');
  console.log(
    '   (simulate 9 steps + forward sensitivities + gradient + update; 9 interleaved pairs of samples)',
  );
  console.log(`   project (GradientDescent.step)  ${fmt(1e3 / projectNs)} M it/s  (${fmt(projectNs)} ns/it)`);
  console.log(`   plain Float64Array loop         ${fmt(1e3 / plainNs)} M it/s  (${fmt(plainNs)} ns/it)`);
  console.log(`   ratio project / plain           ${ratioText(vsPlain)}  (goal >= 0.7)`);
  console.log(
    `   for comparison, project with the adjoint gradient: ${fmt(1e3 / (adjointVsPlain.nsA / BATCH))} M it/s, ratio ${ratioText(adjointVsPlain)}`,
  );
  if (optimizer.stopReason !== null || adjointOptimizer.stopReason !== null)
    console.log(
      `   WARNING: an optimizer stopped (${optimizer.stopDetail}${adjointOptimizer.stopDetail}); the figure is not valid`,
    );
  console.log(
    `   after ${optimizer.iteration.toExponential(2)} iterations the objective is ${optimizer.objective.toExponential(2)}`,
  );
  console.log('');
}

// ---------------------------------------------------------------------------------------------------
// 2. ns per timestep of one value + gradient
// ---------------------------------------------------------------------------------------------------

/** The benchmark scenario: T = 10 s in N steps (dt = 10/N), keyframe at step N. */
function scalingScenario(n: number, withDrag: boolean, controls: Scenario['controls']): Scenario {
  return {
    ...lectureScenario(),
    name: `bench N=${n}`,
    steps: n,
    dt: 10 / n,
    params: { gravity: 9.8, drag: withDrag ? 0.01 : 0, wind: withDrag ? [2, 0] : [0, 0] },
    start: { position: [0, 0], velocity: [10, 40] },
    controls,
    effort: controls === 'initial-velocity' ? 0 : 1e-3,
    keyframes: [{ step: n, position: [100, 0], velocity: null, weight: 1 }],
    gradient: 'adjoint',
  };
}

/**
 * The adjoint written out by hand over Float64Arrays for the benchmark's objective (one position
 * keyframe at step N, effort lambda on the forces when `forces`): simulate into x, then sweep back
 *   l_N = (2 (p_N - p̂), 0),  l_i = (dS/dx_i)^T l_{i+1},  dphi/da_i = dt l_{v,i+1} + 2 lambda a_i,
 * and dphi/dv_0 = l_{v,0}. Same arithmetic as the core's simulate + adjointGradient + objective.
 */
function makePlainAdjoint(s: Scenario): { run: () => number; grad: Float64Array } {
  const n = s.steps;
  const dt = s.dt;
  const g = numberParam(s.params, 'gravity');
  const c = numberParam(s.params, 'drag');
  const [wx, wy] = pairParam(s.params, 'wind');
  const forces = s.controls !== 'initial-velocity';
  const lambda = forces ? s.effort : 0;
  const tx = s.keyframes[0]!.position[0];
  const ty = s.keyframes[0]!.position[1];
  const x = new Float64Array(4 * (n + 1));
  const nu = 2 + (forces ? 2 * n : 0);
  const u = new Float64Array(nu);
  u[0] = s.start.velocity[0];
  u[1] = s.start.velocity[1];
  const grad = new Float64Array(nu);
  const run = (): number => {
    x[0] = s.start.position[0];
    x[1] = s.start.position[1];
    x[2] = u[0]!;
    x[3] = u[1]!;
    for (let i = 0; i < n; i++) {
      const o = 4 * i;
      const vx = x[o + 2]!;
      const vy = x[o + 3]!;
      let ax = forces ? u[2 + 2 * i]! : 0;
      let ay = (forces ? u[3 + 2 * i]! : 0) - g;
      if (c !== 0) {
        const rx = vx - wx;
        const ry = vy - wy;
        const sp = Math.sqrt(rx * rx + ry * ry);
        ax -= c * sp * rx;
        ay -= c * sp * ry;
      }
      x[o + 4] = x[o]! + dt * vx;
      x[o + 5] = x[o + 1]! + dt * vy;
      x[o + 6] = vx + dt * ax;
      x[o + 7] = vy + dt * ay;
    }
    const ex = x[4 * n]! - tx;
    const ey = x[4 * n + 1]! - ty;
    const lpx = 2 * ex;
    const lpy = 2 * ey;
    let lvx = 0;
    let lvy = 0;
    for (let i = n - 1; i >= 0; i--) {
      let gvx = lvx + dt * lpx;
      let gvy = lvy + dt * lpy;
      if (c !== 0) {
        const rx = x[4 * i + 2]! - wx;
        const ry = x[4 * i + 3]! - wy;
        const sp = Math.sqrt(rx * rx + ry * ry);
        if (sp > 0) {
          const qx = dt * lvx;
          const qy = dt * lvy;
          const rq = (rx * qx + ry * qy) / sp;
          gvx -= c * (sp * qx + rx * rq);
          gvy -= c * (sp * qy + ry * rq);
        }
      }
      if (forces) {
        grad[2 + 2 * i] = dt * lvx;
        grad[3 + 2 * i] = dt * lvy;
      }
      lvx = gvx;
      lvy = gvy;
    }
    grad[0] = lvx;
    grad[1] = lvy;
    let phi = ex * ex + ey * ey;
    if (forces) {
      let e = 0;
      for (let j = 2; j < nu; j++) {
        const a = u[j]!;
        e += a * a;
        grad[j] = grad[j]! + 2 * lambda * a;
      }
      phi += lambda * e;
    }
    return phi;
  };
  return { run, grad };
}

interface Row {
  label: string;
  /** ns per timestep by N. */
  ns: number[];
  /** Time over the plain loop's by N, from interleaved pairs (adjoint rows only). */
  ratio?: PairedRatio[];
  /** One evaluation by N, for the linearity ratio t(1e5) / t(1e4). */
  calls: (() => void)[];
  /** t(1e5) / t(1e4) from interleaved pairs. */
  linear?: PairedRatio;
}

const SIZES = [10, 100, 1000, 1e4, 1e5];

/** One value+gradient call of the project's Problem; also returns phi and the first two gradient entries. */
function projectCall(
  s: Scenario,
  method: ConcreteGradientMethod,
): { call: () => void; value: number; gradient: number[] } {
  const p = new Problem(s);
  const u = p.initialControls();
  const grad = new Float64Array(p.nu);
  const call = (): void => {
    sink += p.valueAndGradient(u, grad, method) + grad[0]!;
  };
  const value = p.valueAndGradient(u, grad, method);
  return { call, value, gradient: [grad[0]!, grad[1]!] };
}

function benchScaling(): void {
  const rows: Row[] = [];
  let worstExact = 0;
  let worstFd = 0;
  const variants: { drag: boolean; controls: Scenario['controls']; methods: ConcreteGradientMethod[] }[] = [
    { drag: false, controls: 'initial-velocity', methods: ['forward', 'adjoint', 'fd'] },
    { drag: true, controls: 'initial-velocity', methods: ['forward', 'adjoint', 'fd'] },
    { drag: false, controls: 'both', methods: ['adjoint'] },
    { drag: true, controls: 'both', methods: ['adjoint'] },
  ];
  for (const v of variants) {
    const tag = `${v.controls === 'both' ? 'forces (both)' : 'initial-velocity'}, ${v.drag ? 'drag' : 'no drag'}`;
    const plainRow: Row = { label: `plain adjoint loop, ${tag}`, ns: [], calls: [] };
    const methodRows: Row[] = v.methods.map((m) => ({
      label: `${m}, ${tag}`,
      ns: [],
      calls: [],
      ...(m === 'adjoint' ? { ratio: [] } : {}),
    }));
    for (const n of SIZES) {
      const s = scalingScenario(n, v.drag, v.controls);
      const plain = makePlainAdjoint(s);
      const plainValue = plain.run();
      const plainGradient = [plain.grad[0]!, plain.grad[1]!];
      const plainCall = (): void => void (sink += plain.run());
      plainRow.calls.push(plainCall);
      const plainNs: number[] = [];
      v.methods.forEach((m, k) => {
        const project = projectCall(s, m);
        // Sanity: the project and the plain loop compute the same phi and gradient (fd to its accuracy).
        const rel = (a: number, b: number): number => Math.abs(a - b) / Math.max(1, Math.abs(b));
        const diff = Math.max(
          rel(project.value, plainValue),
          ...project.gradient.map((g, j) => rel(g, plainGradient[j]!)),
        );
        if (m === 'fd') worstFd = Math.max(worstFd, diff);
        else worstExact = Math.max(worstExact, diff);
        // Interleaved with the plain loop: ratio = time(project) / time(plain) per pair.
        const r = pairedRatio(plainCall, project.call, 7);
        plainNs.push(r.nsA);
        const row = methodRows[k]!;
        row.ns.push(r.nsB / n);
        row.calls.push(project.call);
        row.ratio?.push(r);
      });
      plainRow.ns.push(median(plainNs) / n);
    }
    for (const r of [...methodRows, plainRow]) r.linear = pairedRatio(r.calls[3]!, r.calls[4]!, 5);
    rows.push(...methodRows, plainRow);
  }

  const labelWidth = Math.max(...rows.map((r) => r.label.length)) + 2;
  const col = 9;
  console.log(
    '2. ns per timestep of one value + gradient (T = 10 s, dt = 10/N, keyframe at step N; each method in 7 pairs interleaved with the plain loop)',
  );
  console.log(
    `   ${'method'.padEnd(labelWidth)}${SIZES.map((n) => `N=${n >= 1e4 ? n.toExponential(0).replace('+', '') : n}`.padStart(col)).join('')}${'1e5/1e4'.padStart(col)}`,
  );
  for (const r of rows) {
    const lin = r.linear!;
    console.log(
      `   ${r.label.padEnd(labelWidth)}${r.ns.map((v) => fmt(v).padStart(col)).join('')}${lin.ratio.toFixed(1).padStart(col)}  (${lin.lo.toFixed(1)}-${lin.hi.toFixed(1)})`,
    );
    if (r.ratio !== undefined) {
      console.log(
        `   ${'  ratio adjoint / plain'.padEnd(labelWidth)}${r.ratio.map((v) => `${v.ratio.toFixed(2)}x`.padStart(col)).join('')}`,
      );
      console.log(
        `   ${'    spread over 7 pairs'.padEnd(labelWidth)}${r.ratio.map((v) => ` ${v.lo.toFixed(1)}-${v.hi.toFixed(1)}`.padStart(col)).join('')}`,
      );
    }
  }
  console.log(
    '   (1e5/1e4: time of one evaluation at N = 1e5 over N = 1e4, 5 interleaved pairs, with the spread; linear is 10, goal <= 12.',
  );
  console.log('    Adjoint goal: ratio <= 1.5x from N = 1000 up.)');
  console.log(
    `   Agreement with the plain loop (largest relative difference of phi and dphi/dv0): forward/adjoint ${worstExact.toExponential(1)}, fd ${worstFd.toExponential(1)}`,
  );
}

// ---------------------------------------------------------------------------------------------------
// 3. The lesson's per-frame extras
// ---------------------------------------------------------------------------------------------------

function benchLesson(): void {
  console.log('3. Lesson panel extras per frame, ns per timestep (drag on, initial velocity + forces)');
  console.log('   N        predicted arc   lesson numbers   adjoint value+gradient');
  for (const n of [10, 1000, 1e5]) {
    const p = new Problem(scalingScenario(n, true, 'both'));
    const u = p.initialControls();
    const next = u.map((v, j) => v + 0.01 * Math.sin(j));
    const g = new Float64Array(p.nu);
    const prediction = new ArcPrediction(p);
    const input = {
      iteration: 1,
      focusStep: null,
      gradient: g,
      method: 'gd',
      stepSize: 0.01,
      previousControls: u,
      stabilityLimit: 0.01,
    };
    const samples = n >= 1e5 ? 3 : SAMPLES;
    const predictNs = timePerCall(() => (sink += prediction.predict(u, next)[4 * n]!), samples);
    const lessonNs = timePerCall(() => (sink += lessonNumbers(p, u, input).objective), samples);
    const gradientNs = timePerCall(() => (sink += p.valueAndGradient(u, g)), samples);
    console.log(
      `   ${String(n).padEnd(8)} ${fmt(predictNs / n).padStart(8)} ns      ${fmt(lessonNs / n).padStart(8)} ns       ${fmt(gradientNs / n).padStart(8)} ns`,
    );
  }
  console.log('');
}

console.log(
  `load average ${loadavg()
    .map((v) => v.toFixed(1))
    .join(
      ', ',
    )} (1, 5, 15 min); samples timed by ${process.env.BENCH_CLOCK === 'wall' ? 'the wall clock' : 'CPU time'}\n`,
);
// ---------------------------------------------------------------------------------------------------
// 4. The point mass through the System seam against the frozen kernels of before
// ---------------------------------------------------------------------------------------------------

/**
 * Pairs per ratio of section 4, and their length in ms: many short samples, as its goal (5 %) is
 * tighter than the others' and a loaded machine preempts long samples; the fastest samples of each
 * side (the least disturbed) give the headline ratio, the median of the pairs is printed beside it.
 */
const SEAM_PAIRS = 41;
const SEAM_SAMPLE_MS = 4;

function benchSeam(): void {
  const n = 10_000;
  console.log(
    `4. The point mass through the Model interface against the kernels before the seam (N = ${n}; time(today) / time(frozen copy), ${SEAM_PAIRS} interleaved pairs; goal <= 1.05)`,
  );
  const same = (a: Float64Array, b: Float64Array): boolean => a.every((v, i) => Object.is(v, b[i]));
  let allSame = true;
  for (const withDrag of [false, true]) {
    const params = { dt: 10 / n, gravity: 9.8, drag: withDrag ? 0.01 : 0, wind: [2, 0] as [number, number] };
    // Today's model as every solver sees it: compiled by the registry's System, typed as the interface.
    const model: Model = POINT_MASS_PHYSICS.compile({
      dt: params.dt,
      params: { gravity: params.gravity, drag: params.drag, wind: params.wind },
      controls: 'both',
    });
    const legacy = new LegacyPointMass(params);
    const inputs = Float64Array.from({ length: 2 + 2 * n }, (_, i) => 0.5 * Math.sin(0.01 * i));
    const x0 = [0, 0, 10, 40];
    const xa = new Float64Array(4 * (n + 1));
    const xb = new Float64Array(4 * (n + 1));
    xa.set(x0);
    xb.set(x0);
    const simA = (): void => model.simulateSweep(xa, 0, n, inputs, 2, 2);
    const simB = (): void => legacy.simulateSweep(xb, 0, n, inputs, 2, 2);
    simA();
    simB();
    allSame &&= same(xa, xb);
    const ta = new Float64Array(4);
    const tb = new Float64Array(4);
    const tanA = (): void => {
      ta.set([0, 0, 1, 0]);
      model.tangentSweep(ta, 0, xa, inputs, 2, 2, 0, n, inputs, 2);
      sink += ta[0]!;
    };
    const tanB = (): void => {
      tb.set([0, 0, 1, 0]);
      legacy.tangentSweep(tb, 0, xb, 0, n, inputs, 2);
      sink += tb[0]!;
    };
    tanA();
    tanB();
    allSame &&= same(ta, tb);
    const la = new Float64Array(4);
    const lb = new Float64Array(4);
    const ga = new Float64Array(2 * n);
    const gb = new Float64Array(2 * n);
    const adjA = (): void => {
      la.set([1, -2, 0, 0]);
      model.adjointSweep(la, 0, ga, 0, xa, inputs, 2, 2, 0, n);
      sink += la[2]!;
    };
    const adjB = (): void => {
      lb.set([1, -2, 0, 0]);
      legacy.adjointSweep(lb, 0, gb, 0, xb, 0, n);
      sink += lb[2]!;
    };
    adjA();
    adjB();
    allSame &&= same(la, lb) && same(ga, gb);
    // One adjoint value + gradient of the whole Problem ('both' controls, effort), against the old driver.
    const s = scalingScenario(n, withDrag, 'both');
    const problem = new Problem(s);
    const u = problem.initialControls();
    for (let j = 2; j < u.length; j++) u[j] = 0.1 * Math.cos(0.003 * j);
    const g = new Float64Array(problem.nu);
    const old = legacyProblem(
      { dt: s.dt, gravity: 9.8, drag: withDrag ? 0.01 : 0, wind: withDrag ? [2, 0] : [0, 0] },
      n,
      [0, 0],
      [{ step: n, position: [100, 0] }],
      true,
      s.effort,
    );
    const gOld = new Float64Array(problem.nu);
    const fullA = (): void => void (sink += problem.valueAndGradient(u, g, 'adjoint'));
    const fullB = (): void => void (sink += legacyAdjointGradient(old, u, gOld));
    const phiA = problem.valueAndGradient(u, g, 'adjoint');
    const phiB = legacyAdjointGradient(old, u, gOld);
    allSame &&= phiA === phiB && same(g, gOld);
    const tag = withDrag ? 'drag' : 'no drag';
    for (const [label, a, b] of [
      ['simulateSweep', simA, simB],
      ['tangentSweep (with input direction)', tanA, tanB],
      ['adjointSweep (with force gradient)', adjA, adjB],
      ['Problem adjoint value + gradient', fullA, fullB],
    ] as const) {
      // Both sides warmed up alike first (so both run in V8's top tier), then timed.
      for (let k = 0; k < 100; k++) {
        a();
        b();
      }
      // pairedRatio(a, b) is time(b) / time(a): the frozen copy first, so the ratio is today / before.
      const r = pairedRatio(b, a, SEAM_PAIRS, SEAM_SAMPLE_MS);
      console.log(
        `   ${`${label}, ${tag}`.padEnd(48)} fastest today ${fmt(r.minB / n).padStart(5)} / before ${fmt(r.minA / n).padStart(5)} ns/step = ${(r.minB / r.minA).toFixed(3)}; median of pairs ${ratioText(r, SEAM_PAIRS)}`,
      );
    }
  }
  console.log(
    `   Today's and the frozen copy's results are ${allSame ? 'bit-identical' : 'NOT bit-identical (a defect)'} (trajectories, tangents, adjoints, phi and gradients).`,
  );
  console.log('');
}

// BENCH_SECTIONS=4 (a comma list) runs only those sections, e.g. to repeat one on a busy machine.
const sections = (process.env.BENCH_SECTIONS ?? '1,2,3,4').split(',').map((t) => t.trim());
const t0 = performance.now();
if (sections.includes('1')) benchLectureGd();
if (sections.includes('2')) benchScaling();
if (sections.includes('3')) benchLesson();
if (sections.includes('4')) benchSeam();
console.log(`\n(total ${((performance.now() - t0) / 1000).toFixed(1)} s; sink ${sink === 0 ? 0 : 1})`);
