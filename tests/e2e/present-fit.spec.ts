// Presentation mode's table fit (issue 10 §7): the table block narrows one timestep column at a time
// while its scroller overflows, and a transient layout (a lazily loaded view arriving, fonts, a chart
// not yet sized) must not ratchet it down for good: once the scroller's box is wide again, the table
// comes back to the lecture's 10 timestep columns, and it does not swing back and forth.
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { openApp } from './helpers.ts';

test.use({ viewport: { width: 1024, height: 768 }, deviceScaleFactor: 1 });

test('a scroller squeezed for a moment narrows the table; released, the table has its 10 columns again', async ({
  page,
}) => {
  const errors = await openApp(page, '/?present=1');
  const columns = page.locator('#sensitivity-table thead th[data-step]');
  await expect(columns).toHaveCount(10, { timeout: 20_000 });

  // A transient squeeze: the scroller's box is 300 px wide, too narrow for 10 columns of numbers.
  await page.evaluate(() => {
    (document.querySelector('.table-scroll') as HTMLElement).style.maxWidth = '300px';
  });
  await expect
    .poll(() => columns.count(), { timeout: 20_000, message: 'the squeezed table narrows' })
    .toBeLessThan(10);
  const squeezed = await columns.count();
  expect(squeezed).toBeGreaterThanOrEqual(4); // PRESENT_TABLE_MIN_STEP_COLUMNS

  // Released: the box is as wide as before, the window never changed size.
  await page.evaluate(() => {
    (document.querySelector('.table-scroll') as HTMLElement).style.maxWidth = '';
  });
  await expect(columns).toHaveCount(10, { timeout: 20_000 });
  // ... and it fits its scroller (no horizontal scrolling) and stays at 10 over the next frames.
  const fits = await page.evaluate(() => {
    const s = document.querySelector('.table-scroll') as HTMLElement;
    return s.scrollWidth <= s.clientWidth + 1;
  });
  expect(fits).toBe(true);
  const counts = await page.evaluate(
    () =>
      new Promise<number[]>((resolve) => {
        const seen: number[] = [];
        const tick = (): void => {
          seen.push(document.querySelectorAll('#sensitivity-table thead th[data-step]').length);
          if (seen.length < 30) requestAnimationFrame(tick);
          else resolve(seen);
        };
        requestAnimationFrame(tick);
      }),
  );
  expect(counts).toEqual(new Array(30).fill(10));
  expect(errors).toEqual([]);
});

test('at 1024×768 the table shows the slides’ digits, keeps the target step’s column, and the x title is clear of the buttons', async ({
  page,
}) => {
  test.setTimeout(120_000);
  const errors = await openApp(page, '/?present=1&play=0');
  const table = page.getByTestId('sensitivity-table');
  const cells = (): Promise<string[]> =>
    table.locator('tbody td').evaluateAll((tds) => tds.map((td) => td.textContent ?? ''));
  const steps = (): Promise<string[]> => table.locator('thead th[data-step]').allTextContents();
  const step = async (to: number): Promise<void> => {
    await page.getByTestId('step').click();
    await expect(page.getByTestId('readout-iteration')).toHaveText(String(to), { timeout: 20_000 });
  };
  await step(1);
  // The lecture's iteration 1 as the slides print it (4 significant digits read 38.7, 67.61, −10.3).
  await expect(table.getByTestId('table-objective')).toHaveText('38.762896', { timeout: 15_000 });
  await expect
    .poll(cells, { timeout: 15_000 })
    .toEqual(expect.arrayContaining(['38.704', '67.608', '96.016', '78.12', '-80.352']));
  expect((await cells()).some((t) => /^[-−]10\.296$/.test(t))).toBe(true);
  // The lecture's whole table, steps 0-9, beside the gradient and φ.
  await expect.poll(steps, { timeout: 15_000 }).toEqual(['0', '1', '2', '3', '4', '5', '6', '7', '8', '9']);
  // The lecture's widest digits (iteration 2's 10.3516 and −9.49248) still fit all ten columns at
  // 1024 px, so the whole table stays on the wall through the lecture's six iterations.
  for (let i = 2; i <= 6; i++) {
    await step(i);
    await expect
      .poll(steps, { timeout: 15_000, message: `iteration ${i}: steps 0-9` })
      .toEqual(['0', '1', '2', '3', '4', '5', '6', '7', '8', '9']);
    const fits = await page.evaluate(() => {
      const s = document.querySelector('.table-scroll') as HTMLElement;
      return s.scrollWidth <= s.clientWidth + 1 && document.documentElement.scrollHeight <= innerHeight;
    });
    expect(fits, `iteration ${i}: the block fits, the page does not scroll`).toBe(true);
  }
  // The x axis's title is on screen and under none of the chart's buttons.
  expect(await xTitleCoveredBy(page)).toEqual([]);
  expect(errors).toEqual([]);
});

/** The chart's buttons that cover the x axis's title (its words, "x (m)"), or ['no x title']. */
function xTitleCoveredBy(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const title = Array.from(document.querySelectorAll('[data-testid="main-chart"] text')).find(
      (t) => t.textContent === 'x (m)',
    );
    if (!title) return ['no x title'];
    const a = title.getBoundingClientRect();
    return Array.from(document.querySelectorAll('.stage button'))
      .map((b) => [b.textContent ?? '', b.getBoundingClientRect()] as const)
      .filter(
        ([, b]) =>
          b.width > 0 && a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom,
      )
      .map(([name]) => name);
  });
}

test('in German the chart’s buttons keep clear of the x title at 1024×768 and 1280×720', async ({ page }) => {
  // German words are longer: the row of the chart's buttons (true proportions, the lab, measure)
  // reached under the x title in its corner at 1024 px.
  for (const size of [
    { width: 1024, height: 768 },
    { width: 1280, height: 720 },
  ]) {
    await page.setViewportSize(size);
    for (const preset of ['lecture', 'rope-hang']) {
      await openApp(page, `/?present=1&play=0&lang=de&preset=${preset}`);
      // The buttons in their German words first (the page translates after its first paint).
      await expect(page.getByTestId('measure-toggle')).toHaveText('Messen');
      await expect
        .poll(() => xTitleCoveredBy(page), { message: `${preset} at ${size.width}×${size.height}` })
        .toEqual([]);
    }
  }
});
