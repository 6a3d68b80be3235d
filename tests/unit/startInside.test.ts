/**
 * A ball that starts inside a solid is refused, not simulated (src/core/systems/bounce/bounce.ts,
 * bounceStartProblems): below the floor it fell through ("the goal is met" at y = -1), inside the
 * ledge or beyond a wall it flew through. The message is at start.position and at the parameter that
 * placed the solid (the field where either was entered), in the app's fields, links and the CLI; the
 * last good scenario is kept. Touching a surface is a valid start.
 */
import { describe, expect, test } from 'vitest';
import { run } from '../../src/cli/run.ts';
import { presetById, validateScenario } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import { checkFields, fieldTextsOf } from '../../src/ui/fields.ts';
import { scenarioFromJson } from '../../src/ui/urlState.ts';

const bankShot = (): Scenario => presetById('bank-shot')!.scenario();
const fields = (s: Scenario): string[] => validateScenario(s).map((e) => e.field);

function cli(args: string[]): { code: number; stderr: string } {
  let stderr = '';
  const code = run(args, {
    stdout: () => undefined,
    stderr: (t) => void (stderr += t),
    readFile: () => '',
  });
  return { code, stderr };
}

describe('a start inside a solid is refused', () => {
  test('below the floor (start y = -1): at start.position and at params.floor', () => {
    const s = bankShot();
    s.start.position = [0, -1];
    expect(fields(s)).toEqual(['start.position', 'params.floor']);
    expect(validateScenario(s)[0]!.message).toBe(
      'is inside the floor (y = -1 m, below the floor at y = 0 m): the ball would fall through it; start it at or above the floor',
    );
    const r = scenarioFromJson(JSON.stringify({ version: 2, ...s }));
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toMatch(/^start\.position is inside the floor/);
    const c = cli(['solve', '--preset', 'bank-shot', '--start', '0,-1']);
    expect(c.code).toBe(2);
    expect(c.stderr).toMatch(/^error: --start \(start\.position\) is inside the floor \(y = -1 m/);
  });

  test('a floor raised above the start (floor 1e6): the floor field says so, the last good value is kept', () => {
    const s = bankShot();
    const texts = fieldTextsOf(s, 0);
    texts.floor = '1e6';
    const check = checkFields(s, 0, texts);
    expect(check.fieldErrors.floor).toMatch(
      /^Is at y = 1000000 m, above the start \(y = \S+ m\): the ball would start inside the floor/,
    );
    expect(check.scenario?.params.floor).toBe(0);
    const c = cli(['solve', '--preset', 'bank-shot', '--param', 'floor=1e6']);
    expect(c.code).toBe(2);
    expect(c.stderr).toMatch(/inside the floor/);
  });

  test('inside the ledge, beyond a wall', () => {
    const s = bankShot();
    s.params = { ...s.params, ledge: 'on', ledgeLeft: 8, ledgeWidth: 6, ledgeHeight: 1.5 };
    s.start.position = [10, 1];
    expect(fields(s)).toEqual(['start.position', 'params.ledgeHeight']);
    expect(validateScenario(s)[0]!.message).toMatch(
      /^is inside the ledge \(x = 10 m, y = 1 m; the block spans x = 8 m to 14 m up to y = 1\.5 m\)/,
    );
    s.start.position = [10, 1.5]; // on its top: fine
    expect(fields(s)).toEqual([]);
    s.start.position = [8, 1]; // against its left side: fine
    expect(fields(s)).toEqual([]);
    const w = bankShot();
    w.params = { ...w.params, walls: 'both', leftWall: -0.05, rightWall: 0.05 };
    w.start.position = [0.2, 5];
    expect(fields(w)).toEqual(['start.position', 'params.rightWall']);
    w.start.position = [-0.2, 5];
    expect(fields(w)).toEqual(['start.position', 'params.leftWall']);
  });

  test('on the floor, or with the walls off, the start is fine; every preset is', () => {
    const s = bankShot();
    s.start.position = [0, 0];
    expect(fields(s)).toEqual([]);
    s.start.position = [-100, 3]; // left of where a wall would be, with no walls
    expect(fields(s)).toEqual([]);
    for (const id of ['bank-shot', 'two-bounces', 'egg-cup'])
      expect(validateScenario(presetById(id)!.scenario())).toEqual([]);
  });
});
