// Contracts of the UI's trajectory reading (src/ui/stateLayout.ts and its users decimate.ts, view.ts,
// tableCopy.ts): every position comes through the frame's layout, so a made-up system with nx = 6 and
// two bodies (the second's position at components 4, 5, its velocity slots shared with the first: a
// deliberately odd layout) is read exactly, and the point mass reads as before.
import { describe, expect, it } from 'vitest';
import type { StateLayout } from '../../src/worker/protocol.ts';
import { lectureScenario } from '../../src/core/index.ts';
import type { ControlMode, Scenario } from '../../src/core/index.ts';
import {
  POINT_MASS_LAYOUT,
  arcBodies,
  bodyPosition,
  bodyVelocity,
  bodyX,
  bodyY,
  controlPlaces,
  isWholeArc,
  keyframeBody,
  stateCount,
  stateNames,
} from '../../src/ui/stateLayout.ts';
import { decimateTrajectory, trajectoryBounds } from '../../src/ui/decimate.ts';
import { trajectoryBox } from '../../src/ui/view.ts';
import { shownBlock } from '../../src/ui/tableCopy.ts';
import type { Frame } from '../../src/worker/protocol.ts';

/** Two bodies in a 6-component state: a = (x0, x1) moving with (x2, x3); b at (x4, x5), no velocity slot of its own. */
const TWO: StateLayout = {
  nx: 6,
  bodies: [
    { name: 'a', x: 0, y: 1, vx: 2, vy: 3 },
    { name: 'b', x: 4, y: 5, vx: 2, vy: 3 },
  ],
};

/** x_i = [i, 10 i, 0.5, -0.5, 100 + i, -i] for i = 0..n-1. */
function twoBodyTrajectory(n1: number): Float64Array {
  const t = new Float64Array(6 * n1);
  for (let i = 0; i < n1; i++) t.set([i, 10 * i, 0.5, -0.5, 100 + i, -i], 6 * i);
  return t;
}

describe('stateLayout', () => {
  it('reads each body of an nx = 6 trajectory at its own components', () => {
    const t = twoBodyTrajectory(5);
    expect(stateCount(t, TWO)).toBe(5);
    expect(stateCount(t.subarray(0, 29), TWO)).toBe(4); // a trailing partial state is not a state
    expect(bodyX(t, TWO, 0, 3)).toBe(3);
    expect(bodyY(t, TWO, 0, 3)).toBe(30);
    expect(bodyX(t, TWO, 1, 3)).toBe(103);
    expect(bodyY(t, TWO, 1, 3)).toBe(-3);
    expect(bodyPosition(t, TWO, 1, 4)).toEqual([104, -4]);
    expect(bodyVelocity(t, TWO, 0, 2)).toEqual([0.5, -0.5]);
    expect(bodyPosition(t, TWO, 0, 5)).toBeNull();
    expect(bodyPosition(t, TWO, 0, -1)).toBeNull();
    expect(bodyPosition(t, TWO, 0, 1.5)).toBeNull();
    expect(isWholeArc(t, TWO, 4)).toBe(true);
    expect(isWholeArc(t, TWO, 5)).toBe(false);
    expect(isWholeArc(t, POINT_MASS_LAYOUT, 4)).toBe(false); // 30 numbers are not 5 point-mass states
  });

  it('reads the point mass as [x, y, xdot, ydot]', () => {
    const t = new Float64Array([0, 0, 1, 40, 1, 40, 1, 30.2]);
    expect(bodyPosition(t, POINT_MASS_LAYOUT, 0, 1)).toEqual([1, 40]);
    expect(bodyVelocity(t, POINT_MASS_LAYOUT, 0, 1)).toEqual([1, 30.2]);
    expect(stateNames(POINT_MASS_LAYOUT)).toEqual(['xpos', 'ypos', 'xvel', 'yvel']);
  });

  it('names the state rows by body, and components no body names by index', () => {
    expect(stateNames(TWO)).toEqual(['a xpos', 'a ypos', 'b xvel', 'b yvel', 'b xpos', 'b ypos']);
    const loose: StateLayout = { nx: 5, bodies: [{ name: 'tip', x: 0, y: 1, vx: 2, vy: 3 }] };
    expect(stateNames(loose)).toEqual(['xpos', 'ypos', 'xvel', 'yvel', 'x[4]']);
  });

  it('finds the bodies keyframes address (absent or out-of-range body: body 0)', () => {
    expect(arcBodies(TWO, [])).toEqual([0]);
    expect(arcBodies(TWO, [{ step: 3 }, { step: 4, body: 1 }, { step: 5, body: 1 }])).toEqual([0, 1]);
    expect(arcBodies(TWO, [{ step: 4, body: 1 }])).toEqual([1]);
    expect(keyframeBody(TWO, { step: 1, body: 7 })).toBe(0);
    expect(keyframeBody(TWO, { step: 1, body: 1.5 })).toBe(0);
  });

  it('places the controls as the core lays them out (no offset restated in the UI)', () => {
    const mode = (controls: ControlMode): Scenario => ({ ...lectureScenario(), controls });
    expect(controlPlaces(mode('initial-velocity'))).toEqual({
      nu: 2,
      velocityOffset: 0,
      forceOffset: -1,
      forceStride: 0,
      inputs: 'none',
    });
    expect(controlPlaces(mode('forces'))).toEqual({
      nu: 18,
      velocityOffset: -1,
      forceOffset: 0,
      forceStride: 2,
      inputs: 'forces',
    });
    expect(controlPlaces(mode('both'))).toEqual({
      nu: 20,
      velocityOffset: 0,
      forceOffset: 2,
      forceStride: 2,
      inputs: 'forces',
    });
  });
});

describe('decimation and bounds through the layout', () => {
  it('decimates one body of an nx = 6 arc exactly as the same positions in a point-mass arc', () => {
    const n1 = 50_001;
    const six = new Float64Array(6 * n1);
    const four = new Float64Array(4 * n1);
    for (let i = 0; i < n1; i++) {
      const s = i / (n1 - 1);
      const x = 30 * s + 0.5 * Math.sin(97 * s);
      const y = 40 * s - 45 * s * s + Math.cos(41 * s);
      six.set([7, 7, 0, 0, x, y], 6 * i); // body b carries the arc; body a sits still
      four.set([x, y, 0, 0], 4 * i);
    }
    const viaSix = decimateTrajectory(six, TWO, 1, 1000, [12_345]);
    const viaFour = decimateTrajectory(four, POINT_MASS_LAYOUT, 0, 1000, [12_345]);
    expect(viaSix).toEqual(viaFour);
    expect(viaSix.x.length).toBeLessThanOrEqual(1000 + 1 + 2);
    expect(viaSix.step).toContain(12_345);
  });

  it('bounds every body (the view contains both balls) and skips blown-up points', () => {
    const t = twoBodyTrajectory(4);
    t[6 * 2 + 4] = Number.MAX_VALUE; // body b at step 2 overflowed: left out whole
    expect(trajectoryBounds(t, TWO)).toEqual({ x0: 0, x1: 103, y0: -3, y1: 30 });
    const box = trajectoryBox(t, TWO);
    expect([box.x0, box.x1, box.y0, box.y1]).toEqual([0, 103, -3, 30]);
  });
});

describe('the copied table block', () => {
  it('reads states and sensitivities with stride nx and names rows from the layout', () => {
    const t = twoBodyTrajectory(3);
    // One control column, steps 0..2: dx_i[r]/du_0 = 1000 i + r.
    const values = new Float64Array(3 * 6);
    for (let c = 0; c < 3; c++) for (let r = 0; r < 6; r++) values[c * 6 + r] = 1000 * c + r;
    const win = { col0: 0, ncols: 1, step0: 0, step1: 3 };
    const frame = {
      trajectory: t,
      layout: TWO,
      sensitivities: { window: win, values },
      gradient: new Float64Array([2.5]),
      objective: 7,
      iteration: 4,
    } as unknown as Frame;
    const block = shownBlock(frame, win)!;
    expect(block.rows.map((r) => r.label)).toEqual([
      'a xpos',
      'a ypos',
      'b xvel',
      'b yvel',
      'b xpos',
      'b ypos',
      'da xpos/dc1',
      'da ypos/dc1',
      'db xvel/dc1',
      'db yvel/dc1',
      'db xpos/dc1',
      'db ypos/dc1',
    ]);
    expect(block.rows[4]!.values).toEqual([100, 101, 102]);
    expect(block.rows[5]!.values).toEqual([-0, -1, -2]);
    expect(block.rows[11]!.values).toEqual([5, 1005, 2005]);
    expect(block.gradientRow).toEqual([6]);
    expect(block.gradient).toEqual([2.5]);
  });
});

describe('a keyframe without a body addresses the model’s default body, as in the core', () => {
  it('the rope’s frames say its tip: the UI draws and keys that body, not the held end', async () => {
    const { ROPE_PRESETS, Problem } = await import('../../src/core/index.ts');
    const s = ROPE_PRESETS[0]!.scenario();
    const p = new Problem(s);
    const layout: StateLayout = {
      nx: p.model.nx,
      bodies: [...p.model.bodies],
      defaultBody: p.model.defaultBody,
    };
    expect(layout.defaultBody).toBe(15);
    expect(keyframeBody(layout, { step: 120 })).toBe(15);
    expect(keyframeBody(layout, { step: 120, body: 99 })).toBe(15);
    expect(keyframeBody(layout, { step: 120, body: 7 })).toBe(7);
    expect(arcBodies(layout, [{ step: 120 }, { step: 60, body: 3 }])).toEqual([3, 15]);
    // A layout that names no default (the point mass, recalled older frames): body 0.
    expect(keyframeBody(POINT_MASS_LAYOUT, { step: 120 })).toBe(0);
    expect(keyframeBody({ nx: TWO.nx, bodies: TWO.bodies }, { step: 120 })).toBe(0);
  });
});
