/**
 * Number formatting for people: enough significant digits to read the lecture's table back
 * (38.762896 has eight), no trailing zeros, exponent notation only for very large or small values.
 */

/** v with up to `digits` significant digits, trailing zeros removed; non-finite values spelled out. */
export function formatNumber(v: number, digits = 8): string {
  if (Number.isNaN(v)) return 'NaN';
  // ±Number.MAX_VALUE is the worker's overflow sentinel (protocol.ts), like ±Infinity.
  if (!(Math.abs(v) < Number.MAX_VALUE)) return v > 0 ? 'overflow' : '−overflow';
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1e9 || a < 1e-6) {
    const [m = '', e = ''] = v.toExponential(Math.max(0, digits - 1)).split('e');
    return `${trimZeros(m)}e${e}`;
  }
  return trimZeros(v.toPrecision(digits));
}

/** "(a, b)" for a short vector, or the first `shown` entries and a count for a long one. */
export function formatVector(v: ArrayLike<number>, digits = 8, shown = 4): string {
  const parts: string[] = [];
  const n = Math.min(v.length, shown);
  for (let i = 0; i < n; i++) parts.push(formatNumber(v[i]!, digits));
  const rest = v.length > n ? `, … (${v.length} values)` : '';
  return `(${parts.join(', ')}${rest})`;
}

function trimZeros(s: string): string {
  if (!s.includes('.')) return s;
  return s.replace(/\.?0+$/, '');
}
