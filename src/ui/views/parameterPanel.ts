/**
 * The parameter fields and the preset menu. Each number field is a text input (so whatever the user
 * types stays, even when it is not a number) with its unit and a message slot beside it; the optimizer
 * and the gradient method are selects. The panel reports every keystroke and choice to the controller,
 * which validates and answers through the store. A field being edited is never overwritten from the
 * store.
 *
 * Layout: the fields go into the fieldsets of index.html by group (simulation, air drag and wind,
 * optimizer and gradient, target). The optimizer group adapts to the chosen method: the step-size label
 * says what the step means for it, the momentum field shows only for momentum, and slots under the
 * step size and the gradient method hold the stability gauge and the gradient info (drawn by their
 * own views).
 */
import { PRESETS, systemById } from '../../core/index.ts';
import type { Preset } from '../../core/index.ts';
import type { OptimizerMethod } from '../../core/index.ts';
import type { ChoiceFieldId, FieldId } from '../fields.ts';
import { CHOICE_FIELDS, FIELDS } from '../fields.ts';
import type { AppStore } from '../store.ts';

export interface PanelEvents {
  fieldInput(id: FieldId, text: string): void;
  preset(id: string): void;
}

/** Which fieldset each field goes in (fields not listed go in 'main'), in display order. */
const GROUPS: Record<string, readonly FieldId[]> = {
  physics: ['drag', 'wind-x', 'wind-y'],
  optimizer: ['optimizer', 'step-size', 'momentum', 'max-iterations', 'gradient'],
  target: ['target-x', 'target-y'],
};

/** What the step size means for each optimizer: label and help. */
const STEP_MEANING: Record<OptimizerMethod, { label: string; help: string }> = {
  gd: {
    label: 'GD step size',
    help: 'Gradient-descent step: u ← u − step · dφ/du (the lecture uses 0.01)',
  },
  'gd-line-search': {
    label: 'Initial trial step',
    help: 'Line search: the first iteration tries this step, later ones grow the last accepted one; it is halved until φ falls enough (Armijo)',
  },
  momentum: {
    label: 'Step size (learning rate)',
    help: 'Nesterov momentum: v ← β v + dφ/du; u ← u − step · (dφ/du + β v)',
  },
  adam: {
    label: 'Learning rate',
    help: 'Adam: each component moves by about this much per iteration, scaled by its gradient history',
  },
  'gauss-newton': {
    label: 'Step size (unused)',
    help: 'Gauss–Newton solves for its own step (damped by Levenberg–Marquardt); this value is not used',
  },
  lbfgs: {
    label: 'First trial step',
    help: 'L-BFGS: the first line search tries this step along −dφ/du; later ones try the quasi-Newton step 1 (strong Wolfe conditions)',
  },
};

/**
 * Whether the app's parameter fields can edit a preset's system: they read the point mass's gravity,
 * drag and wind (fields.ts) until the fields come from the system's own table (systems-ui); until
 * then the menu offers only the presets of systems that have those three (a rope preset would make
 * the drag field throw). The CLI runs every preset.
 */
function fieldsCanEdit(p: Preset): boolean {
  const system = systemById(p.scenario().system);
  return (
    system !== undefined &&
    ['gravity', 'drag', 'wind'].every((name) => system.params.some((q) => q.name === name))
  );
}

export class ParameterPanel {
  private readonly store: AppStore;
  private readonly inputs = new Map<FieldId, HTMLInputElement | HTMLSelectElement>();
  private readonly errors = new Map<FieldId, HTMLElement>();
  private readonly wraps = new Map<FieldId, HTMLElement>();
  private readonly labels = new Map<FieldId, HTMLLabelElement>();
  private readonly preset: HTMLSelectElement;
  private readonly other: HTMLElement;
  private readonly legend: HTMLElement;
  /** Under the step size: the stability gauge (drawn by StabilityGauge). */
  readonly gaugeSlot: HTMLElement;
  /** Under the gradient method: which method ran, its cost, and the live check (drawn by Readout). */
  readonly gradientInfo: HTMLElement;
  readonly gradientCheck: HTMLElement;

  constructor(
    fieldsEl: HTMLElement,
    preset: HTMLSelectElement,
    other: HTMLElement,
    legend: HTMLElement,
    store: AppStore,
    events: PanelEvents,
  ) {
    this.store = store;
    this.preset = preset;
    this.other = other;
    this.legend = legend;
    for (const p of PRESETS) if (fieldsCanEdit(p)) preset.add(new Option(p.label, p.id));
    preset.add(new Option('Custom (edited or from a link)', ''));
    preset.addEventListener('change', () => events.preset(preset.value));

    const all: { id: FieldId; label: string; unit: string; help: string; choice?: ChoiceFieldId }[] = [
      ...FIELDS.map((f) => ({ id: f.id, label: f.label, unit: f.unit, help: f.help })),
      ...CHOICE_FIELDS.map((c) => ({ id: c.id, label: c.label, unit: '', help: c.help, choice: c.id })),
    ];
    for (const f of all) {
      const wrap = document.createElement('div');
      wrap.className = 'field';
      wrap.dataset.field = f.id;
      const id = `field-${f.id}`;
      const label = document.createElement('label');
      label.htmlFor = id;
      label.textContent = f.label;
      label.title = f.help;
      let input: HTMLInputElement | HTMLSelectElement;
      if (f.choice) {
        const select = document.createElement('select');
        for (const o of CHOICE_FIELDS.find((c) => c.id === f.choice)!.options)
          select.add(new Option(o.label, o.value));
        select.addEventListener('change', () => events.fieldInput(f.id, select.value));
        wrap.classList.add('choice');
        input = select;
      } else {
        const text = document.createElement('input');
        text.type = 'text';
        text.inputMode = 'decimal';
        text.autocomplete = 'off';
        text.spellcheck = false;
        text.addEventListener('input', () => events.fieldInput(f.id, text.value));
        input = text;
      }
      input.id = id;
      input.dataset.testid = id;
      input.title = f.help;
      input.setAttribute('aria-describedby', `error-${f.id}`);
      const unit = document.createElement('span');
      unit.className = 'unit';
      unit.textContent = f.unit;
      const error = document.createElement('p');
      error.className = 'field-error';
      error.id = `error-${f.id}`;
      error.dataset.testid = `error-${f.id}`;
      error.setAttribute('aria-live', 'polite');
      error.hidden = true;
      wrap.append(label, input, unit, error);
      this.inputs.set(f.id, input);
      this.errors.set(f.id, error);
      this.wraps.set(f.id, wrap);
      this.labels.set(f.id, label);
    }

    const group = (name: string): HTMLElement =>
      fieldsEl.querySelector<HTMLElement>(`[data-group="${name}"]`) ?? fieldsEl;
    const grouped = new Set(Object.values(GROUPS).flat());
    for (const f of all) if (!grouped.has(f.id)) group('main').appendChild(this.wraps.get(f.id)!);
    for (const [name, ids] of Object.entries(GROUPS))
      for (const id of ids) group(name).appendChild(this.wraps.get(id)!);

    this.gaugeSlot = document.createElement('div');
    this.gaugeSlot.className = 'gauge-slot';
    this.wraps.get('step-size')!.after(this.gaugeSlot);
    const info = document.createElement('div');
    info.className = 'gradient-info';
    this.gradientInfo = document.createElement('p');
    this.gradientInfo.dataset.testid = 'gradient-info';
    this.gradientInfo.setAttribute('aria-live', 'off');
    this.gradientCheck = document.createElement('p');
    this.gradientCheck.dataset.testid = 'gradient-check';
    info.append(this.gradientInfo, this.gradientCheck);
    this.wraps.get('gradient')!.after(info);
  }

  draw(): void {
    const s = this.store;
    if (this.preset.value !== s.presetId) this.preset.value = s.presetId;
    for (const [id, input] of this.inputs) {
      const text = s.fieldTexts[id];
      if (input.value !== text && document.activeElement !== input) input.value = text;
      const msg = s.fieldErrors[id] ?? '';
      const err = this.errors.get(id)!;
      if (err.textContent !== msg) err.textContent = msg;
      err.hidden = msg === '';
      input.setAttribute('aria-invalid', msg === '' ? 'false' : 'true');
    }
    // The optimizer group follows the method that runs.
    const method = s.scenario.optimizer.method;
    const meaning = STEP_MEANING[method];
    const stepLabel = this.labels.get('step-size')!;
    if (stepLabel.textContent !== meaning.label) {
      stepLabel.textContent = meaning.label;
      stepLabel.title = meaning.help;
      this.inputs.get('step-size')!.title = meaning.help;
    }
    this.wraps.get('step-size')!.classList.toggle('unused', method === 'gauss-newton');
    // β matters only for momentum; a bad β being fixed stays visible.
    const momentumWrap = this.wraps.get('momentum')!;
    momentumWrap.hidden = method !== 'momentum' && s.fieldErrors.momentum === undefined;

    const other = s.otherErrors.join(' ');
    if (this.other.textContent !== other) this.other.textContent = other;
    this.other.hidden = other === '';
    const n = s.scenario.keyframes.length;
    this.legend.textContent = n > 1 ? `Target (keyframe ${s.selectedKeyframe + 1} of ${n})` : 'Target';
  }

  /** Whether the user is typing in one of the fields (then its text is theirs). */
  editing(): boolean {
    return [...this.inputs.values()].includes(document.activeElement as HTMLInputElement);
  }
}
