// Browser test of the warning before an unstable explicit rope runs: the parameter panel says how fast
// a disturbance can grow and offers symplectic Euler or a smaller dt as buttons; one click goes
// through the field's own path (validation, undo) and the warning leaves. The message itself is the
// core's (tests/unit/ropeKernels.test.ts); this is the page showing it. Every wait is bounded.
import { expect, test } from '@playwright/test';
import { presetById } from '../../src/core/index.ts';
import { openApp } from './helpers.ts';

const link = (s: unknown): string => `/#scenario=${encodeURIComponent(JSON.stringify(s))}`;

test('an explicit rope that cannot be stable is warned about, and "Use symplectic Euler" fixes it', async ({
  page,
}) => {
  const hang = presetById('rope-hang')!.scenario();
  const errors = await openApp(
    page,
    link({ version: 2, ...hang, params: { ...hang.params, integrator: 'explicit' } }),
  );
  const warning = page.getByTestId('stability-warning');
  await expect(warning).toBeVisible({ timeout: 20_000 });
  await expect(warning).toContainText(
    /Explicit Euler is unstable on this rope: a small disturbance can grow/,
  );
  const remedies = warning.getByTestId('stability-remedy');
  await expect(remedies.first()).toHaveText('Use symplectic Euler');
  await remedies.first().click();
  await expect
    .poll(() => page.evaluate(() => window.__stc.state().scenario.params.integrator), { timeout: 10_000 })
    .toBe('symplectic');
  await expect(warning).toBeHidden();
  // The stable rope at the same dt gets no warning, and the click is one undo step away.
  await page.keyboard.press('Control+z');
  await expect
    .poll(() => page.evaluate(() => window.__stc.state().scenario.params.integrator), { timeout: 10_000 })
    .toBe('explicit');
  await expect(warning).toBeVisible();
  expect(errors).toEqual([]);
});
