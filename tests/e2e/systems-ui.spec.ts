// The UI on any System (issue 11 §1, UI side): the system menu lists the registry's systems, the
// physics fieldset is generated from the chosen system's parameter table, the preset menu lists that
// system's presets, the link carries the system (format version 2) and a version-1 link still opens as
// the point mass; a bad parameter gets its message at the field while the app keeps its last good
// settings; choosing another system switches to its first preset, its fields and its control modes,
// and Undo brings the point mass back.
import AxeBuilder from '@axe-core/playwright';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { expectBadValueKept, iteration, openApp } from './helpers.ts';

const scenarioOf = (page: Page): Promise<{ system: string; params: Record<string, unknown>; name: string }> =>
  page.evaluate(() => window.__stc.state().scenario);

/** The ids of the number and select fields inside the physics fieldset, in order. */
const physicsFieldIds = (page: Page): Promise<string[]> =>
  page
    .locator('fieldset[data-group="physics"] .field')
    .evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.field ?? ''));

test('the system menu and the physics fieldset come from the registry and the point mass’s table', async ({
  page,
}) => {
  const errors = await openApp(page);
  const menu = page.getByTestId('system-select');
  await expect(menu).toHaveValue('point-mass');
  const systems = await menu.locator('option').allTextContents();
  expect(systems[0]).toBe('Point mass');
  // The point mass's table: gravity, drag and wind (two fields), with units and the table's help.
  expect(await physicsFieldIds(page)).toEqual(['gravity', 'drag', 'wind-x', 'wind-y']);
  await expect(page.locator('fieldset[data-group="physics"] legend')).toHaveText('Physics: point mass');
  await expect(page.getByTestId('field-gravity')).toHaveValue('9.8');
  await expect(page.getByTestId('field-gravity')).toHaveAttribute(
    'title',
    'Gravitational acceleration in m/s² (positive pulls towards −y)',
  );
  await expect(page.locator('[data-field="drag"] .unit')).toHaveText('1/m');
  // The preset menu: the point mass's presets, the lecture first, then "Custom".
  const presets = await page
    .getByTestId('preset')
    .locator('option')
    .evaluateAll((os) => os.map((o) => (o as HTMLOptionElement).value));
  expect(presets[0]).toBe('lecture');
  expect(presets).toContain('god-forces');
  expect(presets[presets.length - 1]).toBe('');
  // The control modes are the system's.
  const modes = await page
    .getByTestId('field-controls')
    .locator('option')
    .evaluateAll((os) => os.map((o) => (o as HTMLOptionElement).value));
  expect(modes).toEqual(['initial-velocity', 'forces', 'both']);
  const axe = await new AxeBuilder({ page }).include('.params').analyze();
  expect(axe.violations.map((v) => v.id)).toEqual([]);
  expect(errors).toEqual([]);
});

test('a bad parameter gets its message at the field (from the table’s range) and the last good settings keep running', async ({
  page,
}) => {
  await openApp(page);
  await expectBadValueKept(
    page,
    page.getByTestId('field-gravity'),
    page.getByTestId('error-gravity'),
    'strong',
    /“strong” is not a number; enter a number from −1000 to 1000\./,
  );
  await expectBadValueKept(
    page,
    page.getByTestId('field-drag'),
    page.getByTestId('error-drag'),
    '500',
    /at most 100, got 500/,
  );
  await expectBadValueKept(
    page,
    page.getByTestId('field-wind-y'),
    page.getByTestId('error-wind-y'),
    '',
    /Enter a value: a number from −1e\+9 to 1e\+9\./,
  );
  expect((await scenarioOf(page)).params).toEqual({ gravity: 9.8, drag: 0, wind: [0, 0] });
});

test('the link carries the system; a version-1 link opens as the point mass with its parameters', async ({
  page,
}) => {
  const v1 = {
    version: 1,
    name: 'Saved before systems',
    steps: 9,
    dt: 1,
    gravity: 3.7,
    drag: 0.01,
    wind: [2, 0],
    start: { position: [0, 0], velocity: [1, 40] },
    controls: 'initial-velocity',
    effort: 0,
    keyframes: [{ step: 9, position: [16, 0], velocity: null, weight: 1 }],
    optimizer: { method: 'gd', stepSize: 0.01, momentum: 0.9, maxIterations: 1000 },
    gradient: 'forward',
  };
  const errors = await openApp(page, `/#scenario=${encodeURIComponent(JSON.stringify(v1))}`);
  await expect(page.getByTestId('system-select')).toHaveValue('point-mass');
  await expect(page.getByTestId('field-gravity')).toHaveValue('3.7');
  await expect(page.getByTestId('field-drag')).toHaveValue('0.01');
  await expect(page.getByTestId('field-wind-x')).toHaveValue('2');
  await expect(page.getByTestId('preset')).toHaveValue('');
  expect(await scenarioOf(page)).toMatchObject({ system: 'point-mass', name: 'Saved before systems' });
  // An edit writes the link in format 2, naming the system and its parameters.
  await page.getByTestId('field-gravity').fill('5');
  await expect
    .poll(() => page.evaluate(() => decodeURIComponent(location.hash)), { timeout: 10_000 })
    .toContain('"gravity":5');
  const hash = await page.evaluate(() => decodeURIComponent(location.hash));
  expect(hash).toContain('"version":2');
  expect(hash).toContain('"system":"point-mass"');
  expect(hash).toContain('"params":{"gravity":5,"drag":0.01,"wind":[2,0]}');
  // That link opens the same scenario in a fresh page.
  const again = await page.context().newPage();
  await openApp(again, `/${await page.evaluate(() => location.hash)}`);
  await expect(again.getByTestId('field-gravity')).toHaveValue('5');
  await expect(again.getByTestId('system-select')).toHaveValue('point-mass');
  expect(errors).toEqual([]);
});

test('choosing another system opens its first preset, its fields and control modes; Undo returns', async ({
  page,
}) => {
  await openApp(page);
  const menu = page.getByTestId('system-select');
  const ids = await menu.locator('option').evaluateAll((os) => os.map((o) => (o as HTMLOptionElement).value));
  test.skip(
    ids.length < 2,
    'only the point mass is registered on this branch (bounce comes on its own branch)',
  );
  const other = ids.find((id) => id !== 'point-mass')!;
  await menu.selectOption(other);
  await expect.poll(async () => (await scenarioOf(page)).system).toBe(other);
  await expect(menu).toHaveValue(other);
  // Its preset menu holds only its presets, with the first chosen (the menu is rebuilt at the next
  // animation frame after the store took the new system: polled, not read at once).
  await expect
    .poll(() => page.getByTestId('preset').locator('option').allTextContents())
    .not.toContain('Lecture example');
  const first = await page.getByTestId('preset').inputValue();
  expect(first).not.toBe('');
  // Its fields come from its own table (not the point mass's four).
  const fields = await physicsFieldIds(page);
  const params = Object.keys((await scenarioOf(page)).params);
  for (const name of params) expect(fields.some((f) => f === name || f.startsWith(`${name}-`))).toBe(true);
  // It runs (a fresh run of the new system).
  await expect.poll(() => iteration(page), { timeout: 20_000 }).toBeGreaterThan(0);
  // Paused first, so the lecture's run below waits at iteration 0 and each number stays on screen
  // until it is read (at 2 it/s iteration 1 would show for half a second only).
  await page.getByTestId('play').click();
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
  // Undo: back to the point mass, its fields and the lecture preset.
  await page.getByTestId('undo').click();
  await expect(menu).toHaveValue('point-mass');
  expect(await physicsFieldIds(page)).toEqual(['gravity', 'drag', 'wind-x', 'wind-y']);
  await expect(page.getByTestId('preset')).toHaveValue('lecture');
  // ... and a cold run of the lecture (not warm from the other system's controls): iteration 0 is the
  // lecture's initial guess u = (1, 40), φ = 7² + 7.2² = 100.84, and one Step gives its iteration 1.
  await expect(page.getByTestId('readout-iteration')).toHaveText('0', { timeout: 15_000 });
  await expect(page.getByTestId('readout-objective')).toHaveText('100.84', { timeout: 15_000 });
  await page.getByTestId('step').click();
  await expect(page.getByTestId('readout-iteration')).toHaveText('1', { timeout: 15_000 });
  await expect(page.getByTestId('readout-objective')).toHaveText('38.762896');
});
