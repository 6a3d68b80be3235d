/**
 * How numbers are written on screen in the page's language: the decimal separator (a comma in German)
 * and, with it, the separator between a vector's entries ("(1,5; 2)"). Number fields read both the
 * comma and the point in a comma language. Exports, copies and the link keep the CLI's formats (a
 * point): only what people read on the page, and what they type, follow the language.
 */

/** The page's language and whether it writes a decimal comma (main.ts sets them before the app starts). */
export const numberLocale = { comma: false, lang: 'en' };

/** A number's text as the screen writes it (`1.5` → `1,5` in a comma language). */
export function localDecimal(text: string): string {
  return numberLocale.comma ? text.replace(/\./g, ',') : text;
}

/** A count with the language's digit groups (33,489 in English, 33.489 in German). */
export function formatCount(n: number): string {
  return n.toLocaleString(numberLocale.lang);
}
