/**
 * The stability gauge under the step-size field: where the fixed-step GD step sits against this
 * problem's stability limit 2 / λmax (λmax the largest eigenvalue of the Gauss–Newton matrix at the
 * iterate, estimated by the worker with a few power iterations).
 *
 * Why these zones: on a quadratic, one GD step multiplies the error along an eigenvector of eigenvalue
 * λ by (1 − step · λ). Below limit/2 = 1/λmax that factor is in [0, 1): the iterates approach
 * monotonically. Between limit/2 and the limit it is in (−1, 0): they overshoot and oscillate, but
 * still converge (the lecture's 0.01 against 1/81 ≈ 0.0123). Above the limit |1 − step · λ| > 1:
 * they diverge (the lecture's 0.02).
 *
 * Plain DOM and SVG (no Plotly): one bar, three zones, two ticks, one marker; rebuilt only when the
 * numbers it shows change. The numbers are also on data attributes for tests.
 */
import { OPTIMIZERS } from '../../core/index.ts';
import type { Scenario } from '../../core/index.ts';
import type { AppStore } from '../store.ts';
import { formatNumber } from '../format.ts';

const SVG = 'http://www.w3.org/2000/svg';
/** The bar's drawing width in SVG units (it scales with the panel). */
const W = 300;

export type StabilityZone = 'monotone' | 'oscillating' | 'above' | 'unknown' | 'not-applicable';

/** "0.012346 (1/81)": the limit, and its reciprocal when that is (nearly) a whole number. */
export function formatLimit(limit: number): string {
  const r = 1 / limit;
  const whole = Math.round(r);
  const nice = whole >= 2 && whole <= 1e6 && Math.abs(r - whole) <= 1e-6 * r;
  return `${formatNumber(limit, 5)}${nice ? ` (1/${whole})` : ''}`;
}

/** Which zone a step is in, given the limit 2/λmax. */
export function zoneOf(step: number, limit: number): StabilityZone {
  if (step > limit) return 'above';
  return step > limit / 2 ? 'oscillating' : 'monotone';
}

/** The scenario apart from the optimizer: the limit belongs to the problem, not to the step. */
function problemKey(s: Scenario): string {
  return JSON.stringify({ ...s, optimizer: null, name: null });
}

export class StabilityGauge {
  private readonly el: HTMLElement;
  private readonly store: AppStore;
  private readonly svg: SVGSVGElement;
  private readonly text: HTMLElement;
  private readonly note: HTMLElement;
  /** Zone names under the bar, sized like the zones. */
  private readonly scale: HTMLElement;
  private drawn = '';
  /** The last limit the worker reported for a problem: a diverged iterate has none, the problem still does. */
  private known: { key: string; limit: number } | null = null;

  constructor(el: HTMLElement, store: AppStore) {
    this.el = el;
    this.store = store;
    el.classList.add('stability-gauge');
    el.dataset.testid = 'stability-gauge';
    this.svg = document.createElementNS(SVG, 'svg');
    this.svg.setAttribute('viewBox', `0 0 ${W} 30`);
    this.svg.setAttribute('preserveAspectRatio', 'none');
    this.svg.setAttribute('aria-hidden', 'true');
    this.text = document.createElement('p');
    this.text.className = 'gauge-text';
    this.text.dataset.testid = 'stability-text';
    this.note = document.createElement('p');
    this.note.className = 'gauge-note';
    this.scale = document.createElement('div');
    this.scale.className = 'gauge-scale';
    this.scale.setAttribute('aria-hidden', 'true');
    el.append(this.svg, this.scale, this.text, this.note);
  }

  draw(): void {
    const s = this.store.scenario;
    const key = problemKey(s);
    // Only the current run's frames describe this scenario: right after a change the last frame is
    // still the previous problem's, and its limit must not be filed under the new one.
    const frame = this.store.frame;
    const reported = frame !== null && frame.runId === this.store.runId ? frame.stabilityLimit : null;
    if (reported !== null && Number.isFinite(reported) && reported > 0) this.known = { key, limit: reported };
    const limit = this.known && this.known.key === key ? this.known.limit : null;
    const step = s.optimizer.stepSize;
    const method = s.optimizer.method;
    const state = `${method}|${step}|${limit}|${this.store.frame ? 1 : 0}`;
    if (state === this.drawn) return;
    this.drawn = state;

    const el = this.el;
    el.dataset.step = String(step);
    el.dataset.limit = limit === null ? '' : String(limit);
    const lim = limit === null ? '' : ` · limit ${formatLimit(limit)}`;
    if (!OPTIMIZERS[method].fixedStep) {
      this.setZone('not-applicable');
      this.svg.replaceChildren();
      this.svg.toggleAttribute('hidden', true);
      this.scale.hidden = true;
      this.scale.replaceChildren();
      this.text.textContent =
        limit === null
          ? 'The stability limit is for fixed-step GD only'
          : `Limit ${formatLimit(limit)}: for fixed-step GD only`;
      this.note.textContent = OPTIMIZERS[method].gaugeNote(limit, s.optimizer.momentum);
      return;
    }
    this.svg.toggleAttribute('hidden', limit === null);
    this.scale.hidden = limit === null;
    if (limit === null) {
      this.setZone('unknown');
      this.svg.replaceChildren();
      this.text.textContent = `step ${formatNumber(step, 5)} · limit ${this.store.frame ? 'not computed' : 'computing…'}`;
      this.note.textContent = this.store.frame
        ? 'The limit 2/λmax is estimated only up to about 50,000 steps (its power iterations would slow the solver).'
        : '';
      return;
    }
    const zone = zoneOf(step, limit);
    this.setZone(zone);
    this.text.textContent = `step ${formatNumber(step, 5)}${lim}`;
    this.note.textContent =
      zone === 'above'
        ? 'Above the limit 2/λmax: each step overshoots by more than it corrects, and the iterates diverge.'
        : zone === 'oscillating'
          ? 'Between limit/2 and the limit: the iterates overshoot and oscillate, but converge.'
          : 'Below limit/2: the iterates approach without overshooting (smaller is slower).';
    this.drawBar(step, limit);
  }

  private setZone(zone: StabilityZone): void {
    this.el.dataset.zone = zone;
  }

  private drawBar(step: number, limit: number): void {
    // Show 0 … 1.5 limit, widened (up to 3 limits) so a step above the limit is on the bar.
    const xmax = Math.max(1.5 * limit, Math.min(1.15 * step, 3 * limit));
    const px = (v: number): number => (Math.min(v, xmax) / xmax) * W;
    const rect = (x0: number, x1: number, cls: string): SVGRectElement => {
      const r = document.createElementNS(SVG, 'rect');
      r.setAttribute('x', String(px(x0)));
      r.setAttribute('width', String(Math.max(0, px(x1) - px(x0))));
      r.setAttribute('y', '9');
      r.setAttribute('height', '12');
      r.setAttribute('class', cls);
      return r;
    };
    const line = (v: number, cls: string, y0: number, y1: number): SVGLineElement => {
      const l = document.createElementNS(SVG, 'line');
      l.setAttribute('x1', String(px(v)));
      l.setAttribute('x2', String(px(v)));
      l.setAttribute('y1', String(y0));
      l.setAttribute('y2', String(y1));
      l.setAttribute('class', cls);
      l.setAttribute('vector-effect', 'non-scaling-stroke');
      return l;
    };
    const pct = (v: number): string => `${((Math.min(v, xmax) / xmax) * 100).toFixed(2)}%`;
    const zoneLabel = (text: string, x0: number, x1: number, cls: string): HTMLSpanElement => {
      const span = document.createElement('span');
      span.textContent = text;
      span.className = cls;
      span.style.left = pct(x0);
      span.style.width = `calc(${pct(x1)} - ${pct(x0)})`;
      return span;
    };
    this.scale.replaceChildren(
      zoneLabel('smooth', 0, limit / 2, 'monotone'),
      zoneLabel('oscillates', limit / 2, limit, 'oscillating'),
      zoneLabel('diverges', limit, xmax, 'above'),
    );
    const marker = document.createElementNS(SVG, 'polygon');
    const m = Math.min(px(step), W - 1);
    marker.setAttribute('points', `${m - 6},0 ${m + 6},0 ${m},9`);
    marker.setAttribute('class', step > xmax ? 'marker off-scale' : 'marker');
    this.svg.replaceChildren(
      rect(0, limit / 2, 'zone monotone'),
      rect(limit / 2, limit, 'zone oscillating'),
      rect(limit, xmax, 'zone above'),
      line(limit / 2, 'tick half', 9, 24),
      line(limit, 'tick limit', 5, 30),
      line(step, 'step', 6, 24),
      marker,
    );
  }
}
