/**
 * The parameter fields and the preset menu. Each field is a text input (so whatever the user types
 * stays, even when it is not a number) with its unit and a message slot beside it; the panel reports
 * every keystroke to the controller, which validates and answers through the store. A field being
 * edited is never overwritten from the store.
 */
import { PRESETS } from '../../core/index.ts';
import type { FieldId } from '../fields.ts';
import { FIELDS } from '../fields.ts';
import type { AppStore } from '../store.ts';

export interface PanelEvents {
  fieldInput(id: FieldId, text: string): void;
  preset(id: string): void;
}

export class ParameterPanel {
  private readonly store: AppStore;
  private readonly inputs = new Map<FieldId, HTMLInputElement>();
  private readonly errors = new Map<FieldId, HTMLElement>();
  private readonly preset: HTMLSelectElement;
  private readonly other: HTMLElement;
  private readonly legend: HTMLElement;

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
    for (const p of PRESETS) preset.add(new Option(p.label, p.id));
    preset.add(new Option('Custom (edited or from a link)', ''));
    preset.addEventListener('change', () => events.preset(preset.value));

    for (const f of FIELDS) {
      const wrap = document.createElement('div');
      wrap.className = 'field';
      wrap.dataset.field = f.id;
      const id = `field-${f.id}`;
      const label = document.createElement('label');
      label.htmlFor = id;
      label.textContent = f.label;
      label.title = f.help;
      const input = document.createElement('input');
      input.id = id;
      input.type = 'text';
      input.inputMode = 'decimal';
      input.autocomplete = 'off';
      input.spellcheck = false;
      input.dataset.testid = id;
      input.title = f.help;
      input.setAttribute('aria-describedby', `error-${f.id}`);
      input.addEventListener('input', () => events.fieldInput(f.id, input.value));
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
      // The target's fields go in their own group, after the physics and the optimizer.
      const group = f.id.startsWith('target-') ? 'target' : 'main';
      (fieldsEl.querySelector<HTMLElement>(`[data-group="${group}"]`) ?? fieldsEl).appendChild(wrap);
      this.inputs.set(f.id, input);
      this.errors.set(f.id, error);
    }
  }

  draw(): void {
    const s = this.store;
    if (this.preset.value !== s.presetId) this.preset.value = s.presetId;
    for (const f of FIELDS) {
      const input = this.inputs.get(f.id)!;
      const text = s.fieldTexts[f.id];
      if (input.value !== text && document.activeElement !== input) input.value = text;
      const msg = s.fieldErrors[f.id] ?? '';
      const err = this.errors.get(f.id)!;
      if (err.textContent !== msg) err.textContent = msg;
      err.hidden = msg === '';
      input.setAttribute('aria-invalid', msg === '' ? 'false' : 'true');
    }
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
