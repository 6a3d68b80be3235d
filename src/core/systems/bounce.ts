/**
 * The bouncing ball (system `bounce`): the point mass of the lecture over a floor, with optional
 * walls and a ledge, restitution, impact friction, and two ways of handling a contact: time of impact
 * ('toi') or reflection at the end of the step ('naive').
 *
 * State  x = [x, y, vx, vy]   (m, m, m/s, m/s), nx = 4, flat stride 4 (as the point mass).
 * Input  a = [ax, ay]         (m/s²), the per-step god force, na = 2.
 *
 * ## Free flight: the lecture's explicit Euler step, read as exact motion
 *   A   = [ax, ay - g] - c |v - w| (v - w)      the step's acceleration, evaluated once at the start
 *   p'  = p + dt v                              (position advances with the OLD velocity)
 *   v'  = v + dt A
 * With A constant over the step this is the exact motion p(t) = p + u0 t + ½ A t², t ∈ [0, dt], of a
 * ball whose true velocity at the start is u0 = v - ½ dt A: indeed p(dt) = p + dt v. The state's v is
 * the step's mean velocity (the velocity at its middle), and v' = u(dt) + ½ dt A closes the loop
 * (u(dt) = u0 + dt A gives v' = v + dt A). So the Euler positions lie exactly on the parabola the
 * step's constant acceleration traces, and the TOI step below continues that parabola through a bounce.
 *
 * ## Time of impact ('toi')
 * A surface is a line n·p = s with the free side n·p > s (floor: y = floor; left wall x = left;
 * right wall x = right, n = -x̂; the ledge is a solid block standing on the floor, x in [left,
 * left + width] up to y = height: its top y = height over that span, and its two sides x = left and
 * x = left + width over [floor, height]).
 * Along the step's parabola f(t) = n·p(t) - s = f0 + (n·u) t + ½ (n·A) t². The impact is the first
 * root t_c in [0, h) with f'(t_c) = n·u(t_c) < 0 (moving in); h is the time left in the step. There:
 *   p_c = p + u t_c + ½ A t_c²        (its normal coordinate set to s exactly)
 *   u_c = u + A t_c                   the velocity at impact
 *   u+  = C(u_c): normal  u_n+ = -e u_n ;   tangential (friction, below)
 * and the parabola continues from (p_c, u+) for the rest h - t_c of the step, which may hold further
 * contacts (a corner, a second bounce; at most MAX_CONTACTS per step). The step ends with
 * p' = p(h), v' = u(h) + ½ dt A. The fraction of the step at impact is τ = t_c / dt (summed times for
 * later contacts). With e = 1, no drag and no god force the positions are exact samples of the
 * elastic bouncing parabola, and the energy ½ |v - ½ dt A|² + g y is conserved to round-off.
 *
 * Derivatives (tangent; the adjoint is its transpose, in reverse): the impact time moves with the
 * state by the implicit function theorem on f(t_c) = 0:
 *   dt_c = -(dp_n + t_c du_n + ½ t_c² dA_n) / u_c,n
 *   dp_c = dp + t_c du + ½ t_c² dA + u_c dt_c     (its normal part is 0 by construction)
 *   du_c = du + t_c dA + A dt_c,    du+ = (dC/du_c) du_c,    dh = -dt_c
 * and the final free stretch of length h: dp' = dp + h du + (u + A h) dh + ½ h² dA,
 * du' = du + h dA + A dh; at the start du0 = dv - ½ dt dA, dA = da + D dv (D the drag Jacobian, as
 * the point mass's). dτ/da enters through dA (a god force bends the parabola, moving the impact).
 *
 * ## Friction at impact (Coulomb's law for the impulse)
 * The normal impulse per unit mass is j = (1 + e) |u_n|. Friction opposes the tangential velocity u_t
 * with an impulse at most μ j: sliding, when |u_t| > μ j, u_t+ = u_t - sgn(u_t) μ j; sticking
 * otherwise, u_t+ = 0. Each case is linear in u_c, so C is differentiable away from the switch
 * |u_t| = μ (1 + e) |u_n| and from u_t = 0 (a contact change, like a bounce appearing).
 *
 * ## Resting contact
 * When the normal velocity after an impact is 0 (e = 0) while the acceleration presses the ball into
 * the surface (or after MAX_CONTACTS impacts in one step, the Zeno limit of small e), the ball slides
 * along that surface for the rest of the step: normal position and velocity held, tangential motion
 * as free flight. Other surfaces are not looked at during that stretch (the next step does again).
 *
 * ## Naive ('naive'), what many simulators do
 * The free Euler step, then at its end, for each surface the ball has passed while moving in, the
 * reflection C on v' (position left where it is, past the surface). Its derivative is that of what it
 * computes, dv'+ = (dC) dv': it misses how the moment of impact moves with the controls, which is why
 * its gradient is wrong for the physical motion (docs/model.md, "Contacts: the bouncing ball").
 *
 * Kernels are allocation-free and alias-safe: each reads its inputs into locals, replays the step into
 * a tape owned by the model (the contacts of one step), and writes its outputs last.
 */
import type { Contact, Model, ModelSetup, ParamSpec, ParamValues, System } from '../system.ts';

/** Most contacts found inside one step (a corner, repeated small bounces); then the ball rests. */
export const MAX_CONTACTS = 8;

/** Surface codes in the tape, and their names in `Contact.surface`. */
const FLOOR = 0,
  LEDGE = 1,
  LEFT_WALL = 2,
  RIGHT_WALL = 3,
  LEDGE_LEFT_SIDE = 4,
  LEDGE_RIGHT_SIDE = 5;
export const SURFACE_NAMES: readonly string[] = [
  'floor',
  'ledge',
  'left wall',
  'right wall',
  'ledge side',
  'ledge side',
];
/** Whether a surface code's normal is along x (walls and the ledge's sides). */
const isVertical = (surf: number): boolean =>
  surf === LEFT_WALL || surf === RIGHT_WALL || surf >= LEDGE_LEFT_SIDE;

/** Tape layout: one record of TAPE_STRIDE numbers per contact of the step being replayed. */
const T = 0, // time since the last contact (or the step's start), s
  T_ABS = 1, // time since the step's start, s
  AXIS = 2, // the normal's axis: 0 (x, walls) or 1 (y, floor and ledge)
  UCX = 3, // velocity at impact, before the reflection, m/s
  UCY = 4,
  JTN = 5, // d u_t+ / d u_n of the reflection (friction while sliding)
  JTT = 6, // d u_t+ / d u_t: 1 sliding, 0 sticking
  SURF = 7, // surface code
  QCX = 8, // where, m
  QCY = 9;
const TAPE_STRIDE = 10;

/** The parameter table (docs, validation, the app's fields and the CLI's flags are made from it). */
export const BOUNCE_PARAMS: readonly ParamSpec[] = [
  {
    kind: 'number',
    name: 'gravity',
    label: 'Gravity g',
    unit: 'm/s²',
    default: 9.8,
    min: -1000,
    max: 1000,
    describe: 'Gravitational acceleration, pulling towards −y when positive (Earth: 9.8).',
    cliAliases: ['gravity'],
  },
  {
    kind: 'number',
    name: 'drag',
    label: 'Drag c',
    unit: '1/m',
    default: 0,
    min: 0,
    max: 100,
    describe: 'Quadratic air drag: the acceleration −c |v − w| (v − w). 0 turns drag off.',
    cliAliases: ['drag'],
  },
  {
    kind: 'pair',
    name: 'wind',
    label: 'Wind w',
    unit: 'm/s',
    default: [0, 0],
    min: -1e9,
    max: 1e9,
    describe: 'Constant wind velocity [wx, wy], felt only through the drag.',
    cliAliases: ['wind'],
  },
  {
    kind: 'choice',
    name: 'contact',
    label: 'Contact handling',
    unit: '',
    default: 'toi',
    choices: [
      {
        value: 'toi',
        label: 'Time of impact',
        describe:
          'Within a step that reaches a surface, find the moment of impact, reflect there and integrate the rest of the step: the gradient is that of the true bouncing motion.',
      },
      {
        value: 'naive',
        label: 'Naive (reflect at the end of the step)',
        describe:
          'Step, then reflect the velocity if the ball ended past a surface, as many simulators do: its gradient misses how the impact moves, and is wrong.',
      },
    ],
    describe: 'How a bounce inside a timestep is computed.',
  },
  {
    kind: 'number',
    name: 'restitution',
    label: 'Restitution e',
    unit: '',
    default: 0.8,
    min: 0,
    max: 1,
    describe:
      'The normal velocity after a bounce is −e times the one before: 1 is perfectly elastic, 0 does not bounce.',
  },
  {
    kind: 'number',
    name: 'friction',
    label: 'Friction μ',
    unit: '',
    default: 0,
    min: 0,
    max: 2,
    describe:
      'Coulomb friction at impact: the sideways velocity loses at most μ (1 + e) times the normal speed, and stops if that is more than it has. 0: no friction.',
  },
  {
    kind: 'number',
    name: 'floor',
    label: 'Floor height',
    unit: 'm',
    default: 0,
    min: -1e6,
    max: 1e6,
    describe: 'Height y of the floor. Start the ball above it.',
  },
  {
    kind: 'choice',
    name: 'walls',
    label: 'Walls',
    unit: '',
    default: 'none',
    choices: [
      { value: 'none', label: 'None', describe: 'No walls.' },
      { value: 'left', label: 'Left', describe: 'A vertical wall at x = left wall.' },
      { value: 'right', label: 'Right', describe: 'A vertical wall at x = right wall.' },
      { value: 'both', label: 'Both', describe: 'Walls at x = left wall and x = right wall.' },
    ],
    describe: 'Which vertical walls there are (each as tall as the scene).',
  },
  {
    kind: 'number',
    name: 'leftWall',
    label: 'Left wall x',
    unit: 'm',
    default: -5,
    min: -1e6,
    max: 1e6,
    describe: 'Position x of the left wall; the ball stays to its right. Keep it left of the start.',
  },
  {
    kind: 'number',
    name: 'rightWall',
    label: 'Right wall x',
    unit: 'm',
    default: 40,
    min: -1e6,
    max: 1e6,
    describe: 'Position x of the right wall; the ball stays to its left. Keep it right of the start.',
  },
  {
    kind: 'choice',
    name: 'ledge',
    label: 'Ledge',
    unit: '',
    default: 'off',
    choices: [
      { value: 'off', label: 'Off', describe: 'No ledge.' },
      {
        value: 'on',
        label: 'On',
        describe: 'A solid block standing on the floor: the ball lands on its top or bounces off its sides.',
      },
    ],
    describe: 'A raised ledge (a solid block on the floor) to land on, for bank shots.',
  },
  {
    kind: 'number',
    name: 'ledgeHeight',
    label: 'Ledge height',
    unit: 'm',
    default: 4,
    min: -1e6,
    max: 1e6,
    describe: 'Height y of the ledge top (above the floor).',
  },
  {
    kind: 'number',
    name: 'ledgeLeft',
    label: 'Ledge left end x',
    unit: 'm',
    default: 20,
    min: -1e6,
    max: 1e6,
    describe: 'Where the ledge begins (its left end), in x.',
  },
  {
    kind: 'number',
    name: 'ledgeWidth',
    label: 'Ledge width',
    unit: 'm',
    default: 8,
    min: 0,
    minExclusive: true,
    max: 1e6,
    describe: 'How far the ledge reaches to the right of its left end.',
  },
];

/** The compiled bouncing ball's physical settings (from the table's values). */
export interface BounceSettings {
  readonly dt: number;
  readonly gravity: number;
  readonly drag: number;
  readonly wind: readonly [number, number];
  readonly contact: 'toi' | 'naive';
  readonly restitution: number;
  readonly friction: number;
  readonly floor: number;
  readonly walls: 'none' | 'left' | 'right' | 'both';
  readonly leftWall: number;
  readonly rightWall: number;
  readonly ledge: 'off' | 'on';
  readonly ledgeHeight: number;
  readonly ledgeLeft: number;
  readonly ledgeWidth: number;
}

/** Every parameter at its default, with dt (for tests and presets). */
export function bounceDefaults(dt: number): BounceSettings {
  return settingsFrom(dt, {});
}

function settingsFrom(dt: number, values: ParamValues): BounceSettings {
  const get = (name: string): unknown => {
    if (Object.prototype.hasOwnProperty.call(values, name)) return values[name];
    return BOUNCE_PARAMS.find((p) => p.name === name)!.default;
  };
  const num = (name: string): number => {
    const v = get(name);
    if (typeof v !== 'number' || !Number.isFinite(v)) throw new Error(`bounce: ${name} must be a number`);
    return v;
  };
  const choice = <C extends string>(name: string, allowed: readonly C[]): C => {
    const v = get(name);
    if (typeof v !== 'string' || !(allowed as readonly string[]).includes(v))
      throw new Error(`bounce: ${name} must be one of ${allowed.join(', ')}`);
    return v as C;
  };
  const w = get('wind');
  if (!Array.isArray(w) || w.length !== 2) throw new Error('bounce: wind must be a pair');
  return {
    dt,
    gravity: num('gravity'),
    drag: num('drag'),
    wind: [Number(w[0]), Number(w[1])],
    contact: choice('contact', ['toi', 'naive'] as const),
    restitution: num('restitution'),
    friction: num('friction'),
    floor: num('floor'),
    walls: choice('walls', ['none', 'left', 'right', 'both'] as const),
    leftWall: num('leftWall'),
    rightWall: num('rightWall'),
    ledge: choice('ledge', ['off', 'on'] as const),
    ledgeHeight: num('ledgeHeight'),
    ledgeLeft: num('ledgeLeft'),
    ledgeWidth: num('ledgeWidth'),
  };
}

/**
 * The first time t in [0, h) at which f(t) = f0 + f1 t + ½ f2 t² crosses zero downwards (f'(t) < 0),
 * or -1 when there is none; -2 when the ball rests on the surface (f0 = f1 = 0 and f2 < 0: pressed
 * into it with no normal velocity). A parabola crosses downwards at most once. Roots by the stable
 * quadratic formula (no cancellation): q = -(f1 + sgn(f1) √(f1² - 2 f2 f0)) / 2, t = 2q / f2, f0 / q.
 */
function downwardRoot(f0: number, f1: number, f2: number, h: number): number {
  if (f2 === 0) {
    if (f1 >= 0) return -1;
    const t = -f0 / f1;
    return t >= 0 && t < h ? t : -1;
  }
  const disc = f1 * f1 - 2 * f2 * f0;
  if (disc < 0) return -1;
  const q = -0.5 * (f1 + (f1 >= 0 ? Math.sqrt(disc) : -Math.sqrt(disc)));
  if (q === 0) return f0 === 0 && f2 < 0 ? -2 : -1; // double root at 0: touching
  const r1 = (2 * q) / f2,
    r2 = f0 / q;
  const lo = r1 < r2 ? r1 : r2,
    hi = r1 < r2 ? r2 : r1;
  if (lo >= 0 && lo < h && f1 + f2 * lo < 0) return lo;
  if (hi >= 0 && hi < h && f1 + f2 * hi < 0) return hi;
  return -1;
}

/** A compiled bouncing ball: parameters in fields, one contact tape, the kernels. */
export class BouncingBall implements Model {
  readonly nx = 4;
  readonly na = 2;
  readonly bodies = [{ name: 'ball', x: 0, y: 1, vx: 2, vy: 3 }] as const;
  readonly defaultBody = 0;
  readonly velocityIndices = Int32Array.of(2, 3);
  readonly stabilityLabel = 'c·|v−w|·dt';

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
  // across calls). The tape holds the step's contacts; the rest describes its last free stretch.
  private readonly tape = new Float64Array(TAPE_STRIDE * MAX_CONTACTS);
  /** Contacts in the replayed step. */
  private nContacts = 0;
  /** The resting axis (0 x, 1 y) of the last stretch, or -1 when it is free flight. */
  private restAxis = -1;
  /** The step's acceleration A (m/s²) and drag Jacobian D = dA/dv (symmetric, 1/s). */
  private accX = 0;
  private accY = 0;
  private dXX = 0;
  private dXY = 0;
  private dYY = 0;
  /** The last stretch: its length (s) and the velocity at its start (m/s). */
  private lastH = 0;
  private lastUX = 0;
  private lastUY = 0;
  /** The replayed step's result [x', y', vx', vy']. */
  private readonly next = new Float64Array(4);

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

  /** The reflection C at a contact with normal axis `axis`, into the tape record at r (see header). */
  private reflect(r: number, axis: number, ux: number, uy: number): void {
    const tape = this.tape;
    const e = this.restitution,
      mu = this.friction;
    const un = axis === 0 ? ux : uy;
    let ut = axis === 0 ? uy : ux;
    let jtn = 0,
      jtt = 1;
    if (mu !== 0) {
      const limit = mu * (1 + e) * Math.abs(un);
      if (Math.abs(ut) > limit) {
        const sgnT = ut > 0 ? 1 : -1;
        ut -= sgnT * limit;
        jtn = -sgnT * mu * (1 + e) * (un > 0 ? 1 : -1);
      } else {
        ut = 0;
        jtt = 0;
      }
    }
    tape[r + JTN] = jtn;
    tape[r + JTT] = jtt;
    if (axis === 0) {
      this.lastUX = -e * un;
      this.lastUY = ut;
    } else {
      this.lastUX = ut;
      this.lastUY = -e * un;
    }
  }

  /**
   * Replays one step from (px, py, vx, vy) with input (ax, ay): writes x_{i+1} into `next` and the
   * step's contacts into the tape. The TOI or the naive rule, as the header derives.
   */
  private replay(px: number, py: number, vx: number, vy: number, ax: number, ay: number): void {
    this.acceleration(vx, vy, ax, ay);
    if (this.toi) this.replayToi(px, py, vx, vy);
    else this.replayNaive(px, py, vx, vy);
  }

  private replayToi(px: number, py: number, vx: number, vy: number): void {
    const dt = this.dt,
      accX = this.accX,
      accY = this.accY;
    const tape = this.tape;
    // The true velocity at the step's start: v is the step's mean velocity.
    let ux = vx - 0.5 * dt * accX,
      uy = vy - 0.5 * dt * accY;
    let qx = px,
      qy = py;
    let h = dt,
      elapsed = 0,
      n = 0,
      rest = -1;
    for (;;) {
      // The earliest downward crossing of any surface within the time left (a rest counts as t = 0;
      // on a tie the surface looked at first wins).
      let best = h,
        surf = -1;
      let t = downwardRoot(qy - this.floor, uy, accY, h);
      if (t !== -1) {
        best = t === -2 ? 0 : t;
        surf = t === -2 ? -2 - FLOOR : FLOOR;
      }
      if (this.hasLedge) {
        t = downwardRoot(qy - this.ledgeHeight, uy, accY, h);
        const tc = t === -2 ? 0 : t;
        if (t !== -1 && (tc < best || surf === -1)) {
          const xc = qx + ux * tc + 0.5 * accX * tc * tc;
          if (xc >= this.ledgeLeft && xc <= this.ledgeRight) {
            best = tc;
            surf = t === -2 ? -2 - LEDGE : LEDGE;
          }
        }
      }
      if (this.hasLedge) {
        // The block's sides: x = left from the left (f = left - x), x = right from the right, over
        // heights floor..top at the moment of contact.
        for (let side = LEDGE_LEFT_SIDE; side <= LEDGE_RIGHT_SIDE; side++) {
          t =
            side === LEDGE_LEFT_SIDE
              ? downwardRoot(this.ledgeLeft - qx, -ux, -accX, h)
              : downwardRoot(qx - this.ledgeRight, ux, accX, h);
          const tc = t === -2 ? 0 : t;
          if (t !== -1 && (tc < best || surf === -1)) {
            const yc = qy + uy * tc + 0.5 * accY * tc * tc;
            if (yc >= this.floor && yc <= this.ledgeHeight) {
              best = tc;
              surf = t === -2 ? -2 - side : side;
            }
          }
        }
      }
      if (this.hasLeftWall) {
        t = downwardRoot(qx - this.leftWall, ux, accX, h);
        const tc = t === -2 ? 0 : t;
        if (t !== -1 && (tc < best || surf === -1)) {
          best = tc;
          surf = t === -2 ? -2 - LEFT_WALL : LEFT_WALL;
        }
      }
      if (this.hasRightWall) {
        t = downwardRoot(this.rightWall - qx, -ux, -accX, h);
        const tc = t === -2 ? 0 : t;
        if (t !== -1 && (tc < best || surf === -1)) {
          best = tc;
          surf = t === -2 ? -2 - RIGHT_WALL : RIGHT_WALL;
        }
      }
      if (surf === -1) break;
      if (surf <= -2) {
        // Resting on a surface: no normal velocity, pressed into it.
        rest = isVertical(-2 - surf) ? 0 : 1;
        break;
      }
      const axis = isVertical(surf) ? 0 : 1;
      if (n === MAX_CONTACTS) {
        rest = axis;
        break;
      }
      const r = TAPE_STRIDE * n;
      const tc = best;
      qx += ux * tc + 0.5 * accX * tc * tc;
      qy += uy * tc + 0.5 * accY * tc * tc;
      if (surf === FLOOR) qy = this.floor;
      else if (surf === LEDGE) qy = this.ledgeHeight;
      else if (surf === LEFT_WALL) qx = this.leftWall;
      else if (surf === RIGHT_WALL) qx = this.rightWall;
      else if (surf === LEDGE_LEFT_SIDE) qx = this.ledgeLeft;
      else qx = this.ledgeRight;
      ux += accX * tc;
      uy += accY * tc;
      elapsed += tc;
      h -= tc;
      tape[r + T] = tc;
      tape[r + T_ABS] = elapsed;
      tape[r + AXIS] = axis;
      tape[r + UCX] = ux;
      tape[r + UCY] = uy;
      tape[r + SURF] = surf;
      tape[r + QCX] = qx;
      tape[r + QCY] = qy;
      this.reflect(r, axis, ux, uy);
      ux = this.lastUX;
      uy = this.lastUY;
      n++;
      if (h <= 0) break;
    }
    this.nContacts = n;
    this.restAxis = rest;
    this.lastH = h;
    this.lastUX = ux;
    this.lastUY = uy;
    const next = this.next;
    if (rest === 0) {
      next[0] = qx;
      next[1] = qy + uy * h + 0.5 * accY * h * h;
      ux = 0;
      uy += accY * h;
    } else if (rest === 1) {
      next[0] = qx + ux * h + 0.5 * accX * h * h;
      next[1] = qy;
      ux += accX * h;
      uy = 0;
    } else {
      next[0] = qx + ux * h + 0.5 * accX * h * h;
      next[1] = qy + uy * h + 0.5 * accY * h * h;
      ux += accX * h;
      uy += accY * h;
    }
    next[2] = ux + 0.5 * dt * accX;
    next[3] = uy + 0.5 * dt * accY;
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
      this.reflect(r, axis, ux, uy);
      ux = this.lastUX;
      uy = this.lastUY;
      n++;
    }
    this.nContacts = n;
    this.restAxis = -1;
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
      e = this.restitution,
      accX = this.accX,
      accY = this.accY;
    const tape = this.tape;
    const dAx = dax + this.dXX * dvx + this.dXY * dvy;
    const dAy = day + this.dXY * dvx + this.dYY * dvy;
    const n = this.nContacts;
    if (!this.toi) {
      let dux = dvx + dt * dAx,
        duy = dvy + dt * dAy;
      for (let k = 0; k < n; k++) {
        const r = TAPE_STRIDE * k;
        const jtn = tape[r + JTN]!,
          jtt = tape[r + JTT]!;
        if (tape[r + AXIS] === 0) {
          const dn = dux;
          dux = -e * dn;
          duy = jtt * duy + jtn * dn;
        } else {
          const dn = duy;
          duy = -e * dn;
          dux = jtt * dux + jtn * dn;
        }
      }
      out[o] = dpx + dt * dvx;
      out[o + 1] = dpy + dt * dvy;
      out[o + 2] = dux;
      out[o + 3] = duy;
      return;
    }
    let dqx = dpx,
      dqy = dpy;
    let dux = dvx - 0.5 * dt * dAx,
      duy = dvy - 0.5 * dt * dAy;
    let dh = 0;
    for (let k = 0; k < n; k++) {
      const r = TAPE_STRIDE * k;
      const t = tape[r + T]!,
        ucx = tape[r + UCX]!,
        ucy = tape[r + UCY]!;
      const jtn = tape[r + JTN]!,
        jtt = tape[r + JTT]!;
      const half = 0.5 * t * t;
      if (tape[r + AXIS] === 0) {
        const dtc = -(dqx + t * dux + half * dAx) / ucx;
        dqy += t * duy + half * dAy + ucy * dtc;
        dqx = 0;
        const dn = dux + t * dAx + accX * dtc;
        const dtan = duy + t * dAy + accY * dtc;
        dux = -e * dn;
        duy = jtt * dtan + jtn * dn;
        dh -= dtc;
      } else {
        const dtc = -(dqy + t * duy + half * dAy) / ucy;
        dqx += t * dux + half * dAx + ucx * dtc;
        dqy = 0;
        const dn = duy + t * dAy + accY * dtc;
        const dtan = dux + t * dAx + accX * dtc;
        duy = -e * dn;
        dux = jtt * dtan + jtn * dn;
        dh -= dtc;
      }
    }
    const h = this.lastH,
      ux = this.lastUX,
      uy = this.lastUY;
    const half = 0.5 * h * h;
    if (this.restAxis !== 0) {
      dqx += h * dux + (ux + accX * h) * dh + half * dAx;
      dux += h * dAx + accX * dh;
    } else {
      dux = 0;
    }
    if (this.restAxis !== 1) {
      dqy += h * duy + (uy + accY * h) * dh + half * dAy;
      duy += h * dAy + accY * dh;
    } else {
      duy = 0;
    }
    out[o] = dqx;
    out[o + 1] = dqy;
    out[o + 2] = dux + 0.5 * dt * dAx;
    out[o + 3] = duy + 0.5 * dt * dAy;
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
    const dt = this.dt,
      e = this.restitution,
      accX = this.accX,
      accY = this.accY;
    const tape = this.tape;
    const n = this.nContacts;
    // Adjoints of q (position), u (velocity) and A (acceleration) as the replay runs backwards.
    let lqx = lpx,
      lqy = lpy,
      lux: number,
      luy: number,
      lAx: number,
      lAy: number;
    if (!this.toi) {
      lux = lvx;
      luy = lvy;
      for (let k = n - 1; k >= 0; k--) {
        const r = TAPE_STRIDE * k;
        const jtn = tape[r + JTN]!,
          jtt = tape[r + JTT]!;
        if (tape[r + AXIS] === 0) {
          const ln = -e * lux + jtn * luy;
          luy = jtt * luy;
          lux = ln;
        } else {
          const ln = -e * luy + jtn * lux;
          lux = jtt * lux;
          luy = ln;
        }
      }
      // p' = p + dt v, u' = v + dt A
      lAx = dt * lux;
      lAy = dt * luy;
      lux += dt * lqx;
      luy += dt * lqy;
    } else {
      lux = lvx;
      luy = lvy;
      lAx = 0.5 * dt * lvx;
      lAy = 0.5 * dt * lvy;
      let lh = 0;
      const h = this.lastH,
        ux = this.lastUX,
        uy = this.lastUY;
      const half = 0.5 * h * h;
      if (this.restAxis !== 0) {
        lAx += half * lqx + h * lux;
        lh += (ux + accX * h) * lqx + accX * lux;
        lux += h * lqx;
      } else {
        lux = 0;
      }
      if (this.restAxis !== 1) {
        lAy += half * lqy + h * luy;
        lh += (uy + accY * h) * lqy + accY * luy;
        luy += h * lqy;
      } else {
        luy = 0;
      }
      for (let k = n - 1; k >= 0; k--) {
        const r = TAPE_STRIDE * k;
        const t = tape[r + T]!,
          ucx = tape[r + UCX]!,
          ucy = tape[r + UCY]!;
        const jtn = tape[r + JTN]!,
          jtt = tape[r + JTT]!;
        const halfT = 0.5 * t * t;
        // u_c's adjoint from u+ = C(u_c); the zeroed normal position component passes nothing.
        let lcx: number, lcy: number;
        if (tape[r + AXIS] === 0) {
          lcx = -e * lux + jtn * luy;
          lcy = jtt * luy;
          lqx = 0;
        } else {
          lcy = -e * luy + jtn * lux;
          lcx = jtt * lux;
          lqy = 0;
        }
        // dh' = dh - dt_c, dq_c = ... + u_c dt_c, du_c = ... + A dt_c
        const lt = ucx * lqx + ucy * lqy + accX * lcx + accY * lcy - lh;
        lAx += halfT * lqx + t * lcx;
        lAy += halfT * lqy + t * lcy;
        lux = t * lqx + lcx;
        luy = t * lqy + lcy;
        // dt_c = -(dq_n + t du_n + ½ t² dA_n) / u_c,n
        if (tape[r + AXIS] === 0) {
          const c = -lt / ucx;
          lqx += c;
          lux += t * c;
          lAx += halfT * c;
        } else {
          const c = -lt / ucy;
          lqy += c;
          luy += t * c;
          lAy += halfT * c;
        }
      }
      // u0 = v - ½ dt A
      lAx -= 0.5 * dt * lux;
      lAy -= 0.5 * dt * luy;
    }
    // A = a + [0, -g] + drag(v): dA = da + D dv, D symmetric.
    outL[lo] = lqx;
    outL[lo + 1] = lqy;
    outL[lo + 2] = lux + this.dXX * lAx + this.dXY * lAy;
    outL[lo + 3] = luy + this.dXY * lAx + this.dYY * lAy;
    if (outA !== null) {
      outA[oa] = lAx;
      outA[oa + 1] = lAy;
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

  simulateSweep(
    x: Float64Array,
    from: number,
    to: number,
    inputs: Float64Array,
    io: number,
    stride: number,
  ): void {
    const next = this.next;
    let o = 4 * from;
    let a = io + stride * from;
    let px = x[o]!,
      py = x[o + 1]!,
      vx = x[o + 2]!,
      vy = x[o + 3]!;
    for (let i = from; i < to; i++) {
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
    for (let i = from; i < to; i++) {
      const q = 4 * i,
        a = io + stride * i;
      const dpx = dx[o]!,
        dpy = dx[o + 1]!,
        dvx = dx[o + 2]!,
        dvy = dx[o + 3]!;
      const dax = da === null ? 0 : da[dao + 2 * i]!,
        day = da === null ? 0 : da[dao + 2 * i + 1]!;
      this.replay(x[q]!, x[q + 1]!, x[q + 2]!, x[q + 3]!, inputs[a]!, inputs[a + 1]!);
      this.tangentOfReplay(dx, o, dpx, dpy, dvx, dvy, dax, day);
    }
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
    for (let i = to - 1; i >= from; i--) {
      const q = 4 * i,
        a = io + stride * i;
      const lpx = l[lo]!,
        lpy = l[lo + 1]!,
        lvx = l[lo + 2]!,
        lvy = l[lo + 3]!;
      this.replay(x[q]!, x[q + 1]!, x[q + 2]!, x[q + 3]!, inputs[a]!, inputs[a + 1]!);
      this.adjointOfReplay(l, lo, outA, oa + 2 * i, lpx, lpy, lvx, lvy);
    }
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

/** The registry entry. */
export const BOUNCE: System = {
  id: 'bounce',
  title: 'Bouncing ball',
  describe:
    'A ball over a floor, with optional walls and a ledge: restitution, impact friction, gravity and drag, and contacts by time of impact or naively.',
  params: BOUNCE_PARAMS,
  controlModes: ['initial-velocity', 'forces', 'both'],
  compile(setup: ModelSetup): BouncingBall {
    return new BouncingBall(settingsFrom(setup.dt, setup.params));
  },
};
