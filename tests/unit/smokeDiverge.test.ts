/**
 * A diverging smoke run stops as diverged with the best iterate kept (issue 22, "Bad input"): a
 * smoke on 10 × 10 cells over N = 6 steps of dt = 0.5 s (three seconds in six steps: every force acts
 * for half a second, too long for the optimizer's step) driven by fixed-step gradient descent,
 * u <- u - t (2 λ u + g_keyframes), at the presets' step t = 1000 with effort λ = 1e-3. Along an
 * eigenvector of the Hessian 2 λ I + H_keyframes with keyframe curvature h > 0 the step multiplies
 * the error by 1 - t (2 λ + h) = -1 - t h < -1, so the wind grows geometrically (the longer dt, the
 * larger h and the faster) until φ passes divergenceFactor · max(φ₀, 1). Semi-Lagrangian advection
 * and the projection keep every density in [0, 1], so it is the effort term that blows up. Checked
 * through the core's loop (Optimizer.step) and through the worker as the page drives it. */
import { describe, expect, it } from 'vitest';
import { Problem } from '../../src/core/problem.ts';
import { parseScenario } from '../../src/core/scenario.ts';
import type { Scenario } from '../../src/core/scenario.ts';
import { createOptimizer } from '../../src/core/optimizers/minimize.ts';
import { smokeScenario } from '../../src/core/systems/smoke/presets.ts';
import type { Frame, FromWorker, PortLike } from '../../src/worker/protocol.ts';
import { createSolver } from '../../src/worker/solver.ts';
import { FakeTime } from './workerHarness.ts';

/** The diverging smoke: dt = 0.5 s with fixed-step GD at step 1000 and effort 1e-3. */
function diverging(): Scenario {
  const base = smokeScenario({
    name: 'diverging smoke',
    steps: 6,
    params: { cells: 10 },
    start: [0.45, 0.5],
    effort: 1e-3,
    keyframes: [{ step: 6, position: [0.6, 0.5], velocity: null, weight: 1, shape: 'puff' }],
  });
  const parsed = parseScenario({
    ...base,
    dt: 0.5,
    optimizer: { ...base.optimizer, method: 'gd', stepSize: 1000, maxIterations: 300 },
  });
  if (!parsed.ok) throw new Error(JSON.stringify(parsed.errors));
  return parsed.scenario;
}

describe('a diverging smoke run', () => {
  it('stops as diverged before its iteration limit, keeping the lowest objective seen with its own gradient and density', () => {
    const s = diverging();
    const problem = new Problem(s);
    const o = createOptimizer(problem, problem.initialControls(), s.optimizer);
    const seen: number[] = [o.objective];
    let largestControl = 0;
    while (o.step() === null) {
      seen.push(o.objective);
      for (const v of o.u) largestControl = Math.max(largestControl, Math.abs(v));
    }
    expect(o.stopReason).toBe('diverged');
    expect(o.iteration).toBeLessThan(s.optimizer.maxIterations);
    // It grew: the wind blew up past the divergence limit before the stop.
    expect(Math.max(...seen)).toBeGreaterThan(10 * seen[0]!);
    expect(largestControl).toBeGreaterThan(1e3);
    expect(o.stopDetail).toMatch(
      /^diverged at iteration \d+: the objective grew from 0\.0470\d+ to [\d.e+]+; kept the best iterate, iteration 0 \(objective 0\.0470\d+\)$/,
    );
    // The kept iterate is the lowest of the run, and everything the optimizer holds belongs to it:
    // its controls (the initial guess, zero wind), its gradient and its trajectory (the density).
    expect(o.objective).toBe(Math.min(...seen));
    expect(o.shownIteration).toBe(0);
    expect(o.objective).toBeCloseTo(0.04704344, 7);
    const check = new Problem(s);
    const g = new Float64Array(check.nu);
    expect(check.valueAndGradient(o.u, g)).toBe(o.objective);
    expect(Array.from(o.gradient)).toEqual(Array.from(g));
    expect(Array.from(problem.x)).toEqual(Array.from(check.x));
    expect(o.u.every((v) => v === 0)).toBe(true);
  });

  it('in the worker: the last frame says diverged and shows the kept iterate, every number finite', () => {
    const time = new FakeTime(0.001);
    const messages: FromWorker[] = [];
    const port: PortLike = {
      postMessage(m: FromWorker): void {
        messages.push(m);
        if (m.type === 'frame') {
          const id = m.frameId;
          time.schedule(() => solver.handle({ type: 'ack', frameId: id }), 16);
        }
      },
    };
    const solver = createSolver(port, { now: time.now, schedule: time.schedule });
    try {
      const s = diverging();
      solver.handle({
        type: 'configure',
        runId: 1,
        scenario: s,
        warmStart: null,
        playing: true,
        speed: 'max',
        sensitivities: null,
      });
      time.advance(5000);
      expect(messages.filter((m) => m.type === 'error' || m.type === 'invalid')).toEqual([]);
      const frames = messages.filter((m): m is Frame => m.type === 'frame');
      const last = frames[frames.length - 1]!;
      expect(last.stop).toBe('diverged');
      expect(last.stopDetail).toMatch(/kept the best iterate, iteration 0/);
      const objectives = frames.flatMap((f) => Array.from(f.historyObjective));
      expect(Math.max(...objectives)).toBeGreaterThan(1e6 * 0.047);
      expect(last.objective).toBe(Math.min(...objectives));
      expect(last.objective).toBe(objectives[0]);
      // The frame carries the kept iterate (zero wind), not the blown-up one.
      expect(last.shownIteration).toBe(0);
      expect(last.iteration).toBeGreaterThan(0);
      expect(last.controls.every((v) => v === 0)).toBe(true);
      expect(Array.from(last.trajectory).every(Number.isFinite)).toBe(true);
    } finally {
      solver.dispose();
    }
  });
});
