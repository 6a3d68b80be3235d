/**
 * The landscape after a burst of retargets (the e2e re-centre test's key presses, issue 10 §7), through
 * the solver with the fake clock: T then Shift+Right x3 and Shift+Up move the lecture's target
 * (16, 0) -> (18, 0) -> (20, 0) -> (22, 0) -> (22, 2), each a retarget of the same Problem, warm from
 * the previous run. The last landscape message must be the last run's grid, and its innermost ring of
 * at least 40 points (the bowl's bottom as the browser test finds it) must centre on that run's
 * optimum u* = (x̂ / 9, (ŷ + 352.8) / 9) to better than one half grid spacing, whatever the timing.
 */
import { describe, expect, test } from 'vitest';
import { lectureScenario } from '../../src/core/index.ts';
import type { FromWorker, LandscapeFrame, PortLike } from '../../src/worker/protocol.ts';
import { createSolver } from '../../src/worker/solver.ts';
import { FakeTime } from './workerHarness.ts';

/** Miss of the innermost ring's mean from u* of target (x, y), in half grid spacings (as landscape.spec.ts). */
function ringMiss(l: LandscapeFrame, x: number, y: number): number {
  const star = [x / 9, (y + 352.8) / 9] as const;
  const order = Array.from(l.levels.keys()).sort((a, b) => l.levels[a]! - l.levels[b]!);
  for (const li of order) {
    const pts: [number, number][] = [];
    for (let q = 0; q + 1 < l.lineStarts.length; q++) {
      if (l.lineLevel[q] !== li) continue;
      for (let k = l.lineStarts[q]!; k < l.lineStarts[q + 1]!; k++)
        pts.push([l.lineXY[2 * k]!, l.lineXY[2 * k + 1]!]);
    }
    if (pts.length < 40) continue;
    const ring = pts.slice(0, -1); // a closed line repeats its first point
    const c0 = ring.reduce((s, p) => s + p[0], 0) / ring.length;
    const c1 = ring.reduce((s, p) => s + p[1], 0) / ring.length;
    return Math.max(Math.abs(c0 - star[0]), Math.abs(c1 - star[1])) / ((l.a1 - l.a0) / 120);
  }
  return Infinity;
}

describe('landscape after four retargets', () => {
  // tickMs: clock advance per read (work takes time, so grids take several slices); gapMs: time between
  // two key presses; firstMs: time the first run had before the presses.
  test.each([
    [0, 16, 100],
    [2, 1, 600],
    [0.2, 16, 600],
    [0.5, 1, 2000],
    [1, 33, 600],
    [1, 300, 2000],
  ])(
    'tick %s ms, presses %s ms apart after %s ms: the last grid is the last run’s, centred on its u*',
    (tickMs, gapMs, firstMs) => {
      const time = new FakeTime(tickMs);
      const messages: FromWorker[] = [];
      let solver: ReturnType<typeof createSolver> | null = null;
      const port: PortLike = {
        postMessage(m) {
          messages.push(m);
          if (m.type === 'frame') time.schedule(() => solver?.handle({ type: 'ack', frameId: m.frameId }), 3);
        },
      };
      solver = createSolver(port, { now: time.now, schedule: time.schedule });
      solver.handle({ type: 'landscape', on: true });
      const targets: [number, number][] = [
        [16, 0],
        [18, 0],
        [20, 0],
        [22, 0],
        [22, 2],
      ];
      targets.forEach(([x, y], k) => {
        const s = lectureScenario();
        s.keyframes[0]!.position = [x, y];
        solver.handle({
          type: 'configure',
          runId: k + 1,
          scenario: s,
          warmStart: 'previous',
          playing: true,
          speed: 2,
          sensitivities: null,
        });
        time.advance(k === 0 ? firstMs : gapMs);
      });
      time.advance(30_000);
      const last = messages.filter((m): m is LandscapeFrame => m.type === 'landscape').at(-1)!;
      expect(last.runId).toBe(5);
      expect(last.side).toBe(61);
      expect(ringMiss(last, 22, 2)).toBeLessThan(1);
      // And not the first target's bowl: its u* is 4/9 m/s away in v0x, many half spacings.
      expect(ringMiss(last, 16, 0)).toBeGreaterThan(5);
      solver.dispose();
    },
  );
});

describe('landscape box after a retarget', () => {
  test('a new bowl bottom near the old box’s edge gets a new box: its inner contours are not cut off', () => {
    // The lecture's first grid (at iteration 0) spans v0x 0.364..2.414. The target (21, 0) puts u* at
    // v0x = 21/9 = 2.333, inside that box but 0.08 from its edge: kept, the box would cut the bowl's
    // inner rings there and their mean would miss u* (the re-centre e2e test's 1.77 half spacings).
    const time = new FakeTime(0);
    const messages: FromWorker[] = [];
    let solver: ReturnType<typeof createSolver> | null = null;
    const port: PortLike = {
      postMessage(m) {
        messages.push(m);
        if (m.type === 'frame') time.schedule(() => solver?.handle({ type: 'ack', frameId: m.frameId }), 3);
      },
    };
    solver = createSolver(port, { now: time.now, schedule: time.schedule });
    solver.handle({ type: 'landscape', on: true });
    const configure = (runId: number, x: number, y: number): void => {
      const s = lectureScenario();
      s.keyframes[0]!.position = [x, y];
      solver.handle({
        type: 'configure',
        runId,
        scenario: s,
        warmStart: 'previous',
        playing: false,
        speed: 2,
        sensitivities: null,
      });
    };
    configure(1, 16, 0);
    time.advance(500);
    const first = messages.filter((m): m is LandscapeFrame => m.type === 'landscape').at(-1)!;
    expect(first.a0).toBeCloseTo(0.3638888888888887, 12);
    expect(first.a1).toBeCloseTo(2.4138888888888888, 12);
    configure(2, 21, 0);
    time.advance(1000);
    const moved = messages.filter((m): m is LandscapeFrame => m.type === 'landscape').at(-1)!;
    expect(moved.runId).toBe(2);
    // u* = (21/9, 39.2) at least a tenth of the box's width from each edge, and the bowl centred on it.
    const margin = 0.1 * (moved.a1 - moved.a0);
    expect(21 / 9).toBeLessThan(moved.a1 - margin);
    expect(21 / 9).toBeGreaterThan(moved.a0 + margin);
    expect(ringMiss(moved, 21, 0)).toBeLessThan(1);
    solver.dispose();
  });
});
