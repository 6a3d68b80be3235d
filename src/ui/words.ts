/**
 * The page's words in its language, for the code that writes them. English is the page's own words,
 * so this is the identity until a catalogue is chosen; translate.ts (loaded only then) installs its
 * translator here before the app starts, and `setText`, `setAttr` and `patchHtml` (domPatch.ts) write
 * the translation at once, so a view that writes the same English text every frame finds the same
 * translated text on the page and writes nothing (a MutationObserver catches every other write).
 */
export const words: {
  /** A text's translation, or null when the catalogue has none (or the page is English). */
  text: ((text: string) => string | null) | null;
  /** Translates a detached tree's texts and attributes in place. */
  tree: ((node: Node) => void) | null;
} = { text: null, tree: null };

/** `text` in the page's language: itself on an English page or without a catalogue entry. */
export function tr(text: string): string {
  return words.text?.(text) ?? text;
}
