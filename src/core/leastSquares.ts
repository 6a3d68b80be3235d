/**
 * Products with the residual Jacobian J = dr/du (phi = |r|^2, see objective.ts), matrix-free, for
 * Gauss-Newton / Levenberg-Marquardt and for the stability limit of fixed-step gradient descent:
 *   residualJvp:  out = J v     (one forward tangent pass along direction v, O(N))
 *   residualVjp:  out = J^T w   (one adjoint pass seeded with w, O(N))
 * Both use the trajectory currently in p.x: call simulate(p, u) (or any gradient) for u first.
 * The Gauss-Newton matrix is 2 J^T J, the Hessian of phi up to the second-order terms of the model.
 */
import { NA } from './pointMass.ts';
import type { Problem } from './problem.ts';

/** out[0..m-1] = J v at the current trajectory. Allocation-free. */
export function residualJvp(p: Problem, v: Float64Array, out: Float64Array): Float64Array {
  const { model, layout, objective, x, steps } = p;
  const dx = p.jvpA;
  dx[0] = 0;
  dx[1] = 0;
  dx[2] = layout.velocityOffset >= 0 ? v[layout.velocityOffset]! : 0;
  dx[3] = layout.velocityOffset >= 0 ? v[layout.velocityOffset + 1]! : 0;
  const forces = layout.hasForces ? v : null;
  const f0 = layout.forceOffset;
  // Sweep the tangent from keyframe step to keyframe step, reading its residuals at each.
  let at = 0;
  for (let q = 0; q < objective.keyframeSteps.length; q++) {
    const s = objective.keyframeSteps[q]!;
    model.tangentSweep(dx, 0, x, at, s, forces, f0);
    at = s;
    for (let k0 = objective.stepStart[s]!; k0 < objective.stepStart[s + 1]!; k0++) {
      const k = objective.byStep[k0]!;
      const sw = objective.sqrtWeight[k]!;
      const ro = objective.residualOffset[k]!;
      const c = objective.components(k);
      for (let r = 0; r < c; r++) out[ro + r] = sw * dx[r]!;
    }
  }
  if (objective.effort > 0) {
    const se = Math.sqrt(objective.effort);
    for (let j = 0; j < NA * steps; j++) out[objective.stateResiduals + j] = se * v[f0 + j]!;
  }
  return out;
}

/** out[0..nu-1] = J^T w at the current trajectory. Allocation-free. */
export function residualVjp(p: Problem, w: Float64Array, out: Float64Array): Float64Array {
  const { model, layout, objective, x, steps, nu } = p;
  const l = p.adjointState;
  l.fill(0);
  out.fill(0, 0, nu);
  seedAdjoint(p, w, steps);
  const f0 = layout.forceOffset;
  const forceOut = layout.hasForces ? out : null;
  let to = steps;
  for (let q = objective.keyframeSteps.length - 1; q >= 0; q--) {
    const s = objective.keyframeSteps[q]!;
    if (s >= to) continue;
    model.adjointSweep(l, 0, forceOut, f0, x, s, to);
    seedAdjoint(p, w, s);
    to = s;
  }
  if (to > 0) model.adjointSweep(l, 0, forceOut, f0, x, 0, to);
  if (layout.velocityOffset >= 0) {
    out[layout.velocityOffset]! += l[2]!;
    out[layout.velocityOffset + 1]! += l[3]!;
  }
  if (objective.effort > 0) {
    const se = Math.sqrt(objective.effort);
    for (let j = 0; j < NA * steps; j++) out[f0 + j]! += se * w[objective.stateResiduals + j]!;
  }
  return out;
}

/** l += dr/dx_i^T w: the residuals of step i's keyframes seed the adjoint state. */
function seedAdjoint(p: Problem, w: Float64Array, i: number): void {
  const { objective } = p;
  const l = p.adjointState;
  for (let q = objective.stepStart[i]!; q < objective.stepStart[i + 1]!; q++) {
    const k = objective.byStep[q]!;
    const sw = objective.sqrtWeight[k]!;
    const ro = objective.residualOffset[k]!;
    const c = objective.components(k);
    for (let r = 0; r < c; r++) l[r]! += sw * w[ro + r]!;
  }
}
