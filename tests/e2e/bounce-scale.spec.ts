// The bouncing ball at N = 100,000 in the browser (issue 19, the hostile user's repro): the ball settles
// into thousands of contacts on the floor and the ledge, and the page marks at most 128 of them (each an
// SVG marker) on a thinned arc of about 2,000 states, while the readout counts them all.
import { expect, test } from '@playwright/test';
import { openApp, trace } from './helpers.ts';

const REPRO = {
  version: 2,
  system: 'bounce',
  steps: 100000,
  dt: 0.05,
  params: { ledge: 'on', ledgeHeight: 1.5, ledgeLeft: 8, ledgeWidth: 6 },
  start: { position: [0, 4], velocity: [4, 0] },
  keyframes: [{ step: 100000, position: [11, 1.9], velocity: null, weight: 1 }],
  optimizer: { method: 'gauss-newton', stepSize: 0.01, momentum: 0.9, maxIterations: 200 },
  gradient: 'auto',
};

test('N = 100,000 bounces: at most 128 markers, about 2,000 states, every contact counted', async ({
  page,
}) => {
  test.setTimeout(120_000);
  const errors = await openApp(page, `/#scenario=${encodeURIComponent(JSON.stringify(REPRO))}`);
  // The readout counts every contact and says how many are marked.
  await expect(page.getByTestId('readout-bounces')).toHaveText(/^\d{1,3}(,\d{3})+ \(.*128 of them marked/, {
    timeout: 60_000,
  });
  const bounces = await trace(page, 'bounces');
  expect(bounces.x.length).toBeLessThanOrEqual(128);
  expect(bounces.x.length).toBeGreaterThan(10);
  const states = await page.evaluate(() => window.__stc.app.store.frame?.trajectorySteps?.length ?? -1);
  expect(states).toBeGreaterThan(500);
  expect(states).toBeLessThanOrEqual(2048 + 2 * 128 + 4);
  const arc = await trace(page, 'arc');
  expect(arc.x.length).toBeLessThanOrEqual(2100);
  expect(errors).toEqual([]);
});
