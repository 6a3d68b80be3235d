// Browser tests at scale (issue 9 §4, issue 12 "in the browser"): at N = 100,000 with per-step forces
// (200,002 controls) a drag of the middle keyframe converges while the pointer is held, and what a
// streaming frame carries stays small (the trajectory thinned by the worker to the states the chart
// draws, the controls and gradient to the entries the page reads, the force arrows a bounded set;
// the converged run's last frame carries every control again); the rope of 32 particles over 1,000 steps with a god force on each
// (64,000 controls, L-BFGS) reaches its dragged tip keyframe to 1e-3 m while the pointer is held.
// Speed goals live in bench/ui-scale.bench.ts; these bounds are loose enough for a loaded 2-core
// machine. Every wait is a bounded condition.
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import type { Scenario } from '../../src/core/index.ts';
import { lectureScenario, ropeAtScaleScenario } from '../../src/core/index.ts';
import { MAX_FORCE_ARROWS, SYNC_INTERVAL_MS } from '../../src/ui/settings.ts';
import { THIN_POINTS } from '../../src/worker/frameTrajectory.ts';
import { THIN_CONTROLS_ABOVE } from '../../src/core/thin.ts';
import { displayFrames, openApp, findTrace, pauseAndSettle, pointerOverChart, trace } from './helpers.ts';

const link = (s: Scenario): string =>
  `/#scenario=${encodeURIComponent(JSON.stringify({ version: 2, ...s }))}`;

const STEPS = 100_000;

/** N = 100,000, the start velocity and a force per step as controls, L-BFGS, a small effort. */
const longScenario: Scenario = {
  ...lectureScenario(),
  name: 'Scale test: 100,000 steps of god forces',
  steps: STEPS,
  dt: 1e-4,
  controls: 'both',
  effort: 1e-9,
  gradient: 'auto',
  keyframes: [
    { step: STEPS / 2, position: [5, 5], velocity: null, weight: 1 },
    { step: STEPS, position: [10, 0], velocity: null, weight: 1 },
  ],
  optimizer: { method: 'lbfgs', stepSize: 0.01, momentum: 0.9, maxIterations: 1_000_000 },
};

/**
 * N = 100,000 with per-step forces under line search (the UI benchmark's running phase): thousands of
 * iterations before it stops, so the page streams for as long as a test looks.
 */
const runningScenario: Scenario = {
  ...longScenario,
  name: 'Scale test: 100,000 steps, running',
  effort: 1e-4,
  optimizer: { method: 'gd-line-search', stepSize: 0.01, momentum: 0.9, maxIterations: 1_000_000 },
};

/** The rope of issue 12's browser goal: 32 particles, 1,000 steps, 64,000 force controls, the tip keyed. */
const ropeScenario: Scenario = ropeAtScaleScenario();

interface Shown {
  /** The drawn frame is of the newest run (its targets are the scenario's). */
  current: boolean;
  stop: string | null;
  /** Keyframe 0's target and its miss |p - p̂| (m) in the drawn frame. */
  target: [number, number];
  error: number;
  /** Bytes of the frame's trajectory (with its step list) and the number of states it holds. */
  trajectoryBytes: number;
  states: number;
  controls: number;
}

/** What the drawn frame says, read from the store (cheap: no copy of 200,002 controls per poll). */
async function shown(page: Page): Promise<Shown> {
  return page.evaluate(() => {
    const s = window.__stc.app.store;
    const f = s.frame;
    const k = s.scenario.keyframes[0]!.position;
    return {
      current: f !== null && f.runId === s.runId,
      stop: f?.stop ?? null,
      target: [k[0], k[1]],
      error: f?.keyframes[0]?.positionError ?? Infinity,
      trajectoryBytes: f ? f.trajectory.byteLength + (f.trajectorySteps?.byteLength ?? 0) : 0,
      states: f ? (f.trajectorySteps?.length ?? f.trajectory.length / f.layout.nx) : 0,
      controls: f ? (f.thinnedControls?.count ?? f.controls.length) : 0,
    };
  });
}

/** Bytes the frames carried, recorded from now on: the largest of the streaming (unstopped) ones. */
async function recordFrameSizes(page: Page): Promise<void> {
  await page.evaluate(() => {
    const w = window as unknown as {
      __sizes: { frames: number; trajectory: number; controls: number; thinned: number };
    };
    const store = window.__stc.app.store;
    w.__sizes = { frames: 0, trajectory: 0, controls: 0, thinned: 0 };
    const accept = store.acceptFrame.bind(store);
    store.acceptFrame = (g): void => {
      if (g.stop === null) {
        const s = w.__sizes;
        s.frames++;
        s.trajectory = Math.max(s.trajectory, g.trajectory.byteLength + (g.trajectorySteps?.byteLength ?? 0));
        s.controls = Math.max(
          s.controls,
          g.controls.byteLength + g.gradient.byteLength + (g.thinnedControls?.indices.byteLength ?? 0),
        );
        if (g.thinnedControls) s.thinned++;
      }
      accept(g);
    };
  });
}

async function frameSizes(
  page: Page,
): Promise<{ frames: number; trajectory: number; controls: number; thinned: number }> {
  return page.evaluate(
    () =>
      (
        window as unknown as {
          __sizes: { frames: number; trajectory: number; controls: number; thinned: number };
        }
      ).__sizes,
  );
}

/** Presses on the (first) target handle, moves it by (dx, dy) px in ten steps and keeps it pressed. */
async function dragAndHold(page: Page, dx: number, dy: number): Promise<void> {
  const box = await page.getByTestId('target-handle').boundingBox();
  if (!box) throw new Error('no target handle');
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(x + (dx * k) / 10, y + (dy * k) / 10);
}

test.describe('at scale', () => {
  test('N = 100,000 with per-step forces: a held drag converges, and a frame stays small', async ({
    page,
  }) => {
    test.setTimeout(120_000);
    const errors = await openApp(page, link(longScenario));
    await page.getByTestId('speed').fill((await page.getByTestId('speed').getAttribute('max')) ?? '10');
    await expect
      .poll(
        async () => {
          const s = await shown(page);
          return s.current && s.stop === 'converged';
        },
        { timeout: 60_000 },
      )
      .toBe(true);
    const before = await shown(page);
    // L-BFGS meets both keyframes to about 6e-5 m (effort 1e-9; the CLI gives 5.6e-5 on the first).
    expect(before.error).toBeLessThan(1e-3);
    expect(before.controls).toBe(2 * STEPS + 2);
    // The trajectory is thinned: at most THIN_POINTS states from the buckets plus a few forced ones
    // (both ends, the keyframes), 32 B a state and 4 B a step: ~37 kB instead of 3.2 MB.
    expect(before.states).toBeGreaterThan(500);
    expect(before.states).toBeLessThanOrEqual(THIN_POINTS + 8);
    expect(before.trajectoryBytes).toBeLessThan(36 * (THIN_POINTS + 8));
    // The force arrows: at most MAX_FORCE_ARROWS of them, 7 points each (shaft, head, two gaps).
    const forces = await trace(page, 'forces');
    expect(forces.x.length).toBeGreaterThan(0);
    expect(forces.x.length).toBeLessThanOrEqual(7 * MAX_FORCE_ARROWS);

    await recordFrameSizes(page);
    const plotlyCalls = (): Promise<number> => page.evaluate(() => window.__stc.app.mainChart.plotlyCalls);
    const callsBefore = await plotlyCalls();
    await dragAndHold(page, 60, -40);
    // Held still, not released: the target moved and the drawn iterate of the held target meets it.
    await expect
      .poll(
        async () => {
          const s = await shown(page);
          const moved = Math.hypot(s.target[0] - before.target[0], s.target[1] - before.target[1]);
          return s.current && moved > 0.1 && s.error < 1e-3;
        },
        { timeout: 60_000 },
      )
      .toBe(true);
    // Meanwhile the arc, its labels and the arrows were moved in place: no full Plotly call (25-150 ms
    // each at this size) while the target moved and the run followed, but the drag's first frame.
    expect((await plotlyCalls()) - callsBefore).toBeLessThanOrEqual(1);
    await page.mouse.up();
    // The frames streamed while the run iterated: each thinned, the controls and gradient to the
    // first ones, the velocity and the arrows' steps' forces (~90 entries of 200,002, 16 B + 4 B each).
    const sizes = await frameSizes(page);
    expect(sizes.frames).toBeGreaterThan(0);
    expect(sizes.thinned).toBe(sizes.frames);
    expect(sizes.trajectory).toBeLessThan(36 * (THIN_POINTS + 8));
    expect(sizes.controls).toBeLessThan(20 * (8 + 2 + 2 * MAX_FORCE_ARROWS + 4));
    expect(2 * STEPS + 2).toBeGreaterThan(THIN_CONTROLS_ABOVE);
    // The current (held target's) run's last frame, once converged, holds every control.
    await expect
      .poll(
        async () => {
          const s = await shown(page);
          return s.current && s.stop === 'converged';
        },
        { timeout: 60_000 },
      )
      .toBe(true);
    expect(
      await page.evaluate(() => {
        const f = window.__stc.app.store.frame;
        return f?.controls.length;
      }),
    ).toBe(2 * STEPS + 2);
    expect(errors).toEqual([]);
  });

  test('N = 100,000 running: the charts follow the iterates without a Plotly call per draw', async ({
    page,
  }) => {
    // Each Plotly data call re-runs a whole figure (a long task beside this scenario's frames): while
    // the run streams, the main chart moves its SVG in place with no sync, and the convergence chart
    // rewrites its lines in place inside axes with headroom; when a point falls outside them only the
    // axes' ranges move (a range-only relayout: no figure defaults, no calc). Before, the convergence
    // chart called extendTraces at every draw (five a second), later a Plotly.react per growth of its
    // axes (35-46 ms of CPU each, long tasks of 53-77 ms).
    test.setTimeout(120_000);
    const errors = await openApp(page, link(runningScenario));
    await page.getByTestId('speed').fill((await page.getByTestId('speed').getAttribute('max')) ?? '10');
    const points = (): Promise<{ drawn: number; history: number }> =>
      page.evaluate(() => {
        const gd = document.querySelector('[data-testid="convergence-chart"]') as HTMLElement & {
          data?: { x: ArrayLike<number> }[];
        };
        return { drawn: gd.data?.[0]?.x.length ?? 0, history: window.__stc.app.store.history.run.length };
      });
    await expect.poll(async () => (await points()).drawn, { timeout: 60_000 }).toBeGreaterThanOrEqual(20);
    const start = await page.evaluate(() => {
      const w = window as unknown as {
        __afterplots: { main: number; convergence: number };
        __lineChanges: number;
      };
      w.__afterplots = { main: 0, convergence: 0 };
      // How often the drawn convergence line took new points (its data's length, once per display frame).
      w.__lineChanges = 0;
      const conv = document.querySelector('[data-testid="convergence-chart"]') as unknown as {
        data: { x: ArrayLike<number>; y: ArrayLike<number> }[];
        calcdata: unknown;
        _fullLayout: { xaxis: { range: number[] }; yaxis: { range: number[] } };
      };
      // Plotly's passes over the whole figure (a new _fullLayout: its defaults ran, as in every react,
      // extendTraces, restyle; a new calcdata: its data were computed again), the growths of the x
      // axis, and the drawn points outside the drawn axes (clipped), seen once per display frame.
      const c = { figures: 0, calcs: 0, grown: 0, outside: 0 };
      (window as unknown as { __conv: typeof c }).__conv = c;
      let layout = conv._fullLayout;
      let calcdata = conv.calcdata;
      let x1 = layout.xaxis.range[1];
      let seen = conv.data[0]!.x.length;
      const tick = (): void => {
        const n = conv.data[0]!.x.length;
        if (n !== seen) w.__lineChanges++;
        seen = n;
        if (conv._fullLayout !== layout) c.figures++;
        if (conv.calcdata !== calcdata) c.calcs++;
        layout = conv._fullLayout;
        calcdata = conv.calcdata;
        const [xa, xb] = layout.xaxis.range as [number, number];
        const [ya, yb] = layout.yaxis.range as [number, number];
        if (xb !== x1) c.grown++;
        x1 = xb;
        for (const t of conv.data)
          for (let j = 0; j < t.x.length; j++) {
            const ly = Math.log10(t.y[j]!);
            if (t.x[j]! < xa || t.x[j]! > xb || ly < ya || ly > yb) c.outside++;
          }
        requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
      for (const [key, id] of [
        ['main', 'main-chart'],
        ['convergence', 'convergence-chart'],
      ] as const)
        (
          document.querySelector(`[data-testid="${id}"]`) as unknown as {
            on(e: string, f: () => void): void;
          }
        ).on('plotly_afterplot', () => w.__afterplots[key]++);
      return window.__stc.metrics.framesDrawn;
    });
    const from = (await points()).drawn;
    await expect
      .poll(async () => (await points()).drawn, { timeout: 60_000 })
      .toBeGreaterThanOrEqual(Math.max(5 * from, from + 80));
    const during = await page.evaluate(() => ({
      afterplots: (window as unknown as { __afterplots: { main: number; convergence: number } }).__afterplots,
      lineChanges: (window as unknown as { __lineChanges: number }).__lineChanges,
      conv: {
        ...(
          window as unknown as { __conv: { figures: number; calcs: number; grown: number; outside: number } }
        ).__conv,
      },
      frames: window.__stc.metrics.framesDrawn,
      playing: window.__stc.app.store.frame?.playing ?? false,
    }));
    expect(during.playing).toBe(true);
    // Five times the points; the x axis doubles at a time: log 5 / log 2 ≈ 3 range-only relayouts
    // (each an afterplot; the y axis's decades may add one or two), and not one pass over the whole
    // figure, nor a point drawn outside the axes. Draws between them move the lines in place (how
    // many depends on how many iterations come per draw).
    expect(during.conv.grown).toBeGreaterThanOrEqual(1);
    expect(during.conv).toMatchObject({ figures: 0, calcs: 0, outside: 0 });
    expect(during.lineChanges).toBeGreaterThan(during.afterplots.convergence);
    expect(during.afterplots.convergence).toBeLessThanOrEqual(5);
    expect(during.frames - start).toBeGreaterThan(10);
    expect(during.afterplots.main).toBeLessThanOrEqual(3);
    // The line drawn in place ends at the last point, on Plotly's own axis mapping (x linear, y log).
    const end = await page.evaluate(() => {
      const gd = document.querySelector('[data-testid="convergence-chart"]') as HTMLElement & {
        data: { x: number[]; y: number[] }[];
        _fullLayout: {
          xaxis: { range: number[]; _length: number };
          yaxis: { range: number[]; _length: number };
        };
      };
      const d = gd.querySelector('.scatterlayer g.trace path.js-line')?.getAttribute('d') ?? '';
      const last = d.split(/[ML]/).filter(Boolean).pop()!.split(',').map(Number);
      const { xaxis: xa, yaxis: ya } = gd._fullLayout;
      const x = gd.data[0]!.x[gd.data[0]!.x.length - 1]!;
      const y = Math.log10(gd.data[0]!.y[gd.data[0]!.y.length - 1]!);
      return {
        px: last[0]!,
        py: last[1]!,
        wantPx: ((x - xa.range[0]!) / (xa.range[1]! - xa.range[0]!)) * xa._length,
        wantPy: ((ya.range[1]! - y) / (ya.range[1]! - ya.range[0]!)) * ya._length,
      };
    });
    expect(Math.abs(end.px - end.wantPx)).toBeLessThan(1);
    expect(Math.abs(end.py - end.wantPy)).toBeLessThan(1);
    // Paused: a range-only relayout fits the convergence axes to the curves as Plotly's autorange would
    // (x from 0 to the last iteration, y padded by 5 % of the axis at each end); Plotly's copy of either
    // chart's data (its hover's; a Plotly call of the main chart is a long task at this size) waits for
    // the pointer.
    const paused = await page.evaluate(() => ({
      ...(window as unknown as { __afterplots: { main: number; convergence: number } }).__afterplots,
    }));
    /** The convergence chart's full Plotly passes so far (a range-only relayout makes none). */
    const convergencePasses = (): Promise<number> =>
      page.evaluate(() => (window as unknown as { __conv: { figures: number } }).__conv.figures);
    const passesAtPause = await convergencePasses();
    // (No iterate comes after this: the worker said it stopped.)
    await pauseAndSettle(page);
    /** The convergence chart's drawn ranges, and the data's extents (y in decades). */
    const convergenceAxes = (): Promise<{
      x: number[];
      y: number[];
      data: { x: number[]; y: number[] };
      autorange: boolean;
      plotlyPoints: number;
      points: number;
      history: number;
    }> =>
      page.evaluate(() => {
        const gd = document.querySelector('[data-testid="convergence-chart"]') as unknown as {
          _fullLayout: {
            xaxis: { range: number[]; autorange?: unknown };
            yaxis: { range: number[]; autorange?: unknown };
          };
          _fullData: { x: ArrayLike<number> }[];
          data: { x: ArrayLike<number>; y: ArrayLike<number> }[];
        };
        const xs = gd.data.flatMap((t) => Array.from(t.x));
        const ys = gd.data
          .flatMap((t) => Array.from(t.y))
          .filter((v) => v > 0)
          .map(Math.log10);
        const l = gd._fullLayout;
        return {
          x: l.xaxis.range,
          y: l.yaxis.range,
          data: { x: [Math.min(...xs), Math.max(...xs)], y: [Math.min(...ys), Math.max(...ys)] },
          autorange: l.xaxis.autorange === true && l.yaxis.autorange === true,
          plotlyPoints: gd._fullData[0]!.x.length,
          points: gd.data[0]!.x.length,
          history: window.__stc.app.store.history.run.length,
        };
      });
    const fits = (a: Awaited<ReturnType<typeof convergenceAxes>>): boolean => {
      const pad = (a.data.y[1]! - a.data.y[0]!) / 18;
      return (
        Math.abs(a.x[0]! - Math.min(0, a.data.x[0]!)) < 1e-9 &&
        Math.abs(a.x[1]! - a.data.x[1]!) < 1e-9 &&
        Math.abs(a.y[0]! - (a.data.y[0]! - pad)) < 1e-6 &&
        Math.abs(a.y[1]! - (a.data.y[1]! + pad)) < 1e-6
      );
    };
    const afterplots = (): Promise<{ main: number; convergence: number }> =>
      page.evaluate(() => ({
        ...(window as unknown as { __afterplots: { main: number; convergence: number } }).__afterplots,
      }));
    await expect
      .poll(
        async () => {
          const a = await convergenceAxes();
          const n = await afterplots();
          return {
            fitted: fits(a),
            all: a.points > 0 && a.points <= a.history,
            drawn: n.convergence > paused.convergence,
          };
        },
        { timeout: 20_000 },
      )
      .toEqual({ fitted: true, all: true, drawn: true });
    const before = await afterplots();
    const fitted = await convergenceAxes();
    // Plotly's copy of the curves is behind the lines drawn in place (points appended while streaming).
    expect(fitted.plotlyPoints).toBeLessThan(fitted.points);
    // No Plotly call of either chart while the pointer is elsewhere, through many display frames and
    // twice the sync's SYNC_INTERVAL_MS; and the fit was a range-only relayout: no full pass over the
    // figure (before, a Plotly.react of it, 20-80 ms on a quiet machine, in the frame the run stopped).
    await displayFrames(page, 30, 2 * SYNC_INTERVAL_MS);
    expect(await afterplots()).toEqual(before);
    expect(await convergencePasses()).toBe(passesAtPause);
    // The pointer resting over a chart brings Plotly's copy of it up to date.
    await pointerOverChart(page, 'main-chart');
    await expect
      .poll(async () => (await afterplots()).main, { timeout: 20_000 })
      .toBeGreaterThan(before.main);
    await pointerOverChart(page, 'convergence-chart');
    // (A full pass, seen once per display frame: in the frame after it.)
    await expect.poll(convergencePasses, { timeout: 20_000 }).toBeGreaterThan(passesAtPause);
    // Plotly's own fit: every point, and the ranges the relayout drew (the curves did not move).
    const synced = await convergenceAxes();
    expect(synced.autorange).toBe(true);
    expect(synced.plotlyPoints).toBe(fitted.points);
    for (let i = 0; i < 2; i++) {
      expect(synced.x[i]).toBeCloseTo(fitted.x[i]!, 9);
      expect(synced.y[i]).toBeCloseTo(fitted.y[i]!, 6);
    }
    expect(errors).toEqual([]);
  });

  test('the rope of 32 particles over 1,000 steps (64,000 force controls): the held tip keyframe is reached', async ({
    page,
  }) => {
    test.setTimeout(120_000);
    const errors = await openApp(page, link(ropeScenario));
    await page.getByTestId('speed').fill((await page.getByTestId('speed').getAttribute('max')) ?? '10');
    await expect.poll(async () => (await shown(page)).error, { timeout: 60_000 }).toBeLessThan(1e-3);
    const before = await shown(page);
    expect(before.controls).toBe(2 * 32 * 1000);
    // The drawn rope: all 32 particles at the slider's step.
    await expect.poll(async () => (await findTrace(page, 'chain'))?.x.length, { timeout: 20_000 }).toBe(32);

    await dragAndHold(page, -50, -30);
    await expect
      .poll(
        async () => {
          const s = await shown(page);
          const moved = Math.hypot(s.target[0] - before.target[0], s.target[1] - before.target[1]);
          return s.current && moved > 0.1 && s.error < 1e-3;
        },
        { timeout: 60_000 },
      )
      .toBe(true);
    await page.mouse.up();
    // The drawn chain at the keyframe's step ends on the target where it was let go.
    const target = (await shown(page)).target;
    await expect
      .poll(
        async () => {
          const chain = await findTrace(page, 'chain');
          if (!chain) return NaN;
          return Math.hypot(chain.x[31]! - target[0], chain.y[31]! - target[1]);
        },
        { timeout: 30_000 },
      )
      .toBeLessThan(1e-3);
    expect(errors).toEqual([]);
  });
});
