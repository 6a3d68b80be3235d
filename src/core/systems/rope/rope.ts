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
 *   explicit Euler multiplies each mode by mu = 1 + dt lambda (lambda^2 + gamma lambda + omega^2 = 0):
 *   an underdamped mode by |mu| = sqrt(1 - gamma dt + omega^2 dt^2) per step, an overdamped one by
 *   |1 + dt lambda| with lambda real in (-gamma, 0). S is the largest growth per step over all the
 *   chain's motions, bounded sufficiently: the linearized chain is v' = -K p - C v with K symmetric,
 *   K <= (4 k / m) I (a spring's stiffness is k along it and k (1 - l/L) < k across it), and
 *   C >= b I (spring damping acts along the springs only, so a sideways vibration is damped by the air
 *   alone). For an eigenvector z of the step, lambda solves lambda^2 + c_z lambda + k_z = 0 with
 *   c_z = z*Cz in [b, 4c/m + b] and k_z = z*Kz in [0, 4k/m], so
 *     S = max( sqrt(max(0, 1 - b dt + 4 k dt^2 / m)),  |1 + dt lambda_min| )
 *   (lambda_min the overdamped fastest root, when 4c/m + b > 2 omega_max). S > 1 always when b = 0:
 *   explicit Euler lets an undamped vibration grow by sqrt(1 + omega^2 dt^2) a step, which is why the
 *   lecture's integrator needs air drag (or tiny steps) on a rope and symplectic Euler is the default.
 *   The hang at dt = 0.01291: its fastest stretching mode grows 1.22x a step (what the sensitivities
 *   show), the bound says 1.41.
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
import type { ControlMode, Preset, Scenario } from '../../scenarioTypes.ts';
import type {
  BodyLayout,
  ControlModeSpec,
  ModelSetup,
  ModelShape,
  ParamSpec,
  ParamValues,
  SentenceParts,
  StabilityWarning,
  System,
} from '../../system.ts';
import { FORCES_MODE, INITIAL_VELOCITY_MODE } from '../../system.ts';

/**
 * Limits of the particle count: 2 makes one spring; 128 keeps a gradient at N = 1,000 short enough
 * to iterate while a target is dragged (docs/performance.md has the figure).
 */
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
 * symplectic sqrt(k dt^2 / m + 2 c dt / m + b dt / 2) (Jury's test at the fastest mode), explicit the
 * bound on the growth per step, max(sqrt(1 - b dt + 4 k dt^2 / m), |1 + dt lambda_min|).
 */
export function ropeStabilityNumber(c: RopeConstants, dt: number): number {
  const { stiffness: k, mass: m, damping, airDrag: b } = c;
  if (c.integrator === 'symplectic')
    return Math.sqrt(Math.max(0, (k * dt * dt) / m + (2 * damping * dt) / m + (b * dt) / 2));
  const omega2 = (4 * k) / m;
  // Underdamped motions (a sideways vibration, damped by the air alone, is always one when k > 0).
  let growth = Math.sqrt(Math.max(0, 1 - b * dt + omega2 * dt * dt));
  // Overdamped: the fastest stretching mode's real root lambda_min = -(gamma + sqrt(gamma^2 - 4 omega^2)) / 2.
  const gamma = (4 * damping) / m + b;
  const disc = gamma * gamma - 4 * omega2;
  if (disc > 0) growth = Math.max(growth, Math.abs(1 - (dt * (gamma + Math.sqrt(disc))) / 2));
  return growth;
}

/**
 * The largest dt at which explicit Euler's bound S (ropeStabilityNumber) is at most 1, or 0 when none
 * is (no air drag: an undamped vibration grows at every dt). From 1 - b dt + 4 k dt^2 / m <= 1,
 * dt <= b m / (4 k); and, overdamped, dt |lambda_min| <= 2.
 */
export function ropeExplicitStableDt(c: RopeConstants): number {
  const { stiffness: k, mass: m, damping, airDrag: b } = c;
  let dt = k > 0 ? (b * m) / (4 * k) : Infinity;
  const omega2 = (4 * k) / m;
  const gamma = (4 * damping) / m + b;
  const disc = gamma * gamma - 4 * omega2;
  if (disc > 0) dt = Math.min(dt, 4 / (gamma + Math.sqrt(disc)));
  return dt;
}

/** Two significant digits, rounded down (a dt proposed below a limit stays below it). */
function roundDown2(v: number): number {
  const e = Math.pow(10, Math.floor(Math.log10(v)) - 1);
  return Number((Math.floor(v / e) * e).toPrecision(2));
}

/**
 * The warning before an unstable explicit rope runs (System.stabilityWarning): the growth per step
 * and over the run's steps are not known here (N is not a parameter), so it gives the growth per step
 * and the remedies: symplectic Euler, and a smaller dt when one exists.
 */
export function ropeStabilityWarning(params: ParamValues, dt: number): StabilityWarning | null {
  let c: RopeConstants;
  try {
    c = ropeConstants(params);
  } catch {
    return null;
  }
  if (c.integrator !== 'explicit') return null;
  const s = ropeStabilityNumber(c, dt);
  if (!(s > 1)) return null;
  const stable = ropeExplicitStableDt(c);
  const remedies: { label: string; params?: ParamValues; dt?: number }[] = [
    { label: 'Use symplectic Euler', params: { integrator: 'symplectic' } },
  ];
  let how: string;
  if (stable > 0 && Number.isFinite(stable)) {
    const proposed = roundDown2(stable);
    remedies.push({ label: `Use dt = ${proposed} s`, dt: proposed });
    how = `Switch to symplectic Euler, or lower dt to at most ${proposed} s.`;
  } else
    how =
      'No dt makes it stable without air drag (a sideways vibration of the rope is undamped, and explicit Euler lets it grow at every dt): switch to symplectic Euler, or add air drag.';
  const growth = Number.isFinite(s) ? `${s.toPrecision(3)}×` : 'without bound';
  const symplectic = ropeStabilityNumber({ ...c, integrator: 'symplectic' }, dt);
  const symplecticNote =
    symplectic <= 1
      ? ` (Symplectic Euler is stable at this dt: its dt·ω_max/2 is ${symplectic.toPrecision(3)}.)`
      : ` (Symplectic Euler too needs a smaller dt here: its dt·ω_max/2 is ${symplectic.toPrecision(3)}.)`;
  return {
    message: `Explicit Euler is unstable on this rope: a small disturbance can grow ${growth} a step (a bound over every motion of the chain). ${how}${symplecticNote}`,
    remedies,
  };
}

/** Particle j's name among M: 'tip' (the last), 'hand' or 'anchor' (a held or pinned first), else 'particle j+1'. */
function particleName(j: number, M: number, held: boolean, anchored: boolean): string {
  if (j === M - 1) return 'tip';
  if (j === 0) return held ? 'hand' : anchored ? 'anchor' : 'particle 1';
  return `particle ${j + 1}`;
}

/**
 * A rope's sizes and layout: M particles of 4 states each (x, y, ẋ, ẏ), plus the hand's offset from
 * the anchor (2 more) in 'hand' mode; the input is that offset (2) or a god force on every particle
 * (2M). The tip is the default body; 'initial-velocity' frees every velocity but an anchored first
 * particle's (pinned or held). RopeModel takes its sizes from here.
 */
export function ropeShape(constants: RopeConstants, dt: number, controls: ControlMode): ModelShape {
  if (!(dt > 0) || !Number.isFinite(dt)) throw new RangeError(`dt must be > 0, got ${dt}`);
  const M = constants.particles;
  const held = controls === 'hand';
  const anchored = held || constants.anchor === 'pinned';
  const bodies: BodyLayout[] = [];
  for (let j = 0; j < M; j++) {
    const name = particleName(j, M, held, anchored);
    const body = { name, x: 4 * j, y: 4 * j + 1, vx: 4 * j + 2, vy: 4 * j + 3 };
    bodies.push(j === 0 && anchored ? { ...body, constraint: held ? 'held' : 'pinned' } : body);
  }
  const first = anchored ? 1 : 0;
  const velocityIndices = new Int32Array(2 * (M - first));
  for (let j = first; j < M; j++) {
    velocityIndices[2 * (j - first)] = 4 * j + 2;
    velocityIndices[2 * (j - first) + 1] = 4 * j + 3;
  }
  return {
    nx: 4 * M + (held ? 2 : 0),
    na: held ? 2 : 2 * M,
    dt,
    bodies,
    defaultBody: M - 1,
    velocityIndices,
  };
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
 *          phi < 1e-19 (miss and speed below 1e-9) in 28 iterations.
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
  shape: (setup: ModelSetup) => ropeShape(ropeConstants(setup.params), setup.dt, setup.controls),
  stabilityWarning: ropeStabilityWarning,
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
  // The held end with no effort term has no limit on its speed: the whip's optimum moves it at
  // hundreds of m/s, which the room should hear is not a hand's motion.
  const unlimited =
    held && !parts.effort
      ? '. Nothing limits the hand’s speed (effort weight 0), so it may move faster than a real hand could'
      : '';
  return `${how} ${so}${gentle}${unlimited}`;
}
