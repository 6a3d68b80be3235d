// Browser tests of the drawing path (issue 9 §1, §2 and issue 10 §6): the chart library is the basic
// partial bundle, loaded after the page, with a loading state and a clear failure with Retry; every
// trace type the charts draw is registered in it (a missing one is drawn as scatter without a word);
// while a target is dragged the arc is moved in place in the SVG exactly where Plotly would draw it;
// and a storm of pointer moves in one task is handed on once per animation frame.
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { TRACE_TYPES_USED } from '../../src/ui/plotly.ts';
import { chartDrawn, fullSpeed, openApp, targetCenter, waitOnTarget } from './helpers.ts';

/** Each drawn trace's type as given and as Plotly resolved it, for both charts. */
async function traceTypes(page: Page): Promise<{ given: string; drawn: string }[]> {
  return page.evaluate(() => {
    const out: { given: string; drawn: string }[] = [];
    for (const id of ['main-chart', 'convergence-chart']) {
      const gd = document.querySelector(`[data-testid="${id}"]`) as HTMLElement & {
        data?: { type?: string }[];
        _fullData?: { type?: string }[];
      };
      (gd.data ?? []).forEach((t, i) =>
        out.push({ given: t.type ?? 'scatter', drawn: gd._fullData?.[i]?.type ?? '(none)' }),
      );
    }
    return out;
  });
}

test('every trace type the charts draw is registered in the partial bundle and listed in TRACE_TYPES_USED', async ({
  page,
}) => {
  const errors = await openApp(page);
  await chartDrawn(page);
  await chartDrawn(page, 'convergence-chart');
  const presets = await page
    .getByTestId('preset')
    .locator('option')
    .evaluateAll((os) => os.map((o) => (o as HTMLOptionElement).value).filter((v) => v !== ''));
  expect(presets.length).toBeGreaterThan(2);
  const seen = new Set<string>();
  for (const id of presets) {
    await page.getByTestId('preset').selectOption(id);
    await expect.poll(async () => (await traceTypes(page)).length, { timeout: 15_000 }).toBeGreaterThan(5);
    for (const t of await traceTypes(page)) {
      // A type missing from the bundle would come back from Plotly as another (scatter) or none.
      expect(t.drawn).toBe(t.given);
      seen.add(t.given);
    }
  }
  for (const type of seen) expect(TRACE_TYPES_USED).toContain(type);
  expect(errors).toEqual([]);
});

test('the page works while the charts load, says so, and draws them when the chunk arrives', async ({
  page,
}) => {
  let release: () => void = () => undefined;
  const held = new Promise<void>((resolve) => (release = resolve));
  await page.route(/plotly[^/]*\.js$/, async (route) => {
    await held;
    await route.continue();
  });
  await page.goto('/');
  // The solver runs and the readout shows its iterates before Plotly has arrived.
  await expect(page.getByTestId('readout-iteration')).not.toHaveText('–');
  const status = page.getByTestId('chart-status');
  await expect(status).toHaveCount(2);
  await expect(status.first()).toHaveText('Loading charts…');
  release();
  await chartDrawn(page);
  await expect(status).toHaveCount(0);
});

test('a chart chunk that fails to load is said in the chart areas, and Retry loads it', async ({ page }) => {
  let fail = true;
  // The library's chunk only: /plotly.*\.js/ also failed plotlyAxes-*.js, a static import of the main
  // chart's chunk, which the browser keeps failed in its module map, so no Retry could bring it.
  await page.route(/\/plotly-basic[^/]*\.js$/, (route) => (fail ? route.abort('failed') : route.continue()));
  await page.goto('/');
  const status = page.getByTestId('chart-status').first();
  await expect(status).toContainText('The charts could not be loaded', { timeout: 30_000 });
  await expect(status).toContainText('The solver, fields and table still work.');
  // The rest of the page keeps working: the solver iterates.
  await expect(page.getByTestId('readout-iteration')).not.toHaveText('–');
  fail = false;
  await status.getByRole('button', { name: 'Retry' }).click();
  await chartDrawn(page);
  await expect(page.getByTestId('chart-status')).toHaveCount(0);
});

/** Centre in page px of a trace's j-th marker as drawn in the SVG (its translate). */
async function markerCenter(page: Page, traceName: string, j: number): Promise<{ x: number; y: number }> {
  return page.evaluate(
    ({ name, j }) => {
      const gd = document.querySelector('[data-testid="main-chart"]')!;
      for (const g of gd.querySelectorAll('.scatterlayer > g.trace')) {
        const datum = (g as Element & { __data__?: { trace: { name: string } }[] }).__data__;
        if (datum?.[0]?.trace.name !== name) continue;
        const p = g.querySelectorAll('g.points > path.point')[j];
        if (!p) break;
        const r = p.getBoundingClientRect();
        return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
      }
      // Not drawn (yet): NaN, not a throw, as this is read inside `expect.poll` (helpers.ts findTrace).
      return { x: NaN, y: NaN };
    },
    { name: traceName, j },
  );
}

test('while a target is dragged the arc is moved in place: drawn on the target, and Plotly agrees after release', async ({
  page,
}) => {
  const errors = await openApp(page);
  await fullSpeed(page);
  // Converged first: the view refits while the arc still moves, and under load a refit could come
  // between reading the handle's place and the press, which then missed the handle (the target stayed,
  // 88 px from where the pointer ended).
  await expect(page.getByTestId('readout-stop')).toContainText(/onverged/, { timeout: 20_000 });
  const c = await targetCenter(page);
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  await expect
    .poll(() => page.evaluate(() => window.__stc.app.store.draggingKeyframe), {
      message: 'the press took the target',
    })
    .not.toBeNull();
  for (let i = 1; i <= 10; i++) await page.mouse.move(c.x + 8 * i, c.y - 5 * i);
  await waitOnTarget(page);
  // The arc's marker at step 9 (drawn in place, no Plotly call) sits on the target's marker and
  // under the pointer (within a pixel or two: the target is rounded to a tenth of a pixel's metres).
  await expect
    .poll(async () => {
      const arc = await markerCenter(page, 'arc', 9);
      const target = await markerCenter(page, 'target', 0);
      return Math.hypot(arc.x - target.x, arc.y - target.y);
    })
    .toBeLessThan(1.5);
  const target = await markerCenter(page, 'target', 0);
  expect(Math.hypot(target.x - (c.x + 80), target.y - (c.y - 50))).toBeLessThan(2);
  await page.mouse.up();
  // After the release Plotly redraws from its own data (the view may refit): still on the target.
  await expect
    .poll(async () => {
      const arc = await markerCenter(page, 'arc', 9);
      const t = await markerCenter(page, 'target', 0);
      return Math.hypot(arc.x - t.x, arc.y - t.y);
    })
    .toBeLessThan(1.5);
  expect(errors).toEqual([]);
});

test('a storm of pointer moves in one task is handed on once, with the newest position', async ({ page }) => {
  const errors = await openApp(page);
  // Converged first, so the fitted view (and the handle) no longer move before the press.
  await fullSpeed(page);
  await expect(page.getByTestId('readout-stop')).toContainText(/onverged/, { timeout: 20_000 });
  const c = await targetCenter(page);
  await page.evaluate(() =>
    document.addEventListener(
      'pointerdown',
      (e) => ((window as unknown as { pid: number }).pid = e.pointerId),
      true,
    ),
  );
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  const before = await page.evaluate(() => {
    window.__stc.metrics.reset();
    return window.__stc.metrics.movesRecorded;
  });
  expect(before).toBe(0);
  // The chart's scale while the drag holds the view still (after the release it may refit to the arc).
  const mPerPx = await page.evaluate(() => {
    const fl = (
      document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
        _fullLayout: { xaxis: { range: [number, number]; _length: number } };
      }
    )._fullLayout.xaxis;
    return (fl.range[1] - fl.range[0]) / fl._length;
  });
  // 2,000 moves in one task, ending 60 px right of the start.
  await page.evaluate(
    ({ x, y }) => {
      const h = document.querySelector('[data-testid="target-handle"]')!;
      const pointerId = (window as unknown as { pid: number }).pid;
      for (let i = 1; i <= 2000; i++)
        h.dispatchEvent(
          new PointerEvent('pointermove', {
            pointerId,
            pointerType: 'mouse',
            isPrimary: true,
            bubbles: true,
            clientX: x + (60 * i) / 2000,
            clientY: y,
          }),
        );
    },
    { x: c.x, y: c.y },
  );
  await expect.poll(() => page.evaluate(() => window.__stc.metrics.movesRecorded)).toBe(1);
  // The one move handed on is the last: 60 px right of the lecture's x = 16 m. Within 3 px (the handle's centre and the rounding to a tenth of a pixel's metres); the first
  // move of the storm would be 0.03 px from the start. The fields follow a drag within
  // PANEL_DRAG_INTERVAL_MS (100 ms), so the field is polled while the button is still down.
  await expect
    .poll(async () =>
      Math.abs(Number(await page.getByTestId('field-target-x').inputValue()) - (16 + 60 * mPerPx)),
    )
    .toBeLessThan(3 * mPerPx);
  await page.mouse.up();
  expect(errors).toEqual([]);
});

test('the grab cursor over the arc is judged once per frame and follows the mouse on and off the arc', async ({
  page,
}) => {
  const errors = await openApp(page);
  await page.getByTestId('play').click(); // pause: the arc holds still under the mouse
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
  await chartDrawn(page);
  const wrap = page.locator('.chart-wrap');
  const p = await markerCenter(page, 'arc', 4);
  await page.mouse.move(p.x, p.y);
  await expect(wrap).toHaveClass(/arc-hover/);
  // 60 px left of the arc's point is open plot area (the arc rises almost straight up at x = 0..20 m).
  await page.mouse.move(p.x - 60, p.y);
  await expect(wrap).not.toHaveClass(/arc-hover/);
  expect(errors).toEqual([]);
});
