/**
 * Reading a trajectory of any system through its layout (the frame's `StateLayout`: state size nx and
 * where each body's position and velocity sit in a state). The UI's one place that knows the wire's
 * stride: x_i is trajectory[nx i .. nx i + nx - 1], body b's position at step i is
 * (x_i[bodies[b].x], x_i[bodies[b].y]). Pure functions, no DOM, so Node tests import them; the views
 * never write a literal 4.
 *
 * Controls are read through the core's ControlLayout of the scenario (a pure helper): the initial-state
 * controls sit at `velocityOffset`, the per-step inputs a_i at forceOffset + na i.
 */
import { controlLayoutOf, scenarioControlMode } from '../core/index.ts';
import type { Scenario } from '../core/index.ts';
import type { StateLayout } from '../worker/protocol.ts';

/** The point mass's layout (nx 4: [x, y, xdot, ydot]): what a v1 scenario and the lecture use. */
export const POINT_MASS_LAYOUT: StateLayout = { nx: 4, bodies: [{ name: 'ball', x: 0, y: 1, vx: 2, vy: 3 }] };

/** Number of states in a flat trajectory (N + 1 for a whole arc); a trailing partial state is ignored. */
export function stateCount(traj: ArrayLike<number>, layout: StateLayout): number {
  return layout.nx > 0 ? Math.floor(traj.length / layout.nx) : 0;
}

/** What the UI reads of a keyframe here: its step and the body it addresses (absent: body 0). */
export interface KeyframeLike {
  readonly step: number;
  readonly body?: number;
}

/** The body keyframe k addresses (index into the layout's bodies). */
export function keyframeBody(layout: StateLayout, k: KeyframeLike): number {
  return bodyIndex(layout, k.body);
}

/**
 * The body index a keyframe (or anything that may name a body) addresses: its own if valid, else the
 * model's default (the core's rule, objective.ts: the rope's tip), else 0.
 */
export function bodyIndex(layout: StateLayout, body: number | undefined): number {
  const valid = (b: number | undefined): b is number =>
    b !== undefined && Number.isInteger(b) && b >= 0 && b < layout.bodies.length;
  return valid(body) ? body : valid(layout.defaultBody) ? layout.defaultBody : 0;
}

/**
 * The bodies whose arcs the chart draws: those the keyframes address (a keyframe without `body`
 * addresses the model's default body), in body order; body 0 alone when there are no keyframes.
 */
export function arcBodies(layout: StateLayout, keyframes: readonly KeyframeLike[]): number[] {
  const set = new Set<number>(keyframes.map((k) => bodyIndex(layout, k.body)));
  if (set.size === 0) set.add(0);
  return [...set].sort((a, b) => a - b);
}

/** x in m of body `body` at step i (undefined past the trajectory's end). */
export function bodyX(traj: ArrayLike<number>, layout: StateLayout, body: number, i: number): number {
  return traj[layout.nx * i + layout.bodies[body]!.x]!;
}

/** y in m of body `body` at step i. */
export function bodyY(traj: ArrayLike<number>, layout: StateLayout, body: number, i: number): number {
  return traj[layout.nx * i + layout.bodies[body]!.y]!;
}

/** Position [x, y] in m of body `body` at step i, or null when i is outside the trajectory. */
export function bodyPosition(
  traj: ArrayLike<number>,
  layout: StateLayout,
  body: number,
  i: number,
): [number, number] | null {
  if (!Number.isInteger(i) || i < 0 || i >= stateCount(traj, layout)) return null;
  return [bodyX(traj, layout, body, i), bodyY(traj, layout, body, i)];
}

/** Velocity [vx, vy] in m/s of body `body` at step i, or null when i is outside the trajectory. */
export function bodyVelocity(
  traj: ArrayLike<number>,
  layout: StateLayout,
  body: number,
  i: number,
): [number, number] | null {
  if (!Number.isInteger(i) || i < 0 || i >= stateCount(traj, layout)) return null;
  const b = layout.bodies[body]!;
  return [traj[layout.nx * i + b.vx]!, traj[layout.nx * i + b.vy]!];
}

/** Whether a trajectory holds exactly the states x_0..x_N of an N-step scenario in this layout. */
export function isWholeArc(traj: ArrayLike<number>, layout: StateLayout, steps: number): boolean {
  return layout.nx > 0 && traj.length === layout.nx * (steps + 1);
}

/**
 * Names of the nx state components, for the sensitivity table's rows: the lecture's xpos, ypos, xvel,
 * yvel for one body; "<body> xpos" ... for several; `x[c]` for a component no body names (a rope's
 * internal state, a contact flag).
 */
export function stateNames(layout: StateLayout): string[] {
  const names: string[] = [];
  for (let c = 0; c < layout.nx; c++) names.push(`x[${c}]`);
  const many = layout.bodies.length > 1;
  for (const b of layout.bodies) {
    const prefix = many ? `${b.name} ` : '';
    const fields: [number, string][] = [
      [b.x, 'xpos'],
      [b.y, 'ypos'],
      [b.vx, 'xvel'],
      [b.vy, 'yvel'],
    ];
    for (const [c, n] of fields) if (c >= 0 && c < layout.nx) names[c] = prefix + n;
  }
  return names;
}

/** Where the controls sit in u: velocity controls, per-step inputs and their stride na. */
export interface ControlPlaces {
  /** Length of u. */
  nu: number;
  /** Index of the first initial-velocity control, or -1 when the start velocity is fixed. */
  velocityOffset: number;
  /** Index of a_0's first component, or -1 without per-step inputs. */
  forceOffset: number;
  /** Components per step input (na), 0 without per-step inputs. */
  forceStride: number;
  /** What the per-step inputs are (the control mode's descriptor): forces are drawn as arrows. */
  inputs: 'none' | 'forces' | 'positions';
}

const placesOf = new WeakMap<Scenario, ControlPlaces>();

/**
 * The control places of a scenario (from the core's ControlLayout of its system, not restated here),
 * remembered per scenario object: the chart asks every frame, and a new edit is a new object.
 */
export function controlPlaces(s: Scenario): ControlPlaces {
  let p = placesOf.get(s);
  if (!p) {
    const c = controlLayoutOf(s);
    p = {
      nu: c.nu,
      velocityOffset: c.velocityOffset,
      forceOffset: c.forceOffset,
      forceStride: c.hasForces ? c.na : 0,
      inputs: scenarioControlMode(s).inputs,
    };
    placesOf.set(s, p);
  }
  return p;
}
