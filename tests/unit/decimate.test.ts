// Contracts of the UI's decimation helpers (src/ui/decimate.ts): a long arc is thinned to a bounded
// number of points that keeps the endpoints, every keyframe step and the extremes of x and y; a short
// arc is drawn whole; the convergence history is thinned the same way.
import { describe, expect, it } from 'vitest';
import {
  decimateSeries,
  decimateTrajectory,
  decimateTrajectoryCached,
  trajectoryBounds,
  trajectoryBoundsCached,
} from '../../src/ui/decimate.ts';
import { POINT_MASS_LAYOUT as PM } from '../../src/ui/stateLayout.ts';

/** A ballistic-looking trajectory of n1 points with a wiggle, flat [x, y, vx, vy]. */
function trajectory(n1: number): Float64Array {
  const t = new Float64Array(4 * n1);
  for (let i = 0; i < n1; i++) {
    const s = i / (n1 - 1);
    t[4 * i] = 30 * s + 0.5 * Math.sin(97 * s);
    t[4 * i + 1] = 40 * s - 45 * s * s + Math.cos(41 * s);
    t[4 * i + 2] = 1;
    t[4 * i + 3] = -1;
  }
  return t;
}

describe('decimateTrajectory', () => {
  it('keeps every point of a short arc, in order', () => {
    const t = trajectory(10);
    const d = decimateTrajectory(t, PM, 0, 2000, [9]);
    expect(d.step).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9]);
    expect(d.x[3]).toBe(t[12]);
    expect(d.y[3]).toBe(t[13]);
  });

  it('bounds the point count of a 100,001-point arc and keeps endpoints and keyframe steps exactly', () => {
    const n1 = 100_001;
    const t = trajectory(n1);
    const keep = [12_345, 50_000, 77_777, 99_999, 100_000];
    const d = decimateTrajectory(t, PM, 0, 2000, keep);
    expect(d.x.length).toBeLessThanOrEqual(2000 + keep.length + 2);
    expect(d.x.length).toBeGreaterThan(1000);
    expect(d.x.length).toBe(d.y.length);
    expect(d.step.length).toBe(d.x.length);
    expect(d.step[0]).toBe(0);
    expect(d.step[d.step.length - 1]).toBe(n1 - 1);
    for (const k of keep) {
      const j = d.step.indexOf(k);
      expect(j).toBeGreaterThanOrEqual(0);
      expect(d.x[j]).toBe(t[4 * k]);
      expect(d.y[j]).toBe(t[4 * k + 1]);
    }
    // Strictly increasing steps: no duplicates, drawn in time order.
    for (let j = 1; j < d.step.length; j++) expect(d.step[j]!).toBeGreaterThan(d.step[j - 1]!);
    // Each kept point is the trajectory's point at its step.
    for (let j = 0; j < d.step.length; j += 97) {
      expect(d.x[j]).toBe(t[4 * d.step[j]!]);
      expect(d.y[j]).toBe(t[4 * d.step[j]! + 1]);
    }
  });

  it('preserves the extremes of x and y', () => {
    const n1 = 54_321;
    const t = trajectory(n1);
    // A one-step spike that stride sampling would miss.
    t[4 * 31_337 + 1] = 500;
    t[4 * 4_242] = -300;
    const d = decimateTrajectory(t, PM, 0, 1000);
    let xmin = Infinity;
    let xmax = -Infinity;
    let ymin = Infinity;
    let ymax = -Infinity;
    for (let i = 0; i < n1; i++) {
      xmin = Math.min(xmin, t[4 * i]!);
      xmax = Math.max(xmax, t[4 * i]!);
      ymin = Math.min(ymin, t[4 * i + 1]!);
      ymax = Math.max(ymax, t[4 * i + 1]!);
    }
    expect(Math.min(...d.x)).toBe(xmin);
    expect(Math.max(...d.x)).toBe(xmax);
    expect(Math.min(...d.y)).toBe(ymin);
    expect(Math.max(...d.y)).toBe(ymax);
    expect(ymax).toBe(500);
    expect(xmin).toBe(-300);
    expect(d.x.length).toBeLessThanOrEqual(1002);
  });

  it('ignores keep steps outside the trajectory and handles the empty case', () => {
    const d = decimateTrajectory(trajectory(5000), PM, 0, 100, [-1, 5000, 2.5, 10]);
    expect(d.step).toContain(10);
    expect(d.step).not.toContain(5000);
    expect(d.x.length).toBeLessThanOrEqual(103);
    expect(decimateTrajectory(new Float64Array(0), PM, 0, 100)).toEqual({ x: [], y: [], step: [] });
  });
});

describe('decimateSeries', () => {
  it('returns short series whole and bounds long ones, keeping first, last and extremes', () => {
    expect(decimateSeries([1, 2, 3], [5, 4, 3], 10)).toEqual({ x: [1, 2, 3], y: [5, 4, 3] });
    const n = 20_000;
    const x = Array.from({ length: n }, (_, i) => i);
    const y = x.map((i) => Math.exp(-i / 3000) * (1 + 0.1 * Math.sin(i)));
    y[12_000] = 1e-9;
    const d = decimateSeries(x, y, 1500);
    expect(d.x.length).toBeLessThanOrEqual(1500);
    expect(d.x[0]).toBe(0);
    expect(d.x[d.x.length - 1]).toBe(n - 1);
    expect(Math.min(...d.y)).toBe(1e-9);
    expect(Math.max(...d.y)).toBe(Math.max(...y));
    for (let j = 1; j < d.x.length; j++) expect(d.x[j]!).toBeGreaterThan(d.x[j - 1]!);
  });
});

describe('trajectoryBounds and the cached forms', () => {
  it('bounds the finite points and remembers results per array', () => {
    const t = trajectory(1000);
    t[4 * 10] = NaN;
    t[4 * 20 + 1] = Infinity;
    let x0 = Infinity;
    let y1 = -Infinity;
    for (let i = 0; i < 1000; i++) {
      if (i === 10 || i === 20) continue;
      x0 = Math.min(x0, t[4 * i]!);
      y1 = Math.max(y1, t[4 * i + 1]!);
    }
    const b = trajectoryBounds(t, PM);
    expect(b.x0).toBe(x0);
    expect(b.y1).toBe(y1);
    expect(trajectoryBoundsCached(t, PM)).toEqual(b);
    expect(trajectoryBoundsCached(t, PM)).toBe(trajectoryBoundsCached(t, PM));
    const d = decimateTrajectoryCached(t, PM, 0, 100, [500]);
    expect(decimateTrajectoryCached(t, PM, 0, 100, [500])).toBe(d);
    expect(decimateTrajectoryCached(t, PM, 0, 100, [501])).not.toBe(d);
    expect(d).toEqual(decimateTrajectory(t, PM, 0, 100, [500]));
    expect(trajectoryBounds(new Float64Array(0), PM).x0).toBe(Infinity);
  });
});
