/**
 * Test harness shared by the worker's unit tests (worker.test.ts, pipeline.test.ts): a fake clock
 * with a timer queue, so pacing, credit and time slices are deterministic on a loaded machine, and
 * the ledger of the worker's flow-control contract as the UI sees it.
 */

/** A clock and a timer queue; `advance` runs due callbacks in time order. `tickMs` advances the clock on every read (work takes time). */
export class FakeTime {
  t = 0;
  private seq = 0;
  private tasks: { at: number; seq: number; cb: () => void; live: boolean }[] = [];
  constructor(private readonly tickMs = 0) {}
  now = (): number => {
    this.t += this.tickMs;
    return this.t;
  };
  schedule = (cb: () => void, delayMs: number): (() => void) => {
    const task = { at: this.t + Math.max(0, delayMs), seq: this.seq++, cb, live: true };
    this.tasks.push(task);
    return () => {
      task.live = false;
    };
  };
  advance(ms: number): void {
    const end = this.t + ms;
    for (let guard = 0; ; guard++) {
      if (guard > 5e6) throw new Error('fake time: runaway task loop');
      this.tasks = this.tasks.filter((k) => k.live);
      let best: (typeof this.tasks)[number] | undefined;
      for (const k of this.tasks)
        if (k.at <= end && (!best || k.at < best.at || (k.at === best.at && k.seq < best.seq))) best = k;
      if (!best) break;
      best.live = false;
      if (best.at > this.t) this.t = best.at;
      best.cb();
    }
    if (end > this.t) this.t = end;
  }
}

/**
 * The worker's flow-control contract as the UI sees it (solver.ts, header "Frames"): a frame may
 * arrive only while no frame of its own run (or a newer one) is unacknowledged, and while fewer than
 * two are unacknowledged in all (the other then an older run's, set aside by the new run).
 */
export class CreditLedger {
  /** Unacknowledged frames: frameId -> runId. */
  private readonly unacked = new Map<number, number>();
  /** Frames that arrived against the contract (must stay 0). */
  violations = 0;
  /** Most frames unacknowledged at once. */
  maxInFlight = 0;
  received(frameId: number, runId: number): void {
    const blocked = [...this.unacked.values()].some((r) => r >= runId);
    if (blocked || this.unacked.size >= 2) this.violations++;
    this.unacked.set(frameId, runId);
    this.maxInFlight = Math.max(this.maxInFlight, this.unacked.size);
  }
  acked(frameId: number): void {
    this.unacked.delete(frameId);
  }
  get inFlight(): number {
    return this.unacked.size;
  }
}
