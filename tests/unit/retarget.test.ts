/**
 * A drag moves one target per display frame, so the worker keeps its Problem and optimizer and only
 * moves the targets (Problem.retarget) and restarts the run in place (Optimizer.restart). These tests
 * hold that to the slow way: every method, restarted after a retarget, makes exactly the iterates a
 * fresh Problem and optimizer make (same numbers, bit for bit), reuses its buffers, and any change
 * beyond target positions and velocities is refused; with 'curvature' (what the worker does for a
 * drag move) the methods that model phi's curvature keep that model and the others still start afresh.
 */
import { describe, expect, test } from 'vitest';
import {
  Problem,
  cloneScenario,
  createOptimizer,
  lectureScenario,
  presetById,
} from '../../src/core/index.ts';
import type { OptimizerSettings, Scenario } from '../../src/core/index.ts';

const METHODS: OptimizerSettings['method'][] = [
  'gd',
  'gd-line-search',
  'momentum',
  'adam',
  'gauss-newton',
  'lbfgs',
];

/** Per-step forces, drag and two keyframes: every part of the objective is exercised. */
function forcesScenario(method: OptimizerSettings['method']): Scenario {
  const s = lectureScenario();
  s.steps = 30;
  s.dt = 0.1;
  s.controls = 'both';
  s.effort = 0.01;
  s.params.drag = 0.05;
  s.gradient = 'adjoint';
  s.keyframes = [
    { step: 12, position: [3, 2], velocity: null, weight: 1 },
    { step: 30, position: [6, 0], velocity: [1, -2], weight: 2 },
  ];
  s.optimizer = { method, stepSize: method === 'adam' ? 0.05 : 0.001, momentum: 0.5, maxIterations: 1000 };
  return s;
}

function moved(s: Scenario): Scenario {
  const t = cloneScenario(s);
  t.keyframes[0]!.position = [t.keyframes[0]!.position[0] + 1.25, t.keyframes[0]!.position[1] - 0.5];
  const last = t.keyframes[t.keyframes.length - 1]!;
  if (last.velocity) last.velocity = [last.velocity[0] + 0.5, last.velocity[1]];
  return t;
}

describe.each(METHODS)('restart after retarget, %s', (method) => {
  test('gives the iterates of a fresh problem and optimizer, in the same buffers', () => {
    const s0 = forcesScenario(method);
    const p = new Problem(s0);
    const o = createOptimizer(p, p.initialControls(), s0.optimizer);
    for (let k = 0; k < 5; k++) o.step();
    const warm = Float64Array.from(o.u);
    const buffers = { x: p.x, u: o.u, g: o.gradient, target: p.objective.target };

    const s1 = moved(s0);
    expect(p.retarget(s1)).toBe(true);
    o.restart(null); // from the current iterate
    const fresh = new Problem(s1);
    const f = createOptimizer(fresh, warm, s1.optimizer);

    expect(o.iteration).toBe(0);
    expect(o.stopReason).toBe(f.stopReason);
    expect(o.objective).toBe(f.objective);
    expect(o.initialObjective).toBe(f.initialObjective);
    for (let k = 0; k < 8; k++) {
      o.step();
      f.step();
      expect(o.iteration).toBe(f.iteration);
      expect(o.objective).toBe(f.objective);
      expect(Array.from(o.u)).toEqual(Array.from(f.u));
      expect(Array.from(o.gradient)).toEqual(Array.from(f.gradient));
    }
    expect(p.x).toBe(buffers.x);
    expect(o.u).toBe(buffers.u);
    expect(o.gradient).toBe(buffers.g);
    expect(p.objective.target).toBe(buffers.target);
    expect(p.scenario).toBe(s1);
  });
});

describe('retarget', () => {
  test('the lecture moved to (20, 5): phi and the gradient of the new target, from u = (1, 40)', () => {
    const p = new Problem(lectureScenario());
    const s = lectureScenario();
    s.keyframes[0]!.position = [20, 5];
    expect(p.retarget(s)).toBe(true);
    const o = createOptimizer(p, p.initialControls(), s.optimizer);
    // x_9 = 9, y_9 = 7.2 (lecture): phi = (9 - 20)^2 + (7.2 - 5)^2 = 121 + 4.84; dphi/du = 2 * 9 * (-11, 2.2).
    expect(o.objective).toBeCloseTo(125.84, 10);
    expect(o.gradient[0]).toBeCloseTo(-198, 10);
    expect(o.gradient[1]).toBeCloseTo(39.6, 10);
  });

  test('a restart with u0 starts there; a pinned flag or a new name is still only a retarget', () => {
    const p = new Problem(lectureScenario());
    const o = createOptimizer(p, p.initialControls(), lectureScenario().optimizer);
    o.step();
    const s = lectureScenario();
    s.name = 'renamed';
    s.keyframes[0]!.pinned = true;
    expect(p.retarget(s)).toBe(true);
    o.restart(Float64Array.of(1, 40));
    expect(o.objective).toBeCloseTo(100.84, 10); // the lecture's iteration 0
  });

  test('refuses every change beyond the targets, and then leaves the problem as it was', () => {
    const base = presetById('lecture')!.scenario();
    const changes: ((s: Scenario) => void)[] = [
      (s) => (s.steps = 10),
      (s) => (s.dt = 0.5),
      (s) => (s.params.gravity = 9.81),
      (s) => (s.params.drag = 0.1),
      (s) => (s.start.position = [1, 0]),
      (s) => (s.controls = 'both'),
      (s) => (s.keyframes[0]!.step = 8),
      (s) => (s.keyframes[0]!.weight = 2),
      (s) => (s.keyframes[0]!.velocity = [0, 0]),
      (s) => s.keyframes.push({ step: 5, position: [1, 1], velocity: null, weight: 1 }),
      (s) => (s.optimizer.stepSize = 0.005),
      (s) => (s.gradient = 'adjoint'),
    ];
    for (const change of changes) {
      const p = new Problem(base);
      const s = cloneScenario(base);
      change(s);
      s.keyframes[0]!.position = [30, 30];
      expect(p.retarget(s)).toBe(false);
      expect(p.scenario).toBe(base);
      expect(Array.from(p.objective.target.subarray(0, 2))).toEqual([16, 0]);
    }
  });
});

describe('a compromise ends with its cause', () => {
  test('after a restart that makes the keyframes agree, the stop is no compromise', async () => {
    const { presetById, runToStop } = await import('../../src/core/index.ts');
    const s0 = presetById('compromise')!.scenario();
    s0.optimizer = { ...s0.optimizer, method: 'gauss-newton' };
    const p = new Problem(s0);
    const o = createOptimizer(p, p.initialControls(), s0.optimizer);
    runToStop(o);
    expect(o.stopReason).toBe('converged');
    expect(o.compromise).toBe('keyframes');
    // Move keyframe 2 onto keyframe 1: both can be met, and the stop must say so.
    const s1 = cloneScenario(s0);
    s1.keyframes[1]!.position = [...s1.keyframes[0]!.position];
    expect(p.retarget(s1)).toBe(true);
    o.restart(null);
    runToStop(o);
    expect(o.stopReason).toBe('converged');
    expect(o.objective).toBeLessThan(1e-9);
    expect(o.compromise).toBeNull();
  });
});

describe("restart after retarget keeping the curvature ('curvature', the worker's drag moves)", () => {
  test('L-BFGS keeps its pairs: on the lecture (linear, H = Hessian^-1 exactly) one quasi-Newton step lands on the new target', () => {
    const s = lectureScenario();
    s.optimizer = { ...s.optimizer, method: 'lbfgs' };
    const p = new Problem(s);
    const o = createOptimizer(p, p.initialControls(), s.optimizer);
    while (o.stopReason === null) o.step();
    const lbfgs = o as unknown as { memory: { count: number }; lastSearch: { step: number } };
    const pairs = lbfgs.memory.count;
    expect(pairs).toBeGreaterThan(0);
    const t = cloneScenario(s);
    t.keyframes[0]!.position = [20, 5];
    expect(p.retarget(t)).toBe(true);
    const evaluations = o.evaluations;
    o.restart(null, 'curvature');
    expect(lbfgs.memory.count).toBe(pairs);
    o.step();
    expect(o.evaluations - evaluations).toBe(2); // phi at the start, then the accepted trial t = 1
    expect(lbfgs.lastSearch.step).toBe(1);
    expect(o.objective).toBeLessThan(1e-18);
    // x_9 = 9 u (start 0, dt 1, gravity 9.8: y_9 = 9 u2 - 352.8): u* = (20/9, (5 + 352.8) / 9).
    expect(o.u[0]).toBeCloseTo(20 / 9, 9);
    expect(o.u[1]).toBeCloseTo(357.8 / 9, 9);
    // The default forgets them: the first search starts from the scenario's step size again.
    expect(p.retarget(s)).toBe(true);
    o.restart(null);
    expect(lbfgs.memory.count).toBe(0);
  });

  test('Gauss-Newton keeps its damping and the line search its step: each does at least as well as a fresh start', () => {
    for (const method of ['gauss-newton', 'gd-line-search'] as const) {
      const s0 = forcesScenario(method);
      const p = new Problem(s0);
      const o = createOptimizer(p, p.initialControls(), s0.optimizer);
      for (let k = 0; k < 5; k++) o.step();
      const warm = Float64Array.from(o.u);
      const damping = (o as unknown as { damping?: number }).damping;
      expect(p.retarget(moved(s0))).toBe(true);
      o.restart(null, 'curvature');
      expect((o as unknown as { damping?: number }).damping).toBe(damping);
      const fresh = createOptimizer(new Problem(moved(s0)), warm, s0.optimizer);
      while (o.stopReason === null) o.step();
      while (fresh.stopReason === null) fresh.step();
      expect(o.stopReason).toBe(fresh.stopReason);
      if (method === 'gauss-newton') {
        // Both converge to the same minimum (phi = 18.5643755...), the kept damping in no more iterations.
        expect(o.stopReason).toBe('converged');
        expect(o.objective).toBeCloseTo(fresh.objective, 9);
        expect(o.iteration).toBeLessThanOrEqual(fresh.iteration);
      } else {
        // 1,000 iterations of a slow descent each: starting from the kept step gets lower.
        expect(o.stopReason).toBe('iteration-limit');
        expect(o.objective).toBeLessThan(fresh.objective);
      }
    }
  });

  test.each(['gd', 'momentum', 'adam'] as const)(
    '%s keeps nothing: the iterates of a fresh optimizer, bit for bit',
    (method) => {
      const s0 = forcesScenario(method);
      const p = new Problem(s0);
      const o = createOptimizer(p, p.initialControls(), s0.optimizer);
      for (let k = 0; k < 5; k++) o.step();
      const warm = Float64Array.from(o.u);
      const s1 = moved(s0);
      expect(p.retarget(s1)).toBe(true);
      o.restart(null, 'curvature');
      const f = createOptimizer(new Problem(s1), warm, s1.optimizer);
      for (let k = 0; k < 8; k++) {
        o.step();
        f.step();
        expect(o.objective).toBe(f.objective);
        expect(Array.from(o.u)).toEqual(Array.from(f.u));
      }
    },
  );
});
