/**
 * When a chart whose SVG was moved in place (plotlyInPlace.ts) lets Plotly catch up with a real call,
 * the "sync". Plotly's own copy of the figure serves only three things. Two happen under the pointer:
 * its hover, and its zoom and pan. The third is its redraw when the chart's element changes size:
 * with `responsive`, Plotly watches the element with a ResizeObserver and redraws from that copy
 * 100 ms after a change of more than a pixel.
 *
 * So the sync (a long task at N = 100,000) waits for one of them:
 *  - the pointer resting over the chart for SYNC_INTERVAL_MS. A pointer crossing the chart on its way
 *    to a target's handle makes no sync, because the press there would wait behind it.
 *  - a new size of the element, at once. The sync then lands before Plotly's own redraw, which draws
 *    the data as it is.
 * One gate per chart, made with the chart. `behind` says whether the chart's SVG is ahead of Plotly's
 * copy. `wake` asks for a draw: the pointer's arrival or a resize is no change of the store.
 */
import { SYNC_INTERVAL_MS } from './settings.ts';

/** More than this change of the element's width or height (px) makes Plotly redraw (its own rule). */
const RESIZE_PX = 1;

export class PlotlySyncGate {
  /** When the pointer came over the chart (performance.now ms), or null while it is elsewhere. */
  private pointerSince: number | null = null;
  /** The element changed size while Plotly was behind: the sync is due at once. */
  private resizedBehind = false;
  /** The element's size last seen (px), null before the first observation. */
  private size: { width: number; height: number } | null = null;

  constructor(el: HTMLElement, behind: () => boolean, wake: () => void) {
    // Made when the chart's chunk arrives: the pointer may be over the chart already.
    if (el.matches(':hover')) this.pointerSince = performance.now();
    el.addEventListener('pointerenter', () => {
      this.pointerSince = performance.now();
      if (behind()) wake();
    });
    el.addEventListener('pointerleave', () => (this.pointerSince = null));
    // Measured as Plotly measures it (the element's offset size), so both see the same changes.
    new ResizeObserver(() => {
      const now = { width: el.offsetWidth, height: el.offsetHeight };
      const was = this.size;
      this.size = now;
      if (!was) return; // the first observation: the size Plotly drew at
      const changed =
        Math.abs(now.width - was.width) > RESIZE_PX || Math.abs(now.height - was.height) > RESIZE_PX;
      if (!changed || !behind()) return;
      this.resizedBehind = true;
      wake();
    }).observe(el);
  }

  /** Whether the pointer is over the chart (hover, zoom and pan can be used now). */
  get pointerOver(): boolean {
    return this.pointerSince !== null;
  }

  /** Whether the element changed size while Plotly was behind (the sync is due at once). */
  get resized(): boolean {
    return this.resizedBehind;
  }

  /** Whether a chart that is behind should sync now: after a resize, or with the pointer rested. */
  due(now: number): boolean {
    return this.resizedBehind || (this.pointerSince !== null && now - this.pointerSince >= SYNC_INTERVAL_MS);
  }

  /** Whether frames are owed on the way to `due` (a resize not yet synced, or the pointer resting). */
  get pending(): boolean {
    return this.resizedBehind || this.pointerSince !== null;
  }

  /** A Plotly call drew the chart's data: Plotly is no longer behind. */
  synced(): void {
    this.resizedBehind = false;
  }
}
