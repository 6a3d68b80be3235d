/**
 * The CLI as a pure function: `run(argv, io)` parses the command line, builds the scenario (preset or
 * file, then flags), runs the core and writes the result to io.stdout; it returns the exit code.
 * No process, no globals, so the tests call it in-process; main.ts wires it to the real streams.
 *
 *   table     the lecture's table (forward sensitivities per timestep), one block per iteration, csv|md
 *   solve     the optimization run, text or one JSON object {scenario, iterations, stop}
 *   scenario  the resulting scenario as JSON (the file format of --scenario and of the app's export)
 *
 * Exit codes: 0 done, 2 bad input (one line on stderr: "error: ..."), 1 a failure inside the core
 * (also one line). stdout carries only the requested output.
 */
import type { Optimizer, Scenario, StopReason, TableBlock, ValidationError } from '../core/index.ts';
import {
  LIMITS,
  MAX_JSON_DEPTH,
  PRESETS,
  SYSTEMS,
  allowedText,
  compileModel,
  Problem,
  clipText,
  contactCapNote,
  controlCount,
  formatBytes,
  formatBytesOver,
  keyframeWarnings,
  jsonTooDeep,
  createOptimizer,
  norm2,
  MAX_DIGITS,
  cellFormat,
  formatSignificant,
  formatTableCsv,
  formatTableLatex,
  formatTableMarkdown,
  defaultScenario,
  parseScenario,
  presetById,
  simulate,
  systemById,
  tableBlock,
  validateProblem,
} from '../core/index.ts';
import { join } from 'node:path';
import type { FlagName, ParsedArgs } from './args.ts';
import { FLAGS, UsageError, aliasFlags, applyFlags, flagForField, parseArgs } from './args.ts';
import { densityImages, densityImagesProblem } from './densityImages.ts';

export interface CliIo {
  stdout: (text: string) => void;
  stderr: (text: string) => void;
  /** Reads a UTF-8 text file; throws (with a Node-style `code`, e.g. ENOENT) when it cannot. */
  readFile: (path: string) => string;
  /** The file's size in bytes, asked before reading it (so a huge file is refused unread). */
  fileSize?: (path: string) => number;
  /** Writes a binary file, making its directory first; throws (with a Node-style `code`) when it cannot. */
  writeFile?: (path: string, bytes: Uint8Array) => void;
}

/** Default number of updates of `table`: the lecture's table shows iterations 0..6. */
export const DEFAULT_TABLE_ITERATIONS = 6;

/**
 * Most numbers in one table: it holds (N+1) x nx x (controls + 1) cells (nx = 4 for the point mass), so per-step forces over many
 * steps would print gigabytes; beyond this the CLI refuses and says why.
 */
export const MAX_TABLE_CELLS = 5e6;
/** Most numbers in solve's JSON output (about 100 MB of text). */
export const MAX_JSON_NUMBERS = 5e6;

/** One record of `solve --format json`. */
export interface IterationRecord {
  iteration: number;
  controls: number[];
  objective: number;
  gradient: number[];
  /** States x_0..x_N, each its nx components (the point mass: [x, y, xdot, ydot]). */
  trajectory: number[][];
  /** What this iteration spent since the previous record (iteration 0: evaluating the initial guess). */
  evaluations: EvaluationCounts;
}

/**
 * Work, as the problem counted it (Problem.objectiveEvaluations ...): `objective` every evaluation of
 * phi, with or without a gradient (SciPy's nfev), `gradient` those that also computed dphi/du (njev),
 * `jacobianProducts` the products J v and J^T w (Gauss-Newton's CG, the compromise test).
 */
export interface EvaluationCounts {
  objective: number;
  gradient: number;
  jacobianProducts: number;
}

export interface SolveOutput {
  scenario: Scenario;
  iterations: IterationRecord[];
  /**
   * `evaluations`: the run's total, the per-iteration counts plus what was spent after the last
   * recorded iteration (a search that found no lower phi, the compromise test).
   */
  stop: { reason: StopReason; detail: string; iterations: number; evaluations: EvaluationCounts };
  /** What the final iterate's run must tell beside its numbers (e.g. the contacts-per-step cap). */
  notes: string[];
}

/** One row of solve's text output: what it prints, not the whole iterate. */
interface SummaryRow {
  iteration: number;
  objective: number;
  gradientNorm: number;
  /** The first few controls, and how many there are. */
  controlsHead: number[];
  controlCount: number;
}

/** What solve's text output needs: the first and last rows and the final keyframe positions. */
interface SolveSummary {
  scenario: Scenario;
  first: SummaryRow[];
  last: SummaryRow[];
  total: number;
  /** Position [x, y] at each keyframe's step for the final controls (a system of bodies). */
  reached: [number, number][];
  /**
   * A field system (the smoke): each keyframe's mismatch for the final controls (Problem.keyframeErrors,
   * the RMS density difference), or null for a system of bodies.
   */
  mismatch: number[] | null;
  stop: { reason: StopReason; detail: string; iterations: number; evaluations: EvaluationCounts };
  notes: string[];
}

export function usage(): string {
  const line = (name: string, spec: { arg: string; help: string }): string =>
    `${`  --${name}${spec.arg === '' ? '' : ` ${spec.arg}`}`.padEnd(34)}${spec.help}`;
  // The systems' alias flags (their tables' cliAliases) right after --param, which they stand for.
  const flagLines = (Object.keys(FLAGS) as FlagName[]).flatMap((name) => [
    line(name, FLAGS[name]),
    ...(name === 'param' ? aliasFlags().map((f) => line(f.name, f)) : []),
  ]);
  return [
    'Spacetime control CLI: gradient-based control of a 2D point mass (the lecture example and beyond).',
    '',
    'Usage: npm run -s cli -- <command> [flags]',
    '',
    'Commands:',
    '  table      the lecture table per iteration: states and sensitivities by timestep (--format csv|md|latex)',
    '  solve      run the optimizer; --format text (default) or json: {scenario, iterations, stop}',
    '  scenario   print the scenario as JSON (the --scenario file format); "export" is the same',
    '  help       print this help',
    '',
    'Flags:',
    ...flagLines,
    '',
    `Presets: ${PRESETS.map((p) => p.id).join(', ')}`,
    '',
    'Systems (--system ID) and their parameters (--param NAME=VALUE):',
    ...SYSTEMS.flatMap((sys) => [
      `  ${sys.id}: ${sys.describe}`,
      ...sys.params.map(
        (q) =>
          `    ${q.name.padEnd(12)}${q.unit === '' ? '' : `${q.unit}, `}${allowedText(q).replace(/`/g, '')}, default ${JSON.stringify(q.default)}: ${q.describe}${q.cliAliases?.length ? ` (also --${q.cliAliases.join(', --')})` : ''}`,
      ),
    ]),
    '',
    // The examples are the lecture's (the default system's), as a user starts.
    'Examples:',
    '  npm run -s cli -- table --preset lecture --iterations 6 --format csv',
    '  npm run -s cli -- solve --preset lecture --iterations 6 --format json',
    '  npm run -s cli -- solve --controls both --effort 0.01 --keyframe 5:8,20 --keyframe 9:16,0:0,0:2',
    '  npm run -s cli -- solve --system point-mass --param gravity=1.62 --param wind=-3,0 --optimizer gauss-newton',
    '',
  ].join('\n');
}

/** Turns a field error of the core into the CLI's line, naming the flag that set the field. */
function fieldError(
  errors: readonly ValidationError[],
  given: ReadonlySet<string>,
  source: string,
): UsageError {
  const e = errors[0]!;
  const flag = flagForField(e.field, given);
  // A long list is truncated by the core: its last entry counts the problems it did not list.
  const total = errors.reduce((n, x) => n + (x.omitted ?? 1), 0);
  const more = total > 1 ? ` (and ${(total - 1).toLocaleString('en-US')} more)` : '';
  const where = flag !== null ? `--${flag} (${e.field})` : source === '' ? e.field : `${source}: ${e.field}`;
  return new UsageError(`${where} ${e.message}${more}${keyframeHint(e.field, given)}`);
}

/**
 * What to do when --steps left a keyframe of the preset or file beyond the new N (the lecture's
 * keyframe is at step 9, so `--steps 5` alone cannot work): move it or give new keyframes.
 */
function keyframeHint(field: string, given: ReadonlySet<string>): string {
  if (!/^keyframes\[\d+\]\.step$/.test(field) || !given.has('steps')) return '';
  if (given.has('keyframe') || given.has('target-step')) return '';
  return '; --steps does not move keyframes: add --target-step K (K at most the new N) for the first one, or give them with --keyframe K:X,Y';
}

function tooLarge(path: string, bytes: number): UsageError {
  return new UsageError(
    `--scenario: ${JSON.stringify(path)} is ${formatBytesOver(bytes, LIMITS.maxScenarioBytes)}; a scenario file may be at most ${formatBytes(LIMITS.maxScenarioBytes)} (a real one is a few kB)`,
  );
}

function readScenarioFile(path: string, io: CliIo): Scenario {
  let text: string;
  try {
    // The app's limits: a file over LIMITS.maxScenarioBytes is refused before it is read or parsed.
    const size = io.fileSize?.(path);
    if (size !== undefined && size > LIMITS.maxScenarioBytes) throw tooLarge(path, size);
    text = io.readFile(path);
  } catch (err) {
    const code = (err as { code?: unknown }).code;
    const why =
      code === 'ENOENT'
        ? 'no such file'
        : code === 'EISDIR'
          ? 'it is a directory'
          : code === 'EACCES'
            ? 'permission denied'
            : oneLine(err);
    if (err instanceof UsageError) throw err;
    throw new UsageError(`--scenario: cannot read ${JSON.stringify(path)}: ${why}`);
  }
  // (Without fileSize, or when the file grew: its length in UTF-16 units is at most its size in bytes.)
  if (text.length > LIMITS.maxScenarioBytes) throw tooLarge(path, text.length);
  if (jsonTooDeep(text))
    throw new UsageError(
      `--scenario: ${JSON.stringify(path)} nests lists or objects deeper than ${MAX_JSON_DEPTH} levels; a scenario needs 3`,
    );
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (err) {
    throw new UsageError(
      `--scenario: ${JSON.stringify(path)} is not valid JSON: ${clipText(oneLine(err), 200)}`,
    );
  }
  const parsed = parseScenario(data);
  if (!parsed.ok) throw fieldError(parsed.errors, new Set(), `--scenario ${path}`);
  return parsed.scenario;
}

/** The scenario of a command line: preset or file, then the flags, validated (as a problem). */
export function scenarioFromArgs(a: ParsedArgs, io: CliIo): Scenario {
  if (a.texts.preset !== undefined && a.texts.scenario !== undefined)
    throw new UsageError('give --preset or --scenario, not both');
  let base: Scenario;
  if (a.texts.scenario !== undefined) base = readScenarioFile(a.texts.scenario, io);
  else if (a.texts.preset !== undefined) {
    const preset = presetById(a.texts.preset);
    if (preset === undefined)
      throw new UsageError(
        `--preset: unknown preset ${JSON.stringify(a.texts.preset)} (presets: ${PRESETS.map((p) => p.id).join(', ')})`,
      );
    base = preset.scenario();
  } else {
    // `--system ID` alone starts where the app's system menu does: the system's first preset (a
    // system without presets: the lecture's settings with its defaults, applyFlags).
    const first = a.texts.system !== undefined ? systemById(a.texts.system)?.presets?.[0] : undefined;
    base = first !== undefined ? first.scenario() : defaultScenario();
  }
  const s = applyFlags(base, a);
  // Round-trip through the file parser so flags get exactly the file's checks, then the cost checks.
  const parsed = parseScenario(s);
  if (!parsed.ok) throw fieldError(parsed.errors, a.given, '');
  const costErrors = validateProblem(parsed.scenario);
  if (costErrors.length > 0) throw fieldError(costErrors, a.given, '');
  return parsed.scenario;
}

/** Before a run: the system's stability warning on stderr ("warning: ..."), where the flags were given. */
function warnBeforeRun(s: Scenario, io: CliIo): void {
  const warning = systemById(s.system)?.stabilityWarning?.(s.params, s.dt) ?? null;
  if (warning !== null)
    io.stderr(`warning: ${warning.message} (${warning.remedies.map((r) => remedyFlags(r)).join(', or ')})\n`);
  for (const w of keyframeWarnings(s)) io.stderr(`warning: ${w.field}: ${w.message}\n`);
}

/** A remedy as the flags that apply it. */
function remedyFlags(r: { params?: Record<string, unknown>; dt?: number }): string {
  const flags = Object.entries(r.params ?? {}).map(([k, v]) => `--param ${k}=${String(v)}`);
  if (r.dt !== undefined) flags.push(`--dt ${r.dt}`);
  return flags.join(' ');
}

function iterationCount(a: ParsedArgs, fallback: number): number {
  const n = a.numbers.iterations ?? fallback;
  if (!Number.isInteger(n) || n < 0 || n > LIMITS.maxIterations)
    throw new UsageError(`--iterations must be a whole number from 0 to ${LIMITS.maxIterations}, got ${n}`);
  return n;
}

function format(a: ParsedArgs, allowed: readonly string[], command: string): string {
  const f = a.texts.format ?? allowed[0]!;
  if (!allowed.includes(f))
    throw new UsageError(
      `--format for ${command} must be one of ${allowed.join(', ')}, got ${JSON.stringify(f)}`,
    );
  return f;
}

/**
 * Runs up to `updates` optimizer updates from the scenario's initial guess and calls `record` with
 * iteration 0 and every iteration after it (the optimizer's live buffers: copy what you keep).
 */
function optimize(
  problem: Problem,
  s: Scenario,
  updates: number,
  record: (o: Optimizer) => void,
): { reason: StopReason; detail: string; iterations: number } {
  const optimizer = createOptimizer(problem, problem.initialControls(), {
    ...s.optimizer,
    maxIterations: Math.max(1, updates),
  });
  record(optimizer);
  while (optimizer.stopReason === null && optimizer.iteration < updates) {
    const before = optimizer.iteration;
    optimizer.step();
    if (optimizer.iteration !== before) record(optimizer);
  }
  if (optimizer.stopReason === null)
    return {
      reason: 'iteration-limit',
      detail: `made the ${updates} updates asked for`,
      iterations: updates,
    };
  return { reason: optimizer.stopReason, detail: optimizer.stopDetail, iterations: optimizer.iteration };
}

/** --digits: significant digits of table cells, or null for the format's default rule. */
function digitsOf(a: ParsedArgs): number | null {
  const d = a.numbers.digits;
  if (d === undefined) return null;
  if (!Number.isInteger(d) || d < 1 || d > MAX_DIGITS)
    throw new UsageError(`--digits must be a whole number from 1 to ${MAX_DIGITS}, got ${d}`);
  return d;
}

function tableCommand(a: ParsedArgs, io: CliIo): void {
  const fmt = format(a, ['csv', 'md', 'latex'], 'table');
  const num = cellFormat(fmt === 'csv' ? 'csv' : fmt === 'md' ? 'md' : 'latex', digitsOf(a));
  const s = scenarioFromArgs(a, io);
  const updates = iterationCount(a, DEFAULT_TABLE_ITERATIONS);
  warnBeforeRun(s, io);
  const problem = new Problem(s);
  const nx = problem.model.nx;
  const cells = (s.steps + 1) * nx * (problem.nu + 1);
  if (cells > MAX_TABLE_CELLS)
    throw new UsageError(
      `table: (steps + 1) x ${nx} x (controls + 1) = ${cells.toExponential(2)} cells exceeds ${MAX_TABLE_CELLS.toExponential(0)}; use fewer --steps or --controls initial-velocity`,
    );
  const iterates: { iteration: number; u: Float64Array }[] = [];
  optimize(problem, s, updates, (o) => iterates.push({ iteration: o.iteration, u: Float64Array.from(o.u) }));
  // A separate problem for the table, so the optimizer's buffers are never disturbed.
  const tableProblem = new Problem(s);
  const blocks: TableBlock[] = iterates.map((it) => tableBlock(tableProblem, it.u, it.iteration));
  io.stdout(
    fmt === 'csv'
      ? formatTableCsv(blocks, num)
      : fmt === 'md'
        ? formatTableMarkdown(blocks, num)
        : formatTableLatex(blocks, num),
  );
}

/**
 * The notes of the trajectory `problem` simulated last (its final iterate's): the system's warning
 * that its time discretization is unstable with these settings, and the contacts-per-step cap.
 */
function trajectoryNotes(problem: Problem, s: Scenario): string[] {
  const notes: string[] = [];
  const warning = systemById(s.system)?.stabilityWarning?.(s.params, s.dt) ?? null;
  if (warning !== null) notes.push(warning.message);
  const contacts =
    problem.model.contacts?.(
      problem.x,
      problem.inputs,
      problem.inputOffset,
      problem.inputStride,
      problem.steps,
    ) ?? [];
  const cap = contactCapNote(contacts);
  if (cap !== null) notes.push(cap);
  return notes;
}

/**
 * What a solve hands over besides its output: the problem and trajectory (stride nx) of its final
 * iterate, for --density-out.
 */
export type FinalTrajectory = (problem: Problem, x: Float64Array) => void;

/** Runs `solve` and returns its output object (used by the json and text formats and by tests). */
export function solveScenario(s: Scenario, updates: number, final?: FinalTrajectory): SolveOutput {
  const problem = new Problem(s);
  const kept: {
    iteration: number;
    u: Float64Array;
    objective: number;
    gradient: Float64Array;
    evaluations: EvaluationCounts;
  }[] = [];
  let counted: EvaluationCounts = { objective: 0, gradient: 0, jacobianProducts: 0 };
  /** The problem's counts since the last call. */
  const spent = (): EvaluationCounts => {
    const now = {
      objective: problem.objectiveEvaluations,
      gradient: problem.gradientEvaluations,
      jacobianProducts: problem.jacobianProducts,
    };
    const d = {
      objective: now.objective - counted.objective,
      gradient: now.gradient - counted.gradient,
      jacobianProducts: now.jacobianProducts - counted.jacobianProducts,
    };
    counted = now;
    return d;
  };
  const run = optimize(problem, s, updates, (o) =>
    kept.push({
      iteration: o.iteration,
      u: Float64Array.from(o.u),
      objective: o.objective,
      gradient: Float64Array.from(o.gradient),
      evaluations: spent(),
    }),
  );
  spent();
  const stop = { ...run, evaluations: { ...counted } };
  // Trajectories are re-simulated from each iterate's controls on a problem of their own, so they
  // are exactly the states of the recorded controls whatever the optimizer evaluated last.
  const sim = new Problem(s);
  const iterations = kept.map((k): IterationRecord => {
    const x = simulate(sim, k.u);
    const nx = sim.model.nx;
    const trajectory: IterationRecord['trajectory'] = [];
    for (let i = 0; i <= s.steps; i++) trajectory.push(Array.from(x.subarray(nx * i, nx * i + nx)));
    return {
      iteration: k.iteration,
      controls: Array.from(k.u),
      objective: k.objective,
      gradient: Array.from(k.gradient),
      trajectory,
      evaluations: k.evaluations,
    };
  });
  final?.(sim, simulate(sim, kept[kept.length - 1]!.u));
  return { scenario: canonicalScenario(s), iterations, stop, notes: trajectoryNotes(sim, s) };
}

/** Most iteration rows in solve's text output. */
const TEXT_ROWS = 20;

/**
 * Runs `solve` keeping only what the text output shows (memory O(controls), whatever the number of
 * iterations): the first and last TEXT_ROWS / 2 rows and the final keyframe positions.
 */
export function solveSummary(s: Scenario, updates: number, final?: FinalTrajectory): SolveSummary {
  const problem = new Problem(s);
  const half = TEXT_ROWS / 2;
  const first: SummaryRow[] = [];
  const last: SummaryRow[] = [];
  let total = 0;
  let finalU = problem.initialControls();
  const run = optimize(problem, s, updates, (o) => {
    const row: SummaryRow = {
      iteration: o.iteration,
      objective: o.objective,
      gradientNorm: norm2(o.gradient),
      controlsHead: Array.from(o.u.subarray(0, 4)),
      controlCount: o.u.length,
    };
    total++;
    if (first.length < half) first.push(row);
    else {
      last.push(row);
      if (last.length > half) last.shift();
    }
    finalU = o.u;
  });
  const stop = {
    ...run,
    evaluations: {
      objective: problem.objectiveEvaluations,
      gradient: problem.gradientEvaluations,
      jacobianProducts: problem.jacobianProducts,
    },
  };
  const x = simulate(problem, finalU);
  // Each keyframe's body's position at its step (the objective knows which state components those are).
  const { objective } = problem;
  const nx = problem.model.nx;
  const reached = s.keyframes.map((k, q): [number, number] => [
    x[nx * k.step + objective.stateIndex[4 * q]!]!,
    x[nx * k.step + objective.stateIndex[4 * q + 1]!]!,
  ]);
  const mismatch = problem.model.field !== undefined ? Array.from(problem.keyframeErrors()) : null;
  final?.(problem, x);
  return {
    scenario: canonicalScenario(s),
    first,
    last,
    total,
    reached,
    mismatch,
    stop,
    notes: trajectoryNotes(problem, s),
  };
}

/** solve's text columns: 8 significant digits (the handouts' rule, numberFormat.ts). */
const g8 = (v: number): string => formatSignificant(v, 8);

function solveText(out: SolveSummary): string {
  const s = out.scenario;
  const lines = [
    `${s.name}: ${s.steps} steps of ${s.dt} s, controls ${s.controls}, optimizer ${s.optimizer.method} (step ${s.optimizer.stepSize}), gradient ${s.gradient}`,
    `${'iteration'.padStart(9)}  ${'objective'.padStart(16)}  ${'|gradient|'.padStart(16)}  controls`,
  ];
  const row = (r: SummaryRow): string => {
    const shown = r.controlsHead.map(g8).join(', ') + (r.controlCount > 4 ? ', ...' : '');
    return `${String(r.iteration).padStart(9)}  ${g8(r.objective).padStart(16)}  ${g8(r.gradientNorm).padStart(16)}  (${shown})`;
  };
  for (const r of out.first) lines.push(row(r));
  const hidden = out.total - out.first.length - out.last.length;
  if (hidden > 0) lines.push(`${'...'.padStart(9)}  (${hidden} iterations not shown; --format json has all)`);
  for (const r of out.last) lines.push(row(r));
  for (const [i, k] of s.keyframes.entries()) {
    const p = out.reached[i]!;
    const m = out.mismatch?.[i];
    lines.push(
      m !== undefined
        ? `keyframe ${i} at step ${k.step}: target ${k.shape ?? 'puff'} at (${k.position.join(', ')}), RMS density mismatch ${g8(m)}`
        : `keyframe ${i} at step ${k.step}: target (${k.position.join(', ')}), reached (${g8(p[0])}, ${g8(p[1])})`,
    );
  }
  lines.push(`stop (${out.stop.reason}, ${out.stop.iterations} iterations): ${out.stop.detail}`);
  const e = out.stop.evaluations;
  lines.push(
    `work: ${e.objective} objective evaluations, ${e.gradient} of them with the gradient` +
      (e.jacobianProducts > 0 ? `, ${e.jacobianProducts} Jacobian products` : ''),
  );
  for (const note of out.notes) lines.push(`note: ${note}`);
  return lines.join('\n') + '\n';
}

/**
 * --density-out DIR: refused before the run when the system has no field or the CLI cannot write
 * files; else the writer that solve calls with its final trajectory (densityImages.ts).
 */
function densityOut(a: ParsedArgs, s: Scenario, io: CliIo): FinalTrajectory | undefined {
  const dir = a.texts['density-out'];
  if (dir === undefined) return undefined;
  if (dir.trim() === '') throw new UsageError('--density-out needs a directory, got ""');
  const writeFile = io.writeFile;
  if (writeFile === undefined) throw new UsageError('--density-out: this CLI cannot write files');
  const why = densityImagesProblem(new Problem(s));
  if (why !== null) throw new UsageError(why);
  return (problem, x) => {
    const files = densityImages(problem, x);
    for (const f of files) {
      const path = join(dir, f.name);
      try {
        writeFile(path, f.bytes);
      } catch (err) {
        const code = (err as { code?: unknown }).code;
        const reason =
          code === 'EACCES'
            ? 'permission denied'
            : code === 'ENOTDIR'
              ? 'a part of it is a file'
              : oneLine(err);
        throw new UsageError(`--density-out: cannot write ${JSON.stringify(path)}: ${reason}`);
      }
    }
    io.stderr(`density images: ${files.map((f) => join(dir, f.name)).join(', ')}\n`);
  };
}

function solveCommand(a: ParsedArgs, io: CliIo): void {
  const fmt = format(a, ['text', 'json'], 'solve');
  const s = scenarioFromArgs(a, io);
  const updates = iterationCount(a, s.optimizer.maxIterations);
  const images = densityOut(a, s, io);
  warnBeforeRun(s, io);
  if (fmt === 'json') {
    // Every record holds the whole trajectory and the controls: refuse output no one can read.
    const nx = compileModel(s).nx;
    const numbers = (updates + 1) * (nx * (s.steps + 1) + 2 * controlCount(s));
    if (numbers > MAX_JSON_NUMBERS)
      throw new UsageError(
        `solve --format json: (iterations + 1) x (${nx} (steps + 1) + 2 controls) = ${numbers.toExponential(2)} numbers exceeds ${MAX_JSON_NUMBERS.toExponential(0)}; use fewer --iterations or --steps, or --format text`,
      );
    io.stdout(JSON.stringify(solveScenario(s, updates, images)) + '\n');
  } else io.stdout(solveText(solveSummary(s, updates, images)));
}

/** The scenario with its keyframes' fields in the documented order (step, position, velocity, weight). */
export function canonicalScenario(s: Scenario): Scenario {
  return {
    ...s,
    keyframes: s.keyframes.map((k) => ({
      step: k.step,
      position: k.position,
      velocity: k.velocity,
      weight: k.weight,
      ...(k.body !== undefined ? { body: k.body } : {}),
      ...(k.pinned !== undefined ? { pinned: k.pinned } : {}),
      ...(k.shape !== undefined ? { shape: k.shape } : {}),
      ...(k.strokes !== undefined ? { strokes: k.strokes } : {}),
    })),
  };
}

/** Indented JSON with short number lists ([x, y]) kept on one line, as in docs/architecture.md ("The scenario format"). */
export function prettyJson(value: unknown): string {
  return JSON.stringify(value, null, 2).replace(
    /\[\s*(-?[\d.eE+-]+(?:,\s*-?[\d.eE+-]+)*)\s*\]/g,
    (_m, body: string) =>
      `[${body
        .split(',')
        .map((t) => t.trim())
        .join(', ')}]`,
  );
}

function scenarioCommand(a: ParsedArgs, io: CliIo): void {
  format(a, ['json'], 'scenario');
  // The file format's version first, as in docs/architecture.md and the app's export (urlState.scenarioJson).
  io.stdout(prettyJson({ version: 2, ...canonicalScenario(scenarioFromArgs(a, io)) }) + '\n');
}

/** The first line of an error's message, for the one-line report. */
function oneLine(err: unknown): string {
  const text = err instanceof Error ? err.message : String(err);
  return text.split('\n')[0]!.trim();
}

/** Runs the CLI; returns the exit code (0 ok, 1 core failure, 2 bad input). */
export function run(argv: readonly string[], io: CliIo): number {
  try {
    const a = parseArgs(argv);
    if (a.help || a.command === 'help') {
      io.stdout(usage());
      return 0;
    }
    if (a.given.has('density-out') && a.command !== null && a.command !== 'solve')
      throw new UsageError(`--density-out belongs to solve, not ${a.command}`);
    switch (a.command) {
      case null:
        throw new UsageError('no command given (commands: table, solve, scenario; see --help)');
      case 'table':
        tableCommand(a, io);
        return 0;
      case 'solve':
        solveCommand(a, io);
        return 0;
      case 'scenario':
      case 'export':
        scenarioCommand(a, io);
        return 0;
    }
  } catch (err) {
    if (err instanceof UsageError) {
      io.stderr(`error: ${oneLine(err)}\n`);
      return 2;
    }
    io.stderr(`error: ${oneLine(err)}\n`);
    return 1;
  }
}
