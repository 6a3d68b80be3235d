// The bouncing ball in the browser (issue 11 §2): choose the system in the system menu, see the floor
// and the ledge drawn, drag the target to another place on the ledge, and the arc converges with one
// bounce (off the floor), which the readout counts and the chart marks; axe finds nothing on the page.
import AxeBuilder from '@axe-core/playwright';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { dragEnded, fullSpeed, openApp, targetCenter, findTrace, trace, waitOnTarget } from './helpers.ts';

/** Page pixels of the data point (x, y) m on the main chart (Plotly's axes, as drawn now). */
async function dataToPage(page: Page, x: number, y: number): Promise<{ x: number; y: number }> {
  return page.evaluate(
    ([dx, dy]) => {
      const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
        _fullLayout: {
          _size: { l: number; t: number };
          xaxis: { l2p(v: number): number };
          yaxis: { l2p(v: number): number };
        };
      };
      const fl = gd._fullLayout;
      const r = gd.getBoundingClientRect();
      return { x: r.left + fl._size.l + fl.xaxis.l2p(dx!), y: r.top + fl._size.t + fl.yaxis.l2p(dy!) };
    },
    [x, y],
  );
}

test('bank shot: drag the target along the ledge, the arc converges with one bounce off the floor', async ({
  page,
}) => {
  test.setTimeout(120_000);
  const errors = await openApp(page);
  // Choose the system: it opens its first preset, the bank shot.
  await page.getByTestId('system-select').selectOption('bounce');
  await expect(page.getByTestId('preset')).toHaveValue('bank-shot');
  // The surfaces are drawn: the floor's edge at y = 0 and the ledge's top over x = 8..14 at 1.5 m.
  await expect.poll(async () => (await findTrace(page, 'ledge'))?.x, { timeout: 15_000 }).toEqual([8, 14]);
  expect((await trace(page, 'ledge')).y).toEqual([1.5, 1.5]);
  await fullSpeed(page);
  await waitOnTarget(page, 1e-3, 30_000);
  await expect(page.getByTestId('readout-bounces')).toHaveText(/^1 \(floor at step \d+\)$/, {
    timeout: 15_000,
  });

  // Drag the target from (11, 1.7) to about (12.5, 1.9): still over the ledge.
  const from = await targetCenter(page);
  const to = await dataToPage(page, 12.5, 1.9);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++)
    await page.mouse.move(from.x + ((to.x - from.x) * i) / 10, from.y + ((to.y - from.y) * i) / 10);
  await page.mouse.up();
  await dragEnded(page);

  const target = await trace(page, 'target');
  expect(target.x[0]!).toBeGreaterThan(12);
  expect(target.x[0]!).toBeLessThan(13);
  expect(target.y[0]!).toBeGreaterThan(1.5); // above the ledge's top
  await waitOnTarget(page, 1e-3, 30_000);
  await expect(page.getByTestId('readout-bounces')).toHaveText(/^1 \(floor at step \d+\)$/, {
    timeout: 15_000,
  });
  // One bounce marker, on the floor.
  await expect.poll(async () => (await findTrace(page, 'bounces'))?.y, { timeout: 15_000 }).toEqual([0]);
  expect(errors).toEqual([]);
});

test('the bouncing ball presets have no axe violations and name their bounces', async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page);
  await page.getByTestId('system-select').selectOption('bounce');
  for (const [preset, bounces] of [
    ['two-bounces', /^2 \(floor at step \d+, floor at step \d+\)$/],
    ['egg-cup', /^1 \(right wall at step \d+\)$/],
  ] as const) {
    await page.getByTestId('preset').selectOption(preset);
    await fullSpeed(page);
    await expect(page.getByTestId('readout-stop')).toHaveAttribute('data-stop', 'converged', {
      timeout: 30_000,
    });
    await expect(page.getByTestId('readout-bounces')).toHaveText(bounces, { timeout: 15_000 });
    const r = await new AxeBuilder({ page }).analyze();
    expect(r.violations.map((v) => `${v.id}: ${v.nodes[0]?.target.join(' ')}`)).toEqual([]);
  }
});

test('egg into a cup: the cup between the ledge and the wall is drawn and named, and the egg ends in it', async ({
  page,
}) => {
  test.setTimeout(120_000);
  const errors = await openApp(page, '/?preset=egg-cup');
  await fullSpeed(page);
  await expect(page.getByTestId('readout-stop')).toHaveAttribute('data-stop', 'converged', {
    timeout: 60_000,
  });
  // The cup's inside outlined: down the ledge's right side (x = 4.2), across the floor, up the wall (x = 5).
  await expect
    .poll(async () => (await findTrace(page, 'cup')) ?? null, { timeout: 15_000 })
    .toEqual({ name: 'cup', x: [4.2, 4.2, 5, 5], y: [1.2, 0, 0, 1.2] });
  // Its name written beside the mouth, on the chart.
  const label = await page.evaluate(() =>
    Array.from(document.querySelectorAll('[data-testid="main-chart"] text')).some(
      (t) => t.textContent === 'cup',
    ),
  );
  expect(label).toBe(true);
  // The header says it; the egg's arc ends in the cup, where the target is.
  await expect(page.getByTestId('subtitle')).toContainText('a cup between the ledge and the right wall');
  const arc = await trace(page, 'arc');
  const x = arc.x[arc.x.length - 1]!,
    y = arc.y[arc.y.length - 1]!;
  expect(x).toBeGreaterThan(4.2);
  expect(x).toBeLessThan(5);
  expect(y).toBeGreaterThan(0);
  expect(y).toBeLessThan(1.2);
  expect(errors).toEqual([]);
});
