/**
 * The adjoint (reverse) gradient: one backward sweep after the simulation, whatever the number of
 * controls. With l_i = dphi/dx_i (total derivative through the later states):
 *
 *   l_N     = dphi/dx_N (explicit)
 *   l_i     = dphi/dx_i (explicit) + (dS/dx_i)^T l_{i+1}          i = N-1 .. 0
 *   dphi/da_i = (dS/da_i)^T l_{i+1}
 *   dphi/du = (dX0/du)^T l_0 + sum_i (da_i/du)^T dphi/da_i + (explicit, the effort 2 lambda a)
 *
 * Cost O(N) for any number of controls, memory: the stored trajectory plus one nx-vector. This is the
 * forward recursion transposed (the lecture's chain rule summed from the other end).
 *
 * `backwardSweep` is that sweep with the seed left open, shared by the gradient (seeded with
 * dphi/dx_i = 2 w (x_i - x̂)) and by J^T w for Gauss-Newton (seeded with (dr/dx_i)^T w, leastSquares.ts):
 * grad phi = 2 J^T r, so the two are one computation.
 */
import type { Problem } from './problem.ts';
import { checkLength, simulate } from './simulate.ts';

/**
 * The backward sweep at the trajectory in p.x, from x_N down to x_0: seeds the adjoint l with the
 * keyframe terms of each keyframe step (dphi/dx_i when `residualWeights` is null, else
 * (dr/dx_i)^T residualWeights), carries it through the model between them, and writes
 * (dS/da_i)^T l_{i+1} into forceOut[forceOffset + na i ..] when forceOut is given. Returns the adjoint
 * state p.adjointState holding l_0. Allocation-free.
 */
export function backwardSweep(
  p: Problem,
  residualWeights: Float64Array | null,
  forceOut: Float64Array | null,
): Float64Array {
  const { model, layout, objective, x, steps } = p;
  const l = p.adjointState;
  // A native fill, not a loop: a long loop here was compiled on the fly (OSR) before the code after it
  // had run, and that compiled code gave up at the loop's end on every call.
  l.fill(0);
  seed(p, residualWeights, steps);
  const f0 = layout.forceOffset;
  const { inputs, inputOffset, inputStride } = p;
  // Sweep backwards from keyframe step to keyframe step; between them l only goes through the model.
  let to = steps;
  for (let q = objective.keyframeSteps.length - 1; q >= 0; q--) {
    const s = objective.keyframeSteps[q]!;
    if (s >= to) continue;
    model.adjointSweep(l, 0, forceOut, f0, x, inputs, inputOffset, inputStride, s, to);
    seed(p, residualWeights, s);
    to = s;
  }
  if (to > 0) model.adjointSweep(l, 0, forceOut, f0, x, inputs, inputOffset, inputStride, 0, to);
  p.onSweep?.();
  return l;
}

/** l += the keyframe terms of step i: dphi/dx_i, or (dr/dx_i)^T w (a function, not a closure: no allocation). */
function seed(p: Problem, residualWeights: Float64Array | null, i: number): void {
  if (residualWeights === null) p.objective.addStateGradient(p.adjointState, 0, p.x, i);
  else p.objective.addResidualAdjoint(p.adjointState, 0, residualWeights, i);
}

/** Writes dphi/du into grad and returns phi(u). Allocation-free. */
export function adjointGradient(p: Problem, u: Float64Array, grad: Float64Array): number {
  const { layout, objective, x, nu } = p;
  simulate(p, u);
  // A native fill: a loop of stores is slower (bench/bounce.bench.ts).
  grad.fill(0, 0, nu);
  const l = backwardSweep(p, null, layout.hasForces ? grad : null);
  layout.addInitialStateAdjoint(grad, l, 0);
  return objective.valueAddingEffortGradient(x, u, layout, grad);
}

/**
 * adjointGradient for controls that are only freed x_0 components (Problem.initialStateOnly, as
 * forwardGradientInitialState in sensitivity.ts): the same arithmetic in the same order, bit for bit
 * (tests/unit/coreperfPaths.test.ts), with x_0 written here, the seeds added here and no force
 * output, so a short run (the lecture's 9 steps) does not pay the generic glue of the layout. Allocation-free.
 */
export function adjointGradientInitialState(p: Problem, u: Float64Array, grad: Float64Array): number {
  checkLength('the control vector u', u, p.nu);
  const { model, objective, x, steps, nu, startState } = p;
  const nx = model.nx;
  const vi = model.velocityIndices;
  p.trajectoryHeld = false; // x is written here, not by simulate
  for (let r = 0; r < nx; r++) x[r] = startState[r]!;
  for (let j = 0; j < nu; j++) x[vi[j]!] = u[j]!;
  const zero = p.zeroInput;
  p.inputs = zero;
  model.simulateSweep(x, 0, steps, zero, 0, 0);
  // backwardSweep(p, null, null): l_N = dphi/dx_N, then model sweeps between the keyframe steps.
  const l = p.adjointState;
  for (let r = 0; r < nx; r++) l[r] = 0;
  objective.addStateGradient(l, 0, x, steps);
  const f0 = p.layout.forceOffset;
  const kSteps = objective.keyframeSteps;
  let to = steps;
  for (let q = kSteps.length - 1; q >= 0; q--) {
    const s = kSteps[q]!;
    if (s >= to) continue;
    model.adjointSweep(l, 0, null, f0, x, zero, 0, 0, s, to);
    objective.addStateGradient(l, 0, x, s);
    to = s;
  }
  if (to > 0) model.adjointSweep(l, 0, null, f0, x, zero, 0, 0, 0, to);
  // dphi/du_j = (dx_0/du)^T l_0: the adjoint of x_0's freed component j (added to a zeroed gradient).
  for (let j = 0; j < nu; j++) {
    grad[j] = 0;
    grad[j]! += l[vi[j]!]!;
  }
  let phi = 0;
  for (let k = 0; k < objective.count; k++) phi += objective.keyframeTerm(k, x);
  return phi;
}
