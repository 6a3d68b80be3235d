/**
 * "Save PNG" and "Save SVG" buttons for a Plotly chart, for slides: the PNG at 2× the chart's size on
 * screen, the SVG as vectors, each named after the scenario and the iteration shown (Plotly's
 * downloadImage, which the mode bar's faint camera also uses). One call per chart:
 *
 *   addFigureButtons(actionsRow, chartDiv, 'landscape', () => figureName(store, 'landscape'));
 */
import type { Data, Layout } from 'plotly.js-dist-min';
import { plotlyNow } from '../plotly.ts';
import { slug } from '../files.ts';
import type { AppStore } from '../store.ts';

/** Pixel ratio of saved PNGs: sharp on a projector or a 4K slide. */
export const FIGURE_SCALE = 2;

/** "lecture-example-trajectory-iteration-12": scenario, chart and the iteration on screen. */
export function figureName(store: AppStore, chart: string): string {
  const it = store.frame?.iteration;
  return `${slug(store.scenario.name)}-${chart}${it === undefined ? '' : `-iteration-${it}`}`;
}

/** A figure to save instead of the chart as drawn: its traces and layout (Plotly.toImage takes one). */
export interface SavedFigure {
  data: Data[];
  layout: Partial<Layout>;
}

/**
 * Appends the two buttons to `container`. `what` names the chart in the buttons' titles ("the
 * trajectory chart"); `name` gives the file name without extension; `onError` reports a failure;
 * `figure`, when given, makes the figure saved from the one drawn (the main chart adds a legend for
 * every trace it shows: on a slide there is no page legend beside it), null to save it as drawn.
 */
export function addFigureButtons(
  container: HTMLElement,
  chart: HTMLElement,
  what: string,
  name: () => string,
  onError: (message: string) => void = (m) => console.error(m),
  figure?: () => SavedFigure | null,
): HTMLButtonElement[] {
  const id = chart.dataset.testid ?? chart.id;
  return (['png', 'svg'] as const).map((format) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'figure-button';
    b.textContent = `Save ${format.toUpperCase()}`;
    b.dataset.testid = `${id}-save-${format}`;
    // The accessible name starts with the visible text (WCAG 2.5.3, label in name).
    const help =
      format === 'png'
        ? `Save PNG: ${what} as an image at ${FIGURE_SCALE}× its size on screen (for slides)`
        : `Save SVG: ${what} as a vector image`;
    b.title = help;
    b.setAttribute('aria-label', help);
    b.addEventListener('click', () => {
      const width = Math.max(1, Math.round(chart.clientWidth));
      const height = Math.max(1, Math.round(chart.clientHeight));
      const Plotly = plotlyNow();
      if (!Plotly) {
        onError('The chart library is still loading: save the figure again in a moment.');
        return;
      }
      const saved = figure?.() ?? null;
      // Plotly.toImage draws a figure object in a detached div of the given size, as it does the chart's own.
      const source = saved ?? chart;
      Plotly.downloadImage(source, { format, width, height, scale: FIGURE_SCALE, filename: name() }).catch(
        (e: unknown) =>
          onError(`The figure could not be saved: ${e instanceof Error ? e.message : String(e)}`),
      );
    });
    container.appendChild(b);
    return b;
  });
}
