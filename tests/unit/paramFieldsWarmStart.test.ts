/**
 * A changed system parameter (a generated field such as the wind) restarts the run cold: changedFields
 * names it, and it is no warm-start field. (Before, it was missed, so the app warm-started from the
 * converged controls and stopped at iteration 0: tests/e2e/methods.spec.ts, the bad-drag test.)
 */
import { expect, test } from 'vitest';
import { lectureScenario } from '../../src/core/index.ts';
import { FIELDS, changedFields } from '../../src/ui/fields.ts';

test('a wind, drag or gravity change is a change, and none of them warm-starts', () => {
  const a = lectureScenario();
  for (const edit of [
    (s: ReturnType<typeof lectureScenario>) => void ((s.params.wind as [number, number])[0] = 3),
    (s: ReturnType<typeof lectureScenario>) => void (s.params.drag = 0.01),
    (s: ReturnType<typeof lectureScenario>) => void (s.params.gravity = 9.81),
  ]) {
    const b = lectureScenario();
    edit(b);
    const changed = changedFields(a, b, 0);
    expect(changed).toHaveLength(1);
    expect(FIELDS.find((f) => f.id === changed[0])?.warmStart ?? false).toBe(false);
  }
  expect(changedFields(a, lectureScenario(), 0)).toEqual([]);
});
