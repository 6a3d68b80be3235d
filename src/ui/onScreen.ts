/**
 * What is on screen, and at what size: the observers that tell the store and the worker which views
 * are visible (the landscape and the table cost the worker work only while seen) and that space a
 * resized chart's labels again. Wired once by app.ts.
 */
import type { RunController } from './runController.ts';
import type { AppStore } from './store.ts';
import type { Views } from './viewTable.ts';

export function watchOnScreen(
  store: AppStore,
  runs: RunController,
  views: Views,
  parts: { landscapeSlot: HTMLElement; table: HTMLElement; chart: HTMLElement },
): void {
  // The landscape costs the worker grid simulations: ask for it only while it is on screen (its
  // slot: the card, or the loading state before it; on screen, its chunk is wanted now).
  new IntersectionObserver((entries) => {
    const visible = entries.some((e) => e.isIntersecting);
    if (visible) void views.landscape.load();
    if (visible === store.landscapeVisible) return;
    store.landscapeVisible = visible;
    runs.setLandscapeVisible(visible);
    store.touch('landscape');
  }).observe(parts.landscapeSlot);
  // Watches the table's card, not the table: the table is empty (0 px high) until it is first on
  // screen, so at the page's end it could touch the viewport, fill, and push itself out of view.
  const table = parts.table;
  new IntersectionObserver((entries) => {
    const visible = entries.some((e) => e.isIntersecting);
    if (visible) void views.table.load();
    if (visible === store.tableVisible) return;
    store.tableVisible = visible;
    store.touch('tableWindow');
    runs.sendSensitivityWindow();
  }).observe(table.closest('.table-card') ?? table);
  // A chart that changed size (a notice, the pager, the lesson panel; Plotly follows by itself) has
  // its labels spaced again for its new plot area.
  new ResizeObserver(() => {
    views.handles.position();
    store.touch('chartView');
  }).observe(parts.chart);
  // Presenting, the table's box can change width with no window resize (a lazy view arriving, fonts,
  // the chart sizing itself): the next draw fits the table's page width again (tableFit.ts).
  new ResizeObserver(() => {
    if (store.presenting) store.touch('tableWindow');
  }).observe(table.parentElement ?? table);
}
