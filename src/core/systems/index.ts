/**
 * The registry of systems: every System the app, the worker, the CLI and the scenario format know,
 * by id, and their presets. Adding a system is one module under src/core/systems/ and one entry in
 * BUILT_IN below (docs/adding-a-system.md). `registerSystem` adds one at run time: the tests use it to
 * prove that a made-up system needs no change anywhere else (tests/unit/systemSeam.test.ts).
 */
import type { Preset, Scenario } from '../scenarioTypes.ts';
import type { System, SystemId } from '../system.ts';
import { pointMass } from './pointMass.ts';
import { BOUNCE } from './bounce.ts';
import { ROPE } from './rope.ts';

/** The systems shipped with the app, in the order of the system menu (the first is the default). */
const BUILT_IN: readonly System[] = [pointMass, BOUNCE, ROPE];

/**
 * Shipped systems whose whole code is a chunk of its own, registered by loadSystems() (after the
 * built-in ones, in this order). The smoke: its description, presets and kernels are too big for
 * the page's own script; the worker, the CLI and the tests load it at start.
 */
const LAZY: readonly (() => Promise<System>)[] = [() => import('./smoke/smoke.ts').then((m) => m.SMOKE)];

const registry: System[] = [...BUILT_IN];
const presetList: Preset[] = BUILT_IN.flatMap((s) => s.presets ?? []);

/** Every registered system, in menu order (a live view: registerSystem appends to it). */
export const SYSTEMS: readonly System[] = registry;

/**
 * Every registered system's presets, in the systems' menu order (a live view, like SYSTEMS): the app's
 * preset menu and the CLI's `--preset`. The first is the default system's first, the lecture.
 */
export const PRESETS: readonly Preset[] = presetList;

/** The preset with this id, of any registered system. */
export function presetById(id: string): Preset | undefined {
  return presetList.find((p) => p.id === id);
}

/** The app's default preset: the default system's first (the lecture). */
export function defaultPreset(): Preset {
  return presetList[0]!;
}

/** A fresh copy of the app's default scenario (the default preset's): the start, and the base missing fields are filled from. */
export function defaultScenario(): Scenario {
  return defaultPreset().scenario();
}

/** The default system of a scenario that names none (every version-1 file): the point mass. */
export const DEFAULT_SYSTEM_ID: SystemId = pointMass.id;

/** The system registered under `id`, or undefined. */
export function systemById(id: string): System | undefined {
  return registry.find((s) => s.id === id);
}

/**
 * Adds a system to the registry (tests, or a plug-in loaded before the app starts). Throws when the
 * id is taken or the table repeats a name; returns a function that removes it again.
 */
export function registerSystem(system: System): () => void {
  if (systemById(system.id) !== undefined) throw new Error(`a system with id '${system.id}' is registered`);
  const names = new Set<string>();
  for (const spec of system.params) {
    if (names.has(spec.name)) throw new Error(`system '${system.id}' lists parameter '${spec.name}' twice`);
    names.add(spec.name);
  }
  if (system.controlModes.length === 0) throw new Error(`system '${system.id}' offers no control mode`);
  const presets = system.presets ?? [];
  for (const preset of presets) {
    if (presetById(preset.id) !== undefined || presets.filter((p) => p.id === preset.id).length > 1)
      throw new Error(`system '${system.id}': a preset with id '${preset.id}' is registered`);
  }
  registry.push(system);
  presetList.push(...presets);
  return () => {
    const at = registry.indexOf(system);
    if (at < 0 || BUILT_IN.includes(system)) return;
    registry.splice(at, 1);
    for (const preset of presets) {
      const i = presetList.indexOf(preset);
      if (i >= 0) presetList.splice(i, 1);
    }
  };
}

/**
 * Loads every registered system's kernels that sit in chunks of their own (System.load); resolves
 * when all are there. The worker and the CLI await it before their first problem.
 */
export async function loadSystems(): Promise<void> {
  for (const load of LAZY) {
    const system = await load();
    if (systemById(system.id) === undefined) registerSystem(system);
  }
  await Promise.all(registry.map((s) => s.load?.() ?? Promise.resolve()));
}

/** The ids, for messages ("known: point-mass, bounce"). */
export function systemIds(): string[] {
  return registry.map((s) => s.id);
}
