// Helpers shared by the UI benchmarks (bench/ui.bench.ts, bench/ui-scale.bench.ts): quantiles, number
// formatting, the page probes installed before the app loads (long tasks, display frames), synthetic
// pointer moves at a given rate, and forced garbage collection with heap readings over CDP.
import type { CDPSession, Page } from '@playwright/test';

export function quantile(values: readonly number[], q: number): number {
  const sorted = [...values].sort((a, b) => a - b);
  if (sorted.length === 0) return NaN;
  const i = Math.min(sorted.length - 1, Math.max(0, Math.round(q * (sorted.length - 1))));
  return sorted[i]!;
}

export const median = (values: readonly number[]): number => quantile(values, 0.5);

export const fmt = (v: number, digits = 1): string => (Number.isFinite(v) ? v.toFixed(digits) : 'n/a');

/**
 * Installed before the app's script: every main-thread task over 50 ms, and the time of every
 * animation frame (a frame made late shows up as a long interval whether or not the app drew in it).
 * As text, not a function: tsx's keepNames would wrap named inner functions in a helper the page lacks.
 */
export const PROBES = `
  window.__longTasks = [];
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) window.__longTasks.push({ start: e.startTime, duration: e.duration });
  }).observe({ type: 'longtask', buffered: true });
  window.__rafTimes = [];
  requestAnimationFrame(function tick(t) {
    window.__rafTimes.push(t);
    requestAnimationFrame(tick);
  });
  window.__pointerId = null;
  document.addEventListener('pointerdown', (e) => { window.__pointerId = e.pointerId; }, true);
`;

export interface Window {
  since: number;
  elapsedMs: number;
  longTasks: number[];
  /** Display frames per second and the app's drawn frames per second over the window. */
  displayFps: number;
  drawnFps: number;
  framesDrawn: number;
  /** Drawn frames per second that showed a new iterate (another run or iteration than the last drawn). */
  newIteratesFps: number;
  frameWork: number[];
  dragLatencies: number[];
  movesRecorded: number;
  workerRates: number[];
  rafIntervals: number[];
}

/** Starts a measuring window: resets the app's metrics; returns the page's clock. */
export async function startWindow(page: Page): Promise<number> {
  return page.evaluate(() => {
    const w = window as unknown as { __stc: { metrics: { reset(): void } } };
    w.__stc.metrics.reset();
    return performance.now();
  });
}

/** Everything measured since `since` (the page's clock). */
export async function endWindow(page: Page, since: number): Promise<Window> {
  return page.evaluate((t0) => {
    const w = window as unknown as {
      __stc: {
        metrics: {
          frameWork: number[];
          framesDrawn: number;
          newIteratesDrawn: number;
          dragLatencies: number[];
          movesRecorded: number;
          workerRates: number[];
        };
      };
      __longTasks: { start: number; duration: number }[];
      __rafTimes: number[];
    };
    const m = w.__stc.metrics;
    const now = performance.now();
    const raf = w.__rafTimes.filter((t) => t >= t0);
    const intervals: number[] = [];
    for (let i = 1; i < raf.length; i++) intervals.push(raf[i]! - raf[i - 1]!);
    const s = (now - t0) / 1000;
    return {
      since: t0,
      elapsedMs: now - t0,
      longTasks: w.__longTasks.filter((l) => l.start >= t0).map((l) => l.duration),
      displayFps: raf.length / s,
      drawnFps: m.framesDrawn / s,
      framesDrawn: m.framesDrawn,
      newIteratesFps: m.newIteratesDrawn / s,
      frameWork: m.frameWork.slice(),
      dragLatencies: m.dragLatencies.slice(),
      movesRecorded: m.movesRecorded,
      workerRates: m.workerRates.slice(),
      rafIntervals: intervals,
    };
  }, since);
}

export function longTaskText(tasks: readonly number[]): string {
  if (tasks.length === 0) return 'none over 50 ms';
  return `${tasks.length} over 50 ms, longest ${fmt(Math.max(...tasks), 0)} ms`;
}

/** Presses the mouse on the (first) target handle and returns its centre in page px. */
export async function grabTarget(page: Page): Promise<{ x: number; y: number }> {
  const box = await page.getByTestId('target-handle').boundingBox();
  if (!box) throw new Error('no target handle on the page');
  const c = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  return c;
}

/**
 * Sends pointer moves to the grabbed target handle at `perSecond` for `ms`, from the page itself (a
 * browser driver's own moves take 10-90 ms each here, far too slow for a storm): every timer tick
 * (about 4 ms) dispatches the moves due by then, on a Lissajous path of `radiusPx` around `center`.
 * Resolves with the number of moves sent.
 */
export async function pointerStorm(
  page: Page,
  center: { x: number; y: number },
  perSecond: number,
  ms: number,
  radiusPx = 100,
): Promise<number> {
  // As text (see PROBES): tsx would wrap the named inner function in a helper the page lacks.
  const args = JSON.stringify({
    cx: center.x,
    cy: center.y,
    rate: perSecond,
    duration: ms,
    radius: radiusPx,
  });
  return page.evaluate(`((o) => new Promise((resolve) => {
    const h = document.querySelector('[data-testid="target-handle"]');
    const pointerId = window.__pointerId ?? 1;
    const t0 = performance.now();
    const total = Math.floor((o.duration * o.rate) / 1000);
    let sent = 0;
    const tick = () => {
      const t = performance.now() - t0;
      const due = Math.min(Math.floor((t * o.rate) / 1000), total);
      while (sent < due) {
        sent++;
        const a = (2 * Math.PI * sent) / (o.rate * 1.5);
        h.dispatchEvent(new PointerEvent('pointermove', {
          pointerId, pointerType: 'mouse', isPrimary: true, bubbles: true,
          clientX: o.cx + o.radius * Math.sin(a),
          clientY: o.cy - 0.5 * o.radius * Math.sin(2 * a) - 0.3 * o.radius * (1 - Math.cos(a)),
        }));
      }
      if (t >= o.duration) resolve(sent);
      else setTimeout(tick, 1);
    };
    tick();
  }))(${args})`);
}

/** Forces a full garbage collection in the page (and its workers' isolates are collected by theirs). */
export async function collectGarbage(cdp: CDPSession): Promise<void> {
  await cdp.send('HeapProfiler.enable');
  await cdp.send('HeapProfiler.collectGarbage');
}

/** The page's used JS heap in bytes after a forced GC. */
export async function usedHeapAfterGc(cdp: CDPSession): Promise<number> {
  await collectGarbage(cdp);
  const h = await cdp.send('Runtime.getHeapUsage');
  return h.usedSize;
}

/**
 * A CDP channel to the page's (first) dedicated worker, through the page session's Target domain
 * (Playwright opens CDP sessions on pages only): forced GC and heap usage inside the worker.
 */
export async function workerHeap(cdp: CDPSession): Promise<{ usedAfterGc(): Promise<number> }> {
  const { targetInfos } = await cdp.send('Target.getTargets');
  const worker = targetInfos.find((t) => t.type === 'worker');
  if (!worker) throw new Error('no worker target');
  const { sessionId } = await cdp.send('Target.attachToTarget', {
    targetId: worker.targetId,
    flatten: false,
  });
  let nextId = 1;
  const pending = new Map<number, (result: unknown) => void>();
  cdp.on('Target.receivedMessageFromTarget', (e) => {
    if (e.sessionId !== sessionId) return;
    const msg = JSON.parse(e.message) as { id?: number; result?: unknown };
    if (msg.id !== undefined) pending.get(msg.id)?.(msg.result);
  });
  const call = (method: string, params: object = {}): Promise<unknown> =>
    new Promise((resolve) => {
      const id = nextId++;
      pending.set(id, resolve);
      void cdp.send('Target.sendMessageToTarget', {
        sessionId,
        message: JSON.stringify({ id, method, params }),
      });
    });
  return {
    async usedAfterGc(): Promise<number> {
      await call('HeapProfiler.enable');
      await call('HeapProfiler.collectGarbage');
      const r = (await call('Runtime.getHeapUsage')) as { usedSize: number };
      return r.usedSize;
    },
  };
}

/**
 * Ms from now until the page draws a frame of the current run (the held target's) whose keyframe 0
 * is within `metres` of its target, polled once per animation frame in the page; NaN on timeout.
 */
export async function msUntilReached(page: Page, metres: number, timeoutMs: number): Promise<number> {
  return page.evaluate<number>(`new Promise((resolve) => {
    const t0 = performance.now();
    const s = window.__stc.app.store;
    const tick = () => {
      const f = s.frame;
      const now = performance.now();
      if (f && f.runId === s.runId && f.keyframes.length > 0 && f.keyframes[0].positionError < ${metres})
        resolve(now - t0);
      else if (now - t0 > ${timeoutMs}) resolve(NaN);
      else requestAnimationFrame(tick);
    };
    tick();
  })`);
}
