/**
 * The hold after a long drag (src/worker/holdRace.ts): a rope of 16 particles over 500 steps of god
 * forces, no effort term, dragged through the solver as the page does (200 retargets along a
 * Lissajous path, warm from the worker's iterate, curvature pairs kept, 10 L-BFGS iterations each),
 * is left where the warm-started run for the held target needs 2,878 iterations to bring the tip
 * within 1 mm, while a cold start meets it in 5. With the race the resting run takes the cold start's
 * iterate once it is better and reaches the held target within 200 iterations, as one run
 * whose iterations only go forward.
 */
import { afterEach, beforeAll, expect, test } from 'vitest';
import { ropeAtScaleScenario } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import { loadSystems } from '../../src/core/systems/index.ts';
import type { Frame, FromWorker, PortLike, ToWorker } from '../../src/worker/protocol.ts';
import { SOLVER_SETTINGS, createSolver } from '../../src/worker/solver.ts';
import type { Solver } from '../../src/worker/solver.ts';
import { raceFits } from '../../src/worker/holdRace.ts';
import { FakeTime } from './workerHarness.ts';

beforeAll(async () => {
  await loadSystems();
});

const solvers: Solver[] = [];
afterEach(() => {
  while (solvers.length > 0) solvers.pop()!.dispose();
});

/** The drag's rope: ropeAtScaleScenario at M = 16, N = 500, the tip keyed at the end. */
function rope(target: [number, number]): Scenario {
  const s = ropeAtScaleScenario();
  s.params = { ...s.params, particles: 16 };
  s.steps = 500;
  s.keyframes = [{ step: 500, position: target, velocity: null, weight: 1, body: 15 }];
  return s;
}

/** The rope at scale's target, scaled to the shorter rope (15 springs of 31). */
const CENTRE: [number, number] = [(3 * 15) / 31, (-6 * 15) / 31];
const HELD: [number, number] = [CENTRE[0] + 0.2, CENTRE[1] - 0.1];
const AMPLITUDE = (1.5 * 15) / 31;

const configure = (
  runId: number,
  scenario: Scenario,
  warmStart: Extract<ToWorker, { type: 'configure' }>['warmStart'],
  playing: boolean,
): ToWorker => ({
  type: 'configure',
  runId,
  scenario,
  warmStart,
  playing,
  speed: 'max',
  sensitivities: null,
});

/** A solver on a fake clock (each read advances it 1 ms: an iteration takes about a slice) whose frames are acknowledged 1 ms after they go. */
function setup(): { time: FakeTime; messages: FromWorker[]; solver: Solver } {
  const time = new FakeTime(1);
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

/**
 * A long drag through the solver, as the page sends it: run 1 cold to the centre, then runs 2..201
 * each a retarget along a Lissajous path, warm from the worker's iterate, stepped 10 times.
 */
function drag(solver: Solver): void {
  solver.handle(configure(1, rope(CENTRE), null, false));
  for (let k = 0; k < 100; k++) solver.handle({ type: 'step' });
  for (let m = 0; m < 200; m++) {
    const a = (2 * Math.PI * m) / 13;
    const target: [number, number] = [
      CENTRE[0] + AMPLITUDE * Math.sin(a),
      CENTRE[1] - 0.5 * AMPLITUDE * Math.sin(2 * a),
    ];
    solver.handle(configure(m + 2, rope(target), 'previous', false));
    for (let k = 0; k < 10; k++) solver.handle({ type: 'step' });
  }
}

test('after a long drag the held target is reached: the resting run races a cold start', () => {
  const { time, messages, solver } = setup();
  drag(solver);
  expect(raceFits(rope(HELD))).toBe(true);
  // The held target: a retarget of the drag's last run, playing at full speed.
  solver.handle(configure(202, rope(HELD), 'previous', true));
  const held = (): Frame[] => messages.filter((m): m is Frame => m.type === 'frame' && m.runId === 202);
  const reached = (): Frame | undefined => held().find((f) => f.keyframes[0]!.positionError < 1e-3);
  for (let k = 0; k < 400 && !reached(); k++) time.advance(50);
  const hit = reached();
  expect(hit).toBeDefined();
  expect(hit!.iteration).toBeGreaterThan(SOLVER_SETTINGS.raceAfterIterations);
  // The race starts after raceAfterMs of the fake clock (each read 1 ms: a few dozen iterations).
  expect(hit!.iteration).toBeLessThan(200);
  // One run, improving: its iterations and its convergence history only go forward.
  const its = held().map((f) => f.iteration);
  for (let k = 1; k < its.length; k++) expect(its[k]!).toBeGreaterThanOrEqual(its[k - 1]!);
  expect(messages.some((m) => m.type === 'error')).toBe(false);
});
