/**
 * The rope: M particles (2..128) joined in a chain by damped springs, under gravity and optional air
 * drag, its first particle pinned, held by a hand, or free. The first system with many bodies: at
 * M = 32 and N = 1,000 per-step god forces are 64,000 controls, where forward sensitivities would need
 * 64,000 tangent passes per gradient and the adjoint needs one backward pass (docs/model.md, "The rope").
 *
 * State  x = [p_0, v_0, p_1, v_1, ..., p_{M-1}, v_{M-1}] (+ [A] in 'hand' mode), each p_j = (x, y) in m
 *        and v_j = (vx, vy) in m/s: particle j at 4j .. 4j+3, so nx = 4M (4M + 2 with the hand's home
 *        A, the held particle's start position in m, a constant carried in the state so that every
 *        kernel is a function of (x_i, a_i) alone).
 * Input  'forces' and 'initial-velocity': a god acceleration (m/s^2) on every particle, na = 2M
 *        (zero in 'initial-velocity', whose controls are the free particles' initial velocities);
 *        'hand': the hand's position at the end of the step, relative to A, in m, na = 2. Zero means the
 *        hand holds still, so the generic initial guess (zero per-step inputs) is a rope at rest.
 *
 * Forces on particle j (acceleration, m the particle mass in kg):
 *   acc_j = (0, -g) - b v_j + f_j + (1/m) sum over its springs of +-F_s
 * Spring s joins particles s and s+1; with d = p_{s+1} - p_s, L = |d|, n = d / L, w = v_{s+1} - v_s:
 *   F_s = k (L - l) n + c (n . w) n        (pulls s towards s+1; s+1 gets -F_s)
 * k the stiffness in N/m, l the rest length in m, c the spring's damping in N s/m (along the spring
 * only, so a rigid rotation is not damped), b the air drag in 1/s (linear: the rope is slow enough).
 * A spring of length 0 has no direction and exerts no force (its derivative is then 0 too).
 *
 * Integrators (the chosen one's derivatives are the kernels'):
 *   symplectic (semi-implicit Euler, default):  v' = v + dt acc(p, v),  p' = p + dt v'
 *   explicit (the lecture's Euler):              p' = p + dt v,          v' = v + dt acc(p, v)
 * The pinned particle keeps p' = p, v' = 0; the held one goes to p' = A + a_i with v' = (p' - p) / dt
 * (the hand's velocity over the step).
 *
 * Stability (stabilityNumber, per integrator; > 1 means the step itself is unstable). The chain's
 * stiffness matrix is k/m times a path-graph Laplacian, whose eigenvalues rho lie in [0, 4), so the
 * fastest mode has omega_max^2 < 4 k / m (omega_max < 2 sqrt(k/m)) and damping rate
 * gamma_max < 4 c / m + b. For one mode x'' = -omega^2 x - gamma x':
 *   symplectic Euler's step matrix has det 1 - gamma dt and trace 2 - omega^2 dt^2 - gamma dt; Jury's
 *   test gives stability iff omega^2 dt^2 + 2 gamma dt < 4. At rho = 4 that is
 *   S = sqrt(k dt^2 / m + 2 c dt / m + b dt / 2) < 1,   = dt omega_max / 2 without damping.
 *   explicit Euler multiplies each mode by 1 + dt lambda (lambda^2 + gamma lambda + omega^2 = 0), inside
 *   the unit circle only if dt |lambda| < 2: S = dt |lambda|_max / 2 (= dt omega_max / 2 when
 *   underdamped). This is necessary, not sufficient: an underdamped mode grows by
 *   sqrt(1 - gamma dt + omega^2 dt^2) per step, > 1 unless dt omega^2 < gamma, which is why the
 *   lecture's integrator needs damping (or tiny steps) on springs and symplectic Euler is the default.
 *
 * Kernels: `step`, `stepTangent`, `stepAdjoint` per step, the sweeps loops of them (tests hold them
 * equal). Each first computes every particle's acceleration (or its tangent, or the adjoint of the
 * accelerations) into scratch owned by the model, then updates particle by particle, reading each
 * particle's own components before writing them: so an output may be the same region as the input
 * (the sweeps carry the tangent and the adjoint in place), and nothing is allocated.
 *
 * Derivatives of the spring force, with P = I - n n^T (dn = P dd / L):
 *   dF = k [(n.dd) n + (1 - l/L) P dd] + c [(n.dw) n + ((w.P dd) / L) n + ((n.w) / L) P dd]
 *   adjoint, for the adjoint mu of F:  dbar = k [(n.mu) n + (1 - l/L) P mu] + (c / L) [(n.mu) P w + (n.w) P mu],
 *                                      wbar = c (n.mu) n
 */
import type { ControlMode, Preset, Scenario } from '../scenarioTypes.ts';
import type {
  BodyLayout,
  ControlModeSpec,
  Model,
  ModelSetup,
  ParamSpec,
  ParamValues,
  SentenceParts,
  System,
} from '../system.ts';
import { FORCES_MODE, INITIAL_VELOCITY_MODE } from '../system.ts';

/** Limits of the particle count: 2 makes one spring; 128 keeps N = 1,000 gradients near 10 ms. */
export const ROPE_MIN_PARTICLES = 2;
export const ROPE_MAX_PARTICLES = 128;

export const ROPE_PARAMS: readonly ParamSpec[] = [
  {
    kind: 'number',
    name: 'particles',
    label: 'Particles M',
    unit: '',
    describe: 'Number of particles in the chain (M − 1 springs join them).',
    default: 16,
    min: ROPE_MIN_PARTICLES,
    max: ROPE_MAX_PARTICLES,
    integer: true,
  },
  {
    kind: 'number',
    name: 'mass',
    label: 'Particle mass m',
    unit: 'kg',
    describe: 'Mass of each particle.',
    default: 0.1,
    min: 0,
    max: 1000,
    minExclusive: true,
  },
  {
    kind: 'number',
    name: 'stiffness',
    label: 'Spring stiffness k',
    unit: 'N/m',
    describe:
      'Force per metre of stretch of each spring. Stiffer springs stretch less but vibrate faster: the step must stay below the stability limit.',
    default: 600,
    min: 0,
    max: 1e7,
  },
  {
    kind: 'number',
    name: 'restLength',
    label: 'Rest length l',
    unit: 'm',
    describe: 'Length of each spring when it pulls and pushes with no force.',
    default: 0.25,
    min: 0,
    max: 1000,
    minExclusive: true,
  },
  {
    kind: 'number',
    name: 'damping',
    label: 'Spring damping c',
    unit: 'N·s/m',
    describe: 'Damping along each spring (against its rate of stretch); a swinging rope is not slowed by it.',
    default: 0.5,
    min: 0,
    max: 1e5,
  },
  {
    kind: 'number',
    name: 'gravity',
    label: 'Gravity g',
    unit: 'm/s²',
    describe: 'Gravitational acceleration; positive pulls towards −y.',
    default: 9.8,
    min: -1000,
    max: 1000,
  },
  {
    kind: 'number',
    name: 'airDrag',
    label: 'Air drag b',
    unit: '1/s',
    describe: 'Linear air drag on each particle: acceleration −b v. 0 turns it off.',
    default: 0,
    min: 0,
    max: 100,
  },
  {
    kind: 'choice',
    name: 'anchor',
    label: 'First particle',
    unit: '',
    describe:
      "Whether the first particle is pinned at the start position or free. With the 'hand' controls it is held by the hand whatever this says.",
    default: 'pinned',
    choices: [
      { value: 'pinned', label: 'Pinned', describe: 'the first particle stays at the start position' },
      { value: 'free', label: 'Free', describe: 'every particle moves; the whole rope falls' },
    ],
  },
  {
    kind: 'choice',
    name: 'integrator',
    label: 'Integrator',
    unit: '',
    describe:
      'How a step advances the springs: symplectic Euler keeps the energy bounded, explicit Euler is the lecture’s.',
    default: 'symplectic',
    choices: [
      {
        value: 'symplectic',
        label: 'Symplectic Euler',
        describe: 'v′ = v + dt·acc, then p′ = p + dt·v′: stable below dt·ω_max/2 = 1, energy stays bounded',
      },
      {
        value: 'explicit',
        label: 'Explicit Euler',
        describe:
          'p′ = p + dt·v and v′ = v + dt·acc (the lecture’s): springs without enough damping gain energy',
      },
    ],
  },
  {
    kind: 'number',
    name: 'angle',
    label: 'Initial direction',
    unit: '°',
    describe:
      'Direction of the straight rope at step 0, from the first particle (−90 hangs straight down, 0 points to +x).',
    default: -90,
    min: -180,
    max: 180,
  },
];

/** The compiled parameters, read by the kernels from one object. */
export interface RopeConstants {
  readonly particles: number;
  readonly mass: number;
  readonly stiffness: number;
  readonly restLength: number;
  readonly damping: number;
  readonly gravity: number;
  readonly airDrag: number;
  readonly anchor: 'pinned' | 'free';
  readonly integrator: 'symplectic' | 'explicit';
  readonly angleDegrees: number;
}

function numberParam(values: ParamValues, name: string): number {
  const v = values[name];
  if (typeof v !== 'number' || !Number.isFinite(v))
    throw new RangeError(`rope parameter ${name} must be a number`);
  return v;
}

function choiceParam<T extends string>(values: ParamValues, name: string, choices: readonly T[]): T {
  const v = values[name];
  if (typeof v !== 'string' || !(choices as readonly string[]).includes(v))
    throw new RangeError(`rope parameter ${name} must be one of ${choices.join(', ')}`);
  return v as T;
}

/** Reads and checks parameter values (missing names take the table's defaults). */
export function ropeConstants(values: ParamValues): RopeConstants {
  const full: Record<string, unknown> = {};
  for (const spec of ROPE_PARAMS) full[spec.name] = values[spec.name] ?? spec.default;
  const v = full as ParamValues;
  const particles = numberParam(v, 'particles');
  if (!Number.isInteger(particles) || particles < ROPE_MIN_PARTICLES || particles > ROPE_MAX_PARTICLES)
    throw new RangeError(
      `rope parameter particles must be a whole number ${ROPE_MIN_PARTICLES}..${ROPE_MAX_PARTICLES}`,
    );
  const mass = numberParam(v, 'mass');
  const restLength = numberParam(v, 'restLength');
  if (!(mass > 0) || !(restLength > 0)) throw new RangeError('rope mass and rest length must be > 0');
  return {
    particles,
    mass,
    stiffness: numberParam(v, 'stiffness'),
    restLength,
    damping: numberParam(v, 'damping'),
    gravity: numberParam(v, 'gravity'),
    airDrag: numberParam(v, 'airDrag'),
    anchor: choiceParam(v, 'anchor', ['pinned', 'free'] as const),
    integrator: choiceParam(v, 'integrator', ['symplectic', 'explicit'] as const),
    angleDegrees: numberParam(v, 'angle'),
  };
}

/**
 * The stability number S of the rope's time step (> 1: unstable; see the header):
 * symplectic sqrt(k dt^2 / m + 2 c dt / m + b dt / 2), explicit dt |lambda|_max / 2.
 */
export function ropeStabilityNumber(c: RopeConstants, dt: number): number {
  const { stiffness: k, mass: m, damping, airDrag: b } = c;
  if (c.integrator === 'symplectic')
    return Math.sqrt(Math.max(0, (k * dt * dt) / m + (2 * damping * dt) / m + (b * dt) / 2));
  // The fastest mode (rho = 4): lambda^2 + gamma lambda + omega^2 = 0.
  const omega2 = (4 * k) / m;
  const gamma = (4 * damping) / m + b;
  const disc = gamma * gamma - 4 * omega2;
  const lambdaMax = disc <= 0 ? Math.sqrt(omega2) : (gamma + Math.sqrt(disc)) / 2;
  return (dt * lambdaMax) / 2;
}

/** Particle j's name among M: 'tip' (the last), 'hand' or 'anchor' (a held or pinned first), else 'particle j+1'. */
function particleName(j: number, M: number, held: boolean, anchored: boolean): string {
  if (j === M - 1) return 'tip';
  if (j === 0) return held ? 'hand' : anchored ? 'anchor' : 'particle 1';
  return `particle ${j + 1}`;
}

/** One compiled rope: sizes, layout, scratch and kernels. */
export class RopeModel implements Model {
  readonly nx: number;
  readonly na: number;
  readonly dt: number;
  readonly bodies: readonly BodyLayout[];
  readonly defaultBody: number;
  readonly velocityIndices: Int32Array;
  readonly stabilityLabel = 'dt·ω_max/2';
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
    this.nx = 4 * M + (this.held ? 2 : 0);
    this.na = this.held ? 2 : 2 * M;
    this.k = constants.stiffness;
    this.rest = constants.restLength;
    this.c = constants.damping;
    this.g = constants.gravity;
    this.b = constants.airDrag;
    this.invMass = 1 / constants.mass;
    this.acc = new Float64Array(2 * M);
    const bodies: BodyLayout[] = [];
    for (let j = 0; j < M; j++) {
      const name = particleName(j, M, this.held, this.anchored);
      bodies.push({ name, x: 4 * j, y: 4 * j + 1, vx: 4 * j + 2, vy: 4 * j + 3 });
    }
    this.bodies = bodies;
    this.defaultBody = M - 1;
    const first = this.anchored ? 1 : 0;
    this.velocityIndices = new Int32Array(2 * (M - first));
    for (let j = first; j < M; j++) {
      this.velocityIndices[2 * (j - first)] = 4 * j + 2;
      this.velocityIndices[2 * (j - first) + 1] = 4 * j + 3;
    }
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

  /** dt·ω_max/2 for the chosen integrator (a property of the parameters, not of the trajectory). */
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

/**
 * The presets' rope: 16 particles, softer than the table's default (k = 150 N/m, c = 1 N·s/m, S = 0.59
 * at dt = 0.01 s). With k = 600 the tip's position is a far more nonlinear function of the hand's
 * path (the rope barely stretches, so only precise whips reach a point) and the optimizers need
 * hundreds of iterations where these take tens; the soft rope stretches 39 % at the top when hanging.
 */
function presetParams(): Scenario['params'] {
  return {
    particles: 16,
    mass: 0.1,
    stiffness: 150,
    restLength: 0.25,
    damping: 1,
    gravity: 9.8,
    airDrag: 0,
    anchor: 'pinned',
    integrator: 'symplectic',
    angle: -90,
  };
}

/** A rope scenario held at the origin, dt = 0.01 s, hanging at rest unless `angle` pre-swings it (only what differs is given). */
function ropeScenario(
  s: Pick<Scenario, 'name' | 'steps' | 'controls' | 'effort' | 'keyframes' | 'optimizer'> & {
    /** The rope's direction at step 0 in degrees (params.angle), when not hanging (-90). */
    angle?: number;
  },
): Scenario {
  return {
    name: s.name,
    system: 'rope',
    steps: s.steps,
    dt: 0.01,
    params: { ...presetParams(), ...(s.angle === undefined ? {} : { angle: s.angle }) },
    start: { position: [0, 0], velocity: [0, 0] },
    controls: s.controls,
    effort: s.effort,
    keyframes: s.keyframes,
    optimizer: s.optimizer,
    gradient: 'auto',
  };
}

/**
 * The rope's presets (the first is the system's default scenario):
 *   whip   the hand moves so the tip reaches (2.5, 0.5) m, up and to the side, at step 120 (1.2 s);
 *          L-BFGS meets it to 1e-20 in about 20 iterations;
 *   lasso  the rope starts pre-swung, straight at -45° (down and to the right), and falls; the hand
 *          steers the swing so that the tip comes to rest, position and velocity, at (-2.5, -2.5) m
 *          at step 200 (2 s), on the far side near the top of its swing. Gauss-Newton meets it to
 *          phi < 1e-19 (miss and speed below 1e-9) in 28 iterations, about 0.3 s in Node.
 *          (Hanging at rest with the target 2.9 m from the hand, as before, the optimum folds the
 *          rope: the hand jumps onto its neighbour, a spring of length ~0 has no direction, phi is
 *          not smooth there, and Gauss-Newton stalled at a 6.5 cm miss after 1000 iterations.)
 *   hang   god forces only, effort 1e-6: the middle particle (the 8th of 16) held at (1, -2) m at
 *          steps 50, 100, 150 and 200, a compromise between the forces and the misses.
 */
export const ROPE_PRESETS: readonly Preset[] = [
  {
    id: 'rope-whip',
    label: 'Rope: crack the whip',
    scenario: () =>
      ropeScenario({
        name: 'Crack the whip',
        steps: 120,
        controls: 'hand',
        effort: 0,
        keyframes: [{ step: 120, position: [2.5, 0.5], velocity: null, weight: 1, body: 15 }],
        optimizer: { method: 'lbfgs', stepSize: 0.01, momentum: 0.9, maxIterations: 1000 },
      }),
  },
  {
    id: 'rope-lasso',
    label: 'Rope: lasso (the tip at rest on a target)',
    scenario: () =>
      ropeScenario({
        name: 'Lasso',
        steps: 200,
        controls: 'hand',
        effort: 0,
        keyframes: [{ step: 200, position: [-2.5, -2.5], velocity: [0, 0], weight: 1, body: 15 }],
        optimizer: { method: 'gauss-newton', stepSize: 0.01, momentum: 0.9, maxIterations: 1000 },
        angle: -45,
      }),
  },
  {
    id: 'rope-hang',
    label: 'Rope: hang (forces hold the middle)',
    scenario: () =>
      ropeScenario({
        name: 'Hang',
        steps: 200,
        controls: 'forces',
        effort: 1e-6,
        keyframes: [50, 100, 150, 200].map((step) => ({
          step,
          position: [1, -2] as [number, number],
          velocity: null,
          weight: 1,
          body: 7,
        })),
        optimizer: { method: 'lbfgs', stepSize: 0.01, momentum: 0.9, maxIterations: 1000 },
      }),
  },
];

/**
 * Issue 12's speed scenario (not a preset): the presets' rope with 32 particles over 1,000 steps, a god
 * force on every particle at every step (64,000 controls), L-BFGS, the tip keyed at (3, -6) m at the
 * last step. The UI benchmark (bench/ui-scale.bench.ts) and its browser test (tests/e2e/scale.spec.ts)
 * drag this one.
 */
export function ropeAtScaleScenario(): Scenario {
  return {
    ...ropeScenario({
      name: 'Rope of 32 particles, 1,000 steps of god forces',
      steps: 1000,
      controls: 'forces',
      effort: 0,
      keyframes: [{ step: 1000, position: [3, -6], velocity: null, weight: 1, body: 31 }],
      optimizer: { method: 'lbfgs', stepSize: 0.01, momentum: 0.9, maxIterations: 1_000_000 },
    }),
    params: { ...presetParams(), particles: 32 },
  };
}

/**
 * The rope's own control mode: the held end (particle 0) follows the hand, whose position per step is
 * the input (relative to the anchor A). Positions, not forces: the chart draws no arrows for them.
 */
export const HAND_MODE: ControlModeSpec = {
  id: 'hand',
  label: 'Hand position per step',
  velocity: false,
  inputs: 'positions',
};

export const ROPE: System = {
  id: 'rope',
  title: 'Rope',
  describe:
    'A chain of particles joined by damped springs under gravity, held at one end: move the hand, or push every particle.',
  params: ROPE_PARAMS,
  controlModes: [HAND_MODE, FORCES_MODE, INITIAL_VELOCITY_MODE],
  presets: ROPE_PRESETS,
  describeScenario: ropeSentence,
  compile(setup: ModelSetup): RopeModel {
    return new RopeModel(ropeConstants(setup.params), setup.dt, setup.controls);
  },
};

/**
 * The rope's header sentence: "moves the held end of the rope so its tip is at the target at step
 * 120", "pushes every particle of the rope at every step so particle 8 …, keeping the pushes small".
 */
function ropeSentence(s: Scenario, parts: SentenceParts): string {
  const M = typeof s.params.particles === 'number' ? s.params.particles : 0;
  const held = s.controls === HAND_MODE.id;
  // A keyframe without `body` addresses the default body, the tip.
  const bodies = new Set(s.keyframes.map((k) => k.body ?? M - 1));
  let so = `so each keyed particle reaches its target ${parts.atSteps}`;
  if (bodies.size === 1) {
    const body = [...bodies][0]!;
    const name =
      body >= 0 && body < M ? particleName(body, M, held, held || s.params.anchor === 'pinned') : '';
    so = `so ${name === `particle ${body + 1}` || name === '' ? `particle ${body + 1}` : `its ${name}`} ${parts.goal}`;
  }
  const how = held
    ? 'moves the held end of the rope'
    : s.controls === FORCES_MODE.id
      ? 'pushes every particle of the rope at every step'
      : 'chooses how the rope is flung (every particle’s starting velocity)';
  const gentle = !parts.effort
    ? ''
    : held
      ? ', keeping the hand near where it started'
      : ', keeping the pushes small';
  return `${how} ${so}${gentle}`;
}
