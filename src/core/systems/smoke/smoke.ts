/**
 * The smoke: a 2-D incompressible fluid carrying a density (a puff of smoke) on an n × n grid over the
 * unit square, steered by wind so that its density matches target images at keyframes (Treuille et
 * al. 2003, McNamara et al. 2004; DiffTaichi's smoke example). The grid, its kernels and their
 * derivatives are in grid.ts, the targets and the keyframe terms in targets.ts; docs/model.md,
 * section "Smoke", has the model in words and formulas.
 *
 * State  x = [u ((n + 1) n faces), v (n (n + 1) faces), ρ (n² cells)] (grid.ts), nx = 2 n (n + 1) + n².
 * Input  'forces': an acceleration (m/s² on a 1 m square) on every free face, na = 2 n (n - 1)
 *          (periodic: 2 n²)
 *          (u faces then v faces, grid.faces' order);
 *        'wind': the coefficients of a k × k lattice of smooth bumps per velocity component,
 *          na = 2 k², each bump exp(-½ |p - c_b|² / σ²) with centres c_b = ((b_x + ½)/k, (b_y + ½)/k)
 *          and σ = 0.6 / k, so a few controls can be compared with many;
 *        'initial-velocity': none (na = 0); the controls are x_0's interior faces (DiffTaichi's task).
 * The start: the puff, a disk of radius R (parameter) at the scenario's start position; the start
 * velocity fills every interior face with that uniform (vx, vy).
 *
 * The tape: the adjoint needs each step's x_i and x_{i+1} (the trajectory the Problem keeps) and
 * recomputes the rest of the step from them (forces, buoyancy, the advected velocity: O(n²) each),
 * so its memory is the trajectory, 8 nx (N + 1) bytes: 6.1 MB at n = 64, N = 60. `sizeProblem`
 * refuses a run whose trajectory and optimizer vectors would pass SMOKE_MAX_BYTES.
 *
 * This file is the description the page needs (parameters, modes, shapes, sizes: SmokeLayout); the
 * kernels are in model.ts, a chunk of their own that loadSystems() brings in (the worker and the CLI
 * await loadSystems() at start; the page never runs a kernel and does not carry them).
 */
import type { ControlMode, Keyframe } from '../../scenarioTypes.ts';
import type { BodyLayout, ControlModeSpec, KeyframeTerms, Model, ModelSetup, System } from '../../system.ts';
import { FORCES_MODE, INITIAL_VELOCITY_MODE } from '../../system.ts';
import { SMOKE_MAX_BYTES, SMOKE_PARAMS, smokeRunBytes } from './params.ts';
import { SMOKE_PRESETS } from './presets.ts';
import { strokesProblem } from './strokes.ts';
import { drawShape, paintStrokes } from './targets.ts';

export {
  SMOKE_CONTROL_VECTORS,
  SMOKE_MAX_BYTES,
  SMOKE_MAX_CELLS,
  SMOKE_MIN_CELLS,
  SMOKE_PARAMS,
  smokeParams,
  smokeRunBytes,
} from './params.ts';

/** The capitals targets.ts draws (straight strokes). */
export const SMOKE_LETTERS = 'AEFHKLMNTVWXYZ';

/** The shapes a smoke keyframe may name, in menu order. */
export const SMOKE_SHAPES: readonly { readonly value: string; readonly label: string }[] = [
  { value: 'puff', label: 'Puff (a disk)' },
  { value: 'ring', label: 'Ring' },
  { value: 'two-puffs', label: 'Two puffs' },
  ...[...SMOKE_LETTERS].map((c) => ({ value: `letter-${c}`, label: `Letter ${c}` })),
];

/**
 * The free faces of an n × n grid as state indices: u faces row by row, then v faces (walls: u at
 * i = 1..n-1, v at j = 1..n-1; periodic: u at i = 0..n-1, v at j = 0..n-1, the faces at n being those at 0).
 */
export function interiorFaces(n: number, periodic = false): Int32Array {
  const first = periodic ? 0 : 1;
  const faces = new Int32Array(2 * n * (n - first));
  const vo = (n + 1) * n;
  let q = 0;
  for (let j = 0; j < n; j++) for (let i = first; i < n; i++) faces[q++] = j * (n + 1) + i;
  for (let j = first; j < n; j++) for (let i = 0; i < n; i++) faces[q++] = vo + j * n + i;
  return faces;
}

function notLoaded(): never {
  throw new Error("the smoke's kernels are not loaded (await loadSystems() before running a smoke problem)");
}

/**
 * A compiled smoke's sizes and layout, without kernels: what the page asks of a scenario (control
 * counts, memory refusals). Its kernels throw; SmokeModel (model.ts) has them.
 */
export class SmokeLayout implements Model {
  readonly nx: number;
  readonly na: number;
  readonly dt: number;
  /** Cells per side. */
  readonly n: number;
  readonly mode: ControlMode;
  /** The puff's radius R in m. */
  readonly puffRadius: number;
  /** The blur width σ in m of the keyframe comparison (0: none). */
  readonly blurWidth: number;
  /** Wind lattice k (wind mode). */
  readonly lattice: number;
  /** Periodic square (true) or solid walls. */
  readonly periodic: boolean;
  /** μ of the objective's smoothness-in-time term μ Σ_i ‖a_{i+1} − a_i‖² on the per-step controls. */
  readonly controlSmoothness: number;
  /** The density source: rate in density per second, centre (m) and radius (m) of its disk. */
  readonly sourceRate: number;
  readonly sourceCentre: readonly [number, number];
  readonly sourceRadius: number;
  /**
   * No body: the state is a field. The chart's body reads x[0], a wall face (always 0); keyframes are
   * density images (keyframeTerms), not body positions.
   */
  readonly bodies: readonly BodyLayout[] = [{ name: 'smoke', x: 0, y: 0, vx: 0, vy: 0 }];
  readonly defaultBody = 0;
  /** The interior faces (interiorFaces): the forces' and the initial velocity's order. */
  readonly faces: Int32Array;
  readonly velocityIndices: Int32Array;
  /**
   * Why the density is not linear in the controls (forces, buoyancy and the projection are linear):
   * semi-Lagrangian advection fetches each sample from where the flow came from, and that place
   * moves with the velocity the controls make.
   */
  readonly nonlinearity =
    'advection: the flow carries the smoke and itself, and where each cell’s smoke comes from moves with the controls';

  constructor(setup: ModelSetup) {
    const p = setup.params;
    const n = p.cells as number;
    this.n = n;
    this.dt = setup.dt;
    this.mode = setup.controls;
    this.nx = 2 * n * (n + 1) + n * n;
    this.puffRadius = p.puffRadius as number;
    this.blurWidth = p.blur as number;
    this.lattice = p.windLattice as number;
    this.periodic = p.boundary === 'periodic';
    this.controlSmoothness = (p.smoothness as number | undefined) ?? 0;
    this.sourceRate = (p.sourceRate as number | undefined) ?? 0;
    this.sourceCentre = [(p.sourceX as number | undefined) ?? 0.5, (p.sourceY as number | undefined) ?? 0.2];
    this.sourceRadius = (p.sourceRadius as number | undefined) ?? 0.08;
    this.faces = interiorFaces(n, this.periodic);
    const k = this.lattice;
    this.na = setup.controls === 'forces' ? this.faces.length : setup.controls === 'wind' ? 2 * k * k : 0;
    this.velocityIndices = setup.controls === 'initial-velocity' ? this.faces : new Int32Array(0);
  }

  sizeProblem(steps: number, nu: number): string | null {
    const bytes = smokeRunBytes(this.nx, steps, nu);
    if (bytes <= SMOKE_MAX_BYTES) return null;
    const mb = (b: number): string => `${Math.round(b / 1e6).toLocaleString('en-US')} MB`;
    return `needs about ${mb(bytes)} (the trajectory of ${steps} steps on the ${this.n} × ${this.n} grid and the optimizer's vectors of ${nu.toLocaleString('en-US')} controls), above the ${mb(SMOKE_MAX_BYTES)} a smoke run may take: fewer steps, fewer cells or a coarser control mode`;
  }

  keyframeTerms(_keyframes: readonly Keyframe[]): KeyframeTerms {
    return notLoaded();
  }
  initialState(..._args: Parameters<Model['initialState']>): Float64Array {
    return notLoaded();
  }
  step(..._args: Parameters<Model['step']>): Float64Array {
    return notLoaded();
  }
  stepTangent(..._args: Parameters<Model['stepTangent']>): Float64Array {
    return notLoaded();
  }
  stepAdjoint(..._args: Parameters<Model['stepAdjoint']>): void {
    notLoaded();
  }
  simulateSweep(..._args: Parameters<Model['simulateSweep']>): void {
    notLoaded();
  }
  tangentSweep(..._args: Parameters<Model['tangentSweep']>): void {
    notLoaded();
  }
  adjointSweep(..._args: Parameters<Model['adjointSweep']>): void {
    notLoaded();
  }
}

/**
 * The smoke's own control mode: per step, the coefficients of a k × k lattice of smooth wind bumps
 * per velocity component (accelerations, kept small by the effort weight like forces).
 */
export const WIND_MODE: ControlModeSpec = {
  id: 'wind',
  label: 'Smooth wind per step (k × k bumps)',
  velocity: false,
  inputs: 'forces',
};

/** The kernels' constructor, once model.ts is loaded. */
let createModel: ((setup: ModelSetup) => Model) | null = null;

/**
 * Called by model.ts as it loads: from then on `compile` gives models with kernels. The registry
 * imports model.ts in loadSystems() only (the worker, the CLI, the tests), not from here, so the
 * page's build, which loads this description, has no copy of the kernels' chunk.
 */
export function setSmokeKernels(create: (setup: ModelSetup) => Model): void {
  createModel = create;
}

export const SMOKE: System = {
  id: 'smoke',
  title: 'Smoke',
  describe: 'A puff of smoke in a 2-D fluid, steered by wind into target shapes (density keyframes).',
  params: SMOKE_PARAMS,
  controlModes: [FORCES_MODE, WIND_MODE, INITIAL_VELOCITY_MODE],
  targetShapes: SMOKE_SHAPES,
  strokesProblem,
  presets: SMOKE_PRESETS,
  // While the wind carries the puff towards a target it does not yet overlap, L-BFGS's step t = 1
  // leaves the slope at a third to a half of its start, iteration after iteration: with c2 = 0.9 the
  // search takes it as it is, and the run crawls. With c2 = 0.3 it goes on to the longer step the
  // slope asks for, about two evaluations an iteration and far fewer iterations, after a drag above
  // all (docs/performance.md, "Smoke in the browser").
  lbfgsCurvature: 0.3,
  compile: (setup) => (createModel !== null ? createModel(setup) : new SmokeLayout(setup)),
  lessonText: [
    'The controls. At every step the wind pushes on every face of the grid: one force per velocity sample and step, u = (f₀, …, f_N−1), 2 n (n − 1) N numbers: 483,840 at n = 64 and N = 60. The density ρ is only carried by the velocity, and the objective φ(u) = Σₖ wₖ ‖ρ(tₖ) − ρ*ₖ‖² / n² + effort · Σᵢ ‖fᵢ‖² asks it to match the target image at each keyframe.',
    'Why only the adjoint can afford them. Forward sensitivities or finite differences cost one simulation per control: half a million simulations for one gradient. The adjoint runs backwards once, λᵢ = (∂S/∂xᵢ)ᵀ λᵢ₊₁ + ∂φ/∂xᵢ, and then every ∂φ/∂fᵢ = (∂S/∂fᵢ)ᵀ λᵢ₊₁ comes at once, for about the price of two simulations.',
    'What the projection does. Each step makes the wind incompressible: it solves the Poisson equation ∇²p = ∇·u* and subtracts the pressure gradient, u = u* − ∇p, so that ∇·u = 0: the smoke is pushed around, never squeezed or created. The exact projection P = I − G L⁻¹ D is a fixed linear map and symmetric, so the backward pass applies the same P.',
  ],
  targetImage: (out, n, k, params) =>
    paintStrokes(
      drawShape(out, 0, n, k.shape ?? 'puff', k.position[0], k.position[1], params.puffRadius as number),
      0,
      n,
      k.strokes,
      k.position[0],
      k.position[1],
    ),
};
