/**
 * Undo / redo of what the user does to the scenario: target drags (one drag, one step), keyframe
 * edits, field edits (typing a number is one step), presets, imports and Reset all. It keeps
 * snapshots of the store's scenario in a bounded UndoHistory (undo.ts) and draws the Undo and Redo
 * buttons; the controller supplies how a snapshot is shown again (a warm or cold restart).
 */
import { cloneScenario } from '../core/index.ts';
import type { Scenario } from '../core/index.ts';
import type { AppStore } from './store.ts';
import { UndoHistory } from './undo.ts';

/** What undo and redo restore: the scenario, where it came from, and the keyframe being edited. */
export interface Snapshot {
  scenario: Scenario;
  presetId: string;
  selectedKeyframe: number;
}

export class ScenarioEdits {
  private readonly history: UndoHistory<Snapshot>;
  /** The state when the current drag began (recorded as one step when it ends). */
  private dragBefore: Snapshot | null = null;
  /** The state before a press that may start a drag (a press on the arc adds a keyframe first). */
  private gestureBefore: Snapshot | null = null;

  constructor(
    private readonly store: AppStore,
    private readonly buttons: { undo: HTMLButtonElement; redo: HTMLButtonElement },
    private readonly restore: (snapshot: Snapshot) => void,
    limit: number,
    mergeMs: number,
  ) {
    this.history = new UndoHistory<Snapshot>(limit, mergeMs);
    buttons.undo.addEventListener('click', () => this.undo());
    buttons.redo.addEventListener('click', () => this.redo());
    this.draw();
  }

  snapshot(): Snapshot {
    const s = this.store;
    return {
      scenario: cloneScenario(s.scenario),
      presetId: s.presetId,
      selectedKeyframe: s.selectedKeyframe,
    };
  }

  /**
   * Runs a user action and records it as one undo step when it changed the scenario; actions of the
   * same non-empty `source` in quick succession merge (keystrokes in one field). Returns its result.
   */
  edit<T>(source: string, action: () => T): T {
    const before = this.snapshot();
    const result = action();
    this.remember(before, source);
    return result;
  }

  /**
   * A press that may start a drag and changes the scenario first (a press on the arc adds a keyframe
   * under the pointer): the change and the drag that follows are one step. `cancelGesture` when no
   * drag follows.
   */
  beginGesture(): void {
    this.gestureBefore = this.snapshot();
  }

  cancelGesture(): void {
    this.gestureBefore = null;
  }

  /** A drag begins: its moves are not recorded one by one. */
  beginDrag(): void {
    this.dragBefore = this.gestureBefore ?? this.snapshot();
    this.gestureBefore = null;
  }

  /** The drag ended: the whole drag is one step (the state before it began). */
  endDrag(): void {
    if (this.dragBefore) this.remember(this.dragBefore, '');
    this.dragBefore = null;
  }

  undo(): void {
    if (this.store.draggingKeyframe !== null) return;
    const previous = this.history.undo(this.snapshot());
    if (previous) this.restore(previous);
    this.draw();
  }

  redo(): void {
    if (this.store.draggingKeyframe !== null) return;
    const next = this.history.redo(this.snapshot());
    if (next) this.restore(next);
    this.draw();
  }

  /** Records `before` if the scenario has changed since (not during a drag: at its end). */
  private remember(before: Snapshot, source: string): void {
    if (this.store.draggingKeyframe !== null) return;
    if (JSON.stringify(before.scenario) === JSON.stringify(this.store.scenario)) return;
    this.history.record(before, source, performance.now());
    this.draw();
  }

  private draw(): void {
    const h = this.history;
    this.buttons.undo.disabled = !h.canUndo;
    this.buttons.redo.disabled = !h.canRedo;
    this.buttons.undo.dataset.depth = String(h.depth);
  }
}
