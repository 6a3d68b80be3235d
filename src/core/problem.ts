/**
 * A Problem is a validated scenario compiled for the solvers: its system and compiled model
 * (src/core/system.ts), the control layout, the objective, and every buffer the hot loops need,
 * allocated once here with the model's stride nx (planck.js style scratch memory, reused by every
 * call). Solver functions (simulate, forwardGradient, adjointGradient,
 * finiteDifferenceGradient, residualJvp/Vjp) take the Problem and write into its buffers or into an
 * `out` argument; none allocates.
 *
 * A Problem is not safe to use from two callers at once (it owns one trajectory buffer).
 *
 * The scenario must be valid (validateProblem): it is checked once, where it enters (the worker's
 * `configure`, the CLI's scenario reader, the UI's form), not again here, so a Problem never holds
 * a second, possibly different verdict on the same scenario.
 */
import { adjointGradient, adjointGradientInitialState } from './adjoint.ts';
import { ControlLayout } from './controls.ts';
import { finiteDifferenceGradient } from './finiteDifference.ts';
import { residualJvp, residualVjp } from './leastSquares.ts';
import { Objective } from './objective.ts';
import type { Scenario } from './scenario.ts';
import { scenarioControlMode, scenarioParams, scenarioSystem } from './scenario.ts';
import { forwardGradient, forwardGradientInitialState } from './sensitivity.ts';
import { checkLength, simulate } from './simulate.ts';
import type { Model, System } from './system.ts';

// The scenario-level helpers (controlCount, validateProblem, …) live in problemShape.ts, which has no
// solver code: the UI imports them without pulling the Problem into the page's own script.
export type { ConcreteGradientMethod } from './problemShape.ts';
import { resolveGradientMethod, withoutTargets } from './problemShape.ts';
import type { ConcreteGradientMethod } from './problemShape.ts';
import { compileSystem } from './systems/physics.ts';

export class Problem {
  /** The scenario compiled here (replaced by `retarget`, which moves only targets). */
  scenario: Scenario;
  /** The scenario's system (the registry's entry). */
  readonly system: System;
  /** Its compiled model: sizes, body layout, kernels. */
  readonly model: Model;
  readonly layout: ControlLayout;
  readonly objective: Objective;
  /** N, the number of timesteps. */
  readonly steps: number;
  /** Length of the control vector u. */
  readonly nu: number;
  /** Length of the residual vector r (phi = |r|^2). */
  readonly residualCount: number;
  /** The gradient method used by `valueAndGradient`. */
  readonly gradientMethod: ConcreteGradientMethod;
  /** The start state x_0 before controls (the model's initialState of the scenario's start). */
  readonly startState: Float64Array;

  /** Trajectory of the last simulation: x_i = x[nx i .. nx i + nx - 1], i = 0..N. */
  readonly x: Float64Array;
  /**
   * The controls whose trajectory `x` holds, valid while trajectoryHeld: simulate skips a sweep that
   * would rewrite the same trajectory. Whatever writes `x` other than simulate clears trajectoryHeld.
   */
  readonly simulatedControls: Float64Array;
  trajectoryHeld = false;
  /**
   * Called after every sweep over the trajectory (a simulation, a backward sweep, a tangent pass), or
   * null: a caller whose work between two answers can be long (the worker, during one optimizer step
   * of many evaluations) learns there that it is still busy and can say so. It must not touch the
   * problem; one null check per sweep when unset.
   */
  onSweep: (() => void) | null = null;
  /**
   * The per-step inputs of the last simulation, as the kernels read them: a_i = inputs[inputOffset +
   * inputStride i ..]. With inputs these are the simulated controls u themselves (a reference, not a
   * copy: products at the stored trajectory must not be asked after u was changed); without, a zero
   * input with stride 0.
   */
  inputs: Float64Array;
  readonly inputOffset: number;
  readonly inputStride: number;
  // Scratch memory, owned here and reused by the solver functions (never read between calls).
  /** Zero per-step input, used when there are no god forces. */
  readonly zeroInput: Float64Array;
  /** e_c for input component c is unitInput[na - 1 - c .. 2 na - 2 - c] (one array for every c). */
  readonly unitInput: Float64Array;
  /** Adjoint state l (nx). */
  readonly adjointState: Float64Array;
  /** One layer of forward sensitivities (nu columns of nx), allocated on first forward use. */
  private forwardColumns: Float64Array = new Float64Array(0);
  /** The tangent state of J v (nx). */
  readonly tangentState: Float64Array;
  /** Copy of u for finite differences. */
  readonly fdControls: Float64Array;
  /**
   * True when u holds only freed x_0 components (no per-step inputs): forward sensitivities and the
   * adjoint then take forwardGradientInitialState and adjointGradientInitialState, paths of their own
   * for this common case (the lecture's), decided here once.
   */
  readonly initialStateOnly: boolean;
  /** Each keyframe's term of phi, scratch of forwardGradientInitialState (summed in keyframe order). */
  readonly keyframeTerms: Float64Array;

  /** `scenario` must be valid (validateProblem); `gradientMethod` overrides its gradient choice. */
  constructor(scenario: Scenario, gradientMethod?: ConcreteGradientMethod) {
    this.scenario = scenario;
    this.system = scenarioSystem(scenario);
    const model = compileSystem(this.system, {
      dt: scenario.dt,
      params: scenarioParams(scenario),
      controls: scenario.controls,
    });
    this.model = model;
    const nx = model.nx;
    this.layout = new ControlLayout(scenarioControlMode(scenario), scenario.steps, model);
    this.objective = new Objective(scenario.keyframes, scenario.effort, this.layout, model);
    this.steps = scenario.steps;
    this.nu = this.layout.nu;
    this.residualCount = this.objective.residualCount;
    this.gradientMethod = gradientMethod ?? resolveGradientMethod(scenario);
    this.startState = model.initialState(
      new Float64Array(nx),
      0,
      scenario.start.position,
      scenario.start.velocity,
    );
    this.x = new Float64Array(nx * (this.steps + 1));
    this.simulatedControls = new Float64Array(this.nu);
    this.zeroInput = new Float64Array(Math.max(1, model.na));
    this.unitInput = new Float64Array(Math.max(1, 2 * model.na - 1));
    if (model.na > 0) this.unitInput[model.na - 1] = 1;
    this.inputs = this.zeroInput;
    this.inputOffset = this.layout.hasForces ? this.layout.forceOffset : 0;
    this.inputStride = this.layout.hasForces ? model.na : 0;
    this.adjointState = new Float64Array(nx);
    this.tangentState = new Float64Array(nx);
    this.fdControls = new Float64Array(this.nu);
    this.initialStateOnly = !this.layout.hasForces;
    this.keyframeTerms = new Float64Array(this.objective.count);
  }

  /**
   * Takes `next` in place when it differs from the current scenario only in its keyframes' target
   * positions and velocities (and name or pins, which the maths does not see): the objective's targets
   * move, every buffer stays, and true is returned. Otherwise nothing changes and false is returned
   * (build a new Problem). A drag moves one target per display frame; at N = 100,000 a new Problem
   * would allocate a few MB each time. `next` must be valid (validateProblem).
   */
  retarget(next: Scenario): boolean {
    if (!this.objective.sameShapeAs(next.keyframes)) return false;
    if (withoutTargets(next) !== withoutTargets(this.scenario)) return false;
    this.objective.retarget(next.keyframes);
    this.scenario = next;
    return true;
  }

  /** The forward-mode layer of nu sensitivity columns, allocated once on first use. */
  forwardLayer(): Float64Array {
    const size = this.nu * this.model.nx;
    if (this.forwardColumns.length !== size) this.forwardColumns = new Float64Array(size);
    return this.forwardColumns;
  }

  /** The initial guess u_0: the scenario's start velocity (when free), zero forces. */
  initialControls(): Float64Array {
    return this.layout.initialControls(this.startState);
  }

  /**
   * What this problem was asked to compute so far, for comparing optimizers by their work (the CLI's
   * solve JSON reports them per iteration): objectiveEvaluations counts every phi(u) (value,
   * residuals, and valueAndGradient, whose phi comes with its gradient), gradientEvaluations the
   * valueAndGradient calls (one gradient each, whatever the method: 'fd' makes its 2 nu simulations
   * inside one), jacobianProducts the products J v and J^T w (one linear O(N) pass each).
   */
  objectiveEvaluations = 0;
  gradientEvaluations = 0;
  jacobianProducts = 0;

  /** phi(u); leaves the trajectory of u in `x`. */
  value(u: Float64Array): number {
    this.objectiveEvaluations++;
    simulate(this, u);
    return this.objective.value(this.x, u, this.layout);
  }

  /** Writes dphi/du into grad by this problem's gradient method (or `method`) and returns phi(u). */
  valueAndGradient(
    u: Float64Array,
    grad: Float64Array,
    method: ConcreteGradientMethod = this.gradientMethod,
  ): number {
    checkLength('the gradient buffer', grad, this.nu);
    this.objectiveEvaluations++;
    this.gradientEvaluations++;
    switch (method) {
      case 'forward':
        return this.initialStateOnly
          ? forwardGradientInitialState(this, u, grad)
          : forwardGradient(this, u, grad);
      case 'adjoint':
        return this.initialStateOnly
          ? adjointGradientInitialState(this, u, grad)
          : adjointGradient(this, u, grad);
      case 'fd':
        return finiteDifferenceGradient(this, u, grad);
    }
  }

  /** r(u) into out (length residualCount); leaves the trajectory of u in `x`. */
  residuals(u: Float64Array, out: Float64Array): Float64Array {
    this.objectiveEvaluations++;
    simulate(this, u);
    return this.objective.residuals(out, this.x, u, this.layout);
  }

  /** out = J v at the trajectory in `x` (simulate u first). */
  residualJvp(v: Float64Array, out: Float64Array): Float64Array {
    this.jacobianProducts++;
    return residualJvp(this, v, out);
  }

  /** out = J^T w at the trajectory in `x` (simulate u first). */
  residualVjp(w: Float64Array, out: Float64Array): Float64Array {
    this.jacobianProducts++;
    return residualVjp(this, w, out);
  }

  /** The stability number of the trajectory in `x` (Model.stabilityNumber), 0 for a model without one. */
  stabilityNumber(): number {
    return this.model.stabilityNumber?.(this.x, this.steps) ?? 0;
  }

  /** Each keyframe's position error |p - p̂| in m at the trajectory in `x`. */
  keyframeErrors(out: Float64Array = new Float64Array(this.objective.count)): Float64Array {
    for (let k = 0; k < this.objective.count; k++) out[k] = this.objective.positionError(k, this.x);
    return out;
  }
}
