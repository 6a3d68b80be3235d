/**
 * The System seam: everything a physical system declares so that the rest of the app (optimizers,
 * gradient methods and checks, the stability estimate, the table, the worker, the charts, the CLI and
 * the scenario format) works on it without knowing which system it is. This is the lecture's step 1
 * in code: a discretized system x_{i+1} = S(x_i, a_i), here with its derivatives as products.
 *
 * A system is a module under src/core/systems/ exporting one `System` value, listed in the registry
 * (src/core/systems/index.ts). Nothing else may need to change to add one (a test registers a made-up
 * system with nx = 6 to prove it).
 *
 * Three layers:
 *   ParamSpec  one row of the system's parameter table (name, unit, default, range, plain words). The
 *              scenario validation and its messages, the app's fields and help texts, the CLI's
 *              `--param name=value` flags and a section of docs/model.md are generated from the table,
 *              so a range exists in exactly one place (src/core/params.ts reads it).
 *   System     the description: id, title, parameter table, control modes, presets, and `compile`.
 *   Model      one compiled parameter set: the sizes (nx, na), the body layout, and the kernels.
 *
 * Kernels (on Model) follow the point mass's conventions (src/core/systems/pointMass/pointMass.ts):
 * - flat Float64Arrays with stride nx for states (x_i = x[nx i .. nx i + nx - 1]) and stride na for
 *   per-step inputs (a_i = a[ao + na i ..]);
 * - allocation-free and alias-safe (read inputs into locals or scratch owned by the model before
 *   writing, so an output may be the same region as an input);
 * - every function beside its derivative, and derivatives as products only: a tangent (Jacobian-vector)
 *   and an adjoint (vector-Jacobian) kernel. No dense Jacobians: a rope has hundreds of states.
 * - sweeps run a stretch of steps (between two keyframes) in one call, so the hot loops keep their
 *   state in locals and one polymorphic call per stretch costs nothing measurable. The per-step kernels
 *   are the tests' oracles for the sweeps.
 */
import type { ControlMode, Keyframe, Preset, Scenario, SystemId } from './scenarioTypes.ts';

export type { ControlMode, SystemId } from './scenarioTypes.ts';

/**
 * One way of choosing the controls u (a scenario's `controls`): which components of x_0 and which
 * per-step inputs are free, and what the inputs are. The layout of u follows from it
 * (src/core/controls.ts): u = [x_0[velocityIndices] when `velocity`, then a_0 .. a_{N-1} when the
 * inputs are not 'none'].
 */
export interface ControlModeSpec {
  /** As written in scenario files and links (`"controls": "forces"`). */
  readonly id: ControlMode;
  /** The control menu's words, e.g. 'Per-step forces aᵢ'. */
  readonly label: string;
  /** Whether the initial velocity (the model's velocityIndices of x_0) is free. */
  readonly velocity: boolean;
  /**
   * What the per-step inputs a_i are: none, forces (accelerations in m/s², drawn as arrows and kept
   * small by the effort weight), or positions (a held end's place, drawn by that body's own path).
   */
  readonly inputs: 'none' | 'forces' | 'positions';
}

/** The standard modes: the lecture's initial velocity, the god forces, or both. */
export const INITIAL_VELOCITY_MODE: ControlModeSpec = {
  id: 'initial-velocity',
  label: 'Initial velocity v₀',
  velocity: true,
  inputs: 'none',
};
export const FORCES_MODE: ControlModeSpec = {
  id: 'forces',
  label: 'Per-step forces aᵢ',
  velocity: false,
  inputs: 'forces',
};
export const BOTH_MODE: ControlModeSpec = {
  id: 'both',
  label: 'Both v₀ and aᵢ',
  velocity: true,
  inputs: 'forces',
};
/** The standard modes, in the control menu's order. */
export const STANDARD_CONTROL_MODES: readonly ControlModeSpec[] = [
  INITIAL_VELOCITY_MODE,
  FORCES_MODE,
  BOTH_MODE,
];

/** The control mode `id` of a system, or undefined when the system does not offer it. */
export function controlModeOf(system: Pick<System, 'controlModes'>, id: string): ControlModeSpec | undefined {
  return system.controlModes.find((m) => m.id === id);
}

/** Fields shared by every parameter row. */
interface ParamBase {
  /** Key in `Scenario.params`, in JSON files and links, and in the CLI's `--param name=value`. */
  readonly name: string;
  /** Short label for the app's field, e.g. 'Gravity g'. */
  readonly label: string;
  /** SI unit as shown, e.g. 'm/s²', '1/m'; '' when dimensionless. */
  readonly unit: string;
  /** One or two plain sentences: the field's help text and the docs' description. */
  readonly describe: string;
  /** Older CLI flags kept as aliases of `--param name=…`, e.g. ['gravity'] for `--gravity`. */
  readonly cliAliases?: readonly string[];
}

/** A scalar parameter in [min, max] (exclusive at min when minExclusive). */
export interface NumberParam extends ParamBase {
  readonly kind: 'number';
  readonly default: number;
  readonly min: number;
  readonly max: number;
  readonly minExclusive?: boolean;
  /** Whole numbers only (e.g. a particle count). */
  readonly integer?: boolean;
}

/** A 2-vector parameter, each component in [min, max] (e.g. wind [wx, wy] in m/s). */
export interface PairParam extends ParamBase {
  readonly kind: 'pair';
  readonly default: readonly [number, number];
  readonly min: number;
  readonly max: number;
}

/** One of a few named choices (e.g. the contact handling 'toi' | 'naive'). */
export interface ChoiceParam extends ParamBase {
  readonly kind: 'choice';
  readonly default: string;
  readonly choices: readonly { readonly value: string; readonly label: string; readonly describe: string }[];
  /**
   * For a choice of how contacts are computed: which value is the naive approximation (its gradient is
   * that of a different simulation) and which the exact motion it stands for. The gradient checks then
   * say why the naive gradient differs from finite differences, and compare with the exact one.
   */
  readonly contactHandling?: { readonly naive: string; readonly exact: string };
}

export type ParamSpec = NumberParam | PairParam | ChoiceParam;

/** A parameter's value: number, pair or choice, matching its spec's kind. */
export type ParamValue = number | readonly [number, number] | string;

/** A system's parameter values by name (validated: every name of the table present, each in range). */
export type ParamValues = Readonly<Record<string, ParamValue>>;

/**
 * Where one body's position and velocity sit in the state vector (indices into x_i). Keyframes address
 * a body by its index in `Model.bodies`; the chart draws bodies from this, never from a literal 4.
 */
export interface BodyLayout {
  readonly name: string;
  readonly x: number;
  readonly y: number;
  readonly vx: number;
  readonly vy: number;
  /**
   * What holds the body, when something does: 'pinned', it stays at the start position and no
   * control moves it (a keyframe on it can never move it); 'held', it goes exactly where the hand's
   * control puts it (a keyframe on it asks the hand itself to be there). Absent for a free body.
   */
  readonly constraint?: 'pinned' | 'held';
}

/** A contact found along a trajectory (a bounce), for drawing, the readout and the discontinuity lab. */
export interface Contact {
  /** The step i whose update x_i -> x_{i+1} contains the contact. */
  readonly step: number;
  /** Fraction of that step at the impact, in [0, 1] (1 for the naive mode, which reflects at the end). */
  readonly fraction: number;
  /** Which body (index into Model.bodies). */
  readonly body: number;
  /** Which surface: 'floor', 'left wall', 'right wall', 'ledge', ... */
  readonly surface: string;
  /** Where, in m. */
  readonly x: number;
  readonly y: number;
  /**
   * True on the last contact of a step that reached the model's cap of contacts per step with a
   * further one ahead: the ball was stopped there for the rest of the step (it would else have gone
   * through that surface).
   */
  readonly capped?: true;
}

/** What `compile` needs besides the parameter values. */
export interface ModelSetup {
  /** Timestep in s (> 0). */
  readonly dt: number;
  readonly params: ParamValues;
  /** The scenario's control mode: a system may size its per-step input by it (a rope's hand vs forces). */
  readonly controls: ControlMode;
}

/**
 * One compiled system: sizes, layout, and kernels. Parameters live in fields so the hot loops read
 * them from one object. `na` may be 0 only if the system offers no per-step control mode.
 */
export interface Model {
  /** State size: x_i has nx components. */
  readonly nx: number;
  /** Per-step input size: a_i has na components (the god force, or a rope's hand position). */
  readonly na: number;
  /** Timestep in s. */
  readonly dt: number;
  /** The bodies keyframes and the chart address (at least one). */
  readonly bodies: readonly BodyLayout[];
  /** The body a new keyframe addresses by default (0 for one body; a rope's tip). */
  readonly defaultBody: number;
  /**
   * The components of x_0 that the 'initial-velocity' (and 'both') control mode frees, in the order they
   * take in u. x_0 component velocityIndices[j] is u_j. The point mass: [2, 3].
   */
  readonly velocityIndices: Int32Array;

  /**
   * out[o .. o+nx-1] = the initial state x_0 from the scenario's start (position [x, y] in m of the first
   * body or the rope's anchor, velocity [vx, vy] in m/s), before controls overwrite velocityIndices.
   */
  initialState(
    out: Float64Array,
    o: number,
    position: readonly [number, number],
    velocity: readonly [number, number],
  ): Float64Array;

  /** out[o..] = S(x[xo..], a[ao..]). Alias-safe. Returns out. */
  step(out: Float64Array, o: number, x: Float64Array, xo: number, a: Float64Array, ao: number): Float64Array;
  /**
   * Tangent: out[o..] = (dS/dx) dx[dxo..] + (dS/da) da[dao..] at state x[xo..] with input a[ao..]
   * (`da` null: the input does not move). Alias-safe (out may be dx). Returns out.
   */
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
  ): Float64Array;
  /**
   * Adjoint: outL[lo..] = (dS/dx)^T l[lio..] and, when outA is given, outA[oa..] = (dS/da)^T l[lio..],
   * at state x[xo..] with input a[ao..]. Alias-safe (outL may be l).
   */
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
  ): void;

  /**
   * Simulates steps from..to-1 in place in x (stride nx): x_{i+1} = S(x_i, a_i), a_i = inputs[io + stride i ..].
   * stride 0 with a zero input means no per-step control.
   */
  simulateSweep(
    x: Float64Array,
    from: number,
    to: number,
    inputs: Float64Array,
    io: number,
    stride: number,
  ): void;
  /**
   * One tangent carried over steps from..to-1 along the stored trajectory x (inputs as in
   * simulateSweep): dx[o..] <- (dS/dx_i) dx + (dS/da_i) da_i with da_i = da[dao + na i ..], or no input
   * direction when da is null.
   */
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
  ): void;
  /**
   * Backwards over steps to-1 .. from: l[lo..] <- (dS/dx_i)^T l and, when outA is given,
   * outA[oa + na i ..] = (dS/da_i)^T l_{i+1}. On entry l holds the adjoint of x_to, on exit that of
   * x_from (before step from's own objective terms are added).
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
  ): void;

  /** Contacts along the trajectory x over steps 0..steps-1 (systems with contacts only). */
  contacts?(x: Float64Array, inputs: Float64Array, io: number, stride: number, steps: number): Contact[];
  /**
   * A dimensionless number that exceeds 1 when the time discretization itself is unstable along the
   * trajectory (the point mass: max c |v - w| dt; a stiff rope: dt ω_max / 2), with what it measures.
   */
  stabilityNumber?(x: Float64Array, steps: number): number;
  /** Plain words for the stability number, e.g. 'c·|v−w|·dt'. */
  readonly stabilityLabel?: string;

  /**
   * Optional: the system's own keyframe terms, replacing the body-position terms of objective.ts (a
   * grid system compares a keyframe's whole density image with a target image). Built once per
   * objective from the scenario's keyframes; keyframes then need not address a body.
   */
  keyframeTerms?(keyframes: readonly Keyframe[]): KeyframeTerms;
  /**
   * Optional: why a run of `steps` steps with `nu` controls is refused (its memory above the system's
   * stated bound), or null when it fits. Checked by validateProblem before any buffer is allocated.
   */
  sizeProblem?(steps: number, nu: number): string | null;
  /**
   * Optional: the state is a field on a square grid (the smoke's density), drawn as an image rather
   * than as bodies; frames then carry the field at the steps shown (src/worker/fieldFrame.ts).
   */
  readonly field?: FieldView;
  /**
   * Whether the states depend linearly (affinely) on the controls, so the first-order prediction of
   * the next arc is exact (the point mass without drag). Absent: not known to be.
   */
  readonly linearInControls?: boolean;
  /**
   * What makes the motion nonlinear in the controls, in plain words for the predicted arc's note
   * ('the springs: …'), or '' when it is linear (the prediction from the sensitivities is then exact).
   */
  readonly nonlinearity?: string;
  /**
   * Optional: the weight mu of a smoothness-in-time term on the per-step inputs, mu Σ_i |a_{i+1} - a_i|²,
   * that the objective adds (src/core/objective.ts); absent or 0: none.
   */
  readonly controlSmoothness?: number;
}

/** What the app draws of a state that is a field of cells on the unit square (Model.field). */
export interface FieldView {
  /** Cells per side n: cell (i, j) is the square [i/n, (i+1)/n] × [j/n, (j+1)/n], row 0 at the bottom. */
  readonly side: number;
  /** Where the n² cell values sit in a state: cell (i, j) at x_s[offset + j n + i]. */
  readonly offset: number;
  /**
   * out[o .. o + 2 m²) = the wind that steers step `step`, averaged over the cells of an m × m lattice
   * (ax, ay per lattice cell, row by row from the bottom; lattice cell (I, J) covers cells
   * ⌊I n / m⌋ .. ⌊(I + 1) n / m⌋ - 1): the controls' acceleration in m/s² when the mode has per-step
   * inputs (a_s = inputs[io + stride s ..]), else the state's own velocity in m/s (the
   * initial-velocity mode, whose controls are x_0's velocity). x is the trajectory (stride nx).
   */
  arrows(
    out: Float64Array,
    o: number,
    m: number,
    x: Float64Array,
    inputs: Float64Array,
    io: number,
    stride: number,
    step: number,
  ): void;
}

/**
 * The fixed surroundings of a scene (a floor, walls, a ledge), as geometry in m that the app draws
 * beneath the motion; a coordinate of ±Infinity reaches past any view (a floor runs under all of it).
 */
export interface Scene {
  /** Solid regions, each a closed polygon (drawn filled). */
  readonly solids: readonly { readonly x: readonly number[]; readonly y: readonly number[] }[];
  /**
   * Segments by style: 'edge', a solid's boundary; 'top', a surface to land on (drawn thicker, on its
   * own, named `name` with the hover text `label`).
   */
  readonly segments: readonly SceneSegment[];
  /** Points the view keeps on screen; x null: at the start's x (a floor's height under the throw). */
  readonly keepInView: readonly (readonly [number | null, number])[];
  /**
   * Places the surfaces make that the app names on the chart (a cup: the gap between a ledge's side
   * and a wall); absent: none.
   */
  readonly places?: readonly ScenePlace[];
  /** What the solids are, for a saved figure's legend ('floor and ledge'); absent: 'surfaces'. */
  readonly legend?: string;
}

/** A named place of a scene: its outline (drawn thicker), its name written at `at`, its hover text. */
export interface ScenePlace {
  /** The trace's name and the word written on the chart: 'cup'. */
  readonly name: string;
  /** Hover text: 'cup between the ledge and the right wall, 0.8 m wide and 1.2 m deep'. */
  readonly label: string;
  /** The outline, a polyline in m (a cup: down one side, across its floor, up the other). */
  readonly x: readonly number[];
  readonly y: readonly number[];
  /** Where the name is written, in m, and which way from there (Plotly's textposition words). */
  readonly at: readonly [number, number];
  readonly textPosition: 'top left' | 'top right';
}

export interface SceneSegment {
  readonly x0: number;
  readonly y0: number;
  readonly x1: number;
  readonly y1: number;
  readonly style: 'edge' | 'top';
  /** A 'top' segment's trace name and hover text. */
  readonly name?: string;
  readonly label?: string;
}

/** The system-independent parts of a scenario's header sentence (src/ui/subtitle.ts makes them). */
export interface SentenceParts {
  /** What the keyed body does: 'is at the target at step 9', 'passes through the 3 targets at …'. */
  readonly goal: string;
  /** When: 'at step 9', 'at steps 20, 40 and 60', 'between steps 5 and 60'. */
  readonly atSteps: string;
  /** Whether an effort weight acts on per-step inputs (the sentence adds what it keeps small). */
  readonly effort: boolean;
}

/**
 * The standard sentence of a thrown body: "chooses the throw and a push at every step so the ball is
 * at the target at step 9, keeping the pushes small" for the standard control modes.
 */
export function throwSentence(s: Pick<Scenario, 'controls'>, subject: string, parts: SentenceParts): string {
  const what =
    s.controls === 'forces'
      ? 'a push at every step'
      : s.controls === 'both'
        ? 'the throw and a push at every step'
        : 'the throw';
  return `chooses ${what} so ${subject} ${parts.goal}${parts.effort ? ', keeping the pushes small' : ''}`;
}

/**
 * The lecture's worked numbers (the app's lesson panel, src/core/lesson.ts): what a system offers
 * that has them (the point mass). Reads a model this system compiled.
 */
export interface SystemLesson {
  /** out[0 .. nx·nx-1] = ∂S/∂x at x[xo ..], row-major. */
  stepJacobianX(model: Model, out: Float64Array, x: Float64Array, xo: number): Float64Array;
  /** out[0 .. nx·na-1] = ∂S/∂a, row-major (constant). */
  stepJacobianU(model: Model, out: Float64Array): Float64Array;
  /** The step's physics at state x[o ..]: the constants and accelerations the lesson shows. */
  physics(model: Model, x: Float64Array, o: number): LessonPhysics;
}

/** The lecture's physical quantities at one state (SI units). */
export interface LessonPhysics {
  readonly gravity: number;
  readonly drag: number;
  readonly wind: [number, number];
  readonly gravityAcceleration: [number, number];
  readonly dragAcceleration: [number, number];
  readonly relativeVelocity: [number, number];
  readonly relativeSpeed: number;
}

/**
 * A system's keyframe terms (Model.keyframeTerms): keyframe k's term is |r_k|² with residuals r_k, a
 * function of the state x_{s_k} alone (s_k its step). Allocation-free; x[xo ..] is that state.
 */
export interface KeyframeTerms {
  /** Number of residuals of keyframe k. */
  residualCount(k: number): number;
  /** Keyframe k's term |r_k|² at the state x[xo ..]. */
  term(k: number, x: Float64Array, xo: number): number;
  /** A size of keyframe k's mismatch for the readout (the smoke: the RMS density difference). */
  error(k: number, x: Float64Array, xo: number): number;
  /** out[o ..] += scale ∂|r_k|²/∂x at x[xo ..]. */
  addGradient(k: number, out: Float64Array, o: number, x: Float64Array, xo: number, scale: number): void;
  /** out[ro ..] = r_k(x[xo ..]). */
  residuals(k: number, out: Float64Array, ro: number, x: Float64Array, xo: number): void;
  /** out[ro ..] = (∂r_k/∂x) dx[dxo ..]. */
  residualTangent(k: number, out: Float64Array, ro: number, dx: Float64Array, dxo: number): void;
  /** out[o ..] += (∂r_k/∂x)ᵀ w[wo ..]. */
  addResidualAdjoint(k: number, out: Float64Array, o: number, w: Float64Array, wo: number): void;
  /** Moves the targets to those of `keyframes` (same count, steps and weights); no allocation. */
  retarget(keyframes: readonly Keyframe[]): void;
}

/** A compiled model's sizes and layout, known without compiling it (System.shape). */
export type ModelShape = Pick<
  Model,
  'nx' | 'na' | 'dt' | 'bodies' | 'defaultBody' | 'velocityIndices' | 'sizeProblem'
>;

/** A physical system: the description the registry holds. */
export interface System {
  readonly id: SystemId;
  /** Human title, e.g. 'Point mass', 'Bouncing ball'. */
  readonly title: string;
  /** One plain sentence for the system menu and the docs. */
  readonly describe: string;
  /** The parameter table (not including N and dt, which every system has). */
  readonly params: readonly ParamSpec[];
  /** The control modes this system offers (the first is its default), e.g. STANDARD_CONTROL_MODES. */
  readonly controlModes: readonly ControlModeSpec[];
  /**
   * Its ready-made scenarios, in the preset menu's order (after the earlier systems'); ids unique over
   * all systems. The default system's first preset is the app's default scenario.
   */
  readonly presets?: readonly Preset[];
  /**
   * The header's sentence after the optimizer's name, e.g. "chooses the throw so the ball is at the
   * target at step 9" (the app adds "Gradient descent " before and ". Drag the target." after).
   * Absent: throwSentence with "the <title>".
   */
  describeScenario?(s: Scenario, parts: SentenceParts): string;
  /**
   * What to do when the stability number exceeds 1, completing "… reaches 1.3 along the arc, and ":
   * absent, "its time discretization needs it below 1. Lower the timestep dt."
   */
  readonly stabilityAdvice?: string;
  /** The fixed surroundings for validated parameters (absent or empty: none). */
  scene?(params: ParamValues): Scene;
  /** The lecture's worked numbers (the point mass only): the lesson panel's capability. */
  readonly lesson?: SystemLesson;
  /**
   * The sizes and layout a compiled model has, without its kernels: what validation and the page need.
   * Required of a system whose kernels are listed apart (src/core/systems/physics.ts); a system that
   * carries `compile` itself may leave it out (its compile then answers). Throws where compile would.
   */
  shape?(setup: ModelSetup): ModelShape;
  /**
   * Compiles validated parameter values; throws only on values validation lets through by mistake.
   * The shipped systems leave it out and list their kernels in src/core/systems/physics.ts, so that
   * the page's own script, which describes and validates scenarios but never simulates, does not
   * carry them; a test's made-up system or a lazily loaded one carries it here.
   */
  compile?(setup: ModelSetup): Model;
  /**
   * Optional: the target shapes a keyframe's `shape` may name (the smoke's density images), in menu
   * order. A system without them refuses a keyframe with a shape.
   */
  readonly targetShapes?: readonly { readonly value: string; readonly label: string }[];
  /**
   * Optional: the lesson panel's text for a system without the lecture's worked numbers (those are
   * the point mass's): a few short paragraphs in plain words, formulas in Unicode.
   */
  readonly lessonText?: readonly string[];
  /**
   * Optional: out[0 .. n²) = keyframe `keyframe`'s target image on an n × n grid of cells (cell
   * (i, j) at j n + i, row 0 at the bottom), as the keyframe terms compare it: the app outlines it,
   * the CLI writes it. Systems with targetShapes have it.
   */
  targetImage?(out: Float64Array, n: number, keyframe: Keyframe, params: ParamValues): Float64Array;
  /**
   * Optional: the curvature constant c2 of L-BFGS's strong Wolfe line search on this system's
   * problems, in (1e-4, 1) (absent: LBFGS_DEFAULTS.curvature, 0.9, the usual quasi-Newton value,
   * which takes the step t = 1 whenever the slope has flattened by a tenth). A system whose
   * quasi-Newton steps stay short for long stretches (the slope at t = 1 still half of the slope at
   * 0, iteration after iteration) sets a smaller one, so the search goes on to a longer step: fewer
   * iterations for a few more evaluations.
   */
  readonly lbfgsCurvature?: number;
  /**
   * Optional: loads the system's kernels when they sit in a chunk of their own (the smoke's are too
   * big for the page's script, which never runs a kernel). Until it resolves, `compile` gives a
   * model with the sizes and layout only, whose kernels throw. The worker and the CLI await
   * loadSystems() (src/core/systems/index.ts) before their first problem; a test setup does too.
   */
  load?(): Promise<void>;
  /**
   * A warning to give before a run whose time discretization is itself unstable (validated
   * parameters and dt), with the changes that fix it, or null. Shown where the parameters are
   * entered, with one button per remedy, and printed by the CLI.
   */
  stabilityWarning?(params: ParamValues, dt: number): StabilityWarning | null;
  /**
   * Optional: why the start position cannot be simulated with these (validated) parameters, e.g. a
   * ball inside a solid, which the contacts would let it fly out of or through; each problem at the
   * field it names (`start.position`, and the parameter that put the solid there, so the field where
   * either was entered shows it). Empty when the start is fine. Checked by validateScenario.
   */
  startProblems?(params: ParamValues, position: readonly [number, number]): StartProblem[];
  /**
   * Optional: the first problem of a keyframe's brush strokes (Keyframe.strokes, for systems whose
   * targets are images), as a path below `strokes` ('' or e.g. '[2].radius') and its message, or null
   * when they are fine (LIMITS bounds them). Absent: the system's keyframes take no strokes.
   */
  strokesProblem?(strokes: unknown): { readonly path: string; readonly message: string } | null;
}

/** One problem of a start position (System.startProblems): a field path and its message. */
export interface StartProblem {
  readonly field: string;
  readonly message: string;
}

/** What stabilityWarning returns: the sentence and the one-click remedies. */
export interface StabilityWarning {
  readonly message: string;
  /** Each a button: its label, and the parameter values and/or dt it sets. */
  readonly remedies: readonly {
    readonly label: string;
    readonly params?: ParamValues;
    readonly dt?: number;
  }[];
}

/** A system's kernels listed apart from its description (src/core/systems/physics.ts). */
export interface SystemPhysics {
  readonly id: SystemId;
  /** Compiles validated parameter values; throws only on values validation lets through by mistake. */
  compile(setup: ModelSetup): Model;
}

/** The shape of `system`'s model for `setup`: its `shape`, or its compiled model's when it has none. */
export function systemShape(system: System, setup: ModelSetup): ModelShape {
  if (system.shape) return system.shape(setup);
  if (system.compile) return system.compile(setup);
  throw new Error(`system '${system.id}' has neither a shape nor a compile`);
}
