/**
 * How numbers are written on screen in the page's language: the decimal separator (a comma in German)
 * and, with it, the separator between a vector's entries ("(1,5; 2)"). Number fields read both the
 * comma and the point in a comma language. Exports, copies and the link keep the CLI's formats (a
 * point): only what people read on the page, and what they type, follow the language.
 */

/** Whether the page's language writes a decimal comma (main.ts sets it before the app starts). */
export const numberLocale = { comma: false };

/** A number's text as the screen writes it (`1.5` → `1,5` in a comma language). */
export function localDecimal(text: string): string {
  return numberLocale.comma ? text.replace(/\./g, ',') : text;
}
