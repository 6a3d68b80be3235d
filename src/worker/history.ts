/**
 * The solver's two running tallies, kept between frames: the convergence history of every
 * iteration since the last frame (emptied into the next frame, so the convergence chart misses
 * none), and the iterations-per-second meter over the last window. Both are preallocated and
 * allocation-free on the hot path (a push or a record is a few stores).
 */
import { finite } from './protocol.ts';

/** Growable history of (iteration, objective, gradient norm), emptied into each frame. */
export class History {
  iterations: Float64Array = new Float64Array(64);
  objective: Float64Array = new Float64Array(64);
  gradientNorm: Float64Array = new Float64Array(64);
  count = 0;
  constructor(private readonly limit: number) {}

  push(iteration: number, objective: number, gradientNorm: number): void {
    if (this.count === this.iterations.length) this.makeRoom();
    const n = this.count++;
    this.iterations[n] = iteration;
    this.objective[n] = finite(objective);
    this.gradientNorm[n] = finite(gradientNorm);
  }

  /** Doubles the buffers (amortized O(1), rare), or past the limit keeps every other entry. */
  private makeRoom(): void {
    const n = this.count;
    if (n < this.limit) {
      const grow = (a: Float64Array): Float64Array => {
        const b = new Float64Array(Math.min(2 * a.length, this.limit));
        b.set(a);
        return b;
      };
      this.iterations = grow(this.iterations);
      this.objective = grow(this.objective);
      this.gradientNorm = grow(this.gradientNorm);
      return;
    }
    let w = 0;
    for (let r = 0; r < n; r += 2, w++) {
      this.iterations[w] = this.iterations[r]!;
      this.objective[w] = this.objective[r]!;
      this.gradientNorm[w] = this.gradientNorm[r]!;
    }
    this.count = w;
  }

  /** Fresh copies of the entries since the last take, and empties the history. */
  take(): { iterations: Float64Array; objective: Float64Array; gradientNorm: Float64Array } {
    const n = this.count;
    this.count = 0;
    return {
      iterations: this.iterations.slice(0, n),
      objective: this.objective.slice(0, n),
      gradientNorm: this.gradientNorm.slice(0, n),
    };
  }
}

/**
 * Iterations per second over the last window: a ring of (time, cumulative iterations) samples, at
 * least `minGapMs` apart so the ring of 256 always spans more than the window.
 */
export class RateMeter {
  private readonly times = new Float64Array(256);
  private readonly counts = new Float64Array(256);
  private size = 0;
  private head = 0; // index of the newest sample
  constructor(
    private readonly windowMs: number,
    private readonly minGapMs = 5,
  ) {}

  record(timeMs: number, cumulative: number): void {
    if (this.size > 0 && timeMs - this.times[this.head]! < this.minGapMs) return;
    this.head = (this.head + 1) % 256;
    this.times[this.head] = timeMs;
    this.counts[this.head] = cumulative;
    if (this.size < 256) this.size++;
  }

  /** Iterations in (t - window, t] per second. */
  rate(timeMs: number, cumulative: number): number {
    if (this.size === 0) return 0;
    const start = timeMs - this.windowMs;
    // Newest sample at or before the window start; else the oldest sample and a shorter window.
    let idx = -1;
    for (let s = 0; s < this.size; s++) {
      const i = (this.head - s + 256) % 256;
      if (this.times[i]! <= start) {
        idx = i;
        break;
      }
    }
    // Over the time those iterations really took: a sample long before the window start (a pause,
    // steps seconds apart) would otherwise count all its later iterations as the window's.
    if (idx >= 0)
      return ((cumulative - this.counts[idx]!) * 1000) / Math.max(this.windowMs, timeMs - this.times[idx]!);
    const oldest = (this.head - this.size + 1 + 256) % 256;
    const span = timeMs - this.times[oldest]!;
    return span > 0 ? ((cumulative - this.counts[oldest]!) * 1000) / span : 0;
  }
}
