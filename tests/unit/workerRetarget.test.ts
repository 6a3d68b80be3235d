/**
 * The worker's answer to a drag move: a `configure` that only moves a target keeps the run's Problem
 * and optimizer (Problem.retarget + Optimizer.restart, no allocation proportional to N), and
 * warmStart 'previous' starts from the worker's own iterate. Checked with the lecture's numbers on a
 * synchronous fake port and clock.
 */
import { afterEach, expect, test, vi } from 'vitest';
import { Optimizer, Problem, StabilityEstimator, lectureScenario } from '../../src/core/index.ts';
import type { Scenario, StopReason } from '../../src/core/index.ts';
import type { Frame, FromWorker, PortLike, ToWorker } from '../../src/worker/protocol.ts';
import { SOLVER_SETTINGS, createSolver } from '../../src/worker/solver.ts';
import { FakeTime } from './workerHarness.ts';

afterEach(() => vi.restoreAllMocks());

function harness(): { send(m: ToWorker): void; frames(): Frame[] } {
  const messages: FromWorker[] = [];
  let t = 0;
  const port: PortLike = {
    postMessage: (m: FromWorker) => {
      messages.push(m);
      // Acknowledge at once, as the UI does after drawing.
      if (m.type === 'frame') queueMicrotask(() => solver.handle({ type: 'ack', frameId: m.frameId }));
    },
  };
  const solver = createSolver(port, { now: () => (t += 0.001), schedule: () => () => undefined });
  return {
    send: (m) => solver.handle(m),
    frames: () => messages.filter((m): m is Frame => m.type === 'frame'),
  };
}

const configure = (
  runId: number,
  scenario: Scenario,
  warmStart: Extract<ToWorker, { type: 'configure' }>['warmStart'],
): ToWorker => ({
  type: 'configure',
  runId,
  scenario,
  warmStart,
  playing: false,
  speed: 'max',
  sensitivities: null,
});

test("a target move reuses the run's Problem, and 'previous' warm-starts from the worker's iterate", async () => {
  const retarget = vi.spyOn(Problem.prototype, 'retarget');
  const h = harness();
  h.send(configure(1, lectureScenario(), null));
  h.send({ type: 'step' }); // iteration 1: u = (2.26, 38.704), objective 38.762896
  await Promise.resolve();
  const moved = lectureScenario();
  moved.keyframes[0]!.position = [20, 0];
  h.send(configure(2, moved, 'previous'));
  expect(retarget).toHaveBeenCalledTimes(1);
  expect(retarget.mock.results[0]!.value).toBe(true);
  await Promise.resolve();
  const f = h.frames().filter((x) => x.runId === 2);
  expect(f.length).toBeGreaterThan(0);
  const first = f[0]!;
  expect(first.iteration).toBe(0);
  // From u = (2.26, 38.704): x_9 = 9 * 2.26 = 20.34, y_9 = -4.464 (lecture); against (20, 0):
  // phi = 0.34^2 + 4.464^2 = 20.042896.
  expect(first.controls[0]).toBeCloseTo(2.26, 12);
  expect(first.controls[1]).toBeCloseTo(38.704, 12);
  expect(first.objective).toBeCloseTo(20.042896, 9);
});

test('a change beyond the targets builds a new Problem; a cold configure starts from the initial guess', async () => {
  const h = harness();
  h.send(configure(1, lectureScenario(), null));
  h.send({ type: 'step' });
  await Promise.resolve();
  const longer = lectureScenario();
  longer.steps = 10;
  const retarget = vi.spyOn(Problem.prototype, 'retarget');
  h.send(configure(2, longer, null));
  expect(retarget.mock.results[0]!.value).toBe(false);
  await Promise.resolve();
  const first = h.frames().filter((x) => x.runId === 2)[0]!;
  expect(Array.from(first.controls)).toEqual([1, 40]);
  expect(first.trajectory.length).toBe(4 * 11);
});

/** The lecture with its target moved right by dx and a step so small that no run converges here. */
const slow = (dx: number): Scenario => {
  const s = lectureScenario();
  s.keyframes[0]!.position = [s.keyframes[0]!.position[0] + dx, s.keyframes[0]!.position[1]];
  s.optimizer = { ...s.optimizer, stepSize: 1e-7, maxIterations: 1_000_000 };
  return s;
};

/** A run of s playing at full speed, as a drag move sends it (warm 'previous') or a first run (null). */
const play = (runId: number, s: Scenario, warm: 'previous' | null): ToWorker => ({
  type: 'configure',
  runId,
  scenario: s,
  warmStart: warm,
  playing: true,
  speed: 'max',
  sensitivities: null,
});

test("a drag's runs skip the checks and the stability estimate while young, keep the curvature, and the last run checks again", () => {
  const time = new FakeTime(0.01); // every clock read takes 10 µs: the work takes time
  const frames: Frame[] = [];
  const port: PortLike = {
    postMessage: (m: FromWorker) => {
      if (m.type !== 'frame') return;
      frames.push(m);
      time.schedule(() => solver.handle({ type: 'ack', frameId: m.frameId }), 1);
    },
  };
  const solver = createSolver(port, { now: time.now, schedule: time.schedule });
  const limit = vi.spyOn(StabilityEstimator.prototype, 'limit');
  // The cross-checks are the other two gradient methods, asked for by name.
  const evaluate = vi.spyOn(Problem.prototype, 'valueAndGradient');
  const checks = (): number => evaluate.mock.calls.filter((c) => c[2] !== undefined).length;
  solver.handle(play(1, slow(0), null));
  time.advance(1000);
  const limitsBefore = limit.mock.calls.length;
  const checksBefore = checks();
  expect(limitsBefore).toBeGreaterThan(0);
  expect(checksBefore).toBeGreaterThan(0);
  const restart = vi.spyOn(Optimizer.prototype, 'restart');
  // A drag: a move every display frame for a second.
  for (let k = 1; k <= 60; k++) {
    solver.handle(play(1 + k, slow(0.01 * k), 'previous'));
    time.advance(16);
  }
  expect(limit.mock.calls.length).toBe(limitsBefore);
  expect(checks()).toBe(checksBefore);
  expect(restart).toHaveBeenCalledTimes(60);
  expect(restart.mock.calls.every((c) => c[0] === null && c[1] === 'curvature')).toBe(true);
  expect(frames.filter((f) => f.runId > 1 && f.iteration > 0).length).toBeGreaterThan(30);
  // Held still: the last run outlives the intervals and is checked again.
  time.advance(1000);
  expect(limit.mock.calls.length).toBeGreaterThan(limitsBefore);
  expect(checks()).toBeGreaterThan(checksBefore);
  solver.dispose();
});

test("after a drag move's first progress frame the run waits dragWaitMs for the next move, then goes on at full speed; a run of its own never waits", () => {
  const time = new FakeTime(0.01);
  const frames: { runId: number; iteration: number; at: number }[] = [];
  const port: PortLike = {
    postMessage: (m: FromWorker) => {
      if (m.type !== 'frame') return;
      frames.push({ runId: m.runId, iteration: m.iteration, at: time.t });
      time.schedule(() => solver.handle({ type: 'ack', frameId: m.frameId }), 1);
    },
  };
  const solver = createSolver(port, { now: time.now, schedule: time.schedule });
  // When each iteration ran (the restart's evaluation is not one: it calls `evaluate`, not `step`).
  const steps: number[] = [];
  const step: (this: Optimizer) => StopReason | null = Reflect.get(Optimizer.prototype, 'step');
  vi.spyOn(Optimizer.prototype, 'step').mockImplementation(function (this: Optimizer) {
    steps.push(time.t);
    return step.call(this);
  });
  const wait = SOLVER_SETTINGS.dragWaitMs;
  const stepsIn = (from: number, to: number): number => steps.filter((t) => t > from && t < to).length;
  solver.handle(play(1, slow(0), null));
  time.advance(200);
  const own = frames.find((f) => f.runId === 1 && f.iteration > 0)!;
  expect(stepsIn(own.at, own.at + wait)).toBeGreaterThan(0);
  solver.handle(play(2, slow(0.5), 'previous'));
  time.advance(200);
  const first = frames.find((f) => f.runId === 2 && f.iteration > 0)!;
  expect(first).toBeDefined();
  // Nothing between that frame and the end of the wait (the clock ticks 10 µs per read: the frame's
  // own reads take a few of them), then iterations again, and frames with them.
  expect(stepsIn(first.at + 0.5, first.at + wait - 0.5)).toBe(0);
  expect(stepsIn(first.at + wait, first.at + 2 * wait)).toBeGreaterThan(0);
  expect(frames.some((f) => f.runId === 2 && f.at > first.at + wait)).toBe(true);
  solver.dispose();
});
