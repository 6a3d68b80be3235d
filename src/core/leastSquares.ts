/**
 * Products with the residual Jacobian J = dr/du (phi = |r|^2, see objective.ts), matrix-free, for
 * Gauss-Newton / Levenberg-Marquardt and for the stability limit of fixed-step gradient descent:
 *   residualJvp:  out = J v     (one forward tangent pass along direction v, O(N))
 *   residualVjp:  out = J^T w   (one adjoint pass seeded with w, O(N): adjoint.ts's backwardSweep)
 * Both use the trajectory currently in p.x and the inputs it was simulated with: call simulate(p, u)
 * (or any gradient) for u first, and do not change u in between.
 * The Gauss-Newton matrix is 2 J^T J, the Hessian of phi up to the second-order terms of the model.
 */
import { backwardSweep } from './adjoint.ts';
import type { Problem } from './problem.ts';

/** out[0..m-1] = J v at the current trajectory. Allocation-free. */
export function residualJvp(p: Problem, v: Float64Array, out: Float64Array): Float64Array {
  const { model, layout, objective, x, steps } = p;
  const dx = layout.initialStateTangent(p.tangentState, 0, v);
  const forces = layout.hasForces ? v : null;
  const f0 = layout.forceOffset;
  const { inputs, inputOffset, inputStride } = p;
  // Sweep the tangent from keyframe step to keyframe step, reading its residuals at each.
  let at = 0;
  for (let q = 0; q < objective.keyframeSteps.length; q++) {
    const s = objective.keyframeSteps[q]!;
    model.tangentSweep(dx, 0, x, inputs, inputOffset, inputStride, at, s, forces, f0);
    at = s;
    objective.residualTangent(out, dx, 0, s);
  }
  if (objective.effort > 0) {
    const se = Math.sqrt(objective.effort);
    for (let j = 0; j < layout.na * steps; j++) out[objective.stateResiduals + j] = se * v[f0 + j]!;
  }
  objective.smoothnessResiduals(out, v, layout); // linear in u: its J v is itself at v
  return out;
}

/** out[0..nu-1] = J^T w at the current trajectory. Allocation-free. */
export function residualVjp(p: Problem, w: Float64Array, out: Float64Array): Float64Array {
  const { layout, objective, steps, nu } = p;
  out.fill(0, 0, nu);
  const l = backwardSweep(p, w, layout.hasForces ? out : null);
  layout.addInitialStateAdjoint(out, l, 0);
  if (objective.effort > 0) {
    const f0 = layout.forceOffset;
    const se = Math.sqrt(objective.effort);
    for (let j = 0; j < layout.na * steps; j++) out[f0 + j]! += se * w[objective.stateResiduals + j]!;
  }
  objective.addSmoothnessResidualAdjoint(out, w, layout);
  return out;
}
