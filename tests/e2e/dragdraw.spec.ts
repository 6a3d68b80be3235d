// Browser tests of what the page draws while a target is dragged (issue 9 §1): the lesson panel keeps
// its MathML and rewrites only the numbers that changed (a fresh innerHTML per frame rebuilt the layout
// of every element in it, a full-page layout each frame); the predicted arc is left out while the target
// moves and comes back when it is let go; the convergence chart is not redrawn during the drag and is
// again after; and a target held against the chart's edge grows the view in steps at most five times a
// second (each growth is a Plotly relayout). Every wait polls a condition with a bound; nothing sleeps.
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { dragEnded, fullSpeed, openApp, targetCenter, traces } from './helpers.ts';
import { PANEL_DRAG_INTERVAL_MS } from '../../src/ui/settings.ts';

/** Presses the lecture's target and moves it by (dx, dy) px in `steps` moves, leaving the button down. */
async function grabAndMove(page: Page, dx: number, dy: number, steps = 8): Promise<{ x: number; y: number }> {
  const c = await targetCenter(page);
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  await page.mouse.move(c.x + dx, c.y + dy, { steps });
  return { x: c.x + dx, y: c.y + dy };
}

/** The app's run id and the drawn frame's iteration (window.__stc.state()). */
async function runState(page: Page): Promise<{ runId: number; frameRunId: number | null }> {
  return page.evaluate(() => {
    const s = window.__stc.state();
    return { runId: s.runId, frameRunId: s.frameRunId };
  });
}

test('during a drag the lesson keeps its MathML nodes and only numbers change; the predicted arc waits for the release', async ({
  page,
}) => {
  const errors = await openApp(page);
  await page.getByTestId('lesson-tab-3').click();
  const step = page.getByTestId('lesson-step-3');
  await expect(step).toBeVisible();
  await expect(page.getByTestId('lesson-where')).toContainText('Iteration');
  await expect.poll(async () => (await traces(page)).some((t) => t.name === 'predicted')).toBe(true);
  // Watch the step's subtree from here on: element insertions and removals against text rewrites.
  await step.evaluate((el) => {
    const w = window as unknown as { __lessonMut: { nodes: number; text: number }; __firstMn: Element };
    w.__lessonMut = { nodes: 0, text: 0 };
    w.__firstMn = el.querySelector('mn')!;
    new MutationObserver((records) => {
      for (const r of records) {
        if (r.type === 'childList') {
          // A text node swapped for another is still a text rewrite; an element is structure.
          const elements = [...r.addedNodes, ...r.removedNodes].some((n) => n.nodeType === Node.ELEMENT_NODE);
          if (elements) w.__lessonMut.nodes++;
          else w.__lessonMut.text++;
        } else w.__lessonMut.text++;
      }
    }).observe(el, { subtree: true, childList: true, characterData: true, attributes: true });
  });
  // The tab's click may have scrolled the lesson into view: the chart back for the press.
  await page.getByTestId('main-chart').scrollIntoViewIfNeeded();
  const before = await runState(page);
  const p = await grabAndMove(page, 40, -30);
  // The drag has started runs and drawn their iterates.
  await expect
    .poll(async () => (await runState(page)).runId, { timeout: 15_000 })
    .toBeGreaterThan(before.runId + 1);
  for (let k = 0; k < 6; k++) await page.mouse.move(p.x - 4 * k, p.y + 3 * k, { steps: 2 });
  await expect
    .poll(() =>
      page.evaluate(() => (window as unknown as { __lessonMut: { text: number } }).__lessonMut.text),
    )
    .toBeGreaterThan(0);
  // While the button is down: no predicted arc, and the note says why.
  expect((await traces(page)).some((t) => t.name === 'predicted')).toBe(false);
  await expect(page.getByTestId('predicted-note')).toContainText('let go');
  const mut = await page.evaluate(() => {
    const w = window as unknown as { __lessonMut: { nodes: number; text: number }; __firstMn: Element };
    return { ...w.__lessonMut, connected: w.__firstMn.isConnected };
  });
  expect(mut.nodes).toBe(0);
  expect(mut.connected).toBe(true);
  await page.mouse.up();
  await dragEnded(page);
  await expect
    .poll(async () => (await traces(page)).some((t) => t.name === 'predicted'), { timeout: 15_000 })
    .toBe(true);
  expect(errors).toEqual([]);
});

test('the convergence chart stands still during a drag and follows the run again after it', async ({
  page,
}) => {
  const errors = await openApp(page);
  await fullSpeed(page);
  const chart = page.getByTestId('convergence-chart');
  await expect(chart).toBeVisible();
  /** Plotly's draws of the convergence chart so far (its afterplot events). */
  await chart.evaluate((gd) => {
    const w = window as unknown as { __convergenceDraws: number };
    w.__convergenceDraws = 0;
    (gd as unknown as { on(e: string, f: () => void): void }).on(
      'plotly_afterplot',
      () => w.__convergenceDraws++,
    );
  });
  const draws = (): Promise<number> =>
    page.evaluate(() => (window as unknown as { __convergenceDraws: number }).__convergenceDraws);
  const before = await runState(page);
  const p = await grabAndMove(page, 30, -20);
  await expect
    .poll(async () => (await runState(page)).runId, { timeout: 15_000 })
    .toBeGreaterThan(before.runId + 3);
  const during = await draws();
  const pressed = await page.evaluate(() => performance.now());
  // More runs replace each other while the button stays down, for over a second (the chart used to
  // be redrawn once a second during a drag); it is not drawn for any of them.
  for (let k = 0; k < 600; k++) {
    await page.mouse.move(p.x + 3 * (k % 10), p.y - 2 * (k % 10), { steps: 2 });
    if ((await page.evaluate(() => performance.now())) - pressed > 1500) break;
  }
  expect((await runState(page)).runId).toBeGreaterThan(before.runId + 8);
  expect(await draws()).toBe(during);
  await page.mouse.up();
  await expect.poll(draws, { timeout: 15_000 }).toBeGreaterThan(during);
  expect(errors).toEqual([]);
});

test('a target held against the chart’s bottom edge grows the view in steps, at most five a second', async ({
  page,
}) => {
  const errors = await openApp(page);
  await fullSpeed(page);
  const gd = page.getByTestId('main-chart');
  const box = (await gd.locator('.nsewdrag').first().boundingBox())!;
  // Plotly's relayouts of the main chart while the pointer stays in the edge's margin.
  await gd.evaluate((el) => {
    const w = window as unknown as { __growths: number[]; __lastY0: number | null };
    w.__growths = [];
    w.__lastY0 = null;
    (el as unknown as { on(e: string, f: () => void): void }).on('plotly_afterplot', () => {
      const y0 = (el as unknown as { _fullLayout: { yaxis: { range: number[] } } })._fullLayout.yaxis
        .range[0]!;
      if (w.__lastY0 !== null && y0 < w.__lastY0) w.__growths.push(performance.now());
      w.__lastY0 = y0;
    });
  });
  const c = await targetCenter(page);
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  // Into the plot's bottom 2 % and held there with small moves (a hand never holds perfectly still).
  const edgeY = box.y + box.height * 0.985;
  await page.mouse.move(c.x, edgeY, { steps: 6 });
  for (let k = 0; k < 400; k++) {
    const n = await page.evaluate(() => (window as unknown as { __growths: number[] }).__growths.length);
    if (n >= 4) break;
    await page.mouse.move(c.x + (k % 2 === 0 ? 1 : -1), edgeY, { steps: 1 });
  }
  const growths = await page.evaluate(() => (window as unknown as { __growths: number[] }).__growths);
  await page.mouse.up();
  expect(growths.length).toBeGreaterThanOrEqual(4);
  // VIEW_GROW_INTERVAL_MS = 200 between growths (a little less: the timestamps are Plotly's, after drawing).
  for (let i = 1; i < growths.length; i++) expect(growths[i]! - growths[i - 1]!).toBeGreaterThan(150);
  expect(errors).toEqual([]);
});

test('a preset chosen and paused at once is drawn with its own data, not the previous preset’s', async ({
  page,
}) => {
  const errors = await openApp(page);
  await page.getByTestId('system-select').selectOption('rope');
  await expect
    .poll(async () => (await traces(page)).some((t) => t.name === 'chain'), { timeout: 15_000 })
    .toBe(true);
  // The hang has four keyframes, the whip one: chosen, then paused before its run shows anything.
  await page.getByTestId('preset').selectOption('rope-hang');
  const play = page.getByTestId('play');
  if ((await play.getAttribute('aria-pressed')) === 'true') await play.click();
  /** The target labels Plotly drew (SVG text), against the four of the hang's data. */
  const drawnTargetLabels = (): Promise<number> =>
    page.evaluate(() => {
      const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
        data: { name?: string }[];
      };
      const i = gd.data.findIndex((t) => t.name === 'target');
      for (const g of gd.querySelectorAll('.scatterlayer > g.trace')) {
        const d = (g as Element & { __data__?: { trace?: { index?: number } }[] }).__data__;
        if (d?.[0]?.trace?.index === i) return g.querySelectorAll('g.textpoint text').length;
      }
      return -1;
    });
  // Was 1 for good: Plotly.react ignored the new arrays while `datarevision` stayed the same.
  await expect.poll(drawnTargetLabels, { timeout: 15_000 }).toBe(4);
  expect(errors).toEqual([]);
});

test('while a target is dragged the readout redraws at most every 100 ms and the chart at every frame; after the release it shows the drawn iterate', async ({
  page,
}) => {
  const errors = await openApp(page);
  await fullSpeed(page);
  // Every change of the readout's numbers, by the animation frame that wrote it: a MutationObserver
  // sees each write, and `document.timeline.currentTime` there is that frame's timestamp (the one
  // requestAnimationFrame gave the render scheduler), not the moment the observer runs, which under
  // load lags the timestamp by however long the frame's other drawing took.
  await page.getByTestId('readout-objective').evaluate((el) => {
    const w = window as unknown as { __readoutAt: number[] };
    w.__readoutAt = [];
    new MutationObserver(() => w.__readoutAt.push(Number(document.timeline.currentTime))).observe(el, {
      subtree: true,
      childList: true,
      characterData: true,
    });
  });
  const drawn = (): Promise<{ frames: number[]; readout: number[] }> =>
    page.evaluate(() => {
      const w = window as unknown as { __readoutAt: number[] };
      return { frames: [...window.__stc.metrics.frameTimes], readout: [...w.__readoutAt] };
    });
  const c = await targetCenter(page);
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  const start = await page.evaluate(() => performance.now());
  // Moves until the chart has drawn 30 frames of the drag (bounded: 600 moves).
  let k = 0;
  for (; k < 600; k++) {
    await page.mouse.move(c.x + 30 * Math.sin(k / 8), c.y - 20 * Math.sin(k / 5), { steps: 1 });
    if (k % 10 === 9 && (await drawn()).frames.filter((t) => t > start).length >= 30) break;
  }
  const during = await drawn();
  await page.mouse.up();
  const frames = during.frames.filter((t) => t > start);
  const readout = during.readout.filter((t) => t > start);
  expect(frames.length).toBeGreaterThanOrEqual(30);
  expect(readout.length).toBeGreaterThan(0);
  expect(readout.length).toBeLessThan(frames.length);
  // Gaps between readout redraws, frame timestamp to frame timestamp: at least PANEL_DRAG_INTERVAL_MS
  // (100 ms; the timestamps are coarsened to 0.1 ms).
  for (let i = 1; i < readout.length; i++)
    expect(readout[i]! - readout[i - 1]!).toBeGreaterThanOrEqual(PANEL_DRAG_INTERVAL_MS - 0.2);
  await dragEnded(page);
  // After the release the readout is the drawn frame's again, at once and for good.
  await expect
    .poll(() =>
      page.evaluate(() => {
        const s = window.__stc.state();
        const shown = document.querySelector('[data-testid="readout-objective"]')!.textContent ?? '';
        return (
          s.objective !== null && Math.abs(Number(shown) - s.objective) <= 1e-7 * Math.max(1, s.objective)
        );
      }),
    )
    .toBe(true);
  expect(errors).toEqual([]);
});
