/**
 * Notices a dead or stalled solver worker, and decides whether to start a fresh one.
 * Pure logic on a clock passed in (performance.now in the app, a number in the unit tests); the
 * controller (app.ts) feeds it what it sends and receives and acts on what it says.
 *
 * When the worker owes an answer. Frames are flow-controlled by credit (protocol.ts): the worker may
 * send only after the UI acknowledged the previous frame. So the worker owes a frame when
 *  - a request that always gets one (configure, step, play, pause) is unanswered, or
 *  - the last frame said the run goes on (playing, not stopped),
 * and the UI holds no unacknowledged frame. Silence is measured from the later of: the last message
 * heard, the last acknowledgement, and the first unanswered request. A worker that terminated,
 * closed itself or spins in a loop goes silent; after `timeoutMs` of owed silence it counts as stalled.
 *
 * Slow is not dead. A worker in long work (one evaluation of a big problem, an optimizer step of many
 * evaluations) sends `progress` messages while it owes a frame (protocol.ts): they count as hearing
 * from it, so it never counts as stalled while they come, and `slow` says that a frame has been owed
 * for longer than `slowMs` while the worker keeps saying it is busy. Only a silent worker (no frame,
 * no answer, no progress) is restarted.
 *
 * A main thread that was itself blocked (a long task, a background tab) cannot tell a silent worker
 * from its own delay: when two checks are further apart than `blockedGapMs`, the silence so far is
 * forgiven.
 */

export class Watchdog {
  private lastHeard = -Infinity;
  private lastAck = -Infinity;
  /** When the oldest unanswered request went out, or null. */
  private requestAt: number | null = null;
  /** Whether the last frame of the current run said more will follow. */
  private running = false;
  /** Frames received and not yet acknowledged. */
  private unacked = 0;
  private lastCheck = -Infinity;
  /** When the last frame or answer (anything but progress) arrived. */
  private lastAnswer = -Infinity;
  /** When the last `progress` arrived, and its measure of one evaluation in ms. */
  private lastProgress = -Infinity;
  private progressEvaluationMs = 0;

  constructor(
    /**
     * Owed silence in ms after which the worker counts as stalled (the controller raises it for a
     * problem whose evaluations are slow: an iteration of a large smoke takes seconds).
     */
    public timeoutMs: number,
    /** Gap in ms between two checks beyond which the main thread itself was blocked. */
    private readonly blockedGapMs: number,
    /** A frame owed this long (ms) while progress keeps coming makes the worker "slow". */
    private readonly slowMs: number = timeoutMs / 3,
  ) {}

  /** A request that the worker always answers with a frame or a message went out. */
  requested(now: number): void {
    if (this.requestAt === null) this.requestAt = now;
  }

  /** A frame arrived; `current` when of the newest run, `running` when its run goes on. */
  frame(now: number, current: boolean, running: boolean): void {
    this.lastHeard = now;
    this.lastAnswer = now;
    this.unacked++;
    if (current) {
      this.requestAt = null;
      this.running = running;
    }
  }

  /** Any other message arrived (invalid, error): an answer, after which nothing more is owed. */
  message(now: number): void {
    this.lastHeard = now;
    this.lastAnswer = now;
    this.requestAt = null;
    this.running = false;
  }

  /** A message that answers nothing arrived (a checkpoint): the worker is alive, nothing owed changes. */
  heard(now: number): void {
    this.lastHeard = now;
  }

  /** A `progress` arrived: the worker is alive and busy (one evaluation takes `evaluationMs`, 0: unknown). */
  progress(now: number, evaluationMs: number): void {
    this.lastHeard = now;
    this.lastProgress = now;
    this.progressEvaluationMs = evaluationMs;
  }

  /**
   * Whether the worker is slow rather than dead: it owes a frame, none came for `slowMs`, and it
   * said it is busy within the stall timeout. With how long it has owed it (ms) and its last measure
   * of one evaluation (ms, 0 when unknown); null when not slow.
   */
  slow(now: number): { owedMs: number; evaluationMs: number } | null {
    if (this.unacked > 0 || (this.requestAt === null && !this.running)) return null;
    const owedMs = now - Math.max(this.lastAnswer, this.lastAck, this.requestAt ?? -Infinity);
    if (owedMs <= this.slowMs || now - this.lastProgress > this.timeoutMs) return null;
    if (this.lastProgress < Math.max(this.lastAnswer, this.requestAt ?? -Infinity)) return null;
    return { owedMs, evaluationMs: this.progressEvaluationMs };
  }

  /** A frame was acknowledged (the worker's credit to send the next). */
  acked(now: number): void {
    this.unacked = Math.max(0, this.unacked - 1);
    this.lastAck = now;
  }

  /** Playing stopped on the UI's side (pause): a run that goes on is no longer owed. */
  paused(): void {
    this.running = false;
  }

  /** A fresh worker: nothing is owed, nothing is held. */
  reset(now: number): void {
    this.lastHeard = now;
    this.lastAck = now;
    this.requestAt = null;
    this.running = false;
    this.unacked = 0;
    this.lastAnswer = now;
    this.lastProgress = -Infinity;
  }

  /** Whether the worker has owed an answer for longer than the timeout. Call it every ~0.5 s. */
  stalled(now: number): boolean {
    const gap = now - this.lastCheck;
    this.lastCheck = now;
    if (gap > this.blockedGapMs && Number.isFinite(gap)) {
      this.lastHeard = Math.max(this.lastHeard, now); // our own delay, not the worker's
      return false;
    }
    if (this.unacked > 0) return false;
    if (this.requestAt === null && !this.running) return false;
    const from = Math.max(this.lastHeard, this.lastAck, this.requestAt ?? -Infinity);
    return now - from > this.timeoutMs;
  }

  /** How long the worker has been silent while owing an answer, in ms (0 when it owes nothing). */
  silenceMs(now: number): number {
    if (this.unacked > 0 || (this.requestAt === null && !this.running)) return 0;
    return Math.max(0, now - Math.max(this.lastHeard, this.lastAck, this.requestAt ?? -Infinity));
  }
}

/**
 * No restart loop: a worker that fails again within `windowMs` of being restarted automatically on
 * the same scenario is not restarted again (the user's next change may start one), and whatever the
 * scenario, at most `maxRestarts` automatic restarts happen within `windowMs` (a worker that cannot
 * start at all fails on every scenario).
 */
export class RestartGuard {
  private restarts: { at: number; scenarioKey: string }[] = [];

  constructor(
    private readonly windowMs: number,
    private readonly maxRestarts: number,
  ) {}

  /** Whether a failure at `now` on `scenarioKey` may be answered by an automatic restart (and records it). */
  mayRestart(now: number, scenarioKey: string): boolean {
    this.restarts = this.restarts.filter((r) => now - r.at < this.windowMs);
    const last = this.restarts[this.restarts.length - 1];
    if (last && last.scenarioKey === scenarioKey) return false;
    if (this.restarts.length >= this.maxRestarts) return false;
    this.restarts.push({ at: now, scenarioKey });
    return true;
  }
}
