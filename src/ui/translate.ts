/**
 * The page in another language, from one catalogue file per language (src/ui/i18n/<lang>.ts, loaded
 * only for that language): English is the page's own words (the catalogue's keys, as in gettext, so
 * English needs no file and costs the page nothing), and a catalogue maps each English text to its
 * translation, exactly or as a pattern with placeholders ("Live · iteration {n}").
 *
 * The words are translated where they appear: every text node, title, aria-label and placeholder of
 * the page, now and whenever a view writes one (a MutationObserver), so a view keeps writing English
 * and no view needs to know the language. Charts (Plotly's SVG) and text areas are left as they are:
 * what a chart or a copied snippet says is the export's, in the CLI's words and formats.
 * Adding a language: copy i18n/de.ts to i18n/<lang>.ts and translate its values.
 */

/** A language's words: English text → translation. */
export interface Catalogue {
  /** The BCP 47 code the page's `lang` attribute takes ('de'). */
  lang: string;
  /** Whole texts (trimmed, inner white space as one space). */
  strings: Record<string, string>;
  /** Texts with parts that vary: `{name}` matches any text, which the translation repeats as `{name}`. */
  patterns?: Record<string, string>;
}

const ATTRIBUTES = ['title', 'aria-label', 'placeholder'] as const;

/** Elements whose words are not the page's to translate. */
const SKIPPED = 'script, style, textarea, .js-plotly-plot, [data-no-translate]';

interface Pattern {
  re: RegExp;
  names: string[];
  to: string;
}

function compile(from: string, to: string): Pattern {
  const names = [...from.matchAll(/\{(\w+)\}/g)].map((m) => m[1]!);
  const parts = from.split(/\{\w+\}/).map((p) => p.replace(/[.*+?^${}()|[\]\\]/g, '\\$&'));
  return { re: new RegExp(`^${parts.join('(.+?)')}$`), names, to };
}

/** A function that gives a text's translation, or null when the catalogue has none. */
export function translator(cat: Catalogue): (text: string) => string | null {
  const exact = new Map(Object.entries(cat.strings));
  const patterns = Object.entries(cat.patterns ?? {}).map(([from, to]) => compile(from, to));
  return (text) => {
    const key = text.trim().replace(/\s+/g, ' ');
    if (key === '' || !/[A-Za-z]/.test(key)) return null;
    let out = exact.get(key);
    if (out === undefined)
      for (const p of patterns) {
        const m = p.re.exec(key);
        if (!m) continue;
        out = p.names.reduce((acc, name, i) => acc.replaceAll(`{${name}}`, m[i + 1]!), p.to);
        break;
      }
    if (out === undefined) return null;
    // The white space around the text stays (it separates it from its neighbours).
    const lead = /^\s*/.exec(text)![0];
    const trail = /\s*$/.exec(text)![0];
    return `${lead}${out}${trail}`;
  };
}

/** Translates the page now and whatever its views write from now on. */
export function translatePage(cat: Catalogue, root: HTMLElement = document.body): void {
  const word = translator(cat);
  document.documentElement.lang = cat.lang;
  const title = word(document.title);
  if (title !== null) document.title = title;
  const attributes = (el: Element): void => {
    for (const a of ATTRIBUTES) {
      const v = el.getAttribute(a);
      if (!v) continue;
      const t = word(v);
      if (t !== null && t !== v) el.setAttribute(a, t);
    }
  };
  const visit = (n: Node): void => {
    if (n.nodeType === Node.TEXT_NODE) {
      if (n.parentElement?.closest(SKIPPED)) return;
      const v = n.nodeValue ?? '';
      const t = word(v);
      if (t !== null && t !== v) n.nodeValue = t;
    } else if (n.nodeType === Node.ELEMENT_NODE) {
      const el = n as Element;
      if (el.closest(SKIPPED)) return;
      attributes(el);
      for (const c of Array.from(el.childNodes)) visit(c);
    }
  };
  visit(root);
  new MutationObserver((records) => {
    for (const r of records) {
      if (r.type === 'characterData') visit(r.target);
      else if (r.type === 'attributes') {
        if (!(r.target as Element).closest(SKIPPED)) attributes(r.target as Element);
      } else for (const n of Array.from(r.addedNodes)) visit(n);
    }
  }).observe(root, {
    subtree: true,
    childList: true,
    characterData: true,
    attributes: true,
    attributeFilter: [...ATTRIBUTES],
  });
}
