/**
 * The registry of systems: every System the app, the worker, the CLI and the scenario format know,
 * by id, and their presets. Adding a system is one module under src/core/systems/ and one entry in
 * BUILT_IN below (docs/adding-a-system.md). `registerSystem` adds one at run time: the tests use it to
 * prove that a made-up system needs no change anywhere else (tests/unit/systemSeam.test.ts).
 */
import type { Preset, Scenario } from '../scenarioTypes.ts';
import type { System, SystemId } from '../system.ts';
import { pointMass } from './pointMass/pointMass.ts';

/**
 * The systems in the page's own script, in the order of the system menu: the default alone (the
 * lecture's point mass, which every first visit shows).
 */
const BUILT_IN: readonly System[] = [pointMass];

/** A shipped system whose code is a chunk of its own: what the page's menu knows before loading it. */
export interface LazySystem {
  readonly id: SystemId;
  readonly title: string;
  /**
   * Its presets' ids, in its menu order (a link's `preset=`, a tour's stop may name one before the
   * chunk is there); a unit test holds them equal to the loaded system's.
   */
  readonly presets: readonly string[];
  /** Its description (parameters, presets, shapes: no kernels; those are the solvers' side's). */
  load(): Promise<System>;
}

/**
 * Shipped systems whose description is a chunk of its own, registered by loadSystem(id) or
 * loadSystems() (after the built-in ones, in this order: the system menu's). Their descriptions,
 * presets and kernels are too big for the page's own script, which must paint the lecture fast: the
 * worker, the CLI and the tests load them all at start (loadSystems), the page a system's
 * description when it is chosen, or named by a link, a file or a tour stop (loadSystemsNamedIn).
 */
export const LAZY_SYSTEMS: readonly LazySystem[] = [
  {
    id: 'bounce',
    title: 'Bouncing ball',
    presets: ['bank-shot', 'two-bounces', 'egg-cup'],
    load: () => import('./bounce/bounce.ts').then((m) => m.BOUNCE),
  },
  {
    id: 'rope',
    title: 'Rope',
    presets: ['rope-whip', 'rope-lasso', 'rope-hang'],
    load: () => import('./rope/rope.ts').then((m) => m.ROPE),
  },
  {
    id: 'smoke',
    title: 'Smoke',
    presets: ['smoke-move', 'smoke-ring', 'smoke-split', 'smoke-letter', 'smoke-difftaichi'],
    load: () => import('./smoke/smoke.ts').then((m) => m.SMOKE),
  },
];

/**
 * The lazily loaded systems' kernels, each a chunk that installs itself into its description as it
 * loads. Only loadSystems() reaches them (the worker, the CLI, the tests): the page, which never
 * runs a kernel, does not call it, so its build leaves these chunks out.
 */
const LAZY_KERNELS: Readonly<Record<SystemId, () => Promise<unknown>>> = {
  smoke: () => import('./smoke/model.ts'),
};

/**
 * Registers the lazily loaded system `id` (its description only), when it is one and not yet
 * registered; resolves with it, or undefined for an id that names no system.
 */
export async function loadSystem(id: string): Promise<System | undefined> {
  const lazy = LAZY_SYSTEMS.find((s) => s.id === id);
  if (lazy && systemById(id) === undefined) {
    const system = await lazy.load();
    if (systemById(id) === undefined) {
      registerSystem(system);
      keepMenuOrder();
    }
  }
  return systemById(id);
}

/** The lazily loaded system whose presets include `presetId`, or undefined. */
export function lazySystemOfPreset(presetId: string): LazySystem | undefined {
  return LAZY_SYSTEMS.find((s) => s.presets.includes(presetId));
}

/**
 * The lazily loaded systems a text names: a link, a scenario file or its JSON, by a scenario's
 * "system" (spaced as JSON allows) or by a `preset=` id (a whole id, not the start of one).
 */
export function lazySystemsNamedIn(text: string): string[] {
  const systems = new Set<string>();
  for (const m of text.matchAll(/"system"\s*:\s*"([^"\\]*)"/g)) systems.add(m[1]!);
  for (const m of text.matchAll(/preset=([^&#\s]*)/g)) {
    const lazy = lazySystemOfPreset(m[1]!.trim());
    if (lazy) systems.add(lazy.id);
  }
  return LAZY_SYSTEMS.filter((s) => systems.has(s.id)).map((s) => s.id);
}

/**
 * Registers the lazily loaded systems a text names (lazySystemsNamedIn) before it is read, so that a
 * link's, a file's or a tour's scenario meets its system registered. Resolves when all are there; a
 * chunk that fails rejects (the caller says so, and the text is then refused as naming an unknown system).
 */
export async function loadSystemsNamedIn(text: string): Promise<void> {
  await Promise.all(lazySystemsNamedIn(text).map((id) => loadSystem(id)));
}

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
  for (const lazy of LAZY_SYSTEMS) await loadSystem(lazy.id);
  await Promise.all(Object.values(LAZY_KERNELS).map((load) => load()));
  await Promise.all(registry.map((s) => s.load?.() ?? Promise.resolve()));
}

/**
 * The lazily loaded systems in the registry in LAZY_SYSTEMS' order, whichever loaded first (a link
 * to the smoke, then the rope chosen): the menu, the preset list and the CLI's help do not depend on
 * what was opened before. They sit after the built-in ones and before any registered at run time.
 */
function keepMenuOrder(): void {
  const rank = (s: System): number => {
    const at = LAZY_SYSTEMS.findIndex((l) => l.id === s.id);
    return BUILT_IN.includes(s) ? -1 : at < 0 ? LAZY_SYSTEMS.length : at;
  };
  registry.sort((a, b) => rank(a) - rank(b)); // stable: systems registered at run time keep theirs
  const order = new Map(registry.map((s, i) => [s.id, i]));
  const systemOf = new Map(registry.flatMap((s) => (s.presets ?? []).map((p) => [p, s.id] as const)));
  presetList.sort((a, b) => order.get(systemOf.get(a)!)! - order.get(systemOf.get(b)!)!);
}

/**
 * The system menu's entries, in its order: the built-in systems, the lazily loaded ones (loaded or
 * not: choosing one loads it), then any registered at run time (a test's made-up system).
 */
export function menuSystems(): { readonly id: SystemId; readonly title: string }[] {
  const lazyIds = new Set(LAZY_SYSTEMS.map((l) => l.id));
  return [
    ...BUILT_IN,
    ...LAZY_SYSTEMS.map((l) => systemById(l.id) ?? l),
    ...registry.filter((s) => !BUILT_IN.includes(s) && !lazyIds.has(s.id)),
  ].map((s) => ({ id: s.id, title: s.title }));
}

/** The ids, for messages ("known: point-mass, bounce"). */
export function systemIds(): string[] {
  return registry.map((s) => s.id);
}
