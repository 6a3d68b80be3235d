// Browser tests of issue 4's methods in the app: the optimizer and gradient selectors, the live
// gradient check, the stability gauge on the step size, the drag field's validation, and a
// 100,000-step god-forces scenario that must keep iterating with a decimated arc. Numbers are read
// back from the DOM (data attributes, field texts) and from the graph div's data; no timing assertions.
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { lectureScenario, resolveGradientMethod } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import { chartDrawn, fullSpeed, iteration, openApp, pauseAndSettle, trace } from './helpers.ts';

/** The arc's drawn point at timestep `step` (the arc trace carries each point's step as customdata). */
async function arcPointAt(page: Page, step: number): Promise<[number, number] | null> {
  return page.evaluate((k) => {
    const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
      data: { name?: string; x: number[]; y: number[]; customdata?: number[] }[];
    };
    const arc = gd.data.find((t) => t.name === 'arc');
    if (!arc) return null;
    const j = arc.customdata ? arc.customdata.indexOf(k) : k;
    return j >= 0 && j < arc.x.length ? [arc.x[j]!, arc.y[j]!] : null;
  }, step);
}

/** Waits until the iteration count on screen exceeds `than`. */
async function iterationAbove(page: Page, than: number, timeout = 30_000): Promise<number> {
  await expect.poll(() => iteration(page), { timeout }).toBeGreaterThan(than);
  return iteration(page);
}

test('Gauss–Newton reaches the lecture’s target in one iteration', async ({ page }) => {
  const errors = await openApp(page);
  await pauseAndSettle(page);
  await page.getByTestId('field-optimizer').selectOption('gauss-newton');
  // A new optimizer restarts from the initial guess (paused): iteration 0 is the lecture's u = (1, 40).
  await expect(page.getByTestId('readout-iteration')).toHaveText('0');
  await expect(page.getByTestId('field-step-size')).toBeVisible();
  await expect(page.locator('label[for="field-step-size"]')).toContainText('unused');
  await page.getByTestId('step').click();
  await expect(page.getByTestId('readout-iteration')).toHaveText('1');
  await expect.poll(async () => (await arcPointAt(page, 9))?.[0] ?? NaN).toBeCloseTo(16, 6);
  const p = (await arcPointAt(page, 9))!;
  expect(Math.hypot(p[0] - 16, p[1] - 0)).toBeLessThan(1e-6);
  // One iteration from (1, 40): the controls are the exact solution, vx = 16/9.
  const controls = (await page.getByTestId('readout-controls').textContent()) ?? '';
  expect(Number(controls.replace(/[()]/g, '').split(',')[0])).toBeCloseTo(16 / 9, 6);
  expect(errors).toEqual([]);
});

test('the gradient selector shows the method used, its cost, and a check below 1e-6', async ({ page }) => {
  const errors = await openApp(page);
  const info = page.getByTestId('gradient-info');
  const check = page.getByTestId('gradient-check');
  // The lecture uses forward sensitivities; the check compares it with the adjoint and finite differences.
  await expect(info).toContainText('forward sensitivities');
  await expect(info).toHaveText(/\d+(\.\d+)? (ns|µs|ms) per value \+ gradient/);
  const relative = async (m: string): Promise<number> => Number(await check.getAttribute(`data-${m}`));

  await page.getByTestId('field-gradient').selectOption('adjoint');
  await expect(info).toHaveAttribute('data-method', 'adjoint');
  await expect(info).toContainText('Gradient by adjoint');
  await expect(check).toHaveAttribute('data-fd', /\d/);
  expect(await relative('fd')).toBeLessThan(1e-6);
  expect(await relative('forward')).toBeLessThan(1e-10);
  await expect(check).toContainText('finite differences');

  await page.getByTestId('field-gradient').selectOption('fd');
  await expect(info).toHaveAttribute('data-method', 'fd');
  await expect(check).toHaveAttribute('data-adjoint', /\d/);
  expect(await relative('adjoint')).toBeLessThan(1e-6);
  expect(await relative('forward')).toBeLessThan(1e-6);

  // auto picks by the core's rule (adjoint when the controls outnumber the objective terms) and says so.
  await page.getByTestId('field-gradient').selectOption('auto');
  const picked = resolveGradientMethod({ ...lectureScenario(), gradient: 'auto' });
  await expect(info).toHaveAttribute('data-method', picked);
  await expect(info).toContainText(`auto → ${picked === 'adjoint' ? 'adjoint' : 'forward sensitivities'}`);
  expect(await relative('fd')).toBeLessThan(1e-6);
  // The mean time of one value + gradient: measured (positive), and microseconds for two controls.
  const evaluationMs = Number(await info.getAttribute('data-evaluation-ms'));
  expect(evaluationMs).toBeGreaterThan(0);
  expect(evaluationMs).toBeLessThan(10);
  await expect(page.getByTestId('field-gradient')).toHaveValue('auto');
  expect(errors).toEqual([]);
});

test('the stability gauge shows the lecture’s limit 1/81 and marks a step of 0.02 as above it', async ({
  page,
}) => {
  const errors = await openApp(page);
  const gauge = page.getByTestId('stability-gauge');
  await expect(gauge).toHaveAttribute('data-limit', /\d/);
  const limit = Number(await gauge.getAttribute('data-limit'));
  expect(Math.abs(limit - 1 / 81)).toBeLessThan(1e-6);
  await expect(gauge).toContainText('step 0.01 · limit 0.012346 (1/81)');
  // 0.01 is below the limit but above half of it: the lecture's oscillation.
  await expect(gauge).toHaveAttribute('data-zone', 'oscillating');
  await expect(gauge).toContainText('oscillate');

  await page.getByTestId('field-step-size').fill('0.005');
  await expect(gauge).toHaveAttribute('data-zone', 'monotone');

  await page.getByTestId('field-step-size').fill('0.02');
  await expect(gauge).toHaveAttribute('data-zone', 'above');
  await expect(gauge).toHaveAttribute('data-step', '0.02');
  await expect(gauge).toContainText('step 0.02 · limit 0.012346 (1/81)');
  await expect(gauge).toContainText('diverge');
  // The run diverges and the gauge keeps the problem's limit (it does not depend on the step).
  await expect(page.getByTestId('readout-stop')).toHaveAttribute('data-stop', 'diverged', {
    timeout: 30_000,
  });
  await expect(gauge).toHaveAttribute('data-zone', 'above');
  expect(Math.abs(Number(await gauge.getAttribute('data-limit')) - 1 / 81)).toBeLessThan(1e-6);

  // For other optimizers the gauge says the limit is for fixed-step GD.
  await page.getByTestId('field-optimizer').selectOption('adam');
  await expect(gauge).toHaveAttribute('data-zone', 'not-applicable');
  await expect(gauge).toContainText('fixed-step GD');
  await expect(page.locator('label[for="field-step-size"]')).toHaveText('Learning rate');
  await page.getByTestId('field-optimizer').selectOption('momentum');
  await expect(page.getByTestId('field-momentum')).toBeVisible();
  await page.getByTestId('field-optimizer').selectOption('gd');
  await expect(page.getByTestId('field-momentum')).toBeHidden();
  expect(errors).toEqual([]);
});

test('a bad drag value shows its message and the app keeps iterating with the last good settings', async ({
  page,
}) => {
  const errors = await openApp(page);
  await fullSpeed(page);
  const drag = page.getByTestId('field-drag');
  const message = page.getByTestId('error-drag');
  await drag.fill('-0.5');
  await expect(message).toBeVisible();
  await expect(message).toContainText('0');
  await expect(drag).toHaveValue('-0.5');
  await expect(drag).toHaveAttribute('aria-invalid', 'true');
  await drag.fill('lots');
  await expect(message).toContainText('“lots” is not a number');
  // The last good scenario keeps running: at full speed from a fresh restart the count moves on.
  await page.getByTestId('reset').click();
  await page.getByTestId('field-wind-x').fill('3');
  await expect(page.getByTestId('error-wind-x')).toBeHidden();
  await iterationAbove(page, 0).catch(async (e: unknown) => {
    throw new Error(`${String(e)}; status: ${await page.getByTestId('readout-stop').textContent()}`);
  });
  const state = await page.evaluate(() => window.__stc.state());
  expect(state.scenario.params.drag).toBe(0);
  expect(state.scenario.params.wind).toEqual([3, 0]);
  // A good drag value clears the message and runs.
  await drag.fill('0.001');
  await expect(message).toBeHidden();
  await expect.poll(async () => page.evaluate(() => window.__stc.state().scenario.params.drag)).toBe(0.001);
  await iterationAbove(page, 0);
  const arc = await trace(page, 'arc');
  expect(arc.x.every((v) => v !== null && Number.isFinite(v))).toBe(true);
  expect(errors).toEqual([]);
});

test('a 100,000-step god-forces scenario keeps iterating with a decimated, finite arc', async ({ page }) => {
  test.setTimeout(120_000);
  const s: Scenario = {
    ...lectureScenario(),
    name: 'God forces, 100000 steps',
    steps: 100_000,
    dt: 1e-4,
    start: { position: [0, 0], velocity: [10, 40] },
    controls: 'both',
    effort: 0.001,
    keyframes: [
      { step: 50_000, position: [60, 40], velocity: null, weight: 1 },
      { step: 100_000, position: [100, 0], velocity: null, weight: 1 },
    ],
    optimizer: { method: 'gd-line-search', stepSize: 0.01, momentum: 0.9, maxIterations: 100_000 },
    gradient: 'auto',
  };
  const errors = await openApp(page, `/#scenario=${encodeURIComponent(JSON.stringify(s))}`);
  // 100,000 steps are slow on a loaded CI machine: every wait below allows 30 s.
  const slow = { timeout: 30_000 };
  await expect(page.getByTestId('field-steps')).toHaveValue('100000', slow);
  await expect(page.getByTestId('gradient-info')).toContainText('auto → adjoint', slow);
  await fullSpeed(page);
  const first = await iteration(page);
  const later = await iterationAbove(page, first + 5);
  expect(later).toBeGreaterThan(first);

  const arc = await trace(page, 'arc');
  expect(arc.x.length).toBeGreaterThan(100);
  expect(arc.x.length).toBeLessThanOrEqual(3000);
  expect(arc.y.length).toBe(arc.x.length);
  expect([...arc.x, ...arc.y].every((v) => v !== null && Number.isFinite(v))).toBe(true);
  // The keyframes' steps and the endpoints are drawn exactly.
  // The worker thins a trajectory this long (docs/architecture.md, "Long runs and memory"): the frame holds the
  // keyframes' steps and the endpoints among ~1,000-2,100 states.
  const state = await page.evaluate(() => {
    const stc = window.__stc.state();
    const at = (k: number): number[] | null => stc.arc[stc.arcSteps ? stc.arcSteps.indexOf(k) : k] ?? null;
    return { mid: at(50_000), end: at(100_000), n: stc.arc.length, steps: stc.arcSteps?.length ?? null };
  });
  expect(state.steps).toBe(state.n);
  expect(state.n).toBeGreaterThan(500);
  expect(state.n).toBeLessThan(2200);
  expect(state.mid).not.toBeNull();
  expect(state.end).not.toBeNull();
  const mid = await arcPointAt(page, 50_000);
  expect(mid).not.toBeNull();
  expect(Number.isFinite(mid![0]) && Number.isFinite(mid![1])).toBe(true);
  expect(await arcPointAt(page, 100_000)).not.toBeNull();
  expect(await arcPointAt(page, 0)).toEqual([0, 0]);
  // Every trace of the main chart is bounded too (ghosts, forces, ...).
  const total = await page.evaluate(() => {
    const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
      data: { x?: unknown[] }[];
    };
    return gd.data.reduce((n, t) => n + (t.x?.length ?? 0), 0);
  });
  expect(total).toBeLessThan(20_000);

  // The table pages over steps and the 200,002 controls and asks only for its window.
  await page.getByTestId('sensitivity-table').scrollIntoViewIfNeeded();
  await expect(page.getByTestId('pager-controls')).toContainText('of 200002', slow);
  await page.getByTestId('table-step0').fill('99990');
  await page.getByTestId('table-step0').press('Enter');
  await expect(page.locator('#sensitivity-table thead th[data-step="100000"]')).toBeVisible(slow);
  await page.getByRole('button', { name: /force at step/ }).click();
  await expect(page.getByTestId('pager-controls')).toContainText('a99980x', slow);
  await expect
    .poll(
      async () => page.locator('#sensitivity-table tbody tr').nth(4).locator('td').first().textContent(),
      slow,
    )
    .toMatch(/^-?\d/);
  expect(await iterationAbove(page, later)).toBeGreaterThan(later);
  expect(errors).toEqual([]);
});

test('a simulation that overflows shows "overflow", explains why, and plots nothing non-finite', async ({
  page,
}) => {
  const s: Scenario = {
    ...lectureScenario(),
    steps: 200,
    params: { gravity: 9.8, drag: 100, wind: [1e9, -1e9] },
  };
  const errors = await openApp(page, `/#scenario=${encodeURIComponent(JSON.stringify(s))}`);
  await expect(page.getByTestId('banner')).toContainText('The simulation itself is unstable', {
    timeout: 15_000,
  });
  await expect(page.getByTestId('banner')).toContainText('Lower the timestep dt or the drag c');
  await expect(page.getByTestId('readout-objective')).toHaveText('overflow');
  await chartDrawn(page); // the chart library comes after the page
  const numbers = await page.evaluate(() => {
    const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
      data: { x?: (number | null)[]; y?: (number | null)[] }[];
    };
    return gd.data.flatMap((t) => [...(t.x ?? []), ...(t.y ?? [])]).filter((v): v is number => v !== null);
  });
  expect(numbers.every((v) => Number.isFinite(v) && Math.abs(v) < 1e300)).toBe(true);
  expect(errors).toEqual([]);
});
