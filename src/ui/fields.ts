/**
 * The settings fields of the app: which scenario value each edits (its path in the core's terms), its
 * label, unit and help, and whether a change warm-starts. Their texts are checked by the one field
 * pipeline (form.ts), which the keyframe panel uses too: parsing, the core's validation, the messages
 * and what is allowed all come from there and from the core. Pure functions, no DOM.
 */
import { OPTIMIZERS, OPTIMIZER_METHODS, SYSTEMS, systemById } from '../core/index.ts';
import type { ParamSpec, Preset, Scenario, System } from '../core/index.ts';
import { checkForm, parseFieldText, rangeText, readPath } from './form.ts';
import type { FormEntry } from './form.ts';
import { localDecimal } from './numberLocale.ts';

/**
 * A field's id (its input is `field-<id>`, its message `error-<id>`): the general fields' fixed ids
 * ('steps', 'dt', 'target-x', …, 'optimizer', 'gradient'), and for the system's parameters the
 * parameter's name ('gravity', 'drag'), a pair's as `<name>-x` / `<name>-y` ('wind-x').
 */
export type FieldId = string;

/** Fields that pick one of a few named values (a select, not a number). */
export type ChoiceFieldId = string;

export interface FieldSpec {
  id: FieldId;
  label: string;
  /** Unit shown after the field, or '' when it has none. */
  unit: string;
  /** Short help (tooltip and screen readers). */
  help: string;
  /** Whether a change restarts from the current controls (target moves) or from the initial guess. */
  warmStart: boolean;
  /**
   * The scenario value this field edits, as the core's field path given the selected keyframe: reading,
   * writing and claiming the core's messages all go through it (form.ts). What is allowed is the
   * core's to say (form.ts asks its validation), never restated here.
   */
  path(keyframe: number): string;
  /** What is allowed, when a ParamSpec row says it (form.ts rangeText); else the core's validation is asked. */
  allowed?: string;
  /** 'system': one of the system's parameters (generated from its table), in the physics fieldset. */
  group?: 'system';
}

export const FIELDS: readonly FieldSpec[] = [
  {
    id: 'steps',
    label: 'Steps N',
    unit: '',
    help: 'Number of timesteps: the trajectory has states x₀ … x_N',
    warmStart: false,
    path: () => 'steps',
  },
  {
    id: 'target-step',
    label: 'Target step k',
    unit: '',
    help: 'The timestep at which the arc must reach the target',
    warmStart: false,
    path: (k) => `keyframes[${k}].step`,
  },
  {
    id: 'dt',
    label: 'Timestep dt',
    unit: 's',
    help: 'Length of one explicit Euler step',
    warmStart: false,
    path: () => 'dt',
  },
  {
    id: 'step-size',
    label: 'GD step size',
    unit: '',
    help: 'Gradient-descent step: u ← u − step · dφ/du (the lecture uses 0.01)',
    warmStart: false,
    path: () => 'optimizer.stepSize',
  },
  {
    id: 'vx',
    label: 'Initial guess vx',
    unit: 'm/s',
    help: 'Initial x velocity the optimization starts from (control c1)',
    warmStart: false,
    path: () => 'start.velocity[0]',
  },
  {
    id: 'vy',
    label: 'Initial guess vy',
    unit: 'm/s',
    help: 'Initial y velocity the optimization starts from (control c2)',
    warmStart: false,
    path: () => 'start.velocity[1]',
  },
  {
    id: 'target-x',
    label: 'Target x',
    unit: 'm',
    help: 'Where the arc must be at step k (drag the target or use the arrow keys)',
    warmStart: true,
    path: (k) => `keyframes[${k}].position[0]`,
  },
  {
    id: 'target-y',
    label: 'Target y',
    unit: 'm',
    help: 'Where the arc must be at step k (drag the target or use the arrow keys)',
    warmStart: true,
    path: (k) => `keyframes[${k}].position[1]`,
  },
  // Optimizer settings beyond the step size.
  {
    id: 'momentum',
    label: 'Momentum β',
    unit: '',
    help: 'Nesterov momentum: the share of the last step carried into the next (0 = plain GD)',
    warmStart: false,
    path: () => 'optimizer.momentum',
  },
  {
    id: 'max-iterations',
    label: 'Max iterations',
    unit: '',
    help: 'The run stops after this many iterations (iteration limit)',
    warmStart: false,
    path: () => 'optimizer.maxIterations',
  },
];

export interface ChoiceSpec {
  id: ChoiceFieldId;
  label: string;
  help: string;
  options: readonly { value: string; label: string }[];
  /** The scenario value this select edits (the core's field path). */
  path(): string;
  /** 'system': one of the system's parameters (generated from its table). */
  group?: 'system';
}

/** The select fields: which optimizer and which gradient method (applied like the number fields). */
export const CHOICE_FIELDS: readonly ChoiceSpec[] = [
  {
    id: 'optimizer',
    label: 'Optimizer',
    help: 'How the controls are updated from the gradient',
    options: OPTIMIZER_METHODS.map((m) => ({ value: m, label: OPTIMIZERS[m].label })),
    path: () => 'optimizer.method',
  },
  {
    id: 'gradient',
    label: 'Gradient',
    help: 'How dφ/du is computed; auto picks the adjoint when the controls outnumber the objective terms',
    options: [
      { value: 'auto', label: 'auto' },
      { value: 'forward', label: 'forward sensitivities' },
      { value: 'adjoint', label: 'adjoint' },
      { value: 'fd', label: 'finite differences' },
    ],
    path: () => 'gradient',
  },
];

// ---- The system's parameter fields, generated from its ParamSpec table ----------------------------

/** Ids of the general fields, which a parameter's field id must not take. */
const GENERAL_IDS = new Set<string>([...FIELDS.map((f) => f.id), ...CHOICE_FIELDS.map((c) => c.id)]);

/** A parameter's field id: its name ('param-<name>' if a general field already has that id). */
export const paramFieldId = (name: string): string => (GENERAL_IDS.has(name) ? `param-${name}` : name);

/** The help text of a parameter: its table's plain words, as a sentence. */
const helpOf = (spec: ParamSpec): string =>
  `${spec.describe.charAt(0).toUpperCase()}${spec.describe.slice(1)}`;

/** A pair component's label: "Wind w" → "Wind wx", "Floor normal" → "Floor normal x". */
function componentLabel(label: string, axis: 'x' | 'y'): string {
  const last = label.split(' ').pop() ?? '';
  return last.length === 1 ? `${label}${axis}` : `${label} ${axis}`;
}

/** The system's parameter fields: a number field per scalar, two per pair, a select per choice. */
export interface SystemFields {
  numbers: readonly FieldSpec[];
  choices: readonly ChoiceSpec[];
}

const generated = new WeakMap<System, SystemFields>();

/** The fields of a system's parameter table (made once per system). */
export function systemFields(system: System): SystemFields {
  let out = generated.get(system);
  if (out) return out;
  const numbers: FieldSpec[] = [];
  const choices: ChoiceSpec[] = [];
  for (const spec of system.params) {
    const id = paramFieldId(spec.name);
    const base = { unit: spec.unit, help: helpOf(spec), warmStart: false, group: 'system' as const };
    if (spec.kind === 'number') {
      numbers.push({
        ...base,
        id,
        label: spec.label,
        allowed: rangeText(spec),
        path: () => `params.${spec.name}`,
      });
    } else if (spec.kind === 'pair') {
      (['x', 'y'] as const).forEach((axis, c) =>
        numbers.push({
          ...base,
          id: `${id}-${axis}`,
          label: componentLabel(spec.label, axis),
          help: `${helpOf(spec)} (${axis} component)`,
          allowed: rangeText(spec),
          path: () => `params.${spec.name}[${c}]`,
        }),
      );
    } else {
      choices.push({
        id,
        label: spec.label,
        help: helpOf(spec),
        options: spec.choices.map((o) => ({ value: o.value, label: o.label })),
        path: () => `params.${spec.name}`,
        group: 'system',
      });
    }
  }
  out = { numbers, choices };
  generated.set(system, out);
  return out;
}

/** The presets of a system, in menu order (the first is the system's default scenario). */
export function presetsOf(systemId: string): readonly Preset[] {
  return systemById(systemId)?.presets ?? [];
}

/** The system of a scenario (the point mass for one whose system is unknown: validation says so). */
function systemOf(s: Scenario): System {
  return systemById(s.system) ?? SYSTEMS[0]!;
}

/** Every number field of a scenario: the general ones, then its system's parameters. */
export function numberFieldsOf(s: Scenario): readonly FieldSpec[] {
  return [...FIELDS, ...systemFields(systemOf(s)).numbers];
}

/** Every select of a scenario: the optimizer and gradient method, then its system's choice parameters. */
export function choiceFieldsOf(s: Scenario): readonly ChoiceSpec[] {
  return [...CHOICE_FIELDS, ...systemFields(systemOf(s)).choices];
}

export type FieldTexts = Record<FieldId, string>;

/** The selected keyframe, clamped to the keyframes the scenario has. */
const selected = (s: Scenario, keyframe: number): number => Math.min(keyframe, s.keyframes.length - 1);

/** The number a field shows for a scenario. */
function fieldValue(spec: FieldSpec, s: Scenario, keyframe: number): number {
  return readPath(s, spec.path(selected(s, keyframe))) as number;
}

/** The text a field shows for a scenario value (the shortest that reads back as the same number). */
export function fieldTextOf(spec: FieldSpec, s: Scenario, keyframe: number): string {
  return localDecimal(String(fieldValue(spec, s, keyframe)));
}

export function fieldTextsOf(s: Scenario, keyframe: number): FieldTexts {
  const out: FieldTexts = {};
  for (const f of numberFieldsOf(s)) out[f.id] = fieldTextOf(f, s, keyframe);
  for (const c of choiceFieldsOf(s)) out[c.id] = String(readPath(s, c.path()));
  return out;
}

export { parseFieldText };

export interface FieldCheck {
  /** Message per field with a problem (what is wrong and what is allowed). */
  fieldErrors: Partial<Record<FieldId, string>>;
  /** Problems that belong to no field (for example a too costly gradient method). */
  otherErrors: string[];
  /**
   * The scenario to run: the last good one with every field applied that has no problem of its own,
   * or null when even that is not valid (a combination of fields is wrong).
   */
  scenario: Scenario | null;
}

/** The settings fields as entries of the one pipeline (form.ts). */
function fieldEntries(base: Scenario, keyframe: number, texts: FieldTexts): FormEntry[] {
  const k = selected(base, keyframe);
  return [
    ...numberFieldsOf(base).map((f): FormEntry => ({
      id: f.id,
      kind: 'number',
      path: f.path(k),
      text: texts[f.id] ?? '',
      allowed: f.allowed,
    })),
    ...choiceFieldsOf(base).map((c): FormEntry => ({
      id: c.id,
      kind: 'choice',
      path: c.path(),
      text: texts[c.id] ?? '',
      options: c.options.map((o) => o.value),
    })),
  ];
}

/**
 * Checks all field texts against the last good scenario. The fields are checked together (k must not
 * exceed N), so an error can appear on a field the user did not touch; the message says why.
 */
export function checkFields(base: Scenario, keyframe: number, texts: FieldTexts): FieldCheck {
  const check = checkForm(base, fieldEntries(base, keyframe, texts));
  return { fieldErrors: check.errors, otherErrors: check.rest, scenario: check.scenario };
}

/** Which fields differ between two scenarios (to decide between a warm and a cold restart). */
export function changedFields(a: Scenario, b: Scenario, keyframe: number): FieldId[] {
  // The system's fields too (b's: a field a lacks reads as undefined there, so it counts as changed).
  const numbers = numberFieldsOf(b)
    .filter((f) => !Object.is(fieldValue(f, a, keyframe), fieldValue(f, b, keyframe)))
    .map((f) => f.id);
  const choices = choiceFieldsOf(b)
    .filter((c) => readPath(a, c.path()) !== readPath(b, c.path()))
    .map((c) => c.id);
  return [...numbers, ...choices];
}
