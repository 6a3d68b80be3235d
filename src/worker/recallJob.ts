/**
 * The history scrubber's job in the solver worker: recompute a kept iterate of the current run on
 * request (`recall`), beside the landscape and slice jobs. Latest wins: one request waits at most,
 * a newer one replaces it, and it is answered at the next wake-up of the loop. The iterate's controls
 * come from the ring of the run's last iterates (iterateRing.ts); an iteration no longer kept, or a
 * request for another run, is answered with `iterate: null`.
 */
import { hasLesson, lessonNumbers } from '../core/index.ts';
import type { FrameBuilder } from './frameBuilder.ts';
import type { IterateRing } from './iterateRing.ts';
import type { LessonFrames } from './lessonFrame.ts';
import { sanitize } from './lessonFrame.ts';
import type { Recalled, ToWorker } from './protocol.ts';
import type { Run } from './run.ts';

export type RecallRequest = Extract<ToWorker, { type: 'recall' }>;

export class RecallJob {
  /** The newest unanswered `recall` (latest wins). */
  private pending: RecallRequest | null = null;

  constructor(
    private readonly ring: IterateRing,
    private readonly builder: FrameBuilder,
    private readonly lesson: LessonFrames,
  ) {}

  request(msg: RecallRequest): void {
    this.pending = msg;
  }

  /** Whether a request waits (the loop wakes at once then). */
  get waiting(): boolean {
    return this.pending !== null;
  }

  /** The answer to the newest request (the kept iterate recomputed), or null when none waits. */
  answer(r: Run | null): Recalled | null {
    const q = this.pending;
    this.pending = null;
    if (!q) return null;
    const ring = this.ring;
    const current = r !== null && r.runId === q.runId;
    const reply: Recalled = {
      type: 'recalled',
      runId: q.runId,
      requestId: q.requestId,
      iteration: q.iteration,
      iterate: null,
      recallFrom: current ? ring.oldest : 0,
    };
    if (r && current && ring.has(q.iteration)) {
      const p = r.problem;
      const u = ring.view(q.iteration).slice();
      reply.iterate = this.builder.iterate(r, u, q.sensitivities, (gradient) => {
        // The lesson's numbers at this iterate too, so the panel follows the scrubber (its update
        // step compares with the iterate before, when that one is still kept).
        const req = this.lesson.request;
        const settings = p.scenario.optimizer;
        return req === null || !hasLesson(p)
          ? null
          : sanitize(
              lessonNumbers(p, u, {
                iteration: q.iteration,
                focusStep: req.focusStep,
                gradient,
                method: settings.method,
                stepSize: settings.stepSize,
                previousControls:
                  q.iteration > 0 && ring.has(q.iteration - 1) ? ring.view(q.iteration - 1).slice() : null,
                stabilityLimit: this.builder.stabilityLimit,
              }),
            );
      });
    }
    return reply;
  }
}
