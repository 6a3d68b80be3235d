/**
 * The convergence chart: objective φ and gradient norm |∇φ| per iteration on a log scale (non-positive
 * and non-finite values are skipped: a log axis cannot show them). By default it shows the current run
 * (since the last drag or edit) from its iteration 0, so its last point is the readout's iteration; the
 * "since the page was opened" scope shows every run one after another, with dotted lines where runs
 * began (src/ui/convergenceHistory.ts). New iterations are appended with extendTraces; the chart is
 * redrawn only when the series restarts or thins (or a run starts, in that scope), and a redraw
 * decimates (src/ui/decimate.ts), so a long history never costs more than a few thousand points.
 *
 * While a run streams, no Plotly data call is made: any of them (extendTraces too) re-runs the whole
 * figure, its defaults, axes, ticks and legend measured again, a long task beside a large scenario's
 * frames (docs/performance.md). So while the run streams (and no one zooms or hovers the chart) the
 * axes get headroom (x to HEADROOM_X times the last iteration, y down to a whole decade at least one
 * below the lowest value), and appended points only rewrite the two lines' SVG paths in place
 * (plotlyInPlace.ts). When a point falls outside, only the axes' ranges move: a range-only
 * Plotly.relayout, which skips the figure's defaults, calc and legend and redraws just the two axes
 * and the lines from Plotly's last data (about a sixth of a react's cost), after which the lines are
 * rewritten in place again through every point. Once the run stops, a range-only relayout fits the
 * axes to the curves as Plotly's autorange would, and a Plotly call brings its hover data up to date
 * when the pointer rests over the chart, or at once when the chart is resized (plotlySync.ts).
 */
import type { Config, Data, Layout } from 'plotly.js-dist-min';
import type { ConvergenceHistory, Series } from '../convergenceHistory.ts';
import type { Drawable } from '../renderScheduler.ts';
import type { AppStore } from '../store.ts';
import { plotlyNow } from '../plotly.ts';
import { COLORS, FONT, palette } from '../theme.ts';
import { decimateSeries } from '../decimate.ts';
import { redrawLineInPlace } from '../plotlyInPlace.ts';
import { plotGeometry } from '../plotlyAxes.ts';
import { PlotlySyncGate } from '../plotlySync.ts';

/** While a run streams, the x axis reaches this many times the last iteration drawn by Plotly. */
const HEADROOM_X = 2;
/**
 * While a run streams, the log y axis reaches down to a whole decade at least this many decades below
 * the lowest value (and a little above the highest).
 */
const HEADROOM_DECADES_BELOW = 1;
const HEADROOM_DECADES_ABOVE = 0.15;

/**
 * Most points per series in a full redraw (Plotly.react of SVG lines costs in proportion to the points); points
 * appended afterwards come on top until the history next thins (at MAX_HISTORY_POINTS), so the chart
 * stays bounded.
 */
const MAX_REDRAW_POINTS = 1500;
/** Most run-start lines drawn in the "since the page was opened" scope (evenly picked beyond). */
const MAX_MARKS_DRAWN = 120;

export type ConvergenceScope = 'run' | 'all';

/** Below this width (px) the chart's legend wraps to two rows (the phone's 340 px). */
const NARROW_PX = 480;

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

/**
 * The extent of what a log axis can show of both series: the least and greatest value (positive and
 * below the overflow sentinel, as `positive` keeps) and the first and last iteration with such a value.
 */
function drawnExtent(h: Series): { lo: number; hi: number; first: number; last: number } {
  let lo = Infinity;
  let hi = -Infinity;
  let first = Infinity;
  let last = -Infinity;
  for (const values of [h.objective, h.gradientNorm])
    for (let i = 0; i < values.length; i++) {
      const v = values[i]!;
      if (!(v > 0 && v < Number.MAX_VALUE)) continue;
      lo = Math.min(lo, v);
      hi = Math.max(hi, v);
      first = Math.min(first, h.iterations[i]!);
      last = Math.max(last, h.iterations[i]!);
    }
  return { lo, hi, first, last };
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
  /** Lines rewritten in place since the last Plotly call (Plotly's own data is behind the SVG). */
  private movedInPlace = false;
  /** The last Plotly call drew fixed axes with headroom (a streaming run), not axes fitted to the curves. */
  private headroom = false;
  /** The user zoomed or panned (a Plotly relayout of a range): the axes are theirs, no headroom. */
  private userZoomed = false;
  /** When Plotly, behind the lines rewritten in place, catches up: the pointer over the chart, or a resize. */
  private readonly sync: PlotlySyncGate;
  private listening = false;
  /** Our own range relayouts under way: their plotly_relayout event is not the user's zoom. */
  private ownRelayouts = 0;
  private calls = 0;
  private rangeCalls = 0;
  private readonly config: Partial<Config> = {
    responsive: true,
    displaylogo: false,
    modeBarButtonsToRemove: ['select2d', 'lasso2d', 'sendChartToCloud'],
    toImageButtonOptions: { filename: 'spacetime-control-convergence', scale: 2 },
  };

  constructor(el: HTMLElement, store: AppStore) {
    this.el = el;
    this.store = store;
    this.sync = new PlotlySyncGate(
      el,
      () => this.movedInPlace,
      () => store.touch('plotlySync'),
    );
  }

  get busy(): boolean {
    return this.drawing !== null;
  }

  /** Plotly calls made so far (a draw that moved the lines in place made none: renderScheduler.ts). */
  get plotlyCalls(): number {
    return this.calls;
  }

  /** Of plotlyCalls, the range-only relayouts (a streaming run's axes growing; no figure redraw). */
  get rangeRelayouts(): number {
    return this.rangeCalls;
  }

  /**
   * Owed once the run stops: the axes fitted to the curves again; and Plotly's data brought up to date
   * once it can be used (its hover, zoom and pan, its redraw at a resize: plotlySync.ts).
   */
  get owesDraw(): boolean {
    return (
      ((this.movedInPlace && this.sync.pending) || (this.headroom && !this.userZoomed)) && !this.streaming()
    );
  }

  /** Whether a full redraw is owed now: axes to fit, or Plotly to bring up to date (plotlySync.ts). */
  private redrawOwed(): boolean {
    const syncDue = this.movedInPlace && this.sync.due(performance.now());
    return (syncDue || (this.headroom && !this.userZoomed)) && !this.streaming();
  }

  /** Whether the shown run is iterating on its own (frames keep coming), not stopped or paused. */
  private streaming(): boolean {
    const f = this.store.shownFrame;
    return f !== null && f.playing && f.stop === null;
  }

  /** Follows the user's zoom (a range set by hand) and its reset (autorange), once Plotly has drawn. */
  private listen(): void {
    const gd = this.el as HTMLElement & {
      on?: (e: string, f: (ev: Record<string, unknown>) => void) => void;
    };
    if (this.listening || typeof gd.on !== 'function') return;
    this.listening = true;
    gd.on('plotly_relayout', (ev) => {
      if (this.ownRelayouts > 0) return;
      const keys = Object.keys(ev ?? {});
      if (keys.some((k) => /^[xy]axis\.autorange$/.test(k))) this.userZoomed = false;
      else if (keys.some((k) => /^[xy]axis\.range/.test(k))) this.userZoomed = true;
    });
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
    const streaming = this.streaming();
    const headroom = streaming && !this.userZoomed && !this.sync.pointerOver;
    // Unit ticks while the run is short on axes fitted to it; Plotly's automatic ticks would be
    // fractional there. Axes with headroom span at least 2 × 8 iterations, where automatic ticks are
    // whole numbers: a streaming run keeps automatic ticks from its first point, so passing its 8th
    // iteration changes nothing (a change of tick mode is a Plotly.react of the whole chart, a long
    // task beside a large scenario's frames).
    const short = n === 0 || h.iterations[n - 1]! - h.iterations[0]! < 8;
    const unitTicks = short && !(headroom && this.headroomRanges(h) !== null);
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
    // The run stopped with axes with headroom (or, so fitted, it has points still to come): they are
    // fitted to the curves as Plotly's autorange would (fittedRanges) by a range-only relayout, the
    // lines drawn in place through every point, and Plotly's copy of the data waits for the pointer
    // (owesDraw). A full Plotly call here would be a long task in the frame the run stops (its
    // defaults, both axes' ticks and the legend measured).
    const stopFit = this.headroom || (this.movedInPlace && n > this.drawnCount);
    const plain = !this.userZoomed && !this.sync.pointerOver && !this.sync.resized;
    if (same && stopFit && !streaming && plain) {
      const fitted = this.fittedRanges(h);
      const o = positive(h.iterations, h.objective, this.drawnCount);
      const g = positive(h.iterations, h.gradientNorm, this.drawnCount);
      const fit = fitted ? this.growAxesInPlace(Plotly, [o, g], fitted) : null;
      if (fit) {
        this.calls++;
        this.rangeCalls++;
        this.headroom = false;
        this.drawnCount = n;
        this.drawing = fit.finally(() => (this.drawing = null));
        return true;
      }
    }
    if (same && !(this.redrawOwed() && n === this.drawnCount)) {
      if (n === this.drawnCount) return true;
      const o = positive(h.iterations, h.objective, this.drawnCount);
      const g = positive(h.iterations, h.gradientNorm, this.drawnCount);
      if (headroom && this.headroom) {
        if (this.appendInPlace([o, g])) {
          this.drawnCount = n;
          return true;
        }
        const room = this.headroomRanges(h);
        const grown = room ? this.growAxesInPlace(Plotly, [o, g], room) : null;
        if (grown) {
          this.calls++;
          this.rangeCalls++;
          this.drawnCount = n;
          this.drawing = grown.finally(() => (this.drawing = null));
          return true;
        }
      }
      // Plotly is behind the SVG, or axes with headroom are drawn or wanted (a point fell outside
      // them, or they come or go; not while zoomed: the axes are the user's): a react; else Plotly
      // appends to axes fitted to the curves (hover follows the new points).
      const refit = this.movedInPlace || (!this.userZoomed && (this.headroom || headroom));
      p = refit
        ? Plotly.react(this.el, this.data(h), this.layout(scope, history, headroom ? h : null), this.config)
        : Plotly.extendTraces(this.el, { x: [o.x, g.x], y: [o.y, g.y] }, [0, 1]);
      if (refit) this.headroom = headroom;
    } else {
      // A new series, scope or run mark, the tick mode changes, axes to fit with the pointer over the
      // chart, or Plotly to bring up to date (the sync, plotlySync.ts): the full redraw.
      p = Plotly.react(this.el, this.data(h), this.layout(scope, history, headroom ? h : null), this.config);
      this.headroom = headroom;
    }
    this.calls++;
    this.movedInPlace = false;
    this.sync.synced();
    this.el.dataset.scope = scope;
    this.drawnScope = scope;
    this.drawnGeneration = h.generation;
    this.drawnCount = n;
    this.drawnMarks = marks;
    this.drawnPalette = palette();
    this.drawing = p.finally(() => {
      this.drawing = null;
      this.listen();
    });
    return true;
  }

  /**
   * Appends the points to the two drawn lines by rewriting their SVG paths, when every point falls
   * inside the drawn axes; false, having changed nothing, otherwise (a Plotly call then).
   */
  private appendInPlace(added: { x: number[]; y: number[] }[]): boolean {
    const geometry = plotGeometry(this.el);
    const gd = this.el as HTMLElement & { data?: { x?: unknown; y?: unknown }[] };
    if (!geometry || !gd.data) return false;
    const m = { ...geometry };
    const logY = (v: number): number => Math.log10(v);
    const lines: { x: number[]; y: number[]; logs: number[] }[] = [];
    for (let i = 0; i < added.length; i++) {
      const a = added[i]!;
      for (let j = 0; j < a.x.length; j++) {
        const ly = logY(a.y[j]!);
        if (a.x[j]! > m.x1 || a.x[j]! < m.x0 || !(ly >= m.y0 && ly <= m.y1)) return false;
      }
      const t = gd.data[i];
      if (!t || !Array.isArray(t.x) || !Array.isArray(t.y)) return false;
      const x = (t.x as number[]).concat(a.x);
      const y = (t.y as number[]).concat(a.y);
      lines.push({ x, y, logs: y.map(logY) });
    }
    for (let i = 0; i < lines.length; i++)
      if (!redrawLineInPlace(this.el, i, lines[i]!.x, lines[i]!.logs, m)) {
        // Trace 0 may already be rewritten: Plotly's next call redraws both from the data below.
        if (i > 0) this.movedInPlace = true;
        return false;
      }
    for (let i = 0; i < lines.length; i++) {
      gd.data[i]!.x = lines[i]!.x;
      gd.data[i]!.y = lines[i]!.y;
    }
    this.movedInPlace = true;
    return true;
  }

  /**
   * A point fell outside the drawn axes with headroom, or the run stopped: moves only the axes' ranges
   * to `ranges` (new headroom for the whole series, or the fitted ranges; y in decades) by a range-only
   * relayout, then rewrites the two lines in place through every point on them. Null, having changed
   * nothing, when Plotly's drawn data is not there to extend.
   */
  private growAxesInPlace(
    Plotly: NonNullable<ReturnType<typeof plotlyNow>>,
    added: { x: number[]; y: number[] }[],
    ranges: { x: [number, number]; y: [number, number] },
  ): Promise<unknown> | null {
    const gd = this.el as HTMLElement & { data?: { x?: unknown; y?: unknown }[] };
    if (!gd.data) return null;
    const lines: { x: number[]; y: number[] }[] = [];
    for (let i = 0; i < added.length; i++) {
      const t = gd.data[i];
      if (!t || !Array.isArray(t.x) || !Array.isArray(t.y)) return null;
      lines.push({ x: (t.x as number[]).concat(added[i]!.x), y: (t.y as number[]).concat(added[i]!.y) });
    }
    for (let i = 0; i < lines.length; i++) {
      gd.data[i]!.x = lines[i]!.x;
      gd.data[i]!.y = lines[i]!.y;
    }
    // From here the SVG is behind Plotly's data whatever happens: the next Plotly call redraws all.
    this.movedInPlace = true;
    this.ownRelayouts++;
    // Range keys only: Plotly then skips its defaults and calc and redraws the axes and the lines
    // (from the data of its last calc, so without the points since) in the same task.
    // (Dotted keys: Plotly's relayout takes attribute paths; its types know only nested layouts.)
    const keys: Record<string, [number, number]> = { 'xaxis.range': ranges.x, 'yaxis.range': ranges.y };
    // Without autosize for this call: with it, relayout first reads the container's computed size,
    // a style and layout pass of the whole page in the middle of the frame, most of such a call's
    // cost. The size is not what changes here; a resize of the chart redraws it (`responsive`, and
    // the sync it brings: plotlySync.ts), and that sync draws with autosize.
    const gdLayout = (this.el as HTMLElement & { layout?: { autosize?: unknown } }).layout;
    const autosize = gdLayout?.autosize;
    if (gdLayout) gdLayout.autosize = false;
    let p: Promise<unknown>;
    try {
      p = Plotly.relayout(this.el, keys as unknown as Partial<Layout>);
    } finally {
      if (gdLayout) gdLayout.autosize = autosize;
    }
    return p
      .then(() => {
        const geometry = plotGeometry(this.el);
        if (geometry)
          for (let i = 0; i < lines.length; i++)
            redrawLineInPlace(this.el, i, lines[i]!.x, lines[i]!.y.map(Math.log10), geometry);
      })
      .finally(() => this.ownRelayouts--);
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

  /**
   * The layout; with `headroom` (a streaming run's series) both axes fixed with room to grow (x to
   * HEADROOM_X times the last iteration, y decades beyond the values), else fitted to the curves.
   */
  private layout(
    scope: ConvergenceScope,
    history: ConvergenceHistory,
    headroom: Series | null = null,
  ): Partial<Layout> {
    const room = headroom ? this.headroomRanges(headroom) : null;
    const narrow = this.el.clientWidth < NARROW_PX;
    return {
      // A new scope autoscales again; a zoom survives appends and new runs.
      uirevision: scope,
      dragmode: 'zoom',
      autosize: true,
      // The legend sits under the plot (container coordinates), away from the mode bar in the top right.
      // Plotly keeps the axis title inside the bottom margin: on a narrow chart (a phone) the legend
      // takes two rows, and the margin holds both under the tick labels and the title; the top margin
      // there holds the mode bar (always shown on a touch screen) above the plot, not over its top tick.
      margin: narrow ? { l: 64, r: 16, t: 48, b: 100 } : { l: 64, r: 16, t: 8, b: 72 },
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
        ...(room ? { range: room.x, autorange: false } : {}),
      },
      yaxis: {
        type: 'log',
        title: { text: 'log scale' },
        gridcolor: COLORS.grid,
        exponentformat: 'power',
        ticklabeloverflow: 'allow',
        ...(room ? { range: room.y, autorange: false } : {}),
      },
    };
  }

  /**
   * The ranges Plotly's autorange gives the curves (y in decades), so the sync that follows once the
   * pointer comes moves nothing: x over the iterations with a point and 0 (`rangemode: 'tozero'`),
   * unpadded as Plotly leaves a lines-only trace's x; y padded at each end by 5 % of the axis, the
   * curves filling its middle 90 % (span / 18 each side). Null when the curves have no span in x or y
   * (Plotly's own fit of a lone point is left to a Plotly call).
   */
  private fittedRanges(h: Series): { x: [number, number]; y: [number, number] } | null {
    const { lo, hi, first, last } = drawnExtent(h);
    const x0 = Math.min(0, first);
    const x1 = Math.max(0, last);
    if (!(hi > lo) || !(x1 > x0)) return null;
    const pad = (Math.log10(hi) - Math.log10(lo)) / 18;
    return { x: [x0, x1], y: [Math.log10(lo) - pad, Math.log10(hi) + pad] };
  }

  /** Axis ranges with room to grow for a streaming series (y in decades: the log axis's units); null when it has no point to draw. */
  private headroomRanges(h: Series): { x: [number, number]; y: [number, number] } | null {
    const { lo, hi } = drawnExtent(h);
    const n = h.iterations.length;
    if (n === 0 || !(lo <= hi)) return null;
    const first = Math.min(0, h.iterations[0]!);
    const last = h.iterations[n - 1]!;
    return {
      x: [first, first + HEADROOM_X * Math.max(last - first, 8)],
      y: [Math.floor(Math.log10(lo)) - HEADROOM_DECADES_BELOW, Math.log10(hi) + HEADROOM_DECADES_ABOVE],
    };
  }
}
