/**
 * A system's parameter table (ParamSpec rows, src/core/system.ts) turned into everything that needs a
 * range: validation with messages that name the field and say what is allowed, the defaults, the
 * CLI's `--param name=value` parsing, the short "allowed" text of a field, and the markdown table of
 * docs/model.md. A range exists only in the table; nothing here or elsewhere restates one.
 *
 * Messages keep the scenario format's wording ("must be at least -1000 and at most 1000, got 1e6"),
 * and fields are named by their path in the scenario: `params.gravity`, `params.wind[1]`.
 */
import type { ParamSpec, ParamValue, System } from './system.ts';

/** Longest field path or quoted value inside a message, in characters (so each message stays short). */
const MAX_QUOTED = 60;

/** A text cut to `max` characters for a message, saying how long it really was. */
export function clipText(text: string, max = MAX_QUOTED): string {
  if (text.length <= max) return text;
  return `${text.slice(0, max)}… (${text.length.toLocaleString('en-US')} characters)`;
}

/** A value as a message quotes it: 3, NaN, "text", null, missing, a list, object. */
export function describeValue(v: unknown): string {
  if (typeof v === 'number') return Number.isNaN(v) ? 'NaN' : String(v);
  if (typeof v === 'string') return clipText(JSON.stringify(v));
  if (v === null) return 'null';
  if (v === undefined) return 'missing';
  return Array.isArray(v) ? 'a list' : typeof v;
}

/** Where a validation reports a problem: the field's path and what is wrong. */
export type Report = (field: string, message: string) => void;

/** Options of a scalar range check. */
export interface RangeOptions {
  integer?: boolean;
  minExclusive?: boolean;
}

/**
 * Checks that v is a finite number in [min, max] ((min, max] when minExclusive; whole when integer),
 * reporting the one problem it has. Returns whether v passed.
 */
export function checkNumber(
  field: string,
  v: unknown,
  min: number,
  max: number,
  report: Report,
  opts: RangeOptions = {},
): v is number {
  if (typeof v !== 'number' || !Number.isFinite(v)) {
    report(field, `must be a finite number, got ${describeValue(v)}`);
    return false;
  }
  if (opts.integer === true && !Number.isInteger(v)) {
    report(field, `must be a whole number, got ${v}`);
    return false;
  }
  const low = opts.minExclusive === true ? v <= min : v < min;
  if (low || v > max) {
    report(
      field,
      `must be ${opts.minExclusive === true ? 'greater than' : 'at least'} ${min} and at most ${max}, got ${v}`,
    );
    return false;
  }
  return true;
}

/** Checks that v is a pair [a, b] of numbers, each within [-maxAbs, maxAbs] (or [min, max]). */
export function checkPair(field: string, v: unknown, min: number, max: number, report: Report): boolean {
  if (!Array.isArray(v) || v.length !== 2) {
    report(field, `must be a pair [x, y] of numbers, got ${describeValue(v)}`);
    return false;
  }
  const a = checkNumber(`${field}[0]`, v[0], min, max, report);
  const b = checkNumber(`${field}[1]`, v[1], min, max, report);
  return a && b;
}

/** Checks one value against its row of the table. */
export function checkParam(field: string, spec: ParamSpec, v: unknown, report: Report): boolean {
  switch (spec.kind) {
    case 'number':
      return checkNumber(field, v, spec.min, spec.max, report, {
        integer: spec.integer === true,
        minExclusive: spec.minExclusive === true,
      });
    case 'pair':
      return checkPair(field, v, spec.min, spec.max, report);
    case 'choice': {
      const values = spec.choices.map((c) => c.value);
      if (typeof v !== 'string' || !values.includes(v)) {
        report(field, `must be one of ${values.join(', ')}, got ${describeValue(v)}`);
        return false;
      }
      return true;
    }
  }
}

const isRecord = (v: unknown): v is Record<string, unknown> =>
  typeof v === 'object' && v !== null && !Array.isArray(v);

/**
 * Validates a scenario's `params` against the system's table: an object with every name of the table
 * (parseScenario fills missing ones from the defaults first) and no other, each value in its range.
 */
export function validateParams(system: System, values: unknown, report: Report, prefix = 'params'): void {
  if (!isRecord(values)) {
    report(prefix, `must be an object of ${system.id}'s parameters, got ${describeValue(values)}`);
    return;
  }
  const names = system.params.map((p) => p.name);
  for (const key of Object.keys(values)) {
    if (!names.includes(key))
      report(
        `${prefix}.${clipText(key)}`,
        `is not a parameter of the system ${system.id} (known: ${names.join(', ') || 'none'})`,
      );
  }
  for (const spec of system.params) checkParam(`${prefix}.${spec.name}`, spec, values[spec.name], report);
}

/** A fresh copy of a default value (pairs are copied, so editing one never edits the table). */
function copyValue(v: ParamValue): number | [number, number] | string {
  return typeof v === 'object' ? [v[0], v[1]] : v;
}

/** The system's default parameter values (fresh copies). */
export function defaultParams(system: System): Record<string, number | [number, number] | string> {
  const out: Record<string, number | [number, number] | string> = {};
  for (const spec of system.params) out[spec.name] = copyValue(spec.default);
  return out;
}

/** The table's row for `name`, or undefined. */
export function paramSpec(system: System, name: string): ParamSpec | undefined {
  return system.params.find((p) => p.name === name);
}

/** A number parameter's value (validated params hold one); throws a TypeError naming it otherwise. */
export function numberParam(values: Readonly<Record<string, ParamValue | undefined>>, name: string): number {
  const v = values[name];
  if (typeof v !== 'number') throw new TypeError(`parameter ${name} is not a number`);
  return v;
}

/** A pair parameter's value, the stored array itself (so `pairParam(s.params, 'wind')[0] = 2` edits it). */
export function pairParam(
  values: Readonly<Record<string, ParamValue | undefined>>,
  name: string,
): [number, number] {
  const v = values[name];
  if (!Array.isArray(v) || v.length !== 2) throw new TypeError(`parameter ${name} is not a pair`);
  return v as [number, number];
}

/** Decimal numbers only: "9", "-9.8", ".5", "1e-3". Rejects "", "0x10", "NaN", "Infinity", "1,2". */
export const DECIMAL_PATTERN = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

/** Parses a decimal number strictly (no hex, NaN, Infinity or trailing text); null when it is not one. */
export function parseDecimal(text: string): number | null {
  const t = text.trim();
  if (!DECIMAL_PATTERN.test(t)) return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : null;
}

/** The result of reading one `name=value` assignment. */
export type ParamAssignment =
  { ok: true; name: string; value: number | [number, number] | string } | { ok: false; message: string };

/**
 * Reads `text` as the value of parameter `spec`: a number, "x,y" for a pair, a choice's value. Not
 * range-checked (validateParams does that, with the field's name).
 */
export function parseParamText(spec: ParamSpec, text: string): ParamAssignment {
  switch (spec.kind) {
    case 'number': {
      const v = parseDecimal(text);
      return v === null
        ? { ok: false, message: `${spec.name} must be a number, got ${JSON.stringify(text)}` }
        : { ok: true, name: spec.name, value: v };
    }
    case 'pair': {
      const parts = text.split(',');
      const a = parts.length === 2 ? parseDecimal(parts[0]!) : null;
      const b = parts.length === 2 ? parseDecimal(parts[1]!) : null;
      return a === null || b === null
        ? { ok: false, message: `${spec.name} must be two numbers X,Y, got ${JSON.stringify(text)}` }
        : { ok: true, name: spec.name, value: [a, b] };
    }
    case 'choice': {
      const values = spec.choices.map((c) => c.value);
      return values.includes(text)
        ? { ok: true, name: spec.name, value: text }
        : {
            ok: false,
            message: `${spec.name} must be one of ${values.join(', ')}, got ${JSON.stringify(text)}`,
          };
    }
  }
}

/** Reads the CLI's `--param name=value` (e.g. `gravity=1.62`, `wind=-3,0`) for `system`. */
export function parseParamAssignment(system: System, text: string): ParamAssignment {
  const eq = text.indexOf('=');
  if (eq <= 0)
    return { ok: false, message: `must look like NAME=VALUE, got ${JSON.stringify(clipText(text))}` };
  const name = text.slice(0, eq).trim();
  const spec = paramSpec(system, name);
  if (spec === undefined) {
    const known = system.params.map((p) => p.name).join(', ') || 'none';
    return {
      ok: false,
      message: `the system ${system.id} has no parameter ${JSON.stringify(clipText(name))} (known: ${known})`,
    };
  }
  return parseParamText(spec, text.slice(eq + 1));
}

/** A limit as the docs print it: −1000, 0.5, 10⁹. */
function formatLimit(v: number): string {
  const sign = v < 0 ? '−' : '';
  const a = Math.abs(v);
  const e = Math.round(Math.log10(a));
  if (a >= 1e6 && 10 ** e === a) {
    const sup = String(e).replace(/\d/g, (d) => '⁰¹²³⁴⁵⁶⁷⁸⁹'[Number(d)]!);
    return `${sign}10${sup}`;
  }
  return `${sign}${a}`;
}

/** What a field accepts, in a few words: "−1000..1000", "> 0, ≤ 100", "each −10⁹..10⁹", "toi or naive". */
export function allowedText(spec: ParamSpec): string {
  switch (spec.kind) {
    case 'number': {
      const range =
        spec.minExclusive === true
          ? `> ${formatLimit(spec.min)}, ≤ ${formatLimit(spec.max)}`
          : `${formatLimit(spec.min)}..${formatLimit(spec.max)}`;
      return spec.integer === true ? `whole number ${range}` : range;
    }
    case 'pair':
      return `each ${formatLimit(spec.min)}..${formatLimit(spec.max)}`;
    case 'choice':
      return spec.choices.map((c) => `\`${c.value}\``).join(' or ');
  }
}

/** A default as the docs print it. */
function formatDefault(spec: ParamSpec): string {
  if (spec.kind === 'pair') return `[${spec.default[0]}, ${spec.default[1]}]`;
  if (spec.kind === 'choice') return `\`${spec.default}\``;
  return String(spec.default);
}

/** Markdown text with its table pipes escaped. */
const cell = (text: string): string => text.replace(/\|/g, '\\|');

/**
 * The system's parameter table in markdown (docs/model.md holds this exact text between markers, and a
 * unit test keeps them equal): one row per parameter with its key, unit, default, range and meaning.
 */
export function paramsDocTable(system: System): string {
  const header = ['parameter', 'unit', 'default', 'allowed', 'meaning'];
  const body = system.params.map((p) => [
    `\`params.${p.name}\``,
    cell(p.unit || '–'),
    cell(formatDefault(p)),
    cell(allowedText(p)),
    cell(p.describe) +
      (p.kind === 'choice'
        ? ` (${p.choices.map((c) => `\`${c.value}\`: ${cell(c.describe)}`).join('; ')})`
        : ''),
  ]);
  // Columns padded to their widest cell, as Prettier lays out markdown tables (so it leaves them be).
  const widths = header.map((h, c) => Math.max(3, h.length, ...body.map((r) => r[c]!.length)));
  const line = (cells: string[]): string => `| ${cells.map((t, c) => t.padEnd(widths[c]!)).join(' | ')} |`;
  return [line(header), line(widths.map((w) => '-'.repeat(w))), ...body.map(line)].join('\n');
}
