/**
 * The page's colour palette: standard, or high contrast for projectors and colour-blind viewers
 * (theme.ts: Paul Tol's high-contrast colours, black text, cividis for a field). Chosen by
 * `palette=contrast` in the link, the settings' checkbox or the key C, and written back into the
 * link's query (`palette=contrast`, none for standard), so Copy link, Embed and a reload keep it.
 * The charts' colours are switched in place (theme.ts setPalette) and every view drawn again; the
 * page's own colours follow the root element's `data-palette` (style.css).
 */
import { PALETTES, palette, setPalette } from './theme.ts';
import type { PaletteName } from './theme.ts';
import { withLaunchParam } from './urlState.ts';

/** Other words a link may use for a palette. */
const ALIASES: Record<string, PaletteName> = {
  contrast: 'contrast',
  'high-contrast': 'contrast',
  high: 'contrast',
  hc: 'contrast',
  standard: 'standard',
  default: 'standard',
  normal: 'standard',
};

/**
 * The link's `palette=` (the query first, then after the scenario in the hash): the palette, or an
 * error sentence for a value that names none (the page then keeps the standard one), or neither.
 */
export function paletteParam(search: string, hash: string): { palette: PaletteName | null; error: string } {
  const q = new URLSearchParams(search.startsWith('?') ? search.slice(1) : search);
  const h = new URLSearchParams(hash.startsWith('#') ? hash.slice(1) : hash);
  const raw = (q.get('palette') ?? h.get('palette'))?.trim();
  if (raw === undefined) return { palette: null, error: '' };
  const p = ALIASES[raw.toLowerCase()];
  if (p) return { palette: p, error: '' };
  return {
    palette: null,
    error: `The link's palette=${raw.slice(0, 40)} is not a palette: the standard colours are shown (palette=${PALETTES.join(' or palette=')}).`,
  };
}

/** Switches the page and its charts to `name`; `redraw` asks every view to draw again. */
export function applyPalette(
  name: PaletteName,
  root: HTMLElement,
  redraw: () => void,
  writeLink = true,
): void {
  setPalette(name);
  if (name === 'standard') delete root.dataset.palette;
  else root.dataset.palette = name;
  for (const box of root.querySelectorAll<HTMLInputElement>('[data-testid="palette-toggle"]'))
    box.checked = name === 'contrast';
  if (writeLink)
    history.replaceState(
      history.state,
      '',
      withLaunchParam(location.href, 'palette', name === 'standard' ? null : name),
    );
  redraw();
}

/** The other palette (the key C and the checkbox switch between the two). */
export function otherPalette(): PaletteName {
  return palette() === 'contrast' ? 'standard' : 'contrast';
}
