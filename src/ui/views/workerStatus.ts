/**
 * The solver worker's health line: one line under the top bar saying that the solver
 * stopped and a fresh one resumed, or that it failed again on this scenario and was not restarted,
 * then with a button offering the last good scenario. It draws `store.workerStatus`; built with DOM
 * calls (no innerHTML), so no text can become markup.
 */
import type { AppStore } from '../store.ts';

export class WorkerStatusLine {
  private readonly text: HTMLSpanElement;
  private readonly offer: HTMLButtonElement;
  private shown: string | null = null;

  constructor(
    private readonly root: HTMLElement,
    private readonly store: AppStore,
    onOffer: () => void,
  ) {
    this.text = document.createElement('span');
    this.offer = document.createElement('button');
    this.offer.type = 'button';
    this.offer.dataset.testid = 'worker-status-offer';
    this.offer.hidden = true;
    // A tooltip like every button's (replaced by the offer's own words when one is shown).
    this.offer.title = 'Load the last good scenario and start the solver again';
    this.offer.setAttribute('aria-label', this.offer.title);
    this.offer.addEventListener('click', onOffer);
    root.replaceChildren(this.text, this.offer);
    root.hidden = true;
  }

  draw(): void {
    const st = this.store.workerStatus;
    const key = st ? `${st.kind}|${st.text}|${st.offer ?? ''}` : null;
    if (key === this.shown) return;
    this.shown = key;
    this.root.hidden = st === null;
    this.root.dataset.kind = st?.kind ?? '';
    this.text.textContent = st?.text ?? '';
    this.offer.hidden = !st?.offer;
    this.offer.textContent = st?.offer ?? '';
    if (st?.offer) {
      this.offer.title = st.offer;
      this.offer.setAttribute('aria-label', st.offer);
    }
  }
}
