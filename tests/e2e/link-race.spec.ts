// A link opened on the page that shows the app (only the hash differs: a same-document navigation, no
// reload) wins over the scenario the page was about to write into its own address (issue 10 §7, the
// lab's "bounce, naive contacts" flake). Under load a drawn frame can run between the address change
// and its queued hashchange event: that frame must load the link, not overwrite it with the old hash.
import { expect, test } from '@playwright/test';
import { openApp } from './helpers.ts';

test('a link opened while the page is about to write its own hash: the link’s scenario is shown', async ({
  page,
}) => {
  const errors = await openApp(page, '/');
  // An edit: the address follows at the next write (at most every URL_UPDATE_MS = 300 ms).
  await page.getByTestId('field-gravity').fill('7');
  await expect(page.getByTestId('field-gravity')).toHaveValue('7');
  await page.getByTestId('field-gravity').blur();
  const link = await page.evaluate(() => {
    const s = window.__stc.state().scenario;
    return `#scenario=${encodeURIComponent(JSON.stringify({ ...s, params: { ...s.params, gravity: 5 } }))}`;
  });
  // The address holds the link before its hashchange event is delivered (under load, frames run in
  // between): history.replaceState changes the address with no event at all, so only the frames
  // that follow can find the link.
  await page.evaluate((hash) => history.replaceState(null, '', hash), link);
  // The next frames load the link (gravity 5), and the address keeps it.
  await expect
    .poll(() => page.evaluate(() => window.__stc.state().scenario.params.gravity), { timeout: 20_000 })
    .toBe(5);
  await expect(page.getByTestId('field-gravity')).toHaveValue('5');
  await expect
    .poll(() => page.evaluate(() => decodeURIComponent(location.hash)), { timeout: 20_000 })
    .toContain('"gravity":5');
  expect(errors).toEqual([]);
});
