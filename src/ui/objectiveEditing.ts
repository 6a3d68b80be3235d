/**
 * The controls and keyframes of a scenario as the app edits them: the controls mode, the effort weight
 * lambda and one row of texts per keyframe (step, target x and y, optional target velocity, weight).
 * Like fields.ts: pure functions of the scenario and the texts, no DOM. What the user types stays in
 * the texts even when it is wrong; `checkObjectives` hands them to the one field pipeline (form.ts),
 * which the settings fields use too: the core's validation names each problem at its field, what is
 * allowed comes from the core, and only the values that are fine on their own are applied, so the
 * last good settings keep running.
 *
 * Field ids (also the inputs' data-testid; each message's data-testid is `error-<id>`):
 *   `controls`, `effort`, and per keyframe i: `kf-i-step`, `kf-i-x`, `kf-i-y`, `kf-i-vx`, `kf-i-vy`,
 *   `kf-i-weight`, and on a system of several bodies `kf-i-body` (the particle, counted from 1).
 */
import { cloneScenario } from '../core/index.ts';
import type { ControlMode, Keyframe, Scenario } from '../core/index.ts';
import { checkForm, parseFieldText, readPath } from './form.ts';
import type { FormEntry } from './form.ts';
import { bodyInfoOf, bodyOfKeyframe, parseParticle } from './keyframeBodies.ts';
import { localDecimal } from './numberLocale.ts';

/** The editable numbers of one keyframe. */
export type KeyframeKey = 'step' | 'x' | 'y' | 'vx' | 'vy' | 'weight';
export const KEYFRAME_KEYS: readonly KeyframeKey[] = ['step', 'x', 'y', 'vx', 'vy', 'weight'];
/** Every text of a keyframe row: its numbers and, on a system of several bodies, its particle. */
export type KeyframeTextKey = KeyframeKey | 'body';

export interface KeyframeRowTexts {
  step: string;
  x: string;
  y: string;
  vx: string;
  vy: string;
  weight: string;
  /** Whether the keyframe has a target velocity (vx, vy are ignored when not). */
  velocityOn: boolean;
  /**
   * The particle it addresses, counted from 1 (body + 1; keyframeBodies.ts), edited only on a system of
   * several bodies (a rope); field id `kf-i-body`.
   */
  body: string;
}

export interface ObjectiveTexts {
  effort: string;
  keyframes: KeyframeRowTexts[];
}

/** Label and unit per keyframe value (what is allowed is the core's to say: form.ts asks it). */
export const KEYFRAME_FIELD_INFO: Record<KeyframeKey, { label: string; unit: string }> = {
  step: { label: 'step k', unit: '' },
  x: { label: 'x', unit: 'm' },
  y: { label: 'y', unit: 'm' },
  vx: { label: 'vx', unit: 'm/s' },
  vy: { label: 'vy', unit: 'm/s' },
  weight: { label: 'weight', unit: '' },
};

export const keyframeFieldId = (i: number, key: KeyframeTextKey): string => `kf-${i}-${key}`;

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
  if ((key === 'vx' || key === 'vy') && !k.velocity) return 0;
  return readPath({ keyframes: [k] }, keyframePath(0, key)) as number;
}

/** The particle text of keyframe k in scenario s (its body, else the model's default, from 1). */
const particleText = (s: Scenario, k: Keyframe): string => String(bodyOfKeyframe(s, k) + 1);

export function rowTextsOf(k: Keyframe, s: Scenario): KeyframeRowTexts {
  const row = { velocityOn: k.velocity !== null, body: particleText(s, k) } as KeyframeRowTexts;
  for (const key of KEYFRAME_KEYS) row[key] = localDecimal(String(keyframeValue(k, key)));
  return row;
}

export function objectiveTextsOf(s: Scenario): ObjectiveTexts {
  return { effort: localDecimal(String(s.effort)), keyframes: s.keyframes.map((k) => rowTextsOf(k, s)) };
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
    texts.effort = localDecimal(String(s.effort));
  if (texts.keyframes.length !== s.keyframes.length) {
    texts.keyframes = s.keyframes.map((k) => rowTextsOf(k, s));
    for (const id of Object.keys(errors)) if (id.startsWith('kf-')) delete errors[id];
    return;
  }
  s.keyframes.forEach((k, i) => {
    const row = texts.keyframes[i]!;
    if (row.velocityOn !== (k.velocity !== null)) row.velocityOn = k.velocity !== null;
    const particle = particleText(s, k);
    if (errors[keyframeFieldId(i, 'body')] === undefined && parseFieldText(row.body) !== Number(particle))
      row.body = particle;
    for (const key of KEYFRAME_KEYS) {
      if (errors[keyframeFieldId(i, key)] !== undefined) continue;
      if (!row.velocityOn && (key === 'vx' || key === 'vy')) continue;
      const v = keyframeValue(k, key);
      if (parseFieldText(row[key]) !== v) row[key] = localDecimal(String(v));
    }
  });
}

/** Appends the row texts of the keyframe just added at the end of s, keeping every other row as typed. */
export function appendKeyframeTexts(texts: ObjectiveTexts, s: Scenario): void {
  const k = s.keyframes[s.keyframes.length - 1];
  if (k) texts.keyframes.push(rowTextsOf(k, s));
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

/** The panel's texts as entries of the one pipeline (a target velocity's texts only while it is on). */
function objectiveEntries(texts: ObjectiveTexts): FormEntry[] {
  const entries: FormEntry[] = [{ id: 'effort', kind: 'number', path: 'effort', text: texts.effort }];
  texts.keyframes.forEach((row, i) => {
    for (const key of KEYFRAME_KEYS) {
      if (!row.velocityOn && (key === 'vx' || key === 'vy')) continue;
      entries.push({
        id: keyframeFieldId(i, key),
        kind: 'number',
        path: keyframePath(i, key),
        text: row[key],
      });
    }
  });
  return entries;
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
  // The particle of each keyframe, on a system of several bodies: counted from 1 in the field, so it
  // is checked here against the core model's count (keyframeBodies.ts), and a bad one keeps the
  // keyframe on its last good body.
  const info = bodyInfoOf(base);
  const bodyErrors: Record<string, string> = {};
  const bodies: (number | null)[] = texts.keyframes.map((row, i) => {
    if (info.count < 2) return null;
    const r = parseParticle(row.body, info);
    if ('body' in r) return r.body;
    bodyErrors[keyframeFieldId(i, 'body')] = r.message;
    return null;
  });
  const check = checkForm(base, objectiveEntries(texts), {
    restTo: 'controls',
    // The controls mode (only while it is fine), each keyframe's velocity switch and good particle,
    // before the values.
    prepare: (s, errors) => {
      s.controls = errors.controls === undefined ? controls : base.controls;
      texts.keyframes.forEach((row, i) => {
        const k = s.keyframes[i];
        if (!k) return;
        if (row.velocityOn && !k.velocity) k.velocity = [0, 0];
        if (!row.velocityOn) k.velocity = null;
        const body = bodies[i];
        if (body !== null && body !== undefined) k.body = body;
      });
    },
  });
  return { errors: { ...check.errors, ...bodyErrors }, scenario: check.scenario };
}

/**
 * A keyframe at `step` with its target at (x, y), appended to a copy of the scenario; on `body` (an
 * index from 0) when given, else on the model's default body.
 */
export function withKeyframe(s: Scenario, step: number, x: number, y: number, body?: number): Scenario {
  const out = cloneScenario(s);
  out.keyframes.push({
    step,
    position: [x, y],
    velocity: null,
    weight: 1,
    ...(body === undefined ? {} : { body }),
  });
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
