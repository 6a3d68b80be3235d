// The loss landscape and the history scrubber in Chromium (issue 7 §3 and §6), on the lecture's example:
// the fixed step 0.01 multiplies the error u - u*, u* = (16/9, 39.2), by -0.62 per iteration, so the
// run's iterates are u_k = u* + (-0.62)^k (u_0 - u*) and phi_k = 100.84 * 0.3844^k (iteration 3:
// 5.7277358). Every wait is a bounded condition (expect.poll / waitForFunction / locator assertions).
import AxeBuilder from '@axe-core/playwright';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { iteration, openApp, findTrace } from './helpers.ts';

const U_STAR: [number, number] = [16 / 9, 39.2];
const lectureIterate = (k: number): [number, number] => [
  U_STAR[0] + (-0.62) ** k * (1 - U_STAR[0]),
  U_STAR[1] + (-0.62) ** k * (40 - U_STAR[1]),
];

interface LandscapeTrace {
  name: string;
  meta: number | null;
  x: (number | null)[];
  y: (number | null)[];
  customdata: number[];
}

/** The landscape chart's traces as Plotly holds them (the graph div's data). */
async function landscapeTraces(page: Page): Promise<LandscapeTrace[]> {
  return page.evaluate(() => {
    const gd = document.querySelector('[data-testid="landscape"]') as HTMLElement & {
      data?: {
        name?: string;
        meta?: unknown;
        x?: ArrayLike<unknown>;
        y?: ArrayLike<unknown>;
        customdata?: ArrayLike<unknown>;
      }[];
    };
    return (gd.data ?? []).map((t) => ({
      name: t.name ?? '',
      meta: typeof t.meta === 'number' ? t.meta : null,
      x: Array.from(t.x ?? [], (v) => (v === null ? null : Number(v))),
      y: Array.from(t.y ?? [], (v) => (v === null ? null : Number(v))),
      customdata: Array.from(t.customdata ?? [], Number),
    }));
  });
}

/** Largest distance of the path's vertices from the lecture's iterates, or Infinity when they are not all there. */
async function pathError(page: Page): Promise<{ error: number; vertices: number; iteration: number }> {
  const path = (await landscapeTraces(page)).find((t) => t.name === 'path');
  const it = await iteration(page);
  if (!path || path.x.length !== it + 1)
    return { error: Infinity, vertices: path?.x.length ?? 0, iteration: it };
  let error = 0;
  path.x.forEach((x, k) => {
    const [u1, u2] = lectureIterate(path.customdata[k]!);
    error = Math.max(error, Math.abs(x! - u1), Math.abs(path.y[k]! - u2));
  });
  return { error, vertices: path.x.length, iteration: it };
}

/**
 * Centre of the innermost contour that spans many grid cells (at least 40 points): the bowl's
 * bottom. The lecture's contours are circles about u*, so their points average to u*.
 */
async function bowlCentre(page: Page): Promise<[number, number] | null> {
  const lines = (await landscapeTraces(page)).filter((t) => t.name === 'landscape' && t.meta !== null);
  lines.sort((a, b) => a.meta! - b.meta!);
  for (const t of lines) {
    const pts = t.x.map((x, k) => [x, t.y[k]!] as const).filter(([x, y]) => x !== null && y !== null);
    if (pts.length < 40) continue;
    // A closed polyline repeats its first point: leave it out of the mean.
    const ring = pts.slice(0, -1);
    return [
      ring.reduce((s, p) => s + p[0]!, 0) / ring.length,
      ring.reduce((s, p) => s + p[1], 0) / ring.length,
    ];
  }
  return null;
}

/** Half the landscape grid's spacing (61 points across the x range): how well a contour is placed. */
async function gridSpacing(page: Page): Promise<number> {
  const range = await page.evaluate(
    () =>
      (
        document.querySelector('[data-testid="landscape"]') as HTMLElement & {
          layout: { xaxis: { range: number[] } };
        }
      ).layout.xaxis.range,
  );
  return (range[1]! - range[0]!) / 60 / 2;
}

async function openLandscape(page: Page): Promise<string[]> {
  const errors = await openApp(page);
  await page.locator('.card.landscape').scrollIntoViewIfNeeded();
  await expect(page.getByTestId('landscape-caption')).toContainText('Grid 61 × 61', { timeout: 15_000 });
  return errors;
}

test("the landscape: path = the run's iterates, contours about u*, the Hessian and the stability-limit caption", async ({
  page,
}) => {
  const errors = await openLandscape(page);
  await expect.poll(() => iteration(page), { timeout: 15_000 }).toBeGreaterThanOrEqual(3);
  await page.keyboard.press('s'); // pause and one more step
  await expect
    .poll(
      async () => {
        // Iterates 0..4 at least (the landscape message may still lag one step behind the readout).
        const { error, vertices } = await pathError(page);
        return vertices >= 5 ? error : Infinity;
      },
      { timeout: 10_000, message: 'path vertices = lecture iterates 0..4 or more' },
    )
    .toBeLessThan(1e-9);
  const { vertices } = await pathError(page);
  expect(vertices).toBeGreaterThanOrEqual(5);
  // The path's last vertex is the readout's current iterate.
  const path = (await landscapeTraces(page)).find((t) => t.name === 'path')!;
  const state = await page.evaluate(() => window.__stc.state());
  expect(path.x.at(-1)).toBeCloseTo(state.controls[0]!, 12);
  expect(path.y.at(-1)).toBeCloseTo(state.controls[1]!, 12);
  // Contours of log10 phi: several levels, only scatter traces; the bowl's bottom is u*.
  const traces = await landscapeTraces(page);
  expect(traces.filter((t) => t.name === 'landscape').length).toBeGreaterThan(5);
  const types = await page.evaluate(() =>
    Array.from(
      new Set(
        (
          document.querySelector('[data-testid="landscape"]') as HTMLElement & { data: { type: string }[] }
        ).data.map((t) => t.type),
      ),
    ),
  );
  expect(types).toEqual(['scatter']);
  const centre = (await bowlCentre(page))!;
  const tol = await gridSpacing(page);
  expect(Math.abs(centre[0] - U_STAR[0])).toBeLessThan(tol);
  expect(Math.abs(centre[1] - U_STAR[1])).toBeLessThan(tol);
  // The Hessian's eigen-directions are drawn through the current iterate; the caption has the limit.
  expect(traces.some((t) => t.name === 'hessian' && t.x.length === 5)).toBe(true);
  const caption = page.getByTestId('landscape-caption');
  await expect(caption).toContainText('stability limit 2/λmax = 1/81 for fixed-step GD');
  await expect(caption).toContainText('step α = 0.01');
  await expect(caption).toContainText('λ₁ = 162, λ₂ = 162');
  expect(errors).toEqual([]);
});

test('the landscape updates after the target moves: the bowl re-centres on the new optimum', async ({
  page,
}) => {
  const errors = await openLandscape(page);
  await expect
    .poll(async () => (await bowlCentre(page))?.[0] ?? 0, { timeout: 10_000 })
    .toBeCloseTo(U_STAR[0], 2);
  // Move the target with the keyboard (T, then Shift+arrows: ten nudges each).
  await page.keyboard.press('t');
  for (let k = 0; k < 3; k++) await page.keyboard.press('Shift+ArrowRight');
  await page.keyboard.press('Shift+ArrowUp');
  const target = await expect
    .poll(async () => await page.evaluate(() => window.__stc.state().targets[0]!), { timeout: 5_000 })
    .not.toEqual({ x: 16, y: 0 })
    .then(() => page.evaluate(() => window.__stc.state().targets[0]!));
  expect(target.x).toBeGreaterThan(16);
  expect(target.y).toBeGreaterThan(0);
  // Focusing the target scrolled the chart into view; the landscape is computed only while on screen.
  await page.locator('.card.landscape').scrollIntoViewIfNeeded();
  // The new optimum: 9 u1 = x̂, 9 u2 - 352.8 = ŷ. Read each time (the key presses may still be landing,
  // one per animation frame), as is the grid's spacing (the new grid's box may differ).
  await expect
    .poll(
      async () => {
        const t = await page.evaluate(() => window.__stc.state().targets[0]!);
        const star: [number, number] = [t.x / 9, (t.y + 352.8) / 9];
        const c = await bowlCentre(page);
        const miss = c ? Math.max(Math.abs(c[0] - star[0]), Math.abs(c[1] - star[1])) : Infinity;
        return miss / (await gridSpacing(page));
      },
      { timeout: 30_000, message: 'the contours centre on the moved target’s optimum (in grid spacings)' },
    )
    .toBeLessThan(1);
  // And the path is the new run's, ending at the current iterate.
  const path = (await landscapeTraces(page)).find((t) => t.name === 'path')!;
  expect(path.customdata[0]).toBe(0);
  expect(errors).toEqual([]);
});

test('scrubbing to iteration 3 shows its objective 5.7277358, arc and table block; Live, Escape and the end return', async ({
  page,
}) => {
  const errors = await openApp(page);
  const history = page.getByTestId('history');
  await expect.poll(() => iteration(page), { timeout: 15_000 }).toBeGreaterThanOrEqual(5);
  const before = await iteration(page);
  await history.fill('3');
  await expect(page.getByTestId('readout-iteration')).toHaveText('3');
  await expect(page.getByTestId('readout-objective')).toHaveText('5.7277358');
  const [u1, u2] = lectureIterate(3);
  await expect(page.getByTestId('readout-controls')).toHaveText(
    `(${u1.toPrecision(8).replace(/0+$/, '')}, ${u2.toPrecision(8).replace(/0+$/, '')})`,
  );
  await expect(page.getByTestId('history-status')).toContainText('Showing iteration 3, not the live run');
  await expect(page.getByTestId('readout-stop')).toContainText('not the live run');
  // The lesson follows the scrubber: its numbers are iteration 3's.
  await expect(page.getByTestId('lesson-where')).toContainText('Iteration 3 of this run');
  // The arc drawn is iteration 3's: x_9 = 9 u1, y_9 = 9 u2 - 352.8.
  await expect
    .poll(
      async () => {
        const arc = await findTrace(page, 'arc');
        if (!arc) return NaN;
        return Math.max(Math.abs(arc.x[9]! - 9 * u1), Math.abs(arc.y[9]! - (9 * u2 - 352.8)));
      },
      { timeout: 5_000 },
    )
    .toBeLessThan(1e-9);
  // The table's block is iteration 3's (the caption names it; x_9 = 9 u1 in its xpos row).
  await page.getByTestId('sensitivity-table').scrollIntoViewIfNeeded();
  await expect(page.locator('#table-caption')).toContainText('Iteration 3');
  await expect(page.getByTestId('sensitivity-table')).toContainText(String(Number((9 * u1).toPrecision(8)))); // the table's 8 digits
  // Scrubbing paused the run; Live returns to it (and it plays on).
  await page.getByTestId('history-live').click();
  await expect(page.getByTestId('history-status')).toContainText('Live');
  await expect.poll(() => iteration(page), { timeout: 10_000 }).toBeGreaterThan(before);
  await expect(page.getByTestId('readout-stop')).not.toContainText('not the live run');
  // Escape leaves too.
  await history.fill('2');
  await expect(page.getByTestId('readout-iteration')).toHaveText('2');
  await expect(page.getByTestId('readout-objective')).toHaveText(
    (100.84 * 0.3844 ** 2).toPrecision(8).replace(/0+$/, ''),
  );
  await history.press('Escape');
  await expect(page.getByTestId('history-status')).toContainText('Live');
  await expect.poll(() => iteration(page), { timeout: 10_000 }).toBeGreaterThan(2);
  // Dragging to the right end is live.
  await history.fill('1');
  await expect(page.getByTestId('readout-iteration')).toHaveText('1');
  const max = Number(await history.getAttribute('max'));
  await history.fill(String(max));
  await expect(page.getByTestId('history-status')).toContainText('Live');
  expect(errors).toEqual([]);
});

test('more than two controls: the landscape is a labelled slice through the current iterate', async ({
  page,
}) => {
  const errors = await openApp(page);
  await page.getByTestId('preset').selectOption('god-forces');
  await page.locator('.card.landscape').scrollIntoViewIfNeeded();
  const caption = page.getByTestId('landscape-caption');
  await expect(caption).toContainText('A slice, not the whole landscape', { timeout: 15_000 });
  await expect(page.locator('.card.landscape h2 small')).toHaveText(/slice of φ through the current iterate/);
  const traces = await landscapeTraces(page);
  expect(traces.filter((t) => t.name === 'landscape').length).toBeGreaterThan(0);
  expect(traces.find((t) => t.name === 'path')!.x.length).toBeGreaterThan(0);
  expect(errors).toEqual([]);
});

test('accessibility: the landscape card and the scrubber have no axe violations, also while scrubbing', async ({
  page,
}) => {
  await openLandscape(page);
  await expect.poll(() => iteration(page), { timeout: 15_000 }).toBeGreaterThanOrEqual(2);
  const scan = async (): Promise<void> => {
    const r = await new AxeBuilder({ page }).include('.card.landscape').include('.history').analyze();
    expect(r.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)).toEqual(
      [],
    );
  };
  await scan();
  await page.getByTestId('history').fill('1');
  await expect(page.getByTestId('history-status')).toContainText('Showing iteration 1');
  await scan();
});
