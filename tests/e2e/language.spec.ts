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

test('lang=de: the charts speak German (axis titles, legend, hover) and write a decimal comma', async ({
  page,
}) => {
  await openApp(page, '/?lang=de&play=0');
  await page.getByTestId('step').click();
  await expect(page.getByTestId('readout-iteration')).toHaveText('1');
  // The convergence chart's legend and axis title as Plotly drew them (its SVG text).
  const conv = page.getByTestId('convergence-chart');
  await expect(conv.locator('.legendtext').first()).toHaveText('Zielfunktion φ');
  await expect(conv.locator('.xtitle')).toHaveText('Iteration dieses Laufs');
  // The main chart: its hover template and its number separators (a comma in the tick labels).
  const main = await page.evaluate(() => {
    const gd = document.querySelector('[data-testid="main-chart"]') as unknown as {
      data: { name?: string; hovertemplate?: string }[];
      layout: { separators?: string };
    };
    return {
      hover: gd.data.find((d) => d.name === 'arc')?.hovertemplate,
      separators: gd.layout.separators,
      ticks: Array.from(document.querySelectorAll('[data-testid="main-chart"] .ytick text')).map(
        (t) => t.textContent,
      ),
    };
  });
  expect(main.hover).toMatch(/^Schritt %\{customdata\}/);
  expect(main.separators).toBe(',.');
  expect(main.ticks.join(' ')).not.toMatch(/\d\.\d/);
  // Hovering a dot of the arc shows German.
  const dot = await page.evaluate(() => {
    const pts = document.querySelectorAll('[data-testid="main-chart"] .scatterlayer .point');
    const r = pts[3]?.getBoundingClientRect();
    return r ? { x: r.x + r.width / 2, y: r.y + r.height / 2 } : null;
  });
  if (!dot) throw new Error('no dot on the arc');
  await page.mouse.move(dot.x, dot.y);
  await expect(page.locator('[data-testid="main-chart"] .hovertext').first()).toContainText('Schritt', {
    timeout: 5000,
  });
});
