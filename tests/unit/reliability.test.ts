/**
 * Reliability contracts that need no browser (issue 10): the watchdog's idea of a stalled worker and
 * the restart guard (src/ui/watchdog.ts), view bounds that skip the overflow sentinel (decimate.ts),
 * the core's length checks on control vectors, and the best iterate kept after a divergence.
 */
import { describe, expect, test } from 'vitest';
import {
  Problem,
  createOptimizer,
  lectureScenario,
  simulate,
  tableBlock,
  finiteDifferenceGradient,
} from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import { trajectoryBounds } from '../../src/ui/decimate.ts';
import { POINT_MASS_LAYOUT as PM } from '../../src/ui/stateLayout.ts';
import { RestartGuard, Watchdog } from '../../src/ui/watchdog.ts';

describe('Watchdog', () => {
  /** A watchdog checked every 500 ms from t = 0 up to `until` (ms); returns the first stalled time or null. */
  function firstStall(w: Watchdog, from: number, until: number): number | null {
    for (let t = from; t <= until; t += 500) if (w.stalled(t)) return t;
    return null;
  }

  test('an unanswered configure counts as a stall after the timeout, not before', () => {
    const w = new Watchdog(3000, 1500);
    w.reset(0);
    w.requested(1000);
    expect(firstStall(w, 0, 10_000)).toBe(4500); // first check more than 3000 ms after 1000
  });

  test('a run that goes on owes frames; a stopped or paused one owes nothing', () => {
    const w = new Watchdog(3000, 1500);
    w.reset(0);
    w.requested(0);
    w.frame(10, true, true); // iteration 0, playing
    w.acked(20);
    expect(firstStall(w, 0, 3000)).toBeNull();
    expect(w.stalled(3500)).toBe(true); // 3480 ms since the ack, still owed
    const idle = new Watchdog(3000, 1500);
    idle.reset(0);
    idle.requested(0);
    idle.frame(10, true, false); // converged: no more frames are due
    idle.acked(20);
    expect(firstStall(idle, 0, 60_000)).toBeNull();
  });

  test('frames held by the UI (not yet acknowledged) never count against the worker', () => {
    const w = new Watchdog(3000, 1500);
    w.reset(0);
    w.frame(0, true, true);
    expect(firstStall(w, 0, 60_000)).toBeNull();
    w.acked(60_000);
    expect(firstStall(w, 60_000, 70_000)).toBe(63_500);
  });

  test('a stale frame does not answer the newest request, but shows the worker is alive', () => {
    const w = new Watchdog(3000, 1500);
    w.reset(0);
    w.requested(0);
    w.frame(2500, false, true);
    w.acked(2500);
    expect(w.stalled(5000)).toBe(false);
    expect(w.silenceMs(5000)).toBe(2500);
    expect(w.stalled(5600)).toBe(true);
  });

  test('a blocked main thread (checks far apart) forgives the silence', () => {
    const w = new Watchdog(3000, 1500);
    w.reset(0);
    w.requested(0);
    expect(w.stalled(500)).toBe(false);
    expect(w.stalled(8000)).toBe(false); // 7.5 s since the last check: our own delay
    expect(firstStall(w, 8500, 20_000)).toBe(11_500); // more than 3 s of real silence since then
  });

  test('invalid and error messages answer the request', () => {
    const w = new Watchdog(3000, 1500);
    w.reset(0);
    w.requested(0);
    w.message(100);
    expect(firstStall(w, 0, 60_000)).toBeNull();
  });
});

describe('RestartGuard', () => {
  test('a second failure on the same scenario within the window is not restarted', () => {
    const g = new RestartGuard(10_000, 3);
    expect(g.mayRestart(0, 'lecture')).toBe(true);
    expect(g.mayRestart(4000, 'lecture')).toBe(false);
    // Later than the window, or on another scenario, it is.
    const h = new RestartGuard(10_000, 3);
    expect(h.mayRestart(0, 'lecture')).toBe(true);
    expect(h.mayRestart(10_001, 'lecture')).toBe(true);
    expect(h.mayRestart(12_000, 'drag')).toBe(true);
  });

  test('at most maxRestarts in the window, whatever the scenario', () => {
    const g = new RestartGuard(10_000, 3);
    expect([0, 1000, 2000, 3000].map((t, i) => g.mayRestart(t, `s${i}`))).toEqual([true, true, true, false]);
    expect(g.mayRestart(10_500, 's9')).toBe(true); // the first one left the window
  });
});

describe('view bounds', () => {
  test('skip the overflow sentinel and blow-up points, keep the finite rest', () => {
    const M = Number.MAX_VALUE;
    const traj = new Float64Array([0, 0, 1, 40, 5, 3, 0, 0, M, -M, 0, 0, 2e12, 1, 0, 0, -1, 7, 0, 0]);
    expect(trajectoryBounds(traj, PM)).toEqual({ x0: -1, x1: 5, y0: 0, y1: 7 });
    const all = trajectoryBounds(new Float64Array([M, M, 0, 0, -M, NaN, 0, 0]), PM);
    expect(all.x0 > all.x1).toBe(true); // none: the caller ignores the arc
  });
});

describe('core entry points check the control vector’s length', () => {
  const both: Scenario = { ...lectureScenario(), controls: 'both' };
  const p = new Problem(both);

  test('simulate, valueAndGradient, finite differences and the table refuse a u of another problem', () => {
    const twoControls = new Float64Array([1, 40]); // the lecture's u, paired with a 'both' problem
    expect(p.nu).toBe(20);
    const msg = 'the control vector u has 2 entries, but this problem has nu = 20 controls';
    expect(() => simulate(p, twoControls)).toThrow(msg);
    expect(() => p.value(twoControls)).toThrow(msg);
    expect(() => p.valueAndGradient(twoControls, new Float64Array(20))).toThrow(msg);
    expect(() => p.valueAndGradient(p.initialControls(), new Float64Array(2))).toThrow(
      'the gradient buffer has 2 entries, but this problem has nu = 20 controls',
    );
    expect(() => finiteDifferenceGradient(p, twoControls, new Float64Array(20))).toThrow(msg);
    expect(() => tableBlock(p, twoControls, 0)).toThrow(msg);
    // The right length works: the lecture's objective at its initial guess.
    expect(p.value(p.initialControls())).toBeCloseTo(100.84, 10);
  });
});

describe('a diverging run keeps its best iterate', () => {
  test('fixed-step GD above the stability limit: the lowest objective seen, with its own gradient and trajectory', () => {
    const s = lectureScenario();
    const problem = new Problem(s);
    const o = createOptimizer(problem, problem.initialControls(), {
      ...s.optimizer,
      method: 'gd',
      stepSize: 0.0124,
    });
    const seen: number[] = [o.objective];
    while (o.step() === null) seen.push(o.objective);
    expect(o.stopReason).toBe('diverged');
    expect(o.objective).toBe(Math.min(...seen));
    // Everything the optimizer holds belongs to that iterate.
    const g = new Float64Array(problem.nu);
    const check = new Problem(s);
    expect(check.valueAndGradient(o.u, g)).toBe(o.objective);
    expect(Array.from(o.gradient)).toEqual(Array.from(g));
    expect(Array.from(problem.x)).toEqual(Array.from(check.x));
  });
});
