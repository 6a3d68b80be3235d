/**
 * What a chart area shows before its chart can be drawn: "Loading charts…" while the Plotly chunk
 * loads (src/ui/plotly.ts), and, when it could not be loaded, one line saying so with a Retry button,
 * so a blank rectangle never has to be explained. The rest of the page (fields, table, readout, the
 * solver) works meanwhile. Removed once the library is there; the charts then draw themselves.
 */
export class ChartLoading {
  private readonly boxes: HTMLElement[];

  constructor(
    charts: readonly HTMLElement[],
    private readonly retry: () => void,
  ) {
    this.boxes = charts.map((chart) => {
      const box = document.createElement('div');
      box.className = 'chart-status';
      box.dataset.testid = 'chart-status';
      box.setAttribute('role', 'status');
      chart.appendChild(box);
      return box;
    });
    this.loading();
  }

  loading(): void {
    for (const box of this.boxes) {
      box.replaceChildren(document.createTextNode('Loading charts…'));
      box.classList.remove('failed');
    }
  }

  failed(reason: string): void {
    for (const box of this.boxes) {
      const text = document.createElement('span');
      text.textContent = `The charts could not be loaded (${reason}). The solver, fields and table still work.`;
      const button = document.createElement('button');
      button.type = 'button';
      button.textContent = 'Retry';
      button.addEventListener('click', () => {
        this.loading();
        this.retry();
      });
      box.replaceChildren(text, button);
      box.classList.add('failed');
    }
  }

  done(): void {
    for (const box of this.boxes) box.remove();
  }
}
