/**
 * Which parts of the page a link shows: `embed=` for an iframe in a slide or a web page, `hide=` for
 * a worksheet that leaves out what its task does not need. The parts are CSS (style.css, "Embedded
 * and worksheet pages"): this file parses the link's values, names the ignored ones in one line, and
 * marks the root element (`data-embed`, `data-hide`), and in an embed (or with `hide=present`) keeps
 * presentation mode, and with it the settings drawer, out of reach of the keyboard.
 *
 * - `embed=1`: the chart and the transport (play, step, reset, speed) only, sized to the frame, never
 *   scrolling; `embed=readout,table` adds those parts (any of EMBED_PARTS).
 * - `hide=settings,table`: the page without those parts (any of HIDE_PARTS).
 * - `lock=optimizer,stepSize`: those settings are shown but cannot be changed (any of LOCK_PARTS;
 *   locks.ts holds them, from every path that edits the scenario).
 * - `lang=de`: the page's language (one main.ts has a catalogue for; the browser's when absent).
 */
// No imports: main.ts awaits this module before the App starts, so it must not share the page's
// modules (the bundler would split them out of the page's script to keep the wait from deadlocking).

/** Keys a browser scrolls with. */
const SCROLL_KEYS = new Set([
  ' ',
  'ArrowUp',
  'ArrowDown',
  'ArrowLeft',
  'ArrowRight',
  'PageUp',
  'PageDown',
  'Home',
  'End',
]);

/** Presentation mode's key F (as presentationLoader.ts's isPresentKey reads it), not typed into a field. */
function isPresentKey(e: KeyboardEvent): boolean {
  if (e.ctrlKey || e.metaKey || e.altKey || (e.key !== 'f' && e.key !== 'F')) return false;
  const t = e.target as HTMLElement | null;
  return !t?.closest?.('input, select, textarea, [contenteditable="true"]');
}

/** Parts an embed may add to the chart and the transport. */
export const EMBED_PARTS = ['readout', 'table', 'lesson', 'convergence'] as const;
export type EmbedPart = (typeof EMBED_PARTS)[number];

/** Parts a worksheet link may leave out. */
export const HIDE_PARTS = [
  'settings',
  'keyframes',
  'convergence',
  'readout',
  'table',
  'lesson',
  'landscape',
  'lab',
  'history',
  'shortcuts',
  'present',
] as const;
export type HidePart = (typeof HIDE_PARTS)[number];

/**
 * Settings a worksheet link may lock (as the link spells them; matched without regard to case):
 * the optimizer method, its step size, β, the iteration limit, the gradient method, N, dt, the
 * initial guess, the objective (targets, keyframes, controls, effort), the system's physics, and the
 * system and preset menus.
 */
export const LOCK_PARTS = [
  'optimizer',
  'stepSize',
  'momentum',
  'maxIterations',
  'gradient',
  'steps',
  'dt',
  'guess',
  'target',
  'physics',
  'system',
] as const;
export type LockPart = (typeof LOCK_PARTS)[number];

export interface PageParts {
  /** null: not embedded; else the parts shown beside the chart and the transport. */
  embed: readonly EmbedPart[] | null;
  hide: readonly HidePart[];
  lock: readonly LockPart[];
  /** The link's `lang=` when it names a language the page has, else null (the browser's then). */
  lang: string | null;
  /** One line per link key with values that were ignored, saying what is allowed; empty when none. */
  ignored: string[];
}

const ON = new Set(['1', 'true', 'yes', 'on', '']);

/** Splits a comma list, drops empty entries, lower-cases; duplicates kept once. */
function list(value: string): string[] {
  return [
    ...new Set(
      value
        .split(',')
        .map((v) => v.trim().toLowerCase())
        .filter((v) => v.length > 0),
    ),
  ];
}

/** The values of `value` that are in `allowed`, and a line naming the others (or null). */
function known<T extends string>(
  key: string,
  values: string[],
  allowed: readonly T[],
): { ok: T[]; line: string | null } {
  const canonical = (v: string): T | undefined => allowed.find((a) => a.toLowerCase() === v);
  const ok = values.map(canonical).filter((v): v is T => v !== undefined);
  const bad = values.filter((v) => canonical(v) === undefined);
  const shown = bad.map((v) => (v.length > 24 ? `${v.slice(0, 24)}…` : v)).slice(0, 3);
  const more = bad.length > 3 ? ` and ${bad.length - 3} more` : '';
  return {
    ok,
    line:
      bad.length === 0
        ? null
        : `The link's ${key}= names ${shown.map((v) => `"${v}"`).join(', ')}${more}, which the page does not have (ignored; allowed: ${allowed.join(', ')}).`,
  };
}

/** The page's parts from the link's query and hash parameters (the query wins, as for `present=`). */
export function pagePartsOf(search: string, hash: string, langs: readonly string[] = ['en']): PageParts {
  const q = new URLSearchParams(search.startsWith('?') ? search.slice(1) : search);
  const h = new URLSearchParams(hash.startsWith('#') ? hash.slice(1) : hash);
  const get = (key: string): string | null => q.get(key) ?? h.get(key);
  const ignored: string[] = [];
  let embed: EmbedPart[] | null = null;
  const embedValue = get('embed');
  if (embedValue !== null && !['0', 'false', 'no', 'off'].includes(embedValue.trim().toLowerCase())) {
    if (ON.has(embedValue.trim().toLowerCase())) embed = [];
    else {
      const r = known('embed', list(embedValue), EMBED_PARTS);
      embed = r.ok;
      if (r.line) ignored.push(r.line);
    }
  }
  let hide: HidePart[] = [];
  const hideValue = get('hide');
  if (hideValue !== null) {
    const r = known('hide', list(hideValue), HIDE_PARTS);
    hide = r.ok;
    if (r.line) ignored.push(r.line);
  }
  let lock: LockPart[] = [];
  const lockValue = get('lock');
  if (lockValue !== null) {
    const r = known('lock', list(lockValue), LOCK_PARTS);
    lock = r.ok;
    if (r.line) ignored.push(r.line);
  }
  let lang: string | null = null;
  const langValue = get('lang');
  if (langValue !== null) {
    // A region is allowed and dropped ("de-AT" is German).
    const r = known('lang', list(langValue.split('-')[0] ?? ''), langs);
    lang = r.ok[0] ?? null;
    if (r.line) ignored.push(r.line);
  }
  return { embed, hide, lock, lang, ignored };
}

/**
 * Marks `root` with the parts (`data-embed="readout table"`, `data-hide="settings table"`) and, in
 * an embed or with the Present button hidden, swallows presentation mode's key F before anything
 * else hears it. (With `hide=settings` a page may still present: its drawer then has no settings.)
 */
export function applyPageParts(root: HTMLElement, parts: PageParts, win: Window = window): void {
  if (parts.embed) root.dataset.embed = parts.embed.join(' ');
  if (parts.hide.length > 0) root.dataset.hide = parts.hide.join(' ');
  if (parts.embed) {
    // Keys the page does not use would scroll the page that holds the frame (the embed itself never
    // scrolls): they stop here, after the app's own handlers have had them.
    win.addEventListener('keydown', (e) => {
      if (e.defaultPrevented || !SCROLL_KEYS.has(e.key)) return;
      const t = e.target as HTMLElement | null;
      if (t?.closest?.('input, select, textarea, [contenteditable="true"]')) return;
      e.preventDefault();
    });
  }
  if (parts.embed || parts.hide.includes('present')) {
    win.addEventListener(
      'keydown',
      (e) => {
        if (!isPresentKey(e)) return;
        e.preventDefault();
        e.stopImmediatePropagation();
      },
      { capture: true },
    );
  }
}
