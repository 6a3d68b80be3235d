/**
 * The discontinuity lab's numerics: phi along a 1-D slice of the controls,
 *
 *   u(s) = u0 + s d,   |d| = 1,   s in [-W, W],
 *
 * through the current iterate u0, with three slopes dphi/ds at each sample s_k:
 *   adjoint:  g(u(s)) . d            (one simulation + one backward sweep: the gradient the optimizer uses)
 *   forward:  2 r . (J d)            (one simulation + one tangent pass, as checks.ts's DirectionalCheck)
 *   FD:       (phi(u(s) + h d) - phi(u(s) - h d)) / 2h,   h = 6e-6 max(1, |u(s)|_inf)
 * and the number of contacts (bounces) along the trajectory at each sample (0 for a system without
 * contacts). Where the contacts change between two samples (their count, or with the count the same
 * the steps or surfaces they are in: an impact that moves from the end of one step to the start of
 * the next) the change is located by bisection on the contacts' key to `tolerance` in s; phi and the
 * adjoint slope on both sides then say whether phi jumps there (a bounce appears and the arc's end
 * moves at once) or only kinks (its slope changes). An impact crossing a step boundary leaves the
 * trajectory continuous but changes which step's Jacobian holds the impact, so phi kinks there even
 * without god forces.
 *
 * Direction. By default d = g(u0) / |g(u0)|, so s > 0 goes uphill and a gradient step lands at
 * s = -alpha |g|; or d = e_j, one control alone. Range. Along d, phi ≈ phi0 + (g.d) s + |J d|² s²
 * (Gauss-Newton curvature, exact for a model linear in u), whose bottom is at s* = -(g.d) / (2 |J d|²).
 * W = max(2 |s*|, 0.1 (1 + |u0|_inf)) times the user's zoom: the slice shows the way down and, around
 * a converged iterate, a stretch in proportion to the controls' own size.
 *
 * FD's stencil [s - h, s + h] is flagged when the contacts' key (count, steps, surfaces) at s ± h
 * differs from that at s: there FD measures a jump or straddles a kink, not a slope.
 *
 * Cost. A sample is about 6 passes of N model steps (value + adjoint, tangent, two FD simulations); a
 * bisection iteration one simulation. `sliceSampleCount` picks at most SLICE_MAX_SAMPLES samples within
 * SLICE_MAX_STEPS, and at most SLICE_MAX_CHANGES changes are located, so one slice costs at most about
 * 6 M N + 2 (22 + 2) SLICE_MAX_CHANGES N model steps. The work is cut into units (`step`: one sample or
 * one bisection iteration) so the worker can spread it over its slices of time. Buffers are allocated
 * once per slice, none per unit (the contacts callback may allocate its list).
 */
import { DEFAULT_FD_STEP } from './finiteDifference.ts';
import { fdRoundOff, truncationExplains } from './checkVerdict.ts';
import type { Contact, Model } from './system.ts';

/** What a slice needs of a compiled problem (a Problem has all of it). */
export interface SliceProblem {
  readonly nu: number;
  readonly steps: number;
  readonly residualCount: number;
  /** phi(u); leaves u's trajectory in the problem. */
  value(u: Float64Array): number;
  /** phi(u) and its gradient into grad by the adjoint; leaves u's trajectory in the problem. */
  valueAndGradient(u: Float64Array, grad: Float64Array, method: 'adjoint'): number;
  /** r(u) into out; leaves u's trajectory in the problem. */
  residuals(u: Float64Array, out: Float64Array): Float64Array;
  /** J v along the trajectory in the problem. */
  residualJvp(v: Float64Array, out: Float64Array): Float64Array;
}

/**
 * The number of contacts along the trajectory that the last evaluation at u left in the problem; its
 * optional `key` says more: equal keys mean the same contacts (body, surface) in the same steps. A
 * contact that moves into the next step keeps the count but changes the step's Jacobian (phi may
 * kink there), so FD stencils are checked by key.
 */
export interface ContactCounter {
  (u: Float64Array): number;
  key?: (u: Float64Array) => number;
}

/** A number that changes when the list of (step, body, surface) of the contacts changes. */
export function contactKey(contacts: readonly Contact[]): number {
  let k = contacts.length;
  for (const c of contacts) {
    let surface = 0;
    for (let i = 0; i < c.surface.length; i++) surface = (surface * 31 + c.surface.charCodeAt(i)) % 65521;
    k = (k * 1000003 + (c.step + 1) * 64 + c.body * 4093 + surface) % 2147483647;
  }
  return k;
}

/** What a Problem-like object offers to count its contacts: its trajectory and per-step inputs. */
interface ContactSource {
  readonly x: Float64Array;
  readonly steps: number;
  readonly inputs: Float64Array;
  readonly inputOffset: number;
  readonly inputStride: number;
}

/**
 * The contact counter of a problem whose model has the optional `contacts` kernel (system.ts), or
 * null (no contacts: the count is 0 everywhere). It reads the trajectory and the per-step inputs the
 * problem's last simulation left (so it must be called right after simulating u).
 */
export function contactCounterOf(p: ContactSource, model: Model): ContactCounter | null {
  if (!model.contacts) return null;
  const list = (): Contact[] => model.contacts!(p.x, p.inputs, p.inputOffset, p.inputStride, p.steps);
  const counter: ContactCounter = () => list().length;
  counter.key = () => contactKey(list());
  return counter;
}

/** Which way the slice goes: along the gradient at u0, or along one control (index into u). */
export type SliceDirection = { kind: 'gradient' } | { kind: 'control'; index: number };

/** Most samples of one slice (odd, so s = 0 is one). */
export const SLICE_MAX_SAMPLES = 41;
/** Fewest samples worth drawing. */
export const SLICE_MIN_SAMPLES = 9;
/** Most model steps the samples of one slice may cost (about 6 M N): as the landscape's grid. */
export const SLICE_MAX_STEPS = 2e7;
/** Most contact changes located in one slice (each costs a bisection). */
export const SLICE_MAX_CHANGES = 16;
/** Model passes per sample: value + adjoint (2), residuals + tangent (2), FD (2). */
export const SLICE_PASSES_PER_SAMPLE = 6;
/** Bisection stops when the bracket is below this fraction of the slice's width 2W. */
export const SLICE_BISECTION_TOLERANCE = 1e-7;

/**
 * The number of samples for N steps: SLICE_MAX_SAMPLES when affordable, fewer (odd) so that
 * 6 M N <= maxSteps, never below SLICE_MIN_SAMPLES. N = 100,000: 33.
 */
export function sliceSampleCount(steps: number, maxSteps = SLICE_MAX_STEPS): number {
  const affordable = Math.floor(maxSteps / (SLICE_PASSES_PER_SAMPLE * Math.max(1, steps)));
  let m = Math.max(SLICE_MIN_SAMPLES, Math.min(SLICE_MAX_SAMPLES, affordable));
  if (m % 2 === 0) m--;
  return Math.max(SLICE_MIN_SAMPLES, m);
}

/**
 * A located change of the contacts: between sLeft and sRight (sRight - sLeft <= tolerance). With
 * countLeft = countRight the contacts moved (to another step or surface) without one appearing.
 */
export interface ContactChange {
  sLeft: number;
  sRight: number;
  countLeft: number;
  countRight: number;
  /** phi and the adjoint slope g.d at sLeft and at sRight. */
  phiLeft: number;
  phiRight: number;
  slopeLeft: number;
  slopeRight: number;
}

export interface SliceOptions {
  /** Number of samples (odd; sliceSampleCount(N) by default). */
  samples?: number;
  /** The range's multiplier (the UI's zoom): W = zoom * the automatic half-width. Default 1. */
  zoom?: number;
  /** A half-width W to use instead of the automatic one (tests). */
  halfWidth?: number;
  /** FD's relative step (h = relStep max(1, |u|_inf)); DEFAULT_FD_STEP by default. */
  fdRelStep?: number;
  /** Bisection tolerance as a fraction of 2W. */
  tolerance?: number;
  /**
   * The simulation finite differences measure, when it is not the one differentiated: a naive-contact
   * model's gradient is compared with FD of the physical (time-of-impact) motion, the motion it claims
   * to differentiate. Its phi is recorded too (`referencePhi`); the FD stencil's contact counts are its.
   */
  reference?: { problem: SliceProblem; counter: ContactCounter | null };
}

/** One bracket still being bisected (by the contacts' key; the counts go with them). */
interface Bracket {
  sLeft: number;
  countLeft: number;
  keyLeft: number;
  sRight: number;
  countRight: number;
  keyRight: number;
  /** The sample interval's right end, its count and key (a further change may lie beyond sRight). */
  sEnd: number;
  countEnd: number;
  keyEnd: number;
}

/**
 * One slice, computed unit by unit: `step()` does one sample (phase 'samples') or one bisection
 * iteration (phase 'changes') and returns false once everything is done. Construction does the setup
 * (the gradient and the curvature at u0: three passes).
 */
export class SliceComputation {
  readonly nu: number;
  /** The iterate the slice goes through (a copy). */
  readonly u0: Float64Array;
  /** The unit direction d. */
  readonly d: Float64Array;
  /** How d was chosen; 'axis' when the gradient was asked for but is zero (then d = e_0). */
  readonly directionUsed: 'gradient' | 'control' | 'axis';
  /** The control d follows (direction 'control' or 'axis'), else -1. */
  readonly controlIndex: number;
  /** |g(u0)| and g(u0).d (by the adjoint). */
  readonly gradientNorm: number;
  readonly slope0: number;
  /** phi(u0). */
  readonly phi0: number;
  /** Gauss-Newton curvature d²phi/ds² ≈ 2 |J d|² at u0 and the bottom s* of that parabola (NaN if flat). */
  readonly curvature: number;
  readonly sBottom: number;
  /** Half-width W of the range [-W, W]. */
  readonly halfWidth: number;
  /** Bisection tolerance in s. */
  readonly tolerance: number;
  readonly samples: number;
  /** Per sample k: s_k, phi, the three slopes, the contact count, the FD step and its stencil's counts. */
  readonly s: Float64Array;
  readonly phi: Float64Array;
  readonly adjointSlope: Float64Array;
  readonly forwardSlope: Float64Array;
  readonly fdSlope: Float64Array;
  readonly contacts: Int32Array;
  /** The contacts' key at each sample (contactKey: count, steps, surfaces). */
  readonly contactKeys: Float64Array;
  /** 1 when the contact count at s_k - h or s_k + h differs from that at s_k (FD straddles a change). */
  readonly stencilCrossesChange: Uint8Array;
  readonly fdStep: Float64Array;
  /**
   * |D(2h) - D(h)|, FD's truncation estimate (three times D(h)'s h² error), at the samples where FD
   * and the adjoint disagree (two more simulations there); NaN where not measured.
   */
  readonly fdTruncation: Float64Array;
  /** phi of the reference simulation at each sample (FD's), or null without a reference. */
  readonly referencePhi: Float64Array | null;
  readonly changes: ContactChange[] = [];
  /** True when more changes existed than SLICE_MAX_CHANGES (the rest are not located). */
  changesTruncated = false;
  /** Model steps spent so far. */
  modelSteps = 0;

  private readonly p: SliceProblem;
  private readonly counter: ContactCounter | null;
  private readonly fdRelStep: number;
  private readonly reference: { problem: SliceProblem; counter: ContactCounter | null } | null;
  private next = 0;
  private readonly brackets: Bracket[] = [];
  private bracketsQueued = false;
  // Scratch, allocated once.
  private readonly trial: Float64Array;
  private readonly grad: Float64Array;
  private readonly residual: Float64Array;
  private readonly jd: Float64Array;

  constructor(
    p: SliceProblem,
    counter: ContactCounter | null,
    u0: ArrayLike<number>,
    direction: SliceDirection,
    options: SliceOptions = {},
  ) {
    this.p = p;
    this.counter = counter;
    const nu = p.nu;
    this.nu = nu;
    if (u0.length !== nu) throw new RangeError(`u0 has ${u0.length} entries, but the problem has ${nu}`);
    this.u0 = Float64Array.from(u0);
    this.d = new Float64Array(nu);
    this.trial = new Float64Array(nu);
    this.grad = new Float64Array(nu);
    this.residual = new Float64Array(p.residualCount);
    this.jd = new Float64Array(p.residualCount);
    this.fdRelStep = options.fdRelStep ?? DEFAULT_FD_STEP;
    this.reference = options.reference ?? null;
    if (this.reference && this.reference.problem.nu !== nu)
      throw new RangeError(`the reference simulation has ${this.reference.problem.nu} controls, not ${nu}`);

    // Setup: the gradient at u0 (adjoint), the direction, and the curvature along it.
    this.phi0 = p.valueAndGradient(this.u0, this.grad, 'adjoint');
    let gg = 0;
    for (let j = 0; j < nu; j++) gg += this.grad[j]! * this.grad[j]!;
    this.gradientNorm = Math.sqrt(gg);
    if (direction.kind === 'control') {
      const j = direction.index;
      if (!Number.isInteger(j) || j < 0 || j >= nu)
        throw new RangeError(`control ${j} does not exist: this problem has controls 0..${nu - 1}`);
      this.d[j] = 1;
      this.directionUsed = 'control';
      this.controlIndex = j;
    } else if (this.gradientNorm > 0 && Number.isFinite(this.gradientNorm)) {
      for (let j = 0; j < nu; j++) this.d[j] = this.grad[j]! / this.gradientNorm;
      this.directionUsed = 'gradient';
      this.controlIndex = -1;
    } else {
      this.d[0] = 1;
      this.directionUsed = 'axis';
      this.controlIndex = 0;
    }
    let gd = 0;
    for (let j = 0; j < nu; j++) gd += this.grad[j]! * this.d[j]!;
    this.slope0 = gd;
    p.residualJvp(this.d, this.jd); // along u0's trajectory, left by valueAndGradient
    let jj = 0;
    for (let r = 0; r < this.jd.length; r++) jj += this.jd[r]! * this.jd[r]!;
    this.curvature = 2 * jj;
    this.sBottom = this.curvature > 0 ? -gd / this.curvature : NaN;
    this.modelSteps += 3 * p.steps;

    let uMax = 0;
    for (let j = 0; j < nu; j++) uMax = Math.max(uMax, Math.abs(this.u0[j]!));
    const floorWidth = 0.1 * (1 + uMax);
    const auto = Number.isFinite(this.sBottom)
      ? Math.max(2 * Math.abs(this.sBottom), floorWidth)
      : floorWidth;
    const zoom = options.zoom ?? 1;
    const w = options.halfWidth ?? Math.min(auto, 1e6 * (1 + uMax)) * zoom;
    this.halfWidth = Number.isFinite(w) && w > 0 ? w : floorWidth;
    this.tolerance = (options.tolerance ?? SLICE_BISECTION_TOLERANCE) * 2 * this.halfWidth;

    const m = options.samples ?? sliceSampleCount(p.steps);
    this.samples = m;
    this.s = new Float64Array(m);
    for (let k = 0; k < m; k++) this.s[k] = m > 1 ? -this.halfWidth + (2 * this.halfWidth * k) / (m - 1) : 0;
    if (m % 2 === 1) this.s[(m - 1) / 2] = 0; // exactly the iterate
    this.phi = new Float64Array(m);
    this.adjointSlope = new Float64Array(m);
    this.forwardSlope = new Float64Array(m);
    this.fdSlope = new Float64Array(m);
    this.contacts = new Int32Array(m);
    this.contactKeys = new Float64Array(m);
    this.stencilCrossesChange = new Uint8Array(m);
    this.fdStep = new Float64Array(m);
    this.fdTruncation = new Float64Array(m).fill(NaN);
    this.referencePhi = this.reference ? new Float64Array(m) : null;
  }

  /** 'samples' until every sample is done, then 'changes' while brackets remain, then 'done'. */
  get phase(): 'samples' | 'changes' | 'done' {
    if (this.next < this.samples) return 'samples';
    if (!this.bracketsQueued || this.brackets.length > 0) return 'changes';
    return 'done';
  }

  /** One unit of work; false once the slice is complete. */
  step(): boolean {
    if (this.next < this.samples) {
      this.sample(this.next++);
      return true;
    }
    if (!this.bracketsQueued) {
      this.queueBrackets();
      return this.brackets.length > 0;
    }
    if (this.brackets.length === 0) return false;
    this.bisect();
    return this.brackets.length > 0;
  }

  /** Runs the slice to completion (tests, the CLI). */
  run(): this {
    while (this.step()) {
      // each step is one unit of bounded work
    }
    return this;
  }

  /** trial = u0 + s d; returns trial. */
  private at(s: number): Float64Array {
    const t = this.trial;
    for (let j = 0; j < this.nu; j++) t[j] = this.u0[j]! + s * this.d[j]!;
    return t;
  }

  private count(u: Float64Array): number {
    return this.counter ? this.counter(u) : 0;
  }

  /** The contacts' key (their count when the counter has no key; 0 without contacts). */
  private keyOf(counter: ContactCounter | null, u: Float64Array): number {
    if (!counter) return 0;
    return counter.key ? counter.key(u) : counter(u);
  }

  private sample(k: number): void {
    const p = this.p;
    const d = this.d;
    const s = this.s[k]!;
    const u = this.at(s);
    // Adjoint: phi and g . d; the trajectory stays in p for the contact count.
    const phi = p.valueAndGradient(u, this.grad, 'adjoint');
    let gd = 0;
    for (let j = 0; j < this.nu; j++) gd += this.grad[j]! * d[j]!;
    const c = this.count(u);
    const key = this.keyOf(this.counter, u);
    // Forward: one tangent pass along d, dphi[d] = 2 r . (J d).
    p.residuals(u, this.residual);
    p.residualJvp(d, this.jd);
    let fwd = 0;
    for (let r = 0; r < this.jd.length; r++) fwd += 2 * this.residual[r]! * this.jd[r]!;
    // Central FD along d with the step checks.ts uses.
    let uMax = 0;
    for (let j = 0; j < this.nu; j++) uMax = Math.max(uMax, Math.abs(u[j]!));
    const h = this.fdRelStep * Math.max(1, uMax);
    // FD and its stencil's contacts come from the reference simulation when there is one.
    const fdp = this.reference?.problem ?? p;
    const fdCounter = this.reference ? this.reference.counter : this.counter;
    let keyRef = key;
    if (this.referencePhi) {
      this.referencePhi[k] = fdp.value(this.at(s));
      keyRef = this.keyOf(fdCounter, this.trial);
    }
    const plus = fdp.value(this.at(s + h));
    const keyPlus = this.keyOf(fdCounter, this.trial);
    const minus = fdp.value(this.at(s - h));
    const keyMinus = this.keyOf(fdCounter, this.trial);
    // Where FD and the adjoint disagree, FD with 2h too: its h² truncation error may be the reason.
    const fdSlope = (plus - minus) / (2 * h);
    if (
      keyPlus === keyRef &&
      keyMinus === keyRef &&
      relativeDifference(gd, fdSlope, fdRoundOff(phi, h)) > SLICE_AGREEMENT_TOLERANCE
    ) {
      const plus2 = fdp.value(this.at(s + 2 * h));
      const minus2 = fdp.value(this.at(s - 2 * h));
      this.fdTruncation[k] = Math.abs((plus2 - minus2) / (4 * h) - fdSlope);
      this.modelSteps += 2 * p.steps;
    }
    this.phi[k] = phi;
    this.adjointSlope[k] = gd;
    this.forwardSlope[k] = fwd;
    this.fdSlope[k] = (plus - minus) / (2 * h);
    this.fdStep[k] = h;
    this.contacts[k] = c;
    this.contactKeys[k] = key;
    this.stencilCrossesChange[k] = keyPlus !== keyRef || keyMinus !== keyRef ? 1 : 0;
    this.modelSteps += (SLICE_PASSES_PER_SAMPLE + (this.referencePhi ? 1 : 0)) * p.steps;
  }

  /** A bracket for every sample interval whose ends' contact keys differ (at most SLICE_MAX_CHANGES). */
  private queueBrackets(): void {
    this.bracketsQueued = true;
    const keys = this.contactKeys;
    for (let k = 0; k + 1 < this.samples; k++) {
      if (keys[k] === keys[k + 1]) continue;
      if (this.brackets.length >= SLICE_MAX_CHANGES) {
        this.changesTruncated = true;
        break;
      }
      this.brackets.push({
        sLeft: this.s[k]!,
        countLeft: this.contacts[k]!,
        keyLeft: keys[k]!,
        sRight: this.s[k + 1]!,
        countRight: this.contacts[k + 1]!,
        keyRight: keys[k + 1]!,
        sEnd: this.s[k + 1]!,
        countEnd: this.contacts[k + 1]!,
        keyEnd: keys[k + 1]!,
      });
    }
    // Bisect in s order (pop from the end).
    this.brackets.reverse();
  }

  /**
   * One bisection iteration on the last bracket: keep the half whose ends' keys differ, the left
   * one first (so the first change to the right of sLeft is found). When the bracket is below the
   * tolerance it becomes a ContactChange; when the key at its right end is not yet the interval's
   * end key, a further change lies beyond and a new bracket [sRight, sEnd] is queued.
   */
  private bisect(): void {
    const b = this.brackets[this.brackets.length - 1]!;
    if (b.sRight - b.sLeft > this.tolerance) {
      const m = 0.5 * (b.sLeft + b.sRight);
      this.p.value(this.at(m));
      const km = this.keyOf(this.counter, this.trial);
      this.modelSteps += this.p.steps;
      if (km === b.keyLeft) b.sLeft = m;
      else {
        b.sRight = m;
        b.keyRight = km;
        b.countRight = this.count(this.trial);
      }
      return;
    }
    this.brackets.pop();
    const phiLeft = this.p.valueAndGradient(this.at(b.sLeft), this.grad, 'adjoint');
    const slopeLeft = this.dot(this.grad);
    const phiRight = this.p.valueAndGradient(this.at(b.sRight), this.grad, 'adjoint');
    const slopeRight = this.dot(this.grad);
    this.modelSteps += 4 * this.p.steps;
    if (this.changes.length >= SLICE_MAX_CHANGES) {
      this.changesTruncated = true;
      this.brackets.length = 0;
      return;
    }
    this.changes.push({
      sLeft: b.sLeft,
      sRight: b.sRight,
      countLeft: b.countLeft,
      countRight: b.countRight,
      phiLeft,
      phiRight,
      slopeLeft,
      slopeRight,
    });
    if (b.keyRight !== b.keyEnd && b.sRight < b.sEnd)
      this.brackets.push({
        sLeft: b.sRight,
        countLeft: b.countRight,
        keyLeft: b.keyRight,
        sRight: b.sEnd,
        countRight: b.countEnd,
        keyRight: b.keyEnd,
        sEnd: b.sEnd,
        countEnd: b.countEnd,
        keyEnd: b.keyEnd,
      });
  }

  private dot(g: Float64Array): number {
    let v = 0;
    for (let j = 0; j < this.nu; j++) v += g[j]! * this.d[j]!;
    return v;
  }
}

/** How the three slopes at one sample compare. */
export type SampleAgreement =
  /** All three agree within the tolerance. */
  | 'agree'
  /** The FD stencil straddles a contact change: FD measures a jump, not a slope. */
  | 'stencil'
  /**
   * Adjoint and FD differ, but by no more than FD with h and with 2h differ from each other: FD's own
   * truncation error (a converged iterate, where the slope is ~1e-10 and FD's h² error ~1e-7).
   */
  | 'fd-truncation'
  /** Adjoint and forward agree with each other but not with FD, away from any contact change. */
  | 'analytic-vs-fd'
  /** Adjoint and forward disagree: two derivatives of the same simulation differ (a bug). */
  | 'adjoint-vs-forward';

/** Relative difference |a - b| / max(|a|, |b|, floor). */
export function relativeDifference(a: number, b: number, floor: number): number {
  const scale = Math.max(Math.abs(a), Math.abs(b), floor, 1e-300);
  const diff = Math.abs(a - b);
  return Number.isFinite(diff) ? diff / scale : Infinity;
}

/** What a slice shows, in numbers the UI turns into words. */
export interface SliceSummary {
  /** Per sample (as SliceComputation's arrays). */
  agreement: SampleAgreement[];
  /** Largest relative differences over the samples whose stencil crosses no change. */
  worstAdjointForward: number;
  worstAdjointFd: number;
  /** Samples of each kind. */
  counts: Record<SampleAgreement, number>;
  /** The located changes, each a jump (phi changes by more than its slope explains) or a kink. */
  changes: {
    s: number;
    countLeft: number;
    countRight: number;
    kind: 'jump' | 'kink' | 'smooth';
    jump: number;
  }[];
}

/** Agreement tolerance of the lab: slopes within 1e-4 relative agree (as the readout's check). */
export const SLICE_AGREEMENT_TOLERANCE = 1e-4;

/**
 * Classifies every sample and every change. The slopes' relative differences use the floor
 * 1e-6 max_k |adjoint slope_k| (a sample at phi's bottom along d has slope ~0, where round-off would
 * otherwise be divided by ~0), and FD's also its resolution 100 eps max(1, |phi|) / h (checkVerdict.ts). A change is a jump when |phi_R - phi_L| exceeds 10 (|slope| (sR - sL) +
 * 1e-9 max(1, |phi|)) (far more than a continuous phi can change across the bracket), a kink when the
 * slope changes by more than 10 rate (sR - sL) + 1e-3 max(|slope_L|, |slope_R|), rate the largest
 * |d slope / ds| between neighbouring samples (what a smooth phi's curvature changes the slope by
 * across the bracket), else smooth (the count changed without phi noticing: a grazing contact).
 */
export function summarizeSlice(
  c: Pick<
    SliceComputation,
    | 's'
    | 'samples'
    | 'phi'
    | 'adjointSlope'
    | 'forwardSlope'
    | 'fdSlope'
    | 'fdStep'
    | 'stencilCrossesChange'
    | 'changes'
  > &
    Partial<Pick<SliceComputation, 'fdTruncation'>>,
  tolerance = SLICE_AGREEMENT_TOLERANCE,
): SliceSummary {
  let slopeScale = 0;
  for (let k = 0; k < c.samples; k++) slopeScale = Math.max(slopeScale, Math.abs(c.adjointSlope[k]!));
  const floor = 1e-6 * slopeScale;
  const agreement: SampleAgreement[] = [];
  const counts: Record<SampleAgreement, number> = {
    agree: 0,
    stencil: 0,
    'fd-truncation': 0,
    'analytic-vs-fd': 0,
    'adjoint-vs-forward': 0,
  };
  let worstAdjointForward = 0;
  let worstAdjointFd = 0;
  for (let k = 0; k < c.samples; k++) {
    const a = c.adjointSlope[k]!;
    const af = relativeDifference(a, c.forwardSlope[k]!, floor);
    // FD is also floored at its own resolution (round-off ~ eps phi / h: at phi's bottom along d the
    // slope is ~0 and FD cannot resolve it).
    const ad = relativeDifference(a, c.fdSlope[k]!, Math.max(floor, fdRoundOff(c.phi[k]!, c.fdStep[k]!)));
    let kind: SampleAgreement;
    if (af > tolerance) kind = 'adjoint-vs-forward';
    else if (c.stencilCrossesChange[k]) kind = 'stencil';
    else if (ad > tolerance)
      kind =
        c.fdTruncation !== undefined &&
        truncationExplains(Math.abs(a - c.fdSlope[k]!), c.fdTruncation[k]!, c.phi[k]!, c.fdStep[k]!)
          ? 'fd-truncation'
          : 'analytic-vs-fd';
    else kind = 'agree';
    if (!c.stencilCrossesChange[k]) {
      worstAdjointForward = Math.max(worstAdjointForward, af);
      worstAdjointFd = Math.max(worstAdjointFd, ad);
    }
    agreement.push(kind);
    counts[kind]++;
  }
  let rate = 0;
  for (let k = 0; k + 1 < c.samples; k++) {
    const r = Math.abs(c.adjointSlope[k + 1]! - c.adjointSlope[k]!) / (c.s[k + 1]! - c.s[k]!);
    if (Number.isFinite(r)) rate = Math.max(rate, r);
  }
  const changes = c.changes.map((ch) => {
    const width = ch.sRight - ch.sLeft;
    const slope = Math.max(Math.abs(ch.slopeLeft), Math.abs(ch.slopeRight));
    const jump = ch.phiRight - ch.phiLeft;
    const continuousChange = slope * width + 1e-9 * Math.max(1, Math.abs(ch.phiLeft));
    let kind: 'jump' | 'kink' | 'smooth';
    if (!(Math.abs(jump) <= 10 * continuousChange)) kind = 'jump';
    else if (!(Math.abs(ch.slopeRight - ch.slopeLeft) <= 10 * rate * width + 1e-3 * Math.max(slope, floor)))
      kind = 'kink';
    else kind = 'smooth';
    return {
      s: 0.5 * (ch.sLeft + ch.sRight),
      countLeft: ch.countLeft,
      countRight: ch.countRight,
      kind,
      jump,
    };
  });
  return { agreement, worstAdjointForward, worstAdjointFd, counts, changes };
}
