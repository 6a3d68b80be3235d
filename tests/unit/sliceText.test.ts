// The lab's sentence (src/ui/labText.ts) from a slice the worker would send: the lecture's agreeing
// stretch, a jump and a kink where bounces appear and disappear, FD stencils across a change, and the
// naive contact mode's disagreement away from jumps.
import { describe, expect, test } from 'vitest';
import { Problem, SliceComputation, lectureScenario, summarizeSlice } from '../../src/core/index.ts';
import type { SliceFrame } from '../../src/worker/protocol.ts';
import { labCaption, labSentence } from '../../src/ui/labText.ts';

function frameOf(c: SliceComputation, extra: Partial<SliceFrame> = {}): SliceFrame {
  return {
    type: 'sliceResult',
    runId: 1,
    requestId: 1,
    iteration: 0,
    direction: { kind: 'gradient' },
    directionUsed: c.directionUsed,
    controlIndex: c.controlIndex,
    controlName: c.controlIndex === 1 ? 'v0y' : '',
    note: '',
    phi0: c.phi0,
    gradientNorm: c.gradientNorm,
    slope0: c.slope0,
    sBottom: c.sBottom,
    halfWidth: c.halfWidth,
    tolerance: c.tolerance,
    s: c.s,
    phi: c.phi,
    adjointSlope: c.adjointSlope,
    forwardSlope: c.forwardSlope,
    fdSlope: c.fdSlope,
    fdStep: c.fdStep,
    contacts: c.contacts,
    stencilCrossesChange: c.stencilCrossesChange,
    changes: c.changes,
    changesTruncated: false,
    hasContacts: false,
    naiveContacts: false,
    referencePhi: null,
    summary: summarizeSlice(c),
    modelSteps: c.modelSteps,
    computeMs: 1,
    ...extra,
  };
}

describe('labSentence', () => {
  const p = new Problem(lectureScenario());
  const c = new SliceComputation(p, null, Float64Array.of(1, 40), { kind: 'gradient' }).run();

  test('the lecture: the three slopes agree, no contacts; the caption gives the gradient step', () => {
    const f = frameOf(c);
    const text = labSentence(f);
    expect(text).toMatch(
      /^The three slopes agree on this stretch \(largest relative difference [0-9.e-]+\): the gradient is right here\./,
    );
    expect(text).toContain('This system has no contacts');
    // A step of 0.01 along -g lands at s = -0.01 * 180.75 = -1.81.
    expect(labCaption(f, 0.01)).toContain('lands at s = -1.81');
    expect(labCaption(f, 0.01)).toContain('41 samples over s ∈ [-4.1, 4.1]');
  });

  test('a kink where a bounce moves to the next step (the count stays 1), in words', () => {
    const moved = { sLeft: 0, sRight: 0, countLeft: 1, countRight: 1, phiLeft: 1, phiRight: 1 };
    const f = frameOf(c, {
      hasContacts: true,
      summary: {
        ...summarizeSlice(c),
        changes: [{ s: 0, countLeft: 1, countRight: 1, kind: 'kink', jump: 0 }],
      },
      changes: [{ ...moved, slopeLeft: -0.0084, slopeRight: -0.404 }],
    });
    expect(labSentence(f)).toContain(
      'φ has a kink at s = 0 where a bounce moves from one step to the next (1 contact on both sides): its slope changes from -0.0084 to -0.404.',
    );
  });

  test('jumps, kinks, FD across a change and the naive mode, in words', () => {
    const f = frameOf(c, {
      hasContacts: true,
      summary: {
        ...summarizeSlice(c),
        agreement: [],
        counts: { agree: 30, stencil: 2, 'fd-truncation': 0, 'analytic-vs-fd': 9, 'adjoint-vs-forward': 0 },
        worstAdjointFd: 0.25,
        changes: [
          { s: 1.5, countLeft: 1, countRight: 2, kind: 'jump', jump: 3.25 },
          { s: -2, countLeft: 2, countRight: 1, kind: 'kink', jump: 0 },
        ],
      },
      changes: [
        {
          sLeft: 1.5,
          sRight: 1.5,
          countLeft: 1,
          countRight: 2,
          phiLeft: 1,
          phiRight: 4.25,
          slopeLeft: 1,
          slopeRight: 1,
        },
        {
          sLeft: -2,
          sRight: -2,
          countLeft: 2,
          countRight: 1,
          phiLeft: 1,
          phiRight: 1,
          slopeLeft: 4,
          slopeRight: -3,
        },
      ],
      naiveContacts: true,
    });
    const text = labSentence(f);
    expect(text).toContain('φ jumps up by 3.25 at s = 1.5 where a bounce appears (1 → 2 contacts).');
    expect(labCaption(f, 0.01, false)).not.toContain('gradient step');
    expect(text).toContain(
      'φ has a kink at s = -2 where a bounce disappears (2 → 1 contacts): its slope changes from 4 to -3.',
    );
    expect(text).toContain(
      'The adjoint disagrees with finite differences away from jumps (at 9 of 41 samples, by up to 25 %): the naive contact gradient is the derivative of a different simulation.',
    );
    expect(text).toContain('At 2 samples (×) the finite-difference stencil straddles a contact change');
    expect(text).not.toContain('three slopes agree on this stretch');
  });
});
