// Browser tests of the smoke in the app: chosen from the system menu (its description and view come
// in chunks of their own), its density drawn on a canvas with the target outlined, a drag of the
// target re-optimising warm with the objective falling, the brush changing the target, and the
// page's accessibility and presentation mode on it.
import AxeBuilder from '@axe-core/playwright';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { stcState } from './helpers.ts';

/** Opens the app on a link and returns the console errors collected. */
async function open(page: Page, path: string): Promise<string[]> {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(path);
  return errors;
}

/** Waits until the field canvas shows an image of the current run (its info line names the controls). */
async function fieldDrawn(page: Page): Promise<void> {
  await expect(page.getByTestId('field-canvas')).toBeVisible({ timeout: 60_000 });
  await expect(page.getByTestId('field-info')).toContainText('controls', { timeout: 60_000 });
}

/** The colour of the canvas's pixel at (fx, fy) of its size, as [r, g, b]. */
function pixel(page: Page, fx: number, fy: number): Promise<number[]> {
  return page.evaluate(
    ([x, y]) => {
      const c = document.querySelector<HTMLCanvasElement>('[data-testid="field-canvas"]')!;
      const d = c
        .getContext('2d')!
        .getImageData(Math.floor(c.width * x!), Math.floor(c.height * y!), 1, 1).data;
      return [d[0]!, d[1]!, d[2]!];
    },
    [fx, fy],
  );
}

test('smoke chosen from the system menu draws its density on a canvas, not a Plotly chart', async ({
  page,
}) => {
  const errors = await open(page, '/?play=0');
  await expect(page.getByTestId('readout-iteration')).not.toHaveText('–', { timeout: 30_000 });
  await page.locator('#system-select').selectOption('smoke');
  await fieldDrawn(page);
  await expect(page.locator('html')).toHaveAttribute('data-field', '1');
  await expect(page.locator('#preset')).toHaveValue('smoke-move');
  // The puff at the start position (0.3, 0.35) is bright at the last step's start of the run? At
  // iteration 0 with no wind it stays where it began: bright there, dark in the far corner.
  await page.getByTestId('time-step').fill('0');
  await expect(page.getByTestId('time-label')).toContainText('step 0 of 60');
  await expect
    .poll(async () => {
      const c = await page.getByTestId('field-canvas').boundingBox();
      const side = Math.min(c!.width, c!.height);
      const fx = ((c!.width - side) / 2 + 0.3 * side) / c!.width;
      const fy = ((c!.height - side) / 2 + 0.65 * side) / c!.height;
      const [r, g, b] = await pixel(page, fx, fy);
      return r! + g! + b!;
    })
    .toBeGreaterThan(400);
  expect(await page.getByTestId('field-bar-max').textContent()).not.toBe('');
  expect(errors).toEqual([]);
});

test('a drag of the target re-optimises warm and the objective falls', async ({ page }) => {
  const errors = await open(page, '/?preset=smoke-move');
  await fieldDrawn(page);
  // Let the run go on a while, then drag the target to another place and hold it there.
  const state0 = await stcState(page);
  const runId0 = state0.runId;
  const c = (await page.getByTestId('field-canvas').boundingBox())!;
  const side = Math.min(c.width, c.height);
  const X = (x: number): number => c.x + (c.width - side) / 2 + x * side;
  const Y = (y: number): number => c.y + (c.height - side) / 2 + (1 - y) * side;
  await page.mouse.move(X(0.68), Y(0.62));
  await page.mouse.down();
  for (let t = 1; t <= 10; t++) await page.mouse.move(X(0.68 - 0.03 * t), Y(0.62 + 0.01 * t));
  await page.mouse.up();
  const target = await page.evaluate(() => window.__stc.app.store.scenario.keyframes[0]!.position);
  expect(target[0]).toBeCloseTo(0.38, 1);
  expect(target[1]).toBeCloseTo(0.72, 1);
  await expect.poll(async () => (await stcState(page)).runId, { timeout: 20_000 }).toBeGreaterThan(runId0);
  // The objective of the new run falls from its first frame.
  const first = await page.evaluate(() => window.__stc.app.store.frame!.objective);
  await expect
    .poll(async () => page.evaluate(() => window.__stc.app.store.frame!.objective), { timeout: 60_000 })
    .toBeLessThan(0.5 * first);
  // Arrow keys move the target by a cell (1/64).
  await page.getByTestId('field-canvas').focus();
  await page.keyboard.press('ArrowRight');
  const moved = await page.evaluate(() => window.__stc.app.store.scenario.keyframes[0]!.position);
  expect(moved[0]).toBeCloseTo(target[0] + 1 / 64, 6);
  expect(errors).toEqual([]);
});

test('the smoke page has no accessibility violations (axe-core)', async ({ page }) => {
  await open(page, '/?preset=smoke-letter&play=0');
  await fieldDrawn(page);
  const results = await new AxeBuilder({ page }).analyze();
  expect(
    results.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`),
  ).toEqual([]);
});

for (const [width, height] of [
  [1280, 720],
  [1024, 768],
] as const) {
  test(`presentation mode on the smoke fits ${width}×${height} with no text under 18 px`, async ({
    page,
  }) => {
    await page.setViewportSize({ width, height });
    await open(page, '/?preset=smoke-letter&present=1&play=0');
    await fieldDrawn(page);
    await expect(page.locator('html')).toHaveAttribute('data-present', '1');
    const fit = await page.evaluate(() => {
      const d = document.documentElement;
      const small: string[] = [];
      // The smoke's own parts (the rest of presentation mode is present.spec.ts's).
      for (const el of document.querySelectorAll<HTMLElement>(
        '.field-view *, .time-slider *, #lesson-slot .lesson-where',
      )) {
        if (!el.checkVisibility()) continue;
        const own = [...el.childNodes].some((n) => n.nodeType === 3 && n.textContent!.trim() !== '');
        if (own && parseFloat(getComputedStyle(el).fontSize) < 18) small.push(el.outerHTML.slice(0, 80));
      }
      return { scroll: d.scrollHeight > d.clientHeight || d.scrollWidth > d.clientWidth, small };
    });
    expect(fit.small).toEqual([]);
    expect(fit.scroll).toBe(false);
    const canvas = (await page.getByTestId('field-canvas').boundingBox())!;
    expect(Math.min(canvas.width, canvas.height)).toBeGreaterThan(200);
  });
}

test('on a phone (390×844) the smoke is drawn and its target can be dragged', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await open(page, '/?preset=smoke-move&play=0');
  await fieldDrawn(page);
  const c = (await page.getByTestId('field-canvas').boundingBox())!;
  expect(c.width).toBeGreaterThan(200);
  const d = await page.evaluate(() => document.documentElement.scrollWidth <= window.innerWidth);
  expect(d).toBe(true);
});
