/**
 * When the hold's race (src/worker/holdRace.ts) starts and when its rival is dropped, on the
 * lecture's point mass (fixed-step GD multiplies the error by -0.62 per iteration: phi falls by a
 * factor 0.3844 each): a warm run that is getting on by itself (its objective fell by more than
 * raceProgressFactor over its last raceProgressIterations iterations) races nothing, a stuck one
 * does; and a cold rival that after raceBehindAfterIterations iterations is not below what the run
 * had after as many is dropped at once instead of halving the run's speed for up to raceIterations.
 * (The rope's stuck warm start, where the race wins, is tests/unit/holdRace.test.ts.)
 */
import { describe, expect, it } from 'vitest';
import { Problem, createOptimizer, lectureScenario } from '../../src/core/index.ts';
import { HoldRace } from '../../src/worker/holdRace.ts';
import { newRun } from '../../src/worker/run.ts';
import type { Run } from '../../src/worker/run.ts';
import { SOLVER_SETTINGS } from '../../src/worker/settings.ts';

const settings = SOLVER_SETTINGS;
const ITERATIONS = settings.raceAfterIterations + 5;

/** A drag's run of the lecture, retargeted, `ITERATIONS` iterations in, each recorded in `race`. */
function heldRun(race: HoldRace): Run {
  const s = lectureScenario();
  const problem = new Problem(s);
  const optimizer = createOptimizer(problem, problem.initialControls(), s.optimizer);
  const r = newRun(1, problem, optimizer, 4, 100);
  r.retargeted = true;
  r.startedAt = 0;
  race.record(0, optimizer.objective);
  for (let k = 0; k < ITERATIONS; k++) {
    optimizer.step();
    race.record(optimizer.iteration, optimizer.objective);
  }
  expect(optimizer.stopReason).toBeNull();
  return r;
}

const noop = (): void => {};
const START_MS = settings.raceAfterMs + 1;

describe("the hold's race", () => {
  it('does not start while the run is getting on by itself (a factor 0.3844 per iteration)', () => {
    const race = new HoldRace(settings);
    const r = heldRun(race);
    race.maybeStart(r, lectureScenario(), true, START_MS, noop);
    expect(race.rival).toBeNull();
    expect(r.raced).toBe(false);
  });

  it("starts for a stuck run, and drops a rival that is behind the run's own record at equal work", () => {
    const race = new HoldRace(settings);
    const r = heldRun(race);
    // The same run, recorded as stuck: its objective barely fell over every iteration.
    const phi = r.optimizer.objective;
    for (let k = 0; k <= r.optimizer.iteration; k++)
      race.record(k, phi * (1 + 0.001 * (r.optimizer.iteration - k)));
    race.maybeStart(r, lectureScenario(), true, START_MS, noop);
    expect(race.rival).not.toBeNull();
    expect(r.raced).toBe(true);
    // One rival iteration per slice (a deadline already past). The cold rival's objective after k
    // iterations is 100.84 x 0.3844^k: above the run's record phi (1 + ...) ~ 4e-9 until k = 25, so
    // it is running for k < raceBehindAfterIterations and dropped at k = raceBehindAfterIterations.
    const outcomes: string[] = [];
    for (let k = 1; k <= settings.raceBehindAfterIterations; k++)
      outcomes.push(race.slice(r, () => 0, -Infinity));
    const running: string[] = Array.from({ length: settings.raceBehindAfterIterations - 1 }, () => 'running');
    expect(outcomes).toEqual([...running, 'dropped']);
    expect(race.rival).toBeNull();
  });

  it('a rival ahead of the run wins (it is compared with the run now, before the record)', () => {
    const race = new HoldRace(settings);
    const r = heldRun(race);
    // A run stuck far above the optimum: its objective now (and on record) 1.0.
    r.optimizer.objective = 1;
    for (let k = 0; k <= r.optimizer.iteration; k++) race.record(k, 1);
    race.maybeStart(r, lectureScenario(), true, START_MS, noop);
    const outcomes: string[] = [];
    for (let k = 0; k < 10 && (outcomes.length === 0 || outcomes[outcomes.length - 1] === 'running'); k++)
      outcomes.push(race.slice(r, () => 0, -Infinity));
    // 100.84 x 0.3844^5 = 0.84 < 1: the rival wins at its fifth iteration.
    expect(outcomes).toEqual(['running', 'running', 'running', 'running', 'won']);
  });
});
