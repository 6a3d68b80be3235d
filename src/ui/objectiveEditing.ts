/**
 * The controls and keyframes of a scenario as the app edits them: the controls mode, the effort weight
 * lambda and one row of texts per keyframe (step, target x and y, optional target velocity, weight).
 * Like fields.ts: pure functions of the scenario and the texts, no DOM. What the user types stays in
 * the texts even when it is wrong; `checkObjectives` turns the texts into a candidate scenario with the
 * core's validation (`validateProblem`, `errorsFor`) and names each problem at its field, and applies
 * only the values that are fine on their own, so the last good settings keep running.
 *
 * Field ids (also the inputs' data-testid; each message's data-testid is `error-<id>`):
 *   `controls`, `effort`, and per keyframe i: `kf-i-step`, `kf-i-x`, `kf-i-y`, `kf-i-vx`, `kf-i-vy`,
 *   `kf-i-weight`.
 */
import { LIMITS, cloneScenario, errorsFor, validateProblem } from '../core/index.ts';
import type { ControlMode, Keyframe, Scenario, ValidationError } from '../core/index.ts';
import { parseFieldText } from './fields.ts';

/** The editable numbers of one keyframe. */
export type KeyframeKey = 'step' | 'x' | 'y' | 'vx' | 'vy' | 'weight';
export const KEYFRAME_KEYS: readonly KeyframeKey[] = ['step', 'x', 'y', 'vx', 'vy', 'weight'];

export interface KeyframeRowTexts {
  step: string;
  x: string;
  y: string;
  vx: string;
  vy: string;
  weight: string;
  /** Whether the keyframe has a target velocity (vx, vy are ignored when not). */
  velocityOn: boolean;
}

export interface ObjectiveTexts {
  effort: string;
  keyframes: KeyframeRowTexts[];
}

/** Label, unit and what is allowed, per keyframe value. */
export const KEYFRAME_FIELD_INFO: Record<KeyframeKey, { label: string; unit: string; allowed: string }> = {
  step: { label: 'step k', unit: '', allowed: 'a whole timestep from 0 to N' },
  x: { label: 'x', unit: 'm', allowed: coordAllowed() },
  y: { label: 'y', unit: 'm', allowed: coordAllowed() },
  vx: { label: 'vx', unit: 'm/s', allowed: coordAllowed() },
  vy: { label: 'vy', unit: 'm/s', allowed: coordAllowed() },
  weight: {
    label: 'weight',
    unit: '',
    allowed: `a number greater than 0 and at most ${LIMITS.maxWeight.toExponential(0)}`,
  },
};

export const EFFORT_ALLOWED = `a number from 0 to ${LIMITS.maxWeight.toExponential(0)}`;

function coordAllowed(): string {
  const m = LIMITS.maxCoordinate.toExponential(0);
  return `a number from −${m} to ${m}`;
}

export const keyframeFieldId = (i: number, key: KeyframeKey): string => `kf-${i}-${key}`;

/** The core's field path of a keyframe value (for `errorsFor`). */
function keyframePath(i: number, key: KeyframeKey): string {
  switch (key) {
    case 'step':
      return `keyframes[${i}].step`;
    case 'x':
      return `keyframes[${i}].position[0]`;
    case 'y':
      return `keyframes[${i}].position[1]`;
    case 'vx':
      return `keyframes[${i}].velocity[0]`;
    case 'vy':
      return `keyframes[${i}].velocity[1]`;
    case 'weight':
      return `keyframes[${i}].weight`;
  }
}

/** The scenario's value of a keyframe field (vx, vy: the target velocity, or 0 when it has none). */
export function keyframeValue(k: Keyframe, key: KeyframeKey): number {
  switch (key) {
    case 'step':
      return k.step;
    case 'x':
      return k.position[0];
    case 'y':
      return k.position[1];
    case 'vx':
      return k.velocity ? k.velocity[0] : 0;
    case 'vy':
      return k.velocity ? k.velocity[1] : 0;
    case 'weight':
      return k.weight;
  }
}

function writeKeyframeValue(k: Keyframe, key: KeyframeKey, v: number): void {
  switch (key) {
    case 'step':
      k.step = v;
      return;
    case 'x':
      k.position[0] = v;
      return;
    case 'y':
      k.position[1] = v;
      return;
    case 'vx':
    case 'vy':
      if (!k.velocity) return; // only written when the velocity target is on
      k.velocity[key === 'vx' ? 0 : 1] = v;
      return;
    case 'weight':
      k.weight = v;
      return;
  }
}

export function rowTextsOf(k: Keyframe): KeyframeRowTexts {
  const row = { velocityOn: k.velocity !== null } as KeyframeRowTexts;
  for (const key of KEYFRAME_KEYS) row[key] = String(keyframeValue(k, key));
  return row;
}

export function objectiveTextsOf(s: Scenario): ObjectiveTexts {
  return { effort: String(s.effort), keyframes: s.keyframes.map(rowTextsOf) };
}

/**
 * Brings the texts up to date with a scenario changed elsewhere (a drag, the target fields, a preset):
 * a text is replaced only when it has no message and does not already read as the scenario's value
 * (so "5.0" being typed is not rewritten as "5"). A different number of keyframes resets the rows.
 */
export function refreshObjectiveTexts(
  texts: ObjectiveTexts,
  errors: Record<string, string>,
  s: Scenario,
): void {
  if (errors.effort === undefined && parseFieldText(texts.effort) !== s.effort)
    texts.effort = String(s.effort);
  if (texts.keyframes.length !== s.keyframes.length) {
    texts.keyframes = s.keyframes.map(rowTextsOf);
    for (const id of Object.keys(errors)) if (id.startsWith('kf-')) delete errors[id];
    return;
  }
  s.keyframes.forEach((k, i) => {
    const row = texts.keyframes[i]!;
    if (row.velocityOn !== (k.velocity !== null)) row.velocityOn = k.velocity !== null;
    for (const key of KEYFRAME_KEYS) {
      if (errors[keyframeFieldId(i, key)] !== undefined) continue;
      if (!row.velocityOn && (key === 'vx' || key === 'vy')) continue;
      const v = keyframeValue(k, key);
      if (parseFieldText(row[key]) !== v) row[key] = String(v);
    }
  });
}

/** Appends the row texts of a keyframe just added at the end, keeping every other row as typed. */
export function appendKeyframeTexts(texts: ObjectiveTexts, k: Keyframe): void {
  texts.keyframes.push(rowTextsOf(k));
}

/**
 * Removes row i of the texts and its messages, and renumbers the messages of the rows after it, so
 * what is typed in the other rows (and their messages) stays.
 */
export function removeKeyframeTexts(texts: ObjectiveTexts, errors: Record<string, string>, i: number): void {
  texts.keyframes.splice(i, 1);
  const moved: Record<string, string> = {};
  for (const id of Object.keys(errors)) {
    const m = /^kf-(\d+)-(.+)$/.exec(id);
    if (!m) continue;
    const row = Number(m[1]);
    const message = errors[id]!;
    delete errors[id];
    if (row > i) moved[`kf-${row - 1}-${m[2]}`] = message;
    else if (row < i) moved[id] = message;
  }
  Object.assign(errors, moved);
}

export interface ObjectiveCheck {
  /** Message per field id with a problem. */
  errors: Record<string, string>;
  /** The scenario to run (the last good one with every good value applied), or null when none is valid. */
  scenario: Scenario | null;
}

const sentence = (m: string): string => `${m.charAt(0).toUpperCase()}${m.slice(1)}.`;

function notANumber(text: string, allowed: string): string {
  return text.trim() === ''
    ? `Enter a value: ${allowed}.`
    : `“${text.trim()}” is not a number; enter ${allowed}.`;
}

/** Writes every value of the texts that parses (skipping `skip` ids) into a copy of `base`. */
function applyTexts(
  base: Scenario,
  controls: ControlMode,
  texts: ObjectiveTexts,
  skip: Record<string, string>,
): Scenario {
  const s = cloneScenario(base);
  s.controls = controls;
  const effort = parseFieldText(texts.effort);
  if (effort !== null && skip.effort === undefined) s.effort = effort;
  texts.keyframes.forEach((row, i) => {
    const k = s.keyframes[i];
    if (!k) return;
    if (row.velocityOn && !k.velocity) k.velocity = [0, 0];
    if (!row.velocityOn) k.velocity = null;
    for (const key of KEYFRAME_KEYS) {
      if (skip[keyframeFieldId(i, key)] !== undefined) continue;
      const v = parseFieldText(row[key]);
      if (v !== null) writeKeyframeValue(k, key, v);
    }
  });
  return s;
}

/**
 * Checks the controls mode, the effort text and every keyframe row against the last good scenario.
 * Problems that belong to the controls choice as a whole (a gradient method too costly for this many
 * controls) are named at the controls selector.
 */
export function checkObjectives(
  base: Scenario,
  controls: ControlMode,
  texts: ObjectiveTexts,
): ObjectiveCheck {
  const errors: Record<string, string> = {};
  if (parseFieldText(texts.effort) === null) errors.effort = notANumber(texts.effort, EFFORT_ALLOWED);
  texts.keyframes.forEach((row, i) => {
    for (const key of KEYFRAME_KEYS) {
      if (!row.velocityOn && (key === 'vx' || key === 'vy')) continue;
      if (parseFieldText(row[key]) === null)
        errors[keyframeFieldId(i, key)] = notANumber(row[key], KEYFRAME_FIELD_INFO[key].allowed);
    }
  });
  const candidate = applyTexts(base, controls, texts, {});
  const problems: ValidationError[] = validateProblem(candidate);
  const claimed = new Set<ValidationError>();
  const claim = (id: string, path: string): void => {
    const mine = errorsFor(problems, path);
    mine.forEach((e) => claimed.add(e));
    if (mine.length > 0 && errors[id] === undefined)
      errors[id] = mine.map((e) => sentence(e.message)).join(' ');
  };
  claim('effort', 'effort');
  texts.keyframes.forEach((_, i) => {
    for (const key of KEYFRAME_KEYS) claim(keyframeFieldId(i, key), keyframePath(i, key));
  });
  const rest = problems.filter((e) => !claimed.has(e));
  if (rest.length > 0 && errors.controls === undefined)
    errors.controls = rest.map((e) => `${e.field}: ${e.message}.`).join(' ');

  if (Object.keys(errors).length === 0) return { errors, scenario: candidate };
  // Keep the last good value of every field with a problem; the controls mode only when it is fine.
  const partial = applyTexts(base, errors.controls === undefined ? controls : base.controls, texts, errors);
  return { errors, scenario: validateProblem(partial).length === 0 ? partial : null };
}

/** A keyframe at `step` with its target at (x, y), appended to a copy of the scenario. */
export function withKeyframe(s: Scenario, step: number, x: number, y: number): Scenario {
  const out = cloneScenario(s);
  out.keyframes.push({ step, position: [x, y], velocity: null, weight: 1 });
  return out;
}

/** The scenario without keyframe i (never its last one: then the scenario comes back unchanged). */
export function withoutKeyframe(s: Scenario, i: number): Scenario {
  const out = cloneScenario(s);
  if (out.keyframes.length > 1 && i >= 0 && i < out.keyframes.length) out.keyframes.splice(i, 1);
  return out;
}

/** The scenario with keyframe i pinned or unpinned (`pinned` is written only while true). */
export function withPin(s: Scenario, i: number, pinned: boolean): Scenario {
  const out = cloneScenario(s);
  const k = out.keyframes[i];
  if (!k) return out;
  if (pinned) k.pinned = true;
  else delete k.pinned;
  return out;
}
