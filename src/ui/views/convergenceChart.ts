/**
 * The convergence chart: objective φ and gradient norm |∇φ| per iteration on a log scale (non-positive
 * and non-finite values are skipped: a log axis cannot show them). By default it shows the current run
 * (since the last drag or edit) from its iteration 0, so its last point is the readout's iteration; the
 * "since the page was opened" scope shows every run one after another, with dotted lines where runs
 * began (src/ui/convergenceHistory.ts). New iterations are appended with extendTraces; the chart is
 * redrawn only when the series restarts or thins (or a run starts, in that scope), and a redraw
 * decimates (src/ui/decimate.ts), so a long history never costs more than a few thousand points.
 */
import type { Config, Data, Layout } from 'plotly.js-dist-min';
import type { ConvergenceHistory, Series } from '../convergenceHistory.ts';
import type { Drawable } from '../renderScheduler.ts';
import type { AppStore } from '../store.ts';
import { plotlyNow } from '../plotly.ts';
import { COLORS, FONT, palette } from '../theme.ts';
import { decimateSeries } from '../decimate.ts';

/**
 * Most points per series in a full redraw (Plotly.react of SVG lines costs in proportion to the points); points
 * appended afterwards come on top until the history next thins (at MAX_HISTORY_POINTS), so the chart
 * stays bounded.
 */
const MAX_REDRAW_POINTS = 1500;
/** Most run-start lines drawn in the "since the page was opened" scope (evenly picked beyond). */
const MAX_MARKS_DRAWN = 120;

export type ConvergenceScope = 'run' | 'all';

/** The card's subtitle for each scope. */
export const CONVERGENCE_SUBTITLE: Record<ConvergenceScope, string> = {
  run: 'objective and gradient norm per iteration of this run (since the last drag or edit)',
  all: 'every run since the page was opened, one after another (dotted: a run began)',
};

/** The x axis title of each scope. */
export const CONVERGENCE_AXIS_TITLE: Record<ConvergenceScope, string> = {
  run: 'iteration of this run',
  all: 'iteration since the page was opened',
};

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

export class ConvergenceChart implements Drawable {
  readonly el: HTMLElement;
  private readonly store: AppStore;
  private drawnGeneration = -1;
  private drawnCount = 0;
  private drawnScope: ConvergenceScope | null = null;
  /** Run starts drawn (scope 'all'), so a new run redraws its mark. */
  private drawnMarks = -1;
  /** The palette of the last full redraw (a new palette redraws in its colours). */
  private drawnPalette = palette();
  /** Whether the x axis shows one tick per iteration (short runs). */
  private unitTicks = true;
  private drawing: Promise<unknown> | null = null;
  private readonly config: Partial<Config> = {
    responsive: true,
    displaylogo: false,
    modeBarButtonsToRemove: ['select2d', 'lasso2d', 'sendChartToCloud'],
    toImageButtonOptions: { filename: 'spacetime-control-convergence', scale: 2 },
  };

  constructor(el: HTMLElement, store: AppStore) {
    this.el = el;
    this.store = store;
  }

  get busy(): boolean {
    return this.drawing !== null;
  }

  /** Draws the store's history in its scope; false when the chart library has not loaded yet (nothing drawn). */
  draw(): boolean {
    const history = this.store.history;
    const scope = this.store.convergenceScope;
    const Plotly = plotlyNow();
    if (!Plotly) return false;
    if (this.drawing) return true;
    const h = scope === 'run' ? history.run : history.all;
    const n = h.length;
    let p: Promise<unknown>;
    // Unit ticks while the run is short; Plotly's automatic ticks would be fractional there.
    const unitTicks = n === 0 || h.iterations[n - 1]! - h.iterations[0]! < 8;
    const ticksChanged = unitTicks !== this.unitTicks;
    this.unitTicks = unitTicks;
    const marks = scope === 'all' ? history.runStarts.length + history.marksGeneration * 1e9 : 0;
    const same =
      scope === this.drawnScope &&
      h.generation === this.drawnGeneration &&
      n >= this.drawnCount &&
      !ticksChanged &&
      marks === this.drawnMarks &&
      palette() === this.drawnPalette;
    if (same) {
      if (n === this.drawnCount) return true;
      const o = positive(h.iterations, h.objective, this.drawnCount);
      const g = positive(h.iterations, h.gradientNorm, this.drawnCount);
      p = Plotly.extendTraces(this.el, { x: [o.x, g.x], y: [o.y, g.y] }, [0, 1]);
    } else {
      // A new series, scope or run mark, or the tick mode changes: the full redraw.
      p = Plotly.react(this.el, this.data(h), this.layout(scope, history), this.config);
    }
    this.el.dataset.scope = scope;
    this.drawnScope = scope;
    this.drawnGeneration = h.generation;
    this.drawnCount = n;
    this.drawnMarks = marks;
    this.drawnPalette = palette();
    this.drawing = p.finally(() => (this.drawing = null));
    return true;
  }

  private data(h: Series): Data[] {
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

  /** Dotted vertical lines where runs began (scope 'all'), at most MAX_MARKS_DRAWN, newest kept. */
  private runMarks(history: ConvergenceHistory): Partial<Layout>['shapes'] {
    const starts = history.runStarts;
    const every = Math.ceil(starts.length / MAX_MARKS_DRAWN);
    const shown = starts.filter((_, i) => (starts.length - 1 - i) % every === 0 && starts[i]! > 0);
    return shown.map((x) => ({
      type: 'line',
      xref: 'x',
      yref: 'paper',
      x0: x,
      x1: x,
      y0: 0,
      y1: 1,
      line: { color: COLORS.axis, width: 1, dash: 'dot' },
      opacity: 0.5,
    }));
  }

  private layout(scope: ConvergenceScope, history: ConvergenceHistory): Partial<Layout> {
    return {
      // A new scope autoscales again; a zoom survives appends and new runs.
      uirevision: scope,
      dragmode: 'zoom',
      autosize: true,
      // The legend sits under the plot (container coordinates), away from the mode bar in the top right.
      margin: { l: 64, r: 16, t: 8, b: 72 },
      paper_bgcolor: COLORS.paper,
      plot_bgcolor: COLORS.paper,
      font: { family: FONT.family, size: FONT.size - 1, color: COLORS.text },
      showlegend: true,
      legend: { orientation: 'h', x: 0, xanchor: 'left', y: 0, yanchor: 'bottom', yref: 'container' },
      shapes: scope === 'all' ? this.runMarks(history) : [],
      xaxis: {
        // Short enough for a phone; the card's subtitle says the rest.
        title: { text: CONVERGENCE_AXIS_TITLE[scope] },
        gridcolor: COLORS.grid,
        rangemode: 'tozero',
        // Not measured per label to hide those past the edge (a forced layout each; see mainChart.ts).
        ticklabeloverflow: 'allow',
        // Iterations are whole numbers: a short run gets one tick per iteration (no 0.2, 0.4 ticks).
        ...(this.unitTicks ? { dtick: 1, tick0: 0 } : {}),
      },
      yaxis: {
        type: 'log',
        title: { text: 'log scale' },
        gridcolor: COLORS.grid,
        exponentformat: 'power',
        ticklabeloverflow: 'allow',
      },
    };
  }
}
