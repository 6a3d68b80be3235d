/**
 * The "Controls and keyframes" panel: the controls mode (initial velocity, per-step god forces, both),
 * the effort weight lambda (marked "no effect" and disabled without force controls), and one row per
 * keyframe: its step, target x and y, an optional target velocity (a toggle and vx, vy), its weight,
 * its miss at the current iterate (from the worker's frame), pin and remove. Every value is a text
 * input whose text stays even when it is wrong, with its message under the row; the controller
 * validates (objectiveEditing.ts) and answers through the store. A field being edited is never
 * overwritten from the store. The panel sits below the first screen, so viewTable.ts builds it from its own
 * chunk (lazyView.ts); the compromise notice over the chart is compromiseNotice.ts.
 */
import { LIMITS, STANDARD_CONTROL_MODES, keyframeWarnings, systemById } from '../../core/index.ts';
import type { ControlMode, ControlModeSpec } from '../../core/index.ts';
import { formatNumber } from '../format.ts';
import type { KeyframeKey, KeyframeTextKey } from '../objectiveEditing.ts';
import { KEYFRAME_FIELD_INFO, keyframeFieldId } from '../objectiveEditing.ts';
import { bodyInfoOf, bodyOfKeyframe, particleLabel } from '../keyframeBodies.ts';
import type { AppStore } from '../store.ts';
import { setAttr, setHidden, setText } from '../domPatch.ts';

export interface KeyframePanelEvents {
  controls(mode: ControlMode): void;
  effortInput(text: string): void;
  keyframeInput(i: number, key: KeyframeTextKey, text: string): void;
  velocityToggle(i: number, on: boolean): void;
  togglePin(i: number): void;
  remove(i: number): void;
  add(): void;
}

const HINT_ONE_BODY =
  'Press on any point of the arc and drag to add a keyframe at that timestep. On a focused target: arrows move it, P pins it, Delete removes it.';
const HINT_CHAIN =
  'Press on any particle of the chain (or of a ghost chain) and drag to add a keyframe on that particle at that timestep; or add one here and type its particle and step. On a focused target: arrows move it, P pins it, Delete removes it.';

interface Row {
  el: HTMLElement;
  title: HTMLElement;
  inputs: Record<KeyframeKey, HTMLInputElement>;
  velocityCells: HTMLElement[];
  velocity: HTMLInputElement;
  residual: HTMLElement;
  pin: HTMLButtonElement;
  remove: HTMLButtonElement;
  errors: HTMLElement;
  errorEls: Record<KeyframeKey, HTMLElement>;
  /** The particle field (a rope's; hidden on a system of one body), its label and its message. */
  bodyCell: HTMLElement;
  bodyLabel: HTMLElement;
  body: HTMLInputElement;
  bodyError: HTMLElement;
  /** Under the particle field: the core's warning about the keyframe's body (pinned or held). */
  bodyWarning: HTMLElement;
}

function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  className = '',
  text = '',
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text) e.textContent = text;
  return e;
}

export class KeyframePanel {
  private readonly store: AppStore;
  private readonly events: KeyframePanelEvents;
  /** The control modes the select lists now (joined), so it is rebuilt only when the system changes. */
  private controlModesKey = '';
  private readonly controls: HTMLSelectElement;
  private readonly controlsError: HTMLElement;
  private readonly effort: HTMLInputElement;
  private readonly effortNote: HTMLElement;
  private readonly effortError: HTMLElement;
  private readonly list: HTMLElement;
  private readonly addButton: HTMLButtonElement;
  private rows: Row[] = [];
  /** The row count before "Add keyframe" was pressed: the new row's first field takes the focus. */
  private focusAdded: number | null = null;
  private readonly hint: HTMLElement;

  /** `root`: the panel's body (filled here). */
  constructor(root: HTMLElement, store: AppStore, events: KeyframePanelEvents) {
    this.store = store;
    this.events = events;

    const top = el('div', 'objective-fields');
    // Controls mode.
    const cWrap = el('div', 'field');
    const cLabel = el('label', '', 'Controls u');
    cLabel.htmlFor = 'field-controls';
    cLabel.title =
      'Which controls the optimizer may change: the initial velocity (the lecture), an acceleration aᵢ at every step (god forces), or both';
    this.controls = el('select');
    this.controls.id = 'field-controls';
    this.controls.dataset.testid = 'field-controls';
    this.controls.title = cLabel.title;
    this.controls.setAttribute('aria-describedby', 'error-controls');
    this.drawControlModes();
    this.controls.addEventListener('change', () => events.controls(this.controls.value));
    this.controlsError = this.errorEl('controls');
    cWrap.append(cLabel, this.controls, el('span', 'unit'), this.controlsError);
    // Effort weight.
    const eWrap = el('div', 'field');
    const eLabel = el('label', '', 'Effort weight λ');
    eLabel.htmlFor = 'field-effort';
    eLabel.title = 'Weight of the effort term λ · Σ|aᵢ|² (acts only on per-step forces)';
    this.effort = this.textInput('field-effort', 'error-effort');
    this.effort.title = eLabel.title;
    this.effort.addEventListener('input', () => events.effortInput(this.effort.value));
    this.effortNote = el('p', 'field-note', 'No effect: there are no force controls.');
    this.effortNote.dataset.testid = 'effort-note';
    this.effortError = this.errorEl('effort');
    eWrap.append(eLabel, this.effort, el('span', 'unit'), this.effortNote, this.effortError);
    top.append(cWrap, eWrap);

    const hint = el('p', 'hint', HINT_ONE_BODY);
    this.hint = hint;
    this.list = el('div', 'kf-list');
    this.list.dataset.testid = 'keyframe-list';
    this.addButton = el('button', 'kf-add', '+ Add keyframe');
    this.addButton.type = 'button';
    this.addButton.dataset.testid = 'kf-add';
    this.addButton.title = 'Add keyframe: half-way along the arc, where the arc is now';
    this.addButton.setAttribute('aria-label', this.addButton.title);
    this.addButton.addEventListener('click', () => {
      this.focusAdded = this.store.objectiveTexts.keyframes.length;
      events.add();
    });
    root.append(top, hint, this.list, this.addButton);
  }

  private textInput(id: string, describedBy: string): HTMLInputElement {
    const input = el('input');
    input.id = id;
    input.type = 'text';
    input.inputMode = 'decimal';
    input.autocomplete = 'off';
    input.spellcheck = false;
    input.dataset.testid = id;
    input.setAttribute('aria-describedby', describedBy);
    return input;
  }

  private errorEl(id: string): HTMLElement {
    const e = el('p', 'field-error');
    e.id = `error-${id}`;
    e.dataset.testid = `error-${id}`;
    e.setAttribute('aria-live', 'polite');
    e.hidden = true;
    return e;
  }

  private makeRow(i: number): Row {
    const row = el('div', 'kf-row');
    row.dataset.keyframe = String(i);
    const title = el('span', 'kf-title');
    const inputs = {} as Record<KeyframeKey, HTMLInputElement>;
    const cells: Record<KeyframeKey, HTMLElement> = {} as Record<KeyframeKey, HTMLElement>;
    const errors = el('div', 'kf-errors');
    const errorEls = {} as Record<KeyframeKey, HTMLElement>;
    for (const key of ['step', 'x', 'y', 'weight', 'vx', 'vy'] as const) {
      const id = keyframeFieldId(i, key);
      const info = KEYFRAME_FIELD_INFO[key];
      const cell = el('label', `kf-cell kf-${key}`);
      cell.htmlFor = id;
      const name = el('span', 'kf-label', info.unit ? `${info.label} (${info.unit})` : info.label);
      const input = this.textInput(id, `error-${id}`);
      input.addEventListener('input', () => this.events.keyframeInput(i, key, input.value));
      cell.append(name, input);
      inputs[key] = input;
      cells[key] = cell;
      const err = this.errorEl(id);
      errorEls[key] = err;
      errors.append(err);
    }
    // The particle it addresses (counted from 1), on a system of several bodies (a rope).
    const bodyId = keyframeFieldId(i, 'body');
    const bodyCell = el('label', 'kf-cell kf-body');
    bodyCell.htmlFor = bodyId;
    const bodyLabel = el('span', 'kf-label', 'particle');
    const body = this.textInput(bodyId, `error-${bodyId}`);
    body.inputMode = 'numeric';
    body.addEventListener('input', () => this.events.keyframeInput(i, 'body', body.value));
    bodyCell.append(bodyLabel, body);
    bodyCell.hidden = true;
    const bodyError = this.errorEl(bodyId);
    errors.prepend(bodyError);
    const bodyWarning = el('p', 'kf-warning');
    bodyWarning.dataset.testid = `warning-${bodyId}`;
    bodyWarning.setAttribute('aria-live', 'polite');
    bodyWarning.hidden = true;
    errors.append(bodyWarning);
    const vCell = el('label', 'kf-cell kf-vtoggle');
    const velocity = el('input');
    velocity.type = 'checkbox';
    velocity.dataset.testid = `kf-${i}-velocity`;
    velocity.addEventListener('change', () => this.events.velocityToggle(i, velocity.checked));
    vCell.append(velocity, el('span', 'kf-label', 'target velocity'));
    const residual = el('span', 'kf-residual');
    residual.dataset.testid = `kf-${i}-residual`;
    residual.title = 'Distance from the arc’s point at step k to this target, at the current iterate';
    const pin = el('button', 'kf-pin');
    pin.type = 'button';
    pin.dataset.testid = `kf-${i}-pin`;
    pin.addEventListener('click', () => this.events.togglePin(i));
    const remove = el('button', 'kf-remove', 'Remove');
    remove.type = 'button';
    remove.dataset.testid = `kf-${i}-remove`;
    remove.addEventListener('click', () => this.events.remove(i));
    const actions = el('span', 'kf-actions');
    actions.append(pin, remove);
    row.append(
      title,
      bodyCell,
      cells.step,
      cells.x,
      cells.y,
      cells.weight,
      residual,
      actions,
      vCell,
      cells.vx,
      cells.vy,
      errors,
    );
    return {
      el: row,
      title,
      inputs,
      velocityCells: [cells.vx, cells.vy],
      velocity,
      residual,
      pin,
      remove,
      errors,
      errorEls,
      bodyCell,
      bodyLabel,
      body,
      bodyError,
      bodyWarning,
    };
  }

  /** The control modes the scenario's system offers (its descriptors' labels), rebuilt when the system changes. */
  private drawControlModes(): void {
    const modes = this.controlModes();
    const key = modes.map((m) => m.id).join(',');
    if (key === this.controlModesKey) return;
    this.controlModesKey = key;
    this.controls.replaceChildren();
    for (const m of modes) this.controls.add(new Option(m.label, m.id));
  }

  private controlModes(): readonly ControlModeSpec[] {
    return systemById(this.store.scenario.system)?.controlModes ?? STANDARD_CONTROL_MODES;
  }

  draw(): void {
    const s = this.store;
    const sc = s.scenario;
    const errors = s.objectiveErrors;
    this.drawControlModes();
    if (this.controls.value !== s.controlsText) this.controls.value = s.controlsText;
    this.showError(this.controlsError, this.controls, errors.controls);
    if (this.effort.value !== s.objectiveTexts.effort && document.activeElement !== this.effort)
      this.effort.value = s.objectiveTexts.effort;
    // The effort weight acts on per-step inputs only.
    const noForces = this.controlModes().find((m) => m.id === s.controlsText)?.inputs === 'none';
    // Drawn with every frame while the run moves: only what changed is written (domPatch.ts).
    if (this.effort.disabled !== noForces) this.effort.disabled = noForces;
    setHidden(this.effortNote, !noForces);
    this.showError(this.effortError, this.effort, errors.effort);

    const texts = s.objectiveTexts.keyframes;
    while (this.rows.length < texts.length) {
      const r = this.makeRow(this.rows.length);
      this.list.append(r.el);
      this.rows.push(r);
    }
    while (this.rows.length > texts.length) this.rows.pop()!.el.remove();
    // A superseded run's misses are to the targets it had (before the last move): none until the run's own.
    const reports = s.frameSuperseded ? [] : (s.shownFrame?.keyframes ?? []);
    const one = texts.length <= 1;
    const info = bodyInfoOf(sc);
    const many = info.count > 1;
    // sc is the last good scenario (always valid): its keyframes on a pinned or held particle.
    const warnings = many ? keyframeWarnings(sc) : [];
    setText(this.hint, many ? HINT_CHAIN : HINT_ONE_BODY);
    texts.forEach((t, i) => {
      const r = this.rows[i]!;
      const k = sc.keyframes[i];
      const pinned = k?.pinned === true;
      r.el.classList.toggle('pinned', pinned);
      r.el.classList.toggle('selected', i === s.selectedKeyframe && texts.length > 1);
      // On a rope the row says which particle its keyframe is on ("#2 · particle 7 of 16").
      setText(r.title, many && k ? `#${i + 1} · ${particleLabel(info, bodyOfKeyframe(sc, k))}` : `#${i + 1}`);
      setHidden(r.bodyCell, !many);
      setText(r.bodyLabel, `particle (1–${info.count})`);
      if (r.body.value !== t.body && document.activeElement !== r.body) r.body.value = t.body;
      this.showError(r.bodyError, r.body, many ? errors[keyframeFieldId(i, 'body')] : undefined, 'particle');
      const warning = warnings.find((w) => w.field === `keyframes[${i}].body`)?.message ?? '';
      setText(r.bodyWarning, warning === '' ? '' : `Warning: ${warning}.`);
      setHidden(r.bodyWarning, warning === '');
      for (const key of ['step', 'x', 'y', 'vx', 'vy', 'weight'] as const) {
        const input = r.inputs[key];
        const text = t[key];
        if (input.value !== text && document.activeElement !== input) input.value = text;
        this.showError(
          r.errorEls[key],
          input,
          errors[keyframeFieldId(i, key)],
          KEYFRAME_FIELD_INFO[key].label,
        );
      }
      if (r.velocity.checked !== t.velocityOn) r.velocity.checked = t.velocityOn;
      for (const c of r.velocityCells) setHidden(c, !t.velocityOn);
      setHidden(r.errors, r.errors.querySelector('.field-error:not([hidden])') === null);
      const rep = reports.length === sc.keyframes.length ? reports[i] : undefined;
      setText(r.residual, rep ? `miss ${formatNumber(rep.positionError, 4)} m` : 'miss –');
      setAttr(r.residual, 'data-value', rep ? String(rep.positionError) : '');
      setText(r.pin, pinned ? 'Pinned' : 'Pin');
      setAttr(r.pin, 'aria-pressed', pinned ? 'true' : 'false');
      const pinTitle = pinned
        ? `Pinned: keyframe #${i + 1} holds while others are dragged. Press to unpin.`
        : `Pin keyframe #${i + 1}: hold this target`;
      setAttr(r.pin, 'title', pinTitle);
      setAttr(r.pin, 'aria-label', pinTitle);
      if (r.remove.disabled !== one) r.remove.disabled = one;
      const removeTitle = one ? 'Remove: the last keyframe cannot be removed' : `Remove keyframe #${i + 1}`;
      setAttr(r.remove, 'title', removeTitle);
      setAttr(r.remove, 'aria-label', removeTitle);
    });
    const full = texts.length >= LIMITS.maxKeyframes;
    if (this.addButton.disabled !== full) this.addButton.disabled = full;
    // After "Add keyframe" on a rope the keyboard goes on in the new row's particle field.
    const added = this.focusAdded;
    if (added !== null && this.rows.length > added) {
      this.focusAdded = null;
      if (many) this.rows[added]!.body.focus();
    }
  }

  private showError(e: HTMLElement, input: HTMLElement, msg: string | undefined, prefix = ''): void {
    const text = msg === undefined ? '' : prefix ? `${prefix}: ${msg}` : msg;
    setText(e, text);
    setHidden(e, text === '');
    setAttr(input, 'aria-invalid', text === '' ? 'false' : 'true');
  }
}
