// UI benchmark at scale (issue 9 §4): the built app in Chromium on a 100,000-step scenario with per-step
// forces ('both' controls, 200,002 controls, auto -> adjoint, line search) at full speed. Prints
//   1. 3 s of start-up (its long tasks), then 6 s of running: worker iterations per second, frames drawn per second, main-thread work per drawn
//      frame and long tasks, and the size of a frame's trajectory (thinned by the worker) and controls;
//   2. after a 2 s warm-up drag, a 10 s drag of the step-50,000 target at 100 pointer moves/s (1,000
//      moves): frames drawn per second, long tasks, the largest frame a streaming run sent, and the JS
//      heap of the page and of the worker after a forced GC before and after it, so the allocation
//      per drag move (a target-only configure reuses the Problem's buffers);
//   3. the rope at M = 32, N = 1,000 with god forces (64,000 controls, L-BFGS, issue 12): a 3 s drag of
//      the tip's keyframe, then held still: frames drawn per second, long tasks, work per drawn frame,
//      the frame's size, and the time from holding still until the drawn iterate of the held target
//      has the tip within 1e-3 m of it (goals: >= 50 frames/s, no task over 50 ms, within 2 s);
//   4. the bouncing ball at N = 100,000 (bench/scaleScenarios.ts, the hostile user's repro of issue
//      19: thousands of contacts), Gauss-Newton at full speed: the start-up (the page's first draws and
//      the run's first two views) and then the run through its stop and a second after it: long tasks
//      (goal: none over 50 ms), the main chart's Plotly calls and moves in place, the contacts marked.
// Figures only: nothing is asserted. Run with `npm run bench:ui` (after the lecture benchmark);
// SCALE_PART=points, SCALE_PART=rope or SCALE_PART=bounce runs one of the scenarios.
import { loadavg } from 'node:os';
import { chromium } from '@playwright/test';
import type { Browser, Page } from '@playwright/test';
import { CHROMIUM_ARGS } from '../playwright.config.ts';
import { startPreview } from '../scripts/preview.ts';
import type { Scenario } from '../src/core/index.ts';
import { bounceAtScaleScenario, pointsAtScaleScenario, ropeScenario } from './scaleScenarios.ts';
import {
  PROBES,
  endWindow,
  fmt,
  grabTarget,
  longTaskText,
  median,
  msUntilReached,
  pointerStorm,
  startWindow,
  usedHeapAfterGc,
  workerHeap,
} from './benchUtil.ts';

const STEPS = 100_000;
const RUN_MS = 6000;
/** The window before the running phase's (ms): the lazy views' chunks arrive and draw the first time. */
const STARTUP_MS = 3000;
const DRAG_MS = 10_000;
const DRAG_RATE = 100;
/** The drag before the measured one (ms): compiles the drag's code paths before the heap is read. */
const WARMUP_DRAG_MS = 2000;
const PART = process.env.SCALE_PART ?? 'all';
/** The rope's drag (ms) and how long the bench waits, at most, for the held keyframe to be reached. */
const ROPE_DRAG_MS = 3000;
const ROPE_REACH_TIMEOUT_MS = 30_000;
/** Reached: the tip within this distance of the held target (m), as issue 12 asks. */
const ROPE_REACHED_M = 1e-3;

const scenario: Scenario = pointsAtScaleScenario(STEPS);

const mb = (bytes: number): string => fmt(bytes / 1e6, 2);

/** What the page's current frame carries over the wire, in bytes. */
async function frameSize(
  page: Page,
): Promise<{ trajectory: number; steps: number; states: number; controls: number; gradient: number }> {
  return page.evaluate<{
    trajectory: number;
    steps: number;
    states: number;
    controls: number;
    gradient: number;
  }>(`(() => {
    const f = window.__stc.app.store.frame;
    return { trajectory: f.trajectory.byteLength, steps: f.trajectorySteps ? f.trajectorySteps.byteLength : 0,
      states: f.trajectorySteps ? f.trajectorySteps.length : f.trajectory.length / f.layout.nx,
      controls: f.controls.byteLength, gradient: f.gradient.byteLength };
  })()`);
}

/** Part 1 and 2: N = 100,000 with per-step forces, running and dragged. */
async function pointsAtScale(browser: Browser, url: string): Promise<void> {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  await page.addInitScript({ content: PROBES });
  await page.goto(`${url}#scenario=${encodeURIComponent(JSON.stringify(scenario))}`);
  await page.getByTestId('target-handle').first().waitFor({ state: 'visible', timeout: 60_000 });
  const slider = page.getByTestId('speed');
  await slider.fill((await slider.getAttribute('max')) ?? '10');
  console.log(
    `UI benchmark at scale: N = ${STEPS}, controls both (${2 * STEPS + 2} controls), line search, full speed; load average ${loadavg()[0]!.toFixed(1)}`,
  );

  // The page's first seconds load and first draw its lazy views (the table, the lesson, the landscape,
  // the convergence chart): start-up, printed on its own line, not the running phase.
  const s0 = await startWindow(page);
  await page.waitForTimeout(STARTUP_MS); // a measuring window, not a wait for a condition
  const startup = await endWindow(page, s0);
  console.log(
    `Start-up ${fmt(startup.elapsedMs / 1000, 1)} s (the lazy views load and first draw): main-thread tasks ${longTaskText(startup.longTasks)}`,
  );
  const it0 = Number(await page.getByTestId('readout-iteration').textContent());
  const r0 = await startWindow(page);
  await page.waitForTimeout(RUN_MS); // a measuring window, not a wait for a condition
  const run = await endWindow(page, r0);
  const it1 = Number(await page.getByTestId('readout-iteration').textContent());
  console.log(`Running ${fmt(run.elapsedMs / 1000, 1)} s:`);
  console.log(`  worker iterations per second      ${fmt(((it1 - it0) * 1000) / run.elapsedMs, 0)}`);
  console.log(`  frames drawn per second           ${fmt(run.drawnFps)}   (display ${fmt(run.displayFps)})`);
  console.log(`  new iterates drawn per second     ${fmt(run.newIteratesFps)}`);
  console.log(`  main-thread work per drawn frame  median ${fmt(median(run.frameWork))} ms`);
  console.log(`  main-thread tasks                 ${longTaskText(run.longTasks)}   (goal: none over 50 ms)`);
  // What one frame carries (issue 9 §4: the worker thins a long trajectory to the states drawn and read).
  const z = await frameSize(page);
  console.log(
    `  frame size                        trajectory ${fmt((z.trajectory + z.steps) / 1000, 1)} kB (${z.states} states of ${STEPS + 1}), controls ${fmt(z.controls / 1000, 0)} kB, gradient ${fmt(z.gradient / 1000, 0)} kB`,
  );

  const cdp = await page.context().newCDPSession(page);
  const worker = await workerHeap(cdp);
  // A short drag first: the drag's code paths are compiled then (about 0.6 MB of code on a first
  // drag, in heap snapshots: bench/ui-heap.bench.ts), which is not an allocation per move.
  await pointerStorm(page, await grabTarget(page), DRAG_RATE, WARMUP_DRAG_MS, 120);
  await page.mouse.up();
  await recordStreamingFrames(page);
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
  console.log(`  streaming frames                  ${await streamingFrameText(page)}`);
  console.log(
    `  heap after forced GC, page        ${mb(pageBefore)} -> ${mb(pageAfter)} MB (${mb(pageAfter - pageBefore)} MB, ${fmt((pageAfter - pageBefore) / moves / 1000, 2)} kB per move)`,
  );
  console.log(
    `  heap after forced GC, worker      ${mb(workerBefore)} -> ${mb(workerAfter)} MB (${mb(workerAfter - workerBefore)} MB, ${fmt((workerAfter - workerBefore) / moves / 1000, 2)} kB per move; goal: within 2 MB)`,
  );
  await page.close();
}

/**
 * From now on, records the largest frame a streaming (unstopped) run sent: its trajectory (with the
 * step list) and its controls with the gradient (and their index list when thinned), in bytes.
 */
async function recordStreamingFrames(page: Page): Promise<void> {
  await page.evaluate(`(() => {
    const store = window.__stc.app.store;
    const accept = store.acceptFrame.bind(store);
    window.__frameBytes = { frames: 0, trajectory: 0, controls: 0 };
    store.acceptFrame = (f) => {
      const b = window.__frameBytes;
      if (f.stop === null) {
        b.frames++;
        b.trajectory = Math.max(b.trajectory, f.trajectory.byteLength + (f.trajectorySteps ? f.trajectorySteps.byteLength : 0));
        b.controls = Math.max(b.controls, f.controls.byteLength + f.gradient.byteLength +
          (f.thinnedControls ? f.thinnedControls.indices.byteLength : 0));
      }
      accept(f);
    };
  })()`);
}

async function streamingFrameText(page: Page): Promise<string> {
  const b = await page.evaluate<{ frames: number; trajectory: number; controls: number }>(
    'window.__frameBytes',
  );
  return `largest of ${b.frames}: trajectory ${fmt(b.trajectory / 1000, 1)} kB, controls + gradient ${fmt(b.controls / 1000, 1)} kB`;
}

/** Part 3: the rope at M = 32, N = 1,000 with 64,000 force controls: drag the tip's keyframe, hold still. */
async function ropeAtScale(browser: Browser, url: string): Promise<void> {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  await page.addInitScript({ content: PROBES });
  await page.goto(`${url}#scenario=${encodeURIComponent(JSON.stringify({ version: 2, ...ropeScenario }))}`);
  await page.getByTestId('target-handle').first().waitFor({ state: 'visible', timeout: 60_000 });
  const slider = page.getByTestId('speed');
  await slider.fill((await slider.getAttribute('max')) ?? '10');
  const first = await msUntilReached(page, ROPE_REACHED_M, 60_000);
  const m = ropeScenario.params.particles as number;
  console.log(
    `Rope: M = ${m}, N = ${ropeScenario.steps}, god forces (${2 * m * ropeScenario.steps} controls), L-BFGS, full speed; load average ${loadavg()[0]!.toFixed(1)}`,
  );
  console.log(`  first run reached to ${ROPE_REACHED_M} m   after ${fmt(first / 1000, 2)} s`);
  const z = await frameSize(page);
  console.log(
    `  frame size                        trajectory ${fmt((z.trajectory + z.steps) / 1000, 1)} kB (${z.states} states), controls ${fmt(z.controls / 1000, 0)} kB, gradient ${fmt(z.gradient / 1000, 0)} kB`,
  );
  await recordStreamingFrames(page);
  const c = await grabTarget(page);
  const d0 = await startWindow(page);
  const moves = await pointerStorm(page, c, DRAG_RATE, ROPE_DRAG_MS, 80);
  const drag = await endWindow(page, d0);
  const held = await msUntilReached(page, ROPE_REACHED_M, ROPE_REACH_TIMEOUT_MS);
  await page.mouse.up();
  console.log(
    `Drag of the tip's keyframe ${fmt(ROPE_DRAG_MS / 1000, 1)} s at ${DRAG_RATE} moves/s (${moves} moves), then held:`,
  );
  console.log(
    `  frames drawn per second           ${fmt(drag.drawnFps)}   (display ${fmt(drag.displayFps)}; goal >= 50)`,
  );
  console.log(
    `  new iterates drawn per second     ${fmt(drag.newIteratesFps)}   (the arc really changing; goal >= 50)`,
  );
  console.log(`  main-thread work per drawn frame  median ${fmt(median(drag.frameWork))} ms`);
  console.log(
    `  main-thread tasks                 ${longTaskText(drag.longTasks)}   (goal: none over 50 ms)`,
  );
  console.log(`  streaming frames                  ${await streamingFrameText(page)}`);
  console.log(
    `  held still -> tip within ${ROPE_REACHED_M} m    ${Number.isFinite(held) ? `${fmt(held / 1000, 2)} s` : `not within ${ROPE_REACH_TIMEOUT_MS / 1000} s`}   (goal: within 2 s)`,
  );
  await page.close();
}

/** How long the bench waits, at most, for the bouncing ball's run to stop (ms), and how long it then watches. */
const BOUNCE_STOP_TIMEOUT_MS = 120_000;
const BOUNCE_AFTER_STOP_MS = 1000;

/**
 * Resolves, polled once per animation frame, when `condition` (page-side JS, an expression) holds:
 * the ms it took, or NaN after `timeoutMs`; then `afterMs` more of display frames.
 */
async function msUntil(page: Page, condition: string, timeoutMs: number, afterMs = 0): Promise<number> {
  return page.evaluate<number>(`new Promise((resolve) => {
    const t0 = performance.now();
    const tick = () => {
      const now = performance.now();
      if (${condition}) {
        const took = now - t0;
        const after = () => (performance.now() - now >= ${afterMs} ? resolve(took) : requestAnimationFrame(after));
        after();
      } else if (now - t0 > ${timeoutMs}) resolve(NaN);
      else requestAnimationFrame(tick);
    };
    tick();
  })`);
}

/** Part 4: the bouncing ball at N = 100,000 with its thousands of contacts: start-up, the run, its stop. */
async function bounceAtScale(browser: Browser, url: string): Promise<void> {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  await page.addInitScript({ content: PROBES });
  await page.goto(`${url}#scenario=${encodeURIComponent(JSON.stringify(bounceAtScaleScenario))}`);
  await page.getByTestId('target-handle').first().waitFor({ state: 'visible', timeout: 60_000 });
  const slider = page.getByTestId('speed');
  await slider.fill((await slider.getAttribute('max')) ?? '10');
  console.log(
    `Bouncing ball: N = ${bounceAtScaleScenario.steps}, ledge, Gauss-Newton, full speed; load average ${loadavg()[0]!.toFixed(1)}`,
  );
  const shown = 'window.__stc.app.store.shownFrame';
  // Start-up: the page's first draws and the run's first two views (the initial guess flies some
  // 20 km, the next iterates are back at the ledge), each a Plotly pass of the whole figure.
  // From the page's start (the long-task probe is installed before the app's script).
  await msUntil(page, `(${shown}?.iteration ?? -1) >= 2`, 60_000);
  const startup = await endWindow(page, 0);
  console.log(
    `  start-up to iteration 2 drawn     ${fmt(startup.elapsedMs / 1000, 2)} s from the page's start, main-thread tasks ${longTaskText(startup.longTasks)}`,
  );
  const chart = 'window.__stc.app.mainChart.now';
  const calls = (): Promise<{ plotly: number; moves: number }> =>
    page.evaluate<{ plotly: number; moves: number }>(
      `({ plotly: ${chart}.plotlyCalls, moves: ${chart}.inPlaceMoves })`,
    );
  const c0 = await calls();
  const it0 = Number(await page.getByTestId('readout-iteration').textContent());
  const r0 = await startWindow(page);
  const stopped = await msUntil(page, `${shown}?.stop != null`, BOUNCE_STOP_TIMEOUT_MS, BOUNCE_AFTER_STOP_MS);
  const run = await endWindow(page, r0);
  const c1 = await calls();
  const it1 = Number(await page.getByTestId('readout-iteration').textContent());
  const stop = await page.evaluate<string>(`String(${shown}?.stop ?? 'none')`);
  console.log(
    `  run to its stop (${stop})        ${Number.isFinite(stopped) ? `${fmt(stopped / 1000, 2)} s more` : `not within ${BOUNCE_STOP_TIMEOUT_MS / 1000} s`}, iterations ${it0} to ${it1}, watched ${fmt(BOUNCE_AFTER_STOP_MS / 1000, 1)} s after it`,
  );
  console.log(`  frames drawn per second           ${fmt(run.drawnFps)}   (display ${fmt(run.displayFps)})`);
  console.log(`  main-thread tasks                 ${longTaskText(run.longTasks)}   (goal: none over 50 ms)`);
  console.log(
    `  main chart                        ${c1.plotly - c0.plotly} Plotly calls, ${c1.moves - c0.moves} moves in place`,
  );
  const marked = await page.evaluate<{ marked: number; states: number }>(`(() => {
    const gd = document.querySelector('[data-testid="main-chart"]');
    const b = gd.data.find((d) => d.name === 'bounces');
    return { marked: b ? b.x.length : 0, states: ${shown}?.trajectorySteps?.length ?? -1 };
  })()`);
  const counted = (await page.getByTestId('readout-bounces').textContent())?.split(' ')[0] ?? '?';
  console.log(
    `  contacts                          ${counted} counted, ${marked.marked} marked; ${marked.states} states drawn of ${bounceAtScaleScenario.steps + 1}`,
  );
  await page.close();
}

const server = await startPreview();
try {
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
  if (PART === 'all' || PART === 'points') await pointsAtScale(browser, server.url);
  if (PART === 'all' || PART === 'rope') await ropeAtScale(browser, server.url);
  if (PART === 'all' || PART === 'bounce') await bounceAtScale(browser, server.url);
  await browser.close();
} finally {
  server.stop();
}
