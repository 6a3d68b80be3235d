/**
 * Forward sensitivities: the lecture's recursion, run alongside the simulation, one column per control:
 *
 *   dx_0/du     = dX0/du
 *   dx_{i+1}/du = (dS/dx_i) dx_i/du + (dS/da_i) da_i/du
 *   dphi/du     = sum_i (dphi/dx_i) dx_i/du + (explicit dphi/du, the effort term)
 *
 * `forwardSensitivities` keeps dx_i/du_j for every timestep i (the app's table shows them);
 * `forwardGradient` keeps only two rolling layers, so its memory is 2 * nu * 4 doubles whatever N.
 * Cost: one tangent step per control per timestep, O(N * nu) -- cheap for the lecture's two controls,
 * quadratic in N with per-step forces (where the adjoint wins, see adjoint.ts).
 *
 * Storage of the full sensitivities: out[(i * ncols + jj) * 4 + r] = d x_i[r] / d u[col0 + jj], i.e.
 * for each timestep a block of columns, each column a contiguous 4-vector.
 */
import { NA, NX } from './pointMass.ts';
import type { Problem } from './problem.ts';
import { simulate } from './simulate.ts';

/** [1, 0, 1]: the unit input e_x at offset 0 and e_y at offset 1 (da_i/du_j for a force control). */
const UNIT = new Float64Array([1, 0, 1]);

/**
 * Sensitivities of every state to controls col0 .. col0+ncols-1 at every timestep (and simulates u).
 * Returns `out`, of length (N+1) * ncols * 4.
 */
export function forwardSensitivities(
  p: Problem,
  u: Float64Array,
  col0 = 0,
  ncols = p.nu,
  out: Float64Array = new Float64Array((p.steps + 1) * ncols * NX),
): Float64Array {
  if (col0 < 0 || ncols < 0 || col0 + ncols > p.nu)
    throw new RangeError(`columns ${col0}..${col0 + ncols - 1} are outside 0..${p.nu - 1}`);
  if (out.length < (p.steps + 1) * ncols * NX) throw new RangeError('forwardSensitivities: out is too short');
  const { model, layout, x, steps } = p;
  simulate(p, u);
  for (let jj = 0; jj < ncols; jj++) layout.initialStateColumn(out, NX * jj, col0 + jj);
  for (let i = 0; i < steps; i++) {
    const xo = NX * i;
    for (let jj = 0; jj < ncols; jj++) {
      const j = col0 + jj;
      const forceStep = layout.forceStepOf(j);
      const da = forceStep === i ? UNIT : null;
      const daOffset = (j - layout.forceOffset) % NA; // 0 for x, 1 for y
      model.stepTangent(out, NX * ((i + 1) * ncols + jj), x, xo, out, NX * (i * ncols + jj), da, daOffset);
    }
  }
  return out;
}

/**
 * The gradient by forward sensitivities: writes dphi/du into `grad` and returns phi(u).
 * Allocation-free (uses the problem's scratch layers). Column j of a force at step m is zero up to
 * step m, so only the columns already "switched on" are propagated.
 */
export function forwardGradient(p: Problem, u: Float64Array, grad: Float64Array): number {
  const { model, layout, objective, x, steps, nu } = p;
  simulate(p, u);
  let cur = p.tangentA;
  let next = p.tangentB;
  cur.fill(0);
  next.fill(0);
  grad.fill(0, 0, nu);
  for (let j = 0; j < nu; j++) layout.initialStateColumn(cur, NX * j, j);
  const g = p.stateGradient;
  const velocityEnd = layout.velocityOffset >= 0 ? 2 : 0;
  const f0 = layout.forceOffset;
  let active = layout.hasForces ? velocityEnd : nu; // columns that can be nonzero at step 0
  accumulate(p, 0, cur, active, grad, g);
  for (let i = 0; i < steps; i++) {
    const xo = NX * i;
    // Columns of forces at steps < i stay as they are propagated; the two of step i switch on now.
    const nowActive = layout.hasForces ? f0 + NA * (i + 1) : nu;
    for (let j = 0; j < nowActive; j++) {
      const isNew = j >= active;
      model.stepTangent(next, NX * j, x, xo, cur, NX * j, isNew ? UNIT : null, isNew ? j - active : 0);
    }
    active = nowActive;
    const t = cur;
    cur = next;
    next = t;
    accumulate(p, i + 1, cur, active, grad, g);
  }
  if (objective.effort > 0) {
    const twoLambda = 2 * objective.effort;
    for (let j = 0; j < NA * steps; j++) grad[f0 + j]! += twoLambda * u[f0 + j]!;
  }
  return objective.value(x, u, layout);
}

/** grad[j] += (dphi/dx_i) . S_i[:, j] for the active columns, when step i has keyframes. */
function accumulate(
  p: Problem,
  i: number,
  s: Float64Array,
  active: number,
  grad: Float64Array,
  g: Float64Array,
): void {
  const obj = p.objective;
  if (obj.stepStart[i] === obj.stepStart[i + 1]) return;
  g.fill(0);
  obj.addStateGradient(g, 0, p.x, i);
  const g0 = g[0]!,
    g1 = g[1]!,
    g2 = g[2]!,
    g3 = g[3]!;
  for (let j = 0; j < active; j++) {
    const o = NX * j;
    grad[j]! += g0 * s[o]! + g1 * s[o + 1]! + g2 * s[o + 2]! + g3 * s[o + 3]!;
  }
}

/** The gradient from full stored sensitivities (as the lecture's table shows it), for checking and display. */
export function gradientFromSensitivities(
  p: Problem,
  u: Float64Array,
  sens: Float64Array,
  grad: Float64Array,
): Float64Array {
  const { objective, x, steps, nu, layout } = p;
  grad.fill(0, 0, nu);
  const g = new Float64Array(NX);
  for (let i = 0; i <= steps; i++) {
    if (objective.stepStart[i] === objective.stepStart[i + 1]) continue;
    g.fill(0);
    objective.addStateGradient(g, 0, x, i);
    for (let j = 0; j < nu; j++) {
      const o = NX * (i * nu + j);
      grad[j]! += g[0]! * sens[o]! + g[1]! * sens[o + 1]! + g[2]! * sens[o + 2]! + g[3]! * sens[o + 3]!;
    }
  }
  if (objective.effort > 0) {
    for (let j = 0; j < NA * steps; j++)
      grad[layout.forceOffset + j]! += 2 * objective.effort * u[layout.forceOffset + j]!;
  }
  return grad;
}
