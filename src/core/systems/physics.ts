/**
 * The shipped systems' kernels by id: what compiles a scenario's system to a Model. Only the solvers'
 * side reaches this file (Problem, and through it the worker, the CLI and the lazy exports); the
 * page's own script describes, validates and draws scenarios with the systems' descriptions and
 * shapes alone (src/core/system.ts), so it never carries a kernel.
 */
import type { Scenario } from '../scenario.ts';
import { scenarioParams, scenarioSystem } from '../scenario.ts';
import type { Model, ModelSetup, System, SystemPhysics } from '../system.ts';
import { BOUNCE_PHYSICS } from './bounce/model.ts';
import { POINT_MASS_PHYSICS } from './pointMass/model.ts';
import { ROPE_PHYSICS } from './rope/model.ts';

const BUILT_IN_PHYSICS: readonly SystemPhysics[] = [POINT_MASS_PHYSICS, BOUNCE_PHYSICS, ROPE_PHYSICS];

/** Compiles `system` with `setup`: its own compile, or its kernels listed here; throws when neither. */
export function compileSystem(system: System, setup: ModelSetup): Model {
  if (system.compile) return system.compile(setup);
  const physics = BUILT_IN_PHYSICS.find((p) => p.id === system.id);
  if (!physics) throw new Error(`no kernels are known for system '${system.id}'`);
  return physics.compile(setup);
}

/** The scenario's model, compiled from its system and parameters (the scenario must be valid). */
export function compileModel(s: Scenario): Model {
  return compileSystem(scenarioSystem(s), { dt: s.dt, params: scenarioParams(s), controls: s.controls });
}
