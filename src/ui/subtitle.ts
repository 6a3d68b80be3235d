/**
 * The header's subtitle: one plain sentence saying what the optimizer is doing in the current
 * scenario (which controls it chooses, for which body, to meet which targets), then what to drag.
 * The lecture reads "Gradient descent chooses the throw so the ball is at the target at step 9. Drag
 * the target."; a rope with hand control, "L-BFGS moves the held end of the rope so its tip is at the
 * target at step 120. Drag the target." Pure (the rope's body names come from the core's compiled
 * model through keyframeBodies.ts, cached), so it is unit tested; views/subtitle.ts writes it.
 */
import type { Keyframe, OptimizerMethod, Scenario } from '../core/index.ts';
import { systemById } from '../core/index.ts';
import { bodyInfoOf } from './keyframeBodies.ts';

/** What the scenario's subtitle is made of. */
export type SubtitleScenario = Pick<
  Scenario,
  'system' | 'dt' | 'controls' | 'params' | 'effort' | 'keyframes' | 'optimizer'
>;

/** The optimizer as the sentence's subject (momentum and the line search are gradient descent too). */
const METHOD_WORDS: Record<OptimizerMethod, string> = {
  gd: 'Gradient descent',
  'gd-line-search': 'Gradient descent',
  momentum: 'Gradient descent',
  adam: 'Adam',
  'gauss-newton': 'Gauss–Newton',
  lbfgs: 'L-BFGS',
};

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

/**
 * ", with the floor and the right wall to bounce off and the ledge in its way," from the bounce's
 * surface parameters: the floor and the walls the ball bounces off; the ledge only as an obstacle,
 * never as something it bounces off (the bank shot passes over it, bouncing off the floor only).
 */
function bouncingOff(params: Scenario['params']): string {
  const surfaces = ['the floor'];
  const walls = params.walls;
  if (walls === 'left' || walls === 'right') surfaces.push(`the ${walls} wall`);
  else if (walls === 'both') surfaces.push('the walls');
  const ledge = params.ledge === 'on' ? ' and the ledge in its way' : '';
  return `, with ${listOf(surfaces)} to bounce off${ledge},`;
}

/** The rope's keyed particle: "its tip", "its hand", "particle 8"; null when the keyframes key several. */
function ropeBody(s: SubtitleScenario): string | null {
  const info = bodyInfoOf(s);
  // A keyframe without `body` addresses the model's default body (the rope's tip).
  const bodies = new Set(s.keyframes.map((k) => k.body ?? info.defaultBody));
  if (bodies.size !== 1) return null;
  const body = [...bodies][0]!;
  const name = info.names[body] ?? '';
  return name === `particle ${body + 1}` || name === '' ? `particle ${body + 1}` : `its ${name}`;
}

/** The subtitle of a scenario: what is optimized, then what to drag. */
export function subtitleOf(s: SubtitleScenario): string {
  const who = METHOD_WORDS[s.optimizer.method] ?? 'The optimizer';
  const drag = s.keyframes.length > 1 ? 'Drag a target.' : 'Drag the target.';
  const goal = goalOf(s.keyframes);
  // Per-step controls with an effort weight trade the misses against the pushes' size (for the
  // rope's hand, its distance from where it started: a_i is relative to that).
  const effortOn = s.controls !== 'initial-velocity' && s.effort > 0;
  const gentle = !effortOn
    ? ''
    : s.controls === 'hand'
      ? ', keeping the hand near where it started'
      : ', keeping the pushes small';
  if (s.system === 'rope') {
    const body = ropeBody(s);
    const so =
      body === null
        ? `so each keyed particle reaches its target ${atSteps(s.keyframes)}`
        : `so ${body} ${goal}`;
    const how =
      s.controls === 'hand'
        ? 'moves the held end of the rope'
        : s.controls === 'forces'
          ? 'pushes every particle of the rope at every step'
          : 'chooses how the rope is flung (every particle’s starting velocity)';
    // The held end with no effort term has no limit on its speed: the whip's optimum moves it at
    // hundreds of m/s, which the room should hear is not a hand's motion.
    const unlimited =
      s.controls === 'hand' && !effortOn
        ? ' Nothing limits the hand’s speed (effort weight 0), so it may move faster than a real hand could.'
        : '';
    return `${who} ${how} ${so}${gentle}.${unlimited} ${drag}`;
  }
  const what =
    s.controls === 'forces'
      ? 'a push at every step'
      : s.controls === 'both'
        ? 'the throw and a push at every step'
        : 'the throw';
  // The point mass and the bounce throw a ball; another system is named by its title.
  const title =
    s.system === 'point-mass' || s.system === 'bounce' ? 'ball' : (systemById(s.system)?.title ?? 'body');
  const ball = s.system === 'bounce' ? `the ball${bouncingOff(s.params)}` : `the ${title.toLowerCase()}`;
  return `${who} chooses ${what} so ${ball} ${goal}${gentle}. ${drag}`;
}
