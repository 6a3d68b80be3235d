/**
 * Scenarios: the one description of a problem that the core, the worker, the CLI and the app share,
 * and that the app exports and the CLI reads (`--scenario file.json`). The JSON format is documented in
 * docs/architecture.md ("The scenario format"). `validateScenario` checks every value and names the field, what is
 * wrong and what is allowed; nothing downstream has to re-check.
 *
 * Format version 2 names the system (`"system": "point-mass"`, src/core/systems/index.ts) and holds
 * its parameters in `params`, checked against the system's table (src/core/params.ts). Version 1
 * (no `system`; the point mass's gravity, drag and wind at the top level) is still read: parseScenario
 * migrates it, so every file and link saved before version 2 still opens.
 */
import type { ControlModeSpec, ParamValue, System } from './system.ts';
import { STANDARD_CONTROL_MODES, controlModeOf, systemShape } from './system.ts';
import type { ControlMode, Scenario } from './scenarioTypes.ts';
import { GRADIENT_METHODS, OPTIMIZER_METHODS } from './scenarioTypes.ts';
import { DEFAULT_SYSTEM_ID, defaultScenario, systemById, systemIds } from './systems/index.ts';
import { BRUSH_LIMITS } from './brushLimits.ts';
import { checkNumber, checkPair, clipText, defaultParams, describeValue, validateParams } from './params.ts';

export * from './scenarioTypes.ts';
// The presets live with their systems (System.presets) and the registry lists them; named here too,
// so that `import { presetById, lectureScenario } from 'scenario.ts'` reads as it always has.
export { PRESETS, defaultPreset, defaultScenario, presetById } from './systems/index.ts';
export { lectureScenario } from './systems/pointMass/presets.ts';

/** Limits, each with its reason. */
export const LIMITS = {
  /** Largest N: per-step forces at N = 100,000 still run interactively with the adjoint. */
  maxSteps: 100_000,
  /** Largest |dt| in s: beyond this a "timestep" is no longer a discretization of anything. */
  maxDt: 1000,
  /** Largest |coordinate| of positions and velocities (a system's parameters have their own table). */
  maxCoordinate: 1e9,
  /** Most keyframes. */
  maxKeyframes: 64,
  /** Largest keyframe weight and effort weight. */
  maxWeight: 1e9,
  /** Largest step size. */
  maxStepSize: 1e6,
  /** Largest iteration limit. */
  maxIterations: 10_000_000,
  /**
   * Longest text field (`name`) in characters: a lesson's title fits in a tenth of it, and every
   * scenario travels in the URL, the file and the CLI's output, which must never carry megabytes.
   */
  maxTextLength: 200,
  /** Largest scenario file (or link) in bytes: a real scenario is a few kB, 64 keyframes about 10 kB. */
  maxScenarioBytes: 1_000_000,
  /**
   * Most problems one validation lists; beyond, one more entry counts the rest (`omitted`). A hostile
   * file with 10^6 unknown fields then costs ten messages, not 10^6 (which once crashed the tab).
   */
  maxListedErrors: 10,
  /**
   * Most state updates of one evaluation, nx (N + 1) (the state's size times the trajectory's
   * length): a value and gradient costs a forward and a backward sweep over them, so this bounds the
   * time of one evaluation, which the worker cannot interrupt: a rope at M = 128 and N = 10,000 (5.1
   * million) passes, and the limit keeps one evaluation well inside the watchdog's patience
   * (docs/performance.md has the time of that rope's gradient).
   */
  maxEvaluationStates: 6_500_000,
  /**
   * Most memory of a run in bytes: the trajectory the adjoint sweeps back over (the tape, 8 nx (N + 1)),
   * plus every vector of the controls the optimizer and the run keep (8 nu each: L-BFGS's 8 pairs are
   * 16 of them; problemShape.ts counts them per method). 512 MB stays inside a browser tab's worker.
   */
  maxRunBytes: 512_000_000,
  /**
   * Most memory of the history ring in bytes (the controls of the last iterates, for the scrubber and
   * the landscape's path): it keeps as many iterates as fit, none when one does not (recall then
   * answers for the current iterate only).
   */
  maxHistoryRingBytes: 32 * 1024 * 1024,
  /** The target brush's (Keyframe.strokes), in a module of their own that the systems can import. */
  ...BRUSH_LIMITS,
} as const;

/** Deep copy (scenarios are plain JSON data). */
export function cloneScenario(s: Scenario): Scenario {
  return JSON.parse(JSON.stringify(s)) as Scenario;
}

/** One problem with a value: `field` is a path such as `steps` or `keyframes[1].position`. */
export interface ValidationError {
  field: string;
  message: string;
  /** Only on the last entry of a truncated list: how many more problems were found but not listed. */
  omitted?: number;
}

/** The scenario's system from the registry; throws a RangeError for an unknown id (validation reports it first). */
export function scenarioSystem(s: Pick<Scenario, 'system'>): System {
  const system = systemById(s.system);
  if (system === undefined) throw new RangeError(`unknown system ${JSON.stringify(s.system)}`);
  return system;
}

/** The scenario's control mode, as its system describes it; throws a RangeError for one it does not offer. */
export function scenarioControlMode(s: Pick<Scenario, 'system' | 'controls'>): ControlModeSpec {
  const mode = controlModeOf(scenarioSystem(s), s.controls);
  if (mode === undefined)
    throw new RangeError(`system ${s.system} has no control mode ${JSON.stringify(s.controls)}`);
  return mode;
}

/** The scenario's parameter values as the system's compile reads them. */
export function scenarioParams(s: Pick<Scenario, 'params'>): Readonly<Record<string, ParamValue>> {
  return s.params;
}

/** Deepest nesting of lists and objects a scenario file may have (a scenario needs 3: keyframes[i].position). */
export const MAX_JSON_DEPTH = 16;

/**
 * Whether JSON text nests lists/objects deeper than `maxDepth`, by one scan of its brackets outside
 * strings (linear in the text). Checked before JSON.parse, which is far slower on deeply nested text
 * ('[[[…]]]').
 */
export function jsonTooDeep(text: string, maxDepth = MAX_JSON_DEPTH): boolean {
  let depth = 0;
  let inString = false;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (inString) {
      if (c === 0x5c)
        i++; // a backslash escapes the next character
      else if (c === 0x22) inString = false;
    } else if (c === 0x22) inString = true;
    else if (c === 0x5b || c === 0x7b) {
      if (++depth > maxDepth) return true;
    } else if (c === 0x5d || c === 0x7d) depth--;
  }
  return false;
}

/** "1 MB", "11.2 MB", "812 kB": a size in bytes for a message (decimal units, as file managers show). */
export function formatBytes(bytes: number): string {
  if (bytes >= 1e6) return `${Number((bytes / 1e6).toPrecision(3))} MB`;
  return `${Number((bytes / 1e3).toPrecision(3))} kB`;
}

/**
 * A size over a limit, for a message that quotes both: formatBytes(bytes), or the exact count of
 * bytes when that would read the same as the limit ("1,000,001 bytes", never "1 MB ... at most 1 MB").
 */
export function formatBytesOver(bytes: number, limit: number): string {
  const shown = formatBytes(bytes);
  return shown === formatBytes(limit) ? `${bytes.toLocaleString('en-US')} bytes` : shown;
}

/**
 * A list of problems as one line for a notice: the first `max` (each message clipped to about 300
 * characters) and how many more, e.g. "steps must be … ; dt must be … (and 999,998 more)". `words`
 * gives a message's and the count's words in the reader's language (the page's catalogue; the
 * fields keep their names, which are the file's): the messages themselves stay as written here.
 */
export function formatErrors(
  errors: readonly ValidationError[],
  max = 3,
  words: (text: string) => string = (text) => text,
): string {
  const listed = errors.filter((e) => e.omitted === undefined);
  const omitted = errors.reduce((n, e) => n + (e.omitted ?? 0), 0);
  const shown = listed.slice(0, max).map((e) => clipText(`${e.field} ${words(e.message)}`, 300));
  const more = listed.length - shown.length + omitted;
  return more > 0
    ? `${shown.join('; ')} ${words(`(and ${more.toLocaleString('en-US')} more)`)}`
    : shown.join('; ');
}

/**
 * Longest field path in a listed error: a path names at most a clipped key (params.<key>, where the
 * key is cut to 60 characters with its real length) and a few indices.
 */
const MAX_FIELD = 120;

/** Collects problems, listing at most LIMITS.maxListedErrors and counting the rest. */
class ErrorList {
  readonly listed: ValidationError[] = [];
  private omitted = 0;
  add(field: string, message: string): void {
    if (this.listed.length < LIMITS.maxListedErrors)
      this.listed.push({ field: clipText(field, MAX_FIELD), message });
    else this.omitted++;
  }
  /** Another list's errors, as they are: their fields were clipped there (clipping twice counts the clip). */
  addAll(errors: readonly ValidationError[]): void {
    for (const e of errors) {
      if (e.omitted !== undefined) this.omitted += e.omitted;
      else if (this.listed.length < LIMITS.maxListedErrors) this.listed.push(e);
      else this.omitted++;
    }
  }
  get count(): number {
    return this.listed.length + this.omitted;
  }
  result(): ValidationError[] {
    if (this.omitted === 0) return this.listed;
    const n = this.omitted.toLocaleString('en-US');
    return [
      ...this.listed,
      { field: 'scenario', message: `has ${n} more problems (not listed)`, omitted: this.omitted },
    ];
  }
}

export type ParseResult = { ok: true; scenario: Scenario } | { ok: false; errors: ValidationError[] };

const isRecord = (v: unknown): v is Record<string, unknown> =>
  typeof v === 'object' && v !== null && !Array.isArray(v);

/** The fields of a version-2 scenario, in the order files and the CLI write them. */
const V2_FIELDS = Object.keys(defaultScenario());
/**
 * Version 1 had no system: it was the default system's (the point mass's), with that system's
 * parameters at the top level. Read from its table, so the format names no parameter itself.
 */
const V1_PARAMS: readonly string[] = systemById(DEFAULT_SYSTEM_ID)!.params.map((p) => p.name);
const V1_FIELDS = V2_FIELDS.filter((f) => f !== 'system' && f !== 'params').concat(V1_PARAMS);

/**
 * Version 1 to version 2: the default system, with its top-level parameters (each absent one keeps
 * the default) moved into params. Other fields stay as they are.
 */
export function migrateV1(data: Record<string, unknown>): Record<string, unknown> {
  const out: Record<string, unknown> = {};
  const params: Record<string, unknown> = {};
  for (const [key, value] of Object.entries(data)) {
    if (key === 'version') continue;
    if (V1_PARAMS.includes(key)) params[key] = value;
    else out[key] = value;
  }
  return { ...out, system: DEFAULT_SYSTEM_ID, params };
}

/**
 * Reads a scenario from untrusted JSON data (a file, the URL, the UI's fields), filling missing
 * fields from the default scenario, the lecture (and missing parameters from the system's defaults), and validates
 * every value. Unknown fields are errors so a typo is not silently ignored. Version 1 data (no
 * `version`, or 1, and no `system` or `params`) is migrated first (migrateV1).
 */
export function parseScenario(data: unknown): ParseResult {
  const errors = new ErrorList();
  if (!isRecord(data))
    return { ok: false, errors: [{ field: 'scenario', message: 'must be a JSON object' }] };
  const version = data.version;
  if (version !== undefined && version !== 1 && version !== 2)
    return {
      ok: false,
      errors: [
        { field: 'version', message: `must be 1 or 2 (the scenario format), got ${describeValue(version)}` },
      ],
    };
  const v2 = version === 2 || (version === undefined && ('system' in data || 'params' in data));
  const known = new Set([...(v2 ? V2_FIELDS : V1_FIELDS), 'version', '$schema']);
  // Only the first unknown field lists the known ones: repeated, the list made 10^4 errors 1.3 MB.
  let listedKnown = false;
  for (const key of Object.keys(data)) {
    if (known.has(key)) continue;
    if (v2 && V1_PARAMS.includes(key)) {
      errors.add(key, `is a parameter in version 2: write it as params.${key}`);
      continue;
    }
    if (!v2 && (key === 'system' || key === 'params')) {
      errors.add(key, 'needs "version": 2 (version 1 has no systems)');
      continue;
    }
    errors.add(
      clipText(key),
      listedKnown
        ? 'is not a scenario field'
        : `is not a scenario field (known: ${[...(v2 ? V2_FIELDS : V1_FIELDS)].join(', ')})`,
    );
    listedKnown = true;
  }
  if (errors.count > 0) return { ok: false, errors: errors.result() };
  const input = v2 ? data : migrateV1(data);
  const systemId = input.system ?? DEFAULT_SYSTEM_ID;
  const system = typeof systemId === 'string' ? systemById(systemId) : undefined;
  if (system === undefined)
    return {
      ok: false,
      errors: [
        {
          field: 'system',
          message: `must be one of the known systems ${systemIds().join(', ')}, got ${describeValue(systemId)}`,
        },
      ],
    };
  const fallback = defaultScenario();
  const base: Record<string, unknown> = { ...fallback, system: system.id, params: defaultParams(system) };
  if (!system.controlModes.some((m) => m.id === fallback.controls))
    base.controls = system.controlModes[0]!.id;
  const merged: Record<string, unknown> = { ...base, ...input };
  if (isRecord(input.params)) merged.params = { ...(base.params as object), ...input.params };
  if (isRecord(input.start)) merged.start = { ...fallback.start, ...input.start };
  if (isRecord(input.optimizer)) merged.optimizer = { ...fallback.optimizer, ...input.optimizer };
  // (A list longer than allowed is refused by validateScenario as it is: no need to copy 10^6 entries.)
  if (Array.isArray(input.keyframes) && input.keyframes.length <= LIMITS.maxKeyframes) {
    merged.keyframes = input.keyframes.map((k: unknown) =>
      isRecord(k) ? { velocity: null, weight: 1, ...k } : k,
    );
  }
  // Fields in the documented order (a v1 file's migrated params would otherwise come last).
  const ordered: Record<string, unknown> = {};
  for (const key of V2_FIELDS) if (key in merged) ordered[key] = merged[key];
  errors.addAll(validateScenario(ordered));
  return errors.count === 0
    ? { ok: true, scenario: ordered as unknown as Scenario }
    : { ok: false, errors: errors.result() };
}

/** Validates a (possibly malformed) scenario value; returns every problem found, or [] when it is usable. */
export function validateScenario(s: unknown): ValidationError[] {
  const errors = new ErrorList();
  const err = (field: string, message: string): void => errors.add(field, message);
  if (!isRecord(s)) return [{ field: 'scenario', message: 'must be an object' }];

  const num = (
    field: string,
    v: unknown,
    min: number,
    max: number,
    opts: { integer?: boolean; minExclusive?: boolean } = {},
  ): v is number => checkNumber(field, v, min, max, err, opts);
  const vec2 = (field: string, v: unknown, maxAbs: number): boolean =>
    checkPair(field, v, -maxAbs, maxAbs, err);
  const describe = describeValue;
  const oneOf = <T extends string>(field: string, v: unknown, allowed: readonly T[]): boolean => {
    if (typeof v !== 'string' || !(allowed as readonly string[]).includes(v)) {
      err(field, `must be one of ${allowed.join(', ')}, got ${describe(v)}`);
      return false;
    }
    return true;
  };

  if (typeof s.name !== 'string') err('name', `must be text, got ${describe(s.name)}`);
  else if (s.name.length > LIMITS.maxTextLength)
    err(
      'name',
      `must be at most ${LIMITS.maxTextLength} characters, got ${s.name.length.toLocaleString('en-US')}`,
    );
  const system = typeof s.system === 'string' ? systemById(s.system) : undefined;
  if (system === undefined)
    err('system', `must be one of the known systems ${systemIds().join(', ')}, got ${describe(s.system)}`);
  const stepsOk = num('steps', s.steps, 1, LIMITS.maxSteps, { integer: true });
  const dtOk = num('dt', s.dt, 0, LIMITS.maxDt, { minExclusive: true });
  const paramsBefore = errors.count;
  if (system !== undefined) validateParams(system, s.params, err);
  const paramsOk = system !== undefined && errors.count === paramsBefore;
  const unknownKeys = (field: string, v: Record<string, unknown>, known: readonly string[]): void => {
    for (const key of Object.keys(v))
      if (!known.includes(key))
        err(`${field}.${clipText(key)}`, `is not a field of ${field} (known: ${known.join(', ')})`);
  };
  if (!isRecord(s.start)) err('start', `must be an object {position, velocity}, got ${describe(s.start)}`);
  else {
    unknownKeys('start', s.start, ['position', 'velocity']);
    const positionOk = vec2('start.position', s.start.position, LIMITS.maxCoordinate);
    vec2('start.velocity', s.start.velocity, LIMITS.maxCoordinate);
    if (positionOk && paramsOk && system?.startProblems)
      for (const p of system.startProblems(
        s.params as Record<string, ParamValue>,
        s.start.position as [number, number],
      ))
        err(p.field, p.message);
  }
  const controlsOk = oneOf(
    'controls',
    s.controls,
    (system?.controlModes ?? STANDARD_CONTROL_MODES).map((m) => m.id),
  );
  // The body count can depend on the parameters (a rope's particles): known once they are valid.
  let bodyCount: number | null = null;
  if (system !== undefined && paramsOk && dtOk && controlsOk) {
    try {
      const model = systemShape(system, {
        dt: s.dt as number,
        params: s.params as Record<string, ParamValue>,
        controls: s.controls as ControlMode,
      });
      bodyCount = model.bodies.length;
    } catch (e) {
      err(
        'params',
        `could not be compiled for ${system.id}: ${clipText(e instanceof Error ? e.message : String(e), 200)}`,
      );
    }
  }
  num('effort', s.effort, 0, LIMITS.maxWeight);
  oneOf('gradient', s.gradient, GRADIENT_METHODS);

  if (!Array.isArray(s.keyframes))
    err('keyframes', `must be a list of keyframes, got ${describe(s.keyframes)}`);
  else if (s.keyframes.length < 1 || s.keyframes.length > LIMITS.maxKeyframes) {
    err('keyframes', `must hold 1 to ${LIMITS.maxKeyframes} keyframes, got ${s.keyframes.length}`);
  } else {
    const n = stepsOk ? (s.steps as number) : LIMITS.maxSteps;
    s.keyframes.forEach((k: unknown, i: number) => {
      const f = `keyframes[${i}]`;
      if (!isRecord(k))
        return err(f, `must be an object {step, position, velocity, weight}, got ${describe(k)}`);
      for (const key of Object.keys(k)) {
        if (!['step', 'position', 'velocity', 'weight', 'pinned', 'body', 'shape', 'strokes'].includes(key))
          err(
            `${f}.${clipText(key)}`,
            'is not a keyframe field (known: step, position, velocity, weight, pinned, body, shape, strokes)',
          );
      }
      if (k.strokes !== undefined && system !== undefined) {
        const bad = system.strokesProblem
          ? system.strokesProblem(k.strokes)
          : { path: '', message: `is not used by ${system.id} (its keyframes address bodies, not images)` };
        if (bad !== null) err(`${f}.strokes${bad.path}`, bad.message);
      }
      if (k.shape !== undefined && system !== undefined) {
        const shapes = system.targetShapes ?? [];
        if (shapes.length === 0)
          err(`${f}.shape`, `is not used by ${system.id} (its keyframes address bodies, not shapes)`);
        else if (typeof k.shape !== 'string' || !shapes.some((t) => t.value === k.shape))
          err(
            `${f}.shape`,
            `must be one of ${shapes.map((t) => t.value).join(', ')}, got ${describe(k.shape)}`,
          );
      }
      if (typeof k.step !== 'number' || !Number.isInteger(k.step) || k.step < 0 || k.step > n) {
        err(
          `${f}.step`,
          `must be a whole timestep from 0 to ${stepsOk ? `N = ${n}` : 'the number of steps'}, got ${describe(k.step)}`,
        );
      }
      vec2(`${f}.position`, k.position, LIMITS.maxCoordinate);
      if (k.velocity !== null && k.velocity !== undefined)
        vec2(`${f}.velocity`, k.velocity, LIMITS.maxCoordinate);
      num(`${f}.weight`, k.weight, 0, LIMITS.maxWeight, { minExclusive: true });
      if (k.pinned !== undefined && typeof k.pinned !== 'boolean')
        err(`${f}.pinned`, `must be true or false, got ${describe(k.pinned)}`);
      if (k.body !== undefined) {
        const bodies = bodyCount ?? 1e9;
        const system = typeof s.system === 'string' ? s.system : 'the system';
        if (typeof k.body !== 'number' || !Number.isInteger(k.body) || k.body < 0 || k.body >= bodies)
          err(
            `${f}.body`,
            bodyCount === null
              ? `must be a whole body index from 0, got ${describe(k.body)}`
              : `must be a whole body index from 0 to ${bodyCount - 1} (${system} has ${bodyCount} ${bodyCount === 1 ? 'body' : 'bodies'}), got ${describe(k.body)}`,
          );
      }
    });
  }

  if (!isRecord(s.optimizer))
    err(
      'optimizer',
      `must be an object {method, stepSize, momentum, maxIterations}, got ${describe(s.optimizer)}`,
    );
  else {
    unknownKeys('optimizer', s.optimizer, ['method', 'stepSize', 'momentum', 'maxIterations']);
    oneOf('optimizer.method', s.optimizer.method, OPTIMIZER_METHODS);
    num('optimizer.stepSize', s.optimizer.stepSize, 0, LIMITS.maxStepSize, { minExclusive: true });
    const beta = s.optimizer.momentum;
    if (typeof beta !== 'number' || !Number.isFinite(beta)) {
      err('optimizer.momentum', `must be a finite number, got ${describe(beta)}`);
    } else if (beta < 0 || beta >= 1)
      err('optimizer.momentum', `must be at least 0 and below 1, got ${beta}`);
    num('optimizer.maxIterations', s.optimizer.maxIterations, 1, LIMITS.maxIterations, { integer: true });
  }
  return errors.result();
}

/** The errors for one field path (and its sub-paths), for showing beside that field in the app. */
export function errorsFor(errors: readonly ValidationError[], field: string): ValidationError[] {
  return errors.filter(
    (e) => e.field === field || e.field.startsWith(`${field}.`) || e.field.startsWith(`${field}[`),
  );
}
