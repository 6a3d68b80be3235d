/**
 * The 2D point-mass model, the first System (src/core/system.ts): a projectile under gravity, with
 * optional quadratic air drag in a constant wind and a per-step "god force" (an acceleration the
 * controls may set). `pointMass` is the System the registry lists (id 'point-mass': its parameter
 * table, control modes and `compile`); `PointMass2D` is the compiled Model with the kernels.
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
 * Every function stands beside its derivative: `step`, `stepJacobianX`, `stepJacobianU`, and the two
 * fused products, `stepTangent` (J_x dx + J_u da, forward mode) and `stepAdjoint` (J_x^T l and J_u^T l,
 * reverse mode). `simulateSweep`, `tangentSweep` and `adjointSweep` run `step`, `stepTangent` and
 * `stepAdjoint` over a stretch of steps with the state in locals, for the solvers' hot loops (tests
 * hold them equal to the per-step kernels). All are allocation-free and alias-safe: they read their
 * inputs into locals before writing, so an output may be the same array region as an input.
 *
 * The drag Jacobian: d(-c|r|r)/dr = -c (|r| I + r r^T / |r|). Its limit at r = 0 is the zero matrix
 * (each entry is bounded by 2c|r|), so at zero relative velocity we use 0, which is exact.
 *
 * The step does not depend on the input a except additively, so dS/dx (and the tangent and adjoint
 * sweeps) ignore the per-step inputs they are given; the interface passes them because a contact's
 * Jacobian depends on them.
 */

import type { BodyLayout, Model, ModelSetup, ModelShape, ParamSpec, System } from '../../system.ts';
import { STANDARD_CONTROL_MODES, throwSentence } from '../../system.ts';
import { POINT_MASS_PRESETS } from './presets.ts';

/** State size: x, y, xdot, ydot. */
export const NX = 4;
/** Per-step input size: the god force's two acceleration components. */
export const NA = 2;
/** One body, the ball: position at 0-1, velocity at 2-3 (see system.ts BodyLayout). */
export const BALL_BODIES: readonly BodyLayout[] = [{ name: 'ball', x: 0, y: 1, vx: 2, vy: 3 }];

/**
 * The ball's model shape (the point mass's, and the bouncing ball's, whose state is the same): one
 * body, x_0's velocity (components 2, 3) freed by 'initial-velocity'.
 */
export function ballShape(dt: number): ModelShape {
  return { nx: NX, na: NA, dt, bodies: BALL_BODIES, defaultBody: 0, velocityIndices: Int32Array.of(2, 3) };
}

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
 * The point mass's parameter table (the one place its ranges live: validation, messages, the app's
 * fields, the CLI's --param flags and docs/model.md's table are made from it). The ranges are the
 * limits the scenario format has always had: |g| ≤ 1000 m/s² (Jupiter is 24.8, leaving room for
 * play), 0 ≤ c ≤ 100 1/m, wind components within ±10⁹ m/s (the coordinate limit).
 */
export const POINT_MASS_PARAMS: readonly ParamSpec[] = [
  {
    kind: 'number',
    name: 'gravity',
    label: 'Gravity g',
    unit: 'm/s²',
    default: 9.8,
    min: -1000,
    max: 1000,
    describe: 'gravitational acceleration in m/s² (positive pulls towards −y)',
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
    describe: 'quadratic drag coefficient c in 1/m (acceleration −c|v−w|(v−w)); 0 turns drag off',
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
    describe: 'constant wind [wx, wy] in m/s (felt only through drag)',
    cliAliases: ['wind'],
  },
];

/**
 * What the lesson capability reads of a compiled point mass (PointMass2D, pointMass/model.ts, has it):
 * named here so that the description does not import the kernels' module.
 */
interface LessonModel extends Model {
  readonly gravity: number;
  readonly drag: number;
  readonly windX: number;
  readonly windY: number;
  stepJacobianX(out: Float64Array, x: Float64Array, xo: number): Float64Array;
  stepJacobianU(out: Float64Array): Float64Array;
}

/** The point mass as the registry lists it (src/core/systems/index.ts). */
export const pointMass: System = {
  id: 'point-mass',
  title: 'Point mass',
  describe: 'A ball thrown under gravity, with optional air drag in a constant wind (the lecture).',
  params: POINT_MASS_PARAMS,
  controlModes: STANDARD_CONTROL_MODES,
  presets: POINT_MASS_PRESETS,
  shape: (setup: ModelSetup) => ballShape(setup.dt),
  describeScenario: (s, parts) => throwSentence(s, 'the ball', parts),
  stabilityAdvice:
    'explicit Euler with drag needs it below 1 (below ½ to avoid overshooting). Lower the timestep dt or the drag c.',
  lesson: {
    stepJacobianX: (model, out, x, xo) => (model as LessonModel).stepJacobianX(out, x, xo),
    stepJacobianU: (model, out) => (model as LessonModel).stepJacobianU(out),
    physics(model, x, o) {
      const m = model as LessonModel;
      const rx = x[o + 2]! - m.windX;
      const ry = x[o + 3]! - m.windY;
      const speed = Math.hypot(rx, ry);
      return {
        gravity: m.gravity,
        drag: m.drag,
        wind: [m.windX, m.windY],
        gravityAcceleration: [0, -m.gravity],
        dragAcceleration: m.drag !== 0 ? [-m.drag * speed * rx, -m.drag * speed * ry] : [0, 0],
        relativeVelocity: [rx, ry],
        relativeSpeed: speed,
      };
    },
  },
};
