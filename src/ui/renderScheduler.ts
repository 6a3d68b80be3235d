/**
 * The render scheduler: once per animation frame it hands on input and runs, takes the worker's
 * frames into the store, and draws every view whose topics (topics.ts) are newer than what that view
 * last drew, in the order of the view table (viewTable.ts). The pacing rules are data in the table's
 * rows, not code here:
 *  - at most one Plotly call per animation frame: a 'plotly' row waits a frame when an earlier row
 *    made one (the main chart, first in the table, comes first); two in one frame make a long task;
 *  - each row's pace: least time between its draws when idle and while a target is dragged
 *    (Infinity: not while dragging). Rows that share one `Pace` object share its clock, so they draw
 *    in the same frames (the panels around the chart, ten times a second during a drag);
 *  - a row that is stale but not due may draw a cheap part meanwhile (`between`: the readout's status
 *    line, every frame, so it never shows a stop of the run the next move superseded);
 *  - a view not built yet (a lazy chunk) or hidden (`when`) stays stale and draws once it can.
 * Nothing here touches the DOM or the clock: the clock and the hooks come in, so it runs in Node
 * with a fake clock (tests/unit/renderScheduler.test.ts).
 */
import type { Topic, TopicVersions } from './topics.ts';

/** What every view is to the scheduler. */
export interface Drawable {
  /**
   * Draws from the store. `false` or `null`: nothing could be drawn yet (the chart library is not
   * there), so the view stays stale. A promise: a draw in progress (a rejection is reported).
   */
  draw(now: number): Promise<unknown> | boolean | null | void;
  /** A draw is still in progress: the view is skipped this frame (and, for `holdsFrames`, the frames wait). */
  readonly busy?: boolean;
  /** A later draw is owed though nothing it reads changed (the main chart's deferred sync). */
  readonly owesDraw?: boolean;
  /** Plotly calls made so far, when the view counts them; else every draw of a 'plotly' row is one. */
  readonly plotlyCalls?: number;
}

/** Least time in ms between two draws of a row: when idle, and while a target is dragged. */
export interface Pace {
  idleMs: number;
  draggingMs: number;
}

/** Drawn in every frame its topics changed. */
export const EVERY_FRAME: Pace = { idleMs: 0, draggingMs: 0 };

/** One row of the view table. */
export interface ViewRow {
  /** The view's name (in failure notices and tests). */
  name: string;
  /** The view, or null until its chunk has arrived (lazyView.ts). */
  view: () => Drawable | null;
  /** The store topics it draws from, or 'always': drawn every animation frame (cheap, self-checking). */
  reads: readonly Topic[] | 'always';
  /** What a draw costs: a Plotly call (at most one a frame) or DOM writes. */
  cost: 'plotly' | 'dom';
  every: Pace;
  /** Drawn only while this holds (the table on screen, the lab open); it stays stale meanwhile. */
  when?: () => boolean;
  /** While stale but not due: a cheap partial draw, every frame. */
  between?: (now: number) => void;
  /** While this view is busy, the worker's frames wait in the inbox (the main chart). */
  holdsFrames?: boolean;
  /** How a failed draw is said, e.g. 'The chart' → "The chart could not be drawn: …". */
  what?: string;
}

/** What the scheduler needs from the app. */
export interface SchedulerHost {
  /** Start of a frame: the pointer's move and a pending run are handed on. */
  begin(now: number): void;
  /** Takes the worker's frames into the store (and acknowledges them); returns how many. */
  takeFrames(now: number): number;
  /** End of a frame: metrics, the URL. */
  end(now: number, framesTaken: number): void;
  /** Whether a target is being dragged (the rows' dragging pace applies). */
  dragging(): boolean;
  /** Asks for another animation frame. */
  request(): void;
  /** A draw failed (a bug): said on the page instead of failing silently. */
  failed(row: ViewRow, error: unknown): void;
}

export class RenderScheduler {
  /** The topic version each row has drawn up to (0: never drawn). */
  private readonly drawn = new Map<ViewRow, number>();
  /** When each pace's rows last drew (for the paces that space their draws). */
  private readonly lastDraw = new Map<Pace, number>();

  constructor(
    readonly rows: readonly ViewRow[],
    private readonly versions: TopicVersions,
    private readonly host: SchedulerHost,
  ) {}

  /** Lets the row draw at its next stale frame, whatever its pace (a press that asks for it now). */
  expedite(name: string): void {
    const row = this.rows.find((r) => r.name === name);
    if (row) this.lastDraw.delete(row.every);
  }

  /** One animation frame (the render clock's callback). */
  frame(now: number): void {
    const host = this.host;
    host.begin(now);
    for (const row of this.rows)
      if (row.holdsFrames && row.view()?.busy) {
        // Still drawing the previous frame: what arrived waits for the next animation frame.
        host.request();
        return;
      }
    const taken = host.takeFrames(now);
    const dragging = host.dragging();
    let plotlyCalled = false;
    const paced = new Set<Pace>();
    const due = (p: Pace): boolean => {
      const interval = dragging ? p.draggingMs : p.idleMs;
      return interval <= 0 || now - (this.lastDraw.get(p) ?? -Infinity) >= interval;
    };
    for (const row of this.rows) {
      const view = row.view();
      if (!view) continue; // drawn once it is there (its arrival asks for a frame)
      if (row.reads === 'always') {
        this.draw(row, view, now);
        continue;
      }
      const stale = this.versions.latest(row.reads) > (this.drawn.get(row) ?? 0) || view.owesDraw === true;
      if (!stale || (row.when && !row.when())) continue;
      if (!due(row.every) || view.busy === true || (row.cost === 'plotly' && plotlyCalled)) {
        row.between?.(now);
        host.request();
        continue;
      }
      const seen = this.versions.now;
      const callsBefore = view.plotlyCalls;
      if (!this.draw(row, view, now)) continue;
      this.drawn.set(row, seen);
      if ((dragging ? row.every.draggingMs : row.every.idleMs) > 0) paced.add(row.every);
      if (row.cost === 'plotly')
        plotlyCalled ||= callsBefore === undefined || view.plotlyCalls !== callsBefore;
      if (view.owesDraw === true) host.request();
    }
    for (const p of paced) this.lastDraw.set(p, now);
    host.end(now, taken);
  }

  /**
   * Draws one view; false when it could not draw yet. A draw that throws is reported and counts as
   * drawn: the views after it still draw this frame, and it is not thrown again every frame until
   * what it reads changes.
   */
  private draw(row: ViewRow, view: Drawable, now: number): boolean {
    let result: ReturnType<Drawable['draw']>;
    try {
      result = view.draw(now);
    } catch (e) {
      this.host.failed(row, e);
      return true;
    }
    if (result === false || result === null) return false;
    if (result !== undefined && result !== true) result.catch((e: unknown) => this.host.failed(row, e));
    return true;
  }
}
