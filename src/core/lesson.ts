/**
 * The lecture's steps with the current numbers plugged in (the app's lesson panel), and the
 * first-order prediction of the arc after an optimizer step ("linearization"). Pure numerics: the
 * worker calls these when it sends a frame; the UI only formats what they return.
 *
 * Prediction. The sensitivities dx_i/du say how each state moves when u moves a little, so after a
 * step Δu the arc should be, to first order,
 *   x_i(u + Δu) ≈ x_i(u) + (dx_i/du) Δu.
 * The product (dx_i/du) Δu for every i is ONE tangent pass along the direction Δu (the lecture's
 * recursion with a single column): δx_0 = (dX0/du) Δu, δx_{i+1} = (dS/dx_i) δx_i + (dS/da_i) Δa_i.
 * When the model is linear in u (no drag: positions and velocities are affine in the initial velocity
 * and the forces) the prediction is exact; with drag it is off by O(|Δu|²), the second-order terms the
 * linearization drops.
 *
 * Lesson numbers. For one timestep i (the one the user points at, else a keyframe's step) the matrices
 * dx_i/dx_{i-1} (the model's Jacobian at x_{i-1}, drag block included), dx_0/du, and the sensitivities
 * dx_{i-1}/du, dx_i/du for two controls (the initial velocity, or the force a_{i-1} when the forces are
 * the controls), plus each keyframe's term of phi and its share of the gradient (the chain rule
 * dphi/du_j = sum_k 2 w_k (x_{s_k} - x̂_k) . dx_{s_k}/du_j), worked to numbers.
 *
 * The prediction works for any system (through the Model's kernels); the lesson numbers are the
 * lecture's, for a system with the `lesson` capability only (System.lesson: the point mass's gravity,
 * drag and dense 4 x 4 Jacobians): `hasLesson` says whether a problem has them, `systemHasLesson`
 * whether a scenario's system does (the same rule).
 */
import type { Problem } from './problem.ts';
import { optimizerById } from './optimizerMethods.ts';
import { simulate } from './simulate.ts';
import type { BodyLayout, SystemId } from './system.ts';
import { systemById } from './systems/index.ts';

/**
 * [1, 0, 1]: e_x at offset 0 and e_y at offset 1, the input direction of one force control. Marked
 * pure so that a bundle taking only systemHasLesson from this module (the UI's lesson panel) drops it.
 */
const UNIT = /* @__PURE__ */ new Float64Array([1, 0, 1]);

/**
 * Whether the lesson panel's numbers exist for a scenario of this system: one with the `lesson`
 * capability (the lecture's point mass). The one rule: the worker asks it of its problem
 * (`hasLesson`), the UI's lesson panel of the scenario it shows (so the panel says so before the new
 * system's first frame).
 */
export function systemHasLesson(system: SystemId): boolean {
  return systemById(system)?.lesson !== undefined;
}

/** Whether the lesson panel's numbers exist for this problem: `systemHasLesson` of its system. */
export function hasLesson(p: Problem): boolean {
  return p.system.lesson !== undefined;
}

/**
 * Whether the model is linear in the controls, so the first-order prediction is exact (the point mass
 * without drag: Model.linearInControls). False when unknown: other systems do not say.
 */
export function isLinearModel(p: Problem): boolean {
  return p.model.linearInControls === true;
}

/**
 * x(u) + (dx/du)(u) (uNext - u) for every timestep, on buffers allocated once per problem.
 */
export class ArcPrediction {
  private readonly problem: Problem;
  /** The predicted trajectory, flat with the model's stride nx (the point mass: [x, y, xdot, ydot]), N + 1 states. */
  readonly trajectory: Float64Array;
  /** The step Δu = uNext - u (length nu). */
  private readonly step: Float64Array;

  constructor(problem: Problem) {
    this.problem = problem;
    this.trajectory = new Float64Array(problem.model.nx * (problem.steps + 1));
    this.step = new Float64Array(problem.nu);
  }

  /**
   * Writes the first-order prediction of x(uNext) made at u into `trajectory` and returns it: one
   * simulation of u and one tangent pass along Δu. Leaves the trajectory of u in problem.x.
   * Allocation-free.
   */
  predict(u: Float64Array, uNext: Float64Array): Float64Array {
    const p = this.problem;
    const { model, layout, steps } = p;
    const du = this.step;
    for (let j = 0; j < du.length; j++) du[j] = uNext[j]! - u[j]!;
    const x = simulate(p, u);
    const t = this.trajectory;
    const { inputs, inputOffset, inputStride } = p;
    const nx = model.nx;
    // δx_0 = (dX0/du) Δu: the start position is fixed; the velocity moves with the velocity controls.
    layout.initialStateTangent(t, 0, du);
    // δx_{i+1} = (dS/dx_i) δx_i + (dS/da_i) Δa_i, written one state further each step.
    const forces = layout.hasForces ? du : null;
    const f0 = layout.forceOffset;
    for (let i = 0; i < steps; i++)
      model.stepTangent(
        t,
        nx * (i + 1),
        x,
        nx * i,
        inputs,
        inputOffset + inputStride * i,
        t,
        nx * i,
        forces,
        f0 + model.na * i,
      );
    for (let k = 0; k < t.length; k++) t[k]! += x[k]!;
    return t;
  }
}

/** The largest distance in m between one body's positions on two trajectories (stride nx, same length). */
export function maxPositionGap(
  a: Float64Array,
  b: Float64Array,
  nx: number,
  body: Pick<BodyLayout, 'x' | 'y'>,
): number {
  let worst = 0;
  const ix = body.x,
    iy = body.y;
  for (let o = 0; o + nx <= a.length && o + nx <= b.length; o += nx) {
    const d = Math.hypot(a[o + ix]! - b[o + ix]!, a[o + iy]! - b[o + iy]!);
    if (!(d <= worst)) worst = d; // NaN counts as the worst
  }
  return worst;
}

/** One keyframe's part of the objective and of the gradient, for the lesson panel. */
export interface LessonKeyframe {
  /** Its timestep s. */
  step: number;
  weight: number;
  /** x_s = [x, y, xdot, ydot] at the iterate. */
  state: number[];
  /** [x̂, ŷ, v̂x, v̂y] (the velocity entries only when hasVelocity). */
  target: number[];
  hasVelocity: boolean;
  /** w (|p_s - p̂|² + |v_s - v̂|²): its term of phi. */
  term: number;
  /** dx_s/du for the shown controls, row-major 4 x ncols: [r * ncols + jj]. */
  sensitivity: number[];
  /** Its share of dphi/du_j for the shown controls: 2 w sum_r (x_s[r] - x̂[r]) dx_s[r]/du_j. */
  gradient: number[];
}

/** What the lesson panel shows for the current iterate (every number computed here, none in the UI). */
export interface LessonNumbers {
  /** The iteration these numbers are for. */
  iteration: number;
  /** The timestep i whose update and matrices are shown (1..N). */
  step: number;
  /** N. */
  steps: number;
  /** Model parameters: dt in s, g in m/s², c in 1/m, wind in m/s. */
  dt: number;
  gravity: number;
  drag: number;
  wind: number[];
  /** x_0, the start state (position fixed, velocity from u or fixed). */
  initialState: number[];
  /** x_{i-1} and x_i. */
  previousState: number[];
  state: number[];
  /** The accelerations of the step from x_{i-1} to x_i in m/s²: gravity [0, -g], drag -c|r|r, god force a_{i-1} (zero when none). */
  gravityAcceleration: number[];
  dragAcceleration: number[];
  forceAcceleration: number[];
  /** r = v_{i-1} - w, the velocity relative to the wind, and |r|. */
  relativeVelocity: number[];
  relativeSpeed: number;
  /** dx_i/dx_{i-1} = dS/dx at x_{i-1}, row-major 4 x 4. */
  stateJacobian: number[];
  /** dS/da, row-major 4 x 2, when the forces are controls; else null. */
  inputJacobian: number[] | null;
  /** The controls the matrices show (two of u), their indices and names (v0x, v0y, a12x, ...). */
  columns: number[];
  columnNames: string[];
  /** u at those controls, and the length of u. */
  controls: number[];
  controlCount: number;
  /** dx_0/du, dx_{i-1}/du, dx_i/du and the explicit part ∂x_i/∂u = (dS/da)(da_{i-1}/du), each 4 x ncols row-major. */
  initialSensitivity: number[];
  previousSensitivity: number[];
  sensitivity: number[];
  explicitSensitivity: number[];
  keyframes: LessonKeyframe[];
  /** Effort weight lambda, sum_i |a_i|², and its term lambda sum |a_i|² (0 without free forces). */
  effortWeight: number;
  effortSum: number;
  effortTerm: number;
  /** The effort term's share of dphi/du_j for the shown controls: 2 lambda u_j for a force, else 0. */
  effortGradient: number[];
  objective: number;
  /** dphi/du at the shown controls (the optimizer's gradient). */
  gradient: number[];
  /** The optimizer, its step size, and the next u at the shown controls for fixed-step GD (u - alpha g), else null. */
  method: string;
  stepSize: number;
  nextControls: number[] | null;
  /** u at the shown controls before the last update (null at iteration 0). */
  previousControls: number[] | null;
  /** The fixed-step stability limit 2 / lambda_max, lambda_max, and the error factor 1 - alpha lambda_max (null when unknown). */
  stabilityLimit: number | null;
  lambdaMax: number | null;
  stabilityFactor: number | null;
}

export interface LessonInput {
  iteration: number;
  /** The timestep to show (clamped to 1..N), or null for the first keyframe's step. */
  focusStep: number | null;
  /** dphi/du at u (length nu). */
  gradient: Float64Array;
  method: string;
  stepSize: number;
  /** u before the last update, or null at iteration 0. */
  previousControls: Float64Array | null;
  /** 2 / lambda_max at u, or null when not estimated. */
  stabilityLimit: number | null;
}

/** The timestep the lesson shows: the requested one, else the first keyframe's, clamped to 1..N. */
export function lessonStep(p: Problem, focusStep: number | null): number {
  const wanted = focusStep ?? p.scenario.keyframes[0]?.step ?? p.steps;
  return Math.max(1, Math.min(p.steps, Math.round(wanted)));
}

/**
 * The lesson panel's numbers at controls u. Costs one simulation and one tangent sweep per shown
 * control (two) up to the last step needed. Leaves the trajectory of u in p.x. Allocates its result
 * (called once per frame, not per iteration).
 */
export function lessonNumbers(p: Problem, u: Float64Array, input: LessonInput): LessonNumbers {
  const { layout, objective, steps } = p;
  const model = p.model;
  const lesson = p.system.lesson;
  if (lesson === undefined)
    throw new TypeError(
      `the lesson numbers need a system with a lesson; this problem's system is ${p.system.id}`,
    );
  // The lecture's sizes: the state [x, y, ẋ, ẏ] and a 2-D input (the point mass's).
  const NX = model.nx;
  const NA = model.na;
  const i = lessonStep(p, input.focusStep);
  const x = simulate(p, u);
  const inputs = p.inputs; // (after simulate: the inputs of u)
  const f0 = layout.forceOffset;
  // The controls shown: the initial velocity when it is free, else the force a_{i-1} that acts on x_i.
  const col0 = layout.velocityOffset >= 0 ? layout.velocityOffset : f0 + NA * (i - 1);
  const ncols = Math.min(2, p.nu - col0);
  const columns = Array.from({ length: ncols }, (_, jj) => col0 + jj);

  // Sensitivity blocks at the steps shown: 0, i-1, i and every keyframe step, ascending. Each column is
  // swept from one shown step to the next (tangentSweep keeps it in registers); a force column switches
  // on at its own step m with (dS/da) e_c.
  const need = new Set<number>([0, i - 1, i]);
  for (let k = 0; k < objective.count; k++) need.add(objective.stepOf[k]!);
  const shownSteps = Array.from(need).sort((a, b) => a - b);
  const blocks = new Map<number, number[]>();
  for (const s of shownSteps) blocks.set(s, new Array<number>(NX * ncols).fill(0));
  const col = new Float64Array(NX);
  for (let jj = 0; jj < ncols; jj++) {
    const j = col0 + jj;
    layout.initialStateColumn(col, 0, j);
    const m = layout.forceStepOf(j);
    const component = m >= 0 ? (j - f0) % NA : 0;
    let at = 0;
    for (const s of shownSteps) {
      if (m >= at && m < s) {
        model.tangentSweep(col, 0, x, inputs, p.inputOffset, p.inputStride, at, m, null, 0);
        model.stepTangent(
          col,
          0,
          x,
          NX * m,
          inputs,
          p.inputOffset + p.inputStride * m,
          col,
          0,
          UNIT,
          component,
        );
        model.tangentSweep(col, 0, x, inputs, p.inputOffset, p.inputStride, m + 1, s, null, 0);
      } else model.tangentSweep(col, 0, x, inputs, p.inputOffset, p.inputStride, at, s, null, 0);
      at = s;
      const b = blocks.get(s)!;
      for (let r = 0; r < NX; r++) b[r * ncols + jj] = col[r]!;
    }
  }

  // The explicit part of dx_i/du: (dS/da) e_c for the force a_{i-1}'s own columns.
  const explicit = new Array<number>(NX * ncols).fill(0);
  for (let jj = 0; jj < ncols; jj++) {
    const j = col0 + jj;
    if (layout.forceStepOf(j) === i - 1) explicit[(2 + ((j - f0) % NA)) * ncols + jj] = model.dt;
  }

  const jac = new Float64Array(NX * NX);
  lesson.stepJacobianX(model, jac, x, NX * (i - 1));
  const inputJacobian = layout.hasForces
    ? Array.from(lesson.stepJacobianU(model, new Float64Array(NX * NA)))
    : null;

  // The accelerations of the step x_{i-1} -> x_i.
  const o = NX * (i - 1);
  const physics = lesson.physics(model, x, o);
  const forceAcc = layout.hasForces ? [u[f0 + NA * (i - 1)]!, u[f0 + NA * (i - 1) + 1]!] : [0, 0];

  const keyframes: LessonKeyframe[] = [];
  for (let k = 0; k < objective.count; k++) {
    const s = objective.stepOf[k]!;
    const hasVelocity = objective.hasVelocity[k] === 1;
    const w = objective.weight[k]!;
    const sens = blocks.get(s)!;
    const gradient = new Array<number>(ncols).fill(0);
    const comps = hasVelocity ? NX : 2;
    for (let jj = 0; jj < ncols; jj++)
      for (let r = 0; r < comps; r++)
        gradient[jj]! += 2 * w * (x[NX * s + r]! - objective.target[NX * k + r]!) * sens[r * ncols + jj]!;
    keyframes.push({
      step: s,
      weight: w,
      state: Array.from(x.subarray(NX * s, NX * s + NX)),
      target: Array.from(objective.target.subarray(NX * k, NX * k + NX)),
      hasVelocity,
      term: objective.keyframeTerm(k, x),
      sensitivity: sens,
      gradient,
    });
  }

  let effortSum = 0;
  if (objective.effort > 0) for (let j = 0; j < NA * steps; j++) effortSum += u[f0 + j]! * u[f0 + j]!;
  const effortGradient = columns.map((j) =>
    objective.effort > 0 && layout.forceStepOf(j) >= 0 ? 2 * objective.effort * u[j]! : 0,
  );

  const pick = (v: Float64Array): number[] => columns.map((j) => v[j]!);
  const limit = input.stabilityLimit;
  const lambdaMax = limit !== null && limit > 0 && Number.isFinite(limit) ? 2 / limit : null;
  return {
    iteration: input.iteration,
    step: i,
    steps,
    dt: model.dt,
    gravity: physics.gravity,
    drag: physics.drag,
    wind: physics.wind,
    initialState: Array.from(x.subarray(0, NX)),
    previousState: Array.from(x.subarray(o, o + NX)),
    state: Array.from(x.subarray(NX * i, NX * i + NX)),
    gravityAcceleration: physics.gravityAcceleration,
    dragAcceleration: physics.dragAcceleration,
    forceAcceleration: forceAcc,
    relativeVelocity: physics.relativeVelocity,
    relativeSpeed: physics.relativeSpeed,
    stateJacobian: Array.from(jac),
    inputJacobian,
    columns,
    columnNames: columns.map((j) => layout.shortName(j)),
    controls: pick(u),
    controlCount: p.nu,
    initialSensitivity: blocks.get(0)!,
    previousSensitivity: blocks.get(i - 1)!,
    sensitivity: blocks.get(i)!,
    explicitSensitivity: explicit,
    keyframes,
    effortWeight: objective.effort,
    effortSum,
    effortTerm: objective.effort * effortSum,
    effortGradient,
    objective: objective.value(x, u, layout),
    gradient: pick(input.gradient),
    method: input.method,
    stepSize: input.stepSize,
    nextControls:
      optimizerById(input.method)?.fixedStep === true
        ? columns.map((j) => u[j]! - input.stepSize * input.gradient[j]!)
        : null,
    previousControls: input.previousControls ? pick(input.previousControls) : null,
    stabilityLimit: lambdaMax !== null ? limit : null,
    lambdaMax,
    stabilityFactor: lambdaMax !== null ? 1 - input.stepSize * lambdaMax : null,
  };
}
