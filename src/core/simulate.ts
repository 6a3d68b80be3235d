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

/**
 * Runs the simulation for controls u (length nu); returns p.x, the trajectory.
 *
 * When p.x already holds the trajectory of controls equal to u (p.simulatedControls, kept by the last
 * call), the sweep is skipped: the model is deterministic, so it would write the same numbers. An
 * optimizer asks for the same trajectory several times in a row: the accepted line-search trial is the
 * next iterate, whose arc the worker then draws, and after a drag move the restart evaluates that
 * iterate again under the moved target (targets do not enter the simulation). On the rope at M = 32,
 * N = 1,000 that is two of a drag move's three simulations. The check is one pass over u that stops
 * at the first difference (an iterate differs from the last trial in its first entries); code that
 * writes p.x by other means clears p.trajectoryHeld.
 */
export function simulate(p: Problem, u: Float64Array): Float64Array {
  checkLength('the control vector u', u, p.nu);
  const { model, layout, x, steps } = p;
  // The inputs the kernels read: u itself with per-step controls, else the zero input (stride 0).
  p.inputs = layout.hasForces ? u : p.zeroInput;
  const held = p.simulatedControls;
  if (p.trajectoryHeld && sameEntries(u, held)) return x;
  layout.initialState(x, p.startState, u);
  model.simulateSweep(x, 0, steps, p.inputs, p.inputOffset, p.inputStride);
  held.set(u);
  p.trajectoryHeld = true;
  p.onSweep?.();
  return x;
}

/** a[j] === b[j] for every j (a and b of one length); NaN never equals, so a NaN control re-simulates. */
function sameEntries(a: Float64Array, b: Float64Array): boolean {
  for (let j = 0; j < a.length; j++) if (a[j] !== b[j]) return false;
  return true;
}
