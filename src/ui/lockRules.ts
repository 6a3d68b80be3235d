/**
 * What a worksheet link's `lock=` holds fixed, as pure rules (no DOM): which scenario values each
 * lock covers, which settings fields show them, and how a new scenario (typed, dragged, imported,
 * opened from a link, restored by undo) is made to keep them. locks.ts applies the rules to the page.
 *
 * The rule: a locked value always equals the value the page opened with (the link's scenario). A new
 * scenario gets the locked values put back; when the result is not a valid problem (a preset whose
 * targets lie past a locked N, a file of another system while its physics is locked) or it would
 * change a locked system, it is refused whole and the last good scenario keeps running.
 */
import { cloneScenario, systemById, validateProblem } from '../core/index.ts';
import type { Scenario } from '../core/index.ts';
import { paramFieldId } from './fields.ts';
import type { LockPart } from './pageParts.ts';

/** How a lock is named in a sentence ("the step size is locked"). */
export const LOCK_WORDS: Record<LockPart, string> = {
  optimizer: 'the optimizer',
  stepSize: 'the step size',
  momentum: 'the momentum β',
  maxIterations: 'the iteration limit',
  gradient: 'the gradient method',
  steps: 'N',
  dt: 'dt',
  guess: 'the initial guess',
  target: 'the targets and keyframes',
  physics: 'the physics',
  system: 'the system and preset',
};

/** Puts a lock's values from `base` into `out` (in place). */
const COPY: Record<LockPart, (out: Scenario, base: Scenario) => void> = {
  optimizer: (o, b) => (o.optimizer.method = b.optimizer.method),
  stepSize: (o, b) => (o.optimizer.stepSize = b.optimizer.stepSize),
  momentum: (o, b) => (o.optimizer.momentum = b.optimizer.momentum),
  maxIterations: (o, b) => (o.optimizer.maxIterations = b.optimizer.maxIterations),
  gradient: (o, b) => (o.gradient = b.gradient),
  steps: (o, b) => (o.steps = b.steps),
  dt: (o, b) => (o.dt = b.dt),
  guess: (o, b) => (o.start = structuredClone(b.start)),
  target: (o, b) => {
    o.keyframes = structuredClone(b.keyframes);
    o.controls = b.controls;
    o.effort = b.effort;
  },
  physics: (o, b) => (o.params = structuredClone(b.params)),
  system: (o, b) => (o.system = b.system),
};

/** The settings fields (fields.ts ids) a lock disables, for a scenario of `system`. */
export function lockedFieldIds(locks: readonly LockPart[], system: string): string[] {
  const ids: string[] = [];
  const fixed: Partial<Record<LockPart, string[]>> = {
    optimizer: ['optimizer'],
    stepSize: ['step-size'],
    momentum: ['momentum'],
    maxIterations: ['max-iterations'],
    gradient: ['gradient'],
    steps: ['steps'],
    dt: ['dt'],
    guess: ['vx', 'vy'],
    target: ['target-x', 'target-y', 'target-step'],
  };
  for (const l of locks) ids.push(...(fixed[l] ?? []));
  if (locks.includes('physics'))
    for (const p of systemById(system)?.params ?? []) {
      const id = paramFieldId(p.name);
      if (p.kind === 'pair') ids.push(`${id}-x`, `${id}-y`);
      else ids.push(id);
    }
  return ids;
}

export interface Enforced {
  /** The scenario to run: `next` itself when it kept every locked value, null when refused. */
  scenario: Scenario | null;
  /** The locks whose values `next` would have changed (put back, or the reason for refusing). */
  kept: LockPart[];
}

/** `next` with the locked values of `base` (see the rule at the top). */
export function enforceLocks(next: Scenario, base: Scenario, locks: readonly LockPart[]): Enforced {
  const kept = locks.filter((l) => {
    const probe = cloneScenario(next);
    COPY[l](probe, base);
    return JSON.stringify(probe) !== JSON.stringify(next);
  });
  if (kept.length === 0) return { scenario: next, kept };
  // Another system: its physics, targets and controls mean other things, so they cannot be kept.
  if (next.system !== base.system && kept.some((l) => l === 'system' || l === 'physics' || l === 'target'))
    return { scenario: null, kept };
  const out = cloneScenario(next);
  for (const l of kept) COPY[l](out, base);
  return { scenario: validateProblem(out).length === 0 ? out : null, kept };
}

/** "the step size and the optimizer" (an English list of the locks' words). */
export function lockList(locks: readonly LockPart[]): string {
  const words = locks.map((l) => LOCK_WORDS[l]);
  return words.length <= 1 ? (words[0] ?? '') : `${words.slice(0, -1).join(', ')} and ${words.at(-1)}`;
}
