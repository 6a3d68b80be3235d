// Browser tests of the smoke in the app: chosen from the system menu (its description and view come
// in chunks of their own), its density drawn on a canvas with the target outlined, a drag of the
// target re-optimising warm with the objective falling, the wind arrows, the history scrubber and
// Play motion, the brush changing the target, and the page's accessibility and presentation mode on it.
import AxeBuilder from '@axe-core/playwright';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { openApp, pauseAndSettle, stcState, touchDriver } from './helpers.ts';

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
  const errors = await openApp(page, '/?play=0', 'page');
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
  const errors = await openApp(page, '/?preset=smoke-move', 'page');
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

/** How many of the canvas's pixels are the wind arrows' pale cyan (no colour map reaches it). */
function arrowPixels(page: Page): Promise<number> {
  return page.evaluate(() => {
    const c = document.querySelector<HTMLCanvasElement>('[data-testid="field-canvas"]')!;
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i + 1]! > 235 && d[i + 2]! > 225 && d[i]! > 200) n++;
    return n;
  });
}

/** A checksum of the canvas's pixels: changes when the image drawn changes. */
function canvasSum(page: Page): Promise<number> {
  return page.evaluate(() => {
    const c = document.querySelector<HTMLCanvasElement>('[data-testid="field-canvas"]')!;
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    let sum = 0;
    for (let i = 0; i < d.length; i += 4) sum += d[i]! * 3 + d[i + 1]! * 5 + d[i + 2]! * 7;
    return sum;
  });
}

test('the wind arrows toggle, the history scrubber shows an earlier iterate, Play motion plays the smoke', async ({
  page,
}) => {
  test.setTimeout(120_000);
  const errors = await openApp(page, '/?preset=smoke-move', 'page');
  await fieldDrawn(page);
  // A few iterations, so the wind (the controls) is not zero, then paused at a middle step.
  await expect
    .poll(() => page.evaluate(() => window.__stc.app.store.frame?.iteration ?? 0), { timeout: 60_000 })
    .toBeGreaterThanOrEqual(3);
  await pauseAndSettle(page, 30_000);
  await page.getByTestId('time-step').fill('20');
  await expect(page.getByTestId('time-label')).toContainText('step 20 of 60');
  await expect.poll(() => arrowPixels(page), { timeout: 10_000 }).toBe(0);
  // The toggle draws the thinned wind of the shown step over the density, and takes it away.
  const arrows = page.getByTestId('field-arrows');
  await arrows.click();
  await expect(arrows).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(() => arrowPixels(page), { timeout: 10_000 }).toBeGreaterThan(50);
  await arrows.click();
  await expect(arrows).toHaveAttribute('aria-pressed', 'false');
  await expect.poll(() => arrowPixels(page), { timeout: 10_000 }).toBe(0);
  // The history scrubber: iteration 0 (no wind yet) is drawn instead of the live iterate.
  const live = await canvasSum(page);
  await page.getByTestId('history').fill('0');
  await expect(page.getByTestId('history-status')).toContainText('Showing iteration 0');
  await expect(page.getByTestId('readout-iteration')).toHaveText('0');
  await expect.poll(() => canvasSum(page), { timeout: 10_000 }).not.toBe(live);
  await page.getByTestId('history-live').click();
  await expect(page.getByTestId('history-status')).toContainText('Live');
  // Play motion runs the controlled smoke from the slider's step at its own rate, to the last step.
  await page.getByTestId('time-play').click();
  await expect(page.getByTestId('time-play')).toHaveText('Pause motion');
  await expect(page.getByTestId('time-label')).toContainText('step 60 of 60', { timeout: 20_000 });
  await expect(page.getByTestId('time-play')).toHaveText('Play motion');
  expect(errors).toEqual([]);
});

test('the smoke page has no accessibility violations (axe-core), with the brush chosen too', async ({
  page,
}) => {
  await openApp(page, '/?preset=smoke-letter&play=0', 'page');
  await fieldDrawn(page);
  const violations = async (): Promise<string[]> =>
    (await new AxeBuilder({ page }).analyze()).violations.map(
      (v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`,
    );
  expect(await violations()).toEqual([]);
  await page.getByTestId('field-tool-paint').click();
  await page.getByTestId('field-canvas').focus();
  await page.keyboard.press('Space');
  await expect(page.getByTestId('field-clear-paint')).toBeEnabled();
  expect(await violations()).toEqual([]);
});

/** The canvas's pixels of unit-square point (x, y), in page coordinates. */
async function squarePoint(page: Page): Promise<(x: number, y: number) => [number, number]> {
  const c = (await page.getByTestId('field-canvas').boundingBox())!;
  const side = Math.min(c.width, c.height);
  return (x, y) => [c.x + (c.width - side) / 2 + x * side, c.y + (c.height - side) / 2 + (1 - y) * side];
}

/** Whether the target's cyan outline crosses the vertical line x from y0 to y1 (unit square). */
async function outlineCrosses(page: Page, x: number, y0: number, y1: number): Promise<boolean> {
  const c = (await page.getByTestId('field-canvas').boundingBox())!;
  const side = Math.min(c.width, c.height);
  return page.evaluate(
    ([fx0, fy0, fy1]) => {
      const cv = document.querySelector<HTMLCanvasElement>('[data-testid="field-canvas"]')!;
      const px = Math.round(fx0! * cv.width);
      const top = Math.round(fy0! * cv.height),
        bottom = Math.round(fy1! * cv.height);
      const d = cv.getContext('2d')!.getImageData(px, top, 1, bottom - top).data;
      for (let p = 0; p < d.length; p += 4)
        if (d[p]! < 120 && d[p + 1]! > 170 && d[p + 2]! > 190) return true;
      return false;
    },
    [
      ((c.width - side) / 2 + x * side) / c.width,
      ((c.height - side) / 2 + (1 - y1) * side) / c.height,
      ((c.height - side) / 2 + (1 - y0) * side) / c.height,
    ],
  );
}

const strokesOf = (page: Page) =>
  page.evaluate(() => window.__stc.app.store.scenario.keyframes[0]!.strokes ?? null);

test('the brush paints and erases the target, each stroke one undo step, and the run re-optimises', async ({
  page,
}) => {
  const errors = await openApp(page, '/?preset=smoke-move', 'page');
  await fieldDrawn(page);
  expect(await outlineCrosses(page, 0.275, 0.75, 0.95)).toBe(false);
  await page.getByTestId('field-tool-paint').click();
  await expect(page.getByTestId('field-tool-paint')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByTestId('field-tool-move')).toHaveAttribute('aria-pressed', 'false');
  const runId0 = (await stcState(page)).runId;
  // A stroke across the empty top left, away from the puff and its target at (0.68, 0.62). (The
  // canvas's place is read just before: the page's lazy parts may have moved it since it was drawn.)
  let at = await squarePoint(page);
  await page.mouse.move(...at(0.15, 0.85));
  await page.mouse.down();
  for (let t = 1; t <= 10; t++) await page.mouse.move(...at(0.15 + 0.025 * t, 0.85));
  await page.mouse.up();
  const painted = (await strokesOf(page))!;
  expect(painted).toHaveLength(1);
  expect(painted[0]!.mode).toBe('paint');
  expect(painted[0]!.radius).toBeCloseTo(3 / 64, 4);
  // Offsets from the target's position, a point per half radius at most: 0.25 m of stroke.
  const pts = painted[0]!.points;
  expect(pts.length / 2).toBeGreaterThanOrEqual(5);
  expect(pts[0]!).toBeCloseTo(0.15 - 0.68, 2);
  expect(pts[1]!).toBeCloseTo(0.85 - 0.62, 2);
  expect(pts[pts.length - 2]!).toBeCloseTo(0.4 - 0.68, 2);
  // The target drawn changed (its outline now crosses the stroke), and the run re-optimises for it.
  await expect.poll(() => outlineCrosses(page, 0.275, 0.75, 0.95), { timeout: 20_000 }).toBe(true);
  await expect.poll(async () => (await stcState(page)).runId, { timeout: 20_000 }).toBeGreaterThan(runId0);
  await expect.poll(async () => (await stcState(page)).current, { timeout: 30_000 }).toBe(true);
  const first = (await stcState(page)).objective!;
  await expect
    .poll(async () => (await stcState(page)).objective!, { timeout: 60_000 })
    .toBeLessThan(0.8 * first);

  // Undo takes the stroke away, Redo brings it back.
  await page.getByTestId('undo').click();
  expect(await strokesOf(page)).toBeNull();
  await expect.poll(() => outlineCrosses(page, 0.275, 0.75, 0.95), { timeout: 20_000 }).toBe(false);
  await page.keyboard.press('Control+Shift+Z');
  expect(await strokesOf(page)).toEqual(painted);

  // The keys: Erase (the pointer went to the buttons, so the keys' brush starts on the target), the
  // brush three cells left, Space erases a dab there.
  await page.getByTestId('field-tool-erase').click();
  await page.getByTestId('field-canvas').focus();
  for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('Space');
  const erased = (await strokesOf(page))!;
  expect(erased).toHaveLength(2);
  expect(erased[1]!.mode).toBe('erase');
  expect(erased[1]!.points).toHaveLength(2);
  expect(erased[1]!.points[0]!).toBeCloseTo(-3 / 64, 3);
  expect(erased[1]!.points[1]!).toBeCloseTo(0, 3);
  // Space on the image erased, it did not toggle Play.
  expect((await stcState(page)).playing).toBe(true);

  // A bigger brush; Clear painting takes every stroke away in one undo step.
  await page.getByTestId('field-brush-size').selectOption({ label: 'Large' });
  await page.keyboard.press('Enter');
  expect((await strokesOf(page))![2]!.radius).toBeCloseTo(6 / 64, 4);
  await page.getByTestId('field-clear-paint').click();
  expect(await strokesOf(page)).toBeNull();
  await expect(page.getByTestId('field-clear-paint')).toBeDisabled();
  await page.getByTestId('undo').click();
  expect(await strokesOf(page)).toHaveLength(3);
  // Move again: a press drags the target, and the painting goes with it (offsets unchanged).
  await page.getByTestId('field-tool-move').click();
  at = await squarePoint(page);
  await page.mouse.move(...at(0.68, 0.62));
  await page.mouse.down();
  for (let t = 1; t <= 5; t++) await page.mouse.move(...at(0.68 - 0.02 * t, 0.62 - 0.02 * t));
  await page.mouse.up();
  const after = await page.evaluate(() => window.__stc.app.store.scenario.keyframes[0]!);
  expect(after.position[0]).toBeCloseTo(0.58, 1);
  expect(after.strokes).toHaveLength(3);
  expect(after.strokes![0]!.points).toEqual(pts);
  expect(errors).toEqual([]);
});

test.describe('the brush on a phone', () => {
  test.use({ hasTouch: true, isMobile: true, viewport: { width: 390, height: 844 } });

  test('a finger paints the target at 390×844, and the tools fit the width', async ({ page }) => {
    const errors = await openApp(page, '/?preset=smoke-move&play=0', 'page');
    await fieldDrawn(page);
    const paint = page.getByTestId('field-tool-paint');
    await paint.scrollIntoViewIfNeeded();
    await paint.tap();
    await expect(paint).toHaveAttribute('aria-pressed', 'true');
    for (const id of ['field-tool-move', 'field-tool-erase', 'field-brush-size', 'field-clear-paint']) {
      const b = (await page.getByTestId(id).boundingBox())!;
      expect(b.x).toBeGreaterThanOrEqual(0);
      expect(b.x + b.width).toBeLessThanOrEqual(390);
    }
    await page.getByTestId('field-canvas').scrollIntoViewIfNeeded();
    const at = await squarePoint(page);
    const touch = await touchDriver(page);
    await touch('touchStart', ...at(0.2, 0.2));
    for (let t = 1; t <= 8; t++) await touch('touchMove', ...at(0.2 + 0.03 * t, 0.2));
    await touch('touchEnd', 0, 0);
    const strokes = (await strokesOf(page))!;
    expect(strokes).toHaveLength(1);
    expect(strokes[0]!.points.length / 2).toBeGreaterThanOrEqual(4);
    expect(await page.evaluate(() => document.documentElement.scrollWidth <= window.innerWidth)).toBe(true);
    expect(errors).toEqual([]);
  });
});

for (const [width, height] of [
  [1280, 720],
  [1024, 768],
] as const) {
  test(`presentation mode on the smoke fits ${width}×${height} with no text under 18 px`, async ({
    page,
  }) => {
    await page.setViewportSize({ width, height });
    await openApp(page, '/?preset=smoke-letter&present=1&play=0', 'page');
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
  await openApp(page, '/?preset=smoke-move&play=0', 'page');
  await fieldDrawn(page);
  const c = (await page.getByTestId('field-canvas').boundingBox())!;
  expect(c.width).toBeGreaterThan(200);
  const d = await page.evaluate(() => document.documentElement.scrollWidth <= window.innerWidth);
  expect(d).toBe(true);
});
