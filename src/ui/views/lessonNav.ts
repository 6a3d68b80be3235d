/**
 * The lesson's navigation, which works before the lesson panel's chunk has arrived (lazyView.ts): its
 * step titles, the keys N / B and PageDown / PageUp (a presenter's clicker) that walk its steps
 * wherever the focus is except in a text field, and what the worker is asked to compute for it. The
 * step lives in the store (`lessonStep`), so a key pressed while the panel loads is what it shows.
 */
import type { LessonRequest } from '../../worker/protocol.ts';
import type { AppStore } from '../store.ts';

/** The steps' titles, in the lecture's order. */
export const LESSON_STEPS = [
  'Discretize',
  'Controls (“god forces”)',
  'Objective',
  'Sensitivities',
  'Update',
] as const;

/** Whether a key press comes from inside a text field (where N, B and PageUp/Down keep their meaning). */
export function inTextField(target: EventTarget | null): boolean {
  const el = target as HTMLElement | null;
  if (!el || typeof el.closest !== 'function') return false;
  if (el.closest('textarea, select, [contenteditable=""], [contenteditable="true"]')) return true;
  const input = el.closest('input');
  if (!input) return false;
  return !['range', 'checkbox', 'radio', 'button', 'submit', 'reset', 'color', 'file'].includes(input.type);
}

/** Sets the lesson's step to k (clamped to 1..5); false when it was already there. */
export function setLessonStep(store: AppStore, k: number): boolean {
  const step = Math.max(1, Math.min(LESSON_STEPS.length, k));
  if (step === store.lessonStep) return false;
  store.lessonStep = step;
  store.touch('lesson');
  return true;
}

/** +1 for N / PageDown, −1 for B / PageUp, 0 for any other key or one typed into a text field. */
export function lessonKeyDelta(e: KeyboardEvent): number {
  if (e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey || inTextField(e.target)) return 0;
  if (e.key === 'n' || e.key === 'N' || e.key === 'PageDown') return 1;
  if (e.key === 'b' || e.key === 'B' || e.key === 'PageUp') return -1;
  return 0;
}

/**
 * Binds the lesson keys on `win` (capture phase: they work wherever the focus is, a focused target
 * handle included); `stepped` runs after each change of step (redraw, load the panel).
 */
export function wireLessonKeys(win: Window, store: AppStore, stepped: () => void): void {
  win.addEventListener(
    'keydown',
    (e) => {
      const delta = lessonKeyDelta(e);
      if (delta === 0) return;
      e.preventDefault();
      e.stopPropagation();
      setLessonStep(store, store.lessonStep + delta);
      stepped();
    },
    true,
  );
}

/**
 * What the worker should compute for the lesson: the numbers at the timestep under the pointer on the
 * arc (`hoverStep`, known once the panel hooks the chart), else the table's highlighted column, else
 * the selected keyframe's step; and the predicted arc when it is shown.
 */
export function lessonRequestOf(store: AppStore, hoverStep: number | null): LessonRequest {
  const selected = store.scenario.keyframes[store.selectedKeyframe] ?? store.scenario.keyframes[0];
  return {
    focusStep: hoverStep ?? store.highlightStep ?? selected?.step ?? null,
    predicted: store.showPredicted,
  };
}
