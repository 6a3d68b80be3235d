/**
 * Central finite differences of the objective, for checking the analytic gradients:
 *   dphi/du_j ≈ (phi(u + h e_j) - phi(u - h e_j)) / (2h),   h = relStep * max(1, |u_j|).
 * The default relStep ≈ eps^(1/3) balances truncation error O(h^2) against round-off O(eps/h).
 * Cost: 2 nu simulations. Uses the problem's scratch copy of u, so `u` itself is never modified.
 */
import type { Problem } from './problem.ts';
import { checkLength, simulate } from './simulate.ts';

export const DEFAULT_FD_STEP = 6e-6;

/** Writes the central-difference gradient into grad and returns phi(u) (the trajectory is left at u). */
export function finiteDifferenceGradient(
  p: Problem,
  u: Float64Array,
  grad: Float64Array,
  relStep = DEFAULT_FD_STEP,
): number {
  checkLength('the control vector u', u, p.nu);
  checkLength('the gradient buffer', grad, p.nu);
  const w = p.fdControls;
  w.set(u);
  const { objective, layout } = p;
  for (let j = 0; j < p.nu; j++) {
    const uj = w[j]!;
    const plus = uj + relStep * Math.max(1, Math.abs(uj));
    const minus = uj - (plus - uj); // symmetric and exactly representable
    w[j] = plus;
    const fPlus = objective.value(simulate(p, w), w, layout);
    w[j] = minus;
    const fMinus = objective.value(simulate(p, w), w, layout);
    w[j] = uj;
    grad[j] = (fPlus - fMinus) / (plus - minus);
  }
  return objective.value(simulate(p, w), w, layout);
}
