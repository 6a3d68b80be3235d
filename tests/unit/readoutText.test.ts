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
  test('the same evidence and remedy in few words', () => {
    const history = { iterations: [0, 100, 200, 900, 1000], objective: [5.9, 2.1, 2.0, 1.843, 1.832] };
    expect(limitText(history, 1000, 1.832413186479237, ['tip', 'particle 8'], true)).toBe(
      'Not converged: stopped at the limit of 1000 iterations, φ still falling (0.57 % over the last 100 iterations). ' +
        'The keyframes on tip and particle 8 pull against each other. Raise the limit in Settings.',
    );
    expect(limitText({ iterations: [0, 1], objective: [2, 1] }, 2, 0.5, ['tip'], true)).toBe(
      'Not converged: stopped at the limit of 2 iterations, φ still falling (50 % over the last iteration). Raise the limit in Settings.',
    );
  });
});
