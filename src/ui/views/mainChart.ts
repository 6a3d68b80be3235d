/**
 * The main chart: the current arc (a marker per timestep), fading ghost arcs of the last iterations, the
 * start point, the target of every keyframe (labelled with its timestep k), a dotted residual from the
 * arc's point at step k to its target (pinned targets drawn as squares), the initial velocity as an
 * arrow, the god forces a_i as arrows along the arc (trace `forces`: at most MAX_FORCE_ARROWS of them,
 * every stride-th step when N is large, all in one trace of line segments split by null gaps), and the
 * timestep highlighted from the table. It draws what the store holds; it computes no physics.
 *
 * Cost. Every Plotly.react that changes data costs a fixed part, more per trace, and more again for a
 * changing annotation (docs/performance.md), so the figure is kept small: the ghosts share GHOST_TRACES traces (two arcs each, split by a gap), the velocity
 * arrow is a line trace (shaft and head) rather than an annotation, and the highlight trace exists only
 * while a timestep is highlighted. Even so a Plotly data update is longer than a display frame, so each draw takes the
 * cheapest way there (see `draw`): none when nothing changed; while the layout stands, the changed
 * traces' SVG moved in place (plotlyInPlace.ts, well under a millisecond) with a real Plotly call at
 * most every SYNC_INTERVAL_MS; else `restyle` of the changed traces (figureDiff.ts) or `react`. The
 * ghosts, faint context, are rebuilt at most every GHOST_REDRAW_MS while iterates stream in.
 *
 * Trace registry. `figure()` returns the traces in a fixed order of names (ghosts 1-3, residual, arc,
 * forces, velocity, start, target, then optional ones such as highlight); a new trace is one more
 * named entry there, and the update path handles it like the others. The last, `arc labels`, writes the
 * earlier iterations' numbers at their arcs' ends (direct labels, so a saved figure names them too).
 *
 * The view (axis ranges) comes from src/ui/view.ts: it fits the arc, the ghosts and every target (each
 * axis on its own scale unless "true proportions" asks for equal scales via `scaleanchor`), with
 * hysteresis, frozen while a target is dragged but never leaving a target outside. Non-finite numbers
 * never reach Plotly (the store keeps the last finite arc; `finiteOr` guards the rest).
 */
import type { Config, Data, Layout } from 'plotly.js-dist-min';
import type { AppStore } from '../store.ts';
import { plotlyNow } from '../plotly.ts';
import { planFigureUpdate } from '../figureDiff.ts';
import { moveTracesInPlace } from '../plotlyInPlace.ts';
import { PlotlySyncGate } from '../plotlySync.ts';
import {
  FORCE_ARROW_FRACTION,
  GHOST_COUNT,
  GHOST_REDRAW_MS,
  GHOST_VIEW_GROWTH,
  HOVER_SYNC_MAX_MS,
  MAX_ARC_MARKERS,
  MAX_ARC_POINTS,
  MAX_FORCE_ARROWS,
  MIN_VIEW_EXTENT,
  RESPACE_LABELS_MAX_RATE,
  VIEW_MIN_ASPECT,
  SYNC_INTERVAL_MS,
  VIEW_GROW_INTERVAL_MS,
  VIEW_PADDING,
  VIEW_SHRINK_BELOW,
} from '../settings.ts';
import { COLORS, FONT, chartStyle, textColorOn } from '../theme.ts';
import type { ChartStyle } from '../theme.ts';
import { formatNumber } from '../format.ts';
import { plotGeometry } from '../plotlyAxes.ts';
import { LABEL_CHAR_EM, arcEndLabels, labelAxisMap, markerBoxes, markerLabelBoxes } from '../labelSpacing.ts';
import type { LabelSpace, PixelBox } from '../labelSpacing.ts';
import type { AxisMap } from '../plotlyInPlace.ts';
import { tr } from '../words.ts';
import type { SavedFigure } from './figureButtons.ts';
import { legendKeys, tracePaints } from './chartLegend.ts';
import type { LegendKey } from './chartLegend.ts';
import { decimateTrajectoryCached } from '../decimate.ts';
import type { Box as View, LabelPosition } from '../view.ts';
import {
  addBox,
  addGhostBox,
  addPoint,
  drawable,
  emptyBox,
  labelsInside,
  nextView,
  targetLabels,
  trajectoryBox,
} from '../view.ts';
import { controlAt, controlCountOf, heldStates, stateIndexOf, stepOfState } from '../frameStates.ts';
import { forceArrowSteps } from '../../core/thin.ts';
import {
  BLANK_LABEL,
  START_HOVERTEMPLATE,
  addLessonTraces,
  isPredictedPlaceholder,
  lessonLayout,
  timestepTrace,
} from './lessonTraces.ts';
import { sceneOf, surfacePoints } from './surfaces.ts';
import { sceneTraces } from './sceneLoader.ts';
import type { SceneTraces } from './sceneLoader.ts';
import { isChain } from '../bodyChain.ts';
import type { StateLayout } from '../../worker/protocol.ts';
import {
  arcBodies,
  bodyX,
  keyframeBody,
  bodyY,
  controlPlaces,
  isWholeArc,
  stateCount,
} from '../stateLayout.ts';

/** Diameter in px of a target's ring (its label sits beside it, labelSpacing.ts markerLabelBoxes). */
const TARGET_MARKER_PX = 20;
/** Width in px of a target ring's line (drawn half outside the marker's size). */
const TARGET_RING_LINE_PX = 3;
/** Side in px of the start's square (its label "start" sits under it). */
const START_MARKER_PX = 12;
/** The start label's height in lines of its font (a line and its descent, as Plotly sets text). */
const START_LABEL_LINES = 1.3;

/** Traces the ghost arcs share (each holds GHOST_COUNT / GHOST_TRACES arcs, oldest first). */
const GHOST_TRACES = 3;

const finiteOr = (v: number, fallback: number): number => (Number.isFinite(v) ? v : fallback);

// ---- Decimation (src/ui/decimate.ts): at N = 100,000 the arc has 100,001 points; at most about
// maxPoints are drawn, chosen by min/max per bucket, always with the endpoints and `keepSteps`. ----

/**
 * The points of a trajectory to draw for the given bodies (their arcs one after another, a gap
 * between two), with each point's step (all of them when there are few).
 */
function arcPoints(
  traj: Float64Array,
  layout: StateLayout,
  bodies: readonly number[],
  maxPoints: number,
  keepSteps: readonly number[] = [],
  trajectorySteps?: Int32Array,
): { x: (number | null)[]; y: (number | null)[]; step: (number | null)[] } {
  if (bodies.length === 1) {
    const p = decimateTrajectoryCached(traj, layout, bodies[0]!, maxPoints, keepSteps, trajectorySteps);
    if (p.x.every(drawable) && p.y.every(drawable)) return p;
    // A simulation that blew up (up to the worker's sentinel ±Number.MAX_VALUE, protocol.ts): such points
    // become gaps (null), never coordinates (fresh arrays: the cached ones stay as they are).
    return { x: p.x.map(orGap), y: p.y.map(orGap), step: p.step };
  }
  const out: { x: (number | null)[]; y: (number | null)[]; step: (number | null)[] } = {
    x: [],
    y: [],
    step: [],
  };
  const each = Math.max(2, Math.ceil(maxPoints / bodies.length));
  for (const b of bodies) {
    const p = decimateTrajectoryCached(traj, layout, b, each, keepSteps, trajectorySteps);
    if (out.x.length > 0) {
      out.x.push(null);
      out.y.push(null);
      out.step.push(null);
    }
    for (let i = 0; i < p.x.length; i++) {
      out.x.push(orGap(p.x[i]!));
      out.y.push(orGap(p.y[i]!));
      out.step.push(p.step[i]!);
    }
  }
  return out;
}

// `drawable` (view.ts): at most 1e12 m; beyond, a point is the blow-up of an unstable simulation (up
// to the worker's overflow sentinel), and SVG cannot even parse the pixel positions it would give.
const orGap = (v: number): number | null => (drawable(v) ? v : null);

/** The labels of trace `name` in a figure (the one Plotly last drew), or null. */
function drawnTexts(data: readonly Data[] | null, name: string): string[] | null {
  const t = data?.find((d) => (d as { name?: string }).name === name) as { text?: unknown } | undefined;
  return Array.isArray(t?.text) ? (t.text as string[]) : null;
}

/**
 * The two ends of an arrow head's strokes at the tip (tx, ty) of a shaft from (x0, y0): each stroke
 * `fraction` of the shaft long, at ±25° from it on screen. The axes need not share a scale (the fitted
 * view stretches them differently), so the angle is taken in pixels: mx and my are the metres per
 * pixel of the x and y axes.
 */
function arrowHead(
  x0: number,
  y0: number,
  tx: number,
  ty: number,
  fraction: number,
  mx = 1,
  my = 1,
): { x0: number; y0: number; x1: number; y1: number } {
  const c = Math.cos((25 * Math.PI) / 180);
  const s = Math.sin((25 * Math.PI) / 180);
  // The shaft backwards from the tip, in pixels.
  const bx = ((x0 - tx) * fraction) / mx;
  const by = ((y0 - ty) * fraction) / my;
  return {
    x0: tx + (bx * c - by * s) * mx,
    y0: ty + (bx * s + by * c) * my,
    x1: tx + (bx * c + by * s) * mx,
    y1: ty + (-bx * s + by * c) * my,
  };
}

/** A ghost arc as drawn (its points, gaps as null) and the iteration it was. */
interface GhostArc {
  x: readonly (number | null)[];
  y: readonly (number | null)[];
  iteration: number;
}

/** A direct label's words for iteration k, at an arc's end ("it. 3"). */
export function iterationLabel(k: number): string {
  return `${tr('it.')} ${k}`;
}

/**
 * The saved figure's legend entry of a main chart trace (by its name), or null for none: labels,
 * halos and the highlight say what they are on the figure itself. Names not listed here (a system's
 * scene traces) are their own words; the Trajectories figure's arcs keep theirs ("iteration 3").
 */
function legendEntry(name: string, iteration: number | undefined): { words: string; group?: string } | null {
  if (/^ghosts \d+$/.test(name))
    return { words: 'earlier iterations (it. n at their ends)', group: 'ghosts' };
  const words: Record<string, string | null> = {
    arc: iteration === undefined ? 'current arc (a dot per timestep)' : `current arc, iteration ${iteration}`,
    residual: 'miss at step k',
    target: 'target at step k (square: pinned)',
    start: 'start (step 0)',
    velocity: 'initial velocity v₀',
    forces: 'god forces aᵢ (per-step controls)',
    predicted: 'predicted arc (first order in Δu)',
    bounces: 'bounce',
    'surface edges': null,
    chain: 'chain at the slider’s timestep',
    'chain-ghosts': 'chain at other timesteps',
    timesteps: null,
    'arc labels': null,
    'controls-halo': null,
    highlight: null,
  };
  if (name in words) {
    const w = words[name];
    return w === null || w === undefined ? null : { words: w };
  }
  return name === '' ? null : { words: name };
}

/** Points per ghost arc: ghosts are faint context, and six of them at full detail would triple the cost. */
const GHOST_POINTS = Math.ceil(MAX_ARC_POINTS / 4);

export class MainChart {
  readonly el: HTMLElement;
  private readonly store: AppStore;
  private view: View | null = null;
  private drawing: Promise<unknown> | null = null;
  /** The traces and the layout (as JSON) on screen, for the next draw's plan. */
  private drawnData: Data[] | null = null;
  private drawnLayout = '';
  /** The traces of the last real Plotly call (the structure of its SVG), and when it was made. */
  private plotlyData: Data[] | null = null;
  private lastPlotlyDraw = -Infinity;
  /** How long the last Plotly call's synchronous part took (ms): a costly figure syncs less (HOVER_SYNC_MAX_MS). */
  private lastPlotlyMs = 0;
  /** Traces were moved in place since the last Plotly call (plotlyInPlace.ts), and when last. */
  private movedInPlace = false;
  private lastInPlaceMove = -Infinity;
  /** When Plotly, behind the SVG moved in place, catches up: the pointer over the chart, or a resize. */
  private readonly sync: PlotlySyncGate;
  /** Plotly's `datarevision`, bumped when the arrays changed behind its back. */
  private dataRevision = 0;
  /** The target labels' sides (view.ts targetLabels), held while a target is dragged. */
  private targetSides: LabelPosition[] | null = null;
  /** Where the last figure's timestep numbers were spaced (labelSpacing.ts). */
  private labelSpace: LabelSpace | null = null;
  /** The page legend's entries for the traces drawn, and the traces they were read from. */
  private legendFrom: Data[] | null = null;
  private legend: ReadonlySet<LegendKey> | null = null;
  /** Counts of the two ways of drawing, for the benchmark (window.__stc.app). */
  plotlyCalls = 0;
  inPlaceMoves = 0;
  /** The ghost traces last built, the ghost arc they end with, and when (performance.now ms). */
  private ghostTraces: Data[] = [];
  /** The numbered ghost arcs in those traces (their points as drawn, oldest first). */
  private ghostArcs: GhostArc[] = [];
  /** The names of those traces that hold no arc, only their zero-length placeholder (ghostData). */
  private ghostPlaceholders = new Set<string>();
  /** The names of the figure's traces that paint nothing: those ghosts, and a predicted arc's placeholder. */
  private placeholders: ReadonlySet<string> = new Set<string>();
  /** The arc labels' trace last built, and what it was built from (rebuilt only when that changed). */
  private arcLabels: { trace: Data; from: readonly unknown[]; map: string } | null = null;
  private ghostNewest: Float64Array | null | undefined = undefined;
  private ghostTime = -Infinity;
  /** A ghost update was put off: the next draw (GHOST_REDRAW_MS on) must make it. */
  private ghostsDeferred = false;
  /** The view's last growth under a dragged target (ms), and whether one is put off (chooseView). */
  private lastGrowth = -Infinity;
  private growthDeferred = false;
  private readonly config: Partial<Config> = {
    responsive: true,
    displaylogo: false,
    scrollZoom: false,
    // 'Reset axes' would return to the first frame's view (often cutting off today's arc); Autoscale fits it.
    modeBarButtonsToRemove: ['select2d', 'lasso2d', 'sendChartToCloud', 'resetScale2d'],
    toImageButtonOptions: { filename: 'spacetime-control-arc', scale: 2 },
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

  /** Whether a draw is still in progress (the render loop then keeps its frames for the next one). */
  get busy(): boolean {
    return this.drawing !== null;
  }

  /** Whether a later draw is owed (ghosts put off, or Plotly behind the SVG and a sync on its way). */
  get owesDraw(): boolean {
    return this.ghostsDeferred || this.growthDeferred || (this.movedInPlace && this.sync.pending);
  }

  /**
   * Brings the chart up to date with the store the cheapest way: nothing when nothing changed; moving
   * the changed traces' SVG in place (plotlyInPlace.ts) while the layout stands, with a real Plotly
   * call (the sync: Plotly's hover data up to date again) SYNC_INTERVAL_MS after the last one while the
   * pointer is over the chart, else only once the run has stopped (paused, converged, refused) and
   * its iterate stood still for SYNC_INTERVAL_MS: no one hovers meanwhile, and at N = 100,000 a sync
   * is a long task (frames that come slowly, on a loaded machine, made one of every gap), and even
   * then only once the pointer rests over the chart (plotlySync.ts); at once when the chart is
   * resized (Plotly would redraw from its copy); none during a drag (hover is off then); else
   * `restyle` of the changed traces, or `react`.
   * Null when the chart library has not loaded yet (nothing drawn: the view stays stale, renderScheduler.ts).
   */
  draw(now = performance.now()): Promise<unknown> | null {
    const Plotly = plotlyNow();
    if (!Plotly) return null;
    // A scene or a chain to draw: their traces' chunk first (sceneLoader.ts), as for Plotly.
    const s = this.store;
    const sc = sceneOf(s.scenario);
    const needed = sc.segments.length > 0 || sc.solids.length > 0 || isChain(s.shownFrame?.layout);
    const scene = sceneTraces(needed, () => s.touch('charts'));
    if (scene === 'wait') return null;
    const { data, layout } = this.figure(now, scene);
    const dragging = this.store.draggingKeyframe !== null;
    const f = s.shownFrame;
    const streaming = f !== null && f.playing && f.stop === null;
    // At a teaching pace each iterate's numbers are spaced for it (settings.ts RESPACE_LABELS_MAX_RATE),
    // and so is a stopped run's: the sync, which spaced them, waits for the pointer (plotlySync.ts).
    const speed = this.store.speed;
    const respaced =
      !dragging &&
      (!streaming || (speed !== 'max' && speed <= RESPACE_LABELS_MAX_RATE)) &&
      this.respaceTimesteps(data);
    let layoutJson = JSON.stringify(layout);
    let plan = planFigureUpdate(this.drawnData, data, layoutJson !== this.drawnLayout);
    // Hover follows the streaming iterates only where a sync is no long task (HOVER_SYNC_MAX_MS).
    const hoverSyncs = this.sync.pointerOver && this.lastPlotlyMs <= HOVER_SYNC_MAX_MS;
    const syncDue =
      this.movedInPlace &&
      !dragging &&
      (this.sync.resized ||
        (now - this.lastPlotlyDraw >= SYNC_INTERVAL_MS &&
          (hoverSyncs ||
            (!streaming && now - this.lastInPlaceMove >= SYNC_INTERVAL_MS && this.sync.due(now)))));
    if (!syncDue) {
      if (plan.kind === 'none') return Promise.resolve();
      const g = plan.kind === 'restyle' ? plotGeometry(this.el) : null;
      if (
        plan.kind === 'restyle' &&
        g &&
        this.plotlyData &&
        (dragging || !hoverSyncs || now - this.lastPlotlyDraw < SYNC_INTERVAL_MS) &&
        moveTracesInPlace(this.el, plan.indices, Object.keys(plan.update), data, this.plotlyData, g)
      ) {
        this.drawnData = data;
        this.movedInPlace = true;
        this.lastInPlaceMove = now;
        this.inPlaceMoves++;
        return Promise.resolve();
      }
    }
    // The SVG and the graph div's data are ahead of Plotly's own state: a react takes every array afresh.
    if (this.movedInPlace) plan = { kind: 'react' };
    // A Plotly call: the timestep numbers are spaced afresh (moves in place keep the ones Plotly drew).
    if (!respaced && this.respaceTimesteps(data) && plan.kind === 'restyle')
      plan = planFigureUpdate(this.drawnData, data, false);
    const react = plan.kind === 'react' || plan.kind === 'none';
    if (react) {
      // Every react bumps `datarevision`: with it set (as moves in place need), Plotly.react ignores
      // changed data arrays while it stays the same, so a preset chosen and paused at once kept the
      // previous preset's drawing under the new data (1 of the hang's 4 target labels).
      layout.datarevision = ++this.dataRevision;
      layoutJson = JSON.stringify(layout);
    }
    const callStart = performance.now();
    const call =
      plan.kind === 'restyle'
        ? Plotly.restyle(this.el, plan.update, plan.indices)
        : Plotly.react(this.el, data, layout, this.config);
    this.lastPlotlyMs = performance.now() - callStart;
    this.sync.synced();
    this.drawnData = data;
    this.plotlyData = data;
    this.drawnLayout = layoutJson;
    this.movedInPlace = false;
    this.lastPlotlyDraw = now;
    this.plotlyCalls++;
    const p = call
      .catch((e: unknown) => {
        // Unknown what is on screen now: the next draw starts afresh.
        this.drawnData = this.plotlyData = null;
        throw e;
      })
      .finally(() => {
        if (this.drawing === p) this.drawing = null;
      });
    this.drawing = p;
    return p;
  }

  /** The page legend's entries for the figure on screen (chartLegend.ts), or null before the first draw. */
  drawnLegendKeys(): ReadonlySet<LegendKey> | null {
    if (this.drawnData !== this.legendFrom) {
      this.legendFrom = this.drawnData;
      const pinned = this.store.scenario.keyframes.some((k) => k.pinned === true);
      this.legend = this.drawnData ? legendKeys(this.drawnData, pinned, this.placeholders) : null;
    }
    return this.legend;
  }

  /**
   * Replaces the figure's timestep numbers (built to keep the set Plotly last drew) by freshly spaced
   * ones on the same axis mapping; whether they differ.
   */
  private respaceTimesteps(data: Data[]): boolean {
    const i = data.findIndex((d) => (d as { name?: string }).name === 'timesteps');
    if (i < 0 || !this.labelSpace) return false;
    const fresh = timestepTrace(this.store, this.labelSpace);
    const was = (data[i] as { text?: unknown }).text;
    const now = (fresh as { text?: unknown }).text;
    if (JSON.stringify(was) === JSON.stringify(now)) return false;
    data[i] = fresh;
    return true;
  }

  /**
   * The figure Save PNG/SVG writes: the one drawn (the graph div's traces and layout, as Plotly holds
   * them), with a legend for every trace it shows, in the page legend's words; a trace with no point
   * (the forces of a throw, a highlight) has no entry, nor have labels and halos (their words are on
   * the figure). Null before the first draw.
   */
  savedFigure(): SavedFigure | null {
    const gd = this.el as HTMLElement & { data?: Data[]; layout?: Partial<Layout> };
    if (!gd.data || !gd.layout) return null;
    const it = this.store.shownFrame?.iteration;
    const seen = new Set<string>();
    const data = gd.data.map((d) => {
      const t = d as { name?: string; x?: ArrayLike<unknown>; legendgroup?: string; meta?: unknown };
      // A scene's solids carry their own words (Scene.legend): the app names no system's surfaces.
      const entry =
        t.name === 'surfaces' && typeof t.meta === 'string'
          ? { words: t.meta }
          : legendEntry(t.name ?? '', it);
      const drawn = tracePaints(t, this.placeholders);
      // Traces of one entry (the ghosts' three) share it: the first drawn one shows it.
      const group = entry?.group ?? t.legendgroup ?? t.name ?? '';
      const show = entry !== null && drawn && !seen.has(group);
      if (show) seen.add(group);
      return {
        ...d,
        ...(entry ? { name: tr(entry.words), legendgroup: group } : {}),
        showlegend: show,
      };
    });
    const st = chartStyle(this.store.presenting);
    // Room under the axis for the legend: its rows as Plotly packs them (each entry a 40 px symbol and
    // gap, then its words at about LABEL_CHAR_EM per character), a line of 1.9 em each.
    const widthPx = Math.max(100, this.el.clientWidth - 20);
    let rows = seen.size > 0 ? 1 : 0;
    let rowPx = 0;
    for (const d of data) {
      const t = d as { name?: string; showlegend?: boolean };
      if (t.showlegend !== true) continue;
      const w = 40 + (t.name ?? '').length * LABEL_CHAR_EM * st.font;
      if (rowPx > 0 && rowPx + w > widthPx) {
        rows++;
        rowPx = 0;
      }
      rowPx += w;
    }
    const margin = { ...st.margin, b: st.margin.b + Math.ceil(rows * 1.9 * st.font) };
    const layout: Partial<Layout> = {
      ...gd.layout,
      margin,
      showlegend: seen.size > 0,
      // At the figure's bottom (container coordinates: the plot makes room above it), across its width.
      legend: {
        orientation: 'h',
        x: 0,
        xanchor: 'left',
        y: 0,
        yanchor: 'bottom',
        yref: 'container',
        font: { size: st.font, color: COLORS.text },
        bgcolor: COLORS.paper,
        title: { text: '' },
      },
    };
    return { data, layout };
  }

  /** Forget the view so the next draw fits the content afresh (a new scenario, a reset). */
  refit(): void {
    this.view = null;
    this.ghostNewest = undefined; // the ghosts' line width and opacity follow presentation mode
  }

  /** The targets' box (drawable ones). */
  private targetBox(): View {
    const b = emptyBox();
    for (const k of this.store.scenario.keyframes) addPoint(b, k.position[0], k.position[1]);
    return b;
  }

  /** Everything the view must show: the start, the targets, the current arc and the ghost arcs. */
  private contentBox(): View {
    const s = this.store.scenario;
    const b = addPoint(this.targetBox(), s.start.position[0], s.start.position[1]);
    // The surroundings the scene keeps in view (a floor under the start, views/surfaces.ts).
    for (const [x, y] of surfacePoints(sceneOf(s), s.start.position[0])) addPoint(b, x, y);
    // While a cold run (a new scenario, a reset) has drawn nothing yet, the frame and the ghosts are
    // the previous problem's: their arcs must not size the new scenario's view.
    if (this.store.coldRunId !== -1) return b;
    const frame = this.store.shownFrame;
    if (frame) {
      addBox(b, trajectoryBox(frame.trajectory, frame.layout));
      // The ghosts are earlier iterates of the same run, so of the same layout; one far off does not
      // squash the current arc (view.ts addGhostBox).
      const near = { ...b };
      for (const g of this.store.shownGhosts)
        addGhostBox(b, trajectoryBox(g, frame.layout), GHOST_VIEW_GROWTH, MIN_VIEW_EXTENT, near);
    }
    return b;
  }

  private chooseView(now: number): View {
    const g = plotGeometry(this.el);
    const previous = this.view;
    const dragging = this.store.draggingKeyframe !== null;
    let next = nextView(
      {
        previous: this.view,
        content: this.contentBox(),
        targets: this.targetBox(),
        dragging,
        shown: g ? { x0: g.x0, x1: g.x1, y0: g.y0, y1: g.y1 } : null,
      },
      {
        padding: VIEW_PADDING,
        minExtent: MIN_VIEW_EXTENT,
        minAspect: VIEW_MIN_ASPECT,
        shrinkBelow: VIEW_SHRINK_BELOW,
        equal: this.store.trueProportions,
      },
    );
    next = this.withStartLabel(next);
    // Growing under a dragged target: at most every VIEW_GROW_INTERVAL_MS (settings.ts says why).
    this.growthDeferred = false;
    if (dragging && previous && next !== previous) {
      if (now - this.lastGrowth < VIEW_GROW_INTERVAL_MS) {
        this.growthDeferred = true;
        return previous;
      }
      this.lastGrowth = now;
    }
    this.view = next;
    return next;
  }

  /**
   * The view with room under the start for its label: the "start" label hangs under its marker, and a
   * start at the bottom of the view (the lecture's throw from the ground on a short projector chart)
   * had it cut by the plot's edge. The bottom is lowered until the start sits `labelPx` above it:
   * (y_s − y0) / (y1 − y0) = f with f = labelPx / height gives y0 = (y_s − f y1) / (1 − f). Pixels,
   * not the content box: a room in m taken from the scale drawn last would keep a large view large.
   */
  private withStartLabel(v: View): View {
    const sy = this.store.scenario.start.position[1];
    const st = chartStyle(this.store.presenting);
    const labelPx = START_MARKER_PX / 2 + START_LABEL_LINES * st.font;
    // The plot area's height as laid out (the element less the margins: the first draw has no plot yet).
    const heightPx = this.el.clientHeight - st.margin.t - st.margin.b;
    if (heightPx <= 0) return v;
    const f = labelPx / heightPx;
    if (f >= 0.5 || sy < v.y0 || sy > v.y1 || sy - v.y0 >= f * (v.y1 - v.y0) * (1 - 1e-9)) return v; // (the tolerance: a view lowered once is kept as it is, the same object)
    return { ...v, y0: (sy - f * v.y1) / (1 - f) };
  }

  private figure(now: number, scene: SceneTraces | null): { data: Data[]; layout: Partial<Layout> } {
    const { store } = this;
    const s = store.scenario;
    const frame = store.shownFrame;
    const data: Data[] = [...this.ghostData(now)];
    const v = this.chooseView(now);
    const st = chartStyle(store.presenting);
    // The system's surroundings beneath everything else (views/surfaces.ts; none without a scene).
    const surfaces = scene?.surfaceTraces(sceneOf(s), v, st.arcWidth - 1) ?? [];
    data.push(...surfaces);

    // Residuals: from the arc's point at step k to keyframe k's target.
    const rx: (number | null)[] = [];
    const ry: (number | null)[] = [];
    const traj = frame?.trajectory ?? null;
    const layout = frame?.layout ?? null;
    if (frame && traj && layout) {
      for (const k of s.keyframes) {
        // The keyframe step's state (a thinned trajectory holds every keyframe's step); -1 when the
        // frame lacks it (another scenario's frame).
        const j = stateIndexOf(frame, k.step);
        if (j < 0) continue;
        const body = keyframeBody(layout, k);
        const px = bodyX(traj, layout, body, j);
        const py = bodyY(traj, layout, body, j);
        if (!drawable(px) || !drawable(py)) continue;
        rx.push(px, k.position[0], null);
        ry.push(py, k.position[1], null);
      }
    }
    data.push({
      type: 'scatter',
      mode: 'lines',
      name: 'residual',
      x: rx,
      y: ry,
      line: { color: COLORS.target, width: 2, dash: 'dot' },
      hoverinfo: 'skip',
      showlegend: false,
    });

    // The current arc, a marker per timestep.
    const keepSteps = s.keyframes.map((k) => k.step);
    if (store.highlightStep !== null) keepSteps.push(store.highlightStep);
    const bodies = layout ? arcBodies(layout, s.keyframes) : [0];
    const pts =
      traj && layout
        ? arcPoints(traj, layout, bodies, MAX_ARC_POINTS, keepSteps, frame?.trajectorySteps)
        : { x: [], y: [], step: [] };
    const markers = pts.x.length <= MAX_ARC_MARKERS + 1;
    data.push({
      type: 'scatter',
      mode: markers ? 'lines+markers' : 'lines',
      name: 'arc',
      x: pts.x,
      y: pts.y,
      customdata: pts.step,
      line: { color: COLORS.arc, width: st.arcWidth },
      marker: { color: COLORS.arc, size: st.arcMarker },
      hovertemplate: 'step %{customdata}<br>x = %{x:.4g} m<br>y = %{y:.4g} m<extra></extra>',
      showlegend: false,
    });

    // Each bounce of the shown trajectory, on the arc (systems with contacts).
    const contacts = frame?.contacts ?? [];
    if (scene && (surfaces.length > 0 || contacts.length > 0))
      data.push(scene.bounceTrace(contacts, st.arcMarker + 6));
    data.push(this.forcesTrace());
    data.push(this.velocityTrace());

    data.push({
      type: 'scatter',
      mode: 'text+markers',
      name: 'start',
      x: [s.start.position[0]],
      y: [s.start.position[1]],
      text: ['start'],
      textposition: 'bottom center',
      textfont: { color: COLORS.start, size: st.font },
      marker: { symbol: 'square', size: START_MARKER_PX, color: COLORS.start },
      hovertemplate: START_HOVERTEMPLATE,
      showlegend: false,
    });

    const labels = targetLabels(s.keyframes);
    // While a target is dragged the labels keep their sides (the dragged one leaving a shared place
    // would move the others' labels: a Plotly call instead of a move in place).
    if (store.draggingKeyframe !== null && this.targetSides?.length === labels.position.length)
      labels.position = this.targetSides;
    else {
      // A label that would leave the chart goes to its target's other side (view.ts labelsInside).
      const widthPx = this.el.clientWidth - st.margin.l - st.margin.r;
      const xPx = s.keyframes.map((k) => ((k.position[0] - v.x0) / (v.x1 - v.x0)) * widthPx);
      labels.position = [
        ...labelsInside(
          labels.position,
          labels.text,
          xPx,
          widthPx,
          st.margin,
          st.labelFont,
          TARGET_MARKER_PX,
        ),
      ];
      this.targetSides = labels.position;
    }
    data.push({
      type: 'scatter',
      mode: 'text+markers',
      name: 'target',
      // Labels may reach past the plot area into the margin rather than be cut at its edge.
      cliponaxis: false,
      x: s.keyframes.map((k) => k.position[0]),
      y: s.keyframes.map((k) => k.position[1]),
      text: labels.text,
      textposition: labels.position,
      textfont: {
        color: s.keyframes.map((k) => (k.pinned === true ? COLORS.pinned : COLORS.target)),
        size: st.labelFont,
      },
      marker: {
        symbol: s.keyframes.map((k) => (k.pinned === true ? 'square-x-open' : 'circle-x-open')),
        size: TARGET_MARKER_PX,
        color: s.keyframes.map((k) => (k.pinned === true ? COLORS.pinned : COLORS.target)),
        line: {
          width: TARGET_RING_LINE_PX,
          color: s.keyframes.map((k) => (k.pinned === true ? COLORS.pinned : COLORS.target)),
        },
      },
      hovertemplate: 'target at %{text}<br>x = %{x:.4g} m<br>y = %{y:.4g} m<extra></extra>',
      showlegend: false,
    });

    const hs = store.highlightStep;
    if (traj && layout && hs !== null && hs >= 0 && hs < stateCount(traj, layout)) {
      data.push({
        type: 'scatter',
        mode: 'text+markers',
        name: 'highlight',
        x: bodies.map((b) => bodyX(traj, layout, b, hs)),
        y: bodies.map((b) => bodyY(traj, layout, b, hs)),
        text: bodies.map(() => `step ${hs}`),
        textposition: 'bottom right',
        textfont: { color: COLORS.highlightText, size: FONT.size },
        marker: { symbol: 'circle-open', size: 22, color: COLORS.highlight, line: { width: 4 } },
        hoverinfo: 'skip',
        showlegend: false,
      });
    }

    // A rope's chain at the time slider's timestep and its ghosts (chainTraces.ts; none for one body).
    scene?.addChainTraces(data, store);
    // The lesson's traces (lessonTraces.ts): numbered timesteps (kept apart on the plot's pixels), the predicted
    // arc, the Trajectories figure.
    // The element's size less the margins, not the drawn plot area's: Plotly (autosize) takes the
    // element's size when it next draws, and the drawn area lags a resize.
    const plotSize = {
      width: Math.max(50, this.el.clientWidth - st.margin.l - st.margin.r),
      height: Math.max(50, this.el.clientHeight - st.margin.t - st.margin.b),
    };
    const plot = labelAxisMap(v, plotSize, store.trueProportions);
    // The targets, their labels and the start's are placed first: the numbers keep clear of them.
    const targets = s.keyframes.map((k) => k.position);
    const obstacles = [
      // The targets' rings: a number on one hides the target the room should see.
      ...markerBoxes(
        targets.map((p) => p[0]),
        targets.map((p) => p[1]),
        plot,
        TARGET_MARKER_PX + TARGET_RING_LINE_PX,
      ),
      ...markerLabelBoxes(
        targets.map((p) => p[0]),
        targets.map((p) => p[1]),
        labels.text,
        labels.position,
        plot,
        st.labelFont,
        TARGET_MARKER_PX,
      ),
      ...markerLabelBoxes(
        [s.start.position[0]],
        [s.start.position[1]],
        ['start'],
        ['bottom center'],
        plot,
        st.font,
        START_MARKER_PX,
      ),
    ];
    this.labelSpace = { plot, obstacles };
    addLessonTraces(data, store, keepSteps, this.labelSpace, drawnTexts(this.plotlyData, 'timesteps'));
    const predicted = data.find((d) => (d as { name?: string }).name === 'predicted');
    this.placeholders =
      predicted && isPredictedPlaceholder(predicted)
        ? new Set([...this.ghostPlaceholders, 'predicted'])
        : this.ghostPlaceholders;
    data.push(this.arcLabelTrace(data, plot, obstacles, st));
    return { data, layout: lessonLayout(this.layout(v, st), store, this.el.clientWidth) };
  }

  /**
   * The ghost traces, oldest first, fading out; consecutive ghosts share a trace (and its opacity).
   * While iterates stream in they are rebuilt at most every GHOST_REDRAW_MS (the same objects are
   * handed back in between, so the update plan skips them); emptied ghosts (a cold run) go at once.
   */
  private ghostData(now: number): Data[] {
    const st = chartStyle(this.store.presenting);
    // None while a target is dragged: each drag move's run lasts about one display frame, so its
    // earlier iterates are the arc of a frame ago, a blur behind the arc rather than context. They
    // come back with the run after the release.
    const ghosts = this.store.draggingKeyframe !== null ? [] : this.store.shownGhosts;
    // Ghosts are earlier iterates of the shown run: read with its layout, for the bodies the arc shows.
    const layout = this.store.shownFrame?.layout ?? null;
    const bodies = layout ? arcBodies(layout, this.store.scenario.keyframes) : [0];
    const newest = ghosts[ghosts.length - 1] ?? null;
    if (newest === this.ghostNewest) {
      this.ghostsDeferred = false;
      return this.ghostTraces;
    }
    if (newest !== null && now - this.ghostTime < GHOST_REDRAW_MS) {
      this.ghostsDeferred = true;
      return this.ghostTraces;
    }
    this.ghostsDeferred = false;
    this.ghostNewest = newest;
    this.ghostTime = now;
    const traces: Data[] = [];
    const arcs: GhostArc[] = [];
    const placeholders = new Set<string>();
    const perTrace = Math.ceil(GHOST_COUNT / GHOST_TRACES);
    const runId = this.store.shownFrame?.runId;
    for (let g = 0; g < GHOST_TRACES; g++) {
      const gx: (number | null)[] = [];
      const gy: (number | null)[] = [];
      for (let j = 0; j < perTrace; j++) {
        const at = ghosts.length - GHOST_COUNT + g * perTrace + j;
        const traj = ghosts[at];
        if (!traj || !layout) continue;
        const p = arcPoints(traj, layout, bodies, GHOST_POINTS);
        // Numbered only when it is an earlier iterate of the run shown: a retargeted run counts afresh.
        const it = this.store.ghostIterations[at];
        if (it && it.runId === runId) arcs.push({ x: p.x, y: p.y, iteration: it.iteration });
        if (gx.length > 0) {
          gx.push(null);
          gy.push(null);
        }
        gx.push(...p.x);
        gy.push(...p.y);
      }
      const name = `ghosts ${g + 1}`;
      // A trace with no point is not drawn at all (no SVG group, no path), so filling it later would
      // need a full Plotly call (a long task at N = 100,000, three of them while a run's first
      // iterates come in). A trace with no arc yet holds a line of zero length at the start instead:
      // a path from the first draw, which later arcs rewrite in place (plotlyInPlace.ts); with butt
      // line caps (Plotly's) a zero-length line paints nothing, and Plotly keeps both of its points
      // because the ghosts' lines are not simplified (simplifying would merge them into one point,
      // which draws no path).
      if (gx.length === 0) {
        const [sx, sy] = this.store.scenario.start.position;
        gx.push(sx, sx);
        gy.push(sy, sy);
        placeholders.add(name);
      }
      traces.push({
        type: 'scatter',
        mode: 'lines',
        name,
        x: gx,
        y: gy,
        line: { color: COLORS.ghost, width: st.ghostWidth, simplify: false },
        opacity: st.ghostOpacity[0] + ((st.ghostOpacity[1] - st.ghostOpacity[0]) * g) / (GHOST_TRACES - 1),
        hoverinfo: 'skip',
        showlegend: false,
      });
    }

    this.ghostTraces = traces;
    this.ghostArcs = arcs;
    this.ghostPlaceholders = placeholders;
    return traces;
  }

  /**
   * Direct labels at the ends of earlier iterations' arcs (trace `arc labels`, drawn in Save PNG/SVG
   * too): the Trajectories figure's arcs when it is on (each label in its arc's colour, darkened to
   * text contrast), else the numbered ghost arcs. Oldest first, so the arcs still apart keep their
   * ends; each label keeps clear of the targets, the start and the timestep numbers and of the labels
   * before it (labelSpacing.ts arcEndLabels). The same object is handed back while its inputs are the
   * same, so the update plan skips it.
   */
  private arcLabelTrace(
    data: readonly Data[],
    plot: AxisMap,
    obstacles: readonly PixelBox[],
    st: ChartStyle,
  ): Data {
    const figure = data.filter((d) => (d as { legendgroup?: string }).legendgroup === 'trajectories') as {
      x: (number | null)[];
      y: (number | null)[];
      name: string;
      line: { color: string };
    }[];
    const timesteps = data.find((d) => (d as { name?: string }).name === 'timesteps') as
      { x: number[]; y: number[]; text: string[]; textfont: { size: number } } | undefined;
    const from: unknown[] = figure.length > 0 ? figure.map((t) => t.x) : [this.ghostArcs];
    from.push(timesteps?.text, st.font, COLORS.ghostLabel);
    const map = JSON.stringify(plot);
    const held = this.arcLabels;
    if (
      held &&
      held.map === map &&
      held.from.length === from.length &&
      held.from.every((v, i) => v === from[i])
    )
      return held.trace;
    const arcs =
      figure.length > 0
        ? figure.map((t, k) => ({
            x: t.x,
            y: t.y,
            text: iterationLabel(this.store.iterationArcs[k]?.iteration ?? k),
            color: textColorOn(t.line.color, COLORS.paper),
          }))
        : this.ghostArcs.map((a) => ({ ...a, text: iterationLabel(a.iteration), color: COLORS.ghostLabel }));
    // The numbers written (not the blank entries, which take no room).
    const written = timesteps ? timesteps.text.flatMap((t, k) => (t === BLANK_LABEL ? [] : [k])) : [];
    const numbers = timesteps
      ? markerLabelBoxes(
          written.map((k) => timesteps.x[k]!),
          written.map((k) => timesteps.y[k]!),
          written.map((k) => timesteps.text[k]!),
          written.map(() => 'top left'),
          plot,
          timesteps.textfont.size,
          0,
        )
      : [];
    const placed = arcEndLabels(
      arcs,
      arcs.map((a) => a.text),
      plot,
      st.font,
      [...obstacles, ...numbers],
    );
    // An arc whose label finds no room keeps its entry as a blank at its last point (' ': Plotly
    // draws no element for ''), so the trace's point count stays while a run streams and the labels
    // move in place (plotlyInPlace.ts); a label finding room or losing it made a Plotly.react.
    const kept = arcs.flatMap((a, k) => {
      const i = placed.index[k]!;
      if (i >= 0) return [{ x: a.x[i]!, y: a.y[i]!, text: a.text, color: a.color }];
      let last = Math.min(a.x.length, a.y.length) - 1;
      while (last >= 0 && !(Number.isFinite(a.x[last] ?? NaN) && Number.isFinite(a.y[last] ?? NaN))) last--;
      return last < 0 ? [] : [{ x: a.x[last]!, y: a.y[last]!, text: BLANK_LABEL, color: a.color }];
    });
    // The ghosts' numbers fill up to GHOST_COUNT as a run's first iterates come in: the missing ones
    // are blanks at the start (where every ghost arc begins), so the count stays GHOST_COUNT from the
    // first draw and each new number is written in place, not by a Plotly call of the whole chart.
    if (figure.length === 0) {
      const [sx, sy] = this.store.scenario.start.position;
      while (kept.length < GHOST_COUNT)
        kept.push({ x: sx, y: sy, text: BLANK_LABEL, color: COLORS.ghostLabel });
    }
    const trace: Data = {
      type: 'scatter',
      mode: 'text',
      name: 'arc labels',
      cliponaxis: false,
      x: kept.map((l) => l.x),
      y: kept.map((l) => l.y),
      text: kept.map((l) => l.text),
      textposition: 'top center',
      textfont: { color: kept.map((l) => l.color), size: st.font },
      hoverinfo: 'skip',
      showlegend: false,
    };
    this.arcLabels = { trace, from, map };
    return trace;
  }

  /**
   * The god forces a_i (acceleration in m/s², acting from x_i to x_{i+1}) as arrows from x_i: a shaft
   * and a two-stroke head per arrow, all in one line trace with null gaps (cheap however many). The
   * longest shown arrow is FORCE_ARROW_FRACTION of the view's diagonal, the others in proportion, so
   * their directions and relative sizes read; the values are in the hover text. At most
   * MAX_FORCE_ARROWS arrows: every stride-th step when N is large. Empty when the forces are no controls.
   */
  private forcesTrace(): Data {
    const s = this.store.scenario;
    const frame = this.store.shownFrame;
    const x: (number | null)[] = [];
    const y: (number | null)[] = [];
    const text: string[] = [];
    const n = s.steps;
    // a_i = u[offset + na i ..]; drawn as an arrow only when it is a 2-D force (na = 2) on body 0.
    // Inputs that are positions, not forces (a rope's held end), get no arrows: the body's own path shows them.
    const places = controlPlaces(s);
    const offset = places.forceOffset;
    const na = places.forceStride;
    const u = frame?.controls;
    const traj = frame?.trajectory;
    const layout = frame?.layout;
    if (
      offset >= 0 &&
      na === 2 &&
      places.inputs === 'forces' &&
      u &&
      frame &&
      traj &&
      layout &&
      controlCountOf(frame) === places.nu &&
      // The whole arc, or a thinned one of it (its last held state is step N).
      (isWholeArc(traj, layout, n) || stepOfState(frame, heldStates(frame) - 1) === n)
    ) {
      // The arrows' steps: every stride-th, moved to the nearest step the frame holds (core/thin.ts;
      // the worker sends these steps' forces when it thins the controls).
      const steps = forceArrowSteps(n, MAX_FORCE_ARROWS, frame.trajectorySteps ?? null);
      let maxA = 0;
      for (const i of steps) {
        const a = Math.hypot(controlAt(frame, offset + na * i), controlAt(frame, offset + na * i + 1));
        if (Number.isFinite(a) && a > maxA) maxA = a;
      }
      const v = this.view ?? this.contentBox();
      const longest = FORCE_ARROW_FRACTION * Math.hypot(v.x1 - v.x0, v.y1 - v.y0);
      const scale = maxA > 0 ? longest / maxA : 0;
      // Head strokes: 28% of the shaft, at ±25° from it (cos, sin).
      const hc = Math.cos((25 * Math.PI) / 180);
      const hs = Math.sin((25 * Math.PI) / 180);
      for (const i of scale > 0 ? steps : []) {
        // A thinned trajectory holds some steps only: the arrow sits on a held step (forceArrowSteps).
        const j = stateIndexOf(frame, i);
        const ax = controlAt(frame, offset + na * i);
        const ay = controlAt(frame, offset + na * i + 1);
        const x0 = bodyX(traj, layout, 0, j);
        const y0 = bodyY(traj, layout, 0, j);
        const dx = ax * scale;
        const dy = ay * scale;
        const len = Math.hypot(dx, dy);
        // Arrows under a hundredth of the longest are dots at best: skipped (and non-finite ones).
        if (!(len > longest * 0.01) || !Number.isFinite(x0 + y0 + dx + dy) || !drawable(x0) || !drawable(y0))
          continue;
        const tx = x0 + dx;
        const ty = y0 + dy;
        const bx = (-dx / len) * 0.28 * len;
        const by = (-dy / len) * 0.28 * len;
        const label = `a_${i} = (${formatNumber(ax, 4)}, ${formatNumber(ay, 4)}) m/s²`;
        x.push(x0, tx, null, tx + bx * hc - by * hs, tx, tx + bx * hc + by * hs, null);
        y.push(y0, ty, null, ty + bx * hs + by * hc, ty, ty - bx * hs + by * hc, null);
        text.push(label, label, '', label, label, label, '');
      }
    }
    return {
      type: 'scatter',
      mode: 'lines',
      name: 'forces',
      x,
      y,
      text,
      line: { color: COLORS.force, width: 2.5 },
      hovertemplate: '%{text}<extra></extra>',
      showlegend: false,
    };
  }

  /**
   * The initial velocity v0 as an arrow from the start point: from the controls when it is free, else
   * the scenario's fixed start velocity. Drawn at a fixed fraction of the view (its direction is what
   * matters; its value is in the hover text and the readout).
   */
  private velocityTrace(): Data {
    const s = this.store.scenario;
    const frame = this.store.shownFrame;
    let vx = s.start.velocity[0];
    let vy = s.start.velocity[1];
    const vo = controlPlaces(s).velocityOffset;
    if (frame && vo >= 0 && controlCountOf(frame) >= vo + 2) {
      vx = finiteOr(controlAt(frame, vo), vx);
      vy = finiteOr(controlAt(frame, vo + 1), vy);
    }
    // The direction only: scaled by the larger component first, so huge (overflowed) controls give a
    // finite direction instead of Infinity / Infinity.
    const big = Math.max(Math.abs(vx), Math.abs(vy));
    const ux = big > 0 && Number.isFinite(big) ? vx / big : 0;
    const uy = big > 0 && Number.isFinite(big) ? vy / big : 0;
    const v = this.view ?? this.contentBox();
    // Metres per pixel on each axis (the plot area is about the element less its margins): the arrow
    // is a fixed fraction of the plot's diagonal on screen, pointing where v0 points on screen.
    const st = chartStyle(this.store.presenting);
    const widthPx = Math.max(50, this.el.clientWidth - st.margin.l - st.margin.r);
    const heightPx = Math.max(50, this.el.clientHeight - st.margin.t - st.margin.b);
    const mx = (v.x1 - v.x0) / widthPx || 1;
    const my = (v.y1 - v.y0) / heightPx || 1;
    const px = ux / mx;
    const py = uy / my;
    const speed = Math.hypot(px, py);
    const len = 0.16 * Math.hypot(widthPx, heightPx);
    const sx = s.start.position[0];
    const sy = s.start.position[1];
    const drawable = speed > 0 && Number.isFinite(len) && Number.isFinite(mx) && Number.isFinite(my);
    // A shaft and a two-stroke head (line segments, like the force arrows): a marker arrow's shape
    // would depend on the direction, and lines can be moved in place while the arc streams.
    const hx = drawable ? sx + (px / speed) * len * mx : sx;
    const hy = drawable ? sy + (py / speed) * len * my : sy;
    const head = arrowHead(sx, sy, hx, hy, 0.22, mx, my);
    return {
      type: 'scatter',
      mode: 'lines',
      name: 'velocity',
      x: drawable ? [sx, hx, null, head.x0, hx, head.x1] : [],
      y: drawable ? [sy, hy, null, head.y0, hy, head.y1] : [],
      line: { color: COLORS.velocity, width: 4 },
      hovertemplate: `initial velocity v₀ = (${formatNumber(vx, 6)}, ${formatNumber(vy, 6)}) m/s<extra></extra>`,
      showlegend: false,
    };
  }

  private layout(v: View, st: ChartStyle): Partial<Layout> {
    return {
      uirevision: 'main',
      datarevision: this.dataRevision,
      dragmode: false,
      // The same while a target is dragged: Plotly never sees those pointer moves (the handle holds the
      // pointer capture), and switching hover off and on made a full relayout (a long task) of the first
      // and last frame of every drag.
      hovermode: 'closest',
      showlegend: false,
      autosize: true,
      margin: st.margin,
      paper_bgcolor: COLORS.paper,
      plot_bgcolor: COLORS.paper,
      font: { family: FONT.family, size: st.font, color: COLORS.text },
      // On a projector the chart's buttons sit in its lower right corner, under where Plotly centres
      // the x title: the title is written in the lower left corner instead, at the tick labels' row.
      ...(this.store.presenting
        ? {
            annotations: [
              {
                text: 'x (m)',
                xref: 'paper' as const,
                yref: 'paper' as const,
                x: 0,
                y: 0,
                xanchor: 'right' as const,
                yanchor: 'top' as const,
                xshift: -10,
                yshift: -3,
                showarrow: false,
                font: { size: st.font, color: COLORS.text },
              },
            ],
          }
        : {}),
      xaxis: {
        title: { text: this.store.presenting ? '' : 'x (m)' },
        range: [v.x0, v.x1],
        autorange: false,
        // Labels are not measured to hide those past the chart's edge: that measuring (a forced
        // layout per tick label) was a third of each relayout while a target grows the view.
        ticklabeloverflow: 'allow',
        gridcolor: COLORS.grid,
        zerolinecolor: COLORS.zeroline,
        zerolinewidth: 2,
        constrain: 'range',
      },
      yaxis: {
        title: { text: 'y (m)' },
        range: [v.y0, v.y1],
        autorange: false,
        ticklabeloverflow: 'allow',
        // Equal scales only for "true proportions"; by default each axis fits the content (view.ts).
        ...(this.store.trueProportions ? { scaleanchor: 'x' as const, scaleratio: 1 } : {}),
        gridcolor: COLORS.grid,
        zerolinecolor: COLORS.zeroline,
        zerolinewidth: 2,
        constrain: 'range',
      },
    };
  }
}
