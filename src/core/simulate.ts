/**
 * Simulation: x_0 = X0(u), x_{i+1} = S(x_i, a_i(u)) for i = 0..N-1, written into the problem's
 * preallocated trajectory buffer (flat, stride nx: x_i at [nx i .. nx i + nx - 1]). Allocation-free.
 */
import type { Problem } from './problem.ts';

/**
 * Throws a RangeError naming `what` unless `v` holds exactly `n` numbers. Every core entry point
 * checks its control and gradient vectors: a u of another problem (e.g. the previous run's controls
 * paired with a new scenario) would otherwise read past its end and quietly give NaN.
 */
export function checkLength(what: string, v: ArrayLike<number>, n: number): void {
  if (v.length !== n)
    throw new RangeError(`${what} has ${v.length} entries, but this problem has nu = ${n} controls`);
}

/** Runs the simulation for controls u (length nu); returns p.x, the trajectory. */
export function simulate(p: Problem, u: Float64Array): Float64Array {
  checkLength('the control vector u', u, p.nu);
  const { model, layout, x, steps } = p;
  layout.initialState(x, p.startState, u);
  // The inputs the kernels read: u itself with per-step controls, else the zero input (stride 0).
  p.inputs = layout.hasForces ? u : p.zeroInput;
  model.simulateSweep(x, 0, steps, p.inputs, p.inputOffset, p.inputStride);
  return x;
}
