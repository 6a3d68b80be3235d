/**
 * The history scrubber (in the stage card's #history-slot): a range input over the iterations of the
 * current run the worker still keeps (the last 2,048 with two controls; fewer with very many), a
 * status that says plainly which iteration the page shows, and a Live button. Moving the slider asks
 * the controller to recall that iteration (the worker recomputes its arc, numbers and table block);
 * Live, Escape, or dragging to the right end return to the live run.
 */
import type { AppStore } from '../store.ts';

export interface HistoryEvents {
  /** Show iteration n of the current run (n at the live end means: back to live). */
  scrub(iteration: number): void;
  /** Back to the live run. */
  live(): void;
}

export class HistoryScrubber {
  readonly input: HTMLInputElement;
  private readonly root: HTMLElement;
  private readonly status: HTMLElement;
  private readonly liveButton: HTMLButtonElement;
  private readonly store: AppStore;

  constructor(slot: HTMLElement, store: AppStore, events: HistoryEvents) {
    this.store = store;
    this.root = document.createElement('div');
    this.root.className = 'history';
    this.root.setAttribute('role', 'group');
    this.root.setAttribute('aria-label', 'History of this run');
    const label = document.createElement('label');
    label.htmlFor = 'history-range';
    label.textContent = 'History';
    this.input = document.createElement('input');
    this.input.type = 'range';
    this.input.id = 'history-range';
    this.input.dataset.testid = 'history';
    this.input.min = '0';
    this.input.max = '0';
    this.input.step = '1';
    this.input.value = '0';
    this.input.setAttribute('aria-describedby', 'history-status');
    const status = document.createElement('output');
    status.htmlFor.add('history-range');
    this.status = status;
    this.status.id = 'history-status';
    this.status.className = 'history-status';
    this.status.dataset.testid = 'history-status';
    this.liveButton = document.createElement('button');
    this.liveButton.type = 'button';
    this.liveButton.className = 'history-live';
    this.liveButton.dataset.testid = 'history-live';
    this.liveButton.textContent = 'Live';
    this.liveButton.setAttribute('aria-keyshortcuts', 'Escape');
    this.liveButton.title = 'Live: back to the running optimization (Escape)';
    this.liveButton.setAttribute('aria-label', this.liveButton.title);
    this.root.append(label, this.input, this.status, this.liveButton);
    slot.append(this.root);

    this.input.addEventListener('input', () => events.scrub(Number(this.input.value)));
    this.liveButton.addEventListener('click', () => events.live());
    this.root.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.store.recall) {
        e.preventDefault();
        events.live();
      }
    });
  }

  draw(): void {
    const s = this.store;
    const live = s.frame;
    const recall = s.recall;
    const max = live ? live.iteration : 0;
    const min = live ? Math.min(live.recallFrom, max) : 0;
    const set = (name: 'min' | 'max', v: number): void => {
      if (this.input[name] !== String(v)) this.input[name] = String(v);
    };
    set('min', min);
    set('max', max);
    const value = recall ? recall.iteration : max;
    // While the pointer drags it this is the value it just reported (recall.iteration), so no jump.
    if (this.input.value !== String(value)) this.input.value = String(value);
    this.input.disabled = !live || max === min;
    this.input.setAttribute('aria-valuetext', `iteration ${value}${recall ? '' : ' (live)'}`);
    const text = recall
      ? `Showing iteration ${recall.iteration}, not the live run (live: iteration ${max}; Step goes on from there)`
      : live
        ? `Live · iteration ${max}`
        : 'Live';
    if (this.status.textContent !== text) this.status.textContent = text;
    // How far back it reaches goes in the tooltip, not the text (whose length must not shift the page).
    const reach = `Iterations ${min}–${max} of this run can be shown${min > 0 ? ' (older ones are not kept)' : ''}`;
    if (this.input.title !== reach) this.input.title = reach;
    this.liveButton.disabled = recall === null;
    this.root.classList.toggle('recalling', recall !== null);
    this.root.closest('.stage')?.classList.toggle('history-mode', recall !== null);
  }
}
