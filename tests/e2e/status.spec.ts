// Honest status in the browser: a stall is said on screen as a stall (never a green "Converged" or a
// compromise) with its one-click remedy; a diverged run names the iterate it shows.
import { expect, test } from '@playwright/test';
import { presetById } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import type { Page } from '@playwright/test';
import { fullSpeed, openApp } from './helpers.ts';

interface AppState {
  runId: number;
  controls: number[];
  scenario: Scenario;
}
const state = (page: Page): Promise<AppState> => page.evaluate(() => window.__stc.state());

const linkOf = (s: Scenario, query = ''): string =>
  `/${query}#scenario=${encodeURIComponent(JSON.stringify({ version: 2, ...s }))}`;

test('L-BFGS stalled at the two-bounces kink: "Stalled" on screen, one click to Gauss-Newton meets the keyframe', async ({
  page,
}) => {
  test.setTimeout(90_000);
  const s = presetById('two-bounces')!.scenario();
  s.optimizer.method = 'lbfgs';
  const errors = await openApp(page, linkOf(s));
  await fullSpeed(page);
  const stop = page.getByTestId('readout-stop');
  await expect(stop).toHaveAttribute('data-stop', 'stalled', { timeout: 30_000 });
  await expect(stop).not.toHaveText(/to a compromise|cannot all be met/);
  // Said in plain words on the page, not only in a tooltip.
  const banner = page.getByTestId('banner');
  await expect(banner).toBeVisible();
  await expect(banner).toHaveText(/^Stalled, not converged: L-BFGS found no step that lowers φ = 0\.0754569/);
  await expect(banner).toHaveText(/the linearized model reaches φ = [0-9.]+e-\d\d from here/);
  await expect(page.getByTestId('compromise')).toBeHidden();
  const fix = page.getByTestId('banner-fix');
  await expect(fix).toHaveText('Switch to Gauss–Newton and go on');
  await fix.click();
  await expect(page.getByTestId('field-optimizer')).toHaveValue('gauss-newton');
  await expect(stop).toHaveAttribute('data-stop', 'converged', { timeout: 30_000 });
  await expect(stop).toHaveText(/the goal is met/);
  await expect(banner).toBeHidden();
  expect(Number(await page.getByTestId('readout-objective').textContent())).toBeLessThan(1e-18);
  expect(errors).toEqual([]);
});

test('a stalled Gauss-Newton run offers a nudge, which starts a new run from moved controls', async ({
  page,
}) => {
  test.setTimeout(90_000);
  // The bank shot with its target on the ledge's top at x = 9: Gauss-Newton stalls at a kink of phi
  // (the linear model reaches 2e-17 from phi = 0.058), so it says so and offers the nudge.
  const s = presetById('bank-shot')!.scenario();
  s.keyframes = [{ ...s.keyframes[0]!, position: [9, 1.5] }];
  await openApp(page, linkOf(s));
  await fullSpeed(page);
  const stop = page.getByTestId('readout-stop');
  await expect(stop).toHaveAttribute('data-stop', 'stalled', { timeout: 30_000 });
  await expect(page.getByTestId('banner')).toHaveText(
    /^Stalled, not converged: Gauss–Newton \/ LM found no step/,
  );
  const fix = page.getByTestId('banner-fix');
  await expect(fix).toHaveText('Nudge the controls and go on');
  const before = await state(page);
  await fix.click();
  // The new run's own iterate, not the old run's still on screen: its runId and moved controls (the
  // run id changes on the page at once, the new run's first frame comes after; the stop attribute may
  // still be the old run's "stalled" meanwhile).
  await expect
    .poll(
      async () => {
        const now = await state(page);
        return now.runId > before.runId && JSON.stringify(now.controls) !== JSON.stringify(before.controls);
      },
      { timeout: 30_000 },
    )
    .toBe(true);
  await expect(stop).toHaveAttribute('data-stop', /stalled|converged/, { timeout: 30_000 });
  expect((await state(page)).scenario.optimizer.method).toBe('gauss-newton');
});

test('a diverged run names the iterate it shows: the best one kept, not the last update', async ({
  page,
}) => {
  test.setTimeout(60_000);
  const errors = await openApp(page, linkOf(presetById('unstable')!.scenario()));
  await fullSpeed(page);
  await expect(page.getByTestId('readout-stop')).toHaveAttribute('data-stop', 'diverged', {
    timeout: 30_000,
  });
  await expect(page.getByTestId('readout-iteration')).toHaveText('0 (the best kept; diverged at 9)');
  await expect(page.getByTestId('readout-objective')).toHaveText(/^100\.84/);
  expect(errors).toEqual([]);
});
test('presentation mode holds under 100 rapid F presses right after load: presenting exactly when fullscreen is', async ({
  page,
}) => {
  // Each press re-lays the page out for the room (about 1 s apiece on a loaded 2-core machine).
  test.setTimeout(300_000);
  await page.goto('/?play=0');
  for (let i = 0; i < 100; i++) await page.keyboard.press('f');
  const mode = (): Promise<{ present: boolean; full: boolean; enabled: boolean }> =>
    page.evaluate(() => ({
      present: document.documentElement.dataset.present === '1',
      full: document.fullscreenElement !== null,
      enabled: document.fullscreenEnabled,
    }));
  await expect(page.getByTestId('present-toggle')).not.toHaveAttribute('aria-busy', 'true', {
    timeout: 30_000,
  });
  // An even number of presses: not presenting, and no fullscreen left behind.
  await expect.poll(mode, { timeout: 15_000 }).toEqual({ present: false, full: false, enabled: true });
  // One more: presenting, fullscreen with it; and out again.
  await page.keyboard.press('f');
  await expect.poll(mode, { timeout: 15_000 }).toEqual({ present: true, full: true, enabled: true });
  for (let i = 0; i < 10; i++) await page.keyboard.press('f');
  await expect.poll(mode, { timeout: 15_000 }).toEqual({ present: true, full: true, enabled: true });
  await page.keyboard.press('f');
  await expect.poll(mode, { timeout: 15_000 }).toEqual({ present: false, full: false, enabled: true });
});
