// The CLI's alias flags come from the systems' parameter tables (ParamSpec.cliAliases), not from the
// CLI: a made-up system that declares `--spring` for its stiffness gets the flag, in the help and on
// the command line, with no CLI edit; the point mass's version-1 flags --gravity, --drag and --wind
// keep working, and a system whose table lacks the parameter names the flag on one line.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { aliasFlags, flagForField, parseArgs } from '../../src/cli/args.ts';
import { runCli as cli } from './cliHarness.ts';
import type { System } from '../../src/core/index.ts';
import { registerSystem } from '../../src/core/index.ts';
import { springBall3d } from './fixtures/springBall3d.ts';

const SPRING: System = {
  ...springBall3d,
  id: 'test-spring-alias',
  title: 'Spring ball with a --spring flag (test only)',
  presets: [],
  params: springBall3d.params.map((q) => (q.name === 'stiffness' ? { ...q, cliAliases: ['spring'] } : q)),
};

describe("the CLI's alias flags", () => {
  let unregister: () => void = () => {};
  beforeAll(() => (unregister = registerSystem(SPRING)));
  afterAll(() => unregister());

  test('are the tables’ cliAliases, each once, with the systems that have it', () => {
    expect(aliasFlags().map((f) => [f.name, f.kind, f.arg])).toEqual([
      ['gravity', 'number', 'G'],
      ['drag', 'number', 'C'],
      ['wind', 'pair', 'WX,WY'],
      ['spring', 'number', 'K'],
    ]);
    expect(aliasFlags()[0]!.help).toBe(
      'the same as --param gravity=G (Gravity g in m/s²; point-mass, bounce)',
    );
    const help = cli(['help']).stdout;
    expect(help).toMatch(
      /^ {2}--spring K +the same as --param stiffness=K \(Spring k in 1\/s²; test-spring-alias\)$/m,
    );
    expect(help).toMatch(/^ {2}--wind WX,WY +the same as --param wind=WX,WY/m);
  });

  test('a system’s own alias sets its parameter; a field error names the flag', () => {
    const r = cli(['scenario', '--system', SPRING.id, '--spring', '7', '--gravity', '3']);
    expect(r.stderr).toBe('');
    const s = JSON.parse(r.stdout) as { params: Record<string, unknown> };
    expect(s.params).toEqual({ gravity: 3, stiffness: 7, drag: 0.05 });
    const bad = cli(['scenario', '--system', SPRING.id, '--spring', '99']);
    expect(bad.code).toBe(2);
    expect(bad.stderr).toMatch(/^error: --spring \(params\.stiffness\) must be/);
    expect(flagForField('params.stiffness', parseArgs(['--spring', '1']).given)).toBe('spring');
    // Another system's table has no --spring: named on one line.
    const other = cli(['scenario', '--spring', '3']);
    expect(other.code).toBe(2);
    expect(other.stderr).toMatch(/^error: --spring: the system point-mass has no such parameter/);
  });

  test('the point mass’s version-1 flags still set its parameters', () => {
    const r = cli(['scenario', '--gravity', '1.62', '--drag=0.1', '--wind', '-3,0']);
    expect(r.stderr).toBe('');
    const s = JSON.parse(r.stdout) as { system: string; params: Record<string, unknown> };
    expect(s.system).toBe('point-mass');
    expect(s.params).toEqual({ gravity: 1.62, drag: 0.1, wind: [-3, 0] });
    expect(cli(['scenario', '--wind', '3']).stderr).toMatch(/--wind must be two numbers WX,WY, got "3"/);
  });
});
