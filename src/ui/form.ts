/**
 * The one field pipeline of the app: text → number → candidate scenario → the core's validation →
 * a message at each field → the scenario to run. The settings fields (fields.ts) and the keyframe
 * panel (objectiveEditing.ts) are two lists of entries for it; neither parses, validates or words a
 * range of its own. Pure functions, no DOM.
 *
 * - A field names the scenario value it edits by its path in the core's terms (`dt`,
 *   `optimizer.momentum`, `keyframes[2].position[0]`, `params.gravity`); reading and writing go through
 *   that one path, and the core's messages are claimed by it (`errorsFor`).
 * - What is allowed comes from the core: for a system parameter from its ParamSpec row (rangeText);
 *   for every other value from the core's own validation, asked with an out-of-range probe
 *   (allowedText), so a limit changed in the core changes the app's message with it.
 * - Bad text stays in its field with its message; the scenario to run is the last good one with every
 *   value applied that is fine on its own (the app keeps running with the last good settings).
 */
import { cloneScenario, errorsFor, validateProblem, validateScenario } from '../core/index.ts';
import type { ParamSpec, Scenario, ValidationError } from '../core/index.ts';
import { numberLocale } from './numberLocale.ts';
import { tr } from './words.ts';

// ---- Paths -------------------------------------------------------------------------------------

/** The steps of a path: `keyframes[2].position[0]` → ['keyframes', 2, 'position', 0]. */
export function pathSteps(path: string): (string | number)[] {
  const steps: (string | number)[] = [];
  for (const part of path.split('.')) {
    const m = /^([^[\]]+)((?:\[\d+\])*)$/.exec(part);
    if (!m) throw new Error(`not a field path: ${path}`);
    steps.push(m[1]!);
    for (const i of m[2]!.matchAll(/\[(\d+)\]/g)) steps.push(Number(i[1]));
  }
  return steps;
}

/** The value at `path` in `s` (undefined when a step is missing). */
export function readPath(s: unknown, path: string): unknown {
  let v: unknown = s;
  for (const step of pathSteps(path)) {
    if (v === null || typeof v !== 'object') return undefined;
    v = (v as Record<string | number, unknown>)[step];
  }
  return v;
}

/**
 * Writes `value` at `path` in `s`; a missing or null pair on the way (a keyframe without a target
 * velocity) becomes [0, 0] first.
 */
export function writePath(s: unknown, path: string, value: unknown): void {
  const steps = pathSteps(path);
  let v = s as Record<string | number, unknown>;
  for (let i = 0; i < steps.length - 1; i++) {
    const step = steps[i]!;
    if (v[step] === null || v[step] === undefined) v[step] = typeof steps[i + 1] === 'number' ? [0, 0] : {};
    v = v[step] as Record<string | number, unknown>;
  }
  v[steps[steps.length - 1]!] = value;
}

// ---- Numbers and what is allowed ---------------------------------------------------------------

/** Reads a field's text as a number; null when it is not one (empty, letters; a comma decimal outside a comma language). */
export function parseFieldText(text: string): number | null {
  // A decimal comma where the page's language writes one ("1,5"); a point is read there too.
  const trimmed = text.trim().replace(/^−/, '-');
  const t = numberLocale.comma ? trimmed.replace(',', '.') : trimmed;
  if (t === '' || !/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(t)) return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : null;
}

/** A bound as the app writes it: the minus sign, and 1e+9 rather than 1000000000. */
export function formatBound(v: number): string {
  const text = Math.abs(v) >= 1e6 ? v.toExponential().replace(/\.?0+e/, 'e') : String(v);
  return text.replace(/^-/, '−');
}

/**
 * Plain words for a range: `from A to B`, `greater than A and at most B` (exclusive minimum), with
 * "a whole number" or "a number" in front.
 */
function rangeWords(min: number, max: number, integer: boolean, minExclusive: boolean): string {
  const what = integer ? 'a whole number' : 'a number';
  return minExclusive
    ? `${what} greater than ${formatBound(min)} and at most ${formatBound(max)}`
    : `${what} from ${formatBound(min)} to ${formatBound(max)}`;
}

/** What a system parameter allows, from its ParamSpec row (the one place its range lives). */
export function rangeText(spec: ParamSpec): string {
  if (spec.kind === 'choice') return `one of ${spec.choices.map((c) => c.value).join(', ')}`;
  if (spec.kind === 'pair') return rangeWords(spec.min, spec.max, false, false);
  return rangeWords(spec.min, spec.max, spec.integer === true, spec.minExclusive === true);
}

/** The core's message for `value` at `path` of `base` (only that value changed), or null if accepted. */
function probe(base: Scenario, path: string, value: number): string | null {
  const s = cloneScenario(base);
  writePath(s, path, value);
  return errorsFor(validateScenario(s), path)[0]?.message ?? null;
}

/**
 * What the core allows at `path`, in words, asked of the core's validation itself: a non-whole probe
 * tells whether only whole numbers pass, a far out-of-range one gives the range ("must be at least
 * -1000 and at most 1000, got 1e+300" → "a number from −1000 to 1000"). Against `base`, so a range
 * that depends on the scenario reads with its value ("a whole timestep from 0 to N = 9").
 */
export function allowedText(base: Scenario, path: string): string {
  const whole = /whole/.test(probe(base, path, 0.5) ?? '');
  const message = probe(base, path, 1e300) ?? probe(base, path, -1e300);
  if (message === null) return whole ? 'a whole number' : 'a number';
  const words = message
    .replace(/^must be /, '')
    .replace(/, got .*$/, '')
    .replace(/-?\d+(\.\d+)?(e[-+]?\d+)?/g, (n) => formatBound(Number(n)));
  const range = /^at least (\S+) and at most (\S+)$/.exec(words);
  if (range) return `${whole ? 'a whole number' : 'a number'} from ${range[1]} to ${range[2]}`;
  if (words.startsWith('a ') || words.startsWith('one of')) return words;
  return `${whole ? 'a whole number' : 'a number'} ${words}`;
}

/** The message for text that is not a number at all. */
export function notANumber(text: string, allowed: string): string {
  return text.trim() === ''
    ? `Enter a value: ${allowed}.`
    : `“${text.trim()}” is not a number; enter ${allowed}.`;
}

const sentence = (m: string): string => `${m.charAt(0).toUpperCase()}${m.slice(1)}.`;

// ---- The check ---------------------------------------------------------------------------------

/** One field's part in a check: its id, the path it writes, and what the user typed or chose. */
export type FormEntry =
  | {
      id: string;
      kind: 'number';
      path: string;
      text: string;
      /** What is allowed, when the caller knows it (a ParamSpec); else the core is asked (allowedText). */
      allowed?: string;
    }
  | { id: string; kind: 'choice'; path: string; text: string; options: readonly string[] };

export interface FormCheck {
  /** Message per field id with a problem (what is wrong and what is allowed). */
  errors: Record<string, string>;
  /** The core's problems that belong to no entry ("field: message"), unless `restTo` claimed them. */
  rest: string[];
  /**
   * The scenario to run: the candidate when every field is fine; else the last good one with every
   * value applied that has no problem of its own; null when even that is not valid.
   */
  scenario: Scenario | null;
}

export interface FormOptions {
  /**
   * Changes of the candidate besides the entries (the keyframe panel's controls mode and velocity
   * switches), given the messages so far (empty for the full candidate).
   */
  prepare?(s: Scenario, errors: Readonly<Record<string, string>>): void;
  /** The field id that takes the core's problems no entry claims (the controls selector), if any. */
  restTo?: string;
}

/** Writes every entry whose id has no message into s. */
function applyEntries(
  s: Scenario,
  entries: readonly FormEntry[],
  skip: Readonly<Record<string, string>>,
): void {
  for (const e of entries) {
    if (skip[e.id] !== undefined) continue;
    if (e.kind === 'choice') {
      if (e.options.includes(e.text)) writePath(s, e.path, e.text);
      continue;
    }
    const v = parseFieldText(e.text);
    if (v !== null) writePath(s, e.path, v);
  }
}

/**
 * Checks the entries against the last good scenario `base`. The entries are checked together (a
 * keyframe's step must not exceed N), so a message can appear on a field the user did not touch; it
 * says why.
 */
export function checkForm(
  base: Scenario,
  entries: readonly FormEntry[],
  options: FormOptions = {},
): FormCheck {
  const errors: Record<string, string> = {};
  for (const e of entries) {
    if (e.kind === 'choice') {
      if (!e.options.includes(e.text)) errors[e.id] = `Choose one of ${e.options.join(', ')}.`;
    } else if (parseFieldText(e.text) === null) {
      errors[e.id] = notANumber(e.text, e.allowed ?? allowedText(base, e.path));
    }
  }
  const candidate = cloneScenario(base);
  options.prepare?.(candidate, {});
  applyEntries(candidate, entries, {});
  const problems: ValidationError[] = validateProblem(candidate);
  const claimed = new Set<ValidationError>();
  for (const e of entries) {
    const mine = errorsFor(problems, e.path);
    mine.forEach((p) => claimed.add(p));
    if (mine.length > 0 && errors[e.id] === undefined)
      errors[e.id] = mine.map((p) => sentence(tr(p.message))).join(' ');
  }
  const unclaimed = problems.filter((p) => !claimed.has(p));
  let rest: string[] = [];
  if (options.restTo !== undefined) {
    if (unclaimed.length > 0 && errors[options.restTo] === undefined)
      errors[options.restTo] = unclaimed.map((p) => `${p.field}: ${tr(p.message)}.`).join(' ');
  } else rest = unclaimed.map((p) => `${p.field}: ${tr(p.message)}`);

  if (Object.keys(errors).length === 0 && rest.length === 0) return { errors, rest, scenario: candidate };
  // Keep the last good value of every field with a problem.
  const partial = cloneScenario(base);
  options.prepare?.(partial, errors);
  applyEntries(partial, entries, errors);
  return { errors, rest, scenario: validateProblem(partial).length === 0 ? partial : null };
}
