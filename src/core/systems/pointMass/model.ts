/**
 * The point mass's kernels: `PointMass2D`, the compiled Model (one explicit-Euler step beside its
 * tangent and adjoint; the maths is in pointMass.ts's head), and `POINT_MASS_PHYSICS`, which
 * src/core/systems/physics.ts lists. Apart from the description (pointMass.ts) so that the page's
 * own script, which never simulates, does not carry them; this file imports the description, never
 * the other way round.
 */
import type { BodyLayout, Model, ModelSetup, SystemPhysics } from '../../system.ts';
import { BALL_BODIES, NA, NX } from './pointMass.ts';
import type { PointMassParams } from './pointMass.ts';

/**
 * The model as the solvers see it. Implementations keep the parameters in fields so the hot loops call
 * monomorphic methods on one object.
 */
export class PointMass2D implements Model {
  readonly nx = NX;
  readonly na = NA;
  readonly bodies: readonly BodyLayout[] = BALL_BODIES;
  readonly defaultBody = 0;
  /** The initial velocity (x_0 components 2, 3) is what 'initial-velocity' controls free. */
  readonly velocityIndices = Int32Array.of(2, 3);
  /** What stabilityNumber measures: c |v - w| dt (see stabilityNumber). */
  readonly stabilityLabel = 'c·|v − w|·dt';
  readonly dt: number;
  /** Drag, the one nonlinear term: '' without it (positions are then affine in u). */
  get nonlinearity(): string {
    return this.drag === 0 ? '' : 'drag: its force c·|v − w|·(v − w) grows with the square of the speed';
  }
  readonly gravity: number;
  readonly drag: number;
  readonly windX: number;
  readonly windY: number;

  /** Without drag the step is affine in x and a, so the arc is affine in u (the prediction is exact). */
  get linearInControls(): boolean {
    return this.drag === 0;
  }

  constructor(params: PointMassParams) {
    this.dt = params.dt;
    this.gravity = params.gravity;
    this.drag = params.drag;
    this.windX = params.wind[0];
    this.windY = params.wind[1];
  }

  /** out[o..o+3] = x_0 = [position, velocity] (controls then overwrite the velocity when free). */
  initialState(
    out: Float64Array,
    o: number,
    position: readonly [number, number],
    velocity: readonly [number, number],
  ): Float64Array {
    out[o] = position[0];
    out[o + 1] = position[1];
    out[o + 2] = velocity[0];
    out[o + 3] = velocity[1];
    return out;
  }

  /** out[o..o+3] = S(x[xo..xo+3], a[ao..ao+1]). Alias-safe. Returns out. */
  step(out: Float64Array, o: number, x: Float64Array, xo: number, a: Float64Array, ao: number): Float64Array {
    const px = x[xo]!,
      py = x[xo + 1]!,
      vx = x[xo + 2]!,
      vy = x[xo + 3]!;
    const ax = a[ao]!,
      ay = a[ao + 1]!;
    const dt = this.dt;
    let accX = ax;
    let accY = ay - this.gravity;
    const c = this.drag;
    if (c !== 0) {
      const rx = vx - this.windX,
        ry = vy - this.windY;
      const s = Math.sqrt(rx * rx + ry * ry);
      accX -= c * s * rx;
      accY -= c * s * ry;
    }
    out[o] = px + dt * vx;
    out[o + 1] = py + dt * vy;
    out[o + 2] = vx + dt * accX;
    out[o + 3] = vy + dt * accY;
    return out;
  }

  /**
   * out (4x4, row-major, out[r*4 + c] = dS_r/dx_c) = dS/dx at state x. Returns out.
   *   [[1, 0, dt, 0], [0, 1, 0, dt], [0, 0, 1 + dt Dxx, dt Dxy], [0, 0, dt Dyx, 1 + dt Dyy]]
   * with D = -c (|r| I + r r^T / |r|) the drag Jacobian (0 when c = 0 or r = 0).
   */
  stepJacobianX(out: Float64Array, x: Float64Array, xo: number): Float64Array {
    const dt = this.dt;
    const d = this.dragJacobian(x[xo + 2]!, x[xo + 3]!);
    out.fill(0, 0, 16);
    out[0] = 1;
    out[2] = dt;
    out[5] = 1;
    out[7] = dt;
    out[10] = 1 + dt * d.xx;
    out[11] = dt * d.xy;
    out[14] = dt * d.xy;
    out[15] = 1 + dt * d.yy;
    return out;
  }

  /** out (4x2, row-major, out[r*2 + c] = dS_r/da_c) = dS/da: the force enters the velocity only. */
  stepJacobianU(out: Float64Array): Float64Array {
    out.fill(0, 0, 8);
    out[4] = this.dt;
    out[7] = this.dt;
    return out;
  }

  /**
   * Forward tangent: out = (dS/dx) dx + (dS/da) da at state x (input a[ao..], which dS/dx does not
   * depend on). `da` may be null (the input does not depend on this control). Alias-safe (out may be
   * dx). Returns out.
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
    const dt = this.dt;
    const dpx = dx[dxo]!,
      dpy = dx[dxo + 1]!,
      dvx = dx[dxo + 2]!,
      dvy = dx[dxo + 3]!;
    let dAccX = 0,
      dAccY = 0;
    if (da !== null) {
      dAccX = da[dao]!;
      dAccY = da[dao + 1]!;
    }
    const c = this.drag;
    if (c !== 0) {
      const rx = x[xo + 2]! - this.windX,
        ry = x[xo + 3]! - this.windY;
      const s = Math.sqrt(rx * rx + ry * ry);
      if (s > 0) {
        // D dv with D = -c (s I + r r^T / s)
        const rDotDv = (rx * dvx + ry * dvy) / s;
        dAccX -= c * (s * dvx + rx * rDotDv);
        dAccY -= c * (s * dvy + ry * rDotDv);
      }
    }
    out[o] = dpx + dt * dvx;
    out[o + 1] = dpy + dt * dvy;
    out[o + 2] = dvx + dt * dAccX;
    out[o + 3] = dvy + dt * dAccY;
    return out;
  }

  /**
   * Reverse (adjoint) product at state x: outL = (dS/dx)^T l and outA = (dS/da)^T l, for the adjoint
   * l of the next state, at state x with input a[ao..] (unused: the Jacobians do not depend on it).
   * `outA` may be null when the inputs are not controls. Alias-safe (outL may be l).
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
    const dt = this.dt;
    const lpx = l[lio]!,
      lpy = l[lio + 1]!,
      lvx = l[lio + 2]!,
      lvy = l[lio + 3]!;
    let gvx = lvx + dt * lpx;
    let gvy = lvy + dt * lpy;
    const c = this.drag;
    if (c !== 0) {
      const rx = x[xo + 2]! - this.windX,
        ry = x[xo + 3]! - this.windY;
      const s = Math.sqrt(rx * rx + ry * ry);
      if (s > 0) {
        // D is symmetric, so D^T (dt lv) = D (dt lv).
        const qx = dt * lvx,
          qy = dt * lvy;
        const rDotQ = (rx * qx + ry * qy) / s;
        gvx -= c * (s * qx + rx * rDotQ);
        gvy -= c * (s * qy + ry * rDotQ);
      }
    }
    outL[lo] = lpx;
    outL[lo + 1] = lpy;
    outL[lo + 2] = gvx;
    outL[lo + 3] = gvy;
    if (outA !== null) {
      outA[oa] = dt * lvx;
      outA[oa + 1] = dt * lvy;
    }
  }

  /**
   * Simulates steps from..to-1 in place: x_{i+1} = S(x_i, a_i) with a_i = inputs[io + stride * i ..].
   * The same arithmetic as `step`, in one loop with the state in locals (the per-step call is what a
   * hand-written loop saves; this is that loop). stride 0 with a zero input means no god forces.
   */
  simulateSweep(
    x: Float64Array,
    from: number,
    to: number,
    inputs: Float64Array,
    io: number,
    stride: number,
  ): void {
    // Without drag, a loop of its own in a function of its own: a drag test inside the loop (never
    // taken) or a second loop sharing these locals makes it much slower (bench/core.bench.ts),
    // and this loop is most of the lecture's iteration. The drag loop has a function of its own too, so
    // this one is a small dispatcher that V8 inlines into the solver's driver (it did not inline the
    // 366-byte function with both, which cost a call per sweep: 9 steps in the lecture).
    if (this.drag === 0) this.simulateSweepNoDrag(x, from, to, inputs, io, stride);
    else this.simulateSweepDrag(x, from, to, inputs, io, stride);
  }

  /** simulateSweep with drag (c > 0). */
  private simulateSweepDrag(
    x: Float64Array,
    from: number,
    to: number,
    inputs: Float64Array,
    io: number,
    stride: number,
  ): void {
    const c = this.drag;
    const dt = this.dt,
      g = this.gravity,
      wx = this.windX,
      wy = this.windY;
    let o = NX * from;
    let px = x[o]!,
      py = x[o + 1]!,
      vx = x[o + 2]!,
      vy = x[o + 3]!;
    let a = io + stride * from;
    for (let i = from; i < to; i++) {
      let accX = inputs[a]!;
      let accY = inputs[a + 1]! - g;
      {
        const rx = vx - wx,
          ry = vy - wy;
        const sp = Math.sqrt(rx * rx + ry * ry);
        accX -= c * sp * rx;
        accY -= c * sp * ry;
      }
      px += dt * vx;
      py += dt * vy;
      vx += dt * accX;
      vy += dt * accY;
      o += NX;
      a += stride;
      x[o] = px;
      x[o + 1] = py;
      x[o + 2] = vx;
      x[o + 3] = vy;
    }
  }

  /** simulateSweep without drag (c = 0): the same arithmetic, x_{i+1} = x_i + dt [v_i, a_i - g]. */
  private simulateSweepNoDrag(
    x: Float64Array,
    from: number,
    to: number,
    inputs: Float64Array,
    io: number,
    stride: number,
  ): void {
    const dt = this.dt,
      g = this.gravity;
    let o = NX * from;
    let px = x[o]!,
      py = x[o + 1]!,
      vx = x[o + 2]!,
      vy = x[o + 3]!;
    let a = io + stride * from;
    for (let i = from; i < to; i++) {
      const accX = inputs[a]!;
      const accY = inputs[a + 1]! - g;
      px += dt * vx;
      py += dt * vy;
      vx += dt * accX;
      vy += dt * accY;
      o += NX;
      a += stride;
      x[o] = px;
      x[o + 1] = py;
      x[o + 2] = vx;
      x[o + 3] = vy;
    }
  }

  /** tangentSweep without drag and input direction: dp <- dp + dt dv per step, dv constant. */
  private tangentSweepNoDrag(dx: Float64Array, o: number, from: number, to: number): void {
    const dt = this.dt;
    const dvx = dx[o + 2]!,
      dvy = dx[o + 3]!;
    let dpx = dx[o]!,
      dpy = dx[o + 1]!;
    for (let i = from; i < to; i++) {
      dpx += dt * dvx;
      dpy += dt * dvy;
    }
    dx[o] = dpx;
    dx[o + 1] = dpy;
  }

  /**
   * Backward sweep over steps to-1 down to from: l <- (dS/dx_i)^T l, and, when outA is given,
   * outA[oa + 2i ..] = (dS/da_i)^T l_{i+1}. On entry l[lo..] holds the adjoint of x_to, on exit that of
   * x_from (before step `from`'s own objective terms are added). The same maths as `stepAdjoint`,
   * with the adjoint in locals. The inputs (inputs, io, stride) are not read: the Jacobians do not
   * depend on them.
   */
  adjointSweep(
    l: Float64Array,
    lo: number,
    outA: Float64Array | null,
    oa: number,
    x: Float64Array,
    _inputs: Float64Array,
    _io: number,
    _stride: number,
    from: number,
    to: number,
  ): void {
    // Each case in a function of its own, this one a small dispatcher (see simulateSweep).
    if (this.drag === 0) this.adjointSweepNoDrag(l, lo, outA, oa, from, to);
    else this.adjointSweepDrag(l, lo, outA, oa, x, from, to);
  }

  /** adjointSweep with drag (c > 0). */
  private adjointSweepDrag(
    l: Float64Array,
    lo: number,
    outA: Float64Array | null,
    oa: number,
    x: Float64Array,
    from: number,
    to: number,
  ): void {
    const dt = this.dt,
      c = this.drag,
      wx = this.windX,
      wy = this.windY;
    const lpx = l[lo]!,
      lpy = l[lo + 1]!;
    let lvx = l[lo + 2]!,
      lvy = l[lo + 3]!;
    // Position adjoints are constant along the sweep: (dS/dx)^T leaves them unchanged.
    const dpx = dt * lpx,
      dpy = dt * lpy;
    for (let i = to - 1; i >= from; i--) {
      if (outA !== null) {
        outA[oa + NA * i] = dt * lvx;
        outA[oa + NA * i + 1] = dt * lvy;
      }
      let gvx = lvx + dpx;
      let gvy = lvy + dpy;
      if (c !== 0) {
        const o = NX * i;
        const rx = x[o + 2]! - wx,
          ry = x[o + 3]! - wy;
        const sp = Math.sqrt(rx * rx + ry * ry);
        if (sp > 0) {
          const qx = dt * lvx,
            qy = dt * lvy;
          const rDotQ = (rx * qx + ry * qy) / sp;
          gvx -= c * (sp * qx + rx * rDotQ);
          gvy -= c * (sp * qy + ry * rDotQ);
        }
      }
      lvx = gvx;
      lvy = gvy;
    }
    l[lo + 2] = lvx;
    l[lo + 3] = lvy;
  }

  /**
   * adjointSweep without drag: lv <- lv + dt lp per step backwards (the position adjoints lp are
   * constant), writing (dS/da_i)^T l_{i+1} = dt lv_{i+1} into outA when given.
   */
  private adjointSweepNoDrag(
    l: Float64Array,
    lo: number,
    outA: Float64Array | null,
    oa: number,
    from: number,
    to: number,
  ): void {
    const dt = this.dt;
    const dpx = dt * l[lo]!,
      dpy = dt * l[lo + 1]!;
    let lvx = l[lo + 2]!,
      lvy = l[lo + 3]!;
    if (outA !== null) {
      for (let i = to - 1; i >= from; i--) {
        outA[oa + NA * i] = dt * lvx;
        outA[oa + NA * i + 1] = dt * lvy;
        lvx += dpx;
        lvy += dpy;
      }
    } else {
      for (let i = to - 1; i >= from; i--) {
        lvx += dpx;
        lvy += dpy;
      }
    }
    l[lo + 2] = lvx;
    l[lo + 3] = lvy;
  }

  /**
   * Forward sweep of one tangent over steps from..to-1: dx <- (dS/dx_i) dx + (dS/da_i) da_i, in place
   * at dx[o..o+3], with da_i = da[dao + 2i ..] (per-step input directions, stride 2) or none when da
   * is null. The same maths as `stepTangent`, with the tangent in locals. Sensitivity columns are
   * independent, so the solvers sweep them one after another. The inputs (inputs, io, stride) are not
   * read: dS/dx does not depend on them.
   */
  tangentSweep(
    dx: Float64Array,
    o: number,
    x: Float64Array,
    _inputs: Float64Array,
    _io: number,
    _stride: number,
    from: number,
    to: number,
    da: Float64Array | null,
    dao: number,
  ): void {
    // Without drag and input direction the velocity tangent is constant: dp advances by dt dv per
    // step. Each case in a function of its own, as in simulateSweep.
    if (this.drag === 0 && da === null) this.tangentSweepNoDrag(dx, o, from, to);
    else this.tangentSweepGeneral(dx, o, x, from, to, da, dao);
  }

  /** tangentSweep with drag or an input direction (the general case). */
  private tangentSweepGeneral(
    dx: Float64Array,
    o: number,
    x: Float64Array,
    from: number,
    to: number,
    da: Float64Array | null,
    dao: number,
  ): void {
    const c = this.drag;
    const dt = this.dt,
      wx = this.windX,
      wy = this.windY;
    let dpx = dx[o]!,
      dpy = dx[o + 1]!,
      dvx = dx[o + 2]!,
      dvy = dx[o + 3]!;
    for (let i = from; i < to; i++) {
      let dAccX = 0,
        dAccY = 0;
      if (da !== null) {
        dAccX = da[dao + NA * i]!;
        dAccY = da[dao + NA * i + 1]!;
      }
      if (c !== 0) {
        const q = NX * i;
        const rx = x[q + 2]! - wx,
          ry = x[q + 3]! - wy;
        const sp = Math.sqrt(rx * rx + ry * ry);
        if (sp > 0) {
          const rDotDv = (rx * dvx + ry * dvy) / sp;
          dAccX -= c * (sp * dvx + rx * rDotDv);
          dAccY -= c * (sp * dvy + ry * rDotDv);
        }
      }
      dpx += dt * dvx;
      dpy += dt * dvy;
      dvx += dt * dAccX;
      dvy += dt * dAccY;
    }
    dx[o] = dpx;
    dx[o + 1] = dpy;
    dx[o + 2] = dvx;
    dx[o + 3] = dvy;
  }

  /**
   * The largest c |v_i - w| dt over the states x_0..x_{steps-1} of trajectory x: 0 without drag,
   * Infinity once the trajectory holds a non-finite velocity. Explicit Euler multiplies the velocity
   * relative to the wind by about 1 - 2 c |r| dt per step (the drag Jacobian's eigenvalue -2c|r|
   * along r): above 1/2 the velocity overshoots zero each step, above 1 the simulation blows up.
   */
  stabilityNumber(x: Float64Array, steps: number): number {
    if (this.drag === 0) return 0;
    let worst = 0;
    for (let i = 0; i < steps; i++) {
      const rx = x[NX * i + 2]! - this.windX;
      const ry = x[NX * i + 3]! - this.windY;
      const v = this.drag * Math.sqrt(rx * rx + ry * ry) * this.dt;
      if (!Number.isFinite(v)) return Infinity; // the simulation already blew up
      if (v > worst) worst = v;
    }
    return worst;
  }

  /** Entries of the (symmetric) drag Jacobian D = -c (|r| I + r r^T/|r|) at velocity v. */
  private dragJacobian(vx: number, vy: number): { xx: number; xy: number; yy: number } {
    const c = this.drag;
    const rx = vx - this.windX,
      ry = vy - this.windY;
    const s = Math.sqrt(rx * rx + ry * ry);
    if (c === 0 || s === 0) return { xx: 0, xy: 0, yy: 0 };
    return { xx: -c * (s + (rx * rx) / s), xy: -c * ((rx * ry) / s), yy: -c * (s + (ry * ry) / s) };
  }
}

/** The point mass's kernels (src/core/systems/physics.ts). */
export const POINT_MASS_PHYSICS: SystemPhysics = {
  id: 'point-mass',
  compile(setup: ModelSetup): PointMass2D {
    const { gravity, drag, wind } = setup.params;
    if (typeof gravity !== 'number' || typeof drag !== 'number' || !Array.isArray(wind))
      throw new TypeError('point-mass: params must hold gravity, drag (numbers) and wind (a pair)');
    const w = wind as readonly [number, number];
    return new PointMass2D({ dt: setup.dt, gravity, drag, wind: [w[0], w[1]] });
  },
};
