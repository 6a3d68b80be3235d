/**
 * The discontinuity lab's sentence: what its chart shows, in plain words, from the
 * worker's slice and the core's summary of it (src/core/slice.ts summarizeSlice). Pure, so it is unit
 * tested; the view (views/discontinuityLab.ts) puts it under the chart.
 */
import type { SliceFrame } from '../worker/protocol.ts';
import { formatNumber } from './format.ts';
import { formatCount } from './numberLocale.ts';
import { tr } from './words.ts';

/** "a bounce appears" / "disappears" / "two bounces appear" for a count change seen with s growing. */
function bounceWords(from: number, to: number): string {
  const d = to - from;
  const n = Math.abs(d);
  const what = n === 1 ? 'a bounce' : `${n} bounces`;
  return d > 0
    ? `${what} ${n === 1 ? 'appears' : 'appear'}`
    : `${what} ${n === 1 ? 'disappears' : 'disappear'}`;
}

const s3 = (v: number): string => formatNumber(v, 3);

/** The sentences under the lab's chart. */
export function labSentence(f: SliceFrame): string {
  const parts: string[] = [];
  const { summary } = f;
  const m = f.s.length;
  const truncated = summary.counts['fd-truncation'] ?? 0;
  const away =
    summary.counts.agree +
    truncated +
    summary.counts['analytic-vs-fd'] +
    summary.counts['adjoint-vs-forward'];
  if (f.note) parts.push(`${f.note[0]!.toUpperCase()}${f.note.slice(1)}.`);
  // The changes first: they are what the lab is for.
  const shown = summary.changes.slice(0, 3);
  for (const ch of shown) {
    // With the count the same the contacts moved: an impact crossed a step boundary (or changed surface).
    const where =
      ch.countLeft === ch.countRight
        ? `at s = ${s3(ch.s)} where a bounce moves from one step to the next (${ch.countLeft} ${ch.countLeft === 1 ? 'contact' : 'contacts'} on both sides)`
        : `at s = ${s3(ch.s)} where ${bounceWords(ch.countLeft, ch.countRight)} (${ch.countLeft} → ${ch.countRight} contacts)`;
    if (ch.kind === 'jump')
      parts.push(`φ ${ch.jump > 0 ? 'jumps up' : 'drops'} by ${s3(Math.abs(ch.jump))} ${where}.`);
    else if (ch.kind === 'kink') {
      const c = f.changes[summary.changes.indexOf(ch)]!;
      parts.push(`φ has a kink ${where}: its slope changes from ${s3(c.slopeLeft)} to ${s3(c.slopeRight)}.`);
    } else
      parts.push(
        ch.countLeft === ch.countRight
          ? `The contacts change ${where}, but φ does not notice.`
          : `The contact count changes ${where}, but φ does not notice (a grazing contact).`,
      );
  }
  const more = summary.changes.length - shown.length;
  if (more > 0)
    parts.push(`And ${more} more contact ${more === 1 ? 'change' : 'changes'} (marked on the chart).`);
  if (f.changesTruncated)
    parts.push('There are more changes than the lab locates (16); zoom in to see them.');
  if (summary.counts['adjoint-vs-forward'] > 0)
    parts.push(
      `The adjoint and the forward slope disagree at ${summary.counts['adjoint-vs-forward']} of ${m} samples: two derivatives of the same simulation must agree, so one of them is wrong.`,
    );
  const offFd = summary.counts['analytic-vs-fd'];
  if (offFd > 0) {
    if (f.naiveContacts)
      parts.push(
        `The adjoint disagrees with finite differences away from jumps (at ${offFd} of ${m} samples, by up to ${s3(summary.worstAdjointFd * 100)} %): the naive contact gradient is the derivative of a different simulation. Here finite differences are of the bouncing motion itself (time of impact, the dash-dotted φ); switch the contact handling to time of impact and the three slopes agree.`,
      );
    else
      parts.push(
        `Adjoint and forward agree with each other but not with finite differences at ${offFd} of ${m} samples (by up to ${s3(summary.worstAdjointFd * 100)} %), away from any contact change: a real disagreement.`,
      );
  }
  if (summary.counts.stencil > 0)
    parts.push(
      `At ${summary.counts.stencil} ${summary.counts.stencil === 1 ? 'sample' : 'samples'} (×) the finite-difference stencil straddles a contact change: there finite differences measure the jump, not a slope.`,
    );
  if (truncated > 0)
    parts.push(
      `At ${truncated} ${truncated === 1 ? 'sample' : 'samples'} finite differences differ from the adjoint by no more than their own truncation error (with steps h and 2h they differ from each other by as much): near a stationary point the slope is tiny and finite differences' h² error is not; the adjoint is right there.`,
    );
  if (summary.counts.agree + truncated === away && away > 0) {
    const worst = Math.max(summary.worstAdjointFd, summary.worstAdjointForward);
    const where =
      summary.changes.length > 0 || summary.counts.stencil > 0 ? 'Away from the marks, the' : 'The';
    parts.push(
      `${where} three slopes agree on this stretch (largest relative difference ${formatNumber(worst, 2)}): the gradient is right here.`,
    );
  }
  if (!f.hasContacts) parts.push('This system has no contacts, so φ has no jumps or kinks to show.');
  // Sentence by sentence in the page's language: a catalogue entry is one sentence, not the paragraph.
  return parts.map((p) => tr(p)).join(' ');
}

/** What the slice is along, for the chart's axis and the caption. */
export function labAxisTitle(f: SliceFrame): string {
  if (f.directionUsed === 'gradient') return 's along ∇φ/|∇φ|';
  return `s = change of ${f.controlName}`;
}

/** One line about the slice itself. */
export function labCaption(f: SliceFrame, stepSize: number, fixedStep = true): string {
  const step = fixedStep
    ? `; a gradient step of α = ${formatNumber(stepSize, 3)} lands at s = ${s3(-stepSize * f.gradientNorm)}`
    : '';
  const along =
    f.directionUsed === 'gradient'
      ? `along the gradient through iteration ${f.iteration} (s > 0 goes uphill${step})`
      : `along ${f.controlName} alone through iteration ${f.iteration}${f.directionUsed === 'axis' ? ' (the gradient is zero here)' : ''}`;
  const located = f.hasContacts ? `; contact changes located to ±${formatNumber(f.tolerance, 2)} in s` : '';
  return `φ on the line ${along}, ${f.s.length} samples over s ∈ [${s3(-f.halfWidth)}, ${s3(f.halfWidth)}]${located}; ${formatCount(f.modelSteps)} model steps.`;
}
