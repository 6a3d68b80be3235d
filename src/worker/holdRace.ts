/**
 * The hold's race: when the pointer rests after a drag, the run for the held target starts from the
 * drag's last iterate (a warm start), which is what makes a drag follow the pointer. But a long drag
 * with no effort term leaves the controls wherever the moving targets pulled them, and on a chaotic
 * system (a rope swinging freely) that can be a place where the objective is so rough that the
 * optimizer needs thousands of iterations, or stalls, where a start from the initial guess meets the
 * same keyframe in a dozen (docs/performance.md has the rope's figures).
 *
 * So a run retargeted from the one before (a drag move) that is still going after
 * `raceAfterIterations` and `raceAfterMs` (the pointer rests), and whose objective fell by less than
 * a factor `raceProgressFactor` over its last `raceProgressIterations` iterations (it is stuck, as the
 * rope's is: 2 % in 10), races a rival: the same scenario started cold from the initial guess, in a
 * problem and optimizer of its own, iterating in every other slice of the worker's time. Nothing of
 * the rival is shown. When its objective drops below the run's, the rival becomes the run (same run
 * id, its iteration numbered on from the run's, so the page sees one run improve); when it stops
 * first, or has spent `raceIterations` without doing better, it is dropped and the run goes on alone.
 * It is dropped too once it has had `raceBehindAfterIterations` iterations or more and is not below
 * what the run had after as many of its own: at equal work the warm start has done at least as well,
 * and every further slice of the rival's would halve the run's speed for nothing (the smoke at
 * n = 64, N = 60, where an iteration takes a good part of a second and the warm start after a drag
 * is no worse than a cold one). The run's objective at each of its iterations is kept here for that
 * (`record`). At most one race per run, only at full speed (at a teaching pace each shown iteration
 * is the point), and only when two runs of the scenario fit in LIMITS.maxRunBytes. */
import { LIMITS, Problem, createOptimizer, runSize } from '../core/index.ts';
import type { Scenario } from '../core/index.ts';
import type { Run } from './run.ts';
import { newRun } from './run.ts';
import type { SolverSettings } from './settings.ts';

/** What a rival's slice came to. */
export type RaceOutcome = 'running' | 'won' | 'dropped';

/** Whether two runs of the scenario stay within LIMITS.maxRunBytes (the race's second run). */
export function raceFits(s: Scenario): boolean {
  const size = runSize(s);
  return 2 * (size.tapeBytes + size.controlBytes) <= LIMITS.maxRunBytes;
}

export class HoldRace {
  /** The cold rival of the current run, or null. */
  rival: Run | null = null;
  /** Whether the next slice is the rival's. */
  private rivalsTurn = false;
  /** The current run's objective after k of its iterations, k = 0..raceIterations (NaN: not yet). */
  private readonly runObjectives: Float64Array;

  constructor(private readonly settings: SolverSettings) {
    this.runObjectives = new Float64Array(settings.raceIterations + 1).fill(NaN);
  }

  /** A new run: any race of the one before is over. */
  reset(): void {
    this.rival = null;
    this.rivalsTurn = false;
    this.runObjectives.fill(NaN);
  }

  /** The current run's objective after `iteration` of its iterations (the solver calls this for each). */
  record(iteration: number, objective: number): void {
    if (iteration >= 0 && iteration < this.runObjectives.length) this.runObjectives[iteration] = objective;
  }

  /**
   * Whether the run's objective fell by at least raceProgressFactor over its last
   * raceProgressIterations iterations: it is getting on, and a cold rival would only halve its speed.
   */
  private progressing(o: Run['optimizer']): boolean {
    const back = o.iteration - this.settings.raceProgressIterations;
    if (back < 0 || back >= this.runObjectives.length) return false;
    const before = this.runObjectives[back]!;
    return before >= this.settings.raceProgressFactor * o.objective;
  }

  /**
   * Starts a race for r when it is due (see the file's header); `scenario` is r's (its targets as
   * they are now), t the solver's clock (ms), `onSweep` the progress hook every problem of the worker
   * reports to.
   */
  maybeStart(r: Run, scenario: Scenario, fullSpeed: boolean, t: number, onSweep: () => void): void {
    if (this.rival !== null || r.raced || !r.retargeted || !fullSpeed) return;
    const o = r.optimizer;
    if (o.stopReason !== null || o.iteration < this.settings.raceAfterIterations) return;
    if (t - r.startedAt < this.settings.raceAfterMs) return;
    // Not yet: the run is getting on by itself (the check is made again in later slices).
    if (this.progressing(o)) return;
    r.raced = true;
    if (!raceFits(scenario)) return;
    const problem = new Problem(scenario);
    problem.onSweep = onSweep;
    const optimizer = createOptimizer(problem, problem.initialControls(), scenario.optimizer);
    this.rival = newRun(
      r.runId,
      problem,
      optimizer,
      this.settings.figureIterations,
      this.settings.figurePoints,
    );
    this.rivalsTurn = true;
  }

  /** Whether the coming slice is the rival's (alternating with the run's while a race is on). */
  takeTurn(): boolean {
    if (this.rival === null) return false;
    this.rivalsTurn = !this.rivalsTurn;
    return !this.rivalsTurn;
  }

  /**
   * The rival iterates until `deadline` (the clock `now`, at least one iteration), then is judged
   * against r: 'won' when its objective is below r's (the caller makes it the run: promote), 'dropped'
   * when it stopped or spent its iterations without that, or when after raceBehindAfterIterations or
   * more it is not below what r had after as many iterations, else 'running'.
   */
  slice(r: Run, now: () => number, deadline: number): RaceOutcome {
    const c = this.rival;
    if (c === null) return 'dropped';
    const o = c.optimizer;
    do o.step();
    while (o.stopReason === null && now() < deadline);
    if (Number.isFinite(o.objective) && o.objective < r.optimizer.objective) return 'won';
    const k = Math.min(o.iteration, this.runObjectives.length - 1);
    const behind =
      o.iteration >= this.settings.raceBehindAfterIterations && !(o.objective < this.runObjectives[k]!);
    if (o.stopReason !== null || o.iteration >= this.settings.raceIterations || behind) {
      this.rival = null;
      return 'dropped';
    }
    return 'running';
  }

  /**
   * The winning rival as the run: r's run id and bookkeeping, its iteration numbered on from r's (the
   * switch counts as one update of the run, so the page's history of the run only goes forward).
   * The race is over.
   */
  promote(r: Run): Run {
    const c = this.rival!;
    this.rival = null;
    const o = c.optimizer;
    o.iteration = o.shownIteration = r.optimizer.iteration + 1;
    c.version = r.version + 1;
    c.sentVersion = r.sentVersion;
    c.framesSent = r.framesSent;
    c.recordedIteration = o.iteration;
    c.holdFirstFrame = false;
    c.retargeted = r.retargeted;
    c.startedAt = r.startedAt;
    c.progressSentAt = r.progressSentAt;
    c.raced = true;
    return c;
  }
}
