// Browser test of the systems whose descriptions are chunks of their own (LAZY_SYSTEMS: the bouncing
// ball, the rope, the smoke): the lecture's page does not fetch them; the system menu lists them and a
// choice waits for its chunk; a scenario file and a link opened on the page that name one load it
// first and open as one undo step; a chunk that fails is said and the page keeps its scenario.
// Every wait polls a condition with a bound.
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { presetById } from '../../src/core/index.ts';
import { openApp, stcState } from './helpers.ts';

/** The names of the script files the page requested so far. */
function scripts(page: Page): () => string[] {
  const urls: string[] = [];
  page.on('request', (r) => urls.push(r.url().split('/').pop() ?? ''));
  return () => urls.filter((u) => u.endsWith('.js'));
}

const fetched = (names: string[], system: string): boolean => names.some((n) => n.startsWith(`${system}-`));

test('the lecture fetches no other system; the menu lists them and a choice loads its chunk', async ({
  page,
}) => {
  const requested = scripts(page);
  const errors = await openApp(page, '/?play=0');
  const menu = page.getByTestId('system-select');
  await expect(menu.locator('option')).toHaveText(['Point mass', 'Bouncing ball', 'Rope', 'Smoke']);
  // (The smoke's chunks are fetched by the worker too, which loads every system at start; its copies
  // of the ball's and the rope's descriptions are in its own script, beside their kernels.)
  for (const system of ['bounce', 'rope']) expect(fetched(requested(), system)).toBe(false);
  await menu.selectOption('rope');
  await expect.poll(async () => (await stcState(page)).scenario.system, { timeout: 20_000 }).toBe('rope');
  expect(fetched(requested(), 'rope')).toBe(true);
  expect(fetched(requested(), 'bounce')).toBe(false);
  await expect(page.getByTestId('preset')).toHaveValue('rope-whip');
  await expect.poll(async () => (await stcState(page)).iteration, { timeout: 30_000 }).not.toBeNull();
  // The menu keeps its order once a system is loaded.
  await expect(menu.locator('option')).toHaveText(['Point mass', 'Bouncing ball', 'Rope', 'Smoke']);
  await page.getByTestId('undo').click();
  await expect
    .poll(async () => (await stcState(page)).scenario.system, { timeout: 15_000 })
    .toBe('point-mass');
  expect(errors).toEqual([]);
});

test('a file and a link opened on the page load their system first, each one undo step', async ({ page }) => {
  const errors = await openApp(page, '/?play=0');
  const bank = presetById('bank-shot')!.scenario();
  await page.locator('#import-file').setInputFiles({
    name: 'bank.json',
    mimeType: 'application/json',
    // Spaced as an editor writes it: the system is found all the same.
    buffer: Buffer.from(JSON.stringify({ version: 2, ...bank }, null, 2)),
  });
  await expect.poll(async () => (await stcState(page)).scenario.name, { timeout: 20_000 }).toBe('Bank shot');
  await expect(page.locator('#notice')).toContainText('Loaded bank.json.');
  await expect(page.getByTestId('system-select')).toHaveValue('bounce');
  const hang = presetById('rope-hang')!.scenario();
  await page.evaluate(
    (s) => (location.hash = `scenario=${encodeURIComponent(JSON.stringify({ version: 2, ...s }))}`),
    hang,
  );
  await expect.poll(async () => (await stcState(page)).scenario.name, { timeout: 20_000 }).toBe('Hang');
  await expect(page.getByTestId('system-select')).toHaveValue('rope');
  await page.getByTestId('undo').click();
  await expect.poll(async () => (await stcState(page)).scenario.name, { timeout: 15_000 }).toBe('Bank shot');
  await page.getByTestId('undo').click();
  await expect
    .poll(async () => (await stcState(page)).scenario.system, { timeout: 15_000 })
    .toBe('point-mass');
  expect(errors).toEqual([]);
});

test('a system whose chunk fails is said, and the page keeps its scenario', async ({ page }) => {
  await page.route(/\/bounce-[^/]*\.js$/, (route) => route.abort('failed'));
  await openApp(page, '/?play=0');
  await page.getByTestId('system-select').selectOption('bounce');
  await expect(page.locator('#notice')).toContainText('The system could not be loaded', { timeout: 20_000 });
  expect((await stcState(page)).scenario.system).toBe('point-mass');
  // The rest of the page still works: a step takes one iteration.
  const before = Number(await page.getByTestId('readout-iteration').textContent());
  await page.getByTestId('step').click();
  await expect(page.getByTestId('readout-iteration')).toHaveText(String(before + 1));
});
