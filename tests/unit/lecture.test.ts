// The lecture's worked example, cell by cell: every printed iteration and row of the slides' table
// (../shared/seed, settings in NOTES.md), reproduced by the core's table (src/core/table.ts) through
// fixed-step gradient descent. The scan's misread cells are corrected ("1.3" -> 11.3, "5l" -> 9,
// "d" -> 7.2, a dropped "1"); each printed value must equal the computed one to the last printed
// digit, and to 1e-9 relative wherever the slide printed that many digits.
import { describe, expect, test } from 'vitest';
import { GradientDescent, Problem, lectureScenario, tableBlock } from '../../src/core/index.ts';
import type { TableBlock } from '../../src/core/index.ts';

/** The slides' numbers, as printed (strings keep the printed precision). */
const LECTURE: {
  xpos: string;
  ypos: string;
  xvel: string;
  yvel: string;
  gradient: [string, string];
  objective: string;
}[] = [
  {
    xpos: '0 1 2 3 4 5 6 7 8 9',
    ypos: '0 40 70.2 90.6 101.2 102 93 74.2 45.6 7.2',
    xvel: '1 1 1 1 1 1 1 1 1 1',
    yvel: '40 30.2 20.4 10.6 0.8 -9 -18.8 -28.6 -38.4 -48.2',
    gradient: ['-126', '129.6'],
    objective: '100.84',
  },
  {
    xpos: '0 2.26 4.52 6.78 9.04 11.3 13.56 15.82 18.08 20.34',
    ypos: '0 38.704 67.608 86.712 96.016 95.52 85.224 65.128 35.232 -4.464',
    xvel: '2.26 2.26 2.26 2.26 2.26 2.26 2.26 2.26 2.26 2.26',
    yvel: '38.704 28.904 19.104 9.304 -0.496 -10.296 -20.096 -29.896 -39.696 -49.496',
    gradient: ['78.12', '-80.352'],
    objective: '38.762896',
  },
  {
    xpos: '0 1.4788 2.9576 4.4364 5.9152 7.394 8.8728 10.3516 11.8304 13.3092',
    ypos: '0 39.50752 69.21504 89.12256 99.23008 99.5376 90.04512 70.75264 41.66016 2.76768',
    xvel: '1.4788 1.4788 1.4788 1.4788 1.4788 1.4788 1.4788 1.4788 1.4788 1.4788',
    yvel: '39.50752 29.70752 19.90752 10.10752 0.30752 -9.49248 -19.29248 -29.09248 -38.89248 -48.69248',
    gradient: ['-48.4344', '49.81824'],
    objective: '14.900457222',
  },
  {
    xpos: '0 1.963144 3.926288 5.889432 7.852576 9.81572 11.778864 13.742008 15.705152 17.668296',
    ypos: '0 39.0093376 68.2186752 87.6280128 97.2373504 97.046688 87.0560256 67.2653632 37.6747008 -1.7159616',
    xvel: '1.963144 1.963144 1.963144 1.963144 1.963144 1.963144 1.963144 1.963144 1.963144 1.963144',
    yvel: '39.0093376 29.2093376 19.4093376 9.6093376 -0.1906624 -9.9906624 -19.7906624 -29.5906624 -39.3906624 -49.1906624',
    gradient: ['30.029328', '-30.8873088'],
    objective: '5.7277357563',
  },
  {
    xpos: '0 1.66285072 3.32570144 4.98855216 6.65140288 8.3142536 9.97710432 11.63995504 13.30280576 14.96565648',
    ypos: '0 39.318210688 68.836421376 88.554632064 98.472842752 98.59105344 88.909264128 69.427474816 40.145685504 1.063896192',
    xvel: '1.66285072 1.66285072 1.66285072 1.66285072 1.66285072 1.66285072 1.66285072 1.66285072 1.66285072 1.66285072',
    yvel: '39.318210688 29.518210688 19.718210688 9.918210688 0.118210688 -9.681789312 -19.48178931 -29.28178931 -39.08178931 -48.88178931',
    gradient: ['-18.61818336', '19.150131456'],
    objective: '2.2017416247',
  },
  {
    xpos: '0 1.8490325536 3.6980651072 5.5470976608 7.3961302144 9.245162768 11.094195322 12.943227875 14.792260429 16.641292982',
    ypos: '0 39.126709373 68.453418747 87.98012812 97.706837494 97.633546867 87.760256241 68.086965614 38.613674988 -0.659615639',
    xvel: '1.8490325536 1.8490325536 1.8490325536 1.8490325536 1.8490325536 1.8490325536 1.8490325536 1.8490325536 1.8490325536 1.8490325536',
    yvel: '39.126709373 29.326709373 19.526709373 9.7267093734 -0.073290627 -9.873290627 -19.67329063 -29.47329063 -39.27329063 -49.07329063',
    gradient: ['11.543273683', '-11.8730815'],
    objective: '0.8463494805',
  },
];

/** The sensitivity rows are the same in every block: dx_i/du = [[i,0],[0,i],[1,0],[0,1]]. */
const STEPS = Array.from({ length: 10 }, (_, i) => i);
const SENSITIVITY_ROWS: Record<string, number[]> = {
  'dxpos/dc1': STEPS,
  'dypos/dc1': STEPS.map(() => 0),
  'dxvel/dc1': STEPS.map(() => 1),
  'dyvel/dc1': STEPS.map(() => 0),
  'dxpos/dc2': STEPS.map(() => 0),
  'dypos/dc2': STEPS,
  'dxvel/dc2': STEPS.map(() => 0),
  'dyvel/dc2': STEPS.map(() => 1),
};

/**
 * Asserts `actual` reproduces the printed `text`. The slides' spreadsheet shows at most 11 characters
 * (sign excluded): a shorter cell is the exact value, checked to 1e-9 relative; a cell of 11 or more
 * characters may be rounded, so it must agree to 1e-9 relative or to half a unit of its last digit
 * (at most 5e-9 absolute there).
 */
function expectPrinted(actual: number, text: string, where: string): void {
  const printed = Number(text);
  const relative = Math.max(1e-9 * Math.abs(printed), 1e-12);
  const decimals = text.includes('.') ? text.length - text.indexOf('.') - 1 : 0;
  const rounded = text.replace('-', '').length >= 11 ? 0.5 * 10 ** -decimals * (1 + 1e-9) : 0;
  expect(Math.abs(actual - printed), `${where}: computed ${actual}, printed ${text}`).toBeLessThanOrEqual(
    Math.max(relative, rounded),
  );
}

function lectureBlocks(iterations: number): TableBlock[] {
  const problem = new Problem(lectureScenario());
  const optimizer = new GradientDescent(problem, problem.initialControls(), { stepSize: 0.01 });
  const blocks: TableBlock[] = [];
  for (let k = 0; k <= iterations; k++) {
    blocks.push(tableBlock(problem, optimizer.u, k));
    optimizer.step();
  }
  return blocks;
}

describe("the lecture's table", () => {
  const blocks = lectureBlocks(LECTURE.length - 1);

  test.each(LECTURE.map((row, k) => [k, row] as const))('iteration %i, every printed cell', (k, printed) => {
    const block = blocks[k]!;
    expect(block.iteration).toBe(k);
    for (const name of ['xpos', 'ypos', 'xvel', 'yvel'] as const) {
      const row = block.rows.find((r) => r.label === name)!;
      const cells = printed[name].split(' ');
      expect(cells).toHaveLength(10);
      cells.forEach((cell, i) => expectPrinted(row.values[i]!, cell, `iteration ${k} ${name}[${i}]`));
    }
    expectPrinted(block.gradient[0]!, printed.gradient[0], `iteration ${k} dphi/dc1`);
    expectPrinted(block.gradient[1]!, printed.gradient[1], `iteration ${k} dphi/dc2`);
    expectPrinted(block.objective, printed.objective, `iteration ${k} objective`);
    for (const [label, values] of Object.entries(SENSITIVITY_ROWS)) {
      expect(block.rows.find((r) => r.label === label)!.values, `iteration ${k} ${label}`).toEqual(values);
    }
  });

  test('rows come in the lecture order', () => {
    expect(blocks[0]!.rows.map((r) => r.label)).toEqual([
      'xpos',
      'ypos',
      'xvel',
      'yvel',
      ...Object.keys(SENSITIVITY_ROWS),
    ]);
  });

  test('iteration 1 exactly as the notes give it', () => {
    const b = blocks[1]!;
    expect(b.objective).toBeCloseTo(38.762896, 9);
    expect(b.rows[0]!.values[9]).toBeCloseTo(20.34, 10);
    expect(b.rows[1]!.values[9]).toBeCloseTo(-4.464, 10);
    expect(b.gradient[0]).toBeCloseTo(78.12, 9);
    expect(b.gradient[1]).toBeCloseTo(-80.352, 9);
  });

  test('a wrong setting breaks the table (the test can fail)', () => {
    const problem = new Problem({ ...lectureScenario(), params: { gravity: 9.81, drag: 0, wind: [0, 0] } });
    const b = tableBlock(problem, problem.initialControls(), 0);
    expect(Math.abs(b.objective - 100.84)).toBeGreaterThan(1e-3);
  });
});
