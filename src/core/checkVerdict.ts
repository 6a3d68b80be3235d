/**
 * What a gradient cross-check's mismatch means ("the readout's gradient check says which
 * of these is happening instead of a bare mismatch"). Pure: the worker gathers the evidence, the
 * readout prints the case in words.
 *
 * The cases, tried in this order:
 *  - 'agree'               every difference is within the tolerance (1e-4 relative, as the readout).
 *  - 'disagreement'        forward and adjoint differ beyond round-off: two derivatives of the same
 *                          simulation must agree to round-off whatever the physics, so this is a bug.
 *  - 'contact-in-stencil'  only finite differences differ, and the contact count at one of FD's
 *                          evaluations u ± h e differs from that at u: a bounce appears or disappears
 *                          inside the stencil, so FD measures (phi's jump) / 2h, not a slope.
 *  - 'round-off'           the absolute difference is below what FD can resolve, 100 eps max(1, |phi|) / h
 *                          (its round-off is about eps |phi| / h): near a stationary point |g| is tiny and
 *                          the relative difference divides round-off by it.
 *  - 'fd-truncation'       central FD's own truncation error explains the difference: along the check's
 *                          direction, D(h) = f' + f‴ h²/6 + O(h⁴) and D(2h) - D(h) = f‴ h²/2, so
 *                          |g.d - D(h)| <= |D(2h) - D(h)| (three times the estimated error of D(h)) plus
 *                          round-off means the analytic slope is as right as FD can tell. At a converged
 *                          iterate |g| ~ 1e-10 while FD's h² error is ~1e-7 (the rope whip).
 *  - 'naive-contacts'      the model handles contacts naively (reflects at the end of a step): its
 *                          gradient is the exact derivative of what it computes (so it agrees with FD
 *                          of its own phi away from jumps) but not of the physical motion: it differs
 *                          from FD of the time-of-impact simulation (`motionDifference`), or from FD
 *                          itself where nothing else explains it.
 *  - 'disagreement'        anything else: the methods should agree and do not.
 */
import { DEFAULT_FD_STEP } from './finiteDifference.ts';
import type { ContactCounter, SliceProblem } from './slice.ts';
import type { System } from './system.ts';

/** The readout's tolerance: a relative difference above it is a mismatch. */
export const CHECK_TOLERANCE = 1e-4;

export type CheckCase =
  'agree' | 'round-off' | 'contact-in-stencil' | 'fd-truncation' | 'naive-contacts' | 'disagreement';

export interface CheckEvidence {
  /** Forward vs adjoint, relative (as GradientCheck.maxRelativeDifference), or null when not compared. */
  analyticDifference: number | null;
  /** The analytic gradient vs central FD, relative, or null when not compared. */
  fdDifference: number | null;
  /** What the FD difference was divided by: max(|g|_inf, floor) (or max(|g|, floor) |d| along a direction). */
  scale: number;
  /** What the analytic difference was divided by (default: scale). */
  analyticScale?: number;
  /** phi at the iterate. */
  objective: number;
  /** FD's step h (the largest of its per-control steps). */
  fdStep: number;
  /** Whether the contact count at one of FD's evaluations differs from that at u. */
  contactChangeInStencil: boolean;
  /** Whether the model handles contacts naively (reflect at the end of the step). */
  naiveContacts: boolean;
  /**
   * For a naive-contact model: |g.d - dphi_motion[d]| / (max(|g|, floor) |d|), the gradient against
   * central FD of the physical (time-of-impact) motion along one direction d; null when not compared.
   */
  motionDifference?: number | null;
  /**
   * Central FD's truncation along one direction d (centralDifferencesAlong): the absolute difference
   * |g.d - D(h)| and the estimate |D(2h) - D(h)|, or null when not measured.
   */
  fdTruncation?: { difference: number; estimate: number } | null;
  tolerance?: number;
}

/**
 * Central differences of phi along d with steps h and 2h, D(h) = (phi(u + h d) - phi(u - h d)) / 2h:
 * four simulations; `scratch` has length nu. Leaves the last trial's trajectory in the problem.
 */
export function centralDifferencesAlong(
  p: Pick<SliceProblem, 'value'>,
  u: Float64Array,
  d: Float64Array,
  h: number,
  scratch: Float64Array,
): { h1: number; h2: number } {
  const at = (s: number): number => {
    for (let j = 0; j < u.length; j++) scratch[j] = u[j]! + s * d[j]!;
    return p.value(scratch);
  };
  const h1 = (at(h) - at(-h)) / (2 * h);
  const h2 = (at(2 * h) - at(-2 * h)) / (4 * h);
  return { h1, h2 };
}

/** Whether FD's truncation (or its round-off) accounts for |g.d - D(h)| (see 'fd-truncation'). */
export function truncationExplains(
  difference: number,
  estimate: number,
  objective: number,
  fdStep: number,
): boolean {
  return difference <= estimate + 2 * fdRoundOff(objective, fdStep);
}

/** FD's resolution in absolute terms: 100 eps max(1, |phi|) / h. */
export function fdRoundOff(objective: number, fdStep: number): number {
  return (100 * Number.EPSILON * Math.max(1, Math.abs(objective))) / Math.max(fdStep, 1e-300);
}

export function classifyGradientCheck(e: CheckEvidence): CheckCase {
  const tol = e.tolerance ?? CHECK_TOLERANCE;
  const roundOff = fdRoundOff(e.objective, e.fdStep);
  const analytic = e.analyticDifference ?? 0;
  const fd = e.fdDifference ?? 0;
  // A NaN difference is a mismatch too (!(x <= tol)).
  const analyticBad = !(analytic <= tol);
  const fdBad = !(fd <= tol);
  if (analyticBad && !(analytic * (e.analyticScale ?? e.scale) <= roundOff)) return 'disagreement';
  if (fdBad) {
    if (e.contactChangeInStencil) return 'contact-in-stencil';
    if (fd * e.scale <= roundOff) return 'round-off';
    if (e.naiveContacts) return 'naive-contacts';
    const t = e.fdTruncation;
    if (t && !analyticBad && truncationExplains(t.difference, t.estimate, e.objective, e.fdStep))
      return 'fd-truncation';
    return 'disagreement';
  }
  // The naive model's gradient agrees with FD of its own phi (it is that phi's derivative), but not
  // with the motion it stands for.
  if (e.naiveContacts && !((e.motionDifference ?? 0) <= tol)) return 'naive-contacts';
  return analyticBad ? 'round-off' : 'agree';
}

/** The case in plain words, for the readout (after "check: …"). */
export function checkCaseText(c: CheckCase): string {
  switch (c) {
    case 'agree':
      return 'the methods agree';
    case 'round-off':
      return 'round-off near a stationary point: the gradient is so small that the difference is finite differences’ own rounding, not an error';
    case 'contact-in-stencil':
      return 'a contact change inside the finite-difference stencil: a bounce appears or disappears between u − h and u + h, so finite differences measure a jump, not a slope';
    case 'fd-truncation':
      return 'finite differences’ own truncation error (∝ h²): with steps h and 2h they differ by more than they differ from this gradient, so the gradient is as right as finite differences can tell';
    case 'naive-contacts':
      return 'the naive contact mode: its gradient is the derivative of a different simulation (one that reflects at the end of the step), not of the bouncing motion finite differences measure. With time of impact the three agree';
    case 'disagreement':
      return 'a real disagreement: these methods should agree here, so one of the derivatives is wrong';
  }
}

/**
 * Whether the model handles contacts naively: a choice parameter of the system whose value is its
 * `contactHandling.naive` (ChoiceParam). `params` is the scenario's parameter values, if any.
 */
export function usesNaiveContacts(system: Pick<System, 'params'> | undefined, params: unknown): boolean {
  if (system === undefined || typeof params !== 'object' || params === null) return false;
  const values = params as Record<string, unknown>;
  return system.params.some(
    (spec) =>
      spec.kind === 'choice' &&
      spec.contactHandling !== undefined &&
      values[spec.name] === spec.contactHandling.naive,
  );
}

/**
 * Whether the contact count at one of central FD's evaluations differs from that at u: along every
 * control axis as finiteDifferenceGradient steps (h_j = relStep max(1, |u_j|); 2 nu simulations), or
 * along one direction d as the directional check steps (h = relStep max(1, |u|_inf); 2 simulations).
 * `scratch` has length nu. Leaves u's trajectory in the problem.
 */
export function fdStencilChangesContacts(
  p: Pick<SliceProblem, 'nu' | 'value'>,
  counter: ContactCounter,
  u: Float64Array,
  direction: Float64Array | null,
  scratch: Float64Array,
  relStep = DEFAULT_FD_STEP,
): boolean {
  // Compared by key where the counter has one: a contact moving into another step counts too.
  const keyOf = counter.key ?? counter;
  p.value(u);
  const c0 = keyOf(u);
  let changed = false;
  scratch.set(u);
  if (direction) {
    let uMax = 0;
    for (let j = 0; j < u.length; j++) uMax = Math.max(uMax, Math.abs(u[j]!));
    const h = relStep * Math.max(1, uMax);
    for (const sign of [1, -1]) {
      for (let j = 0; j < u.length; j++) scratch[j] = u[j]! + sign * h * direction[j]!;
      p.value(scratch);
      if (keyOf(scratch) !== c0) changed = true;
    }
  } else {
    for (let j = 0; j < u.length && !changed; j++) {
      const uj = u[j]!;
      const plus = uj + relStep * Math.max(1, Math.abs(uj));
      for (const v of [plus, uj - (plus - uj)]) {
        scratch[j] = v;
        p.value(scratch);
        if (keyOf(scratch) !== c0) changed = true;
      }
      scratch[j] = uj;
    }
  }
  p.value(u);
  return changed;
}

/**
 * The parameters of the physical motion a naive-contact model stands for: each contact-handling choice
 * that is naive set to its exact value, or null when nothing is naive.
 */
export function physicalParams(
  system: Pick<System, 'params'> | undefined,
  params: unknown,
): Record<string, unknown> | null {
  if (system === undefined || !usesNaiveContacts(system, params)) return null;
  const out: Record<string, unknown> = { ...(params as Record<string, unknown>) };
  for (const spec of system.params)
    if (
      spec.kind === 'choice' &&
      spec.contactHandling !== undefined &&
      out[spec.name] === spec.contactHandling.naive
    )
      out[spec.name] = spec.contactHandling.exact;
  return out;
}
