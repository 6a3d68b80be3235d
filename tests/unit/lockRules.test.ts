// The rules of a worksheet link's lock= (src/ui/lockRules.ts): locked values are put back, a result
// that is not a valid problem or that changes a locked system is refused, and nothing else changes.
import { describe, expect, it } from 'vitest';
import { cloneScenario, lectureScenario, presetById } from '../../src/core/index.ts';
import { enforceLocks, lockList, lockedFieldIds } from '../../src/ui/lockRules.ts';

describe('enforceLocks', () => {
  const base = lectureScenario();

  it('returns the same scenario when no locked value changed', () => {
    const next = cloneScenario(base);
    next.dt = 0.5;
    const r = enforceLocks(next, base, ['stepSize', 'optimizer']);
    expect(r.scenario).toBe(next);
    expect(r.kept).toEqual([]);
  });

  it('puts locked values back and keeps the others', () => {
    const next = cloneScenario(base);
    next.optimizer.stepSize = 0.5;
    next.optimizer.method = 'adam';
    next.dt = 0.5;
    next.keyframes[0]!.position = [3, 4];
    const r = enforceLocks(next, base, ['stepSize', 'optimizer', 'target']);
    expect(r.kept).toEqual(['stepSize', 'optimizer', 'target']);
    expect(r.scenario?.optimizer).toEqual({ ...base.optimizer });
    expect(r.scenario?.keyframes[0]!.position).toEqual([16, 0]);
    expect(r.scenario?.dt).toBe(0.5);
    expect(next.optimizer.stepSize).toBe(0.5); // the input is not changed
  });

  it('refuses another system while the system, physics or targets are locked', () => {
    const ball = presetById('bank-shot')!.scenario();
    expect(enforceLocks(ball, base, ['system']).scenario).toBeNull();
    expect(enforceLocks(ball, base, ['physics']).scenario).toBeNull();
    // Only the step size locked: the other system opens with the lecture's step size.
    const r = enforceLocks(ball, base, ['stepSize']);
    expect(r.scenario?.system).toBe(ball.system);
    expect(r.scenario?.optimizer.stepSize).toBe(0.01);
  });

  it('refuses a result that is not a valid problem (a keyframe past a locked N)', () => {
    const next = cloneScenario(base);
    next.steps = 20;
    next.keyframes[0]!.step = 15;
    expect(enforceLocks(next, base, ['steps']).scenario).toBeNull();
  });

  it('names the fields and the locks', () => {
    expect(lockedFieldIds(['guess', 'physics'], 'point-mass')).toEqual([
      'vx',
      'vy',
      'gravity',
      'drag',
      'wind-x',
      'wind-y',
    ]);
    expect(lockList(['stepSize', 'optimizer', 'target'])).toBe(
      'the step size, the optimizer and the targets and keyframes',
    );
  });
});
