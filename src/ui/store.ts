/**
 * The app's state, in one place: the scenario the worker runs (the last good one), what the user typed,
 * the latest finite iterate the worker streamed, the recent arcs, the convergence history, and the view
 * state (playing, speed, dragging, highlighted timestep). Views only read it; whoever changes it bumps
 * the topics of what changed (`touch`, topics.ts), and the render scheduler draws the views that read
 * them (renderScheduler.ts). No physics is computed here: every number about the arc comes from the worker.
 */
import { cloneScenario, defaultPreset, defaultScenario } from '../core/index.ts';
import type { ControlMode, LessonNumbers, Scenario } from '../core/index.ts';
import type {
  Frame,
  IterationArc,
  LandscapeFrame,
  PredictedArc,
  Recalled,
  SensitivityWindow,
  SliceFrame,
  SliceRequest,
  Speed,
} from '../worker/protocol.ts';
import type { FieldId, FieldTexts } from './fields.ts';
import { fieldTextsOf } from './fields.ts';
import type { ObjectiveTexts } from './objectiveEditing.ts';
import { objectiveTextsOf } from './objectiveEditing.ts';
import { ConvergenceHistory } from './convergenceHistory.ts';
import {
  DEFAULT_SPEED_INDEX,
  GHOST_COUNT,
  MAX_HISTORY_POINTS,
  MAX_RUN_MARKS,
  SPEEDS,
  TABLE_STEP_COLUMNS,
} from './settings.ts';
import { TopicVersions } from './topics.ts';
import type { Topic } from './topics.ts';
import { allDrawable } from './format.ts';

/** The latest frame the UI accepted: a worker frame whose trajectory is finite. */
export type IterateFrame = Frame;

/** What the worker status line says (views/workerStatus.ts). */
export interface WorkerStatus {
  /**
   * 'restarted': a fresh worker resumes; 'stopped': not restarted after failing again; 'slow': the
   * worker owes a frame for a while but says it is busy (progress messages), so it is left to work.
   */
  kind: 'restarted' | 'stopped' | 'slow';
  text: string;
  /** For 'stopped': the button's label offering the last good scenario, or null. */
  offer: string | null;
  /** For 'restarted': when (performance.now, ms) the line may go, set at the first good frame. */
  until: number | null;
}

/** The history scrubber's state: an earlier iterate of the current run is being looked at. */
export interface RecallState {
  runId: number;
  /** The iteration asked for (the slider's value). */
  iteration: number;
  /** Id of the newest request; older answers are dropped (latest wins). */
  requestId: number;
  /** The recalled iterate as a frame (the live frame's run data, this iterate's numbers), once answered. */
  frame: Frame | null;
  /** Whether the app was playing when scrubbing began (leaving resumes it). */
  resumePlaying: boolean;
}

export class AppStore {
  /** The scenario the worker runs: always valid (the last good settings). */
  scenario: Scenario = defaultScenario();
  /**
   * A worksheet link's locks (locks.ts): every new scenario passes through it, which puts the locked
   * values back (and says so), or refuses it (null); null while nothing is locked.
   */
  lock: ((next: Scenario) => Scenario | null) | null = null;
  /** Id of the preset the scenario came from, or '' once edited by hand or loaded from a link. */
  presetId = defaultPreset().id;
  /** What each field shows; may hold bad text the user is still fixing (it is never overwritten). */
  fieldTexts: FieldTexts = fieldTextsOf(this.scenario, 0);
  fieldErrors: Partial<Record<FieldId, string>> = {};
  otherErrors: string[] = [];
  /** The keyframe the target fields edit (the last one grabbed). */
  selectedKeyframe = 0;
  /** The controls mode chosen in the keyframe panel (may be one the scenario could not take). */
  controlsText: ControlMode = this.scenario.controls;
  /** The keyframe panel's texts (effort, one row per keyframe; objectiveEditing.ts) and their messages by field id. */
  objectiveTexts: ObjectiveTexts = objectiveTextsOf(this.scenario);
  objectiveErrors: Record<string, string> = {};

  playing = true;
  speedIndex = DEFAULT_SPEED_INDEX;
  /** A pointer is dragging keyframe `draggingKeyframe` (the worker then runs at full speed). */
  draggingKeyframe: number | null = null;

  /** Id of the newest run asked of the worker; frames of older runs are ignored. */
  runId = 0;
  /** Whether the current run has shown an iterate past its start (or its stop). */
  runShowedProgress = false;
  /**
   * The latest accepted frame: the current run's, or until it has one, a frame of the retargeted run
   * it superseded (runController.ts `drawable`); null until the first arrives.
   */
  frame: IterateFrame | null = null;
  /** The trajectories of the last few drawn iterates, newest last (for the ghost arcs). */
  ghosts: Float64Array[] = [];
  /** Each ghost's iteration and run, in the same order (the main chart numbers a ghost of the shown run). */
  ghostIterations: { iteration: number; runId: number }[] = [];
  /** The convergence chart's data: the current run, and everything since the page was opened. */
  history = new ConvergenceHistory(MAX_HISTORY_POINTS, MAX_RUN_MARKS);
  /** What the convergence chart shows: the current run (default) or everything since the page opened. */
  convergenceScope: 'run' | 'all' = 'run';
  /**
   * Set when a run was started while paused (a drag, an edit, a reset): the arc waits for Step or
   * Play, and the status says so. Cleared by Step and Play.
   */
  awaitingStep = false;
  /** Under the step-size field: where a proposed step size came from, or ''. */
  stepNote = '';
  /** Timestep the table's pointer is over, highlighted on the arc, or null. */
  highlightStep: number | null = null;
  /**
   * Timestep of the chain (a rope) the main chart draws, chosen on the time slider (timeSlider.ts), or
   * null before any choice (then the first keyframe's step: bodyChain.ts shownTimestep).
   */
  timeStep: number | null = null;
  /** While the time slider plays the motion: the page time (ms) and timestep it started from. */
  timePlay: { since: number; from: number } | null = null;
  /** Whether the sensitivity table is on screen (sensitivities are only requested then). */
  tableVisible = false;
  /** First timestep column and first control column the table shows. */
  tableStep0 = 0;
  tableCol0 = 0;
  /** A run started cold (from the initial guess): its first frame drops the arcs of earlier runs. */
  coldRunId = -1;
  /** Set by a worker 'error' or 'invalid' message: shown, never silent; cleared by the next good frame. */
  workerProblem = '';
  /** The newest loss landscape the worker sent (a run's; null until the first). */
  landscape: LandscapeFrame | null = null;
  /** Whether the landscape chart is on screen (the worker computes it only then). */
  landscapeVisible = false;
  /** The history scrubber's iterate, or null while the views follow the live run. */
  recall: RecallState | null = null;
  /** Whether the discontinuity lab is open (its button), and whether it is on screen (slices computed only then). */
  labOpen = false;
  labVisible = false;
  /** What the lab asks the worker for (direction, zoom); `on` follows labVisible. */
  sliceRequest: SliceRequest = { on: false, direction: { kind: 'gradient' }, zoom: 1, requestId: 0 };
  /** The newest slice of the current request (null until the first). */
  slice: SliceFrame | null = null;
  /** Presentation mode (projector layout, large type; src/ui/presentation.ts). */
  presenting = false;
  /** Timestep columns the sensitivity table shows at once (fewer in presentation mode). */
  tableStepColumns = TABLE_STEP_COLUMNS;
  /** The main chart uses equal scales on both axes ("true proportions") instead of fitting each axis. */
  trueProportions = false;
  /** The newest run the workerProblem is about: a frame of a later run clears it. */
  workerProblemRunId = -1;
  /** The solver worker's health line (watchdog.ts): a restart, or why it was not restarted; null when well. */
  workerStatus: WorkerStatus | null = null;

  /** A version per topic of what changed (topics.ts); the render scheduler draws what is newer. */
  readonly topics = new TopicVersions();

  // ---- The lesson (src/ui/views/lessonPanel.ts, lessonTraces.ts) ----
  /** The lesson step shown, 1..5 (the lecture's order). */
  lessonStep = 1;
  /** The worker's lesson numbers for the latest iterate that carried them (null: none yet). */
  lesson: LessonNumbers | null = null;
  /** The prediction of the current arc from the previous iterate (null at iteration 0 or when off). */
  predicted: PredictedArc | null = null;
  /** Whether the main chart draws the predicted arc (and the worker computes it). */
  showPredicted = true;
  /** Whether the main chart draws the slide's "Trajectories" figure (iterations 0, 1, ... in colours). */
  showTrajectories = false;
  /** The current run's first iterations' arcs, in iteration order (the worker bounds their number). */
  iterationArcs: IterationArc[] = [];
  /** Run the iteration arcs belong to. */
  arcsRunId = -1;

  get speed(): Speed {
    return SPEEDS[this.speedIndex] ?? 'max';
  }

  /** Marks the topics changed: every view that reads one of them is drawn at the next frame. */
  touch(...topics: Topic[]): void {
    this.topics.touch(...topics);
  }

  /** Marks everything changed: every view is drawn afresh. */
  touchAll(): void {
    this.topics.touchAll();
  }

  /** Replaces the scenario (already validated) and the fields that show it. */
  setScenario(s: Scenario, presetId: string): void {
    this.scenario = cloneScenario(s);
    this.presetId = presetId;
    this.selectedKeyframe = Math.min(this.selectedKeyframe, s.keyframes.length - 1);
    this.fieldTexts = fieldTextsOf(this.scenario, this.selectedKeyframe);
    this.fieldErrors = {};
    this.otherErrors = [];
    this.controlsText = this.scenario.controls;
    this.objectiveTexts = objectiveTextsOf(this.scenario);
    this.objectiveErrors = {};
    this.touchAll();
  }

  /**
   * Takes in a worker frame of the current run. A frame whose trajectory holds a non-finite number is
   * kept for its numbers but its arc is not (the last finite arc stays on screen).
   */
  acceptFrame(f: Frame): void {
    const cold = f.runId === this.coldRunId;
    if (cold) {
      this.coldRunId = -1;
      this.frame = null;
      this.ghosts = [];
      this.ghostIterations = [];
    }
    this.history.append(f.runId, f.historyIterations, f.historyObjective, f.historyGradientNorm);
    if (this.workerProblem !== '' && f.runId > this.workerProblemRunId) {
      this.workerProblem = ''; // a good frame after the failure: the banner goes
      this.touch('status');
    }
    const previous = this.frame;
    if (!allDrawable(f.trajectory) && previous) {
      // The last finite arc, with its layout and contacts and the steps its states are at (a thinned
      // trajectory's).
      f = {
        ...f,
        trajectory: previous.trajectory,
        layout: previous.layout,
        contacts: previous.contacts,
        controls: previous.controls,
      };
      if (previous.contactTotals) f.contactTotals = previous.contactTotals;
      else delete f.contactTotals;
      if (previous.trajectorySteps) f.trajectorySteps = previous.trajectorySteps;
      else delete f.trajectorySteps;
      // The controls' indices go with the controls (a thinned frame's, frameStates.ts).
      if (previous.thinnedControls) f.thinnedControls = previous.thinnedControls;
      else delete f.thinnedControls;
    }
    if (previous && previous.trajectory !== f.trajectory && previous.iteration !== f.iteration) {
      this.ghosts.push(previous.trajectory);
      this.ghostIterations.push({ iteration: previous.iteration, runId: previous.runId });
      if (this.ghosts.length > GHOST_COUNT) {
        this.ghosts.shift();
        this.ghostIterations.shift();
      }
    }
    this.frame = f;
    this.acceptLesson(f);
    if (f.runId === this.runId && (f.iteration > 0 || f.stop !== null)) this.runShowedProgress = true;
    // The arc, the numbers, Play/Pause (whether the run has stopped), the scrubber's range.
    this.touch('frame');
  }

  /**
   * The frame the views show: while the history scrubber holds an answered iterate, that one; else the
   * live frame. Readout, chart and table read this, so they follow the scrubber without knowing of it.
   */
  get shownFrame(): IterateFrame | null {
    return this.recall?.frame ?? this.frame;
  }

  /**
   * Whether the live frame belongs to an older run than the newest one asked for: a retarget's
   * superseded run (drawn until the new run has a frame, runController.ts `drawable`) or a run not
   * answered yet. Its arc is drawn, but its stop reason and keyframe misses are for the targets that
   * run had, so the views do not claim them (the status says the run follows, the misses wait).
   */
  get frameSuperseded(): boolean {
    return this.recall === null && this.frame !== null && this.frame.runId < this.runId;
  }

  /** The ghost arcs to draw: none while an earlier iterate is shown (they belong to the live run). */
  get shownGhosts(): Float64Array[] {
    return this.recall ? [] : this.ghosts;
  }

  /** What the views show while scrubbing ("iteration n, not the live run"), or '' when live. */
  historyNote(): string {
    const r = this.recall;
    if (!r) return '';
    const live = this.frame ? ` (live: ${this.frame.iteration})` : '';
    return `History: iteration ${r.iteration}, not the live run${live}`;
  }

  /** Takes in the worker's answer to the newest recall; older answers and other runs' are dropped. */
  acceptRecalled(m: Recalled): void {
    const r = this.recall;
    const live = this.frame;
    if (!r || !live || m.requestId !== r.requestId || m.runId !== r.runId || !m.iterate) return;
    const it = m.iterate;
    r.frame = {
      ...live,
      iteration: m.iteration,
      shownIteration: m.iteration,
      // A recalled iterate holds every control (the live frame's may have been thinned).
      controls: it.controls,
      thinnedControls: undefined,
      // The recalled arc with its own layout (the live one's when the recalled arc blew up).
      trajectory: allDrawable(it.trajectory) ? it.trajectory : live.trajectory,
      layout: allDrawable(it.trajectory) ? it.layout : live.layout,
      contacts: allDrawable(it.trajectory) ? it.contacts : live.contacts,
      contactTotals: allDrawable(it.trajectory) ? it.contactTotals : live.contactTotals,
      // The steps of whichever trajectory was taken (a thinned one's), none for a whole one.
      trajectorySteps: allDrawable(it.trajectory) ? it.trajectorySteps : live.trajectorySteps,
      objective: it.objective,
      gradient: it.gradient,
      gradientNorm: it.gradientNorm,
      keyframes: it.keyframes,
      sensitivities: it.sensitivities,
      lesson: it.lesson,
      field: it.field ?? live.field,
      predicted: null,
      historyIterations: new Float64Array(0),
      historyObjective: new Float64Array(0),
      historyGradientNorm: new Float64Array(0),
      stop: null,
      stopDetail: '',
      linearizedObjective: null,
      recallFrom: m.recallFrom,
    };
    this.touch('recall');
  }

  /** The lesson's numbers to show: the scrubbed iterate's while scrubbing (once answered), else the live ones. */
  get shownLesson(): LessonNumbers | null {
    return this.recall?.frame?.lesson ?? this.lesson;
  }

  /** The lesson's parts of a frame: absent fields keep the last ones (the worker skipped them). */
  private acceptLesson(f: Frame): void {
    if (f.lesson !== undefined) this.lesson = f.lesson;
    if (f.predicted !== undefined) this.predicted = f.predicted;
    if (f.runId !== this.arcsRunId) {
      this.iterationArcs = [];
      this.arcsRunId = f.runId;
    }
    for (const a of f.iterationArcs ?? []) this.iterationArcs.push(a);
  }

  /** Whether the app is playing but the current run has stopped (converged, diverged, at its limit). */
  runEnded(): boolean {
    const f = this.frame;
    return this.playing && f !== null && f.runId === this.runId && f.stop !== null;
  }

  /** The block of the sensitivity table on screen (timestep and control columns), shown or not. */
  tableWindow(stepColumns: number, controlColumns: number, nu: number): SensitivityWindow {
    const n1 = this.scenario.steps + 1;
    // Clamp so a full page fits (N or the controls may have shrunk since the page was chosen), and
    // keep the clamped start so the pager moves on from what is shown.
    const step0 = Math.max(0, Math.min(this.tableStep0, n1 - stepColumns));
    const col0 = Math.max(0, Math.min(this.tableCol0, nu - controlColumns));
    this.tableStep0 = step0;
    this.tableCol0 = col0;
    return {
      col0,
      ncols: Math.max(0, Math.min(controlColumns, nu - col0)),
      step0,
      step1: Math.min(n1, step0 + stepColumns),
    };
  }

  /** The sensitivity block to ask the worker for: the table's, or null when it is not on screen. */
  sensitivityWindow(stepColumns: number, controlColumns: number, nu: number): SensitivityWindow | null {
    return this.tableVisible ? this.tableWindow(stepColumns, controlColumns, nu) : null;
  }
}
