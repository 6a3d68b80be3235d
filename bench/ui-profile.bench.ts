// Where the main thread's time goes during a drag storm (issue 10 §6, issue 9 §1): drags the lecture's
// target in the built app at PROFILE_RATE pointer moves per second (default 1,000, dispatched in the page)
// for PROFILE_MS (default 4,000) at full solver speed under the CDP sampling profiler, and prints the
// functions with the most self time (by script: the app's own chunk, Plotly's, the browser's), the
// share of idle time, and the page's counters for the same window. Figures only, nothing asserted.
// `npx tsx bench/ui-profile.bench.ts` after `vite build` (PW_DIST for another build folder; PROFILE_STEPS
// for a long scenario with per-step forces instead of the lecture).
import { loadavg } from 'node:os';
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS } from '../playwright.config.ts';
import { findBrowser } from '../scripts/find-browser.ts';
import { startPreview } from '../scripts/preview.ts';
import { pointsAtScaleScenario } from './scaleScenarios.ts';
import {
  PROBES,
  endWindow,
  fmt,
  grabTarget,
  longTaskText,
  median,
  pointerStorm,
  startWindow,
} from './benchUtil.ts';

const RATE = Number(process.env.PROFILE_RATE ?? 1000);
const MS = Number(process.env.PROFILE_MS ?? 4000);
/** PROFILE_STEPS=100000: the scale benchmark's scenario (per-step forces, line search) instead of the lecture. */
const STEPS = Number(process.env.PROFILE_STEPS ?? 0);
/** PROFILE_DRAG=0: profile the app running at full speed with no drag (the scale bench's "running" window). */
const DRAG = process.env.PROFILE_DRAG !== '0';

interface ProfileNode {
  id: number;
  callFrame: { functionName: string; url: string; lineNumber: number; columnNumber: number };
}
interface Profile {
  nodes: ProfileNode[];
  samples: number[];
  timeDeltas: number[];
}

/** Self time per function (ms) and per script, from a CDP CPU profile. */
function selfTimes(p: Profile): {
  byFunction: [string, number][];
  byScript: [string, number][];
  totalMs: number;
} {
  const byId = new Map(p.nodes.map((n) => [n.id, n]));
  const fn = new Map<string, number>();
  const script = new Map<string, number>();
  let total = 0;
  for (let i = 0; i < p.samples.length; i++) {
    const ms = (p.timeDeltas[i] ?? 0) / 1000;
    const n = byId.get(p.samples[i]!)!;
    const f = n.callFrame;
    const file = f.url.split('/').pop() || '(native)';
    const key = `${f.functionName || '(anonymous)'}  ${file}:${f.lineNumber + 1}:${f.columnNumber + 1}`;
    fn.set(key, (fn.get(key) ?? 0) + ms);
    const s = f.url === '' ? f.functionName : file.replace(/-[\w-]{8}\.js$/, '.js');
    script.set(s, (script.get(s) ?? 0) + ms);
    total += ms;
  }
  const sort = (m: Map<string, number>): [string, number][] => [...m].sort((a, b) => b[1] - a[1]);
  return { byFunction: sort(fn), byScript: sort(script), totalMs: total };
}

async function main(): Promise<void> {
  const server = await startPreview();
  const browser = await chromium.launch({
    executablePath: findBrowser()?.path ?? '/usr/bin/chromium',
    args: CHROMIUM_ARGS,
  });
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    await page.addInitScript({ content: PROBES });
    await page.goto(
      STEPS > 0
        ? `${server.url}#scenario=${encodeURIComponent(JSON.stringify(pointsAtScaleScenario(STEPS)))}`
        : server.url,
    );
    await page.waitForFunction(
      () =>
        (window as unknown as { __stc?: { metrics: { firstChartDrawn: number | null } } }).__stc?.metrics
          .firstChartDrawn != null,
      undefined,
      { timeout: 60_000 },
    );
    const slider = page.getByTestId('speed');
    await slider.fill((await slider.getAttribute('max')) ?? '10');
    // A warm-up drag, so the profile shows steady state rather than first compilations.
    let c = await grabTarget(page);
    await pointerStorm(page, c, RATE, 1500, 110);
    await page.mouse.up();
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Profiler.enable');
    await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
    c = await grabTarget(page);
    const load = loadavg()[0]!.toFixed(1);
    const t0 = await startWindow(page);
    await cdp.send('Profiler.start');
    const moves = DRAG ? await pointerStorm(page, c, RATE, MS, 110) : 0;
    if (!DRAG) await page.mouse.up();
    if (!DRAG) await page.waitForTimeout(MS); // a measuring window, not a wait for a condition
    const { profile } = (await cdp.send('Profiler.stop')) as { profile: Profile };
    const w = await endWindow(page, t0);
    await page.mouse.up();
    const t = selfTimes(profile);
    const pct = (ms: number): string => `${((100 * ms) / t.totalMs).toFixed(1).padStart(5)} %`;
    console.log(
      `${DRAG ? `Drag storm ${RATE} moves/s` : 'Running, no drag,'} for ${fmt(w.elapsedMs / 1000, 2)} s (${moves} moves), load average ${load}: frames drawn per second ${fmt(w.drawnFps)}, work per drawn frame median ${fmt(median(w.frameWork))} ms, tasks ${longTaskText(w.longTasks)}`,
    );
    console.log(`Main thread by script (self time, ${fmt(t.totalMs, 0)} ms profiled):`);
    for (const [k, ms] of t.byScript.slice(0, 10))
      console.log(`  ${pct(ms)}  ${fmt(ms, 0).padStart(6)} ms  ${k}`);
    console.log('Top functions by self time:');
    for (const [k, ms] of t.byFunction.slice(0, 30))
      console.log(`  ${pct(ms)}  ${fmt(ms, 1).padStart(7)} ms  ${k}`);
  } finally {
    await browser.close();
    server.stop();
  }
}

void main();
