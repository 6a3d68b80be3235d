/**
 * The optimizer contract shared by every method. An optimizer owns the current iterate u, its
 * objective and gradient, and advances one update per `step()` so the worker can stream each
 * iteration; `minimize` (minimize.ts) is the script-like loop for the CLI and tests.
 *
 * Iteration 0 is the initial guess, evaluated in the constructor. Each step computes u_{k+1} from
 * u_k, evaluates phi and dphi/du there, then checks, in this order:
 *   diverged   phi, the gradient or u is not finite, or phi > divergenceFactor * max(phi_0, 1) (the
 *              floor of 1, i.e. 1 m^2 for positions, keeps a start near the optimum from reading a
 *              harmless first step, such as Adam's, as an explosion) -> stop, restoring the best
 *              iterate seen (lowest phi), not the blown-up one: a diverging run oscillates with
 *              growing amplitude, so the last finite iterate is usually the worst finite one;
 *   converged  phi <= objectiveTolerance (the goal is met), or
 *              |grad| <= gradientTolerance * max(1, |grad_0|) (a stationary point: the goal, or the best
 *              compromise when it cannot be met);
 *   iteration-limit  k+1 >= maxIterations.
 * A method that searches before it moves (prepareStep) may find no step that lowers phi. That stop is
 * 'converged' when phi is already at round-off level or when the point is shown to be stationary with
 * a nonzero residual (stallEvidence.ts: the Gauss-Newton model cannot lower phi either, a compromise);
 * otherwise it is 'stalled': the search failed where the linearized residuals still reach far lower,
 * so nothing says the keyframes cannot be met (a kink, or a well narrower than the smallest step).
 * All buffers are allocated in the constructor; `step()` allocates nothing.
 */
import type { Problem } from '../problem.ts';
import type { StallEvidence } from './stallEvidence.ts';
import { StallTest } from './stallEvidence.ts';

export type StopReason = 'converged' | 'stalled' | 'iteration-limit' | 'diverged';

/**
 * Why a converged run stays above zero, as data (the UI explains each in its own words):
 * 'keyframes' they pull against each other; 'effort' the effort term outweighs the misses; 'start' a
 * keyframe at step 0 asks to move the fixed start; 'unmoved' a keyframe is on a body no control
 * moves (a pinned particle); 'flat' no control moves a keyframe's body at these controls (its rows of
 * the Jacobian are zero here, e.g. a ball resting against a surface with restitution 0); 'reach' the
 * one keyframe is out of reach from here (its body moves, but no small change brings it nearer); null
 * when the run is no compromise.
 */
export type Compromise = 'keyframes' | 'effort' | 'start' | 'unmoved' | 'flat' | 'reach' | null;

export interface StopCriteria {
  /** Most updates in one run. */
  maxIterations: number;
  /** phi at or below this (in the objective's units, m^2 for positions) counts as the goal reached. */
  objectiveTolerance: number;
  /** Relative gradient-norm tolerance (relative to max(1, |grad_0|)). */
  gradientTolerance: number;
  /** phi growing past this factor times its start value counts as divergence. */
  divergenceFactor: number;
}

export const DEFAULT_STOP: StopCriteria = {
  maxIterations: 1000,
  objectiveTolerance: 1e-18,
  gradientTolerance: 1e-10,
  divergenceFactor: 1e6,
};

/** Euclidean norm of v[0..n-1]. */
export function norm2(v: Float64Array, n: number = v.length): number {
  let s = 0;
  for (let i = 0; i < n; i++) s += v[i]! * v[i]!;
  return Math.sqrt(s);
}

/** Whether every entry is finite (no NaN, no ±Infinity). */
export function allFinite(v: ArrayLike<number>): boolean {
  for (let i = 0; i < v.length; i++) if (!Number.isFinite(v[i]!)) return false;
  return true;
}

export abstract class Optimizer {
  /** Short id, as in the scenario's optimizer.method. */
  abstract readonly method: string;
  readonly problem: Problem;
  readonly criteria: StopCriteria;
  /** Current iterate u_k (after a divergence stop: the best one of the run). */
  readonly u: Float64Array;
  /** dphi/du at u. */
  readonly gradient: Float64Array;
  // Number fields written every iteration start as numbers, not undefined: a class field declared
  // without a value is defined as undefined first (ES2022 semantics), which gives V8 a tagged field,
  // and then every store of a double allocates a heap number (one per iteration, and the
  // lecture's loop then scavenges all the time). Started at 0 the field holds doubles in place.
  objective = 0;
  gradientNorm = 0;
  /** Number of updates made so far (0 = the initial guess). */
  iteration = 0;
  /** Objective and gradient norm of the initial guess. */
  initialObjective = 0;
  initialGradientNorm = 0;
  /** Why the run ended, or null while it can go on. */
  stopReason: StopReason | null = null;
  /** A sentence on why it stopped, for people. */
  stopDetail = '';
  /** What the stop detail's compromise clause names, or null (set with stopDetail). */
  compromise: Compromise = null;
  /**
   * At a stop after a failed search with phi clearly above zero: the compromise test's findings
   * (stallEvidence.ts: the cosine between r and J's range, the lowest objective of the Gauss-Newton
   * model from u), else null. A 'stalled' stop's model objective says how far below phi it goes.
   */
  stallEvidence: StallEvidence | null = null;
  /**
   * Iteration of the iterate in u: the same as `iteration` except after a divergence, where u is the
   * kept best iterate and `iteration` counts the updates made.
   */
  shownIteration = 0;
  /** Gradient evaluations so far (line searches and finite differences make several per iteration). */
  evaluations = 0;
  /** u_{k-1}, the iterate before the last update (meaningful once iteration > 0; equal to u after a
   * non-finite step was undone). The app predicts the arc of the step u_{k-1} -> u_k from it. */
  readonly previousU: Float64Array;
  protected readonly previousGradient: Float64Array;
  /**
   * Whether step() copies u and the gradient into previousU and previousGradient before update().
   * A method whose update reads both once anyway turns it off and copies them in its own loop
   * (gradient descent: one pass over u instead of two, for a handful of controls the loop's own cost).
   */
  protected readonly copiesPrevious: boolean = true;
  /**
   * The best iterate seen before the current one (lowest phi), kept lazily: it is copied only when
   * an update makes phi worse (the previous iterate may then be the best), so a descending run pays
   * nothing. The best of the whole run is then the better of this and the current iterate.
   */
  private readonly bestU: Float64Array;
  private readonly bestGradient: Float64Array;
  private bestObjective = Infinity;
  /** Iteration of bestU (-1 until one is kept). */
  private bestIteration = -1;
  /**
   * The stop thresholds of this run, computed once from the initial guess (start()), so a step
   * compares against numbers instead of recomputing them: phi > divergenceLimit is divergence,
   * |grad| <= gradientLimit a vanished gradient (see the file's comment for their definitions).
   */
  private divergenceLimit = Infinity;
  private gradientLimit = 0;
  /** Scratch of the compromise test, allocated at the first stop that needs it. */
  private stallTest: StallTest | null = null;

  constructor(problem: Problem, u0: Float64Array, criteria: Partial<StopCriteria> = {}) {
    this.problem = problem;
    this.criteria = { ...DEFAULT_STOP, ...criteria };
    const nu = problem.nu;
    if (u0.length !== nu)
      throw new RangeError(`initial controls have length ${u0.length}, the problem has ${nu} controls`);
    this.u = Float64Array.from(u0);
    this.gradient = new Float64Array(nu);
    this.previousU = new Float64Array(nu);
    this.previousGradient = new Float64Array(nu);
    this.bestU = new Float64Array(nu);
    this.bestGradient = new Float64Array(nu);
    this.objective = this.initialObjective = this.initialGradientNorm = this.gradientNorm = 0;
    this.start();
  }

  /** Iteration 0: evaluates the initial guess in u and checks it. */
  private start(): void {
    this.shownIteration = this.iteration;
    this.objective = this.evaluate();
    this.gradientNorm = norm2(this.gradient);
    this.initialObjective = this.objective;
    this.initialGradientNorm = this.gradientNorm;
    this.divergenceLimit = this.criteria.divergenceFactor * Math.max(this.initialObjective, 1);
    this.gradientLimit = this.criteria.gradientTolerance * Math.max(1, this.initialGradientNorm);
    if (!Number.isFinite(this.objective) || !allFinite(this.gradient)) {
      this.stopReason = 'diverged';
      this.stopDetail =
        'diverged at iteration 0: the initial guess gives a non-finite objective or gradient (the simulation itself overflows)';
    } else this.checkConverged();
  }

  /**
   * Starts a new run from u0 (or from the current iterate when u0 is null) on the same problem, whose
   * objective may have changed in place (Problem.retarget): the same as a new optimizer of the same
   * settings, without allocating (a drag restarts the run every display frame). `evaluations` goes on
   * counting.
   *
   * `keep` = 'curvature' is for a problem retargeted in place (Problem.retarget: only targets moved):
   * what the method has learned about phi's curvature still holds, because the targets enter phi only
   * through the residuals x_k - x̂_k, so its Hessian 2 Σ w J_kᵀJ_k + (second-order terms in the
   * residuals) does not depend on x̂ for a model linear in u and changes only through the residuals
   * otherwise. L-BFGS then keeps its curvature pairs (its first step after a drag move is the
   * quasi-Newton step, usually accepted at once, instead of a line search from the scenario's step
   * size: 2 evaluations instead of 5-6 on the rope at M = 32, N = 1,000), Gauss-Newton its damping,
   * the line search its last step. Momentum and Adam forget their velocity and moments either way:
   * those point towards the old target.
   */
  restart(u0: Float64Array | null, keep: 'nothing' | 'curvature' = 'nothing'): void {
    if (u0 !== null) {
      if (u0.length !== this.u.length)
        throw new RangeError(
          `initial controls have length ${u0.length}, the problem has ${this.u.length} controls`,
        );
      this.u.set(u0);
    }
    this.iteration = 0;
    this.stopReason = null;
    this.stopDetail = '';
    this.compromise = null;
    this.stallEvidence = null;
    this.bestObjective = Infinity;
    this.bestIteration = -1;
    if (keep === 'curvature') this.retargetMethodState();
    else this.resetMethodState();
    this.start();
  }

  /** Forgets what the method carries from one iteration to the next (momentum, moments, step sizes). */
  protected resetMethodState(): void {}

  /**
   * What a restart after Problem.retarget keeps (see restart): by default nothing; methods whose state
   * is a model of phi's curvature override it to keep that model.
   */
  protected retargetMethodState(): void {
    this.resetMethodState();
  }

  /** phi and its gradient at this.u, into this.objective's return and this.gradient. */
  protected evaluate(): number {
    this.evaluations++;
    return this.problem.valueAndGradient(this.u, this.gradient);
  }

  /** Moves this.u to the next iterate and sets this.gradient to the gradient there; returns phi there. */
  protected abstract update(): number;

  /**
   * Hook for methods that search before they move (line search, Gauss-Newton): find the next step
   * from the current iterate and return null, or return why none lowers the objective. A stall ends
   * the run, keeping the current iterate: converged (a stationary point up to round-off, or a
   * compromise shown by stallEvidence.ts) or stalled (stopAfterStall).
   */
  protected prepareStep(): string | null {
    return null;
  }

  /** One iteration. Returns the stop reason when this run has ended (now or before), else null. */
  step(): StopReason | null {
    if (this.stopReason !== null) return this.stopReason;
    const stall = this.prepareStep();
    if (stall !== null) {
      this.problem.value(this.u); // leave the current iterate's trajectory in the problem
      this.stopAfterStall(stall);
      return this.stopReason;
    }
    // Index loops: TypedArray.set costs more than the copy itself for a handful of controls.
    const { u, gradient, previousU, previousGradient } = this;
    if (this.copiesPrevious) {
      for (let j = 0; j < u.length; j++) {
        previousU[j] = u[j]!;
        previousGradient[j] = gradient[j]!;
      }
    }
    const previousObjective = this.objective;
    const phi = this.update();
    this.iteration++;
    this.shownIteration = this.iteration;
    // One pass for the gradient norm and the finiteness of u. The norm is finite exactly when every
    // gradient entry is (a sum of squares overflowing to Infinity also counts as non-finite, which it
    // is for any practical purpose); u_j - u_j is +0 for a finite u_j and NaN otherwise, so their sum
    // is 0 exactly when all of u is finite (allFinite without a branch per entry).
    let squares = 0;
    let uCheck = 0;
    for (let j = 0; j < u.length; j++) {
      const g = gradient[j]!;
      squares += g * g;
      uCheck += u[j]! - u[j]!;
    }
    const gradientNorm = Math.sqrt(squares);
    const finite = Number.isFinite(phi) && Number.isFinite(gradientNorm) && uCheck === 0;
    // Worse than before (or not finite): the previous iterate may be the best so far; keep it.
    if (!(finite && phi < previousObjective) && previousObjective < this.bestObjective) {
      for (let j = 0; j < u.length; j++) {
        this.bestU[j] = previousU[j]!;
        this.bestGradient[j] = previousGradient[j]!;
      }
      this.bestObjective = previousObjective;
      this.bestIteration = this.iteration - 1;
    }
    if (!finite) {
      this.iteration--; // the non-finite update does not count
      this.objective = Infinity; // u is the non-finite update: the kept iterate always wins
      this.restoreBest();
      this.stopReason = 'diverged';
      this.stopDetail = `diverged at iteration ${this.iteration + 1}: the objective became non-finite; kept the best iterate, iteration ${this.bestIteration} (objective ${fmt(this.objective)})`;
      return this.stopReason;
    }
    this.objective = phi;
    this.gradientNorm = gradientNorm;
    if (phi > this.divergenceLimit) {
      this.restoreBest();
      this.stopReason = 'diverged';
      this.stopDetail = `diverged at iteration ${this.iteration}: the objective grew from ${fmt(this.initialObjective)} to ${fmt(phi)}; kept the best iterate, iteration ${this.bestIteration} (objective ${fmt(this.objective)})`;
      return this.stopReason;
    }
    if (this.checkConverged()) return this.stopReason;
    if (this.iteration >= this.criteria.maxIterations) {
      this.stopReason = 'iteration-limit';
      this.stopDetail = `reached the limit of ${this.criteria.maxIterations} iteration${this.criteria.maxIterations === 1 ? '' : 's'}`;
      return this.stopReason;
    }
    return null;
  }

  /**
   * Restores the kept best iterate (u, gradient, phi) when it beats the current one, and leaves the
   * chosen iterate's trajectory in the problem's buffer.
   */
  private restoreBest(): void {
    if (!(this.bestObjective < this.objective) && Number.isFinite(this.objective)) {
      this.bestIteration = this.iteration;
      this.shownIteration = this.iteration;
      return;
    }
    this.shownIteration = this.bestIteration;
    this.u.set(this.bestU);
    this.gradient.set(this.bestGradient);
    this.objective = this.bestObjective;
    this.gradientNorm = norm2(this.gradient);
    this.problem.value(this.u);
  }

  /**
   * True when the run converged but the objective stays clearly above zero: a stationary point where
   * the keyframes (and the effort term) pull against each other, so no control meets every goal.
   * "Clearly" is 1e-9 of the starting objective (floored at 1e-12): round-off near an exact hit is far below it.
   */
  isCompromise(): boolean {
    return this.stopReason === 'converged' && this.objective > 1e-9 * Math.max(this.initialObjective, 1e-3);
  }

  /**
   * " to a compromise (...)" naming what keeps phi above zero: the keyframes pulling against each
   * other, or the effort weight lambda against the keyframes; "" when it is no compromise.
   */
  private compromiseClause(): string {
    this.compromise = null;
    if (!this.isCompromise()) return '';
    const p = this.problem;
    let keyframes = 0;
    for (let k = 0; k < p.objective.count; k++) keyframes += p.objective.keyframeTerm(k, p.x);
    const effort = this.objective - keyframes;
    // A keyframe at step 0 asks to move the start position, which no control changes.
    for (let k = 0; k < p.objective.count; k++) {
      if (p.objective.stepOf[k] === 0 && p.objective.positionError(k, p.x) > 1e-9) {
        this.compromise = 'start';
        return ` to a compromise (keyframe ${k + 1} is at step 0 and asks to move the start position, which no control changes: move it to a later step or move the start)`;
      }
    }
    if (effort > keyframes) {
      this.compromise = 'effort';
      return ` to a compromise (the effort term ${fmt(effort)} outweighs the keyframe misses ${fmt(keyframes)}: lower the effort weight to hit them closer)`;
    }
    // A keyframe whose body no control moves (here or anywhere) is no conflict between keyframes.
    const unmoved = this.unmovedKeyframe();
    if (unmoved !== null) {
      const { k, pinned } = unmoved;
      const miss = fmt(p.objective.positionError(k, p.x));
      const body = p.model.bodies[p.objective.bodyOf[k]!];
      this.compromise = pinned ? 'unmoved' : 'flat';
      return pinned
        ? ` to a compromise (no control moves this body: keyframe ${k + 1} is on ${body?.name ?? 'a body'}, which is pinned at the start position, so its miss ${miss} m stays whatever the controls do; key another body)`
        : ` to a compromise (the gradient is zero here: no control moves keyframe ${k + 1}'s body at these controls, e.g. a ball at rest against a surface with restitution 0, so its miss ${miss} m gives the optimizer no direction; start from other controls or change the scene)`;
    }
    if (p.objective.count === 1) {
      this.compromise = 'reach';
      return ` to a compromise (the keyframe is out of reach from here: its body moves with the controls, but no small change brings it nearer than ${fmt(p.objective.positionError(0, p.x))} m to its target)`;
    }
    this.compromise = 'keyframes';
    return ` to a compromise (the keyframes cannot all be met at once; their misses add ${fmt(keyframes)} to the objective)`;
  }

  /**
   * The first keyframe with a miss whose body no control moves at u: its rows of the Jacobian
   * J = dr/du are all zero (each row's J^T e_i by one adjoint pass), with `pinned` when its body is
   * held still by the model (BodyLayout.constraint), else the rows are zero only here. Null when every
   * missed keyframe moves. Run at a compromise stop only; allocates its two buffers then.
   */
  private unmovedKeyframe(): { k: number; pinned: boolean } | null {
    const p = this.problem;
    const o = p.objective;
    if (o.custom !== null) return null; // a system's own keyframe terms address no body
    let w: Float64Array | null = null;
    let out: Float64Array | null = null;
    for (let k = 0; k < o.count; k++) {
      if (!(o.keyframeTerm(k, p.x) > 1e-9 * Math.max(this.objective, 1e-300))) continue;
      if (w === null || out === null) {
        p.value(this.u); // the Jacobian products need u's trajectory in the problem
        w = new Float64Array(p.residualCount);
        out = new Float64Array(p.nu);
      }
      const first = o.residualOffset[k]!;
      const rows = o.hasVelocity[k] ? 4 : 2;
      let moved = false;
      for (let i = first; i < first + rows && !moved; i++) {
        w.fill(0);
        w[i] = 1;
        p.residualVjp(w, out);
        for (let j = 0; j < out.length; j++)
          if (out[j] !== 0) {
            moved = true;
            break;
          }
      }
      if (!moved) return { k, pinned: p.model.bodies[o.bodyOf[k]!]?.constraint === 'pinned' };
    }
    return null;
  }

  /**
   * The stop after a search found no lower phi: converged when phi is at round-off level (no
   * compromise) or the Gauss-Newton model shows a stationary point with a nonzero residual (a
   * compromise, with its clause), else stalled, saying how low the linearized model still reaches.
   */
  private stopAfterStall(stall: string): void {
    this.stallEvidence = null;
    this.stopReason = 'converged';
    if (this.isCompromise()) {
      this.stallTest ??= new StallTest(this.problem);
      const e = this.stallTest.evaluate(this.problem, this.u);
      this.stallEvidence = e;
      if (!e.compromise) {
        this.stopReason = 'stalled';
        this.compromise = null;
        const model = e.solved
          ? `the linearized residuals (the Gauss-Newton model) reach objective ${fmt(e.linearizedObjective)} from here`
          : `the linearized residuals (the Gauss-Newton model) reach objective ${fmt(e.linearizedObjective)} or lower from here`;
        this.stopDetail = `stalled at iteration ${this.iteration}: ${stall}. This is no compromise: ${model}, so the keyframes may still be met`;
        return;
      }
    }
    this.stopDetail = `converged at iteration ${this.iteration}${this.compromiseClause()}: ${stall}`;
  }

  private checkConverged(): boolean {
    const c = this.criteria;
    this.compromise = null; // set again below by compromiseClause when this stop is one
    if (this.objective <= c.objectiveTolerance) {
      this.stopReason = 'converged';
      this.stopDetail = `converged at iteration ${this.iteration}: the goal is met (objective ${fmt(this.objective)})`;
      return true;
    }
    if (this.gradientNorm <= this.gradientLimit) {
      this.stopReason = 'converged';
      this.stopDetail = this.isCompromise()
        ? `converged at iteration ${this.iteration}${this.compromiseClause()}: the gradient vanished with objective ${fmt(this.objective)}`
        : `converged at iteration ${this.iteration}: the gradient vanished (objective ${fmt(this.objective)})`;
      return true;
    }
    return false;
  }
}

function fmt(v: number): string {
  return Number.isFinite(v) ? v.toPrecision(6) : String(v);
}
