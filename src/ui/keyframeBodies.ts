/**
 * Which bodies a scenario's keyframes may address, as the app names them: how many the system's model
 * has (a rope's particles, from its parameters), which one a keyframe without `body` addresses (the
 * model's defaultBody: a rope's tip), and the words the keyframe panel and the targets use ("particle
 * 7 of 16", "particle 16 of 16 (tip)"). Asked of the core's compiled model (system.compile), so the
 * count and the default are the core's, never restated here; remembered per (system, dt, controls,
 * params). Pure, no DOM.
 *
 * The app counts particles from 1 (the rope's bodies are named "particle 1" .. "particle M"); the
 * scenario's `body` is the core's index from 0: particle n is body n - 1.
 */
import { systemById, systemShape } from '../core/index.ts';
import type { Scenario } from '../core/index.ts';

export interface BodyInfo {
  /** Number of bodies (1 for the point mass, M for a rope). */
  count: number;
  /** The body a keyframe without `body` addresses (index from 0). */
  defaultBody: number;
  /** The model's body names ('hand', 'particle 2', ..., 'tip'). */
  names: readonly string[];
}

const ONE_BODY: BodyInfo = { count: 1, defaultBody: 0, names: ['body'] };
const cache = new Map<string, BodyInfo>();

/** The bodies of the scenario's model (one body when the scenario cannot be compiled). */
export function bodyInfoOf(s: Pick<Scenario, 'system' | 'dt' | 'controls' | 'params'>): BodyInfo {
  const key = `${s.system}|${s.dt}|${s.controls}|${JSON.stringify(s.params)}`;
  let info = cache.get(key);
  if (info) return info;
  const system = systemById(s.system);
  info = ONE_BODY;
  if (system) {
    try {
      const model = systemShape(system, {
        dt: s.dt,
        params: s.params,
        controls: s.controls,
      });
      info = {
        count: model.bodies.length,
        defaultBody: model.defaultBody,
        names: model.bodies.map((b) => b.name),
      };
    } catch {
      info = ONE_BODY; // invalid parameters: the last good scenario (always valid) is asked instead
    }
  }
  if (cache.size > 64) cache.clear();
  cache.set(key, info);
  return info;
}

/** The body index a keyframe addresses in this scenario: its own, else the model's default. */
export function bodyOfKeyframe(s: Scenario, k: { body?: number }): number {
  return k.body ?? bodyInfoOf(s).defaultBody;
}

/**
 * "particle 7 of 16", with the model's own name when it is not just the number ("particle 16 of 16
 * (tip)", "particle 1 of 16 (hand)").
 */
export function particleLabel(info: BodyInfo, body: number): string {
  const n = body + 1;
  const name = info.names[body] ?? '';
  const own = name !== '' && name !== `particle ${n}` ? ` (${name})` : '';
  return `particle ${n} of ${info.count}${own}`;
}

/**
 * Checks the text of a keyframe's particle field: the body index (from 0) it names, or a message saying
 * what is allowed (a whole number from 1 to the model's count).
 */
export function parseParticle(text: string, info: BodyInfo): { body: number } | { message: string } {
  const t = text.trim();
  const ends = `1 is the ${info.names[0] ?? 'first'}, ${info.count} the ${info.names[info.count - 1] ?? 'last'}`;
  const allowed = `a whole particle number from 1 to ${info.count} (${ends})`;
  if (t === '') return { message: `Enter ${allowed}.` };
  const v = /^[+]?\d+$/.test(t) ? Number(t) : NaN;
  if (!Number.isInteger(v) || v < 1 || v > info.count) return { message: `Must be ${allowed}, got “${t}”.` };
  return { body: v - 1 };
}
