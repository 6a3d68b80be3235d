/**
 * The main chart's way in, in the page's own script. Its code (mainChart.ts, with the lesson's traces,
 * the figure diff and the in-place moves of its SVG) draws only with the chart library, which is a
 * chunk of its own that every first paint waits for: so the chart's code is a chunk too, fetched at
 * once beside the library (`load`, from App.loadCharts) and drawing from the first frame both are
 * there. Until then `draw` draws nothing, as MainChart's own does before the library has come; a
 * chunk that cannot be fetched fails the charts' load, which the chart areas say with a Retry button.
 */
import type { AppStore } from '../store.ts';
import { ChartLegend } from './chartLegend.ts';
import type { MainChart } from './mainChart.ts';

export class LazyMainChart {
  private chart: MainChart | null = null;
  private loading: Promise<MainChart> | null = null;
  private readonly legend: ChartLegend | null;

  /** `legend`: the page's legend list under the chart, kept to what the figure draws (chartLegend.ts). */
  constructor(
    readonly el: HTMLElement,
    private readonly store: AppStore,
    legend: HTMLElement | null = null,
  ) {
    this.legend = legend ? new ChartLegend(legend) : null;
  }

  /** The chart's code, fetched once (a failed fetch is forgotten, so calling again retries). */
  load(): Promise<MainChart> {
    this.loading ??= import('./mainChart.ts').then(
      (m) => {
        this.chart ??= new m.MainChart(this.el, this.store);
        return this.chart;
      },
      (e: unknown) => {
        this.loading = null;
        throw e;
      },
    );
    return this.loading;
  }

  /** The chart once its code is there, else null. */
  get now(): MainChart | null {
    return this.chart;
  }

  /** MainChart.draw, or null (nothing drawn) while its code is on its way. */
  draw(now?: number): Promise<unknown> | null {
    const chart = this.chart;
    if (!chart) return null;
    const drawn = chart.draw(now);
    const keys = chart.drawnLegendKeys();
    if (keys && this.legend) this.legend.show(keys);
    return drawn;
  }

  /** Forget the view so the next draw fits afresh (nothing to forget before the first draw). */
  refit(): void {
    this.chart?.refit();
  }

  get busy(): boolean {
    return this.chart?.busy ?? false;
  }

  get owesDraw(): boolean {
    return this.chart?.owesDraw ?? false;
  }

  /** Its Plotly calls so far (the benchmark's and the browser tests' count). */
  get plotlyCalls(): number {
    return this.chart?.plotlyCalls ?? 0;
  }
}
