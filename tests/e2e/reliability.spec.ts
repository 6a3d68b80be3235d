// Browser tests of reliability (issue 10): a killed, throwing or stalled solver worker is noticed and
// replaced and the app resumes; no restart loop; failure banners clear; an overflowing scenario does not
// break the view; hostile files and links give short messages; the content security policy is in force
// with no violation on any preset; Export CSV never pairs a new scenario with an old run's controls.
// Every wait is for a condition, with a bound (no fixed sleeps).
import { expect, test } from '@playwright/test';
import type { Page, Worker } from '@playwright/test';
import { PRESETS, lectureScenario } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import { fullSpeed, openApp, targetCenter, waitOnTarget } from './helpers.ts';

interface State {
  runId: number;
  iteration: number | null;
  objective: number | null;
  controls: number[];
  stop: string | null;
  workersStarted: number;
  workerStatus: string;
  workerProblem: string;
  scenario: Scenario;
}

const state = (page: Page): Promise<State> => page.evaluate(() => window.__stc.state());

/** The policy index.html ships (issue 10 §4). */
const POLICY =
  "default-src 'self'; script-src 'self'; worker-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; connect-src 'self'; object-src 'none'; base-uri 'none'; form-action 'none'";

/** Drags the target by (dx, dy) px in small moves, releases, and waits until the arc is on it. */
async function dragConverges(page: Page, dx: number, dy: number): Promise<void> {
  const c = await targetCenter(page);
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(c.x + (dx * i) / 10, c.y + (dy * i) / 10);
  await page.mouse.up();
  // Pointer moves are handed on once per animation frame: the scenario follows within a frame or two.
  await expect.poll(async () => (await state(page)).scenario.keyframes[0]!.position).not.toEqual([16, 0]);
  await waitOnTarget(page, 1e-3, 20_000);
}

/** The newest solver worker of the page (Playwright's handle to run code inside it). */
async function solverWorker(page: Page, started: number): Promise<Worker> {
  await expect.poll(async () => (await state(page)).workersStarted, { timeout: 10_000 }).toBe(started);
  await expect.poll(() => page.workers().length, { timeout: 10_000 }).toBeGreaterThan(0);
  return page.workers()[page.workers().length - 1]!;
}

test.describe('a dead or stalled worker', () => {
  test('terminated after converging: the next drag notices, a fresh worker resumes, the drag converges', async ({
    page,
  }) => {
    const errors = await openApp(page);
    await fullSpeed(page);
    await expect(page.getByTestId('readout-stop')).toContainText('converged', { timeout: 20_000 });
    // The console command: the worker dies, nothing tells the page.
    await page.evaluate(() => window.__stc.app.solver.terminate());
    await dragConverges(page, 60, -40);
    const status = page.getByTestId('worker-status');
    await expect(status).toContainText('The solver stopped answering for 3 s; a fresh one was started');
    const after = await state(page);
    expect(after.workersStarted).toBe(2);
    expect(after.stop).toBe('converged');
    await expect(page.getByTestId('banner')).toBeHidden();
    // And a second drag on the fresh worker converges too.
    await dragConverges(page, -30, 20);
    expect(errors).toEqual([]);
  });

  test('killed while running: it resumes from the last drawn controls, not from the initial guess', async ({
    page,
  }) => {
    await openApp(page);
    // The slowest speed (1 it/s): each iterate stays on screen for a second.
    await page.getByTestId('speed').fill('0');
    await expect(page.getByTestId('speed-label')).toHaveText('1 it/s');
    await expect
      .poll(async () => (await state(page)).iteration, { timeout: 15_000 })
      .toBeGreaterThanOrEqual(2);
    // A frame the worker posted just before it was killed can still be delivered after the kill, so
    // "the last drawn controls" are those of the last frame of the old run the page ever showed: watched
    // every animation frame until the new run is there.
    const killed = await page.evaluate(() => {
      const w = window as unknown as { __lastOld: State | null };
      const stc = window.__stc;
      const before = stc.state();
      w.__lastOld = before;
      const watch = (): void => {
        const s = stc.state();
        if (s.runId === before.runId) w.__lastOld = s;
        else return;
        requestAnimationFrame(watch);
      };
      stc.faults.terminateWorker();
      requestAnimationFrame(watch);
      return before;
    });
    // Within the watchdog's 3 s (plus a check period) a fresh worker starts a new run at the drawn controls.
    const resumed = await page.waitForFunction(
      (runId) => {
        const s = window.__stc.state();
        return s.runId > runId && s.iteration === 0 ? s : null;
      },
      killed.runId,
      { polling: 'raf', timeout: 15_000 },
    );
    const first = (await resumed.jsonValue()) as State;
    expect(first.workersStarted).toBe(2);
    const lastOld = await page.evaluate(() => (window as unknown as { __lastOld: State }).__lastOld);
    expect(lastOld.iteration).toBeGreaterThanOrEqual(killed.iteration!);
    expect(first.controls).toEqual(lastOld.controls);
    expect(first.objective).toBe(lastOld.objective);
    expect(first.objective).toBeLessThan(100.84); // not the initial guess u = (1, 40)
    await expect(page.getByTestId('worker-status')).toContainText('resumes from the last drawn iterate');
    // It goes on iterating from there.
    await expect.poll(async () => (await state(page)).iteration, { timeout: 10_000 }).toBeGreaterThan(0);
  });

  test('an uncaught throw inside the worker: restarted at once, no lasting banner, drags converge', async ({
    page,
  }) => {
    const errors = await openApp(page);
    await fullSpeed(page);
    const worker = await solverWorker(page, 1);
    await worker.evaluate(() => {
      setTimeout(() => {
        throw new Error('injected fault');
      }, 0);
    });
    const status = page.getByTestId('worker-status');
    await expect(status).toContainText('The solver crashed (');
    await expect(status).toContainText('injected fault');
    expect((await state(page)).workersStarted).toBe(2);
    await expect(page.getByTestId('banner')).toBeHidden();
    await dragConverges(page, 50, -50);
    // The page handled the worker's error event: nothing reached the console as an error of the page.
    expect(errors.filter((e) => !e.includes('injected fault'))).toEqual([]);
  });

  test('a stall (the worker spins in a loop): the watchdog replaces it and the drag converges', async ({
    page,
  }) => {
    await openApp(page);
    await fullSpeed(page);
    const worker = await solverWorker(page, 1);
    await worker.evaluate(() => {
      setTimeout(() => {
        for (;;) {
          // spins until terminated
        }
      }, 0);
    });
    await dragConverges(page, 40, -60);
    await expect(page.getByTestId('worker-status')).toContainText('stopped answering for 3 s');
    expect((await state(page)).workersStarted).toBe(2);
  });

  test('a malformed protocol message: the banner shows, then clears with the next good frame', async ({
    page,
  }) => {
    await openApp(page);
    await fullSpeed(page);
    await page.evaluate(() => window.__stc.faults.sendRaw({ type: 'bogus' }));
    await expect(page.getByTestId('worker-status')).toContainText(
      'The solver reported an error (unknown message {"type":"bogus"})',
    );
    // The worker stopped its run on the error; the fresh run's first good frame clears the banner.
    await expect.poll(async () => (await state(page)).workerProblem, { timeout: 10_000 }).toBe('');
    await expect(page.getByTestId('banner')).toBeHidden();
    await dragConverges(page, 30, -30);
  });

  test('no restart loop: failing again at once on the same scenario stops, says so, and offers a way on', async ({
    page,
  }) => {
    await openApp(page);
    await fullSpeed(page);
    const first = await solverWorker(page, 1);
    await first.evaluate(() => setTimeout(() => self.close(), 0));
    // self.close() fires no error event: the watchdog notices (the run was still going or the next one is).
    await page.getByTestId('reset').click();
    await expect(page.getByTestId('worker-status')).toContainText('a fresh one was started', {
      timeout: 10_000,
    });
    const second = await solverWorker(page, 2);
    await second.evaluate(() => {
      setTimeout(() => {
        throw new Error('again');
      }, 0);
    });
    const status = page.getByTestId('worker-status');
    await expect(status).toContainText('again within 10 s on this scenario, so it was not restarted');
    await expect(status).toHaveAttribute('data-kind', 'stopped');
    const offer = page.getByTestId('worker-status-offer');
    await expect(offer).toHaveText('Try the lecture example again');
    await expect(page.getByTestId('readout-stop')).toHaveText('Solver stopped (see the message at the top)');
    expect((await state(page)).workersStarted).toBe(2);
    // The offer starts a fresh worker that runs; so does any change the user makes later.
    await offer.click();
    await expect(status).toBeHidden();
    await expect.poll(async () => (await state(page)).workersStarted).toBe(3);
    await dragConverges(page, 40, -40);
    await page.getByTestId('field-gravity').fill('9.81');
    await expect.poll(async () => (await state(page)).scenario.params.gravity).toBe(9.81);
    await waitOnTarget(page, 1e-3, 20_000);
  });
});

test('an overflowing link, then the Lecture preset: the view is finite and a drag converges', async ({
  page,
}) => {
  const overflow = { ...lectureScenario(), dt: 1000, params: { gravity: 1000, drag: 100, wind: [0, 0] } };
  const errors = await openApp(page, `/#scenario=${encodeURIComponent(JSON.stringify(overflow))}`);
  await expect(page.getByTestId('banner')).toContainText('overflow');
  const ranges = (): Promise<number[]> =>
    page.evaluate(() => {
      const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
        layout: { xaxis: { range: number[] }; yaxis: { range: number[] } };
      };
      return [...gd.layout.xaxis.range, ...gd.layout.yaxis.range];
    });
  for (const v of await ranges()) expect(Number.isFinite(v)).toBe(true);
  // The view holds the start (0, 0) and the target (16, 0), not Plotly's fallback [-1, 6] x [-1, 4].
  const [x0, x1, y0, y1] = await ranges();
  expect(x0).toBeLessThanOrEqual(0);
  expect(x1).toBeGreaterThanOrEqual(16);
  expect(y0).toBeLessThanOrEqual(0);
  expect(y1).toBeGreaterThanOrEqual(0);
  await expect(page.getByTestId('target-handle')).toBeVisible();

  await page.getByTestId('preset').selectOption('lecture');
  await expect(page.getByTestId('banner')).toBeHidden();
  await fullSpeed(page);
  await expect
    .poll(async () => {
      const [a, b, c, d] = await ranges();
      return a! <= 0 && b! >= 16 && c! <= 0 && d! >= 40 && [a, b, c, d].every(Number.isFinite);
    })
    .toBe(true);
  await dragConverges(page, 50, -40);
  expect(errors).toEqual([]);
});

test.describe('hostile files and links', () => {
  test('import refuses a file over 1 MB before reading, and an empty one', async ({ page }) => {
    await openApp(page);
    const input = page.locator('#import-file');
    const notice = page.locator('#notice');
    await input.setInputFiles({
      name: 'huge.json',
      mimeType: 'application/json',
      buffer: Buffer.alloc(11_200_000, 32),
    });
    await expect(notice).toHaveText(
      'huge.json is 11.2 MB: a scenario file may be at most 1 MB (a real one is a few kB).',
    );
    await input.setInputFiles({ name: 'empty.json', mimeType: 'application/json', buffer: Buffer.alloc(0) });
    await expect(notice).toHaveText('empty.json is empty: a scenario file holds one JSON object.');
    // Binary: a short message, and the app keeps running the lecture.
    await input.setInputFiles({
      name: 'image.png',
      mimeType: 'image/png',
      buffer: Buffer.from([
        0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13, 0x49, 0x48, 0x44, 0x52,
      ]),
    });
    await expect(notice).toContainText('image.png could not be used: not JSON (');
    expect(((await notice.textContent()) ?? '').length).toBeLessThan(400);
    // A file at the limit of unknown fields (~1 MB): one short notice with a count.
    const fields = Object.fromEntries(Array.from({ length: 90_000 }, (_, i) => [`f${i}`, 1]));
    const text = JSON.stringify(fields);
    expect(text.length).toBeLessThan(1_000_000);
    await input.setInputFiles({
      name: 'fields.json',
      mimeType: 'application/json',
      buffer: Buffer.from(text),
    });
    await expect(notice).toContainText('(and 89,997 more)');
    expect(((await notice.textContent()) ?? '').length).toBeLessThan(600);
    expect((await state(page)).scenario.name).toBe('Lecture example');
  });

  test('a link with 5,000 unknown fields gives one short notice and shows the lecture', async ({ page }) => {
    const fields = Object.fromEntries(Array.from({ length: 5000 }, (_, i) => [`f${i}`, 1]));
    await openApp(page, `/#scenario=${encodeURIComponent(JSON.stringify(fields))}`);
    const notice = page.locator('#notice');
    await expect(notice).toContainText('(and 4,997 more). Showing the lecture example.');
    expect(((await notice.textContent()) ?? '').length).toBeLessThan(600);
    const box = await notice.boundingBox();
    expect(box!.height).toBeLessThan(200);
  });
});

test.describe('content security policy', () => {
  test('the policy is in force: an injected inline script does not run and is reported', async ({ page }) => {
    await openApp(page);
    const meta = await page.evaluate(
      () =>
        document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.getAttribute('content') ?? null,
    );
    expect(meta).toBe(POLICY);
    const result = await page.evaluate(async () => {
      const violation = new Promise<string>((resolve) =>
        document.addEventListener('securitypolicyviolation', (e) => resolve(e.effectiveDirective), {
          once: true,
        }),
      );
      const s = document.createElement('script');
      s.textContent = '(window as any).__injected = 1'.replace('(window as any)', 'window');
      document.body.append(s);
      return {
        directive: await violation,
        ran: (window as unknown as { __injected?: number }).__injected ?? null,
      };
    });
    expect(result).toEqual({ directive: 'script-src-elem', ran: null });
  });

  test('no violation on any preset, with the charts, the table, hover and the PNG download working', async ({
    page,
  }) => {
    await page.addInitScript(() => {
      const list: string[] = [];
      (window as unknown as { __csp: string[] }).__csp = list;
      document.addEventListener('securitypolicyviolation', (e) =>
        list.push(`${e.effectiveDirective} ${e.blockedURI}`),
      );
    });
    const errors = await openApp(page);
    for (const p of PRESETS) {
      // The preset menu lists the chosen system's presets (the bouncing ball's are under its system).
      const system = page.getByTestId('system-select');
      if ((await system.inputValue()) !== p.scenario().system) await system.selectOption(p.scenario().system);
      await page.getByTestId('preset').selectOption(p.id);
      await expect
        .poll(async () => {
          const s = await state(page);
          return s.scenario.name === p.scenario().name && s.iteration !== null && s.runId > 0;
        })
        .toBe(true);
      // Its corner: a target's handle may stand at its centre (the smoke's does).
      await page.getByTestId('main-chart').hover({ position: { x: 12, y: 12 } });
    }
    await page.getByTestId('sensitivity-table').scrollIntoViewIfNeeded();
    await expect(page.getByTestId('table-objective')).not.toBeEmpty();
    const download = page.waitForEvent('download', { timeout: 20_000 });
    await page.getByTestId('main-chart').hover({ position: { x: 12, y: 12 } });
    await page.locator('[data-testid="main-chart"] .modebar-btn[data-title^="Download plot"]').click();
    expect((await download).suggestedFilename()).toBe('spacetime-control-arc.png');
    expect(await page.evaluate(() => (window as unknown as { __csp: string[] }).__csp)).toEqual([]);
    expect(errors).toEqual([]);
  });
});

test('Export CSV during a cold restart never pairs the new scenario with the old run', async ({ page }) => {
  await openApp(page);
  await expect.poll(async () => (await state(page)).iteration).toBeGreaterThanOrEqual(1);
  // A dead worker holds the new run back: the frame on screen stays the lecture's.
  await page.evaluate(() => window.__stc.faults.terminateWorker());
  await page.getByTestId('preset').selectOption('god-forces');
  await expect.poll(async () => (await state(page)).scenario.controls).toBe('both');
  const header = `iteration,row,${Array.from({ length: 61 }, (_, i) => i).join(',')},gradient,objective`;
  const early = await page.evaluate(() => window.__stc.app.csvOfCurrentIterate());
  if (early === null) {
    // Before the new run's first frame: no CSV, and Export says why.
    await page.getByTestId('export-csv').click();
    await expect(page.locator('#notice')).toHaveText(
      'The table is being computed for the new settings: export again in a moment.',
    );
  } else {
    // On a loaded machine the fresh worker may already have drawn the new run: then it is its CSV.
    expect(early.split('\n')[0]).toBe(header);
    expect(early).not.toContain('NaN');
  }
  // The watchdog brings a fresh worker; then the CSV is the new problem's, with no NaN.
  await expect(page.getByTestId('worker-status')).toContainText('a fresh one was started', {
    timeout: 10_000,
  });
  await expect
    .poll(() => page.evaluate(() => window.__stc.app.csvOfCurrentIterate()), {
      timeout: 10_000,
    })
    .not.toBeNull();
  const csv = (await page.evaluate(() => window.__stc.app.csvOfCurrentIterate()))!;
  expect(csv).not.toContain('NaN');
  expect(csv.split('\n')[0]).toBe(header);
});
