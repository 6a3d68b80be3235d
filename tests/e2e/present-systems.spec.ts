// Presentation mode outside the tour for the bouncing ball, the rope and the smoke (issue 21 §2), at
// 1280×720 and 1024×768: before the run and after it, the page does not scroll, no text is under 18 px and nothing
// is clipped. The rope's table block (64 state rows and 128 sensitivity rows) leaves the wall so its
// chart gets the screen's height, and Play motion moves the drawn chain.
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { fullSpeed, openApp } from './helpers.ts';
import { screenProblems } from './screenCheck.ts';

/** Outside a tour, the lesson slot beside the chart scrolls in its own box (present.spec.ts). */
const SCROLLS = ['#lesson-slot', '.compromise'];

async function ranToItsStop(page: Page): Promise<void> {
  await fullSpeed(page);
  await page.getByTestId('play').click();
  await expect
    .poll(() => page.evaluate(() => window.__stc.state().stop), { timeout: 60_000, message: 'the run stops' })
    .not.toBeNull();
}

for (const [width, height] of [
  [1280, 720],
  [1024, 768],
] as const) {
  test.describe(`presentation at ${width}×${height}`, () => {
    test.use({ viewport: { width, height }, deviceScaleFactor: 1 });

    for (const preset of ['bank-shot', 'two-bounces']) {
      test(`${preset}: the chart, the readout with its bounces and the whole table block fit`, async ({
        page,
      }) => {
        test.setTimeout(120_000);
        const errors = await openApp(page, `/?present=1&play=0&preset=${preset}`);
        await expect(page.getByTestId('readout-bounces')).toBeVisible();
        await expect(page.getByTestId('table-objective')).not.toHaveText('');
        // The lecture's block: 4 state rows and 2 × 4 sensitivity rows, all on screen.
        await expect(page.locator('#sensitivity-table tbody tr')).toHaveCount(12);
        await expect.poll(() => screenProblems(page, SCROLLS), { timeout: 10_000 }).toEqual([]);
        // Converged: longer numbers (exponents), two bounces.
        await ranToItsStop(page);
        await expect.poll(() => screenProblems(page, SCROLLS), { timeout: 10_000 }).toEqual([]);
        const chart = await page.getByTestId('main-chart').boundingBox();
        expect(chart!.height).toBeGreaterThan(250);
        expect(errors).toEqual([]);
      });
    }

    for (const lang of ['en', 'de']) {
      test(`smoke (lang=${lang}): the field side's tools fit above the Measure button, its numbers are the readout's`, async ({
        page,
      }) => {
        test.setTimeout(120_000);
        const errors = await openApp(page, `/?present=1&play=0&preset=smoke-move&lang=${lang}`);
        // The keyframes' misses and the evaluation time come with the first value and gradient, in
        // the readout's card (German words are longer: the side once ran 57-91 px past its card).
        await expect(page.getByTestId('field-info')).toContainText(
          lang === 'de' ? 'ms je Wert' : 'ms per value',
          {
            timeout: 60_000,
          },
        );
        await expect(page.locator('.readout').getByTestId('field-info')).toBeVisible();
        await expect
          .poll(() => screenProblems(page, SCROLLS, ['.readout', '.field-side']), { timeout: 10_000 })
          .toEqual([]);
        const lastTool = await page.locator('.field-side > button').last().boundingBox();
        const measure = await page.getByTestId('measure-toggle').boundingBox();
        const side = await page.locator('.field-side').boundingBox();
        // The button sits in the card's lower right corner, under the side's column.
        expect(measure!.x).toBeLessThan(side!.x + side!.width);
        expect(lastTool!.y + lastTool!.height, 'the tools end above the button').toBeLessThanOrEqual(
          measure!.y,
        );
        expect(errors).toEqual([]);
      });
    }

    for (const preset of ['rope-whip', 'rope-hang']) {
      test(`${preset}: the chart takes the screen's height beside the readout, no table block`, async ({
        page,
      }) => {
        test.setTimeout(120_000);
        const errors = await openApp(page, `/?present=1&play=0&preset=${preset}`);
        await expect(page.getByTestId('time-slider')).toBeVisible({ timeout: 20_000 });
        await expect(page.locator('.table-card')).toBeHidden();
        await expect.poll(() => screenProblems(page, SCROLLS), { timeout: 10_000 }).toEqual([]);
        const chart = await page.getByTestId('main-chart').boundingBox();
        expect(chart!.height, 'the chart is most of the screen').toBeGreaterThan(0.6 * height);
        await ranToItsStop(page);
        await expect.poll(() => screenProblems(page, SCROLLS), { timeout: 10_000 }).toEqual([]);
        // The Lesson button brings the lesson under the readout, inside the screen.
        await page.getByTestId('lesson-toggle').click();
        const lesson = await page.locator('#lesson-slot').boundingBox();
        expect(lesson).not.toBeNull();
        expect(lesson!.height).toBeGreaterThan(100);
        expect(lesson!.y + lesson!.height).toBeLessThanOrEqual(height);
        expect(errors).toEqual([]);
      });
    }
  });
}

test.describe('the rope on the wall', () => {
  test.use({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });

  test('Play motion moves the drawn chain, frame after frame', async ({ page }) => {
    const errors = await openApp(page, '/?present=1&play=0&preset=rope-lasso');
    await expect(page.getByTestId('time-slider')).toBeVisible({ timeout: 20_000 });
    await page.getByTestId('time-play').click();
    await expect(page.getByTestId('time-play')).toHaveText('Pause motion');
    // Every animation frame until the motion ends: the label's step and the chain's drawn line.
    const seen = await page.evaluate(
      () =>
        new Promise<{ label: string; line: string }[]>((resolve) => {
          const out: { label: string; line: string }[] = [];
          const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
            data: { name?: string }[];
          };
          const tick = (): void => {
            const i = gd.data.findIndex((t) => t.name === 'chain');
            // Plotly draws no group for an empty trace: the chain's group is found by its trace index.
            const g = Array.from(gd.querySelectorAll('.scatterlayer .trace')).find(
              (t) =>
                (t as unknown as { __data__?: { trace: { index: number } }[] }).__data__?.[0]?.trace.index ===
                i,
            );
            out.push({
              label: document.querySelector('[data-testid="time-label"]')?.textContent ?? '',
              line: g?.querySelector('path.js-line')?.getAttribute('d') ?? '',
            });
            if (
              document.querySelector('[data-testid="time-play"]')?.textContent === 'Play motion' ||
              out.length > 600
            )
              resolve(out);
            else requestAnimationFrame(tick);
          };
          requestAnimationFrame(tick);
        }),
    );
    const labels = new Set(seen.map((s) => s.label)).size;
    const lines = new Set(seen.map((s) => s.line)).size;
    expect(labels, 'the step label runs').toBeGreaterThan(5);
    // The chain is drawn anew whenever the step moves (a frame or two of lag, never a frozen chain).
    expect(lines, `${lines} chain lines for ${labels} steps`).toBeGreaterThanOrEqual(labels - 2);
    expect(seen.at(-1)!.label).toBe('step 200 of 200 · t = 2 s');
    expect(errors).toEqual([]);
  });
});
