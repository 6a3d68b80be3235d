/**
 * Slow is not dead: a worker in long work says so (`progress` from inside it, protocol.ts), the page
 * checks that message's shape (workerMessages.ts), and the watchdog (watchdog.ts) then reports "slow"
 * and never a stall while progress keeps coming; only silence is a stall. And the stability estimate,
 * one uninterruptible piece of 41 passes, is skipped by the size of the work, not by N alone.
 */
import { describe, expect, test } from 'vitest';
import { Problem, createOptimizer } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import { ropeAtScaleScenario } from '../../src/core/systems/rope/rope.ts';
import { readWorkerMessage } from '../../src/ui/workerMessages.ts';
import { Watchdog } from '../../src/ui/watchdog.ts';
import type { FromWorker, Progress } from '../../src/worker/protocol.ts';
import { newRun } from '../../src/worker/run.ts';
import { SOLVER_SETTINGS } from '../../src/worker/settings.ts';
import { StabilityLimit } from '../../src/worker/shapeCache.ts';
import { createSolver } from '../../src/worker/solver.ts';

function rope(M: number, N: number, method: Scenario['optimizer']['method'] = 'lbfgs'): Scenario {
  const s = ropeAtScaleScenario();
  return {
    ...s,
    steps: N,
    params: { ...s.params, particles: M },
    keyframes: [{ step: N, position: [3, -6], velocity: null, weight: 1, body: M - 1 }],
    optimizer: { ...s.optimizer, method },
  };
}

describe('progress from the worker', () => {
  test('long work sends progress with the run id before its frame; idle time sends none', () => {
    // Every reading of the clock is 50 ms later: the configure's evaluations and the first frame's
    // checks (dozens of sweeps) then last seconds on this clock, as they do at the largest sizes.
    let t = 0;
    const clock = (): number => (t += 50);
    const messages: FromWorker[] = [];
    const solver = createSolver(
      { postMessage: (m: FromWorker) => void messages.push(m) },
      { now: clock, progressNow: clock, schedule: () => () => {} },
    );
    solver.handle({
      type: 'configure',
      runId: 7,
      scenario: rope(8, 200),
      warmStart: null,
      playing: false,
      speed: 'max',
      sensitivities: null,
    });
    const progress = messages.filter((m): m is Progress => m.type === 'progress');
    expect(progress.length).toBeGreaterThan(1);
    expect(progress.every((p) => p.runId === 7)).toBe(true);
    expect(progress[0]!.busyMs).toBeGreaterThanOrEqual(SOLVER_SETTINGS.progressIntervalMs);
    // At most one per interval of work: each reading is 50 ms, so 10 readings apart at least.
    const frameAt = messages.findIndex((m) => m.type === 'frame');
    expect(frameAt).toBeGreaterThan(messages.indexOf(progress[0]!));
    for (const p of progress) expect(readWorkerMessage(p)).toEqual({ ok: true, message: p });
    // Idle (paused, nothing owed): a minute passes and an ack comes; no progress.
    const before = messages.length;
    t += 60_000;
    const frame = messages[frameAt] as Extract<FromWorker, { type: 'frame' }>;
    solver.handle({ type: 'ack', frameId: frame.frameId });
    expect(messages.slice(before).filter((m) => m.type === 'progress')).toEqual([]);
    solver.dispose();
  });

  test('a malformed progress is a worker fault, not a throw', () => {
    expect(readWorkerMessage({ type: 'progress', runId: 1, busyMs: null, evaluationMs: 0 }).ok).toBe(false);
    expect(readWorkerMessage({ type: 'progress', runId: '1', busyMs: 1, evaluationMs: 0 }).ok).toBe(false);
    expect(readWorkerMessage({ type: 'progress', runId: 1, busyMs: 1 }).ok).toBe(false);
  });
});

describe('the watchdog tells slow from dead', () => {
  test('progress every 500 ms: slow after 1 s, never stalled; when it stops, stalled 3 s later', () => {
    const w = new Watchdog(3000, 1500, 1000);
    w.reset(0);
    w.requested(0); // a configure: a frame is owed
    let stalledAt: number | null = null;
    for (let t = 0; t <= 20_000; t += 500) {
      if (t <= 10_000 && t > 0) w.progress(t - 10, 300);
      if (t === 500) expect(w.slow(t)).toBeNull(); // owed only 0.5 s
      if (t === 5000) expect(w.slow(t)).toEqual({ owedMs: 5000, evaluationMs: 300 });
      if (w.stalled(t)) {
        stalledAt = t;
        break;
      }
    }
    expect(stalledAt).toBe(13_000); // silent from 9,990 ms: 3,010 ms later
  });

  test('no progress at all: stalled after 3 s and never called slow', () => {
    const w = new Watchdog(3000, 1500, 1000);
    w.reset(0);
    w.requested(0);
    expect(w.slow(2000)).toBeNull();
    expect(w.stalled(2500)).toBe(false);
    expect(w.stalled(3500)).toBe(true);
  });

  test('a frame ends "slow"; progress from before the request does not make a new request slow', () => {
    const w = new Watchdog(3000, 1500, 1000);
    w.reset(0);
    w.requested(0);
    w.progress(1500, 0);
    expect(w.slow(2000)).not.toBeNull();
    w.frame(2100, true, false);
    w.acked(2200);
    expect(w.slow(2500)).toBeNull();
    w.requested(2600);
    expect(w.slow(4000)).toBeNull(); // no progress since the request
    w.progress(4100, 0);
    expect(w.slow(4200)).toEqual({ owedMs: 1600, evaluationMs: 0 });
  });
});

describe('the stability estimate is bounded by its work', () => {
  test('rope M = 32, N = 4,000 (21 million state updates): skipped; M = 32, N = 400: computed', () => {
    for (const [N, computed] of [
      [4000, false],
      [400, true],
    ] as const) {
      const s = rope(32, N, 'gd');
      const problem = new Problem(s);
      const o = createOptimizer(problem, problem.initialControls(), s.optimizer);
      const r = newRun(1, problem, o, 12, 2000);
      const limit = new StabilityLimit(SOLVER_SETTINGS, () => performance.now());
      limit.update(r, 0);
      expect(limit.limit !== null, `N = ${N}`).toBe(computed);
    }
  });
});
