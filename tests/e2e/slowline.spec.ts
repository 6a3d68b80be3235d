// Browser test of "a slow worker is not a dead one" (docs/architecture.md, Limits and failure
// behaviour): on the largest evaluation LIMITS accepts, Gauss-Newton's iterations take seconds, the
// worker sends `progress` from inside them, and the page says "slow, not stuck" with the time and its
// measure of one evaluation instead of restarting the worker; the run then goes on with new iterates
// from the same worker. Every wait is for a condition, with a bound (no fixed sleeps).
import { expect, test } from '@playwright/test';
import { LIMITS, presetById, runSize, validateProblem } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import { stcState } from './helpers.ts';

/** The whip at M = 16 with the most steps LIMITS.maxEvaluationStates allows (N = 98,483), Gauss-Newton. */
function biggestWhip(): Scenario {
  const s = presetById('rope-whip')!.scenario();
  s.params = { ...s.params, particles: 16 };
  s.steps = 100;
  const nx = runSize(s).evaluationStates / (s.steps + 1);
  s.steps = Math.floor(LIMITS.maxEvaluationStates / nx) - 1;
  s.keyframes = s.keyframes.map((k) => ({ ...k, step: s.steps }));
  s.optimizer = { ...s.optimizer, method: 'gauss-newton', maxIterations: 1000 };
  expect(validateProblem(s)).toEqual([]);
  return s;
}

test('the largest rope: "slow, not stuck" while an iteration takes seconds, then new iterates, no restart', async ({
  page,
}) => {
  test.setTimeout(180_000);
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  const scenario = biggestWhip();
  await page.goto(`/#scenario=${encodeURIComponent(JSON.stringify(scenario))}`);
  const status = page.getByTestId('worker-status');
  // The line lies over the page: it does not move the chart and the panels under the pointer. When it
  // is first shown (it goes again with the next iterate), where the content starts is measured with
  // it and, hidden for the measurement only, without it.
  await page.evaluate(() => {
    type Shown = { withLine: number; without: number; bottom: number; right: number };
    const w = window as unknown as { __slowShown: Shown | null };
    w.__slowShown = null;
    const line = document.querySelector<HTMLElement>('[data-testid="worker-status"]')!;
    const content = document.querySelector('main.layout')!;
    new MutationObserver(() => {
      if (line.hidden || w.__slowShown) return;
      const r = line.getBoundingClientRect();
      const withLine = content.getBoundingClientRect().top;
      line.hidden = true;
      const without = content.getBoundingClientRect().top;
      line.hidden = false;
      w.__slowShown = { withLine, without, bottom: r.bottom, right: r.right };
    }).observe(line, { attributes: true, attributeFilter: ['hidden'] });
  });
  // The line, with how long the worker has been at it and its measure of one evaluation.
  await expect(status).toContainText(
    /The solver is slow on this problem, not stuck: working for \d+(\.\d)? s without a new iterate \(one evaluation takes about \d+(\.\d)? s\)\. It keeps going; fewer steps or bodies run faster\./,
    { timeout: 120_000 },
  );
  const slow = await stcState(page);
  const shown = await page.evaluate(
    () =>
      (
        window as unknown as {
          __slowShown: { withLine: number; without: number; bottom: number; right: number } | null;
        }
      ).__slowShown,
  );
  expect(shown).not.toBeNull();
  expect(shown!.withLine).toBe(shown!.without);
  // On screen, whole.
  const vp = page.viewportSize()!;
  expect(shown!.bottom).toBeLessThanOrEqual(vp.height);
  expect(shown!.right).toBeLessThanOrEqual(vp.width);
  // Slow, not stuck: a later iterate arrives from the same worker (never restarted meanwhile).
  await expect
    .poll(
      async () => {
        const s = await stcState(page);
        return s.workersStarted === 1 && s.iteration !== null && s.iteration > (slow.iteration ?? 0);
      },
      { timeout: 120_000 },
    )
    .toBe(true);
  expect((await stcState(page)).workersStarted).toBe(1);
  expect(errors).toEqual([]);
});
