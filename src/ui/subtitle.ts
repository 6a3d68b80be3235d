/**
 * The header's subtitle: one plain sentence saying what the optimizer is doing in the current
 * scenario (which controls it chooses, for which body, to meet which targets), then what to drag.
 * The lecture reads "Gradient descent chooses the throw so the ball is at the target at step 9. Drag
 * the target."; a rope with hand control, "L-BFGS moves the held end of the rope so its tip is at the
 * target at step 120. Drag the target." The generic parts (the optimizer's name, the goal, the steps,
 * what to drag) are made here; what is chosen for which body is the system's (System.describeScenario).
 * Pure, so it is unit tested; views/subtitle.ts writes it.
 */
import type { Keyframe, Scenario, SentenceParts } from '../core/index.ts';
import { OPTIMIZERS, controlModeOf, systemById, throwSentence } from '../core/index.ts';

/** What the scenario's subtitle is made of. */
export type SubtitleScenario = Pick<
  Scenario,
  'system' | 'dt' | 'controls' | 'params' | 'effort' | 'keyframes' | 'optimizer'
>;

/** Most steps listed by number; beyond, the range ("between steps 5 and 60"). */
const MAX_LISTED_STEPS = 4;

/** "9", "20 and 40", "50, 100, 150 and 200". */
function listOf(items: readonly string[]): string {
  if (items.length <= 1) return items[0] ?? '';
  return `${items.slice(0, -1).join(', ')} and ${items[items.length - 1]!}`;
}

/** "at step 9", "at steps 20, 40 and 60", "between steps 5 and 60". */
function atSteps(keyframes: readonly Keyframe[]): string {
  const steps = [...new Set(keyframes.map((k) => k.step))].sort((a, b) => a - b);
  if (steps.length === 1) return `at step ${steps[0]!}`;
  if (steps.length > MAX_LISTED_STEPS) return `between steps ${steps[0]!} and ${steps[steps.length - 1]!}`;
  return `at steps ${listOf(steps.map(String))}`;
}

const atRest = (k: Keyframe): boolean => k.velocity !== null && k.velocity[0] === 0 && k.velocity[1] === 0;

/**
 * What the keyed body does, as a verb phrase for a singular subject: "is at the target at step 9",
 * "comes to rest on the target at step 200", "passes through the 3 targets at steps 20, 40 and 60",
 * "gets as near as it can to the 2 targets at step 9" (one step cannot meet two targets: a compromise).
 */
function goalOf(keyframes: readonly Keyframe[]): string {
  const n = keyframes.length;
  const first = keyframes[0];
  if (!first) return 'has no target yet (add a keyframe)';
  if (n === 1) {
    if (first.velocity === null) return `is at the target ${atSteps(keyframes)}`;
    if (atRest(first)) return `comes to rest on the target ${atSteps(keyframes)}`;
    return `is at the target ${atSteps(keyframes)} with the velocity it asks for`;
  }
  const steps = new Set(keyframes.map((k) => k.step)).size;
  if (steps === 1) return `gets as near as it can to the ${n} targets ${atSteps(keyframes)}`;
  const onePlace = keyframes.every(
    (k) => k.position[0] === first.position[0] && k.position[1] === first.position[1],
  );
  if (onePlace && steps === n) return `is at the target ${atSteps(keyframes)}`;
  return `passes through the ${n} targets ${atSteps(keyframes)}`;
}

/** The subtitle of a scenario: what is optimized, then what to drag. */
export function subtitleOf(s: SubtitleScenario): string {
  // (The optimizer as the sentence's subject: momentum and the line search are gradient descent too.)
  const who = OPTIMIZERS[s.optimizer.method]?.subject ?? 'The optimizer';
  const drag = s.keyframes.length > 1 ? 'Drag a target.' : 'Drag the target.';
  const system = systemById(s.system);
  // Per-step controls with an effort weight trade the misses against the inputs' size.
  const mode = system ? controlModeOf(system, s.controls) : undefined;
  const parts: SentenceParts = {
    goal: goalOf(s.keyframes),
    atSteps: atSteps(s.keyframes),
    effort: mode !== undefined && mode.inputs !== 'none' && s.effort > 0,
  };
  // The system says what is chosen for whom; one that does not is named by its title.
  const scenario = s as Scenario;
  const what =
    system?.describeScenario?.(scenario, parts) ??
    throwSentence(scenario, `the ${(system?.title ?? 'body').toLowerCase()}`, parts);
  return `${who} ${what}. ${drag}`;
}
