/**
 * Nothing lost when the worker fails: a run whose frames are thinned while it streams (more than
 * THIN_CONTROLS_ABOVE controls) also sends every control as a `checkpoint`, every
 * checkpointIntervalMs of the solver's clock and at once when it stops or pauses; a fresh solver
 * configured from the checkpoint starts at the checkpoint's objective exactly. And the page's one
 * check of the worker's messages (src/ui/workerMessages.ts) takes every real message of the solver
 * and refuses each malformed one with words, never by throwing.
 */
import { afterEach, describe, expect, test } from 'vitest';
import { lectureScenario } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import { THIN_CONTROLS_ABOVE } from '../../src/core/thin.ts';
import type { Checkpoint, Frame, FromWorker, PortLike, ToWorker } from '../../src/worker/protocol.ts';
import { SOLVER_SETTINGS, createSolver } from '../../src/worker/solver.ts';
import type { Solver } from '../../src/worker/solver.ts';
import { readWorkerMessage } from '../../src/ui/workerMessages.ts';
import { FakeTime } from './workerHarness.ts';

const solvers: Solver[] = [];
afterEach(() => {
  while (solvers.length > 0) solvers.pop()!.dispose();
});

/** A solver on a fake clock (each read advances it by tickMs: an iteration takes about 1 ms) whose frames are acked 1 ms later. */
function setup(tickMs = 1): { time: FakeTime; messages: FromWorker[]; at: number[]; solver: Solver } {
  const time = new FakeTime(tickMs);
  const messages: FromWorker[] = [];
  /** The clock when each message went. */
  const at: number[] = [];
  let solver: Solver | null = null;
  const port: PortLike = {
    postMessage(m) {
      messages.push(m);
      at.push(time.t);
      if (m.type === 'frame') time.schedule(() => solver?.handle({ type: 'ack', frameId: m.frameId }), 1);
    },
  };
  solver = createSolver(port, { now: time.now, schedule: time.schedule });
  solvers.push(solver);
  return { time, messages, at, solver };
}

/**
 * The point mass pushed by per-step forces over N = 5,000 steps: 10,000 controls, frames thinned;
 * gradient descent with a small step, so the run streams for many iterations.
 */
function forcesScenario(maxIterations = 20_000): Scenario {
  const s = lectureScenario();
  return {
    ...s,
    steps: 5000,
    dt: 0.002,
    controls: 'forces',
    effort: 1e-3,
    gradient: 'adjoint',
    keyframes: [{ step: 5000, position: [16, 0], velocity: null, weight: 1 }],
    optimizer: { method: 'gd', stepSize: 1e-4, momentum: 0.9, maxIterations },
  };
}

const configure = (
  runId: number,
  scenario: Scenario,
  warmStart: Float64Array | null = null,
): Extract<ToWorker, { type: 'configure' }> => ({
  type: 'configure',
  runId,
  scenario,
  warmStart,
  playing: true,
  speed: 'max',
  sensitivities: null,
});

const checkpoints = (messages: FromWorker[]): Checkpoint[] =>
  messages.filter((m): m is Checkpoint => m.type === 'checkpoint');
const frames = (messages: FromWorker[]): Frame[] => messages.filter((m): m is Frame => m.type === 'frame');

describe('checkpoints', () => {
  test('a thinned run sends every control at most every checkpointIntervalMs, and at its stop', () => {
    const { time, messages, at, solver } = setup();
    const scenario = forcesScenario(3000);
    solver.handle(configure(1, scenario));
    time.advance(10_000);
    const streamed = frames(messages).filter((f) => f.stop === null && f.iteration > 0);
    expect(streamed.length).toBeGreaterThan(0);
    expect(streamed.every((f) => f.thinnedControls !== undefined)).toBe(true);
    const cps = checkpoints(messages);
    expect(cps.length).toBeGreaterThanOrEqual(2);
    for (const c of cps) expect(c.controls.length).toBe(10_000);
    expect(10_000).toBeGreaterThan(THIN_CONTROLS_ABOVE);
    const last = frames(messages).at(-1)!;
    expect(last.stop).not.toBeNull();
    // The stop's checkpoint holds the stopped iterate: the very controls of the (unthinned) last frame.
    const final = cps.at(-1)!;
    expect(final.iteration).toBe(last.iteration);
    expect(final.objective).toBe(last.objective);
    expect(Array.from(final.controls)).toEqual(Array.from(last.controls));
    // While it streamed, checkpoints came every interval of the solver's clock, never more often.
    const times = messages.flatMap((m, i) => (m.type === 'checkpoint' ? [at[i]!] : []));
    for (let k = 1; k < times.length - 1; k++)
      expect(times[k]! - times[k - 1]!).toBeGreaterThanOrEqual(SOLVER_SETTINGS.checkpointIntervalMs);
    expect(times[0]!).toBeLessThan(SOLVER_SETTINGS.checkpointIntervalMs + 100);
  });

  test('a fresh solver configured from a checkpoint starts at its objective, bit for bit', () => {
    const a = setup();
    a.solver.handle(configure(1, forcesScenario()));
    a.time.advance(3500);
    const c = checkpoints(a.messages).at(-1)!;
    expect(c.iteration).toBeGreaterThan(0);
    // The worker "dies" here; a fresh one resumes from the page's copy.
    const b = setup();
    b.solver.handle({ ...configure(2, forcesScenario(), Float64Array.from(c.controls)), playing: false });
    b.time.advance(1);
    const first = frames(b.messages)[0]!;
    expect(first.iteration).toBe(0);
    expect(first.objective).toBe(c.objective);
    const initial = setup();
    initial.solver.handle(configure(3, forcesScenario()));
    initial.time.advance(1);
    expect(c.objective).toBeLessThan(frames(initial.messages)[0]!.objective);
  });

  test('a pause sends one at once; a run of few controls sends none (its frames carry them all)', () => {
    const { time, messages, solver } = setup();
    solver.handle(configure(1, forcesScenario()));
    time.advance(200);
    const before = checkpoints(messages).length;
    solver.handle({ type: 'pause' });
    time.advance(50);
    const cps = checkpoints(messages);
    expect(cps.length).toBe(before + 1);
    expect(cps.at(-1)!.iteration).toBe(frames(messages).at(-1)!.iteration);
    const small = setup();
    small.solver.handle(configure(1, { ...lectureScenario() }));
    small.time.advance(5000);
    expect(checkpoints(small.messages)).toEqual([]);
  });
});

/** A frame that passes the check, to break one field at a time. */
function goodFrame(): Record<string, unknown> {
  const { time, messages, solver } = setup();
  solver.handle(configure(1, lectureScenario()));
  time.advance(5);
  const frame: Record<string, unknown> = { ...frames(messages)[0]! };
  return frame;
}

describe('the page checks every message of the worker (workerMessages.ts)', () => {
  test('every kind of message the solver sends passes', () => {
    const { time, messages, solver } = setup();
    solver.handle(configure(1, forcesScenario(500)));
    time.advance(2000);
    solver.handle({ type: 'pause' });
    const live = frames(messages).at(-1)!;
    solver.handle({
      type: 'recall',
      runId: 1,
      iteration: live.iteration - 1,
      requestId: 1,
      sensitivities: null,
    });
    solver.handle({ type: 'recall', runId: 1, iteration: 0, requestId: 2, sensitivities: null });
    solver.handle(configure(2, { ...lectureScenario(), steps: 0 }));
    time.advance(3000);
    const lecture = setup();
    lecture.solver.handle({ type: 'landscape', on: true });
    lecture.solver.handle({
      type: 'slice',
      request: { on: true, direction: { kind: 'gradient' }, zoom: 1, requestId: 1 },
    });
    lecture.solver.handle({
      ...configure(1, lectureScenario()),
      sensitivities: { col0: 0, ncols: 2, step0: 0, step1: 10 },
    });
    lecture.time.advance(3000);
    const all = [...messages, ...lecture.messages];
    const kinds = new Set(all.map((m) => m.type));
    expect([...kinds].sort()).toEqual([
      'checkpoint',
      'frame',
      'invalid',
      'landscape',
      'recalled',
      'sliceResult',
    ]);
    for (const m of all) expect(readWorkerMessage(m)).toEqual({ ok: true, message: m });
    const error = { type: 'error', runId: 3, message: 'boom' };
    expect(readWorkerMessage(error).ok).toBe(true);
  });

  test('malformed messages are refused with words, never thrown', () => {
    const frame = goodFrame();
    const cases: [unknown, RegExp][] = [
      [null, /the message is null/],
      [undefined, /the message is undefined/],
      [42, /the message is number/],
      [[], /the message is object/],
      [{ type: 'bogus' }, /unknown message type "bogus"/],
      [{ runId: 1 }, /has no type/],
      [{ ...frame, contacts: null }, /frame\.contacts is not a list/],
      [{ ...frame, contacts: [null] }, /frame\.contacts\[0\] is not an object/],
      [{ ...frame, controls: undefined }, /frame\.controls is not a Float64Array/],
      [{ ...frame, gradient: [1, 2] }, /frame\.gradient is not a Float64Array/],
      [{ ...frame, gradient: new Float64Array(3) }, /gradient and frame\.controls differ in length/],
      [{ ...frame, keyframes: 'x' }, /frame\.keyframes is not a list/],
      [{ ...frame, layout: null }, /frame\.layout is not an object/],
      [{ ...frame, layout: { nx: 0, bodies: [] } }, /layout\.nx is not a positive whole number/],
      [{ ...frame, trajectory: new Float64Array(7) }, /not whole states of 4/],
      [{ ...frame, trajectorySteps: new Int32Array(2) }, /trajectorySteps has 2 steps for 10 states/],
      [
        { ...frame, thinnedControls: { indices: new Int32Array(1), count: 2, gradientMaxAbs: 1 } },
        /indices and frame\.controls differ/,
      ],
      [{ ...frame, stop: 3 }, /frame\.stop is not a string or null/],
      [{ ...frame, historyObjective: new Float64Array(5) }, /history arrays differ in length/],
      [
        { ...frame, sensitivities: { window: null, values: new Float64Array(0) } },
        /sensitivities\.window is not an object/,
      ],
      [{ type: 'invalid', runId: 1, errors: null }, /invalid\.errors is not a list/],
      [{ type: 'invalid', runId: 1, errors: { field: 'x' } }, /invalid\.errors is not a list/],
      [{ type: 'invalid', runId: 1, errors: 'steps' }, /invalid\.errors is not a list/],
      [
        { type: 'invalid', runId: 1, errors: [{ field: 'steps' }] },
        /invalid\.errors\[0\]\.message is not a string/,
      ],
      [{ type: 'error', runId: 1 }, /error\.message is not a string/],
      [
        { type: 'checkpoint', runId: 1, iteration: 2, objective: 1, controls: [1, 2] },
        /checkpoint\.controls is not a Float64Array/,
      ],
      [
        {
          type: 'recalled',
          runId: 1,
          requestId: 1,
          iteration: 0,
          recallFrom: 0,
          iterate: { controls: null },
        },
        /recalled\.iterate\.controls/,
      ],
      [{ type: 'landscape', runId: 1 }, /landscape\.mode is not a string/],
      [{ type: 'sliceResult', runId: 1 }, /sliceResult\.requestId is not a number/],
    ];
    for (const [message, words] of cases) {
      let read: ReturnType<typeof readWorkerMessage> | undefined;
      expect(() => (read = readWorkerMessage(message))).not.toThrow();
      expect(read!.ok).toBe(false);
      if (read!.ok) continue;
      expect(read!.problem).toMatch(words);
    }
  });
});
