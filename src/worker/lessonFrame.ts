/**
 * The lesson panel's part of a frame: the lecture's numbers at the current iterate (core/lesson.ts)
 * and the predicted arc of the last step (one tangent pass, on buffers allocated once per run). The
 * solver calls `extras` when it sends a frame; nothing here runs per iteration.
 *
 * Cost. Both take a few O(N) passes (a simulation, a tangent pass, two sensitivity sweeps): about ten
 * microseconds on the lecture, a few tenths of a second at N = 10⁵ on a loaded machine. While the run
 * plays they are recomputed only after `costFactor` times their own last cost has passed, so they take
 * at most about 1/costFactor of the worker's time (the frame then leaves the fields out and the UI
 * keeps the last ones, which name their iteration); and the predicted arc goes with playing frames
 * only while it costs under `predictionBudgetMs` (a dashed arc fresh one frame in fifty would blink).
 * Paused or stepping, every frame carries fresh numbers and the prediction, and so does a stopped
 * run's frame, its last: paced out, it left the lesson and the predicted arc at an older iterate for
 * good (a drag's last run converging in its first slice, just after the run before had sent numbers).
 */
import {
  ArcPrediction,
  hasLesson,
  isLinearModel,
  lessonNumbers,
  maxPositionGap,
  simulate,
} from '../core/index.ts';
import type { LessonNumbers, Optimizer, Problem } from '../core/index.ts';
import type { Frame, LessonRequest, PredictedArc } from './protocol.ts';
import { finite } from './protocol.ts';

export const LESSON_SETTINGS = {
  /** While playing, the lesson waits at least this many times its own last cost between two computations. */
  costFactor: 20,
  /** While playing, the predicted arc is sent only while it costs at most this many ms (a third of
   * the lecture's 16 ms display frame is far above its microseconds; N = 10⁵ is far above this). */
  predictionBudgetMs: 1,
};

/** The lesson's fields of a frame: both absent when not recomputed this time. */
export type LessonExtras = Pick<Frame, 'lesson' | 'predicted'>;

export class LessonFrames {
  /** What the UI asked for (kept across runs), or null: nothing is computed. */
  request: LessonRequest | null = null;
  private readonly now: () => number;
  private lastTime = -Infinity;
  /** Wall time in ms of the last lesson numbers and of the last prediction (0: not measured yet). */
  private lessonCostMs = 0;
  private predictionCostMs = 0;
  /** When the prediction was last computed (the retry clock of one found over budget). */
  private lastPredictionTime = -Infinity;
  private prediction: ArcPrediction | null = null;
  private predictionProblem: Problem | null = null;
  /** The problem shape the costs were measured on (steps and controls). */
  private costShape = '';

  constructor(now: () => number) {
    this.now = now;
  }

  /**
   * Forces the next frame to carry fresh numbers (a new request). A new run does not: during a drag
   * every move starts one, and at large N the lesson would then cost more than the run itself; a new
   * problem shape resets the measured costs instead, so its first frame is fresh.
   */
  invalidate(): void {
    this.lastTime = -Infinity;
  }

  /**
   * The lesson numbers and predicted arc at the optimizer's iterate, or {} when not due. Leaves the
   * trajectory of some controls in the problem: the caller simulates the iterate afterwards.
   */
  extras(
    problem: Problem,
    o: Optimizer,
    stabilityLimit: number | null,
    playing: boolean,
    t: number,
  ): LessonExtras {
    const req = this.request;
    if (req === null) return { lesson: null, predicted: null };
    const shape = `${problem.steps}|${problem.nu}|${problem.system.id}|${isLinearModel(problem)}`;
    if (shape !== this.costShape) {
      this.costShape = shape;
      this.lessonCostMs = 0;
      this.predictionCostMs = 0;
    }
    // Paced only while the run goes on (the header: a stopped run's frame is its last).
    const live = playing && o.stopReason === null;
    if (live && t - this.lastTime < LESSON_SETTINGS.costFactor * this.lessonCostMs) return {};
    this.lastTime = t;
    const settings = problem.scenario.optimizer;
    const hasPrevious = o.iteration > 0;
    const t0 = this.now();
    // The lesson's numbers are the lecture's (the point mass); another system has the prediction only.
    const lesson = hasLesson(problem)
      ? sanitize(
          lessonNumbers(problem, o.u, {
            iteration: o.iteration,
            focusStep: req.focusStep,
            gradient: o.gradient,
            method: settings.method,
            stepSize: settings.stepSize,
            previousControls: hasPrevious ? o.previousU : null,
            stabilityLimit,
          }),
        )
      : null;
    const t1 = this.now();
    this.lessonCostMs = t1 - t0;
    let predicted: PredictedArc | null = null;
    // Over budget once is not over budget for good: one measurement taken while the machine was busy
    // elsewhere (a GC, another process) would otherwise keep the lecture's dashed arc away for the
    // rest of the run. An over-budget prediction is measured again after `costFactor` times its cost.
    const budget = LESSON_SETTINGS.predictionBudgetMs;
    const remeasure = t - this.lastPredictionTime >= LESSON_SETTINGS.costFactor * this.predictionCostMs;
    const affordable = !live || this.predictionCostMs <= budget || remeasure;
    if (req.predicted && hasPrevious && affordable) {
      if (this.predictionProblem !== problem) {
        this.prediction = new ArcPrediction(problem);
        this.predictionProblem = problem;
      }
      const trajectory = this.prediction!.predict(o.previousU, o.u).slice();
      const actual = simulate(problem, o.u);
      const model = problem.model;
      const maxGap = maxPositionGap(trajectory, actual, model.nx, model.bodies[model.defaultBody]!);
      for (let i = 0; i < trajectory.length; i++) trajectory[i] = finite(trajectory[i]!);
      this.predictionCostMs = this.now() - t1;
      this.lastPredictionTime = t;
      // Still over budget while playing: a measurement only (a lone fresh arc among stale ones blinks).
      if (live && this.predictionCostMs > budget) return { lesson };
      predicted = {
        fromIteration: o.iteration - 1,
        trajectory,
        maxGap: finite(maxGap),
        linearModel: isLinearModel(problem),
        nonlinearity: model.nonlinearity ?? '',
      };
    }
    return { lesson, predicted };
  }
}

/** The lesson numbers with every non-finite number replaced by the sentinel (a blown-up iterate). */
export function sanitize(l: LessonNumbers): LessonNumbers {
  const walk = (v: unknown): unknown => {
    if (typeof v === 'number') return finite(v);
    if (Array.isArray(v)) return v.map(walk);
    if (v !== null && typeof v === 'object') {
      const out: Record<string, unknown> = {};
      for (const [k, x] of Object.entries(v)) out[k] = walk(x);
      return out;
    }
    return v;
  };
  return walk(l) as LessonNumbers;
}
