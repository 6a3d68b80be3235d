/**
 * The bouncing ball's kernels: `BouncingBall`, the compiled Model (time-of-impact contacts, the tape
 * of one step's contacts, each kernel beside its tangent and adjoint; the maths is in bounce.ts's
 * head), and `BOUNCE_PHYSICS`, which src/core/systems/physics.ts lists. Apart from the description
 * (bounce.ts) so that the page's own script, which never simulates, does not carry them.
 */
import type { Contact, Model, ModelSetup, SystemPhysics } from '../../system.ts';
import type { BounceSettings } from './bounce.ts';
import {
  FLOOR,
  LEDGE,
  LEDGE_LEFT_SIDE,
  LEDGE_RIGHT_SIDE,
  LEFT_WALL,
  MAX_CONTACTS,
  RIGHT_WALL,
  SURFACE_NAMES,
  isVertical,
  settingsFrom,
} from './bounce.ts';

/**
 * Tape layout: one record of TAPE_STRIDE numbers per contact of the step being replayed, describing
 * the stretch that ends at that contact and the contact itself.
 */
const T = 0, // the stretch's length: time from its start to the impact, s
  T_ABS = 1, // time of the impact since the step's start, s
  AXIS = 2, // the normal's axis: 0 (x: walls, the ledge's sides) or 1 (y: floor, the ledge's top)
  VX = 3, // the stretch's velocity, m/s
  VY = 4,
  AX = 5, // the stretch's acceleration, m/s²
  AY = 6,
  DXX = 7, // the drag Jacobian dA/dv at the stretch's velocity, 1/s
  DXY = 8,
  DYY = 9,
  UCX = 10, // velocity at impact, before the reflection, m/s
  UCY = 11,
  JNN = 12, // d v_n+ / d v_n: -e, or 1 when the ball only touched (already moving out)
  JTN = 13, // d v_t+ / d v_n of the reflection (friction while sliding)
  JTT = 14, // d v_t+ / d v_t: 1 sliding (or no friction), 0 sticking
  SURF = 15, // surface code
  QCX = 16, // where, m
  QCY = 17;
const TAPE_STRIDE = 18;

/** Indices into BouncingBall.scalars. */
const S_DT = 0, // s
  S_FLOOR = 1, // m
  S_GRAVITY = 2, // m/s²
  S_DRAG = 3, // 1/m
  S_LEFT_WALL = 4, // m
  S_RIGHT_WALL = 5,
  S_LEDGE_TOP = 6,
  S_LEDGE_LEFT = 7,
  S_LEDGE_RIGHT = 8,
  S_COUNT = 9;

/** A compiled bouncing ball: parameters in fields, one contact tape, the kernels. */
export class BouncingBall implements Model {
  readonly nx = 4;
  readonly na = 2;
  readonly bodies = [{ name: 'ball', x: 0, y: 1, vx: 2, vy: 3 }] as const;
  readonly defaultBody = 0;
  readonly velocityIndices = Int32Array.of(2, 3);
  readonly stabilityLabel = 'c·|v−w|·dt';
  readonly nonlinearity = 'the contacts: when and where the ball bounces moves with the controls';

  readonly dt: number;
  readonly gravity: number;
  readonly drag: number;
  readonly windX: number;
  readonly windY: number;
  readonly toi: boolean;
  readonly restitution: number;
  readonly friction: number;
  readonly floor: number;
  readonly hasLeftWall: boolean;
  readonly leftWall: number;
  readonly hasRightWall: boolean;
  readonly rightWall: number;
  readonly hasLedge: boolean;
  readonly ledgeHeight: number;
  readonly ledgeLeft: number;
  readonly ledgeRight: number;

  // The replayed step, written by `replay` and read by the derivative kernels (reused, never shared
  // across calls). The tape holds the step's contacts; the fields below its last stretch.
  private readonly tape = new Float64Array(TAPE_STRIDE * MAX_CONTACTS);
  /** Contacts in the replayed step. */
  private nContacts = 0;
  /** Whether the replayed step hit MAX_CONTACTS with a further contact ahead (the ball rests). */
  private capped = false;
  /** The time of `earliestContact`'s contact into its stretch, s. */
  private hitT = 0;
  /** The current stretch's acceleration A (m/s²) and drag Jacobian D = dA/dv (symmetric, 1/s). */
  private accX = 0;
  private accY = 0;
  private dXX = 0;
  private dXY = 0;
  private dYY = 0;
  /** The last stretch: its length (s) and velocity (m/s). */
  private lastH = 0;
  private lastVX = 0;
  private lastVY = 0;
  /** The replayed step's result [x', y', vx', vy']. */
  private readonly next = new Float64Array(4);
  /** Time of impact: the sweeps may take steps that meet no surface as plain Euler (`free`). */
  private readonly fastPath: boolean;
  /** Whether `free` has more to test than the floor (walls, the ledge). */
  private readonly moreSurfaces: boolean;
  /**
   * The numbers the sweeps' loops and `free` read, at the S_* indices. The readonly number fields
   * above are declared without a value, so (ES2022 class fields) each starts as undefined and V8
   * stores the number later assigned to it tagged; a loop that read such a field into a local still
   * unboxed it at every use in every step (bench/bounce.bench.ts).
   * Read from a Float64Array, the local is an unboxed double.
   */
  private readonly scalars: Float64Array;

  constructor(s: BounceSettings) {
    this.dt = s.dt;
    this.gravity = s.gravity;
    this.drag = s.drag;
    this.windX = s.wind[0];
    this.windY = s.wind[1];
    this.toi = s.contact === 'toi';
    this.restitution = s.restitution;
    this.friction = s.friction;
    this.floor = s.floor;
    this.hasLeftWall = s.walls === 'left' || s.walls === 'both';
    this.leftWall = s.leftWall;
    this.hasRightWall = s.walls === 'right' || s.walls === 'both';
    this.rightWall = s.rightWall;
    this.hasLedge = s.ledge === 'on';
    this.ledgeHeight = s.ledgeHeight;
    this.ledgeLeft = s.ledgeLeft;
    this.ledgeRight = s.ledgeLeft + s.ledgeWidth;
    this.fastPath = this.toi;
    this.moreSurfaces = this.hasLeftWall || this.hasRightWall || this.hasLedge;
    const scalars = new Float64Array(S_COUNT);
    scalars[S_DT] = s.dt;
    scalars[S_FLOOR] = s.floor;
    scalars[S_GRAVITY] = s.gravity;
    scalars[S_DRAG] = s.drag;
    scalars[S_LEFT_WALL] = s.leftWall;
    scalars[S_RIGHT_WALL] = s.rightWall;
    scalars[S_LEDGE_TOP] = s.ledgeHeight;
    scalars[S_LEDGE_LEFT] = s.ledgeLeft;
    scalars[S_LEDGE_RIGHT] = this.ledgeRight;
    this.scalars = scalars;
  }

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

  // ---------------------------------------------------------------------------------------------
  // The step, replayed into the tape
  // ---------------------------------------------------------------------------------------------

  /**
   * Sets A = [ax, ay - g] - c |r| r (r = v - w) and its Jacobian D = -c (|r| I + r rᵀ / |r|) (0 at
   * r = 0, its limit) in the fields.
   */
  private acceleration(vx: number, vy: number, ax: number, ay: number): void {
    let accX = ax,
      accY = ay - this.gravity;
    let dXX = 0,
      dXY = 0,
      dYY = 0;
    const c = this.drag;
    if (c !== 0) {
      const rx = vx - this.windX,
        ry = vy - this.windY;
      const s = Math.sqrt(rx * rx + ry * ry);
      accX -= c * s * rx;
      accY -= c * s * ry;
      if (s > 0) {
        dXX = -c * (s + (rx * rx) / s);
        dXY = -c * ((rx * ry) / s);
        dYY = -c * (s + (ry * ry) / s);
      }
    }
    this.accX = accX;
    this.accY = accY;
    this.dXX = dXX;
    this.dXY = dXY;
    this.dYY = dYY;
  }

  /**
   * The reflection C at a contact with normal axis `axis` and normal sign `sign` (+1: the free side is
   * towards +axis), of the velocity (vx, vy) at impact: the Jacobian into the tape record at r and the
   * velocity after into lastVX, lastVY (see the header).
   */
  private reflect(r: number, axis: number, sign: number, vx: number, vy: number): void {
    const tape = this.tape;
    const e = this.restitution,
      mu = this.friction;
    const vn = axis === 0 ? vx : vy;
    let vt = axis === 0 ? vy : vx;
    let jnn = -e,
      jtn = 0,
      jtt = 1;
    let vnAfter = -e * vn;
    if (sign * vn >= 0) {
      // Already moving out (the acceleration turned it before the impact): it only touched.
      jnn = 1;
      vnAfter = vn;
    } else if (mu !== 0) {
      const limit = mu * (1 + e) * Math.abs(vn);
      if (Math.abs(vt) > limit) {
        const sgnT = vt > 0 ? 1 : -1;
        vt -= sgnT * limit;
        jtn = -sgnT * mu * (1 + e) * (vn > 0 ? 1 : -1);
      } else {
        vt = 0;
        jtt = 0;
      }
    }
    tape[r + JNN] = jnn;
    tape[r + JTN] = jtn;
    tape[r + JTT] = jtt;
    if (axis === 0) {
      this.lastVX = vnAfter;
      this.lastVY = vt;
    } else {
      this.lastVX = vt;
      this.lastVY = vnAfter;
    }
  }

  /**
   * Replays one step from (px, py, vx, vy) with input (ax, ay): writes x_{i+1} into `next` and the
   * step's contacts into the tape. The TOI or the naive rule, as the header derives.
   */
  private replay(px: number, py: number, vx: number, vy: number, ax: number, ay: number): void {
    this.acceleration(vx, vy, ax, ay);
    if (this.toi) this.replayToi(px, py, vx, vy, ax, ay);
    else this.replayNaive(px, py, vx, vy);
  }

  /**
   * The time t in [0, h) at which the line f0 + f1 t (f = signed distance to a surface, positive on
   * its free side) reaches 0 moving in (f1 < 0), or -1. A ball on the surface moving in (f0 = 0) hits
   * at t = 0; one already past it (f0 < 0, only by round-off or a start inside) is not stopped.
   */
  private static crossing(f0: number, f1: number, h: number): number {
    if (f1 >= 0 || f0 < 0) return -1;
    const t = -f0 / f1;
    return t < h ? t : -1;
  }

  /**
   * The earliest surface the stretch q + t v reaches within [0, h) (on a tie, the first in the order
   * floor, ledge top, ledge left side, ledge right side, left wall, right wall), or -1; its time into
   * `hitT`.
   */
  private earliestContact(qx: number, qy: number, vx: number, vy: number, h: number): number {
    let best = h,
      surf = -1,
      t = BouncingBall.crossing(qy - this.floor, vy, h);
    if (t >= 0) {
      best = t;
      surf = FLOOR;
    }
    if (this.hasLedge) {
      t = BouncingBall.crossing(qy - this.ledgeHeight, vy, h);
      if (t >= 0 && t < best) {
        const xc = qx + t * vx;
        if (xc >= this.ledgeLeft && xc <= this.ledgeRight) {
          best = t;
          surf = LEDGE;
        }
      }
      // Its sides, over heights floor..top at the moment of contact.
      for (let side = LEDGE_LEFT_SIDE; side <= LEDGE_RIGHT_SIDE; side++) {
        t =
          side === LEDGE_LEFT_SIDE
            ? BouncingBall.crossing(this.ledgeLeft - qx, -vx, h)
            : BouncingBall.crossing(qx - this.ledgeRight, vx, h);
        if (t >= 0 && t < best) {
          const yc = qy + t * vy;
          if (yc >= this.floor && yc <= this.ledgeHeight) {
            best = t;
            surf = side;
          }
        }
      }
    }
    if (this.hasLeftWall) {
      t = BouncingBall.crossing(qx - this.leftWall, vx, h);
      if (t >= 0 && t < best) {
        best = t;
        surf = LEFT_WALL;
      }
    }
    if (this.hasRightWall) {
      t = BouncingBall.crossing(this.rightWall - qx, -vx, h);
      if (t >= 0 && t < best) {
        best = t;
        surf = RIGHT_WALL;
      }
    }
    this.hitT = best;
    return surf;
  }

  private replayToi(px: number, py: number, vx: number, vy: number, ax: number, ay: number): void {
    const tape = this.tape;
    let qx = px,
      qy = py;
    let h = this.dt,
      elapsed = 0,
      n = 0;
    this.capped = false;
    for (;;) {
      const surf = this.earliestContact(qx, qy, vx, vy, h);
      if (surf === -1) break;
      if (n === MAX_CONTACTS) {
        // The cap: a further contact lies ahead in this step. Carrying on with the last stretch would
        // cross that surface (the ball would leave the domain), so the ball rests where its last
        // contact left it for the rest of the step: x' = [q_c, 0, 0], a point of the domain's closure.
        this.capped = true;
        break;
      }
      const axis = isVertical(surf) ? 0 : 1;
      const sign = surf === RIGHT_WALL || surf === LEDGE_LEFT_SIDE ? -1 : 1;
      const r = TAPE_STRIDE * n;
      const tc = this.hitT;
      tape[r + T] = tc;
      tape[r + VX] = vx;
      tape[r + VY] = vy;
      tape[r + AX] = this.accX;
      tape[r + AY] = this.accY;
      tape[r + DXX] = this.dXX;
      tape[r + DXY] = this.dXY;
      tape[r + DYY] = this.dYY;
      // The first stretch: to the impact, position with the old velocity.
      qx += tc * vx;
      qy += tc * vy;
      if (surf === FLOOR) qy = this.floor;
      else if (surf === LEDGE) qy = this.ledgeHeight;
      else if (surf === LEFT_WALL) qx = this.leftWall;
      else if (surf === RIGHT_WALL) qx = this.rightWall;
      else if (surf === LEDGE_LEFT_SIDE) qx = this.ledgeLeft;
      else qx = this.ledgeRight;
      const ucx = vx + tc * this.accX,
        ucy = vy + tc * this.accY;
      elapsed += tc;
      h -= tc;
      tape[r + T_ABS] = elapsed;
      tape[r + AXIS] = axis;
      tape[r + UCX] = ucx;
      tape[r + UCY] = ucy;
      tape[r + SURF] = surf;
      tape[r + QCX] = qx;
      tape[r + QCY] = qy;
      this.reflect(r, axis, sign, ucx, ucy);
      vx = this.lastVX;
      vy = this.lastVY;
      // The next stretch starts with the reflected velocity: drag acts against it.
      this.acceleration(vx, vy, ax, ay);
      n++;
    }
    this.nContacts = n;
    const next = this.next;
    if (this.capped) {
      this.lastH = 0;
      this.lastVX = 0;
      this.lastVY = 0;
      next[0] = qx;
      next[1] = qy;
      next[2] = 0;
      next[3] = 0;
      return;
    }
    this.lastH = h;
    this.lastVX = vx;
    this.lastVY = vy;
    next[0] = qx + h * vx;
    next[1] = qy + h * vy;
    next[2] = vx + h * this.accX;
    next[3] = vy + h * this.accY;
  }

  private replayNaive(px: number, py: number, vx: number, vy: number): void {
    const dt = this.dt;
    const tape = this.tape;
    const nx = px + dt * vx,
      ny = py + dt * vy;
    let ux = vx + dt * this.accX,
      uy = vy + dt * this.accY;
    let n = 0;
    // Inside the ledge's block at the end: through its top if the step began above it, else a side.
    const inBlock =
      this.hasLedge &&
      ny < this.ledgeHeight &&
      ny >= this.floor &&
      nx >= this.ledgeLeft &&
      nx <= this.ledgeRight;
    for (let surf = FLOOR; surf <= LEDGE_RIGHT_SIDE; surf++) {
      let hit: boolean;
      if (surf === FLOOR) hit = ny < this.floor && uy < 0;
      else if (surf === LEDGE) hit = inBlock && py >= this.ledgeHeight && uy < 0;
      else if (surf === LEFT_WALL) hit = this.hasLeftWall && nx < this.leftWall && ux < 0;
      else if (surf === RIGHT_WALL) hit = this.hasRightWall && nx > this.rightWall && ux > 0;
      else if (surf === LEDGE_LEFT_SIDE)
        hit = inBlock && py < this.ledgeHeight && px < this.ledgeLeft && ux > 0;
      else hit = inBlock && py < this.ledgeHeight && px > this.ledgeRight && ux < 0;
      if (!hit) continue;
      const r = TAPE_STRIDE * n;
      const axis = isVertical(surf) ? 0 : 1;
      tape[r + T] = dt;
      tape[r + T_ABS] = dt;
      tape[r + AXIS] = axis;
      tape[r + UCX] = ux;
      tape[r + UCY] = uy;
      tape[r + SURF] = surf;
      tape[r + QCX] = nx;
      tape[r + QCY] = ny;
      this.reflect(r, axis, surf === RIGHT_WALL || surf === LEDGE_LEFT_SIDE ? -1 : 1, ux, uy);
      ux = this.lastVX;
      uy = this.lastVY;
      n++;
    }
    this.nContacts = n;
    const next = this.next;
    next[0] = nx;
    next[1] = ny;
    next[2] = ux;
    next[3] = uy;
  }

  // ---------------------------------------------------------------------------------------------
  // Derivatives of the replayed step (call `replay` first)
  // ---------------------------------------------------------------------------------------------

  /**
   * Tangent of the replayed step: writes (dS/dx) [dpx, dpy, dvx, dvy] + (dS/da) [dax, day] to out[o..].
   */
  private tangentOfReplay(
    out: Float64Array,
    o: number,
    dpx: number,
    dpy: number,
    dvx: number,
    dvy: number,
    dax: number,
    day: number,
  ): void {
    const dt = this.dt,
      accX = this.accX,
      accY = this.accY;
    const tape = this.tape;
    const n = this.nContacts;
    if (!this.toi) {
      // The free step, then the reflections at its end: dv' <- (dC) dv'.
      const dAx = dax + this.dXX * dvx + this.dXY * dvy;
      const dAy = day + this.dXY * dvx + this.dYY * dvy;
      let dux = dvx + dt * dAx,
        duy = dvy + dt * dAy;
      for (let k = 0; k < n; k++) {
        const r = TAPE_STRIDE * k;
        const jnn = tape[r + JNN]!,
          jtn = tape[r + JTN]!,
          jtt = tape[r + JTT]!;
        if (tape[r + AXIS] === 0) {
          const dn = dux;
          dux = jnn * dn;
          duy = jtt * duy + jtn * dn;
        } else {
          const dn = duy;
          duy = jnn * dn;
          dux = jtt * dux + jtn * dn;
        }
      }
      out[o] = dpx + dt * dvx;
      out[o + 1] = dpy + dt * dvy;
      out[o + 2] = dux;
      out[o + 3] = duy;
      return;
    }
    // Time of impact: the stretches and impacts of the tape, then the last stretch (fields).
    let dqx = dpx,
      dqy = dpy,
      dux = dvx,
      duy = dvy,
      dh = 0;
    for (let k = 0; k < n; k++) {
      const r = TAPE_STRIDE * k;
      const t = tape[r + T]!,
        vx = tape[r + VX]!,
        vy = tape[r + VY]!,
        sAx = tape[r + AX]!,
        sAy = tape[r + AY]!;
      // dA = da + D dv at the stretch's velocity
      const dAx = dax + tape[r + DXX]! * dux + tape[r + DXY]! * duy;
      const dAy = day + tape[r + DXY]! * dux + tape[r + DYY]! * duy;
      const jnn = tape[r + JNN]!,
        jtn = tape[r + JTN]!,
        jtt = tape[r + JTT]!;
      if (tape[r + AXIS] === 0) {
        const dtc = -(dqx + t * dux) / vx;
        dqy += t * duy + vy * dtc;
        dqx = 0;
        const dn = dux + t * dAx + sAx * dtc;
        const dtan = duy + t * dAy + sAy * dtc;
        dux = jnn * dn;
        duy = jtt * dtan + jtn * dn;
        dh -= dtc;
      } else {
        const dtc = -(dqy + t * duy) / vy;
        dqx += t * dux + vx * dtc;
        dqy = 0;
        const dn = duy + t * dAy + sAy * dtc;
        const dtan = dux + t * dAx + sAx * dtc;
        duy = jnn * dn;
        dux = jtt * dtan + jtn * dn;
        dh -= dtc;
      }
    }
    if (this.capped) {
      // At rest where the last contact left it: x' = [q_c, 0, 0], so dx' = [dq_c, 0, 0].
      out[o] = dqx;
      out[o + 1] = dqy;
      out[o + 2] = 0;
      out[o + 3] = 0;
      return;
    }
    const h = this.lastH,
      vx = this.lastVX,
      vy = this.lastVY;
    const dAx = dax + this.dXX * dux + this.dXY * duy;
    const dAy = day + this.dXY * dux + this.dYY * duy;
    out[o] = dqx + h * dux + vx * dh;
    out[o + 1] = dqy + h * duy + vy * dh;
    out[o + 2] = dux + h * dAx + accX * dh;
    out[o + 3] = duy + h * dAy + accY * dh;
  }

  /**
   * Adjoint of the replayed step: outL[lo..] = (dS/dx)ᵀ [lpx, lpy, lvx, lvy] and, when outA is given,
   * outA[oa..] = (dS/da)ᵀ [...]. The tangent's statements in reverse order, each transposed.
   */
  private adjointOfReplay(
    outL: Float64Array,
    lo: number,
    outA: Float64Array | null,
    oa: number,
    lpx: number,
    lpy: number,
    lvx: number,
    lvy: number,
  ): void {
    const tape = this.tape;
    const n = this.nContacts;
    // Adjoints of the position q, the velocity u and the input a as the replay runs backwards.
    let lqx = lpx,
      lqy = lpy,
      lux = lvx,
      luy = lvy,
      lax: number,
      lay: number;
    if (!this.toi) {
      for (let k = n - 1; k >= 0; k--) {
        const r = TAPE_STRIDE * k;
        const jnn = tape[r + JNN]!,
          jtn = tape[r + JTN]!,
          jtt = tape[r + JTT]!;
        if (tape[r + AXIS] === 0) {
          const ln = jnn * lux + jtn * luy;
          luy = jtt * luy;
          lux = ln;
        } else {
          const ln = jnn * luy + jtn * lux;
          lux = jtt * lux;
          luy = ln;
        }
      }
      // p' = p + dt v, v' = v + dt A, dA = da + D dv (D symmetric)
      const dt = this.dt;
      lax = dt * lux;
      lay = dt * luy;
      lux += dt * lqx + this.dXX * lax + this.dXY * lay;
      luy += dt * lqy + this.dXY * lax + this.dYY * lay;
    } else {
      // The last stretch: dq' = dq + h dv + v dh, dv' = dv + h dA + A dh.
      const h = this.lastH;
      // (dh passes through each impact unchanged, dh' = dh - dt_c: its adjoint is one number.)
      let lh: number;
      if (this.capped) {
        // At rest at q_c (the tangent's dx' = [dq_c, 0, 0]): the velocity, the remaining time and the
        // input pass nothing back.
        lh = 0;
        lax = 0;
        lay = 0;
        lux = 0;
        luy = 0;
      } else {
        lh = this.lastVX * lqx + this.lastVY * lqy + this.accX * lux + this.accY * luy;
        lax = h * lux;
        lay = h * luy;
        lux += h * lqx + this.dXX * lax + this.dXY * lay;
        luy += h * lqy + this.dXY * lax + this.dYY * lay;
      }
      for (let k = n - 1; k >= 0; k--) {
        const r = TAPE_STRIDE * k;
        const t = tape[r + T]!,
          vx = tape[r + VX]!,
          vy = tape[r + VY]!;
        const jnn = tape[r + JNN]!,
          jtn = tape[r + JTN]!,
          jtt = tape[r + JTT]!;
        // dv+ = (dC) dv_c; the zeroed normal position component passes nothing back.
        let lcx: number, lcy: number;
        if (tape[r + AXIS] === 0) {
          lcx = jnn * lux + jtn * luy;
          lcy = jtt * luy;
          lqx = 0;
        } else {
          lcy = jnn * luy + jtn * lux;
          lcx = jtt * lux;
          lqy = 0;
        }
        // dh' = dh - dt_c, dq_c = dq + t dv + v dt_c, dv_c = dv + t dA + A dt_c
        const lt = vx * lqx + vy * lqy + tape[r + AX]! * lcx + tape[r + AY]! * lcy - lh;
        const lAx = t * lcx,
          lAy = t * lcy;
        lux = t * lqx + lcx;
        luy = t * lqy + lcy;
        // dt_c = -(dq_n + t dv_n) / v_n
        if (tape[r + AXIS] === 0) {
          const c = -lt / vx;
          lqx += c;
          lux += t * c;
        } else {
          const c = -lt / vy;
          lqy += c;
          luy += t * c;
        }
        // dA = da + D dv at the stretch's velocity
        lux += tape[r + DXX]! * lAx + tape[r + DXY]! * lAy;
        luy += tape[r + DXY]! * lAx + tape[r + DYY]! * lAy;
        lax += lAx;
        lay += lAy;
      }
    }
    outL[lo] = lqx;
    outL[lo + 1] = lqy;
    outL[lo + 2] = lux;
    outL[lo + 3] = luy;
    if (outA !== null) {
      outA[oa] = lax;
      outA[oa + 1] = lay;
    }
  }

  // ---------------------------------------------------------------------------------------------
  // The Model kernels
  // ---------------------------------------------------------------------------------------------

  step(out: Float64Array, o: number, x: Float64Array, xo: number, a: Float64Array, ao: number): Float64Array {
    this.replay(x[xo]!, x[xo + 1]!, x[xo + 2]!, x[xo + 3]!, a[ao]!, a[ao + 1]!);
    const next = this.next;
    out[o] = next[0]!;
    out[o + 1] = next[1]!;
    out[o + 2] = next[2]!;
    out[o + 3] = next[3]!;
    return out;
  }

  stepTangent(
    out: Float64Array,
    o: number,
    x: Float64Array,
    xo: number,
    a: Float64Array,
    ao: number,
    dx: Float64Array,
    dxo: number,
    da: Float64Array | null,
    dao: number,
  ): Float64Array {
    const dpx = dx[dxo]!,
      dpy = dx[dxo + 1]!,
      dvx = dx[dxo + 2]!,
      dvy = dx[dxo + 3]!;
    const dax = da === null ? 0 : da[dao]!,
      day = da === null ? 0 : da[dao + 1]!;
    this.replay(x[xo]!, x[xo + 1]!, x[xo + 2]!, x[xo + 3]!, a[ao]!, a[ao + 1]!);
    this.tangentOfReplay(out, o, dpx, dpy, dvx, dvy, dax, day);
    return out;
  }

  stepAdjoint(
    outL: Float64Array,
    lo: number,
    outA: Float64Array | null,
    oa: number,
    x: Float64Array,
    xo: number,
    a: Float64Array,
    ao: number,
    l: Float64Array,
    lio: number,
  ): void {
    const lpx = l[lio]!,
      lpy = l[lio + 1]!,
      lvx = l[lio + 2]!,
      lvy = l[lio + 3]!;
    this.replay(x[xo]!, x[xo + 1]!, x[xo + 2]!, x[xo + 3]!, a[ao]!, a[ao + 1]!);
    this.adjointOfReplay(outL, lo, outA, oa, lpx, lpy, lvx, lvy);
  }

  /**
   * Whether a time-of-impact step from (px, py) with velocity v certainly meets no surface: the tests
   * replayToi's first stretch makes (`crossing`, written out, with the same operations) for the floor,
   * the walls and the ledge's top and sides, so the answer is exact; in the naive mode, false. The
   * sweeps then take that step as plain Euler in locals, with the same arithmetic as the replay (bit
   * for bit), and skip the tape.
   */
  private free(px: number, py: number, vx: number, vy: number): boolean {
    if (!this.fastPath) return false;
    const s = this.scalars;
    const dt = s[S_DT]!,
      floor = s[S_FLOOR]!;
    let f = py - floor;
    if (vy < 0 && f >= 0 && -f / vy < dt) return false;
    if (this.hasLeftWall) {
      f = px - s[S_LEFT_WALL]!;
      if (vx < 0 && f >= 0 && -f / vx < dt) return false;
    }
    if (this.hasRightWall) {
      f = s[S_RIGHT_WALL]! - px;
      if (-vx < 0 && f >= 0 && -f / -vx < dt) return false;
    }
    if (this.hasLedge) {
      const top = s[S_LEDGE_TOP]!,
        left = s[S_LEDGE_LEFT]!,
        right = s[S_LEDGE_RIGHT]!;
      // Its top, reached over [left, right]; its sides, reached at heights floor..top.
      f = py - top;
      if (vy < 0 && f >= 0) {
        const t = -f / vy;
        if (t < dt) {
          const xc = px + t * vx;
          if (xc >= left && xc <= right) return false;
        }
      }
      f = left - px;
      if (-vx < 0 && f >= 0) {
        const t = -f / -vx;
        if (t < dt) {
          const yc = py + t * vy;
          if (yc >= floor && yc <= top) return false;
        }
      }
      f = px - right;
      if (vx < 0 && f >= 0) {
        const t = -f / vx;
        if (t < dt) {
          const yc = py + t * vy;
          if (yc >= floor && yc <= top) return false;
        }
      }
    }
    return true;
  }

  simulateSweep(
    x: Float64Array,
    from: number,
    to: number,
    inputs: Float64Array,
    io: number,
    stride: number,
  ): void {
    const next = this.next,
      scalars = this.scalars;
    const dt = scalars[S_DT]!,
      floor = scalars[S_FLOOR]!,
      g = scalars[S_GRAVITY]!,
      c = scalars[S_DRAG]!;
    let o = 4 * from;
    let a = io + stride * from;
    let px = x[o]!,
      py = x[o + 1]!,
      vx = x[o + 2]!,
      vy = x[o + 3]!;
    const fast = this.fastPath,
      more = this.moreSurfaces;
    if (fast && !more && c === 0) {
      this.simulateFloorSweep(x, from, to, inputs, io, stride);
      return;
    }
    for (let i = from; i < to; i++) {
      // this.free, its floor test written out (the walls' and the ledge's through the method).
      const f = py - floor;
      if (fast && !(vy < 0 && f >= 0 && -f / vy < dt) && (!more || this.free(px, py, vx, vy))) {
        let accX = inputs[a]!,
          accY = inputs[a + 1]! - g;
        if (c !== 0) {
          this.acceleration(vx, vy, accX, inputs[a + 1]!);
          accX = this.accX;
          accY = this.accY;
        }
        px = px + dt * vx;
        py = py + dt * vy;
        vx = vx + dt * accX;
        vy = vy + dt * accY;
      } else {
        this.replay(px, py, vx, vy, inputs[a]!, inputs[a + 1]!);
        px = next[0]!;
        py = next[1]!;
        vx = next[2]!;
        vy = next[3]!;
      }
      o += 4;
      a += stride;
      x[o] = px;
      x[o + 1] = py;
      x[o + 2] = vx;
      x[o + 3] = vy;
    }
  }

  /**
   * simulateSweep for time of impact with only the floor and no drag (the common scene, and the
   * benchmark's): the loop of its own, so the steps without impact test the floor with locals and do
   * not carry the walls' and the drag's tests (V8 does not hoist them). The same arithmetic as
   * simulateSweep's free step and `replay` (bit for bit).
   */
  private simulateFloorSweep(
    x: Float64Array,
    from: number,
    to: number,
    inputs: Float64Array,
    io: number,
    stride: number,
  ): void {
    const next = this.next,
      scalars = this.scalars;
    const dt = scalars[S_DT]!,
      floor = scalars[S_FLOOR]!,
      g = scalars[S_GRAVITY]!;
    let o = 4 * from;
    let a = io + stride * from;
    let px = x[o]!,
      py = x[o + 1]!,
      vx = x[o + 2]!,
      vy = x[o + 3]!;
    let i = from;
    while (i < to) {
      // The steps that meet no surface, in a loop of their own without a call: with the replay's call
      // in the same loop V8 kept the state on the stack, through memory from step to step.
      for (; i < to; i++) {
        const f = py - floor;
        if (vy < 0 && f >= 0 && -f / vy < dt) break;
        const accX = inputs[a]!,
          accY = inputs[a + 1]! - g;
        px = px + dt * vx;
        py = py + dt * vy;
        vx = vx + dt * accX;
        vy = vy + dt * accY;
        o += 4;
        a += stride;
        x[o] = px;
        x[o + 1] = py;
        x[o + 2] = vx;
        x[o + 3] = vy;
      }
      if (i >= to) break;
      // Step i reaches the floor: replayed.
      this.replay(px, py, vx, vy, inputs[a]!, inputs[a + 1]!);
      px = next[0]!;
      py = next[1]!;
      vx = next[2]!;
      vy = next[3]!;
      o += 4;
      a += stride;
      x[o] = px;
      x[o + 1] = py;
      x[o + 2] = vx;
      x[o + 3] = vy;
      i++;
    }
  }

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
    const scalars = this.scalars;
    const dt = scalars[S_DT]!,
      g = scalars[S_GRAVITY]!,
      c = scalars[S_DRAG]!;
    // The tangent stays in locals across steps without impact; a replayed step goes through dx.
    let dpx = dx[o]!,
      dpy = dx[o + 1]!,
      dvx = dx[o + 2]!,
      dvy = dx[o + 3]!;
    for (let i = from; i < to; i++) {
      const q = 4 * i,
        a = io + stride * i;
      const dax = da === null ? 0 : da[dao + 2 * i]!,
        day = da === null ? 0 : da[dao + 2 * i + 1]!;
      const px = x[q]!,
        py = x[q + 1]!,
        vx = x[q + 2]!,
        vy = x[q + 3]!;
      if (this.free(px, py, vx, vy)) {
        // tangentOfReplay's last stretch with no impact before it (dh = 0), statement for statement
        // (without drag, D stays 0 and A is the input plus gravity).
        let accX = inputs[a]!,
          accY = inputs[a + 1]! - g;
        if (c !== 0) {
          this.acceleration(vx, vy, accX, inputs[a + 1]!);
          accX = this.accX;
          accY = this.accY;
        }
        const dh = 0;
        const dAx = dax + this.dXX * dvx + this.dXY * dvy;
        const dAy = day + this.dXY * dvx + this.dYY * dvy;
        dpx = dpx + dt * dvx + vx * dh;
        dpy = dpy + dt * dvy + vy * dh;
        dvx = dvx + dt * dAx + accX * dh;
        dvy = dvy + dt * dAy + accY * dh;
      } else {
        this.replay(px, py, vx, vy, inputs[a]!, inputs[a + 1]!);
        this.tangentOfReplay(dx, o, dpx, dpy, dvx, dvy, dax, day);
        dpx = dx[o]!;
        dpy = dx[o + 1]!;
        dvx = dx[o + 2]!;
        dvy = dx[o + 3]!;
      }
    }
    dx[o] = dpx;
    dx[o + 1] = dpy;
    dx[o + 2] = dvx;
    dx[o + 3] = dvy;
  }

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
    if (this.fastPath && !this.moreSurfaces && this.drag === 0) {
      this.adjointFloorSweep(l, lo, outA, oa, x, inputs, io, stride, from, to);
      return;
    }
    const scalars = this.scalars;
    const dt = scalars[S_DT]!,
      c = scalars[S_DRAG]!;
    // The adjoint stays in locals across steps without impact (the position's is constant there).
    let lpx = l[lo]!,
      lpy = l[lo + 1]!,
      lvx = l[lo + 2]!,
      lvy = l[lo + 3]!;
    for (let i = to - 1; i >= from; i--) {
      const q = 4 * i,
        a = io + stride * i;
      const px = x[q]!,
        py = x[q + 1]!,
        vx = x[q + 2]!,
        vy = x[q + 3]!;
      if (this.free(px, py, vx, vy)) {
        // adjointOfReplay's last stretch with no impact before it, statement for statement (it needs
        // only D, which stays 0 without drag).
        if (c !== 0) this.acceleration(vx, vy, inputs[a]!, inputs[a + 1]!);
        const lax = dt * lvx,
          lay = dt * lvy;
        lvx = lvx + (dt * lpx + this.dXX * lax + this.dXY * lay);
        lvy = lvy + (dt * lpy + this.dXY * lax + this.dYY * lay);
        if (outA !== null) {
          outA[oa + 2 * i] = lax;
          outA[oa + 2 * i + 1] = lay;
        }
      } else {
        this.replay(px, py, vx, vy, inputs[a]!, inputs[a + 1]!);
        this.adjointOfReplay(l, lo, outA, oa + 2 * i, lpx, lpy, lvx, lvy);
        lpx = l[lo]!;
        lpy = l[lo + 1]!;
        lvx = l[lo + 2]!;
        lvy = l[lo + 3]!;
      }
    }
    l[lo] = lpx;
    l[lo + 1] = lpy;
    l[lo + 2] = lvx;
    l[lo + 3] = lvy;
  }

  /**
   * adjointSweep for time of impact with only the floor and no drag: the loop of its own (as
   * simulateFloorSweep), the floor's test with locals. Without drag D is 0 (`acceleration` sets it so),
   * so the free step's products with D are taken with the constant 0, as the general loop takes them
   * with the fields (bit for bit, signed zeros and NaN included).
   */
  private adjointFloorSweep(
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
    const scalars = this.scalars;
    const dt = scalars[S_DT]!,
      floor = scalars[S_FLOOR]!,
      d = 0;
    let lpx = l[lo]!,
      lpy = l[lo + 1]!,
      lvx = l[lo + 2]!,
      lvy = l[lo + 3]!;
    let i = to - 1;
    while (i >= from) {
      // The steps that meet no surface, in a loop of their own without a call (as simulateFloorSweep).
      for (; i >= from; i--) {
        const q = 4 * i;
        const py = x[q + 1]!,
          vy = x[q + 3]!;
        const f = py - floor;
        if (vy < 0 && f >= 0 && -f / vy < dt) break;
        const lax = dt * lvx,
          lay = dt * lvy;
        lvx = lvx + (dt * lpx + d * lax + d * lay);
        lvy = lvy + (dt * lpy + d * lax + d * lay);
        if (outA !== null) {
          outA[oa + 2 * i] = lax;
          outA[oa + 2 * i + 1] = lay;
        }
      }
      if (i < from) break;
      // Step i reaches the floor: replayed, and the adjoint of the replay.
      const q = 4 * i,
        a = io + stride * i;
      this.replay(x[q]!, x[q + 1]!, x[q + 2]!, x[q + 3]!, inputs[a]!, inputs[a + 1]!);
      this.adjointOfReplay(l, lo, outA, oa + 2 * i, lpx, lpy, lvx, lvy);
      lpx = l[lo]!;
      lpy = l[lo + 1]!;
      lvx = l[lo + 2]!;
      lvy = l[lo + 3]!;
      i--;
    }
    l[lo] = lpx;
    l[lo + 1] = lpy;
    l[lo + 2] = lvx;
    l[lo + 3] = lvy;
  }

  contacts(x: Float64Array, inputs: Float64Array, io: number, stride: number, steps: number): Contact[] {
    const found: Contact[] = [];
    const tape = this.tape;
    for (let i = 0; i < steps; i++) {
      const q = 4 * i,
        a = io + stride * i;
      this.replay(x[q]!, x[q + 1]!, x[q + 2]!, x[q + 3]!, inputs[a]!, inputs[a + 1]!);
      for (let k = 0; k < this.nContacts; k++) {
        const r = TAPE_STRIDE * k;
        found.push({
          step: i,
          fraction: tape[r + T_ABS]! / this.dt,
          body: 0,
          surface: SURFACE_NAMES[tape[r + SURF]!]!,
          x: tape[r + QCX]!,
          y: tape[r + QCY]!,
          ...(this.capped && k === this.nContacts - 1 ? { capped: true } : {}),
        });
      }
    }
    return found;
  }

  /** The largest c |v_i - w| dt over x_0..x_{steps-1} (as the point mass's; Infinity once non-finite). */
  stabilityNumber(x: Float64Array, steps: number): number {
    const c = this.drag;
    if (c === 0) return 0;
    let worst = 0;
    for (let i = 0; i < steps; i++) {
      const rx = x[4 * i + 2]! - this.windX,
        ry = x[4 * i + 3]! - this.windY;
      const v = c * Math.sqrt(rx * rx + ry * ry) * this.dt;
      if (!Number.isFinite(v)) return Infinity;
      if (v > worst) worst = v;
    }
    return worst;
  }
}

/** The bouncing ball's kernels (src/core/systems/physics.ts). */
export const BOUNCE_PHYSICS: SystemPhysics = {
  id: 'bounce',
  compile(setup: ModelSetup): BouncingBall {
    return new BouncingBall(settingsFrom(setup.dt, setup.params));
  },
};
