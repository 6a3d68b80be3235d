/**
 * The keyboard shortcuts, in one table: which key (with which modifiers) runs which app action, and
 * the words the page's shortcut list shows for it. The controller (app.ts) only supplies a handler
 * per action name; this module decides whether a key press is a shortcut at all.
 *
 * Adding a key is one line in KEYMAP, e.g.
 *   { keys: ['f', 'F'], action: 'presentation', label: 'F', help: 'presentation mode' },
 * and the owner of the action passes its handler in `Keyboard`'s handlers (an action without a
 * handler is simply not a shortcut yet).
 *
 * Focus rule: the shortcuts act whatever has focus (a focused button does not take Space: it plays),
 * except inside a text field (input, select, textarea, contenteditable), where keys type and Ctrl+Z
 * is the field's own undo, and inside an open dialog; a checkbox keeps Space (its only key). Views that give a key its own meaning (the focused target's arrows, P and
 * Delete) stop the event before it reaches the document.
 */

export interface KeyBinding {
  /** KeyboardEvent.key values that trigger it (' ' is Space). */
  keys: readonly string[];
  /** The action's name: app.ts maps it to a handler. */
  action: string;
  /** Ctrl (or ⌘ on a Mac) must be held; without it, Ctrl/⌘/Alt presses never match. */
  ctrl?: boolean;
  /** Shift must be held (true) or must not be (false); undefined: either. */
  shift?: boolean;
  /** How the page's shortcut list names the keys, and what it says the action does. */
  label: string;
  help: string;
}

export const KEYMAP = [
  { keys: [' ', 'p', 'P'], action: 'togglePlay', label: 'Space or P', help: 'play / pause' },
  {
    keys: ['s', 'S', 'ArrowRight'],
    action: 'step',
    label: 'S or →',
    help: 'one step (exactly one iteration)',
  },
  { keys: ['r', 'R'], action: 'reset', label: 'R', help: 'reset to the initial guess' },
  { keys: ['[', '-'], action: 'slower', label: '[', help: 'slower' },
  { keys: [']', '+', '='], action: 'faster', label: ']', help: 'faster' },
  { keys: ['t', 'T'], action: 'focusTarget', label: 'T', help: 'focus the target (then arrows move it)' },
  {
    keys: ['c', 'C'],
    action: 'togglePalette',
    label: 'C',
    help: 'high-contrast colours (projector, colour-blind safe) on / off',
  },
  { keys: ['z', 'Z'], ctrl: true, shift: false, action: 'undo', label: 'Ctrl+Z', help: 'undo' },
  { keys: ['z', 'Z'], ctrl: true, shift: true, action: 'redo', label: 'Ctrl+Shift+Z', help: 'redo' },
  { keys: ['y', 'Y'], ctrl: true, action: 'redo', label: 'Ctrl+Y', help: 'redo' },
  {
    keys: ['Escape'],
    action: 'leaveHistory',
    label: 'Esc',
    help: 'leave the history scrubber (back to live)',
  },
] as const satisfies readonly KeyBinding[];

export type KeyAction = (typeof KEYMAP)[number]['action'];

/** The parts of a KeyboardEvent the matcher reads (so it is testable without a DOM event). */
export interface KeyPress {
  key: string;
  ctrlKey: boolean;
  metaKey: boolean;
  altKey: boolean;
  shiftKey: boolean;
}

/** The binding a key press triggers, or null. */
export function bindingFor(e: KeyPress, map: readonly KeyBinding[] = KEYMAP): KeyBinding | null {
  const ctrl = e.ctrlKey || e.metaKey;
  if (e.altKey) return null;
  for (const b of map) {
    if (!b.keys.includes(e.key)) continue;
    if ((b.ctrl === true) !== ctrl) continue;
    if (b.shift !== undefined && b.shift !== e.shiftKey) continue;
    return b;
  }
  return null;
}

/** Whether keys typed at this element belong to it (a text field), not to the shortcuts. */
export function isTextEntry(el: Element | null): boolean {
  if (!el) return false;
  if (el.closest('textarea, select, [contenteditable=""], [contenteditable="true"]')) return true;
  const input = el.closest('input');
  if (!input) return false;
  // Sliders, checkboxes, radio buttons and buttons take no text: the shortcuts act there.
  return !['range', 'checkbox', 'radio', 'button', 'submit', 'reset', 'color', 'file'].includes(input.type);
}

/**
 * Listens on the document and runs the handler of each shortcut pressed outside a text field. Space
 * is also swallowed on keyup, where a focused button would otherwise fire its click.
 */
export class Keyboard {
  private readonly handlers: Partial<Record<KeyAction, () => void>>;

  constructor(doc: Document, handlers: Partial<Record<KeyAction, () => void>>) {
    this.handlers = handlers;
    doc.addEventListener('keydown', (e) => this.onKeyDown(e));
    doc.addEventListener('keyup', (e) => {
      if (e.key === ' ' && this.claims(e)) e.preventDefault();
    });
  }

  /** The action a key event would run here, or null (a text field, a view took it, no binding). */
  private claims(e: KeyboardEvent): KeyAction | null {
    const target = e.target instanceof Element ? e.target : null;
    if (e.defaultPrevented || isTextEntry(target)) return null;
    // A modal dialog (the copy box) keeps the keyboard; a checkbox or radio button keeps Space, its
    // only key (a button has Enter too, so Space plays there).
    if (target?.closest('dialog[open]')) return null;
    if (e.key === ' ' && target instanceof HTMLInputElement && ['checkbox', 'radio'].includes(target.type))
      return null;
    const b = bindingFor(e);
    if (!b) return null;
    const action = b.action as KeyAction;
    return this.handlers[action] ? action : null;
  }

  private onKeyDown(e: KeyboardEvent): void {
    const action = this.claims(e);
    if (action === null) return;
    // The key is the app's: no page scroll (Space, →), no button press, no browser undo.
    e.preventDefault();
    // Holding Space would toggle play on every auto-repeat: one press, one toggle.
    if (e.repeat && action === 'togglePlay') return;
    this.handlers[action]!();
  }
}

/**
 * Fills the page's shortcut list from KEYMAP (one item per action, its keys joined by "or"), before
 * the items already in the list (the target's own keys, which targetHandles.ts handles).
 */
export function renderShortcutList(list: HTMLElement, map: readonly KeyBinding[] = KEYMAP): void {
  const byAction = new Map<string, { labels: string[]; help: string }>();
  for (const b of map) {
    const entry = byAction.get(b.action) ?? { labels: [], help: b.help };
    entry.labels.push(b.label);
    byAction.set(b.action, entry);
  }
  const doc = list.ownerDocument;
  const items = [...byAction.values()].map(({ labels, help }) => {
    const li = doc.createElement('li');
    labels.forEach((label, i) => {
      if (i > 0) li.append(' or ');
      label.split(' or ').forEach((part, j) => {
        if (j > 0) li.append(' or ');
        const kbd = doc.createElement('kbd');
        kbd.textContent = part === ' ' ? 'Space' : part;
        li.append(kbd);
      });
    });
    li.append(` ${help}`);
    return li;
  });
  list.prepend(...items);
}
