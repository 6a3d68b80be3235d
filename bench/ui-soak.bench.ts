// Memory soak (`npm run bench:ui`, issue 10 §5): drags the lecture's target continuously in the built
// app (pointer moves as fast as Playwright sends them, a few hundred per second, at full solver speed) and
// samples the main thread's JS heap after a forced garbage collection (CDP HeapProfiler.collectGarbage,
// then Runtime.getHeapUsage). Prints the samples, the heap's slope in MB per minute (least squares
// after a warm-up sample) and the sizes of the app's histories at the start and the end, so what grows
// can be named. Figures only, nothing asserted. Length: SOAK_SECONDS (default 60), or SOAK_MINUTES
// (e.g. SOAK_MINUTES=10 for the issue's goal: flat within 2 MB over 10 minutes). SOAK_SCENARIO=rope soaks
// the rope at M = 32, N = 1,000 with god forces (ropeAtScaleScenario) instead of the lecture. After the
// soak the target is held still and the bench prints the final hold: how long until the drawn iterate
// of the held target is within 1 mm of it (goal: within 10 s).
import { loadavg } from 'node:os';
import { chromium } from '@playwright/test';
import type { Page } from '@playwright/test';
import { CHROMIUM_ARGS } from '../playwright.config.ts';
import { findBrowser } from '../scripts/find-browser.ts';
import { startPreview } from '../scripts/preview.ts';
import { lectureScenario, ropeAtScaleScenario } from '../src/core/index.ts';
import { fmt, msUntilReached } from './benchUtil.ts';

const ROPE = process.env.SOAK_SCENARIO === 'rope';
/** The final hold: the held target reached to this distance (m), within this long (ms). */
const HOLD_REACHED_M = 1e-3;
const HOLD_TIMEOUT_MS = 30_000;

const SOAK_MS =
  1000 *
  (process.env.SOAK_MINUTES !== undefined
    ? 60 * Number(process.env.SOAK_MINUTES)
    : Number(process.env.SOAK_SECONDS ?? 60));
/** Samples over the soak (the first is the warm-up, excluded from the slope). */
const SAMPLES = 7;

/** The sizes of every history the app keeps (store, views, metrics), read in the page. */
async function historySizes(page: Page): Promise<Record<string, number>> {
  // As text, not a function: tsx's keepNames would wrap named inner functions in a helper the page lacks.
  return page.evaluate(`(() => {
    const { store, metrics } = window.__stc.app;
    const points = (id) =>
      (document.querySelector('[data-testid="' + id + '"]').data ?? []).reduce((n, t) => n + (t.x?.length ?? 0), 0);
    return {
      ghosts: store.ghosts.length,
      convergencePoints: store.history.all.iterations.length,
      convergenceRunPoints: store.history.run.iterations.length,
      convergenceChartPoints: points('convergence-chart'),
      mainChartPoints: points('main-chart'),
      metricsFrames: metrics.frameTimes.length,
      metricsLatencies: metrics.dragLatencies.length,
      domNodes: document.getElementsByTagName('*').length,
    };
  })()`);
}

async function main(): Promise<void> {
  const server = await startPreview();
  const browser = await chromium.launch({
    executablePath: findBrowser()?.path ?? '/usr/bin/chromium',
    args: [...CHROMIUM_ARGS, '--js-flags=--expose-gc'],
  });
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    const scenario = ROPE ? ropeAtScaleScenario() : lectureScenario();
    await page.goto(
      `${server.url}#scenario=${encodeURIComponent(JSON.stringify({ version: 2, ...scenario }))}`,
    );
    await page.waitForFunction(() => (window as unknown as { __stc?: unknown }).__stc !== undefined);
    const slider = page.getByTestId('speed');
    await slider.fill((await slider.getAttribute('max')) ?? '10');
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('HeapProfiler.enable');
    const heapMB = async (): Promise<number> => {
      await cdp.send('HeapProfiler.collectGarbage');
      await cdp.send('HeapProfiler.collectGarbage');
      const h = (await cdp.send('Runtime.getHeapUsage')) as { usedSize: number };
      return h.usedSize / 1e6;
    };

    const before = await historySizes(page);
    const samples: { minutes: number; mb: number }[] = [];
    const start = Date.now();
    let moves = 0;
    for (let s = 0; s < SAMPLES; s++) {
      const until = start + ((s + 1) * SOAK_MS) / SAMPLES;
      // Grab the target where it is now (the last segment left it elsewhere).
      const handle = await page.getByTestId('target-handle').boundingBox();
      if (!handle) throw new Error('no target handle on the page');
      const cx = handle.x + handle.width / 2;
      const cy = handle.y + handle.height / 2;
      await page.mouse.move(cx, cy);
      await page.mouse.down();
      while (Date.now() < until) {
        // A Lissajous path up to 100 px around the target: the arc changes shape on every move.
        const a = (2 * Math.PI * (Date.now() - start)) / 4000;
        await page.mouse.move(cx + 100 * Math.sin(a), cy - 50 * Math.sin(2 * a));
        moves++;
        // And back through the grab point, so the next segment starts on the target.
        if (Date.now() >= until) await page.mouse.move(cx, cy);
      }
      await page.mouse.up();
      samples.push({ minutes: (Date.now() - start) / 60_000, mb: await heapMB() });
      console.log(
        `  t = ${samples[s]!.minutes.toFixed(2)} min: heap ${samples[s]!.mb.toFixed(2)} MB after GC`,
      );
    }
    // The final hold: the pointer rests on the last target; the run for it must converge there.
    const handle = await page.getByTestId('target-handle').boundingBox();
    if (handle) {
      await page.mouse.move(handle.x + handle.width / 2, handle.y + handle.height / 2);
      await page.mouse.down();
      await page.mouse.move(handle.x + handle.width / 2 + 20, handle.y + handle.height / 2 + 10);
      await page.mouse.up();
    }
    const hold = await msUntilReached(page, HOLD_REACHED_M, HOLD_TIMEOUT_MS);
    const after = await historySizes(page);
    // Least-squares slope of heap against time over the samples after the warm-up.
    const fit = samples.slice(1);
    const mt = fit.reduce((a, p) => a + p.minutes, 0) / fit.length;
    const mm = fit.reduce((a, p) => a + p.mb, 0) / fit.length;
    const slope =
      fit.reduce((a, p) => a + (p.minutes - mt) * (p.mb - mm), 0) /
      fit.reduce((a, p) => a + (p.minutes - mt) ** 2, 0);
    const range = Math.max(...fit.map((p) => p.mb)) - Math.min(...fit.map((p) => p.mb));
    console.log(
      `soak: ${(SOAK_MS / 60_000).toFixed(1)} min of dragging (${moves} moves, ${Math.round(moves / (SOAK_MS / 1000))} per s), main-thread heap after GC ` +
        `${samples[0]!.mb.toFixed(2)} → ${samples[samples.length - 1]!.mb.toFixed(2)} MB; ` +
        `slope ${slope.toFixed(3)} MB/min, spread after warm-up ${range.toFixed(2)} MB (goal: flat within 2 MB over 10 min)`,
    );
    console.log(
      `final hold (${scenario.name}): the held target reached to ${HOLD_REACHED_M * 1000} mm ${Number.isFinite(hold) ? `after ${fmt(hold / 1000, 2)} s` : `not within ${HOLD_TIMEOUT_MS / 1000} s`} (goal: within 10 s); load average ${loadavg()[0]!.toFixed(1)}`,
    );
    console.log('histories (start → end):');
    for (const k of Object.keys(after)) console.log(`  ${k}: ${before[k]} → ${after[k]}`);
  } finally {
    await browser.close();
    server.stop();
  }
}

void main();
