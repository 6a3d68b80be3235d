/**
 * Thinning a long trajectory for the wire (issue 9 §4): at N = 100,000 a frame's trajectory is 100,001
 * states (3.2 MB for the point mass), sent up to 60 times a second, while the chart that draws it is
 * ~700 px wide. The worker sends only the states at a chosen set of steps, ascending, and the UI reads
 * a step's state through that list (src/ui/frameStates.ts). Pure functions, no allocation beyond the
 * returned arrays.
 *
 * Which steps (min/max decimation per body, the usual way of drawing long signals without losing
 * peaks): the steps 0..N are cut into consecutive buckets; in each bucket, for every body, the steps
 * with the smallest and largest x and y of that body are kept, so the drawn polyline of each body
 * reaches every extreme of the true one and the bounding box of the kept points is the true one.
 * Steps in `keep` (the keyframes, the contacts and the step after each, the rows the table shows) and
 * both endpoints are always kept, so what the user aims at and reads is exact.
 */
import type { BodyLayout } from './system.ts';

/** A trajectory of N + 1 states is thinned when it has more states than this (the lecture's 10 never are). */
export const THIN_ABOVE_STATES = 4096;

/** Steps chosen per bucket and body: the min and max of x and of y. */
const PER_BUCKET = 4;

/**
 * The steps to keep of trajectory x (stride nx, `states` states), ascending and distinct: all of them
 * when states <= THIN_ABOVE_STATES, else about `maxPoints` chosen by min/max of each body's x and y per
 * bucket (at least one bucket per body), plus `keep` (steps outside 0..states-1 are ignored) and both
 * endpoints. NaN never wins a comparison, so a non-finite point is kept only if its whole bucket is.
 */
export function thinnedSteps(
  x: Float64Array,
  nx: number,
  bodies: readonly BodyLayout[],
  states: number,
  maxPoints: number,
  keep: Iterable<number>,
): Int32Array {
  if (states <= THIN_ABOVE_STATES) {
    const all = new Int32Array(states);
    for (let i = 0; i < states; i++) all[i] = i;
    return all;
  }
  const chosen = new Uint8Array(states);
  chosen[0] = 1;
  chosen[states - 1] = 1;
  for (const k of keep) if (Number.isInteger(k) && k >= 0 && k < states) chosen[k] = 1;
  const buckets = Math.max(1, Math.floor(maxPoints / (PER_BUCKET * Math.max(1, bodies.length))));
  const size = states / buckets;
  for (let b = 0; b < buckets; b++) {
    const i0 = Math.floor(b * size);
    const i1 = b === buckets - 1 ? states : Math.floor((b + 1) * size);
    if (i1 <= i0) continue;
    for (const body of bodies) {
      let ixMin = i0;
      let ixMax = i0;
      let iyMin = i0;
      let iyMax = i0;
      let xMin = x[nx * i0 + body.x]!;
      let xMax = xMin;
      let yMin = x[nx * i0 + body.y]!;
      let yMax = yMin;
      for (let i = i0 + 1, o = nx * (i0 + 1); i < i1; i++, o += nx) {
        const px = x[o + body.x]!;
        const py = x[o + body.y]!;
        if (px < xMin) {
          xMin = px;
          ixMin = i;
        }
        if (px > xMax) {
          xMax = px;
          ixMax = i;
        }
        if (py < yMin) {
          yMin = py;
          iyMin = i;
        }
        if (py > yMax) {
          yMax = py;
          iyMax = i;
        }
      }
      chosen[ixMin] = chosen[ixMax] = chosen[iyMin] = chosen[iyMax] = 1;
    }
  }
  let count = 0;
  for (let i = 0; i < states; i++) count += chosen[i]!;
  const out = new Int32Array(count);
  for (let i = 0, j = 0; i < states; i++) if (chosen[i] === 1) out[j++] = i;
  return out;
}

/** The states of x (stride nx) at `steps`, packed: out[nx j .. nx j + nx - 1] = x_{steps[j]}. */
export function gatherStates(x: Float64Array, nx: number, steps: Int32Array): Float64Array {
  const out = new Float64Array(nx * steps.length);
  for (let j = 0; j < steps.length; j++) {
    const o = nx * steps[j]!;
    for (let r = 0; r < nx; r++) out[nx * j + r] = x[o + r]!;
  }
  return out;
}

/**
 * Index j with steps[j] === step in an ascending list, or -1 when the step was not kept. Binary search:
 * O(log n) for a reader that wants one step's state (a keyframe, a table row).
 */
export function indexOfStep(steps: ArrayLike<number>, step: number): number {
  let lo = 0;
  let hi = steps.length - 1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    const s = steps[mid]!;
    if (s === step) return mid;
    if (s < step) lo = mid + 1;
    else hi = mid - 1;
  }
  return -1;
}

/** Index j of the kept step nearest to `step` (the lower one on a tie); -1 for an empty list. */
export function nearestIndexOfStep(steps: ArrayLike<number>, step: number): number {
  const n = steps.length;
  if (n === 0) return -1;
  let lo = 0;
  let hi = n - 1;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (steps[mid]! < step) lo = mid + 1;
    else hi = mid;
  }
  // steps[lo] is the first >= step (or the last); the one before may be nearer.
  if (lo > 0 && step - steps[lo - 1]! <= Math.abs(steps[lo]! - step)) return lo - 1;
  return lo;
}
