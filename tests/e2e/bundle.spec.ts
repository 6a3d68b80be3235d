// Browser tests of the split bundle (issue 9 §2): the page's own script stays at most 60 kB gzip and all
// the app's JS at most 560 kB gzip (issue 22; a check of the built files, no browser); the
// views the first paint does not need come in chunks of their own after the first chart (or at once
// when asked for), each saying "Loading …" where it goes while its chunk is on its way and one line
// with Retry when it cannot be fetched; a key pressed while a view loads is what it shows; and every
// lazy chunk runs under the page's content security policy.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { ALL_JS_GZIP_BUDGET_BYTES, firstPaintChunks, jsChunkGzipBytes } from '../../scripts/bundle-sizes.ts';
import type { PlotlyApi } from '../../src/ui/plotly.ts';
import { chartDrawn, openApp } from './helpers.ts';

const DIST = process.env.PW_DIST ?? 'dist';

/** Holds every request whose URL matches `pattern` until `release()` is called. */
async function holdChunk(page: Page, pattern: RegExp): Promise<() => void> {
  let release: () => void = () => undefined;
  const held = new Promise<void>((resolve) => (release = resolve));
  await page.route(pattern, async (route) => {
    await held;
    await route.continue();
  });
  return release;
}

test('the page loads at most 60 kB gzip of its own script, and no lazy view before the first chart', async ({
  page,
}) => {
  // The build this suite serves: index.html's module script and its preloads are the first paint.
  const first = firstPaintChunks(DIST);
  expect(first.length).toBeGreaterThan(0);
  const gzipBytes = first
    .map((f) => gzipSync(readFileSync(join(DIST, 'assets', f))).length)
    .reduce((a, b) => a + b, 0);
  expect(gzipBytes).toBeLessThanOrEqual(60_000);
  expect(gzipBytes).toBeGreaterThan(10_000); // the app's code really is in there (not an empty stub)

  // With Plotly held back there is no first chart: the views loaded after it must not have come.
  const requested: string[] = [];
  page.on('request', (r) => requested.push(r.url()));
  const release = await holdChunk(page, /plotly[^/]*\.js$/);
  await page.goto('/');
  await expect(page.getByTestId('readout-iteration')).not.toHaveText('–');
  await expect(page.locator('#lesson-slot').getByTestId('view-status')).toHaveText('Loading the lesson…');
  const names = (): string[] => requested.map((u) => u.split('/').pop() ?? '');
  for (const lazy of ['lessonPanel', 'discontinuityLab', 'keyframePanel', 'presentation', 'tableExports'])
    expect(names().some((n) => n.startsWith(`${lazy}-`))).toBe(false);
  release();
  await chartDrawn(page);
  // After the first chart they come without being asked.
  await expect.poll(() => names().some((n) => n.startsWith('lessonPanel-')), { timeout: 20_000 }).toBe(true);
  await expect(page.getByTestId('lesson')).toBeVisible({ timeout: 20_000 });
  await expect(page.locator('#lesson-slot').getByTestId('view-status')).toHaveCount(0);
});

test('all the app’s JS together, every chunk gzip, is at most 560 kB', () => {
  const sizes = jsChunkGzipBytes(DIST);
  const names = [...sizes.keys()];
  // The build really is whole: the chart library, the solver's worker and the page's script are in it.
  for (const part of ['plotly-basic', 'solver.worker', 'index'])
    expect(names.some((n) => n.startsWith(`${part}`))).toBe(true);
  const total = [...sizes.values()].reduce((a, b) => a + b, 0);
  const biggest = [...sizes]
    .sort((a, b) => b[1] - a[1])
    .slice(0, 6)
    .map(([n, b]) => `${n} ${(b / 1000).toFixed(1)} kB`)
    .join(', ');
  expect(total, `all JS gzip ${(total / 1000).toFixed(1)} kB; biggest: ${biggest}`).toBeLessThanOrEqual(
    ALL_JS_GZIP_BUDGET_BYTES,
  );
});

test('the trimmed chart library draws every colour form it meets, and picks label colours by contrast', async ({
  page,
}) => {
  // The build cuts Plotly's colour library to its rgb, hsl and linear-rgb spaces (scripts/plotlyTrim.ts):
  // hex, rgb()/rgba(), CSS names, transparent and hsl() must still parse, and the WCAG contrast that
  // picks a hover label's text colour (computed in linear RGB) must still work.
  const messages: string[] = [];
  page.on('console', (m) => messages.push(m.text()));
  await openApp(page, '/?play=0');
  const colours = [
    '#1f77b4',
    '#abc',
    'rgba(110, 110, 110, 0.35)',
    'rgb(10,20,30)',
    'white',
    'transparent',
    'hsl(120, 100%, 25%)',
    '#000080',
    '#ffff00',
  ];
  const drawn = await page.evaluate(async (list) => {
    // The UMD bundle also sets window.Plotly when it loads (the charts have loaded it by now).
    const Plotly = (window as unknown as { Plotly: PlotlyApi }).Plotly;
    const div = document.createElement('div');
    div.style.cssText = 'position:fixed;left:0;top:0;width:480px;height:320px';
    document.body.append(div);
    await Plotly.newPlot(
      div,
      list.map((c, i) => ({ type: 'scatter', mode: 'lines', x: [0, 1], y: [i, i], line: { color: c } })),
      { showlegend: false, hovermode: 'closest', margin: { l: 0, r: 0, t: 0, b: 0 } },
    );
    const lines = [...div.querySelectorAll<SVGPathElement>('.scatterlayer .trace path.js-line')].map(
      (p) => `${p.style.stroke} ${p.style.strokeOpacity}`,
    );
    Plotly.purge(div);
    // A hover label on a trace of each colour: its text colour is the one of more contrast.
    const label = async (colour: string): Promise<string> => {
      await Plotly.newPlot(
        div,
        [{ type: 'scatter', mode: 'lines', x: [0, 1], y: [0, 1], line: { color: colour } }],
        {
          hovermode: 'closest',
        },
      );
      const fx = (Plotly as unknown as { Fx: { hover(gd: HTMLElement, points: object[]): void } }).Fx;
      fx.hover(div, [{ curveNumber: 0, pointNumber: 0 }]);
      const fill =
        div.querySelector<SVGTextElement>('.hoverlayer .hovertext text.nums')?.style.fill ?? 'none';
      Plotly.purge(div);
      return fill;
    };
    const labels = [await label('#000080'), await label('#ffff00')];
    div.remove();
    return { lines, labels };
  }, colours);
  expect(drawn.lines).toEqual([
    'rgb(31, 119, 180) 1',
    'rgb(170, 187, 204) 1',
    'rgb(110, 110, 110) 0.35',
    'rgb(10, 20, 30) 1',
    'rgb(255, 255, 255) 1',
    'rgb(0, 0, 0) 0',
    'rgb(0, 128, 0) 1',
    'rgb(0, 0, 128) 1',
    'rgb(255, 255, 0) 1',
  ]);
  // Light text on the dark label, Plotly's dark grey on the light one.
  expect(drawn.labels).toEqual(['rgb(255, 255, 255)', 'rgb(68, 68, 68)']);
  expect(messages.filter((m) => /Invalid color/i.test(m))).toEqual([]);
});

test('the lesson says it is loading while its chunk is held, and a key pressed meanwhile is what it shows', async ({
  page,
}) => {
  const release = await holdChunk(page, /lessonPanel-[^/]*\.js$/);
  await openApp(page, '/?play=0');
  const status = page.locator('#lesson-slot').getByTestId('view-status');
  await expect(status).toHaveText('Loading the lesson…');
  await expect(status).toHaveAttribute('role', 'status');
  // N twice with the focus on the page: the lesson's step is the store's, kept until the panel comes.
  await page.locator('body').press('n');
  await page.locator('body').press('n');
  release();
  await expect(page.getByTestId('lesson')).toBeVisible({ timeout: 20_000 });
  await expect(status).toHaveCount(0);
  await expect(page.getByTestId('lesson-step-3')).toBeVisible();
  await expect(page.getByTestId('lesson-step-1')).toBeHidden();
  await expect(page.getByTestId('lesson-tab-3')).toHaveAttribute('aria-current', 'step');
});

test('a lazy view whose chunk fails says so in one line where it goes, and Retry loads it', async ({
  page,
}) => {
  let fail = true;
  await page.route(/discontinuityLab-[^/]*\.js$/, (route) =>
    fail ? route.abort('failed') : route.continue(),
  );
  const errors = await openApp(page, '/?play=0');
  await page.getByTestId('lab-toggle').click();
  const status = page.locator('#lab-slot').getByTestId('view-status');
  await expect(status).toContainText('The discontinuity lab could not be loaded', { timeout: 20_000 });
  await expect(status).toContainText('The rest of the page still works.');
  // The rest of the page does: a step still takes one iteration.
  const before = Number(await page.getByTestId('readout-iteration').textContent());
  await page.getByTestId('step').click();
  await expect(page.getByTestId('readout-iteration')).toHaveText(String(before + 1));
  fail = false;
  await status.getByRole('button', { name: 'Retry' }).click();
  await expect(page.getByTestId('discontinuity-lab')).toBeVisible({ timeout: 20_000 });
  await expect(page.getByTestId('lab-toggle')).toHaveAttribute('aria-pressed', 'true');
  await expect(status).toHaveCount(0);
  await page.waitForFunction(
    () =>
      ((document.querySelector('[data-testid="lab-chart"]') as { data?: unknown[] } | null)?.data ?? [])
        .length > 0,
    undefined,
    { timeout: 30_000 },
  );
  // The failed fetches are the only console errors (Chromium reports each; the app logs the reason).
  expect(
    errors.filter((e) => !/discontinuityLab|dynamically imported module|net::ERR_FAILED/.test(e)),
  ).toEqual([]);
});

test('presentation mode, the lab, the table exports and every lazy view load under the CSP', async ({
  page,
}) => {
  await page.addInitScript(() => {
    const list: string[] = [];
    (window as unknown as { __csp: string[] }).__csp = list;
    document.addEventListener('securitypolicyviolation', (e) =>
      list.push(`${e.effectiveDirective} ${e.blockedURI}`),
    );
  });
  const errors = await openApp(page, '/?play=0');
  // F before or after the prefetch: either way it enters presentation mode.
  await page.locator('body').press('f');
  await expect(page.locator('html')).toHaveAttribute('data-present', '1', { timeout: 20_000 });
  await expect(page.getByTestId('sensitivity-table').locator('td').first()).toBeVisible({ timeout: 20_000 });
  await page.locator('body').press('f');
  await expect(page.locator('html')).not.toHaveAttribute('data-present', '1');
  await page.getByTestId('lab-toggle').click();
  await expect(page.getByTestId('discontinuity-lab')).toBeVisible({ timeout: 20_000 });
  await page.getByTestId('landscape').scrollIntoViewIfNeeded({ timeout: 20_000 });
  await chartDrawn(page, 'landscape');
  await expect(page.getByTestId('keyframe-list')).toBeVisible({ timeout: 20_000 });
  await expect(page.getByTestId('stability-gauge')).toBeAttached({ timeout: 20_000 });
  const csv = await page.evaluate(() => window.__stc.app.csvOfCurrentIterate());
  // The lecture's block at iteration 0: its header names the ten timesteps' columns.
  expect(csv?.split('\n')[0]).toBe(
    `iteration,row,${Array.from({ length: 10 }, (_, i) => i).join(',')},gradient,objective`,
  );
  expect(await page.evaluate(() => document.querySelectorAll('[data-testid="view-status"]').length)).toBe(0);
  expect(await page.evaluate(() => (window as unknown as { __csp: string[] }).__csp)).toEqual([]);
  expect(errors).toEqual([]);
});

test('the main chart’s code comes beside the chart library, and a failed fetch of it is said with Retry', async ({
  page,
}) => {
  const requested: string[] = [];
  page.on('request', (r) => requested.push(r.url().split('/').pop() ?? ''));
  let fail = true;
  await page.route(/\/mainChart-[^/]*\.js$/, (route) => (fail ? route.abort('failed') : route.continue()));
  const release = await holdChunk(page, /plotly[^/]*\.js$/);
  await page.goto('/?play=0');
  // Fetched at once, while Plotly is still on its way (not after it): the first chart waits for neither.
  await expect.poll(() => requested.some((n) => n.startsWith('mainChart-')), { timeout: 20_000 }).toBe(true);
  release();
  const status = page.getByTestId('chart-status').first();
  await expect(status).toContainText('The charts could not be loaded', { timeout: 30_000 });
  await expect(status).toContainText('The solver, fields and table still work.');
  await expect(page.getByTestId('readout-iteration')).not.toHaveText('–');
  fail = false;
  await status.getByRole('button', { name: 'Retry' }).click();
  await chartDrawn(page);
  await expect(page.getByTestId('chart-status')).toHaveCount(0);
});
