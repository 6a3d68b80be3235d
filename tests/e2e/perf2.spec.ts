// Browser tests of long runs (issue 9 §4): at N = 100,000 the worker sends a thinned trajectory (the
// states the chart draws and the table reads, src/worker/frameTrajectory.ts), and the app still draws the
// arc through the keyframe's exact state, labels the drawn points with their true steps, shows the
// table's rows, and converges a dragged target.
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { lectureScenario } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import { chartDrawn, fullSpeed, openApp, targetCenter } from './helpers.ts';

const STEPS = 100_000;
const KEY = 50_000;

/** The lecture over 10 s in 100,000 steps, aiming at (3, 1) at step 50,000. */
const scenario: Scenario = {
  ...lectureScenario(),
  name: 'long run',
  steps: STEPS,
  dt: 1e-4,
  keyframes: [{ step: KEY, position: [3, 1], velocity: null, weight: 1 }],
  optimizer: { ...lectureScenario().optimizer, method: 'gd-line-search', maxIterations: 100_000 },
};

interface Shown {
  steps: number | null;
  states: number;
  /** The frame's state at the keyframe's step, and the drawn arc's point labelled with that step. */
  frameAtKey: [number, number] | null;
  arcAtKey: [number, number] | null;
  arcSteps: number[];
  residual: (number | null)[];
  target: [number, number];
}

async function shown(page: Page): Promise<Shown> {
  await chartDrawn(page);
  return page.evaluate((key) => {
    const f = window.__stc.app.store.frame!;
    const steps = f.trajectorySteps ?? null;
    const j = steps ? steps.indexOf(key) : key;
    const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
      data: { name?: string; x: number[]; y: number[]; customdata?: number[] }[];
    };
    const arc = gd.data.find((t) => t.name === 'arc')!;
    const a = (arc.customdata ?? []).indexOf(key);
    const residual = gd.data.find((t) => t.name === 'residual')!;
    const target = gd.data.find((t) => t.name === 'target')!;
    return {
      steps: steps ? steps.length : null,
      states: f.trajectory.length / 4,
      frameAtKey: j >= 0 ? [f.trajectory[4 * j]!, f.trajectory[4 * j + 1]!] : null,
      arcAtKey: a >= 0 ? [arc.x[a]!, arc.y[a]!] : null,
      arcSteps: Array.from(arc.customdata ?? []),
      residual: [residual.x[0] ?? null, residual.y[0] ?? null],
      target: [target.x[0]!, target.y[0]!],
    };
  }, KEY);
}

test('at N = 100,000 the frame is thinned, and the arc, residual and table read the exact states', async ({
  page,
}) => {
  test.setTimeout(120_000);
  const errors = await openApp(page, `/#scenario=${encodeURIComponent(JSON.stringify(scenario))}`);
  await expect.poll(async () => (await shown(page)).steps, { timeout: 30_000 }).not.toBeNull();
  const s = await shown(page);
  // ~1,000-2,100 states of 100,001 (the worker's budget is 2,048 plus the kept steps).
  expect(s.steps).toBe(s.states);
  expect(s.states).toBeGreaterThan(500);
  expect(s.states).toBeLessThan(2200);
  // The arc passes through the keyframe step's own state, labelled with its step, and the residual
  // starts there; the drawn steps are true timesteps, ascending, from 0 to N.
  expect(s.frameAtKey).not.toBeNull();
  expect(s.arcAtKey).toEqual(s.frameAtKey);
  expect(s.residual).toEqual(s.frameAtKey);
  expect(s.arcSteps[0]).toBe(0);
  expect(s.arcSteps.at(-1)).toBe(STEPS);
  for (let i = 1; i < s.arcSteps.length; i++) expect(s.arcSteps[i]!).toBeGreaterThan(s.arcSteps[i - 1]!);
  // The table (built once on screen, which asks the worker for its rows) shows the states of its
  // steps 0.. as numbers: the thinned frame holds them. Row 2 is ypos; step 1's is 40 m/s · 1e-4 s.
  const table = page.getByTestId('sensitivity-table');
  await table.scrollIntoViewIfNeeded();
  // Each cell of the ypos row equals the drawn frame's state at that step (8 digits), read together.
  await expect
    .poll(
      () =>
        page.evaluate(() => {
          const f = window.__stc.app.store.frame!;
          // The step columns (the gradient and objective columns carry no step).
          const cells = [
            ...document.querySelectorAll(
              '[data-testid="sensitivity-table"] tbody tr:nth-child(2) td[data-step]',
            ),
          ];
          let worst = cells.length > 3 ? 0 : Infinity;
          for (const td of cells) {
            const step = Number((td as HTMLElement).dataset.step);
            const j = f.trajectorySteps ? f.trajectorySteps.indexOf(step) : step;
            const want = j >= 0 ? f.trajectory[4 * j + 1]! : NaN;
            worst = Math.max(
              worst,
              Math.abs(Number(td.textContent) - want) / Math.max(1e-12, Math.abs(want)),
            );
          }
          return worst;
        }),
      { timeout: 30_000, message: 'largest relative difference of a ypos cell from the frame state' },
    )
    .toBeLessThan(1e-7);
  expect(errors).toEqual([]);
});

test('at N = 100,000 a dragged target is reached: the arc point at its step comes onto it', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await openApp(page, `/#scenario=${encodeURIComponent(JSON.stringify(scenario))}`);
  await fullSpeed(page);
  await expect.poll(async () => (await shown(page)).arcAtKey !== null, { timeout: 30_000 }).toBe(true);
  const c = await targetCenter(page);
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  await page.mouse.move(c.x + 40, c.y - 30, { steps: 5 });
  await page.mouse.up();
  // The new target is held by the scenario and the drawn arc meets it at the keyframe's step (to 1 mm).
  await expect
    .poll(
      async () => {
        const s = await shown(page);
        if (!s.arcAtKey) return Infinity;
        return Math.hypot(s.arcAtKey[0] - s.target[0], s.arcAtKey[1] - s.target[1]);
      },
      { timeout: 60_000, message: 'distance from the arc at step 50,000 to the dragged target, in m' },
    )
    .toBeLessThan(1e-3);
  const s = await shown(page);
  expect(Math.hypot(s.target[0] - 3, s.target[1] - 1)).toBeGreaterThan(0.05);
});
