/**
 * A compromise is named by what keeps the miss (src/core/optimizers/optimizer.ts, compromiseClause):
 * one keyframe that no control moves is not "the keyframes cannot all be met at once". On a pinned
 * particle: "no control moves this body"; a ball with restitution 0 stopped against the ledge's side
 * (its gradient exactly zero): "the gradient is zero here"; a lone keyframe the body cannot reach
 * nearer: "out of reach from here". And keyframes on a pinned or held particle are warned about
 * (keyframeWarnings, printed by the CLI before it runs).
 */
import { describe, expect, test } from 'vitest';
import { run } from '../../src/cli/run.ts';
import {
  Problem,
  createOptimizer,
  keyframeWarnings,
  presetById,
  runToStop,
  validateScenario,
} from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';

function solve(s: Scenario): ReturnType<typeof createOptimizer> {
  expect(validateScenario(s)).toEqual([]);
  const p = new Problem(s);
  const o = createOptimizer(p, p.initialControls(), s.optimizer);
  runToStop(o);
  return o;
}

/** The hang preset with one keyframe on particle 1 (body 0), pinned at the start. */
function pinnedKeyframe(): Scenario {
  const s = presetById('rope-hang')!.scenario();
  s.effort = 0;
  s.keyframes = [{ step: 100, position: [1, -1], velocity: null, weight: 1, body: 0 }];
  return s;
}

describe('a compromise of one keyframe nothing moves is named as such', () => {
  test('on the pinned particle: "no control moves this body"', () => {
    const o = solve(pinnedKeyframe());
    expect(o.stopReason).toBe('converged');
    expect(o.compromise).toBe('unmoved');
    expect(o.stopDetail).toMatch(
      /to a compromise \(no control moves this body: keyframe 1 is on anchor, which is pinned at the start position, so its miss 1\.41421 m stays whatever the controls do; key another body\)/,
    );
    expect(o.stopDetail).not.toMatch(/cannot all be met/);
  });

  test('a ball with restitution 0 stopped against the ledge: "the gradient is zero here"', () => {
    const s = presetById('bank-shot')!.scenario();
    s.params = {
      ...s.params,
      restitution: 0,
      friction: 0,
      ledge: 'on',
      ledgeLeft: 2,
      ledgeWidth: 4,
      ledgeHeight: 3,
    };
    s.start = { position: [1, 0], velocity: [3, 0] };
    s.controls = 'initial-velocity';
    s.steps = 20;
    s.dt = 0.05;
    s.keyframes = [{ step: 20, position: [-3, 0], velocity: null, weight: 1 }];
    s.optimizer = { ...s.optimizer, method: 'lbfgs' };
    const o = solve(s);
    expect(o.iteration).toBe(0);
    expect(o.gradientNorm).toBe(0);
    expect(o.compromise).toBe('flat');
    expect(o.stopDetail).toMatch(
      /to a compromise \(the gradient is zero here: no control moves keyframe 1's body/,
    );
  });

  test('two keyframes that disagree are still "cannot all be met at once"', () => {
    const o = solve(presetById('compromise')!.scenario());
    expect(o.compromise).toBe('keyframes');
    expect(o.stopDetail).toMatch(/the keyframes cannot all be met at once/);
  });
});

describe('keyframes on a pinned or held particle are warned about', () => {
  test('pinned (forces) and held (hand), at the keyframe body field; the tip is fine', () => {
    expect(keyframeWarnings(pinnedKeyframe())).toEqual([
      {
        field: 'keyframes[0].body',
        message:
          'keyframe 1 is on particle 1, which is pinned at the start position: no control moves it, so its target is met only where the particle already is; key another particle',
      },
    ]);
    const whip = presetById('rope-whip')!.scenario();
    expect(keyframeWarnings(whip)).toEqual([]);
    whip.keyframes = [{ ...whip.keyframes[0]!, body: 0 }];
    expect(keyframeWarnings(whip)[0]!.message).toMatch(/which the hand holds/);
    expect(keyframeWarnings(presetById('lecture')!.scenario())).toEqual([]);
  });

  test('the CLI prints the warning before it runs', () => {
    let stderr = '';
    const code = run(['solve', '--preset', 'rope-hang', '--keyframe', '100:1,-1', '--iterations', '0'], {
      stdout: () => undefined,
      stderr: (t) => void (stderr += t),
      readFile: () => '',
    });
    expect(code).toBe(0);
    expect(stderr).toBe('');
    const s = JSON.stringify({ version: 2, ...pinnedKeyframe() });
    let err2 = '';
    expect(
      run(['solve', '--scenario', 'p.json', '--iterations', '0'], {
        stdout: () => undefined,
        stderr: (t) => void (err2 += t),
        readFile: () => s,
      }),
    ).toBe(0);
    expect(err2).toMatch(/^warning: keyframes\[0\]\.body: keyframe 1 is on particle 1, which is pinned/);
  });
});
