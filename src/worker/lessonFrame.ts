/**
 * The lesson panel's part of a frame: the lecture's numbers at the current iterate (core/lesson.ts)
 * and the predicted arc of the last step (one tangent pass, on buffers allocated once per run). The
 * solver calls `extras` when it sends a frame; nothing here runs per iteration.
 *
 * Cost. Both take a few O(N) passes (a simulation, a tangent pass, two sensitivity columns). For
 * N up to `freeSteps` they are computed for every frame; beyond, while the run plays, at most every
 * `intervalMs` (the frame then leaves the fields out and the UI keeps the last ones), so at N = 10⁵
 * they take a small share of the worker's time.
 */
import { ArcPrediction, lessonNumbers, maxPositionGap, simulate } from '../core/index.ts';
import type { LessonNumbers, Optimizer, Problem } from '../core/index.ts';
import type { Frame, LessonRequest, PredictedArc } from './protocol.ts';

export const LESSON_SETTINGS = {
  /** Up to this many timesteps the lesson's numbers go with every frame (a few O(N) passes: < 0.2 ms). */
  freeSteps: 20_000,
  /** Beyond, while playing, at most one lesson per this many ms (the panel is read, not watched). */
  intervalMs: 250,
};

/** The lesson's fields of a frame: both absent when not recomputed this time. */
export type LessonExtras = Pick<Frame, 'lesson' | 'predicted'>;

export class LessonFrames {
  /** What the UI asked for (kept across runs), or null: nothing is computed. */
  request: LessonRequest | null = null;
  private lastTime = -Infinity;
  private prediction: ArcPrediction | null = null;
  private predictionProblem: Problem | null = null;

  /** Forces the next frame to carry fresh numbers (a new request, a step, a new run). */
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
    if (
      playing &&
      problem.steps > LESSON_SETTINGS.freeSteps &&
      t - this.lastTime < LESSON_SETTINGS.intervalMs
    )
      return {};
    this.lastTime = t;
    const settings = problem.scenario.optimizer;
    const hasPrevious = o.iteration > 0;
    const lesson = sanitize(
      lessonNumbers(problem, o.u, {
        iteration: o.iteration,
        focusStep: req.focusStep,
        gradient: o.gradient,
        method: settings.method,
        stepSize: settings.stepSize,
        previousControls: hasPrevious ? o.previousU : null,
        stabilityLimit,
      }),
    );
    let predicted: PredictedArc | null = null;
    if (req.predicted && hasPrevious) {
      if (this.predictionProblem !== problem) {
        this.prediction = new ArcPrediction(problem);
        this.predictionProblem = problem;
      }
      const trajectory = this.prediction!.predict(o.previousU, o.u).slice();
      const actual = simulate(problem, o.u);
      const maxGap = maxPositionGap(trajectory, actual);
      for (let i = 0; i < trajectory.length; i++) trajectory[i] = finite(trajectory[i]!);
      predicted = {
        fromIteration: o.iteration - 1,
        trajectory,
        maxGap: finite(maxGap),
        linearModel: problem.model.drag === 0,
      };
    }
    return { lesson, predicted };
  }
}

/** Non-finite numbers never go on the wire (protocol.ts): the overflow sentinel ±Number.MAX_VALUE instead. */
function finite(v: number): number {
  if (Number.isFinite(v)) return v;
  return v < 0 ? -Number.MAX_VALUE : Number.MAX_VALUE;
}

/** The lesson numbers with every non-finite number replaced by the sentinel (a blown-up iterate). */
function sanitize(l: LessonNumbers): LessonNumbers {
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
