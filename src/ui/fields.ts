/**
 * The parameter fields of the app: which scenario value each edits, what is allowed (said beside the
 * field when the text is wrong), and how the text of all fields becomes a candidate scenario. Pure
 * functions of the scenario and the texts, no DOM, so they are easy to reason about and to test.
 *
 * Validation is the core's (`validateProblem`): the UI only turns text into numbers and maps the core's
 * field paths back to its fields with `errorsFor`.
 */
import {
  LIMITS,
  POINT_MASS_PARAMS,
  cloneScenario,
  errorsFor,
  numberParam,
  pairParam,
  validateProblem,
} from '../core/index.ts';

/** The point mass's range of parameter `name`, from its table (src/core/systems/pointMass.ts). */
function pointMassRange(name: string): { min: number; max: number } {
  const spec = POINT_MASS_PARAMS.find((p) => p.name === name);
  if (spec === undefined || spec.kind === 'choice')
    throw new Error(`no numeric point-mass parameter ${name}`);
  return spec;
}
import type { Scenario, ValidationError } from '../core/index.ts';

export type FieldId =
  | 'steps'
  | 'target-step'
  | 'dt'
  | 'gravity'
  | 'step-size'
  | 'vx'
  | 'vy'
  | 'target-x'
  | 'target-y'
  | 'drag'
  | 'wind-x'
  | 'wind-y'
  | 'momentum'
  | 'max-iterations'
  | ChoiceFieldId;

/** Fields that pick one of a few named values (a select, not a number). */
export type ChoiceFieldId = 'optimizer' | 'gradient';

export interface FieldSpec {
  id: FieldId;
  label: string;
  /** Unit shown after the field, or '' when it has none. */
  unit: string;
  /** Short help (tooltip and screen readers). */
  help: string;
  /** What is allowed, said when the text is not a number at all. */
  allowed: string;
  /** Whether a change restarts from the current controls (target moves) or from the initial guess. */
  warmStart: boolean;
  /** The core's field path of this value, for `errorsFor`, given the selected keyframe. */
  path(keyframe: number): string;
  read(s: Scenario, keyframe: number): number;
  write(s: Scenario, keyframe: number, v: number): void;
}

const kf = (s: Scenario, k: number) => s.keyframes[Math.min(k, s.keyframes.length - 1)]!;
const coord = `a number from −${LIMITS.maxCoordinate.toExponential(0)} to ${LIMITS.maxCoordinate.toExponential(0)}`;

export const FIELDS: readonly FieldSpec[] = [
  {
    id: 'steps',
    label: 'Steps N',
    unit: '',
    help: 'Number of timesteps: the trajectory has states x₀ … x_N',
    allowed: `a whole number from 1 to ${LIMITS.maxSteps}`,
    warmStart: false,
    path: () => 'steps',
    read: (s) => s.steps,
    write: (s, _k, v) => void (s.steps = v),
  },
  {
    id: 'target-step',
    label: 'Target step k',
    unit: '',
    help: 'The timestep at which the arc must reach the target',
    allowed: 'a whole timestep from 0 to N',
    warmStart: false,
    path: (k) => `keyframes[${k}].step`,
    read: (s, k) => kf(s, k).step,
    write: (s, k, v) => void (kf(s, k).step = v),
  },
  {
    id: 'dt',
    label: 'Timestep dt',
    unit: 's',
    help: 'Length of one explicit Euler step',
    allowed: `a number greater than 0 and at most ${LIMITS.maxDt}`,
    warmStart: false,
    path: () => 'dt',
    read: (s) => s.dt,
    write: (s, _k, v) => void (s.dt = v),
  },
  {
    id: 'gravity',
    label: 'Gravity g',
    unit: 'm/s²',
    help: 'Gravitational acceleration, pulling towards −y (9.8 on Earth)',
    allowed: `a number from −${pointMassRange('gravity').max} to ${pointMassRange('gravity').max}`,
    warmStart: false,
    path: () => 'params.gravity',
    read: (s) => numberParam(s.params, 'gravity'),
    write: (s, _k, v) => void (s.params.gravity = v),
  },
  {
    id: 'step-size',
    label: 'GD step size',
    unit: '',
    help: 'Gradient-descent step: u ← u − step · dφ/du (the lecture uses 0.01)',
    allowed: `a number greater than 0 and at most ${LIMITS.maxStepSize.toExponential(0)}`,
    warmStart: false,
    path: () => 'optimizer.stepSize',
    read: (s) => s.optimizer.stepSize,
    write: (s, _k, v) => void (s.optimizer.stepSize = v),
  },
  {
    id: 'vx',
    label: 'Initial guess vx',
    unit: 'm/s',
    help: 'Initial x velocity the optimization starts from (control c1)',
    allowed: coord,
    warmStart: false,
    path: () => 'start.velocity[0]',
    read: (s) => s.start.velocity[0],
    write: (s, _k, v) => void (s.start.velocity[0] = v),
  },
  {
    id: 'vy',
    label: 'Initial guess vy',
    unit: 'm/s',
    help: 'Initial y velocity the optimization starts from (control c2)',
    allowed: coord,
    warmStart: false,
    path: () => 'start.velocity[1]',
    read: (s) => s.start.velocity[1],
    write: (s, _k, v) => void (s.start.velocity[1] = v),
  },
  {
    id: 'target-x',
    label: 'Target x',
    unit: 'm',
    help: 'Where the arc must be at step k (drag the target or use the arrow keys)',
    allowed: coord,
    warmStart: true,
    path: (k) => `keyframes[${k}].position[0]`,
    read: (s, k) => kf(s, k).position[0],
    write: (s, k, v) => void (kf(s, k).position[0] = v),
  },
  {
    id: 'target-y',
    label: 'Target y',
    unit: 'm',
    help: 'Where the arc must be at step k (drag the target or use the arrow keys)',
    allowed: coord,
    warmStart: true,
    path: (k) => `keyframes[${k}].position[1]`,
    read: (s, k) => kf(s, k).position[1],
    write: (s, k, v) => void (kf(s, k).position[1] = v),
  },
  // Physics beyond the lecture: quadratic air drag −c |v − w| (v − w) and a constant wind w.
  {
    id: 'drag',
    label: 'Air drag c',
    unit: '1/m',
    help: 'Quadratic drag coefficient: acceleration −c |v − w| (v − w); 0 is the lecture (no air)',
    allowed: `a number from 0 to ${pointMassRange('drag').max}`,
    warmStart: false,
    path: () => 'params.drag',
    read: (s) => numberParam(s.params, 'drag'),
    write: (s, _k, v) => void (s.params.drag = v),
  },
  {
    id: 'wind-x',
    label: 'Wind wx',
    unit: 'm/s',
    help: 'Constant wind, x component (felt only through drag)',
    allowed: coord,
    warmStart: false,
    path: () => 'params.wind[0]',
    read: (s) => pairParam(s.params, 'wind')[0],
    write: (s, _k, v) => void (pairParam(s.params, 'wind')[0] = v),
  },
  {
    id: 'wind-y',
    label: 'Wind wy',
    unit: 'm/s',
    help: 'Constant wind, y component (felt only through drag)',
    allowed: coord,
    warmStart: false,
    path: () => 'params.wind[1]',
    read: (s) => pairParam(s.params, 'wind')[1],
    write: (s, _k, v) => void (pairParam(s.params, 'wind')[1] = v),
  },
  // Optimizer settings beyond the step size.
  {
    id: 'momentum',
    label: 'Momentum β',
    unit: '',
    help: 'Nesterov momentum: the share of the last step carried into the next (0 = plain GD)',
    allowed: 'a number at least 0 and below 1',
    warmStart: false,
    path: () => 'optimizer.momentum',
    read: (s) => s.optimizer.momentum,
    write: (s, _k, v) => void (s.optimizer.momentum = v),
  },
  {
    id: 'max-iterations',
    label: 'Max iterations',
    unit: '',
    help: 'The run stops after this many iterations (iteration limit)',
    allowed: `a whole number from 1 to ${LIMITS.maxIterations}`,
    warmStart: false,
    path: () => 'optimizer.maxIterations',
    read: (s) => s.optimizer.maxIterations,
    write: (s, _k, v) => void (s.optimizer.maxIterations = v),
  },
];

export interface ChoiceSpec {
  id: ChoiceFieldId;
  label: string;
  help: string;
  options: readonly { value: string; label: string }[];
  path(): string;
  read(s: Scenario): string;
  write(s: Scenario, v: string): void;
}

/** The select fields: which optimizer and which gradient method (applied like the number fields). */
export const CHOICE_FIELDS: readonly ChoiceSpec[] = [
  {
    id: 'optimizer',
    label: 'Optimizer',
    help: 'How the controls are updated from the gradient',
    options: [
      { value: 'gd', label: 'Fixed-step GD' },
      { value: 'gd-line-search', label: 'GD + line search' },
      { value: 'momentum', label: 'Momentum (Nesterov)' },
      { value: 'adam', label: 'Adam' },
      { value: 'gauss-newton', label: 'Gauss–Newton / LM' },
      { value: 'lbfgs', label: 'L-BFGS (quasi-Newton)' },
    ],
    path: () => 'optimizer.method',
    read: (s) => s.optimizer.method,
    write: (s, v) => void (s.optimizer.method = v as Scenario['optimizer']['method']),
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
    read: (s) => s.gradient,
    write: (s, v) => void (s.gradient = v as Scenario['gradient']),
  },
];

export type FieldTexts = Record<FieldId, string>;

/** The text a field shows for a scenario value (the shortest that reads back as the same number). */
export function fieldTextOf(spec: FieldSpec, s: Scenario, keyframe: number): string {
  return String(spec.read(s, keyframe));
}

export function fieldTextsOf(s: Scenario, keyframe: number): FieldTexts {
  const out = {} as FieldTexts;
  for (const f of FIELDS) out[f.id] = fieldTextOf(f, s, keyframe);
  for (const c of CHOICE_FIELDS) out[c.id] = c.read(s);
  return out;
}

/** Reads a field's text as a number; null when it is not one (empty, letters, a comma decimal). */
export function parseFieldText(text: string): number | null {
  const t = text.trim().replace(/^−/, '-');
  if (t === '' || !/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(t)) return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : null;
}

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

const sentence = (m: string): string => `${m.charAt(0).toUpperCase()}${m.slice(1)}.`;

/**
 * Checks all field texts against the last good scenario. The fields are checked together (k must not
 * exceed N), so an error can appear on a field the user did not touch; the message says why.
 */
export function checkFields(base: Scenario, keyframe: number, texts: FieldTexts): FieldCheck {
  const fieldErrors: Partial<Record<FieldId, string>> = {};
  const candidate = cloneScenario(base);
  for (const f of FIELDS) {
    const v = parseFieldText(texts[f.id]);
    if (v === null) {
      fieldErrors[f.id] =
        texts[f.id].trim() === ''
          ? `Enter a value: ${f.allowed}.`
          : `“${texts[f.id].trim()}” is not a number; enter ${f.allowed}.`;
      continue;
    }
    f.write(candidate, keyframe, v);
  }
  for (const c of CHOICE_FIELDS) {
    if (c.options.some((o) => o.value === texts[c.id])) c.write(candidate, texts[c.id]);
    else fieldErrors[c.id] = `Choose one of ${c.options.map((o) => o.value).join(', ')}.`;
  }
  const errors: ValidationError[] = validateProblem(candidate);
  const claimed = new Set<ValidationError>();
  for (const f of FIELDS) {
    const mine = errorsFor(errors, f.path(keyframe));
    mine.forEach((e) => claimed.add(e));
    if (mine.length > 0 && fieldErrors[f.id] === undefined) {
      fieldErrors[f.id] = mine.map((e) => sentence(e.message)).join(' ');
    }
  }
  for (const c of CHOICE_FIELDS) {
    const mine = errorsFor(errors, c.path());
    mine.forEach((e) => claimed.add(e));
    if (mine.length > 0 && fieldErrors[c.id] === undefined) {
      fieldErrors[c.id] = mine.map((e) => sentence(e.message)).join(' ');
    }
  }
  const otherErrors = errors.filter((e) => !claimed.has(e)).map((e) => `${e.field}: ${e.message}`);

  let scenario: Scenario | null = null;
  if (Object.keys(fieldErrors).length === 0 && otherErrors.length === 0) scenario = candidate;
  else {
    // Apply only the fields that are fine on their own; keep the last good value of the others.
    const partial = cloneScenario(base);
    for (const f of FIELDS) {
      if (fieldErrors[f.id] !== undefined) continue;
      const v = parseFieldText(texts[f.id]);
      if (v !== null) f.write(partial, keyframe, v);
    }
    for (const c of CHOICE_FIELDS) if (fieldErrors[c.id] === undefined) c.write(partial, texts[c.id]);
    if (validateProblem(partial).length === 0) scenario = partial;
  }
  return { fieldErrors, otherErrors, scenario };
}

/** Which fields differ between two scenarios (to decide between a warm and a cold restart). */
export function changedFields(a: Scenario, b: Scenario, keyframe: number): FieldId[] {
  const numbers = FIELDS.filter((f) => !Object.is(f.read(a, keyframe), f.read(b, keyframe))).map((f) => f.id);
  const choices = CHOICE_FIELDS.filter((c) => c.read(a) !== c.read(b)).map((c) => c.id);
  return [...numbers, ...choices];
}
