// simulate() skips a sweep when p.x already holds the trajectory of equal controls (simulate.ts):
// the trajectory it leaves is always the one a fresh Problem computes for the same controls, whatever
// ran in between: other controls, the lecture's initial-state paths (which write p.x themselves), a
// retarget, an in-place change of u, a NaN control; and a skipped sweep really is skipped.
import { describe, expect, test, vi } from 'vitest';
import {
  Problem,
  ROPE_PRESETS,
  adjointGradientInitialState,
  forwardGradientInitialState,
  lectureScenario,
  simulate,
} from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';

/** The trajectory of u by a Problem that has simulated nothing before. */
const fresh = (s: Scenario, u: Float64Array): Float64Array => simulate(new Problem(s), u).slice();

const hang = (): Scenario => ROPE_PRESETS.find((p) => p.id === 'rope-hang')!.scenario();

describe('the trajectory memo of simulate', () => {
  test('a repeat is skipped; other controls, or the same array changed in place, are simulated', () => {
    const s = hang();
    const p = new Problem(s);
    const sweep = vi.spyOn(p.model, 'simulateSweep');
    const u = p.initialControls();
    for (let j = 0; j < u.length; j++) u[j] = Math.sin(j);
    simulate(p, u);
    simulate(p, Float64Array.from(u)); // equal entries, another array
    expect(sweep).toHaveBeenCalledTimes(1);
    u[u.length - 1]! += 1e-3; // the last entry only: the check must reach it
    expect(Array.from(simulate(p, u))).toEqual(Array.from(fresh(s, u)));
    expect(sweep).toHaveBeenCalledTimes(2);
    expect(p.inputs).toBe(u); // the kernels read the caller's u, also after a skipped sweep
    simulate(p, u);
    expect(p.inputs).toBe(u);
    expect(sweep).toHaveBeenCalledTimes(2);
  });

  test('after the initial-state paths wrote p.x for other controls, simulate recomputes', () => {
    const s = lectureScenario();
    const p = new Problem(s);
    const u0 = p.initialControls();
    const u1 = Float64Array.of(2.26, 38.704);
    const g = new Float64Array(p.nu);
    for (const path of [adjointGradientInitialState, forwardGradientInitialState]) {
      simulate(p, u0);
      path(p, u1, g); // leaves the trajectory of u1 in p.x
      expect(Array.from(simulate(p, u0))).toEqual(Array.from(fresh(s, u0)));
    }
  });

  test('a retarget keeps the memo (targets are not simulated); a NaN control is always simulated', () => {
    const s = hang();
    const p = new Problem(s);
    const sweep = vi.spyOn(p.model, 'simulateSweep');
    const u = p.initialControls();
    const phi0 = p.value(u);
    const moved = {
      ...s,
      keyframes: s.keyframes.map((k) => ({
        ...k,
        position: [k.position[0] + 1, k.position[1]] as [number, number],
      })),
    };
    expect(p.retarget(moved)).toBe(true);
    const phi1 = p.value(u);
    expect(sweep).toHaveBeenCalledTimes(1);
    expect(phi1).not.toBe(phi0);
    expect(phi1).toBe(new Problem(moved).value(u));
    u[0] = NaN;
    simulate(p, u);
    simulate(p, u);
    expect(sweep).toHaveBeenCalledTimes(3);
  });
});
