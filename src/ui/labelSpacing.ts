/**
 * Which of the chart's text labels to draw so that none sits on another: the timestep numbers along an
 * arc (views/lessonTraces.ts) pile up where a body barely moves (the rope's hang preset holds its
 * middle particle still from step 50 to 200, so "50" … "200" land on one spot). Greedy in the given
 * order (the numbers in step order): a label is kept unless its box would overlap the box of a label
 * already kept. Pure, no DOM: the boxes are estimated from the text and the font size, and placed with
 * the axis mapping the chart already has (its view ranges and plot size), the same linear map as
 * plotlyInPlace.ts:
 *
 *   px = (x - x0) / (x1 - x0) · width,   py = (y1 - y) / (y1 - y0) · height   (plot-area pixels).
 *
 * Every label has the same anchor (Plotly's textposition 'top left': the text's bottom-right corner
 * at the point, shifted by the same offset for all), so its box is [px - w, px] × [py - h, py] and two
 * boxes overlap when
 *
 *   px_b - w_b < px_a + gap  and  px_a - w_a < px_b + gap  and  |py_a - py_b| < h + gap.
 *
 * Cost: O(L²) for L labels (at most lessonTraces' MAX_TIMESTEP_LABELS = 24), independent of N.
 */
import type { AxisMap } from './plotlyInPlace.ts';

/**
 * Average advance of one character in font-size units: digits in the chart's sans-serif fonts are
 * about 0.55 em wide; 0.6 leaves room for wider faces rather than let two labels touch.
 */
export const LABEL_CHAR_EM = 0.6;
/**
 * Height of a one-line label in font-size units: the text's line box, ascent plus descent, which is
 * what the eye sees as touching (DejaVu Sans 1.164 em, Arial and Helvetica about 1.15; an 18 px number
 * is drawn 21 px tall). 1 em let a number's top sit half a pixel inside a target's label above it on
 * the rope's hang.
 */
export const LABEL_HEIGHT_EM = 1.2;
/** Least clear space in px between two kept labels' boxes. */
export const LABEL_GAP_PX = 2;

/** A box on the plot area in px (y down), e.g. a target's label the numbers must keep clear of. */
export interface PixelBox {
  l: number;
  r: number;
  t: number;
  b: number;
}

/** Where labels are spaced: the chart's axis mapping, and the boxes already taken (other labels). */
export interface LabelSpace {
  plot: AxisMap;
  obstacles: readonly PixelBox[];
}

/**
 * Indices (ascending) of the labels to keep, at most `texts.length`; a label whose point is not finite
 * is dropped, and so is one whose box would overlap one of the `obstacles` (labels placed before these,
 * such as the targets'). With an unusable mapping (a zero range or size) every finite label is kept:
 * the chart has not been laid out yet, and the next draw decides.
 */
export function spacedLabels(
  xs: readonly number[],
  ys: readonly number[],
  texts: readonly string[],
  m: AxisMap,
  fontPx: number,
  obstacles: readonly PixelBox[] = [],
): number[] {
  const n = Math.min(xs.length, ys.length, texts.length);
  const kept: number[] = [];
  const sx = m.width / (m.x1 - m.x0);
  const sy = m.height / (m.y1 - m.y0);
  const usable = m.width > 0 && m.height > 0 && Number.isFinite(sx) && Number.isFinite(sy);
  // The kept labels' anchor points and widths in px (at most n of each, n <= 24 here).
  const keptX: number[] = [];
  const keptY: number[] = [];
  const keptW: number[] = [];
  const h = LABEL_HEIGHT_EM * fontPx;
  for (let i = 0; i < n; i++) {
    const x = xs[i]!;
    const y = ys[i]!;
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    if (!usable) {
      kept.push(i);
      continue;
    }
    const px = (x - m.x0) * sx;
    const py = (m.y1 - y) * sy;
    const w = texts[i]!.length * LABEL_CHAR_EM * fontPx;
    let free = true;
    for (const o of obstacles)
      if (
        o.l < px + LABEL_GAP_PX &&
        px - w < o.r + LABEL_GAP_PX &&
        o.t < py + LABEL_GAP_PX &&
        py - h < o.b + LABEL_GAP_PX
      ) {
        free = false;
        break;
      }
    for (let j = 0; free && j < keptX.length; j++) {
      const qx = keptX[j]!;
      if (
        qx - keptW[j]! < px + LABEL_GAP_PX &&
        px - w < qx + LABEL_GAP_PX &&
        Math.abs(py - keptY[j]!) < h + LABEL_GAP_PX
      ) {
        free = false;
        break;
      }
    }
    if (!free) continue;
    kept.push(i);
    keptX.push(px);
    keptY.push(py);
    keptW.push(w);
  }
  return kept;
}

/**
 * The axis mapping a figure about to be drawn will have: its view's ranges on the plot area's size
 * (the caller's: Plotly's drawn one, or an estimate before the first draw). With equal scales on both
 * axes ("true proportions", Plotly's scaleanchor with constrain 'range') Plotly widens one range so
 * both axes have the larger of the two metres per pixel: the ranges here are widened the same way
 * about their centres.
 */
export function labelAxisMap(
  view: { x0: number; x1: number; y0: number; y1: number },
  plotSize: { width: number; height: number },
  equalScales: boolean,
): AxisMap {
  const { width, height } = plotSize;
  let { x0, x1, y0, y1 } = view;
  if (equalScales && width > 0 && height > 0) {
    const perPx = Math.max((x1 - x0) / width, (y1 - y0) / height);
    const cx = (x0 + x1) / 2;
    const cy = (y0 + y1) / 2;
    x0 = cx - (perPx * width) / 2;
    x1 = cx + (perPx * width) / 2;
    y0 = cy - (perPx * height) / 2;
    y1 = cy + (perPx * height) / 2;
  }
  return { x0, x1, y0, y1, width, height };
}

/**
 * The boxes in plot px of labels drawn beside markers (the targets' "k = 9"), for `spacedLabels`'s
 * obstacles. Plotly puts such a label off its marker by r / 0.8 + 1 px on each axis it is shifted
 * along (r the marker's radius in px: plotly.js Drawing.textPointPosition), to the side its
 * textposition names ('top right': right of and above the marker). Non-finite points give no box.
 */
export function markerLabelBoxes(
  xs: readonly number[],
  ys: readonly number[],
  texts: readonly string[],
  positions: readonly string[],
  m: AxisMap,
  fontPx: number,
  markerSizePx: number,
): PixelBox[] {
  const sx = m.width / (m.x1 - m.x0);
  const sy = m.height / (m.y1 - m.y0);
  if (!(m.width > 0 && m.height > 0 && Number.isFinite(sx) && Number.isFinite(sy))) return [];
  const off = markerSizePx / 2 / 0.8 + 1;
  const h = LABEL_HEIGHT_EM * fontPx;
  const boxes: PixelBox[] = [];
  const n = Math.min(xs.length, ys.length, texts.length, positions.length);
  for (let i = 0; i < n; i++) {
    const x = xs[i]!;
    const y = ys[i]!;
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    const px = (x - m.x0) * sx;
    const py = (m.y1 - y) * sy;
    const w = texts[i]!.length * LABEL_CHAR_EM * fontPx;
    boxes.push(besidePoint(px, py, w, h, positions[i]!, off));
  }
  return boxes;
}

/** Where a label's box sits beside its point at (px, py) in plot px (y down), as Plotly places it: `off` px off the point along each axis its textposition names. */
function besidePoint(px: number, py: number, w: number, h: number, pos: string, off: number): PixelBox {
  const l = pos.includes('right') ? px + off : pos.includes('left') ? px - off - w : px - w / 2;
  const t = pos.includes('top') ? py - off - h : pos.includes('bottom') ? py + off : py - h / 2;
  return { l, r: l + w, t, b: t + h };
}

const overlaps = (a: PixelBox, b: PixelBox): boolean =>
  a.l < b.r + LABEL_GAP_PX &&
  b.l < a.r + LABEL_GAP_PX &&
  a.t < b.b + LABEL_GAP_PX &&
  b.t < a.b + LABEL_GAP_PX;

/** Plotly's offset in px of a text label from its point when the trace draws no marker of its own (the default marker size, 6 px: r / 0.8 + 1). */
export const TEXT_ONLY_OFFSET_PX = 3 / 0.8 + 1;

/**
 * Direct labels at the ends of arcs (the ghost arcs' "it. 3", the Trajectories figure's iterations):
 * for each arc in the given order (a label placed first keeps its place), the index of the point its
 * label is written at, or -1 when it has no free place (left out rather than written over another).
 * The label sits centred above its point ('top center', TEXT_ONLY_OFFSET_PX off); its place is the
 * arc's last finite point when the label's box there overlaps no obstacle, no label placed before
 * and stays inside the plot area, else the first such point walking back along the arc over at most
 * `backFraction` of its points (where arcs converge their ends meet; a bit earlier they are apart).
 * With an unusable mapping (a zero range or size, the chart not laid out yet) every label goes to its
 * arc's end. Also returns the placed labels' boxes (obstacles for labels placed after these).
 */
export function arcEndLabels(
  arcs: readonly { x: readonly (number | null)[]; y: readonly (number | null)[] }[],
  texts: readonly string[],
  m: AxisMap,
  fontPx: number,
  obstacles: readonly PixelBox[] = [],
  backFraction = 0.3,
): { index: number[]; boxes: PixelBox[] } {
  const sx = m.width / (m.x1 - m.x0);
  const sy = m.height / (m.y1 - m.y0);
  const usable = m.width > 0 && m.height > 0 && Number.isFinite(sx) && Number.isFinite(sy);
  const h = LABEL_HEIGHT_EM * fontPx;
  const index: number[] = [];
  const boxes: PixelBox[] = [];
  const finiteAt = (a: (typeof arcs)[number], i: number): boolean =>
    Number.isFinite(a.x[i] ?? NaN) && Number.isFinite(a.y[i] ?? NaN);
  for (let k = 0; k < arcs.length; k++) {
    const a = arcs[k]!;
    const n = Math.min(a.x.length, a.y.length);
    let last = n - 1;
    while (last >= 0 && !finiteAt(a, last)) last--;
    if (last < 0 || k >= texts.length) {
      index.push(-1);
      continue;
    }
    if (!usable) {
      index.push(last);
      continue;
    }
    const w = texts[k]!.length * LABEL_CHAR_EM * fontPx;
    const first = Math.max(0, last - Math.floor(backFraction * n));
    let chosen = -1;
    let box: PixelBox | null = null;
    for (let i = last; i >= first && chosen < 0; i--) {
      if (!finiteAt(a, i)) continue;
      const b = besidePoint(
        (a.x[i]! - m.x0) * sx,
        (m.y1 - a.y[i]!) * sy,
        w,
        h,
        'top center',
        TEXT_ONLY_OFFSET_PX,
      );
      if (b.l < 0 || b.r > m.width || b.t < 0 || b.b > m.height) continue;
      if (obstacles.some((o) => overlaps(o, b)) || boxes.some((o) => overlaps(o, b))) continue;
      chosen = i;
      box = b;
    }
    index.push(chosen);
    if (box) boxes.push(box);
  }
  return { index, boxes };
}

/** The boxes in plot px of round markers `sizePx` across at the points (the targets' rings), for `spacedLabels`'s obstacles. */
export function markerBoxes(
  xs: readonly number[],
  ys: readonly number[],
  m: AxisMap,
  sizePx: number,
): PixelBox[] {
  return markerLabelBoxes(
    xs,
    ys,
    xs.map(() => ''),
    xs.map(() => 'middle center'),
    m,
    0,
    0,
  ).map((b) => ({
    l: b.l - sizePx / 2,
    r: b.r + sizePx / 2,
    t: b.t - sizePx / 2,
    b: b.b + sizePx / 2,
  }));
}
