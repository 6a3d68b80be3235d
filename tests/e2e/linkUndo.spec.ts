// Browser test: a link opened in the same tab (a same-document navigation: the hash changes, the page
// does not reload) replaces the user's work as Import does, so it is one undo step: Undo brings the
// user's scenario back, Redo the link's. A bad link, which shows the lecture, is undoable too.
// Every wait polls a condition with a bound.
import { expect, test } from '@playwright/test';
import { openApp, stcState } from './helpers.ts';

test('opening a link in the same tab is undoable, like Import', async ({ page }) => {
  const errors = await openApp(page);
  // The user's work: a moved target and another gravity.
  await page.getByTestId('field-target-x').fill('21');
  await page.getByTestId('field-gravity').fill('5');
  await expect.poll(async () => (await stcState(page)).scenario.params.gravity).toBe(5);
  await expect.poll(() => page.evaluate(() => decodeURIComponent(location.hash))).toContain('"gravity":5,');
  // A link to another scenario, opened on this page.
  const link = await page.evaluate(() => {
    const s = window.__stc.state().scenario;
    const other = {
      ...s,
      params: { ...s.params, gravity: 1.62 },
      keyframes: [{ ...s.keyframes[0]!, position: [12, 3] }],
    };
    return `#scenario=${encodeURIComponent(JSON.stringify({ version: 2, ...other }))}`;
  });
  await page.evaluate((h) => (location.hash = h), link);
  await expect
    .poll(async () => (await stcState(page)).scenario.params.gravity, { timeout: 15_000 })
    .toBe(1.62);
  await expect(page.getByTestId('field-target-x')).toHaveValue('12');
  await expect(page.getByTestId('undo')).toBeEnabled();
  // Undo: the user's work is back (and the address follows it).
  await page.getByTestId('undo').click();
  await expect.poll(async () => (await stcState(page)).scenario.params.gravity, { timeout: 15_000 }).toBe(5);
  await expect(page.getByTestId('field-target-x')).toHaveValue('21');
  await expect
    .poll(() => page.evaluate(() => decodeURIComponent(location.hash)), { timeout: 15_000 })
    .toContain('"gravity":5,');
  // Redo: the link's scenario again.
  await page.getByTestId('redo').click();
  await expect
    .poll(async () => (await stcState(page)).scenario.params.gravity, { timeout: 15_000 })
    .toBe(1.62);
  // A bad link shows the lecture; Undo returns to the scenario before it.
  await page.evaluate(() => (location.hash = '#scenario=%7Bnot-json'));
  await expect
    .poll(async () => (await stcState(page)).scenario.params.gravity, { timeout: 15_000 })
    .toBe(9.8);
  await page.getByTestId('undo').click();
  await expect
    .poll(async () => (await stcState(page)).scenario.params.gravity, { timeout: 15_000 })
    .toBe(1.62);
  expect(errors).toEqual([]);
});
