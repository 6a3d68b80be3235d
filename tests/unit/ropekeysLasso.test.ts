/**
 * A golden run of the rope's "lasso" preset with Gauss-Newton: the rope starts pre-swung (straight at
 * -45°) and the hand steers its swing so that the tip comes to rest, position and velocity, on the
 * target (-2.5, -2.5) m at step 200. Like the whip's golden run (ropeProblem.test.ts): the iteration
 * count, the first objectives and the final state are this implementation's IEEE-double record.
 */
import { describe, expect, test } from 'vitest';
import { Problem, createOptimizer, presetById, runToStop } from '../../src/core/index.ts';

describe('golden run: the "lasso" with Gauss-Newton', () => {
  test('the pre-swung rope brings its tip to rest on (-2.5, -2.5) at step 200 in 28 iterations', () => {
    const s = presetById('rope-lasso')!.scenario();
    expect(s.steps).toBe(200);
    expect(s.params.angle).toBe(-45);
    expect(s.optimizer.method).toBe('gauss-newton');
    const p = new Problem(s);
    expect(p.nu).toBe(400); // the hand's (x, y) offset at each of 200 steps
    const o = createOptimizer(p, p.initialControls(), s.optimizer);
    const objectives: number[] = [];
    const r = runToStop(o, (q) => objectives.push(q.objective));
    const nx = p.model.nx;
    const tip = p.model.bodies[15]!;
    // Step 0: the rope straight from the hand at the origin towards -45°, each spring stretched by
    // the part of the weight it carries along it, (15 + ... + 1) m g sin 45° / k = 0.554 m in all:
    // 3.75 m + 0.554 m along the diagonal, so the tip is 3.0437 m out each way.
    const reach = (15 * 0.25 + ((0.1 * 9.8 * Math.SQRT1_2) / 150) * 120) * Math.SQRT1_2;
    expect(p.x[tip.x]).toBeCloseTo(reach, 12);
    expect(p.x[tip.y]).toBeCloseTo(-reach, 12);
    // Iteration 0 (the hand holds still): the rope swings across freely and its tip passes the target
    // 0.6 m too low, still moving (golden).
    const golden = [
      1.5454476717586658, 1.5446992858212956, 0.7138039532347549, 0.5448431672312404, 0.36997951923644135,
      0.06604922374054988,
    ];
    for (let k = 0; k < golden.length; k++) expect(objectives[k]! / golden[k]! - 1).toBeCloseTo(0, 9);
    // The target is met: phi ~ 3e-20, the miss and the tip's speed below 1e-9 (goal: 1e-6).
    expect(r.stop).toBe('converged');
    expect(r.iterations).toBe(28);
    expect(r.objective).toBeLessThan(1e-19);
    expect(p.x[nx * 200 + tip.x]).toBeCloseTo(-2.5, 9);
    expect(p.x[nx * 200 + tip.y]).toBeCloseTo(-2.5, 9);
    expect(Math.abs(p.x[nx * 200 + tip.vx]!)).toBeLessThan(1e-9);
    expect(Math.abs(p.x[nx * 200 + tip.vy]!)).toBeLessThan(1e-9);
    // Half-way the tip swings low past the hand (golden); the hand never strays 0.22 m from home.
    expect(p.x[nx * 100 + tip.x]).toBeCloseTo(0.17325863563815302, 8);
    expect(p.x[nx * 100 + tip.y]).toBeCloseTo(-5.11636171296688, 8);
    let farthest = 0;
    for (let i = 0; i < 200; i++)
      farthest = Math.max(farthest, Math.hypot(r.controls[2 * i]!, r.controls[2 * i + 1]!));
    expect(farthest).toBeCloseTo(0.2148651181858259, 8);
    // One value+gradient per iteration plus the first (no step was rejected).
    expect(o.evaluations).toBe(29);
  });
});
