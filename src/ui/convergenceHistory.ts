/**
 * The convergence chart's data, kept two ways (both bounded):
 *  - `run`: the current run only (since the last drag or edit), by the run's own iteration 0, 1, 2, …,
 *    so the chart's last point and the readout's "Iteration (of this run)" are the same number;
 *  - `all`: everything since the page was opened, one iteration after another (each run continues the
 *    count where the previous one was left), with `runStarts` marking where each run began.
 * A series keeps every `stride`-th iteration and doubles the stride when it holds more than
 * `maxPoints`, so memory stays O(maxPoints) however long the page is open; the run starts are thinned
 * the same way (every other one dropped past `maxMarks`).
 */

/** Objective and gradient norm by iteration, thinned as it grows. */
export class Series {
  iterations: number[] = [];
  objective: number[] = [];
  gradientNorm: number[] = [];
  /**
   * Changes whenever points are removed (clear, thinning), so a view that appended the first n points
   * knows whether it can append the rest or must redraw.
   */
  generation = 0;
  /** Keep every `stride`-th iteration (doubles each time the buffer fills). */
  private stride = 1;

  constructor(private readonly maxPoints: number) {}

  get length(): number {
    return this.iterations.length;
  }

  get last(): number {
    return this.iterations.length > 0 ? this.iterations[this.iterations.length - 1]! : -1;
  }

  clear(): void {
    this.iterations = [];
    this.objective = [];
    this.gradientNorm = [];
    this.stride = 1;
    this.generation++;
  }

  /** Appends iteration `it` (ignored when not after the last one, or off the stride). */
  push(it: number, objective: number, gradientNorm: number): void {
    if (it <= this.last || it % this.stride !== 0) return;
    this.iterations.push(it);
    this.objective.push(objective);
    this.gradientNorm.push(gradientNorm);
    if (this.iterations.length > this.maxPoints) {
      this.stride *= 2;
      const keep = (_: number, i: number): boolean => this.iterations[i]! % this.stride === 0;
      this.objective = this.objective.filter(keep);
      this.gradientNorm = this.gradientNorm.filter(keep);
      this.iterations = this.iterations.filter((i) => i % this.stride === 0);
      this.generation++;
    }
  }
}

export class ConvergenceHistory {
  /** The current run, by its own iteration. */
  readonly run: Series;
  /** Since the page was opened, by cumulative iteration. */
  readonly all: Series;
  /** Cumulative iteration at which each run began (oldest first; thinned past maxMarks). */
  runStarts: number[] = [];
  /** Changes when runStarts loses entries (thinning), like Series.generation. */
  marksGeneration = 0;
  /** Run whose iterations are being recorded, and where it began in the cumulative count. */
  private runId = -1;
  private runOffset = 0;
  /** The last cumulative iteration taken in (kept or thinned away: the next run continues after it). */
  private lastCumulative = -1;

  constructor(
    maxPoints: number,
    private readonly maxMarks: number,
  ) {
    this.run = new Series(maxPoints);
    this.all = new Series(maxPoints);
  }

  /** The run being recorded (-1 before the first frame). */
  get currentRun(): number {
    return this.runId;
  }

  /** Takes in one frame's iterations of run `runId`: a new run id starts a new run. */
  append(runId: number, its: ArrayLike<number>, obj: ArrayLike<number>, gn: ArrayLike<number>): void {
    if (runId !== this.runId) {
      this.runId = runId;
      this.runOffset = this.lastCumulative + 1;
      this.run.clear();
      this.runStarts.push(this.runOffset);
      if (this.runStarts.length > this.maxMarks) {
        this.runStarts = this.runStarts.filter((_, i) => i % 2 === 1 || i === this.runStarts.length - 1);
        this.marksGeneration++;
      }
    }
    for (let i = 0; i < its.length; i++) {
      this.run.push(its[i]!, obj[i]!, gn[i]!);
      const it = its[i]! + this.runOffset;
      this.all.push(it, obj[i]!, gn[i]!);
      if (it > this.lastCumulative) this.lastCumulative = it;
    }
  }
}
