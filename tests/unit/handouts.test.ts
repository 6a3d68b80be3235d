/**
 * Readable handouts (issue 8 items 7 and small items): the one number formatter of the core, the CLI's
 * table digits (Markdown 8 significant digits, CSV the shortest decimal within 1e-12, --digits D,
 * JSON full doubles), LaTeX, the --steps hint, and the typed compromise reason of the core.
 */
import { describe, expect, test } from 'vitest';
import {
  GradientDescent,
  Problem,
  cellFormat,
  formatShortest,
  formatSignificant,
  formatTableCsv,
  formatTableLatex,
  formatTableMarkdown,
  lectureScenario,
  runToStop,
  tableBlock,
} from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import { runCli as cli } from './cliHarness.ts';
import type { SolveOutput } from '../../src/cli/run.ts';

describe('formatSignificant', () => {
  test('8 significant digits, trailing zeros trimmed (the issue’s examples)', () => {
    expect(formatSignificant(101.19999999999999)).toBe('101.2');
    expect(formatSignificant(38.76289599999957)).toBe('38.762896');
    expect(formatSignificant(0.3253367358)).toBe('0.32533674');
    expect(formatSignificant(-80.35200000000003)).toBe('-80.352');
    expect(formatSignificant(40, 1)).toBe('40'); // toPrecision(1) alone says "4e+1"
    expect(formatSignificant(-0)).toBe('0');
    expect(formatSignificant(0)).toBe('0');
  });
  test('exponents only for very large or small magnitudes; non-finite spelled out', () => {
    expect(formatSignificant(1.5e12)).toBe('1.5e+12');
    expect(formatSignificant(-2.5e-7, 3)).toBe('-2.5e-7');
    expect(formatSignificant(999999999.7, 3)).toBe('1e+9');
    expect(formatSignificant(123456789, 3)).toBe('123000000');
    expect(formatSignificant(Infinity)).toBe('Infinity');
    expect(formatSignificant(-Infinity)).toBe('-Infinity');
    expect(formatSignificant(NaN)).toBe('NaN');
  });
});

describe('formatShortest (CSV)', () => {
  test('the shortest decimal within 1e-12 relative', () => {
    expect(formatShortest(101.19999999999999)).toBe('101.2');
    expect(formatShortest(38.76289599999957)).toBe('38.762896');
    expect(formatShortest(78.12000000000002)).toBe('78.12');
    expect(formatShortest(1 / 3)).toBe('0.333333333333');
    expect(formatShortest(0)).toBe('0');
  });
  test('reads back to 1e-12 relative for awkward doubles', () => {
    for (const v of [Math.PI, -Math.E * 1e7, 1 / 7, 2 ** -30, 6.02214076e23, -1e-300, 0.1 + 0.2]) {
      const back = Number(formatShortest(v));
      expect(Math.abs(back - v)).toBeLessThanOrEqual(1e-12 * Math.abs(v));
    }
  });
});

describe('cli table digits', () => {
  test('Markdown prints 101.2 and 38.762896, never float noise', () => {
    const r = cli('table --preset lecture --iterations 6 --format md');
    expect(r.code).toBe(0);
    expect(r.stdout).toContain('### Iteration 1: objective 38.762896, gradient (78.12, -80.352)');
    expect(r.stdout).toContain('| 101.2 |');
    // Every number has at most 8 significant digits (0.045440188 has 8).
    const numbers = r.stdout.match(/-?\d+(\.\d+)?(e[+-]\d+)?/g) ?? [];
    expect(numbers.length).toBeGreaterThan(7 * 12 * 10);
    for (const t of numbers) {
      const digits = t.replace(/e.*$/, '').replace(/[-.]/g, '').replace(/^0+/, '');
      expect(digits.length, t).toBeLessThanOrEqual(8);
    }
  });

  test('CSV round-trips every cell to 1e-12 against the full doubles of the same run', () => {
    const csv = cli('table --preset lecture --iterations 6 --format csv').stdout;
    // The same run's full doubles: the core's table with String() (shortest exact) formatting.
    const p = new Problem(lectureScenario());
    const gd = new GradientDescent(p, p.initialControls(), { stepSize: 0.01 });
    const blocks = [tableBlock(new Problem(lectureScenario()), gd.u, 0)];
    for (let k = 1; k <= 6; k++) {
      gd.step();
      blocks.push(tableBlock(new Problem(lectureScenario()), gd.u, k));
    }
    const exact = formatTableCsv(blocks, String);
    const a = csv.trimEnd().split('\n');
    const b = exact.trimEnd().split('\n');
    expect(a.length).toBe(b.length);
    let cells = 0;
    a.forEach((line, i) => {
      const ca = line.split(',');
      const cb = b[i]!.split(',');
      expect(ca.length).toBe(cb.length);
      ca.forEach((t, j) => {
        if (i === 0 || j < 2 || t === '') return expect(t).toBe(cb[j]);
        const v = Number(cb[j]);
        expect(Math.abs(Number(t) - v)).toBeLessThanOrEqual(1e-12 * Math.abs(v));
        cells++;
      });
    });
    expect(cells).toBeGreaterThan(7 * 12 * 10);
    expect(csv).toContain('1,xpos,0,2.26,4.52,6.78,9.04,11.3,13.56,15.82,18.08,20.34,,38.762896');
    expect(csv).toContain(',78.12,');
    expect(csv).toContain('0,ypos,0,40,70.2,90.6,101.2,');
    // The raw doubles do carry noise: the rule is what removes it.
    expect(exact).toMatch(/38\.7628959999/);
  });

  test('--digits D sets either format; JSON keeps full doubles', () => {
    const md = cli('table --preset lecture --iterations 1 --format md --digits 3').stdout;
    expect(md).toContain('objective 38.8, gradient (78.1, -80.4)');
    const csv = cli('table --preset lecture --iterations 1 --format csv --digits 3').stdout;
    expect(csv).toContain('1,xpos,0,2.26,4.52,6.78,9.04,11.3,13.6,15.8,18.1,20.3,,38.8');
    const json = JSON.parse(cli('solve --preset lecture --iterations 1 --format json').stdout) as SolveOutput;
    expect(json.iterations[1]!.objective).toBe(38.76289599999957);
    const bad = cli('table --digits 0');
    expect(bad.code).toBe(2);
    expect(bad.stderr).toBe('error: --digits must be a whole number from 1 to 17, got 0\n');
  });

  test('--format latex: one tabular per block, the Markdown’s digits', () => {
    const tex = cli('table --preset lecture --iterations 1 --format latex').stdout;
    expect(tex).toContain('% Iteration 1: objective 38.762896, gradient (78.12, -80.352)');
    expect(tex).toContain('\\begin{tabular}{l|rrrrrrrrrr|r}');
    expect(tex).toContain('\\texttt{dxpos/dc1} & $0$ & $1$');
    expect(tex).toContain('& $78.12$ \\\\');
    expect(tex.match(/\\end\{tabular\}/g)?.length).toBe(2);
  });

  test('Markdown and LaTeX of a page start at its first timestep', () => {
    const b = tableBlock(new Problem(lectureScenario()), new Float64Array([1, 40]), 0);
    const page = { ...b, step0: 4, rows: b.rows.map((r) => ({ ...r, values: r.values.slice(4, 7) })) };
    expect(formatTableMarkdown([page])).toContain('| row | 4 | 5 | 6 | gradient |');
    expect(formatTableLatex([page])).toContain('row & 4 & 5 & 6 & gradient');
    expect(formatTableCsv([page], cellFormat('csv'))).toMatch(/^iteration,row,4,5,6,gradient,objective\n/);
  });
});

describe('cli --steps beyond a keyframe', () => {
  test('says to give --target-step or --keyframe', () => {
    const r = cli('solve --preset lecture --steps 5');
    expect(r.code).toBe(2);
    expect(r.stderr).toContain('keyframes[0].step must be a whole timestep from 0 to N = 5, got 9');
    expect(r.stderr).toMatch(/--target-step K .*--keyframe K:X,Y/);
    expect(cli('solve --preset lecture --steps 5 --target-step 5 --iterations 2').code).toBe(0);
  });
});

describe('typed compromise reason', () => {
  const solve = (s: Scenario, step = 0.005): GradientDescent => {
    const p = new Problem(s);
    const gd = new GradientDescent(p, p.initialControls(), { stepSize: step });
    runToStop(gd);
    return gd;
  };
  const base = lectureScenario();
  test('keyframes that disagree, a keyframe at step 0, the effort term, none', () => {
    const two = solve({
      ...base,
      keyframes: [
        { step: 9, position: [16, 0], velocity: null, weight: 1 },
        { step: 9, position: [20, 10], velocity: null, weight: 1 },
      ],
    });
    expect(two.compromise).toBe('keyframes');
    const start = solve({
      ...base,
      keyframes: [
        { step: 0, position: [3, 0], velocity: null, weight: 1 },
        { step: 9, position: [16, 0], velocity: null, weight: 1 },
      ],
    });
    expect(start.stopReason).toBe('converged');
    expect(start.compromise).toBe('start');
    const effort = solve({ ...base, controls: 'forces', effort: 100 }, 0.001);
    expect(effort.stopReason).toBe('converged');
    expect(effort.compromise).toBe('effort');
    expect(solve(base, 0.01).compromise).toBeNull();
  });
});
