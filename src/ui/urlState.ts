/**
 * The scenario in the URL hash (`#scenario=<JSON>`), so a lesson is reproduced from a link, and scenario
 * files (export / import as JSON, the same format the CLI reads with --scenario). Reading goes through
 * the core's parseScenario / validateProblem like every other untrusted input.
 */
import {
  LIMITS,
  MAX_JSON_DEPTH,
  clipText,
  formatBytes,
  formatBytesOver,
  formatErrors,
  jsonTooDeep,
  parseScenario,
  validateProblem,
} from '../core/index.ts';
import type { Scenario } from '../core/index.ts';
import { tr } from './words.ts';

const KEY = 'scenario=';

export type LoadResult = { ok: true; scenario: Scenario } | { ok: false; message: string };

/** The hash that encodes a scenario (format version 2: it names its system; version-1 links still open). */
export function hashOf(s: Scenario): string {
  return `#${KEY}${encodeURIComponent(JSON.stringify({ version: 2, ...s }))}`;
}

/** Reads a scenario from a hash; null when the hash holds none. */
export function scenarioFromHash(hash: string): LoadResult | null {
  const h = hash.startsWith('#') ? hash.slice(1) : hash;
  if (!h.startsWith(KEY)) return null;
  // A scenario may be LIMITS.maxScenarioBytes, as a file. Percent-encoding at most triples it (one
  // character becomes %XX), so a link longer than three times that holds more than a file may and is
  // refused undecoded; a shorter one is decoded (a few ms) and its scenario held to the file's limit.
  // (Chromium itself opens no URL over 2 MiB: such a link, clicked or typed, never reaches the page.)
  const limit = LIMITS.maxScenarioBytes;
  if (h.length > 3 * limit)
    return {
      ok: false,
      message: `the link is ${formatBytesOver(h.length, 3 * limit)} long; a link may be at most ${formatBytes(3 * limit)} (a scenario of at most ${formatBytes(limit)}, as a file, percent-encoded)`,
    };
  let text: string;
  // Launch parameters may follow (`&present=1`, see launchOptions): the encoded JSON holds no bare '&'.
  const body = h.slice(KEY.length);
  const amp = body.indexOf('&');
  try {
    text = decodeURIComponent(amp >= 0 ? body.slice(0, amp) : body);
  } catch {
    return { ok: false, message: 'the link’s scenario is not valid URL text' };
  }
  if (text.length > limit)
    return {
      ok: false,
      message: `the link’s scenario is ${formatBytesOver(text.length, limit)} (decoded); a scenario may be at most ${formatBytes(limit)}, as a file`,
    };
  return scenarioFromJson(text);
}

/** Reads a scenario from JSON text (a file or a link), checking every value. */
export function scenarioFromJson(text: string): LoadResult {
  if (jsonTooDeep(text))
    return {
      ok: false,
      message: `it nests lists or objects deeper than ${MAX_JSON_DEPTH} levels; a scenario needs 3`,
    };
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (e) {
    // V8 quotes the text around the error: clipped, so binary garbage cannot fill the notice.
    return { ok: false, message: `not JSON (${clipText(e instanceof Error ? e.message : String(e), 200)})` };
  }
  // At most three problems, each clipped, and how many more (a hostile file may hold 10^6).
  const parsed = parseScenario(data);
  if (!parsed.ok) return { ok: false, message: formatErrors(parsed.errors, 3, tr) };
  const errors = validateProblem(parsed.scenario);
  if (errors.length > 0) return { ok: false, message: formatErrors(errors, 3, tr) };
  return { ok: true, scenario: parsed.scenario };
}

/**
 * Why a file of `bytes` is refused before it is read, or null when it may be read: over
 * LIMITS.maxScenarioBytes (a real scenario is a few kB; a 50 MB one blocked the page for seconds).
 */
export function importRefusal(name: string, bytes: number): string | null {
  if (bytes === 0) return `${clipText(name)} is empty: a scenario file holds one JSON object.`;
  if (bytes <= LIMITS.maxScenarioBytes) return null;
  return `${clipText(name)} is ${formatBytesOver(bytes, LIMITS.maxScenarioBytes)}: a scenario file may be at most ${formatBytes(LIMITS.maxScenarioBytes)} (a real one is a few kB).`;
}

/** The scenario as a file, pretty-printed (what "Export scenario" downloads). */
export function scenarioJson(s: Scenario): string {
  return `${JSON.stringify({ version: 2, ...s }, null, 2)}\n`;
}

/**
 * How the page opens, from its link: `present=1` (presentation mode) and `play=0` (paused at
 * iteration 0, so a lecture starts from the first row of its table). Both are query parameters
 * (`?present=1&play=0#scenario=…`), which leaves saved `#scenario=` links as they were; the same
 * keys after the scenario in the hash (`#scenario=…&present=1`) are read too, since the scenario's
 * JSON is percent-encoded and cannot hold a bare `&`.
 */
export interface LaunchOptions {
  present: boolean;
  /** false: start paused; null: the default (playing). */
  play: boolean | null;
}

const TRUE = new Set(['1', 'true', 'yes', 'on']);
const FALSE = new Set(['0', 'false', 'no', 'off']);

export function launchOptions(search: string, hash: string): LaunchOptions {
  const q = new URLSearchParams(search.startsWith('?') ? search.slice(1) : search);
  const h = new URLSearchParams(hash.startsWith('#') ? hash.slice(1) : hash);
  const flag = (key: string): boolean | null => {
    const v = (q.get(key) ?? h.get(key))?.toLowerCase();
    if (v === undefined) return null;
    if (TRUE.has(v)) return true;
    if (FALSE.has(v)) return false;
    return null;
  };
  return { present: flag('present') === true, play: flag('play') };
}

/** `href` with query parameter `key` set to `value` (or removed when null); the hash is kept. */
export function withLaunchParam(href: string, key: string, value: string | null): string {
  const url = new URL(href);
  if (value === null) url.searchParams.delete(key);
  else url.searchParams.set(key, value);
  return url.href;
}

/** The link's `preset=` value (query first, then after the scenario in the hash), or null. */
export function presetParam(search: string, hash: string): string | null {
  const q = new URLSearchParams(search.startsWith('?') ? search.slice(1) : search);
  const h = new URLSearchParams(hash.startsWith('#') ? hash.slice(1) : hash);
  const v = (q.get('preset') ?? h.get('preset'))?.trim();
  return v ? v : null;
}
