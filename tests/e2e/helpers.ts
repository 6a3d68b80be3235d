// Shared helpers of the browser tests: open the app with a console-error trap, read the main chart's
// traces back from the graph div (what Plotly was given), and drive the speed slider and the target.
import { expect } from '@playwright/test';
import type { Locator, Page } from '@playwright/test';
import { loadSystems } from '../../src/core/systems/index.ts';
import type { App } from '../../src/ui/app.ts';
import type { DebugHook } from '../../src/ui/debugHook.ts';

// The specs' own reads of the registry in Node (PRESETS, presetById, Problem on a preset's scenario)
// see every shipped system, as the worker and the CLI do: the bouncing ball's, the rope's and the
// smoke's descriptions are chunks of their own, registered here before any spec reads them.
await loadSystems();

/** The page's test and benchmark hook (src/ui/main.ts, src/ui/debugHook.ts), with the app itself. */
export type Stc = DebugHook & { app: App };
/** What `__stc.state()` returns: the shown frame's numbers, the targets, the worker's health. */
export type StcState = ReturnType<DebugHook['state']>;

declare global {
  interface Window {
    /** Typed once here, so a test reads `window.__stc` inside `page.evaluate` without a cast. */
    __stc: Stc;
  }
}

/** The page's state as the test hook reports it. */
export async function stcState(page: Page): Promise<StcState> {
  // The hook's code comes in a chunk of its own just after the page's (src/ui/main.ts).
  await page.waitForFunction(() => window.__stc !== undefined, null, { timeout: 30_000 });
  return page.evaluate(() => window.__stc.state());
}

export interface Trace {
  name: string;
  x: (number | null)[];
  y: (number | null)[];
}

/** From now on, collects the page's console errors and uncaught errors in the list it returns. */
export function trapErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(e.message));
  return errors;
}

/**
 * Opens the app and returns the list that collects console errors and page errors (trapErrors).
 * `ready` is what the opening waits for: by default the first frame and the drawn main chart;
 * 'page' only the navigation (a spec that waits for its own view), or a spec's own wait.
 */
export async function openApp(
  page: Page,
  path = '/',
  ready: 'chart' | 'page' | ((page: Page) => Promise<void>) = 'chart',
): Promise<string[]> {
  const errors = trapErrors(page);
  await page.goto(path);
  if (ready === 'chart') {
    // The first frame: the worker's start and first iterate (slow on a loaded machine, hence the bound).
    await expect(page.getByTestId('readout-iteration')).not.toHaveText('–', { timeout: 30_000 });
    // The chart library comes in its own chunk after the page: a test reads the charts only once drawn.
    await chartDrawn(page);
  } else if (ready !== 'page') await ready(page);
  return errors;
}

/**
 * Waits until a chart holds its traces: the chart library comes in its own chunk after the page
 * (src/ui/plotly.ts), so the solver may be iterating before the first chart is drawn.
 */
export async function chartDrawn(page: Page, testId = 'main-chart'): Promise<void> {
  await page.waitForFunction(
    (id) =>
      ((document.querySelector(`[data-testid="${id}"]`) as { data?: unknown[] } | null)?.data ?? []).length >
      0,
    testId,
    { timeout: 30_000 },
  );
  // The main chart's draggable targets come in a chunk of their own right after it is drawn.
  if (testId === 'main-chart')
    await page.waitForFunction(
      () => document.getElementById('handles')?.dataset.ready === 'true' && window.__stc !== undefined,
      null,
      {
        timeout: 30_000,
      },
    );
}

/** The traces of a chart as Plotly holds them (the graph div's `data`). */
export async function traces(page: Page, testId = 'main-chart'): Promise<Trace[]> {
  await chartDrawn(page, testId);
  return page.evaluate((id) => {
    const gd = document.querySelector(`[data-testid="${id}"]`) as HTMLElement & {
      data?: { name?: string; x?: ArrayLike<unknown>; y?: ArrayLike<unknown> }[];
    };
    return (gd.data ?? []).map((t) => ({
      name: t.name ?? '',
      x: Array.from(t.x ?? [], (v) => (v === null ? null : Number(v))),
      y: Array.from(t.y ?? [], (v) => (v === null ? null : Number(v))),
    }));
  }, testId);
}

/**
 * The trace named `name`, or undefined while the chart does not hold one: the form for an
 * `expect.poll` callback, which fails at once on a throw (it retries only the matcher), so a poll that
 * waits for a trace to appear (a system's surfaces after its menu choice) must not throw meanwhile.
 */
export async function findTrace(page: Page, name: string): Promise<Trace | undefined> {
  return (await traces(page)).find((tr) => tr.name === name);
}

/** The trace named `name`; throws when the chart holds none (not for use inside `expect.poll`). */
export async function trace(page: Page, name: string): Promise<Trace> {
  const t = await findTrace(page, name);
  if (!t) throw new Error(`no trace named ${name}`);
  return t;
}

/** The target's position and the arc's point at the target's step k, from the chart's data. */
export async function targetAndArc(page: Page): Promise<{ target: [number, number]; arc: [number, number] }> {
  await chartDrawn(page);
  return page.evaluate(() => {
    const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
      data: { name?: string; x: number[]; y: number[] }[];
    };
    const state = window.__stc.state();
    const k = state.targets[0]!.step;
    const arc = gd.data.find((t) => t.name === 'arc')!;
    const target = gd.data.find((t) => t.name === 'target')!;
    return { target: [target.x[0]!, target.y[0]!], arc: [arc.x[k]!, arc.y[k]!] };
  });
}

/** Waits until the arc's point at step k is within `tol` m of the target (as drawn). */
export async function waitOnTarget(page: Page, tol = 1e-3, timeout = 15_000): Promise<void> {
  await page.waitForFunction(
    (t) => {
      const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
        data?: { name?: string; x: number[]; y: number[] }[];
      };
      const stc = window.__stc;
      const k = stc.state().targets[0]!.step;
      const arc = gd.data?.find((d) => d.name === 'arc');
      const target = gd.data?.find((d) => d.name === 'target');
      if (!arc || !target || arc.x.length <= k) return false;
      return Math.hypot(arc.x[k]! - target.x[0]!, arc.y[k]! - target.y[0]!) <= t;
    },
    tol,
    { timeout, polling: 'raf' },
  );
}

/** Sets the speed slider to its fastest setting ('max'). */
export async function fullSpeed(page: Page): Promise<void> {
  const slider = page.getByTestId('speed');
  await slider.fill((await slider.getAttribute('max')) ?? '10');
  await expect(page.getByTestId('speed-label')).toHaveText('max');
}

export async function iteration(page: Page): Promise<number> {
  return Number(await page.getByTestId('readout-iteration').textContent());
}

/**
 * Pauses and waits until the worker has answered: a drawn frame built after the pause says the worker
 * stopped iterating (`playing` false), so no later iterate can arrive. Returns the iteration then.
 */
export async function pauseAndSettle(page: Page, timeout = 15_000): Promise<number> {
  const play = page.getByTestId('play');
  if ((await play.getAttribute('aria-pressed')) === 'true') await play.click();
  await expect(play).toHaveAttribute('aria-pressed', 'false');
  await expect.poll(() => workerPlaying(page), { timeout }).toBe(false);
  const it = (await appState(page)).iteration ?? 0;
  await expect(page.getByTestId('readout-iteration')).toHaveText(String(it));
  return it;
}

/** The drawn frame's `playing` flag: whether the worker was iterating on its own when it built it. */
export async function workerPlaying(page: Page): Promise<boolean | null> {
  return (await appState(page)).workerPlaying;
}

async function appState(page: Page): Promise<{ iteration: number | null; workerPlaying: boolean | null }> {
  return page.evaluate(() => {
    const s = window.__stc.state();
    return { iteration: s.iteration, workerPlaying: s.workerPlaying };
  });
}

/** Waits until a drag's end was taken in and drawn: the status no longer says it follows the target. */
export async function dragEnded(page: Page): Promise<void> {
  await expect(page.getByTestId('readout-stop')).not.toContainText('Following the target', {
    timeout: 10_000,
  });
}

/** Centre of the target handle in page pixels. */
/**
 * Waits (at most `timeout` ms) until the main chart's view can no longer refit by itself: the run has
 * stopped or the worker is not iterating, and Plotly's own data already holds the shown frame's arc (the
 * chart moves the arc in place between Plotly calls, and only a Plotly call refits the axes, at most
 * every 250 ms). On a loaded machine a handle can otherwise look still over two animation frames and
 * then jump with the next refit, so a press lands beside it. A run that keeps iterating (a slow speed
 * setting) never settles: after `timeout` the caller goes on with the stable-handle check alone.
 */
export async function viewSettled(page: Page, timeout = 8_000): Promise<boolean> {
  return page
    .waitForFunction(
      () => {
        const stc = window.__stc;
        const s = stc.state();
        if (s.stop === null && s.workerPlaying !== false) return false;
        const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
          data?: { name?: string; x: number[]; y: number[] }[];
        };
        const arc = gd.data?.find((d) => d.name === 'arc');
        const last = s.arc[s.arc.length - 1];
        if (!arc || arc.x.length === 0 || !last) return false;
        const n = arc.x.length - 1;
        return Math.abs(arc.x[n]! - last[0]!) < 1e-9 && Math.abs(arc.y[n]! - last[1]!) < 1e-9;
      },
      undefined,
      { timeout, polling: 'raf' },
    )
    .then(
      () => true,
      () => false,
    );
}

/** The centre of a keyframe's target (`target-handle`, `target-handle-1`, …) once the view holds still. */
export async function targetCenter(page: Page, testId = 'target-handle'): Promise<{ x: number; y: number }> {
  const handle = page.getByTestId(testId);
  await expect(handle).toBeVisible({ timeout: 30_000 });
  await viewSettled(page);
  // The view refits while the arc still moves (each axis fits the arc): wait until the handle stays
  // put over two animation frames, so a press lands on it (bounded: at most 200 frame pairs).
  let last: { x: number; y: number } | null = null;
  for (let tries = 0; tries < 200; tries++) {
    const box = await handle.boundingBox();
    if (!box) throw new Error('the target handle is not visible');
    const c = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
    if (last && Math.abs(c.x - last.x) < 0.5 && Math.abs(c.y - last.y) < 0.5) return c;
    last = c;
    await page.evaluate(
      () => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))),
    );
  }
  return last!;
}

/** Every number in every trace of a chart (nulls are gaps, reported separately). */
export async function chartNumbers(page: Page, testId: string): Promise<{ values: number[]; nulls: number }> {
  const ts = await traces(page, testId);
  let nulls = 0;
  const values: number[] = [];
  for (const t of ts) {
    for (const v of [...t.x, ...t.y]) {
      if (v === null) nulls++;
      else values.push(v);
    }
  }
  return { values, nulls };
}

/**
 * Types `text` (a bad value) into `input` and checks the contract for bad input: the message `message`
 * beside it, the field marked invalid, the app still iterating with the last good settings (the
 * lecture's target (16, 0) still drawn), the typed text kept; then types the good value back and
 * checks the message goes. `extra` adds checks of the last good settings.
 */
export async function expectBadValueKept(
  page: Page,
  input: Locator,
  error: Locator,
  text: string,
  message: RegExp,
  extra: () => Promise<void> = async () => {},
): Promise<void> {
  const good = await input.inputValue();
  await input.fill(text);
  await expect(error).toBeVisible();
  await expect(error).toHaveText(message);
  await expect(input).toHaveAttribute('aria-invalid', 'true');
  // Still running with the last good settings: the iteration moves on. A run that has meanwhile
  // converged (the lecture's converges at iteration 49, about 25 s at its pace: a loaded machine gets
  // there before the last field) is started again from the initial guess with Reset, which must run.
  const before = await iteration(page);
  await expect
    .poll(async () => {
      const now = await iteration(page);
      if (now === before && (await stcState(page)).stop !== null) await page.getByTestId('reset').click();
      return now;
    })
    .not.toBe(before);
  const target = await trace(page, 'target');
  expect([target.x[0], target.y[0]]).toEqual([16, 0]);
  await extra();
  await expect(input).toHaveValue(text);
  await input.fill(good);
  await expect(error).toBeHidden();
}

/**
 * Real touch events through Chromium's DevTools protocol (Playwright has no touch drag):
 * touch('touchStart' | 'touchMove' | 'touchEnd', x, y) in page pixels, one finger.
 */
export async function touchDriver(
  page: Page,
): Promise<(type: 'touchStart' | 'touchMove' | 'touchEnd', x: number, y: number) => Promise<unknown>> {
  const cdp = await page.context().newCDPSession(page);
  return (type, x, y) =>
    cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x, y, id: 1 }] });
}

/** Page pixels of a data point of the main chart, from Plotly's axes. */
export async function toPixels(page: Page, x: number, y: number): Promise<{ x: number; y: number }> {
  return page.evaluate(
    ([px, py]) => {
      const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
        _fullLayout: {
          xaxis: { d2p(v: number): number; _offset: number };
          yaxis: { d2p(v: number): number; _offset: number };
        };
      };
      const box = gd.getBoundingClientRect();
      const l = gd._fullLayout;
      return {
        x: box.left + l.xaxis._offset + l.xaxis.d2p(px!),
        y: box.top + l.yaxis._offset + l.yaxis.d2p(py!),
      };
    },
    [x, y],
  );
}

/** Pauses, resets to the initial guess and makes `n` single steps: the lecture's iteration n, held. */
export async function lectureIteration(page: Page, n: number): Promise<void> {
  const play = page.getByTestId('play');
  if ((await play.getAttribute('aria-pressed')) === 'true') await play.click();
  await expect(play).toHaveAttribute('aria-pressed', 'false');
  await page.getByTestId('reset').click();
  await expect(page.getByTestId('readout-iteration')).toHaveText('0');
  for (let k = 1; k <= n; k++) {
    await page.getByTestId('step').click();
    await expect(page.getByTestId('readout-iteration')).toHaveText(String(k));
  }
}

/**
 * Waits until `count` more display frames have been drawn and at least `minMs` have passed on the
 * page's clock (a count of animation frames, not a sleep: a loaded machine draws them later).
 */
export async function displayFrames(page: Page, count: number, minMs = 0): Promise<void> {
  await page.evaluate(
    ([n, ms]) =>
      new Promise<void>((resolve) => {
        const t0 = performance.now();
        let seen = 0;
        const tick = (now: number): void =>
          ++seen >= n && now - t0 >= ms ? resolve() : void requestAnimationFrame(tick);
        requestAnimationFrame(tick);
      }),
    [count, minMs] as const,
  );
}

/**
 * Moves the mouse onto a point of the chart itself (a target's handle laid over the main chart is not
 * the chart: the pointer there does not enter it).
 */
export async function pointerOverChart(page: Page, testId: string): Promise<void> {
  await page.getByTestId(testId).scrollIntoViewIfNeeded();
  const at = await page.evaluate((id) => {
    const el = document.querySelector(`[data-testid="${id}"]`)!;
    const r = el.getBoundingClientRect();
    for (let fy = 0.3; fy < 0.9; fy += 0.1)
      for (let fx = 0.2; fx < 0.9; fx += 0.1) {
        const [x, y] = [r.left + fx * r.width, r.top + fy * r.height];
        if (el.contains(document.elementFromPoint(x, y))) return { x, y };
      }
    return null;
  }, testId);
  if (!at) throw new Error(`no point of ${testId} free of what lies over it`);
  await page.mouse.move(at.x, at.y);
}
