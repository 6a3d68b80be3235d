// Browser tests of offline use: after one visit the built app opens with the network off (its
// service worker precaches every built file, vite.config.ts) and Chromium finds it installable; the
// single-file build (`npm run build:single`, vite.single.config.ts) runs from disk with `file://`
// under a content security policy that allows its inline code by hash, never by 'unsafe-inline'.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { chartDrawn, openApp, trapErrors } from './helpers.ts';

// The rest of the suite blocks service workers (playwright.config.ts); these tests are about one.
test.use({ serviceWorkers: 'allow' });

const SINGLE = resolve(process.env.PW_DIST_SINGLE ?? 'dist-single', 'index.html');

/** Waits until the readout's iteration reaches `n` (the solver worker is iterating). */
async function iterationReaches(page: Page, n: number): Promise<void> {
  await expect
    .poll(async () => Number(await page.getByTestId('readout-iteration').textContent()), { timeout: 30_000 })
    .toBeGreaterThanOrEqual(n);
}

test('after one visit the app opens, iterates and loads its lazy views with the network off', async ({
  page,
  context,
}) => {
  await openApp(page);
  // The service worker registers when the page is idle; it controls the page once it has precached
  // every file and claimed its clients.
  await page.waitForFunction(() => navigator.serviceWorker.controller !== null, null, { timeout: 30_000 });
  await context.setOffline(true);
  const errors = await openApp(page, '/?play=1');
  await iterationReaches(page, 2);
  await expect(page.getByTestId('lesson')).toBeVisible({ timeout: 20_000 });
  // A link with a saved scenario and launch keys opens offline too (the page is the fallback of
  // every navigation).
  await page.goto('/?present=1&play=0');
  await chartDrawn(page);
  await expect(page.getByTestId('readout-iteration')).toHaveText('0');
  expect(errors.filter((e) => !/net::ERR_INTERNET_DISCONNECTED/.test(e))).toEqual([]);
});

test('Chromium finds the built app installable: manifest, icons and a service worker', async ({ page }) => {
  await openApp(page);
  await page.waitForFunction(() => navigator.serviceWorker.controller !== null, null, { timeout: 30_000 });
  const manifest = (await (await page.request.get('manifest.webmanifest')).json()) as {
    name: string;
    display: string;
    icons: { sizes: string }[];
  };
  expect(manifest.name).toBe('Spacetime Control');
  expect(manifest.display).toBe('standalone');
  expect(manifest.icons.map((i) => i.sizes)).toEqual(expect.arrayContaining(['192x192', '512x512']));
  const cdp = await page.context().newCDPSession(page);
  const { installabilityErrors } = (await cdp.send('Page.getInstallabilityErrors')) as {
    installabilityErrors: { errorId: string }[];
  };
  // A test's browser context is incognito, which Chromium names as a reason of its own: every other
  // criterion (manifest, icons, service worker, start URL) must hold.
  expect(installabilityErrors.map((e) => e.errorId).filter((id) => id !== 'in-incognito')).toEqual([]);
  const { url, errors } = (await cdp.send('Page.getAppManifest')) as {
    url: string;
    errors: { message: string }[];
  };
  expect(url).toMatch(/manifest\.webmanifest$/);
  expect(errors).toEqual([]);
});

test('the single-file build runs from disk: arc, iterations and the solver worker, strict policy', async ({
  page,
}) => {
  const html = readFileSync(SINGLE, 'utf8');
  const policy = /http-equiv="Content-Security-Policy"\s+content="([^"]*)"/.exec(html)?.[1] ?? '';
  const scriptSrc = policy.split(';').find((d) => d.trim().startsWith('script-src')) ?? '';
  expect(scriptSrc).toMatch(/'sha256-[A-Za-z0-9+/=]+'/);
  expect(scriptSrc).not.toContain('unsafe-inline');
  expect(policy).not.toContain('unsafe-eval');
  expect(policy).toContain('worker-src blob:');
  // Nothing else is loaded: one file holds the page, its scripts, styles and worker.
  expect(html).not.toMatch(/<script[^>]+src=/);
  expect(html).not.toMatch(/<link[^>]+rel="stylesheet"/);

  const errors = trapErrors(page);
  await page.goto(`file://${SINGLE}?play=1`);
  await chartDrawn(page);
  await iterationReaches(page, 3);
  const objective = Number(await page.getByTestId('readout-objective').textContent());
  expect(objective).toBeLessThan(38.762896); // iteration 1's: it has gone further
  expect(errors).toEqual([]);
});
