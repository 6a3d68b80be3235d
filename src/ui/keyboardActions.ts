/**
 * The keyboard map's wiring: which part of the app each action of KEYMAP (keymap.ts) calls. The map
 * itself (keys, labels, help texts, the page's shortcut list) lives in keymap.ts; presentation mode and
 * the lesson panel bind their own keys (presentation.ts, views/lessonPanel.ts). Adding a shortcut is a
 * line in KEYMAP plus its handler here.
 */
import { Keyboard, renderShortcutList } from './keymap.ts';
import type { RunController } from './runController.ts';
import type { ScenarioEditor } from './scenarioEditor.ts';
import type { AppStore } from './store.ts';

/** What the keys act on besides the run and the editor. */
export interface KeyTargets {
  /** Reset to the initial guess (R). */
  reset(): void;
  /** Focus the target handle (T): then arrows move it. */
  focusTarget(): void;
  /** Switch between the standard and the high-contrast palette (C). */
  togglePalette(): void;
}

/** Binds the shortcuts on `doc` and writes the page's shortcut list into `list`. */
export function wireKeyboard(
  doc: Document,
  list: HTMLElement,
  store: AppStore,
  runs: RunController,
  editor: ScenarioEditor,
  targets: KeyTargets,
): Keyboard {
  renderShortcutList(list);
  return new Keyboard(doc, {
    togglePlay: () => runs.togglePlay(),
    step: () => runs.step(),
    reset: () => targets.reset(),
    slower: () => runs.setSpeed(store.speedIndex - 1),
    faster: () => runs.setSpeed(store.speedIndex + 1),
    focusTarget: () => targets.focusTarget(),
    togglePalette: () => targets.togglePalette(),
    undo: () => editor.edits.undo(),
    redo: () => editor.edits.redo(),
    leaveHistory: () => {
      if (store.recall) runs.leaveHistory(true);
    },
  });
}
