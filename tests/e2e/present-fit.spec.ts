// Presentation mode's table fit (issue 10 §7): the table block narrows one timestep column at a time
// while its scroller overflows, and a transient layout (a lazily loaded view arriving, fonts, a chart
// not yet sized) must not ratchet it down for good: once the scroller's box is wide again, the table
// comes back to the lecture's 10 timestep columns, and it does not swing back and forth.
import { expect, test } from '@playwright/test';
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
