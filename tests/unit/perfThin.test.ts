// Thinned trajectories for long runs (issue 9 §4): the worker sends only the states the chart and the
// table need at N = 100,000 (src/core/thin.ts, src/worker/frameTrajectory.ts) and the UI reads states by
// step through src/ui/frameStates.ts. Checked: which steps are kept (endpoints, keyframes, table rows,
// every extreme of each body, so the bounding box is exact), the lookups, a real worker frame at
// N = 100,000 (its states equal the full simulation's bit for bit, 2 % of the size), and the UI's
// decimation of a thinned arc reporting the true steps.
import { describe, expect, it } from 'vitest';
import { Problem, lectureScenario, simulate } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import {
  THIN_ABOVE_STATES,
  gatherStates,
  indexOfStep,
  nearestIndexOfStep,
  thinnedSteps,
} from '../../src/core/thin.ts';
import type { FromWorker, PortLike } from '../../src/worker/protocol.ts';
import { frameTransferables } from '../../src/worker/protocol.ts';
import type { Frame } from '../../src/worker/protocol.ts';
import { createSolver } from '../../src/worker/solver.ts';
import { THIN_POINTS } from '../../src/worker/frameTrajectory.ts';
import {
  nearestStateIndex,
  stateAt,
  heldStates,
  stateIndexOf,
  stepOfState,
} from '../../src/ui/frameStates.ts';
import { decimateTrajectory, trajectoryBounds } from '../../src/ui/decimate.ts';

const BALL = [{ name: 'ball', x: 0, y: 1, vx: 2, vy: 3 }];

/** A wiggly 2-body trajectory with stride 6 ([x1, y1, x2, y2, pad, pad] per step). */
function twoBodies(states: number): Float64Array {
  const x = new Float64Array(6 * states);
  for (let i = 0; i < states; i++) {
    x[6 * i] = i;
    x[6 * i + 1] = Math.sin(i / 37) + (i === 12_345 ? 5 : 0); // one spike
    x[6 * i + 2] = Math.cos(i / 101);
    x[6 * i + 3] = -i / states + (i === 54_321 ? -3 : 0);
  }
  return x;
}

describe('thinnedSteps', () => {
  it('keeps every step of a trajectory up to THIN_ABOVE_STATES states', () => {
    const x = new Float64Array(4 * THIN_ABOVE_STATES);
    expect(Array.from(thinnedSteps(x, 4, BALL, THIN_ABOVE_STATES, 100, []))).toEqual(
      Array.from({ length: THIN_ABOVE_STATES }, (_, i) => i),
    );
  });

  it('keeps endpoints, the forced steps, and every extreme of each body: the bounding box is exact', () => {
    const states = 100_001;
    const x = twoBodies(states);
    const bodies = [
      { name: 'a', x: 0, y: 1, vx: 4, vy: 5 },
      { name: 'b', x: 2, y: 3, vx: 4, vy: 5 },
    ];
    const steps = thinnedSteps(x, 6, bodies, states, 2048, [50_000, 777, 778, -3, 200_000, 1.5]);
    for (let j = 1; j < steps.length; j++) expect(steps[j]!).toBeGreaterThan(steps[j - 1]!);
    for (const k of [0, 50_000, 777, 778, states - 1, 12_345, 54_321])
      expect(indexOfStep(steps, k)).toBeGreaterThanOrEqual(0);
    // 256 buckets per body (2048 / (4 * 2)), at most 4 steps each per body, plus 5 forced ones.
    expect(steps.length).toBeLessThanOrEqual(2048 + 5);
    expect(steps.length).toBeGreaterThan(1000);
    for (const b of bodies) {
      let lo = Infinity;
      let hi = -Infinity;
      let klo = Infinity;
      let khi = -Infinity;
      for (let i = 0; i < states; i++) {
        lo = Math.min(lo, x[6 * i + b.y]!);
        hi = Math.max(hi, x[6 * i + b.y]!);
      }
      for (const i of steps) {
        klo = Math.min(klo, x[6 * i + b.y]!);
        khi = Math.max(khi, x[6 * i + b.y]!);
      }
      expect([klo, khi]).toEqual([lo, hi]);
    }
    const packed = gatherStates(x, 6, steps);
    expect(packed.length).toBe(6 * steps.length);
    const j = indexOfStep(steps, 12_345);
    expect(Array.from(packed.subarray(6 * j, 6 * j + 6))).toEqual(
      Array.from(x.subarray(6 * 12_345, 6 * 12_346)),
    );
  });

  it('finds a step, or the nearest kept one (the lower on a tie)', () => {
    const steps = Int32Array.from([0, 3, 10, 11, 20]);
    expect([0, 3, 10, 11, 20, 4, -1, 21].map((s) => indexOfStep(steps, s))).toEqual([
      0, 1, 2, 3, 4, -1, -1, -1,
    ]);
    expect([0, 1, 2, 6, 7, 15, 16, 99, -5].map((s) => nearestIndexOfStep(steps, s))).toEqual([
      0, 0, 1, 1, 2, 3, 4, 4, 0,
    ]);
    expect(nearestIndexOfStep(new Int32Array(0), 3)).toBe(-1);
  });
});

describe('the UI reads a thinned frame by step', () => {
  const f = {
    trajectory: Float64Array.from([0, 0, 1, 1, 5, 6, 1, 1, 9, 7, 1, 1]),
    trajectorySteps: Int32Array.from([0, 500, 9000]),
    layout: { nx: 4, bodies: [{ name: 'ball', x: 0, y: 1, vx: 2, vy: 3 }] },
  };
  it('stateAt, stateIndexOf, stepOfState, nearestStateIndex, heldStates', () => {
    expect(heldStates(f)).toBe(3);
    expect([stateAt(f, 500, 0), stateAt(f, 500, 1), stateAt(f, 9000, 1)]).toEqual([5, 6, 7]);
    expect(stateAt(f, 501, 0)).toBeNaN();
    expect([
      stateIndexOf(f, 9000),
      stateIndexOf(f, 7),
      stepOfState(f, 1),
      nearestStateIndex(f, 4000),
    ]).toEqual([2, -1, 500, 1]);
    const whole = { trajectory: new Float64Array(12) };
    expect([
      stateIndexOf(whole, 2),
      stateIndexOf(whole, 3),
      stepOfState(whole, 2),
      nearestStateIndex(whole, 7),
    ]).toEqual([2, -1, 2, 2]);
  });
  it('decimateTrajectory of a thinned arc reports the true steps and keeps held keyframe steps', () => {
    const d = decimateTrajectory(f.trajectory, f.layout, 0, 2, [500, 501], f.trajectorySteps);
    expect(d.step).toEqual([0, 500, 9000]);
    expect(d.x).toEqual([0, 5, 9]);
  });
});

describe('a worker frame at N = 100,000', () => {
  it('carries the states at ~2,100 steps, equal to the full simulation, with the keyframe and the table rows', () => {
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
    const n = 100_000;
    const s: Scenario = {
      ...lectureScenario(),
      steps: n,
      dt: 1e-4,
      keyframes: [{ step: 50_000, position: [3, 1], velocity: null, weight: 1 }],
    };
    solver.handle({
      type: 'configure',
      runId: 1,
      scenario: s,
      warmStart: null,
      playing: false,
      speed: 'max',
      sensitivities: { col0: 0, ncols: 2, step0: 40, step1: 50 },
    });
    for (let k = 0; k < 20 && !messages.some((m) => m.type === 'frame'); k++) tasks.shift()?.();
    const f = messages.find((m): m is Frame => m.type === 'frame');
    solver.dispose();
    expect(f).toBeDefined();
    const steps = f!.trajectorySteps!;
    expect(steps).toBeInstanceOf(Int32Array);
    expect(f!.trajectory.length).toBe(4 * steps.length);
    expect(steps.length).toBeGreaterThan(1000);
    expect(steps.length).toBeLessThanOrEqual(THIN_POINTS + 10 + 1 + 2);
    // 2 % of the 3.2 MB a whole trajectory takes.
    expect(f!.trajectory.byteLength + steps.byteLength).toBeLessThan(0.03 * 8 * 4 * (n + 1));
    for (const k of [0, n, 50_000, ...Array.from({ length: 10 }, (_, c) => 40 + c)])
      expect(indexOfStep(steps, k)).toBeGreaterThanOrEqual(0);
    const full = simulate(new Problem(s), Float64Array.from(s.start.velocity));
    for (let j = 0; j < steps.length; j += 97)
      for (let r = 0; r < 4; r++) expect(f!.trajectory[4 * j + r]).toBe(full[4 * steps[j]! + r]);
    expect(stateAt(f!, 50_000, 1)).toBe(full[4 * 50_000 + 1]);
    // The bounding box of what is drawn is the whole arc's.
    expect(trajectoryBounds(f!.trajectory, f!.layout)).toEqual(trajectoryBounds(full, f!.layout));
    // The steps travel with the frame, transferred.
    expect(frameTransferables(f!)).toContain(steps.buffer);
    expect(transfers[messages.indexOf(f!)]).toContain(steps.buffer);
  });
});
