/**
 * The discontinuity lab in the worker (src/worker/sliceJob.ts) driven through the solver with a fake
 * clock and scheduler: slices only while the lab is on, through the run's current iterate, the latest
 * request wins, and each frame's gradient check names its case. Numbers are the lecture's: at
 * iteration 0 u = (1, 40), phi = 100.84, g = (-126, 129.6); at iteration 1 u = (2.26, 38.704).
 */
import { afterEach, describe, expect, test } from 'vitest';
import { lectureScenario } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import type { Frame, FromWorker, PortLike, SliceFrame, ToWorker } from '../../src/worker/protocol.ts';
import { createSolver } from '../../src/worker/solver.ts';
import type { Solver } from '../../src/worker/solver.ts';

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

function configure(runId: number, scenario: Scenario): ToWorker {
  return {
    type: 'configure',
    runId,
    scenario,
    warmStart: null,
    playing: false,
    speed: 'max',
    sensitivities: null,
  };
}

const slices = (m: FromWorker[]): SliceFrame[] => m.filter((x): x is SliceFrame => x.type === 'sliceResult');
const frames = (m: FromWorker[]): Frame[] => m.filter((x): x is Frame => x.type === 'frame');

describe('slice message', () => {
  test('only while on; through the current iterate; the latest request and run win', () => {
    const { time, messages, solver } = setup();
    solver.handle(configure(1, lectureScenario()));
    time.advance(300);
    expect(slices(messages)).toHaveLength(0);
    solver.handle({
      type: 'slice',
      request: { on: true, direction: { kind: 'gradient' }, zoom: 1, requestId: 1 },
    });
    time.advance(50);
    const s0 = slices(messages).at(-1)!;
    expect(s0.runId).toBe(1);
    expect(s0.requestId).toBe(1);
    expect(s0.iteration).toBe(0);
    expect(s0.phi0).toBeCloseTo(100.84, 10);
    expect(s0.gradientNorm).toBeCloseTo(Math.hypot(126, 129.6), 10);
    expect(s0.s.length).toBe(41);
    expect(s0.hasContacts).toBe(false);
    expect(s0.summary.counts.agree).toBe(41);
    expect(s0.changes).toEqual([]);
    // phi(s) = 100.84 + |g| s + 81 s² (the lecture is quadratic in u).
    for (let k = 0; k < 41; k++) {
      const s = s0.s[k]!;
      expect(s0.phi[k]).toBeCloseTo(100.84 + s0.gradientNorm * s + 81 * s * s, 8);
    }
    // One step: the slice follows the iterate (after its interval).
    solver.handle({ type: 'step' });
    time.advance(400);
    const s1 = slices(messages).at(-1)!;
    expect(s1.iteration).toBe(1);
    expect(s1.phi0).toBeCloseTo(38.762896, 9);
    // Along control 2 (v0y): d = e_2, slope at s = 0 is dphi/du_2 = -80.352.
    solver.handle({
      type: 'slice',
      request: { on: true, direction: { kind: 'control', index: 1 }, zoom: 1, requestId: 2 },
    });
    time.advance(50);
    const s2 = slices(messages).at(-1)!;
    expect(s2.requestId).toBe(2);
    expect(s2.directionUsed).toBe('control');
    expect(s2.controlName).toBe('v0y');
    expect(s2.slope0).toBeCloseTo(-80.352, 9);
    // A control that does not exist falls back to the gradient, saying so.
    solver.handle({
      type: 'slice',
      request: { on: true, direction: { kind: 'control', index: 7 }, zoom: 1, requestId: 3 },
    });
    time.advance(50);
    const s3 = slices(messages).at(-1)!;
    expect(s3.directionUsed).toBe('gradient');
    expect(s3.note).toMatch(/control 8 does not exist/);
    // Off: nothing more, whatever happens.
    solver.handle({
      type: 'slice',
      request: { on: false, direction: { kind: 'gradient' }, zoom: 1, requestId: 4 },
    });
    const count = slices(messages).length;
    solver.handle({ type: 'step' });
    time.advance(500);
    expect(slices(messages)).toHaveLength(count);
    // A new run while on: its slice comes at once, of the new run.
    solver.handle({
      type: 'slice',
      request: { on: true, direction: { kind: 'gradient' }, zoom: 2, requestId: 5 },
    });
    const moved = lectureScenario();
    moved.keyframes[0]!.position = [20, 3];
    solver.handle(configure(2, moved));
    time.advance(50);
    const s5 = slices(messages).at(-1)!;
    expect(s5.runId).toBe(2);
    expect(s5.requestId).toBe(5);
    expect(s5.halfWidth).toBeCloseTo(2 * 4.1, 12);
  });

  test('frames carry the gradient check case: the lecture agrees', () => {
    const { time, messages, solver } = setup();
    solver.handle(configure(1, lectureScenario()));
    time.advance(50);
    const f = frames(messages).at(-1)!;
    expect(f.gradientChecks.length).toBe(2);
    expect(f.checkCase).toBe('agree');
  });
});
