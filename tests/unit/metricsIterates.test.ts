/**
 * bench:ui's "new iterates drawn per second" (src/ui/metrics.ts): a drawn frame counts as a new
 * iterate only when its run or iteration differs from the last drawn frame's, so frames that redraw
 * the same arc (a resent frame, a table window change) do not count, while a drag's runs all do.
 */
import { describe, expect, test } from 'vitest';
import { Metrics } from '../../src/ui/metrics.ts';

describe('Metrics.newIteratesDrawn', () => {
  test('counts changes of (run, iteration), not drawn frames', () => {
    const m = new Metrics();
    const draw = (runId: number, iteration: number): void =>
      m.drawn(0, 1, 0, runId, null, null, 0, undefined, iteration);
    draw(1, 0);
    draw(1, 0); // the same iterate again
    draw(1, 3);
    draw(2, 3); // a drag's next run, same iteration count
    draw(2, 3);
    expect(m.framesDrawn).toBe(5);
    expect(m.newIteratesDrawn).toBe(3);
    m.reset();
    expect(m.newIteratesDrawn).toBe(0);
    draw(2, 3); // after a reset the first drawn frame counts
    expect(m.newIteratesDrawn).toBe(1);
  });
});
