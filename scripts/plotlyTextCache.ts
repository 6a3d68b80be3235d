// A build step for Plotly's text-measurement cache (issue 10 §5: the main thread's heap grew ~1 MB per
// minute while dragging). Plotly's Drawing.bBox remembers the bounding box of every label it measures in
// `Drawing.savedBBoxes`, keyed by the label's text and style and, for a label drawn with a transform (every
// axis tick label), its pixel position: "10<sup>−15</sup>…font-size: 16.25px…~63~5.6875~translate(0,147.42)".
// While the arc or the convergence history moves, the axes' ranges move and each redraw puts the ticks at
// new positions, so each redraw adds new keys; the cache is emptied only when it reaches 10,000 entries,
// about 5 MB of strings at the app's label styles (heap snapshots, bench/ui-heap.bench.ts: 99 % of the
// strings allocated during a soak and still alive were retained by savedBBoxes). Plotly does not export
// Drawing, so the app cannot empty it; this Vite plugin lowers the cap in the bundle instead. A cleared
// cache only costs re-measuring the labels of the next redraw.
import type { Plugin } from 'vite';

/** Entries the cache keeps before Plotly empties it (its own cap is 10,000): ~0.5 MB at ~450 bytes each. */
export const PLOTLY_TEXT_CACHE_CAP = 1000;

/**
 * The cache's declaration in the minified bundle (Plotly 4.1.2: `savedBBoxes={};var $g=0,Ire=1e4;`), also
 * as the dev server's dependency pre-bundler reprints it (with spaces).
 */
const CAP_SITE = /(\.savedBBoxes\s*=\s*\{\};\s*var [\w$]+\s*=\s*0,\s*[\w$]+\s*=\s*)(?:1e4|10000);/g;

/**
 * The bundle's code with the text cache's cap set to `cap`. Throws when the declaration is not found
 * exactly once (a Plotly upgrade changed it: look at Drawing.bBox in the new bundle and update CAP_SITE).
 */
export function capPlotlyTextCache(code: string, cap: number = PLOTLY_TEXT_CACHE_CAP): string {
  const sites = code.match(CAP_SITE)?.length ?? 0;
  if (sites !== 1)
    throw new Error(
      `Plotly's text-measurement cache (Drawing.savedBBoxes, capped at 1e4) was found ${sites} times, expected once: update scripts/plotlyTextCache.ts for this Plotly version`,
    );
  return code.replace(CAP_SITE, `$1${cap};`);
}

/** Vite plugin: applies capPlotlyTextCache to the Plotly bundle the app imports. */
export function plotlyTextCachePlugin(): Plugin {
  return {
    name: 'plotly-text-cache-cap',
    transform(code, id) {
      // The package's file in a build; Vite's pre-bundled copy of it in the dev server.
      const file = id.split('?')[0]!;
      if (!/plotly\.js-basic-dist-min[\\/]plotly-basic\.min\.js$|plotly__js-basic-dist-min\.js$/.test(file))
        return null;
      return { code: capPlotlyTextCache(code), map: null };
    },
  };
}
