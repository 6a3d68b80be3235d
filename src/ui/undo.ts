/**
 * A bounded undo / redo history of app states (snapshots the controller can restore). One user action
 * is one step: a drag records once, at its end; repeated edits of one field within `mergeMs` (typing
 * "0.015" keystroke by keystroke) merge into one step. At most `limit` steps are kept (the oldest go).
 */
export class UndoHistory<T> {
  private past: T[] = [];
  private future: T[] = [];
  private lastSource = '';
  private lastTime = -Infinity;

  constructor(
    private readonly limit: number,
    private readonly mergeMs: number,
  ) {}

  get canUndo(): boolean {
    return this.past.length > 0;
  }

  get canRedo(): boolean {
    return this.future.length > 0;
  }

  /** How many steps can be undone (for tests and the button's label). */
  get depth(): number {
    return this.past.length;
  }

  /**
   * Records that the state was `before` until an action of `source` changed it at time `timeMs`.
   * A new action forgets the redo steps.
   */
  record(before: T, source: string, timeMs: number): void {
    const merge = source !== '' && source === this.lastSource && timeMs - this.lastTime < this.mergeMs;
    this.lastSource = source;
    this.lastTime = timeMs;
    this.future = [];
    if (merge && this.past.length > 0) return; // the step already holds the state before the burst
    this.past.push(before);
    if (this.past.length > this.limit) this.past.shift();
  }

  /** The state to return to, given the current one (kept for redo); null when there is none. */
  undo(current: T): T | null {
    const previous = this.past.pop();
    if (previous === undefined) return null;
    this.future.push(current);
    this.lastSource = '';
    return previous;
  }

  /** The state undone last, given the current one (kept for undo); null when there is none. */
  redo(current: T): T | null {
    const next = this.future.pop();
    if (next === undefined) return null;
    this.past.push(current);
    if (this.past.length > this.limit) this.past.shift();
    this.lastSource = '';
    return next;
  }
}
