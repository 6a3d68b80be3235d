/**
 * FROZEN COPY (for bench/core.bench.ts only): the point-mass kernels exactly as they were before the
 * System seam (commit 46698a4, src/core/pointMass.ts), so the bench can time the point mass through
 * the Model interface against today's kernels, interleaved. Do not edit the kept code (its arithmetic
 * is the reference) or import from src.
 *
 * The 2D point-mass model: a projectile under gravity, with optional quadratic air drag in a
 * constant wind and a per-step "god force" (an acceleration the controls may set).
 *
 * State  x = [x, y, xdot, ydot]        (m, m, m/s, m/s), NX = 4, flat stride 4.
 * Input  a = [ax, ay]                  (m/s^2) added to the acceleration during one step, NA = 2.
 *
 * One explicit-Euler step, exactly as the lecture writes it (position advances with the OLD velocity):
 *   r      = v - w                      velocity relative to the wind
 *   acc    = [0, -g] - c |r| r + a      gravity, quadratic drag, god force
 *   p'     = p + dt v
 *   v'     = v + dt acc
 * With c = 0 and a = 0 this is the lecture's x_{i+1} = x_i + [xdot dt, ydot dt, 0, -9.8 dt].
 *
 * Only the three sweeps the bench times are kept (the per-step kernels, `step`, `stepTangent`,
 * `stepAdjoint` and the Jacobians, were never timed; src/core/systems/pointMass/model.ts has today's,
 * each beside its derivative): `simulateSweep`, `tangentSweep` and `adjointSweep` run the step, its
 * tangent and its adjoint over a stretch of steps with the state in locals. All are allocation-free.
 *
 * The drag Jacobian: d(-c|r|r)/dr = -c (|r| I + r r^T / |r|). Its limit at r = 0 is the zero matrix
 * (each entry is bounded by 2c|r|), so at zero relative velocity we use 0, which is exact.
 */

/** State size: x, y, xdot, ydot. */
export const NX = 4;
/** Per-step input size: the god force's two acceleration components. */
export const NA = 2;

/** Physical parameters of the point-mass model. */
export interface PointMassParams {
  /** Timestep in s (> 0). */
  readonly dt: number;
  /** Gravitational acceleration in m/s^2, pointing down (-y) when positive. */
  readonly gravity: number;
  /** Quadratic drag coefficient c in 1/m (acceleration = -c |v - w| (v - w)); 0 turns drag off. */
  readonly drag: number;
  /** Constant wind velocity [wx, wy] in m/s. */
  readonly wind: readonly [number, number];
}

/**
 * The model as the solvers see it. Implementations keep the parameters in fields so the hot loops call
 * monomorphic methods on one object.
 */
export class PointMass2D {
  readonly nx = NX;
  readonly na = NA;
  readonly dt: number;
  readonly gravity: number;
  readonly drag: number;
  readonly windX: number;
  readonly windY: number;

  constructor(params: PointMassParams) {
    this.dt = params.dt;
    this.gravity = params.gravity;
    this.drag = params.drag;
    this.windX = params.wind[0];
    this.windY = params.wind[1];
  }

  /**
   * Simulates steps from..to-1 in place: x_{i+1} = S(x_i, a_i) with a_i = inputs[io + stride * i ..].
   * The old per-step arithmetic in one loop with the state in locals (the per-step call is what a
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
    const dt = this.dt,
      g = this.gravity,
      c = this.drag,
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
      if (c !== 0) {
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

  /**
   * Backward sweep over steps to-1 down to from: l <- (dS/dx_i)^T l, and, when outA is given,
   * outA[ao + 2i ..] = (dS/da_i)^T l_{i+1}. On entry l[lo..] holds the adjoint of x_to, on exit that of
   * x_from (before step `from`'s own objective terms are added), with the adjoint in locals.
   */
  adjointSweep(
    l: Float64Array,
    lo: number,
    outA: Float64Array | null,
    ao: number,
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
        outA[ao + NA * i] = dt * lvx;
        outA[ao + NA * i + 1] = dt * lvy;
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
   * Forward sweep of one tangent over steps from..to-1: dx <- (dS/dx_i) dx + (dS/da_i) da_i, in place
   * at dx[o..o+3], with da_i = da[dao + 2i ..] (per-step input directions, stride 2) or none when da
   * is null, with the tangent in locals. Sensitivity columns are
   * independent, so the solvers sweep them one after another.
   */
  tangentSweep(
    dx: Float64Array,
    o: number,
    x: Float64Array,
    from: number,
    to: number,
    da: Float64Array | null = null,
    dao = 0,
  ): void {
    const dt = this.dt,
      c = this.drag,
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
}
