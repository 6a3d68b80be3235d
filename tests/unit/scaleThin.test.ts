// Thinned controls for long runs (issue 9 §4): above THIN_CONTROLS_ABOVE controls a streaming run's
// frame carries only the controls and gradient entries the page reads (src/core/thin.ts,
// src/worker/frameTrajectory.ts `wireControls`), and the UI reads them through src/ui/frameStates.ts.
// Checked with exact numbers: the force arrows' steps (whole and thinned trajectories), the kept
// control indices, the UI's lookups, and real worker frames at N = 5,000 with god forces: streaming
// (thinned to 88 of 10,002 entries, max |g| over all of them) and paused (whole), with the indices
// transferred.
import { describe, expect, it } from 'vitest';
import { lectureScenario } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import {
  FORCE_ARROWS,
  THIN_CONTROLS_ABOVE,
  THIN_FIRST_CONTROLS,
  forceArrowSteps,
  thinnedControlIndices,
} from '../../src/core/thin.ts';
import type { FromWorker, Frame, PortLike, ToWorker } from '../../src/worker/protocol.ts';
import { frameTransferables } from '../../src/worker/protocol.ts';
import { createSolver } from '../../src/worker/solver.ts';
import {
  controlAt,
  controlCountOf,
  gradientAt,
  holdsAllControls,
  stepGradient,
} from '../../src/ui/frameStates.ts';
import { formatVector } from '../../src/ui/format.ts';

describe('forceArrowSteps', () => {
  it('every ceil(n / maxArrows)-th step of a whole trajectory', () => {
    expect(Array.from(forceArrowSteps(10, 4, null))).toEqual([0, 3, 6, 9]);
    expect(Array.from(forceArrowSteps(9, 40, null))).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8]);
    const s = forceArrowSteps(100_000, FORCE_ARROWS, null);
    expect(s.length).toBe(40);
    expect(s[1]).toBe(2500);
    expect(s[39]).toBe(97_500);
    expect(forceArrowSteps(0, 40, null).length).toBe(0);
  });

  it('moved to the nearest held step of a thinned trajectory, without repeats or step N', () => {
    // Held steps 0, 2, 7, 8, 10 of n = 10; wanted 0, 3, 6, 9 -> 0, 2 (nearer than 7), 7, 8 (9 ties 8/10:
    // the lower), nothing at N = 10.
    const held = Int32Array.from([0, 2, 7, 8, 10]);
    expect(Array.from(forceArrowSteps(10, 4, held))).toEqual([0, 2, 7, 8]);
    // Two wanted steps on one held step: drawn once.
    expect(Array.from(forceArrowSteps(10, 4, Int32Array.from([0, 5, 10])))).toEqual([0, 5]);
    expect(forceArrowSteps(10, 4, new Int32Array(0)).length).toBe(0);
  });
});

describe('thinnedControlIndices', () => {
  it("keeps the first controls, the initial-state ones, the arrows' inputs and the table's columns", () => {
    // 'both' at N = 100,000: u = [vx0, vy0, a_0x, a_0y, ...], nu = 200,002.
    const c = { nu: 200_002, velocityOffset: 0, velocityCount: 2, forceOffset: 2, na: 2 };
    const idx = thinnedControlIndices(c, Int32Array.from([0, 2500, 99_999]), { col0: 150_000, ncols: 2 });
    expect(Array.from(idx)).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 5002, 5003, 150_000, 150_001, 200_000, 200_001]);
    expect(THIN_FIRST_CONTROLS).toBe(8);
  });

  it('drops indices past nu and repeats; no velocity or forces when the layout has none', () => {
    const forces = { nu: 64_000, velocityOffset: -1, velocityCount: 0, forceOffset: 0, na: 64 };
    const idx = thinnedControlIndices(forces, Int32Array.from([0, 999]), { col0: 63_999, ncols: 4 });
    // The first 8 are step 0's inputs; step 0 adds 8..63, step 999 adds 63,936..63,999.
    expect(idx.length).toBe(64 + 64);
    expect(idx[0]).toBe(0);
    expect(idx[63]).toBe(63);
    expect(idx[64]).toBe(63_936);
    expect(idx[127]).toBe(63_999);
    const v = { nu: 2, velocityOffset: 0, velocityCount: 2, forceOffset: -1, na: 0 };
    expect(Array.from(thinnedControlIndices(v, Int32Array.from([0]), null))).toEqual([0, 1]);
  });
});

describe('the UI reads a thinned frame’s controls', () => {
  const thinned = {
    controls: Float64Array.from([10, 11, 12, 13, 14, 15, 16, 17, 1002, 1003]),
    gradient: Float64Array.from([-1, -2, -3, -4, -5, -6, -7, -8, -9, -10]),
    thinnedControls: {
      indices: Int32Array.from([0, 1, 2, 3, 4, 5, 6, 7, 1002, 1003]),
      count: 20_002,
      gradientMaxAbs: 42,
    },
  };
  const whole = { controls: Float64Array.from([1, 2]), gradient: Float64Array.from([3, -4]) };

  it('controlAt, gradientAt, controlCountOf, holdsAllControls, stepGradient', () => {
    expect(controlCountOf(thinned)).toBe(20_002);
    expect(controlAt(thinned, 1003)).toBe(1003);
    expect(gradientAt(thinned, 1002)).toBe(-9);
    expect(controlAt(thinned, 8)).toBeNaN();
    expect(controlAt(thinned, 20_001)).toBeNaN();
    expect(holdsAllControls(thinned)).toBe(false);
    expect(Array.from(stepGradient(thinned))).toEqual([42]);
    expect(controlCountOf(whole)).toBe(2);
    expect(controlAt(whole, 1)).toBe(2);
    expect(controlAt(whole, 2)).toBeNaN();
    expect(gradientAt(whole, 1)).toBe(-4);
    expect(holdsAllControls(whole)).toBe(true);
    expect(stepGradient(whole)).toBe(whole.gradient);
  });

  it('the readout shows the first entries and the true count', () => {
    expect(formatVector(thinned.controls, 8, 4, 20_002)).toBe('(10, 11, 12, 13, … (20002 values))');
    expect(formatVector(whole.controls)).toBe('(1, 2)');
  });
});

/** A solver over a fake clock and scheduler; returns its messages and a way to run its tasks. */
function solverHarness(): {
  handle(m: ToWorker): void;
  frames(): Frame[];
  run(until: () => boolean): void;
  transfers(f: Frame): Transferable[];
  dispose(): void;
} {
  const messages: FromWorker[] = [];
  const transfers: Transferable[][] = [];
  const port: PortLike = {
    postMessage(m, t) {
      messages.push(m);
      transfers.push(t ?? []);
    },
  };
  let t = 0;
  const tasks: (() => void)[] = [];
  const solver = createSolver(port, {
    now: () => (t += 1),
    schedule: (cb) => {
      tasks.push(cb);
      return () => undefined;
    },
  });
  const frames = (): Frame[] => messages.filter((m): m is Frame => m.type === 'frame');
  return {
    handle: (m) => solver.handle(m),
    frames,
    run(until) {
      // Acknowledged as the page does once drawn: the worker's credit for the next frame.
      let acked = 0;
      for (let k = 0; k < 400 && !until(); k++) {
        tasks.shift()?.();
        for (const f of frames().slice(acked)) solver.handle({ type: 'ack', frameId: f.frameId });
        acked = frames().length;
      }
    },
    transfers: (f) => transfers[messages.indexOf(f)] ?? [],
    dispose: () => solver.dispose(),
  };
}

describe('worker frames at N = 5,000 with god forces (10,002 controls)', () => {
  const n = 5000;
  const s: Scenario = {
    ...lectureScenario(),
    steps: n,
    dt: 1e-4,
    controls: 'both',
    effort: 1e-6,
    gradient: 'auto',
    keyframes: [{ step: 2500, position: [3, 1], velocity: null, weight: 1 }],
    optimizer: { method: 'gd-line-search', stepSize: 0.01, momentum: 0.9, maxIterations: 1_000_000 },
  };
  const configure = (playing: boolean, runId: number): ToWorker => ({
    type: 'configure',
    runId,
    scenario: s,
    warmStart: null,
    playing,
    speed: 'max',
    // Columns a_3780x, a_3780y: 30 steps from the nearest arrow (every 125th step, moved at most one
    // bucket of ~20 steps), so no index is kept twice.
    sensitivities: { col0: 7562, ncols: 2, step0: 40, step1: 50 },
  });

  it('a streaming run sends the entries the page reads; a paused run sends them all', () => {
    expect(2 * n + 2).toBeGreaterThan(THIN_CONTROLS_ABOVE);
    const h = solverHarness();
    // Paused at iteration 0: the whole vectors.
    h.handle(configure(false, 1));
    h.run(() => h.frames().length > 0);
    const paused = h.frames()[0]!;
    expect(paused.thinnedControls).toBeUndefined();
    expect(paused.controls.length).toBe(2 * n + 2);
    // Playing: frames of iterates while the run streams, thinned.
    h.handle(configure(true, 2));
    h.run(() => h.frames().some((f) => f.runId === 2 && f.iteration > 0));
    const f = h.frames().find((g) => g.runId === 2 && g.iteration > 0)!;
    h.handle({ type: 'pause' });
    h.dispose();
    expect(f).toBeDefined();
    const t = f.thinnedControls!;
    expect(t.count).toBe(2 * n + 2);
    // 8 first + 40 arrows x 2 (arrow step 0 is among the first) + 2 columns.
    const arrows = forceArrowSteps(n, FORCE_ARROWS, f.trajectorySteps!);
    expect(arrows.length).toBe(40);
    expect(t.indices.length).toBe(8 + 2 * 39 + 2);
    expect(f.controls.length).toBe(t.indices.length);
    expect(f.gradient.length).toBe(t.indices.length);
    // The arrows' inputs and the table's columns are there, with the velocity controls.
    for (const i of arrows) expect(Number.isNaN(controlAt(f, 2 + 2 * i + 1))).toBe(false);
    expect(Number.isNaN(gradientAt(f, 7563))).toBe(false);
    expect(controlAt(f, 0)).toBe(f.controls[0]);
    // 20 B per kept control (value, gradient, index) instead of 16 B for every one of 10,002.
    expect(f.controls.byteLength + f.gradient.byteLength + t.indices.byteLength).toBe(20 * 88);
    // The indices travel with the frame, transferred.
    expect(frameTransferables(f)).toContain(t.indices.buffer);
    expect(h.transfers(f)).toContain(t.indices.buffer);
    // max |g_j| is over every control: at least every kept one's.
    let kept = 0;
    for (let k = 0; k < f.gradient.length; k++) kept = Math.max(kept, Math.abs(f.gradient[k]!));
    expect(t.gradientMaxAbs).toBeGreaterThanOrEqual(kept);
    expect(t.gradientMaxAbs).toBeGreaterThan(0);
  });
});
