/**
 * The header's subtitle (index.html `#subtitle`): what the current scenario's optimizer does, in one
 * sentence (src/ui/subtitle.ts). Drawn every render but recomputed only when the store's scenario is
 * another object (every edit replaces it), and the DOM is written only when the sentence changes, so a
 * drag (a new scenario per move, the same sentence) writes nothing.
 */
import type { Scenario } from '../../core/index.ts';
import type { AppStore } from '../store.ts';
import { subtitleOf } from '../subtitle.ts';

export class Subtitle {
  private seen: Scenario | null = null;
  private shown: string;

  constructor(
    private readonly el: HTMLElement,
    private readonly store: AppStore,
  ) {
    this.shown = el.textContent ?? '';
  }

  draw(): void {
    const s = this.store.scenario;
    if (s === this.seen) return;
    this.seen = s;
    const text = subtitleOf(s);
    if (text === this.shown) return;
    this.shown = text;
    this.el.textContent = text;
  }
}
