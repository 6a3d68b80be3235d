/**
 * The worker's inbox: the page's messages reach the solver through it, and a `configure` that a
 * newer one replaces before the solver got to it is dropped (latest wins on the worker's side too).
 *
 * Why. A drag sends a configure every few display frames (the page waits for the run to show
 * progress, at most RUN_PROGRESS_WAIT_MS), and each configure costs the solver one evaluation (the
 * restarted optimizer's value and gradient at its start). Where one evaluation takes longer than the
 * moves come (the smoke at n = 64, N = 60: 483,840 controls), the configures queued up behind the
 * busy worker and were handled one by one after the pointer stopped: the held target's run began
 * only after every stale one had been started and replaced (seconds after the release).
 *
 * How. A configure is kept pending; the solver takes it at the start of its next slice
 * (`takePending`, before any work on the run it replaces) or at the inbox's own wake-up, whichever
 * comes first, so queued configures that arrive together replace each other at no cost. But a drag's
 * run is replaced only once it has made its first iteration (Solver.mayReplaceRun): else, where an
 * evaluation takes longer than the moves come, every run would be replaced right after its start's
 * evaluation and the drag would show no progress at all, only restarts. Messages
 * that do not depend on which run is current (`ack`, `speed`, `field`: the configure carries its own
 * speed) are handled at once; any other message keeps its order behind the pending configure (a Step
 * steps the run it was pressed on).
 */
import type { ToWorker } from './protocol.ts';

/** Messages handled at once even while a configure is pending (they do not depend on the run). */
const PASSING: ReadonlySet<ToWorker['type']> = new Set(['ack', 'speed', 'field']);

/**
 * How soon a wake-up that found the solver not ready tries again, ms. The solver's next slice
 * usually takes the configure first; the retry is for a run that stops before another slice comes
 * (converged or stalled in its first iteration), which would otherwise leave the newest configure
 * (the held target) waiting until the page sent something else.
 */
export const INBOX_RETRY_MS = 10;

export class Inbox {
  /** The newest configure not yet handled, and the messages that came after it, in order. */
  private pending: ToWorker[] = [];
  private wakeScheduled = false;
  /** Configures dropped because a newer one came before they were handled (for tests and benches). */
  dropped = 0;

  constructor(
    private readonly deliver: (msg: ToWorker) => void,
    /**
     * Runs the callback as a fresh task after about `delayMs` ms (0: once the messages queued now
     * have arrived).
     */
    private readonly schedule: (callback: () => void, delayMs: number) => void,
    /**
     * Whether the solver may replace its run now (Solver.mayReplaceRun); when not, the pending
     * configure waits for the solver's next slice.
     */
    private readonly ready: () => boolean = () => true,
  ) {}

  /** A message from the page. */
  push(msg: ToWorker): void {
    if (msg.type === 'configure') {
      // A newer configure replaces a pending one that nothing else came behind.
      if (this.pending.length === 1) {
        this.pending = [];
        this.dropped++;
      } else if (this.pending.length > 1) this.takePending();
      this.pending.push(msg);
      this.wake();
      return;
    }
    if (this.pending.length > 0 && !PASSING.has(msg.type)) {
      this.pending.push(msg);
      return;
    }
    this.deliver(msg);
  }

  /** Whether a configure waits. */
  get waiting(): boolean {
    return this.pending.length > 0;
  }

  /** Handles the pending configure and the messages behind it (the solver calls this before a slice). */
  takePending(): void {
    const batch = this.pending;
    if (batch.length === 0) return;
    this.pending = [];
    for (const m of batch) this.deliver(m);
  }

  private wake(delayMs = 0): void {
    if (this.wakeScheduled) return;
    this.wakeScheduled = true;
    this.schedule(() => {
      this.wakeScheduled = false;
      if (this.pending.length === 0) return;
      if (this.ready()) this.takePending();
      else this.wake(INBOX_RETRY_MS);
    }, delayMs);
  }
}
