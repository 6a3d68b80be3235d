// UI benchmark at scale (issue 4): the built app in Chromium on a 100,000-step scenario with per-step
// forces ('both' controls, 200,002 controls, auto -> adjoint, line search) at full speed for 6 s.
// Prints worker iterations per second, frames drawn per second and main-thread long tasks. Figures
// only: nothing is asserted. Run with `npm run bench:ui` (after the lecture drag benchmark).
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS } from '../playwright.config.ts';
import { startPreview } from '../scripts/preview.ts';
import { lectureScenario } from '../src/core/index.ts';
import type { Scenario } from '../src/core/index.ts';

const STEPS = 100_000;
const MEASURE_MS = 6000;

const scenario: Scenario = {
  ...lectureScenario(),
  name: 'Scale: 100,000 steps of god forces',
  steps: STEPS,
  dt: 1e-4,
  controls: 'both',
  effort: 1e-4,
  gradient: 'auto',
  keyframes: [
    { step: STEPS / 2, position: [5, 5], velocity: null, weight: 1 },
    { step: STEPS, position: [10, 0], velocity: null, weight: 1 },
  ],
  optimizer: { method: 'gd-line-search', stepSize: 0.01, momentum: 0.9, maxIterations: 1_000_000 },
};

interface Probe {
  __longTasks: number[];
  __stc: { metrics: { reset(): void; framesDrawn: number } };
}

const server = await startPreview();
try {
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  await page.addInitScript(() => {
    const w = window as unknown as Probe;
    w.__longTasks = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) w.__longTasks.push(e.duration);
    }).observe({ type: 'longtask', buffered: true });
  });
  await page.goto(`${server.url}#scenario=${encodeURIComponent(JSON.stringify(scenario))}`);
  await page.waitForTimeout(3000);
  const slider = page.getByTestId('speed');
  await slider.fill((await slider.getAttribute('max')) ?? '10');
  await page.waitForTimeout(1000);
  await page.evaluate(() => {
    const w = window as unknown as Probe;
    w.__longTasks = [];
    w.__stc.metrics.reset();
  });
  const it0 = Number(await page.getByTestId('readout-iteration').textContent());
  await page.waitForTimeout(MEASURE_MS);
  const it1 = Number(await page.getByTestId('readout-iteration').textContent());
  const probe = await page.evaluate(() => {
    const w = window as unknown as Probe;
    return { longTasks: w.__longTasks.slice(), drawn: w.__stc.metrics.framesDrawn };
  });
  const lt = probe.longTasks.sort((a, b) => a - b);
  const s = MEASURE_MS / 1000;
  console.log(
    `UI benchmark at scale: N = ${STEPS}, controls both (${2 * STEPS + 2} controls), line search, full speed, ${s} s`,
  );
  console.log(`  worker iterations per second        ${((it1 - it0) / s).toFixed(0)}`);
  console.log(`  frames drawn per second             ${(probe.drawn / s).toFixed(1)}`);
  console.log(
    `  main-thread tasks over 50 ms        ${lt.length} (${(lt.length / s).toFixed(1)} per s)` +
      (lt.length > 0
        ? `, median ${lt[Math.floor(lt.length / 2)]!.toFixed(0)} ms, longest ${lt[lt.length - 1]!.toFixed(0)} ms`
        : ''),
  );
  await browser.close();
} finally {
  server.stop();
}
