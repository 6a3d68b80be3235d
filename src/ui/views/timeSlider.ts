/**
 * The time slider under the main chart, for systems of many bodies (a rope): a range over the
 * timesteps 0..N choosing which timestep's chain the chart draws (store.timeStep), with Play, which
 * runs the current iterate's motion at its own speed (one step per dt seconds of page time) and stops
 * at N. Hidden for a single body. It draws from the store and keeps no state of its own; playing is
 * driven by the render clock (`draw(now)` asks for the next frame while it plays).
 */
import type { AppStore } from '../store.ts';
import { isChain, playedTimestep, shownTimestep } from '../bodyChain.ts';
import { formatNumber } from '../format.ts';

export class TimeSlider {
  readonly el: HTMLElement;
  private readonly range: HTMLInputElement;
  private readonly play: HTMLButtonElement;
  private readonly label: HTMLOutputElement;
  private readonly store: AppStore;
  private readonly requestFrame: () => void;

  /** Inserted into `parent` before `before` (or at its end). */
  constructor(parent: HTMLElement, before: Element | null, store: AppStore, requestFrame: () => void) {
    this.store = store;
    this.requestFrame = requestFrame;
    const el = document.createElement('div');
    el.className = 'time-slider';
    el.dataset.testid = 'time-slider';
    el.hidden = true;
    const play = document.createElement('button');
    play.type = 'button';
    play.dataset.testid = 'time-play';
    play.textContent = 'Play motion';
    play.title = 'Play the motion of the shown iterate from the slider’s timestep';
    play.setAttribute('aria-label', 'Play motion of the shown iterate from the slider’s timestep');
    const range = document.createElement('input');
    range.type = 'range';
    range.min = '0';
    range.step = '1';
    range.id = 'time-step';
    range.dataset.testid = 'time-step';
    range.setAttribute('aria-label', 'Timestep of the chain drawn');
    const label = document.createElement('output');
    label.htmlFor.add('time-step');
    label.dataset.testid = 'time-label';
    el.append(play, range, label);
    parent.insertBefore(el, before);
    this.el = el;
    this.range = range;
    this.play = play;
    this.label = label;
    range.addEventListener('input', () => {
      store.timePlay = null;
      store.timeStep = Number(range.value);
      store.touch('timeStep');
      requestFrame();
    });
    play.addEventListener('click', () => {
      const s = store.scenario;
      if (store.timePlay) store.timePlay = null;
      else {
        const at = shownTimestep(store.timeStep, s.steps, s.keyframes);
        store.timePlay = { since: performance.now(), from: at >= s.steps ? 0 : at };
      }
      store.touch('timeStep');
      requestFrame();
    });
  }

  /** Follows the store; while playing, moves the timestep on and asks for the next frame. */
  draw(now: number): void {
    const s = this.store;
    const layout = s.shownFrame?.layout;
    const chain = isChain(layout) || layout?.field !== undefined;
    if (this.el.hidden === chain) this.el.hidden = !chain;
    if (!chain) return;
    const { steps, dt, keyframes } = s.scenario;
    if (s.timePlay) {
      const step = playedTimestep(s.timePlay.from, now - s.timePlay.since, dt, steps);
      if (step !== s.timeStep) {
        s.timeStep = step;
        s.touch('timeStep');
      }
      if (step >= steps) s.timePlay = null;
      else this.requestFrame();
    }
    const step = shownTimestep(s.timeStep, steps, keyframes);
    const max = String(steps);
    if (this.range.max !== max) this.range.max = max;
    // The store wins: a move of the range sets it at once, so the two agree except while playing.
    if (this.range.value !== String(step)) this.range.value = String(step);
    const text = `step ${step} of ${steps} · t = ${formatNumber(step * dt, 4)} s`;
    if (this.label.textContent !== text) this.label.textContent = text;
    const playing = s.timePlay !== null;
    const playText = playing ? 'Pause motion' : 'Play motion';
    if (this.play.textContent !== playText) {
      this.play.textContent = playText;
      this.play.setAttribute('aria-pressed', String(playing));
      const what = playing
        ? 'Pause the motion'
        : 'Play the motion of the shown iterate from the slider’s timestep';
      this.play.title = what;
      this.play.setAttribute('aria-label', what);
    }
  }
}
