/**
 * The main chart's traces for a system with surroundings or many bodies, in a chunk of its own (the
 * lecture's point mass never needs it; sceneLoader.ts brings it before such a figure is drawn): a
 * scene's solids (a floor, walls, a block) as filled regions with their edges, each surface to land
 * on thicker, each named place (a cup) outlined with its name, each contact of the shown trajectory as a marker (trace `bounces`, hover: which
 * surface, at which step and fraction of it), and a rope's chains (chainTraces.ts). Pure: it reads the
 * system's scene and the frame's contacts (computed by the worker, protocol `Frame.contacts`) and
 * returns Plotly traces; it computes no physics and names no parameter.
 */
import type { Data } from 'plotly.js-dist-min';
import type { Contact, Scene } from '../../core/system.ts';
import type { Box } from '../view.ts';
import { SURFACE_COLORS } from '../theme.ts';

export { addChainTraces } from './chainTraces.ts';

/**
 * The surfaces' traces, drawn beneath the arc: `surfaces` (the solid regions), `surface edges` and
 * `ledge` (its top, thicker). The regions reach well past the view (its size again on each side), so
 * refitting never shows their ends. None when the parameters declare no surface.
 */
export function surfaceTraces(scene: Scene, view: Box, edgeWidth: number): Data[] {
  if (scene.solids.length === 0 && scene.segments.length === 0 && !scene.places?.length) return [];
  const w = Math.max(view.x1 - view.x0, 1e-9),
    h = Math.max(view.y1 - view.y0, 1e-9);
  // ±Infinity (a surface through the whole scene) ends a view's size past each side.
  const left = view.x0 - w,
    right = view.x1 + w,
    bottom = view.y0 - h,
    top = view.y1 + h;
  const X = (x: number): number => (x === -Infinity ? left : x === Infinity ? right : x);
  const Y = (y: number): number => (y === -Infinity ? bottom : y === Infinity ? top : y);
  const fx: (number | null)[] = [],
    fy: (number | null)[] = [];
  const ex: (number | null)[] = [],
    ey: (number | null)[] = [];
  for (const solid of scene.solids) {
    if (fx.length > 0) {
      fx.push(null);
      fy.push(null);
    }
    fx.push(...solid.x.map(X));
    fy.push(...solid.y.map(Y));
  }
  for (const e of scene.segments) {
    if (e.style !== 'edge') continue;
    ex.push(X(e.x0), X(e.x1), null);
    ey.push(Y(e.y0), Y(e.y1), null);
  }
  const traces: Data[] = [
    {
      type: 'scatter',
      mode: 'lines',
      name: 'surfaces',
      // The saved figure's legend words for the solids (MainChart.savedFigure).
      meta: scene.legend ?? 'surfaces',
      x: fx,
      y: fy,
      fill: 'toself',
      fillcolor: SURFACE_COLORS.fill,
      line: { width: 0, color: SURFACE_COLORS.fill },
      hoverinfo: 'skip',
      showlegend: false,
    },
    {
      type: 'scatter',
      mode: 'lines',
      name: 'surface edges',
      x: ex,
      y: ey,
      line: { color: SURFACE_COLORS.edge, width: edgeWidth },
      hoverinfo: 'skip',
      showlegend: false,
    },
  ];
  // A surface to land on (a ledge's top): thicker, on its own, with its hover text.
  for (const t of scene.segments) {
    if (t.style !== 'top') continue;
    traces.push({
      type: 'scatter',
      mode: 'lines',
      name: t.name ?? 'surface top',
      x: [X(t.x0), X(t.x1)],
      y: [Y(t.y0), Y(t.y1)],
      line: { color: SURFACE_COLORS.edge, width: 2 * edgeWidth },
      hovertemplate: `${t.label ?? t.name ?? 'surface'}<extra></extra>`,
      showlegend: false,
    });
  }
  // A named place (a cup): its outline in the bounce points' teal, thicker than the edges, and its
  // name beside it in the chart's type (the layout's font: 18 px on a projector).
  for (const p of scene.places ?? []) {
    traces.push({
      type: 'scatter',
      mode: 'lines',
      name: p.name,
      x: p.x.map(X),
      y: p.y.map(Y),
      line: { color: SURFACE_COLORS.bounce, width: 2 * edgeWidth },
      hovertemplate: `${p.label}<extra></extra>`,
      showlegend: false,
    });
    traces.push({
      type: 'scatter',
      mode: 'text',
      name: `${p.name} label`,
      x: [X(p.at[0])],
      y: [Y(p.at[1])],
      text: [p.name],
      textposition: p.textPosition,
      textfont: { color: SURFACE_COLORS.bounce },
      hovertemplate: `${p.label}<extra></extra>`,
      cliponaxis: false,
      showlegend: false,
    });
  }
  return traces;
}

/** The `bounces` trace: a marker at each contact of the shown trajectory (drawn above the arc). */
export function bounceTrace(contacts: readonly Contact[], marker: number): Data {
  return {
    type: 'scatter',
    mode: 'markers',
    name: 'bounces',
    x: contacts.map((c) => c.x),
    y: contacts.map((c) => c.y),
    customdata: contacts.map((c) => [c.surface, c.step, Math.round(c.fraction * 100)]),
    marker: {
      symbol: 'diamond',
      size: marker,
      color: SURFACE_COLORS.bounce,
      line: { width: 1, color: '#ffffff' },
    },
    hovertemplate:
      'bounce on the %{customdata[0]}<br>in step %{customdata[1]} (at %{customdata[2]} % of it)<br>x = %{x:.4g} m, y = %{y:.4g} m<extra></extra>',
    showlegend: false,
  };
}
