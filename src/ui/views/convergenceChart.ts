/**
 * The convergence chart: objective φ and gradient norm |∇φ| per iteration since the last reset, on a
 * log scale (non-positive and non-finite values are skipped: a log axis cannot show them). Moving the
 * target continues the count, so each move shows as a jump followed by the fall of the new run. New
 * iterations are appended with extendTraces; the chart is redrawn only when the history restarts or thins,
 * and a redraw decimates (src/ui/decimate.ts), so a long history never costs more than a few thousand points.
 */
import type { Config, Data, Layout } from 'plotly.js-dist-min';
import { plotlyNow } from '../plotly.ts';
import type { History } from '../store.ts';
import { COLORS, FONT } from '../theme.ts';
import { decimateSeries } from '../decimate.ts';

/**
 * Most points per series in a full redraw (Plotly.react of SVG lines costs ~5 µs a point here); points
 * appended afterwards come on top until the history next thins (at MAX_HISTORY_POINTS), so the chart
 * stays bounded.
 */
const MAX_REDRAW_POINTS = 1500;

/** The points of one series a log axis can show, from index `from` on. */
function positive(its: number[], values: number[], from: number): { x: number[]; y: number[] } {
  const x: number[] = [];
  const y: number[] = [];
  for (let i = from; i < values.length; i++) {
    const v = values[i]!;
    // Positive, and below the worker's overflow sentinel Number.MAX_VALUE (protocol.ts).
    if (v > 0 && v < Number.MAX_VALUE) {
      x.push(its[i]!);
      y.push(v);
    }
  }
  return { x, y };
}

export class ConvergenceChart {
  readonly el: HTMLElement;
  private drawnGeneration = -1;
  private drawnCount = 0;
  /** Whether the x axis shows one tick per iteration (short runs). */
  private unitTicks = true;
  private drawing: Promise<unknown> | null = null;
  private readonly config: Partial<Config> = {
    responsive: true,
    displaylogo: false,
    modeBarButtonsToRemove: ['select2d', 'lasso2d', 'sendChartToCloud'],
    toImageButtonOptions: { filename: 'spacetime-control-convergence', scale: 2 },
  };

  constructor(el: HTMLElement) {
    this.el = el;
  }

  get busy(): boolean {
    return this.drawing !== null;
  }

  /** Draws the history; false when the chart library has not loaded yet (nothing drawn). */
  draw(h: History): boolean {
    const Plotly = plotlyNow();
    if (!Plotly) return false;
    if (this.drawing) return true;
    const n = h.iterations.length;
    let p: Promise<unknown>;
    // Unit ticks while the run is short; Plotly's automatic ticks would be fractional there.
    const unitTicks = n === 0 || h.iterations[n - 1]! - h.iterations[0]! < 8;
    const ticksChanged = unitTicks !== this.unitTicks;
    this.unitTicks = unitTicks;
    if (h.generation === this.drawnGeneration && n >= this.drawnCount && !ticksChanged) {
      if (n === this.drawnCount) return true;
      const o = positive(h.iterations, h.objective, this.drawnCount);
      const g = positive(h.iterations, h.gradientNorm, this.drawnCount);
      p = Plotly.extendTraces(this.el, { x: [o.x, g.x], y: [o.y, g.y] }, [0, 1]);
    } else {
      // A new history, or the tick mode changes (once per run): the full redraw.
      p = Plotly.react(this.el, this.data(h), this.layout(), this.config);
    }
    this.drawnGeneration = h.generation;
    this.drawnCount = n;
    this.drawing = p.finally(() => (this.drawing = null));
    return true;
  }

  private data(h: History): Data[] {
    // A full redraw thins long histories by min/max per bucket (spikes and the final value stay).
    const po = positive(h.iterations, h.objective, 0);
    const pg = positive(h.iterations, h.gradientNorm, 0);
    const o = decimateSeries(po.x, po.y, MAX_REDRAW_POINTS);
    const g = decimateSeries(pg.x, pg.y, MAX_REDRAW_POINTS);
    return [
      {
        type: 'scatter',
        mode: 'lines',
        name: 'objective φ',
        x: o.x,
        y: o.y,
        line: { color: COLORS.objective, width: 3 },
        hovertemplate: 'iteration %{x}<br>φ = %{y:.6g}<extra></extra>',
      },
      {
        type: 'scatter',
        mode: 'lines',
        name: 'gradient norm |∇φ|',
        x: g.x,
        y: g.y,
        line: { color: COLORS.gradientNorm, width: 2, dash: 'dash' },
        hovertemplate: 'iteration %{x}<br>|∇φ| = %{y:.6g}<extra></extra>',
      },
    ];
  }

  private layout(): Partial<Layout> {
    return {
      uirevision: 'convergence',
      dragmode: 'zoom',
      autosize: true,
      margin: { l: 64, r: 16, t: 8, b: 44 },
      paper_bgcolor: COLORS.paper,
      plot_bgcolor: COLORS.paper,
      font: { family: FONT.family, size: FONT.size - 1, color: COLORS.text },
      showlegend: true,
      legend: { orientation: 'h', x: 1, xanchor: 'right', y: 1, yanchor: 'bottom' },
      xaxis: {
        // Short enough for a phone; the card's subtitle says the rest.
        title: { text: 'iteration since reset' },
        gridcolor: COLORS.grid,
        rangemode: 'tozero',
        // Iterations are whole numbers: a short run gets one tick per iteration (no 0.2, 0.4 ticks).
        ...(this.unitTicks ? { dtick: 1, tick0: 0 } : {}),
      },
      yaxis: { type: 'log', title: { text: 'log scale' }, gridcolor: COLORS.grid, exponentformat: 'power' },
    };
  }
}
