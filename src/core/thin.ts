/**
 * Thinning a long trajectory for the wire: at N = 100,000 a frame's trajectory is 100,001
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

/**
 * Thinning the controls for the wire: at N = 100,000 with per-step forces a frame's
 * controls and gradient are 200,002 doubles each (3.2 MB together), copied by the worker and collected
 * by both threads up to 60 times a second, while the page reads a few dozen of them: the first ones
 * (the readout), the initial-state controls (the velocity arrow), the inputs at the steps where force
 * arrows are drawn, and the sensitivity table's columns. Above THIN_CONTROLS_ABOVE controls a frame of
 * a streaming run carries only those (src/worker/solver.ts); a run that stops sends them all.
 */
export const THIN_CONTROLS_ABOVE = 8192;

/** Most force arrows drawn along the arc (the chart spreads them over the steps). */
export const FORCE_ARROWS = 40;

/** Controls always kept from the front of u (the readout shows the first four). */
export const THIN_FIRST_CONTROLS = 8;

/**
 * The steps 0..n-1 where force arrows are drawn: every ceil(n / maxArrows)-th step, each moved to the
 * nearest step the frame holds when its trajectory was thinned (`held`, ascending; null: every step is
 * held), without repeats, ascending. The chart and the worker share it, so the worker sends the inputs
 * of exactly the steps the chart draws.
 */
export function forceArrowSteps(n: number, maxArrows: number, held: ArrayLike<number> | null): Int32Array {
  const out: number[] = [];
  if (n <= 0 || maxArrows <= 0 || (held !== null && held.length === 0)) return new Int32Array(0);
  const stride = Math.max(1, Math.ceil(n / maxArrows));
  let previous = -1;
  for (let every = 0; every < n; every += stride) {
    const i = held === null ? every : held[nearestIndexOfStep(held, every)]!;
    if (i === previous || i >= n) continue;
    previous = i;
    out.push(i);
  }
  return Int32Array.from(out);
}

/** Where a layout keeps its controls (src/core/controls.ts ControlLayout). */
export interface ControlPlacesOfLayout {
  readonly nu: number;
  /** First initial-state control, or -1; `velocityCount` of them. */
  readonly velocityOffset: number;
  readonly velocityCount: number;
  /** a_0's first component, or -1; `na` components a step. */
  readonly forceOffset: number;
  readonly na: number;
}

/**
 * The control indices a thinned frame keeps, ascending and distinct: the first THIN_FIRST_CONTROLS,
 * the initial-state controls, the na inputs of every step in `arrowSteps`, and the columns
 * col0..col0+ncols-1 of the table's window (null: no table). Indices outside 0..nu-1 are dropped.
 */
export function thinnedControlIndices(
  c: ControlPlacesOfLayout,
  arrowSteps: ArrayLike<number>,
  columns: { col0: number; ncols: number } | null,
): Int32Array {
  const keep: number[] = [];
  for (let j = 0; j < THIN_FIRST_CONTROLS; j++) keep.push(j);
  if (c.velocityOffset >= 0) for (let j = 0; j < c.velocityCount; j++) keep.push(c.velocityOffset + j);
  if (c.forceOffset >= 0)
    for (let k = 0; k < arrowSteps.length; k++)
      for (let r = 0; r < c.na; r++) keep.push(c.forceOffset + c.na * arrowSteps[k]! + r);
  if (columns !== null) for (let j = 0; j < columns.ncols; j++) keep.push(columns.col0 + j);
  keep.sort((a, b) => a - b);
  const out: number[] = [];
  for (const j of keep) if (j >= 0 && j < c.nu && j !== out[out.length - 1]) out.push(j);
  return Int32Array.from(out);
}

/**
 * Most contacts a frame carries (and the chart marks, each an SVG marker): a ball that settles makes
 * thousands (11,524 on a ledge at N = 100,000), and every marker and every contact step that
 * thinning keeps costs the page; 128 evenly spread show where the bounces are at any N.
 */
export const WIRE_CONTACTS = 128;

/** Capped contacts always carried (their note names the first few), within WIRE_CONTACTS. */
const WIRE_CAPPED_CONTACTS = 16;

/** A contact list as a frame carries it: at most `max` of them, with the totals when some were left out. */
export interface WireContacts<C> {
  contacts: C[];
  /** The whole trajectory's counts when `contacts` is a selection (else null). */
  totals: { count: number; capped: number } | null;
}

/**
 * At most `max` of `contacts` (in step order): all when they fit, else the first capped ones (up to
 * 16, the cap note reads them), then evenly spread ones by index (the first and the last included)
 * up to `max`, in their original order, with the totals of all of them.
 */
export function decimateContacts<C extends { readonly capped?: true }>(
  contacts: readonly C[],
  max: number = WIRE_CONTACTS,
): WireContacts<C> {
  const n = contacts.length;
  if (n <= max) return { contacts: contacts.slice(), totals: null };
  const chosen = new Uint8Array(n);
  let capped = 0;
  let picked = 0;
  for (let i = 0; i < n; i++) {
    if (contacts[i]!.capped !== true) continue;
    capped++;
    if (picked < Math.min(WIRE_CAPPED_CONTACTS, max)) {
      chosen[i] = 1;
      picked++;
    }
  }
  const spread = max - picked;
  for (let k = 0; k < spread; k++) {
    const i = spread === 1 ? 0 : Math.round((k * (n - 1)) / (spread - 1));
    chosen[i] = 1;
  }
  const out: C[] = [];
  for (let i = 0; i < n && out.length < max; i++) if (chosen[i] === 1) out.push(contacts[i]!);
  return { contacts: out, totals: { count: n, capped } };
}
