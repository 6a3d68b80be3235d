/**
 * The render scheduler's rules (src/ui/renderScheduler.ts), in Node on a fake clock: a view is
 * drawn when a topic it reads is newer than what it last drew, and only then; at most one Plotly call
 * per animation frame, the main chart first; the drag cadences of the panels (PANEL_DRAG_INTERVAL_MS,
 * one clock for all of them) and of the convergence chart (not during a drag); the readout's status
 * line every frame between its paced draws; lazy and hidden views stay stale until they can draw; a
 * busy main chart keeps the worker's frames for the next frame.
 */
import { describe, expect, test } from 'vitest';
import { EVERY_FRAME, RenderScheduler } from '../../src/ui/renderScheduler.ts';
import type { Drawable, Pace, SchedulerHost, ViewRow } from '../../src/ui/renderScheduler.ts';
import {
  CONVERGENCE_DRAG_INTERVAL_MS,
  CONVERGENCE_INTERVAL_MS,
  PANEL_DRAG_INTERVAL_MS,
} from '../../src/ui/settings.ts';
import { TopicVersions } from '../../src/ui/topics.ts';
import type { Topic } from '../../src/ui/topics.ts';

/** A 100 Hz display frame in ms: whole numbers, so the fake clock's times are exact. */
const DISPLAY_MS = 10;

/** A view that records the times it drew; `plotly` counts its calls as a main chart does. */
class FakeView implements Drawable {
  drawnAt: number[] = [];
  busy = false;
  owesDraw = false;
  /** What draw returns (false: nothing could be drawn yet). */
  result: boolean | Promise<unknown> | undefined = undefined;
  plotlyCalls?: number;
  /** Whether a draw makes a Plotly call (for a view that counts them). */
  callsPlotly = true;
  draw(now: number): Promise<unknown> | boolean | undefined {
    this.drawnAt.push(now);
    if (this.plotlyCalls !== undefined && this.callsPlotly) this.plotlyCalls++;
    return this.result;
  }
}

/** The scheduler over fake views, the app's hooks recorded, ticked as requestAnimationFrame would. */
class Harness {
  readonly versions = new TopicVersions();
  now = 0;
  dragging = false;
  requests = 0;
  taken = 0;
  framesWaiting = 0;
  failures: string[] = [];
  readonly scheduler: RenderScheduler;

  constructor(rows: ViewRow[]) {
    const host: SchedulerHost = {
      begin: () => {},
      takeFrames: () => {
        const n = this.framesWaiting;
        this.framesWaiting = 0;
        this.taken += n;
        return n;
      },
      end: () => {},
      dragging: () => this.dragging,
      request: () => this.requests++,
      failed: (row, e) => this.failures.push(`${row.name}: ${String(e)}`),
    };
    this.scheduler = new RenderScheduler(rows, this.versions, host);
  }

  /** One display frame later. */
  tick(): void {
    this.now += DISPLAY_MS;
    this.scheduler.frame(this.now);
  }
}

function row(name: string, view: Drawable | null, reads: Topic[], extra: Partial<ViewRow> = {}): ViewRow {
  return { name, view: () => view, reads, cost: 'dom', every: EVERY_FRAME, ...extra };
}

describe('the render scheduler', () => {
  test('a view draws when a topic it reads changed, once, and not for topics it does not read', () => {
    const table = new FakeView();
    const h = new Harness([row('table', table, ['frame', 'tableWindow'])]);
    h.tick(); // everything starts stale: the first frame draws
    expect(table.drawnAt).toHaveLength(1);
    h.tick();
    expect(table.drawnAt).toHaveLength(1);
    h.versions.touch('lesson');
    h.tick();
    expect(table.drawnAt).toHaveLength(1);
    h.versions.touch('tableWindow');
    h.versions.touch('frame');
    h.tick();
    expect(table.drawnAt).toHaveLength(2);
    h.tick();
    expect(table.drawnAt).toHaveLength(2);
  });

  test('at most one Plotly call per frame: the main chart first, the convergence chart the frame after', () => {
    const chart = new FakeView();
    chart.plotlyCalls = 0;
    const convergence = new FakeView();
    const landscape = new FakeView();
    const h = new Harness([
      row('main chart', chart, ['frame'], { cost: 'plotly', holdsFrames: true }),
      row('convergence', convergence, ['frame'], { cost: 'plotly' }),
      row('landscape', landscape, ['frame'], { cost: 'plotly' }),
    ]);
    h.tick();
    expect([chart.drawnAt.length, convergence.drawnAt.length, landscape.drawnAt.length]).toEqual([1, 0, 0]);
    const requests = h.requests;
    h.tick();
    expect(h.requests).toBeGreaterThan(requests); // the waiting chart asked for its frame
    expect([chart.drawnAt.length, convergence.drawnAt.length, landscape.drawnAt.length]).toEqual([1, 1, 0]);
    h.tick();
    expect([chart.drawnAt.length, convergence.drawnAt.length, landscape.drawnAt.length]).toEqual([1, 1, 1]);
    // A main-chart draw that made no Plotly call (an in-place move) leaves the frame's call to the next.
    chart.callsPlotly = false;
    h.versions.touch('frame');
    h.tick();
    expect([chart.drawnAt.length, convergence.drawnAt.length, landscape.drawnAt.length]).toEqual([2, 2, 1]);
    h.tick();
    expect(landscape.drawnAt).toHaveLength(2);
  });

  test('while a target is dragged the panels draw together at most every PANEL_DRAG_INTERVAL_MS, the status line every frame', () => {
    const panels: Pace = { idleMs: 0, draggingMs: PANEL_DRAG_INTERVAL_MS };
    const readout = new FakeView();
    const fields = new FakeView();
    const statusAt: number[] = [];
    const h = new Harness([
      row('readout', readout, ['frame'], { every: panels, between: (now) => statusAt.push(now) }),
      row('fields', fields, ['frame'], { every: panels }),
    ]);
    h.tick();
    h.dragging = true;
    for (let i = 0; i < 60; i++) {
      h.versions.touch('frame'); // a worker frame at every display frame
      h.tick();
    }
    // 60 frames of 10 ms: a draw every 100 ms, the first at once.
    expect(readout.drawnAt.slice(1)).toEqual([20, 120, 220, 320, 420, 520]);
    expect(fields.drawnAt).toEqual(readout.drawnAt);
    const gaps = readout.drawnAt.slice(2).map((t, i) => t - readout.drawnAt[i + 1]!);
    for (const g of gaps) expect(g).toBeGreaterThanOrEqual(PANEL_DRAG_INTERVAL_MS - 1e-9);
    // Every frame is either a paced draw or the status line alone.
    expect(statusAt.length + readout.drawnAt.length - 1).toBe(60);
    // The drag ends: what was skipped is drawn at the next frame, and then every frame again.
    h.dragging = false;
    h.versions.touch('frame');
    h.tick();
    h.versions.touch('frame');
    h.tick();
    expect(readout.drawnAt.slice(-2)).toEqual([h.now - DISPLAY_MS, h.now]);
  });

  test('the convergence chart is not drawn during a drag and is at the first frame after it', () => {
    const convergence = new FakeView();
    const every = { idleMs: CONVERGENCE_INTERVAL_MS, draggingMs: CONVERGENCE_DRAG_INTERVAL_MS };
    const h = new Harness([row('convergence', convergence, ['frame'], { cost: 'plotly', every })]);
    h.tick();
    expect(convergence.drawnAt).toHaveLength(1);
    h.dragging = true;
    for (let i = 0; i < 120; i++) {
      h.versions.touch('frame');
      h.tick();
    }
    expect(convergence.drawnAt).toHaveLength(1);
    h.dragging = false;
    h.tick();
    expect(convergence.drawnAt).toEqual([DISPLAY_MS, h.now]);
    // Idle, a few times a second at most: CONVERGENCE_INTERVAL_MS apart.
    for (let i = 0; i < 60; i++) {
      h.versions.touch('frame');
      h.tick();
    }
    const idle = convergence.drawnAt.slice(1);
    for (let i = 1; i < idle.length; i++)
      expect(idle[i]! - idle[i - 1]!).toBeGreaterThanOrEqual(CONVERGENCE_INTERVAL_MS - 1e-9);
    expect(idle).toEqual([1220, 1420, 1620, 1820]);
  });

  test('a lazy view is an empty row until its chunk arrives, then draws what changed meanwhile', () => {
    let lesson: FakeView | null = null;
    const h = new Harness([
      { name: 'lesson', view: () => lesson, reads: ['lesson'], cost: 'dom', every: EVERY_FRAME },
    ]);
    h.versions.touch('lesson');
    h.tick();
    h.tick();
    lesson = new FakeView();
    h.tick();
    expect(lesson.drawnAt).toEqual([h.now]);
    h.tick();
    expect(lesson.drawnAt).toHaveLength(1);
  });

  test('a hidden view stays stale without asking for frames, and draws once shown', () => {
    const table = new FakeView();
    let visible = false;
    const h = new Harness([row('table', table, ['frame'], { when: () => visible })]);
    h.tick();
    const requests = h.requests;
    h.tick();
    expect(table.drawnAt).toHaveLength(0);
    expect(h.requests).toBe(requests);
    visible = true;
    h.tick();
    expect(table.drawnAt).toHaveLength(1);
  });

  test('a view that could not draw yet (no chart library) stays stale and draws at its next chance', () => {
    const chart = new FakeView();
    chart.result = false;
    const h = new Harness([row('main chart', chart, ['charts'])]);
    h.tick();
    chart.result = undefined;
    h.tick();
    h.tick();
    expect(chart.drawnAt).toHaveLength(2);
  });

  test('a busy main chart keeps the worker frames for the next frame; a view owing a draw gets one', () => {
    const chart = new FakeView();
    const readout = new FakeView();
    const h = new Harness([
      row('main chart', chart, ['frame'], { cost: 'plotly', holdsFrames: true }),
      row('readout', readout, ['frame']),
    ]);
    h.tick();
    chart.busy = true;
    h.framesWaiting = 1;
    h.versions.touch('frame');
    h.tick();
    expect(h.taken).toBe(0);
    expect(readout.drawnAt).toHaveLength(1);
    chart.busy = false;
    h.tick();
    expect(h.taken).toBe(1);
    expect(readout.drawnAt).toHaveLength(2);
    chart.owesDraw = true;
    const requests = h.requests;
    h.tick();
    expect(chart.drawnAt).toHaveLength(3);
    expect(h.requests).toBe(requests + 1);
  });

  test('a failed draw is reported, not swallowed', async () => {
    const lab = new FakeView();
    lab.result = Promise.reject(new Error('no axis'));
    const h = new Harness([row('lab', lab, ['slice'])]);
    h.tick();
    await Promise.resolve();
    await Promise.resolve();
    expect(h.failures).toEqual(['lab: Error: no axis']);
  });

  test('a draw that throws is reported once, and the views after it still draw in that frame', () => {
    const chart: Drawable = {
      draw: () => {
        throw new Error('no trace');
      },
    };
    const table = new FakeView();
    const h = new Harness([row('chart', chart, ['frame']), row('table', table, ['frame'])]);
    h.tick();
    expect(h.failures).toEqual(['chart: Error: no trace']);
    expect(table.drawnAt).toHaveLength(1);
    // Marked drawn: not thrown again every frame until what it reads changes.
    h.tick();
    expect(h.failures).toHaveLength(1);
    h.versions.touch('frame');
    h.tick();
    expect(h.failures).toHaveLength(2);
    expect(table.drawnAt).toHaveLength(2);
  });
});
