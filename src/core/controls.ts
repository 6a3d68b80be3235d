/**
 * Controls: how the control vector u maps to the simulation's initial state x_0 and to the per-step
 * inputs a_i (the lecture's Step 2, "god forces").
 *
 * Layout of u (flat Float64Array):
 *   initial-velocity: u = [vx0, vy0]                                   x_0 = [p0, u1, u2] (the lecture)
 *   forces:           u = [a_0x, a_0y, a_1x, a_1y, ..., a_{N-1}y]      x_0 = [p0, v0], a_i = u[2i..2i+1]
 *   both:             u = [vx0, vy0, a_0x, a_0y, ..., a_{N-1}y]
 * a_i acts during the step from x_i to x_{i+1}. The maps are linear, so their Jacobians are constant:
 *   dx_0/du   = [[0,0],[0,0],[1,0],[0,1]] on the velocity block (the lecture's matrix), 0 elsewhere;
 *   da_i/du_j = 1 exactly when u_j is a component of a_i.
 */
import { NA } from './pointMass.ts';
import type { ControlMode } from './scenario.ts';

export class ControlLayout {
  readonly mode: ControlMode;
  /** Number of timesteps N. */
  readonly steps: number;
  /** Length of u. */
  readonly nu: number;
  /** Index of vx0 in u, or -1 when the initial velocity is fixed. */
  readonly velocityOffset: number;
  /** Index of a_0x in u, or -1 when there are no god forces. */
  readonly forceOffset: number;

  constructor(mode: ControlMode, steps: number) {
    this.mode = mode;
    this.steps = steps;
    const hasVelocity = mode !== 'forces';
    const hasForces = mode !== 'initial-velocity';
    this.velocityOffset = hasVelocity ? 0 : -1;
    this.forceOffset = hasForces ? (hasVelocity ? 2 : 0) : -1;
    this.nu = (hasVelocity ? 2 : 0) + (hasForces ? NA * steps : 0);
  }

  get hasForces(): boolean {
    return this.forceOffset >= 0;
  }

  /** out[0..3] = x_0(u): the start position, and the velocity from u or from `velocity` when fixed. */
  initialState(
    out: Float64Array,
    position: ArrayLike<number>,
    velocity: ArrayLike<number>,
    u: Float64Array,
  ): Float64Array {
    out[0] = position[0]!;
    out[1] = position[1]!;
    if (this.velocityOffset >= 0) {
      out[2] = u[this.velocityOffset]!;
      out[3] = u[this.velocityOffset + 1]!;
    } else {
      out[2] = velocity[0]!;
      out[3] = velocity[1]!;
    }
    return out;
  }

  /** The initial guess u from a scenario's start velocity (forces start at zero). */
  initialControls(velocity: ArrayLike<number>): Float64Array {
    const u = new Float64Array(this.nu);
    if (this.velocityOffset >= 0) {
      u[this.velocityOffset] = velocity[0]!;
      u[this.velocityOffset + 1] = velocity[1]!;
    }
    return u;
  }

  /**
   * out[0..3] = column j of dx_0/du: e_{vx} or e_{vy} for the velocity controls, zero for forces.
   */
  initialStateColumn(out: Float64Array, o: number, j: number): Float64Array {
    const v = this.velocityOffset >= 0 ? j - this.velocityOffset : -1;
    out[o] = 0;
    out[o + 1] = 0;
    out[o + 2] = v === 0 ? 1 : 0;
    out[o + 3] = v === 1 ? 1 : 0;
    return out;
  }

  /** The step m whose force u_j is, or -1 when u_j is not a force. */
  forceStepOf(j: number): number {
    if (this.forceOffset < 0 || j < this.forceOffset) return -1;
    return Math.floor((j - this.forceOffset) / NA);
  }

  /** Control j's name in the app's table and pager: v0x, v0y, or a{i}x / a{i}y (the force of step i). */
  shortName(j: number): string {
    if (this.velocityOffset >= 0 && j >= this.velocityOffset && j < this.velocityOffset + 2)
      return j === this.velocityOffset ? 'v0x' : 'v0y';
    return `a${this.forceStepOf(j)}${(j - this.forceOffset) % NA === 0 ? 'x' : 'y'}`;
  }
}
