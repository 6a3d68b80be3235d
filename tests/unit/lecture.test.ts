// Placeholder replaced by the lecture-table tests.
import { expect, test } from 'vitest';
import { Problem, lectureScenario } from '../../src/core/index.ts';

test('lecture iteration 0 objective', () => {
  const p = new Problem(lectureScenario());
  expect(p.value(p.initialControls())).toBeCloseTo(100.84, 10);
});
