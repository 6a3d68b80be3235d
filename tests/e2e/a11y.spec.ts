// Accessibility (issue 8 item 12): axe-core reports no violation of any impact on every preset, in the
// light and the dark colour scheme (the page keeps its one checked light scheme), on the full page and
// in presentation mode (with its settings drawer open, so the drawer's fields are checked too).
import AxeBuilder from '@axe-core/playwright';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { openApp } from './helpers.ts';

const PRESETS = ['lecture', 'unstable', 'drag', 'god-forces', 'compromise'];

/** axe's violations as short lines (rule, impact, the first offending nodes) for a readable failure. */
async function violations(page: Page): Promise<string[]> {
  const r = await new AxeBuilder({ page }).analyze();
  return r.violations.map(
    (v) =>
      `${v.id} (${v.impact}): ${v.nodes
        .slice(0, 3)
        .map((n) => `${n.target.join(' ')} ${n.failureSummary?.split('\n')[1] ?? ''}`)
        .join(' | ')}`,
  );
}

for (const colorScheme of ['light', 'dark'] as const) {
  for (const mode of ['full page', 'presentation'] as const) {
    test(`axe: no violations on every preset, ${colorScheme} scheme, ${mode}`, async ({ page }) => {
      // Five presets × axe (a few seconds each on a loaded 2-core machine).
      test.setTimeout(240_000);
      await page.emulateMedia({ colorScheme });
      await openApp(page, mode === 'presentation' ? '/?present=1' : '/');
      const options = await page
        .getByTestId('preset')
        .locator('option')
        .evaluateAll((os) => os.map((o) => (o as HTMLOptionElement).value).filter((v) => v !== ''));
      expect(options).toEqual(expect.arrayContaining(PRESETS));
      const found: string[] = [];
      if (mode === 'presentation') {
        // The preset menu and the other settings are in the drawer: open it (and check it too).
        await page.getByTestId('settings-open').click();
        await expect(page.getByTestId('settings-drawer')).toBeVisible();
      }
      for (const preset of PRESETS) {
        await page.getByTestId('preset').selectOption(preset);
        await expect(page.getByTestId('readout-iteration')).not.toHaveText('–');
        await expect(page.getByTestId('target-handle').first()).toBeAttached();
        found.push(...(await violations(page)).map((v) => `${preset}: ${v}`));
      }
      expect(found, `${colorScheme}, ${mode}`).toEqual([]);
    });
  }
}

test('axe: no violations in German with the measuring tools open on a slice', async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page, '/?lang=de&preset=god-forces&play=0');
  await page.getByTestId('step').click();
  await expect(page.getByTestId('readout-iteration')).toHaveText('1');
  await page.getByTestId('measure-toggle').click();
  await page.evaluate(() => document.getElementById('landscape-slot')?.scrollIntoView());
  await expect(page.getByTestId('alpha-factors')).toHaveAttribute('data-factors', /.+/, { timeout: 30_000 });
  const land = page.getByTestId('landscape');
  const box = await land.boundingBox();
  if (!box) throw new Error('no landscape');
  await land.click({ position: { x: box.width / 2, y: box.height / 2 } });
  await expect(page.getByTestId('probe-out')).toHaveAttribute('data-phi', /\d/);
  expect(await violations(page)).toEqual([]);
});
