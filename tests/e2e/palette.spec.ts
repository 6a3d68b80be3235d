// The high-contrast palette for projectors and colour-blind viewers: `palette=contrast` in the link,
// the settings' checkbox and the key C switch the page and every chart to it (the main chart's arc,
// targets and labels, the convergence chart's lines), the link keeps it (Copy link), a bad value is
// said in words, and axe-core finds no violation in it, at a desk and on a projector.
import AxeBuilder from '@axe-core/playwright';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { openApp } from './helpers.ts';

/** The line colour of each named trace of a chart, as Plotly holds it. */
function lineColors(page: Page, testId: string): Promise<Record<string, string>> {
  return page.evaluate((id) => {
    const gd = document.querySelector(`[data-testid="${id}"]`) as HTMLElement & {
      data?: { name?: string; line?: { color?: string }; marker?: { color?: unknown } }[];
    };
    const out: Record<string, string> = {};
    for (const t of gd.data ?? [])
      if (t.name && typeof t.line?.color === 'string') out[t.name] = t.line.color;
    return out;
  }, testId);
}

async function violations(page: Page): Promise<string[]> {
  const r = await new AxeBuilder({ page }).analyze();
  return r.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(' | ')}`);
}

test('palette=contrast: every chart and the page in the high-contrast colours, axe clean; C switches back and the link follows', async ({
  page,
}) => {
  await openApp(page, '/?palette=contrast&play=0');
  await expect(page.locator('html')).toHaveAttribute('data-palette', 'contrast');
  await expect(page.getByTestId('palette-toggle')).toBeChecked();
  // Tol's blue for the arc, his muted green for v0, black for the start; the convergence chart too.
  await expect.poll(async () => (await lineColors(page, 'main-chart')).arc).toBe('#004488');
  expect((await lineColors(page, 'main-chart')).velocity).toBe('#117733');
  await expect.poll(async () => (await lineColors(page, 'convergence-chart'))['objective φ']).toBe('#004488');
  // The page's text is black.
  expect(await page.evaluate(() => getComputedStyle(document.body).color)).toBe('rgb(0, 0, 0)');
  expect(await violations(page)).toEqual([]);

  // The key C: back to the standard colours, and the link no longer names a palette.
  await page.locator('body').press('c');
  await expect(page.locator('html')).not.toHaveAttribute('data-palette', /./);
  await expect.poll(async () => (await lineColors(page, 'main-chart')).arc).toBe('#1c5bbf');
  await expect.poll(async () => (await lineColors(page, 'convergence-chart'))['objective φ']).toBe('#1c5bbf');
  expect(new URL(page.url()).searchParams.get('palette')).toBeNull();
  await expect(page.getByTestId('palette-toggle')).not.toBeChecked();

  // The checkbox: high contrast again, in the link, and Copy link's address keeps it.
  await page.getByTestId('palette-toggle').check();
  await expect.poll(async () => (await lineColors(page, 'main-chart')).arc).toBe('#004488');
  expect(new URL(page.url()).searchParams.get('palette')).toBe('contrast');
  await page.getByTestId('copy-link').click();
  await expect.poll(() => new URL(page.url()).hash).toMatch(/^#scenario=/);
  expect(new URL(page.url()).searchParams.get('palette')).toBe('contrast');
  // A reload of that link opens in high contrast.
  await page.reload();
  await expect(page.locator('html')).toHaveAttribute('data-palette', 'contrast');
  await expect.poll(async () => (await lineColors(page, 'main-chart')).arc).toBe('#004488');
});

test('on a projector in high contrast axe finds no violation; a palette the page lacks is said at once', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await openApp(page, '/?present=1&play=0&palette=contrast');
  await expect(page.locator('html')).toHaveAttribute('data-palette', 'contrast');
  await expect.poll(async () => (await lineColors(page, 'main-chart')).arc).toBe('#004488');
  expect(await violations(page)).toEqual([]);

  await openApp(page, '/?palette=neon');
  await expect(page.locator('#notice')).toHaveText(
    "The link's palette=neon is not a palette: the standard colours are shown (palette=standard or palette=contrast).",
  );
  await expect(page.locator('html')).not.toHaveAttribute('data-palette', /./);
});
