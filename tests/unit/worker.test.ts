/**
 * The solver worker (src/worker/solver.ts) driven as the UI drives it: messages in, frames out.
 * Most cases use a fake port and a fake clock + scheduler, so pacing, credit and time slices are
 * deterministic on a loaded machine; a few run over Node's MessageChannel with the real clock and
 * the default scheduler (MessageChannel self-post), asserting only orderings and numbers, never times.
 *
 * Numbers come from the lecture (NOTES.md): iteration 0 objective 100.84, gradient (-126, 129.6);
 * iteration 1 u = (2.26, 38.704), objective 38.762896; the fixed step 0.01 multiplies the error by
 * 1 - 0.01 * 162 = -0.62, so phi shrinks by 0.3844 per iteration; its stability limit is 1/81.
 */
import { MessageChannel } from 'node:worker_threads';
import { afterEach, describe, expect, test } from 'vitest';
import { Problem, createOptimizer, forwardSensitivities, lectureScenario } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import type {
  Frame,
  FromWorker,
  PortLike,
  SensitivityWindow,
  Speed,
  ToWorker,
} from '../../src/worker/protocol.ts';
import { clipWindow, createSolver } from '../../src/worker/solver.ts';
import type { Solver } from '../../src/worker/solver.ts';
import { CreditLedger, FakeTime } from './workerHarness.ts';

// ---------- Harness: fake clock, fake scheduler, fake UI ----------

/** The UI side: records messages, acks each frame after `ackDelayMs` (as after a requestAnimationFrame draw). */
class FakeUi implements PortLike {
  readonly messages: FromWorker[] = [];
  readonly frameTimes: number[] = [];
  readonly credit = new CreditLedger();
  /** Frames received against the credit contract (must stay 0). */
  get creditViolations(): number {
    return this.credit.violations;
  }
  /** Frames whose transfer list did not hold exactly the frame's buffers. */
  transferViolations = 0;
  solver!: Solver;
  autoAck = true;
  constructor(
    private readonly time: FakeTime,
    private readonly ackDelayMs = 16,
  ) {}
  postMessage(message: FromWorker, transfer?: Transferable[]): void {
    this.messages.push(message);
    if (message.type !== 'frame') return;
    this.frameTimes.push(this.time.t);
    const buffers = [
      message.controls,
      message.trajectory,
      message.gradient,
      message.historyIterations,
      message.historyObjective,
      message.historyGradientNorm,
      ...(message.sensitivities ? [message.sensitivities.values] : []),
    ].map((a) => a.buffer);
    if (!transfer || transfer.length !== buffers.length || !buffers.every((b) => transfer.includes(b)))
      this.transferViolations++;
    this.credit.received(message.frameId, message.runId);
    if (this.autoAck) {
      const id = message.frameId;
      this.time.schedule(() => this.ack(id), this.ackDelayMs);
    }
  }
  ack(frameId: number): void {
    this.credit.acked(frameId);
    this.solver.handle({ type: 'ack', frameId });
  }
  frames(runId?: number): Frame[] {
    return this.messages.filter(
      (m): m is Frame => m.type === 'frame' && (runId === undefined || m.runId === runId),
    );
  }
  last(runId?: number): Frame {
    const f = this.frames(runId);
    if (f.length === 0) throw new Error('no frame yet');
    return f[f.length - 1]!;
  }
}

const solvers: Solver[] = [];
afterEach(() => {
  while (solvers.length > 0) solvers.pop()!.dispose();
});

function setup(opts: { tickMs?: number; ackDelayMs?: number } = {}): {
  time: FakeTime;
  ui: FakeUi;
  solver: Solver;
} {
  const time = new FakeTime(opts.tickMs ?? 0);
  const ui = new FakeUi(time, opts.ackDelayMs ?? 16);
  const solver = createSolver(ui, { now: time.now, schedule: time.schedule });
  ui.solver = solver;
  solvers.push(solver);
  return { time, ui, solver };
}

function configure(
  runId: number,
  scenario: Scenario,
  o: {
    playing?: boolean;
    speed?: Speed;
    warmStart?: Float64Array | null;
    sensitivities?: SensitivityWindow | null;
  } = {},
): ToWorker {
  return {
    type: 'configure',
    runId,
    scenario,
    warmStart: o.warmStart ?? null,
    playing: o.playing ?? true,
    speed: o.speed ?? 'max',
    sensitivities: o.sensitivities ?? null,
  };
}

/** The lecture with another fixed step size (and iteration limit). */
function lectureWithStep(stepSize: number, maxIterations = 1000): Scenario {
  const s = lectureScenario();
  s.optimizer = { ...s.optimizer, stepSize, maxIterations };
  return s;
}

/** Every number anywhere in a message (Float64Arrays included) is finite. */
function allNumbersFinite(v: unknown): boolean {
  if (typeof v === 'number') return Number.isFinite(v);
  if (v instanceof Float64Array) return v.every((x) => Number.isFinite(x));
  if (Array.isArray(v)) return v.every(allNumbersFinite);
  if (v !== null && typeof v === 'object') return Object.values(v).every(allNumbersFinite);
  return true;
}

/** All history iterations of a run's frames, concatenated in order. */
function historyOf(frames: Frame[]): number[] {
  return frames.flatMap((f) => Array.from(f.historyIterations));
}

const range = (n: number): number[] => Array.from({ length: n }, (_, i) => i);
const relErr = (a: number, b: number): number => Math.abs(a - b) / Math.abs(b);

// ---------- The lecture's numbers ----------

describe('the lecture example', () => {
  test('iteration 0 frame at once, then step streams iteration 1 with the slide numbers', () => {
    const { time, ui, solver } = setup();
    solver.handle(configure(1, lectureScenario(), { playing: false }));
    // The first frame of a run goes out during configure itself (credit was free).
    expect(ui.frames()).toHaveLength(1);
    const f0 = ui.last();
    expect(f0.runId).toBe(1);
    expect(f0.iteration).toBe(0);
    expect(relErr(f0.objective, 100.84)).toBeLessThan(1e-9);
    expect(Array.from(f0.controls)).toEqual([1, 40]);
    expect(f0.gradient[0]).toBeCloseTo(-126, 9);
    expect(f0.gradient[1]).toBeCloseTo(129.6, 9);
    expect(Array.from(f0.historyIterations)).toEqual([0]);
    expect(f0.historyObjective[0]).toBe(f0.objective);
    // x_9 = 9, y_9 = 7.2: error (-7, 7.2), term = 100.84.
    expect(f0.trajectory[4 * 9]).toBeCloseTo(9, 12);
    expect(f0.trajectory[4 * 9 + 1]).toBeCloseTo(7.2, 12);
    expect(f0.keyframes).toHaveLength(1);
    expect(f0.keyframes[0]!.positionError).toBeCloseTo(Math.sqrt(100.84), 12);
    expect(relErr(f0.keyframes[0]!.term, 100.84)).toBeLessThan(1e-12);
    expect(f0.gradientMethod).toBe('forward');
    expect(f0.playing).toBe(false);
    expect(f0.stop).toBeNull();
    // lambda_max(2 J^T J) = 162, so the limit is 2/162 = 1/81.
    expect(relErr(f0.stabilityLimit!, 1 / 81)).toBeLessThan(1e-9);
    const checks = Object.fromEntries(f0.gradientChecks.map((c) => [c.method, c.maxRelativeDifference]));
    expect(Object.keys(checks).sort()).toEqual(['adjoint', 'fd']);
    expect(checks.adjoint).toBeLessThan(1e-12);
    expect(checks.fd).toBeLessThan(1e-6);

    time.advance(100);
    expect(ui.frames()).toHaveLength(1); // paused: nothing new, nothing sent

    solver.handle({ type: 'step' });
    const f1 = ui.last();
    expect(f1.iteration).toBe(1);
    expect(relErr(f1.objective, 38.762896)).toBeLessThan(1e-9);
    expect(f1.controls[0]).toBeCloseTo(2.26, 12);
    expect(f1.controls[1]).toBeCloseTo(38.704, 12);
    expect(f1.gradient[0]).toBeCloseTo(78.12, 9);
    expect(f1.gradient[1]).toBeCloseTo(-80.352, 9);
    expect(f1.trajectory[4 * 9]).toBeCloseTo(20.34, 10);
    expect(f1.trajectory[4 * 9 + 1]).toBeCloseTo(-4.464, 10);
    expect(Array.from(f1.historyIterations)).toEqual([1]);
    expect(relErr(f1.historyObjective[0]!, 38.762896)).toBeLessThan(1e-9);

    time.advance(100);
    solver.handle({ type: 'step' });
    const f2 = ui.last();
    expect(f2.iteration).toBe(2);
    expect(relErr(f2.objective, 38.762896 * 0.3844)).toBeLessThan(1e-9); // the slide's 14.90
    expect(ui.creditViolations).toBe(0);
    expect(ui.transferViolations).toBe(0);
  });

  test('step while playing pauses first and advances exactly one iteration', () => {
    const { time, ui, solver } = setup();
    solver.handle(configure(1, lectureWithStep(0.001), { playing: true, speed: 'max' }));
    solver.handle({ type: 'step' });
    time.advance(1000);
    const f = ui.last();
    expect(f.iteration).toBe(1);
    expect(f.playing).toBe(false);
    expect(historyOf(ui.frames())).toEqual([0, 1]);
    solver.handle({ type: 'step' });
    time.advance(1000);
    expect(ui.last().iteration).toBe(2);
    expect(historyOf(ui.frames())).toEqual([0, 1, 2]);
  });

  test('a step that arrives without credit still reaches the UI once the ack comes', () => {
    const { time, ui, solver } = setup();
    ui.autoAck = false;
    solver.handle(configure(1, lectureScenario(), { playing: false }));
    solver.handle({ type: 'step' });
    solver.handle({ type: 'step' });
    time.advance(1000);
    expect(ui.frames()).toHaveLength(1); // iteration 0, still unacknowledged
    ui.ack(ui.last().frameId);
    expect(ui.frames()).toHaveLength(2);
    expect(ui.last().iteration).toBe(2);
    expect(Array.from(ui.last().historyIterations)).toEqual([1, 2]);
    expect(ui.creditViolations).toBe(0);
  });

  test('converges at full speed, frames by credit and display interval, history complete', () => {
    // The clock moves 10 µs per read, so slices and frame intervals really elapse; the small step
    // (error factor 1 - 0.00162 per iteration) needs about 7000 iterations, several slices.
    const { time, ui, solver } = setup({ tickMs: 0.01, ackDelayMs: 16 });
    solver.handle(configure(1, lectureWithStep(0.00001, 100_000), { speed: 'max' }));
    time.advance(5000);
    const frames = ui.frames(1);
    const last = frames[frames.length - 1]!;
    expect(last.stop).toBe('converged');
    expect(last.trajectory[4 * 9]).toBeCloseTo(16, 6);
    expect(last.trajectory[4 * 9 + 1]).toBeCloseTo(0, 6);
    expect(historyOf(frames)).toEqual(range(last.iteration + 1));
    expect(ui.creditViolations).toBe(0);
    expect(ui.transferViolations).toBe(0);
    for (let i = 1; i < ui.frameTimes.length; i++)
      expect(ui.frameTimes[i]! - ui.frameTimes[i - 1]!).toBeGreaterThanOrEqual(16);
    expect(frames.length).toBeGreaterThan(2); // it streamed, not only start and end
    expect(frames.every(allNumbersFinite)).toBe(true);
  });

  test('a slow UI gets fewer frames, never two outstanding, and still every iteration', () => {
    const { time, ui, solver } = setup({ tickMs: 0.01, ackDelayMs: 120 });
    solver.handle(configure(1, lectureWithStep(0.00001, 100_000), { speed: 'max' }));
    time.advance(5000);
    const frames = ui.frames(1);
    const last = frames[frames.length - 1]!;
    expect(last.stop).toBe('converged');
    expect(historyOf(frames)).toEqual(range(last.iteration + 1));
    expect(ui.creditViolations).toBe(0);
    expect(frames.length).toBeGreaterThan(2);
    for (let i = 1; i < ui.frameTimes.length; i++)
      expect(ui.frameTimes[i]! - ui.frameTimes[i - 1]!).toBeGreaterThanOrEqual(120);
  });
});

test('without acks the history is bounded: thinned, increasing, ending at the current iterate', () => {
  const time = new FakeTime(0.01);
  const ui = new FakeUi(time);
  ui.autoAck = false;
  const solver = createSolver(ui, { now: time.now, schedule: time.schedule, settings: { maxHistory: 64 } });
  ui.solver = solver;
  solvers.push(solver);
  solver.handle(configure(1, lectureWithStep(0.00001, 100_000)));
  time.advance(2000);
  ui.ack(ui.last().frameId);
  const f = ui.last();
  expect(f.stop).toBe('converged');
  const h = Array.from(f.historyIterations);
  expect(h.length).toBeGreaterThan(16);
  expect(h.length).toBeLessThanOrEqual(64);
  for (let i = 1; i < h.length; i++) expect(h[i]!).toBeGreaterThan(h[i - 1]!);
  expect(h[h.length - 1]).toBe(f.iteration);
  expect(f.iteration).toBeGreaterThan(1000);
});

// ---------- Pacing, pause ----------

describe('pacing', () => {
  test('speed 1 gives one iteration per second under a fake clock', () => {
    const { time, ui, solver } = setup();
    solver.handle(configure(1, lectureWithStep(0.001), { speed: 1 }));
    time.advance(10_000 + 1);
    const f = ui.last();
    expect(f.iteration).toBe(10);
    expect(f.iterationsPerSecond).toBeGreaterThan(0.9);
    expect(f.iterationsPerSecond).toBeLessThan(1.1);
    expect(historyOf(ui.frames())).toEqual(range(11));
    // A frame per iteration, not per display interval: nothing new, nothing sent.
    expect(ui.frames().length).toBeLessThanOrEqual(12);
  });

  test('stepping reports no rate: iterations per second is 0 for every stepped frame, a rate again at Play', () => {
    const { time, ui, solver } = setup();
    solver.handle(configure(1, lectureWithStep(0.001), { playing: false }));
    time.advance(100);
    for (let k = 1; k <= 6; k++) {
      solver.handle({ type: 'step' });
      time.advance(400);
      const f = ui.last();
      expect(f.iteration).toBe(k);
      expect(f.iterationsPerSecond).toBe(0);
    }
    solver.handle({ type: 'speed', speed: 2 });
    solver.handle({ type: 'play' });
    time.advance(5000);
    const f = ui.last();
    expect(f.iteration).toBeGreaterThan(12);
    // Over the last second, not the 6 steps' 3 s before it counted as a second's work.
    expect(f.iterationsPerSecond).toBeGreaterThan(1.5);
    expect(f.iterationsPerSecond).toBeLessThan(2.5);
  });

  test('speed changes take effect and max races ahead', () => {
    const { time, ui, solver } = setup();
    solver.handle(configure(1, lectureWithStep(0.0001, 100_000), { speed: 2 }));
    time.advance(3000 + 1);
    expect(ui.last().iteration).toBe(6);
    solver.handle({ type: 'speed', speed: 20 });
    time.advance(1000 + 1);
    expect(ui.last().iteration).toBe(26);
  });

  test('pause stops the iteration count; play resumes it', () => {
    const { time, ui, solver } = setup();
    solver.handle(configure(1, lectureWithStep(0.001), { speed: 10 }));
    time.advance(2000 + 1);
    solver.handle({ type: 'pause' });
    time.advance(50);
    const paused = ui.last();
    expect(paused.playing).toBe(false);
    expect(paused.iteration).toBe(20);
    time.advance(5000);
    expect(ui.last().iteration).toBe(20);
    expect(ui.last().frameId).toBe(paused.frameId);
    solver.handle({ type: 'play' });
    time.advance(1000 + 1);
    expect(ui.last().playing).toBe(true);
    expect(ui.last().iteration).toBe(30);
    expect(historyOf(ui.frames())).toEqual(range(31));
  });
});

// ---------- Runs: latest wins, warm start, invalid input ----------

describe('runs', () => {
  test('a new runId cancels the old run and warm-starts from the given controls', () => {
    const { time, ui, solver } = setup({ tickMs: 0.01 });
    solver.handle(configure(1, lectureWithStep(1e-8, 10_000_000), { speed: 'max' }));
    time.advance(200);
    expect(ui.last(1).iteration).toBeGreaterThan(10);
    expect(ui.last(1).stop).toBeNull();
    const seen = ui.messages.length;
    const warm = new Float64Array([3, 30]);
    solver.handle(configure(2, lectureScenario(), { playing: false, warmStart: warm }));
    time.advance(500);
    const after = ui.messages.slice(seen);
    expect(after.some((m) => m.type === 'frame' && m.runId !== 2)).toBe(false);
    const f = ui.frames(2)[0]!;
    expect(f.iteration).toBe(0);
    expect(Array.from(f.controls)).toEqual([3, 30]);
    expect(f.objective).toBe(new Problem(lectureScenario()).value(warm));
    expect(Array.from(f.historyIterations)).toEqual([0]);
    expect(ui.creditViolations).toBe(0);
  });

  test('a warm start of the wrong length (or non-finite) falls back to the initial guess', () => {
    const { ui, solver } = setup();
    solver.handle(
      configure(1, lectureScenario(), { playing: false, warmStart: new Float64Array([1, 2, 3]) }),
    );
    expect(Array.from(ui.last().controls)).toEqual([1, 40]);
    ui.ack(ui.last().frameId);
    solver.handle(configure(2, lectureScenario(), { playing: false, warmStart: new Float64Array([NaN, 2]) }));
    expect(ui.last().runId).toBe(2);
    expect(Array.from(ui.last().controls)).toEqual([1, 40]);
  });

  test('an invalid scenario yields `invalid` for its field and the previous run keeps iterating', () => {
    const { time, ui, solver } = setup();
    solver.handle(configure(1, lectureWithStep(0.001), { speed: 10 }));
    time.advance(500 + 1);
    const before = ui.last(1).iteration;
    expect(before).toBe(5);
    const bad = { ...lectureScenario(), steps: 0 };
    solver.handle(configure(2, bad, { speed: 10 }));
    const invalid = ui.messages.find((m) => m.type === 'invalid');
    expect(invalid).toBeDefined();
    if (invalid?.type !== 'invalid') throw new Error('unreachable');
    expect(invalid.runId).toBe(2);
    const steps = invalid.errors.find((e) => e.field === 'steps');
    expect(steps?.message).toMatch(/at least 1/);
    time.advance(1000 + 1);
    expect(ui.frames(2)).toHaveLength(0);
    expect(ui.last().runId).toBe(1);
    expect(ui.last().iteration).toBe(15);
    expect(ui.last().playing).toBe(true);
  });

  test('a configure after the run has converged starts a new run (drag re-converges)', () => {
    const { time, ui, solver } = setup({ tickMs: 0.001 });
    solver.handle(configure(1, lectureScenario()));
    time.advance(1000);
    const done = ui.last(1);
    expect(done.stop).toBe('converged');
    const moved = lectureScenario();
    moved.keyframes[0]!.position = [20, 5];
    solver.handle(configure(2, moved, { warmStart: done.controls.slice() }));
    time.advance(1000);
    const f = ui.last(2);
    expect(f.stop).toBe('converged');
    // Warm-started at full speed, the first frame already shows progress past the warm start,
    // whose objective heads the history.
    const first = ui.frames(2)[0]!;
    expect(first.iteration).toBeGreaterThan(0);
    expect(first.historyIterations[0]).toBe(0);
    expect(first.historyObjective[0]).toBeCloseTo(new Problem(moved).value(done.controls), 9);
    expect(f.trajectory[4 * 9]).toBeCloseTo(20, 6);
    expect(f.trajectory[4 * 9 + 1]).toBeCloseTo(5, 6);
    expect(f.keyframes[0]!.positionError).toBeLessThan(1e-6);
  });

  test('step size 0.02 diverges: stop "diverged", every number finite', () => {
    for (const stepSize of [0.02, 1e6]) {
      const { time, ui, solver } = setup({ tickMs: 0.001 });
      solver.handle(configure(1, lectureWithStep(stepSize)));
      time.advance(1000);
      const last = ui.last();
      expect(last.stop).toBe('diverged');
      expect(last.stopDetail).toMatch(/diverged at iteration \d+/);
      expect(ui.messages.every(allNumbersFinite)).toBe(true);
      const objectives = ui.frames().flatMap((f) => Array.from(f.historyObjective));
      expect(objectives.length).toBe(last.iteration + 1);
      // It grew, and the frame holds the best iterate of the run (the initial guess here), not the blown-up one.
      expect(last.objective).toBe(Math.min(...objectives));
      expect(last.objective).toBe(objectives[0]);
    }
  });

  test('every optimizer of the core runs in the worker: the same first iterate as the core, bit for bit', () => {
    for (const method of ['gd-line-search', 'momentum', 'adam', 'gauss-newton', 'lbfgs'] as const) {
      const { time, ui, solver } = setup({ tickMs: 0.001 });
      const s = lectureScenario();
      s.optimizer = { ...s.optimizer, method };
      solver.handle(configure(1, s, { playing: false }));
      solver.handle({ type: 'step' });
      time.advance(100);
      expect(ui.messages.filter((m) => m.type === 'error' || m.type === 'invalid')).toEqual([]);
      // The worker drives the very optimizer the core builds: the same first iterate, bit for bit.
      const f = ui.last();
      expect(f.iteration).toBe(1);
      const p = new Problem(s);
      const reference = createOptimizer(p, p.initialControls(), s.optimizer);
      reference.step();
      expect(f.objective).toBe(reference.objective);
      expect(Array.from(f.controls)).toEqual(Array.from(reference.u));
      // The lecture's residual is linear (J = 9 I): one Gauss-Newton step lands on the target.
      if (method === 'gauss-newton') expect(f.objective).toBeLessThan(1e-12);
    }
  });

  test('unexpected failures are posted as `error` and the worker stays alive', () => {
    const { ui, solver } = setup();
    solver.handle({ type: 'no-such-message' } as unknown as ToWorker);
    solver.handle(null as unknown as ToWorker);
    const errors = ui.messages.filter((m) => m.type === 'error');
    expect(errors).toHaveLength(2);
    solver.handle(configure(7, lectureScenario(), { playing: false }));
    expect(ui.last().runId).toBe(7);
    expect(relErr(ui.last().objective, 100.84)).toBeLessThan(1e-9);
  });

  test('a bad speed is refused and the run keeps its pace', () => {
    const { time, ui, solver } = setup();
    solver.handle(configure(1, lectureWithStep(0.001), { speed: 1 }));
    solver.handle({ type: 'speed', speed: -3 });
    expect(ui.messages.some((m) => m.type === 'invalid' && m.errors[0]!.field === 'speed')).toBe(true);
    time.advance(3000 + 1);
    expect(ui.last().iteration).toBe(3);
  });
});

// ---------- Sensitivities, gradient checks ----------

describe('frame extras', () => {
  test('the sensitivity window matches forwardSensitivities, in the protocol layout', () => {
    const { time, ui, solver } = setup();
    const window = { col0: 0, ncols: 2, step0: 2, step1: 6 };
    solver.handle(configure(1, lectureScenario(), { playing: false, sensitivities: window }));
    time.advance(20);
    solver.handle({ type: 'step' });
    const f = ui.last();
    expect(f.sensitivities!.window).toEqual(window);
    const p = new Problem(lectureScenario());
    const all = forwardSensitivities(p, f.controls);
    expect(Array.from(f.sensitivities!.values)).toEqual(Array.from(all.subarray(2 * 2 * 4, 6 * 2 * 4)));
    // The lecture's matrices: dxpos_i/dc1 = i dt, dxvel_i/dc1 = 1, dypos_i/dc2 = i dt.
    const at = (i: number, jj: number, r: number): number =>
      f.sensitivities!.values[((i - window.step0) * window.ncols + jj) * 4 + r]!;
    for (let i = 2; i < 6; i++) {
      expect(at(i, 0, 0)).toBe(i);
      expect(at(i, 0, 2)).toBe(1);
      expect(at(i, 1, 1)).toBe(i);
      expect(at(i, 1, 0)).toBe(0);
    }

    // A new window is sent even while paused, clipped to the valid range.
    time.advance(20);
    solver.handle({ type: 'sensitivities', window: { col0: 1, ncols: 10, step0: 8, step1: 100 } });
    const g = ui.last();
    expect(g.iteration).toBe(1);
    expect(g.sensitivities!.window).toEqual({ col0: 1, ncols: 1, step0: 8, step1: 10 });
    const col1 = forwardSensitivities(p, g.controls, 1, 1);
    expect(Array.from(g.sensitivities!.values)).toEqual(Array.from(col1.subarray(8 * 4, 10 * 4)));

    time.advance(20);
    solver.handle({ type: 'sensitivities', window: null });
    expect(ui.last().sensitivities).toBeNull();
  });

  test('sensitivity windows of per-step forces match forwardSensitivities', () => {
    const { ui, solver } = setup();
    const s = lectureScenario();
    s.steps = 20;
    s.controls = 'both';
    s.effort = 0.1;
    s.keyframes = [{ step: 20, position: [16, 0], velocity: null, weight: 1 }];
    const window = { col0: 5, ncols: 3, step0: 1, step1: 21 };
    solver.handle(configure(1, s, { playing: false, sensitivities: window }));
    const f = ui.last();
    const all = forwardSensitivities(new Problem(s), f.controls, 5, 3);
    expect(Array.from(f.sensitivities!.values)).toEqual(Array.from(all.subarray(1 * 3 * 4, 21 * 3 * 4)));
  });

  test('clipWindow keeps windows inside the table', () => {
    expect(clipWindow({ col0: -2, ncols: 5, step0: -1, step1: 3 }, 2, 9)).toEqual({
      col0: 0,
      ncols: 2,
      step0: 0,
      step1: 3,
    });
    expect(clipWindow({ col0: 9, ncols: 1, step0: 20, step1: 5 }, 2, 9)).toEqual({
      col0: 1,
      ncols: 1,
      step0: 9,
      step1: 9,
    });
    expect(clipWindow({ col0: NaN, ncols: NaN, step0: NaN, step1: NaN }, 2, 9)).toEqual({
      col0: 0,
      ncols: 0,
      step0: 0,
      step1: 0,
    });
  });

  test('god forces: the adjoint is chosen, cross-checked against forward and FD', () => {
    const { ui, solver } = setup();
    const s = lectureScenario();
    s.steps = 50;
    s.dt = 0.2;
    s.controls = 'forces';
    s.effort = 0.01;
    s.params.drag = 0.05;
    s.params.wind = [-3, 1];
    s.gradient = 'auto';
    s.keyframes = [
      { step: 25, position: [5, 5], velocity: null, weight: 1 },
      { step: 50, position: [10, 0], velocity: [0, 0], weight: 1 },
    ];
    solver.handle(configure(1, s, { playing: false }));
    const f = ui.last();
    expect(f.gradientMethod).toBe('adjoint');
    const checks = Object.fromEntries(f.gradientChecks.map((c) => [c.method, c.maxRelativeDifference]));
    expect(Object.keys(checks).sort()).toEqual(['fd', 'forward']);
    expect(checks.forward).toBeLessThan(1e-10);
    expect(checks.fd).toBeLessThan(1e-6);
    expect(f.stabilityLimit).toBeGreaterThan(0);
    expect(f.keyframes).toHaveLength(2);
  });

  test('when N * nu is too large, forward/FD are checked along one direction instead', () => {
    const { ui, solver } = setup();
    const s = lectureScenario();
    s.steps = 1000; // nu = 2000, N * nu = 2e6 > MAX_FORWARD_COST / 20
    s.controls = 'forces';
    s.gradient = 'adjoint';
    s.dt = 0.01;
    s.keyframes = [{ step: 1000, position: [3, 1], velocity: null, weight: 1 }];
    solver.handle(configure(1, s, { playing: false }));
    const f = ui.last();
    expect(f.gradientMethod).toBe('adjoint');
    expect(f.gradientChecks.map((c) => [c.method, c.directional])).toEqual([
      ['forward', true],
      ['fd', true],
    ]);
    expect(f.gradientChecks[0]!.maxRelativeDifference).toBeLessThan(1e-12);
    expect(f.gradientChecks[1]!.maxRelativeDifference).toBeLessThan(1e-7);
    expect(f.stabilityNumber).toBe(0);
    expect(f.trajectory.length).toBe(4 * 1001);
  });
});

// ---------- Over a real MessageChannel ----------

describe('over a MessageChannel', () => {
  /** The solver on port1 as the worker sees it; the test is the UI on port2, acking after 16 ms. */
  function channelSetup(): {
    ui: { messages: FromWorker[]; creditViolations: number; send(m: ToWorker): void };
    until(pred: () => boolean, timeoutMs?: number): Promise<void>;
    close(): void;
  } {
    const channel = new MessageChannel();
    const port: PortLike = {
      postMessage: (m, transfer) => channel.port1.postMessage(m, transfer as ArrayBuffer[] | undefined),
    };
    const solver = createSolver(port);
    channel.port1.on('message', (m: ToWorker) => solver.handle(m));
    const credit = new CreditLedger();
    const timers: NodeJS.Timeout[] = [];
    const ui = {
      messages: [] as FromWorker[],
      get creditViolations(): number {
        return credit.violations;
      },
      send: (m: ToWorker) => channel.port2.postMessage(m),
    };
    channel.port2.on('message', (m: FromWorker) => {
      ui.messages.push(m);
      if (m.type !== 'frame') return;
      credit.received(m.frameId, m.runId);
      timers.push(
        setTimeout(() => {
          credit.acked(m.frameId);
          ui.send({ type: 'ack', frameId: m.frameId });
        }, 16),
      );
    });
    return {
      ui,
      until: (pred, timeoutMs = 10_000) =>
        new Promise<void>((resolve, reject) => {
          const t0 = Date.now();
          const poll = (): void => {
            if (pred()) resolve();
            else if (Date.now() - t0 > timeoutMs) reject(new Error('timed out waiting'));
            else setTimeout(poll, 5);
          };
          poll();
        }),
      close: () => {
        timers.forEach(clearTimeout);
        solver.dispose();
        channel.port1.close();
        channel.port2.close();
      },
    };
  }

  test('the lecture converges through the real scheduler, frames by credit', async () => {
    const c = channelSetup();
    try {
      c.ui.send(configure(1, lectureScenario()));
      const frames = (): Frame[] => c.ui.messages.filter((m): m is Frame => m.type === 'frame');
      await c.until(() => frames().some((f) => f.stop !== null));
      const all = frames();
      const last = all[all.length - 1]!;
      expect(last.stop).toBe('converged');
      expect(last.controls[0]).toBeCloseTo(16 / 9, 9);
      expect(last.controls[1]).toBeCloseTo(39.2, 9);
      expect(last.trajectory).toBeInstanceOf(Float64Array);
      expect(all[0]!.iteration).toBe(0);
      expect(historyOf(all)).toEqual(range(last.iteration + 1));
      expect(c.ui.creditViolations).toBe(0);
    } finally {
      c.close();
    }
  });

  test('latest wins: after the new run starts no frame of the old one arrives', async () => {
    const c = channelSetup();
    try {
      const frames = (): Frame[] => c.ui.messages.filter((m): m is Frame => m.type === 'frame');
      c.ui.send(configure(1, lectureWithStep(1e-8, 10_000_000)));
      await c.until(() => frames().filter((f) => f.runId === 1).length >= 3);
      c.ui.send(configure(2, lectureScenario(), { warmStart: new Float64Array([2, 39]) }));
      await c.until(() => frames().some((f) => f.runId === 2 && f.stop !== null));
      const all = frames();
      const first2 = all.findIndex((f) => f.runId === 2);
      expect(all.slice(first2).every((f) => f.runId === 2)).toBe(true);
      expect(Array.from(all[first2]!.historyIterations)[0]).toBe(0);
      expect(all[all.length - 1]!.stop).toBe('converged');
      expect(c.ui.creditViolations).toBe(0);
    } finally {
      c.close();
    }
  });
});
