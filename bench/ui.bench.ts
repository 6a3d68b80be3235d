// UI benchmark (`npm run bench:ui`, after `vite build`; PW_DIST names another build folder): drives the
// built app in Debian's Chromium and prints
//   1. the bundle: all JS gzip kB, the page's own script (index.html's first-paint chunks), the Plotly
//      chunk, the worker, and the views' lazily loaded chunks;
//   2. the load: navigation -> first chart drawn and -> first worker frame, at 1x and 4x CPU throttle
//      (CDP Emulation.setCPUThrottlingRate), median of 5 loads each;
//   3. a 3 s drag of the lecture's target at 120 pointer moves/s (a mouse's rate) at full speed:
//      main-thread work per drawn frame, frames drawn per second while the arc moves (and per display
//      frame), long tasks;
//   4. jumps of the target (one move, then hold): move -> arc on target latency, in ms and display frames;
//   5. the drag storm: 250 and 1,000 pointer moves/s for 3 s each: frames drawn per second, long tasks.
// The drag and storm figures are noisy on a shared machine, so each is measured REPEATS times (env
// BENCH_REPEATS, default 3) and printed as the median over the repeats with their range, beside the
// 1-minute load average when each was taken (os.loadavg; on 2 cores a load above 2 means the page
// waited for a CPU).
// Figures only: nothing here asserts a time (goals in docs/performance.md).
import { loadavg } from 'node:os';
import { gzipSync } from 'node:zlib';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { chromium } from '@playwright/test';
import type { Browser, Page } from '@playwright/test';
import type { Window } from './benchUtil.ts';
import { CHROMIUM_ARGS } from '../playwright.config.ts';
import { firstPaintChunks } from '../scripts/bundle-sizes.ts';
import { startPreview } from '../scripts/preview.ts';
import {
  PROBES,
  endWindow,
  fmt,
  grabTarget,
  longTaskText,
  median,
  pointerStorm,
  quantile,
  startWindow,
} from './benchUtil.ts';

const DIST = process.env.PW_DIST ?? 'dist';
const LOADS = 5;
const REPEATS = Number(process.env.BENCH_REPEATS ?? 3);

/** The 1-minute load average now, as text. */
const load = (): string => loadavg()[0]!.toFixed(1);

/** "12.3 (10.1-14.0)": the median of per-repeat values and their range. */
function overRepeats(values: readonly number[], digits = 1): string {
  return `${fmt(median(values), digits)} (${fmt(Math.min(...values), digits)}-${fmt(Math.max(...values), digits)})`;
}

/**
 * Drawn frames per display frame: a headless display runs at ~54-57 Hz, so "55 drawn per second" means
 * essentially every display frame; this share says so whatever the display's rate (1 at best).
 */
const drawnShare = (x: { w: Window }): number => x.w.drawnFps / x.w.displayFps;

/** One measured drag: pointer moves at `rate` per second for `ms` from the grabbed target. */
async function measuredDrag(
  page: Page,
  rate: number,
  ms: number,
): Promise<{ w: Window; moves: number; load: string }> {
  const c = await grabTarget(page);
  const before = load();
  const t0 = await startWindow(page);
  const moves = await pointerStorm(page, c, rate, ms, 110);
  const w = await endWindow(page, t0);
  await page.mouse.up();
  return { w, moves, load: before };
}

function bundleFigures(): void {
  const dir = join(DIST, 'assets');
  const js = readdirSync(dir).filter((f) => f.endsWith('.js'));
  const gz = (f: string): number => gzipSync(readFileSync(join(dir, f))).length / 1000;
  const sizes = js.map((f) => ({ f, kb: gz(f) }));
  const total = sizes.reduce((s, x) => s + x.kb, 0);
  // The page's own script: what index.html loads before anything is asked (its module script and
  // modulepreloads); the views that come later have chunks of their own (src/ui/views/lazyView.ts).
  const first = new Set(firstPaintChunks(DIST));
  const page = sizes.filter((x) => first.has(x.f)).reduce((s, x) => s + x.kb, 0);
  const plotly = sizes.filter((x) => x.f.startsWith('plotly')).reduce((s, x) => s + x.kb, 0);
  const worker = sizes.filter((x) => x.f.includes('worker')).reduce((s, x) => s + x.kb, 0);
  const lazy = sizes
    .filter((x) => !first.has(x.f) && !x.f.startsWith('plotly') && !x.f.includes('worker'))
    .sort((a, b) => b.kb - a.kb);
  const lazyTotal = lazy.reduce((s, x) => s + x.kb, 0);
  console.log(`Bundle (${DIST}/assets, gzip):`);
  console.log(
    `  all JS ${fmt(total, 0)} kB (goal <= 520)   page's own script ${fmt(page, 1)} kB (goal <= 60)   Plotly chunk ${fmt(plotly, 0)} kB   worker ${fmt(worker, 1)} kB`,
  );
  console.log(
    `  views loaded later ${fmt(lazyTotal, 1)} kB in ${lazy.length} chunks: ${lazy.map((x) => `${x.f.replace(/-[\w-]{8}\.js$/, '')} ${fmt(x.kb, 1)}`).join(', ')}`,
  );
}

async function openFast(page: Page, url: string): Promise<void> {
  await page.addInitScript({ content: PROBES });
  await page.goto(url);
  await page.waitForFunction(
    () =>
      (window as unknown as { __stc?: { metrics: { firstChartDrawn: number | null } } }).__stc?.metrics
        .firstChartDrawn != null,
    undefined,
    { timeout: 60_000 },
  );
}

async function loadFigures(browser: Browser, url: string): Promise<void> {
  console.log(`Load (median of ${LOADS}; ms since navigation):`);
  for (const rate of [1, 4]) {
    const chart: number[] = [];
    const frame: number[] = [];
    const dcl: number[] = [];
    for (let i = 0; i < LOADS; i++) {
      const context = await browser.newContext({ viewport: { width: 1400, height: 900 } });
      const page = await context.newPage();
      const cdp = await context.newCDPSession(page);
      await cdp.send('Emulation.setCPUThrottlingRate', { rate });
      await page.goto(url);
      const r = await page.waitForFunction(
        () => {
          const m = (
            window as unknown as {
              __stc?: { metrics: { firstChartDrawn: number | null; firstWorkerFrame: number | null } };
            }
          ).__stc?.metrics;
          if (!m || m.firstChartDrawn == null || m.firstWorkerFrame == null) return null;
          const nav = performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming;
          return { chart: m.firstChartDrawn, frame: m.firstWorkerFrame, dcl: nav.domContentLoadedEventEnd };
        },
        undefined,
        { timeout: 120_000 },
      );
      const v = (await r.jsonValue())!;
      chart.push(v.chart);
      frame.push(v.frame);
      dcl.push(v.dcl);
      await context.close();
    }
    console.log(
      `  ${rate}x CPU: first chart drawn ${fmt(median(chart), 0)} ms   first worker frame ${fmt(median(frame), 0)} ms   DOMContentLoaded ${fmt(median(dcl), 0)} ms   (chart: ${chart.map((c) => c.toFixed(0)).join(', ')})`,
    );
  }
}

async function fullSpeed(page: Page): Promise<void> {
  const slider = page.getByTestId('speed');
  await slider.fill((await slider.getAttribute('max')) ?? '10');
  await page.getByText('max', { exact: true }).first().waitFor({ timeout: 10_000 });
}

async function dragFigures(page: Page): Promise<void> {
  const runs: Awaited<ReturnType<typeof measuredDrag>>[] = [];
  for (let r = 0; r < REPEATS; r++) runs.push(await measuredDrag(page, 120, 3000));
  const work = runs.map((x) => median(x.w.frameWork));
  console.log(
    `Drag: 3 s of the lecture's target at 120 pointer moves/s, full speed; median over ${REPEATS} drags (range), load average ${runs.map((x) => x.load).join(', ')} at their starts`,
  );
  console.log(
    `  main-thread work per drawn frame  median ${overRepeats(work)} ms   p95 ${overRepeats(runs.map((x) => quantile(x.w.frameWork, 0.95)))} ms   max ${overRepeats(runs.map((x) => Math.max(...x.w.frameWork)))} ms   (goal: median <= 8)`,
  );
  console.log(
    `  frames drawn per second           ${overRepeats(runs.map((x) => x.w.drawnFps))}   (display ${overRepeats(runs.map((x) => x.w.displayFps))}; drawn/display ${overRepeats(runs.map(drawnShare), 2)}; goal >= 55 while the arc moves)`,
  );
  console.log(
    `  worker iterations per second      median ${overRepeats(
      runs.map((x) => median(x.w.workerRates)),
      0,
    )}`,
  );
  console.log(
    `  main-thread tasks over 50 ms      ${overRepeats(
      runs.map((x) => x.w.longTasks.length),
      0,
    )} per drag, longest ${overRepeats(
      runs.map((x) => Math.max(0, ...x.w.longTasks)),
      0,
    )} ms   (goal: none; per drag: ${runs.map((x) => longTaskText(x.w.longTasks)).join('; ')})`,
  );
}

async function jumpFigures(page: Page): Promise<void> {
  const c = await grabTarget(page);
  const t0 = await startWindow(page);
  const JUMPS = 12;
  for (let i = 1; i <= JUMPS; i++) {
    const a = (2 * Math.PI * i) / JUMPS;
    await page.mouse.move(c.x + 100 * Math.sin(a), c.y - 60 * Math.sin(2 * a), { steps: 1 });
    // Hold still until the arc is on the target (or 1 s): a condition, never a fixed sleep.
    await page
      .waitForFunction(
        (n) =>
          (window as unknown as { __stc: { metrics: { dragLatencies: number[] } } }).__stc.metrics
            .dragLatencies.length >= n,
        i,
        {
          timeout: 1000,
          polling: 'raf',
        },
      )
      .catch(() => undefined);
  }
  const w = await endWindow(page, t0);
  await page.mouse.up();
  const frameMs = median(w.rafIntervals);
  const lat = w.dragLatencies;
  console.log(
    `Target jumps: ${JUMPS} moves, hold until on target: latency median ${fmt(median(lat))} ms = ${fmt(median(lat) / frameMs, 2)} display frames, max ${fmt(Math.max(...lat))} ms (${lat.length} of ${w.movesRecorded} reached within 1e-3 m; goal: within 2 frames)`,
  );
}

async function stormFigures(page: Page): Promise<void> {
  for (const rate of [250, 1000]) {
    const runs: Awaited<ReturnType<typeof measuredDrag>>[] = [];
    for (let r = 0; r < REPEATS; r++) runs.push(await measuredDrag(page, rate, 3000));
    console.log(
      `Drag storm ${rate} moves/s, 3 s, median over ${REPEATS} (range), load ${runs.map((x) => x.load).join(', ')}: frames drawn per second ${overRepeats(runs.map((x) => x.w.drawnFps))} (display ${overRepeats(runs.map((x) => x.w.displayFps))}; drawn/display ${overRepeats(runs.map(drawnShare), 2)}; goal >= ${rate === 1000 ? 30 : 55})   work per drawn frame median ${overRepeats(runs.map((x) => median(x.w.frameWork)))} ms   tasks over 50 ms ${overRepeats(
        runs.map((x) => x.w.longTasks.length),
        0,
      )}, longest ${overRepeats(
        runs.map((x) => Math.max(0, ...x.w.longTasks)),
        0,
      )} ms (goal: none)`,
    );
  }
}

async function main(): Promise<void> {
  console.log(
    `Load average at the start: ${loadavg()
      .map((v) => v.toFixed(1))
      .join(', ')} (1, 5, 15 min; 2 cores here)`,
  );
  bundleFigures();
  const server = await startPreview();
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
  try {
    if (process.env.BENCH_SKIP_LOAD !== '1') await loadFigures(browser, server.url);
    if (process.env.BENCH_ONLY_LOAD === '1') return; // sections 1-2 only (bundle and load)
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    await openFast(page, server.url);
    await fullSpeed(page);
    await dragFigures(page);
    await jumpFigures(page);
    await stormFigures(page);
  } finally {
    await browser.close();
    server.stop();
  }
}

main().catch((e: unknown) => {
  console.error(e);
  process.exitCode = 1;
});
