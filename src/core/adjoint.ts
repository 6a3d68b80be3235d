/**
 * The adjoint (reverse) gradient: one backward sweep after the simulation, whatever the number of
 * controls. With l_i = dphi/dx_i (total derivative through the later states):
 *
 *   l_N     = dphi/dx_N (explicit)
 *   l_i     = dphi/dx_i (explicit) + (dS/dx_i)^T l_{i+1}          i = N-1 .. 0
 *   dphi/da_i = (dS/da_i)^T l_{i+1}
 *   dphi/du = (dX0/du)^T l_0 + sum_i (da_i/du)^T dphi/da_i + (explicit, the effort 2 lambda a)
 *
 * Cost O(N) for any number of controls, memory: the stored trajectory plus one 4-vector. This is the
 * forward recursion transposed (the lecture's chain rule summed from the other end).
 */
import { NA } from './pointMass.ts';
import type { Problem } from './problem.ts';
import { simulate } from './simulate.ts';

/** Writes dphi/du into grad and returns phi(u). Allocation-free. */
export function adjointGradient(p: Problem, u: Float64Array, grad: Float64Array): number {
  const { model, layout, objective, x, steps, nu } = p;
  simulate(p, u);
  const l = p.adjointState;
  for (let r = 0; r < l.length; r++) l[r] = 0;
  for (let j = 0; j < nu; j++) grad[j] = 0;
  objective.addStateGradient(l, 0, x, steps);
  const f0 = layout.forceOffset;
  const forceGrad = layout.hasForces ? grad : null;
  // Sweep backwards from keyframe step to keyframe step; between them l only goes through the model.
  let to = steps;
  for (let q = objective.keyframeSteps.length - 1; q >= 0; q--) {
    const s = objective.keyframeSteps[q]!;
    if (s >= to) continue;
    model.adjointSweep(l, 0, forceGrad, f0, x, s, to);
    objective.addStateGradient(l, 0, x, s);
    to = s;
  }
  if (to > 0) model.adjointSweep(l, 0, forceGrad, f0, x, 0, to);
  if (layout.velocityOffset >= 0) {
    grad[layout.velocityOffset]! += l[2]!;
    grad[layout.velocityOffset + 1]! += l[3]!;
  }
  if (objective.effort > 0) {
    const twoLambda = 2 * objective.effort;
    for (let j = 0; j < NA * steps; j++) grad[f0 + j]! += twoLambda * u[f0 + j]!;
  }
  return objective.value(x, u, layout);
}
