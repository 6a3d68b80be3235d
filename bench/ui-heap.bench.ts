// What a long drag keeps on the main thread (issue 10 §5), found by heap snapshots: drags the lecture's
// target in the built app at 250 pointer moves per second (dispatched in the page, as a fast mouse does),
// takes a heap snapshot after a warm-up and others at intervals, and prints, for each interval, the
// objects allocated since the first snapshot and still alive, by class (largest first), with a few
// retainer paths of the largest classes. Figures only, nothing asserted.
// `npx tsx bench/ui-heap.bench.ts` (after `vite build`); HEAP_MINUTES (default 3) sets the length,
// HEAP_SNAPSHOTS (default 3) the number of snapshots after the first; HEAP_STEPS=100000 drags the scale
// benchmark's scenario (per-step forces, 200,002 controls) instead of the lecture, HEAP_RATE (default
// 250) sets the pointer moves per second and HEAP_WARMUP_MS (default 20,000) the warm-up drag.
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS } from '../playwright.config.ts';
import { findBrowser } from '../scripts/find-browser.ts';
import { startPreview } from '../scripts/preview.ts';
import { PROBES, grabTarget, pointerStorm } from './benchUtil.ts';
import { pointsAtScaleScenario } from './scaleScenarios.ts';
import {
  diffSummaries,
  nodeIds,
  retainerPaths,
  sampleStrings,
  summarize,
  takeSnapshot,
} from './heapSnapshot.ts';

const MINUTES = Number(process.env.HEAP_MINUTES ?? 3);
const SNAPSHOTS = Number(process.env.HEAP_SNAPSHOTS ?? 3);
const MOVES_PER_SECOND = Number(process.env.HEAP_RATE ?? 250);
const STEPS = Number(process.env.HEAP_STEPS ?? 0);
const WARMUP_MS = Number(process.env.HEAP_WARMUP_MS ?? 20_000);

async function main(): Promise<void> {
  const server = await startPreview();
  const browser = await chromium.launch({
    executablePath: findBrowser()?.path ?? '/usr/bin/chromium',
    args: [...CHROMIUM_ARGS, '--js-flags=--expose-gc'],
  });
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    await page.addInitScript(PROBES);
    await page.goto(
      STEPS > 0
        ? `${server.url}#scenario=${encodeURIComponent(JSON.stringify(pointsAtScaleScenario(STEPS)))}`
        : server.url,
    );
    await page.waitForFunction(() => (window as unknown as { __stc?: unknown }).__stc !== undefined);
    await page.getByTestId('target-handle').waitFor({ state: 'visible', timeout: 60_000 });
    const slider = page.getByTestId('speed');
    await slider.fill((await slider.getAttribute('max')) ?? '10');
    const cdp = await page.context().newCDPSession(page);
    const drag = async (ms: number): Promise<number> => {
      const c = await grabTarget(page);
      const n = await pointerStorm(page, c, MOVES_PER_SECOND, ms, 100);
      await page.mouse.up();
      return n;
    };
    await drag(WARMUP_MS); // warm-up: every code path compiled, every lazy chunk loaded
    const first = await takeSnapshot(cdp);
    const firstIds = nodeIds(first);
    const used0 = first.nodes.length;
    console.log(`snapshot 0 after the warm-up: ${used0 / first.snapshot.meta.node_fields.length} nodes`);
    const t0 = Date.now();
    for (let k = 1; k <= SNAPSHOTS; k++) {
      const moves = await drag((MINUTES * 60_000) / SNAPSHOTS);
      const snap = await takeSnapshot(cdp);
      const fresh = summarize(snap, firstIds);
      let total = 0;
      for (const v of fresh.values()) total += v.bytes;
      console.log(
        `\nsnapshot ${k} at +${((Date.now() - t0) / 60_000).toFixed(2)} min (${moves} moves in this interval): ` +
          `${(total / 1e6).toFixed(3)} MB in objects allocated since snapshot 0 and still alive`,
      );
      const rows = diffSummaries(new Map(), fresh, 20);
      for (const r of rows)
        console.log(
          `  ${(r.dBytes / 1e3).toFixed(1).padStart(9)} kB  ${String(r.count).padStart(7)}  ${r.key}`,
        );
      if (k === SNAPSHOTS) {
        for (const r of rows.slice(0, 4)) {
          console.log(`retainers of new ${r.key}:`);
          for (const p of retainerPaths(snap, r.key, 3, 10, firstIds)) console.log(`    ${p}`);
          if (r.key.startsWith('string'))
            for (const t of sampleStrings(snap, r.key, 6, firstIds))
              console.log(`    text: ${JSON.stringify(t)}`);
        }
      }
    }
  } finally {
    await browser.close();
    server.stop();
  }
}

void main();
