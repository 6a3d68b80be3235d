/**
 * Number formatting for people on screen: the core's one formatter (src/core/numberFormat.ts: d
 * significant digits, trailing zeros trimmed, an exponent only for very large or small values) plus
 * the worker's overflow sentinel, which the screen spells "overflow".
 */
import { formatSignificant } from '../core/numberFormat.ts';

/** v with up to `digits` significant digits, trailing zeros removed; non-finite values spelled out. */
export function formatNumber(v: number, digits = 8): string {
  if (Number.isNaN(v)) return 'NaN';
  // ±Number.MAX_VALUE is the worker's overflow sentinel (protocol.ts), like ±Infinity.
  if (!(Math.abs(v) < Number.MAX_VALUE)) return v > 0 ? 'overflow' : '−overflow';
  return formatSignificant(v, digits);
}

/**
 * "(a, b)" for a short vector, or the first `shown` entries and a count for a long one; `length` is the
 * vector's true length when v holds only its first entries (a thinned frame's controls begin with them).
 */
export function formatVector(v: ArrayLike<number>, digits = 8, shown = 4, length = v.length): string {
  const parts: string[] = [];
  const n = Math.min(v.length, shown, length);
  for (let i = 0; i < n; i++) parts.push(formatNumber(v[i]!, digits));
  const rest = length > n ? `, … (${length} values)` : '';
  return `(${parts.join(', ')}${rest})`;
}
