/**
 * A worksheet link's `lock=` on the page (loaded only for such a link): the locked settings are shown
 * but disabled, each with a visible reason beside it, and every path that changes the scenario (typing,
 * the menus, dragging or nudging a target, a press on the arc, the keyframe panel, a scenario file, a
 * link opened on the page, undo and redo, Reset all, the banner's remedies) goes through the store's
 * lock (lockRules.ts), which keeps the locked values and says so in the notice line.
 */
import type { Scenario } from '../core/index.ts';
import { fieldTextsOf } from './fields.ts';
import { enforceLocks, lockList, lockedFieldIds } from './lockRules.ts';
import type { LockPart } from './pageParts.ts';
import type { AppStore } from './store.ts';

/** The reason shown beside a locked setting. */
export const LOCK_REASON = 'Locked by this worksheet’s link';

/** Keys a focused target takes (move, remove, pin): refused while the targets are locked. */
const TARGET_KEYS = new Set([
  'ArrowUp',
  'ArrowDown',
  'ArrowLeft',
  'ArrowRight',
  'Delete',
  'Backspace',
  'p',
  'P',
]);

/** Says `text` in the notice line, after whatever the action that caused it said. */
function say(text: string): void {
  // After the caller's own notice (a loaded file's name; a link's load clears the line first).
  queueMicrotask(() => {
    const notice = document.getElementById('notice');
    if (!notice) return;
    const before = notice.hidden ? '' : (notice.textContent ?? '').split(LOCK_REASON)[0]!.trim();
    notice.textContent = before ? `${before} ${text}` : text;
    notice.hidden = false;
  });
}

/** Disables `el` and puts the reason after `after` (once). */
function lockElement(
  el: HTMLInputElement | HTMLSelectElement | HTMLButtonElement,
  after: Element,
  id: string,
): void {
  el.disabled = true;
  if (document.getElementById(`lock-${id}`)) return;
  const note = document.createElement('p');
  note.className = 'field-lock';
  note.id = `lock-${id}`;
  note.dataset.testid = `lock-${id}`;
  note.textContent = LOCK_REASON;
  after.after(note);
  const described = el.getAttribute('aria-describedby');
  el.setAttribute('aria-describedby', described ? `${described} ${note.id}` : note.id);
}

/** Marks the page's controls of the locks (again after a panel rebuilt them). */
function markPage(store: AppStore, locks: readonly LockPart[]): void {
  for (const id of lockedFieldIds(locks, store.scenario.system)) {
    const wrap = document.querySelector(`[data-field="${id}"]`);
    const input = wrap?.querySelector<HTMLInputElement | HTMLSelectElement>('input, select');
    if (wrap && input) lockElement(input, wrap.lastElementChild ?? input, id);
  }
  if (locks.includes('system'))
    for (const id of ['system-select', 'preset']) {
      const select = document.getElementById(id) as HTMLSelectElement | null;
      const label = select?.closest('label');
      if (select && label) lockElement(select, label, id);
    }
  if (locks.includes('target')) {
    const card = document.querySelector('.keyframes');
    const heading = card?.querySelector('h2, h3, header') ?? null;
    for (const el of card?.querySelectorAll<HTMLInputElement | HTMLSelectElement | HTMLButtonElement>(
      'input, select, button',
    ) ?? [])
      el.disabled = true;
    if (card && !document.getElementById('lock-keyframes')) {
      const note = document.createElement('p');
      note.className = 'field-lock';
      note.id = 'lock-keyframes';
      note.dataset.testid = 'lock-keyframes';
      note.textContent = `${LOCK_REASON}: the targets and keyframes stay as they are.`;
      if (heading) heading.after(note);
      else card.prepend(note);
    }
  }
}

/**
 * Locks `locks` at the scenario the page runs now (the link's). From here on every new scenario keeps
 * their values (store.lock), and the page shows them disabled.
 */
export function applyLocks(store: AppStore, locks: readonly LockPart[]): void {
  if (locks.length === 0) return;
  const base: Scenario = structuredClone(store.scenario);
  document.documentElement.dataset.lock = locks.join(' ');
  store.lock = (next) => {
    const r = enforceLocks(next, base, locks);
    if (r.kept.length === 0) return next;
    const what = lockList(r.kept);
    if (r.scenario === null) {
      say(
        `${LOCK_REASON}: ${what} cannot change, so that scenario was not opened (the last one keeps running).`,
      );
    } else {
      say(`${LOCK_REASON}: ${what} kept the link’s value${r.kept.length > 1 ? 's' : ''}.`);
    }
    // The locked fields show the value that runs (a proposal or a remedy may have written them).
    const shown = r.scenario ?? store.scenario;
    const texts = fieldTextsOf(shown, store.selectedKeyframe);
    for (const id of lockedFieldIds(locks, shown.system)) {
      if (texts[id] !== undefined) store.fieldTexts[id] = texts[id];
      delete store.fieldErrors[id];
    }
    if (r.kept.includes('stepSize')) store.stepNote = '';
    store.touch('fieldTexts');
    return r.scenario;
  };
  markPage(store, locks);
  // The panels build their controls late (the keyframe panel's chunk) or anew (another system's physics).
  const again = new MutationObserver(() => markPage(store, locks));
  for (const el of document.querySelectorAll('#fields, .keyframes'))
    again.observe(el, { childList: true, subtree: true });
  if (locks.includes('target')) {
    // A press on a target or the arc, and a focused target's keys, do nothing but say why.
    window.addEventListener(
      'pointerdown',
      (e) => {
        const t = e.target as Element | null;
        if (!t?.closest?.('.target-handle, #main-chart')) return;
        e.stopPropagation();
        e.preventDefault();
        say(`${LOCK_REASON}: the targets and keyframes stay as they are.`);
      },
      { capture: true },
    );
    window.addEventListener(
      'keydown',
      (e) => {
        const t = e.target as Element | null;
        if (!t?.closest?.('.target-handle') || !TARGET_KEYS.has(e.key)) return;
        e.stopPropagation();
        e.preventDefault();
        say(`${LOCK_REASON}: the targets and keyframes stay as they are.`);
      },
      { capture: true },
    );
  }
}
