/**
 * The gradient check's case for a frame: gathers the evidence the core's
 * classifyGradientCheck (src/core/checkVerdict.ts) needs from the checks the solver just made, and
 * only when FD disagrees and the system has contacts, whether a contact change lies inside FD's
 * stencil (2 nu simulations for a full check, 2 along the directional check's d; the solver's cost
 * bound on checks applies, since a full FD check costs the same), and FD's truncation along d
 * (central differences with h and 2h: 4 simulations).
 */
import {
  CHECK_TOLERANCE,
  DEFAULT_FD_STEP,
  centralDifferencesAlong,
  classifyGradientCheck,
  contactCounterOf,
  fdStencilChangesContacts,
  usesNaiveContacts,
} from '../core/index.ts';
import type { CheckCase, DirectionalCheck, Problem } from '../core/index.ts';
import type { GradientCheck } from './protocol.ts';
import { physicalReference } from './physicalReference.ts';

/**
 * The case of `checks` at the iterate (u, g, phi). `floor` is the solver's floor of |g| (the checks'
 * relative differences are divided by max(|g|_inf, floor), or by max(|g|_2, floor) |d| along d).
 * `scratch` has length nu. May simulate; leaves u's trajectory in the problem.
 */
export function checkCaseOf(
  p: Problem,
  u: Float64Array,
  g: Float64Array,
  phi: number,
  checks: readonly GradientCheck[],
  floor: number,
  directional: DirectionalCheck,
  scratch: Float64Array,
): CheckCase {
  if (checks.length === 0) return 'agree';
  const chosen = p.gradientMethod;
  const byMethod = (m: GradientCheck['method']): GradientCheck | undefined =>
    checks.find((c) => c.method === m);
  let analytic: GradientCheck | undefined;
  let fd: GradientCheck | undefined;
  if (chosen === 'fd') {
    // FD chose: compare it with the closer-agreeing of the two analytic methods' differences.
    const f = byMethod('forward');
    const a = byMethod('adjoint');
    fd = [f, a]
      .filter((c): c is GradientCheck => c !== undefined)
      .sort((x, y) => y.maxRelativeDifference - x.maxRelativeDifference)[0];
  } else {
    analytic = byMethod(chosen === 'forward' ? 'adjoint' : 'forward');
    fd = byMethod('fd');
  }
  let gInf = 0;
  let g2 = 0;
  let uInf = 0;
  for (let j = 0; j < g.length; j++) {
    gInf = Math.max(gInf, Math.abs(g[j]!));
    g2 += g[j]! * g[j]!;
    uInf = Math.max(uInf, Math.abs(u[j]!));
  }
  const scaleOf = (c: GradientCheck | undefined): number =>
    c?.directional ? Math.max(Math.sqrt(g2), floor) * Math.sqrt(g.length) : Math.max(gInf, floor);
  const fdBad = fd !== undefined && !(fd.maxRelativeDifference <= CHECK_TOLERANCE);
  const counter = fdBad ? contactCounterOf(p, p.model) : null;
  const contactChangeInStencil =
    counter !== null &&
    fdStencilChangesContacts(p, counter, u, fd!.directional ? directional.along : null, scratch);
  // A naive-contact model: its gradient along the check's direction d against FD of the physical
  // motion (two simulations of the time-of-impact twin).
  let motionDifference: number | null = null;
  const ref = physicalReference(p);
  if (ref) {
    const d = directional.along;
    const h = DEFAULT_FD_STEP * Math.max(1, uInf);
    let gd = 0;
    for (let j = 0; j < g.length; j++) {
      gd += g[j]! * d[j]!;
      scratch[j] = u[j]! + h * d[j]!;
    }
    const plus = ref.problem.value(scratch);
    for (let j = 0; j < g.length; j++) scratch[j] = u[j]! - h * d[j]!;
    const minus = ref.problem.value(scratch);
    const scale = Math.max(Math.sqrt(g2), floor) * Math.sqrt(g.length);
    motionDifference = Math.abs(gd - (plus - minus) / (2 * h)) / Math.max(scale, 1e-300);
  }
  // FD's truncation along d, when FD disagrees with nothing else to explain it yet.
  let fdTruncation: { difference: number; estimate: number } | null = null;
  if (fdBad && !contactChangeInStencil && ref === null) {
    const d = directional.along;
    const h = DEFAULT_FD_STEP * Math.max(1, uInf);
    let gd = 0;
    for (let j = 0; j < g.length; j++) gd += g[j]! * d[j]!;
    const { h1, h2 } = centralDifferencesAlong(p, u, d, h, scratch);
    fdTruncation = { difference: Math.abs(gd - h1), estimate: Math.abs(h2 - h1) };
    p.value(u);
  }
  return classifyGradientCheck({
    fdTruncation,
    motionDifference,
    analyticDifference: analytic?.maxRelativeDifference ?? null,
    fdDifference: fd?.maxRelativeDifference ?? null,
    scale: scaleOf(fd),
    analyticScale: scaleOf(analytic),
    objective: phi,
    fdStep: DEFAULT_FD_STEP * Math.max(1, uInf),
    contactChangeInStencil,
    naiveContacts: ref !== null || (counter !== null && usesNaiveContacts(p.system, p.scenario.params)),
  });
}
