/**
 * Presentation mode's way in before its code has arrived: presentation.ts comes in a chunk of its own
 * (most visits never present). The Present button and the key F load it and then enter the
 * mode, as the loaded mode's own button and key do from then on; a link with present=1 loads it at
 * once. While it loads the button is marked busy and says "Loading…"; if it cannot be loaded the
 * notice line says so in one line, and the next press tries again.
 */
import type { Presentation, PresentationElements, PresentationEvents } from './presentation.ts';
import type { AppStore } from './store.ts';
import { LazyView } from './views/lazyView.ts';

/** Whether a key press is presentation mode's F (not typed into a field, no modifier). */
export function isPresentKey(e: KeyboardEvent): boolean {
  if (e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey) return false;
  if (e.key !== 'f' && e.key !== 'F') return false;
  const t = e.target as HTMLElement | null;
  return !t?.closest('input, select, textarea, [contenteditable="true"]');
}

export class LazyPresentation {
  private readonly view: LazyView<Presentation>;
  /** The state the presses while the code loads ask for (each F press toggles it), or null. */
  private wanted: boolean | null = null;

  constructor(
    private readonly el: PresentationElements,
    store: AppStore,
    events: PresentationEvents,
    private readonly notice: (text: string) => void,
  ) {
    this.view = new LazyView({
      slot: el.toggle,
      what: 'presentation mode',
      create: () => import('./presentation.ts').then((m) => new m.Presentation(el, store, events)),
    });
    // Until the mode's code is here; after that, its own listeners (added at construction) take over.
    // Each press toggles, also while the code loads (100 presses at load lost toggles: each said
    // "enter"), and the mode takes the last press's state once it is here.
    const press = (): void => {
      this.wanted = !(this.wanted ?? store.presenting);
      void this.set(this.wanted, true).then(() => {
        if (this.view.now) this.wanted = null;
      });
    };
    el.toggle.addEventListener('click', () => {
      if (!this.view.now) press();
    });
    document.addEventListener('keydown', (e) => {
      if (this.view.now || !isPresentKey(e)) return;
      e.preventDefault();
      press();
    });
  }

  /** The mode once loaded, else null (nothing to leave or show while it is not). */
  get now(): Presentation | null {
    return this.view.now;
  }

  /** Loads the mode when needed, then enters or leaves it (`fromUser`: also fullscreen). */
  async set(on: boolean, fromUser: boolean): Promise<void> {
    const label = this.el.toggle.querySelector('.label');
    const text = label?.textContent ?? '';
    if (!this.view.now) {
      this.el.toggle.setAttribute('aria-busy', 'true');
      if (label) label.textContent = 'Loading…';
    }
    const mode = await this.view.load(false);
    this.el.toggle.removeAttribute('aria-busy');
    // Presses while it loaded: the last one's state wins over what this call was asked.
    if (this.wanted !== null) on = this.wanted;
    if (!mode) {
      if (label) label.textContent = text;
      this.notice(
        'Presentation mode could not be loaded (check the connection); press Present to try again.',
      );
      return;
    }
    mode.set(on, fromUser);
  }

  /** Loads the mode's code without entering it (after the first chart). */
  prefetch(): void {
    void this.view.load(false);
  }
}
