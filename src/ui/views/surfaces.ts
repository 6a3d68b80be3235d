/**
 * The surfaces of a system with contacts, drawn on the main chart: the floor, the walls and the
 * ledge (a block on the floor) as solid regions with edges, the ledge's top thicker, and each bounce of the shown trajectory as a marker
 * (trace `bounces`, hover: which surface, at which step and fraction of it). Also the bounce summary for
 * the readout. Pure: it reads the scenario's parameters and the frame's contacts (computed by the
 * worker, protocol `Frame.contacts`) and returns Plotly traces; it computes no physics.
 *
 * The geometry is read from the bouncing ball's parameter names (src/core/systems/bounce.ts:
 * floor, walls + leftWall/rightWall, ledge + ledgeHeight/ledgeLeft/ledgeWidth); a system without
 * those parameters gets no surfaces, and one without contacts no bounce markers.
 */
import type { Data } from 'plotly.js-dist-min';
import type { Contact, ParamValues } from '../../core/system.ts';
import type { ContactTotals } from '../../worker/protocol.ts';
import { contactCapNote } from '../../core/runNotes.ts';
import type { Box } from '../view.ts';
import { SURFACE_COLORS } from '../theme.ts';

/** The surfaces as drawable geometry (m): null where a surface is absent. */
export interface SurfaceGeometry {
  floor: number | null;
  leftWall: number | null;
  rightWall: number | null;
  ledge: { y: number; x0: number; x1: number } | null;
}

const num = (p: ParamValues, name: string): number | null => {
  const v = p[name];
  return typeof v === 'number' && Number.isFinite(v) ? v : null;
};

/** Which surfaces a parameter set declares (none for a system without them, e.g. the point mass). */
export function surfaceGeometry(params: ParamValues): SurfaceGeometry {
  const walls = params['walls'];
  const ledgeOn = params['ledge'] === 'on';
  const h = num(params, 'ledgeHeight'),
    x0 = num(params, 'ledgeLeft'),
    w = num(params, 'ledgeWidth');
  return {
    floor: num(params, 'floor'),
    leftWall: walls === 'left' || walls === 'both' ? num(params, 'leftWall') : null,
    rightWall: walls === 'right' || walls === 'both' ? num(params, 'rightWall') : null,
    ledge: ledgeOn && h !== null && x0 !== null && w !== null ? { y: h, x0, x1: x0 + w } : null,
  };
}

/** Points the view should show so the surfaces near the arc are on screen (the ledge, the floor). */
export function surfacePoints(g: SurfaceGeometry, nearX: number): [number, number][] {
  const pts: [number, number][] = [];
  if (g.floor !== null) pts.push([nearX, g.floor]);
  if (g.ledge) pts.push([g.ledge.x0, g.ledge.y], [g.ledge.x1, g.ledge.y]);
  return pts;
}

/** "2 (floor at step 14, ledge at step 31)", "none"; the readout's bounce line. */
export function bounceSummary(
  contacts: readonly Contact[],
  totals: ContactTotals | null = null,
  listed = 3,
): string {
  if (contacts.length === 0) return 'none';
  const count = totals?.count ?? contacts.length;
  const parts = contacts.slice(0, listed).map((c) => `${c.surface} at step ${c.step}`);
  const more = count > listed ? `, … ${(count - listed).toLocaleString('en-US')} more` : '';
  const drawn = totals ? `; ${contacts.length} of them marked` : '';
  const cap = contactCapNote(contacts, 3, totals?.capped);
  return `${count.toLocaleString('en-US')} (${parts.join(', ')}${more})${drawn}${cap === null ? '' : `; ${cap}`}`;
}

/**
 * The surfaces' traces, drawn beneath the arc: `surfaces` (the solid regions), `surface edges` and
 * `ledge` (its top, thicker). The regions reach well past the view (its size again on each side), so
 * refitting never shows their ends. None when the parameters declare no surface.
 */
export function surfaceTraces(g: SurfaceGeometry, view: Box, edgeWidth: number): Data[] {
  if (g.floor === null && g.leftWall === null && g.rightWall === null && g.ledge === null) return [];
  const w = Math.max(view.x1 - view.x0, 1e-9),
    h = Math.max(view.y1 - view.y0, 1e-9);
  const left = view.x0 - w,
    right = view.x1 + w,
    bottom = view.y0 - h,
    top = view.y1 + h;
  const fx: (number | null)[] = [],
    fy: (number | null)[] = [];
  const ex: (number | null)[] = [],
    ey: (number | null)[] = [];
  const region = (xs: number[], ys: number[]): void => {
    if (fx.length > 0) {
      fx.push(null);
      fy.push(null);
    }
    fx.push(...xs);
    fy.push(...ys);
  };
  const edge = (x0: number, y0: number, x1: number, y1: number): void => {
    ex.push(x0, x1, null);
    ey.push(y0, y1, null);
  };
  if (g.floor !== null) {
    region([left, right, right, left, left], [g.floor, g.floor, bottom, bottom, g.floor]);
    edge(left, g.floor, right, g.floor);
  }
  if (g.leftWall !== null) {
    const x = g.leftWall;
    region([x, x, left, left, x], [bottom, top, top, bottom, bottom]);
    edge(x, bottom, x, top);
  }
  if (g.rightWall !== null) {
    const x = g.rightWall;
    region([x, x, right, right, x], [bottom, top, top, bottom, bottom]);
    edge(x, bottom, x, top);
  }
  if (g.ledge) {
    // A block standing on the floor (or reaching below the view when there is none).
    const base = g.floor ?? bottom;
    region(
      [g.ledge.x0, g.ledge.x1, g.ledge.x1, g.ledge.x0, g.ledge.x0],
      [base, base, g.ledge.y, g.ledge.y, base],
    );
    edge(g.ledge.x0, base, g.ledge.x0, g.ledge.y);
    edge(g.ledge.x1, base, g.ledge.x1, g.ledge.y);
  }
  const traces: Data[] = [
    {
      type: 'scatter',
      mode: 'lines',
      name: 'surfaces',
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
  if (g.ledge) {
    traces.push({
      type: 'scatter',
      mode: 'lines',
      name: 'ledge',
      x: [g.ledge.x0, g.ledge.x1],
      y: [g.ledge.y, g.ledge.y],
      line: { color: SURFACE_COLORS.edge, width: 2 * edgeWidth },
      hovertemplate: `ledge top, y = ${g.ledge.y} m<extra></extra>`,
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
