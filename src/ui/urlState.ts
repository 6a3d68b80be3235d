/**
 * The scenario in the URL hash (`#scenario=<JSON>`), so a lesson is reproduced from a link, and scenario
 * files (export / import as JSON, the same format the CLI reads with --scenario). Reading goes through
 * the core's parseScenario / validateProblem like every other untrusted input.
 */
import { parseScenario, validateProblem } from '../core/index.ts';
import type { Scenario } from '../core/index.ts';

const KEY = 'scenario=';

export type LoadResult = { ok: true; scenario: Scenario } | { ok: false; message: string };

/** The hash that encodes a scenario. */
export function hashOf(s: Scenario): string {
  return `#${KEY}${encodeURIComponent(JSON.stringify(s))}`;
}

/** Reads a scenario from a hash; null when the hash holds none. */
export function scenarioFromHash(hash: string): LoadResult | null {
  const h = hash.startsWith('#') ? hash.slice(1) : hash;
  if (!h.startsWith(KEY)) return null;
  let text: string;
  try {
    text = decodeURIComponent(h.slice(KEY.length));
  } catch {
    return { ok: false, message: 'the link’s scenario is not valid URL text' };
  }
  return scenarioFromJson(text);
}

/** Reads a scenario from JSON text (a file or a link), checking every value. */
export function scenarioFromJson(text: string): LoadResult {
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (e) {
    return { ok: false, message: `not JSON (${e instanceof Error ? e.message : String(e)})` };
  }
  const parsed = parseScenario(data);
  if (!parsed.ok)
    return { ok: false, message: parsed.errors.map((e) => `${e.field} ${e.message}`).join('; ') };
  const errors = validateProblem(parsed.scenario);
  if (errors.length > 0)
    return { ok: false, message: errors.map((e) => `${e.field} ${e.message}`).join('; ') };
  return { ok: true, scenario: parsed.scenario };
}

/** The scenario as a file, pretty-printed (what "Export scenario" downloads). */
export function scenarioJson(s: Scenario): string {
  return `${JSON.stringify({ version: 1, ...s }, null, 2)}\n`;
}
