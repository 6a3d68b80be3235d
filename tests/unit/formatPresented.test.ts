// The presentation table's numbers (src/ui/format.ts formatPresented): the lecture slides' exact
// decimals in full, other numbers at 4 significant digits, a small remainder with an exponent.
import { describe, expect, test } from 'vitest';
import { formatPresented } from '../../src/ui/format.ts';

const cell = (v: number): string => formatPresented(v, 4, 6);

describe('formatPresented', () => {
  test('the slides’ iteration 1 in full: 38.704, 67.608, 96.016, −10.296, 78.12, −80.352', () => {
    // The lecture's numbers as the simulation computes them (float noise beyond 1e-9 relative).
    expect(
      [38.704000000000001, 67.608, 96.01599999999999, -10.296000000000003, 78.12, -80.352].map(cell),
    ).toEqual(['38.704', '67.608', '96.016', '-10.296', '78.12', '-80.352']);
    expect(cell(0)).toBe('0');
    expect(cell(40)).toBe('40');
  });

  test('a number without a short exact decimal at 4 digits; a small one with an exponent', () => {
    expect(cell(20.341712)).toBe('20.34');
    expect(cell(1.7777828)).toBe('1.778');
    expect(cell(-0.0000464612)).toBe('-4.65e-5');
    expect(cell(-0.000005163)).toBe('-5.16e-6');
    expect(cell(0.0008131352)).toBe('8.13e-4');
    // An exact short decimal that is long to write stays at 4 digits: 0.000125 would be 8 characters.
    expect(cell(0.000125)).toBe('1.25e-4');
  });
});
