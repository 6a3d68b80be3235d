// Browser tests of "nothing lost when the worker fails": on the rope at M = 32, N = 1,000 with god
// forces (64,000 controls, so a streaming run's frames carry only some of them) the page holds the
// worker's checkpoint of every control, and a worker killed mid-run is replaced by one that resumes
// from it, not from the initial guess. And a malformed message from the worker is a worker fault
// (the status line says so, a fresh worker starts), never an exception in the page.
// Every wait is for a condition, with a bound (no fixed sleeps).
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { PRESETS, Problem } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import { fullSpeed, openApp } from './helpers.ts';

interface State {
  runId: number;
  frameRunId: number | null;
  iteration: number | null;
  objective: number | null;
  stop: string | null;
  workersStarted: number;
  workerStatus: string;
  checkpoint: { runId: number; iteration: number; objective: number; count: number } | null;
}

const state = (page: Page): Promise<State> => page.evaluate(() => window.__stc.state());

const link = (s: unknown): string => `/#scenario=${encodeURIComponent(JSON.stringify(s))}`;

/** The hang preset at M = 32 particles and N = 1,000 steps, its targets on the middle particle. */
function bigHang(): Scenario {
  const hang = PRESETS.find((p) => p.id === 'rope-hang')!.scenario();
  return {
    ...hang,
    steps: 1000,
    params: { ...hang.params, particles: 32 },
    keyframes: [250, 500, 750, 1000].map((step) => ({ ...hang.keyframes[0]!, step, body: 15 })),
    // The preset's L-BFGS keeps iterating for the whole test (its steps here promise less than
    // round-off at times and still gain it), so there is a run to kill mid-run.
    optimizer: { ...hang.optimizer, maxIterations: 100_000 },
  };
}

test('killed mid-run on the rope at M = 32, N = 1,000: the fresh worker resumes from the checkpoint', async ({
  page,
}) => {
  test.setTimeout(120_000);
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(link(bigHang()));
  // Its first frame takes a few of the rope's evaluations (64,000 controls): longer than openApp waits.
  await expect(page.getByTestId('readout-iteration')).not.toHaveText('–', { timeout: 30_000 });
  await fullSpeed(page);
  // phi at the initial guess, where a restart without a full copy of the controls would begin.
  const cold = new Problem(bigHang());
  const initialObjective = cold.value(cold.initialControls());
  // A checkpoint of an iterate below the start (every 3 s while the run streams).
  await expect
    .poll(async () => (await state(page)).checkpoint?.objective ?? Infinity, { timeout: 60_000 })
    .toBeLessThan(initialObjective);
  const killed = await page.evaluate(() => {
    const stc = window.__stc;
    stc.faults.terminateWorker();
    return stc.state();
  });
  const checkpoint = killed.checkpoint!;
  expect(checkpoint.count).toBe(64_000);
  expect(killed.stop).toBeNull();
  expect(checkpoint.objective).toBeLessThan(initialObjective);
  // The watchdog notices the silence (3 s) and a fresh worker starts a new run from the checkpoint.
  await expect
    .poll(
      async () => {
        const s = await state(page);
        return s.workersStarted === 2 && s.frameRunId !== null && s.frameRunId > killed.runId;
      },
      { timeout: 30_000 },
    )
    .toBe(true);
  const resumed = await state(page);
  expect(resumed.objective!).toBeLessThanOrEqual(checkpoint.objective);
  await expect(page.getByTestId('worker-status')).toContainText(
    `resumes from its last checkpoint (iteration ${checkpoint.iteration})`,
  );
  expect(errors).toEqual([]);
});

test('a null message from the worker is a worker fault: the status says so, a fresh worker runs', async ({
  page,
}) => {
  const errors = await openApp(page);
  await fullSpeed(page);
  const good = await state(page);
  // Each malformed kind is a unit test (workerCheckpoint.test.ts); here the page's reaction to one.
  await page.evaluate(() => window.__stc.faults.receiveRaw(null));
  await expect(page.getByTestId('worker-status')).toContainText(
    'The solver sent a malformed message (the message is null); a fresh one was started',
  );
  expect((await state(page)).workersStarted).toBe(good.workersStarted + 1);
  // The fresh worker runs: a frame of a newer run arrives.
  await expect
    .poll(async () => {
      const s = await state(page);
      return s.frameRunId !== null && s.frameRunId > good.runId;
    })
    .toBe(true);
  await expect(page.getByTestId('banner')).toBeHidden();
  expect(errors).toEqual([]);
});
