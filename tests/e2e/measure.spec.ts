// Browser tests of the measuring tools (src/ui/measure/measureTools.ts) on the lecture: the ruler's
// length is the readout's miss (φ = miss² with one keyframe of weight 1), the probe's φ is the core's
// objective at that u, 1 − αλ at α = 0.01 is 1 − 0.01 · 162 = −0.62 for both eigen-directions (the
// Hessian is 162 I), the slider's GD path starts with the lecture's iteration 1, and the gradient's
// components flip sign every iteration.
import { expect, test } from '@playwright/test';
import { Problem } from '../../src/core/index.ts';
import { openApp } from './helpers.ts';

test('ruler, probe, step-size slider and gradient signs give the lecture’s numbers', async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page, '/?play=0');
  await page.getByTestId('measure-toggle').click();
  const ruler = page.getByTestId('ruler-distance');
  await expect(ruler).toHaveAttribute('data-distance', /\d/);
  const phi = Number(await page.getByTestId('readout-objective').textContent());
  expect(phi).toBeCloseTo(100.84, 6);
  expect(Number(await ruler.getAttribute('data-distance'))).toBeCloseTo(Math.sqrt(phi), 6);
  await expect(page.getByTestId('ruler-line')).toBeAttached();

  // The landscape (scrolled to, so the worker computes it): its Hessian gives the factors.
  await page.evaluate(() => document.getElementById('landscape-slot')?.scrollIntoView());
  const factors = page.getByTestId('alpha-factors');
  await expect(factors).toHaveAttribute('data-factors', /.+/, { timeout: 30_000 });
  const [f1, f2] = JSON.parse((await factors.getAttribute('data-factors')) ?? '[]') as number[];
  expect(f1).toBeCloseTo(1 - 0.01 * 162, 6);
  expect(f2).toBeCloseTo(1 - 0.01 * 162, 6);
  const path = JSON.parse(
    (await page.getByTestId('alpha-path').getAttribute('data-path')) ?? '[]',
  ) as number[][];
  expect(path[0]).toEqual([1, 40]);
  expect(path[1]![0]).toBeCloseTo(2.26, 9);
  expect(path[1]![1]).toBeCloseTo(38.704, 9);

  // The probe: a click on the landscape picks a u; its φ is the lecture's φ(u) = (9u₁ − 16)² + (9u₂ − 352.8)².
  const land = page.getByTestId('landscape');
  const box = await land.boundingBox();
  if (!box) throw new Error('no landscape');
  await land.click({ position: { x: box.width / 2, y: box.height / 2 } });
  const probe = page.getByTestId('probe-out');
  await expect(probe).toHaveAttribute('data-phi', /\d/);
  const u = JSON.parse((await probe.getAttribute('data-u')) ?? '[]') as number[];
  const expected = (9 * u[0]! - 16) ** 2 + (9 * u[1]! - 352.8) ** 2;
  expect(Number(await probe.getAttribute('data-phi'))).toBeCloseTo(expected, 6);
  await expect(page.getByTestId('probe-arc')).toBeAttached();

  // Four steps: dφ/du₁ is −126, 78.12, ... flipping sign each iteration (the factor −0.62).
  for (let i = 0; i < 4; i++) {
    await page.getByTestId('step').click();
    await expect(page.getByTestId('readout-iteration')).toHaveText(String(i + 1));
  }
  const signs = page.getByTestId('gradient-signs');
  await expect(signs).toContainText('iterations 0–4');
  await expect(signs).toContainText('dφ/du₁ − + − + −');
  const pts = JSON.parse((await signs.getAttribute('data-points')) ?? '[]') as number[][];
  expect(pts[0]).toEqual([0, -126, expect.closeTo(129.6, 9) as unknown as number]);
  expect(pts[1]![1]).toBeCloseTo(78.12, 9);
  expect(pts[1]![2]).toBeCloseTo(-80.352, 9);
});

// More than two controls (god forces: the throw and a push at every step): the landscape is a slice
// through the current iterate, u = origin + a d1 + b d2. A click gives that u; its φ is the core's, the
// slider's factors are the slice's Hessian's, and the GD path (in all the controls) is drawn projected.
test('on a slice (god forces) the probe and the step-size path work in all the controls', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await openApp(page, '/?preset=god-forces&play=0');
  await page.getByTestId('step').click();
  await expect(page.getByTestId('readout-iteration')).toHaveText('1');
  await page.getByTestId('measure-toggle').click();
  await page.evaluate(() => document.getElementById('landscape-slot')?.scrollIntoView());
  const factors = page.getByTestId('alpha-factors');
  await expect(factors).toHaveAttribute('data-factors', /.+/, { timeout: 30_000 });
  await expect(factors).toContainText('In the slice (d1, d2)');
  await expect
    .poll(() => page.evaluate(() => window.__stc.app.store.landscape?.plane?.d1.length ?? 0))
    .toBeGreaterThan(2);
  const slice = await page.evaluate(() => {
    const l = window.__stc.app.store.landscape!;
    const [f1, f2] = JSON.parse(
      document.querySelector('[data-testid="alpha-factors"]')!.getAttribute('data-factors')!,
    ) as number[];
    return {
      l1: l.hessian!.lambda1,
      l2: l.hessian!.lambda2,
      f1,
      f2,
      alpha: Number((document.querySelector('[data-testid="alpha-slider"]') as HTMLInputElement).value),
    };
  });
  expect(slice.f1).toBeCloseTo(1 - slice.alpha * slice.l1, 9);
  expect(slice.f2).toBeCloseTo(1 - slice.alpha * slice.l2, 9);
  await expect(page.getByTestId('alpha-path')).toBeAttached();

  // The card's scroll may come after the landscape's: the click scrolls the chart into view itself.
  const land = page.getByTestId('landscape');
  const box = await land.boundingBox();
  if (!box) throw new Error('no landscape');
  await land.click({ position: { x: box.width / 2, y: box.height / 2 } });
  const probe = page.getByTestId('probe-out');
  await expect(probe).toHaveAttribute('data-phi', /\d/);
  await expect(probe).toContainText('in the slice');
  const state = await page.evaluate(() => ({
    u: JSON.parse(document.querySelector('[data-testid="probe-out"]')!.getAttribute('data-u')!) as number[],
    phi: Number(document.querySelector('[data-testid="probe-out"]')!.getAttribute('data-phi')),
    scenario: window.__stc.state().scenario,
  }));
  const p = new Problem(state.scenario);
  expect(state.u.length).toBe(p.nu);
  expect(p.nu).toBeGreaterThan(2);
  expect(state.phi).toBeCloseTo(p.value(Float64Array.from(state.u)), 6);
  await expect(page.getByTestId('probe-arc')).toBeAttached();
  await expect(page.getByTestId('probe-point')).toBeAttached();
});
