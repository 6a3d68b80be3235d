/**
 * What an area shows before the code that fills it has arrived: "Loading charts…" while the Plotly
 * chunk loads (src/ui/plotly.ts), or "Loading the lesson…" while a lazily loaded view's own chunk does
 * (lazyView.ts), and, when it could not be loaded, one line saying so with a Retry button, so a blank
 * rectangle never has to be explained. The rest of the page (fields, table, readout, the solver) works
 * meanwhile. Removed once the code is there; the charts or the view then draw themselves.
 */

/** The words of one loading state: what loads, and what still works when it fails. */
export interface LoadingTexts {
  loading: string;
  failed(reason: string): string;
  /** data-testid of the status boxes. */
  testid: string;
  /** Extra class of the boxes (a view's box sits in the page's flow, a chart's covers the chart). */
  className?: string;
}

export const CHART_LOADING_TEXTS: LoadingTexts = {
  loading: 'Loading charts…',
  failed: (reason) => `The charts could not be loaded (${reason}). The solver, fields and table still work.`,
  testid: 'chart-status',
};

export class ChartLoading {
  private readonly boxes: HTMLElement[];

  constructor(
    charts: readonly HTMLElement[],
    private readonly retry: () => void,
    private readonly texts: LoadingTexts = CHART_LOADING_TEXTS,
    /** Offered beside Retry after a failure when given (a box that covers the chart must be closable). */
    private readonly close: (() => void) | null = null,
  ) {
    this.boxes = charts.map((chart) => {
      const box = document.createElement('div');
      box.className = texts.className ? `chart-status ${texts.className}` : 'chart-status';
      box.dataset.testid = texts.testid;
      box.setAttribute('role', 'status');
      chart.appendChild(box);
      return box;
    });
    this.loading();
  }

  loading(): void {
    for (const box of this.boxes) {
      box.replaceChildren(document.createTextNode(this.texts.loading));
      box.classList.remove('failed');
    }
  }

  failed(reason: string): void {
    for (const box of this.boxes) {
      const text = document.createElement('span');
      text.textContent = this.texts.failed(reason);
      const button = document.createElement('button');
      button.type = 'button';
      button.textContent = 'Retry';
      button.addEventListener('click', () => {
        this.loading();
        this.retry();
      });
      box.replaceChildren(text, button);
      if (this.close) {
        const close = document.createElement('button');
        close.type = 'button';
        close.textContent = 'Close';
        close.addEventListener('click', () => this.close?.());
        box.append(close);
      }
      box.classList.add('failed');
    }
  }

  done(): void {
    for (const box of this.boxes) box.remove();
  }
}
