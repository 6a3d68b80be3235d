/**
 * Command-line parsing for the CLI: turns argv into a command and typed flag values, and applies the
 * scenario flags (--steps, --target, --keyframe, ...) on top of a scenario. Pure functions: every
 * problem is thrown as a `UsageError` carrying the one line the CLI prints, so run.ts can turn it into
 * exit code 2 without a stack trace. Ranges are not checked here: the core's validateScenario does
 * that, and run.ts names the flag that set the field it complains about.
 *
 * Systems: `--system ID` picks the system (its parameters start at their defaults when it changes),
 * `--param NAME=VALUE` sets one of its parameters (repeatable; a pair as X,Y), and a parameter whose
 * table row lists flags in `cliAliases` is set by those too (`aliasFlags`: the point mass's version-1
 * flags --gravity, --drag and --wind). No system's parameter is named here: the flags come from the
 * registered systems' tables when the command line is read (the CLI registers them all first).
 */
import type { Keyframe, ParamSpec, Scenario, System } from '../core/index.ts';
import {
  DECIMAL_PATTERN,
  SYSTEMS,
  defaultParams,
  parseDecimal,
  parseParamAssignment,
  systemById,
} from '../core/index.ts';

/** A bad command line or input file: `message` is the whole line printed after "error: ". */
export class UsageError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'UsageError';
  }
}

export const COMMANDS = ['table', 'solve', 'scenario', 'export', 'help'] as const;
export type Command = (typeof COMMANDS)[number];

/** Kinds of flag values, parsed strictly (no NaN, no Infinity, no trailing garbage). */
type FlagKind = 'number' | 'pair' | 'text' | 'keyframe' | 'param' | 'switch';

/** Every flag, with its kind, its value's placeholder for the usage text, and what it does. */
export const FLAGS = {
  preset: { kind: 'text', arg: 'ID', help: 'start from a preset (default lecture)' },
  scenario: { kind: 'text', arg: 'FILE', help: 'start from a scenario JSON file (flags override it)' },
  iterations: { kind: 'number', arg: 'N', help: 'updates to run: prints N+1 iterations, 0..N' },
  format: { kind: 'text', arg: 'F', help: 'table: csv|md|latex (csv); solve: text|json (text)' },
  digits: {
    kind: 'number',
    arg: 'D',
    help: 'table: significant digits 1..17 (default: md/latex 8, csv the shortest within 1e-12)',
  },
  system: { kind: 'text', arg: 'ID', help: 'the system simulated (default point-mass; see Systems below)' },
  param: {
    kind: 'param',
    arg: 'NAME=VALUE',
    help: "set one of the system's parameters (see Systems below; a pair as X,Y; repeatable)",
  },
  steps: { kind: 'number', arg: 'N', help: 'number of timesteps N' },
  dt: { kind: 'number', arg: 'S', help: 'timestep in s' },
  start: { kind: 'pair', arg: 'X,Y', help: 'start position in m' },
  initial: { kind: 'pair', arg: 'VX,VY', help: 'initial velocity in m/s (the initial guess)' },
  target: { kind: 'pair', arg: 'X,Y', help: "first keyframe's target position in m" },
  'target-step': { kind: 'number', arg: 'K', help: "first keyframe's timestep" },
  keyframe: {
    kind: 'keyframe',
    arg: 'K:X,Y[:VX,VY][:W]',
    help: 'a keyframe (repeatable; replaces the list)',
  },
  controls: { kind: 'text', arg: 'M', help: 'initial-velocity|forces|both' },
  effort: { kind: 'number', arg: 'L', help: 'effort weight lambda on sum |a_i|^2' },
  optimizer: { kind: 'text', arg: 'M', help: 'gd|gd-line-search|momentum|adam|gauss-newton|lbfgs' },
  'step-size': { kind: 'number', arg: 'ETA', help: 'optimizer step size' },
  momentum: { kind: 'number', arg: 'B', help: 'momentum coefficient in [0, 1)' },
  'max-iterations': {
    kind: 'number',
    arg: 'N',
    help: "the scenario's iteration limit (solve's default run length)",
  },
  gradient: { kind: 'text', arg: 'M', help: 'forward|adjoint|fd|auto' },
  'density-out': {
    kind: 'text',
    arg: 'DIR',
    help: 'solve: write the density at the start and at each keyframe, and each target, as PGM images in DIR (the smoke)',
  },
  help: { kind: 'switch', arg: '', help: 'print this help' },
} as const satisfies Record<string, { kind: FlagKind; arg: string; help: string }>;

export type FlagName = keyof typeof FLAGS;

/** A flag a parameter table declares (ParamSpec.cliAliases): `--NAME V` is `--param PARAM=V`. */
export interface AliasFlag {
  readonly name: string;
  readonly kind: 'number' | 'pair';
  /** Its value's placeholder for the usage text, from the parameter's symbol ('Gravity g': G). */
  readonly arg: string;
  readonly help: string;
}

/** The placeholder of a parameter's value: its label's one-letter symbol, upper-cased ('Wind w': WX,WY). */
function aliasArg(q: ParamSpec): string {
  const symbol = /\s(\p{L})$/u.exec(q.label)?.[1]?.toUpperCase() ?? (q.kind === 'pair' ? '' : 'V');
  return q.kind === 'pair' ? `${symbol}X,${symbol}Y` : symbol;
}

/**
 * The alias flags of every registered system's parameter table (a number or a pair parameter whose
 * row lists them in cliAliases), each once, in the systems' menu order; a name the CLI's own flags
 * take is not an alias.
 */
export function aliasFlags(): AliasFlag[] {
  const out = new Map<string, { q: ParamSpec; systems: string[] }>();
  for (const system of SYSTEMS)
    for (const q of system.params)
      for (const name of q.cliAliases ?? []) {
        if (isFlagName(name) || (q.kind !== 'number' && q.kind !== 'pair')) continue;
        const seen = out.get(name);
        if (seen) seen.systems.push(system.id);
        else out.set(name, { q, systems: [system.id] });
      }
  return [...out].map(([name, { q, systems }]) => {
    const arg = aliasArg(q);
    const kind = q.kind === 'pair' ? 'pair' : 'number';
    const unit = q.unit === '' ? '' : ` in ${q.unit}`;
    return {
      name,
      kind,
      arg,
      help: `the same as --param ${q.name}=${arg} (${q.label}${unit}; ${systems.join(', ')})`,
    };
  });
}

/** A parsed --keyframe value (velocity and weight optional). */
export interface KeyframeFlag {
  step: number;
  position: [number, number];
  velocity: [number, number] | null;
  weight: number;
}

export interface ParsedArgs {
  command: Command | null;
  /** Last value of each single-valued flag, as given (parsed by kind). */
  numbers: Partial<Record<FlagName, number>>;
  pairs: Partial<Record<FlagName, [number, number]>>;
  texts: Partial<Record<FlagName, string>>;
  keyframes: KeyframeFlag[];
  /** The --param assignments NAME=VALUE, in order (read against the system in applyFlags). */
  params: string[];
  /** The alias flags given (aliasFlags), each with its last value (set on the system in applyFlags). */
  aliases: Map<string, number | [number, number]>;
  help: boolean;
  /** Flags given, in order (for naming the flag behind a field error): FLAGS' names and aliases. */
  given: Set<string>;
}

/** Parses one number strictly (the core's parseDecimal: no hex, NaN, Infinity); `what` names it in the error. */
export function parseNumber(text: string, what: string): number {
  const v = parseDecimal(text);
  if (v === null) {
    const finiteLooking = DECIMAL_PATTERN.test(text.trim()); // e.g. 1e999: a number, but not finite
    throw new UsageError(
      `${what} must be a ${finiteLooking ? 'finite number' : 'number'}, got ${JSON.stringify(text)}`,
    );
  }
  return v;
}

/** Parses "x,y" into a pair. */
export function parsePair(text: string, what: string, shape = 'X,Y'): [number, number] {
  const parts = text.split(',');
  if (parts.length !== 2)
    throw new UsageError(`${what} must be two numbers ${shape}, got ${JSON.stringify(text)}`);
  return [
    parseNumber(parts[0]!, `${what} (first number)`),
    parseNumber(parts[1]!, `${what} (second number)`),
  ];
}

/**
 * Parses "k:x,y[:vx,vy][:weight]": a part with a comma after the position is the target velocity, a
 * plain number is the weight (so "9:16,0:2" has weight 2, "9:16,0:0,0" a target velocity of zero).
 */
export function parseKeyframe(text: string): KeyframeFlag {
  const shape = 'K:X,Y[:VX,VY][:WEIGHT]';
  const bad = (): UsageError =>
    new UsageError(`--keyframe must look like ${shape}, got ${JSON.stringify(text)}`);
  const parts = text.split(':');
  if (parts.length < 2 || parts.length > 4) throw bad();
  const step = parseNumber(parts[0]!, '--keyframe step');
  const position = parsePair(parts[1]!, '--keyframe position');
  let velocity: [number, number] | null = null;
  let weight = 1;
  const rest = parts.slice(2);
  if (rest.length === 2) {
    if (!rest[0]!.includes(',') || rest[1]!.includes(',')) throw bad();
    velocity = parsePair(rest[0]!, '--keyframe velocity', 'VX,VY');
    weight = parseNumber(rest[1]!, '--keyframe weight');
  } else if (rest.length === 1) {
    if (rest[0]!.includes(',')) velocity = parsePair(rest[0]!, '--keyframe velocity', 'VX,VY');
    else weight = parseNumber(rest[0]!, '--keyframe weight');
  }
  return { step, position, velocity, weight };
}

const isFlagName = (name: string): name is FlagName => Object.hasOwn(FLAGS, name);

/** Splits argv into the command and its flags (`--name value` or `--name=value`; `-h` is --help). */
export function parseArgs(argv: readonly string[]): ParsedArgs {
  const out: ParsedArgs = {
    command: null,
    numbers: {},
    pairs: {},
    texts: {},
    keyframes: [],
    params: [],
    aliases: new Map(),
    help: false,
    given: new Set(),
  };
  const aliases = new Map(aliasFlags().map((f) => [f.name, f]));
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i]!;
    if (arg === '-h' || arg === '--help') {
      out.help = true;
      continue;
    }
    if (!arg.startsWith('--')) {
      if (out.command !== null)
        throw new UsageError(`unexpected argument ${JSON.stringify(arg)} (the command is ${out.command})`);
      if (!(COMMANDS as readonly string[]).includes(arg))
        throw new UsageError(`unknown command ${JSON.stringify(arg)} (commands: ${COMMANDS.join(', ')})`);
      out.command = arg as Command;
      continue;
    }
    const eq = arg.indexOf('=');
    const name = eq >= 0 ? arg.slice(2, eq) : arg.slice(2);
    const alias = aliases.get(name);
    if (alias !== undefined) {
      const value = eq >= 0 ? arg.slice(eq + 1) : argv[++i];
      if (value === undefined) throw new UsageError(`--${name} needs a value (${alias.arg})`);
      out.given.add(name);
      out.aliases.set(
        name,
        alias.kind === 'pair' ? parsePair(value, `--${name}`, alias.arg) : parseNumber(value, `--${name}`),
      );
      continue;
    }
    if (!isFlagName(name)) throw new UsageError(`unknown flag --${name} (see --help)`);
    const spec = FLAGS[name];
    if (spec.kind === 'switch') {
      if (eq >= 0) throw new UsageError(`--${name} takes no value`);
      out.help = true;
      continue;
    }
    let value: string;
    if (eq >= 0) value = arg.slice(eq + 1);
    else {
      const next = argv[i + 1];
      if (next === undefined) throw new UsageError(`--${name} needs a value (${spec.arg})`);
      value = next;
      i++;
    }
    out.given.add(name);
    const what = `--${name}`;
    switch (spec.kind) {
      case 'number':
        out.numbers[name] = parseNumber(value, what);
        break;
      case 'pair':
        out.pairs[name] = parsePair(value, what, spec.arg);
        break;
      case 'text':
        out.texts[name] = value;
        break;
      case 'keyframe':
        out.keyframes.push(parseKeyframe(value));
        break;
      case 'param':
        out.params.push(value);
        break;
    }
  }
  return out;
}

/** Which flag sets a scenario field (for naming the flag when the core rejects the field). */
const FIELD_FLAGS: [string, FlagName][] = [
  ['system', 'system'],
  ['steps', 'steps'],
  ['dt', 'dt'],
  ['params', 'param'],
  ['params', 'system'],
  ['start.position', 'start'],
  ['start.velocity', 'initial'],
  ['controls', 'controls'],
  ['effort', 'effort'],
  ['gradient', 'gradient'],
  ['optimizer.method', 'optimizer'],
  ['optimizer.stepSize', 'step-size'],
  ['optimizer.momentum', 'momentum'],
  ['optimizer.maxIterations', 'max-iterations'],
  ['keyframes[0].position', 'target'],
  ['keyframes[0].step', 'target-step'],
  ['keyframes', 'keyframe'],
];

/** The parameter an alias flag sets on `system`: the row listing it in cliAliases, else one of that name. */
function aliasTarget(system: System, flag: string): ParamSpec | undefined {
  return (
    system.params.find((q) => q.cliAliases?.includes(flag) === true) ??
    system.params.find((q) => q.name === flag && q.kind !== 'choice')
  );
}

/** The flag given on this command line that set `field`, if any (an alias flag before --param). */
export function flagForField(field: string, given: ReadonlySet<string>): string | null {
  const param = /^params\.([^.[]+)/.exec(field)?.[1];
  if (param !== undefined)
    for (const flag of given)
      if (SYSTEMS.some((system) => aliasTarget(system, flag)?.name === param) && !isFlagName(flag))
        return flag;
  for (const [prefix, flag] of FIELD_FLAGS) {
    const matches = field === prefix || field.startsWith(`${prefix}[`) || field.startsWith(`${prefix}.`);
    if (matches && given.has(flag)) return flag;
  }
  return null;
}

/**
 * Applies the scenario flags to a copy of `base` (which is not modified). --keyframe replaces the
 * keyframe list; then --target and --target-step modify the first keyframe. Values are not
 * range-checked here (validateScenario does it).
 */
export function applyFlags(base: Scenario, a: ParsedArgs): Scenario {
  const s = JSON.parse(JSON.stringify(base)) as Scenario;
  const n = a.numbers;
  const p = a.pairs;
  const t = a.texts;
  applySystemFlags(s, a);
  if (n.steps !== undefined) s.steps = n.steps;
  if (n.dt !== undefined) s.dt = n.dt;
  if (p.start !== undefined) s.start.position = p.start;
  if (p.initial !== undefined) s.start.velocity = p.initial;
  if (t.controls !== undefined) s.controls = t.controls;
  if (n.effort !== undefined) s.effort = n.effort;
  if (t.gradient !== undefined) s.gradient = t.gradient as Scenario['gradient'];
  if (t.optimizer !== undefined) s.optimizer.method = t.optimizer as Scenario['optimizer']['method'];
  if (n['step-size'] !== undefined) s.optimizer.stepSize = n['step-size'];
  if (n.momentum !== undefined) s.optimizer.momentum = n.momentum;
  if (n['max-iterations'] !== undefined) s.optimizer.maxIterations = n['max-iterations'];
  if (a.keyframes.length > 0) {
    s.keyframes = a.keyframes.map((k): Keyframe => ({
      step: k.step,
      position: [...k.position],
      velocity: k.velocity === null ? null : [...k.velocity],
      weight: k.weight,
    }));
  }
  const first = s.keyframes[0];
  if (first !== undefined) {
    if (p.target !== undefined) first.position = p.target;
    if (n['target-step'] !== undefined) first.step = n['target-step'];
  }
  return s;
}

/**
 * --system, then the alias flags (aliasFlags: a parameter whose table row lists the flag in
 * cliAliases, else one of that name), then each --param in order. A changed system starts from its
 * own defaults. An unknown system is left for validation to name (with the list of known ones).
 */
function applySystemFlags(s: Scenario, a: ParsedArgs): void {
  const id = a.texts.system;
  if (id !== undefined && id !== s.system) {
    s.system = id;
    const chosen = systemById(id);
    if (chosen !== undefined) {
      s.params = defaultParams(chosen);
      if (!chosen.controlModes.some((m) => m.id === s.controls)) s.controls = chosen.controlModes[0]!.id;
    }
  }
  const system = systemById(s.system);
  if (system === undefined) return;
  for (const [flag, value] of a.aliases) {
    const spec = aliasTarget(system, flag);
    if (spec === undefined)
      throw new UsageError(
        `--${flag}: the system ${system.id} has no such parameter (its parameters: ${system.params.map((q) => q.name).join(', ') || 'none'}; set them with --param NAME=VALUE)`,
      );
    s.params[spec.name] = value;
  }
  for (const text of a.params) {
    const r = parseParamAssignment(system, text);
    if (!r.ok) throw new UsageError(`--param ${r.message}`);
    s.params[r.name] = r.value;
  }
}
