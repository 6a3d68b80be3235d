/**
 * The parameter fields and the preset menu. Each number field is a text input (so whatever the user
 * types stays, even when it is not a number) with its unit and a message slot beside it; the optimizer
 * and the gradient method are selects. The panel reports every keystroke and choice to the controller,
 * which validates and answers through the store. A field being edited is never overwritten from the
 * store.
 *
 * Layout: the fields go into the fieldsets of index.html by group (simulation, the system's physics,
 * optimizer and gradient, target). The physics fieldset is generated from the system's parameter
 * table (fields.ts systemFields: label, unit, help from `describe`, choices as a select) and rebuilt
 * when the scenario's system changes; the system menu above the presets lists the registry's systems
 * and the preset menu only the chosen system's presets. The optimizer group adapts to the chosen method: the step-size label
 * says what the step means for it, the momentum field shows only for momentum, and slots under the
 * step size and the gradient method hold the stability gauge and the gradient info (drawn by their
 * own views).
 */
import { OPTIMIZERS, SYSTEMS, menuSystems, systemById } from '../../core/index.ts';
import type { FieldId } from '../fields.ts';
import { CHOICE_FIELDS, FIELDS, paramFieldId, presetsOf, systemFields } from '../fields.ts';
import type { AppStore } from '../store.ts';
import { setAttr, setHidden, setText } from '../domPatch.ts';

export interface PanelEvents {
  fieldInput(id: FieldId, text: string): void;
  preset(id: string): void;
  /** The system menu: switch to system `id` (its first preset). */
  system(id: string): void;
}

/** Which fieldset each general field goes in (fields not listed go in 'main'), in display order. */
const GROUPS: Record<string, readonly FieldId[]> = {
  optimizer: ['optimizer', 'step-size', 'momentum', 'max-iterations', 'gradient'],
  target: ['target-x', 'target-y'],
};

/** A field as the panel builds it: a text input, or a select with its options. */
interface FieldView {
  id: FieldId;
  label: string;
  unit: string;
  help: string;
  options?: readonly { value: string; label: string }[];
}

export class ParameterPanel {
  private readonly store: AppStore;
  private readonly inputs = new Map<FieldId, HTMLInputElement | HTMLSelectElement>();
  private readonly errors = new Map<FieldId, HTMLElement>();
  private readonly wraps = new Map<FieldId, HTMLElement>();
  private readonly labels = new Map<FieldId, HTMLLabelElement>();
  private readonly preset: HTMLSelectElement;
  private readonly systemSelect: HTMLSelectElement;
  private readonly events: PanelEvents;
  private readonly fieldsEl: HTMLElement;
  /** The system whose parameter fields are built, and their ids. */
  private builtSystem = '';
  private systemIds: FieldId[] = [];
  private readonly other: HTMLElement;
  private readonly legend: HTMLElement;
  /**
   * Under the physics fields: the system's warning that its time discretization is unstable with
   * these settings (System.stabilityWarning), with one button per remedy; its message as drawn.
   */
  private readonly stability: HTMLElement;
  private stabilityShown = '';
  /** Under the step size: the stability gauge (drawn by StabilityGauge). */
  readonly gaugeSlot: HTMLElement;
  /** Under the gradient method: which method ran, its cost, and the live check (drawn by Readout). */
  readonly gradientInfo: HTMLElement;
  readonly gradientCheck: HTMLElement;

  constructor(
    fieldsEl: HTMLElement,
    systemSelect: HTMLSelectElement,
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
    this.events = events;
    this.fieldsEl = fieldsEl;
    this.systemSelect = systemSelect;
    // The lazily loaded systems are in the menu before their chunk (choosing one loads it).
    for (const sys of menuSystems()) systemSelect.add(new Option(sys.title, sys.id));
    systemSelect.addEventListener('change', () => events.system(systemSelect.value));
    preset.addEventListener('change', () => events.preset(preset.value));

    const all: FieldView[] = [
      ...FIELDS.map((f) => ({ id: f.id, label: f.label, unit: f.unit, help: f.help })),
      ...CHOICE_FIELDS.map((c) => ({ id: c.id, label: c.label, unit: '', help: c.help, options: c.options })),
    ];
    for (const f of all) this.build(f);
    const grouped = new Set(Object.values(GROUPS).flat());
    for (const f of all) if (!grouped.has(f.id)) this.group('main').appendChild(this.wraps.get(f.id)!);
    for (const [name, ids] of Object.entries(GROUPS))
      for (const id of ids) this.group(name).appendChild(this.wraps.get(id)!);
    this.buildSystem();
    this.stability = document.createElement('div');
    this.stability.className = 'stability-warning';
    this.stability.dataset.testid = 'stability-warning';
    this.stability.setAttribute('role', 'status');
    this.stability.hidden = true;
    this.group('physics').after(this.stability);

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

  /** The fieldset of a group in index.html (the fields' container when it has none). */
  private group(name: string): HTMLElement {
    return this.fieldsEl.querySelector<HTMLElement>(`[data-group="${name}"]`) ?? this.fieldsEl;
  }

  /** Builds one field (label, input or select, unit, message slot) and keeps its elements. */
  private build(f: FieldView): HTMLElement {
    const wrap = document.createElement('div');
    wrap.className = 'field';
    wrap.dataset.field = f.id;
    const id = `field-${f.id}`;
    const label = document.createElement('label');
    label.htmlFor = id;
    label.textContent = f.label;
    label.title = f.help;
    let input: HTMLInputElement | HTMLSelectElement;
    if (f.options) {
      const select = document.createElement('select');
      for (const o of f.options) select.add(new Option(o.label, o.value));
      select.addEventListener('change', () => this.events.fieldInput(f.id, select.value));
      wrap.classList.add('choice');
      input = select;
    } else {
      const text = document.createElement('input');
      text.type = 'text';
      text.inputMode = 'decimal';
      text.autocomplete = 'off';
      text.spellcheck = false;
      text.addEventListener('input', () => this.events.fieldInput(f.id, text.value));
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
    return wrap;
  }

  /**
   * (Re)builds the physics fieldset from the scenario's system table, its legend the system's title,
   * and the preset menu from that system's presets (plus "Custom").
   */
  private buildSystem(): void {
    const system = systemById(this.store.scenario.system) ?? SYSTEMS[0]!;
    if (system.id === this.builtSystem) return;
    this.builtSystem = system.id;
    for (const id of this.systemIds) {
      this.wraps.get(id)?.remove();
      this.inputs.delete(id);
      this.errors.delete(id);
      this.wraps.delete(id);
      this.labels.delete(id);
    }
    const fields = systemFields(system);
    const views: FieldView[] = [
      ...fields.numbers.map((f) => ({ id: f.id, label: f.label, unit: f.unit, help: f.help })),
      ...fields.choices.map((c) => ({
        id: c.id,
        label: c.label,
        unit: '',
        help: c.help,
        options: c.options,
      })),
    ];
    const physics = this.group('physics');
    for (const v of views) physics.appendChild(this.build(v));
    this.systemIds = views.map((v) => v.id);
    const legend = physics.querySelector('legend');
    if (legend) legend.textContent = `Physics: ${system.title.toLowerCase()}`;
    physics.title = system.describe;
    this.preset.replaceChildren();
    for (const p of presetsOf(system.id)) this.preset.add(new Option(p.label, p.id));
    this.preset.add(new Option('Custom (edited or from a link)', ''));
  }

  draw(): void {
    const s = this.store;
    this.buildSystem();
    if (this.systemSelect.value !== s.scenario.system) this.systemSelect.value = s.scenario.system;
    if (this.preset.value !== s.presetId) this.preset.value = s.presetId;
    for (const [id, input] of this.inputs) {
      const text = s.fieldTexts[id] ?? '';
      if (input.value !== text && document.activeElement !== input) input.value = text;
      const msg = s.fieldErrors[id] ?? '';
      const err = this.errors.get(id)!;
      setText(err, msg);
      setHidden(err, msg === '');
      setAttr(input, 'aria-invalid', msg === '' ? 'false' : 'true');
    }
    // The optimizer group follows the method that runs.
    const method = OPTIMIZERS[s.scenario.optimizer.method];
    const meaning = method.stepSize;
    const stepLabel = this.labels.get('step-size')!;
    if (stepLabel.textContent !== meaning.label) {
      stepLabel.textContent = meaning.label;
      stepLabel.title = meaning.help;
      this.inputs.get('step-size')!.title = meaning.help;
    }
    this.wraps.get('step-size')!.classList.toggle('unused', !meaning.used);
    // β matters only to a method that reads it; a bad β being fixed stays visible.
    const momentumWrap = this.wraps.get('momentum')!;
    setHidden(momentumWrap, !method.usesMomentum && s.fieldErrors.momentum === undefined);

    this.drawStability();

    const other = s.otherErrors.join(' ');
    setText(this.other, other);
    setHidden(this.other, other === '');
    const n = s.scenario.keyframes.length;
    setText(this.legend, n > 1 ? `Target (keyframe ${s.selectedKeyframe + 1} of ${n})` : 'Target');
  }

  /**
   * The stability warning of the scenario that runs (the last good settings), rebuilt only when its
   * message changes. A remedy goes through the fields' own path (validation, undo), as if typed.
   */
  private drawStability(): void {
    const s = this.store.scenario;
    const warning = systemById(s.system)?.stabilityWarning?.(s.params, s.dt) ?? null;
    const message = warning?.message ?? '';
    if (message === this.stabilityShown) return;
    this.stabilityShown = message;
    const el = this.stability;
    el.replaceChildren();
    setHidden(el, warning === null);
    if (warning === null) return;
    const text = document.createElement('p');
    text.textContent = message;
    el.append(text);
    for (const r of warning.remedies) {
      const button = document.createElement('button');
      button.type = 'button';
      button.textContent = r.label;
      button.dataset.testid = 'stability-remedy';
      button.addEventListener('click', () => {
        for (const [name, value] of Object.entries(r.params ?? {}))
          this.events.fieldInput(paramFieldId(name), String(value));
        if (r.dt !== undefined) this.events.fieldInput('dt', String(r.dt));
      });
      el.append(button);
    }
  }

  /** Whether the user is typing in one of the fields (then its text is theirs). */
  editing(): boolean {
    return [...this.inputs.values()].includes(document.activeElement as HTMLInputElement);
  }
}
