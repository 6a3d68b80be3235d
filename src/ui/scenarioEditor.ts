/**
 * Scenario editing: every way the user changes the scenario, turned into a new last-good scenario in
 * the store and a run. Target drags and nudges, presses on the arc, the keyframe panel (controls mode,
 * effort, keyframe rows, pins, add and remove), the settings fields (with the optimizer's step-size
 * proposal), presets, scenarios from links and files, and undo / redo / Reset all (ScenarioEdits).
 * Text is checked by the field pipelines (fields.ts, objectiveEditing.ts); a bad value keeps its
 * message at the field and the app keeps running the last good scenario.
 */
import {
  LIMITS,
  OPTIMIZERS,
  OPTIMIZER_METHODS,
  cloneScenario,
  defaultParams,
  defaultPreset,
  defaultScenario,
  presetById,
  systemById,
} from '../core/index.ts';
import type { ControlMode, OptimizerMethod, Scenario } from '../core/index.ts';
import type { FieldId } from './fields.ts';
import { FIELDS, changedFields, checkFields, fieldTextOf, presetsOf } from './fields.ts';
import type { Metrics } from './metrics.ts';
import type { KeyframeTextKey } from './objectiveEditing.ts';
import {
  appendKeyframeTexts,
  checkObjectives,
  refreshObjectiveTexts,
  removeKeyframeTexts,
  withKeyframe,
  withPin,
  withoutKeyframe,
} from './objectiveEditing.ts';
import { physicsKey } from './runController.ts';
import type { RunController } from './runController.ts';
import { UNDO_LIMIT, UNDO_MERGE_MS } from './settings.ts';
import { ScenarioEdits } from './scenarioEdits.ts';
import type { Snapshot } from './scenarioEdits.ts';
import { bodyInfoOf, bodyOfKeyframe } from './keyframeBodies.ts';
import { bodyPosition, isWholeArc } from './stateLayout.ts';
import type { KeyframeLike } from './stateLayout.ts';
import type { AppStore } from './store.ts';
import { localDecimal } from './numberLocale.ts';

/** What the editor needs from the rest of the app. */
export interface EditorHost {
  /** Asks for a render at the next animation frame. */
  request(): void;
  /** Says something in the notice line ('' hides it). */
  notice(text: string): void;
  /** The scenario changed without a run (a pin): the link should follow. */
  scenarioChanged(): void;
  /** The main chart should fit the content afresh (a new problem). */
  refitChart(): void;
  /** The target handles should follow the chart (keyframes came or went). */
  positionHandles(): void;
}

export class ScenarioEditor {
  /** Undo / redo of drags, keyframe edits, field edits, presets (one user action = one step). */
  readonly edits: ScenarioEdits;
  /** What "Reset all" returns to: the preset, link or file the current scenario came from. */
  private base: Snapshot = { scenario: defaultScenario(), presetId: defaultPreset().id, selectedKeyframe: 0 };
  /** The scenario the keyframe panel's texts were last brought up to date with. */
  private seenScenario: Scenario | null = null;
  /** Set while one panel re-checks the other (see crossCheck). */
  private crossChecking = false;

  constructor(
    private readonly store: AppStore,
    private readonly runs: RunController,
    private readonly metrics: Metrics,
    private readonly host: EditorHost,
    undoButtons: { undo: HTMLButtonElement; redo: HTMLButtonElement },
  ) {
    this.edits = new ScenarioEdits(
      store,
      undoButtons,
      (snapshot) => this.restore(snapshot),
      UNDO_LIMIT,
      UNDO_MERGE_MS,
    );
  }

  // ----- Target -----------------------------------------------------------------------------------

  selectKeyframe(k: number): void {
    const s = this.store;
    if (s.selectedKeyframe === k) return;
    s.selectedKeyframe = k;
    for (const f of FIELDS) {
      if (!f.id.startsWith('target-')) continue;
      s.fieldTexts[f.id] = fieldTextOf(f, s.scenario, k);
      delete s.fieldErrors[f.id];
    }
    s.touch('selection');
    this.host.request();
  }

  dragStart(k: number): void {
    const s = this.store;
    this.edits.beginDrag();
    this.selectKeyframe(k);
    s.draggingKeyframe = k;
    // Follow the pointer at full speed.
    this.runs.followDrag(true);
    s.touch('status');
    this.host.request();
  }

  dragEnd(): void {
    const s = this.store;
    s.draggingKeyframe = null;
    this.edits.endDrag(); // one drag, one undo step
    this.runs.followDrag(false);
    this.host.scenarioChanged();
    s.touch('drag');
    this.host.request();
  }

  moveTarget(k: number, x: number, y: number, time: number): void {
    const s = this.store;
    const key = s.scenario.keyframes[k];
    if (!key || key.pinned === true || !Number.isFinite(x) || !Number.isFinite(y)) return;
    if (key.position[0] === x && key.position[1] === y) return;
    if (s.selectedKeyframe !== k) this.selectKeyframe(k);
    s.fieldTexts['target-x'] = localDecimal(String(x));
    s.fieldTexts['target-y'] = localDecimal(String(y));
    this.metrics.move(time, x, y, key.step, this.runs.runIdBeforeMove, (key as KeyframeLike).body);
    this.applyFields();
  }

  // ----- Controls and keyframes (the keyframe panel, presses on the arc) --------------------------

  /** Brings the keyframe panel's texts up to date with a scenario changed elsewhere (drag, fields, preset). */
  syncObjectiveTexts(): void {
    const s = this.store;
    if (s.scenario === this.seenScenario) return;
    this.seenScenario = s.scenario;
    refreshObjectiveTexts(s.objectiveTexts, s.objectiveErrors, s.scenario);
    if (s.objectiveErrors.controls === undefined) s.controlsText = s.scenario.controls;
    s.touch('objectiveTexts');
  }

  /**
   * Runs a scenario made by the keyframe panel, a press on the arc or the target brush: the target
   * fields follow it. Cold (warmStart null) when the controls mode changed, since the same u means
   * other things then.
   */
  useObjectives(wanted: Scenario, cold: boolean): void {
    const s = this.store;
    const previous = s.scenario;
    const next = this.locked(wanted);
    if (!next || JSON.stringify(next) === JSON.stringify(previous)) {
      // Locked: the panel shows the scenario that runs again.
      this.seenScenario = null;
      this.syncObjectiveTexts();
      this.host.request();
      return;
    }
    const previousSelected = s.selectedKeyframe;
    s.scenario = next;
    s.presetId = '';
    s.selectedKeyframe = Math.min(s.selectedKeyframe, next.keyframes.length - 1);
    // The target fields mirror the selected keyframe. They follow it unless they hold a message,
    // except when the panel changed that very value: the newer edit wins, and the message goes.
    for (const f of FIELDS) {
      if (!f.id.startsWith('target-')) continue;
      const now = fieldTextOf(f, next, s.selectedKeyframe);
      const changed = now !== fieldTextOf(f, previous, previousSelected);
      if (s.fieldErrors[f.id] !== undefined && !changed) continue;
      s.fieldTexts[f.id] = now;
    }
    s.touch('edit');
    if (cold) this.host.refitChart();
    this.runs.restart(!cold);
    // The settings fields may hold text that was invalid only against the old scenario (steps 5
    // with a keyframe at 9): check them again, so their messages clear and the text applies.
    this.crossCheck(() => this.applyFields());
  }

  /** Runs the other panel's check once (the two re-check each other; the guard stops ping-pong). */
  private crossCheck(check: () => void): void {
    if (this.crossChecking) return;
    this.crossChecking = true;
    try {
      check();
    } finally {
      this.crossChecking = false;
    }
  }

  /** Validates the keyframe panel; runs the result when it is good and differs from what runs now. */
  private applyObjectives(): void {
    const s = this.store;
    const check = checkObjectives(s.scenario, s.controlsText, s.objectiveTexts);
    s.objectiveErrors = check.errors;
    s.touch('objectiveTexts');
    if (check.scenario && JSON.stringify(check.scenario) !== JSON.stringify(s.scenario))
      this.useObjectives(check.scenario, check.scenario.controls !== s.scenario.controls);
    this.host.request();
  }

  setControls(mode: ControlMode): void {
    this.store.controlsText = mode;
    this.applyObjectives();
  }

  effortInput(text: string): void {
    this.store.objectiveTexts.effort = text;
    this.applyObjectives();
  }

  keyframeInput(i: number, key: KeyframeTextKey, text: string): void {
    const row = this.store.objectiveTexts.keyframes[i];
    if (!row) return;
    row[key] = text;
    this.applyObjectives();
  }

  velocityToggle(i: number, on: boolean): void {
    const row = this.store.objectiveTexts.keyframes[i];
    if (!row) return;
    row.velocityOn = on;
    this.applyObjectives();
  }

  /** Pins or unpins keyframe i: no effect on the maths, so the run goes on (only the URL and the look change). */
  togglePin(i: number): void {
    const s = this.store;
    const k = s.scenario.keyframes[i];
    if (!k || s.draggingKeyframe === i) return;
    s.scenario = withPin(s.scenario, i, k.pinned !== true);
    s.presetId = '';
    this.host.scenarioChanged();
    s.touch('edit');
    this.host.request();
  }

  /** Removes keyframe i (never the last one). */
  removeKeyframe(i: number): void {
    const s = this.store;
    if (s.scenario.keyframes.length <= 1 || !s.scenario.keyframes[i] || s.draggingKeyframe !== null) return;
    if (s.selectedKeyframe > i) s.selectedKeyframe--;
    removeKeyframeTexts(s.objectiveTexts, s.objectiveErrors, i); // the other rows keep what is typed
    this.useObjectives(withoutKeyframe(s.scenario, i), false);
    this.host.positionHandles();
  }

  /**
   * A press on the arc or on a particle of a drawn chain (a rope's), of body `body`, at timestep `step`:
   * the unpinned keyframe already on that body at that step, or a new one there with its target under
   * the pointer; null when a pinned one holds it or there are already as many keyframes as allowed.
   * On a system of one body the keyframe names no body (the scenario stays as it was written).
   */
  arcPress(step: number, x: number, y: number, body = 0): number | null {
    const s = this.store;
    const sc = s.scenario;
    const ks = sc.keyframes;
    const many = bodyInfoOf(sc).count > 1;
    const here = ks.findIndex((k) => k.step === step && (!many || bodyOfKeyframe(sc, k) === body));
    if (here >= 0) return ks[here]!.pinned === true ? null : here;
    if (ks.length >= LIMITS.maxKeyframes) {
      this.host.notice(`At most ${LIMITS.maxKeyframes} keyframes: remove one to add another.`);
      return null;
    }
    this.useAddedKeyframe(withKeyframe(sc, step, x, y, many ? body : undefined));
    return ks.length;
  }

  /**
   * "Add keyframe": at the free timestep nearest the middle, where the arc is now; on a system of
   * several bodies on the selected keyframe's body (its particle and step are then the new row's
   * fields: the keyboard's way to a keyframe on any particle at any step).
   */
  addKeyframe(): void {
    const s = this.store;
    const sc = s.scenario;
    if (sc.keyframes.length >= LIMITS.maxKeyframes) return;
    const n = sc.steps;
    const many = bodyInfoOf(sc).count > 1;
    const selected = sc.keyframes[s.selectedKeyframe] ?? sc.keyframes[0];
    const body = selected ? bodyOfKeyframe(sc, selected) : bodyInfoOf(sc).defaultBody;
    const used = new Set(
      sc.keyframes.filter((k) => !many || bodyOfKeyframe(sc, k) === body).map((k) => k.step),
    );
    const mid = Math.round(n / 2);
    let step = mid;
    for (let d = 0; d <= n; d++) {
      if (mid - d >= 0 && !used.has(mid - d)) {
        step = mid - d;
        break;
      }
      if (mid + d <= n && !used.has(mid + d)) {
        step = mid + d;
        break;
      }
    }
    const f = s.frame;
    let x = sc.start.position[0];
    let y = sc.start.position[1];
    // The body's point there (the ball's, the particle's), when it is a coordinate a scenario may
    // hold (after a divergence it may be astronomically far: then the start position, which always is).
    const inRange = (v: number): boolean => Math.abs(v) <= LIMITS.maxCoordinate;
    const p =
      f && isWholeArc(f.trajectory, f.layout, n) && body < f.layout.bodies.length
        ? bodyPosition(f.trajectory, f.layout, many ? body : 0, step)
        : null;
    if (p && inRange(p[0]) && inRange(p[1])) {
      x = Number(p[0].toPrecision(6));
      y = Number(p[1].toPrecision(6));
    }
    this.useAddedKeyframe(withKeyframe(sc, step, x, y, many ? body : undefined));
  }

  /** Runs a scenario with one keyframe appended; the rows already there keep what is typed in them. */
  private useAddedKeyframe(next: Scenario): void {
    appendKeyframeTexts(this.store.objectiveTexts, next);
    this.useObjectives(next, false);
  }

  // ----- Fields and presets -----------------------------------------------------------------------

  fieldInput(id: FieldId, text: string): void {
    const s = this.store;
    if (
      id === 'optimizer' &&
      text !== s.scenario.optimizer.method &&
      (OPTIMIZER_METHODS as readonly string[]).includes(text)
    )
      this.proposeStep(text as OptimizerMethod);
    else if (id === 'step-size') s.stepNote = '';
    s.fieldTexts[id] = text;
    this.applyFields();
  }

  /**
   * A new optimizer gets a step size that suits it (core optimizerMethods.ts: from the stability limit at the
   * current iterate, β for momentum, a length in the controls' units for Adam), written into the
   * step-size field as if typed, with a note saying where it comes from.
   */
  private proposeStep(method: OptimizerMethod): void {
    const s = this.store;
    const c = this.runs.stepContext;
    const proposal =
      c && c.physics === physicsKey(s.scenario)
        ? OPTIMIZERS[method].proposeStepSize({
            limit: c.limit,
            momentum: s.scenario.optimizer.momentum,
            gradient: c.gradient,
          })
        : null;
    if (proposal) {
      s.fieldTexts['step-size'] = localDecimal(String(proposal.stepSize));
      s.stepNote = proposal.note;
    } else
      s.stepNote = !OPTIMIZERS[method].stepSize.used
        ? ''
        : 'The step size is kept: this problem’s stability limit is not known yet (it is not computed for very large problems).';
    s.touch('fieldTexts');
  }

  /** Validates every field; runs the result when it is good and differs from what runs now. */
  private applyFields(): void {
    const s = this.store;
    const check = checkFields(s.scenario, s.selectedKeyframe, s.fieldTexts);
    s.fieldErrors = check.fieldErrors;
    s.otherErrors = check.otherErrors;
    s.touch('fieldTexts');
    const next = check.scenario && this.locked(check.scenario);
    if (next && JSON.stringify(next) !== JSON.stringify(s.scenario)) {
      const changed = changedFields(s.scenario, next, s.selectedKeyframe);
      const warm = changed.every((id) => FIELDS.find((f) => f.id === id)?.warmStart === true);
      s.scenario = next;
      s.presetId = '';
      s.touch('edit');
      if (!warm) this.host.refitChart();
      this.runs.restart(warm);
      // And the keyframe panel may hold text that was invalid only against the old scenario. Its
      // texts first follow the new scenario (a drag moved a target), then it is checked.
      this.crossCheck(() => {
        this.syncObjectiveTexts();
        this.applyObjectives();
      });
    }
    this.host.request();
  }

  choosePreset(id: string): void {
    const p = presetById(id);
    if (!p) {
      this.store.touch('fieldTexts');
      this.host.request();
      return;
    }
    this.useScenario(p.scenario(), p.id);
  }

  /**
   * The system menu: the system's default scenario (its first preset; a system without presets gets
   * the lecture's settings with its own default parameters and first control mode), its fields and
   * control modes follow from the scenario. An unknown id changes nothing.
   */
  chooseSystem(id: string): void {
    const system = systemById(id);
    if (!system || id === this.store.scenario.system) {
      this.store.touch('fieldTexts');
      this.host.request();
      return;
    }
    const first = presetsOf(id)[0];
    if (first) {
      this.useScenario(first.scenario(), first.id);
      return;
    }
    const s = defaultScenario();
    s.system = id;
    s.name = system.title;
    s.params = defaultParams(system);
    s.controls = system.controlModes[0]!.id;
    this.useScenario(s, '');
  }

  /** A preset, a link or a file: runs it cold, and it is what "Reset all" returns to from now on. */
  useScenario(wanted: Scenario, presetId: string): void {
    const scenario = this.locked(wanted);
    if (!scenario) return;
    if (scenario !== wanted) presetId = '';
    this.base = { scenario: cloneScenario(scenario), presetId, selectedKeyframe: 0 };
    this.store.stepNote = '';
    this.store.setScenario(scenario, presetId);
    this.store.tableStep0 = this.store.tableCol0 = 0;
    this.host.refitChart();
    this.runs.restart(false);
  }

  /** `next` as the link's locks allow it (store.lock): the same object when nothing is locked or changed. */
  private locked(next: Scenario): Scenario | null {
    return this.store.lock ? this.store.lock(next) : next;
  }

  // ----- Undo, redo, reset all ------------------------------------------------------------------

  /** "Reset all": back to the preset (or link, or file) the scenario came from, as one undo step. */
  resetAll(): void {
    if (this.store.draggingKeyframe !== null) return;
    const base = this.base;
    this.edits.edit('', () => this.useScenario(base.scenario, base.presetId));
  }

  /**
   * Shows a snapshot: warm when only targets or settings moved, cold when the system, N or the
   * controls changed (the same u means something else then).
   */
  private restore(snap: Snapshot): void {
    const s = this.store;
    const previous = s.scenario;
    const scenario = this.locked(snap.scenario);
    if (!scenario) return;
    if (scenario !== snap.scenario) snap = { ...snap, scenario, presetId: '' };
    s.selectedKeyframe = Math.min(snap.selectedKeyframe, snap.scenario.keyframes.length - 1);
    s.stepNote = '';
    s.setScenario(snap.scenario, snap.presetId);
    const cold =
      previous.system !== snap.scenario.system ||
      previous.steps !== snap.scenario.steps ||
      previous.controls !== snap.scenario.controls;
    if (cold) {
      s.tableStep0 = s.tableCol0 = 0;
      this.host.refitChart();
    }
    this.host.positionHandles();
    this.runs.restart(!cold);
  }
}
