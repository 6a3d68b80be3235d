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
    // Playing but the run has stopped (converged, diverged, limit): nothing runs, so offer Play,
    // which runs again (see App.togglePlay).
    const ended = store.runEnded();
    const running = store.playing && !ended;
    const label = running ? 'Pause' : 'Play';
    const state = `${label}|${ended}`;
    if (el.play.dataset.state !== state) {
      el.play.dataset.state = state;
      el.play.querySelector('.label')!.textContent = label;
      el.play.querySelector('.icon')!.textContent = running ? '❚❚' : '▶';
      el.play.setAttribute('aria-pressed', String(running));
      const tip = ended
        ? 'Play: the run has stopped (see Status), Play runs it again (Space or P)'
        : 'Play or pause the optimization (Space or P)';
      el.play.title = tip;
      el.play.setAttribute('aria-label', tip);
    }
    if (el.speed.value !== String(store.speedIndex)) el.speed.value = String(store.speedIndex);
    const text = speedText(store.speedIndex);
    el.speed.setAttribute('aria-valuetext', text);
    if (el.speedLabel.textContent !== text) el.speedLabel.textContent = text;
  }
}
