// The bouncing ball at N = 100,000 in the browser (issue 19, the hostile user's repro): the ball settles
// into thousands of contacts on the floor and the ledge, and the page marks at most 128 of them (each an
// SVG marker) on a thinned arc of about 2,000 states, while the readout counts them all; and while the
// run's first iterates come in, the main chart fills its ghost arcs and their numbers in place, without
// a full Plotly pass over the whole figure (each a long task at this size).
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { GHOST_COUNT, SYNC_INTERVAL_MS } from '../../src/ui/settings.ts';
import { displayFrames, fullSpeed, openApp, pointerOverChart, trace } from './helpers.ts';

const REPRO = {
  version: 2,
  system: 'bounce',
  steps: 100000,
  dt: 0.05,
  params: { ledge: 'on', ledgeHeight: 1.5, ledgeLeft: 8, ledgeWidth: 6 },
  start: { position: [0, 4], velocity: [4, 0] },
  keyframes: [{ step: 100000, position: [11, 1.9], velocity: null, weight: 1 }],
  optimizer: { method: 'gauss-newton', stepSize: 0.01, momentum: 0.9, maxIterations: 200 },
  gradient: 'auto',
};

test('N = 100,000 bounces: at most 128 markers, about 2,000 states, every contact counted', async ({
  page,
}) => {
  test.setTimeout(120_000);
  const errors = await openApp(page, `/#scenario=${encodeURIComponent(JSON.stringify(REPRO))}`);
  // The readout counts every contact and says how many are marked.
  await expect(page.getByTestId('readout-bounces')).toHaveText(/^\d{1,3}(,\d{3})+ \(.*128 of them marked/, {
    timeout: 60_000,
  });
  const bounces = await trace(page, 'bounces');
  expect(bounces.x.length).toBeLessThanOrEqual(128);
  expect(bounces.x.length).toBeGreaterThan(10);
  const states = await page.evaluate(() => window.__stc.app.store.frame?.trajectorySteps?.length ?? -1);
  expect(states).toBeGreaterThan(500);
  expect(states).toBeLessThanOrEqual(2048 + 2 * 128 + 4);
  const arc = await trace(page, 'arc');
  expect(arc.x.length).toBeLessThanOrEqual(2100);
  expect(errors).toEqual([]);
});

/** A full Plotly pass of the main chart: the iteration on screen then, and the axes' ranges drawn. */
interface Pass {
  iteration: number;
  view: string;
}

test('N = 100,000 bounces: the ghost arcs and their numbers fill in place, with no full Plotly pass', async ({
  page,
}) => {
  test.setTimeout(120_000);
  // From the page's start, once per display frame: each new `_fullLayout` of the main chart is one
  // full Plotly pass over its figure (Plotly.newPlot, react, restyle: their defaults ran again; a move
  // in place makes none), recorded with the iteration on screen and the axes' ranges it drew.
  await page.addInitScript(() => {
    const w = window as unknown as { __passes: Pass[]; __convergence: number[] };
    w.__passes = [];
    // The convergence chart's full passes likewise, each with the points its first line then held.
    w.__convergence = [];
    let seen: unknown = undefined;
    let seenConvergence: unknown = undefined;
    const tick = (): void => {
      const conv = document.querySelector('[data-testid="convergence-chart"]') as {
        _fullLayout?: unknown;
        data?: { x: ArrayLike<number> }[];
      } | null;
      if (conv?._fullLayout !== undefined && conv._fullLayout !== seenConvergence)
        w.__convergence.push(conv.data?.[0]?.x.length ?? 0);
      seenConvergence = conv?._fullLayout;
      const gd = document.querySelector('[data-testid="main-chart"]') as {
        _fullLayout?: { xaxis: { range: number[] }; yaxis: { range: number[] } };
      } | null;
      const layout = gd?._fullLayout;
      if (layout !== undefined && layout !== seen) {
        const text = document.querySelector('[data-testid="readout-iteration"]')?.textContent ?? '';
        w.__passes.push({
          iteration: /^\d+$/.test(text) ? Number(text) : -1,
          view: [...layout.xaxis.range, ...layout.yaxis.range].join(' '),
        });
      }
      seen = layout;
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  const errors = await openApp(page, `/#scenario=${encodeURIComponent(JSON.stringify(REPRO))}`);
  await fullSpeed(page);
  const shown = (): Promise<{
    iteration: number;
    stop: string | null;
    ghostPoints: number[];
    labels: string[];
  }> =>
    page.evaluate(() => {
      const gd = document.querySelector('[data-testid="main-chart"]')!;
      const f = window.__stc.app.store.shownFrame;
      // The ghost traces' drawn lines (points in their SVG paths) and the arc numbers written in the SVG.
      const groups = Array.from(gd.querySelectorAll('.scatterlayer > g.trace'));
      const named = (name: string): Element | undefined => {
        const data = (gd as unknown as { data: { name?: string }[] }).data;
        const i = data.findIndex((d) => d.name === name);
        return groups.find(
          (g) =>
            (g as Element & { __data__?: { trace?: { index?: number } }[] }).__data__?.[0]?.trace?.index ===
            i,
        );
      };
      const ghostPoints = [1, 2, 3].map(
        (k) =>
          (named(`ghosts ${k}`)?.querySelector('path.js-line')?.getAttribute('d') ?? '').split(/[ML]/)
            .length - 1,
      );
      const labels = Array.from(named('arc labels')?.querySelectorAll('g.textpoint text') ?? [])
        .map((t) => t.textContent ?? '')
        .filter((t) => t.trim() !== '');
      return { iteration: f?.iteration ?? -1, stop: f?.stop ?? null, ghostPoints, labels };
    });
  // Until the six ghost arcs are all drawn (iteration 7 on) and a few iterates more.
  await expect.poll(async () => (await shown()).iteration, { timeout: 90_000 }).toBeGreaterThanOrEqual(12);
  const end = await shown();
  const { passes, convergence } = await page.evaluate(() => {
    const w = window as unknown as { __passes: Pass[]; __convergence: number[] };
    return { passes: w.__passes, convergence: w.__convergence };
  });
  // Still running: a stopped run's one sync (Plotly's hover data brought up to date) is not in question.
  expect(end.stop).toBeNull();
  // The ghosts hold their arcs (hundreds of points each, drawn in place) and their numbers are written.
  for (const n of end.ghostPoints) expect(n).toBeGreaterThan(100);
  expect(end.labels.length).toBeGreaterThan(0);
  expect(end.labels.length).toBeLessThanOrEqual(GHOST_COUNT);
  for (const l of end.labels) expect(l).toMatch(/^it\. \d+$/);
  // The chart's first draw, its first with a frame, and a new view each time the view changes (the
  // initial guess flies some 20 km, its view is that wide; the next iterates are back at the ledge):
  // besides those, nothing but moves in place. Before, each ghost trace's first arc, each new arc
  // number and each new count of timestep numbers made a Plotly.react of the whole figure in the
  // same view (5 to 7 of them, 70-120 ms each on a quiet machine).
  const first = passes.findIndex((p) => p.iteration >= 0);
  const sameView = passes.filter((p, k) => k > first && first >= 0 && p.view === passes[k - 1]!.view);
  expect(sameView, JSON.stringify(passes)).toEqual([]);
  // The convergence chart: its first draw (no point) and the run's first points (a new series), then
  // its lines are rewritten in place and its axes grow by range-only relayouts. Before, passing the
  // 8th iteration changed its ticks from one per iteration to Plotly's own: a Plotly.react of it.
  expect(convergence.filter((points) => points > 0).length, JSON.stringify(convergence)).toBeLessThanOrEqual(
    1,
  );
  expect(errors).toEqual([]);
});

/**
 * Opens the repro at full speed and waits for its run to stop and sixty display frames more (well
 * past the sync's SYNC_INTERVAL_MS of standing still). From the page's start, each main-chart Plotly
 * pass made while the shown run had stopped is counted (`plotly_afterplot`, emitted at the end of a
 * Plotly call's own task, with the run's state as drawn).
 */
async function stoppedRun(page: Page): Promise<{
  errors: string[];
  passesStopped: () => Promise<number>;
  predicted: () => Promise<{ svg: number; plotly: number }>;
}> {
  await page.addInitScript(() => {
    const w = window as unknown as { __passesStopped: number; __stc?: typeof window.__stc };
    w.__passesStopped = 0;
    const attach = (): void => {
      const gd = document.querySelector('[data-testid="main-chart"]') as {
        on?: (event: string, f: () => void) => void;
      } | null;
      if (typeof gd?.on !== 'function') return void requestAnimationFrame(attach);
      gd.on('plotly_afterplot', () => {
        if (w.__stc?.app.store.shownFrame?.stop) w.__passesStopped++;
      });
    };
    requestAnimationFrame(attach);
  });
  const errors = await openApp(page, `/#scenario=${encodeURIComponent(JSON.stringify(REPRO))}`);
  await fullSpeed(page);
  // While it streams, the predicted arc's trace holds a placeholder, which the saved figure's legend
  // leaves out.
  await expect
    .poll(
      () =>
        page.evaluate(() => {
          const f = window.__stc.app.store.shownFrame;
          return f !== null && f.iteration >= 3 && f.stop === null;
        }),
      { timeout: 60_000 },
    )
    .toBe(true);
  expect(await savedLegend(page)).not.toContain('predicted arc (first order in Δu)');
  await expect
    .poll(() => page.evaluate(() => window.__stc.app.store.shownFrame?.stop ?? null), { timeout: 90_000 })
    .not.toBeNull();
  await displayFrames(page, 60, 2 * SYNC_INTERVAL_MS);
  return {
    errors,
    passesStopped: () =>
      page.evaluate(() => (window as unknown as { __passesStopped: number }).__passesStopped),
    // The predicted trace's points: in its SVG path, and in Plotly's own copy of the figure.
    predicted: () =>
      page.evaluate(() => {
        const gd = document.querySelector('[data-testid="main-chart"]') as unknown as HTMLElement & {
          data: { name?: string }[];
          _fullData: { name?: string; x?: ArrayLike<unknown> }[];
        };
        const i = gd.data.findIndex((d) => d.name === 'predicted');
        const group = Array.from(gd.querySelectorAll('.scatterlayer > g.trace')).find(
          (g) =>
            (g as Element & { __data__?: { trace?: { index?: number } }[] }).__data__?.[0]?.trace?.index ===
            i,
        );
        const d = group?.querySelector('path.js-line')?.getAttribute('d') ?? '';
        return { svg: d.split(/[ML]/).length - 1, plotly: gd._fullData[i]?.x?.length ?? -1 };
      }),
  };
}

/** The names the saved figure's legend shows (Save PNG/SVG). */
function savedLegend(page: Page): Promise<string[]> {
  return page.evaluate(() =>
    (window.__stc.app.mainChart.now?.savedFigure()?.data ?? [])
      .filter((d) => (d as { showlegend?: boolean }).showlegend === true)
      .map((d) => String((d as { name?: string }).name)),
  );
}

/** The timestep numbers written on the chart (its SVG), in order. */
function timestepLabels(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const gd = document.querySelector('[data-testid="main-chart"]') as unknown as HTMLElement & {
      data: { name?: string }[];
    };
    const i = gd.data.findIndex((d) => d.name === 'timesteps');
    const group = Array.from(gd.querySelectorAll('.scatterlayer > g.trace')).find(
      (g) =>
        (g as Element & { __data__?: { trace?: { index?: number } }[] }).__data__?.[0]?.trace?.index === i,
    );
    return Array.from(group?.querySelectorAll('g.textpoint text') ?? [], (t) => t.textContent ?? '');
  });
}

test('N = 100,000 bounces: the run stops with no full Plotly pass; the pointer brings Plotly up to date', async ({
  page,
}) => {
  test.setTimeout(120_000);
  const run = await stoppedRun(page);
  // The stopped run's last iterate and its predicted arc (its trace held in place by a zero-length line
  // from the first frame) were drawn in place. Before, the predicted arc's coming was a Plotly.react of
  // the whole figure (60-140 ms on a quiet machine), and else the sync 250 ms later was one.
  expect(await run.passesStopped()).toBe(0);
  const before = await run.predicted();
  expect(before.svg).toBeGreaterThan(100);
  expect(before.plotly).toBe(2); // Plotly's own copy: still the placeholder
  expect(await savedLegend(page)).toContain('predicted arc (first order in Δu)');
  // The stopped run's numbers were spaced for its arc in place, as the sync spaces them.
  const labels = await timestepLabels(page);
  await pointerOverChart(page, 'main-chart');
  await expect.poll(run.passesStopped, { timeout: 20_000 }).toBeGreaterThanOrEqual(1);
  await expect.poll(async () => (await run.predicted()).plotly, { timeout: 20_000 }).toBeGreaterThan(100);
  expect(await timestepLabels(page)).toEqual(labels);
  expect(run.errors).toEqual([]);
});

test('N = 100,000 bounces: the chart of a stopped run, resized, brings Plotly up to date at once', async ({
  page,
}) => {
  test.setTimeout(120_000);
  const run = await stoppedRun(page);
  expect(await run.passesStopped()).toBe(0);
  expect((await run.predicted()).plotly).toBe(2);
  // Plotly redraws a resized chart from its own copy of the figure: that copy is brought up to date
  // first, with the pointer nowhere near the chart.
  const size = page.viewportSize()!;
  await page.setViewportSize({ width: size.width - 120, height: size.height });
  await expect.poll(run.passesStopped, { timeout: 20_000 }).toBeGreaterThanOrEqual(1);
  await expect.poll(async () => (await run.predicted()).plotly, { timeout: 20_000 }).toBeGreaterThan(100);
  expect(run.errors).toEqual([]);
});
