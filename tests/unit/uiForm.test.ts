// Contracts of the one field pipeline (src/ui/form.ts) that the settings fields and the keyframe
// panel share: paths read and write the scenario, what is allowed is the core's own range (asked of
// its validation, or read from a ParamSpec row), bad text keeps its message while every good value
// applies, and both panels give the same message for the same value.
import { describe, expect, it } from 'vitest';
import { LIMITS, cloneScenario, lectureScenario } from '../../src/core/index.ts';
import type { ParamSpec } from '../../src/core/index.ts';
import {
  allowedText,
  checkForm,
  formatBound,
  pathSteps,
  rangeText,
  readPath,
  writePath,
} from '../../src/ui/form.ts';
import { checkFields, fieldTextsOf } from '../../src/ui/fields.ts';
import { checkObjectives, objectiveTextsOf } from '../../src/ui/objectiveEditing.ts';

describe('paths', () => {
  it('split, read and write the core’s field paths', () => {
    expect(pathSteps('keyframes[2].position[0]')).toEqual(['keyframes', 2, 'position', 0]);
    expect(pathSteps('optimizer.stepSize')).toEqual(['optimizer', 'stepSize']);
    expect(() => pathSteps('a..b')).toThrow(/not a field path/);
    const s = lectureScenario();
    expect(readPath(s, 'keyframes[0].position[0]')).toBe(16);
    expect(readPath(s, 'optimizer.momentum')).toBe(0.9);
    expect(readPath(s, 'keyframes[5].step')).toBeUndefined();
    writePath(s, 'keyframes[0].velocity[1]', -3); // a null target velocity becomes [0, -3]
    expect(s.keyframes[0]!.velocity).toEqual([0, -3]);
    writePath(s, 'start.position[1]', 2.5);
    expect(s.start.position).toEqual([0, 2.5]);
  });
});

describe('what is allowed comes from the core', () => {
  const s = lectureScenario();
  it('words the core’s ranges as the fields always did', () => {
    expect(allowedText(s, 'params.gravity')).toBe('a number from −1000 to 1000');
    expect(allowedText(s, 'dt')).toBe(`a number greater than 0 and at most ${LIMITS.maxDt}`);
    expect(allowedText(s, 'steps')).toBe(`a whole number from 1 to ${formatBound(LIMITS.maxSteps)}`);
    expect(allowedText(s, 'keyframes[0].position[0]')).toBe('a number from −1e+9 to 1e+9');
    expect(allowedText(s, 'keyframes[0].weight')).toBe('a number greater than 0 and at most 1e+9');
    expect(allowedText(s, 'effort')).toBe('a number from 0 to 1e+9');
    expect(allowedText(s, 'optimizer.maxIterations')).toBe('a whole number from 1 to 1e+7');
    // The range the review found restated in the UI (fields.ts:192 vs scenario.ts:355): now the core's.
    expect(allowedText(s, 'optimizer.momentum')).toBe('a number at least 0 and below 1');
  });

  it('reads a range that depends on the scenario with its value', () => {
    expect(allowedText(s, 'keyframes[0].step')).toBe('a whole timestep from 0 to N = 9');
    const longer = cloneScenario(s);
    longer.steps = 40;
    expect(allowedText(longer, 'keyframes[0].step')).toBe('a whole timestep from 0 to N = 40');
  });

  it('words a ParamSpec row the same way', () => {
    const g: ParamSpec = {
      kind: 'number',
      name: 'g',
      label: 'Gravity g',
      unit: 'm/s²',
      describe: 'pulls down',
      default: 9.8,
      min: -1000,
      max: 1000,
    };
    expect(rangeText(g)).toBe('a number from −1000 to 1000');
    expect(rangeText({ ...g, min: 0, minExclusive: true, max: 1e9 })).toBe(
      'a number greater than 0 and at most 1e+9',
    );
    expect(rangeText({ ...g, min: 1, max: 500, integer: true })).toBe('a whole number from 1 to 500');
    expect(
      rangeText({
        kind: 'pair',
        name: 'w',
        label: 'Wind',
        unit: 'm/s',
        describe: '',
        default: [0, 0],
        min: -5,
        max: 5,
      }),
    ).toBe('a number from −5 to 5');
    expect(
      rangeText({
        kind: 'choice',
        name: 'contact',
        label: 'Contact',
        unit: '',
        describe: '',
        default: 'toi',
        choices: [
          { value: 'toi', label: 'time of impact', describe: '' },
          { value: 'naive', label: 'naive', describe: '' },
        ],
      }),
    ).toBe('one of toi, naive');
  });
});

describe('checkForm', () => {
  const base = lectureScenario();
  it('keeps a bad text’s message and applies every good value (the last good settings keep running)', () => {
    const check = checkForm(base, [
      { id: 'g', kind: 'number', path: 'params.gravity', text: 'strong' },
      { id: 'dt', kind: 'number', path: 'dt', text: '0.5' },
      { id: 'beta', kind: 'number', path: 'optimizer.momentum', text: '1' },
      { id: 'm', kind: 'choice', path: 'optimizer.method', text: 'adam', options: ['gd', 'adam'] },
    ]);
    expect(check.errors).toEqual({
      g: '“strong” is not a number; enter a number from −1000 to 1000.',
      beta: 'Must be at least 0 and below 1, got 1.',
    });
    expect(check.scenario?.dt).toBe(0.5);
    expect(check.scenario?.params.gravity).toBe(9.8);
    expect(check.scenario?.optimizer.momentum).toBe(0.9);
    expect(check.scenario?.optimizer.method).toBe('adam');
    expect(check.rest).toEqual([]);
  });

  it('gives a problem no entry claims to restTo, or returns it as rest', () => {
    // Steps 5 with the keyframe at 9: the keyframe's step is wrong, and no entry edits it here.
    const entries = [{ id: 'n', kind: 'number' as const, path: 'steps', text: '5' }];
    const loose = checkForm(base, entries);
    expect(loose.errors).toEqual({});
    expect(loose.rest).toEqual(['keyframes[0].step: must be a whole timestep from 0 to N = 5, got 9']);
    expect(loose.scenario).toBeNull(); // steps 5 alone is not valid, and the last good one is kept by the caller
    const claimed = checkForm(base, entries, { restTo: 'n' });
    expect(claimed.errors.n).toBe('keyframes[0].step: must be a whole timestep from 0 to N = 5, got 9.');
    expect(claimed.rest).toEqual([]);
  });

  it('says the same thing for the same value in both panels (one pipeline)', () => {
    const s = lectureScenario();
    const fields = fieldTextsOf(s, 0);
    fields['target-x'] = 'abc';
    const objectives = objectiveTextsOf(s);
    objectives.keyframes[0]!.x = 'abc';
    const a = checkFields(s, 0, fields).fieldErrors['target-x'];
    const b = checkObjectives(s, s.controls, objectives).errors['kf-0-x'];
    expect(a).toBe('“abc” is not a number; enter a number from −1e+9 to 1e+9.');
    expect(b).toBe(a);
    fields['target-x'] = '2e9';
    objectives.keyframes[0]!.x = '2e9';
    expect(checkObjectives(s, s.controls, objectives).errors['kf-0-x']).toBe(
      checkFields(s, 0, fields).fieldErrors['target-x'],
    );
  });
});
