/**
 * The loss landscape: phi on a grid over a plane of control space, the Hessian restricted to that
 * plane, and the directions that span it. The worker calls these; the UI draws the result.
 *
 * A plane is u(a, b) = origin + a d1 + b d2. With two controls (the lecture's u = (u1, u2)) it is the
 * whole control space: origin 0, d1 = e1, d2 = e2, so (a, b) = (u1, u2). With more controls it is a
 * 2-D *slice* through the current iterate along the last two step directions, made orthonormal so
 * that distances in (a, b) are distances in u (and equal axis scales show the bowl's true shape).
 *
 * Hessian. phi = |r|^2, so d²phi/du² = 2 J^T J + 2 sum_k r_k d²r_k/du². The second term vanishes when
 * the model is linear in u (the lecture: J = 9 I, H = 162 I exactly) and is dropped otherwise (the
 * Gauss-Newton matrix). In the plane, H_ab = [d_i^T H d_j] = 2 (J d_i) . (J d_j): two tangent passes.
 * Fixed-step GD multiplies the error along the eigenvector of eigenvalue lambda by 1 - alpha lambda,
 * so it is stable for alpha < 2 / lambda_max (stability.ts) and zigzags (that factor is negative)
 * for alpha > 1 / lambda_max: the lecture's 0.01 lies between 1/162 and 1/81.
 *
 * Cost. One grid point is one simulation of N model steps (plus nu operations to form u(a, b)), so a
 * side x side grid costs side² N steps; `landscapeSide` picks the finest side within a budget.
 */
import type { Problem } from './problem.ts';

/**
 * Most model steps one landscape grid may cost (side² N): a grid stays a fraction of a second of
 * simulation (`npm run bench` prints its time and the longest chunk the worker computes at once).
 */
export const LANDSCAPE_MAX_STEPS = 2e7;
/** Finest grid side: 61 x 61 points resolve the lecture's circles smoothly (33,489 steps at N = 9). */
export const LANDSCAPE_MAX_SIDE = 61;
/** Coarsest grid side worth drawing; below it the landscape is off (never reached for N ≤ 100,000). */
export const LANDSCAPE_MIN_SIDE = 9;

/**
 * The grid side for a horizon of N steps: as fine as LANDSCAPE_MAX_SIDE, coarser when side² N would
 * exceed `maxSteps`, and 0 (off) when even LANDSCAPE_MIN_SIDE would. N = 100,000: 14 (1.96e7 steps).
 */
export function landscapeSide(steps: number, maxSteps = LANDSCAPE_MAX_STEPS): number {
  const side = Math.min(LANDSCAPE_MAX_SIDE, Math.floor(Math.sqrt(maxSteps / Math.max(1, steps))));
  return side >= LANDSCAPE_MIN_SIDE ? side : 0;
}

/** u(a, b) = origin + a d1 + b d2 (each of length nu). */
export interface LandscapePlane {
  origin: Float64Array;
  d1: Float64Array;
  d2: Float64Array;
}

/** A side x side grid over [a0, a1] x [b0, b1]: point (i, j) at a0 + i (a1 - a0) / (side - 1), same for b. */
export interface LandscapeGrid {
  a0: number;
  a1: number;
  b0: number;
  b1: number;
  side: number;
}

/** The grid's i-th coordinate between lo and hi. */
export function gridCoordinate(lo: number, hi: number, side: number, i: number): number {
  return side > 1 ? lo + ((hi - lo) * i) / (side - 1) : lo;
}

/** The plane of a two-control problem: origin 0, d1 = e1, d2 = e2 (so a = u1, b = u2). */
export function controlPlane(): LandscapePlane {
  return {
    origin: new Float64Array(2),
    d1: Float64Array.of(1, 0),
    d2: Float64Array.of(0, 1),
  };
}

/** out = origin + a d1 + b d2. Returns out. */
export function pointOnPlane(out: Float64Array, plane: LandscapePlane, a: number, b: number): Float64Array {
  const { origin, d1, d2 } = plane;
  for (let j = 0; j < out.length; j++) out[j] = origin[j]! + a * d1[j]! + b * d2[j]!;
  return out;
}

/**
 * phi at the grid points k0..k1-1 in row order (point k = j side + i is (a_i, b_j)):
 * out[k] = phi(u(a_i, b_j)). `scratch` (length nu) holds u(a, b). Leaves the last point's trajectory in
 * p.x. Returns the model steps spent ((k1 - k0) N). Allocation-free, so the worker can spread a grid
 * over slices of work point by point (one point at N = 100,000 is one simulation, about a millisecond).
 */
export function landscapePoints(
  p: Problem,
  plane: LandscapePlane,
  grid: LandscapeGrid,
  out: Float64Array,
  scratch: Float64Array,
  k0: number,
  k1: number,
): number {
  const { side } = grid;
  for (let k = k0; k < k1; k++) {
    const i = k % side;
    const j = (k - i) / side;
    const a = gridCoordinate(grid.a0, grid.a1, side, i);
    const b = gridCoordinate(grid.b0, grid.b1, side, j);
    out[k] = p.value(pointOnPlane(scratch, plane, a, b));
  }
  return (k1 - k0) * p.steps;
}

/** phi at the grid rows row0..row1-1 (landscapePoints over whole rows). Returns the model steps spent. */
export function landscapeRows(
  p: Problem,
  plane: LandscapePlane,
  grid: LandscapeGrid,
  out: Float64Array,
  scratch: Float64Array,
  row0: number,
  row1: number,
): number {
  return landscapePoints(p, plane, grid, out, scratch, row0 * grid.side, row1 * grid.side);
}

/**
 * The Gauss-Newton Hessian restricted to the plane at u: out = [h11, h12, h22], h_ij = 2 (J d_i).(J d_j)
 * (exact for a model linear in u). jv1 and jv2 are scratch of length p.residualCount. Leaves the
 * trajectory of u in p.x. Returns out.
 */
export function planeHessian(
  p: Problem,
  u: Float64Array,
  d1: Float64Array,
  d2: Float64Array,
  jv1: Float64Array,
  jv2: Float64Array,
  out: Float64Array,
): Float64Array {
  p.residuals(u, jv1); // simulates u: the tangent passes below run along its trajectory
  p.residualJvp(d1, jv1);
  p.residualJvp(d2, jv2);
  let h11 = 0;
  let h12 = 0;
  let h22 = 0;
  for (let r = 0; r < jv1.length; r++) {
    h11 += jv1[r]! * jv1[r]!;
    h12 += jv1[r]! * jv2[r]!;
    h22 += jv2[r]! * jv2[r]!;
  }
  out[0] = 2 * h11;
  out[1] = 2 * h12;
  out[2] = 2 * h22;
  return out;
}

/**
 * Eigen-decomposition of the symmetric 2 x 2 matrix [[h11, h12], [h12, h22]]:
 * out = [lambda1, lambda2, c, s] with lambda1 >= lambda2, (c, s) the unit eigenvector of lambda1 and
 * (-s, c) that of lambda2. lambda = m ± d with m = (h11 + h22)/2, d = sqrt(((h11 - h22)/2)² + h12²),
 * and the eigenvector of lambda1 at the angle theta = atan2(2 h12, h11 - h22) / 2. Returns out.
 */
export function symmetricEigen2(h11: number, h12: number, h22: number, out: Float64Array): Float64Array {
  const m = (h11 + h22) / 2;
  const d = Math.hypot((h11 - h22) / 2, h12);
  const theta = Math.atan2(2 * h12, h11 - h22) / 2;
  out[0] = m + d;
  out[1] = m - d;
  out[2] = Math.cos(theta);
  out[3] = Math.sin(theta);
  return out;
}

/** How the slice's two directions were found (for its label). */
export type SliceBasis =
  | 'last two steps'
  | 'last step and gradient'
  | 'last step and a control axis'
  | 'gradient and a control axis';

/**
 * Orthonormal slice directions into d1, d2 (length nu >= 2) by Gram-Schmidt on the candidates in
 * order: the last step s1 = u_n - u_{n-1}, the step before s2 = u_{n-1} - u_{n-2}, the gradient, then
 * the control axis least aligned with d1. A candidate is skipped when it is missing, zero, or (for d2)
 * parallel to d1 within 1e-6 relative (fixed-step GD on a round bowl steps along one line, for example).
 * Returns which candidates were used, or null when nothing had a direction (a zero gradient and no steps).
 */
export function sliceDirections(
  lastStep: Float64Array | null,
  stepBefore: Float64Array | null,
  gradient: Float64Array,
  d1: Float64Array,
  d2: Float64Array,
): SliceBasis | null {
  const n = d1.length;
  const candidates: (Float64Array | null)[] = [lastStep, stepBefore, gradient];
  let have1 = -1;
  let have2 = -1;
  for (let c = 0; c < candidates.length && have2 < 0; c++) {
    const v = candidates[c];
    if (!v) continue;
    if (have1 < 0) {
      if (normalizeInto(d1, v)) have1 = c;
    } else if (orthogonalInto(d2, v, d1)) have2 = c;
  }
  if (have1 < 0) return null;
  if (have2 < 0) {
    // The control axis least aligned with d1 is never parallel to it (|d1_j| <= 1/sqrt(nu) < 1).
    let jmin = 0;
    for (let j = 1; j < n; j++) if (Math.abs(d1[j]!) < Math.abs(d1[jmin]!)) jmin = j;
    const axis = new Float64Array(n);
    axis[jmin] = 1;
    orthogonalInto(d2, axis, d1);
    return have1 < 2 ? 'last step and a control axis' : 'gradient and a control axis';
  }
  return have2 === 1 ? 'last two steps' : 'last step and gradient';
}

/** out = v / |v|; false (out untouched) when v is zero or not finite. */
function normalizeInto(out: Float64Array, v: Float64Array): boolean {
  let vv = 0;
  for (let j = 0; j < v.length; j++) vv += v[j]! * v[j]!;
  const norm = Math.sqrt(vv);
  if (!(norm > 0) || !Number.isFinite(norm)) return false;
  for (let j = 0; j < v.length; j++) out[j] = v[j]! / norm;
  return true;
}

/** out = normalized part of v orthogonal to the unit vector d; false when that part is below 1e-6 |v|. */
function orthogonalInto(out: Float64Array, v: Float64Array, d: Float64Array): boolean {
  let vd = 0;
  let vv = 0;
  for (let j = 0; j < v.length; j++) {
    vd += v[j]! * d[j]!;
    vv += v[j]! * v[j]!;
  }
  let rr = 0;
  for (let j = 0; j < v.length; j++) {
    out[j] = v[j]! - vd * d[j]!;
    rr += out[j]! * out[j]!;
  }
  if (!(rr > 1e-12 * vv) || !Number.isFinite(rr)) return false;
  const inv = 1 / Math.sqrt(rr);
  for (let j = 0; j < v.length; j++) out[j]! *= inv;
  return true;
}

/** Coordinates (a, b) of u in the plane: a = (u - origin).d1, b = (u - origin).d2 (orthonormal d). */
export function planeCoordinates(
  u: ArrayLike<number>,
  uo: number,
  plane: LandscapePlane,
  out: Float64Array,
  o: number,
): void {
  const { origin, d1, d2 } = plane;
  let a = 0;
  let b = 0;
  for (let j = 0; j < origin.length; j++) {
    const e = u[uo + j]! - origin[j]!;
    a += e * d1[j]!;
    b += e * d2[j]!;
  }
  out[o] = a;
  out[o + 1] = b;
}

/**
 * Contour levels of log10 phi for values spanning [lo, hi] (log10): every half decade (phi x 3.16)
 * from at most 6 decades below the top; every decade when that gives more than 14 levels; and finer
 * (0.2, 0.1, 0.05, ... decades) when phi varies too little for 6 half-decade levels (a small box).
 */
export function logLevels(lo: number, hi: number): number[] {
  if (!Number.isFinite(hi)) return [];
  const bottom = Math.max(Number.isFinite(lo) ? lo : hi - 6, hi - 6);
  const range = hi - bottom;
  if (!(range > 0)) return [];
  let spacing = 0.5;
  if (range / spacing > 14) spacing = 1;
  // 0.5, 0.2, 0.1, 0.05, 0.02, ... until at least 6 levels fit.
  for (let k = 0; range / spacing < 6 && k < 30; k++) spacing = k % 3 === 0 ? spacing * 0.4 : spacing * 0.5;
  const levels: number[] = [];
  const first = Math.ceil(bottom / spacing);
  // Integer multiples of the spacing, so levels print cleanly (no accumulated round-off).
  for (let m = first; m * spacing < hi; m++) levels.push(Number((m * spacing).toPrecision(12)));
  return levels;
}
