// Browser tests of the page's language: `lang=de` (or a German browser) shows the German catalogue's
// words (src/ui/i18n/de.ts, loaded only then), number fields read a decimal comma ("1,5" is 1.5) and
// numbers on screen are written with one, while exports keep the CLI's formats; English pages keep
// the point and refuse the comma; an unknown lang= is named in the notice.
import { expect, test } from '@playwright/test';
import { openApp } from './helpers.ts';

test('lang=de: German words, a decimal comma read and shown, exports in the CLI format', async ({ page }) => {
  await openApp(page, '/?lang=de&play=0');
  await expect(page.getByTestId('step')).toContainText('Schritt');
  await expect(page.locator('label[for="field-dt"]')).toHaveText('Zeitschritt dt');
  await expect(page.locator('label[for="field-optimizer"]')).toHaveText('Optimierer');
  expect(await page.evaluate(() => document.documentElement.lang)).toBe('de');
  // Iteration 0 of the lecture: φ = 100.84, shown with a comma; the step size's field too.
  await expect(page.getByTestId('readout-objective')).toHaveText('100,84');
  await expect(page.getByTestId('field-step-size')).toHaveValue('0,01');
  // "0,005" typed is 0.005.
  await page.getByTestId('field-step-size').fill('0,005');
  await expect
    .poll(() => page.evaluate(() => window.__stc.app.store.scenario.optimizer.stepSize))
    .toBe(0.005);
  await page.getByTestId('field-dt').fill('1,5');
  await expect.poll(() => page.evaluate(() => window.__stc.app.store.scenario.dt)).toBe(1.5);
  await expect(page.getByTestId('error-dt')).toBeHidden();
  // The CSV export keeps the CLI's points.
  await page.getByTestId('field-dt').fill('1');
  await expect.poll(() => page.evaluate(() => window.__stc.app.store.scenario.dt)).toBe(1);
  await page.getByTestId('reset').click();
  await expect(page.getByTestId('readout-objective')).toHaveText('100,84');
  const csv = await page.evaluate(() => window.__stc.app.csvOfCurrentIterate());
  expect(csv).toContain('7.2');
  expect(csv).not.toContain('7,2');
});

test('English keeps the point and refuses a decimal comma with a message', async ({ page }) => {
  await openApp(page, '/?play=0');
  await expect(page.getByTestId('step')).toContainText('Step');
  await expect(page.getByTestId('readout-objective')).toHaveText('100.84');
  await page.getByTestId('field-dt').fill('1,5');
  await expect(page.getByTestId('error-dt')).toBeVisible();
  expect(await page.evaluate(() => window.__stc.app.store.scenario.dt)).toBe(1);
});

test.describe('a German browser', () => {
  test.use({ locale: 'de-DE' });
  test('gets German without lang=', async ({ page }) => {
    await openApp(page, '/?play=0');
    await expect(page.getByTestId('step')).toContainText('Schritt');
    await expect(page.getByTestId('readout-objective')).toHaveText('100,84');
  });
});

test('an unknown lang= is named in the notice and the page stays English', async ({ page }) => {
  await openApp(page, '/?lang=tlh&play=0');
  await expect(page.locator('#notice')).toContainText('lang= names "tlh"');
  await expect(page.locator('#notice')).toContainText('allowed: en, de');
  await expect(page.getByTestId('step')).toContainText('Step');
});
