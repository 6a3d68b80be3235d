/**
 * The unit tests' one array matcher: how far apart two vectors (a gradient against central finite
 * differences, forward against adjoint, a sweep against its per-step kernel) or two numbers are.
 */

/** max_j |v_j| (0 for an empty vector). */
export function maxAbs(v: ArrayLike<number>): number {
  let m = 0;
  for (let j = 0; j < v.length; j++) m = Math.max(m, Math.abs(v[j]!));
  return m;
}

/**
 * max_j |a_j - b_j| / max(floor, max_j |b_j|, 1e-300): the largest difference relative to the
 * reference b's size, or to `floor` when b is smaller (floor 1: absolute below magnitude 1).
 */
export function relDiff(a: ArrayLike<number>, b: ArrayLike<number>, floor = 0): number {
  if (a.length !== b.length) throw new RangeError(`lengths differ: ${a.length} and ${b.length}`);
  let d = 0;
  for (let j = 0; j < a.length; j++) d = Math.max(d, Math.abs(a[j]! - b[j]!));
  return d / Math.max(floor, maxAbs(b), 1e-300);
}

/** |a - b| / max(|a|, |b|, 1e-300): two numbers' difference relative to the larger. */
export function relDiffNumber(a: number, b: number): number {
  return Math.abs(a - b) / Math.max(Math.abs(a), Math.abs(b), 1e-300);
}
