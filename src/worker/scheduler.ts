/**
 * How the solver worker yields between time slices. The optimization loop runs in slices of a few
 * milliseconds and must give the event loop back in between so that `configure`, `pause` and `ack`
 * messages get in. `setTimeout(f, 0)` is clamped to about 4 ms after a few nestings (HTML spec), which
 * would waste a third of every 12 ms; a MessageChannel posting to itself runs the callback as a fresh
 * task with no clamp. Delays above zero (a paced run waiting for its next iteration, a frame waiting
 * for the display interval) use setTimeout, whose clamp does not matter there.
 *
 * In Node (tests, benches) setImmediate is used instead, as React's scheduler does: Node drains up to
 * 1000 messages of one port in a single callback, so a self-posting channel there starves timers and
 * other ports (an `ack` arrived 8 s late in a test), while setImmediate yields to them every time.
 *
 * This is the only module of the worker that touches timers, so tests replace it by a fake clock.
 */

/** Cancels a scheduled callback (a no-op when it already ran). */
export type Cancel = () => void;

/** Runs `callback` once after about `delayMs` ms (0: as soon as queued messages are handled). */
export type ScheduleFn = (callback: () => void, delayMs: number) => Cancel;

export interface Scheduler {
  schedule: ScheduleFn;
  /** Releases the channel (so a Node process or test can exit). */
  dispose(): void;
}

/** The part of MessageChannel this needs; present in browsers, workers and Node >= 15. */
interface ChannelLike {
  port1: { onmessage: ((ev: unknown) => void) | null; close(): void };
  port2: { postMessage(message: unknown): void; close(): void };
}

/**
 * The default scheduler: for zero delays setImmediate where it exists (Node), else a MessageChannel
 * self-post (browsers, workers); setTimeout for positive delays and as the last fallback.
 */
export function createDefaultScheduler(): Scheduler {
  const g = globalThis as {
    MessageChannel?: new () => ChannelLike;
    setImmediate?: (callback: () => void) => unknown;
    clearImmediate?: (handle: unknown) => void;
  };
  const immediate = g.setImmediate;
  const clearImmediate = g.clearImmediate;
  const Channel = immediate ? undefined : g.MessageChannel;
  // Callbacks waiting for the self-post, oldest first; each message runs the oldest live one. A
  // cancelled entry stays in the queue as a tombstone so every message still pairs with one entry.
  // The solver keeps at most one callback pending, so the queue stays tiny.
  const queue: { callback: () => void; cancelled: boolean }[] = [];
  let channel: ChannelLike | null = null;
  let disposed = false;

  if (Channel) {
    channel = new Channel();
    channel.port1.onmessage = () => {
      const entry = queue.shift();
      if (entry && !entry.cancelled && !disposed) entry.callback();
    };
  }

  const schedule: ScheduleFn = (callback, delayMs) => {
    if (disposed) return () => {};
    if (delayMs <= 0 && immediate && clearImmediate) {
      const handle = immediate(callback);
      return () => clearImmediate(handle);
    }
    if (delayMs > 0 || channel === null) {
      const id = setTimeout(callback, Math.max(0, delayMs));
      return () => clearTimeout(id);
    }
    const entry = { callback, cancelled: false };
    queue.push(entry);
    channel.port2.postMessage(0);
    return () => {
      entry.cancelled = true;
    };
  };

  return {
    schedule,
    dispose(): void {
      disposed = true;
      queue.length = 0;
      if (channel) {
        channel.port1.onmessage = null;
        channel.port1.close();
        channel.port2.close();
        channel = null;
      }
    },
  };
}
