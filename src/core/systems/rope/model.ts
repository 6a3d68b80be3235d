/**
 * The rope's kernels: `RopeModel`, the compiled Model (damped springs, explicit or symplectic Euler,
 * each kernel beside its tangent and adjoint; the maths is in rope.ts's head), and `ROPE_PHYSICS`,
 * which src/core/systems/physics.ts lists. Apart from the description (rope.ts) so that the page's
 * own script, which never simulates, does not carry them.
 */
import type { ControlMode } from '../../scenarioTypes.ts';
import type { BodyLayout, Model, ModelSetup, SystemPhysics } from '../../system.ts';
import type { RopeConstants } from './rope.ts';
import { ropeConstants, ropeShape, ropeStabilityNumber } from './rope.ts';

/** One compiled rope: sizes, layout, scratch and kernels. */
export class RopeModel implements Model {
  readonly nx: number;
  readonly na: number;
  readonly dt: number;
  readonly bodies: readonly BodyLayout[];
  readonly defaultBody: number;
  readonly velocityIndices: Int32Array;
  /** Symplectic: dt·ω_max/2 (Jury's test, with damping); explicit: the growth per step's bound. */
  readonly stabilityLabel: string;
  readonly nonlinearity =
    'the springs: each pulls along the line between its two particles, by how far apart they are, and both move with the controls';
  readonly constants: RopeConstants;
  /** M, the particle count. */
  readonly particles: number;
  /** 'hand' mode: particle 0 is held, the input is the hand's offset from A (at nx - 2, nx - 1). */
  readonly held: boolean;
  /** Particle 0 does not move by its own equations (pinned or held). */
  readonly anchored: boolean;
  /** The per-step input carries a god acceleration for every particle. */
  readonly forced: boolean;
  readonly symplectic: boolean;
  private readonly k: number;
  private readonly rest: number;
  private readonly c: number;
  private readonly g: number;
  private readonly b: number;
  private readonly invMass: number;
  /** Scratch, 2M: accelerations, their tangent, or their adjoint (never read between calls). */
  private readonly acc: Float64Array;

  constructor(constants: RopeConstants, dt: number, controls: ControlMode) {
    if (!(dt > 0) || !Number.isFinite(dt)) throw new RangeError(`dt must be > 0, got ${dt}`);
    const M = constants.particles;
    this.constants = constants;
    this.particles = M;
    this.dt = dt;
    this.held = controls === 'hand';
    this.anchored = this.held || constants.anchor === 'pinned';
    this.forced = controls !== 'hand';
    this.symplectic = constants.integrator === 'symplectic';
    this.stabilityLabel = this.symplectic ? 'dt·ω_max/2' : 'the growth per step';
    const shape = ropeShape(constants, dt, controls);
    this.nx = shape.nx;
    this.na = shape.na;
    this.bodies = shape.bodies;
    this.defaultBody = shape.defaultBody;
    this.velocityIndices = shape.velocityIndices;
    this.k = constants.stiffness;
    this.rest = constants.restLength;
    this.c = constants.damping;
    this.g = constants.gravity;
    this.b = constants.airDrag;
    this.invMass = 1 / constants.mass;
    this.acc = new Float64Array(2 * M);
  }

  /**
   * A straight rope from `position` at the direction `angle`, every free particle moving with
   * `velocity` (the anchored one at rest). Spring j is stretched by its static tension
   * T_j = (M - 1 - j) m g sin(-angle) / k (clamped at 0), so a rope hanging straight down from a pinned
   * or held end starts at rest in equilibrium.
   */
  initialState(
    out: Float64Array,
    o: number,
    position: readonly [number, number],
    velocity: readonly [number, number],
  ): Float64Array {
    const M = this.particles;
    const { mass, gravity, stiffness, restLength, angleDegrees } = this.constants;
    const theta = (angleDegrees * Math.PI) / 180;
    const ux = Math.cos(theta),
      uy = Math.sin(theta);
    let px = position[0],
      py = position[1];
    for (let j = 0; j < M; j++) {
      const q = o + 4 * j;
      out[q] = px;
      out[q + 1] = py;
      const still = j === 0 && this.anchored;
      out[q + 2] = still ? 0 : velocity[0];
      out[q + 3] = still ? 0 : velocity[1];
      if (j + 1 < M) {
        const tension = Math.max(0, (M - 1 - j) * mass * gravity * -uy);
        const length = restLength + (stiffness > 0 ? tension / stiffness : 0);
        px += length * ux;
        py += length * uy;
      }
    }
    if (this.held) {
      out[o + 4 * M] = position[0];
      out[o + 4 * M + 1] = position[1];
    }
    return out;
  }

  /** acc[2j ..] = every particle's acceleration at the state x[xo ..] with input a[ao ..]. */
  private accelerations(x: Float64Array, xo: number, a: Float64Array, ao: number): void {
    const M = this.particles;
    const { acc, b, g, k, rest, c, invMass } = this;
    // Gravity and the god force first (one branch per call, not per particle), then drag if on.
    if (this.forced)
      for (let j = 0; j < 2 * M; j += 2) {
        acc[j] = a[ao + j]!;
        acc[j + 1] = a[ao + j + 1]! - g;
      }
    else
      for (let j = 0; j < 2 * M; j += 2) {
        acc[j] = 0;
        acc[j + 1] = -g;
      }
    if (b !== 0)
      for (let j = 0; j < M; j++) {
        acc[2 * j]! -= b * x[xo + 4 * j + 2]!;
        acc[2 * j + 1]! -= b * x[xo + 4 * j + 3]!;
      }
    for (let s = 0; s + 1 < M; s++) {
      const q = xo + 4 * s;
      const dx = x[q + 4]! - x[q]!,
        dy = x[q + 5]! - x[q + 1]!;
      const L = Math.sqrt(dx * dx + dy * dy);
      if (!(L > 0)) continue;
      const nx = dx / L,
        ny = dy / L;
      const wx = x[q + 6]! - x[q + 2]!,
        wy = x[q + 7]! - x[q + 3]!;
      const f = (k * (L - rest) + c * (nx * wx + ny * wy)) * invMass;
      acc[2 * s]! += f * nx;
      acc[2 * s + 1]! += f * ny;
      acc[2 * s + 2]! -= f * nx;
      acc[2 * s + 3]! -= f * ny;
    }
  }

  /** out[o..] = S(x[xo..], a[ao..]). Alias-safe. Returns out. */
  step(out: Float64Array, o: number, x: Float64Array, xo: number, a: Float64Array, ao: number): Float64Array {
    this.accelerations(x, xo, a, ao);
    const M = this.particles;
    const { acc, dt } = this;
    const first = this.anchored ? 1 : 0;
    if (this.held) {
      const q = 4 * M;
      const hx = x[xo + q]!,
        hy = x[xo + q + 1]!;
      const px = hx + a[ao]!,
        py = hy + a[ao + 1]!;
      const vx = (px - x[xo]!) / dt,
        vy = (py - x[xo + 1]!) / dt;
      out[o] = px;
      out[o + 1] = py;
      out[o + 2] = vx;
      out[o + 3] = vy;
      out[o + q] = hx;
      out[o + q + 1] = hy;
    } else if (this.anchored) {
      out[o] = x[xo]!;
      out[o + 1] = x[xo + 1]!;
      out[o + 2] = 0;
      out[o + 3] = 0;
    }
    // One loop per integrator (the branch out of the hot loop); each reads a particle before writing it.
    if (this.symplectic)
      for (let j = first; j < M; j++) {
        const q = 4 * j;
        const vx1 = x[xo + q + 2]! + dt * acc[2 * j]!,
          vy1 = x[xo + q + 3]! + dt * acc[2 * j + 1]!;
        out[o + q] = x[xo + q]! + dt * vx1;
        out[o + q + 1] = x[xo + q + 1]! + dt * vy1;
        out[o + q + 2] = vx1;
        out[o + q + 3] = vy1;
      }
    else
      for (let j = first; j < M; j++) {
        const q = 4 * j;
        const vx = x[xo + q + 2]!,
          vy = x[xo + q + 3]!;
        out[o + q] = x[xo + q]! + dt * vx;
        out[o + q + 1] = x[xo + q + 1]! + dt * vy;
        out[o + q + 2] = vx + dt * acc[2 * j]!;
        out[o + q + 3] = vy + dt * acc[2 * j + 1]!;
      }
    return out;
  }

  /** acc (as scratch) = the tangent of every acceleration at state x for the state tangent dx, input tangent da. */
  private accelerationTangents(
    x: Float64Array,
    xo: number,
    dx: Float64Array,
    dxo: number,
    da: Float64Array | null,
    dao: number,
  ): void {
    const M = this.particles;
    const { acc, b, k, rest, c, invMass } = this;
    const forcedInput = this.forced && da !== null;
    for (let j = 0; j < M; j++) {
      const q = dxo + 4 * j;
      let ax = -b * dx[q + 2]!,
        ay = -b * dx[q + 3]!;
      if (forcedInput) {
        ax += da[dao + 2 * j]!;
        ay += da[dao + 2 * j + 1]!;
      }
      acc[2 * j] = ax;
      acc[2 * j + 1] = ay;
    }
    for (let s = 0; s + 1 < M; s++) {
      const q = xo + 4 * s;
      const ddx0 = x[q + 4]! - x[q]!,
        ddy0 = x[q + 5]! - x[q + 1]!;
      const L = Math.sqrt(ddx0 * ddx0 + ddy0 * ddy0);
      if (!(L > 0)) continue;
      const nx = ddx0 / L,
        ny = ddy0 / L;
      const r = dxo + 4 * s;
      const ddx = dx[r + 4]! - dx[r]!,
        ddy = dx[r + 5]! - dx[r + 1]!;
      const dwx = dx[r + 6]! - dx[r + 2]!,
        dwy = dx[r + 7]! - dx[r + 3]!;
      const nDd = nx * ddx + ny * ddy;
      const pdx = ddx - nDd * nx,
        pdy = ddy - nDd * ny; // P dd
      const along = 1 - rest / L;
      let fx = k * (nDd * nx + along * pdx),
        fy = k * (nDd * ny + along * pdy);
      if (c !== 0) {
        const wx = x[q + 6]! - x[q + 2]!,
          wy = x[q + 7]! - x[q + 3]!;
        const nW = nx * wx + ny * wy;
        const radial = c * (nx * dwx + ny * dwy + (wx * pdx + wy * pdy) / L);
        const turn = (c * nW) / L;
        fx += radial * nx + turn * pdx;
        fy += radial * ny + turn * pdy;
      }
      fx *= invMass;
      fy *= invMass;
      acc[2 * s]! += fx;
      acc[2 * s + 1]! += fy;
      acc[2 * s + 2]! -= fx;
      acc[2 * s + 3]! -= fy;
    }
  }

  /**
   * Tangent: out[o..] = (dS/dx) dx[dxo..] + (dS/da) da[dao..] at state x[xo..] with input a[ao..]
   * (`da` null: the input does not move). Alias-safe (out may be dx). Returns out.
   */
  stepTangent(
    out: Float64Array,
    o: number,
    x: Float64Array,
    xo: number,
    _a: Float64Array,
    _ao: number,
    dx: Float64Array,
    dxo: number,
    da: Float64Array | null,
    dao: number,
  ): Float64Array {
    // The rope's step is affine in its input (a force or the hand's position), so the Jacobian does not
    // depend on a: only the state x is read.
    this.accelerationTangents(x, xo, dx, dxo, da, dao);
    const M = this.particles;
    const { acc, dt } = this;
    const first = this.anchored ? 1 : 0;
    if (this.held) {
      const q = 4 * M;
      const dhx = dx[dxo + q]!,
        dhy = dx[dxo + q + 1]!;
      let dpx = dhx,
        dpy = dhy;
      if (da !== null) {
        dpx += da[dao]!;
        dpy += da[dao + 1]!;
      }
      const dvx = (dpx - dx[dxo]!) / dt,
        dvy = (dpy - dx[dxo + 1]!) / dt;
      out[o] = dpx;
      out[o + 1] = dpy;
      out[o + 2] = dvx;
      out[o + 3] = dvy;
      out[o + q] = dhx;
      out[o + q + 1] = dhy;
    } else if (this.anchored) {
      out[o] = dx[dxo]!;
      out[o + 1] = dx[dxo + 1]!;
      out[o + 2] = 0;
      out[o + 3] = 0;
    }
    for (let j = first; j < M; j++) {
      const q = 4 * j;
      const dpx = dx[dxo + q]!,
        dpy = dx[dxo + q + 1]!,
        dvx = dx[dxo + q + 2]!,
        dvy = dx[dxo + q + 3]!;
      const dvx1 = dvx + dt * acc[2 * j]!,
        dvy1 = dvy + dt * acc[2 * j + 1]!;
      if (this.symplectic) {
        out[o + q] = dpx + dt * dvx1;
        out[o + q + 1] = dpy + dt * dvy1;
      } else {
        out[o + q] = dpx + dt * dvx;
        out[o + q + 1] = dpy + dt * dvy;
      }
      out[o + q + 2] = dvx1;
      out[o + q + 3] = dvy1;
    }
    return out;
  }

  /**
   * Adjoint: outL[lo..] = (dS/dx)^T l[lio..] and, when outA is given, outA[oa..] = (dS/da)^T l[lio..],
   * at state x[xo..]. Alias-safe (outL may be l). Order: (1) each particle's own update transposed,
   * which gives the adjoint of its acceleration (kept in scratch) and its own share of outL; (2) the
   * accelerations' dependence on the state transposed (drag, then the springs), added to outL.
   */
  stepAdjoint(
    outL: Float64Array,
    lo: number,
    outA: Float64Array | null,
    oa: number,
    x: Float64Array,
    xo: number,
    _a: Float64Array,
    _ao: number,
    l: Float64Array,
    lio: number,
  ): void {
    const M = this.particles;
    const { acc: lacc, dt, b, k, rest, c, invMass } = this;
    const first = this.anchored ? 1 : 0;
    if (this.held) {
      // p0' = A + a, v0' = (A + a - p0) / dt, A' = A.
      const q = 4 * M;
      const lp0x = l[lio]!,
        lp0y = l[lio + 1]!;
      const lv0x = l[lio + 2]! / dt,
        lv0y = l[lio + 3]! / dt;
      const hx = lp0x + lv0x,
        hy = lp0y + lv0y;
      outL[lo + q] = l[lio + q]! + hx;
      outL[lo + q + 1] = l[lio + q + 1]! + hy;
      if (outA !== null) {
        outA[oa] = hx;
        outA[oa + 1] = hy;
      }
      outL[lo] = -lv0x;
      outL[lo + 1] = -lv0y;
      outL[lo + 2] = 0;
      outL[lo + 3] = 0;
      lacc[0] = 0;
      lacc[1] = 0;
    } else if (this.anchored) {
      outL[lo] = l[lio]!;
      outL[lo + 1] = l[lio + 1]!;
      outL[lo + 2] = 0;
      outL[lo + 3] = 0;
      lacc[0] = 0;
      lacc[1] = 0;
    }
    // symplectic: v' = v + dt acc, p' = p + dt v'  =>  vbar = lv + dt lp (= t), accbar = dt t.
    // explicit:   p' = p + dt v,  v' = v + dt acc  =>  vbar = lv + dt lp (= t), accbar = dt lv.
    // (One loop per integrator: the branch out of the hot loop.)
    if (this.symplectic)
      for (let j = first; j < M; j++) {
        const q = 4 * j;
        const lpx = l[lio + q]!,
          lpy = l[lio + q + 1]!;
        const tx = l[lio + q + 2]! + dt * lpx,
          ty = l[lio + q + 3]! + dt * lpy;
        outL[lo + q] = lpx;
        outL[lo + q + 1] = lpy;
        outL[lo + q + 2] = tx;
        outL[lo + q + 3] = ty;
        lacc[2 * j] = dt * tx;
        lacc[2 * j + 1] = dt * ty;
      }
    else
      for (let j = first; j < M; j++) {
        const q = 4 * j;
        const lpx = l[lio + q]!,
          lpy = l[lio + q + 1]!,
          lvx = l[lio + q + 2]!,
          lvy = l[lio + q + 3]!;
        outL[lo + q] = lpx;
        outL[lo + q + 1] = lpy;
        outL[lo + q + 2] = lvx + dt * lpx;
        outL[lo + q + 3] = lvy + dt * lpy;
        lacc[2 * j] = dt * lvx;
        lacc[2 * j + 1] = dt * lvy;
      }
    // acc_j = -b v_j + f_j + ...: the drag (when on) and the god force.
    if (b !== 0)
      for (let j = first; j < M; j++) {
        const q = 4 * j;
        outL[lo + q + 2]! -= b * lacc[2 * j]!;
        outL[lo + q + 3]! -= b * lacc[2 * j + 1]!;
      }
    if (outA !== null && this.forced) {
      for (let j = 0; j < 2 * M; j++) outA[oa + j] = lacc[j]!;
    }
    // Springs: F_s enters acc_s with +1/m and acc_{s+1} with -1/m, so its adjoint is
    // mu = (accbar_s - accbar_{s+1}) / m; F depends on d = p_{s+1} - p_s and w = v_{s+1} - v_s.
    for (let s = 0; s + 1 < M; s++) {
      const q = xo + 4 * s;
      const dx = x[q + 4]! - x[q]!,
        dy = x[q + 5]! - x[q + 1]!;
      const L = Math.sqrt(dx * dx + dy * dy);
      if (!(L > 0)) continue;
      const nx = dx / L,
        ny = dy / L;
      const mx = (lacc[2 * s]! - lacc[2 * s + 2]!) * invMass,
        my = (lacc[2 * s + 1]! - lacc[2 * s + 3]!) * invMass;
      const nMu = nx * mx + ny * my;
      const pmx = mx - nMu * nx,
        pmy = my - nMu * ny; // P mu
      const along = 1 - rest / L;
      let bx = k * (nMu * nx + along * pmx),
        by = k * (nMu * ny + along * pmy);
      const r = lo + 4 * s;
      if (c !== 0) {
        const wx = x[q + 6]! - x[q + 2]!,
          wy = x[q + 7]! - x[q + 3]!;
        const nW = nx * wx + ny * wy;
        const pwx = wx - nW * nx,
          pwy = wy - nW * ny; // P w
        const cl = c / L;
        bx += cl * (nMu * pwx + nW * pmx);
        by += cl * (nMu * pwy + nW * pmy);
        const wbx = c * nMu * nx,
          wby = c * nMu * ny;
        outL[r + 6]! += wbx;
        outL[r + 7]! += wby;
        outL[r + 2]! -= wbx;
        outL[r + 3]! -= wby;
      }
      outL[r + 4]! += bx;
      outL[r + 5]! += by;
      outL[r]! -= bx;
      outL[r + 1]! -= by;
    }
  }

  /** Steps from..to-1 in place: x_{i+1} = S(x_i, a_i), a_i = inputs[io + stride i ..]. */
  simulateSweep(
    x: Float64Array,
    from: number,
    to: number,
    inputs: Float64Array,
    io: number,
    stride: number,
  ): void {
    const nx = this.nx;
    for (let i = from; i < to; i++) this.step(x, nx * (i + 1), x, nx * i, inputs, io + stride * i);
  }

  /** One tangent carried in place at dx[o..] over steps from..to-1; da_i = da[dao + na i ..] or none. */
  tangentSweep(
    dx: Float64Array,
    o: number,
    x: Float64Array,
    inputs: Float64Array,
    io: number,
    stride: number,
    from: number,
    to: number,
    da: Float64Array | null,
    dao: number,
  ): void {
    const { nx, na } = this;
    for (let i = from; i < to; i++)
      this.stepTangent(dx, o, x, nx * i, inputs, io + stride * i, dx, o, da, dao + na * i);
  }

  /**
   * Backwards over steps to-1 .. from, in place at l[lo..]: l <- (dS/dx_i)^T l, and
   * outA[oa + na i ..] = (dS/da_i)^T l_{i+1} when outA is given.
   */
  adjointSweep(
    l: Float64Array,
    lo: number,
    outA: Float64Array | null,
    oa: number,
    x: Float64Array,
    inputs: Float64Array,
    io: number,
    stride: number,
    from: number,
    to: number,
  ): void {
    const { nx, na } = this;
    for (let i = to - 1; i >= from; i--)
      this.stepAdjoint(l, lo, outA, oa + na * i, x, nx * i, inputs, io + stride * i, l, lo);
  }

  /** S for the chosen integrator (a property of the parameters, not of the trajectory; see the header). */
  stabilityNumber(_x: Float64Array, _steps: number): number {
    return ropeStabilityNumber(this.constants, this.dt);
  }

  /**
   * The rope's mechanical energy in J: kinetic sum m |v|^2 / 2, spring sum k (L - l)^2 / 2,
   * gravity sum m g y, at the state x[xo..]. Conserved by the undamped, unforced, free or pinned rope
   * up to the integrator's error (the tests bound symplectic Euler's drift).
   */
  energy(x: Float64Array, xo: number): number {
    const M = this.particles;
    const { mass } = this.constants;
    let e = 0;
    for (let j = 0; j < M; j++) {
      const q = xo + 4 * j;
      const vx = x[q + 2]!,
        vy = x[q + 3]!;
      e += 0.5 * mass * (vx * vx + vy * vy) + mass * this.g * x[q + 1]!;
      if (j + 1 < M) {
        const L = Math.hypot(x[q + 4]! - x[q]!, x[q + 5]! - x[q + 1]!);
        e += 0.5 * this.k * (L - this.rest) ** 2;
      }
    }
    return e;
  }
}

/** The rope's kernels (src/core/systems/physics.ts). */
export const ROPE_PHYSICS: SystemPhysics = {
  id: 'rope',
  compile(setup: ModelSetup): RopeModel {
    return new RopeModel(ropeConstants(setup.params), setup.dt, setup.controls);
  },
};
