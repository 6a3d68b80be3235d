/**
 * The readout: iteration, objective, controls, gradient and its norm, and the run's status (running,
 * paused, or why it stopped), with the solver's vital signs (gradient method, cost per evaluation,
 * iterations per second, stability limit of the step size). Plain text in fixed elements, so screen
 * readers and tests read the same thing people see.
 */
import type { AppStore } from '../store.ts';
import { formatNumber, formatVector } from '../format.ts';

export interface ReadoutElements {
  iteration: HTMLElement;
  objective: HTMLElement;
  controls: HTMLElement;
  /** The controls' label: "u = v₀" in the lecture's case, "u" with god forces. */
  controlsLabel: HTMLElement;
  gradient: HTMLElement;
  gradientNorm: HTMLElement;
  stop: HTMLElement;
  solver: HTMLElement;
  /** The plain banner over the chart for divergence and other stops that need attention. */
  banner: HTMLElement;
}

const STOP_LABEL = {
  converged: 'Converged',
  'iteration-limit': 'Iteration limit',
  diverged: 'Diverged',
} as const;

export class Readout {
  private readonly el: ReadoutElements;
  private readonly store: AppStore;

  constructor(el: ReadoutElements, store: AppStore) {
    this.el = el;
    this.store = store;
  }

  draw(): void {
    const { el, store } = this;
    const f = store.frame;
    const set = (e: HTMLElement, text: string): void => {
      if (e.textContent !== text) e.textContent = text;
    };
    if (!f) {
      set(el.iteration, '–');
      set(el.objective, '–');
      set(el.controls, '–');
      set(el.gradient, '–');
      set(el.gradientNorm, '–');
      set(el.stop, store.workerProblem || 'starting…');
      el.banner.hidden = store.workerProblem === '';
      set(el.banner, store.workerProblem);
      return;
    }
    const controlsLabel = store.scenario.controls === 'initial-velocity' ? 'Controls u = v₀' : 'Controls u';
    set(el.controlsLabel, controlsLabel);
    set(el.iteration, String(f.iteration));
    set(el.objective, formatNumber(f.objective, 8));
    set(el.controls, formatVector(f.controls, 8));
    set(el.gradient, formatVector(f.gradient, 8));
    set(el.gradientNorm, formatNumber(f.gradientNorm, 6));

    let status: string;
    if (f.stop) status = f.stopDetail ? `Stopped: ${f.stopDetail}` : STOP_LABEL[f.stop];
    else if (store.draggingKeyframe !== null) status = 'Following the target (solving at full speed)';
    else status = store.playing ? 'Running' : 'Paused';
    set(el.stop, status);
    el.stop.dataset.stop = f.stop ?? (store.playing ? 'running' : 'paused');

    const parts = [
      `gradient: ${f.gradientMethod}`,
      `${formatNumber(f.evaluationMs * 1000, 3)} µs per evaluation`,
    ];
    if (f.iterationsPerSecond > 0) parts.push(`${formatNumber(f.iterationsPerSecond, 3)} it/s`);
    const step = store.scenario.optimizer.stepSize;
    if (f.stabilityLimit !== null && store.scenario.optimizer.method === 'gd') {
      const above = step > f.stabilityLimit;
      parts.push(
        `step ${formatNumber(step, 4)} ${above ? '>' : '≤'} stability limit ${formatNumber(f.stabilityLimit, 4)}`,
      );
    }
    set(el.solver, parts.join(' · '));

    let banner = store.workerProblem;
    if (!banner && f.stop === 'diverged') {
      banner = `The optimization ${f.stopDetail}.`;
      if (f.stabilityLimit !== null && step > f.stabilityLimit)
        banner += ` The step size ${formatNumber(step, 4)} is above this problem’s stability limit ${formatNumber(f.stabilityLimit, 4)}: lower it, or press Reset.`;
      else banner += ' The last finite arc is shown. Lower the step size, or press Reset.';
    }
    set(el.banner, banner);
    el.banner.hidden = banner === '';
  }
}
