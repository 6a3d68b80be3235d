// Browser tests of the lesson panel (issue 7 §2, §4, §5) in Chromium against the built page: the
// lecture's numbers at iteration 1 in the five steps (38.762896, 2 · 4.34 · 9 = 78.12, −80.352, the
// slides' matrices), the keys N / B and PageDown / PageUp wherever the focus is except in a text field,
// the numbers following a drag, the predicted arc (on the re-simulated arc to 1e-9 on the lecture,
// visibly off with drag), the "Trajectories" figure and the numbered timesteps. Every wait polls a
// condition with a bound; nothing sleeps.
import AxeBuilder from '@axe-core/playwright';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { lectureIteration, openApp, targetCenter, trace, traces } from './helpers.ts';

/** The lecture's iteration n, held (helpers.ts), with the lesson saying so. */
async function lessonIteration(page: Page, n: number): Promise<void> {
  await lectureIteration(page, n);
  await expect(page.getByTestId('lesson-where')).toContainText(`Iteration ${n} of this run`);
}

/** The visible lesson step's number (1..5). */
async function visibleStep(page: Page): Promise<number> {
  for (let k = 1; k <= 5; k++) if (await page.getByTestId(`lesson-step-${k}`).isVisible()) return k;
  return 0;
}

/** The numbers of a MathML matrix, row by row. */
async function matrixOf(page: Page, testId: string): Promise<number[][]> {
  return page
    .getByTestId(testId)
    .evaluate((t) =>
      Array.from(t.querySelectorAll('mtr'), (r) =>
        Array.from(r.querySelectorAll('mtd'), (d) => Number((d.textContent ?? '').replace('−', '-'))),
      ),
    );
}

/** Moves the lesson to step k with the Next / Previous buttons. */
async function showStep(page: Page, k: number): Promise<void> {
  await page.getByTestId(`lesson-tab-${k}`).click();
  await expect(page.getByTestId(`lesson-step-${k}`)).toBeVisible();
}

test('at the lecture’s iteration 1 the lesson shows the slides’ numbers, worked out', async ({ page }) => {
  const errors = await openApp(page);
  await lessonIteration(page, 1);
  const lesson = page.getByTestId('lesson');
  await expect(lesson).toBeVisible();

  // 1. Discretize: the model's update with dt and g, and the worked step x_8 -> x_9.
  await showStep(page, 1);
  const s1 = page.getByTestId('lesson-step-1');
  await expect(s1).toContainText('Δt = 1 s, g = 9.8 m/s²');
  await expect(s1).toContainText('=18.08+1·2.26=20.34');
  await expect(s1).toContainText('=35.232+1·(−39.696)=−4.464');

  // 2. Controls: u is the initial velocity of iteration 1.
  await showStep(page, 2);
  await expect(page.getByTestId('lesson-step-2')).toContainText('=(2.26,38.704)');
  // ... and the initial-velocity arrow is highlighted on the chart (a halo on its very coordinates).
  await expect
    .poll(async () => {
      const ts = await traces(page);
      const halo = ts.find((t) => t.name === 'controls-halo');
      const arrow = ts.find((t) => t.name === 'velocity');
      return halo !== undefined && JSON.stringify(halo.x) === JSON.stringify(arrow?.x);
    })
    .toBe(true);

  // 3. Objective: (20.34 − 16)² + (−4.464 − 0)² = 38.762896.
  await showStep(page, 3);
  await expect.poll(async () => (await traces(page)).some((t) => t.name === 'controls-halo')).toBe(false);
  const s3 = page.getByTestId('lesson-step-3');
  await expect(s3).toContainText('(20.34−16)2+(−4.464−0)2=38.762896');
  await expect(page.getByTestId('lesson-objective')).toHaveText('38.762896');

  // 4. Sensitivities: the slides' matrices and the chain rule to numbers.
  await showStep(page, 4);
  expect(await matrixOf(page, 'lesson-dx0du')).toEqual([
    [0, 0],
    [0, 0],
    [1, 0],
    [0, 1],
  ]);
  expect(await matrixOf(page, 'lesson-jacobian')).toEqual([
    [1, 0, 1, 0],
    [0, 1, 0, 1],
    [0, 0, 1, 0],
    [0, 0, 0, 1],
  ]);
  expect(await matrixOf(page, 'lesson-dxdu')).toEqual([
    [9, 0],
    [0, 9],
    [1, 0],
    [0, 1],
  ]);
  await expect(page.getByTestId('lesson-chain-1')).toHaveText('78.12');
  await expect(page.getByTestId('lesson-chain-2')).toHaveText('−80.352');
  await expect(page.getByTestId('lesson-step-4')).toContainText('=2·4.34·9=78.12');
  await expect(page.getByTestId('lesson-step-4')).toContainText('=2·(−4.464)·9=−80.352');

  // 5. Update: u - 0.01 grad = the next row of the table, and why 0.01 oscillates (limit 1/81).
  await showStep(page, 5);
  await expect(page.getByTestId('lesson-next-u')).toHaveText('(1.4788,39.50752)');
  await expect(page.getByTestId('lesson-limit')).toHaveText('0.0123457');
  await expect(page.getByTestId('lesson-step-5')).toContainText('1−0.01·162=−0.62');
  await expect(page.getByTestId('lesson-step-5')).toContainText('overshoots');

  // The panel is accessible (MathML included).
  const axe = await new AxeBuilder({ page }).include('[data-testid="lesson"]').analyze();
  expect(axe.violations.map((v) => v.id)).toEqual([]);
  expect(errors).toEqual([]);
});

test('N / B and PageDown / PageUp move the lesson wherever the focus is, except in a text field', async ({
  page,
}) => {
  await openApp(page);
  await page.getByTestId('lesson-tab-1').click();
  await expect(page.getByTestId('lesson-step-1')).toBeVisible();
  await page.keyboard.press('n');
  await expect(page.getByTestId('lesson-step-2')).toBeVisible();
  await page.keyboard.press('PageDown');
  await expect(page.getByTestId('lesson-step-3')).toBeVisible();
  await page.keyboard.press('b');
  await expect(page.getByTestId('lesson-step-2')).toBeVisible();
  await page.keyboard.press('PageUp');
  await expect(page.getByTestId('lesson-step-1')).toBeVisible();
  await page.keyboard.press('PageUp'); // stays at the first step
  await expect(page.getByTestId('lesson-step-1')).toBeVisible();
  await expect(page.getByTestId('lesson-prev')).toBeDisabled();
  // With the focus on the target handle (which has keys of its own) and on the speed slider.
  await page.getByTestId('target-handle').focus();
  await page.keyboard.press('N');
  await expect(page.getByTestId('lesson-step-2')).toBeVisible();
  await page.getByTestId('speed').focus();
  await page.keyboard.press('PageDown');
  await expect(page.getByTestId('lesson-step-3')).toBeVisible();
  // Inside a text field the keys type as usual: the lesson stays.
  const field = page.getByTestId('field-target-x');
  await field.focus();
  await page.keyboard.press('PageDown');
  await page.keyboard.press('End');
  await page.keyboard.type('5');
  await expect(field).toHaveValue('165');
  expect(await visibleStep(page)).toBe(3);
  await page.keyboard.press('Backspace');
  await expect(field).toHaveValue('16');
  // The buttons do the same.
  await page.getByTestId('lesson-next').click();
  await expect(page.getByTestId('lesson-step-4')).toBeVisible();
  await page.getByTestId('lesson-next').click();
  await expect(page.getByTestId('lesson-step-5')).toBeVisible();
  await expect(page.getByTestId('lesson-next')).toBeDisabled();
});

test('the objective’s numbers follow a drag of the target', async ({ page }) => {
  await openApp(page);
  await lessonIteration(page, 1);
  await showStep(page, 3);
  await expect(page.getByTestId('lesson-objective')).toHaveText('38.762896');
  await page.evaluate(() => window.scrollTo(0, 0)); // the chart back in view (the tab click scrolled)
  const c = await targetCenter(page);
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(c.x + 8 * i, c.y - 5 * i);
  await page.mouse.up();
  await expect(page.getByTestId('lesson-objective')).not.toHaveText('38.762896');
  // The formula now holds the new target x̂ and the worker's objective for it (iteration 0 of the
  // paused warm run from the same controls: x_9 = 20.34, y_9 = −4.464).
  await expect
    .poll(async () => {
      const { x, y } = await page.evaluate(() => {
        const t = window.__stc.state().targets[0]!;
        return { x: t.x, y: t.y };
      });
      const phi = (20.34 - x) ** 2 + (-4.464 - y) ** 2;
      const shown = Number(
        (await page.getByTestId('lesson-objective').textContent())?.replace('−', '-') ?? 'NaN',
      );
      return Math.abs(shown - phi) <= 1e-6 * Math.max(1, phi) && x > 16.5;
    })
    .toBe(true);
});

test('the predicted arc lies on the re-simulated arc on the lecture, is off with drag, and toggles', async ({
  page,
}) => {
  await openApp(page);
  await lessonIteration(page, 1);
  // Same points, to 1e-9 m (the model is linear in u), and the note says so.
  await expect.poll(async () => (await traces(page)).some((t) => t.name === 'predicted')).toBe(true);
  const predicted = await trace(page, 'predicted');
  const arc = await trace(page, 'arc');
  expect(predicted.x).toHaveLength(10);
  expect(arc.x).toHaveLength(10);
  for (let i = 0; i < 10; i++) {
    expect(Math.abs(predicted.x[i]! - arc.x[i]!)).toBeLessThanOrEqual(1e-9);
    expect(Math.abs(predicted.y[i]! - arc.y[i]!)).toBeLessThanOrEqual(1e-9);
  }
  await expect(page.getByTestId('predicted-note')).toContainText('linear in u');

  // With drag the first-order prediction of the step misses the re-simulated arc visibly.
  await page.getByTestId('preset').selectOption('drag');
  await expect(page.getByTestId('field-drag')).toHaveValue('0.02');
  await expect(page.getByTestId('readout-iteration')).toHaveText('0');
  await page.getByTestId('step').click();
  await expect(page.getByTestId('readout-iteration')).toHaveText('1');
  await expect(page.getByTestId('predicted-note')).toContainText('nonlinear');
  const gap = async (): Promise<number> => {
    const ts = await traces(page);
    const p = ts.find((t) => t.name === 'predicted');
    const a = ts.find((t) => t.name === 'arc');
    if (!p || !a || p.x.length !== 41 || a.x.length !== 41) return -1;
    let worst = 0;
    for (let i = 0; i < 41; i++) worst = Math.max(worst, Math.hypot(p.x[i]! - a.x[i]!, p.y[i]! - a.y[i]!));
    return worst;
  };
  await expect.poll(gap).toBeGreaterThan(0.01);

  // The toggle removes it.
  await page.getByTestId('toggle-predicted').uncheck();
  await expect.poll(async () => (await traces(page)).some((t) => t.name === 'predicted')).toBe(false);
  await expect(page.getByTestId('predicted-note')).toHaveText('off');
});

test('the “Trajectories” figure draws iterations 0…n of the run in their colours, numbered in the legend', async ({
  page,
}) => {
  await openApp(page);
  await lessonIteration(page, 3);
  await page.getByTestId('toggle-trajectories').check();
  const names = async (): Promise<string[]> =>
    (await traces(page)).map((t) => t.name).filter((n) => n.startsWith('iteration '));
  await expect.poll(names).toEqual(['iteration 0', 'iteration 1', 'iteration 2', 'iteration 3']);
  // Iteration 0 is the initial guess (x_9 = 9, y_9 = 7.2); iteration 1 ends at (20.34, −4.464); the
  // newest is the current arc.
  const it0 = await trace(page, 'iteration 0');
  const it1 = await trace(page, 'iteration 1');
  expect(it0.x[9]).toBeCloseTo(9, 9);
  expect(it0.y[9]).toBeCloseTo(7.2, 9);
  expect(it1.x[9]).toBeCloseTo(20.34, 9);
  expect(it1.y[9]).toBeCloseTo(-4.464, 9);
  expect((await trace(page, 'iteration 3')).y).toEqual((await trace(page, 'arc')).y);
  const legend = await page.evaluate(() => {
    const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
      layout: { showlegend?: boolean };
      data: { name?: string; line?: { color?: string }; showlegend?: boolean }[];
    };
    const its = gd.data.filter((d) => d.name?.startsWith('iteration '));
    return {
      shown: gd.layout.showlegend === true,
      colors: new Set(its.map((d) => d.line?.color)).size,
      inLegend: its.every((d) => d.showlegend === true),
      entries: document.querySelectorAll('[data-testid="main-chart"] .legend .traces').length,
    };
  });
  expect(legend).toEqual({ shown: true, colors: 4, inLegend: true, entries: 4 });
  await expect(page.getByTestId('trajectories-note')).toContainText('iterations 0–3 of this run');
  // Off again: the figure goes, the live view's arc stays.
  await page.getByTestId('toggle-trajectories').uncheck();
  await expect.poll(names).toEqual([]);
});

test('the arc’s timesteps are numbered', async ({ page }) => {
  // Paused at the initial guess, where every number has room: as the run converges, the arc's step 9
  // comes onto the target's ring and its number is left out (labelSpacing.ts), so a playing run made
  // the list depend on how far it had got when the chart library came.
  await openApp(page, '/?play=0');
  await expect
    .poll(async () =>
      page.evaluate(() => {
        // No data until the lazily loaded chart library has drawn the chart.
        const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
          data?: { name?: string; text?: string[] }[];
        };
        return gd.data?.find((d) => d.name === 'timesteps')?.text ?? [];
      }),
    )
    .toEqual(['0', '1', '2', '3', '4', '5', '6', '7', '8', '9']);
});

test('pointing at the arc or at a table column shows that timestep’s matrices', async ({ page }) => {
  await openApp(page);
  await lessonIteration(page, 1);
  await showStep(page, 4);
  await expect(page.getByTestId('lesson-where')).toContainText('timestep i = 9');
  // The arc's point at step 4, in page pixels (from the drawn axes).
  await page.evaluate(() => window.scrollTo(0, 0));
  const arc = await trace(page, 'arc');
  const px = await page.evaluate(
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
    [arc.x[4]!, arc.y[4]!],
  );
  await page.mouse.move(px.x, px.y);
  await expect(page.getByTestId('lesson-where')).toContainText('timestep i = 4');
  // dx_4/du = [[4, 0], [0, 4], [1, 0], [0, 1]]: the lecture's sensitivities at step 4.
  expect(await matrixOf(page, 'lesson-dxdu')).toEqual([
    [4, 0],
    [0, 4],
    [1, 0],
    [0, 1],
  ]);
  await page.mouse.move(5, 5);
  await expect(page.getByTestId('lesson-where')).toContainText('timestep i = 9');
  // A column of the sensitivity table.
  const table = page.getByTestId('sensitivity-table');
  await table.evaluate((el) => el.scrollIntoView({ block: 'center' }));
  await table.locator('thead th[data-step="6"]').hover();
  await expect(page.getByTestId('lesson-where')).toContainText('timestep i = 6');
  await expect.poll(async () => (await matrixOf(page, 'lesson-dxdu'))[0]).toEqual([6, 0]);
});

test('on another system the lesson says its numbers are the point mass’s, and they come back with it', async ({
  page,
}) => {
  const errors = await openApp(page);
  const lesson = page.getByTestId('lesson');
  await expect(page.getByTestId('lesson-where')).toContainText('of this run');
  await page.getByTestId('system-select').selectOption('bounce');
  await expect(page.getByTestId('lesson-where')).toContainText(
    'The worked numbers are the lecture’s point mass',
  );
  await expect(page.getByTestId('lesson-where')).toContainText('bouncing ball');
  // No step of the lecture's worked text stays up for the ball.
  await expect(lesson.locator('[data-testid^="lesson-step-"]:visible')).toHaveCount(0);
  await page.getByTestId('system-select').selectOption('point-mass');
  await expect(page.getByTestId('lesson-where')).toContainText('of this run');
  expect(errors).toEqual([]);
});
