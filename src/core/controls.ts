/**
 * Controls: how the control vector u maps to the simulation's initial state x_0 and to the per-step
 * inputs a_i (the lecture's Step 2, "god forces"), for any model (src/core/system.ts): the model says
 * which components of x_0 the initial-velocity mode frees (`velocityIndices`, nv of them) and how
 * many input components a step has (`na`).
 *
 * Layout of u (flat Float64Array), shown for the point mass (nv = 2, na = 2):
 *   initial-velocity: u = [vx0, vy0]                                   x_0 = [p0, u1, u2] (the lecture)
 *   forces:           u = [a_0x, a_0y, a_1x, a_1y, ..., a_{N-1}y]      x_0 = [p0, v0], a_i = u[2i..2i+1]
 *   both:             u = [vx0, vy0, a_0x, a_0y, ..., a_{N-1}y]
 * In general u = [x_0[velocityIndices] (when free), a_0 (na), ..., a_{N-1} (na)].
 * a_i acts during the step from x_i to x_{i+1}. The maps are linear, so their Jacobians are constant:
 *   dx_0/du   = E, the nx x nv selection of the freed components (the lecture's [[0,0],[0,0],[1,0],[0,1]]);
 *   da_i/du_j = 1 exactly when u_j is a component of a_i.
 * Which parts are free is the control mode's descriptor (ControlModeSpec, src/core/system.ts).
 */
import type { ControlMode, ControlModeSpec } from './system.ts';

/** What a layout needs of a model: the state size, the freed x_0 components, the input size. */
export interface ControlShape {
  readonly nx: number;
  readonly na: number;
  readonly velocityIndices: Int32Array;
}

export class ControlLayout {
  readonly mode: ControlMode;
  /** Number of timesteps N. */
  readonly steps: number;
  /** Length of u. */
  readonly nu: number;
  /** State size nx of the model. */
  readonly nx: number;
  /** Per-step input size na of the model. */
  readonly na: number;
  /** The x_0 components the velocity controls set: u[velocityOffset + j] is x_0[velocityIndices[j]]. */
  readonly velocityIndices: Int32Array;
  /** Index of the first initial-state control in u, or -1 when the initial state is fixed. */
  readonly velocityOffset: number;
  /** Index of a_0's first component in u, or -1 when there are no per-step inputs. */
  readonly forceOffset: number;

  constructor(mode: Pick<ControlModeSpec, 'id' | 'velocity' | 'inputs'>, steps: number, shape: ControlShape) {
    this.mode = mode.id;
    this.steps = steps;
    this.nx = shape.nx;
    this.na = shape.na;
    this.velocityIndices = shape.velocityIndices;
    const nv = shape.velocityIndices.length;
    // The inputs are per-step, forces or positions alike (a rope's held end).
    const hasVelocity = mode.velocity;
    const hasForces = mode.inputs !== 'none';
    this.velocityOffset = hasVelocity ? 0 : -1;
    this.forceOffset = hasForces ? (hasVelocity ? nv : 0) : -1;
    this.nu = (hasVelocity ? nv : 0) + (hasForces ? shape.na * steps : 0);
  }

  get hasForces(): boolean {
    return this.forceOffset >= 0;
  }

  /** Number of initial-state controls (nv when free, else 0). */
  get velocityCount(): number {
    return this.velocityOffset >= 0 ? this.velocityIndices.length : 0;
  }

  /**
   * out[0..nx-1] = x_0(u): the scenario's start state `start` (the model's initialState), with the
   * freed components taken from u.
   */
  initialState(out: Float64Array, start: Float64Array, u: Float64Array): Float64Array {
    for (let r = 0; r < this.nx; r++) out[r] = start[r]!;
    if (this.velocityOffset >= 0) {
      const vi = this.velocityIndices;
      for (let j = 0; j < vi.length; j++) out[vi[j]!] = u[this.velocityOffset + j]!;
    }
    return out;
  }

  /** The initial guess u from the scenario's start state (the freed components; inputs start at zero). */
  initialControls(start: Float64Array): Float64Array {
    const u = new Float64Array(this.nu);
    if (this.velocityOffset >= 0) {
      const vi = this.velocityIndices;
      for (let j = 0; j < vi.length; j++) u[this.velocityOffset + j] = start[vi[j]!]!;
    }
    return u;
  }

  /** out[o..o+nx-1] = column j of dx_0/du: the unit vector of its component for an initial-state control, zero for inputs. */
  initialStateColumn(out: Float64Array, o: number, j: number): Float64Array {
    for (let r = 0; r < this.nx; r++) out[o + r] = 0;
    const v = this.velocityOffset >= 0 ? j - this.velocityOffset : -1;
    if (v >= 0 && v < this.velocityIndices.length) out[o + this.velocityIndices[v]!] = 1;
    return out;
  }

  /** out[o..o+nx-1] = (dx_0/du) v: the initial-state controls' entries of v in their components. */
  initialStateTangent(out: Float64Array, o: number, v: Float64Array): Float64Array {
    for (let r = 0; r < this.nx; r++) out[o + r] = 0;
    if (this.velocityOffset >= 0) {
      const vi = this.velocityIndices;
      for (let j = 0; j < vi.length; j++) out[o + vi[j]!] = v[this.velocityOffset + j]!;
    }
    return out;
  }

  /** grad += (dx_0/du)^T l[lo..]: each initial-state control gets the adjoint of its component. */
  addInitialStateAdjoint(grad: Float64Array, l: Float64Array, lo: number): void {
    if (this.velocityOffset < 0) return;
    const vi = this.velocityIndices;
    for (let j = 0; j < vi.length; j++) grad[this.velocityOffset + j]! += l[lo + vi[j]!]!;
  }

  /** The step m whose input u_j is part of, or -1 when u_j is not an input. */
  forceStepOf(j: number): number {
    if (this.forceOffset < 0 || j < this.forceOffset) return -1;
    return Math.floor((j - this.forceOffset) / this.na);
  }

  /** Which component of its step's input u_j is (0..na-1), or -1 when u_j is not an input. */
  forceComponentOf(j: number): number {
    if (this.forceOffset < 0 || j < this.forceOffset) return -1;
    return (j - this.forceOffset) % this.na;
  }

  /**
   * Control j's name in the app's table and pager: v0x, v0y, or a{i}x / a{i}y (the force of step i)
   * for two components; v0_{j} and a{i}_{c} otherwise.
   */
  shortName(j: number): string {
    const nv = this.velocityIndices.length;
    if (this.velocityOffset >= 0 && j >= this.velocityOffset && j < this.velocityOffset + nv) {
      const v = j - this.velocityOffset;
      return nv === 2 ? (v === 0 ? 'v0x' : 'v0y') : `v0_${v}`;
    }
    const c = this.forceComponentOf(j);
    return this.na === 2 ? `a${this.forceStepOf(j)}${c === 0 ? 'x' : 'y'}` : `a${this.forceStepOf(j)}_${c}`;
  }
}
