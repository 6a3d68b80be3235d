/**
 * What a scenario compiles to, without the buffers of a Problem (problem.ts): its model, its control
 * layout and count, the objective's term count, the method 'auto' resolves to, and the validation of
 * combinations that would be too costly. Apart from problem.ts so that code which only asks these
 * questions (the UI's fields and links) does not carry the solvers (the page's own script).
 */
import { ControlLayout } from './controls.ts';
import type { GradientMethod, OptimizerMethod, Scenario } from './scenario.ts';
import {
  LIMITS,
  formatBytes,
  scenarioControlMode,
  scenarioParams,
  scenarioSystem,
  validateScenario,
} from './scenario.ts';
import type { ModelShape } from './system.ts';
import { systemShape } from './system.ts';

/** A gradient method that computes something (auto resolved). */
export type ConcreteGradientMethod = Exclude<GradientMethod, 'auto'>;

/**
 * Largest N * nu for forward sensitivities and finite differences: both cost one pass per control,
 * so with per-step forces they grow as N^2. 2e7 tangent steps take about a tenth of a second here.
 */
export const MAX_FORWARD_COST = 2e7;

/** The objective terms: keyframes plus the effort term when it is on. */
export function objectiveTermCount(s: Scenario): number {
  return s.keyframes.length + (scenarioControlMode(s).inputs !== 'none' && s.effort > 0 ? 1 : 0);
}

/** The scenario's model shape: sizes and layout, without its kernels (the scenario must be valid). */
export function shapeOf(s: Scenario): ModelShape {
  return systemShape(scenarioSystem(s), { dt: s.dt, params: scenarioParams(s), controls: s.controls });
}

/** The control layout of a (valid) scenario: which controls u holds and where. */
export function controlLayoutOf(s: Scenario, model: ModelShape = shapeOf(s)): ControlLayout {
  return new ControlLayout(scenarioControlMode(s), s.steps, model);
}

/** Number of controls of a scenario. */
export function controlCount(s: Scenario): number {
  return controlLayoutOf(s).nu;
}

/**
 * The method 'auto' picks: the adjoint when the controls outnumber the objective terms (its one
 * backward sweep then beats one forward column per control), otherwise forward sensitivities.
 */
export function resolveGradientMethod(s: Scenario): ConcreteGradientMethod {
  if (s.gradient !== 'auto') return s.gradient;
  return controlCount(s) > objectiveTermCount(s) ? 'adjoint' : 'forward';
}

/**
 * Vectors of nu doubles each optimizer keeps, by method (what runSize counts; a unit test holds each
 * at or above what the optimizer really allocates). The base class keeps 6 (u, the gradient, the
 * previous and the best iterate with their gradients) and its stop test 4 more; gd-line-search and
 * momentum add 1 (a trial point, a velocity), Adam 2 moments, Gauss-Newton 5 (its CG vectors and a
 * trial), L-BFGS 3 (its line search's point and gradient, the direction) and its 8 pairs (s, y).
 */
export const OPTIMIZER_CONTROL_VECTORS: Readonly<Record<OptimizerMethod, number>> = {
  gd: 10,
  'gd-line-search': 11,
  momentum: 11,
  adam: 12,
  'gauss-newton': 15,
  lbfgs: 29,
};

/**
 * Vectors of nu doubles a run keeps besides its optimizer's: the problem's 2 (the simulated controls,
 * a copy for finite differences), and the worker's scratch gradient, directional check (2), stability
 * estimate, landscape slice (3), checkpoint copy and recalled iterate (2): 12.
 */
export const RUN_CONTROL_VECTORS = 12;

/** What one run of a scenario costs: the bounds LIMITS states, measured for this scenario. */
export interface RunSize {
  /** State updates of one evaluation, nx (N + 1) (LIMITS.maxEvaluationStates). */
  evaluationStates: number;
  /** Bytes of the trajectory the adjoint sweeps back over, 8 nx (N + 1) (plus forward mode's layer). */
  tapeBytes: number;
  /** Bytes of the vectors of the controls kept by the optimizer and the run, 8 nu × their count. */
  controlBytes: number;
  /** Controls. */
  nu: number;
}

/** The sizes of a (valid) scenario's run (runSize), without allocating it. */
export function runSize(s: Scenario, model: ModelShape = shapeOf(s)): RunSize {
  const nu = controlLayoutOf(s, model).nu;
  const method = resolveGradientMethod(s);
  const evaluationStates = model.nx * (s.steps + 1);
  const forwardLayer = method === 'forward' ? 8 * nu * model.nx : 0;
  return {
    evaluationStates,
    tapeBytes: 8 * evaluationStates + forwardLayer,
    controlBytes: 8 * nu * (OPTIMIZER_CONTROL_VECTORS[s.optimizer.method] + RUN_CONTROL_VECTORS),
    nu,
  };
}

/** 6,400,000 -> "6.4 million"; small counts in full. */
function count(n: number): string {
  return n >= 1e6 ? `${Number((n / 1e6).toPrecision(3))} million` : n.toLocaleString('en-US');
}

/**
 * Why a run of this size is refused (its evaluation or its memory above LIMITS), or null when it
 * fits. The message names the limit and the size asked for, and what would make it fit.
 */
export function runSizeProblem(
  s: Scenario,
  model: ModelShape = shapeOf(s),
): { field: string; message: string } | null {
  const size = runSize(s, model);
  if (size.evaluationStates > LIMITS.maxEvaluationStates)
    return {
      field: 'steps',
      message: `makes one evaluation update ${count(size.evaluationStates)} state values (${model.nx.toLocaleString('en-US')} per step × ${(s.steps + 1).toLocaleString('en-US')} states), above the limit of ${count(LIMITS.maxEvaluationStates)} that keeps one evaluation short enough for the solver to answer: fewer steps or fewer bodies`,
    };
  const total = size.tapeBytes + size.controlBytes;
  if (total > LIMITS.maxRunBytes) {
    const vectors = OPTIMIZER_CONTROL_VECTORS[s.optimizer.method] + RUN_CONTROL_VECTORS;
    return {
      field: 'steps',
      message: `makes a run of ${formatBytes(total)} (the trajectory ${formatBytes(size.tapeBytes)}, ${vectors} vectors of ${size.nu.toLocaleString('en-US')} controls for ${s.optimizer.method} and the run ${formatBytes(size.controlBytes)}), above the limit of ${formatBytes(LIMITS.maxRunBytes)} a run may take: fewer steps, fewer controls${s.optimizer.method === 'lbfgs' ? ', or an optimizer with fewer vectors (gd keeps ' + (OPTIMIZER_CONTROL_VECTORS.gd + RUN_CONTROL_VECTORS) + ')' : ''}`,
    };
  }
  return null;
}

/** Validation beyond single fields: combinations that make a scenario too costly. */
export function validateProblem(s: Scenario): { field: string; message: string }[] {
  const errors = validateScenario(s);
  if (errors.length > 0) return errors;
  const model = shapeOf(s);
  const sizeProblem = model.sizeProblem?.(s.steps, controlLayoutOf(s, model).nu) ?? null;
  if (sizeProblem !== null) return [{ field: 'steps', message: sizeProblem }];
  const tooLarge = runSizeProblem(s, model);
  if (tooLarge !== null) return [tooLarge];
  const method = resolveGradientMethod(s);
  const cost = s.steps * controlCount(s);
  if ((method === 'forward' || method === 'fd') && cost > MAX_FORWARD_COST) {
    errors.push({
      field: 'gradient',
      message: `is '${method}' (${method === 'fd' ? 'finite differences' : 'forward sensitivities'}), which costs one pass per control: N × controls = ${cost.toExponential(1)} exceeds ${MAX_FORWARD_COST.toExponential(0)}; choose adjoint or auto`,
    });
  }
  return errors;
}

/**
 * Warnings about keyframes that validation lets through but that cannot do what they seem to ask: one
 * on a pinned body (no control moves it: its miss stays whatever the optimizer does) or on a held one
 * (it goes where the hand's control puts it: the keyframe asks the hand itself to be there). Each at
 * the keyframe's `body` field, for the keyframe panel and the CLI. The scenario must be valid.
 */
export function keyframeWarnings(s: Scenario): { field: string; message: string }[] {
  const model = shapeOf(s);
  const out: { field: string; message: string }[] = [];
  s.keyframes.forEach((k, i) => {
    const b = k.body ?? model.defaultBody;
    const body = model.bodies[b];
    if (body?.constraint === undefined) return;
    out.push({
      field: `keyframes[${i}].body`,
      message:
        body.constraint === 'pinned'
          ? `keyframe ${i + 1} is on particle ${b + 1}, which is pinned at the start position: no control moves it, so its target is met only where the particle already is; key another particle`
          : `keyframe ${i + 1} is on particle ${b + 1}, which the hand holds: it goes where the hand's control puts it, so this keyframe asks the hand itself to be there`,
    });
  });
  return out;
}

/**
 * A scenario with its keyframes' targets blanked: equal for two scenarios that differ only there
 * (Problem.retarget, and the UI's chain of retargeted runs).
 */
export function withoutTargets(s: Scenario): string {
  return JSON.stringify({
    ...s,
    name: '',
    // The targets left out (position, velocity's value, pins, brush strokes), whatever their order.
    keyframes: s.keyframes.map(({ position: _p, velocity, pinned: _q, strokes: _s, ...rest }) => ({
      ...rest,
      velocity: velocity == null ? null : 0,
    })),
  });
}
