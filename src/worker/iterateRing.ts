/**
 * The controls of a run's last iterates, kept so the history scrubber can recompute any of them and
 * the loss landscape can draw the run's path: a ring of `capacity` slots of nu doubles in one
 * preallocated Float64Array. Memory is bounded at every size: capacity = min(maxIterates,
 * floor(maxDoubles / nu)), so the lecture (nu = 2) keeps 2,048 iterates, per-step forces at
 * N = 100,000 (nu = 200,002) keep 20, a run of more than maxDoubles / 2 controls keeps only its
 * newest iterate, and one of more than maxDoubles keeps none (recall then answers `iterate: null`):
 * never more than maxDoubles doubles (LIMITS.maxHistoryRingBytes). The buffer is reused by the next
 * run when it fits, so a drag (a new run per display frame) allocates nothing here. Pushing is a copy
 * of nu doubles, no allocation.
 */

export class IterateRing {
  private buffer = new Float64Array(0);
  /** Controls per iterate. */
  nu = 0;
  /** Iterates kept at most. */
  capacity = 0;
  /** Iterates kept now (the newest `count` of the run). */
  count = 0;
  /** Iteration of the newest kept iterate (-1 when empty). */
  newest = -1;

  constructor(
    private readonly maxIterates: number,
    private readonly maxDoubles: number,
  ) {}

  /** Empties the ring for a run of nu controls; reallocates only when the size changes. */
  reset(nu: number): void {
    const capacity = Math.max(0, Math.min(this.maxIterates, Math.floor(this.maxDoubles / Math.max(1, nu))));
    if (capacity * nu !== this.buffer.length) this.buffer = new Float64Array(capacity * nu);
    this.nu = nu;
    this.capacity = capacity;
    this.count = 0;
    this.newest = -1;
  }

  /**
   * Keeps the controls u of `iteration`. Iterations come in order, one apart; a gap (never expected)
   * restarts the ring, so every kept iteration is exactly what the run produced.
   */
  push(iteration: number, u: Float64Array): void {
    if (this.count > 0 && iteration !== this.newest + 1) this.count = 0;
    if (this.capacity === 0) {
      this.newest = iteration; // nothing fits: the ring stays empty (oldest = newest + 1)
      return;
    }
    const slot = (iteration % this.capacity) * this.nu;
    this.buffer.set(u.length === this.nu ? u : u.subarray(0, this.nu), slot);
    this.newest = iteration;
    if (this.count < this.capacity) this.count++;
  }

  /** Oldest kept iteration (newest + 1 when empty). */
  get oldest(): number {
    return this.newest - this.count + 1;
  }

  has(iteration: number): boolean {
    return (
      this.count > 0 && iteration >= this.oldest && iteration <= this.newest && Number.isInteger(iteration)
    );
  }

  /** The kept controls of `iteration` as a view into the ring (valid until the next push). */
  view(iteration: number): Float64Array {
    if (!this.has(iteration)) throw new RangeError(`iteration ${iteration} is not kept`);
    const slot = (iteration % this.capacity) * this.nu;
    return this.buffer.subarray(slot, slot + this.nu);
  }

  /** The buffer and offset of `iteration`'s controls (no view object, for loops over many iterates). */
  offsetOf(iteration: number): number {
    return (iteration % this.capacity) * this.nu;
  }

  get data(): Float64Array {
    return this.buffer;
  }
}
