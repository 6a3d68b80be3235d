// Browser tests of rope keyframes on any particle (issue 12) in Chromium: on the whip preset a press on
// the middle particle of the drawn chain (the time slider's step) or of a ghost chain (its own step)
// makes a keyframe on that particle at that step, drags it, and the run meets it while the pointer is
// held; Undo takes it away; the keyframe panel adds one from the keyboard (particle and step fields,
// with the core's range in the message); no axe violations; screenshots at three sizes; a middle
// particle keyed against the lasso's tip stops at the iteration limit and says why. Every wait is
// a bounded condition.
import AxeBuilder from '@axe-core/playwright';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { presetById } from '../../src/core/index.ts';
import { fullSpeed, openApp, toPixels, touchDriver, findTrace, trace } from './helpers.ts';
import type { Trace } from './helpers.ts';

const whip = (): unknown => ({ version: 2, ...presetById('rope-whip')!.scenario() });
const link = (s: unknown): string => `/#scenario=${encodeURIComponent(JSON.stringify(s))}`;

interface KeyState {
  stop: string | null;
  objective: number | null;
  residuals: number[];
  keyframes: { step: number; body?: number; position: [number, number] }[];
}

async function keyState(page: Page): Promise<KeyState> {
  return page.evaluate(() => {
    const s = window.__stc.state();
    return { stop: s.stop, objective: s.objective, residuals: s.residuals, keyframes: s.scenario.keyframes };
  });
}

/** Opens the whip preset and waits for its run to converge (the tip on (2.5, 0.5) at step 120). */
/**
 * Opens the whip (solved by `method`: Gauss-Newton where a drag may fold the rope so that a spring
 * nearly vanishes, a cliff in the objective where L-BFGS's line search stalls; docs/model.md, rope).
 */
async function openWhip(page: Page, method: 'lbfgs' | 'gauss-newton' = 'lbfgs'): Promise<string[]> {
  const s = whip() as { optimizer: object };
  const errors = await openApp(page, link({ ...s, optimizer: { ...s.optimizer, method } }));
  await fullSpeed(page); // edits from the keyboard run at the speed set, drags at full speed anyway
  await expect.poll(async () => (await keyState(page)).stop, { timeout: 60_000 }).toBe('converged');
  await expect(page.getByTestId('time-label')).toHaveText('step 120 of 120 · t = 1.2 s');
  return errors;
}

/** Presses at data point (x, y), drags by (dx, dy) m in ten moves and holds still (not released). */
async function pressAndDrag(page: Page, x: number, y: number, dx: number, dy: number): Promise<void> {
  const from = await toPixels(page, x, y);
  const to = await toPixels(page, x + dx, y + dy);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++)
    await page.mouse.move(from.x + ((to.x - from.x) * k) / 10, from.y + ((to.y - from.y) * k) / 10);
}

/** Polls until keyframe 1 sits on `body` at `step`, moved > minMove m from (x0, y0), and is met to 1 mm. */
async function expectMetWhileHeld(
  page: Page,
  body: number,
  step: number,
  x0: number,
  y0: number,
  minMove = 0.2,
  shown = 120,
): Promise<void> {
  await expect
    .poll(
      async () => {
        const s = await keyState(page);
        const k = s.keyframes[1];
        if (!k || k.body !== body || k.step !== step) return `keyframe 1: ${JSON.stringify(k)}`;
        const moved = Math.hypot(k.position[0] - x0, k.position[1] - y0);
        if (moved < minMove) return `moved ${moved}`;
        const misses = await drawnMisses(page, s.keyframes, shown);
        return misses === 'met' ? misses : `${misses} (stop ${s.stop}, objective ${s.objective})`;
      },
      { timeout: 90_000 },
    )
    .toBe('met');
}

/**
 * Whether the drawn rope meets every keyframe to 1 mm: each keyframe's particle in the chain drawn at
 * its step (the slider's chain at `shown`, the ghost chains at the others of 0, 30, 60, 90, 120) against the keyframe's
 * target now. Read from what is drawn, not from a run's reported miss: a frame of a superseded run
 * (an earlier target of the drag) may still be shown, and its miss would be for its own target.
 */
async function drawnMisses(page: Page, keyframes: KeyState['keyframes'], shown = 120): Promise<string> {
  const chain = await trace(page, 'chain');
  const ghosts = await trace(page, 'chain-ghosts');
  for (const k of keyframes) {
    const b = k.body ?? 15;
    const g = [0, 30, 60, 90, 120].filter((i) => i !== shown).indexOf(k.step);
    const x = k.step === shown ? chain.x[b] : g >= 0 ? ghosts.x[17 * g + b] : undefined;
    const y = k.step === shown ? chain.y[b] : g >= 0 ? ghosts.y[17 * g + b] : undefined;
    if (x === undefined || y === undefined || x === null || y === null) return `step ${k.step} not drawn`;
    const miss = Math.hypot(x - k.position[0], y - k.position[1]);
    if (!(miss < 1e-3)) return `particle ${b + 1} at step ${k.step}: miss ${miss}`;
  }
  return 'met';
}

test.describe('rope keyframes on any particle', () => {
  // A loaded 2-core machine: opening, converging and meeting a new keyframe can each take tens of s.
  test.describe.configure({ timeout: 180_000 });
  test('pressing the middle particle of the drawn chain (slider at step 60) and dragging it: a keyframe on that particle at that step, met while held; Undo removes it', async ({
    page,
  }) => {
    const errors = await openWhip(page);
    // The slider to step 60, mid-swing: the drawn chain is the rope there.
    await page.getByTestId('time-step').fill('60');
    await expect(page.getByTestId('time-label')).toHaveText('step 60 of 120 · t = 0.6 s');
    let chain: Trace = { name: 'chain', x: [], y: [] };
    await expect
      .poll(async () => {
        chain = (await findTrace(page, 'chain')) ?? chain;
        return chain.x.length === 16 && Math.abs(chain.x[15]! - 0.49653354991494664) < 1e-6;
      })
      .toBe(true);
    // Particle 8 of 16 (body 7), the middle of the rope at step 60.
    const x0 = chain.x[7]!;
    const y0 = chain.y[7]!;
    // The mouse over it: the ring marks it (what a press grabs).
    const at = await toPixels(page, x0, y0);
    await page.mouse.move(at.x, at.y);
    const ring = page.getByTestId('chain-hover-ring');
    await expect(ring).toBeVisible();
    const box = (await ring.boundingBox())!;
    expect(Math.abs(box.x + box.width / 2 - at.x)).toBeLessThan(1.5);
    expect(Math.abs(box.y + box.height / 2 - at.y)).toBeLessThan(1.5);
    // A short drag (at step 120, where the rope beyond particle 8 is stretched taut, a drag of 0.36 m
    // left the warm-started L-BFGS stalled in a compromise, the tip 2-4 mm off).
    await pressAndDrag(page, x0, y0, 0.1, 0.1);
    // Still pressed: a second keyframe, on body 7 at the slider's step 60, moved with the pointer and met.
    await expectMetWhileHeld(page, 7, 60, x0, y0, 0.1, 60);
    await expect(page.getByTestId('target-handle-1')).toHaveClass(/dragging/);
    await page.mouse.up();
    // The panel names its particle and edits it.
    await expect(page.locator('.kf-row[data-keyframe="1"] .kf-title')).toHaveText('#2 · particle 8 of 16');
    await expect(page.getByTestId('kf-1-body')).toHaveValue('8');
    await expect(page.getByTestId('kf-1-step')).toHaveValue('60');
    await expect(page.getByTestId('target-handle-1')).toHaveAttribute(
      'aria-label',
      /^Target of particle 8 of 16 at step 60 at x /,
    );
    // The drawn chain's particle 8 (at the slider's step 60) is on its target.
    await expect
      .poll(
        async () => {
          const k = (await keyState(page)).keyframes[1]!;
          const c = await findTrace(page, 'chain');
          if (!c) return NaN;
          return Math.hypot(c.x[7]! - k.position[0], c.y[7]! - k.position[1]);
        },
        { timeout: 20_000 },
      )
      .toBeLessThan(1e-3);
    // One press and drag is one undo step: Ctrl+Z takes the keyframe away.
    await page.keyboard.press('Control+z');
    await expect.poll(async () => (await keyState(page)).keyframes.length).toBe(1);
    expect(errors).toEqual([]);
  });

  test('pressing a particle of a ghost chain grabs it at the ghost’s own step', async ({ page }) => {
    const errors = await openWhip(page);
    // Ghost chains at steps 0, 30, 60, 90, one trace split by gaps (16 particles and a null each).
    const ghosts = await trace(page, 'chain-ghosts');
    expect(ghosts.x).toHaveLength(4 * 17);
    const j = 2 * 17 + 7; // step 60, particle 8
    const x0 = ghosts.x[j]!;
    const y0 = ghosts.y[j]!;
    // A short drag: dragged 0.35 m the warm-started L-BFGS sometimes stalled in a compromise (a
    // miss of 2 cm) on this loaded machine, depending on where the drag's intermediate runs left it.
    await pressAndDrag(page, x0, y0, 0.1, 0.1);
    await expectMetWhileHeld(page, 7, 60, x0, y0, 0.1);
    await page.mouse.up();
    await expect(page.getByTestId('kf-1-step')).toHaveValue('60');
    await expect(page.getByTestId('kf-1-body')).toHaveValue('8');
    expect(errors).toEqual([]);
  });

  test('from the keyboard: Add keyframe, then its particle and step; a particle out of range is named at the field', async ({
    page,
  }) => {
    const errors = await openWhip(page);
    await page.getByTestId('kf-add').focus();
    await page.keyboard.press('Enter');
    // The new row (on the tip, like the selected keyframe) takes the focus at its particle field.
    const body = page.getByTestId('kf-1-body');
    await expect(body).toBeFocused();
    await expect(body).toHaveValue('16');
    // 17 is past the rope's end: the message gives the core model's range, the keyframe keeps the tip.
    await body.fill('17');
    await expect(page.getByTestId('error-kf-1-body')).toHaveText(
      'particle: Must be a whole particle number from 1 to 16 (1 is the hand, 16 the tip), got “17”.',
    );
    await expect(body).toHaveAttribute('aria-invalid', 'true');
    expect((await keyState(page)).keyframes[1]!.body).toBe(15);
    await body.fill('8');
    await expect(page.getByTestId('error-kf-1-body')).toBeHidden();
    await page.keyboard.press('Tab');
    await expect(page.getByTestId('kf-1-step')).toBeFocused();
    await page.keyboard.press('Control+a');
    await page.keyboard.type('60');
    await expect
      .poll(async () => {
        const k = (await keyState(page)).keyframes[1];
        return k ? [k.body, k.step] : null;
      })
      .toEqual([7, 60]);
    await expect(page.locator('.kf-row[data-keyframe="1"] .kf-title')).toHaveText('#2 · particle 8 of 16');
    // Its target a little above where particle 8 is at step 60 (the ghost chain there), typed in:
    // the run meets both keyframes.
    const ghosts = await trace(page, 'chain-ghosts');
    const gx = Number((ghosts.x[2 * 17 + 7]! + 0.1).toFixed(3));
    const gy = Number((ghosts.y[2 * 17 + 7]! + 0.1).toFixed(3));
    await page.getByTestId('kf-1-x').fill(String(gx));
    await page.getByTestId('kf-1-y').fill(String(gy));
    await expect.poll(async () => (await keyState(page)).keyframes[1]!.position).toEqual([gx, gy]);
    await expect
      .poll(async () => drawnMisses(page, (await keyState(page)).keyframes), { timeout: 90_000 })
      .toBe('met');
    expect(errors).toEqual([]);
  });

  test('no accessibility violations with a keyframe on a particle; screenshots at three sizes', async ({
    page,
  }) => {
    await openWhip(page);
    await page.getByTestId('kf-add').click();
    await expect(page.getByTestId('kf-1-body')).toBeVisible();
    const result = await new AxeBuilder({ page }).analyze();
    expect(result.violations.map((v) => v.id)).toEqual([]);
    for (const [w, h] of [
      [1280, 720],
      [1024, 768],
      [390, 844],
    ] as const) {
      await page.setViewportSize({ width: w, height: h });
      await expect(page.getByTestId('kf-1-body')).toBeVisible();
      await page.locator('.kf-row[data-keyframe="1"]').scrollIntoViewIfNeeded();
      await page.screenshot({ path: `test-results/ropekeys-panel-${w}x${h}.png` });
      await page.getByTestId('main-chart').scrollIntoViewIfNeeded();
      await page.screenshot({ path: `test-results/ropekeys-chart-${w}x${h}.png` });
    }
  });
});

test.describe('rope keyframes on a touch screen', () => {
  test.describe.configure({ timeout: 180_000 });
  test.use({ hasTouch: true, isMobile: true, viewport: { width: 390, height: 844 } });

  test('a finger on the middle particle grabs it and drags it; the page does not scroll', async ({
    page,
  }) => {
    // Gauss-Newton: this drag stalled L-BFGS at |g| ~ 8e7 ("the objective is not smooth here").
    const errors = await openWhip(page, 'gauss-newton');
    await page.getByTestId('main-chart').scrollIntoViewIfNeeded();
    const chain = await trace(page, 'chain');
    const x0 = chain.x[7]!;
    const y0 = chain.y[7]!;
    const c = await toPixels(page, x0, y0);
    const scrollBefore = await page.evaluate(() => window.scrollY);
    const touch = await touchDriver(page);
    await touch('touchStart', c.x, c.y);
    // 10 px right and down, towards the tip (over a tenth of a metre at this size; the rope beyond
    // particle 8 is already stretched, so a pull away from the tip could not be met; 20 px folded the
    // rope between particle 8 and the tip now and then, where Gauss-Newton too stalls on the
    // near-zero-length spring's cliff: 1 run in 4 ended "converged" 8 mm off).
    for (let i = 1; i <= 10; i++) await touch('touchMove', c.x + i, c.y + i);
    await expectMetWhileHeld(page, 7, 120, x0, y0, 0.1);
    expect(await page.evaluate(() => window.scrollY)).toBe(scrollBefore);
    await touch('touchEnd', c.x + 20, c.y + 20);
    expect(errors).toEqual([]);
  });
});

test('the lasso with a middle particle keyed against the tip: the iteration limit says why on screen', async ({
  page,
}) => {
  test.setTimeout(120_000);
  // The lasso's tip at rest on (-2.5, -2.5) at step 200, and the middle particle (the 8th) at (-1, -3)
  // at step 50: Gauss-Newton crawls (φ 1.92 → 1.83 from iteration 400 to 1,000 in Node). A limit of
  // 60 iterations brings the same stop in a few seconds.
  const s = presetById('rope-lasso')!.scenario();
  s.keyframes.push({ step: 50, position: [-1, -3], velocity: null, weight: 1, body: 7 });
  s.optimizer = { ...s.optimizer, maxIterations: 60 };
  const errors = await openApp(page, `/?play=0${link({ version: 2, ...s }).slice(1)}`);
  await fullSpeed(page);
  await page.getByTestId('play').click();
  await expect(page.getByTestId('readout-stop')).toHaveAttribute('data-stop', 'iteration-limit', {
    timeout: 90_000,
  });
  // Said in plain words where the room looks, not only "Iteration limit": no convergence, the evidence
  // of the last stretch, the bodies that pull against each other, and the remedy.
  const banner = page.getByTestId('banner');
  await expect(banner).toBeVisible();
  await expect(banner).toContainText('Stopped at the limit of 60 iterations, not converged');
  await expect(banner).toContainText(/over the last 6 iterations/);
  await expect(banner).toContainText('2 different bodies (tip, particle 8)');
  await expect(banner).toContainText('Raise the iteration limit');
  await expect(page.getByTestId('readout-stop')).not.toHaveText(/Converged/);
  expect(errors).toEqual([]);
});

test('on a projector at 1024×768 the iteration limit’s banner says why in at most two lines', async ({
  page,
}) => {
  test.setTimeout(120_000);
  // The same run as above in presentation mode: the banner over the chart is 540 px wide, and its
  // earlier text (evidence, bodies and remedy) took 5 lines of it; the desk's text is its tooltip.
  await page.setViewportSize({ width: 1024, height: 768 });
  const s = presetById('rope-lasso')!.scenario();
  s.keyframes.push({ step: 50, position: [-1, -3], velocity: null, weight: 1, body: 7 });
  s.optimizer = { ...s.optimizer, maxIterations: 60 };
  const errors = await openApp(page, `/?present=1&play=0${link({ version: 2, ...s }).slice(1)}`);
  await fullSpeed(page);
  await page.getByTestId('play').click();
  await expect(page.getByTestId('readout-stop')).toHaveAttribute('data-stop', 'iteration-limit', {
    timeout: 90_000,
  });
  const banner = page.getByTestId('banner');
  await expect(banner).toHaveText(
    'Not converged in 60 iterations: tip and particle 8 pull against each other.',
  );
  await expect(banner).toHaveAttribute('title', /^Stopped at the limit of 60 iterations, not converged/);
  // Lines on screen: the distinct tops of the text's line boxes.
  const lines = await banner.evaluate((el) => {
    const range = document.createRange();
    range.selectNodeContents(el);
    return new Set([...range.getClientRects()].map((r) => Math.round(r.top))).size;
  });
  expect(lines).toBeGreaterThanOrEqual(1);
  expect(lines).toBeLessThanOrEqual(2);
  const px = await banner.evaluate((el) => parseFloat(getComputedStyle(el).fontSize));
  expect(px).toBeGreaterThanOrEqual(18);
  expect(errors).toEqual([]);
});
