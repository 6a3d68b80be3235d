// The screenshot of the app after a drag (saved in test-results/), checked to be
// a real picture: many distinct colours and a good share of non-background pixels in the chart.
import { expect, test } from '@playwright/test';
import { fullSpeed, iteration, openApp, targetCenter, waitOnTarget } from './helpers.ts';

test('screenshot after a drag is not blank', async ({ page }) => {
  const errors = await openApp(page);
  await fullSpeed(page);
  const c = await targetCenter(page);
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(c.x + 5 * i, c.y - 8 * i);
  await page.mouse.up();
  await waitOnTarget(page);
  // Back to the teaching pace so the screenshot shows the ghosts of the last iterations.
  await page.getByTestId('speed').fill('1');
  await page.getByTestId('reset').click();
  // Enough iterations at that pace for six ghost arcs behind the current one.
  await expect.poll(() => iteration(page), { timeout: 20_000 }).toBeGreaterThanOrEqual(7);
  // Into test-results/ (CI must not rewrite tracked files); docs/screenshot.png is made by scripts/screenshots.ts.
  const png = await page.screenshot({ path: 'test-results/screenshot-after-drag.png' });
  const chart = await page.getByTestId('main-chart').screenshot();
  expect(png.length).toBeGreaterThan(20_000);
  const stats = await page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const canvas = document.createElement('canvas');
    canvas.width = img.width;
    canvas.height = img.height;
    const ctx = canvas.getContext('2d')!;
    ctx.drawImage(img, 0, 0);
    const d = ctx.getImageData(0, 0, img.width, img.height).data;
    const colours = new Set<number>();
    let ink = 0;
    for (let i = 0; i < d.length; i += 4) {
      colours.add((d[i]! << 16) | (d[i + 1]! << 8) | d[i + 2]!);
      if (d[i]! + d[i + 1]! + d[i + 2]! < 600) ink++;
    }
    return { colours: colours.size, inkShare: ink / (d.length / 4) };
  }, chart.toString('base64'));
  expect(stats.colours).toBeGreaterThan(50);
  expect(stats.inkShare).toBeGreaterThan(0.01);
  expect(errors).toEqual([]);
});
