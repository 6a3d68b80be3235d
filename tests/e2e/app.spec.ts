// Browser tests of the app (issue 3) in Debian's Chromium against the built page: the lecture's numbers
// on screen, dragging and nudging the target with the arc re-converging, the transport buttons, field
// validation, divergence, the CSV export and the URL state. No timing assertions: waits poll for states.
import { expect, test } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { Problem, formatTableCsv, lectureScenario, tableBlock } from '../../src/core/index.ts';
import {
  chartNumbers,
  expectBadValueKept,
  fullSpeed,
  iteration,
  openApp,
  pauseAndSettle,
  targetAndArc,
  targetCenter,
  trace,
  traces,
  waitOnTarget,
  touchDriver,
  dragEnded,
  workerPlaying,
} from './helpers.ts';

test('loads without console errors and shows the lecture’s first iterations', async ({ page }) => {
  // Opened paused: on a loaded machine the lazily loaded charts can arrive after the teaching pace has
  // already shown iteration 1 (half a second on screen), so the test steps to it instead of racing it.
  const errors = await openApp(page, '/?play=0');
  await expect(page.getByTestId('readout-iteration')).toHaveText('0');
  await expect(page.getByTestId('readout-controls')).toHaveText('(1, 40)');
  await page.getByTestId('step').click();
  await expect(page.getByTestId('readout-iteration')).toHaveText('1');
  await expect(page.getByTestId('readout-objective')).toHaveText('38.762896');
  await expect(page.getByTestId('readout-controls')).toHaveText('(2.26, 38.704)');
  // Play runs on from there.
  await page.getByTestId('play').click();
  await expect.poll(() => iteration(page)).toBeGreaterThan(1);
  // The arc, the start and the target are drawn; the target is labelled with its step.
  const arc = await trace(page, 'arc');
  expect(arc.x).toHaveLength(10);
  expect((await trace(page, 'start')).x).toEqual([0]);
  const target = await trace(page, 'target');
  expect([target.x[0], target.y[0]]).toEqual([16, 0]);
  expect(errors).toEqual([]);
});

test('dragging the target re-converges the arc while the mouse is down, and it stays after release', async ({
  page,
}) => {
  const errors = await openApp(page);
  const c = await targetCenter(page);
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  // A drag in many small moves, as a hand would do it: 90 px right and 70 px up.
  for (let i = 1; i <= 15; i++) await page.mouse.move(c.x + 6 * i, c.y - (14 / 3) * i);
  await waitOnTarget(page);
  const during = await targetAndArc(page);
  expect(during.target[0]).toBeGreaterThan(18);
  expect(during.target[1]).toBeGreaterThan(5);
  expect(Math.hypot(during.arc[0] - during.target[0], during.arc[1] - during.target[1])).toBeLessThanOrEqual(
    1e-3,
  );
  // The fields follow the target.
  await expect(page.getByTestId('field-target-x')).toHaveValue(String(during.target[0]));
  await page.mouse.up();
  await dragEnded(page);
  await waitOnTarget(page);
  const after = await targetAndArc(page);
  expect(after.target).toEqual(during.target);
  expect(Math.hypot(after.arc[0] - after.target[0], after.arc[1] - after.target[1])).toBeLessThanOrEqual(
    1e-3,
  );
  expect(errors).toEqual([]);
});

test('arrow keys nudge the focused target and the arc follows', async ({ page }) => {
  await openApp(page);
  await fullSpeed(page);
  await page.getByTestId('target-handle').focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Shift+ArrowUp');
  // The chart shows the move from the next animation frame on.
  await expect
    .poll(async () => {
      const t = (await targetAndArc(page)).target;
      return t[0] > 16 && t[1] > 0;
    })
    .toBe(true);
  const moved = await targetAndArc(page);
  expect(moved.target[0]).toBeGreaterThan(16);
  expect(moved.target[1]).toBeGreaterThan(0);
  // Shift moves ten times further than a plain press.
  expect(moved.target[1]).toBeCloseTo(5 * (moved.target[0] - 16), 9);
  await waitOnTarget(page);
  // The T shortcut focuses the target from anywhere on the page.
  await page.locator('h1').click();
  await page.keyboard.press('t');
  await expect(page.getByTestId('target-handle')).toBeFocused();
  await page.keyboard.press('ArrowLeft');
  await expect.poll(async () => (await targetAndArc(page)).target[0]).toBeLessThan(moved.target[0]);
  await waitOnTarget(page);
});

test('pause stops the iteration count; step advances exactly one iteration', async ({ page }) => {
  await openApp(page);
  // Settled: the worker's own frame says it stopped iterating, so nothing can follow until asked.
  const paused = await pauseAndSettle(page);
  await expect(page.getByTestId('readout-stop')).toHaveText('Paused');

  // Each step then gives exactly one iteration: had the worker gone on, the count would pass it.
  await page.getByTestId('step').click();
  await expect(page.getByTestId('readout-iteration')).toHaveText(String(paused + 1));
  await expect.poll(() => workerPlaying(page)).toBe(false);

  await page.locator('h1').click();
  await page.keyboard.press('s');
  await expect(page.getByTestId('readout-iteration')).toHaveText(String(paused + 2));
  await expect.poll(() => workerPlaying(page)).toBe(false);
  expect(await iteration(page)).toBe(paused + 2);

  // Play resumes.
  await page.getByTestId('play').click();
  await expect.poll(() => iteration(page)).toBeGreaterThan(paused + 2);
});

test('reset returns to the initial guess', async ({ page }) => {
  await openApp(page);
  await expect.poll(() => iteration(page)).toBeGreaterThanOrEqual(3);
  await pauseAndSettle(page);
  await page.getByTestId('reset').click();
  await expect(page.getByTestId('readout-iteration')).toHaveText('0');
  await expect(page.getByTestId('readout-controls')).toHaveText('(1, 40)');
  await expect(page.getByTestId('readout-objective')).toHaveText('100.84');
  const arc = await trace(page, 'arc');
  expect(arc.x[9]).toBeCloseTo(9, 12);
  expect(arc.y[9]).toBeCloseTo(7.2, 12);
  // R resets too, also while playing.
  await page.getByTestId('play').click();
  await expect.poll(() => iteration(page)).toBeGreaterThanOrEqual(2);
  await page.locator('h1').click();
  await page.keyboard.press('r');
  await expect.poll(() => iteration(page)).toBeLessThanOrEqual(1);
});

const BAD_VALUES: { field: string; text: string; message: RegExp }[] = [
  { field: 'steps', text: '0', message: /at least 1 and at most 100000/ },
  { field: 'target-step', text: '12', message: /whole timestep from 0 to N = 9/ },
  { field: 'dt', text: '-1', message: /greater than 0/ },
  { field: 'gravity', text: 'strong', message: /not a number; enter a number from −1000 to 1000/ },
  { field: 'step-size', text: '0', message: /greater than 0/ },
  { field: 'vx', text: '', message: /Enter a value/ },
  { field: 'vy', text: '1,5', message: /not a number/ },
  { field: 'target-x', text: '1e12', message: /at most 1000000000/ },
  { field: 'target-y', text: 'abc', message: /not a number/ },
];

test('a bad value in each field shows what is allowed, keeps the text, and the app keeps iterating', async ({
  page,
}) => {
  // Each field waits for the run to move on at the teaching pace: a bound per field, not one for all.
  test.setTimeout(30_000 + 10_000 * BAD_VALUES.length);
  const errors = await openApp(page);
  for (const { field, text, message } of BAD_VALUES) {
    await page.getByTestId('reset').click();
    // Still iterating with the last good settings: the lecture's arc (10 states) heads for (16, 0).
    await expectBadValueKept(
      page,
      page.getByTestId(`field-${field}`),
      page.getByTestId(`error-${field}`),
      text,
      message,
      async () => expect((await trace(page, 'arc')).x).toHaveLength(10),
    );
  }
  expect(errors).toEqual([]);
});

test('step size 0.02 diverges plainly: the message names the iteration, the chart holds only finite numbers', async ({
  page,
}) => {
  const errors = await openApp(page);
  await fullSpeed(page);
  await page.getByTestId('field-step-size').fill('0.02');
  await expect(page.getByTestId('readout-stop')).toContainText(/diverged at iteration \d+/, {
    timeout: 20_000,
  });
  await expect(page.getByTestId('banner')).toBeVisible();
  await expect(page.getByTestId('banner')).toContainText(/diverged at iteration \d+/);
  await expect(page.getByTestId('banner')).toContainText('stability limit');
  const main = await chartNumbers(page, 'main-chart');
  expect(main.values.length).toBeGreaterThan(20);
  expect(main.values.every(Number.isFinite)).toBe(true);
  const conv = await chartNumbers(page, 'convergence-chart');
  expect(conv.nulls).toBe(0);
  expect(conv.values.every(Number.isFinite)).toBe(true);
  // The last finite arc stays on screen.
  const arc = await trace(page, 'arc');
  expect(arc.x).toHaveLength(10);
  // Lowering the step size again recovers.
  await page.getByTestId('field-step-size').fill('0.01');
  await expect(page.getByTestId('banner')).toBeHidden();
  expect(errors).toEqual([]);
});

test('hovering a table column highlights that timestep on the arc', async ({ page }) => {
  await openApp(page);
  await pauseAndSettle(page);
  const table = page.getByTestId('sensitivity-table');
  await table.scrollIntoViewIfNeeded();
  await expect(table.locator('tbody tr').first().locator('td').first()).toHaveText('0');
  await table.locator('thead th[data-step="5"]').hover();
  const arc = await trace(page, 'arc');
  await expect
    .poll(async () => (await traces(page)).find((t) => t.name === 'highlight')?.x ?? null)
    .toEqual([arc.x[5]]);
  expect((await trace(page, 'highlight')).y).toEqual([arc.y[5]]);
  // Leaving the table removes the highlight.
  await page.locator('h1').hover();
  await expect.poll(async () => (await traces(page)).some((t) => t.name === 'highlight')).toBe(false);
  // The table's rows are the lecture's: states, then each d(state)/d(control).
  const labels = await table.locator('tbody th').allTextContents();
  expect(labels).toEqual([
    'xpos',
    'ypos',
    'xvel',
    'yvel',
    'dxpos/dc1',
    'dypos/dc1',
    'dxvel/dc1',
    'dyvel/dc1',
    'dxpos/dc2',
    'dypos/dc2',
    'dxvel/dc2',
    'dyvel/dc2',
  ]);
  await expect(table.getByTestId('gradient-c1')).not.toHaveText('');
});

test('Export CSV gives the CLI’s table format for the current iterate', async ({ page }) => {
  await openApp(page);
  await pauseAndSettle(page);
  await page.getByTestId('sensitivity-table').scrollIntoViewIfNeeded();
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.getByTestId('export-csv').click(),
  ]);
  const csv = readFileSync(await download.path(), 'utf8');
  const state = await page.evaluate(() => {
    const s = window.__stc.state();
    return { controls: s.controls, iteration: s.iteration, scenario: s.scenario };
  });
  expect(state.scenario).toEqual(lectureScenario());
  const expected = formatTableCsv([
    tableBlock(new Problem(state.scenario), Float64Array.from(state.controls), state.iteration!),
  ]);
  expect(csv).toBe(expected);
  expect(csv.split('\n')[0]).toBe('iteration,row,0,1,2,3,4,5,6,7,8,9,gradient,objective');
});

test('the scenario lives in the URL: a link reproduces a dragged target; presets load', async ({ page }) => {
  await openApp(page);
  await page.getByTestId('field-target-x').fill('20');
  await page.getByTestId('field-gravity').fill('5');
  await expect.poll(() => page.evaluate(() => decodeURIComponent(location.hash))).toContain('"gravity":5,');
  const url = page.url();
  const page2 = await page.context().newPage();
  await openApp(page2, url);
  await expect(page2.getByTestId('field-target-x')).toHaveValue('20');
  await expect(page2.getByTestId('field-gravity')).toHaveValue('5');
  const target = await trace(page2, 'target');
  expect([target.x[0], target.y[0]]).toEqual([20, 0]);

  await page2.getByTestId('preset').selectOption('unstable');
  await expect(page2.getByTestId('field-step-size')).toHaveValue('0.02');
  await page2.getByTestId('preset').selectOption('lecture');
  await expect(page2.getByTestId('field-step-size')).toHaveValue('0.01');
  await expect(page2.getByTestId('field-target-x')).toHaveValue('16');
});

test.describe('on a touch screen', () => {
  test.use({ hasTouch: true, isMobile: true, viewport: { width: 390, height: 844 } });

  test('a finger drags the target and the arc follows while the finger is down', async ({ page }) => {
    const errors = await openApp(page);
    const c = await targetCenter(page);
    const touch = await touchDriver(page);
    await touch('touchStart', c.x, c.y);
    for (let i = 1; i <= 10; i++) await touch('touchMove', c.x + 3 * i, c.y - 4 * i);
    await waitOnTarget(page);
    const during = await targetAndArc(page);
    expect(during.target[0]).toBeGreaterThan(16);
    expect(during.target[1]).toBeGreaterThan(0);
    await touch('touchEnd', c.x + 30, c.y - 40);
    await dragEnded(page);
    expect((await targetAndArc(page)).target).toEqual(during.target);
    expect(errors).toEqual([]);
  });

  test('the convergence chart: its x title under the tick labels, its mode bar above the plot', async ({
    page,
  }) => {
    const errors = await openApp(page);
    const chart = page.getByTestId('convergence-chart');
    await chart.scrollIntoViewIfNeeded();
    // Plotly keeps the axis title in the bottom margin; on a phone the legend takes two rows there,
    // and the title once sat on the tick labels (14 px over them), the mode bar on the top tick.
    const boxes = (): Promise<{ ticks: number; title: number; modebar: number; plotTop: number } | null> =>
      page.evaluate(() => {
        const gd = document.querySelector('[data-testid="convergence-chart"]')!;
        const ticks = Array.from(gd.querySelectorAll('.xtick text')).map(
          (t) => t.getBoundingClientRect().bottom,
        );
        const title = gd.querySelector('.xtitle')?.getBoundingClientRect();
        const modebar = gd.querySelector('.modebar')?.getBoundingClientRect();
        const plot = gd.querySelector('.nsewdrag')?.getBoundingClientRect();
        if (ticks.length === 0 || !title || !modebar || !plot) return null;
        return { ticks: Math.max(...ticks), title: title.top, modebar: modebar.bottom, plotTop: plot.top };
      });
    await expect.poll(boxes, { timeout: 20_000 }).not.toBeNull();
    const b = (await boxes())!;
    expect(b.title, 'the x title starts under the tick labels').toBeGreaterThanOrEqual(b.ticks);
    expect(b.modebar, 'the mode bar ends above the plot').toBeLessThanOrEqual(b.plotTop + 1);
    expect(errors).toEqual([]);
  });
});

test('after a divergence the banner offers half the stability limit, and one click converges from the initial guess', async ({
  page,
}) => {
  await openApp(page);
  await fullSpeed(page);
  await page.getByTestId('field-step-size').fill('0.02');
  await expect(page.getByTestId('readout-stop')).toContainText('diverged', { timeout: 15_000 });
  const fix = page.getByTestId('banner-fix');
  // Half of the lecture's limit 1/81 = 0.0123, to two digits.
  await expect(fix).toHaveText('Use step 0.0062 (half the limit) and start again');
  await fix.click();
  await expect(page.getByTestId('field-step-size')).toHaveValue('0.0062');
  await expect(page.getByTestId('readout-stop')).toContainText('converged', { timeout: 15_000 });
  await expect(fix).toBeHidden();
  const arc = await trace(page, 'arc');
  expect(arc.x[9]).toBeCloseTo(16, 6);
  expect(arc.y[9]).toBeCloseTo(0, 6);
});

test('a stopped run keeps the transport playing (the button says Pause); paused, Play runs on from where it stopped', async ({
  page,
}) => {
  await openApp(page);
  await fullSpeed(page);
  await page.getByTestId('field-max-iterations').fill('3');
  await expect(page.getByTestId('readout-stop')).toContainText('limit of 3 iterations', { timeout: 15_000 });
  const play = page.getByTestId('play');
  // Still playing (edits are solved at once), and the button says so.
  await expect(play).toHaveAttribute('aria-pressed', 'true');
  await expect(play).toContainText('Pause');
  await play.click();
  await expect(play).toHaveAttribute('aria-pressed', 'false');
  await expect(play).toContainText('Play');
  const before = Number(await page.getByTestId('readout-objective').textContent());
  expect(before).toBeCloseTo(5.7277357563, 6); // the lecture's iteration 3
  await play.click();
  // Three more iterations from there: the lecture's iteration 6 (0.3844 per step).
  await expect
    .poll(async () => Number(await page.getByTestId('readout-objective').textContent()), { timeout: 15_000 })
    .toBeCloseTo(5.7277357563 * 0.3844 ** 3, 5);
  await expect(play).toContainText('Pause');
});

test('the transport is what the button says: after a run converges, a preset runs only if the button says Pause', async ({
  page,
}) => {
  await openApp(page);
  await fullSpeed(page);
  const play = page.getByTestId('play');
  await expect(page.getByTestId('readout-stop')).toContainText('Stopped: converged', { timeout: 20_000 });
  await expect(play).toContainText('Pause');
  // Playing: the next preset is solved at once.
  await page.getByTestId('preset').selectOption('drag');
  await expect(page.getByTestId('readout-stop')).toContainText('Stopped: converged', { timeout: 20_000 });
  // Paused after the stop: the button says Play, and the next preset waits at its start for it.
  await play.click();
  await expect(play).toContainText('Play');
  await page.getByTestId('preset').selectOption('lecture');
  await expect(page.getByTestId('readout-stop')).toHaveText('Paused: press Step or Play', {
    timeout: 10_000,
  });
  await expect(page.getByTestId('readout-iteration')).toHaveText('0');
  await expect(play).toContainText('Play');
  await play.click();
  await expect(page.getByTestId('readout-stop')).toContainText('Stopped: converged', { timeout: 20_000 });
});
