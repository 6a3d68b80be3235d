/**
 * The compromise notice over the chart: when the run converged to a compromise it says so, why (by
 * the core's typed reason, Frame.compromise), and lists each keyframe's residual distance. Part of the
 * first paint (it sits under the chart), apart from the keyframe panel, which loads later.
 */
import type { Compromise } from '../../core/index.ts';
import { formatNumber } from '../format.ts';
import type { AppStore } from '../store.ts';

/** The compromise notice's explanation, by the core's typed reason (Frame.compromise). */
const COMPROMISE_WHY: Record<Exclude<Compromise, null>, string> = {
  effort:
    'the effort weight λ costs more than the keyframe misses it would remove; lower it to hit the targets closer.',
  keyframes:
    'the keyframes cannot all be met at once with these controls, so the optimizer stopped where their misses balance.',
  start:
    'a keyframe at step 0 asks to move the start position, which no control changes; move that keyframe to a later step, or move the start.',
  unmoved:
    'no control moves this body: a keyframe is on a pinned particle, which stays at the start position; key another particle.',
  flat: 'the gradient is zero here: no control moves a keyframe’s body at these controls (a ball at rest against a surface without bounce), so the optimizer has no direction; start from other controls.',
  reach:
    'the keyframe is out of reach from here: its body moves with the controls, but no small change brings it nearer.',
};

/**
 * The same reasons in a projector's few words: on the wall the notice keeps to two lines of 18-px type
 * (it must not scroll, and the chart keeps the height), with the cause and the remedy still said.
 */
const COMPROMISE_WHY_SHORT: Record<Exclude<Compromise, null>, string> = {
  effort: 'effort λ outweighs the misses; lower it.',
  keyframes: 'the keyframes cannot all be met at once.',
  start: 'a keyframe at step 0 asks to move the start; no control does.',
  unmoved: 'a keyframe is on a pinned particle; no control moves it.',
  flat: 'the gradient is zero: no control moves the keyed body here.',
  reach: 'the keyframe is out of reach: no small change brings it nearer.',
};

function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  className: string,
  text: string,
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  e.className = className;
  e.textContent = text;
  return e;
}

export class CompromiseNotice {
  constructor(
    private readonly compromise: HTMLElement,
    private readonly store: AppStore,
  ) {}

  /**
   * The notice over the chart when the optimum is a compromise, with every keyframe's miss (each in
   * its own element, data-testid `compromise-residual-i`, its value in data-value).
   */
  draw(): void {
    const s = this.store;
    const f = s.frame;
    const reason = f !== null && f.runId === s.runId ? f.compromise : null;
    if (!f || reason === null || f.keyframes.length !== s.scenario.keyframes.length) {
      if (!this.compromise.hidden) this.compromise.hidden = true;
      return;
    }
    const wall = s.presenting;
    const why = (wall ? COMPROMISE_WHY_SHORT : COMPROMISE_WHY)[reason];
    this.compromise.dataset.reason = reason;
    const key = `${wall}|${why}|${f.keyframes.map((r) => r.positionError).join(',')}|${s.scenario.keyframes.map((k) => k.step).join(',')}`;
    if (this.compromise.dataset.key !== key) {
      this.compromise.dataset.key = key;
      const steps = s.scenario.keyframes.map((k) => k.step);
      // On the wall the steps come first, then the numbers alone: "Misses (m) at k = 20, 40, 60: 0.0346
      // · 0.0858 · 0.0476" (keyframes that share a step are told apart by their number).
      const shared = new Set(steps).size < steps.length;
      const at = shared
        ? `${steps.map((_, i) => `#${i + 1}`).join(', ')} (k = ${steps.join(', ')})`
        : `k = ${steps.join(', ')}`;
      const parts: (Node | string)[] = wall
        ? [el('strong', '', 'Compromise:'), ` ${why} Misses (m) at ${at}: `]
        : [el('strong', '', 'The optimum is a compromise:'), ` ${why} Residual distances: `];
      f.keyframes.forEach((r, i) => {
        const k = s.scenario.keyframes[i]!;
        const text = wall
          ? formatNumber(r.positionError, 3)
          : `#${i + 1} (k = ${k.step}) ${formatNumber(r.positionError, 4)} m`;
        const item = el('span', 'residual-item', text);
        item.dataset.testid = `compromise-residual-${i}`;
        item.dataset.value = String(r.positionError);
        if (i > 0) parts.push(' · ');
        parts.push(item);
      });
      if (!wall) parts.push('.');
      this.compromise.replaceChildren(...parts);
    }
    this.compromise.hidden = false;
  }
}
