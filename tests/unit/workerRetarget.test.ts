/**
 * The worker's answer to a drag move: a `configure` that only moves a target keeps the run's Problem
 * and optimizer (Problem.retarget + Optimizer.restart, no allocation proportional to N), and
 * warmStart 'previous' starts from the worker's own iterate. Checked with the lecture's numbers on a
 * synchronous fake port and clock.
 */
import { afterEach, expect, test, vi } from 'vitest';
import { Problem, lectureScenario } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import type { Frame, FromWorker, PortLike, ToWorker } from '../../src/worker/protocol.ts';
import { createSolver } from '../../src/worker/solver.ts';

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
