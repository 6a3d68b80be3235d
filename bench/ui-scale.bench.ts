// UI benchmark at scale (issue 9 §4): the built app in Chromium on a 100,000-step scenario with per-step
// forces ('both' controls, 200,002 controls, auto -> adjoint, line search) at full speed. Prints
//   1. 6 s of running: worker iterations per second, frames drawn per second, main-thread work per drawn
//      frame and long tasks, and the size of a frame's trajectory (thinned by the worker) and controls;
//   2. a 10 s drag of the step-50,000 target at 100 pointer moves/s (1,000 moves): frames drawn per
//      second, long tasks, and the JS heap of the page and of the worker after a forced GC before and
//      after it, so the allocation per drag move (a target-only configure reuses the Problem's buffers).
// Figures only: nothing is asserted. Run with `npm run bench:ui` (after the lecture benchmark).
import { loadavg } from 'node:os';
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS } from '../playwright.config.ts';
import { startPreview } from '../scripts/preview.ts';
import { lectureScenario } from '../src/core/index.ts';
import type { Scenario } from '../src/core/index.ts';
import {
  PROBES,
  endWindow,
  fmt,
  grabTarget,
  longTaskText,
  median,
  pointerStorm,
  startWindow,
  usedHeapAfterGc,
  workerHeap,
} from './benchUtil.ts';

const STEPS = 100_000;
const RUN_MS = 6000;
const DRAG_MS = 10_000;
const DRAG_RATE = 100;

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

const mb = (bytes: number): string => fmt(bytes / 1e6, 2);

const server = await startPreview();
try {
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  await page.addInitScript({ content: PROBES });
  await page.goto(`${server.url}#scenario=${encodeURIComponent(JSON.stringify(scenario))}`);
  await page.getByTestId('target-handle').waitFor({ state: 'visible', timeout: 60_000 });
  const slider = page.getByTestId('speed');
  await slider.fill((await slider.getAttribute('max')) ?? '10');
  console.log(
    `UI benchmark at scale: N = ${STEPS}, controls both (${2 * STEPS + 2} controls), line search, full speed; load average ${loadavg()[0]!.toFixed(1)}`,
  );

  const it0 = Number(await page.getByTestId('readout-iteration').textContent());
  const r0 = await startWindow(page);
  await page.waitForTimeout(RUN_MS); // a measuring window, not a wait for a condition
  const run = await endWindow(page, r0);
  const it1 = Number(await page.getByTestId('readout-iteration').textContent());
  console.log(`Running ${fmt(run.elapsedMs / 1000, 1)} s:`);
  console.log(`  worker iterations per second      ${fmt(((it1 - it0) * 1000) / run.elapsedMs, 0)}`);
  console.log(`  frames drawn per second           ${fmt(run.drawnFps)}   (display ${fmt(run.displayFps)})`);
  console.log(`  main-thread work per drawn frame  median ${fmt(median(run.frameWork))} ms`);
  console.log(`  main-thread tasks                 ${longTaskText(run.longTasks)}`);
  // What one frame carries (issue 9 §4: the worker thins a long trajectory to the states drawn and read).
  const sizes = await page.evaluate(`(() => {
    const f = window.__stc.app.store.frame;
    return { trajectory: f.trajectory.byteLength, steps: f.trajectorySteps ? f.trajectorySteps.byteLength : 0,
      states: f.trajectorySteps ? f.trajectorySteps.length : f.trajectory.length / 4, controls: f.controls.byteLength };
  })()`);
  const z = sizes as { trajectory: number; steps: number; states: number; controls: number };
  console.log(
    `  frame size                        trajectory ${fmt((z.trajectory + z.steps) / 1000, 1)} kB (${z.states} states of ${STEPS + 1}), controls ${fmt(z.controls / 1000, 0)} kB`,
  );

  const cdp = await page.context().newCDPSession(page);
  const worker = await workerHeap(cdp);
  const pageBefore = await usedHeapAfterGc(cdp);
  const workerBefore = await worker.usedAfterGc();
  const c = await grabTarget(page);
  const d0 = await startWindow(page);
  const moves = await pointerStorm(page, c, DRAG_RATE, DRAG_MS, 120);
  const drag = await endWindow(page, d0);
  await page.mouse.up();
  const pageAfter = await usedHeapAfterGc(cdp);
  const workerAfter = await worker.usedAfterGc();
  console.log(`Drag ${fmt(drag.elapsedMs / 1000, 1)} s at ${DRAG_RATE} moves/s (${moves} moves):`);
  console.log(
    `  frames drawn per second           ${fmt(drag.drawnFps)}   (display ${fmt(drag.displayFps)}; goal >= 50)`,
  );
  console.log(`  main-thread work per drawn frame  median ${fmt(median(drag.frameWork))} ms`);
  console.log(
    `  main-thread tasks                 ${longTaskText(drag.longTasks)}   (goal: none over 50 ms)`,
  );
  console.log(
    `  heap after forced GC, page        ${mb(pageBefore)} -> ${mb(pageAfter)} MB (${mb(pageAfter - pageBefore)} MB, ${fmt((pageAfter - pageBefore) / moves / 1000, 2)} kB per move)`,
  );
  console.log(
    `  heap after forced GC, worker      ${mb(workerBefore)} -> ${mb(workerAfter)} MB (${mb(workerAfter - workerBefore)} MB, ${fmt((workerAfter - workerBefore) / moves / 1000, 2)} kB per move; goal: within 2 MB)`,
  );
  await browser.close();
} finally {
  server.stop();
}
