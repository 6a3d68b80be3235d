/**
 * Scenario format version 2 ({system, params}) and the migration of version 1: the README's version-1
 * example, a link exactly as the app wrote it before version 2, a file exported then, a v2 round trip,
 * and the messages for an unknown system, a flat parameter in a v2 file and an unknown version. Also
 * the parameter table's generated texts: docs/model.md holds the generated table, and `--param`.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import {
  PRESETS,
  SYSTEMS,
  allowedText,
  lectureScenario,
  paramsDocTable,
  parseParamAssignment,
  parseScenario,
  pointMass,
} from '../../src/core/index.ts';
import { hashOf, scenarioFromHash, scenarioFromJson, scenarioJson } from '../../src/ui/urlState.ts';

/** The README's version-1 example (README.md before format version 2), verbatim. */
const README_V1 = `{
  "version": 1,
  "name": "Lecture example",
  "steps": 9,
  "dt": 1,
  "gravity": 9.8,
  "drag": 0,
  "wind": [0, 0],
  "start": { "position": [0, 0], "velocity": [1, 40] },
  "controls": "initial-velocity",
  "effort": 0,
  "keyframes": [{ "step": 9, "position": [16, 0], "velocity": null, "weight": 1 }],
  "optimizer": { "method": "gd", "stepSize": 0.01, "momentum": 0.9, "maxIterations": 1000 },
  "gradient": "forward"
}`;

/**
 * A link as the app wrote it before version 2 (urlState.hashOf: `#scenario=` + the encoded scenario,
 * flat gravity/drag/wind, no version), here of the drag preset with a pinned keyframe, then launch
 * parameters after it.
 */
const OLD_LINK =
  '#scenario=' +
  encodeURIComponent(
    JSON.stringify({
      name: 'Air drag and head wind',
      steps: 40,
      dt: 0.25,
      gravity: 9.8,
      drag: 0.02,
      wind: [-5, 0],
      start: { position: [0, 0], velocity: [10, 25] },
      controls: 'initial-velocity',
      effort: 0,
      keyframes: [{ step: 20, position: [40, 0], velocity: null, weight: 1, pinned: true }],
      optimizer: { method: 'gd-line-search', stepSize: 0.01, momentum: 0.9, maxIterations: 1000 },
      gradient: 'auto',
    }),
  ) +
  '&present=1&play=0';

describe('version 1 migrates', () => {
  test("the README's v1 example is the lecture scenario, with its parameters in params", () => {
    const r = parseScenario(JSON.parse(README_V1));
    expect(r).toEqual({ ok: true, scenario: lectureScenario() });
    if (r.ok) {
      expect(r.scenario.system).toBe('point-mass');
      expect(r.scenario.params).toEqual({ gravity: 9.8, drag: 0, wind: [0, 0] });
      // The documented field order (system after name, params after dt), so exports read as the README.
      expect(Object.keys(r.scenario)).toEqual(Object.keys(lectureScenario()));
    }
  });

  test('a link saved by the app before version 2 still opens, with its drag, wind and pin', () => {
    const r = scenarioFromHash(OLD_LINK);
    expect(r?.ok).toBe(true);
    if (r?.ok) {
      const drag = PRESETS.find((p) => p.id === 'drag')!.scenario();
      drag.keyframes[0]!.pinned = true;
      expect(r.scenario).toEqual(drag);
      expect(r.scenario.params).toEqual({ gravity: 9.8, drag: 0.02, wind: [-5, 0] });
    }
  });

  test('a v1 file with only a few fields takes the rest from the lecture (and the parameter defaults)', () => {
    const r = parseScenario({ gravity: 1.62, steps: 12, keyframes: [{ step: 12, position: [10, 3] }] });
    expect(r.ok && r.scenario.params).toEqual({ gravity: 1.62, drag: 0, wind: [0, 0] });
    const bad = parseScenario({ version: 1, gravity: 1e6 });
    expect(bad.ok ? [] : bad.errors).toEqual([
      { field: 'params.gravity', message: 'must be at least -1000 and at most 1000, got 1000000' },
    ]);
  });
});

describe('version 2', () => {
  test('an export reads back to the same scenario, and so does a link', () => {
    for (const preset of PRESETS) {
      const s = preset.scenario();
      expect(['point-mass', 'bounce', 'rope', 'smoke']).toContain(s.system);
      const text = scenarioJson(s);
      expect((JSON.parse(text) as { version: unknown }).version).toBe(2);
      expect(scenarioFromJson(text)).toEqual({ ok: true, scenario: s });
      expect(scenarioFromHash(hashOf(s))).toEqual({ ok: true, scenario: s });
    }
  });

  test('a keyframe may name its body; the point mass has one', () => {
    const s = { ...lectureScenario(), keyframes: [{ step: 9, position: [16, 0], body: 0 }] };
    const r = parseScenario(s);
    expect(r.ok && r.scenario.keyframes[0]).toEqual({
      step: 9,
      position: [16, 0],
      velocity: null,
      weight: 1,
      body: 0,
    });
    const two = parseScenario({ ...s, keyframes: [{ step: 9, position: [16, 0], body: 2 }] });
    expect(two.ok ? [] : two.errors).toEqual([
      {
        field: 'keyframes[0].body',
        message: 'must be a whole body index from 0 to 0 (point-mass has 1 body), got 2',
      },
    ]);
  });

  test('an unknown system, a flat parameter in v2, an unknown parameter and an unknown version are named', () => {
    const unknown = parseScenario({ version: 2, system: 'pendulum' });
    expect(unknown).toEqual({
      ok: false,
      errors: [
        {
          field: 'system',
          message: 'must be one of the known systems point-mass, bounce, rope, smoke, got "pendulum"',
        },
      ],
    });
    const flat = parseScenario({ version: 2, system: 'point-mass', gravity: 3 });
    expect(flat.ok ? [] : flat.errors).toEqual([
      { field: 'gravity', message: 'is a parameter in version 2: write it as params.gravity' },
    ]);
    const typo = parseScenario({ version: 2, params: { gravty: 3 } });
    expect(typo.ok ? [] : typo.errors).toEqual([
      {
        field: 'params.gravty',
        message: 'is not a parameter of the system point-mass (known: gravity, drag, wind)',
      },
    ]);
    const v3 = parseScenario({ version: 3 });
    expect(v3.ok ? [] : v3.errors).toEqual([
      { field: 'version', message: 'must be 1 or 2 (the scenario format), got 3' },
    ]);
    const systemInV1 = parseScenario({ version: 1, system: 'point-mass' });
    expect(systemInV1.ok ? [] : systemInV1.errors).toEqual([
      { field: 'system', message: 'needs "version": 2 (version 1 has no systems)' },
    ]);
  });
});

describe("the point mass's parameter table drives the texts", () => {
  test('allowed texts and --param parsing', () => {
    expect(pointMass.params.map(allowedText)).toEqual(['−1000..1000', '0..100', 'each −10⁹..10⁹']);
    expect(parseParamAssignment(pointMass, 'gravity=1.62')).toEqual({
      ok: true,
      name: 'gravity',
      value: 1.62,
    });
    expect(parseParamAssignment(pointMass, 'wind=-3,0.5')).toEqual({
      ok: true,
      name: 'wind',
      value: [-3, 0.5],
    });
    expect(parseParamAssignment(pointMass, 'wind=3')).toEqual({
      ok: false,
      message: 'wind must be two numbers X,Y, got "3"',
    });
    expect(parseParamAssignment(pointMass, 'drag=0x10')).toEqual({
      ok: false,
      message: 'drag must be a number, got "0x10"',
    });
    expect(parseParamAssignment(pointMass, 'gravity')).toEqual({
      ok: false,
      message: 'must look like NAME=VALUE, got "gravity"',
    });
  });

  test("docs/model.md's parameter tables are the generated ones (npm run docs:params rewrites them)", () => {
    const doc = readFileSync(new URL('../../docs/model.md', import.meta.url), 'utf8');
    // Cell by cell (a formatter may re-pad the columns).
    const cells = (t: string): string[][] =>
      t.split('\n').map((row) => row.split(/(?<!\\)\|/).map((c) => c.trim().replace(/^-{3,}$/, '---')));
    const tableOf = (id: string): string => {
      const begin = `<!-- params:${id}:begin (generated by npm run docs:params) -->\n`;
      const at = doc.indexOf(begin);
      expect(at, `docs/model.md has the markers of ${id}'s table`).toBeGreaterThanOrEqual(0);
      return doc.slice(at + begin.length, doc.indexOf(`\n<!-- params:${id}:end -->`, at)).trim();
    };
    expect(SYSTEMS.map((s) => s.id)).toEqual(
      expect.arrayContaining(['point-mass', 'bounce', 'rope', 'smoke']),
    );
    for (const system of SYSTEMS) expect(cells(tableOf(system.id))).toEqual(cells(paramsDocTable(system)));
    expect(cells(tableOf('point-mass'))[2]!.slice(1, 5)).toEqual([
      '`params.gravity`',
      'm/s²',
      '9.8',
      '−1000..1000',
    ]);
  });
});
