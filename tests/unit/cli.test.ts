/**
 * The CLI's contract (src/cli): the lecture's table and the solve JSON carry the lecture's numbers,
 * flags change the scenario they name, and every bad input exits with 2 and one line on stderr naming
 * the flag or field. Most tests call run() in-process; the last spawns the real CLI through tsx to
 * prove exit codes and a clean stdout.
 */
import { execFile } from 'node:child_process';
import { promisify } from 'node:util';
import { describe, expect, test } from 'vitest';
import { parseKeyframe } from '../../src/cli/args.ts';
import type { SolveOutput } from '../../src/cli/run.ts';
import { run } from '../../src/cli/run.ts';
import { runCli as cli } from './cliHarness.ts';
import type { CliResult } from './cliHarness.ts';

function solveJson(args: string, files: Record<string, string> = {}): SolveOutput {
  const r = cli(`solve --format json ${args}`, files);
  expect(r.stderr).toBe('');
  expect(r.code).toBe(0);
  return JSON.parse(r.stdout) as SolveOutput;
}

const relClose = (actual: number, expected: number, rel = 1e-9): void => {
  expect(Math.abs(actual - expected)).toBeLessThanOrEqual(rel * Math.max(1, Math.abs(expected)));
};

/** CSV lines as {iteration, row, values by timestep, gradient, objective}. */
function parseCsv(text: string) {
  const [header, ...lines] = text.trimEnd().split('\n');
  const cols = header!.split(',');
  const n = cols.length - 4; // iteration, row, 0..N, gradient, objective
  return lines.map((line) => {
    const cells = line.split(',');
    return {
      iteration: Number(cells[0]),
      row: cells[1]!,
      values: cells.slice(2, 2 + n).map(Number),
      gradient: cells[2 + n] === '' ? null : Number(cells[2 + n]),
      objective: cells[3 + n] === '' ? null : Number(cells[3 + n]),
    };
  });
}

describe('table', () => {
  const r = cli('table --preset lecture --iterations 6 --format csv');
  const rows = parseCsv(r.stdout);
  const row = (iteration: number, label: string) =>
    rows.find((x) => x.iteration === iteration && x.row === label)!;

  test('exits 0 with a csv header and iterations 0..6, 12 rows each', () => {
    expect(r.code).toBe(0);
    expect(r.stderr).toBe('');
    expect(r.stdout.split('\n')[0]).toBe('iteration,row,0,1,2,3,4,5,6,7,8,9,gradient,objective');
    expect([...new Set(rows.map((x) => x.iteration))]).toEqual([0, 1, 2, 3, 4, 5, 6]);
    expect(rows.length).toBe(7 * 12);
  });

  test("carries the lecture's numbers", () => {
    relClose(row(0, 'xpos').objective!, 100.84);
    relClose(row(0, 'dxpos/dc1').gradient!, -126);
    relClose(row(0, 'dxpos/dc2').gradient!, 129.6);
    relClose(row(0, 'ypos').values[9]!, 7.2);
    relClose(row(1, 'xpos').objective!, 38.762896);
    relClose(row(1, 'dxpos/dc1').gradient!, 78.12);
    relClose(row(1, 'dxpos/dc2').gradient!, -80.352);
    relClose(row(1, 'xpos').values[9]!, 20.34);
    relClose(row(1, 'ypos').values[9]!, -4.464);
    relClose(row(1, 'xvel').values[0]!, 2.26);
    relClose(row(1, 'yvel').values[0]!, 38.704);
    // Iteration 5: u_x = 1.8490326... so x_9 = 9 u_x.
    relClose(row(5, 'xpos').values[9]!, 16.641292982);
    // The sensitivities are the lecture's: dx_i/dc1 = i on xpos, dy_i/dc2 = i on ypos.
    expect(row(3, 'dxpos/dc1').values).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9]);
    expect(row(3, 'dypos/dc2').values).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9]);
  });

  test('the objective falls 38.76 -> 14.90 -> 5.73 -> 2.20 -> 0.85', () => {
    const obj = [1, 2, 3, 4, 5].map((k) => row(k, 'xpos').objective!);
    [38.762896, 14.9, 5.73, 2.2, 0.85].forEach((v, k) => expect(obj[k]).toBeCloseTo(v, 1));
  });

  test('markdown has one table per iteration', () => {
    const md = cli('table --preset lecture --iterations 6 --format md');
    expect(md.code).toBe(0);
    expect(md.stdout.match(/^### Iteration \d+/gm)?.length).toBe(7);
    expect(md.stdout).toContain('### Iteration 1: objective 38.76289');
    expect(md.stdout).toContain('| dxpos/dc1 |');
  });

  test('--iterations 0 prints only the initial guess', () => {
    const rows0 = parseCsv(cli('table --iterations 0').stdout);
    expect(new Set(rows0.map((x) => x.iteration))).toEqual(new Set([0]));
  });
});

describe('solve --format json', () => {
  const out = solveJson('--preset lecture --iterations 6');

  test('one object: scenario, 7 records, stop', () => {
    expect(Object.keys(out)).toEqual(['scenario', 'iterations', 'stop', 'notes']);
    expect(out.notes).toEqual([]);
    expect(out.iterations.map((r) => r.iteration)).toEqual([0, 1, 2, 3, 4, 5, 6]);
    expect(Object.keys(out.iterations[0]!)).toEqual([
      'iteration',
      'controls',
      'objective',
      'gradient',
      'trajectory',
      'evaluations',
    ]);
    expect(out.stop).toMatchObject({ reason: 'iteration-limit', iterations: 6 });
    expect(typeof out.stop.detail).toBe('string');
    expect(out.scenario.steps).toBe(9);
  });

  test("records carry the lecture's numbers", () => {
    const [r0, r1] = out.iterations;
    expect(r0!.controls).toEqual([1, 40]);
    relClose(r0!.objective, 100.84);
    relClose(r1!.controls[0]!, 2.26);
    relClose(r1!.controls[1]!, 38.704);
    relClose(r1!.objective, 38.762896);
    relClose(r1!.gradient[0]!, 78.12);
    relClose(r1!.gradient[1]!, -80.352);
    expect(r1!.trajectory.length).toBe(10);
    const last = r1!.trajectory[9]!;
    relClose(last[0]!, 20.34);
    relClose(last[1]!, -4.464);
    relClose(out.iterations[5]!.trajectory[9]![0]!, 16.641292982);
  });

  test('a ball between walls 0.1 m apart at 10 m/s: the contacts-per-step cap is said (json and text)', () => {
    const file = JSON.stringify({
      version: 2,
      system: 'bounce',
      steps: 3,
      dt: 0.1,
      params: { restitution: 1, walls: 'both', leftWall: -0.05, rightWall: 0.05 },
      start: { position: [0, 5], velocity: [10, 0] },
      controls: 'initial-velocity',
      keyframes: [{ step: 3, position: [0, 0], velocity: null, weight: 1 }],
    });
    const io = (stdout: string[]) => ({
      stdout: (t: string) => stdout.push(t),
      stderr: () => {},
      readFile: () => file,
    });
    const json: string[] = [];
    expect(run(['solve', '--scenario', 'box.json', '--iterations', '1', '--format', 'json'], io(json))).toBe(
      0,
    );
    const parsed = JSON.parse(json.join('')) as { notes: string[]; iterations: { trajectory: number[][] }[] };
    expect(parsed.notes).toHaveLength(1);
    expect(parsed.notes[0]).toMatch(/cap of contacts per step was reached in step 0/);
    for (const it of parsed.iterations)
      for (const state of it.trajectory) expect(Math.abs(state[0]!)).toBeLessThanOrEqual(0.05);
    const text: string[] = [];
    expect(run(['solve', '--scenario', 'box.json', '--iterations', '1'], io(text))).toBe(0);
    expect(text.join('')).toMatch(/^note: the cap of contacts per step was reached in step 0/m);
  });

  test('an unstable explicit rope is warned about before it runs, with the flags that fix it', () => {
    const out: string[] = [],
      err: string[] = [];
    const io = { stdout: (t: string) => out.push(t), stderr: (t: string) => err.push(t), readFile: () => '' };
    const argv = ['solve', '--preset', 'rope-hang', '--param', 'integrator=explicit', '--iterations', '1'];
    expect(run(argv, io)).toBe(0);
    expect(err.join('')).toMatch(
      /^warning: Explicit Euler is unstable on this rope: a small disturbance can grow 1\.26× a step .* \(--param integrator=symplectic\)\n$/,
    );
    expect(out.join('')).toContain('note: Explicit Euler is unstable on this rope');
    err.length = 0;
    expect(run(['solve', '--preset', 'rope-hang', '--iterations', '1'], io)).toBe(0);
    expect(err).toEqual([]);
  });

  test('the first trajectory is the lecture simulation', () => {
    expect(out.iterations[0]!.trajectory[1]).toEqual([1, 40, 1, 30.2]);
  });

  test('a run that converges stops early and says why', () => {
    const conv = solveJson('--iterations 100000');
    expect(conv.stop.reason).toBe('converged');
    expect(conv.iterations.length).toBe(conv.stop.iterations + 1);
    expect(conv.iterations.length).toBeLessThan(200);
  });

  test('a step above the stability limit diverges and keeps finite iterates', () => {
    const div = solveJson('--preset unstable --iterations 1000');
    expect(div.stop.reason).toBe('diverged');
    for (const r of div.iterations) expect(Number.isFinite(r.objective)).toBe(true);
    expect(div.iterations.length).toBe(div.stop.iterations + 1);
  });

  test('each record says what its iteration spent; the stop has the totals', () => {
    // Fixed-step GD: one value + gradient evaluation per iteration, iteration 0's the initial guess.
    for (const r of out.iterations)
      expect(r.evaluations).toEqual({ objective: 1, gradient: 1, jacobianProducts: 0 });
    expect(out.stop.evaluations).toEqual({ objective: 7, gradient: 7, jacobianProducts: 0 });
    // Gauss-Newton on the lecture: iteration 1 re-simulates u_0 for its products (one value), solves
    // by CG (one J v and one J^T w per CG iteration: phi is a quadratic of rank 2 along -g, one
    // iteration), tries the step (one value), and evaluates the gradient at the accepted point.
    const gn = solveJson('--preset lecture --optimizer gauss-newton');
    expect(gn.stop.reason).toBe('converged');
    expect(gn.iterations.map((r) => r.evaluations)).toEqual([
      { objective: 1, gradient: 1, jacobianProducts: 0 },
      { objective: 3, gradient: 1, jacobianProducts: 2 },
    ]);
    expect(gn.stop.evaluations).toEqual({ objective: 4, gradient: 2, jacobianProducts: 2 });
    // L-BFGS at a compromise: every trial is a value + gradient, and the totals are the records' sum
    // plus what the stop itself spent (here the round-off probe's two trials after the last step).
    const lb = solveJson('--preset god-forces --controls forces --effort 0.05 --optimizer lbfgs');
    const sum = { objective: 0, gradient: 0, jacobianProducts: 0 };
    for (const r of lb.iterations) {
      expect(r.evaluations.objective).toBe(r.evaluations.gradient);
      expect(r.evaluations.gradient).toBeGreaterThanOrEqual(1);
      sum.objective += r.evaluations.objective;
      sum.gradient += r.evaluations.gradient;
      sum.jacobianProducts += r.evaluations.jacobianProducts;
    }
    expect(lb.stop.evaluations.gradient).toBe(sum.gradient + 2);
    expect(lb.stop.evaluations.objective).toBeGreaterThanOrEqual(sum.objective);
    expect(lb.stop.evaluations.jacobianProducts).toBeGreaterThanOrEqual(sum.jacobianProducts);
  });

  test('the text format names the stop', () => {
    const t = cli('solve --iterations 6');
    expect(t.code).toBe(0);
    expect(t.stdout).toMatch(/^ +1 +38\.762896 /m);
    expect(t.stdout).toMatch(/stop \(iteration-limit, 6 iterations\): reached the limit of 6 iterations/);
    expect(t.stdout).toMatch(/^work: 7 objective evaluations, 7 of them with the gradient$/m);
  });
});

describe('overrides', () => {
  const base = solveJson('--iterations 0').iterations[0]!;

  test('--target 20,5 changes the objective', () => {
    const r = solveJson('--iterations 0 --target 20,5');
    // x_9 = 9, y_9 = 7.2: (9 - 20)^2 + (7.2 - 5)^2
    relClose(r.iterations[0]!.objective, 121 + 2.2 * 2.2);
    expect(r.scenario.keyframes[0]!.position).toEqual([20, 5]);
    expect(r.iterations[0]!.objective).not.toBeCloseTo(base.objective, 3);
  });

  test('--steps, --target-step, --dt, --gravity, --initial, --step-size reach the scenario', () => {
    const r = solveJson(
      '--iterations 1 --steps 20 --target-step 12 --dt 0.5 --gravity 3.7 --initial 2,10 --step-size 0.001',
    );
    expect(r.scenario).toMatchObject({ steps: 20, dt: 0.5, params: { gravity: 3.7 } });
    expect(r.scenario.start.velocity).toEqual([2, 10]);
    expect(r.scenario.keyframes[0]!.step).toBe(12);
    expect(r.scenario.optimizer.stepSize).toBe(0.001);
    expect(r.iterations[0]!.trajectory.length).toBe(21);
    // x_12 = 12 * 0.5 * 2 = 12; y_12 = 0.5 * (12*10 - 3.7 * 0.5 * (0+1+...+11)) = 60 - 0.925 * 66
    const s12 = r.iterations[0]!.trajectory[12]!;
    relClose(s12[0]!, 12);
    relClose(s12[1]!, 60 - 0.925 * 66);
    // One GD update with step 0.001: u1 = u0 - 0.001 * gradient0.
    const g0 = r.iterations[0]!.gradient;
    relClose(r.iterations[1]!.controls[0]!, 2 - 0.001 * g0[0]!);
  });

  test('--controls, --effort, --drag, --wind, --gradient, --optimizer, --momentum, --max-iterations', () => {
    const r = cli(
      'scenario --controls both --effort 0.5 --drag 0.01 --wind 2,-1 --gradient adjoint --optimizer momentum --momentum 0.5 --max-iterations 77',
    );
    expect(r.code).toBe(0);
    const s = JSON.parse(r.stdout) as SolveOutput['scenario'];
    expect(s).toMatchObject({
      controls: 'both',
      effort: 0.5,
      params: { drag: 0.01, wind: [2, -1] },
      gradient: 'adjoint',
    });
    expect(s.optimizer).toMatchObject({ method: 'momentum', momentum: 0.5, maxIterations: 77 });
  });

  test('--controls forces has 2N controls and runs with the adjoint', () => {
    const r = solveJson(
      '--iterations 2 --controls forces --gradient adjoint --effort 0.01 --step-size 0.001',
    );
    expect(r.iterations[0]!.controls.length).toBe(18);
    expect(r.iterations[2]!.objective).toBeLessThan(r.iterations[0]!.objective);
  });

  test('--keyframe replaces the list; velocity and weight are optional', () => {
    const r = solveJson('--iterations 0 --keyframe 3:1,2 --keyframe 9:16,0:0,-5:2.5 --keyframe 5:4,4:3');
    expect(r.scenario.keyframes).toEqual([
      { step: 3, position: [1, 2], velocity: null, weight: 1 },
      { step: 9, position: [16, 0], velocity: [0, -5], weight: 2.5 },
      { step: 5, position: [4, 4], velocity: null, weight: 3 },
    ]);
    // phi = |p3 - (1,2)|^2 + 2.5 (|p9 - (16,0)|^2 + |v9 - (0,-5)|^2) + 3 |p5 - (4,4)|^2
    const t = r.iterations[0]!.trajectory;
    const sq = (a: number, b: number) => a * a + b * b;
    const expected =
      sq(t[3]![0]! - 1, t[3]![1]! - 2) +
      2.5 * (sq(t[9]![0]! - 16, t[9]![1]!) + sq(t[9]![2]!, t[9]![3]! + 5)) +
      3 * sq(t[5]![0]! - 4, t[5]![1]! - 4);
    relClose(r.iterations[0]!.objective, expected);
  });

  test('parseKeyframe reads velocity alone, weight alone, both', () => {
    expect(parseKeyframe('4:1,2:3,4')).toEqual({ step: 4, position: [1, 2], velocity: [3, 4], weight: 1 });
    expect(parseKeyframe('4:-1,2e1:0.5')).toEqual({
      step: 4,
      position: [-1, 20],
      velocity: null,
      weight: 0.5,
    });
    expect(parseKeyframe('0:0,0:1,1:7')).toEqual({ step: 0, position: [0, 0], velocity: [1, 1], weight: 7 });
  });

  test('--scenario reads a file, and flags override it', () => {
    const file = JSON.stringify({ steps: 12, keyframes: [{ step: 12, position: [10, 3] }], gravity: 1.62 });
    const r = solveJson('--iterations 0 --scenario moon.json --gravity 3.7', { 'moon.json': file });
    expect(r.scenario).toMatchObject({ steps: 12, params: { gravity: 3.7 }, dt: 1 });
    expect(r.scenario.keyframes).toEqual([{ step: 12, position: [10, 3], velocity: null, weight: 1 }]);
  });

  test('scenario output reads back as the same scenario', () => {
    const s = cli('scenario --preset god-forces').stdout;
    const again = cli('scenario --scenario s.json', { 's.json': s });
    expect(again.code).toBe(0);
    expect(again.stdout).toBe(s);
  });

  test('--flag=value works like --flag value', () => {
    expect(cli('scenario --steps=12').stdout).toBe(cli('scenario --steps 12').stdout);
  });
});

describe('bad input: exit 2, one line naming the problem', () => {
  const invalidFile = JSON.stringify({ steps: 9, dt: 'fast' });
  const files = { 'bad.json': '{"steps": 9,', 'invalid.json': invalidFile, 'typo.json': '{"stepz": 3}' };
  const cases: [string, string, RegExp][] = [
    ['steps 0', 'solve --steps 0', /--steps \(steps\) must be at least 1 and at most 100000, got 0/],
    ['steps 1e9', 'table --steps 1e9', /--steps \(steps\) must be .*at most 100000, got 1000000000/],
    ['steps 2.5', 'solve --steps 2.5', /--steps \(steps\) must be a whole number, got 2.5/],
    ['dt 0', 'solve --dt 0', /--dt \(dt\) must be greater than 0/],
    ['dt -1', 'solve --dt -1', /--dt \(dt\) must be greater than 0 .*got -1/],
    [
      'target-step > steps',
      'solve --target-step 12',
      /--target-step \(keyframes\[0\]\.step\) .*0 to N = 9, got 12/,
    ],
    ['steps below the keyframe', 'solve --steps 5', /keyframes\[0\]\.step .*0 to N = 5, got 9/],
    ['NaN', 'solve --gravity NaN', /--gravity must be a number, got "NaN"/],
    ['Infinity', 'solve --dt Infinity', /--dt must be a number, got "Infinity"/],
    ['malformed --target', 'solve --target 20', /--target must be two numbers X,Y, got "20"/],
    [
      'malformed --target number',
      'solve --target 20,y',
      /--target \(second number\) must be a number, got "y"/,
    ],
    ['malformed --keyframe', 'solve --keyframe 9', /--keyframe must look like K:X,Y/],
    [
      'keyframe weight 0',
      'solve --keyframe 9:1,1:0',
      /--keyframe \(keyframes\[0\]\.weight\) must be greater than 0/,
    ],
    ['keyframe step', 'solve --keyframe 9:1,1 --keyframe 10:1,1', /--keyframe \(keyframes\[1\]\.step\)/],
    ['unknown flag', 'solve --stepz 3', /unknown flag --stepz/],
    ['missing value', 'solve --steps', /--steps needs a value/],
    ['unknown command', 'frobnicate', /unknown command "frobnicate"/],
    ['no command', '', /no command given/],
    ['unknown preset', 'table --preset moon', /--preset: unknown preset "moon" \(presets: lecture/],
    [
      'missing scenario file',
      'solve --scenario nope.json',
      /--scenario: cannot read "nope.json": no such file/,
    ],
    ['invalid JSON file', 'solve --scenario bad.json', /--scenario: "bad.json" is not valid JSON/],
    [
      'invalid scenario field',
      'solve --scenario invalid.json',
      /--scenario invalid.json: dt must be a finite number, got "fast"/,
    ],
    [
      'unknown scenario field',
      'solve --scenario typo.json',
      /--scenario typo.json: stepz is not a scenario field/,
    ],
    ['preset and scenario', 'solve --preset lecture --scenario bad.json', /--preset or --scenario, not both/],
    [
      'bad controls',
      'solve --controls some',
      /--controls \(controls\) must be one of initial-velocity, forces, both/,
    ],
    ['bad optimizer', 'solve --optimizer newton', /--optimizer \(optimizer\.method\) must be one of gd/],
    [
      'bad gradient',
      'solve --gradient magic',
      /--gradient \(gradient\) must be one of auto, forward, adjoint, fd/,
    ],
    ['momentum 1', 'solve --momentum 1', /--momentum \(optimizer\.momentum\) must be at least 0 and below 1/],
    ['step size 0', 'solve --step-size 0', /--step-size \(optimizer\.stepSize\) must be greater than 0/],
    ['negative drag', 'solve --drag -1', /--drag \(params\.drag\) must be at least 0/],
    ['iterations -1', 'solve --iterations -1', /--iterations must be a whole number from 0/],
    ['format', 'table --format json', /--format for table must be one of csv, md, latex, got "json"/],
    [
      'forward too costly',
      'solve --controls forces --steps 100000 --gradient forward',
      /--gradient \(gradient\) is 'forward' \(forward sensitivities\), which costs one pass per control/,
    ],
  ];
  test.each(cases)('%s', (_name, args, message) => {
    const r = cli(args, files);
    expect(r.code).toBe(2);
    expect(r.stdout).toBe('');
    expect(r.stderr.endsWith('\n')).toBe(true);
    const lines = r.stderr.trimEnd().split('\n');
    expect(lines.length).toBe(1);
    expect(lines[0]).toMatch(/^error: /);
    expect(lines[0]).toMatch(message);
    expect(r.stderr).not.toMatch(/\bat .*\.ts:\d+/);
  });

  test('help prints usage on stdout and exits 0', () => {
    for (const args of ['help', '--help', 'solve -h']) {
      const r = cli(args);
      expect(r.code).toBe(0);
      expect(r.stdout).toContain('Usage: npm run -s cli -- <command> [flags]');
      expect(r.stdout).toContain('--keyframe K:X,Y[:VX,VY][:W]');
    }
  });
});

describe('the real CLI process', () => {
  const exec = promisify(execFile);
  const spawnCli = async (args: string[]): Promise<Omit<CliResult, 'written'>> => {
    try {
      const { stdout, stderr } = await exec('npx', ['tsx', 'src/cli/main.ts', ...args], { encoding: 'utf8' });
      return { code: 0, stdout, stderr };
    } catch (err) {
      const e = err as { code: number; stdout: string; stderr: string };
      return { code: e.code, stdout: e.stdout, stderr: e.stderr };
    }
  };

  test('exit codes and a clean stdout', async () => {
    const [ok, bad] = await Promise.all([
      spawnCli(['solve', '--preset', 'lecture', '--iterations', '6', '--format', 'json']),
      spawnCli(['solve', '--steps', '0']),
    ]);
    expect(ok.code).toBe(0);
    expect(ok.stderr).toBe('');
    const parsed = JSON.parse(ok.stdout) as SolveOutput;
    expect(parsed.iterations.length).toBe(7);
    expect(bad.code).toBe(2);
    expect(bad.stdout).toBe('');
    expect(bad.stderr).toBe('error: --steps (steps) must be at least 1 and at most 100000, got 0\n');
  });
});

describe('large problems', () => {
  test('solve in text at the largest N with per-step forces runs and prints its summary', () => {
    const r = cli(
      'solve --controls forces --steps 100000 --dt 0.0001 --gradient adjoint --optimizer gauss-newton --iterations 2 --keyframe 100000:16,0',
    );
    expect(r.code).toBe(0);
    expect(r.stdout).toMatch(/keyframe 0 at step 100000: target \(16, 0\), reached \(16, /);
  });

  test('solve in json refuses output too large to read, with one line naming the limit', () => {
    const r = cli('solve --controls forces --steps 100000 --gradient adjoint --iterations 100 --format json');
    expect(r.code).toBe(2);
    expect(r.stdout).toBe('');
    expect(r.stderr).toMatch(
      /^error: solve --format json: .* numbers exceeds 5e\+6; use fewer --iterations or --steps, or --format text\n$/,
    );
  });

  test('text output of a long run keeps the first and last ten rows', () => {
    const r = cli('solve --preset lecture --iterations 40');
    expect(r.code).toBe(0);
    expect(r.stdout).toMatch(/\(21 iterations not shown; --format json has all\)/);
    expect(r.stdout).toMatch(/\n {8}1 {9}38\.762896 /);
    expect(r.stdout).toMatch(/\n {7}40 /);
  });
});
