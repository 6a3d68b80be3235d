// Browser tests of worksheet links' `lock=`: a locked setting is shown disabled with its reason, and
// no path changes it (typing is impossible, the target's pointer and keys, a scenario file, a link
// opened on the page, undo); an embed with locks keeps the settings out of reach and its snippet keeps
// the locks; unknown lock= and lang= values get a one-line notice.
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { openApp } from './helpers.ts';

/** The scenario values the tests watch. */
function running(page: Page): Promise<{ stepSize: number; method: string; target: number[]; dt: number }> {
  return page.evaluate(() => {
    const s = window.__stc.app.store.scenario;
    return {
      stepSize: s.optimizer.stepSize,
      method: s.optimizer.method,
      target: [...s.keyframes[0]!.position],
      dt: s.dt,
    };
  });
}

test('lock= disables the locked fields with a reason; pointer, keys, file, link and undo keep them', async ({
  page,
}) => {
  await openApp(page, '/?lock=stepSize,optimizer,target,bogus&play=0');
  const before = await running(page);
  expect(before).toEqual({ stepSize: 0.01, method: 'gd', target: [16, 0], dt: 1 });
  await expect(page.getByTestId('field-step-size')).toBeDisabled();
  await expect(page.getByTestId('field-optimizer')).toBeDisabled();
  await expect(page.getByTestId('field-target-x')).toBeDisabled();
  await expect(page.getByTestId('lock-step-size')).toHaveText('Locked by this worksheet’s link');
  await expect(page.getByTestId('lock-step-size')).toBeVisible();
  await expect(page.getByTestId('field-dt')).toBeEnabled();
  await expect(page.locator('#notice')).toContainText('lock= names "bogus"');
  await expect(page.locator('#notice')).toContainText('allowed: optimizer, stepSize');

  // An unlocked field still edits.
  await page.getByTestId('field-dt').fill('0.5');
  await expect.poll(async () => (await running(page)).dt).toBe(0.5);

  // The target: its keys and a drag do nothing but say why.
  await page.keyboard.press('t');
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('Shift+ArrowLeft');
  const handle = page.locator('.target-handle').first();
  const box = await handle.boundingBox();
  if (!box) throw new Error('no target handle');
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x - 60, box.y - 40, { steps: 5 });
  await page.mouse.up();
  expect((await running(page)).target).toEqual([16, 0]);
  await expect(page.locator('#notice')).toContainText('Locked by this worksheet’s link: the targets');

  // A scenario file: its unlocked values come, the locked ones stay.
  const file = await page.evaluate(() => {
    const s = structuredClone(window.__stc.app.store.scenario);
    s.optimizer.stepSize = 0.5;
    s.optimizer.method = 'adam';
    s.keyframes[0]!.position = [3, 4];
    s.dt = 0.8;
    return JSON.stringify({ version: 2, ...s });
  });
  await page.locator('#import-file').setInputFiles({
    name: 'other.json',
    mimeType: 'application/json',
    buffer: Buffer.from(file),
  });
  await expect.poll(async () => (await running(page)).dt).toBe(0.8);
  expect(await running(page)).toEqual({ stepSize: 0.01, method: 'gd', target: [16, 0], dt: 0.8 });
  await expect(page.locator('#notice')).toContainText('Loaded other.json.');
  await expect(page.locator('#notice')).toContainText('kept the link’s values');
  await expect(page.getByTestId('field-step-size')).toHaveValue('0.01');

  // A link opened on the page (a same-document navigation).
  await page.evaluate(() => {
    const s = structuredClone(window.__stc.app.store.scenario);
    s.optimizer.stepSize = 0.3;
    s.dt = 0.9;
    location.hash = `scenario=${encodeURIComponent(JSON.stringify({ version: 2, ...s }))}`;
  });
  await expect.poll(async () => (await running(page)).dt).toBe(0.9);
  expect((await running(page)).stepSize).toBe(0.01);

  // Undo back past every edit, and redo: the locks hold and the fields stay disabled.
  await page.locator('body').click({ position: { x: 5, y: 5 } });
  for (let i = 0; i < 6; i++) await page.keyboard.press('Control+z');
  await expect.poll(async () => (await running(page)).dt).toBe(1);
  for (let i = 0; i < 6; i++) await page.keyboard.press('Control+Shift+z');
  await expect.poll(async () => (await running(page)).dt).toBe(0.9);
  expect(await running(page)).toEqual({ stepSize: 0.01, method: 'gd', target: [16, 0], dt: 0.9 });
  await expect(page.getByTestId('field-step-size')).toBeDisabled();

  // Reset all returns to the last link's scenario (the locked values unchanged).
  await page.getByTestId('field-dt').fill('0.5');
  await expect.poll(async () => (await running(page)).dt).toBe(0.5);
  await page.getByTestId('reset-all').click();
  await expect.poll(async () => (await running(page)).dt).toBe(0.9);
  expect((await running(page)).stepSize).toBe(0.01);
});

test('lock=system keeps the system and preset menus; a file of another system is refused', async ({
  page,
}) => {
  await openApp(page, '/?preset=unstable&lock=system,physics&play=0');
  await expect(page.getByTestId('preset')).toBeDisabled();
  await expect(page.getByTestId('system-select')).toBeDisabled();
  await expect(page.getByTestId('field-gravity')).toBeDisabled();
  await expect(page.getByTestId('lock-preset')).toBeVisible();
  const file = await page.evaluate(() => {
    const s = structuredClone(window.__stc.app.store.scenario);
    s.system = 'bounce';
    return JSON.stringify({ version: 2, ...s });
  });
  await page.locator('#import-file').setInputFiles({
    name: 'ball.json',
    mimeType: 'application/json',
    buffer: Buffer.from(file),
  });
  await expect(page.locator('#notice')).toContainText('cannot change, so that scenario was not opened');
  expect(await page.evaluate(() => window.__stc.app.store.scenario.system)).toBe('point-mass');
  expect(await page.evaluate(() => window.__stc.app.store.scenario.optimizer.stepSize)).toBe(0.02);
});

test('an embed with locks never reaches the settings; Share → Embed keeps lock=', async ({ page }) => {
  await page.setViewportSize({ width: 640, height: 360 });
  await openApp(page, '/?embed=1&lock=stepSize,optimizer&play=0');
  await expect(page.getByTestId('field-step-size')).toBeDisabled();
  await page.keyboard.press('f');
  expect(await page.evaluate(() => document.documentElement.dataset.present)).toBeUndefined();
  await expect(page.getByTestId('settings-drawer')).toBeHidden();
  const reached: string[] = [];
  for (let i = 0; i < 30; i++) {
    await page.keyboard.press('Tab');
    reached.push(
      await page.evaluate(() => {
        const a = document.activeElement as HTMLElement | null;
        return a?.closest('.params, .drawer, #fields') ? `${a.id} (settings)` : (a?.id ?? '');
      }),
    );
  }
  expect(reached.filter((r) => r.includes('(settings)'))).toEqual([]);
  // The keyboard's other way to a setting (undo) cannot unlock either.
  await page.keyboard.press('Control+z');
  expect(await page.evaluate(() => window.__stc.app.store.scenario.optimizer.stepSize)).toBe(0.01);

  // The full page's Share → Embed snippet for a locked worksheet carries the locks.
  await page.setViewportSize({ width: 1280, height: 720 });
  await openApp(page, '/?lock=stepSize&play=0');
  await page.getByTestId('embed-open').click();
  await expect(page.getByTestId('embed-snippet')).toHaveValue(/lock=stepSize/);
});

test('unknown lang= and lock= values are named in one notice', async ({ page }) => {
  await openApp(page, '/?lang=xx&lock=nothing&play=0');
  await expect(page.locator('#notice')).toContainText('lang= names "xx"');
  await expect(page.locator('#notice')).toContainText('lock= names "nothing"');
  await expect(page.getByTestId('field-step-size')).toBeEnabled();
});
