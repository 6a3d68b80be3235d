/**
 * Decimation of a trajectory for drawing: at N = 100,000 steps an arc has 100,001 points, far more
 * than a chart can redraw every display frame (an SVG line's cost grows with its points) or a screen can show
 * (a plot is ~1000 px wide). Pure functions, no DOM, so Node tests import them.
 *
 * Method: the steps are cut into consecutive buckets; in each bucket the points with the smallest and
 * largest x and y are kept (in step order, duplicates once), so the drawn polyline reaches every
 * extreme of the true one (min/max decimation, the usual way of drawing long signals without losing
 * peaks). Steps in `keepSteps` (keyframes, a highlighted step) and both endpoints are always kept, so
 * what the user aims at is drawn exactly where it is.
 *
 * A trajectory is read through its layout (stateLayout.ts): one body's positions are decimated; a
 * bounding box covers every body.
 */
import { indexOfStep } from '../core/thin.ts';
import type { StateLayout } from '../worker/protocol.ts';
import { bodyX, bodyY, stateCount } from './stateLayout.ts';

/** Points of a trajectory to draw, in step order. */
export interface DecimatedArc {
  x: number[];
  y: number[];
  /** The timestep of each point (for hover text and for finding a keyframe's point). */
  step: number[];
}

/** Each bucket keeps at most this many points (min and max of x and of y). */
const PER_BUCKET = 4;

/**
 * The points of body `body` of trajectory `traj` (flat, stride layout.nx) to draw: all of them when
 * there are at most `maxPoints`, else at most `maxPoints` chosen by min/max per bucket, plus `keepSteps`
 * and the two endpoints (so the count is at most maxPoints + keepSteps.length + 2). Steps outside 0..N
 * are ignored. With `trajectorySteps` the trajectory is a thinned one, its state i being that step's.
 */
export function decimateTrajectory(
  traj: ArrayLike<number>,
  layout: StateLayout,
  body: number,
  maxPoints: number,
  keepSteps: readonly number[] = [],
  trajectorySteps?: Int32Array,
): DecimatedArc {
  const n1 = stateCount(traj, layout);
  const out: DecimatedArc = { x: [], y: [], step: [] };
  if (n1 === 0) return out;
  const xAt = (i: number): number => bodyX(traj, layout, body, i);
  const yAt = (i: number): number => bodyY(traj, layout, body, i);
  // A thinned trajectory (Frame.trajectorySteps): state i is step trajectorySteps[i], and the steps to
  // keep are found among the held ones (the worker holds every keyframe's step).
  if (trajectorySteps)
    keepSteps = keepSteps.map((k) => indexOfStep(trajectorySteps, k)).filter((i) => i >= 0);
  const push = (i: number): void => {
    out.x.push(xAt(i));
    out.y.push(yAt(i));
    out.step.push(trajectorySteps ? trajectorySteps[i]! : i);
  };
  if (n1 <= Math.max(2, maxPoints)) {
    for (let i = 0; i < n1; i++) push(i);
    return out;
  }
  // Steps that must be drawn, sorted and deduplicated, endpoints included.
  const must = [0, n1 - 1, ...keepSteps.filter((k) => Number.isInteger(k) && k >= 0 && k < n1)].sort(
    (a, b) => a - b,
  );
  let m = 0;
  const buckets = Math.max(1, Math.floor(maxPoints / PER_BUCKET));
  const size = n1 / buckets;
  let last = -1;
  const chosen: number[] = [];
  for (let b = 0; b < buckets; b++) {
    const i0 = Math.floor(b * size);
    const i1 = b === buckets - 1 ? n1 : Math.floor((b + 1) * size);
    if (i1 <= i0) continue;
    let ixMin = i0;
    let ixMax = i0;
    let iyMin = i0;
    let iyMax = i0;
    for (let i = i0 + 1; i < i1; i++) {
      const x = xAt(i);
      const y = yAt(i);
      // NaN never wins a comparison, so a non-finite point is kept only when the whole bucket is.
      if (x < xAt(ixMin)) ixMin = i;
      if (x > xAt(ixMax)) ixMax = i;
      if (y < yAt(iyMin)) iyMin = i;
      if (y > yAt(iyMax)) iyMax = i;
    }
    chosen.length = 0;
    chosen.push(ixMin, ixMax, iyMin, iyMax);
    chosen.sort((a, c) => a - c);
    // Merge with the must-keep steps of this bucket, in step order.
    for (const i of chosen) {
      while (m < must.length && must[m]! <= i) {
        if (must[m]! > last) push((last = must[m]!));
        m++;
      }
      if (i > last) push((last = i));
    }
    while (m < must.length && must[m]! < i1) {
      if (must[m]! > last) push((last = must[m]!));
      m++;
    }
  }
  return out;
}

/**
 * A series (the convergence history) thinned to at most about `maxPoints` by min/max of y per bucket of
 * consecutive points, keeping the first and last point; x is kept with its y. Returns the input when
 * it is short enough.
 */
export function decimateSeries(
  x: readonly number[],
  y: readonly number[],
  maxPoints: number,
): { x: number[]; y: number[] } {
  const n = Math.min(x.length, y.length);
  if (n <= Math.max(2, maxPoints)) return { x: x.slice(0, n), y: y.slice(0, n) };
  const buckets = Math.max(1, Math.floor((maxPoints - 2) / 2));
  const size = (n - 2) / buckets;
  const ox: number[] = [x[0]!];
  const oy: number[] = [y[0]!];
  for (let b = 0; b < buckets; b++) {
    const i0 = 1 + Math.floor(b * size);
    const i1 = b === buckets - 1 ? n - 1 : 1 + Math.floor((b + 1) * size);
    if (i1 <= i0) continue;
    let iMin = i0;
    let iMax = i0;
    for (let i = i0 + 1; i < i1; i++) {
      if (y[i]! < y[iMin]!) iMin = i;
      if (y[i]! > y[iMax]!) iMax = i;
    }
    const a = Math.min(iMin, iMax);
    const c = Math.max(iMin, iMax);
    ox.push(x[a]!);
    oy.push(y[a]!);
    if (c !== a) {
      ox.push(x[c]!);
      oy.push(y[c]!);
    }
  }
  ox.push(x[n - 1]!);
  oy.push(y[n - 1]!);
  return { x: ox, y: oy };
}

/**
 * Largest |coordinate| in m that counts towards a bounding box: a thousand times the largest a scenario
 * may hold (LIMITS.maxCoordinate). Beyond it a point is the blow-up of an unstable simulation, up to the
 * worker's overflow sentinel ±Number.MAX_VALUE (finite, but a view around it has width Infinity).
 */
export const MAX_BOUNDED_COORDINATE = 1e12;

/** Bounding box of drawable points, |x|, |y| <= MAX_BOUNDED_COORDINATE (x0 > x1 when it has none). */
export interface Bounds {
  x0: number;
  x1: number;
  y0: number;
  y1: number;
}

/** The bounding box of every body's drawable positions along trajectory `traj`. */
export function trajectoryBounds(traj: ArrayLike<number>, layout: StateLayout): Bounds {
  let x0 = Infinity;
  let x1 = -Infinity;
  let y0 = Infinity;
  let y1 = -Infinity;
  const n1 = stateCount(traj, layout);
  for (let b = 0; b < layout.bodies.length; b++) {
    for (let i = 0; i < n1; i++) {
      const x = bodyX(traj, layout, b, i);
      const y = bodyY(traj, layout, b, i);
      if (!(Math.abs(x) <= MAX_BOUNDED_COORDINATE && Math.abs(y) <= MAX_BOUNDED_COORDINATE)) continue;
      if (x < x0) x0 = x;
      if (x > x1) x1 = x;
      if (y < y0) y0 = y;
      if (y > y1) y1 = y;
    }
  }
  return { x0, x1, y0, y1 };
}

// ---- Memoized forms: a frame's trajectory is drawn every display frame as the arc and then as up to
// six ghosts, so each (trajectory, budget) is decimated once, not once per redraw. Keyed by the array
// itself (frames carry fresh arrays), so entries go with their trajectories. ----

const decimated = new WeakMap<ArrayLike<number>, Map<string, DecimatedArc>>();
const bounded = new WeakMap<ArrayLike<number>, Bounds>();

/** decimateTrajectory, remembered per trajectory array, budget and kept steps. Treat the result as read-only. */
export function decimateTrajectoryCached(
  traj: Float64Array,
  layout: StateLayout,
  body: number,
  maxPoints: number,
  keepSteps: readonly number[] = [],
  trajectorySteps?: Int32Array,
): DecimatedArc {
  let byKey = decimated.get(traj);
  if (!byKey) decimated.set(traj, (byKey = new Map<string, DecimatedArc>()));
  // The layout is the trajectory's own (it came in the same frame): the body and budget key the rest.
  const key = `${body}|${maxPoints}|${keepSteps.join(',')}`;
  let d = byKey.get(key);
  if (!d) {
    // A trajectory array comes with one step list (its frame's), so the key needs no steps.
    d = decimateTrajectory(traj, layout, body, maxPoints, keepSteps, trajectorySteps);
    // A few keys per trajectory at most (the arc's, the ghosts'); a highlight sweep must not grow it.
    if (byKey.size > 8) byKey.clear();
    byKey.set(key, d);
  }
  return d;
}

/** trajectoryBounds, remembered per trajectory array. */
export function trajectoryBoundsCached(traj: Float64Array, layout: StateLayout): Bounds {
  let b = bounded.get(traj);
  if (!b) bounded.set(traj, (b = trajectoryBounds(traj, layout)));
  return b;
}
