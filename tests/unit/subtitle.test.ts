// The header's subtitle (src/ui/subtitle.ts) says what each system and preset optimizes: the exact
// sentence for the lecture, the god forces, the compromise, the three bounces and the three ropes, and
// that it follows an edit of the controls, the keyed particle and the optimizer.
import { describe, expect, it } from 'vitest';
import { presetById } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import { subtitleOf } from '../../src/ui/subtitle.ts';

const preset = (id: string): Scenario => {
  const p = presetById(id);
  if (!p) throw new Error(`no preset ${id}`);
  return p.scenario();
};

describe('subtitleOf', () => {
  it('says each preset’s goal in one sentence, then what to drag', () => {
    const expected: Record<string, string> = {
      lecture: 'Gradient descent chooses the throw so the ball is at the target at step 9. Drag the target.',
      drag: 'Gradient descent chooses the throw so the ball is at the target at step 20. Drag the target.',
      'god-forces':
        'Gauss–Newton chooses the throw and a push at every step so the ball passes through the 3 targets at steps 20, 40 and 60, keeping the pushes small. Drag a target.',
      compromise:
        'Gradient descent chooses the throw so the ball gets as near as it can to the 2 targets at step 9. Drag a target.',
      'bank-shot':
        'Gauss–Newton chooses the throw so the ball, with the floor to bounce off and the ledge in its way, is at the target at step 40. Drag the target.',
      'two-bounces':
        'Gauss–Newton chooses the throw so the ball, with the floor to bounce off, is at the target at step 60. Drag the target.',
      'egg-cup':
        'Gauss–Newton chooses the throw and a push at every step so the ball, with the floor and the right wall to bounce off and a cup between the ledge and the right wall, is at the target at step 22 with the velocity it asks for, keeping the pushes small. Drag the target.',
      'rope-whip':
        'L-BFGS moves the held end of the rope so its tip is at the target at step 120. Nothing limits the hand’s speed (effort weight 0), so it may move faster than a real hand could. Drag the target.',
      'rope-lasso':
        'Gauss–Newton moves the held end of the rope so its tip comes to rest on the target at step 200. Nothing limits the hand’s speed (effort weight 0), so it may move faster than a real hand could. Drag the target.',
      'rope-hang':
        'L-BFGS pushes every particle of the rope at every step so particle 8 is at the target at steps 50, 100, 150 and 200, keeping the pushes small. Drag a target.',
    };
    for (const [id, text] of Object.entries(expected)) expect(subtitleOf(preset(id)), id).toBe(text);
  });

  it('follows the controls, the optimizer and the keyed particle', () => {
    const lecture = preset('lecture');
    expect(subtitleOf({ ...lecture, controls: 'forces', effort: 0 })).toBe(
      'Gradient descent chooses a push at every step so the ball is at the target at step 9. Drag the target.',
    );
    expect(subtitleOf({ ...lecture, optimizer: { ...lecture.optimizer, method: 'lbfgs' } })).toMatch(
      /^L-BFGS chooses the throw/,
    );
    const whip = preset('rope-whip');
    // A keyframe on the 5th particle (body 4), then a second one on the tip: "each keyed particle".
    const k = whip.keyframes[0]!;
    expect(subtitleOf({ ...whip, keyframes: [{ ...k, body: 4 }] })).toBe(
      'L-BFGS moves the held end of the rope so particle 5 is at the target at step 120. Nothing limits the hand’s speed (effort weight 0), so it may move faster than a real hand could. Drag the target.',
    );
    expect(subtitleOf({ ...whip, keyframes: [{ ...k, step: 60, body: 4 }, k] })).toBe(
      'L-BFGS moves the held end of the rope so each keyed particle reaches its target at steps 60 and 120. Nothing limits the hand’s speed (effort weight 0), so it may move faster than a real hand could. Drag a target.',
    );
    // Without `body` a keyframe addresses the model's default body, the tip.
    const { body: _omitted, ...noBody } = k;
    expect(subtitleOf({ ...whip, keyframes: [noBody] })).toContain('so its tip is at the target');
    expect(subtitleOf({ ...whip, effort: 0.01 })).toBe(
      'L-BFGS moves the held end of the rope so its tip is at the target at step 120, keeping the hand near where it started. Drag the target.',
    );
    expect(subtitleOf({ ...whip, controls: 'initial-velocity' })).toBe(
      'L-BFGS chooses how the rope is flung (every particle’s starting velocity) so its tip is at the target at step 120. Drag the target.',
    );
  });

  it('lists many steps as a range', () => {
    const lecture = preset('lecture');
    const keyframes = [5, 10, 20, 30, 60].map((step) => ({
      step,
      position: [step, 0] as [number, number],
      velocity: null,
      weight: 1,
    }));
    expect(subtitleOf({ ...lecture, keyframes })).toBe(
      'Gradient descent chooses the throw so the ball passes through the 5 targets between steps 5 and 60. Drag a target.',
    );
  });
});
