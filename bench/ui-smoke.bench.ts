// UI benchmark of the smoke (issue 22): the built app in Chromium on "Move the puff" (n = 64, N = 60,
// per-face forces: 483,840 controls, L-BFGS). Prints
//   1. a 3 s drag of the target on the field canvas at 60 pointer moves/s, from (0.68, 0.62) to
//      (0.55, 0.7): frames drawn per second (the field canvas's paints), the worker's frames of the
//      current run drawn per second, main-thread work per drawn frame, long tasks (goals: >= 30 frames
//      drawn per second, no task over 50 ms), and the bytes of the largest frame a streaming run sent,
//      by part (what is drawn: the density images of the carried steps, the thinned wind, the history);
//   2. the hold: from the last move (the target then held still and released), the time until the
//      drawn run's objective is within 10 % of what 200 cold L-BFGS iterations reach on the held target
//      in Node (goal: within 5 s). The page's objective is recorded once per animation frame for 20 s;
//      the cold reference is computed after the browser has closed, so it does not share the cores.
// Figures only: nothing is asserted. Run with `npm run bench:ui` (after a `vite build`), or alone:
// `npx tsx bench/ui-smoke.bench.ts`.
import { loadavg } from 'node:os';
import { chromium } from '@playwright/test';
import type { Page } from '@playwright/test';
import { CHROMIUM_ARGS } from '../playwright.config.ts';
import { startPreview } from '../scripts/preview.ts';
import { Problem, createOptimizer, loadSystems, parseScenario, runToStop } from '../src/core/index.ts';
import { PROBES, endWindow, fmt, longTaskText, median, startWindow } from './benchUtil.ts';

const WARMUP_MS = 3000;
const DRAG_MS = 3000;
const DRAG_RATE = 60;
/** How long the page's objective is recorded after the last move (ms). */
const HOLD_RECORD_MS = 20_000;
const COLD_ITERATIONS = 200;
/** Reached: the objective within this factor of the cold reference. */
const WITHIN = 1.1;

/**
 * Installed before the app's script: counts the field canvas's paints (one drawImage of the density
 * per painted frame; the view paints at most once per animation frame), the frames a user sees change
 * while dragging (the target's outline follows the pointer, the density shows the latest iterate).
 */
const FIELD_PAINTS = `
  window.__fieldPaints = 0;
  const drawImage = CanvasRenderingContext2D.prototype.drawImage;
  CanvasRenderingContext2D.prototype.drawImage = function (...args) {
    if (this.canvas.dataset.testid === 'field-canvas') window.__fieldPaints++;
    return drawImage.apply(this, args);
  };
`;

/** The field canvas's page px of unit-square point (x, y) (y up, the square centred in the canvas). */
async function squarePoint(page: Page): Promise<(x: number, y: number) => { x: number; y: number }> {
  const c = (await page.getByTestId('field-canvas').boundingBox())!;
  const side = Math.min(c.width, c.height);
  return (x, y) => ({
    x: c.x + (c.width - side) / 2 + x * side,
    y: c.y + (c.height - side) / 2 + (1 - y) * side,
  });
}

/**
 * Pointer moves on the field canvas at `perSecond` for `ms`, dispatched from the page (a driver's own
 * moves are far too slow here): a loop of `radiusPx` from `center` drifting to `end`, where it
 * stops. Resolves with the moves sent.
 */
async function canvasStorm(
  page: Page,
  center: { x: number; y: number },
  end: { x: number; y: number },
  perSecond: number,
  ms: number,
  radiusPx: number,
): Promise<number> {
  const args = JSON.stringify({
    cx: center.x,
    cy: center.y,
    dx: end.x - center.x,
    dy: end.y - center.y,
    rate: perSecond,
    duration: ms,
    radius: radiusPx,
  });
  return page.evaluate(`((o) => new Promise((resolve) => {
    const c = document.querySelector('[data-testid="field-canvas"]');
    const pointerId = window.__pointerId ?? 1;
    const t0 = performance.now();
    const total = Math.floor((o.duration * o.rate) / 1000);
    let sent = 0;
    const tick = () => {
      const t = performance.now() - t0;
      const due = Math.min(Math.floor((t * o.rate) / 1000), total);
      while (sent < due) {
        sent++;
        const u = sent / total,
          a = 2 * Math.PI * u;
        c.dispatchEvent(new PointerEvent('pointermove', {
          pointerId, pointerType: 'mouse', isPrimary: true, bubbles: true,
          clientX: o.cx + o.radius * Math.sin(a) + u * o.dx,
          clientY: o.cy - o.radius * (1 - Math.cos(a)) + u * o.dy,
        }));
      }
      if (t >= o.duration) resolve(sent);
      else setTimeout(tick, 1);
    };
    tick();
  }))(${args})`);
}

/**
 * From now on, records the largest frame a streaming run sent, in bytes by part: every typed array
 * the frame carries (at its top level and one level down), summed by the part's name.
 */
async function recordFrames(page: Page): Promise<void> {
  await page.evaluate(`(() => {
    const store = window.__stc.app.store;
    const accept = store.acceptFrame.bind(store);
    window.__smokeFrames = { frames: 0, largest: 0, parts: {} };
    const bytesOf = (v, depth) => {
      if (ArrayBuffer.isView(v)) return v.byteLength;
      if (depth > 0 && v && typeof v === 'object') {
        let s = 0;
        for (const k of Object.keys(v)) s += bytesOf(v[k], depth - 1);
        return s;
      }
      return 0;
    };
    store.acceptFrame = (f) => {
      const r = window.__smokeFrames;
      if (f.stop === null) {
        r.frames++;
        const parts = {};
        let total = 0;
        for (const k of Object.keys(f)) {
          const b = bytesOf(f[k], 2);
          if (b > 0) { parts[k] = b; total += b; }
        }
        if (total > r.largest) { r.largest = total; r.parts = parts; }
      }
      accept(f);
    };
  })()`);
}

/** Records (ms since now, objective) of every drawn frame of the current run for `ms`. */
async function recordObjective(page: Page, ms: number): Promise<[number, number][]> {
  return page.evaluate<[number, number][]>(`new Promise((resolve) => {
    const t0 = performance.now();
    const s = window.__stc.app.store;
    const out = [];
    const tick = () => {
      const f = s.frame;
      const now = performance.now();
      if (f && f.runId === s.runId) out.push([now - t0, f.objective]);
      if (now - t0 > ${ms}) resolve(out);
      else requestAnimationFrame(tick);
    };
    tick();
  })`);
}

const server = await startPreview();
let held: [number, number][];
let heldScenario: string;
try {
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  await page.addInitScript({ content: PROBES + FIELD_PAINTS });
  await page.goto(`${server.url}?preset=smoke-move`);
  await page.getByTestId('field-canvas').waitFor({ state: 'visible', timeout: 60_000 });
  await page.getByTestId('field-info').filter({ hasText: 'controls' }).waitFor({ timeout: 60_000 });
  console.log(
    `UI benchmark of the smoke: "Move the puff", n = 64, N = 60, per-face forces (483,840 controls), L-BFGS; load average ${loadavg()[0]!.toFixed(1)}`,
  );
  await page.waitForTimeout(WARMUP_MS); // the first run's start, not a wait for a condition
  await recordFrames(page);
  const at = await squarePoint(page);
  const grab = at(0.68, 0.62); // the preset's target, dragged to (0.55, 0.7)
  await page.mouse.move(grab.x, grab.y);
  await page.mouse.down();
  const w0 = await startWindow(page);
  const paints0 = await page.evaluate<number>('window.__fieldPaints');
  const moves = await canvasStorm(
    page,
    grab,
    at(0.55, 0.7),
    DRAG_RATE,
    DRAG_MS,
    0.1 * (at(1, 0).x - at(0, 0).x),
  );
  const drag = await endWindow(page, w0);
  const paints = (await page.evaluate<number>('window.__fieldPaints')) - paints0;
  const hold = recordObjective(page, HOLD_RECORD_MS);
  await page.mouse.up();
  held = await hold;
  heldScenario = await page.evaluate(() => JSON.stringify(window.__stc.app.store.scenario));
  const frames = await page.evaluate<{ frames: number; largest: number; parts: Record<string, number> }>(
    'window.__smokeFrames',
  );
  console.log(`Drag of the target ${fmt(DRAG_MS / 1000, 1)} s at ${DRAG_RATE} moves/s (${moves} moves):`);
  console.log(
    `  frames drawn per second           ${fmt((paints * 1000) / drag.elapsedMs)}   (display ${fmt(drag.displayFps)}; goal >= 30)`,
  );
  console.log(
    `  worker frames drawn per second    ${fmt(drag.drawnFps)}   (of the current run; ${fmt(drag.newIteratesFps)} new iterates)`,
  );
  console.log(`  main-thread work per drawn frame  median ${fmt(median(drag.frameWork))} ms`);
  console.log(
    `  main-thread tasks                 ${longTaskText(drag.longTasks)}   (goal: none over 50 ms)`,
  );
  const parts = Object.entries(frames.parts)
    .map(([k, b]) => `${k} ${fmt(b / 1000, 1)} kB`)
    .join(', ');
  console.log(
    `  streaming frames                  largest of ${frames.frames}: ${fmt(frames.largest / 1000, 1)} kB (${parts})`,
  );
  await browser.close();
} finally {
  server.stop();
}

// The cold reference on the held target, in Node with the browser closed.
await loadSystems();
const parsed = parseScenario(JSON.parse(heldScenario));
if (!parsed.ok) throw new Error(`the held scenario does not parse: ${JSON.stringify(parsed)}`);
const s = parsed.scenario;
const p = new Problem(s);
const t0 = performance.now();
const coldAt: number[] = [];
const cold = runToStop(
  createOptimizer(p, p.initialControls(), { ...s.optimizer, maxIterations: COLD_ITERATIONS }),
  (o) => coldAt.push(o.objective),
);
const coldS = (performance.now() - t0) / 1000;
const goal = WITHIN * cold.objective;
const reached = held.find(([, f]) => f <= goal);
const k = s.keyframes[0]!.position;
console.log(`Held still at (${fmt(k[0], 3)}, ${fmt(k[1], 3)}) and released:`);
console.log(
  `  ${COLD_ITERATIONS} cold L-BFGS iterations (Node)    objective ${cold.objective.toExponential(3)} (${cold.iterations} iterations, ${fmt(coldS, 1)} s)`,
);
console.log(
  `  drawn objective within ${Math.round((WITHIN - 1) * 100)} %        ${reached ? `after ${fmt(reached[0] / 1000, 2)} s` : `not within ${HOLD_RECORD_MS / 1000} s (last ${held.length > 0 ? held[held.length - 1]![1].toExponential(3) : 'none'})`}   (goal: within 5 s)`,
);
const drawnAt = (sec: number): string => {
  let f = NaN;
  for (const [t, v] of held) if (t <= sec * 1000) f = v;
  return Number.isFinite(f) ? f.toExponential(2) : '–';
};
console.log(`  drawn objective after 1, 2, 5, 10, 20 s   ${[1, 2, 5, 10, 20].map(drawnAt).join(', ')}`);
console.log(
  `  cold objective after 10, 25, 50, 100, 200 iterations   ${[10, 25, 50, 100, 200].map((i) => coldAt[Math.min(i, coldAt.length - 1)]!.toExponential(2)).join(', ')}`,
);
