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
 * against the new velocity). It may hold further contacts (a corner, walls close together; at most
 * MAX_CONTACTS per step). After a reflection the ball moves out of (or along) the surface, so the
 * straight stretch never crosses it again, and a ball with e = 0 comes to rest on the floor by itself
 * (each step: touch at t = 0, lose the normal velocity, slide). When MAX_CONTACTS contacts are used up
 * and the rest of the step would reach a surface again, the ball rests at its last contact point for
 * the rest of the step, x' = [q_c, 0, 0] (derivative [dq_c, 0, 0]); `contacts` marks that contact
 * `capped`. So no step ends inside or beyond a surface.
 * Ties: a stretch reaching two surfaces at the same time takes the first in the order floor, ledge
 * top, ledge sides, left wall, right wall; the other is found at t = 0 of the next stretch. An impact
 * at exactly t = h (the step's end) is not in this step (0 <= t_c < h): it is the next step's impact
 * at t = 0. A contact whose velocity at impact already moves out ("touching") reflects nothing: no
 * restitution and no friction apply.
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
  ModelSetup,
  ParamSpec,
  ParamValue,
  ParamValues,
  Scene,
  ScenePlace,
  SceneSegment,
  StartProblem,
  System,
} from '../../system.ts';
import { STANDARD_CONTROL_MODES, throwSentence } from '../../system.ts';
import { BOUNCE_PRESETS } from './presets.ts';
import { ballShape } from '../pointMass/pointMass.ts';

/** Most contacts found inside one step (a corner, repeated small bounces); then the ball rests. */
export const MAX_CONTACTS = 8;

/** Surface codes in the tape, and their names in `Contact.surface`. */
export const FLOOR = 0,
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
export const isVertical = (surf: number): boolean =>
  surf === LEFT_WALL || surf === RIGHT_WALL || surf >= LEDGE_LEFT_SIDE;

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
    describe:
      'Height y of the ledge top, absolute like the floor (not measured from the floor): the block reaches from the floor up to it.',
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

export function settingsFrom(dt: number, values: ParamValues): BounceSettings {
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
 * A gap between the ledge's side and a wall at most CUP_WIDTH_PER_DEPTH times as wide as it is deep
 * (ledge top above the floor) is a cup: the scene draws and names it, the header says it. Wider, it
 * is floor between two obstacles.
 */
export const CUP_WIDTH_PER_DEPTH = 2;

/** The cup a parameter set makes, or null: its side (of the ledge), its span in x, its floor and rim, m. */
export interface BounceCup {
  readonly wall: 'left' | 'right';
  readonly x0: number;
  readonly x1: number;
  readonly floor: number;
  readonly rim: number;
}

export function bounceCup(params: ParamValues): BounceCup | null {
  const floor = numberOrNull(params.floor),
    rim = numberOrNull(params.ledgeHeight),
    left = numberOrNull(params.ledgeLeft),
    width = numberOrNull(params.ledgeWidth);
  if (params.ledge !== 'on' || floor === null || rim === null || left === null || width === null) return null;
  const depth = rim - floor;
  if (!(depth > 0) || !(width > 0)) return null;
  const walls = params.walls;
  const cup = (wall: 'left' | 'right', x0: number, x1: number): BounceCup | null =>
    x1 > x0 && x1 - x0 <= CUP_WIDTH_PER_DEPTH * depth ? { wall, x0, x1, floor, rim } : null;
  const right = walls === 'right' || walls === 'both' ? numberOrNull(params.rightWall) : null;
  const leftWall = walls === 'left' || walls === 'both' ? numberOrNull(params.leftWall) : null;
  return (
    (right === null ? null : cup('right', left + width, right)) ??
    (leftWall === null ? null : cup('left', leftWall, left))
  );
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
  const list =
    surfaces.length === 1
      ? surfaces[0]!
      : `${surfaces.slice(0, -1).join(', ')} and ${surfaces[surfaces.length - 1]!}`;
  // The ledge only as an obstacle, never as something it bounces off (the bank shot passes over it);
  // with a wall beside it, the cup they make.
  const cup = bounceCup(params);
  if (cup !== null) return `${list} to bounce off and a cup between the ledge and the ${cup.wall} wall`;
  return params.ledge === 'on' ? `${list} to bounce off and the ledge in its way` : `${list} to bounce off`;
}

const numberOrNull = (v: ParamValue | undefined): number | null =>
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
  const floor = numberOrNull(params.floor);
  const walls = params.walls;
  const left = walls === 'left' || walls === 'both' ? numberOrNull(params.leftWall) : null;
  const right = walls === 'right' || walls === 'both' ? numberOrNull(params.rightWall) : null;
  const h = numberOrNull(params.ledgeHeight),
    x0 = numberOrNull(params.ledgeLeft),
    w = numberOrNull(params.ledgeWidth);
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
  // The cup between the ledge and a wall: its inside outlined (down the side, across, up the other),
  // its name on the ledge's top beside the mouth (the arc comes down through the mouth itself).
  const cup = bounceCup(params);
  const places: ScenePlace[] = [];
  if (cup !== null) {
    const w = cup.x1 - cup.x0,
      d = cup.rim - cup.floor;
    const m = (v: number): string => `${Number(v.toPrecision(6))} m`;
    places.push({
      name: 'cup',
      label: `cup between the ledge and the ${cup.wall} wall, ${m(w)} wide and ${m(d)} deep`,
      x: [cup.x0, cup.x0, cup.x1, cup.x1],
      y: [cup.rim, cup.floor, cup.floor, cup.rim],
      at: cup.wall === 'right' ? [cup.x0, cup.rim] : [cup.x1, cup.rim],
      textPosition: cup.wall === 'right' ? 'top left' : 'top right',
    });
  }
  // The legend's words name what this scene has: 'floor and ledge', 'floor, walls and ledge'.
  const named = [
    floor !== null ? 'floor' : null,
    left !== null && right !== null
      ? 'walls'
      : left !== null
        ? 'left wall'
        : right !== null
          ? 'right wall'
          : null,
    ledge ? 'ledge' : null,
  ].filter((n): n is string => n !== null);
  const legend =
    named.length > 1 ? `${named.slice(0, -1).join(', ')} and ${named[named.length - 1]}` : named[0];
  const scene: Scene = { solids, segments, keepInView, ...(legend ? { legend } : {}) };
  return places.length > 0 ? { ...scene, places } : scene;
}

/**
 * The start inside a solid (below the floor, inside the ledge's block, beyond a wall): the contacts
 * only turn a ball round that crosses a surface from outside, so one that starts inside falls or
 * flies through it (start y = -1: "the goal is met" below the floor). Touching a surface is fine (the
 * ball rests on it). Each problem is reported at start.position and at the parameter that placed the
 * solid, so it shows at the field where either was entered.
 */
export function bounceStartProblems(
  values: ParamValues,
  position: readonly [number, number],
): StartProblem[] {
  const s = settingsFrom(1, values);
  const [x, y] = position;
  const m = (v: number): string => `${v} m`;
  const out: StartProblem[] = [];
  const both = (param: string, start: string, solid: string): void => {
    out.push({ field: 'start.position', message: start });
    out.push({ field: `params.${param}`, message: solid });
  };
  if (y < s.floor) {
    both(
      'floor',
      `is inside the floor (y = ${m(y)}, below the floor at y = ${m(s.floor)}): the ball would fall through it; start it at or above the floor`,
      `is at y = ${m(s.floor)}, above the start (y = ${m(y)}): the ball would start inside the floor and fall through it; keep the floor at or below the start`,
    );
    return out;
  }
  const right = s.ledgeLeft + s.ledgeWidth;
  if (s.ledge === 'on' && y < s.ledgeHeight && x > s.ledgeLeft && x < right) {
    both(
      'ledgeHeight',
      `is inside the ledge (x = ${m(x)}, y = ${m(y)}; the block spans x = ${m(s.ledgeLeft)} to ${m(right)} up to y = ${m(s.ledgeHeight)}): the ball would fly through it; start it outside, e.g. on top at y = ${m(s.ledgeHeight)}`,
      `puts the ledge's block (x = ${m(s.ledgeLeft)} to ${m(right)}, up to y = ${m(s.ledgeHeight)}) around the start (${m(x)}, ${m(y)}): the ball would fly through it; keep the start outside the block`,
    );
    return out;
  }
  if ((s.walls === 'left' || s.walls === 'both') && x < s.leftWall)
    both(
      'leftWall',
      `is beyond the left wall (x = ${m(x)}, the wall at x = ${m(s.leftWall)}): the ball would fly through it; start it to the wall's right`,
      `is at x = ${m(s.leftWall)}, right of the start (x = ${m(x)}): the ball would start beyond the wall; keep the left wall left of the start`,
    );
  else if ((s.walls === 'right' || s.walls === 'both') && x > s.rightWall)
    both(
      'rightWall',
      `is beyond the right wall (x = ${m(x)}, the wall at x = ${m(s.rightWall)}): the ball would fly through it; start it to the wall's left`,
      `is at x = ${m(s.rightWall)}, left of the start (x = ${m(x)}): the ball would start beyond the wall; keep the right wall right of the start`,
    );
  return out;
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
  shape: (setup: ModelSetup) => ballShape(setup.dt),
  describeScenario: (s, parts) => throwSentence(s, `the ball, with ${surfaceWords(s.params)},`, parts),
  scene: bounceScene,
  startProblems: bounceStartProblems,
};
