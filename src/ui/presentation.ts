/**
 * Presentation mode: the page laid out for a projector. The main chart, the current
 * iterate and the current block of the sensitivity table share one screen with no scrolling at
 * 1280×720 and 1024×768, in type sized for a lecture room (style.css, `:root[data-present]`); the
 * settings, the keyframes, the convergence chart and the keyboard card move into a drawer that opens
 * on demand. The lesson panel and the loss landscape (their slots, filled by their own views) get the
 * column beside the chart, each scrolling inside its box, so they never push the chart or the table
 * off screen.
 *
 * Entered from the toggle button, the key F, or `present=1` in the URL (urlState.ts); this file comes in
 * a chunk of its own, loaded by presentationLoader.ts at the first of those or after the first chart. From a click or
 * a key it also asks for fullscreen (the Fullscreen API needs a user gesture, so a link cannot); a
 * browser that refuses leaves the mode working in the window. It changes no physics: it sets
 * `store.presenting` (the main chart's sizes, theme.ts) and the table's page width, and moves DOM
 * nodes, which keep their listeners and the views' references.
 */
import type { AppStore } from './store.ts';
import { isPresentKey } from './presentationLoader.ts';
import { withLaunchParam } from './urlState.ts';

export interface PresentationElements {
  toggle: HTMLButtonElement;
  /** Opens the drawer; shown only in presentation mode. */
  settingsButton: HTMLButtonElement;
  drawer: HTMLElement;
  drawerBody: HTMLElement;
  drawerClose: HTMLButtonElement;
  /** The cards that go into the drawer while presenting, in the order they appear there. */
  drawerCards: HTMLElement[];
  /** Shows the loss landscape's slot in the chart's place; offered while that slot has content. */
  landscapeToggle: HTMLButtonElement;
  /** Shows the lesson panel in the table's place (the table is one press away). */
  lessonToggle: HTMLButtonElement;
  landscapeSlot: HTMLElement;
  /** The main chart's element: in this layout its size follows the page's grid, not the window. */
  chart: HTMLElement;
}

export interface PresentationEvents {
  /** The layout changed: redraw what depends on it (chart sizes, table page width). */
  changed(presenting: boolean): void;
}

/**
 * How many of the transport's buttons can give up their words for their icons to keep its one row
 * (style.css, `.transport[data-compact]`: 1 the settings, 2 also reset, 3 also step).
 */
const COMPACT_LEVELS = 3;

/** Where a card sat before it moved into the drawer, to put it back exactly there. */
interface Home {
  card: HTMLElement;
  marker: Comment;
}

export class Presentation {
  private readonly el: PresentationElements;
  private readonly store: AppStore;
  private readonly events: PresentationEvents;
  private homes: Home[] = [];
  /** The element that had focus when the drawer opened (focus returns there). */
  private returnFocus: HTMLElement | null = null;
  /** Whether this mode asked for fullscreen (so leaving the mode leaves only a fullscreen it made). */
  private madeFullscreen = false;
  /** Whether the mode wants fullscreen now (the last press's state), and whether a request or exit is under way. */
  private fullscreenWanted = false;
  private fullscreenBusy = false;
  /** The row of transport buttons (the toggle's toolbar), fitted to one row while presenting. */
  private readonly transport: HTMLElement | null;

  constructor(el: PresentationElements, store: AppStore, events: PresentationEvents) {
    this.el = el;
    this.store = store;
    this.events = events;
    el.toggle.addEventListener('click', () => this.toggle(true));
    el.settingsButton.addEventListener('click', () =>
      this.drawerOpen ? this.closeDrawer() : this.openDrawer(),
    );
    el.drawerClose.addEventListener('click', () => this.closeDrawer());
    // Capture phase: this file comes in a chunk of its own after the keymap's listener (keymap.ts) was
    // bound, and Escape must close the drawer before the keymap takes it (leave the history scrubber).
    document.addEventListener('keydown', (e) => this.onKey(e), true);
    el.landscapeToggle.addEventListener('click', () => this.showLandscape(!this.landscapeShown));
    el.lessonToggle.addEventListener('click', () => this.showLesson(!this.lessonShown));
    // The landscape's view fills its slot at start-up or later: offer the tab once it has something.
    new MutationObserver(() => this.drawToggle()).observe(el.landscapeSlot, { childList: true });
    // Plotly resizes a responsive chart on window resize only. Here the chart's box also changes when
    // the readout, the table's pager or the lesson panel change height: pass that on (once per frame).
    let pending = false;
    new ResizeObserver(() => {
      if (!this.store.presenting || pending) return;
      pending = true;
      requestAnimationFrame(() => {
        pending = false;
        window.dispatchEvent(new Event('resize'));
      });
    }).observe(el.chart);
    // The transport's row: fitted again whenever its box changes (the window, a label's words, fonts).
    this.transport = el.toggle.closest<HTMLElement>('.transport');
    if (this.transport) new ResizeObserver(() => this.fitTransport()).observe(this.transport);
    this.drawToggle();
  }

  /**
   * The transport in one row while presenting: a projector's 1024 px take the English words with a
   * few pixels to spare, and a longer language's not (German's need about 200 px more). Until the row
   * fits, buttons give up their words for their icons, the least needed first (COMPACT_LEVELS: the
   * settings' cog, then reset, then step); each keeps its words as its tool tip and accessible name,
   * and Play keeps its words at every level. The row is measured in its full form first, so a wider
   * window gives the words back. Synchronous (one layout per level tried), so no frame shows a try.
   */
  private fitTransport(): void {
    const bar = this.transport;
    if (!bar) return;
    const wraps = (): boolean => {
      let tallest = 0;
      for (const c of Array.from(bar.children) as HTMLElement[]) tallest = Math.max(tallest, c.offsetHeight);
      return bar.clientHeight > tallest * 1.5;
    };
    let level = 0;
    delete bar.dataset.compact;
    if (this.store.presenting)
      while (level < COMPACT_LEVELS && wraps()) bar.dataset.compact = String(++level);
  }

  get drawerOpen(): boolean {
    return !this.el.drawer.hidden;
  }

  /** Enters or leaves the mode; `fromUser` (a click or key) also enters or leaves fullscreen. */
  set(on: boolean, fromUser: boolean): void {
    if (on === this.store.presenting) return;
    this.store.presenting = on;
    const root = document.documentElement;
    if (on) {
      root.dataset.present = '1';
      this.moveCardsToDrawer();
    } else {
      this.closeDrawer();
      this.showLandscape(false);
      delete root.dataset.present;
      this.moveCardsHome();
    }
    this.drawToggle();
    this.fitTransport();
    history.replaceState(history.state, '', withLaunchParam(location.href, 'present', on ? '1' : null));
    if (fromUser) this.fullscreen(on);
    this.events.changed(on);
  }

  toggle(fromUser: boolean): void {
    this.set(!this.store.presenting, fromUser);
  }

  get landscapeShown(): boolean {
    return document.documentElement.dataset.presentView === 'landscape';
  }

  /** In presentation mode, the landscape in the chart's place (a tab: the chart is one press away). */
  showLandscape(on: boolean): void {
    const root = document.documentElement;
    if (on && this.store.presenting) root.dataset.presentView = 'landscape';
    else delete root.dataset.presentView;
    this.el.landscapeToggle.setAttribute('aria-pressed', String(this.landscapeShown));
    window.dispatchEvent(new Event('resize'));
  }

  get lessonShown(): boolean {
    return document.documentElement.dataset.presentTable === 'lesson';
  }

  /**
   * In presentation mode, the lesson panel in the table's place: on a 720 px projector the chart, the
   * readout and one of the two (the table block or the lesson's live maths) fit at projector size.
   */
  showLesson(on: boolean): void {
    const root = document.documentElement;
    if (on && this.store.presenting) root.dataset.presentTable = 'lesson';
    else delete root.dataset.presentTable;
    this.el.lessonToggle.setAttribute('aria-pressed', String(this.lessonShown));
    window.dispatchEvent(new Event('resize'));
  }

  openDrawer(): void {
    if (!this.store.presenting || this.drawerOpen) return;
    const active = document.activeElement;
    this.returnFocus =
      active instanceof HTMLElement && active !== document.body ? active : this.el.settingsButton;
    this.el.drawer.hidden = false;
    this.el.settingsButton.setAttribute('aria-expanded', 'true');
    // Plotly sizes a chart drawn while hidden at its default width: let the convergence chart refit.
    window.dispatchEvent(new Event('resize'));
    this.el.drawerClose.focus();
  }

  closeDrawer(): void {
    if (!this.drawerOpen) return;
    this.el.drawer.hidden = true;
    this.el.settingsButton.setAttribute('aria-expanded', 'false');
    const back = this.returnFocus;
    this.returnFocus = null;
    if (back && back.isConnected) back.focus();
  }

  private drawToggle(): void {
    const on = this.store.presenting;
    const t = this.el.toggle;
    t.setAttribute('aria-pressed', String(on));
    const label = t.querySelector('.label');
    if (label) label.textContent = on ? 'Exit presentation' : 'Present';
    // The accessible name starts with the visible label (WCAG 2.5.3, "label in name").
    const tip = on
      ? 'Exit presentation (F): back to the full page with every panel'
      : 'Present (F): chart, numbers and table on one screen in large type, fullscreen where allowed';
    t.title = tip;
    t.setAttribute('aria-label', tip);
    this.el.settingsButton.hidden = !on;
    this.el.landscapeToggle.hidden = !on || this.el.landscapeSlot.childElementCount === 0;
    this.el.lessonToggle.hidden = !on;
    if (!on && this.lessonShown) this.showLesson(false);
  }

  private moveCardsToDrawer(): void {
    if (this.homes.length > 0) return;
    for (const card of this.el.drawerCards) {
      const marker = document.createComment(`home of ${card.className}`);
      card.before(marker);
      this.homes.push({ card, marker });
      this.el.drawerBody.appendChild(card);
    }
  }

  private moveCardsHome(): void {
    for (const { card, marker } of this.homes) {
      marker.replaceWith(card);
    }
    this.homes = [];
  }

  /**
   * Asks for fullscreen with the mode, or leaves the one it made. Requests and exits are asynchronous:
   * one is under way at a time, and when it settles the state is brought to the last press's
   * (presses faster than the browser's answers once ended presenting-off in fullscreen, or the reverse).
   */
  private fullscreen(on: boolean): void {
    this.fullscreenWanted = on;
    this.syncFullscreen();
  }

  private syncFullscreen(): void {
    if (this.fullscreenBusy) return; // brought in line when the operation under way settles
    const settle = (): void => {
      this.fullscreenBusy = false;
      this.syncFullscreen();
    };
    // The Fullscreen API may be missing, refused (an iframe, a policy, no gesture) or fail later: the
    // mode works in the window all the same, so every failure is caught and ignored.
    try {
      const full = document.fullscreenElement !== null;
      if (this.fullscreenWanted && !full && document.fullscreenEnabled) {
        this.madeFullscreen = true;
        this.fullscreenBusy = true;
        document.documentElement
          .requestFullscreen()
          .catch(() => {
            // Refused: not asked again until the next press (no loop of refusals).
            this.madeFullscreen = false;
            this.fullscreenWanted = false;
          })
          .finally(settle);
      } else if (!this.fullscreenWanted && full && this.madeFullscreen) {
        this.madeFullscreen = false;
        this.fullscreenBusy = true;
        document
          .exitFullscreen()
          .catch(() => {})
          .finally(settle);
      }
    } catch {
      this.madeFullscreen = false;
      this.fullscreenBusy = false;
    }
  }

  private onKey(e: KeyboardEvent): void {
    if (e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.key === 'Escape' && this.drawerOpen) {
      e.preventDefault();
      this.closeDrawer();
      return;
    }
    if (e.key === 'Tab' && this.drawerOpen) {
      this.keepFocusInDrawer(e);
      return;
    }
    if (!isPresentKey(e)) return;
    e.preventDefault();
    this.toggle(true);
  }

  /** Tab and Shift+Tab cycle inside the open drawer (it covers part of the page, like a dialog). */
  private keepFocusInDrawer(e: KeyboardEvent): void {
    const focusable = Array.from(
      this.el.drawer.querySelectorAll<HTMLElement>(
        'button:not([disabled]), input:not([disabled]):not([type="hidden"]), select:not([disabled]), textarea, a[href], [tabindex]:not([tabindex="-1"])',
      ),
    ).filter((x) => x.offsetParent !== null || x === this.el.drawerClose);
    if (focusable.length === 0) return;
    const first = focusable[0]!;
    const last = focusable[focusable.length - 1]!;
    const active = document.activeElement;
    const inside = active instanceof Node && this.el.drawer.contains(active);
    if (e.shiftKey && (active === first || !inside)) {
      e.preventDefault();
      last.focus();
    } else if (!e.shiftKey && (active === last || !inside)) {
      e.preventDefault();
      first.focus();
    }
  }
}
