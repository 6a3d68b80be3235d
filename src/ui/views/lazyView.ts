/**
 * A view whose code is in a chunk of its own. The page's own script holds what the first
 * paint needs (the chart, the readout, the fields, the table); views shown further down or only on
 * demand (the lesson panel, the loss landscape, the discontinuity lab, the keyframe panel) are built
 * from a dynamic `import()` when they are first wanted, or after the first chart has been drawn
 * (`App.prefetchViews`, app.ts), whichever comes first. Until then their slot says "Loading …" and, when the
 * chunk cannot be fetched, one line saying so with a Retry button (the same status box as the charts',
 * chartLoading.ts); the rest of the page keeps working. Everything such a view shows is read from the
 * store, so whatever happened before it arrived (a lesson step chosen by key, a lab opened) is drawn
 * when it does.
 */
import { ChartLoading } from './chartLoading.ts';

export interface LazyViewOptions<T> {
  /** Where the view puts its card; the loading state and a failure are said here too. */
  slot: HTMLElement;
  /** The view's name in the status lines, e.g. 'the lesson'. */
  what: string;
  /** Loads the view's chunk and builds it, e.g. `() => import('./lessonPanel.ts').then((m) => new m.LessonPanel(…))`. */
  create: () => Promise<T>;
  /** Called once, when the view has been built (anything besides drawing: the app asks for a frame itself). */
  ready?: (view: T) => void;
  /** Say "Loading …" in the slot from the start (a slot that is on the page before anything is asked). */
  statusAtStart?: boolean;
  /** Class of the status box: 'card view-status' (default, a card of its own) or 'view-status' (in a card). */
  statusClass?: string;
  /** Load as soon as the slot comes on screen (an IntersectionObserver), not only when asked. */
  whenVisible?: boolean;
  /** After a failure, a Close button beside Retry calls this (a box that covers the chart). */
  close?: () => void;
}

/**
 * The reason in a failure's one line: a chunk that could not be fetched is said in words (the
 * browser's message is a long URL); anything else by its message, clipped.
 */
export function failureReason(e: unknown): string {
  const message = e instanceof Error ? e.message : String(e);
  if (/dynamically imported module|Importing a module script failed|error loading dynamically/i.test(message))
    return 'its file could not be fetched';
  return message.length > 160 ? `${message.slice(0, 159)}…` : message;
}

export class LazyView<T> {
  private built: T | null = null;
  private pending: Promise<T | null> | null = null;
  private status: ChartLoading | null = null;

  constructor(private readonly opts: LazyViewOptions<T>) {
    if (opts.statusAtStart) this.showStatus();
    if (opts.whenVisible) {
      const seen = new IntersectionObserver((entries) => {
        if (!entries.some((e) => e.isIntersecting)) return;
        seen.disconnect();
        void this.load();
      });
      seen.observe(opts.slot);
    }
  }

  /** The view once built, else null (callers skip what needs it; the store keeps the state). */
  get now(): T | null {
    return this.built;
  }

  /** Whether the status box (loading or failed) is in the slot. */
  get statusShown(): boolean {
    return this.status !== null;
  }

  /**
   * Starts loading the view (once; after a failure the next call tries again) and resolves with it,
   * or with null when its chunk could not be loaded. `show`: say "Loading …" (and a failure) in the
   * slot; a prefetch passes false and says nothing until the view is asked for.
   */
  load(show = true): Promise<T | null> {
    if (this.built) return Promise.resolve(this.built);
    if (show) this.showStatus();
    if (this.pending) return this.pending;
    this.status?.loading(); // a retry after a failure says "Loading …" again
    this.pending = this.opts.create().then(
      (view) => {
        this.built = view;
        this.status?.done();
        this.status = null;
        this.opts.ready?.(view);
        return view;
      },
      (e: unknown) => {
        this.pending = null;
        console.error(e);
        this.status?.failed(failureReason(e));
        return null;
      },
    );
    return this.pending;
  }

  /** Removes the status box (a closed view that failed to load says nothing more). */
  hideStatus(): void {
    this.status?.done();
    this.status = null;
  }

  private showStatus(): void {
    if (this.status || this.built) return;
    const what = this.opts.what;
    this.status = new ChartLoading(
      [this.opts.slot],
      () => void this.load(true),
      {
        loading: `Loading ${what}…`,
        failed: (reason) =>
          `${what.charAt(0).toUpperCase()}${what.slice(1)} could not be loaded (${reason}). The rest of the page still works.`,
        testid: 'view-status',
        className: this.opts.statusClass ?? 'card view-status',
      },
      this.opts.close ?? null,
    );
  }
}
