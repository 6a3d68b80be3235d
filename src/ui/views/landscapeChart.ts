/**
 * The loss landscape card (in #landscape-slot): phi around the run's iterates as contour lines of
 * log10 phi (traces named `landscape`, one per level), the optimizer's path as connected points (trace
 * `path`, the run's iterates), the current iterate, the Hessian's eigen-directions there (trace
 * `hessian`), and a caption with the stability limit 2/λmax of fixed-step GD against the current step.
 * With two controls the chart is the (u1, u2) plane itself; with more it is a slice through the
 * current iterate, labelled as such. Everything it draws comes from the worker's `landscape` message
 * (src/worker/landscapeJob.ts); this file only turns it into Plotly `scatter` traces (the only trace
 * type it uses, so it works with Plotly's basic partial bundle).
 */
import { plotlyNow } from '../plotly.ts';
import type { Config, Data, Layout } from 'plotly.js-dist-min';
import type { LandscapeFrame } from '../../worker/protocol.ts';
import type { AppStore } from '../store.ts';
import { OPTIMIZERS } from '../../core/index.ts';
import { formatNumber } from '../format.ts';
import { LANDSCAPE_PATH_MARKERS } from '../settings.ts';
import { COLORS, FONT, LANDSCAPE_COLORS, chartStyle } from '../theme.ts';
import { formatCount } from '../numberLocale.ts';

/** The stability limit as the lecture writes it: "1/81" when 1/limit is a whole number, else 3 digits. */
export function limitText(limit: number): string {
  const inv = 1 / limit;
  const whole = Math.round(inv);
  if (whole >= 1 && whole <= 1e6 && Math.abs(inv - whole) <= 1e-9 * inv) return `1/${whole}`;
  return formatNumber(limit, 3);
}

/** Colour of contour level li of n (dark for low phi, light for high). */
function levelColor(li: number, n: number): string {
  const t = n > 1 ? li / (n - 1) : 0;
  const lo = LANDSCAPE_COLORS.contourLow;
  const hi = LANDSCAPE_COLORS.contourHigh;
  const c = lo.map((v, k) => Math.round(v + (hi[k]! - v) * t));
  return `rgb(${c[0]}, ${c[1]}, ${c[2]})`;
}

/** How a contour level reads: log10 phi = -1.5 is phi = 0.0316. */
function levelLabel(level: number): string {
  return `log₁₀ φ = ${formatNumber(level, 3)} (φ = ${formatNumber(10 ** level, 3)})`;
}

export class LandscapeChart {
  /** The graph div (data-testid landscape). */
  readonly el: HTMLElement;
  readonly card: HTMLElement;
  private readonly caption: HTMLElement;
  private readonly subtitle: HTMLElement;
  private readonly store: AppStore;
  private drawing: Promise<unknown> | null = null;
  private readonly config: Partial<Config> = {
    responsive: true,
    displaylogo: false,
    scrollZoom: false,
    modeBarButtonsToRemove: ['select2d', 'lasso2d', 'sendChartToCloud'],
    toImageButtonOptions: { filename: 'spacetime-control-landscape', scale: 2 },
  };

  constructor(slot: HTMLElement, store: AppStore) {
    this.store = store;
    this.card = document.createElement('section');
    this.card.className = 'card landscape';
    this.card.setAttribute('aria-label', 'Loss landscape');
    const h = document.createElement('h2');
    h.textContent = 'Loss landscape ';
    this.subtitle = document.createElement('small');
    this.subtitle.textContent = 'φ over the two controls, contours on a log scale';
    h.append(this.subtitle);
    this.el = document.createElement('div');
    this.el.className = 'chart chart-landscape';
    this.el.dataset.testid = 'landscape';
    this.caption = document.createElement('p');
    this.caption.className = 'caption landscape-caption';
    this.caption.dataset.testid = 'landscape-caption';
    this.caption.setAttribute('aria-live', 'off');
    this.caption.textContent = 'Computing the landscape…';
    const body = document.createElement('div');
    body.className = 'landscape-body';
    body.append(this.el, this.caption);
    this.card.append(h, body);
    slot.append(this.card);
  }

  /** Whether a draw is still in progress (the render loop then tries again later). */
  get busy(): boolean {
    return this.drawing !== null;
  }

  draw(): Promise<unknown> | null {
    const l = this.store.landscape;
    this.drawCaption(l);
    if (!l || l.mode === 'off') {
      this.el.hidden = l !== null;
      return null;
    }
    this.el.hidden = false;
    this.subtitle.textContent =
      l.mode === 'plane'
        ? 'φ over the two controls, contours on a log scale'
        : 'a 2-D slice of φ through the current iterate, contours on a log scale';
    // Drawn once the chart library has loaded (its arrival bumps the `charts` topic).
    const Plotly = plotlyNow();
    if (!Plotly) return null;
    const { data, layout } = this.figure(l);
    const p = Plotly.react(this.el, data, layout, this.config).finally(() => {
      if (this.drawing === p) this.drawing = null;
    });
    this.drawing = p;
    return p;
  }

  private figure(l: LandscapeFrame): { data: Data[]; layout: Partial<Layout> } {
    const data: Data[] = [];
    // Contour lines, one trace per level (Plotly colours a line trace with one colour).
    const n = l.levels.length;
    const xs: (number | null)[][] = Array.from({ length: n }, () => []);
    const ys: (number | null)[][] = Array.from({ length: n }, () => []);
    for (let q = 0; q + 1 < l.lineStarts.length; q++) {
      const li = l.lineLevel[q]!;
      const x = xs[li]!;
      const y = ys[li]!;
      if (x.length > 0) {
        x.push(null);
        y.push(null);
      }
      for (let k = l.lineStarts[q]!; k < l.lineStarts[q + 1]!; k++) {
        x.push(l.lineXY[2 * k]!);
        y.push(l.lineXY[2 * k + 1]!);
      }
    }
    for (let li = 0; li < n; li++) {
      data.push({
        type: 'scatter',
        mode: 'lines',
        name: 'landscape',
        meta: l.levels[li]!,
        x: xs[li]!,
        y: ys[li]!,
        line: { color: levelColor(li, n), width: li % 2 === 0 ? 2 : 1.2 },
        text: levelLabel(l.levels[li]!),
        hoverinfo: 'text',
        showlegend: false,
      });
    }
    // The path: the run's iterates, connected.
    const count = l.path.length / 2;
    const px: number[] = [];
    const py: number[] = [];
    const its: number[] = [];
    for (let k = 0; k < count; k++) {
      px.push(l.path[2 * k]!);
      py.push(l.path[2 * k + 1]!);
      its.push(l.pathFrom + k);
    }
    data.push({
      type: 'scatter',
      mode: count <= LANDSCAPE_PATH_MARKERS ? 'lines+markers' : 'lines',
      name: 'path',
      x: px,
      y: py,
      customdata: its,
      line: { color: LANDSCAPE_COLORS.path, width: 2.5 },
      marker: { color: LANDSCAPE_COLORS.path, size: 6 },
      hovertemplate: `iteration %{customdata}<br>${l.axes[0]} = %{x:.6g}<br>${l.axes[1]} = %{y:.6g}<extra></extra>`,
      showlegend: false,
    });
    // The Hessian's eigen-directions at the iterate the landscape is at, as the axes of the
    // contour ellipse through it: half-lengths in proportion to 1/sqrt(lambda) (a flatter direction is longer).
    const at = l.iteration - l.pathFrom;
    const span = Math.max(l.a1 - l.a0, l.b1 - l.b0);
    if (l.hessian && at >= 0 && at < count) {
      const { lambda1, lambda2, c, s } = l.hessian;
      const ca = l.path[2 * at]!;
      const cb = l.path[2 * at + 1]!;
      const inv1 = lambda1 > 0 ? 1 / Math.sqrt(lambda1) : 0;
      const inv2 = lambda2 > 0 ? 1 / Math.sqrt(lambda2) : inv1 * 4;
      const scale = (0.18 * span) / Math.max(inv1, inv2, 1e-300);
      const r1 = inv1 * scale;
      const r2 = Math.min(inv2 * scale, 0.18 * span);
      data.push({
        type: 'scatter',
        mode: 'lines',
        name: 'hessian',
        x: [ca - r1 * c, ca + r1 * c, null, ca + r2 * s, ca - r2 * s],
        y: [cb - r1 * s, cb + r1 * s, null, cb - r2 * c, cb + r2 * c],
        line: { color: LANDSCAPE_COLORS.hessian, width: 3 },
        hoverinfo: 'skip',
        showlegend: false,
      });
      // Labels only where both axes are long enough to carry them apart (the caption has the values).
      if (Math.min(r1, r2) >= 0.08 * span)
        data.push({
          type: 'scatter',
          mode: 'text',
          name: 'hessian labels',
          // Beside each axis, inside its half-length (an end point may sit at the plot's edge).
          x: [ca + 0.6 * r1 * c, ca - 0.6 * r2 * s],
          y: [cb + 0.6 * r1 * s, cb + 0.6 * r2 * c],
          text: [`λ₁ = ${formatNumber(lambda1, 4)}`, `λ₂ = ${formatNumber(lambda2, 4)}`],
          textposition: ['top center', 'middle right'],
          textfont: { color: LANDSCAPE_COLORS.hessian, size: chartStyle(this.store.presenting).font },
          hoverinfo: 'skip',
          showlegend: false,
        });
    }
    // The current iterate, and the one the history scrubber shows.
    if (count > 0) {
      data.push({
        type: 'scatter',
        mode: 'markers',
        name: 'current',
        x: [px[count - 1]!],
        y: [py[count - 1]!],
        marker: { color: 'rgba(0,0,0,0)', size: 14, line: { color: LANDSCAPE_COLORS.current, width: 2.5 } },
        hoverinfo: 'skip',
        showlegend: false,
      });
    }
    const recall = this.store.recall;
    if (recall && recall.runId === l.runId) {
      const k = recall.iteration - l.pathFrom;
      if (k >= 0 && k < count)
        data.push({
          type: 'scatter',
          mode: 'markers',
          name: 'recalled',
          x: [px[k]!],
          y: [py[k]!],
          marker: {
            color: LANDSCAPE_COLORS.recalled,
            size: 13,
            symbol: 'diamond',
            line: { color: '#212529', width: 1 },
          },
          hoverinfo: 'skip',
          showlegend: false,
        });
    }
    const axisTitle = (k: 0 | 1): string => {
      if (l.mode === 'slice') return k === 0 ? 'along d1 (orthonormal)' : 'along d2 (orthonormal)';
      const name = l.axes[k];
      const unit = name.startsWith('v') ? 'm/s' : 'm/s²';
      return `u${k + 1} = ${name} (${unit})`;
    };
    const axis = {
      gridcolor: COLORS.grid,
      zeroline: false,
      linecolor: COLORS.axis,
      tickfont: { color: COLORS.text },
      automargin: true,
    };
    const layout: Partial<Layout> = {
      font: { family: FONT.family, size: chartStyle(this.store.presenting).font, color: COLORS.text },
      paper_bgcolor: COLORS.paper,
      plot_bgcolor: COLORS.paper,
      margin: { l: 60, r: 16, t: 10, b: 50 },
      dragmode: false,
      hovermode: 'closest',
      showlegend: false,
      // Equal scales (the bowl's true shape); the plot area shrinks to the grid's square, no range beyond it.
      xaxis: { ...axis, title: { text: axisTitle(0) }, range: [l.a0, l.a1], constrain: 'domain' },
      yaxis: {
        ...axis,
        title: { text: axisTitle(1) },
        range: [l.b0, l.b1],
        scaleanchor: 'x',
        scaleratio: 1,
        constrain: 'domain',
      },
      uirevision: `${l.mode}|${l.a0}|${l.a1}|${l.b0}|${l.b1}`,
    };
    return { data, layout };
  }

  /**
   * The caption, one span per sentence (`data-part`: contours, hessian, limit, grid): on a projector
   * only the Hessian's and the stability limit's sentences are shown (style.css), beside a chart that
   * keeps the card's height.
   */
  private drawCaption(l: LandscapeFrame | null): void {
    const parts = this.captionParts(l);
    const key = parts.map((p) => `${p.kind}:${p.text}`).join('\n');
    if (this.caption.dataset.key === key) return;
    this.caption.dataset.key = key;
    this.caption.replaceChildren(
      ...parts.flatMap((p, i) => {
        const span = document.createElement('span');
        span.dataset.part = p.kind;
        span.textContent = p.text;
        return i === 0 ? [span] : [' ', span];
      }),
    );
  }

  private captionParts(l: LandscapeFrame | null): { kind: string; text: string }[] {
    const s = this.store.scenario;
    if (!l) return [{ kind: 'note', text: 'Computing the landscape…' }];
    if (l.mode === 'off') return [{ kind: 'note', text: l.note }];
    const count = l.path.length / 2;
    const parts: { kind: string; text: string }[] = [];
    const last = l.pathFrom + count - 1;
    if (l.mode === 'plane')
      parts.push({
        kind: 'contours',
        text: `Contours of log₁₀ φ over (${l.axes[0]}, ${l.axes[1]}), one every ${l.levels.length > 1 ? formatNumber(l.levels[1]! - l.levels[0]!, 2) : '½'} decade; the path is iterations ${l.pathFrom}–${last} of this run.`,
      });
    else
      parts.push({
        kind: 'contours',
        text: `A slice, not the whole landscape: φ on the plane through iteration ${l.iteration} spanned by d1, d2 (orthonormal, from the ${l.note}); the path is the iterates ${l.pathFrom}–${last} projected onto it.`,
      });
    if (l.hessian)
      parts.push({
        kind: 'hessian',
        text: `Hessian 2JᵀJ${l.mode === 'slice' ? ' in the slice' : ''} at iteration ${l.iteration}: λ₁ = ${formatNumber(l.hessian.lambda1, 5)}, λ₂ = ${formatNumber(l.hessian.lambda2, 5)} (green: its eigen-directions).`,
      });
    const step = s.optimizer.stepSize;
    if (l.stabilityLimit !== null) {
      const lambdaMax = 2 / l.stabilityLimit;
      const factor = 1 - step * lambdaMax;
      let verdict: string;
      if (step >= l.stabilityLimit)
        verdict = `above the limit: 1 − αλmax = ${formatNumber(factor, 3)}, the iterates swing ever wider`;
      else if (factor < 0)
        verdict = `between 1/λmax and the limit: 1 − αλmax = ${formatNumber(factor, 3)} < 0, so each step overshoots the valley's bottom and the path zigzags`;
      else
        verdict = `below 1/λmax: 1 − αλmax = ${formatNumber(factor, 3)} ≥ 0, no overshoot along the steepest direction`;
      const other = OPTIMIZERS[s.optimizer.method].fixedStep
        ? ''
        : ' (this run uses another method; the limit is for fixed-step GD)';
      parts.push({
        kind: 'limit',
        text: `The stability limit 2/λmax = ${limitText(l.stabilityLimit)} for fixed-step GD; step α = ${formatNumber(step, 4)}, ${verdict}${other}.`,
      });
    }
    const n = s.steps;
    const coarse =
      l.side < 61 ? ` (coarser at N = ${formatCount(n)}: a grid may cost at most 2·10⁷ model steps)` : '';
    parts.push({
      kind: 'grid',
      text: `Grid ${l.side} × ${l.side}, ${formatCount(l.gridSteps)} model steps${coarse}.`,
    });
    return parts;
  }
}
