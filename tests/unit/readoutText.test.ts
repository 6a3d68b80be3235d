// The readout's sentences (src/ui/views/readout.ts): the gradient check keeps a match and a
// mismatch apart, and a stall says what it is.
import { describe, expect, test } from 'vitest';
import { checkCaseText } from '../../src/core/checkVerdict.ts';
import { splitCheckText, stallText } from '../../src/ui/views/readout.ts';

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
