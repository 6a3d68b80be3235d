// A test-only system in the browser: the made-up nx = 6 system of the unit tests
// (tests/unit/fixtures/springBall3d.ts), registered by the test build alone
// (vite.test-systems.config.ts, tests/e2e/fixtures/testSystems.ts), appears in the system menu with
// its own preset and control mode and runs in the worker, with no edit of src/ for it. The app's own
// build does not carry it. The test build is made here when it is missing or older than the sources.
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { iteration, openApp } from './helpers.ts';

const ROOT = resolve(import.meta.dirname, '../..');
const OUT = resolve(ROOT, process.env.PW_DIST_TEST_SYSTEMS ?? 'dist-test-systems');
const PAGE = join(OUT, 'index.html');
const DIST = resolve(ROOT, process.env.PW_DIST ?? 'dist');
const ID = 'test-spring-ball-3d';

/** The newest modification time (ms) of the files under `dir`. */
function newest(dir: string): number {
  let t = 0;
  for (const e of readdirSync(dir, { withFileTypes: true })) {
    const p = join(dir, e.name);
    t = Math.max(t, e.isDirectory() ? newest(p) : statSync(p).mtimeMs);
  }
  return t;
}

test.beforeAll(() => {
  test.setTimeout(300_000);
  const sources = Math.max(
    newest(join(ROOT, 'src')),
    newest(join(ROOT, 'tests/e2e/fixtures')),
    newest(join(ROOT, 'tests/unit/fixtures')),
  );
  if (existsSync(PAGE) && statSync(PAGE).mtimeMs > sources) return;
  execFileSync(
    process.execPath,
    ['node_modules/vite/bin/vite.js', 'build', '-c', 'vite.test-systems.config.ts', '--outDir', OUT],
    { cwd: ROOT, stdio: 'ignore' },
  );
});

const optionValues = (page: Page, testId: string): Promise<string[]> =>
  page
    .getByTestId(testId)
    .locator('option')
    .evaluateAll((os) => os.map((o) => (o as HTMLOptionElement).value));

test('the test-only system is in the menu with its preset and its own control mode, and runs', async ({
  page,
}) => {
  const errors = await openApp(page, `file://${PAGE}?play=1`);
  const menu = page.getByTestId('system-select');
  expect(await optionValues(page, 'system-select')).toContain(ID);
  await expect(menu.locator(`option[value="${ID}"]`)).toHaveText('Spring ball in 3-D (test only)');
  await menu.selectOption(ID);
  await expect.poll(() => page.evaluate(() => window.__stc.state().scenario.system)).toBe(ID);
  // Its preset, the only one of its menu besides "Custom", chosen.
  await expect.poll(() => optionValues(page, 'preset')).toEqual(['test-spring-ball-window', '']);
  await expect(page.getByTestId('preset')).toHaveValue('test-spring-ball-window');
  // Its own mode first (the default), then the standard three.
  expect(await optionValues(page, 'field-controls')).toEqual([
    'throw-and-push-3d',
    'initial-velocity',
    'forces',
    'both',
  ]);
  await expect(page.getByTestId('field-controls').locator('option:checked')).toHaveText(
    'Throw and push in 3-D',
  );
  // Its table's fields.
  const fields = await page
    .locator('fieldset[data-group="physics"] .field')
    .evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.field ?? ''));
  expect(fields).toEqual(['gravity', 'stiffness', 'drag']);
  // It runs in the worker: Gauss-Newton iterates and the objective falls below its start.
  await expect.poll(() => iteration(page), { timeout: 30_000 }).toBeGreaterThan(1);
  const phi = await page.evaluate(() => window.__stc.state().objective);
  expect(phi).toBeLessThan(1);
  expect(errors).toEqual([]);
});

test("the app's own build does not carry the test-only system", () => {
  const assets = join(DIST, 'assets');
  test.skip(!existsSync(assets), `no app build at ${DIST} to look into (npx vite build)`);
  const files = readdirSync(assets).filter((f) => f.endsWith('.js'));
  expect(files.length).toBeGreaterThan(3);
  for (const f of files) expect(readFileSync(join(assets, f), 'utf8')).not.toContain(ID);
  // ... while the test build does (so the check above could fail).
  expect(readFileSync(PAGE, 'utf8')).toContain(ID);
});
