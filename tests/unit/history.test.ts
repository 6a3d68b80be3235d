/**
 * The worker's memory of a run (src/worker/iterateRing.ts), the `recall` message of the history
 * scrubber and the `landscape` message (src/worker/landscapeJob.ts), driven through the solver with a
 * fake clock and scheduler. Numbers are the lecture's: the fixed step 0.01 multiplies the error
 * e = u - u*, u* = (16/9, 39.2), by -0.62 per iteration, so u_k = u* + (-0.62)^k (u_0 - u*) and
 * phi_k = 100.84 * 0.3844^k (iteration 3: 5.7277358...); the Hessian is 162 I, the limit 1/81.
 */
import { afterEach, describe, expect, test } from 'vitest';
import { LANDSCAPE_MAX_STEPS, LIMITS, Problem, lectureScenario, presetById } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import { IterateRing } from '../../src/worker/iterateRing.ts';
import type { FromWorker, LandscapeFrame, PortLike, Recalled, ToWorker } from '../../src/worker/protocol.ts';
import { createSolver } from '../../src/worker/solver.ts';
import type { Solver } from '../../src/worker/solver.ts';

const U_STAR = [16 / 9, 39.2];
/** The lecture's iterate k by the closed form. */
const lectureIterate = (k: number): [number, number] => [
  U_STAR[0]! + (-0.62) ** k * (1 - U_STAR[0]!),
  U_STAR[1]! + (-0.62) ** k * (40 - U_STAR[1]!),
];

/** A clock and a timer queue; `advance` runs due callbacks in time order. */
class FakeTime {
  t = 0;
  private tasks: { at: number; seq: number; cb: () => void; live: boolean }[] = [];
  private seq = 0;
  now = (): number => this.t;
  schedule = (cb: () => void, delayMs: number): (() => void) => {
    const task = { at: this.t + Math.max(0, delayMs), seq: this.seq++, cb, live: true };
    this.tasks.push(task);
    return () => {
      task.live = false;
    };
  };
  advance(ms: number): void {
    const end = this.t + ms;
    for (let guard = 0; guard < 1e6; guard++) {
      this.tasks = this.tasks.filter((k) => k.live);
      let best: (typeof this.tasks)[number] | undefined;
      for (const k of this.tasks)
        if (k.at <= end && (!best || k.at < best.at || (k.at === best.at && k.seq < best.seq))) best = k;
      if (!best) break;
      best.live = false;
      if (best.at > this.t) this.t = best.at;
      best.cb();
    }
    if (end > this.t) this.t = end;
  }
}

const solvers: Solver[] = [];
afterEach(() => {
  while (solvers.length > 0) solvers.pop()!.dispose();
});

/** A solver whose frames are acknowledged at once, recording every message. */
function setup(): { time: FakeTime; messages: FromWorker[]; solver: Solver } {
  const time = new FakeTime();
  const messages: FromWorker[] = [];
  let solver: Solver | null = null;
  const port: PortLike = {
    postMessage(m) {
      messages.push(m);
      if (m.type === 'frame') time.schedule(() => solver?.handle({ type: 'ack', frameId: m.frameId }), 1);
    },
  };
  solver = createSolver(port, { now: time.now, schedule: time.schedule });
  solvers.push(solver);
  return { time, messages, solver };
}

function configure(runId: number, scenario: Scenario, playing = false): ToWorker {
  return { type: 'configure', runId, scenario, warmStart: null, playing, speed: 'max', sensitivities: null };
}

const recalls = (m: FromWorker[]): Recalled[] => m.filter((x): x is Recalled => x.type === 'recalled');
const landscapes = (m: FromWorker[]): LandscapeFrame[] =>
  m.filter((x): x is LandscapeFrame => x.type === 'landscape');

describe('iterate ring', () => {
  test('bounded memory: 2,048 iterates of 2 controls, 20 of 200,002; the buffer is reused across runs', () => {
    const ring = new IterateRing(2048, 1 << 22);
    ring.reset(2);
    expect(ring.capacity).toBe(2048);
    ring.reset(200_002);
    expect(ring.capacity).toBe(20);
    expect(ring.data.length).toBe(20 * 200_002);
    const buffer = ring.data;
    ring.reset(200_002);
    expect(ring.data).toBe(buffer);
  });

  test('never more than its bound: above 2^21 controls one iterate, above 2^22 none (recall answers null)', () => {
    const maxDoubles = LIMITS.maxHistoryRingBytes / 8;
    const ring = new IterateRing(2048, maxDoubles);
    // The largest rope's forces (M = 128, N = 100,000: 25.6 million controls) and sizes in between:
    // the ring once kept at least 2 iterates, 410 MB there.
    for (const nu of [2, 200_002, (1 << 21) + 1, 3_200_000, 1 << 22, (1 << 22) + 1, 25_600_000]) {
      ring.reset(nu);
      expect(ring.data.byteLength).toBeLessThanOrEqual(LIMITS.maxHistoryRingBytes);
    }
    ring.reset(3_200_000);
    expect(ring.capacity).toBe(1);
    ring.push(0, new Float64Array(3_200_000).fill(1));
    ring.push(1, new Float64Array(3_200_000).fill(2));
    expect(ring.has(0)).toBe(false);
    expect(ring.view(1)[5]).toBe(2);
    ring.reset(25_600_000);
    expect(ring.capacity).toBe(0);
    ring.push(0, new Float64Array(1));
    expect(ring.count).toBe(0);
    expect(ring.has(0)).toBe(false);
    expect(ring.oldest).toBe(1);
  });

  test('keeps the last `capacity` iterates in order; older ones are gone; a gap restarts it', () => {
    const ring = new IterateRing(4, 1 << 22);
    ring.reset(2);
    for (let it = 0; it < 10; it++) ring.push(it, Float64Array.of(it, -it));
    expect(ring.count).toBe(4);
    expect(ring.oldest).toBe(6);
    expect(ring.newest).toBe(9);
    expect(ring.has(5)).toBe(false);
    expect(ring.has(6)).toBe(true);
    expect(Array.from(ring.view(7))).toEqual([7, -7]);
    expect(() => ring.view(5)).toThrow(RangeError);
    ring.push(12, Float64Array.of(12, -12));
    expect(ring.count).toBe(1);
    expect(ring.oldest).toBe(12);
  });
});

describe('recall (the history scrubber)', () => {
  test('iteration 3 of the lecture: u_3, objective 5.7277358, its gradient, arc and table block', () => {
    const { time, messages, solver } = setup();
    solver.handle(configure(1, lectureScenario()));
    for (let k = 0; k < 6; k++) solver.handle({ type: 'step' });
    time.advance(50);
    const window = { col0: 0, ncols: 2, step0: 0, step1: 10 };
    solver.handle({ type: 'recall', runId: 1, iteration: 3, requestId: 7, sensitivities: window });
    time.advance(10);
    const r = recalls(messages);
    expect(r).toHaveLength(1);
    const it = r[0]!.iterate!;
    expect(r[0]!.requestId).toBe(7);
    expect(r[0]!.iteration).toBe(3);
    expect(r[0]!.recallFrom).toBe(0);
    const [u1, u2] = lectureIterate(3);
    expect(it.controls[0]).toBeCloseTo(u1, 12);
    expect(it.controls[1]).toBeCloseTo(u2, 12);
    expect(it.objective).toBeCloseTo(5.7277358, 7);
    expect(Math.abs(it.objective - 100.84 * 0.3844 ** 3)).toBeLessThan(1e-10);
    // The gradient 2 * 9 * (9 u - (16, 352.8)), and the arc's point at step 9.
    expect(it.gradient[0]).toBeCloseTo(18 * (9 * u1 - 16), 9);
    expect(it.gradient[1]).toBeCloseTo(18 * (9 * u2 - 352.8), 9);
    expect(it.gradientNorm).toBeCloseTo(Math.hypot(it.gradient[0]!, it.gradient[1]!), 12);
    expect(it.trajectory[36]).toBeCloseTo(9 * u1, 10);
    expect(it.trajectory[37]).toBeCloseTo(9 * u2 - 9.8 * 36, 10);
    // The lecture's constant sensitivities: dx_9/du1 = (9, 0, 1, 0).
    expect(Array.from(it.sensitivities!.values.slice((9 * 2 + 0) * 4, (9 * 2 + 0) * 4 + 4))).toEqual([
      9, 0, 1, 0,
    ]);
    expect(it.keyframes[0]!.term).toBeCloseTo(it.objective, 12);
    // The live frames say how far back the worker can go.
    const frames = messages.filter((m) => m.type === 'frame');
    expect(frames.at(-1)!.type === 'frame' && frames.at(-1)!.recallFrom).toBe(0);
  });

  test('latest wins: of two requests before the worker wakes, only the newer is answered', () => {
    const { time, messages, solver } = setup();
    solver.handle(configure(1, lectureScenario()));
    for (let k = 0; k < 4; k++) solver.handle({ type: 'step' });
    time.advance(50);
    solver.handle({ type: 'recall', runId: 1, iteration: 1, requestId: 1, sensitivities: null });
    solver.handle({ type: 'recall', runId: 1, iteration: 2, requestId: 2, sensitivities: null });
    time.advance(10);
    const r = recalls(messages);
    expect(r.map((x) => x.requestId)).toEqual([2]);
    expect(r[0]!.iterate!.objective).toBeCloseTo(100.84 * 0.3844 ** 2, 9);
  });

  test('an iteration not kept, or of another run, is answered with no iterate', () => {
    const { time, messages, solver } = setup();
    solver.handle(configure(1, lectureScenario()));
    solver.handle({ type: 'step' });
    time.advance(20);
    solver.handle({ type: 'recall', runId: 1, iteration: 5, requestId: 1, sensitivities: null });
    time.advance(5);
    solver.handle({ type: 'recall', runId: 0, iteration: 0, requestId: 2, sensitivities: null });
    time.advance(5);
    expect(recalls(messages).map((x) => x.iterate)).toEqual([null, null]);
  });
});

describe('landscape message', () => {
  test('only while on; the lecture plane: 61 x 61 grid of log10 phi, Hessian 162 I, limit 1/81, path = the iterates', () => {
    const { time, messages, solver } = setup();
    solver.handle(configure(1, lectureScenario()));
    time.advance(500);
    expect(landscapes(messages)).toHaveLength(0);
    solver.handle({ type: 'landscape', on: true });
    time.advance(50);
    const l0 = landscapes(messages).at(-1)!;
    expect(l0.mode).toBe('plane');
    expect(l0.axes).toEqual(['v0x', 'v0y']);
    expect(l0.side).toBe(61);
    expect(l0.gridSteps).toBe(61 * 61 * 9);
    expect(l0.gridSteps).toBeLessThanOrEqual(LANDSCAPE_MAX_STEPS);
    expect(l0.hessian!.lambda1).toBeCloseTo(162, 9);
    expect(l0.hessian!.lambda2).toBeCloseTo(162, 9);
    expect(l0.stabilityLimit).toBeCloseTo(1 / 81, 12);
    expect(Array.from(l0.path)).toEqual([1, 40]);
    // The box holds the start and the bowl's bottom u* (the Newton point).
    expect(l0.a0).toBeLessThan(1);
    expect(l0.a1).toBeGreaterThan(U_STAR[0]!);
    expect(l0.b0).toBeLessThan(U_STAR[1]!);
    expect(l0.b1).toBeGreaterThan(40);
    // Grid values are log10 phi; contour points lie on their level (to the grid's interpolation error).
    const p = new Problem(lectureScenario());
    const h = (l0.a1 - l0.a0) / 60;
    expect(l0.logPhi[0]).toBeCloseTo(Math.log10(p.value(Float64Array.of(l0.a0, l0.b0))), 12);
    expect(l0.logPhi[61 * 60 + 60]).toBeCloseTo(
      Math.log10(p.value(Float64Array.of(l0.a0 + 60 * h, l0.b1))),
      9,
    );
    expect(l0.levels.length).toBeGreaterThan(5);
    expect(l0.lineStarts.length).toBeGreaterThan(l0.levels.length);
    // The lecture's contour log10 phi = L is the circle 81 |u - u*|² = 10^L, radius sqrt(10^L / 81).
    for (let q = 0; q + 1 < l0.lineStarts.length; q++) {
      const radius = Math.sqrt(10 ** l0.levels[l0.lineLevel[q]!]! / 81);
      for (let k = l0.lineStarts[q]!; k < l0.lineStarts[q + 1]!; k++) {
        const r = Math.hypot(l0.lineXY[2 * k]! - U_STAR[0]!, l0.lineXY[2 * k + 1]! - U_STAR[1]!);
        expect(Math.abs(r - radius)).toBeLessThan(h / 2);
      }
    }
    // Steps extend the path with the lecture's iterates.
    for (let k = 0; k < 5; k++) solver.handle({ type: 'step' });
    time.advance(300);
    const l5 = landscapes(messages).at(-1)!;
    expect(l5.pathFrom).toBe(0);
    expect(l5.path.length).toBe(12);
    for (let k = 0; k <= 5; k++) {
      const [u1, u2] = lectureIterate(k);
      expect(l5.path[2 * k]).toBeCloseTo(u1, 12);
      expect(l5.path[2 * k + 1]).toBeCloseTo(u2, 12);
    }
    expect(l5.iteration).toBe(5);
    // Off again: nothing more.
    solver.handle({ type: 'landscape', on: false });
    const count = landscapes(messages).length;
    solver.handle({ type: 'step' });
    time.advance(500);
    expect(landscapes(messages)).toHaveLength(count);
  });

  test('a new target gives a new grid whose bottom is the new optimum', () => {
    const { time, messages, solver } = setup();
    solver.handle({ type: 'landscape', on: true });
    solver.handle(configure(1, lectureScenario()));
    time.advance(200);
    const moved = lectureScenario();
    moved.keyframes[0]!.position = [25, 9];
    solver.handle(configure(2, moved));
    time.advance(200);
    const l = landscapes(messages)
      .filter((x) => x.runId === 2)
      .at(-1)!;
    // The lowest grid value sits next to u* = (25/9, (9 + 352.8)/9).
    let best = 0;
    for (let k = 1; k < l.logPhi.length; k++) if (l.logPhi[k]! < l.logPhi[best]!) best = k;
    const h = (l.a1 - l.a0) / (l.side - 1);
    const a = l.a0 + (best % l.side) * h;
    const b = l.b0 + Math.floor(best / l.side) * h;
    expect(Math.abs(a - 25 / 9)).toBeLessThanOrEqual(h);
    expect(Math.abs(b - 361.8 / 9)).toBeLessThanOrEqual(h);
  });

  test('N = 100,000: a coarser 14 x 14 grid within 2e7 steps, computed in slices while iterations stream on', () => {
    // A clock that advances 0.5 ms per read, so work takes time and slices end.
    const time = new FakeTime();
    const tick = time.now;
    time.now = (): number => {
      time.t += 0.5;
      return tick();
    };
    const messages: FromWorker[] = [];
    let solver: Solver | null = null;
    solver = createSolver(
      {
        postMessage(m) {
          messages.push(m);
          if (m.type === 'frame') time.schedule(() => solver?.handle({ type: 'ack', frameId: m.frameId }), 1);
        },
      },
      { now: time.now, schedule: time.schedule },
    );
    solvers.push(solver);
    const s = lectureScenario();
    s.steps = 100_000;
    s.dt = 1e-4;
    s.keyframes = [{ step: 100_000, position: [16, 0], velocity: null, weight: 1 }];
    solver.handle({ type: 'landscape', on: true });
    solver.handle(configure(1, s, true));
    for (let k = 0; k < 400 && landscapes(messages).length === 0; k++) time.advance(20);
    const l = landscapes(messages)[0]!;
    expect(l.side).toBe(14);
    expect(l.gridSteps).toBe(14 * 14 * 100_000);
    expect(l.gridSteps).toBeLessThanOrEqual(LANDSCAPE_MAX_STEPS);
    // Frames with new iterations went out while the grid was being computed (it never blocked them).
    const before = messages.slice(0, messages.indexOf(l)).filter((m) => m.type === 'frame');
    expect(before.length).toBeGreaterThan(3);
    const last = before.at(-1)!;
    expect(last.type === 'frame' && last.iteration).toBeGreaterThan(0);
  });

  test('more than two controls: a slice through the current iterate, labelled, with the path projected', () => {
    const { time, messages, solver } = setup();
    solver.handle({ type: 'landscape', on: true });
    const scenario = presetById('god-forces')!.scenario();
    scenario.optimizer = { ...scenario.optimizer, method: 'gd', stepSize: 0.001 };
    solver.handle(configure(1, scenario));
    for (let k = 0; k < 3; k++) solver.handle({ type: 'step' });
    time.advance(400);
    const l = landscapes(messages).at(-1)!;
    expect(l.mode).toBe('slice');
    expect(l.axes).toEqual(['d1', 'd2']);
    expect(l.note).toMatch(/step/);
    expect(l.path.length).toBe(8);
    // The slice goes through the iterate it was made at: that iterate is at (0, 0).
    const at = l.iteration - l.pathFrom;
    expect(l.path[2 * at]).toBeCloseTo(0, 12);
    expect(l.path[2 * at + 1]).toBeCloseTo(0, 12);
    expect(l.side * l.side * scenario.steps).toBeLessThanOrEqual(LANDSCAPE_MAX_STEPS);
  });
});
