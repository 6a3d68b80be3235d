// UI benchmark (`npm run bench:ui`, after `vite build`): drives the built app in Debian's Chromium
// through a scripted 3-second drag of the target at full solver speed and prints frame times, worker
// iterations per second, frames per second, drag-to-converged latency and the longest main-thread task.
// Figures only: nothing here asserts a time. Goals (issue 3): median frame time <= 16.7 ms, no task > 50 ms.
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS } from '../playwright.config.ts';
import { startPreview } from '../scripts/preview.ts';

const DRAG_MS = 3000;
/** The drag alternates moving and holding still (pointer down), so "converged after a move" is defined. */
const SEGMENT_MOVE_MS = 300;
const SEGMENT_HOLD_MS = 200;

function quantile(sorted: number[], q: number): number {
  if (sorted.length === 0) return NaN;
  const i = Math.min(sorted.length - 1, Math.max(0, Math.round(q * (sorted.length - 1))));
  return sorted[i]!;
}

const fmt = (v: number, digits = 1): string => (Number.isFinite(v) ? v.toFixed(digits) : 'n/a');

async function main(): Promise<void> {
  const server = await startPreview();
  const url = server.url;
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    // As text, not a function: tsx's keepNames would wrap named inner functions in a helper the page lacks.
    await page.addInitScript({
      content: `
        window.__longTasks = [];
        new PerformanceObserver((list) => {
          for (const e of list.getEntries()) window.__longTasks.push({ start: e.startTime, duration: e.duration });
        }).observe({ type: 'longtask', buffered: true });
        // A display-frame meter independent of the app: the time of every animation frame, so a frame
        // made late shows up as a long interval whether or not the app drew anything in it.
        window.__rafTimes = [];
        requestAnimationFrame(function tick(t) {
          window.__rafTimes.push(t);
          requestAnimationFrame(tick);
        });
      `,
    });
    await page.goto(url);
    await page.waitForFunction(() => (window as unknown as { __stc?: unknown }).__stc !== undefined);
    const slider = page.getByTestId('speed');
    await slider.fill((await slider.getAttribute('max')) ?? '10');
    await page.waitForTimeout(1000);

    const handle = await page.getByTestId('target-handle').boundingBox();
    if (!handle) throw new Error('no target handle on the page');
    const cx = handle.x + handle.width / 2;
    const cy = handle.y + handle.height / 2;
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    const t0 = await page.evaluate(() => {
      const w = window as unknown as { __stc: { metrics: { reset(): void } } };
      w.__stc.metrics.reset();
      return performance.now();
    });
    const start = Date.now();
    let moves = 0;
    let segments = 0;
    for (;;) {
      const t = Date.now() - start;
      if (t >= DRAG_MS) break;
      const seg = SEGMENT_MOVE_MS + SEGMENT_HOLD_MS;
      if (t % seg < SEGMENT_MOVE_MS) {
        // A Lissajous path around the lecture's target, up to 120 px away: the arc must change shape.
        const a = (2 * Math.PI * t) / DRAG_MS;
        await page.mouse.move(cx + 120 * Math.sin(a), cy - 60 * Math.sin(2 * a) - 40 * (1 - Math.cos(a)));
        moves++;
      } else {
        segments++;
        await page.waitForTimeout(seg - (t % seg));
      }
    }
    await page.waitForTimeout(300);
    await page.mouse.up();
    const r = await page.evaluate((since) => {
      const w = window as unknown as {
        __stc: {
          metrics: {
            frameTimes: number[];
            frameWork: number[];
            framesReceived: number;
            framesDrawn: number;
            dragLatencies: number[];
            movesRecorded: number;
            workerRates: number[];
          };
        };
        __longTasks: { start: number; duration: number }[];
        __rafTimes: number[];
      };
      const m = w.__stc.metrics;
      return {
        elapsed: performance.now() - since,
        frameTimes: m.frameTimes.slice(),
        frameWork: m.frameWork.slice(),
        framesReceived: m.framesReceived,
        framesDrawn: m.framesDrawn,
        latencies: m.dragLatencies.slice(),
        movesRecorded: m.movesRecorded,
        rates: m.workerRates.slice(),
        longTasks: w.__longTasks.filter((l) => l.start >= since),
        rafTimes: w.__rafTimes.filter((t) => t >= since),
      };
    }, t0);

    const intervals: number[] = [];
    for (let i = 1; i < r.rafTimes.length; i++) intervals.push(r.rafTimes[i]! - r.rafTimes[i - 1]!);
    intervals.sort((a, b) => a - b);
    const drawnIntervals: number[] = [];
    for (let i = 1; i < r.frameTimes.length; i++)
      drawnIntervals.push(r.frameTimes[i]! - r.frameTimes[i - 1]!);
    drawnIntervals.sort((a, b) => a - b);
    const work = [...r.frameWork].sort((a, b) => a - b);
    const lat = [...r.latencies].sort((a, b) => a - b);
    const rates = [...r.rates].sort((a, b) => a - b);
    const seconds = r.elapsed / 1000;
    const longest = r.longTasks.reduce((mx, l) => Math.max(mx, l.duration), 0);

    console.log(
      `UI benchmark: ${fmt(seconds, 2)} s drag of the lecture's target at full speed (${moves} pointer moves, ${segments} holds)`,
    );
    console.log(
      `  frame time (display frames)         median ${fmt(quantile(intervals, 0.5))} ms   p95 ${fmt(quantile(intervals, 0.95))} ms   (goal: median <= 16.7 ms)`,
    );
    console.log(
      `  time between two drawn iterates     median ${fmt(quantile(drawnIntervals, 0.5))} ms   p95 ${fmt(quantile(drawnIntervals, 0.95))} ms   (long while holding still: nothing new to draw)`,
    );
    console.log(
      `  main-thread work per drawn frame    median ${fmt(quantile(work, 0.5))} ms   p95 ${fmt(quantile(work, 0.95))} ms   max ${fmt(work[work.length - 1] ?? NaN)} ms`,
    );
    console.log(`  frames drawn per second             ${fmt(r.framesDrawn / seconds)}`);
    console.log(`  frames sent by the worker per s     ${fmt(r.framesReceived / seconds)}`);
    console.log(
      `  worker iterations per second        median ${fmt(quantile(rates, 0.5), 0)}   (as the worker reports it)`,
    );
    console.log(
      `  drag-to-converged latency           median ${fmt(quantile(lat, 0.5))} ms   p95 ${fmt(quantile(lat, 0.95))} ms   (${lat.length} of ${r.movesRecorded} moves reached the arc within 1e-3 m before the next move)`,
    );
    console.log(
      `  longest main-thread task            ${r.longTasks.length === 0 ? 'none over 50 ms' : `${fmt(longest)} ms (${r.longTasks.length} tasks over 50 ms)`}   (goal: none over 50 ms)`,
    );
  } finally {
    await browser.close();
    server.stop();
  }
}

main().catch((e: unknown) => {
  console.error(e);
  process.exitCode = 1;
});
