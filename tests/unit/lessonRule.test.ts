// One rule for "this scenario has the lesson's worked numbers" (src/core/lesson.ts): the UI's lesson
// panel asks `systemHasLesson` of the scenario's system, the worker `hasLesson` of its problem. For
// every registered system the two agree on its presets, exactly the point mass has them, and
// `lessonNumbers` works where the rule says yes and refuses where it says no.
import { describe, expect, it } from 'vitest';
import {
  PRESETS,
  Problem,
  SYSTEMS,
  hasLesson,
  lessonNumbers,
  systemHasLesson,
} from '../../src/core/index.ts';

describe('systemHasLesson', () => {
  it('is hasLesson of every preset’s problem, true for the point mass only', () => {
    const seen = new Map<string, boolean>();
    for (const preset of PRESETS) {
      const s = preset.scenario();
      const p = new Problem(s);
      expect(hasLesson(p), preset.id).toBe(systemHasLesson(s.system));
      seen.set(s.system, systemHasLesson(s.system));
      const numbers = (): unknown =>
        lessonNumbers(p, p.initialControls(), {
          iteration: 0,
          focusStep: null,
          gradient: new Float64Array(p.nu),
          method: s.optimizer.method,
          stepSize: s.optimizer.stepSize,
          previousControls: null,
          stabilityLimit: null,
        });
      if (hasLesson(p)) expect(numbers, preset.id).not.toThrow();
      else expect(numbers, preset.id).toThrow();
    }
    // Every registered system has a preset here, and only the lecture's has the numbers.
    expect([...seen.keys()].sort()).toEqual(SYSTEMS.map((x) => x.id).sort());
    expect(Object.fromEntries(seen)).toEqual({
      'point-mass': true,
      bounce: false,
      rope: false,
      smoke: false,
    });
  });
});
