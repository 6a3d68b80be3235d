// The readout's sentences (src/ui/views/readout.ts): the gradient check keeps a match and a
// mismatch apart, and a stall says what it is.
import { describe, expect, test } from 'vitest';
import { checkCaseText } from '../../src/core/checkVerdict.ts';
import { limitText, splitCheckText, stallText } from '../../src/ui/views/readout.ts';

describe('the gradient check says a match and a mismatch in sentences of their own', () => {
  test('naive contacts: forward agrees, finite differences differ, the reason after the differing one', () => {
    const text = splitCheckText(
      [
        { method: 'forward', maxRelativeDifference: 3e-16, directional: false },
        { method: 'fd', maxRelativeDifference: 0.43, directional: false },
      ],
      checkCaseText('naive-contacts'),
    );
    expect(text).toBe(
      'check: forward sensitivities agrees (difference 3e-16). But finite differences differs (4.3e-1): ' +
        'the naive contact mode: its gradient is the derivative of a different simulation (one that reflects at the end of the step), ' +
        'not of the bouncing motion finite differences measure. With time of impact the three agree.',
    );
    // One sentence holds no "agree" and "differ" together.
    for (const sentence of text.split('. '))
      expect(/\bagrees?\b/.test(sentence) && /\bdiffers?\b/.test(sentence)).toBe(false);
  });
});

describe('a stall is said as one', () => {
  test('the banner names the method, phi and the linearized model, and claims no compromise', () => {
    const t = stallText('L-BFGS', 0.0754568712, 5.8e-31);
    expect(t).toMatch(
      /^Stalled, not converged: L-BFGS found no step that lowers φ = 0\.0754569, yet the linearized model reaches φ = 5\.8e-31 from here\./,
    );
    expect(t).not.toMatch(/cannot all be met/);
  });
});

describe('the iteration limit says why the run did not get there', () => {
  const history = { iterations: [0, 100, 200, 900, 1000], objective: [5.9, 2.1, 2.0, 1.843, 1.832] };

  test('the last tenth of the run as evidence, the keyed bodies, the remedy', () => {
    const t = limitText(history, 1000, 1.832413186479237, ['tip', 'particle 8']);
    expect(t).toBe(
      'Stopped at the limit of 1000 iterations, not converged (φ = 1.83241). It is still falling slowly: ' +
        'φ went from 1.843 to 1.832 over the last 100 iterations (0.57 %). The keyframes are on 2 different ' +
        'bodies (tip, particle 8), which reach their targets only together: where those targets pull against ' +
        'each other each step gains little, and the best may be a compromise the method approaches slowly. ' +
        'Raise the iteration limit in Settings to go on, or move a keyframe.',
    );
  });

  test('one keyed body: no claim about bodies pulling; no history: no evidence claimed', () => {
    const t = limitText({ iterations: [], objective: [] }, 50, 0.5, ['tip', 'tip']);
    expect(t).not.toMatch(/different bodies/);
    expect(t).not.toMatch(/still falling/);
    expect(t).toMatch(/^Stopped at the limit of 50 iterations, not converged/);
  });
});

describe('the iteration limit on a projector', () => {
  const history = { iterations: [0, 100, 200, 900, 1000], objective: [5.9, 2.1, 2.0, 1.843, 1.832] };
  const wall = (iteration: number, names: string[], h = history): string =>
    limitText(h, iteration, 1.832413186479237, names, true);

  test('the reason in two lines: the bodies that pull against each other, else the evidence and the remedy', () => {
    expect(wall(1000, ['tip', 'particle 8'])).toBe(
      'Not converged in 1000 iterations: tip and particle 8 pull against each other.',
    );
    expect(wall(1000, ['tip', 'particle 8', 'particle 12'])).toBe(
      'Not converged in 1000 iterations: keyframes on 3 bodies pull against each other.',
    );
    // Names too long for two lines: counted instead.
    expect(wall(10_000, ['particle 12', 'particle 15'])).toBe(
      'Not converged in 10000 iterations: keyframes on 2 bodies pull against each other.',
    );
    expect(wall(2, ['tip'], { iterations: [0, 1], objective: [2, 1] })).toBe(
      'Not converged in 2 iterations, φ still falling: raise the limit in Settings.',
    );
    expect(wall(50, ['tip', 'tip'], { iterations: [], objective: [] })).toBe(
      'Not converged in 50 iterations: raise the limit in Settings, or move a keyframe.',
    );
  });

  test('at most 85 characters, two lines of the 540 px banner at 1024×768 (5 lines before)', () => {
    // Long cases: 10,000 iterations (ten times the presets' limit), two-digit particle names. The
    // browser test (ropekeys.spec.ts) measures the lines on screen.
    for (const names of [['particle 12', 'particle 15'], ['tip', 'particle 8', 'particle 12'], ['tip'], []])
      for (const h of [history, { iterations: [], objective: [] }])
        expect(wall(10_000, names, h).length).toBeLessThanOrEqual(85);
  });
});
