/**
 * The bouncing ball (system `bounce`): the point mass of the lecture over a floor, with optional
 * walls and a ledge, restitution, impact friction, and two ways of handling a contact: time of impact
 * ('toi') or reflection at the end of the step ('naive').
 *
 * State  x = [x, y, vx, vy]   (m, m, m/s, m/s), nx = 4, flat stride 4 (as the point mass).
 * Input  a = [ax, ay]         (m/s²), the per-step god force, na = 2.
 *
 * ## Free flight: the lecture's explicit Euler step
 *   A   = [ax, ay - g] - c |v - w| (v - w)      the acceleration, at the velocity the stretch starts with
 *   p'  = p + h v                               (position advances with the OLD velocity)
 *   v'  = v + h A                               over a stretch of length h (h = dt without contacts)
 * With c = 0 and a = 0 this is the lecture's x_{i+1} = x_i + [xdot dt, ydot dt, 0, -g dt].
 *
 * ## Time of impact ('toi')
 * A surface is a line n·p = s with the free side n·p > s (floor: y = floor; left wall x = left;
 * right wall x = right, n = -x̂; the ledge is a solid block standing on the floor, x in [left,
 * left + width] up to y = height: its top y = height over that span, and its two sides x = left and
 * x = left + width over [floor, height]). Within a stretch the position moves on the straight line
 * p + t v (old velocity), so it reaches the surface at the root of n·(p + t v) = s:
 *   t_c = (s - n·p) / (n·v),   for n·v < 0 (moving in) and 0 <= t_c < h;   τ = t_c / dt
 * The step is split there into two explicit Euler stretches with the impact between them:
 *   p_c = p + t_c v                   (its normal coordinate set to s exactly)
 *   v_c = v + t_c A                   the velocity at impact
 *   v+  = C(v_c): normal  v_n+ = -e v_n (when v_c still moves in; else unchanged: it only touched);
 *                 tangential by friction (below)
 * and a new stretch of length h - t_c starts from (p_c, v+) with A re-evaluated at v+ (drag acts
 * against the new velocity). It may hold further contacts (a corner; at most MAX_CONTACTS per step).
 * After a reflection the ball moves out of (or along) the surface, so the straight stretch never
 * crosses it again: no step ends inside a surface, and a ball with e = 0 comes to rest on the floor
 * by itself (each step: touch at t = 0, lose the normal velocity, slide).
 * An impact moving from the end of one step (τ -> 1) to the start of the next (τ -> 0) gives the same
 * trajectory both ways, so the trajectory is continuous there even with per-step god forces.
 * Energy: with e = 1, no drag and no god force, a stretch of length h changes ½|v|² + g y by exactly
 * ½ g² h² (explicit Euler's own drift) and the impact by nothing, to round-off (a unit test).
 *
 * Derivatives (tangent; the adjoint is its transpose, in reverse). The impact time moves with the
 * state by the implicit function theorem on n·p(t_c) = s:
 *   dt_c = -(dp_n + t_c dv_n) / v_n      (dτ/dx; dτ/da = 0 for a step's first impact, since the
 *                                          path p + t v does not depend on a; later impacts of the
 *                                          step depend on a through v+)
 *   dp_c = dp + t_c dv + v dt_c           (its normal part is 0 by construction)
 *   dv_c = dv + t_c dA + A dt_c,   dv+ = (dC/dv_c) dv_c,   dh' = dh - dt_c
 * a stretch without impact: dp' = dp + h dv + v dh, dv' = dv + h dA + A dh; and dA = da + D dv with
 * D = -c (|r| I + r rᵀ / |r|) the drag Jacobian at the stretch's velocity (0 at r = 0, its limit).
 *
 * ## Friction at impact (Coulomb's law for the impulse)
 * The normal impulse per unit mass is j = (1 + e) |u_n|. Friction opposes the tangential velocity u_t
 * with an impulse at most μ j: sliding, when |u_t| > μ j, u_t+ = u_t - sgn(u_t) μ j; sticking
 * otherwise, u_t+ = 0. Each case is linear in u_c, so C is differentiable away from the switch
 * |u_t| = μ (1 + e) |u_n| and from u_t = 0 (a contact change, like a bounce appearing).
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
import type {
  Contact,
  Model,
  ModelSetup,
  ParamSpec,
  ParamValue,
  ParamValues,
  Scene,
  SceneSegment,
  System,
} from '../system.ts';
import { STANDARD_CONTROL_MODES, throwSentence } from '../system.ts';
import { BOUNCE_PRESETS } from './bouncePresets.ts';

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
    contactHandling: { naive: 'naive', exact: 'toi' },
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
   * unboxed it at every use in every step (the forward floor sweep took 2.4x the plain loop's time).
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

  private replayToi(px: number, py: number, vx: number, vy: number, ax: number, ay: number): void {
    const tape = this.tape;
    let qx = px,
      qy = py;
    let h = this.dt,
      elapsed = 0,
      n = 0;
    while (n < MAX_CONTACTS) {
      // The earliest surface the stretch q + t v reaches within the time left (on a tie, the first).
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
      if (surf === -1) break;
      const axis = isVertical(surf) ? 0 : 1;
      const sign = surf === RIGHT_WALL || surf === LEDGE_LEFT_SIDE ? -1 : 1;
      const r = TAPE_STRIDE * n;
      const tc = best;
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
    this.lastH = h;
    this.lastVX = vx;
    this.lastVY = vy;
    const next = this.next;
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
      const lh = this.lastVX * lqx + this.lastVY * lqy + this.accX * lux + this.accY * luy;
      lax = h * lux;
      lay = h * luy;
      lux += h * lqx + this.dXX * lax + this.dXY * lay;
      luy += h * lqy + this.dXY * lax + this.dYY * lay;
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

/**
 * "the floor, the right wall and the ledge": the surfaces a parameter set declares, for the header
 * (the surfaces in the scene, not a claim that the arc touches each: the bank shot bounces off the
 * floor only, over the ledge).
 */
function surfaceWords(params: ParamValues): string {
  const surfaces = ['the floor'];
  const walls = params.walls;
  if (walls === 'left' || walls === 'right') surfaces.push(`the ${walls} wall`);
  else if (walls === 'both') surfaces.push('the walls');
  if (params.ledge === 'on') surfaces.push('the ledge');
  return surfaces.length === 1
    ? surfaces[0]!
    : `${surfaces.slice(0, -1).join(', ')} and ${surfaces[surfaces.length - 1]!}`;
}

const finite = (v: ParamValue | undefined): number | null =>
  typeof v === 'number' && Number.isFinite(v) ? v : null;

/**
 * The floor, the walls and the ledge (a block standing on the floor) as drawable geometry: each a
 * solid region with its edges, the ledge's top a surface of its own (drawn thicker, with its height).
 */
export function bounceScene(params: ParamValues): Scene {
  const I = Infinity;
  const solids: { x: number[]; y: number[] }[] = [];
  const segments: SceneSegment[] = [];
  const keepInView: [number | null, number][] = [];
  const edge = (x0: number, y0: number, x1: number, y1: number): void => {
    segments.push({ x0, y0, x1, y1, style: 'edge' });
  };
  const floor = finite(params.floor);
  const walls = params.walls;
  const left = walls === 'left' || walls === 'both' ? finite(params.leftWall) : null;
  const right = walls === 'right' || walls === 'both' ? finite(params.rightWall) : null;
  const h = finite(params.ledgeHeight),
    x0 = finite(params.ledgeLeft),
    w = finite(params.ledgeWidth);
  const ledge =
    params.ledge === 'on' && h !== null && x0 !== null && w !== null ? { y: h, x0, x1: x0 + w } : null;
  if (floor !== null) {
    solids.push({ x: [-I, I, I, -I, -I], y: [floor, floor, -I, -I, floor] });
    edge(-I, floor, I, floor);
    keepInView.push([null, floor]);
  }
  if (left !== null) {
    solids.push({ x: [left, left, -I, -I, left], y: [-I, I, I, -I, -I] });
    edge(left, -I, left, I);
  }
  if (right !== null) {
    solids.push({ x: [right, right, I, I, right], y: [-I, I, I, -I, -I] });
    edge(right, -I, right, I);
  }
  if (ledge) {
    // A block standing on the floor (or reaching below the view when there is none).
    const base = floor ?? -I;
    solids.push({
      x: [ledge.x0, ledge.x1, ledge.x1, ledge.x0, ledge.x0],
      y: [base, base, ledge.y, ledge.y, base],
    });
    edge(ledge.x0, base, ledge.x0, ledge.y);
    edge(ledge.x1, base, ledge.x1, ledge.y);
    segments.push({
      x0: ledge.x0,
      y0: ledge.y,
      x1: ledge.x1,
      y1: ledge.y,
      style: 'top',
      name: 'ledge',
      label: `ledge top, y = ${ledge.y} m`,
    });
    keepInView.push([ledge.x0, ledge.y], [ledge.x1, ledge.y]);
  }
  return { solids, segments, keepInView };
}

/** The registry entry. */
export const BOUNCE: System = {
  id: 'bounce',
  title: 'Bouncing ball',
  describe:
    'A ball over a floor, with optional walls and a ledge: restitution, impact friction, gravity and drag, and contacts by time of impact or naively.',
  params: BOUNCE_PARAMS,
  controlModes: STANDARD_CONTROL_MODES,
  presets: BOUNCE_PRESETS,
  describeScenario: (s, parts) =>
    throwSentence(s, `the ball, with ${surfaceWords(s.params)} to bounce off,`, parts),
  scene: bounceScene,
  compile(setup: ModelSetup): BouncingBall {
    return new BouncingBall(settingsFrom(setup.dt, setup.params));
  },
};
