/**
 * Tiny MathML builders for the lesson panel. Chromium and Firefox render MathML Core natively, so the
 * formulas cost no dependency and scale with the surrounding font size (they inherit it: the
 * presentation mode's large type applies to them too). Each builder returns markup as a string; every
 * text that goes in is escaped. Numbers are formatted like the lecture's slides (up to 8 significant
 * digits, trailing zeros dropped, a true minus sign: 38.762896, 78.12, −80.352).
 */
import { formatNumber } from './format.ts';

/** Escapes text for use inside markup. */
export function esc(s: string): string {
  return s.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

/** v as the lecture prints it: up to `digits` significant digits, '−' (U+2212) for negatives. */
export function num(v: number, digits = 8): string {
  return formatNumber(v, digits).replace(/^-/, '−');
}

/** A number token. */
export const mn = (v: number, digits = 8): string => `<mn>${esc(num(v, digits))}</mn>`;
/** A number token, in parentheses when negative (for products: 2 · (−4.464) · 9). */
export const mnp = (v: number, digits = 8): string =>
  v < 0 ? `<mrow><mo>(</mo>${mn(v, digits)}<mo>)</mo></mrow>` : mn(v, digits);
/** An identifier (single letters are italic by MathML's rules, words upright). */
export const mi = (s: string): string => `<mi>${esc(s)}</mi>`;
/** An operator or fence. */
export const mo = (s: string): string => `<mo>${esc(s)}</mo>`;
/** Upright text inside a formula. */
export const mtext = (s: string): string => `<mtext>${esc(s)}</mtext>`;
export const mrow = (...parts: string[]): string => `<mrow>${parts.join('')}</mrow>`;
export const msub = (base: string, index: string): string => `<msub>${base}${index}</msub>`;
export const msup = (base: string, exp: string): string => `<msup>${base}${exp}</msup>`;
export const msubsup = (base: string, index: string, exp: string): string =>
  `<msubsup>${base}${index}${exp}</msubsup>`;
export const mfrac = (a: string, b: string): string => `<mfrac>${a}${b}</mfrac>`;
/** A space of `em` ems. */
export const mspace = (em: number): string => `<mspace width="${em}em"></mspace>`;

/** x_i with a plain index (a number or a name). */
export const sub = (base: string, index: string | number): string =>
  msub(mi(base), typeof index === 'number' ? mn(index) : mi(index));

/** d a / d b as a fraction. */
export const deriv = (a: string, b: string): string => mfrac(mrow(mi('d'), a), mrow(mi('d'), b));

/** (a)² */
export const squared = (inner: string): string => msup(mrow(mo('('), inner, mo(')')), mn(2));

/**
 * A matrix in brackets from a row-major array of `rows` x `cols` numbers; `testId` marks the table
 * (its rows and cells are mtr / mtd, so a test reads the numbers back).
 */
export function matrix(
  values: ArrayLike<number>,
  rows: number,
  cols: number,
  testId = '',
  digits = 6,
): string {
  let body = '';
  for (let r = 0; r < rows; r++) {
    let cells = '';
    for (let c = 0; c < cols; c++) cells += `<mtd>${mn(values[r * cols + c]!, digits)}</mtd>`;
    body += `<mtr>${cells}</mtr>`;
  }
  const id = testId ? ` data-testid="${esc(testId)}"` : '';
  return `<mtable class="bracketed"${id}>${body}</mtable>`;
}

/**
 * A column vector of formulas in brackets. The brackets of matrices and vectors are drawn by CSS
 * (`mtable.bracketed` in style.css) rather than as stretchy <mo> fences: stretching needs a font with
 * an OpenType MATH table, which many projector laptops lack, and unstretched fences look broken.
 */
export function column(entries: string[]): string {
  return `<mtable class="bracketed">${entries.map((e) => `<mtr><mtd>${e}</mtd></mtr>`).join('')}</mtable>`;
}

/**
 * A display formula, in a box that scrolls sideways when the formula is wider than the panel (long
 * numbers on a phone) instead of widening the page.
 */
export function math(content: string, label = ''): string {
  const aria = label ? ` aria-label="${esc(label)}"` : '';
  return `<div class="math-scroll"><math display="block"${aria}>${content}</math></div>`;
}

/** An inline formula. */
export function inline(content: string): string {
  return `<math>${content}</math>`;
}

/** Joins terms with a sign-aware plus: a + b, a − 3 (for a negative b shown as a number). */
export function sum(terms: string[]): string {
  return terms.join(mo('+'));
}
