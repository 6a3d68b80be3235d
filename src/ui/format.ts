/**
 * Number formatting for people on screen: the core's one formatter (src/core/numberFormat.ts: d
 * significant digits, trailing zeros trimmed, an exponent only for very large or small values) plus
 * the worker's overflow sentinel, which the screen spells "overflow", in the page language's decimal
 * separator (numberLocale.ts).
 */
import { formatShortest, formatSignificant } from '../core/numberFormat.ts';
import { localDecimal, numberLocale } from './numberLocale.ts';
import { tr } from './words.ts';

/**
 * Whether a number from the worker is a value to draw: not its overflow sentinel ±Number.MAX_VALUE
 * (protocol.ts's `finite` writes it for ±Infinity and NaN), nor NaN or ±Infinity.
 */
export function drawable(v: number): boolean {
  return Math.abs(v) < Number.MAX_VALUE;
}

/** Whether every entry is drawable (a trajectory from the worker that did not overflow). */
export function allDrawable(v: ArrayLike<number>): boolean {
  for (let i = 0; i < v.length; i++) if (!drawable(v[i]!)) return false;
  return true;
}

/** v with up to `digits` significant digits, trailing zeros removed; non-finite values spelled out. */
export function formatNumber(v: number, digits = 8): string {
  if (Number.isNaN(v)) return 'NaN';
  // ±Number.MAX_VALUE is the worker's overflow sentinel (protocol.ts), like ±Infinity.
  if (!drawable(v)) return v > 0 ? 'overflow' : '−overflow';
  return localDecimal(formatSignificant(v, digits));
}

/** Below this magnitude a presentation cell is written with an exponent (−4.65e-5, not −0.00004646). */
const PRESENTED_EXPONENT_BELOW = 1e-3;

/**
 * A presentation table cell: the number's shortest decimal within 1e-9 relative when it needs at
 * most `exactDigits` significant digits (the slides' exact 38.704, −10.296), else `digits` of them;
 * a small remainder (|v| < 1e-3, a converged miss) with an exponent and `digits` − 1 of them, as
 * narrow as its neighbours, so the lecture's ten columns still fit a projector's width.
 */
export function formatPresented(v: number, digits: number, exactDigits: number): string {
  if (!drawable(v)) return formatNumber(v, digits);
  const short = formatShortest(v, 1e-9);
  const significant = short.replace(/e.*$/, '').replace(/[-.]/g, '').replace(/^0+/, '').length;
  if (v !== 0 && Math.abs(v) < PRESENTED_EXPONENT_BELOW) {
    const [mantissa, exponent] = v.toExponential(Math.max(0, digits - 2)).split('e');
    return localDecimal(`${mantissa!.replace(/\.?0+$/, '')}e${exponent!.replace('+', '')}`);
  }
  if (significant <= exactDigits) return localDecimal(short);
  return formatNumber(v, digits);
}

/**
 * "(a, b)" for a short vector, or the first `shown` entries and a count for a long one; `length` is the
 * vector's true length when v holds only its first entries (a thinned frame's controls begin with them).
 */
export function formatVector(v: ArrayLike<number>, digits = 8, shown = 4, length = v.length): string {
  const parts: string[] = [];
  const n = Math.min(v.length, shown, length);
  for (let i = 0; i < n; i++) parts.push(formatNumber(v[i]!, digits));
  const rest = length > n ? `, … (${tr(`${length} values`)})` : '';
  // A decimal comma would make "(1,5, 2)" ambiguous: a comma language separates with semicolons.
  const sep = numberLocale.comma ? '; ' : ', ';
  return `(${parts.join(sep)}${rest})`;
}
