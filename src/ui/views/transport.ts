/**
 * The transport bar: play / pause, single step, reset, and the speed slider (1 iteration per second to
 * as fast as the worker goes). It shows the store's state and forwards clicks; the keyboard shortcuts
 * (app.ts) call the same handlers.
 */
import type { AppStore } from '../store.ts';
import { SPEEDS } from '../settings.ts';

export interface TransportElements {
  play: HTMLButtonElement;
  step: HTMLButtonElement;
  reset: HTMLButtonElement;
  speed: HTMLInputElement;
  speedLabel: HTMLElement;
}

export interface TransportEvents {
  togglePlay(): void;
  step(): void;
  reset(): void;
  speed(index: number): void;
}

export function speedText(index: number): string {
  const s = SPEEDS[index] ?? 'max';
  return s === 'max' ? 'max' : `${s} it/s`;
}

export class Transport {
  private readonly el: TransportElements;
  private readonly store: AppStore;

  constructor(el: TransportElements, store: AppStore, events: TransportEvents) {
    this.el = el;
    this.store = store;
    el.speed.min = '0';
    el.speed.max = String(SPEEDS.length - 1);
    el.speed.step = '1';
    el.play.addEventListener('click', () => events.togglePlay());
    el.step.addEventListener('click', () => events.step());
    el.reset.addEventListener('click', () => events.reset());
    el.speed.addEventListener('input', () => events.speed(Number(el.speed.value)));
  }

  draw(): void {
    const { el, store } = this;
    // The button says the transport's state, nothing else: while playing it reads Pause, also when
    // the run has stopped (converged, stalled, diverged, at its limit). Playing is live: a dragged
    // target, an edit or a new preset is solved at once, which is what a user who pressed Play and
    // saw it converge expects of the next drag. Pause makes the next ones wait; Play on a stopped run
    // runs it on (RunController.togglePlay).
    const ended = store.runEnded();
    const running = store.playing;
    const label = running ? 'Pause' : 'Play';
    const state = `${label}|${ended}`;
    if (el.play.dataset.state !== state) {
      el.play.dataset.state = state;
      el.play.querySelector('.label')!.textContent = label;
      el.play.querySelector('.icon')!.textContent = running ? '❚❚' : '▶';
      el.play.setAttribute('aria-pressed', String(running));
      const tip = ended
        ? 'Pause: the run has stopped (see Status); while playing, every change is solved at once (Space or P)'
        : running
          ? 'Pause the optimization (Space or P)'
          : 'Play the optimization; a stopped run runs on from where it stopped (Space or P)';
      el.play.title = tip;
      el.play.setAttribute('aria-label', tip);
    }
    // Step while an earlier iterate is shown goes back to the live run and steps it: said on the button.
    const stepTip = store.recall
      ? `Step: back to the live run${store.frame ? ` (iteration ${store.frame.iteration})` : ''}, then one iteration from there (S or →)`
      : 'Step: exactly one iteration, then pause (S or →)';
    if (el.step.title !== stepTip) {
      el.step.title = stepTip;
      el.step.setAttribute('aria-label', stepTip);
    }
    if (el.speed.value !== String(store.speedIndex)) el.speed.value = String(store.speedIndex);
    const text = speedText(store.speedIndex);
    el.speed.setAttribute('aria-valuetext', text);
    if (el.speedLabel.textContent !== text) el.speedLabel.textContent = text;
  }
}
