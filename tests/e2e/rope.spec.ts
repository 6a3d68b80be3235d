// Browser tests of the rope (issue 12) in Chromium: the whip preset opened from a link draws the rope
// as a chain of 16 particles at the time slider's timestep with ghost chains and the tip's trail; the
// slider and Play move the timestep; dragging the tip's keyframe converges while the pointer is held;
// no axe violations. Every wait is a bounded condition.
import AxeBuilder from '@axe-core/playwright';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { presetById } from '../../src/core/index.ts';
import { fullSpeed, openApp, toPixels, findTrace, trace, traces } from './helpers.ts';

const whip = (): unknown => ({ version: 2, ...presetById('rope-whip')!.scenario() });
/**
 * The whip solved by Gauss-Newton (issue 12 allows "L-BFGS or Gauss-Newton" for the drag). L-BFGS stalls
 * in about 1 drag in 10 (a Node emulation of this drag, 10 retargets 0-5 iterations apart: 20 of 200) when a retarget puts the hand almost
 * onto particle 2: the spring between them, of length ~1e-10 m, turns its direction for tiny changes, a
 * well too narrow for its line search; Gauss-Newton's step from the linearised trajectory gets out of
 * it (0 of 200).
 */
const whipGaussNewton = (): unknown => {
  const s = presetById('rope-whip')!.scenario();
  return { version: 2, ...s, optimizer: { ...s.optimizer, method: 'gauss-newton' } };
};
const link = (s: unknown): string => `/#scenario=${encodeURIComponent(JSON.stringify(s))}`;

interface RopeState {
  /** Whether the shown frame is the current run's (not a superseded run's, drawn during a drag). */
  current: boolean;
  objective: number | null;
  stop: string | null;
  iteration: number | null;
  targets: { step: number; x: number; y: number }[];
  system: string;
}

async function ropeState(page: Page): Promise<RopeState> {
  return page.evaluate(() => {
    const s = window.__stc.state();
    return {
      current: s.current,
      objective: s.objective,
      stop: s.stop,
      iteration: s.iteration,
      targets: s.targets,
      system: s.scenario.system,
    };
  });
}

test.describe('the rope', () => {
  test('the whip preset: a chain of 16 particles at the slider’s timestep, ghosts, the tip’s trail; Play runs the motion', async ({
    page,
  }) => {
    const errors = await openApp(page, link(whip()));
    await expect.poll(async () => (await ropeState(page)).system, { timeout: 10_000 }).toBe('rope');
    // The run converges (L-BFGS, about 20 iterations).
    await expect.poll(async () => (await ropeState(page)).stop, { timeout: 30_000 }).toBe('converged');
    const slider = page.getByTestId('time-slider');
    await expect(slider).toBeVisible();
    // Before any choice the slider shows the keyframe's step, 120, where the tip meets (2.5, 0.5).
    await expect(page.getByTestId('time-label')).toHaveText('step 120 of 120 · t = 1.2 s');
    await expect
      .poll(async () => {
        const chain = await findTrace(page, 'chain');
        return (
          chain !== undefined &&
          chain.x.length === 16 &&
          Math.hypot(chain.x[15]! - 2.5, chain.y[15]! - 0.5) < 1e-3
        );
      })
      .toBe(true);
    const ghosts = await trace(page, 'chain-ghosts');
    expect(ghosts.x.filter((v) => v === null)).toHaveLength(4); // steps 0, 30, 60, 90
    // The tip's trail over time is the arc: 121 points ending on the target.
    const arc = await trace(page, 'arc');
    expect(arc.x.length).toBe(121);
    // Step 0: the rope hangs straight down from the hand at the origin.
    await page.getByTestId('time-step').fill('0');
    await expect(page.getByTestId('time-label')).toHaveText('step 0 of 120 · t = 0 s');
    await expect
      .poll(async () => {
        const chain = await findTrace(page, 'chain');
        return (
          chain !== undefined &&
          chain.x.every((v) => v !== null && Math.abs(v) < 1e-9) &&
          Math.abs(chain.y[15]! + 4.534) < 1e-9
        );
      })
      .toBe(true);
    // Play runs the motion at its own speed (1.2 s) and stops at step 120.
    await page.getByTestId('time-play').click();
    await expect(page.getByTestId('time-play')).toHaveText('Pause motion');
    await expect(page.getByTestId('time-label')).toHaveText('step 120 of 120 · t = 1.2 s', {
      timeout: 15_000,
    });
    await expect(page.getByTestId('time-play')).toHaveText('Play motion');
    expect(errors).toEqual([]);
  });

  test('dragging the tip’s keyframe: the run converges while the pointer is held', async ({ page }) => {
    const errors = await openApp(page, link(whipGaussNewton()));
    // Gauss-Newton needs ~120 iterations from the hanging rope (L-BFGS 18): at the slider's default 2 it/s
    // that is a minute, so run at full speed (drags run at full speed anyway).
    await fullSpeed(page);
    await expect.poll(async () => (await ropeState(page)).stop, { timeout: 30_000 }).toBe('converged');
    const before = (await ropeState(page)).targets[0]!;
    expect([before.x, before.y]).toEqual([2.5, 0.5]);
    const from = await toPixels(page, 2.5, 0.5);
    const to = await toPixels(page, 2.2, 0.9);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    for (let k = 1; k <= 10; k++)
      await page.mouse.move(from.x + ((to.x - from.x) * k) / 10, from.y + ((to.y - from.y) * k) / 10);
    // Held still, not released: the target moved and the tip reaches it (phi < 1e-6, 1 mm), in the
    // current run's own frame (a superseded run's is for a target one move old).
    await expect
      .poll(
        async () => {
          const s = await ropeState(page);
          const t = s.targets[0]!;
          return (
            Math.hypot(t.x - before.x, t.y - before.y) > 0.2 &&
            s.current &&
            s.objective !== null &&
            s.objective < 1e-6
          );
        },
        { timeout: 30_000 },
      )
      .toBe(true);
    await page.mouse.up();
    // The drawn rope's tip (the chain at the keyframe's step) is on the target where it was let go.
    await expect
      .poll(
        async () => {
          const chain = await findTrace(page, 'chain');
          if (!chain) return NaN;
          const held = (await ropeState(page)).targets[0]!;
          return Math.hypot(chain.x[15]! - held.x, chain.y[15]! - held.y);
        },
        { timeout: 20_000 },
      )
      .toBeLessThan(1e-3);
    expect(errors).toEqual([]);
  });

  test('no accessibility violations with the rope and its time slider', async ({ page }) => {
    await openApp(page, link(whip()));
    await expect(page.getByTestId('time-slider')).toBeVisible({ timeout: 15_000 });
    expect((await traces(page)).some((t) => t.name === 'chain')).toBe(true);
    const result = await new AxeBuilder({ page }).analyze();
    expect(result.violations.map((v) => v.id)).toEqual([]);
  });
});
