/**
 * The main chart's view (its axis ranges in m), as pure functions so the rules are unit-tested:
 *
 *  - By default the view fits the content (the current arc, the ghost arcs near it, the start and
 *    every target) with a margin on each side, each axis scaled on its own, so the lecture's tall thin arc
 *    fills the plot instead of being a spike between empty margins. "True proportions" (equal scales)
 *    is the option; then Plotly widens one range to keep 1 m the same length on both axes.
 *  - Hysteresis: the view is kept while the content stays inside it and still fills a good share of
 *    it (VIEW_SHRINK_BELOW), so an oscillating optimizer does not make the axes jitter.
 *  - While a target is dragged the view is frozen (the point under the pointer stays under it), except
 *    that it grows to keep every target inside: a target can never be dragged off the chart.
 *  - Only drawable numbers count: a blown-up simulation (values up to the worker's ±Number.MAX_VALUE
 *    overflow sentinel, or NaN) is ignored, and a view that would not be finite falls back to the
 *    targets and the start, which are always valid coordinates.
 */
import type { StateLayout } from '../worker/protocol.ts';
import { bodyX, bodyY, stateCount } from './stateLayout.ts';

/** An axis-aligned box in data units (m): x0 ≤ x1 and y0 ≤ y1 once it holds a point. */
export interface Box {
  x0: number;
  x1: number;
  y0: number;
  y1: number;
}

/**
 * A coordinate worth drawing, in m: at most 1e12, a thousand times the largest coordinate a scenario
 * may hold (LIMITS.maxCoordinate). Beyond it a point is the blow-up of an unstable simulation.
 */
export const MAX_DRAWN_COORDINATE = 1e12;

export const drawable = (v: number): boolean => Math.abs(v) <= MAX_DRAWN_COORDINATE;

/** The empty box (x0 > x1): extending it with a point gives that point. */
export function emptyBox(): Box {
  return { x0: Infinity, x1: -Infinity, y0: Infinity, y1: -Infinity };
}

export function isEmpty(b: Box): boolean {
  return !(b.x0 <= b.x1 && b.y0 <= b.y1);
}

/** Extends `b` (in place) by the point (x, y) when both coordinates are drawable; returns b. */
export function addPoint(b: Box, x: number, y: number): Box {
  if (!drawable(x) || !drawable(y)) return b;
  if (x < b.x0) b.x0 = x;
  if (x > b.x1) b.x1 = x;
  if (y < b.y0) b.y0 = y;
  if (y > b.y1) b.y1 = y;
  return b;
}

/** Extends `b` (in place) by another box (ignored when empty); returns b. */
export function addBox(b: Box, other: Box): Box {
  if (isEmpty(other)) return b;
  addPoint(b, other.x0, other.y0);
  return addPoint(b, other.x1, other.y1);
}

/**
 * Extends `b` (in place) by a ghost arc's box unless that would stretch an axis of the view past
 * `maxGrowth` times its extent (at least `minExtent`): a far-off early iterate (god forces' iteration
 * 0 falling to y = −110 m beside a converged arc 10 m tall) would squash the arc the view is for, so
 * it is left to run off the chart. The growth is measured against `base` (the content without
 * ghosts), so several ghosts cannot stretch the view step by step. Returns b.
 */
export function addGhostBox(b: Box, ghost: Box, maxGrowth: number, minExtent: number, base: Box = b): Box {
  if (isEmpty(ghost) || isEmpty(base)) return b;
  const w = Math.max(base.x1 - base.x0, minExtent);
  const h = Math.max(base.y1 - base.y0, minExtent);
  const uw = Math.max(base.x1, ghost.x1) - Math.min(base.x0, ghost.x0);
  const uh = Math.max(base.y1, ghost.y1) - Math.min(base.y0, ghost.y0);
  return uw <= maxGrowth * w && uh <= maxGrowth * h ? addBox(b, ghost) : b;
}

const trajectoryBoxes = new WeakMap<ArrayLike<number>, Box>();

/**
 * Bounding box of a trajectory's drawable points (every body's positions, read through the layout),
 * remembered per array: a frame's trajectory is looked at every display frame, as the arc and then as
 * a ghost, and at N = 100,000 it has 100,001 points. Treat the result as read-only.
 */
export function trajectoryBox(traj: Float64Array, layout: StateLayout): Box {
  let b = trajectoryBoxes.get(traj);
  if (!b) {
    b = emptyBox();
    const n1 = stateCount(traj, layout);
    for (let body = 0; body < layout.bodies.length; body++)
      for (let i = 0; i < n1; i++) addPoint(b, bodyX(traj, layout, body, i), bodyY(traj, layout, body, i));
    trajectoryBoxes.set(traj, b);
  }
  return b;
}

export interface ViewOptions {
  /** Margin on each side as a fraction of the content's extent on that axis. */
  padding: number;
  /** Smallest extent of an axis in m (a scene of one point still gets a scale). */
  minExtent: number;
  /**
   * Smallest extent of one axis as a fraction of the other's when the scales are free, so a flat
   * arc (a throw along the ground) does not magnify its millimetre wiggles into a zigzag.
   */
  minAspect: number;
  /** The view is refitted when the content fills less than this fraction of it. */
  shrinkBelow: number;
  /** Equal scales on both axes ("true proportions"). */
  equal: boolean;
}

/** The content's box padded into a view (finite; each axis at least its minimum extent). */
export function fitView(content: Box, o: ViewOptions): Box {
  const c = isEmpty(content) ? { x0: 0, x1: 0, y0: 0, y1: 0 } : content;
  let w = Math.max(c.x1 - c.x0, o.minExtent);
  let h = Math.max(c.y1 - c.y0, o.minExtent);
  if (!o.equal) {
    w = Math.max(w, o.minAspect * h);
    h = Math.max(h, o.minAspect * w);
  }
  const cx = (c.x0 + c.x1) / 2;
  const cy = (c.y0 + c.y1) / 2;
  const hw = (w * (1 + 2 * o.padding)) / 2;
  const hh = (h * (1 + 2 * o.padding)) / 2;
  return { x0: cx - hw, x1: cx + hw, y0: cy - hh, y1: cy + hh };
}

/** Whether box `inner` lies inside `outer`, at least `margin` (a fraction of outer's extent) from its edges. */
export function contains(outer: Box, inner: Box, margin = 0): boolean {
  if (isEmpty(inner)) return true;
  const mx = margin * (outer.x1 - outer.x0);
  const my = margin * (outer.y1 - outer.y0);
  return (
    inner.x0 >= outer.x0 + mx &&
    inner.x1 <= outer.x1 - mx &&
    inner.y0 >= outer.y0 + my &&
    inner.y1 <= outer.y1 - my
  );
}

const finiteBox = (b: Box): boolean =>
  Number.isFinite(b.x0) &&
  Number.isFinite(b.x1) &&
  Number.isFinite(b.y0) &&
  Number.isFinite(b.y1) &&
  b.x1 > b.x0 &&
  b.y1 > b.y0;

/** How far from the edge a target must stay, as a fraction of the view (its ring is about 20 px). */
export const TARGET_MARGIN = 0.04;

export interface ViewInput {
  /** The view shown so far, or null to fit afresh (a new scenario, a reset). */
  previous: Box | null;
  /** Everything to show: arc, ghosts, start, targets (drawable points only). */
  content: Box;
  /** The targets alone: always inside the view, even while dragging. */
  targets: Box;
  /** A target is being dragged: keep the view still unless a target would leave it. */
  dragging: boolean;
  /**
   * The ranges actually drawn when they differ from `previous` (with equal scales Plotly widens one
   * range to keep the aspect): the share the content fills is judged against them.
   */
  shown?: Box | null;
}

/** The next view: the previous one when it still serves, else a fresh fit. Always finite. */
export function nextView(input: ViewInput, o: ViewOptions): Box {
  const { previous, content, targets, dragging } = input;
  const fresh = (): Box => {
    const v = fitView(content, o);
    if (finiteBox(v)) return v;
    return fitView(targets, o); // content too big to span in doubles: at least the targets
  };
  if (!previous || !finiteBox(previous)) return fresh();
  if (dragging) {
    if (contains(previous, targets, TARGET_MARGIN)) return previous;
    // A target is leaving: grow the frozen view just enough (with the fit's padding) to hold it.
    const grown = addBox(addBox(emptyBox(), previous), targets);
    const pw = o.padding * (grown.x1 - grown.x0);
    const ph = o.padding * (grown.y1 - grown.y0);
    const tx0 = Math.min(previous.x0, targets.x0 - pw);
    const tx1 = Math.max(previous.x1, targets.x1 + pw);
    const ty0 = Math.min(previous.y0, targets.y0 - ph);
    const ty1 = Math.max(previous.y1, targets.y1 + ph);
    const v = { x0: tx0, x1: tx1, y0: ty0, y1: ty1 };
    return finiteBox(v) ? v : fresh();
  }
  if (!contains(previous, content) || !contains(previous, targets, TARGET_MARGIN)) return fresh();
  const shown = input.shown && finiteBox(input.shown) ? input.shown : previous;
  // The content's extents as fitView sizes them (minimum extent and aspect included).
  const f = fitView(isEmpty(content) ? targets : content, { ...o, padding: 0 });
  const fx = (f.x1 - f.x0) / (shown.x1 - shown.x0);
  const fy = (f.y1 - f.y0) / (shown.y1 - shown.y0);
  // Free scales: each axis must stay well filled. Equal scales: one axis is widened to the aspect,
  // so only the better-filled axis says whether the content became small.
  const big = o.equal ? Math.max(fx, fy) >= o.shrinkBelow : Math.min(fx, fy) >= o.shrinkBelow;
  return big ? previous : fresh();
}

/** Where Plotly puts a target's label, cycled among keyframes that share a timestep or a place. */
const LABEL_POSITIONS = ['top right', 'bottom right', 'top left', 'bottom left'] as const;
export type LabelPosition = (typeof LABEL_POSITIONS)[number];

/**
 * The targets' labels: "k = 9" (and "· pinned"); keyframes that share a timestep are told apart by
 * their number (#1, #2: the keyframe panel's titles). Keyframes that share a timestep or a place (the
 * rope's hang preset holds one particle at one point at four steps) put their labels on different
 * sides of their ring, so they never print on top of each other.
 */
export function targetLabels(
  keyframes: readonly { step: number; pinned?: boolean; position?: readonly [number, number] }[],
): {
  text: string[];
  position: LabelPosition[];
} {
  const perStep = new Map<number, number>();
  for (const k of keyframes) perStep.set(k.step, (perStep.get(k.step) ?? 0) + 1);
  const samePlace = (a: (typeof keyframes)[number], b: (typeof keyframes)[number]): boolean =>
    a.position !== undefined &&
    b.position !== undefined &&
    a.position[0] === b.position[0] &&
    a.position[1] === b.position[1];
  const text: string[] = [];
  const position: LabelPosition[] = [];
  keyframes.forEach((k, i) => {
    // The earlier keyframes at this step or this place (at most 64 keyframes: O(K²) is nothing).
    let nth = 0;
    for (let j = 0; j < i; j++) if (keyframes[j]!.step === k.step || samePlace(keyframes[j]!, k)) nth++;
    const shared = (perStep.get(k.step) ?? 1) > 1;
    text.push(`k = ${k.step}${shared ? ` · #${i + 1}` : ''}${k.pinned === true ? ' · pinned' : ''}`);
    position.push(LABEL_POSITIONS[nth % LABEL_POSITIONS.length]!);
  });
  return { text, position };
}

/** A label's width in px, estimated: Plotly's sans-serif averages about 0.6 em a character. */
const LABEL_EM_PER_CHAR = 0.6;

/**
 * The labels' sides, turned inward where a label would leave the chart: a label to the right of a
 * target near the plot's right edge reaches past the right margin and is cut by the chart's edge
 * (cliponaxis: false lets it into the margin, not beyond), so it goes to the target's left, and the
 * same at the left edge. `xPx` are the targets' x in px from the plot area's left edge, `widthPx` the
 * plot area's width, `marginPx` the margins beside it, `markerPx` the target marker's size. Returns
 * `position` itself when nothing turns (so a caller can tell nothing changed).
 */
export function labelsInside(
  position: readonly LabelPosition[],
  text: readonly string[],
  xPx: readonly number[],
  widthPx: number,
  marginPx: { l: number; r: number },
  fontPx: number,
  markerPx: number,
): readonly LabelPosition[] {
  let out: LabelPosition[] | null = null;
  position.forEach((p, i) => {
    const x = xPx[i];
    if (x === undefined || !Number.isFinite(x)) return;
    const reach = markerPx / 2 + LABEL_EM_PER_CHAR * fontPx * (text[i]?.length ?? 0);
    const right = p.endsWith('right');
    const leaves = right ? x + reach > widthPx + marginPx.r : x - reach < -marginPx.l;
    // Turn only when the other side has room (a label wider than the chart stays where it was).
    const fits = right ? x - reach >= -marginPx.l : x + reach <= widthPx + marginPx.r;
    if (!leaves || !fits) return;
    out ??= position.slice();
    out[i] = (right ? p.replace('right', 'left') : p.replace('left', 'right')) as LabelPosition;
  });
  return out ?? position;
}
