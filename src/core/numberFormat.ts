/**
 * The one number formatter of the project: how a double becomes text in handouts (the CLI's tables),
 * in the app's table, its copies and its CSV, and in the readout. Pure functions, no locale.
 *
 * Two rules:
 *  - `formatSignificant(v, d)`: d significant digits, trailing zeros trimmed. Markdown/LaTeX handouts
 *    use d = 8 (101.19999999999999 → 101.2, 38.76289599999957 → 38.762896, 0.325336736 → 0.32533674).
 *  - `formatShortest(v)`: the shortest decimal within 1e-12 relative of the double (CSV), so a reader
 *    gets the value back to 1e-12 without the float noise of String(v): 101.2, 38.762896, 78.12.
 * Very large and very small magnitudes (≥ 1e9, < 1e-6) are written with an exponent ("1.5e+12").
 */

/** Significant digits of the handout tables (Markdown, LaTeX, the app's table). */
export const TABLE_DIGITS = 8;
/** Relative tolerance of the CSV's shortest decimal. */
export const CSV_RELATIVE_TOLERANCE = 1e-12;
/** Most significant digits a double needs to read back exactly. */
export const MAX_DIGITS = 17;

/** Non-finite values spelled the way JavaScript reads them back (Number('Infinity')). */
function nonFinite(v: number): string {
  return Number.isNaN(v) ? 'NaN' : v > 0 ? 'Infinity' : '-Infinity';
}

/** Removes trailing zeros of a decimal mantissa ("1.2300" → "1.23", "5.000" → "5"). */
function trimZeros(mantissa: string): string {
  return mantissa.includes('.') ? mantissa.replace(/\.?0+$/, '') : mantissa;
}

/** v with `digits` (1..17) significant digits, trailing zeros trimmed; -0 is "0". */
export function formatSignificant(v: number, digits = TABLE_DIGITS): string {
  if (!Number.isFinite(v)) return nonFinite(v);
  if (v === 0) return '0';
  const d = Math.max(1, Math.min(MAX_DIGITS, Math.round(digits)));
  const a = Math.abs(v);
  // Rounding may carry into the next power of ten (999999999.7 → 1e9): judge by the rounded value.
  const rounded = Number(v.toPrecision(d));
  const ra = Math.abs(rounded);
  if (ra >= 1e9 || a < 1e-6) {
    const [m = '', e = ''] = v.toExponential(d - 1).split('e');
    return `${trimZeros(m)}e${e}`;
  }
  // String() of the rounded double is its shortest form: no trailing zeros, and (in this range) no
  // exponent, which toPrecision itself would use for 40 at one digit ("4e+1").
  return String(rounded === 0 ? 0 : rounded);
}

/** The shortest decimal (fewest significant digits) within `relTol` relative of v. */
export function formatShortest(v: number, relTol = CSV_RELATIVE_TOLERANCE): string {
  if (!Number.isFinite(v)) return nonFinite(v);
  if (v === 0) return '0';
  for (let d = 1; d < MAX_DIGITS; d++) {
    const text = formatSignificant(v, d);
    if (Math.abs(Number(text) - v) <= relTol * Math.abs(v)) return text;
  }
  return formatSignificant(v, MAX_DIGITS);
}

/**
 * How a table cell is written: `digits` significant digits when given (the CLI's --digits), else the
 * format's default rule (8 digits for Markdown and LaTeX, the shortest 1e-12 decimal for CSV).
 */
export type NumberFormat = (v: number) => string;

export function cellFormat(kind: 'csv' | 'md' | 'latex', digits: number | null = null): NumberFormat {
  if (digits !== null) return (v) => formatSignificant(v, digits);
  return kind === 'csv' ? (v) => formatShortest(v) : (v) => formatSignificant(v, TABLE_DIGITS);
}
