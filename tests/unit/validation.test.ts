// Every validation message of the scenario: which field, what is wrong, what is allowed.
import { describe, expect, test } from 'vitest';
import {
  LIMITS,
  Problem,
  errorsFor,
  lectureScenario,
  parseScenario,
  validateProblem,
} from '../../src/core/index.ts';
import type { Keyframe } from '../../src/core/index.ts';

const base = lectureScenario() as unknown as Record<string, unknown>;
const errorsOf = (patch: Record<string, unknown>) => validateProblem({ ...base, ...patch } as never);
const messageFor = (patch: Record<string, unknown>, field: string): string => {
  const e = errorsOf(patch).find((x) => x.field === field);
  expect(e, `an error for ${field} from ${JSON.stringify(patch)}`).toBeDefined();
  return e!.message;
};

describe('scenario validation', () => {
  test('the lecture scenario is valid', () => {
    expect(validateProblem(lectureScenario())).toEqual([]);
  });

  test.each([
    [{ steps: 0 }, 'steps', /at least 1 and at most 100000, got 0/],
    [{ steps: LIMITS.maxSteps + 1 }, 'steps', /at most 100000, got 100001/],
    [{ steps: 2.5 }, 'steps', /whole number, got 2.5/],
    [{ steps: Number.NaN }, 'steps', /finite number, got NaN/],
    [{ steps: '9' }, 'steps', /finite number, got "9"/],
    [{ dt: 0 }, 'dt', /greater than 0 and at most 1000, got 0/],
    [{ dt: -1 }, 'dt', /greater than 0/],
    [{ dt: Infinity }, 'dt', /finite number, got Infinity/],
    [
      { params: { gravity: 1e6, drag: 0, wind: [0, 0] } },
      'params.gravity',
      /at least -1000 and at most 1000/,
    ],
    [{ params: { gravity: 9.8, drag: -0.1, wind: [0, 0] } }, 'params.drag', /at least 0 and at most 100/],
    [{ params: { gravity: 9.8, drag: 0, wind: [1] } }, 'params.wind', /pair \[x, y\]/],
    [
      { params: { gravity: 9.8, drag: 0, wind: [1, Number.NaN] } },
      'params.wind[1]',
      /finite number, got NaN/,
    ],
    [{ controls: 'everything' }, 'controls', /one of initial-velocity, forces, both, got "everything"/],
    [{ effort: -1 }, 'effort', /at least 0/],
    [{ gradient: 'magic' }, 'gradient', /one of auto, forward, adjoint, fd/],
    [{ keyframes: [] }, 'keyframes', /1 to 64 keyframes, got 0/],
  ])('%j -> %s', (patch, field, pattern) => {
    expect(messageFor(patch, field)).toMatch(pattern);
  });

  test('a target step outside 0..N names the keyframe and the range', () => {
    const kf = { ...lectureScenario().keyframes[0]!, step: 10 };
    expect(messageFor({ keyframes: [kf] }, 'keyframes[0].step')).toMatch(
      /whole timestep from 0 to N = 9, got 10/,
    );
    expect(messageFor({ keyframes: [{ ...kf, step: -1 }] }, 'keyframes[0].step')).toMatch(/got -1/);
  });

  test('keyframe fields', () => {
    const kf = lectureScenario().keyframes[0]!;
    expect(messageFor({ keyframes: [{ ...kf, weight: 0 }] }, 'keyframes[0].weight')).toMatch(
      /greater than 0/,
    );
    expect(messageFor({ keyframes: [{ ...kf, position: [1, 'x'] }] }, 'keyframes[0].position[1]')).toMatch(
      /finite number/,
    );
    expect(messageFor({ keyframes: [{ ...kf, velocity: [1] }] }, 'keyframes[0].velocity')).toMatch(/pair/);
    expect(messageFor({ keyframes: [{ ...kf, colour: 'red' }] }, 'keyframes[0].colour')).toMatch(
      /not a keyframe field/,
    );
  });

  test('optimizer fields', () => {
    const o = lectureScenario().optimizer;
    expect(messageFor({ optimizer: { ...o, stepSize: 0 } }, 'optimizer.stepSize')).toMatch(/greater than 0/);
    expect(messageFor({ optimizer: { ...o, stepSize: -0.01 } }, 'optimizer.stepSize')).toMatch(/got -0.01/);
    expect(messageFor({ optimizer: { ...o, method: 'newton' } }, 'optimizer.method')).toMatch(
      /one of gd, gd-line-search/,
    );
    expect(messageFor({ optimizer: { ...o, momentum: 1 } }, 'optimizer.momentum')).toMatch(/below 1/);
    expect(messageFor({ optimizer: { ...o, maxIterations: 0 } }, 'optimizer.maxIterations')).toMatch(
      /at least 1/,
    );
  });

  test('forward sensitivities with too many controls are refused at the gradient field', () => {
    expect(messageFor({ steps: 100000, controls: 'both', gradient: 'fd' }, 'gradient')).toMatch(
      /is 'fd' \(finite differences\), which costs one pass per control.*choose adjoint or auto/,
    );
    expect(errorsOf({ steps: 100000, controls: 'both', gradient: 'adjoint' })).toEqual([]);
  });

  test('errorsFor selects a field and its sub-fields', () => {
    const errors = errorsOf({ steps: 0, params: { gravity: 9.8, drag: 0, wind: [Number.NaN, 1] }, dt: 0 });
    expect(errorsFor(errors, 'params.wind').map((e) => e.field)).toEqual(['params.wind[0]']);
    expect(errorsFor(errors, 'steps')).toHaveLength(1);
  });
});

describe('parseScenario (files, URLs)', () => {
  test('fills missing fields from the lecture example and accepts a version field', () => {
    const r = parseScenario({ version: 1, steps: 20, keyframes: [{ step: 20, position: [30, 0] }] });
    expect(r.ok).toBe(true);
    if (r.ok) {
      expect(r.scenario.steps).toBe(20);
      expect(r.scenario.dt).toBe(1);
      expect(r.scenario.keyframes[0]).toEqual({ step: 20, position: [30, 0], velocity: null, weight: 1 });
    }
  });

  test('rejects unknown fields and non-objects with a message', () => {
    const r = parseScenario({ stepz: 3 });
    expect(r.ok).toBe(false);
    if (!r.ok)
      expect(r.errors[0]).toEqual({
        field: 'stepz',
        message: expect.stringMatching(/is not a scenario field/) as string,
      });
    const s = parseScenario([1, 2]);
    expect(s.ok).toBe(false);
    if (!s.ok) expect(s.errors[0]!.message).toBe('must be a JSON object');
  });

  test('round-trips the presets through JSON', () => {
    const r = parseScenario(JSON.parse(JSON.stringify(lectureScenario())));
    expect(r).toEqual({ ok: true, scenario: lectureScenario() });
  });
});

test('momentum out of range says the range it allows', () => {
  const o = lectureScenario().optimizer;
  for (const beta of [-0.5, 1, 2]) {
    const e = validateProblem({ ...lectureScenario(), optimizer: { ...o, momentum: beta } });
    expect(e).toEqual([
      { field: 'optimizer.momentum', message: `must be at least 0 and below 1, got ${beta}` },
    ]);
  }
});

test('a keyframe without a velocity field constrains the position only', () => {
  const kf = { step: 9, position: [16, 0], weight: 1 } as unknown as Keyframe;
  const s = { ...lectureScenario(), keyframes: [kf] };
  expect(validateProblem(s)).toEqual([]);
  expect(new Problem(s).value(new Float64Array([1, 40]))).toBeCloseTo(100.84, 10);
});

test('unknown fields inside start and optimizer are refused too (a link cannot smuggle data in)', () => {
  const r = parseScenario({
    start: { position: [0, 0], evil: 1 },
    optimizer: { method: 'gd', junk: [1, 2] },
  });
  expect(r.ok).toBe(false);
  if (!r.ok)
    expect(r.errors.map((e) => e.field)).toEqual(expect.arrayContaining(['start.evil', 'optimizer.junk']));
});
