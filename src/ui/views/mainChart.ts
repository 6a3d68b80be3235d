/**
 * The main chart: the current arc (a marker per timestep), fading ghost arcs of the last iterations, the
 * start point, the target of every keyframe (labelled with its timestep k), a dashed residual from the
 * arc's point at step k to its target, the initial velocity as an arrow, and the timestep highlighted
 * from the table. It draws what the store holds; it computes no physics.
 *
 * Axes keep equal scale (`scaleanchor`) so arcs look like arcs. The view (axis ranges) is chosen here
 * with hysteresis: it grows when the content leaves it, shrinks only when the content becomes small in
 * it, and is frozen while a target is dragged, so the point under the pointer stays under the pointer.
 * Non-finite numbers never reach Plotly (the store keeps the last finite arc; `finiteOr` guards the rest).
 */
import Plotly from 'plotly.js-dist-min';
import type { Config, Data, Layout } from 'plotly.js-dist-min';
import type { AppStore } from '../store.ts';
import {
  GHOST_COUNT,
  MAX_ARC_MARKERS,
  MAX_ARC_POINTS,
  MIN_VIEW_EXTENT,
  VIEW_PADDING,
  VIEW_SHRINK_BELOW,
} from '../settings.ts';
import { COLORS, FONT, GHOST_OPACITY } from '../theme.ts';
import { formatNumber } from '../format.ts';

interface View {
  x0: number;
  x1: number;
  y0: number;
  y1: number;
}

/** Trace indices, fixed so Plotly.react only diffs data. */
export const TRACE = {
  ghost0: 0,
  residual: GHOST_COUNT,
  arc: GHOST_COUNT + 1,
  start: GHOST_COUNT + 2,
  target: GHOST_COUNT + 3,
  highlight: GHOST_COUNT + 4,
} as const;

const finiteOr = (v: number, fallback: number): number => (Number.isFinite(v) ? v : fallback);

/** Every `stride`-th step of a trajectory (and always the last), as x and y arrays. */
function arcPoints(traj: Float64Array, maxPoints: number): { x: number[]; y: number[]; step: number[] } {
  const n1 = traj.length / 4;
  const stride = Math.max(1, Math.ceil(n1 / maxPoints));
  const x: number[] = [];
  const y: number[] = [];
  const step: number[] = [];
  for (let i = 0; i < n1; i += stride) {
    x.push(traj[4 * i]!);
    y.push(traj[4 * i + 1]!);
    step.push(i);
  }
  if ((n1 - 1) % stride !== 0) {
    x.push(traj[4 * (n1 - 1)]!);
    y.push(traj[4 * (n1 - 1) + 1]!);
    step.push(n1 - 1);
  }
  return { x, y, step };
}

export class MainChart {
  readonly el: HTMLElement;
  private readonly store: AppStore;
  private view: View | null = null;
  private drawing: Promise<unknown> | null = null;
  private readonly config: Partial<Config> = {
    responsive: true,
    displaylogo: false,
    scrollZoom: false,
    modeBarButtonsToRemove: ['select2d', 'lasso2d'],
    toImageButtonOptions: { filename: 'spacetime-control-arc', scale: 2 },
  };

  constructor(el: HTMLElement, store: AppStore) {
    this.el = el;
    this.store = store;
  }

  /** Whether a draw is still in progress (the render loop then keeps its frames for the next one). */
  get busy(): boolean {
    return this.drawing !== null;
  }

  draw(): Promise<unknown> {
    const { data, layout } = this.figure();
    const p = Plotly.react(this.el, data, layout, this.config).finally(() => {
      if (this.drawing === p) this.drawing = null;
    });
    this.drawing = p;
    return p;
  }

  /** Forget the view so the next draw fits the content afresh (a new scenario, a reset). */
  refit(): void {
    this.view = null;
  }

  private contentBox(): View {
    const s = this.store.scenario;
    const xs: number[] = [s.start.position[0]];
    const ys: number[] = [s.start.position[1]];
    for (const k of s.keyframes) {
      xs.push(k.position[0]);
      ys.push(k.position[1]);
    }
    const traj = this.store.frame?.trajectory;
    if (traj) {
      for (let i = 0; i < traj.length; i += 4) {
        if (Number.isFinite(traj[i]!) && Number.isFinite(traj[i + 1]!)) {
          xs.push(traj[i]!);
          ys.push(traj[i + 1]!);
        }
      }
    }
    return { x0: Math.min(...xs), x1: Math.max(...xs), y0: Math.min(...ys), y1: Math.max(...ys) };
  }

  private chooseView(): View {
    const c = this.contentBox();
    if (this.view && this.store.draggingKeyframe !== null) return this.view;
    const w = Math.max(c.x1 - c.x0, MIN_VIEW_EXTENT);
    const h = Math.max(c.y1 - c.y0, MIN_VIEW_EXTENT);
    const v = this.view;
    if (v) {
      const inside = c.x0 >= v.x0 && c.x1 <= v.x1 && c.y0 >= v.y0 && c.y1 <= v.y1;
      const big = Math.max(w / (v.x1 - v.x0), h / (v.y1 - v.y0)) >= VIEW_SHRINK_BELOW;
      if (inside && big) return v;
    }
    const cx = (c.x0 + c.x1) / 2;
    const cy = (c.y0 + c.y1) / 2;
    const hw = (w * (1 + 2 * VIEW_PADDING)) / 2;
    const hh = (h * (1 + 2 * VIEW_PADDING)) / 2;
    this.view = { x0: cx - hw, x1: cx + hw, y0: cy - hh, y1: cy + hh };
    return this.view;
  }

  private figure(): { data: Data[]; layout: Partial<Layout> } {
    const { store } = this;
    const s = store.scenario;
    const frame = store.frame;
    const data: Data[] = [];

    // Ghosts, oldest first, fading out.
    const ghosts = store.ghosts;
    for (let g = 0; g < GHOST_COUNT; g++) {
      const traj = ghosts[ghosts.length - GHOST_COUNT + g];
      const pts = traj ? arcPoints(traj, MAX_ARC_POINTS) : { x: [], y: [] };
      data.push({
        type: 'scatter',
        mode: 'lines',
        name: `ghost ${GHOST_COUNT - g}`,
        x: pts.x,
        y: pts.y,
        line: { color: COLORS.ghost, width: 2 },
        opacity: (GHOST_OPACITY * (g + 1)) / GHOST_COUNT,
        hoverinfo: 'skip',
        showlegend: false,
      });
    }

    // Residuals: from the arc's point at step k to keyframe k's target.
    const rx: (number | null)[] = [];
    const ry: (number | null)[] = [];
    const traj = frame?.trajectory ?? null;
    if (traj) {
      const n1 = traj.length / 4;
      for (const k of s.keyframes) {
        if (k.step >= n1) continue;
        rx.push(traj[4 * k.step]!, k.position[0], null);
        ry.push(traj[4 * k.step + 1]!, k.position[1], null);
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
    const pts = traj ? arcPoints(traj, MAX_ARC_POINTS) : { x: [], y: [], step: [] };
    const markers = pts.x.length <= MAX_ARC_MARKERS + 1;
    data.push({
      type: 'scatter',
      mode: markers ? 'lines+markers' : 'lines',
      name: 'arc',
      x: pts.x,
      y: pts.y,
      customdata: pts.step,
      line: { color: COLORS.arc, width: 3 },
      marker: { color: COLORS.arc, size: 8 },
      hovertemplate: 'step %{customdata}<br>x = %{x:.4g} m<br>y = %{y:.4g} m<extra></extra>',
      showlegend: false,
    });

    data.push({
      type: 'scatter',
      mode: 'text+markers',
      name: 'start',
      x: [s.start.position[0]],
      y: [s.start.position[1]],
      text: ['start'],
      textposition: 'bottom center',
      textfont: { color: COLORS.start, size: FONT.size },
      marker: { symbol: 'square', size: 12, color: COLORS.start },
      hovertemplate: 'start (step 0)<br>x = %{x:.4g} m<br>y = %{y:.4g} m<extra></extra>',
      showlegend: false,
    });

    data.push({
      type: 'scatter',
      mode: 'text+markers',
      name: 'target',
      x: s.keyframes.map((k) => k.position[0]),
      y: s.keyframes.map((k) => k.position[1]),
      text: s.keyframes.map((k) => `k = ${k.step}`),
      textposition: 'top right',
      textfont: { color: COLORS.target, size: FONT.size + 2 },
      marker: {
        symbol: 'circle-x-open',
        size: 20,
        color: COLORS.target,
        line: { width: 3, color: COLORS.target },
      },
      hovertemplate: 'target at step %{text}<br>x = %{x:.4g} m<br>y = %{y:.4g} m<extra></extra>',
      showlegend: false,
    });

    const hs = store.highlightStep;
    const hx: number[] = [];
    const hy: number[] = [];
    if (traj && hs !== null && hs >= 0 && 4 * hs + 1 < traj.length) {
      hx.push(traj[4 * hs]!);
      hy.push(traj[4 * hs + 1]!);
    }
    data.push({
      type: 'scatter',
      mode: 'text+markers',
      name: 'highlight',
      x: hx,
      y: hy,
      text: hs !== null ? [`step ${hs}`] : [],
      textposition: 'bottom right',
      textfont: { color: '#8a5a00', size: FONT.size },
      marker: { symbol: 'circle-open', size: 22, color: COLORS.highlight, line: { width: 4 } },
      hoverinfo: 'skip',
      showlegend: false,
    });

    const v = this.chooseView();
    return { data, layout: this.layout(v) };
  }

  private layout(v: View): Partial<Layout> {
    const s = this.store.scenario;
    const frame = this.store.frame;
    // Initial velocity: from the controls when it is free, else the scenario's fixed start velocity.
    let vx = s.start.velocity[0];
    let vy = s.start.velocity[1];
    if (frame && s.controls !== 'forces' && frame.controls.length >= 2) {
      vx = finiteOr(frame.controls[0]!, vx);
      vy = finiteOr(frame.controls[1]!, vy);
    }
    const speed = Math.hypot(vx, vy);
    // Drawn as a fixed fraction of the view (its direction is what matters; its size is in the label).
    const len = 0.16 * Math.hypot(v.x1 - v.x0, v.y1 - v.y0);
    const sx = s.start.position[0];
    const sy = s.start.position[1];
    const hx = speed > 0 ? sx + (vx / speed) * len : sx;
    const hy = speed > 0 ? sy + (vy / speed) * len : sy;
    const annotations: Layout['annotations'] =
      speed > 0
        ? [
            {
              x: hx,
              y: hy,
              ax: sx,
              ay: sy,
              xref: 'x',
              yref: 'y',
              axref: 'x',
              ayref: 'y',
              showarrow: true,
              arrowhead: 2,
              arrowsize: 1.2,
              arrowwidth: 3,
              arrowcolor: COLORS.velocity,
              text: '',
            },
            {
              x: hx,
              y: hy,
              xref: 'x',
              yref: 'y',
              showarrow: false,
              // Beside the arrow, on the side away from where the arc goes.
              xanchor: vx >= 0 ? 'right' : 'left',
              yanchor: 'bottom',
              text: `v₀ = (${formatNumber(vx, 4)}, ${formatNumber(vy, 4)}) m/s`,
              font: { color: COLORS.velocity, size: FONT.size },
            },
          ]
        : [];
    return {
      uirevision: 'main',
      dragmode: false,
      hovermode: 'closest',
      showlegend: false,
      autosize: true,
      margin: { l: 56, r: 16, t: 16, b: 48 },
      paper_bgcolor: COLORS.paper,
      plot_bgcolor: COLORS.paper,
      font: { family: FONT.family, size: FONT.size, color: COLORS.text },
      xaxis: {
        title: { text: 'x (m)' },
        range: [v.x0, v.x1],
        autorange: false,
        gridcolor: COLORS.grid,
        zerolinecolor: '#adb5bd',
        zerolinewidth: 2,
        constrain: 'range',
      },
      yaxis: {
        title: { text: 'y (m)' },
        range: [v.y0, v.y1],
        autorange: false,
        scaleanchor: 'x',
        scaleratio: 1,
        gridcolor: COLORS.grid,
        zerolinecolor: '#adb5bd',
        zerolinewidth: 2,
        constrain: 'range',
      },
      annotations,
    };
  }
}
