/**
 * The objective phi(x, u): a weighted sum of keyframe terms and an effort term. Lower is better.
 *
 *   phi = sum_k w_k ( |p_{s_k} - p̂_k|^2 + [v̂_k given] |v_{s_k} - v̂_k|^2 )  +  lambda sum_i |a_i|^2
 *         + mu sum_{i < N-1} |a_{i+1} - a_i|^2
 *
 * The last term (smoothness in time, weight mu) is the model's (ObjectiveShape.controlSmoothness,
 * 0 for most systems): it penalises per-step forces that jump from one step to the next. Its
 * gradient is 2 mu ((a_i - a_{i-1}) - (a_{i+1} - a_i)) (the missing neighbour's difference left out at
 * i = 0 and N-1); its residuals sqrt(mu) (a_{i+1} - a_i) follow the effort's.
 *
 * The lecture's objective is one keyframe with w = 1 at step 9: phi = (x_9 - x̂)^2 + (y_9 - ŷ)^2
 * (no factor 1/2: its gradient at the start is 2 (x_9 - x̂) dx_9/du = (-126, 129.6)).
 *
 * The same objective is a sum of squares, phi = |r|^2, with residuals
 *   r = [ sqrt(w_k) (p - p̂_k), sqrt(w_k) (v - v̂_k) (when given), ..., sqrt(lambda) a_0, ..., sqrt(lambda) a_{N-1} ],
 * which Gauss-Newton uses. Keyframes are stored flat and grouped by step (CSR-style) so the solvers find
 * the terms of step i in O(1).
 *
 * A keyframe addresses one body of the model (`body`, default the model's defaultBody): p and v are
 * the state components bodies[b].x, .y and .vx, .vy, read through `stateIndex` (4 per keyframe), so
 * the objective works for any state layout (the point mass: indices 0, 1, 2, 3).
 *
 * A model may bring its own keyframe terms instead (Model.keyframeTerms, src/core/system.ts: the
 * smoke compares a keyframe's density image with a target image). Every keyframe method then hands
 * keyframe k to those terms (`custom`), and the body-position arrays are left unused; the effort term,
 * the grouping by step and the residual layout stay as here. Models without them take exactly the
 * code paths they took before (the branch is one null test per keyframe), so their numbers are
 * bit for bit the same.
 */
import type { ControlLayout } from './controls.ts';
import type { Keyframe } from './scenario.ts';
import type { BodyLayout, KeyframeTerms } from './system.ts';

/** What the objective needs of a model: the state size and where each body's position and velocity sit. */
export interface ObjectiveShape {
  readonly nx: number;
  readonly bodies: readonly BodyLayout[];
  readonly defaultBody: number;
  /** The model's own keyframe terms, when it has them (Model.keyframeTerms). */
  keyframeTerms?(keyframes: readonly Keyframe[]): KeyframeTerms;
  /** The weight mu of the forces' smoothness in time (Model.controlSmoothness; absent: 0). */
  readonly controlSmoothness?: number;
}

export class Objective {
  /** Number of keyframes K. */
  readonly count: number;
  /** Keyframe k's timestep. */
  readonly stepOf: Int32Array;
  /** State size nx of the model (the trajectory's stride). */
  readonly nx: number;
  /** Keyframe k's target [x̂, ŷ, v̂x, v̂y] at [4k..4k+3] (velocity entries unused when not given). */
  readonly target: Float64Array;
  /** The state components keyframe k's target entries compare with: x_i[stateIndex[4k + r]] ~ target[4k + r]. */
  readonly stateIndex: Int32Array;
  /** Keyframe k's body (index into the model's bodies). */
  readonly bodyOf: Int32Array;
  /** 1 when keyframe k has a target velocity. */
  readonly hasVelocity: Uint8Array;
  /** Keyframe k's weight w_k and its square root. */
  readonly weight: Float64Array;
  readonly sqrtWeight: Float64Array;
  /** Keyframes of step i are byStep[stepStart[i] .. stepStart[i+1]-1]. */
  readonly stepStart: Int32Array;
  readonly byStep: Int32Array;
  /** The distinct steps that have keyframes, ascending (the adjoint sweeps between them). */
  readonly keyframeSteps: Int32Array;
  /** Effort weight lambda (0 without forces). */
  readonly effort: number;
  /** Smoothness-in-time weight mu (0 without forces, or with fewer than 2 steps). */
  readonly smoothness: number;
  /** Where the smoothness residuals start in r (after the effort's). */
  readonly smoothResiduals: number;
  /** Number of state residuals (2 or 4 per keyframe). */
  readonly stateResiduals: number;
  /** Total residual count m (state residuals + na N effort residuals when lambda > 0 and forces are free). */
  readonly residualCount: number;
  /** Where keyframe k's residuals start in r. */
  readonly residualOffset: Int32Array;
  /** The model's own keyframe terms, or null for body positions. */
  readonly custom: KeyframeTerms | null;
  /** dphi/dx of one keyframe step (custom terms only; scratch of dotStateGradient). */
  private readonly customGradient: Float64Array;
  /** Each keyframe's target shape (custom terms only: a changed shape is a new objective). */
  private readonly shapeOf: readonly (string | undefined)[];

  constructor(keyframes: readonly Keyframe[], effort: number, layout: ControlLayout, shape: ObjectiveShape) {
    const n = layout.steps;
    const count = keyframes.length;
    this.count = count;
    this.nx = shape.nx;
    this.stepOf = new Int32Array(count);
    this.target = new Float64Array(4 * count);
    this.stateIndex = new Int32Array(4 * count);
    this.bodyOf = new Int32Array(count);
    this.hasVelocity = new Uint8Array(count);
    this.weight = new Float64Array(count);
    this.sqrtWeight = new Float64Array(count);
    this.residualOffset = new Int32Array(count);
    let offset = 0;
    this.custom = shape.keyframeTerms?.(keyframes) ?? null;
    this.customGradient = new Float64Array(this.custom === null ? 0 : shape.nx);
    this.shapeOf = keyframes.map((k) => k.shape);
    keyframes.forEach((kf, k) => {
      this.stepOf[k] = kf.step;
      if (this.custom !== null) {
        this.weight[k] = kf.weight;
        this.sqrtWeight[k] = Math.sqrt(kf.weight);
        this.target[4 * k] = kf.position[0];
        this.target[4 * k + 1] = kf.position[1];
        this.residualOffset[k] = offset;
        offset += this.custom.residualCount(k);
        return;
      }
      const b = kf.body ?? shape.defaultBody;
      const body = shape.bodies[b];
      if (body === undefined)
        throw new RangeError(`keyframe ${k} addresses body ${b}, but the model has ${shape.bodies.length}`);
      this.bodyOf[k] = b;
      this.stateIndex[4 * k] = body.x;
      this.stateIndex[4 * k + 1] = body.y;
      this.stateIndex[4 * k + 2] = body.vx;
      this.stateIndex[4 * k + 3] = body.vy;
      this.target[4 * k] = kf.position[0];
      this.target[4 * k + 1] = kf.position[1];
      // A keyframe without a velocity (null, or absent in hand-built data) constrains the position only.
      if (kf.velocity != null) {
        this.hasVelocity[k] = 1;
        this.target[4 * k + 2] = kf.velocity[0];
        this.target[4 * k + 3] = kf.velocity[1];
      }
      this.weight[k] = kf.weight;
      this.sqrtWeight[k] = Math.sqrt(kf.weight);
      this.residualOffset[k] = offset;
      offset += kf.velocity != null ? 4 : 2;
    });
    this.stateResiduals = offset;
    this.effort = layout.hasForces ? effort : 0;
    this.smoothness = layout.hasForces && n >= 2 ? (shape.controlSmoothness ?? 0) : 0;
    this.smoothResiduals = offset + (this.effort > 0 ? layout.na * n : 0);
    this.residualCount = this.smoothResiduals + (this.smoothness > 0 ? layout.na * (n - 1) : 0);
    // Group keyframes by step (counting sort).
    this.stepStart = new Int32Array(n + 2);
    for (let k = 0; k < count; k++) this.stepStart[this.stepOf[k]! + 1]!++;
    for (let i = 0; i <= n; i++) this.stepStart[i + 1]! += this.stepStart[i]!;
    this.byStep = new Int32Array(count);
    const distinct: number[] = [];
    for (let i = 0; i <= n; i++) if (this.stepStart[i + 1]! > this.stepStart[i]!) distinct.push(i);
    this.keyframeSteps = Int32Array.from(distinct);
    const fill = this.stepStart.slice(0, n + 1);
    for (let k = 0; k < count; k++) this.byStep[fill[this.stepOf[k]!]!++] = k;
  }

  /**
   * Moves the targets in place to those of `keyframes`, which must match the keyframes this objective
   * was built from in count, steps, weights and which have a velocity (see `sameShapeAs`); nothing
   * else changes, and nothing is allocated (a drag moves a target every display frame).
   */
  retarget(keyframes: readonly Keyframe[]): void {
    this.custom?.retarget(keyframes);
    keyframes.forEach((kf, k) => {
      this.target[4 * k] = kf.position[0];
      this.target[4 * k + 1] = kf.position[1];
      if (kf.velocity != null) {
        this.target[4 * k + 2] = kf.velocity[0];
        this.target[4 * k + 3] = kf.velocity[1];
      }
    });
  }

  /** Whether `keyframes` differ from this objective's at most in their target positions and velocities. */
  sameShapeAs(keyframes: readonly Keyframe[]): boolean {
    if (keyframes.length !== this.count) return false;
    for (let k = 0; k < this.count; k++) {
      const kf = keyframes[k]!;
      if (kf.step !== this.stepOf[k] || kf.weight !== this.weight[k]) return false;
      if (kf.body !== undefined && kf.body !== this.bodyOf[k]) return false;
      if ((kf.velocity != null ? 1 : 0) !== this.hasVelocity[k]) return false;
      if (this.custom !== null && kf.shape !== this.shapeOf[k]) return false;
    }
    return true;
  }

  /** Number of state components keyframe k constrains (2: position, 4: position and velocity). */
  components(k: number): number {
    return this.hasVelocity[k] === 1 ? 4 : 2;
  }

  /** Keyframe k's weighted squared error at trajectory x (the term it adds to phi). */
  keyframeTerm(k: number, x: Float64Array): number {
    const o = this.nx * this.stepOf[k]!;
    if (this.custom !== null) return this.custom.term(k, x, o);
    let sum = 0;
    const c = this.components(k);
    for (let r = 0; r < c; r++) {
      const e = x[o + this.stateIndex[4 * k + r]!]! - this.target[4 * k + r]!;
      sum += e * e;
    }
    return this.weight[k]! * sum;
  }

  /** Distance |p - p̂| of keyframe k's position from its target, in m. */
  positionError(k: number, x: Float64Array): number {
    const o = this.nx * this.stepOf[k]!;
    if (this.custom !== null) return this.custom.error(k, x, o);
    const ix = this.stateIndex[4 * k]!,
      iy = this.stateIndex[4 * k + 1]!;
    return Math.hypot(x[o + ix]! - this.target[4 * k]!, x[o + iy]! - this.target[4 * k + 1]!);
  }

  /** phi at trajectory x with forces read from u[forceOffset..] (when free). */
  value(x: Float64Array, u: Float64Array, layout: ControlLayout): number {
    let phi = 0;
    for (let k = 0; k < this.count; k++) phi += this.keyframeTerm(k, x);
    if (this.effort > 0) {
      let e = 0;
      const f0 = layout.forceOffset;
      for (let j = 0; j < layout.na * layout.steps; j++) {
        const a = u[f0 + j]!;
        e += a * a;
      }
      phi += this.effort * e;
    }
    if (this.smoothness > 0) phi += this.smoothnessTerm(u, layout, null);
    return phi;
  }

  /**
   * mu sum_{i < N-1} |a_{i+1} - a_i|^2 of the forces in u, adding its gradient into grad[forceOffset..]
   * when grad is given.
   */
  smoothnessTerm(u: Float64Array, layout: ControlLayout, grad: Float64Array | null): number {
    const mu = this.smoothness;
    if (mu === 0) return 0;
    const f0 = layout.forceOffset,
      na = layout.na;
    let s = 0;
    for (let j = f0; j < f0 + na * (layout.steps - 1); j++) {
      const d = u[j + na]! - u[j]!;
      s += d * d;
      if (grad !== null) {
        grad[j + na]! += 2 * mu * d;
        grad[j]! -= 2 * mu * d;
      }
    }
    return mu * s;
  }

  /**
   * phi as `value` computes it (the keyframe terms in order, then lambda sum |a_i|^2), adding the
   * effort's gradient 2 lambda a_i into grad[forceOffset..] in the same pass: a second pass over the
   * na N forces only to sum their squares cost 10 % of a whole evaluation at N = 10^4 (the sum is one
   * long chain of dependent additions; beside the gradient's stores it comes for free). For the
   * gradient drivers (adjoint.ts, sensitivity.ts), after the state terms are in grad.
   */
  valueAddingEffortGradient(
    x: Float64Array,
    u: Float64Array,
    layout: ControlLayout,
    grad: Float64Array,
  ): number {
    let phi = 0;
    for (let k = 0; k < this.count; k++) phi += this.keyframeTerm(k, x);
    if (this.effort > 0)
      phi +=
        this.effort *
        addEffortGradient(grad, u, layout.forceOffset, layout.na * layout.steps, 2 * this.effort);
    if (this.smoothness > 0) phi += this.smoothnessTerm(u, layout, grad);
    return phi;
  }

  /** out[o..o+nx-1] += dphi/dx_i (the explicit state gradient at step i): sum over its keyframes of 2 w (x - x̂). */
  addStateGradient(out: Float64Array, o: number, x: Float64Array, i: number): void {
    const xi = this.nx * i;
    for (let q = this.stepStart[i]!; q < this.stepStart[i + 1]!; q++) {
      const k = this.byStep[q]!;
      if (this.custom !== null) {
        this.custom.addGradient(k, out, o, x, xi, 1);
        continue;
      }
      const w2 = 2 * this.weight[k]!;
      const c = this.components(k);
      for (let r = 0; r < c; r++) {
        const at = this.stateIndex[4 * k + r]!;
        out[o + at]! += w2 * (x[xi + at]! - this.target[4 * k + r]!);
      }
    }
  }

  /** out[o..o+nx-1] += (dr/dx_i)^T w: the residuals of step i's keyframes, weighted by w, seed an adjoint. */
  addResidualAdjoint(out: Float64Array, o: number, w: Float64Array, i: number): void {
    for (let q = this.stepStart[i]!; q < this.stepStart[i + 1]!; q++) {
      const k = this.byStep[q]!;
      if (this.custom !== null) {
        this.custom.addResidualAdjoint(k, out, o, w, this.residualOffset[k]!);
        continue;
      }
      const sw = this.sqrtWeight[k]!;
      const ro = this.residualOffset[k]!;
      const c = this.components(k);
      for (let r = 0; r < c; r++) out[o + this.stateIndex[4 * k + r]!]! += sw * w[ro + r]!;
    }
  }

  /** out[ro..] = (dr/dx_i) dx for step i's keyframes' residuals (the tangent dx of x_i at dx[o..]). */
  residualTangent(out: Float64Array, dx: Float64Array, o: number, i: number): void {
    for (let q = this.stepStart[i]!; q < this.stepStart[i + 1]!; q++) {
      const k = this.byStep[q]!;
      if (this.custom !== null) {
        this.custom.residualTangent(k, out, this.residualOffset[k]!, dx, o);
        continue;
      }
      const sw = this.sqrtWeight[k]!;
      const ro = this.residualOffset[k]!;
      const c = this.components(k);
      for (let r = 0; r < c; r++) out[ro + r] = sw * dx[o + this.stateIndex[4 * k + r]!]!;
    }
  }

  /**
   * grad[j] += (dphi/dx_i) . s[nx j .. nx j + nx - 1] for j < ncols: the explicit state gradient of
   * step i's keyframes, 2 w (x_i - x̂), dotted with each sensitivity column. Allocation-free.
   */
  dotStateGradient(grad: Float64Array, s: Float64Array, ncols: number, x: Float64Array, i: number): void {
    const nx = this.nx;
    if (this.custom !== null) {
      const g = this.customGradient;
      g.fill(0);
      this.addStateGradient(g, 0, x, i);
      for (let j = 0; j < ncols; j++) {
        const c = nx * j;
        let sum = 0;
        for (let r = 0; r < nx; r++) sum += g[r]! * s[c + r]!;
        grad[j]! += sum;
      }
      return;
    }
    for (let q = this.stepStart[i]!; q < this.stepStart[i + 1]!; q++) {
      const k = this.byStep[q]!;
      const w2 = 2 * this.weight[k]!;
      const t = 4 * k;
      const o = nx * i;
      const i0 = this.stateIndex[t]!,
        i1 = this.stateIndex[t + 1]!,
        i2 = this.stateIndex[t + 2]!,
        i3 = this.stateIndex[t + 3]!;
      const g0 = w2 * (x[o + i0]! - this.target[t]!);
      const g1 = w2 * (x[o + i1]! - this.target[t + 1]!);
      const hasV = this.hasVelocity[k] === 1;
      const g2 = hasV ? w2 * (x[o + i2]! - this.target[t + 2]!) : 0;
      const g3 = hasV ? w2 * (x[o + i3]! - this.target[t + 3]!) : 0;
      for (let j = 0; j < ncols; j++) {
        const c = nx * j;
        grad[j]! += g0 * s[c + i0]! + g1 * s[c + i1]! + g2 * s[c + i2]! + g3 * s[c + i3]!;
      }
    }
  }

  /** out[0..m-1] = r(x, u), the residual vector (phi = |r|^2). */
  residuals(out: Float64Array, x: Float64Array, u: Float64Array, layout: ControlLayout): Float64Array {
    for (let k = 0; k < this.count; k++) {
      const o = this.nx * this.stepOf[k]!;
      if (this.custom !== null) {
        this.custom.residuals(k, out, this.residualOffset[k]!, x, o);
        continue;
      }
      const sw = this.sqrtWeight[k]!;
      const ro = this.residualOffset[k]!;
      for (let r = 0; r < this.components(k); r++)
        out[ro + r] = sw * (x[o + this.stateIndex[4 * k + r]!]! - this.target[4 * k + r]!);
    }
    if (this.effort > 0) {
      const se = Math.sqrt(this.effort);
      const f0 = layout.forceOffset;
      for (let j = 0; j < layout.na * layout.steps; j++) out[this.stateResiduals + j] = se * u[f0 + j]!;
    }
    this.smoothnessResiduals(out, u, layout);
    return out;
  }

  /** out[smoothResiduals ..] = sqrt(mu) (a_{i+1} - a_i) of u's forces (also the residuals' J v, for v). */
  smoothnessResiduals(out: Float64Array, u: Float64Array, layout: ControlLayout): void {
    if (this.smoothness === 0) return;
    const sm = Math.sqrt(this.smoothness);
    const f0 = layout.forceOffset,
      na = layout.na,
      o = this.smoothResiduals;
    for (let j = 0; j < na * (layout.steps - 1); j++) out[o + j] = sm * (u[f0 + j + na]! - u[f0 + j]!);
  }

  /** out[forceOffset ..] += the transpose of smoothnessResiduals applied to w[smoothResiduals ..]. */
  addSmoothnessResidualAdjoint(out: Float64Array, w: Float64Array, layout: ControlLayout): void {
    if (this.smoothness === 0) return;
    const sm = Math.sqrt(this.smoothness);
    const f0 = layout.forceOffset,
      na = layout.na,
      o = this.smoothResiduals;
    for (let j = 0; j < na * (layout.steps - 1); j++) {
      const g = sm * w[o + j]!;
      out[f0 + j + na]! += g;
      out[f0 + j]! -= g;
    }
  }
}

/**
 * grad[f0 + j] += twoLambda u[f0 + j] for j < count; returns Σ u[f0 + j]². A function of its own, with
 * nothing after its loop: a loop this long (the smoke's 483,840 forces) is compiled on the fly (OSR)
 * during its first calls, and code after it that had not run yet made the compiled code give up at the
 * loop's end on every call, which ran the loop unoptimised (boxing its numbers) call after call.
 */
function addEffortGradient(
  grad: Float64Array,
  u: Float64Array,
  f0: number,
  count: number,
  twoLambda: number,
): number {
  let squares = 0;
  for (let j = 0; j < count; j++) {
    const a = u[f0 + j]!;
    grad[f0 + j]! += twoLambda * a;
    squares += a * a;
  }
  return squares;
}
