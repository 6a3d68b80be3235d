// Browser tests of embedding and worksheet links: `embed=` shows the chart and the transport (and the
// parts it names) in any frame from 480×320 up with no scrolling, keeps presentation mode and the
// settings out of reach, and never scrolls the page holding it; Share → Embed writes a snippet that
// opens the same scenario as an embed; `hide=` leaves parts out; unknown values get one notice.
import AxeBuilder from '@axe-core/playwright';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { chartDrawn, openApp } from './helpers.ts';

/** Whether the page can scroll (its content is larger than the viewport either way). */
async function scrolls(page: Page): Promise<{ x: boolean; y: boolean }> {
  return page.evaluate(() => ({
    x: document.documentElement.scrollWidth > innerWidth,
    y: document.documentElement.scrollHeight > innerHeight,
  }));
}

/** The size of an element's box, 0 × 0 when it is not rendered. */
async function box(page: Page, selector: string): Promise<{ w: number; h: number }> {
  return page.evaluate((sel) => {
    const r = document.querySelector(sel)?.getBoundingClientRect();
    return { w: r?.width ?? 0, h: r?.height ?? 0 };
  }, selector);
}

for (const [w, h] of [
  [480, 320],
  [960, 540],
  [1280, 720],
] as const) {
  test(`embed=1 at ${w}×${h}: the chart and the transport fill the frame, nothing scrolls`, async ({
    page,
  }) => {
    await page.setViewportSize({ width: w, height: h });
    const errors = await openApp(page, '/?embed=1&play=0');
    expect(await scrolls(page)).toEqual({ x: false, y: false });
    const chart = await box(page, '[data-testid="main-chart"]');
    expect(chart.w).toBeGreaterThan(w * 0.9);
    expect(chart.h).toBeGreaterThan(h * 0.6);
    for (const id of ['play', 'step', 'reset', 'speed']) await expect(page.getByTestId(id)).toBeVisible();
    for (const id of ['readout-objective', 'sensitivity-table', 'settings-open', 'present-toggle', 'preset'])
      await expect(page.getByTestId(id)).toBeHidden();
    await page.getByTestId('step').click();
    await expect(page.getByTestId('readout-iteration')).toHaveText('1'); // hidden, but the run stepped
    expect(errors).toEqual([]);
  });
}

test('embed=readout,table at 960×540 adds the readout and the table, still without scrolling', async ({
  page,
}) => {
  await page.setViewportSize({ width: 960, height: 540 });
  await openApp(page, '/?embed=readout,table&play=0');
  await page.getByTestId('step').click();
  await expect(page.getByTestId('readout-objective')).toHaveText('38.762896');
  await expect(page.getByTestId('sensitivity-table')).toBeVisible();
  expect(await scrolls(page)).toEqual({ x: false, y: false });
  expect((await box(page, '[data-testid="main-chart"]')).h).toBeGreaterThan(200);
  const axe = await new AxeBuilder({ page }).analyze();
  expect(axe.violations.map((v) => v.id)).toEqual([]);
});

test('an embed keeps the settings and presentation mode out of reach of keys and Tab', async ({ page }) => {
  await page.setViewportSize({ width: 640, height: 360 });
  await openApp(page, '/?embed=1&play=0');
  await page.keyboard.press('f');
  await page.keyboard.press('F');
  expect(await page.evaluate(() => document.documentElement.dataset.present)).toBeUndefined();
  await expect(page.getByTestId('settings-drawer')).toBeHidden();
  // Tab through the whole page twice: focus never lands in a hidden part.
  const reached: string[] = [];
  for (let i = 0; i < 40; i++) {
    await page.keyboard.press('Tab');
    reached.push(
      await page.evaluate(() => {
        const a = document.activeElement as HTMLElement | null;
        const inHidden = a?.closest('.params, .keyframes, .shortcuts, .drawer, .table-card, .readout');
        return `${a?.id || a?.tagName}${inHidden ? ' (hidden part)' : ''}${a && a.offsetParent === null && a !== document.body ? ' (invisible)' : ''}`;
      }),
    );
  }
  expect(reached.filter((r) => r.includes('(hidden part)') || r.includes('(invisible)'))).toEqual([]);
  expect(reached).toContain('step');
});

test('the slide page holds the embed in a 960×540 frame; keys inside never scroll the slide page', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1100, height: 700 });
  await page.goto('/embed.html');
  const frame = page.frameLocator('[data-testid="embed-frame"]');
  await expect(frame.getByTestId('readout-iteration')).toHaveText('0', { timeout: 30_000 });
  const inner = page.frames().find((f) => f !== page.mainFrame());
  if (!inner) throw new Error('no embedded frame');
  await inner.waitForFunction(
    () =>
      ((document.querySelector('[data-testid="main-chart"]') as { data?: unknown[] } | null)?.data ?? [])
        .length > 0,
    null,
    { timeout: 30_000 },
  );
  expect(await inner.evaluate(() => document.documentElement.scrollHeight <= innerHeight)).toBe(true);
  await frame.getByTestId('step').click();
  await expect(frame.getByTestId('readout-iteration')).toHaveText('1');
  for (const key of ['ArrowDown', 'PageDown', 'End', 'Space', 'ArrowDown']) await page.keyboard.press(key);
  await page.keyboard.press('Space'); // back to paused
  expect(await page.evaluate(() => scrollY)).toBe(0);
  await page.screenshot({ path: test.info().outputPath('embed-slide.png') });
});

test('Share → Embed writes a snippet whose frame opens the same scenario as an embed', async ({ page }) => {
  await openApp(page, '/?play=0');
  await page.getByTestId('preset').selectOption('drag');
  await chartDrawn(page);
  await page.getByTestId('embed-open').click();
  const dialog = page.getByTestId('embed-dialog');
  await expect(dialog).toBeVisible();
  await page.getByTestId('embed-part-readout').check();
  await page.getByTestId('embed-size').selectOption({ label: '800 × 600 (4:3 slide)' });
  const snippet = await page.getByTestId('embed-snippet').inputValue();
  expect(snippet).toMatch(/^<iframe src="[^"]+" width="800" height="600" /);
  const src = /src="([^"]+)"/.exec(snippet)?.[1]?.replace(/&amp;/g, '&') ?? '';
  expect(src).toContain('embed=readout');
  expect(src).toContain('play=0');
  expect(src).toContain('#scenario=');
  const axe = await new AxeBuilder({ page }).include('[data-testid="embed-dialog"]').analyze();
  expect(axe.violations.map((v) => v.id)).toEqual([]);
  await page.keyboard.press('Escape');
  await expect(dialog).toBeHidden();
  await expect(page.getByTestId('embed-open')).toBeFocused();

  const embedded = await page.context().newPage();
  await embedded.setViewportSize({ width: 800, height: 600 });
  await openApp(embedded, src);
  await expect(embedded.getByTestId('preset')).toBeHidden();
  const gravity = await embedded.evaluate(() => window.__stc.app.store.scenario.params);
  const original = await page.evaluate(() => window.__stc.app.store.scenario.params);
  expect(gravity).toEqual(original);
  await expect(embedded.getByTestId('readout-objective')).toBeVisible();
  expect(await scrolls(embedded)).toEqual({ x: false, y: false });
});

test('hide= leaves parts out; unknown embed= and hide= values are named in one notice', async ({ page }) => {
  await openApp(page, '/?hide=settings,table,bogus&play=0');
  await expect(page.getByTestId('sensitivity-table')).toBeHidden();
  await expect(page.getByTestId('preset')).toBeHidden();
  await expect(page.getByTestId('readout-objective')).toBeVisible();
  await expect(page.locator('#notice')).toContainText('hide= names "bogus"');
  await expect(page.locator('#notice')).toContainText('allowed: settings, keyframes');
  await page.goto('/?embed=readout,chart&play=0');
  await chartDrawn(page);
  await expect(page.locator('#notice')).toContainText('embed= names "chart"');
  await expect(page.getByTestId('readout-objective')).toBeVisible();
});

test('preset= opens a preset from a short link; an unknown one is named, the lecture shown', async ({
  page,
}) => {
  await openApp(page, '/?preset=unstable&play=0&hide=landscape');
  await expect(page.getByTestId('preset')).toHaveValue('unstable');
  await page.getByTestId('step').click();
  // The unstable step 0.02: iteration 1 overshoots to u = (3.52, 37.408), φ = 2.24² · 100.84.
  await expect
    .poll(async () => Number(await page.getByTestId('readout-objective').textContent()))
    .toBeCloseTo(100.84 * 2.24 ** 2, 3); // 505.97478 (8 digits shown)
  await page.goto('/?preset=nope&play=0');
  await chartDrawn(page);
  await expect(page.locator('#notice')).toContainText('preset= names "nope"');
  await expect(page.getByTestId('preset')).toHaveValue('lecture');
});
