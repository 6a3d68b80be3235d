/**
 * The page in another language, from one catalogue file per language (src/ui/i18n/<lang>.ts, loaded
 * only for that language): English is the page's own words (the catalogue's keys, as in gettext, so
 * English needs no file and costs the page nothing), and a catalogue maps each English text to its
 * translation, exactly or as a pattern with placeholders ("Live · iteration {n}").
 *
 * The words are translated where they appear: every text node, title, aria-label and placeholder of
 * the page, now and whenever a view writes one (a MutationObserver; domPatch.ts's writers translate
 * at the write, through words.ts), so a view keeps writing English and no view needs to know the
 * language. A chart's words (axis titles, legend entries, hover templates and labels, annotations,
 * Plotly's own tool tips) are translated in the figure on its way to the library (plotlyHook), and
 * its numbers take the language's separators. Text areas (copied snippets) are left as they are:
 * what a copy or an export says is in the CLI's words and formats.
 * A placeholder's text is translated too when the catalogue has it as a whole text ("Gradient by
 * {how}" with how = "adjoint"). Adding a language: copy i18n/de.ts to i18n/<lang>.ts and translate
 * its values.
 */
import type { Config, Data, Layout } from 'plotly.js-dist-min';
import { plotlyHook } from './plotly.ts';
import type { PlotlyApi } from './plotly.ts';
import { words } from './words.ts';

/** A language's words: English text → translation. */
export interface Catalogue {
  /** The BCP 47 code the page's `lang` attribute takes ('de'). */
  lang: string;
  /** Whole texts (trimmed, inner white space as one space). */
  strings: Record<string, string>;
  /** Texts with parts that vary: `{name}` matches any text, which the translation repeats as `{name}`. */
  patterns?: Record<string, string>;
  /**
   * The chart library's own words that the charts show (the mode bar's tool tips, its notices), as
   * Plotly's locale dictionary: registered through the charts' config, so none of Plotly's locale
   * bundles is loaded.
   */
  plotly?: Record<string, string>;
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

/** A number as the CLI and the worker write it (a point, maybe an exponent), maybe with its unit ("7.87 MB", "1.5×"). */
const NUMBER = /^[−-]?\d+(\.\d+)?(e[+-]?\d+)?(×| [A-Za-zµ]{1,3})?$/;
/** A whole number in the core's digit groups ("483,840", "48,200 MB": toLocaleString('en-US')), in a `{group…}` part. */
const GROUPED = /^\d{1,3}(,\d{3})+( [A-Za-z]{1,3})?$/;

/**
 * A function that gives a text's translation, or null when the catalogue has none. A pattern's parts
 * are translated in turn (exactly or by another pattern), and a number among them takes the decimal
 * comma when `comma` (the worker's sentences write numbers with a point), except a part named
 * `{count…}`, which the page wrote in its own digit groups already (formatCount: 33.489 in German).
 * A part named `{list…}` is a comma-separated list whose items are translated one by one, and one
 * named `{code…}` is the scenario format's own words (field names, a system's id, a list of known
 * values), left as written; one named `{group…}` is a whole number in the core's digit groups
 * ("483,840"), which takes the language's groups with `comma` ("483.840").
 */
export function translator(cat: Catalogue, comma = false): (text: string) => string | null {
  const exact = new Map(Object.entries(cat.strings));
  // The most specific pattern first: the one with the most fixed text ("step {k} of {n}" before "step {k}").
  const patterns = Object.entries(cat.patterns ?? {})
    .map(([from, to]) => ({ ...compile(from, to), fixed: from.replace(/\{\w+\}/g, '').length }))
    .sort((a, b) => b.fixed - a.fixed);
  const number = (v: string, name: string): string | null =>
    NUMBER.test(v)
      ? comma && !name.startsWith('count')
        ? v.replace('.', ',')
        : v
      : name.startsWith('group') && GROUPED.test(v)
        ? comma
          ? v.replaceAll(',', '.')
          : v
        : null;
  // A part named `{list…}` is a list "a, b, c" (bodies, contacts, steps): each item is translated in
  // turn, and the list only when every item is (else it stays as it was written).
  const list = (v: string): string | null => {
    const items = v.split(', ').map((x) => word(x)?.trim() ?? number(x, 'list'));
    return items.every((x) => x !== null) ? items.join(', ') : null;
  };
  const part = (v: string, name: string): string =>
    name.startsWith('code')
      ? v
      : ((name.startsWith('list') ? list(v) : null) ?? word(v)?.trim() ?? number(v, name) ?? v);
  const word = (text: string): string | null => {
    const key = text.trim().replace(/\s+/g, ' ');
    if (key === '' || !/[A-Za-z]/.test(key)) return null;
    let out = exact.get(key);
    if (out === undefined)
      for (const p of patterns) {
        const m = p.re.exec(key);
        if (!m) continue;
        out = p.names.reduce((acc, name, i) => acc.replaceAll(`{${name}}`, part(m[i + 1]!, name)), p.to);
        break;
      }
    if (out === undefined) return null;
    // The white space around the text stays (it separates it from its neighbours).
    const lead = /^\s*/.exec(text)![0];
    const trail = /\s*$/.exec(text)![0];
    return `${lead}${out}${trail}`;
  };
  return word;
}

/** Plotly's attributes of a trace that people read (and `name`, when the trace may be in a legend). */
const TRACE_WORDS = ['hovertemplate', 'text', 'hovertext'] as const;

/**
 * The library with every figure's words translated on the way in (the views' own figures are not
 * touched: they keep diffing in English) and its numbers in the language's separators.
 */
export function translatedPlotly(api: PlotlyApi, cat: Catalogue, comma: boolean): PlotlyApi {
  const word = translator(cat, comma);
  const one = (v: unknown): unknown => (typeof v === 'string' ? (word(v) ?? v) : v);
  // A string or an array of them; the same array when nothing in it changes.
  const some = (v: unknown): unknown => {
    if (!Array.isArray(v)) return one(v);
    let changed = false;
    const out = v.map((x) => {
      const t = one(x);
      if (t !== x) changed = true;
      return t;
    });
    return changed ? out : v;
  };
  const title = (t: unknown): unknown =>
    typeof t === 'string'
      ? one(t)
      : t && typeof t === 'object'
        ? { ...t, text: one((t as { text?: unknown }).text) }
        : t;
  const trace = (d: Data): Data => {
    const r = d as Record<string, unknown>;
    let out: Record<string, unknown> | null = null;
    const keys: string[] = [...TRACE_WORDS];
    // A trace left out of the legend keeps its name: the views find their traces by it.
    if (r.showlegend !== false) keys.push('name');
    for (const k of keys) {
      if (r[k] === undefined) continue;
      const t = some(r[k]);
      if (t !== r[k]) (out ??= { ...r })[k] = t;
    }
    return out ?? d;
  };
  const layout = (l: Partial<Layout> | undefined): Partial<Layout> => {
    const out: Record<string, unknown> = { ...l };
    if (comma) out.separators = ',.';
    for (const [k, v] of Object.entries(out)) {
      if (k === 'title') out[k] = title(v);
      else if (/^[xy]axis\d*$/.test(k) && v && typeof v === 'object') {
        const axis = v as { title?: unknown };
        if (axis.title !== undefined) out[k] = { ...axis, title: title(axis.title) };
      }
    }
    if (Array.isArray(out.annotations))
      out.annotations = (out.annotations as Record<string, unknown>[]).map((a) => ({
        ...a,
        text: one(a.text),
      }));
    return out as Partial<Layout>;
  };
  // Plotly's own words (the mode bar's tool tips) come from a locale's dictionary; a chart keeps its
  // config object, so its translated copy is made once (Plotly.react redraws all when a config changes).
  const configs = new WeakMap<object, Partial<Config>>();
  const locale = { locale: cat.lang, locales: { [cat.lang]: { dictionary: cat.plotly ?? {} } } };
  const config = (c: Partial<Config> = {}): Partial<Config> => {
    let out = configs.get(c);
    if (!out) configs.set(c, (out = { ...c, ...locale } as Partial<Config>));
    return out;
  };
  const wrapped = Object.create(api) as PlotlyApi;
  const react = (gd: HTMLElement, data: Data[], l?: Partial<Layout>, c?: Partial<Config>) =>
    api.react(gd, data.map(trace), layout(l), config(c));
  wrapped.react = react as PlotlyApi['react'];
  wrapped.newPlot = react as PlotlyApi['newPlot'];
  wrapped.restyle = ((gd: HTMLElement, update: Record<string, unknown>, indices?: number[]) => {
    const out: Record<string, unknown> = { ...update };
    for (const k of TRACE_WORDS)
      if (Array.isArray(out[k])) out[k] = (out[k] as unknown[]).map(some);
      else if (out[k] !== undefined) out[k] = some(out[k]);
    return api.restyle(gd, out, indices);
  }) as PlotlyApi['restyle'];
  return wrapped;
}

/**
 * Translates the page now and whatever its views write from now on, and the charts drawn from now on
 * (call it before the first chart loads the library); `comma`: the language writes a decimal comma.
 */
export function translatePage(cat: Catalogue, comma = false, root: HTMLElement = document.body): void {
  const word = translator(cat, comma);
  words.text = word;
  plotlyHook.wrap = (api) => translatedPlotly(api, cat, comma);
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
    } else if (n.nodeType === Node.DOCUMENT_FRAGMENT_NODE) {
      for (const c of Array.from(n.childNodes)) visit(c);
    } else if (n.nodeType === Node.ELEMENT_NODE) {
      const el = n as Element;
      if (el.closest(SKIPPED)) return;
      attributes(el);
      for (const c of Array.from(el.childNodes)) visit(c);
    }
  };
  words.tree = visit;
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
