/**
 * The lecture tour's way in, in the page's own script: the "Lecture tour" button, the link's
 * `tour=1&stop=N`, and the clicker's keys while touring. The tour itself (tour.ts, its data and
 * format) comes in a chunk of its own at the first of those; most visits never tour.
 *
 * Keys while touring (a presenter's clicker sends PageDown / PageUp, sometimes arrows, B, F5 and
 * Esc): PageDown, → and N go to the next position, PageUp, ← and B back; F5 brings presentation mode
 * and fullscreen back at the current stop (the browser would reload). They are taken on the window
 * in the capture phase, before the lesson's N / B / PageDown / PageUp (which walk the lesson's steps
 * when not touring) and the keymap's → (Step). Esc keeps its meaning (close the drawer, leave the
 * history scrubber, leave fullscreen). A text field, a slider, a focused target handle and an open
 * dialog keep their keys.
 */
import { LAZY_SYSTEMS, PRESETS } from '../../core/index.ts';
import { lazySystemOfPreset, loadSystem } from '../../core/systems/index.ts';
import type { TourController, TourHost } from './tour.ts';

export interface TourLaunch {
  /** `tour=1` in the link. */
  tour: boolean;
  /** `stop=N` (1-based), or null. */
  stop: string | null;
}

/** The tour's launch options from the link's query (or, after a scenario, its hash). */
export function tourLaunch(search: string, hash: string): TourLaunch {
  const q = new URLSearchParams(search.startsWith('?') ? search.slice(1) : search);
  const h = new URLSearchParams(hash.startsWith('#') ? hash.slice(1) : hash);
  const tour = (q.get('tour') ?? h.get('tour') ?? '').toLowerCase();
  return { tour: ['1', 'true', 'yes', 'on'].includes(tour), stop: q.get('stop') ?? h.get('stop') };
}

/** +1, −1, or 0 for a key the tour does not take; 'again' for F5. */
export function tourKey(e: KeyboardEvent): 1 | -1 | 0 | 'again' {
  if (e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey) return 0;
  const t = e.target instanceof Element ? e.target : null;
  if (t?.closest('textarea, select, [contenteditable=""], [contenteditable="true"], dialog[open]')) return 0;
  const input = t?.closest('input');
  if (input && !['checkbox', 'radio', 'button', 'submit', 'reset'].includes(input.type)) return 0;
  const arrow = e.key === 'ArrowRight' || e.key === 'ArrowLeft';
  // A focused target handle moves with the arrows (targetHandles.ts): there they stay its own.
  if (arrow && t?.closest('.handles')) return 0;
  if (e.key === 'PageDown' || e.key === 'ArrowRight' || e.key === 'n' || e.key === 'N') return 1;
  if (e.key === 'PageUp' || e.key === 'ArrowLeft' || e.key === 'b' || e.key === 'B') return -1;
  if (e.key === 'F5') return 'again';
  return 0;
}

export class TourLoader {
  private readonly host: TourHost;
  private readonly button: HTMLButtonElement;
  private readonly slot: HTMLElement;
  private readonly notice: (text: string) => void;
  private controller: TourController | null = null;
  private touring = false;

  constructor(host: TourHost, button: HTMLButtonElement, slot: HTMLElement, notice: (text: string) => void) {
    this.host = host;
    this.button = button;
    this.slot = slot;
    this.notice = notice;
    button.addEventListener('click', () =>
      this.touring ? this.controller?.end() : void this.start(null, true),
    );
    window.addEventListener('keydown', (e) => this.onKey(e), true);
    this.drawButton();
  }

  get active(): boolean {
    return this.touring;
  }

  /** Starts the tour at the link's `stop` value (null: the first stop); `fromUser` also asks for fullscreen. */
  async start(stop: string | null, fromUser: boolean): Promise<void> {
    this.touring = true;
    this.drawButton();
    const c = await this.load();
    if (!c) {
      this.touring = false;
      this.drawButton();
      return;
    }
    const { positionFromParam } = await import('./tourFormat.ts');
    await c.go(positionFromParam(stop, c.count), fromUser);
  }

  private async load(): Promise<TourController | null> {
    if (this.controller) return this.controller;
    try {
      const [{ TourController }, { parseTour }, { LECTURE_TOUR }] = await Promise.all([
        import('./tour.ts'),
        import('./tourFormat.ts'),
        import('./lectureTour.ts'),
      ]);
      const parsed = parseTour(LECTURE_TOUR, [
        ...new Set([...PRESETS.map((p) => p.id), ...LAZY_SYSTEMS.flatMap((l) => l.presets)]),
      ]);
      if (!parsed.ok) {
        this.notice(`The lecture tour cannot be read: ${parsed.errors.slice(0, 3).join('; ')}`);
        return null;
      }
      // The stops' systems whose descriptions are chunks of their own come with the tour, so that
      // every stop's preset opens at once when it is reached.
      const lazy = new Set(parsed.tour.stops.flatMap((s) => lazySystemOfPreset(s.preset)?.id ?? []));
      await Promise.all([...lazy].map((id) => loadSystem(id)));
      const host: TourHost = {
        ...this.host,
        store: this.host.store,
        ended: () => {
          this.touring = false;
          this.drawButton();
          this.host.ended();
        },
      };
      this.controller = new TourController(host, parsed.tour, this.slot);
      return this.controller;
    } catch {
      this.notice(
        'The lecture tour could not be loaded (check the connection); press Lecture tour to try again.',
      );
      return null;
    }
  }

  private onKey(e: KeyboardEvent): void {
    if (!this.touring) return;
    const k = tourKey(e);
    if (k === 0) return;
    e.preventDefault();
    e.stopImmediatePropagation();
    const c = this.controller;
    if (!c) return; // still loading: the first stop is on its way
    if (k === 'again') void c.go(c.position, true);
    else c.move(k);
  }

  private drawButton(): void {
    const b = this.button;
    b.setAttribute('aria-pressed', String(this.touring));
    const tip = this.touring
      ? 'End the lecture tour (the app stays as it is)'
      : 'Lecture tour: the lecture stop by stop, from a clicker (PageDown / PageUp), in presentation mode';
    b.title = tip;
    b.setAttribute('aria-label', tip);
    const label = b.querySelector('.label');
    if (label) label.textContent = this.touring ? 'End tour' : 'Lecture tour';
  }
}
