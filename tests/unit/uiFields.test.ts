// Contracts of the settings fields generated from a system's parameter table (src/ui/fields.ts):
// the point mass's gravity, drag and wind keep their field ids (field-gravity, field-wind-x, ...),
// labels, units and help come from the table, a choice parameter is a select, and a made-up system
// registered for the test gets its own fields, messages at them, and its presets in the menu.
import { afterAll, describe, expect, it } from 'vitest';
import {
  INITIAL_VELOCITY_MODE,
  POINT_MASS_PARAMS,
  defaultParams,
  lectureScenario,
  pointMass,
  registerSystem,
} from '../../src/core/index.ts';
import type { Scenario, System } from '../../src/core/index.ts';
import {
  changedFields,
  checkFields,
  choiceFieldsOf,
  fieldTextsOf,
  numberFieldsOf,
  presetsOf,
  systemFields,
} from '../../src/ui/fields.ts';
import { hashOf, scenarioFromHash } from '../../src/ui/urlState.ts';

/** The point mass's kernels under a longer table: an integer count and a choice the kernels ignore. */
const TEST_SYSTEM: System = {
  ...pointMass,
  id: 'ui-test-system',
  title: 'UI test system',
  describe: 'The point mass with two more parameters, for the field tests.',
  params: [
    ...POINT_MASS_PARAMS,
    {
      kind: 'number',
      name: 'count',
      label: 'Count n',
      unit: '',
      default: 3,
      min: 1,
      max: 50,
      integer: true,
      describe: 'a whole number of things',
    },
    {
      kind: 'choice',
      name: 'contact',
      label: 'Contact',
      unit: '',
      default: 'toi',
      describe: 'how a contact is handled',
      choices: [
        { value: 'toi', label: 'time of impact', describe: 'exact' },
        { value: 'naive', label: 'naive', describe: 'at the end of the step' },
      ],
    },
  ],
  controlModes: [INITIAL_VELOCITY_MODE],
  presets: [],
};
const unregister = registerSystem(TEST_SYSTEM);
afterAll(() => unregister());

function testScenario(): Scenario {
  const s = lectureScenario();
  s.system = TEST_SYSTEM.id;
  s.params = defaultParams(TEST_SYSTEM);
  return s;
}

describe('the point mass’s fields from its table', () => {
  it('keep the ids, paths and units of the hand-written fieldset they replace', () => {
    const f = systemFields(pointMass);
    expect(f.numbers.map((n) => [n.id, n.label, n.unit, n.path(0)])).toEqual([
      ['gravity', 'Gravity g', 'm/s²', 'params.gravity'],
      ['drag', 'Drag c', '1/m', 'params.drag'],
      ['wind-x', 'Wind wx', 'm/s', 'params.wind[0]'],
      ['wind-y', 'Wind wy', 'm/s', 'params.wind[1]'],
    ]);
    expect(f.numbers[0]!.help).toBe('Gravitational acceleration in m/s² (positive pulls towards −y)');
    expect(f.numbers[0]!.allowed).toBe('a number from −1000 to 1000');
    expect(f.numbers[2]!.allowed).toBe('a number from −1e+9 to 1e+9');
    expect(f.choices).toEqual([]);
    expect(systemFields(pointMass)).toBe(f); // made once per system
    const texts = fieldTextsOf(lectureScenario(), 0);
    expect([texts.gravity, texts.drag, texts['wind-x'], texts['wind-y']]).toEqual(['9.8', '0', '0', '0']);
  });

  it('say what is wrong at the field and keep the last good value', () => {
    const s = lectureScenario();
    const texts = fieldTextsOf(s, 0);
    texts.gravity = 'strong';
    texts.drag = '200';
    texts.dt = '0.5';
    const check = checkFields(s, 0, texts);
    expect(check.fieldErrors.gravity).toBe('“strong” is not a number; enter a number from −1000 to 1000.');
    expect(check.fieldErrors.drag).toMatch(/^Must be at least 0 and at most 100, got 200\.$/);
    expect(check.scenario?.params).toEqual({ gravity: 9.8, drag: 0, wind: [0, 0] });
    expect(check.scenario?.dt).toBe(0.5);
  });

  it('count as changed fields, so a new parameter value restarts cold (not from the old optimum)', () => {
    const s = lectureScenario();
    const texts = fieldTextsOf(s, 0);
    texts['wind-x'] = '3';
    texts.drag = 'lots'; // a bad text elsewhere: the good wind still applies
    const next = checkFields(s, 0, texts).scenario!;
    expect(next.params.wind).toEqual([3, 0]);
    expect(changedFields(s, next, 0)).toEqual(['wind-x']);
    expect(s.params.wind).toEqual([0, 0]); // the last good scenario is never written
  });
});

describe('a made-up system', () => {
  it('gets a field per scalar, two per pair and a select per choice, after the general ones', () => {
    const s = testScenario();
    const ids = numberFieldsOf(s).map((f) => f.id);
    expect(ids.slice(-5)).toEqual(['gravity', 'drag', 'wind-x', 'wind-y', 'count']);
    expect(ids).toContain('steps');
    const choices = choiceFieldsOf(s);
    expect(choices.map((c) => c.id)).toEqual(['optimizer', 'gradient', 'contact']);
    expect(choices[2]!.options).toEqual([
      { value: 'toi', label: 'time of impact' },
      { value: 'naive', label: 'naive' },
    ]);
    expect(fieldTextsOf(s, 0).count).toBe('3');
    expect(fieldTextsOf(s, 0).contact).toBe('toi');
  });

  it('checks its parameters with the core’s messages, at their fields', () => {
    const s = testScenario();
    const texts = fieldTextsOf(s, 0);
    texts.count = 'many';
    texts.contact = 'naive';
    let check = checkFields(s, 0, texts);
    expect(check.fieldErrors.count).toBe('“many” is not a number; enter a whole number from 1 to 50.');
    expect(check.scenario?.params.contact).toBe('naive');
    expect(check.scenario?.params.count).toBe(3);
    texts.count = '2.5';
    check = checkFields(s, 0, texts);
    expect(check.fieldErrors.count).toMatch(/whole number/);
    texts.count = '7';
    texts.contact = 'sticky';
    check = checkFields(s, 0, texts);
    expect(check.fieldErrors.contact).toBe('Choose one of toi, naive.');
    expect(check.scenario?.params.count).toBe(7);
  });

  it('has no presets of its own; the point mass has every built-in one', () => {
    expect(presetsOf(TEST_SYSTEM.id)).toEqual([]);
    expect(presetsOf('point-mass')[0]!.id).toBe('lecture');
  });

  it('travels in a link with its system and parameters (format version 2)', () => {
    const s = testScenario();
    s.params.count = 9;
    const hash = hashOf(s);
    expect(decodeURIComponent(hash)).toContain('"version":2,"name"');
    const back = scenarioFromHash(hash);
    expect(back?.ok).toBe(true);
    if (back?.ok) {
      expect(back.scenario.system).toBe(TEST_SYSTEM.id);
      expect(back.scenario.params.count).toBe(9);
    }
  });
});

describe('links saved before systems (version 1)', () => {
  it('open as the point mass with their gravity, drag and wind', () => {
    const v1 = { ...lectureScenario(), version: 1, gravity: 3.7, drag: 0.01, wind: [2, 0] } as Record<
      string,
      unknown
    >;
    delete v1.system;
    delete v1.params;
    const back = scenarioFromHash(`#scenario=${encodeURIComponent(JSON.stringify(v1))}`);
    expect(back?.ok).toBe(true);
    if (back?.ok) {
      expect(back.scenario.system).toBe('point-mass');
      expect(back.scenario.params).toEqual({ gravity: 3.7, drag: 0.01, wind: [2, 0] });
      expect(fieldTextsOf(back.scenario, 0).gravity).toBe('3.7');
    }
  });
});
