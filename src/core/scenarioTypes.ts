/**
 * The scenario format's types: the plain JSON data a scenario file, a link and the worker's configure
 * message carry. A leaf module (it imports nothing), so that the System interface (src/core/system.ts)
 * and every system's presets can name a Scenario without importing the format's validation, which
 * reads the registry of systems (src/core/scenario.ts): no import cycle through the registry.
 */
/** A system's registry key, as written in scenario files (`"system": "bounce"`). */
export type SystemId = string;

/**
 * Which components of the control vector u are free: the id of one of the scenario's system's control
 * modes (`System.controlModes`, src/core/system.ts). Every system may offer the three standard ones,
 * 'initial-velocity', 'forces' and 'both'; a system may add its own (a rope's held end).
 */
export type ControlMode = string;

/** How the gradient is computed: forward sensitivities, the adjoint, central finite differences, or chosen. */
export type GradientMethod = 'auto' | 'forward' | 'adjoint' | 'fd';
export const GRADIENT_METHODS: readonly GradientMethod[] = ['auto', 'forward', 'adjoint', 'fd'];

/** Optimizers of the core (src/core/optimizers). */
export type OptimizerMethod = 'gd' | 'gd-line-search' | 'momentum' | 'adam' | 'gauss-newton' | 'lbfgs';
export const OPTIMIZER_METHODS: readonly OptimizerMethod[] = [
  'gd',
  'gd-line-search',
  'momentum',
  'adam',
  'gauss-newton',
  'lbfgs',
];

/** A goal at one timestep: be at `position` (and, if given, move with `velocity`) at step `step`. */
export interface Keyframe {
  /** Timestep index k, 0..steps. */
  step: number;
  /** Target position [x, y] in m. */
  position: [number, number];
  /** Optional target velocity [vx, vy] in m/s; null when only the position matters. */
  velocity: [number, number] | null;
  /** Weight w > 0 of this keyframe's squared error in the objective. */
  weight: number;
  /** Which body of the system (index into the model's bodies); absent: the model's defaultBody. */
  body?: number;
  /** App state: a pinned keyframe holds while another is dragged. No effect on the maths. */
  pinned?: boolean;
  /**
   * A target shape of the system's (System.targetShapes: the smoke's density images, centred on
   * `position`); absent: the system's default target.
   */
  shape?: string;
  /**
   * Brush strokes painted over the target image (systems with targetShapes: the smoke), applied in
   * order after the shape; absent or empty: the shape alone.
   */
  strokes?: TargetStroke[];
}

/**
 * One stroke of the target brush: a round brush of `radius` (m) drawn along `points`, offsets
 * [dx0, dy0, dx1, dy1, …] in m from the keyframe's `position`, so a dragged target carries its
 * painting. 'paint' raises the target to 1 under the brush, 'erase' lowers it to 0 (anti-aliased over
 * a cell, as the shapes are).
 */
export interface TargetStroke {
  mode: 'paint' | 'erase';
  radius: number;
  points: number[];
}

export interface OptimizerSettings {
  method: OptimizerMethod;
  /** Step size (learning rate) of gd, momentum and adam; initial trial step of gd-line-search. */
  stepSize: number;
  /** Momentum coefficient beta in [0, 1) (momentum only). */
  momentum: number;
  /** Iteration limit of one run. */
  maxIterations: number;
}

/** A scenario's parameter values by name (plain JSON data; the system's table says which and their ranges). */
export type ScenarioParams = Record<string, number | [number, number] | string>;

export interface Scenario {
  /** Display name. */
  name: string;
  /** The system simulated (the registry's id). */
  system: SystemId;
  /** Number of timesteps N: the trajectory has states x_0..x_N. */
  steps: number;
  /** Timestep in s. */
  dt: number;
  /** The system's parameters, one per row of its table (`System.params`). */
  params: ScenarioParams;
  /** Start position [x, y] in m and initial velocity [vx, vy] in m/s (the initial guess when it is a control). */
  start: { position: [number, number]; velocity: [number, number] };
  /** Which controls are free. */
  controls: ControlMode;
  /** Effort weight lambda >= 0 on sum_i |a_i|^2 (god forces only). */
  effort: number;
  /** The animator's goals. */
  keyframes: Keyframe[];
  optimizer: OptimizerSettings;
  gradient: GradientMethod;
}

/** A ready-made scenario of one system, offered by the app's preset menu and the CLI's `--preset`. */
export interface Preset {
  /** Unique over all systems: `--preset <id>`, the preset menu's value. */
  id: string;
  label: string;
  /** A fresh scenario each call (callers may change it). */
  scenario: () => Scenario;
}
