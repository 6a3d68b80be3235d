/**
 * Moving drawn scatter traces in place, without a Plotly call. A Plotly data update (restyle, react,
 * extendTraces) re-runs the whole figure: defaults, calc, axes, every trace, longer for the main
 * chart than a 60 Hz display frame (docs/performance.md). While the axes stay put (the view is frozen
 * during a drag, and has hysteresis otherwise), a new iterate only moves points that are already
 * drawn, so this module rewrites their SVG directly: each line path's `d`, each marker's
 * `translate(px, py)`, each text label's x and y, from the axis mapping
 *
 *   px = (x - x0) / (x1 - x0) · width,   py = (y1 - y) / (y1 - y0) · height   (plot-area pixels),
 *
 * the same linear map Plotly's own `c2p` applies for linear axes. It writes the new values into the
 * graph div's `data` too (what tests and the saved figure read), and the caller makes a real Plotly
 * call when Plotly's own copy is needed again (plotlySync.ts: its hover, zoom and pan, its redraw at
 * a resize), with `datarevision` bumped so Plotly.react sees the arrays changed.
 *
 * It refuses (returns false, having changed nothing) whenever the drawn structure does not match:
 * a trace with markers or labels whose point count or gap pattern changed since Plotly drew it, a
 * lines-only trace that had no line when Plotly drew it, an attribute other than
 * positions, hover texts and plain label texts changed, a marker whose shape depends on position (angleref), or any
 * element not found as expected. Plotly's DOM for a scatter trace (checked with plotly.js 4.1):
 * `.scatterlayer > g.trace` (its d3 datum's `[0].trace.index` is the trace index) holding
 * `g.lines > path.js-line` (one per gap-free segment), `g.points > path.point` (one per point with
 * both coordinates) and `g.text > g.textpoint > text` (one per point, with x, y attributes).
 */
import type { TraceLike } from './figureDiff.ts';

/** The axis mapping of the plot area (data ranges and size in px). */
export interface AxisMap {
  x0: number;
  x1: number;
  y0: number;
  y1: number;
  width: number;
  height: number;
}

/** Attributes a move in place can take: positions, and texts seen only on hover (`text` is one
 * unless the mode draws it as labels). */
const MOVABLE = new Set(['x', 'y', 'customdata', 'hovertemplate', 'hovertext', 'text']);

type Coords = readonly (number | null)[];

const asCoords = (v: unknown): Coords | null => (Array.isArray(v) ? (v as Coords) : null);

/** Whether two coordinate arrays have the same length and the same gaps (null or non-finite). */
function sameShape(a: Coords, b: Coords): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (isPoint(a[i]) !== isPoint(b[i])) return false;
  return true;
}

/** Whether two `text` values are the same labels (one string, or equal arrays of them). */
function sameTexts(a: unknown, b: unknown): boolean {
  if (a === b) return true;
  if (!Array.isArray(a) || !Array.isArray(b) || a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

/** A label Plotly writes as one text node: a string without markup (tags, line breaks, TeX). */
const plainLabel = (v: unknown): boolean => typeof v === 'string' && !/[<>\n$&]/.test(v);

const isPoint = (v: number | null | undefined): v is number => typeof v === 'number' && Number.isFinite(v);

/** A pixel coordinate as SVG text (two decimals, as Plotly writes them). */
const px2 = (v: number): string => String(Math.round(v * 100) / 100);

/** The `d` of a polyline through the points, a new subpath after each gap. */
export function polylinePath(xs: Coords, ys: Coords, m: AxisMap): string {
  const sx = m.width / (m.x1 - m.x0);
  const sy = m.height / (m.y1 - m.y0);
  let d = '';
  let pen = false;
  for (let i = 0; i < xs.length; i++) {
    const x = xs[i];
    const y = ys[i];
    if (!isPoint(x) || !isPoint(y)) {
      pen = false;
      continue;
    }
    d += `${pen ? 'L' : 'M'}${px2((x - m.x0) * sx)},${px2((m.y1 - y) * sy)}`;
    pen = true;
  }
  return d;
}

/** The drawn `g.trace` groups of a graph div by trace index. */
function traceGroups(gd: HTMLElement): Map<number, Element> {
  const groups = new Map<number, Element>();
  for (const g of gd.querySelectorAll('.scatterlayer > g.trace')) {
    const datum = (g as Element & { __data__?: { trace?: { index?: number } }[] }).__data__;
    const index = datum?.[0]?.trace?.index;
    if (typeof index === 'number') groups.set(index, g);
  }
  return groups;
}

/**
 * Moves traces `indices` of the graph div to `next`, where `changed` names the attributes that differ
 * from what is on screen and `drawn` is what Plotly itself last drew (its DOM structure). All or
 * nothing: false leaves the SVG as it was. The graph div's `data` takes `next`'s values on success.
 */
export function moveTracesInPlace(
  gd: HTMLElement,
  indices: readonly number[],
  changed: readonly string[],
  next: readonly TraceLike[],
  drawn: readonly TraceLike[],
  m: AxisMap,
): boolean {
  if (!(m.width > 0 && m.height > 0 && m.x1 !== m.x0 && m.y1 !== m.y0)) return false;
  if (!changed.every((k) => MOVABLE.has(k))) return false;
  const groups = traceGroups(gd);
  const writes: (() => void)[] = [];
  const sx = m.width / (m.x1 - m.x0);
  const sy = m.height / (m.y1 - m.y0);
  for (const i of indices) {
    const b = next[i];
    const p = drawn[i];
    const g = groups.get(i);
    if (!b || !p || !g) return false;
    const bx = asCoords(b.x);
    const by = asCoords(b.y);
    const px = asCoords(p.x);
    const py = asCoords(p.y);
    if (!bx || !by || !px || !py || bx.length !== by.length) return false;
    const mode = typeof b.mode === 'string' ? b.mode : 'lines+markers';
    // Markers and labels are one element per point: their count and gaps must be as Plotly drew them.
    // A line is one path `d` of any length, so a lines-only trace may change its point count (a
    // decimated arc at N = 100,000, force arrows coming and going).
    const perPoint = mode.includes('markers') || mode.includes('text');
    // New label texts on this trace (compared per trace: `changed` is the union over all moved
    // traces) are written in place when every label is plain text, as Plotly wrote it: one text node
    // per label, no tspans (a thinned trajectory at N = 100,000 labels its nearest held step, which
    // can change from frame to frame; refusing sent each such frame to a full Plotly restyle).
    const relabel = mode.includes('text') && changed.includes('text') && !sameTexts(b.text, p.text);
    if (relabel && !(Array.isArray(b.text) && b.text.every(plainLabel))) return false;
    const labels = relabel ? (b.text as readonly string[]) : null;
    if (perPoint && (!sameShape(bx, px) || !sameShape(by, py) || !sameShape(bx, by))) return false;
    const marker = b.marker as { angleref?: unknown } | undefined;
    if (marker?.angleref !== undefined && marker.angleref !== 'up') return false;
    const lines = g.querySelectorAll(':scope > g.lines > path.js-line');
    const points = g.querySelectorAll(':scope > g.points > path.point');
    const texts = g.querySelectorAll(':scope > g.text > g.textpoint > text');
    let count = 0;
    for (let j = 0; j < bx.length; j++) if (isPoint(bx[j]) && isPoint(by[j])) count++;
    const wantLines = mode.includes('lines') && count >= 2;
    if (wantLines && lines.length === 0) return false;
    if (mode.includes('lines') && !wantLines && lines.length > 0)
      writes.push(() => lines.forEach((l) => l.setAttribute('d', 'M0,0')));
    if (mode.includes('markers') && points.length !== count) return false;
    if (mode.includes('text') && texts.length !== count) return false;
    if (labels) for (const t of texts) if (t.childElementCount > 0) return false; // tspans: not plain
    if (wantLines) {
      const d = polylinePath(bx, by, m);
      writes.push(() => {
        lines.forEach((l, n) => l.setAttribute('d', n === 0 ? d : 'M0,0'));
      });
    }
    if (mode.includes('markers') || mode.includes('text')) {
      writes.push(() => {
        let n = 0;
        for (let j = 0; j < bx.length; j++) {
          const x = bx[j];
          const y = by[j];
          if (!isPoint(x) || !isPoint(y)) continue;
          const cx = (x - m.x0) * sx;
          const cy = (m.y1 - y) * sy;
          points[n]?.setAttribute('transform', `translate(${px2(cx)},${px2(cy)})`);
          const t = texts[n];
          if (t) {
            // The label keeps its offset from the point (its g.textpoint's translate).
            t.setAttribute('x', px2(cx));
            t.setAttribute('y', px2(cy));
            for (const span of t.querySelectorAll('tspan[x]')) span.setAttribute('x', px2(cx));
            const label = labels?.[j];
            if (label !== undefined && t.textContent !== label) {
              t.textContent = label;
              t.setAttribute('data-unformatted', label);
            }
          }
          n++;
        }
      });
    }
  }
  for (const w of writes) w();
  const gdData = (gd as HTMLElement & { data?: Record<string, unknown>[] }).data;
  if (gdData)
    for (const i of indices) {
      const t = gdData[i];
      const b = next[i]!;
      if (t) for (const k of changed) t[k] = b[k];
    }
  return true;
}

/**
 * Rewrites the line of lines-only trace `index` through the points, given in axis units (the log10 of
 * the values on a log axis), without a Plotly call; false, changing nothing, when Plotly drew no line
 * for that trace (fewer than two points at its last draw) or the trace is not found. The caller keeps
 * the graph div's `data` in step.
 */
export function redrawLineInPlace(
  gd: HTMLElement,
  index: number,
  xs: Coords,
  ys: Coords,
  m: AxisMap,
): boolean {
  if (!(m.width > 0 && m.height > 0 && m.x1 !== m.x0 && m.y1 !== m.y0)) return false;
  const g = traceGroups(gd).get(index);
  const lines = g?.querySelectorAll(':scope > g.lines > path.js-line');
  if (!lines || lines.length === 0) return false;
  const d = polylinePath(xs, ys, m);
  lines.forEach((l, n) => l.setAttribute('d', n === 0 ? d : 'M0,0'));
  return true;
}
