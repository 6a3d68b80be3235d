// Browser tests of controls and objectives in the app (issue 4): pressing on the arc adds a keyframe
// and drags it with the arc re-converging while the mouse is down, pinned keyframes hold, keyframes
// are removed (never the last), a compromise is said plainly with each keyframe's residual, per-step
// forces are drawn as arrows, bad keyframe values keep the last good settings running, and new
// keyframes, pins and velocity targets survive a link. Numbers are read back from the graph div's data.
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { lectureScenario, presetById } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import {
  expectBadValueKept,
  fullSpeed,
  iteration,
  openApp,
  targetCenter,
  touchDriver,
  findTrace,
  trace,
} from './helpers.ts';

interface AppState {
  targets: { step: number; x: number; y: number; pinned: boolean }[];
  residuals: number[];
  stop: string | null;
  scenario: Scenario;
  controls: number[];
  runId: number;
  iteration: number | null;
}

const state = (page: Page): Promise<AppState> => page.evaluate(() => window.__stc.state());

const linkOf = (s: Scenario): string => `/#scenario=${encodeURIComponent(JSON.stringify(s))}`;

/** The lecture with god forces as well as v0, no effort, Gauss-Newton: any keyframes can be met. */
function freeScenario(): Scenario {
  const s = lectureScenario();
  s.name = 'Free arc';
  s.controls = 'both';
  s.effort = 0;
  s.gradient = 'auto';
  s.optimizer = { ...s.optimizer, method: 'gauss-newton' };
  return s;
}

/** The drawn arc's point at `step` (found by the trace's customdata, so decimation cannot shift it). */
async function arcPointAt(page: Page, step: number): Promise<{ x: number; y: number } | null> {
  return page.evaluate((k) => {
    const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
      data?: { name?: string; x: number[]; y: number[]; customdata?: number[] }[];
    };
    const arc = gd.data?.find((t) => t.name === 'arc');
    const i = arc?.customdata?.indexOf(k) ?? -1;
    return arc && i >= 0 ? { x: arc.x[i]!, y: arc.y[i]! } : null;
  }, step);
}

/** Page pixel of a data point of the main chart (from the drawn axes' range and plot area). */
async function pixelOf(page: Page, x: number, y: number): Promise<{ x: number; y: number }> {
  return page.evaluate(
    ([dx, dy]) => {
      const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
        _fullLayout: { xaxis: { range: number[]; _offset: number; _length: number }; yaxis: typeof xa };
      };
      const xa = gd._fullLayout.xaxis;
      const ya = gd._fullLayout.yaxis;
      const r = gd.getBoundingClientRect();
      return {
        x: r.left + xa._offset + ((dx! - xa.range[0]!) / (xa.range[1]! - xa.range[0]!)) * xa._length,
        y: r.top + ya._offset + ((ya.range[1]! - dy!) / (ya.range[1]! - ya.range[0]!)) * ya._length,
      };
    },
    [x, y],
  );
}

/** Waits until the drawn arc's point at keyframe i's step is within `tol` m of its drawn target. */
async function waitKeyframeMet(page: Page, i: number, tol = 1e-3): Promise<void> {
  await page.waitForFunction(
    ([k, t]) => {
      const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
        data?: { name?: string; x: number[]; y: number[]; customdata?: number[] }[];
      };
      const stc = window.__stc;
      const step = stc.state().targets[k!]?.step;
      const arc = gd.data?.find((d) => d.name === 'arc');
      const target = gd.data?.find((d) => d.name === 'target');
      const j = step === undefined ? -1 : (arc?.customdata?.indexOf(step) ?? -1);
      if (!arc || !target || j < 0 || target.x.length <= k!) return false;
      return Math.hypot(arc.x[j]! - target.x[k!]!, arc.y[j]! - target.y[k!]!) <= t!;
    },
    [i, tol],
    { timeout: 15_000, polling: 'raf' },
  );
}

test('pressing on a mid-arc point and dragging adds a keyframe there; the arc meets it while the mouse is down', async ({
  page,
}) => {
  const errors = await openApp(page, linkOf(freeScenario()));
  await waitKeyframeMet(page, 0);
  const p5 = await arcPointAt(page, 5);
  expect(p5).not.toBeNull();
  const c = await pixelOf(page, p5!.x, p5!.y);
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  for (let i = 1; i <= 12; i++) await page.mouse.move(c.x + 5 * i, c.y + 3 * i);
  // Still pressed: a second keyframe at step 5, and the arc's point at step 5 on its target.
  await expect.poll(async () => (await state(page)).targets.length).toBe(2);
  const during = await state(page);
  expect(during.targets[1]!.step).toBe(5);
  expect(during.targets[1]!.x).toBeGreaterThan(p5!.x);
  await waitKeyframeMet(page, 1);
  const target = await trace(page, 'target');
  const arc5 = (await arcPointAt(page, 5))!;
  expect(Math.hypot(arc5.x - target.x[1]!, arc5.y - target.y[1]!)).toBeLessThanOrEqual(1e-3);
  expect([target.x[1], target.y[1]]).toEqual([during.targets[1]!.x, during.targets[1]!.y]);
  // The first keyframe is still met too (the forces give the freedom to meet both).
  await waitKeyframeMet(page, 0);
  await page.mouse.up();
  // The panel lists the new keyframe with its step and target.
  await expect(page.getByTestId('kf-1-step')).toHaveValue('5');
  await expect(page.getByTestId('kf-1-x')).toHaveValue(String(during.targets[1]!.x));
  expect(errors).toEqual([]);
});

test('a pinned keyframe holds while another is dragged, looks different, and cannot be dragged itself', async ({
  page,
}) => {
  const errors = await openApp(page, linkOf(presetById('god-forces')!.scenario()));
  await page.getByTestId('kf-0-pin').click();
  await expect(page.getByTestId('kf-0-pin')).toHaveAttribute('aria-pressed', 'true');
  const before = await trace(page, 'target');
  const pinnedAt = [before.x[0], before.y[0]];
  expect((await state(page)).targets[0]!.pinned).toBe(true);
  // Drawn differently: a square, dark, labelled as pinned.
  const symbols = await page.evaluate(() => {
    const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
      data: { name?: string; marker?: { symbol?: string[] }; text?: string[] }[];
    };
    const t = gd.data.find((d) => d.name === 'target')!;
    return { symbols: t.marker?.symbol ?? [], text: t.text ?? [] };
  });
  expect(symbols.symbols[0]).toBe('square-x-open');
  expect(symbols.symbols[1]).toBe('circle-x-open');
  expect(symbols.text[0]).toContain('pinned');

  // Drag keyframe 1 (the pin button is below the chart: scroll the chart back into view first). The
  // pin re-runs the optimizer and the view refits while it converges: press where the target stays.
  await page.evaluate(() => window.scrollTo(0, 0));
  const c = await targetCenter(page, 'target-handle-1');
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(c.x + 4 * i, c.y - 3 * i);
  await expect.poll(async () => (await findTrace(page, 'target'))?.x[1]).toBeGreaterThan(before.x[1]!);
  const during = await trace(page, 'target');
  expect([during.x[0], during.y[0]]).toEqual(pinnedAt);
  await page.mouse.up();

  // Dragging the pinned target itself does nothing.
  const c0 = await targetCenter(page);
  await page.mouse.move(c0.x, c0.y);
  await page.mouse.down();
  for (let i = 1; i <= 6; i++) await page.mouse.move(c0.x + 6 * i, c0.y + 6 * i);
  await page.mouse.up();
  const after = await trace(page, 'target');
  expect([after.x[0], after.y[0]]).toEqual(pinnedAt);

  // P on the focused target unpins it; the arrow keys then move it again.
  await page.getByTestId('target-handle').focus();
  await page.keyboard.press('p');
  await expect(page.getByTestId('kf-0-pin')).toHaveAttribute('aria-pressed', 'false');
  // P did not pause (the button itself may read Play once the run has converged).
  expect(await page.evaluate(() => window.__stc.state().playing)).toBe(true);
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await findTrace(page, 'target'))?.x[0]).toBeGreaterThan(pinnedAt[0]!);
  expect(errors).toEqual([]);
});

test('keyframes are removed with their button or Delete, but never the last one', async ({ page }) => {
  const errors = await openApp(page, linkOf(presetById('god-forces')!.scenario()));
  await expect(page.getByTestId('keyframe-list').locator('.kf-row')).toHaveCount(3);
  await page.getByTestId('kf-1-remove').click();
  await expect.poll(async () => (await state(page)).targets.map((t) => t.step)).toEqual([20, 60]);
  await expect(page.getByTestId('keyframe-list').locator('.kf-row')).toHaveCount(2);
  expect((await trace(page, 'target')).x).toEqual([8, 30]);
  // Delete on the focused target removes that keyframe; the keyboard stays on a target.
  await page.getByTestId('target-handle-1').focus();
  await page.keyboard.press('Delete');
  await expect.poll(async () => (await state(page)).targets.map((t) => t.step)).toEqual([20]);
  await expect(page.getByTestId('target-handle')).toBeFocused();
  // The last one stays.
  await expect(page.getByTestId('kf-0-remove')).toBeDisabled();
  await page.keyboard.press('Delete');
  // The key is handled synchronously; one drawn frame later the chart shows the outcome too.
  await page.evaluate(
    () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
  );
  expect((await state(page)).targets).toHaveLength(1);
  expect((await trace(page, 'target')).x).toEqual([8]);
  // And the arc goes on converging to the one that is left.
  await fullSpeed(page);
  await waitKeyframeMet(page, 0, 0.05);
  expect(errors).toEqual([]);
});

test('two keyframes that disagree: the app says the optimum is a compromise and shows both residuals', async ({
  page,
}) => {
  const errors = await openApp(page);
  await page.getByTestId('preset').selectOption('compromise');
  await fullSpeed(page);
  const notice = page.getByTestId('compromise');
  await expect(notice).toBeVisible({ timeout: 20_000 });
  await expect(notice).toContainText('compromise');
  await expect(notice).toContainText('cannot all be met');
  // Each keyframe misses by half the distance between the targets: |(20, 10) − (16, 0)| / 2 = sqrt(29).
  for (const i of [0, 1]) {
    const v = Number(await page.getByTestId(`compromise-residual-${i}`).getAttribute('data-value'));
    expect(v).toBeCloseTo(Math.sqrt(29), 3);
    await expect(page.getByTestId(`compromise-residual-${i}`)).toContainText('5.385 m');
    await expect(page.getByTestId(`kf-${i}-residual`)).toHaveText('miss 5.385 m');
  }
  const s = await state(page);
  expect(s.stop).toBe('converged');
  expect(s.residuals.map((r) => Number(r.toFixed(3)))).toEqual([5.385, 5.385]);
  // The chart agrees: the arc's step-9 point is half-way between the two targets.
  // (Polled: between the chart library's calls the arc is moved in place, so its data may lag a frame.)
  await expect
    .poll(async () => {
      const arc9 = await arcPointAt(page, 9);
      return arc9 ? Math.hypot(arc9.x - 18, arc9.y - 5) : NaN;
    })
    .toBeLessThan(1e-3);
  // It stopped: the status says so (the worker iterates no further); the transport stays playing.
  await expect(page.getByTestId('readout-stop')).toContainText('Stopped: converged');
  await expect(page.getByTestId('play')).toContainText('Pause');
  expect(await iteration(page)).toBe(s.iteration);
  // Moving one target onto the other ends the compromise.
  await page.getByTestId('kf-1-x').fill('16');
  await page.getByTestId('kf-1-y').fill('0');
  await expect(notice).toBeHidden();
  expect(errors).toEqual([]);
});

test('per-step forces are drawn as finite arrows along the arc, at most 40 however many steps', async ({
  page,
}) => {
  const errors = await openApp(page);
  // Initial velocity only: no arrows, and the effort weight is marked as having no effect.
  expect((await trace(page, 'forces')).x).toEqual([]);
  await expect(page.getByTestId('field-effort')).toBeDisabled();
  await expect(page.getByTestId('effort-note')).toBeVisible();

  await fullSpeed(page);
  // A step below this problem's stability limit (about 2/570 with nine forces): a diverging run would
  // keep its best iterate, the zero forces of the initial guess, and show no arrows.
  await page.getByTestId('field-step-size').fill('0.001');
  await page.getByTestId('field-controls').selectOption('forces');
  await expect(page.getByTestId('field-effort')).toBeEnabled();
  await expect(page.getByTestId('effort-note')).toBeHidden();
  await expect.poll(async () => (await state(page)).scenario.controls).toBe('forces');
  await expect.poll(async () => (await findTrace(page, 'forces'))?.x.length).toBeGreaterThan(0);
  const f = await trace(page, 'forces');
  const numbers = [...f.x, ...f.y].filter((v) => v !== null);
  expect(numbers.length).toBeGreaterThan(0);
  expect(numbers.every(Number.isFinite)).toBe(true);
  // Each arrow: shaft (2 points), gap, head (3 points), gap; from the arc's point at its step.
  expect(f.x.length % 7).toBe(0);
  const arrows = f.x.length / 7;
  expect(arrows).toBeGreaterThan(0);
  expect(arrows).toBeLessThanOrEqual(9);
  const s = await state(page);
  expect(s.controls.length).toBe(18);
  const arc0 = (await arcPointAt(page, 0))!;
  expect(f.x[0]).toBeCloseTo(arc0.x, 9);

  // The god-forces preset at N = 1000 steps: thinned to at most 40 arrows.
  await page.getByTestId('preset').selectOption('god-forces');
  await page.getByTestId('field-steps').fill('1000');
  await expect.poll(async () => (await state(page)).scenario.steps).toBe(1000);
  await expect
    .poll(async () => {
      const st = await state(page);
      return st.controls.length;
    })
    .toBe(2002);
  await expect.poll(async () => (await findTrace(page, 'forces'))?.x.length).toBeGreaterThan(0);
  const big = await trace(page, 'forces');
  expect(big.x.length / 7).toBeLessThanOrEqual(40);
  expect([...big.x, ...big.y].filter((v) => v !== null).every(Number.isFinite)).toBe(true);
  expect(errors).toEqual([]);
});

const BAD_KEYFRAME_VALUES: { field: string; text: string; message: RegExp }[] = [
  { field: 'kf-0-step', text: '12', message: /whole timestep from 0 to N = 9/ },
  { field: 'kf-0-x', text: 'abc', message: /not a number; enter a number from −1e\+9 to 1e\+9/ },
  { field: 'kf-0-y', text: '', message: /Enter a value/ },
  { field: 'kf-0-weight', text: '0', message: /greater than 0/ },
  { field: 'effort', text: '-1', message: /at least 0/ },
];

test('a bad keyframe value shows its message at the field, keeps the text, and the app keeps iterating', async ({
  page,
}) => {
  const errors = await openApp(page);
  for (const { field, text, message } of BAD_KEYFRAME_VALUES) {
    if (field === 'effort') {
      // Per-step forces lower the stability limit of fixed-step GD below the lecture's 0.01 (about
      // 0.0035 here): at 0.01 the run diverges and stops within a few iterations, and a stopped run
      // cannot show that it keeps iterating. A step of 0.001 is inside the limit.
      await page.getByTestId('field-controls').selectOption('both');
      await page.getByTestId('field-step-size').fill('0.001');
      await expect.poll(async () => (await state(page)).scenario.optimizer.stepSize).toBe(0.001);
    }
    // Still iterating with the last good settings: the target is still (16, 0) at step 9.
    await expectBadValueKept(
      page,
      page.getByTestId(field === 'effort' ? 'field-effort' : field),
      page.getByTestId(`error-${field}`),
      text,
      message,
      async () => expect((await state(page)).targets[0]!.step).toBe(9),
    );
  }
  // A velocity target: the toggle shows vx, vy; a bad vx is named, a good one runs.
  await page.getByTestId('kf-0-velocity').check();
  await expect(page.getByTestId('kf-0-vx')).toBeVisible();
  await page.getByTestId('kf-0-vx').fill('x');
  await expect(page.getByTestId('error-kf-0-vx')).toContainText('not a number');
  await page.getByTestId('kf-0-vx').fill('3');
  await expect(page.getByTestId('error-kf-0-vx')).toBeHidden();
  await expect.poll(async () => (await state(page)).scenario.keyframes[0]!.velocity).toEqual([3, 0]);
  expect(errors).toEqual([]);
});

test('new keyframes, pins and velocity targets round-trip through the link', async ({ page }) => {
  await openApp(page);
  await page.getByTestId('kf-add').click();
  await expect.poll(async () => (await state(page)).targets.length).toBe(2);
  await page.getByTestId('kf-1-pin').click();
  await page.getByTestId('kf-0-velocity').check();
  await page.getByTestId('kf-0-vx').fill('1.5');
  await page.getByTestId('kf-0-vy').fill('-2');
  await page.getByTestId('kf-0-weight').fill('3');
  const expected = (await state(page)).scenario;
  expect(expected.keyframes[0]).toEqual({ step: 9, position: [16, 0], velocity: [1.5, -2], weight: 3 });
  expect(expected.keyframes[1]!.pinned).toBe(true);
  expect(expected.keyframes[1]!.step).toBe(5);
  await expect
    .poll(() => page.evaluate(() => decodeURIComponent(location.hash)))
    .toContain('"velocity":[1.5,-2],"weight":3');
  await expect.poll(() => page.evaluate(() => decodeURIComponent(location.hash))).toContain('"pinned":true');
  const page2 = await page.context().newPage();
  const errors2 = await openApp(page2, page.url());
  expect((await state(page2)).scenario).toEqual(expected);
  await expect(page2.getByTestId('kf-1-pin')).toHaveAttribute('aria-pressed', 'true');
  await expect(page2.getByTestId('kf-0-velocity')).toBeChecked();
  await expect(page2.getByTestId('kf-0-vx')).toHaveValue('1.5');
  await expect(page2.getByTestId('kf-0-weight')).toHaveValue('3');
  await expect(page2.getByTestId('kf-1-step')).toHaveValue('5');
  expect(errors2).toEqual([]);
});

test.describe('on a touch screen', () => {
  test.use({ hasTouch: true, isMobile: true, viewport: { width: 390, height: 844 } });

  test('a finger pressed on the arc adds a keyframe and drags it; the page does not scroll', async ({
    page,
  }) => {
    const errors = await openApp(page, linkOf(freeScenario()));
    await waitKeyframeMet(page, 0);
    const p4 = (await arcPointAt(page, 4))!;
    const c = await pixelOf(page, p4.x, p4.y);
    const scrollBefore = await page.evaluate(() => window.scrollY);
    const touch = await touchDriver(page);
    await touch('touchStart', c.x, c.y);
    for (let i = 1; i <= 10; i++) await touch('touchMove', c.x - 2 * i, c.y - 4 * i);
    await expect.poll(async () => (await state(page)).targets.length).toBe(2);
    expect((await state(page)).targets[1]!.step).toBe(4);
    await waitKeyframeMet(page, 1);
    expect(await page.evaluate(() => window.scrollY)).toBe(scrollBefore);
    await touch('touchEnd', c.x - 20, c.y - 40);
    expect(errors).toEqual([]);
  });
});

test.describe('the settings and the keyframe panel check each other', () => {
  test('steps 5 against a keyframe at step 9: moving the keyframe to step 3 applies the 5 and clears the message', async ({
    page,
  }) => {
    await openApp(page);
    await page.getByTestId('field-steps').fill('5');
    await expect(page.getByTestId('error-target-step')).toContainText('from 0 to N = 5, got 9');
    await page.getByTestId('kf-0-step').fill('3');
    // The typed 5 is applied now that it is valid: the arc has 6 states.
    await expect.poll(async () => (await findTrace(page, 'arc'))?.x.length, { timeout: 15_000 }).toBe(6);
    await expect(page.getByTestId('error-target-step')).toBeHidden();
    await expect(page.getByTestId('field-steps')).toHaveValue('5');
    await expect(page.getByTestId('field-target-step')).toHaveValue('3');
  });

  test('adding or removing a keyframe keeps what is typed in the other rows', async ({ page }) => {
    await openApp(page);
    await page.getByTestId('kf-0-weight').fill('abc');
    await expect(page.getByTestId('error-kf-0-weight')).toContainText('not a number');
    await page.getByTestId('kf-add').click();
    await expect(page.getByTestId('kf-1-step')).toBeVisible();
    await expect(page.getByTestId('kf-0-weight')).toHaveValue('abc');
    await expect(page.getByTestId('error-kf-0-weight')).toContainText('not a number');
    // Remove the new one (row 1): row 0 keeps its text and message.
    await page.getByTestId('kf-1-remove').click();
    await expect(page.getByTestId('kf-1-step')).toHaveCount(0);
    await expect(page.getByTestId('kf-0-weight')).toHaveValue('abc');
    await expect(page.getByTestId('error-kf-0-weight')).toContainText('not a number');
  });
});
