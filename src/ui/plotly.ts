/**
 * The one place that loads Plotly. Every chart gets the library from here: `loadPlotly()` starts (once)
 * a dynamic import of the partial bundle `plotly.js-basic-dist-min` (scatter, bar and pie traces, SVG
 * only: 415 kB gzip against 1,449 kB for the full build), which Vite puts in a chunk of its own, so the
 * page's own script stays small, paints at once and starts the solver worker while Plotly downloads
 * and parses. `plotlyNow()` gives the loaded library synchronously (null until then), for the render loop.
 *
 * A trace type the bundle lacks is drawn silently as `scatter` by Plotly, so every trace type the app
 * draws is listed in TRACE_TYPES_USED and checked against the bundle's registry once it has loaded
 * (`missingTraceTypes`); a chart that adds a new type adds it there (a browser test holds the list to
 * what the charts really draw).
 */
import type PlotlyModule from 'plotly.js-dist-min';

export type PlotlyApi = typeof PlotlyModule;

/** Every trace type the app's charts draw. */
export const TRACE_TYPES_USED: readonly string[] = ['scatter'];

/**
 * Set before the first chart loads on a page in another language (translate.ts): the library as the
 * charts get it, with each figure's words translated on the way in.
 */
export const plotlyHook: { wrap: ((api: PlotlyApi) => PlotlyApi) | null } = { wrap: null };

let loading: Promise<PlotlyApi> | null = null;
let loaded: PlotlyApi | null = null;

/**
 * The Plotly library, loaded on first call (later calls share the same promise). A failed load (the
 * chunk could not be fetched) is forgotten, so calling again retries. Rejects, with a message naming
 * them, when the bundle lacks a trace type the app draws.
 */
export function loadPlotly(): Promise<PlotlyApi> {
  loading ??= import('plotly.js-basic-dist-min')
    .then((m) => {
      // The bundle is UMD: Vite hands it over as the default export.
      const api = ((m as { default?: PlotlyApi }).default ?? m) as PlotlyApi;
      const missing = missingTraceTypes(api, TRACE_TYPES_USED);
      if (missing.length > 0)
        throw new Error(`the chart library lacks the trace type(s) ${missing.join(', ')}`);
      loaded = plotlyHook.wrap?.(api) ?? api;
      return loaded;
    })
    .catch((e: unknown) => {
      loading = null;
      throw e;
    });
  return loading;
}

/** The loaded library, or null while it loads (or after it failed to). */
export function plotlyNow(): PlotlyApi | null {
  return loaded;
}

/** The trace types registered in a loaded Plotly (its plot schema's `traces`). */
export function registeredTraceTypes(api: PlotlyApi): string[] {
  const schema = (api as unknown as { PlotSchema?: { get(): { traces?: Record<string, unknown> } } })
    .PlotSchema;
  return Object.keys(schema?.get().traces ?? {});
}

/** The types of `used` that `api` has not registered (empty when all are there). */
export function missingTraceTypes(api: PlotlyApi, used: readonly string[]): string[] {
  const have = new Set(registeredTraceTypes(api));
  return used.filter((t) => !have.has(t));
}
