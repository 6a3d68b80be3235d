/**
 * Forward sensitivities: the lecture's recursion, run alongside the simulation, one column per control:
 *
 *   dx_0/du     = dX0/du
 *   dx_{i+1}/du = (dS/dx_i) dx_i/du + (dS/da_i) da_i/du
 *   dphi/du     = sum_i (dphi/dx_i) dx_i/du + (explicit dphi/du, the effort term)
 *
 * `forwardSensitivities` keeps dx_i/du_j for every timestep i (the app's table shows them);
 * `forwardGradient` keeps one layer of columns, carried in place, so its memory is nu * nx doubles
 * whatever N.
 * Cost: one tangent step per control per timestep, O(N * nu) -- cheap for the lecture's two controls,
 * quadratic in N with per-step forces (where the adjoint wins, see adjoint.ts).
 *
 * Storage of the full sensitivities: out[(i * ncols + jj) * nx + r] = d x_i[r] / d u[col0 + jj], i.e.
 * for each timestep a block of columns, each column a contiguous nx-vector.
 *
 * A force column (u_j = component c of a_m) is zero up to step m and starts at step m + 1 with
 * (dS/da_m) e_c, one stepTangent with a zero state tangent and the input direction e_c
 * (p.unitInput at offset na - 1 - c).
 */
import type { Problem } from './problem.ts';
import { checkLength, simulate } from './simulate.ts';

/**
 * Sensitivities of the states x_0..x_last to controls col0 .. col0+ncols-1 (and simulates u), where
 * `last` defaults to N (a table that shows steps 0..k needs only last = k). Returns `out`, of length at
 * least (last+1) * ncols * 4; entries beyond step `last` are left as they were.
 */
export function forwardSensitivities(
  p: Problem,
  u: Float64Array,
  col0 = 0,
  ncols = p.nu,
  out: Float64Array = new Float64Array((p.steps + 1) * ncols * p.model.nx),
  last = p.steps,
): Float64Array {
  const nx = p.model.nx;
  if (col0 < 0 || ncols < 0 || col0 + ncols > p.nu)
    throw new RangeError(`columns ${col0}..${col0 + ncols - 1} are outside 0..${p.nu - 1}`);
  if (!(last >= 0 && last <= p.steps)) throw new RangeError(`last step ${last} is outside 0..${p.steps}`);
  if (out.length < (last + 1) * ncols * nx) throw new RangeError('forwardSensitivities: out is too short');
  const { model, layout, x } = p;
  simulate(p, u);
  const { inputs, inputOffset, inputStride } = p;
  const na = model.na;
  for (let jj = 0; jj < ncols; jj++) layout.initialStateColumn(out, nx * jj, col0 + jj);
  for (let i = 0; i < last; i++) {
    const xo = nx * i;
    const ao = inputOffset + inputStride * i;
    for (let jj = 0; jj < ncols; jj++) {
      const j = col0 + jj;
      const forceStep = layout.forceStepOf(j);
      const da = forceStep === i ? p.unitInput : null;
      const daOffset = forceStep === i ? na - 1 - layout.forceComponentOf(j) : 0;
      model.stepTangent(
        out,
        nx * ((i + 1) * ncols + jj),
        x,
        xo,
        inputs,
        ao,
        out,
        nx * (i * ncols + jj),
        da,
        daOffset,
      );
    }
  }
  return out;
}

/**
 * The gradient by forward sensitivities: writes dphi/du into `grad` and returns phi(u).
 * Allocation-free. Columns are independent, so each is carried in place (one layer of nu columns)
 * from keyframe step to keyframe step by `tangentSweep`, and dotted with dphi/dx at each keyframe step.
 * The column of a force at step m is zero up to step m and (dS/da) e = dt e on the velocity at m + 1.
 */
export function forwardGradient(p: Problem, u: Float64Array, grad: Float64Array): number {
  const { model, layout, objective, x, nu } = p;
  simulate(p, u);
  const { inputs, inputOffset, inputStride } = p;
  const nx = model.nx,
    na = model.na;
  const s = p.forwardLayer();
  for (let j = 0; j < nu; j++) grad[j] = 0;
  const velocityEnd = layout.velocityOffset + layout.velocityCount;
  for (let j = 0; j < velocityEnd; j++) layout.initialStateColumn(s, nx * j, j);
  const f0 = layout.forceOffset;
  // `at` is the step the active columns have reached; force columns of steps < `at` are active.
  let at = 0;
  const kSteps = objective.keyframeSteps;
  for (let q = 0; q < kSteps.length; q++) {
    const k = kSteps[q]!;
    for (let j = 0; j < velocityEnd; j++)
      model.tangentSweep(s, nx * j, x, inputs, inputOffset, inputStride, at, k, null, 0);
    if (layout.hasForces) {
      for (let m = 0; m < k; m++) {
        for (let c = 0; c < na; c++) {
          const o = nx * (f0 + na * m + c);
          if (m >= at) {
            // Switches on at step m + 1: dx_{m+1}/da_m = (dS/da_m) e_c.
            for (let r = 0; r < nx; r++) s[o + r] = 0;
            model.stepTangent(
              s,
              o,
              x,
              nx * m,
              inputs,
              inputOffset + inputStride * m,
              s,
              o,
              p.unitInput,
              na - 1 - c,
            );
            model.tangentSweep(s, o, x, inputs, inputOffset, inputStride, m + 1, k, null, 0);
          } else model.tangentSweep(s, o, x, inputs, inputOffset, inputStride, at, k, null, 0);
        }
      }
    }
    at = k;
    const active = layout.hasForces ? f0 + na * k : nu;
    objective.dotStateGradient(grad, s, active, x, k);
  }
  return objective.valueAddingEffortGradient(x, u, layout, grad);
}

/**
 * forwardGradient for the common case of no per-step inputs among the controls (u = the freed x_0
 * components only; Problem.initialStateOnly, decided once when the problem is compiled): the same
 * arithmetic in the same order, bit for bit (tests/unit/coreperfForward.test.ts holds it to the
 * general path on random scenarios), without what that case never needs. The lecture's iteration is
 * a 9-step sweep, so the generic glue around the sweeps (a loop per column for dx_0/du, the layout's
 * getters, a second pass over the keyframes for phi) cost as much as the sweeps themselves.
 *
 * Fused: x_0 is written here (start state, then u into its freed components), and each keyframe's
 * error e = x - x̂ is computed once, for both its gradient 2 w e . (dx/du) and its term w |e|^2 of
 * phi. The terms are kept per keyframe and summed in keyframe order afterwards, as
 * Objective.value sums them (the sweep visits keyframes in step order). Allocation-free.
 */
export function forwardGradientInitialState(p: Problem, u: Float64Array, grad: Float64Array): number {
  checkLength('the control vector u', u, p.nu);
  const { model, objective, x, steps, nu, startState } = p;
  const nx = model.nx;
  const vi = model.velocityIndices;
  p.trajectoryHeld = false; // x is written here, not by simulate
  // x_0(u): the start state with the freed components from u (u holds only those, from index 0).
  for (let r = 0; r < nx; r++) x[r] = startState[r]!;
  for (let j = 0; j < nu; j++) x[vi[j]!] = u[j]!;
  const zero = p.zeroInput;
  p.inputs = zero;
  model.simulateSweep(x, 0, steps, zero, 0, 0);
  // Columns dx_0/du_j = e_{vi[j]}, one layer of nu columns, and grad = 0.
  const s = p.forwardLayer();
  for (let q = 0; q < s.length; q++) s[q] = 0;
  for (let j = 0; j < nu; j++) {
    s[nx * j + vi[j]!] = 1;
    grad[j] = 0;
  }
  const { keyframeSteps, stepStart, byStep, weight, stateIndex, target, hasVelocity } = objective;
  const terms = p.keyframeTerms;
  let at = 0;
  for (let q = 0; q < keyframeSteps.length; q++) {
    const k = keyframeSteps[q]!;
    for (let j = 0; j < nu; j++) model.tangentSweep(s, nx * j, x, zero, 0, 0, at, k, null, 0);
    at = k;
    const o = nx * k;
    for (let e = stepStart[k]!; e < stepStart[k + 1]!; e++) {
      // Objective.dotStateGradient and Objective.keyframeTerm of keyframe kf, sharing the errors.
      const kf = byStep[e]!;
      const w = weight[kf]!;
      const w2 = 2 * w;
      const t = 4 * kf;
      const i0 = stateIndex[t]!,
        i1 = stateIndex[t + 1]!,
        i2 = stateIndex[t + 2]!,
        i3 = stateIndex[t + 3]!;
      const e0 = x[o + i0]! - target[t]!;
      const e1 = x[o + i1]! - target[t + 1]!;
      let sum = 0;
      sum += e0 * e0;
      sum += e1 * e1;
      let g2 = 0,
        g3 = 0;
      if (hasVelocity[kf] === 1) {
        const e2 = x[o + i2]! - target[t + 2]!;
        const e3 = x[o + i3]! - target[t + 3]!;
        sum += e2 * e2;
        sum += e3 * e3;
        g2 = w2 * e2;
        g3 = w2 * e3;
      }
      terms[kf] = w * sum;
      const g0 = w2 * e0,
        g1 = w2 * e1;
      for (let j = 0; j < nu; j++) {
        const c = nx * j;
        grad[j]! += g0 * s[c + i0]! + g1 * s[c + i1]! + g2 * s[c + i2]! + g3 * s[c + i3]!;
      }
    }
  }
  let phi = 0;
  for (let kf = 0; kf < terms.length; kf++) phi += terms[kf]!;
  return phi;
}

/** The gradient from full stored sensitivities (as the lecture's table shows it), for checking and display. */
export function gradientFromSensitivities(
  p: Problem,
  u: Float64Array,
  sens: Float64Array,
  grad: Float64Array,
): Float64Array {
  const { objective, x, steps, nu, layout } = p;
  const nx = p.model.nx;
  grad.fill(0, 0, nu);
  const g = new Float64Array(nx);
  for (let i = 0; i <= steps; i++) {
    if (objective.stepStart[i] === objective.stepStart[i + 1]) continue;
    g.fill(0);
    objective.addStateGradient(g, 0, x, i);
    for (let j = 0; j < nu; j++) {
      const o = nx * (i * nu + j);
      let dot = 0;
      for (let r = 0; r < nx; r++) dot += g[r]! * sens[o + r]!;
      grad[j]! += dot;
    }
  }
  if (objective.effort > 0) {
    for (let j = 0; j < layout.na * steps; j++)
      grad[layout.forceOffset + j]! += 2 * objective.effort * u[layout.forceOffset + j]!;
  }
  objective.smoothnessTerm(u, layout, grad);
  return grad;
}
