// The discontinuity lab in Chromium (issue 11 §3): opened by its button, it draws phi along a line
// through the current iterate with three slopes. On the lecture phi is a parabola along any line and
// the three slopes agree to round-off (the chart's data is read back: each slope segment's customdata
// is its dphi/ds). axe finds no violation with the lab open. Screenshots at three sizes for review
// (written to test-results/, viewed by the developer). Every wait is a bounded condition.
import AxeBuilder from '@axe-core/playwright';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { openApp } from './helpers.ts';

interface LabTrace {
  uid: string;
  x: (number | null)[];
  y: (number | null)[];
  customdata: (number | null)[];
}

/** The lab chart's traces as Plotly holds them, by uid (phi, adjoint slope, forward slope, fd slope, …). */
async function labTraces(page: Page): Promise<Record<string, LabTrace>> {
  return page.evaluate(() => {
    const gd = document.querySelector('[data-testid="lab-chart"]') as HTMLElement & {
      data?: {
        uid?: string;
        x?: ArrayLike<unknown>;
        y?: ArrayLike<unknown>;
        customdata?: ArrayLike<unknown>;
      }[];
    };
    const out: Record<string, LabTrace> = {};
    for (const t of gd.data ?? []) {
      const num = (v: unknown): number | null => (v === null || v === undefined ? null : Number(v));
      out[t.uid ?? ''] = {
        uid: t.uid ?? '',
        x: Array.from(t.x ?? [], num),
        y: Array.from(t.y ?? [], num),
        customdata: Array.from(t.customdata ?? [], num),
      };
    }
    return out;
  });
}

/** Slopes of the segments of one slope trace (one per sample), from its customdata. */
function slopes(t: LabTrace): number[] {
  return t.customdata.filter((_, k) => k % 3 === 0).map(Number);
}

async function openLab(page: Page): Promise<void> {
  await page.getByTestId('lab-toggle').click();
  await expect(page.getByTestId('discontinuity-lab')).toBeVisible();
  await expect(page.getByTestId('lab-toggle')).toHaveAttribute('aria-pressed', 'true');
  await page.waitForFunction(
    () =>
      ((document.querySelector('[data-testid="lab-chart"]') as { data?: unknown[] } | null)?.data ?? [])
        .length > 0,
    undefined,
    { timeout: 30_000 },
  );
}

test('lecture: the lab shows phi along the gradient, a parabola, with the three slopes agreeing', async ({
  page,
}) => {
  const errors = await openApp(page, '/?play=0');
  await openLab(page);
  // Paused at iteration 0: u0 = (1, 40), |g| = |(-126, 129.6)| = 180.75; phi(s) = 100.84 + |g| s + 81 s².
  const norm = Math.hypot(126, 129.6);
  let t: Record<string, LabTrace> = {};
  await expect
    .poll(
      async () => {
        t = await labTraces(page);
        return t['phi']?.x.length ?? 0;
      },
      { timeout: 20_000 },
    )
    .toBe(41);
  const phi = t['phi']!;
  phi.x.forEach((s, k) => {
    expect(phi.y[k]).toBeCloseTo(100.84 + norm * s! + 81 * s! * s!, 6);
  });
  const adjoint = slopes(t['adjoint slope']!);
  const forward = slopes(t['forward slope']!);
  const fd = slopes(t['fd slope']!);
  expect(adjoint.length).toBe(41);
  adjoint.forEach((a, k) => {
    const exact = norm + 162 * phi.x[k]!;
    const scale = Math.max(1, Math.abs(exact));
    expect(Math.abs(a - exact) / scale).toBeLessThan(1e-6);
    expect(Math.abs(forward[k]! - a) / scale).toBeLessThan(1e-6);
    expect(Math.abs(fd[k]! - a) / scale).toBeLessThan(1e-6);
  });
  // The current iterate at s = 0, no contact changes on the point mass.
  expect(t['current']!.x).toEqual([0]);
  expect(t['current']!.y[0]).toBeCloseTo(100.84, 8);
  expect(t['contact change']!.x).toEqual([]);
  await expect(page.getByTestId('lab-summary')).toContainText('three slopes agree on this stretch');
  await expect(page.getByTestId('lab-summary')).toContainText('no contacts');
  await expect(page.getByTestId('lab-caption')).toContainText('iteration 0');

  // Along one control: v0y alone, slope 129.6 at s = 0.
  await page.getByTestId('lab-direction').selectOption('control-1');
  await expect
    .poll(async () => (await labTraces(page))['phi']?.y[20] ?? NaN, { timeout: 20_000 })
    .toBeCloseTo(100.84, 8);
  await expect
    .poll(
      async () => {
        const t = (await labTraces(page))['adjoint slope'];
        return t ? (slopes(t)[20] ?? NaN) : NaN;
      },
      { timeout: 20_000 },
    )
    .toBeCloseTo(129.6, 6);
  await expect(page.getByTestId('lab-caption')).toContainText('along v0y alone');

  // Wider doubles the range; a step moves the slice to iteration 1 (phi0 = 38.762896).
  const range = async (): Promise<number> => {
    const x = (await labTraces(page))['phi']?.x ?? [];
    return (x[x.length - 1] ?? 0) - (x[0] ?? 0);
  };
  const before = await range();
  await page.getByTestId('lab-wider').click();
  await expect.poll(range, { timeout: 20_000 }).toBeCloseTo(2 * before, 6);
  await page.getByTestId('step').click();
  await expect
    .poll(async () => (await labTraces(page))['current']?.y[0] ?? NaN, { timeout: 20_000 })
    .toBeCloseTo(38.762896, 6);
  await expect(page.getByTestId('lab-caption')).toContainText('iteration 1');

  // Closing hides it.
  await page.getByTestId('lab-toggle').click();
  await expect(page.getByTestId('discontinuity-lab')).toBeHidden();
  expect(errors).toEqual([]);
});

/** Whether the bouncing ball's presets are in the menu (the `bounce` system is merged separately). */
test('bounce: the lab marks a contact change, and the three slopes agree away from it (time of impact)', async ({
  page,
}) => {
  // The bank shot's initial guess (thrown level at 4 m/s from 4 m up): along the gradient the lab's
  // automatic range reaches a throw that bounces twice before the keyframe, so the count changes
  // (2 -> 1 as s grows) and phi jumps there; away from it the three slopes agree.
  const errors = await openApp(page, '/?play=0');
  // The preset menu lists the chosen system's presets: the bank shot is the bouncing ball's.
  await page.getByTestId('system-select').selectOption('bounce');
  await page.getByTestId('preset').selectOption('bank-shot');
  await openLab(page);
  const changes = async (): Promise<number> => (await labTraces(page))['contact change']?.x.length ?? 0;
  await expect.poll(changes, { timeout: 20_000 }).toBeGreaterThanOrEqual(2);
  const t = await labTraces(page);
  const mark = t['contact change']!;
  expect(mark.x[0]).toBe(mark.x[1]);
  expect(mark.y[1]! - mark.y[0]!).toBeGreaterThan(0);
  await expect(page.getByTestId('lab-summary')).toContainText(
    /φ (jumps (up )?|drops )by .* where a bounce (dis)?appears/,
  );
  await expect(page.getByTestId('lab-summary')).toContainText('three slopes agree');
  const phiSamples = t['phi']!.x.filter((s): s is number => s !== null);
  const adjoint = slopes(t['adjoint slope']!);
  const fd = slopes(t['fd slope']!);
  const straddles = new Set(t['fd straddles']!.x);
  let compared = 0;
  adjoint.forEach((a, k) => {
    if (straddles.has(phiSamples[k]!)) return;
    compared++;
    expect(Math.abs(fd[k]! - a)).toBeLessThan(1e-4 * Math.max(1, Math.abs(a)));
  });
  expect(compared).toBeGreaterThan(30);
  expect(errors).toEqual([]);
});

test('bounce, naive contacts: the adjoint disagrees with FD of the motion; the check says why', async ({
  page,
}) => {
  await openApp(page, '/?play=0');
  // The preset menu lists the chosen system's presets: the bank shot is the bouncing ball's.
  await page.getByTestId('system-select').selectOption('bounce');
  await page.getByTestId('preset').selectOption('bank-shot');
  const s = await page.evaluate(() => window.__stc.state().scenario);
  s.params = { ...s.params, contact: 'naive' };
  // Only the hash differs from the page's address: a same-document navigation, no reload, so the
  // page is ready at once with the bank shot still shown. Wait for the link's scenario itself.
  const errors = await openApp(page, `/?play=0#scenario=${encodeURIComponent(JSON.stringify(s))}`);
  await expect
    .poll(() => page.evaluate(() => window.__stc.state().scenario.params.contact), { timeout: 20_000 })
    .toBe('naive');
  await openLab(page);
  await expect(page.getByTestId('lab-summary')).toContainText(
    'the naive contact gradient is the derivative of a different simulation',
    { timeout: 20_000 },
  );
  await expect(page.getByTestId('gradient-check')).toHaveAttribute('data-case', 'naive-contacts', {
    timeout: 20_000,
  });
  await expect(page.getByTestId('gradient-check')).toContainText('naive contact mode');
  expect(errors).toEqual([]);
});

test('many controls: a control number is validated where it is typed', async ({ page }) => {
  const errors = await openApp(page, '/?play=0');
  await page.getByTestId('preset').selectOption('god-forces');
  await openLab(page);
  await page.getByTestId('lab-direction').selectOption('control');
  const field = page.getByTestId('lab-control');
  await field.fill('0');
  await expect(page.getByTestId('lab-control-error')).toContainText('whole number from 1 to');
  await expect(field).toHaveAttribute('aria-invalid', 'true');
  await field.fill('2');
  await expect(page.getByTestId('lab-control-error')).toBeHidden();
  await expect(page.getByTestId('lab-caption')).toContainText('along v0y alone', { timeout: 20_000 });
  expect(errors).toEqual([]);
});

test('axe: no violations with the lab open, full page and presentation mode', async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page, '/?play=0');
  await openLab(page);
  await expect(page.getByTestId('lab-summary')).toContainText('agree', { timeout: 20_000 });
  const full = await new AxeBuilder({ page }).analyze();
  expect(full.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)).toEqual(
    [],
  );
  await page.getByTestId('present-toggle').click();
  await expect(page.locator('html')).toHaveAttribute('data-present-view', 'lab');
  await expect(page.getByTestId('discontinuity-lab')).toBeVisible();
  const present = await new AxeBuilder({ page }).analyze();
  expect(
    present.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`),
  ).toEqual([]);
  // Its Close button gives the chart back; the button under the chart opens it again.
  await page.getByTestId('lab-close').click();
  await expect(page.locator('html')).not.toHaveAttribute('data-present-view', 'lab');
  await expect(page.getByTestId('lab-toggle')).toHaveAttribute('aria-pressed', 'false');
  await expect(page.getByTestId('lab-toggle')).toBeFocused();
  await page.getByTestId('lab-toggle').click();
  await expect(page.locator('html')).toHaveAttribute('data-present-view', 'lab');
  // The Landscape tab takes the chart's place instead; the lab closes.
  await page.getByTestId('landscape-toggle').click();
  await expect(page.getByTestId('lab-toggle')).toHaveAttribute('aria-pressed', 'false');
  await expect(page.locator('html')).toHaveAttribute('data-present-view', 'landscape');
});

for (const [w, h] of [
  [1280, 720],
  [1024, 768],
  [390, 844],
] as const) {
  test(`screenshot of the lab at ${w}×${h}`, async ({ page }, info) => {
    await page.setViewportSize({ width: w, height: h });
    await openApp(page, '/?play=0');
    await openLab(page);
    await expect(page.getByTestId('lab-summary')).toContainText('agree', { timeout: 20_000 });
    await page.getByTestId('discontinuity-lab').scrollIntoViewIfNeeded();
    await page.getByTestId('discontinuity-lab').screenshot({ path: info.outputPath(`lab-${w}x${h}.png`) });
    await page.getByTestId('present-toggle').click();
    await expect(page.locator('html')).toHaveAttribute('data-present-view', 'lab');
    await page.screenshot({ path: info.outputPath(`lab-present-${w}x${h}.png`) });
  });
}
