/**
 * The controller: turns what the user does (drag, keys, fields, buttons, links) into changes of the
 * store and messages to the solver worker, and turns the worker's frames into drawn frames. Physics
 * never runs here: the worker owns the optimization loop; this file decides *what* it should solve.
 *
 * Timing, in one place:
 *  - Input changes the store at once and asks for a render; a new run (`configure`) is sent at the
 *    start of the next animation frame, so a burst of pointer moves costs one configure per frame.
 *  - Worker frames are kept (latest wins) and drawn in requestAnimationFrame; each is acknowledged
 *    after it was drawn, which is the worker's credit to send the next. The UI never waits on it.
 */
import {
  PRESETS,
  Problem,
  clipText,
  cloneScenario,
  formatErrors,
  controlCount,
  formatTableCsv,
  formatTableLatex,
  formatTableMarkdown,
  lectureScenario,
  presetById,
  proposeStepSize,
  tableBlock,
} from '../core/index.ts';
import type { ControlMode, OptimizerMethod, Scenario } from '../core/index.ts';
import { LIMITS } from '../core/index.ts';
import type { Frame, FromWorker, SensitivityWindow, ToWorker } from '../worker/protocol.ts';
import { RenderClock } from './clock.ts';
import type { FieldId } from './fields.ts';
import { FIELDS, changedFields, checkFields, fieldTextOf } from './fields.ts';
import { download, slug } from './files.ts';
import { Keyboard, renderShortcutList } from './keymap.ts';
import { Metrics } from './metrics.ts';
import type { KeyframeKey } from './objectiveEditing.ts';
import {
  appendKeyframeTexts,
  checkObjectives,
  removeKeyframeTexts,
  refreshObjectiveTexts,
  withKeyframe,
  withPin,
  withoutKeyframe,
} from './objectiveEditing.ts';
import {
  CONVERGENCE_INTERVAL_MS,
  LANDSCAPE_DRAW_INTERVAL_MS,
  CSV_ALL_CONTROLS,
  RUN_PROGRESS_WAIT_MS,
  SPEEDS,
  PRESENT_TABLE_MIN_STEP_COLUMNS,
  PRESENT_TABLE_STEP_COLUMNS,
  TABLE_CONTROL_COLUMNS,
  TABLE_STEP_COLUMNS,
  UNDO_LIMIT,
  UNDO_MERGE_MS,
  URL_UPDATE_MS,
  WORKER_BLOCKED_GAP_MS,
  WORKER_CHECK_MS,
  WORKER_MAX_RESTARTS,
  WORKER_RECOVERED_NOTICE_MS,
  WORKER_RESTART_WINDOW_MS,
  WORKER_STALL_MS,
} from './settings.ts';
import { Presentation } from './presentation.ts';
import { SolverClient } from './solverClient.ts';
import { AppStore } from './store.ts';
import {
  hashOf,
  importRefusal,
  launchOptions,
  scenarioFromHash,
  scenarioFromJson,
  scenarioJson,
} from './urlState.ts';
import { shownBlock } from './tableCopy.ts';
import { ScenarioEdits } from './scenarioEdits.ts';
import type { Snapshot } from './scenarioEdits.ts';
import { CONVERGENCE_SUBTITLE, ConvergenceChart } from './views/convergenceChart.ts';
import { loadPlotly } from './plotly.ts';
import { ChartLoading } from './views/chartLoading.ts';
import { TimeSlider } from './views/timeSlider.ts';
import { HistoryScrubber } from './views/historyScrubber.ts';
import { LandscapeChart } from './views/landscapeChart.ts';
import { CopyDialog } from './views/copyDialog.ts';
import { addFigureButtons, figureName } from './views/figureButtons.ts';
import { KeyframePanel } from './views/keyframePanel.ts';
import { LessonPanel } from './views/lessonPanel.ts';
import { MainChart } from './views/mainChart.ts';
import { ParameterPanel } from './views/parameterPanel.ts';
import { Readout } from './views/readout.ts';
import { SensitivityTable } from './views/sensitivityTable.ts';
import { StabilityGauge } from './views/stabilityGauge.ts';
import { TargetHandles } from './views/targetHandles.ts';
import { Transport } from './views/transport.ts';
import { WorkerStatusLine } from './views/workerStatus.ts';
import { RestartGuard, Watchdog } from './watchdog.ts';

/** The elements the app needs from index.html. */
function byId<T extends HTMLElement = HTMLElement>(id: string): T {
  const el = document.getElementById(id);
  if (!el) throw new Error(`index.html has no element #${id}`);
  return el as T;
}

/** The test and benchmark hook (window.__stc). */
export interface DebugHook {
  state(): {
    runId: number;
    iteration: number | null;
    objective: number | null;
    controls: number[];
    gradient: number[];
    targets: { step: number; x: number; y: number; pinned: boolean }[];
    /** Each keyframe's position error |p - p̂| in m at the current iterate (the worker's report). */
    residuals: number[];
    arc: number[][];
    playing: boolean;
    speed: number | 'max';
    /** Whether the worker was iterating on its own when it sent the drawn frame (null before one). */
    workerPlaying: boolean | null;
    stop: string | null;
    stopDetail: string;
    /** The typed compromise reason of the current frame (Frame.compromise). */
    compromise: string | null;
    scenario: Scenario;
    /** Solver workers started so far (1 + automatic and user restarts). */
    workersStarted: number;
    /** The worker status line's text, or '' when all is well. */
    workerStatus: string;
    /** The failure banner's text ('' when hidden). */
    workerProblem: string;
  };
  metrics: Metrics;
  /** Fault injection for the browser tests: kill the worker as a crash would, or send it any message. */
  faults: { terminateWorker(): void; sendRaw(message: unknown): void };
}

const OPTIMIZER_METHODS: readonly string[] = [
  'gd',
  'gd-line-search',
  'momentum',
  'adam',
  'gauss-newton',
  'lbfgs',
];

export class App {
  readonly store = new AppStore();
  readonly metrics = new Metrics();
  private readonly solver: SolverClient;
  private readonly clock: RenderClock;
  private readonly mainChart: MainChart;
  private readonly convergence: ConvergenceChart;
  private readonly table: SensitivityTable;
  private readonly readout: Readout;
  private readonly panel: ParameterPanel;
  private readonly gauge: StabilityGauge;
  private readonly transport: Transport;
  private readonly handles: TargetHandles;
  private readonly keyframePanel: KeyframePanel;
  private readonly chartLoading: ChartLoading;
  private readonly landscape: LandscapeChart;
  private readonly scrubber: HistoryScrubber;
  /** A rope's time slider under the chart (hidden for one body). */
  private readonly timeSlider: TimeSlider;
  private lastLandscapeDraw = -Infinity;
  /** Id of the newest history `recall` request. */
  private recallRequests = 0;
  private readonly presentation: Presentation;
  /** The problem shape and window width the table's presentation page width was fitted for. */
  private tableFitKey = '';
  private readonly lessonPanel: LessonPanel;
  /** The lesson request last sent to the worker (JSON), so only changes are sent. */
  private lessonRequestSent = '';
  /** The scenario the keyframe panel's texts were last brought up to date with. */
  private seenScenario: Scenario | null = null;
  private readonly notice: HTMLElement;
  /** Frames received since the last render, oldest first. */
  private inbox: Frame[] = [];
  /** A run to start at the next animation frame: warm (from the current controls) or cold. */
  private pendingRun: { warm: boolean } | null = null;
  /** Set while one panel re-checks the other (see crossCheck). */
  private crossChecking = false;
  private urlDirty = false;
  private lastUrlWrite = -Infinity;
  private lastHash = '';
  private lastConvergenceDraw = -Infinity;
  /** Whether the worker running now was sent a run (else it is fresh and has no iterate of its own). */
  private workerHasRun = false;
  /** When the last `configure` went out (performance.now clock). */
  private lastRunSent = -Infinity;
  /** Undo / redo of drags, keyframe edits, field edits, presets (one user action = one step). */
  private readonly edits: ScenarioEdits;
  /** What "Reset all" returns to: the preset, link or file the current scenario came from. */
  private base: Snapshot = { scenario: lectureScenario(), presetId: 'lecture', selectedKeyframe: 0 };
  private readonly copyDialog = new CopyDialog(document);
  /**
   * The latest stability limit and gradient the worker reported, with the physics they belong to (the
   * scenario without its optimizer): a method switched right after another, before the new run's
   * first frame, still gets a proposal.
   */
  private stepContext: { physics: string; limit: number; gradient: Float64Array } | null = null;
  /** Under the step-size field: where a proposed step size came from (optimizer switch). */
  private readonly stepNote: HTMLElement;
  private readonly scopeButton: HTMLButtonElement;
  /** Notices a dead or stalled worker (watchdog.ts); the guard stops a restart loop. */
  private readonly watchdog = new Watchdog(WORKER_STALL_MS, WORKER_BLOCKED_GAP_MS);
  private readonly restartGuard = new RestartGuard(WORKER_RESTART_WINDOW_MS, WORKER_MAX_RESTARTS);
  private readonly workerStatus: WorkerStatusLine;
  /** The scenarios of the last two runs that drew a frame, newest first (offered after a failure). */
  private goodScenarios: Scenario[] = [];

  constructor() {
    const store = this.store;
    this.edits = new ScenarioEdits(
      store,
      { undo: byId<HTMLButtonElement>('undo'), redo: byId<HTMLButtonElement>('redo') },
      (snapshot) => this.restore(snapshot),
      UNDO_LIMIT,
      UNDO_MERGE_MS,
    );
    this.notice = byId('notice');
    this.clock = new RenderClock((now) => this.render(now));
    this.solver = new SolverClient({
      onMessage: (m) => this.onWorkerMessage(m),
      onFailure: (message) => this.workerFailed(`crashed (${clipText(message, 120)})`),
      onUnreadable: () => {
        // One lost message: the run goes on (the next frame clears this; the watchdog covers a stall).
        store.workerProblem = 'A message from the solver could not be read.';
        store.workerProblemRunId = store.runId - 1;
        store.dirty.readout = true;
        this.clock.request();
      },
    });
    this.workerStatus = new WorkerStatusLine(byId('worker-status'), store, () => this.openGoodScenario());
    setInterval(() => this.checkWorker(), WORKER_CHECK_MS);

    const gd = byId('main-chart');
    this.mainChart = new MainChart(gd, store);
    this.handles = new TargetHandles(byId('handles'), gd, store, {
      dragStart: (k) => this.dragStart(k),
      dragMove: (k, x, y, t) => this.moveTarget(k, x, y, t),
      dragPending: () => this.clock.request(),
      dragEnd: () => this.dragEnd(),
      nudge: (k, x, y) => this.edits.edit(`nudge-${k}`, () => this.moveTarget(k, x, y, performance.now())),
      select: (k) => this.selectKeyframe(k),
      // A press on the arc adds a keyframe and drags it: one undo step with the drag.
      arcPress: (step, x, y) => {
        this.edits.beginGesture();
        const k = this.arcPress(step, x, y);
        if (k === null) this.edits.cancelGesture();
        return k;
      },
      remove: (k) => this.edits.edit('', () => this.removeKeyframe(k)),
      togglePin: (k) => this.edits.edit('', () => this.togglePin(k)),
    });
    this.keyframePanel = new KeyframePanel(
      { root: byId('keyframe-panel'), compromise: byId('compromise') },
      store,
      {
        controls: (mode) => this.edits.edit('', () => this.setControls(mode)),
        effortInput: (text) => this.edits.edit('effort', () => this.effortInput(text)),
        keyframeInput: (i, key, text) =>
          this.edits.edit(`keyframe-${i}-${key}`, () => this.keyframeInput(i, key, text)),
        velocityToggle: (i, on) => this.edits.edit('', () => this.velocityToggle(i, on)),
        togglePin: (i) => this.edits.edit('', () => this.togglePin(i)),
        remove: (i) => this.edits.edit('', () => this.removeKeyframe(i)),
        add: () => this.edits.edit('', () => this.addKeyframe()),
      },
    );
    this.convergence = new ConvergenceChart(byId('convergence-chart'));
    // Plotly arrives in its own chunk (src/ui/plotly.ts): the page and the solver start without it.
    this.chartLoading = new ChartLoading([gd, this.convergence.el], () => this.loadCharts());
    this.loadCharts();
    this.table = new SensitivityTable(
      byId<HTMLTableElement>('sensitivity-table'),
      byId('table-caption'),
      byId('table-pager'),
      store,
      {
        hoverStep: (i) => {
          if (store.highlightStep === i) return;
          store.highlightStep = i;
          store.dirty.chart = store.dirty.table = true;
          this.clock.request();
        },
        page: (step0, col0) => {
          store.tableStep0 = step0;
          store.tableCol0 = col0;
          store.dirty.table = true;
          this.sendSensitivityWindow();
          this.clock.request();
        },
      },
      TABLE_STEP_COLUMNS,
      TABLE_CONTROL_COLUMNS,
    );
    this.readout = new Readout(
      {
        iteration: byId('readout-iteration'),
        objective: byId('readout-objective'),
        controls: byId('readout-controls'),
        controlsLabel: byId('readout-controls-label'),
        gradient: byId('readout-gradient'),
        gradientNorm: byId('readout-gradient-norm'),
        stop: byId('readout-stop'),
        solver: byId('readout-solver'),
        banner: byId('banner'),
        bannerFix: byId<HTMLButtonElement>('banner-fix'),
      },
      store,
    );
    // The divergence banner's remedy: the suggested step, as if typed into the step-size field.
    byId<HTMLButtonElement>('banner-fix').addEventListener('click', (e) => {
      const step = (e.currentTarget as HTMLButtonElement).dataset.step;
      if (step !== undefined) this.edits.edit('', () => this.fieldInput('step-size', step));
    });
    this.panel = new ParameterPanel(
      byId('fields'),
      byId<HTMLSelectElement>('preset'),
      byId('other-errors'),
      byId('target-legend'),
      store,
      {
        fieldInput: (id, text) => this.edits.edit(`field-${id}`, () => this.fieldInput(id, text)),
        preset: (id) => this.edits.edit('', () => this.choosePreset(id)),
      },
    );
    // The gradient info and the stability gauge sit in the panel, beside the fields they explain.
    this.readout.showGradientIn(this.panel.gradientInfo, this.panel.gradientCheck);
    this.gauge = new StabilityGauge(this.panel.gaugeSlot, store);
    this.stepNote = document.createElement('p');
    this.stepNote.className = 'step-note';
    this.stepNote.dataset.testid = 'step-note';
    this.stepNote.setAttribute('aria-live', 'polite');
    this.stepNote.hidden = true;
    this.panel.gaugeSlot.before(this.stepNote);
    this.transport = new Transport(
      {
        play: byId<HTMLButtonElement>('play'),
        step: byId<HTMLButtonElement>('step'),
        reset: byId<HTMLButtonElement>('reset'),
        speed: byId<HTMLInputElement>('speed'),
        speedLabel: byId('speed-label'),
      },
      store,
      {
        togglePlay: () => this.togglePlay(),
        step: () => this.step(),
        reset: () => this.reset(),
        speed: (i) => this.setSpeed(i),
      },
    );

    this.landscape = new LandscapeChart(byId('landscape-slot'), store);
    const historySlot = byId('history-slot');
    this.timeSlider = new TimeSlider(historySlot.parentElement!, historySlot, store, () =>
      this.clock.request(),
    );
    this.scrubber = new HistoryScrubber(historySlot, store, {
      scrub: (n) => this.scrubTo(n),
      live: () => this.leaveHistory(true),
    });
    // The landscape costs the worker grid simulations: ask for it only while it is on screen.
    new IntersectionObserver((entries) => {
      const visible = entries.some((e) => e.isIntersecting);
      if (visible === store.landscapeVisible) return;
      store.landscapeVisible = visible;
      this.solver.send({ type: 'landscape', on: visible });
      store.dirty.landscape = true;
      this.clock.request();
    }).observe(this.landscape.el);
    this.presentation = new Presentation(
      {
        toggle: byId<HTMLButtonElement>('present-toggle'),
        settingsButton: byId<HTMLButtonElement>('settings-open'),
        drawer: byId('settings-drawer'),
        drawerBody: byId('settings-drawer-body'),
        drawerClose: byId<HTMLButtonElement>('settings-close'),
        drawerCards: Array.from(
          document.querySelectorAll<HTMLElement>('.params, .keyframes, .convergence, .shortcuts'),
        ),
        landscapeToggle: byId<HTMLButtonElement>('landscape-toggle'),
        lessonToggle: byId<HTMLButtonElement>('lesson-toggle'),
        landscapeSlot: byId('landscape-slot'),
        chart: gd,
      },
      store,
      { changed: (on) => this.presentationChanged(on) },
    );
    const proportions = byId<HTMLButtonElement>('true-proportions');
    proportions.addEventListener('click', () => {
      store.trueProportions = !store.trueProportions;
      proportions.setAttribute('aria-pressed', String(store.trueProportions));
      this.mainChart.refit();
      store.dirty.chart = true;
      this.clock.request();
    });

    this.lessonPanel = new LessonPanel(
      byId('lesson-slot'),
      store,
      {
        requestChanged: () => this.sendLessonRequest(),
        redrawChart: () => {
          store.dirty.chart = true;
          this.clock.request();
        },
      },
      gd,
    );
    this.sendLessonRequest();

    byId('export-csv').addEventListener('click', () => this.exportCsv());
    byId('copy-markdown').addEventListener('click', () => void this.copyTable('md'));
    byId('copy-latex').addEventListener('click', () => void this.copyTable('latex'));
    const report = (message: string): void => this.showNotice(message);
    addFigureButtons(
      byId('main-chart-actions'),
      gd,
      'the trajectory chart',
      () => figureName(store, 'trajectory'),
      report,
    );
    addFigureButtons(
      byId('convergence-actions'),
      byId('convergence-chart'),
      'the convergence chart',
      () => figureName(store, 'convergence'),
      report,
    );
    this.scopeButton = byId<HTMLButtonElement>('convergence-scope');
    this.scopeButton.addEventListener('click', () => this.toggleConvergenceScope());
    byId('reset-all').addEventListener('click', () => this.resetAll());
    renderShortcutList(byId('shortcut-list'));
    byId('export-scenario').addEventListener('click', () =>
      download(
        `${slug(store.scenario.name)}.scenario.json`,
        scenarioJson(store.scenario),
        'application/json',
      ),
    );
    const importInput = byId<HTMLInputElement>('import-file');
    byId('import-scenario').addEventListener('click', () => importInput.click());
    importInput.addEventListener('change', () => void this.importFile(importInput));
    byId('copy-link').addEventListener('click', () => void this.copyLink());
    new Keyboard(document, {
      togglePlay: () => this.togglePlay(),
      step: () => this.step(),
      reset: () => this.reset(),
      slower: () => this.setSpeed(this.store.speedIndex - 1),
      faster: () => this.setSpeed(this.store.speedIndex + 1),
      focusTarget: () => this.handles.focus(),
      undo: () => this.edits.undo(),
      redo: () => this.edits.redo(),
      leaveHistory: () => {
        if (this.store.recall) this.leaveHistory(true);
      },
    });
    window.addEventListener('hashchange', () => {
      if (location.hash !== this.lastHash) this.loadHash();
    });
    // Watches the table's card, not the table: the table is empty (0 px high) until it is first on
    // screen, so at the page's end it could touch the viewport, fill, and push itself out of view.
    new IntersectionObserver((entries) => {
      const visible = entries.some((e) => e.isIntersecting);
      if (visible === store.tableVisible) return;
      store.tableVisible = visible;
      store.dirty.table = true;
      this.sendSensitivityWindow();
      this.clock.request();
    }).observe(byId('sensitivity-table').closest('.table-card') ?? byId('sensitivity-table'));
    new ResizeObserver(() => this.handles.position()).observe(gd);

    // The link's launch options: `play=0` opens paused at iteration 0, `present=1` in presentation mode.
    const launch = launchOptions(location.search, location.hash);
    if (launch.play === false) store.playing = false;
    if (launch.present) this.presentation.set(true, false);
    this.loadHash();
    this.restart(false);
    this.clock.request();
  }

  /**
   * Presentation mode shows the table block without scrolling: when its numbers are too wide for the
   * screen (drag's −0.06282 against the lecture's 9), one timestep column fewer per page, down to
   * PRESENT_TABLE_MIN_STEP_COLUMNS. It only shrinks while the problem's shape and the window stay the
   * same (no back and forth as numbers change width); a new shape or size starts again from the most.
   */
  private fitTableToScreen(): void {
    const s = this.store;
    const key = `${s.scenario.steps}|${s.scenario.controls}|${window.innerWidth}`;
    if (key !== this.tableFitKey) {
      this.tableFitKey = key;
      if (s.tableStepColumns !== PRESENT_TABLE_STEP_COLUMNS)
        this.setTableStepColumns(PRESENT_TABLE_STEP_COLUMNS);
      return;
    }
    // Narrowed and redrawn at once (a few synchronous layouts), not one column per worker frame.
    const scroller = this.table.scroller;
    while (
      scroller.scrollWidth > scroller.clientWidth + 1 &&
      s.tableStepColumns > PRESENT_TABLE_MIN_STEP_COLUMNS
    ) {
      this.setTableStepColumns(s.tableStepColumns - 1);
      this.table.draw();
    }
  }

  private setTableStepColumns(n: number): void {
    const s = this.store;
    s.tableStepColumns = n;
    this.table.setStepColumns(n);
    s.dirty.table = true;
    this.sendSensitivityWindow();
    this.clock.request();
  }

  /** Presentation mode came or went: the table's page width, the chart's sizes and view change. */
  private presentationChanged(on: boolean): void {
    const s = this.store;
    s.tableStepColumns = on ? PRESENT_TABLE_STEP_COLUMNS : TABLE_STEP_COLUMNS;
    this.table.setStepColumns(s.tableStepColumns);
    this.tableFitKey = '';
    this.mainChart.refit();
    s.touchAll();
    this.sendSensitivityWindow();
    // Plotly resizes its charts on window resize (responsive: true); the layout changed without one.
    requestAnimationFrame(() => window.dispatchEvent(new Event('resize')));
    this.clock.request();
  }

  /** Loads the chart library; once it is there every chart draws (a failure is said in the chart areas). */
  private loadCharts(): void {
    loadPlotly().then(
      () => {
        this.chartLoading.done();
        this.metrics.chartsLoaded = performance.now();
        this.store.dirty.chart = this.store.dirty.convergence = this.store.dirty.landscape = true;
        this.clock.request();
      },
      (e: unknown) => {
        console.error(e);
        this.chartLoading.failed(e instanceof Error ? e.message : String(e));
      },
    );
  }

  /** The hook for tests and the benchmark. */
  debugHook(): DebugHook {
    const store = this.store;
    return {
      state: () => {
        const f = store.frame;
        const arc: number[][] = [];
        if (f)
          for (let i = 0; i < f.trajectory.length; i += 4) arc.push([f.trajectory[i]!, f.trajectory[i + 1]!]);
        return {
          runId: store.runId,
          iteration: f ? f.iteration : null,
          objective: f ? f.objective : null,
          controls: f ? Array.from(f.controls) : [],
          gradient: f ? Array.from(f.gradient) : [],
          targets: store.scenario.keyframes.map((k) => ({
            step: k.step,
            x: k.position[0],
            y: k.position[1],
            pinned: k.pinned === true,
          })),
          residuals: f ? f.keyframes.map((r) => r.positionError) : [],
          arc,
          playing: store.playing,
          speed: store.speed,
          workerPlaying: f ? f.playing : null,
          stop: f ? f.stop : null,
          stopDetail: f ? f.stopDetail : '',
          compromise: f ? f.compromise : null,
          scenario: cloneScenario(store.scenario),
          workersStarted: this.solver.started,
          workerStatus: store.workerStatus?.text ?? '',
          workerProblem: store.workerProblem,
        };
      },
      metrics: this.metrics,
      faults: {
        terminateWorker: () => this.solver.terminate(),
        sendRaw: (message) => this.solver.send(message as ToWorker),
      },
    };
  }

  // ----- The worker's health ----------------------------------------------------------------------

  /** Every WORKER_CHECK_MS: a stalled worker is replaced; an old "restarted" line goes. */
  private checkWorker(): void {
    const now = performance.now();
    const st = this.store.workerStatus;
    if (st?.until != null && now > st.until) {
      this.store.workerStatus = null;
      this.clock.request();
    }
    if (this.solver.running && this.watchdog.stalled(now))
      this.workerFailed(`stopped answering for ${WORKER_STALL_MS / 1000} s`);
  }

  /**
   * The worker crashed, stalled or reported an internal error: start a fresh one and resume the
   * current scenario from the last drawn controls, unless it already failed on this very scenario
   * moments after an automatic restart (then stop, say so, and offer the last good scenario).
   */
  private workerFailed(what: string): void {
    const s = this.store;
    const now = performance.now();
    this.watchdog.reset(now);
    if (!this.restartGuard.mayRestart(now, JSON.stringify(s.scenario))) {
      this.solver.stop();
      const good = this.goodScenarios.find((g) => JSON.stringify(g) !== JSON.stringify(s.scenario));
      s.workerStatus = {
        kind: 'stopped',
        text: `The solver ${what} again within ${WORKER_RESTART_WINDOW_MS / 1000} s on this scenario, so it was not restarted. Change a setting or press Reset to try again.`,
        offer: good
          ? `Open the last good scenario (${clipText(good.name, 40)})`
          : JSON.stringify(s.scenario) === JSON.stringify(lectureScenario())
            ? 'Try the lecture example again'
            : 'Open the lecture example',
        until: null,
      };
      s.touchAll();
      this.clock.request();
      return;
    }
    this.solver.restart();
    this.lessonRequestSent = ''; // a fresh worker has not been told what the lesson needs
    this.workerHasRun = false;
    this.solver.send({ type: 'landscape', on: this.store.landscapeVisible }); // nor whether the landscape shows
    s.workerStatus = {
      kind: 'restarted',
      text: `The solver ${what}; a fresh one was started and resumes from the last drawn iterate.`,
      offer: null,
      until: null,
    };
    this.restart(true);
  }

  /** The "stopped" line's button: the last scenario that ran well, else the lecture example. */
  private openGoodScenario(): void {
    const s = this.store;
    const good = this.goodScenarios.find((g) => JSON.stringify(g) !== JSON.stringify(s.scenario));
    const same = good && PRESETS.find((p) => JSON.stringify(p.scenario()) === JSON.stringify(good));
    if (good) this.useScenario(good, same?.id ?? '');
    else this.useScenario(lectureScenario(), 'lecture');
  }

  /** Before a user's action needs the worker: one that was stopped after failures starts afresh. */
  private ensureWorker(): void {
    if (this.solver.running) return;
    this.solver.restart();
    this.lessonRequestSent = ''; // a fresh worker has not been told what the lesson needs
    this.workerHasRun = false;
    this.solver.send({ type: 'landscape', on: this.store.landscapeVisible }); // nor whether the landscape shows
    this.watchdog.reset(performance.now());
    this.store.workerStatus = null;
    this.store.dirty.readout = true;
  }

  // ----- Runs -------------------------------------------------------------------------------------

  /** Asks for a new run at the next animation frame (warm: from the current controls). */
  private restart(warm: boolean): void {
    this.pendingRun = { warm: this.pendingRun ? this.pendingRun.warm && warm : warm };
    // Paused, a new run waits at its start for Step or Play (and the status says so).
    if (!this.store.playing) {
      this.store.awaitingStep = true;
      this.store.dirty.readout = true;
    }
    this.urlDirty = true;
    this.clock.request();
  }

  private workerSpeed(): number | 'max' {
    return this.store.draggingKeyframe !== null ? 'max' : this.store.speed;
  }

  private windowForWorker(): SensitivityWindow | null {
    const s = this.store;
    return s.sensitivityWindow(s.tableStepColumns, TABLE_CONTROL_COLUMNS, controlCount(s.scenario));
  }

  private flushRun(now = performance.now()): void {
    const pending = this.pendingRun;
    if (!pending) return;
    const s = this.store;
    // A warm restart (the target moved) waits until the current run has drawn an iterate past its
    // start, for at most RUN_PROGRESS_WAIT_MS: the worker's first frame of a run is its starting guess,
    // so replacing runs every display frame would warm-start each from the last one's start, forever.
    const waiting =
      pending.warm && s.playing && !s.runShowedProgress && now - this.lastRunSent < RUN_PROGRESS_WAIT_MS;
    if (waiting) {
      this.clock.request();
      return;
    }
    this.pendingRun = null;
    this.lastRunSent = now;
    // A new run has its own history: the scrubber returns to live (and to playing, if it paused it).
    if (s.recall) {
      if (s.recall.resumePlaying) s.playing = true;
      s.recall = null;
      s.dirty.chart = s.dirty.readout = s.dirty.table = s.dirty.keyframes = s.dirty.history = true;
      s.dirty.transport = true;
    }
    this.ensureWorker();
    s.runId++;
    s.runShowedProgress = false;
    const current = s.frame?.controls;
    // Warm only from an iterate of the current problem: while a cold run (a reset, a new N or
    // controls mode) has shown nothing yet, s.frame is still the previous problem's, and its
    // controls would undo the reset or mean something else; the new run stays cold then.
    const coldPending = s.coldRunId !== -1;
    // Nor from a diverged run: its controls are the blown-up ones, and every edit would start there.
    const diverged = s.frame?.stop === 'diverged';
    // 'previous': the worker starts from the iterate it has (newer than the one drawn here), and no
    // copy of the controls (200,002 of them at N = 100,000) crosses over per drag move.
    // A fresh worker (after a failure) has no iterate of its own: it gets the drawn controls.
    const warm =
      pending.warm && !coldPending && !diverged && current && current.length === controlCount(s.scenario);
    const warmStart = !warm ? null : this.workerHasRun ? ('previous' as const) : Float64Array.from(current);
    if (!warmStart) s.coldRunId = s.runId;
    this.solver.send(
      {
        type: 'configure',
        runId: s.runId,
        scenario: cloneScenario(s.scenario),
        warmStart,
        playing: s.playing,
        speed: this.workerSpeed(),
        sensitivities: this.windowForWorker(),
      },
      warmStart instanceof Float64Array ? [warmStart.buffer] : [],
    );
    this.workerHasRun = true;
    this.watchdog.requested(now);
  }

  /** Tells the worker what the lesson panel needs (the focus step, the prediction), when it changed. */
  private sendLessonRequest(): void {
    const request = this.lessonPanel.request();
    const json = JSON.stringify(request);
    if (json === this.lessonRequestSent) return;
    this.lessonRequestSent = json;
    this.solver.send({ type: 'lesson', request });
  }

  private sendSensitivityWindow(): void {
    this.solver.send({ type: 'sensitivities', window: this.windowForWorker() });
    // A recalled iterate's table block is recomputed for the new page too.
    if (this.store.recall) this.scrubTo(this.store.recall.iteration);
  }

  // ----- History (the scrubber) ---------------------------------------------------------------------

  /** Shows iteration n of the current run (recomputed by the worker); the live end returns to live. */
  private scrubTo(iteration: number): void {
    const s = this.store;
    const live = s.frame;
    if (!live || live.runId !== s.runId || !Number.isFinite(iteration)) return;
    const n = Math.max(
      Math.min(live.recallFrom, live.iteration),
      Math.min(live.iteration, Math.round(iteration)),
    );
    if (n >= live.iteration) {
      this.leaveHistory(true);
      return;
    }
    if (!s.recall) {
      // Looking back pauses the run (as scrubbing a video does), so the iterate stays kept and the page still.
      const resumePlaying = s.playing;
      if (s.playing) {
        s.playing = false;
        this.solver.send({ type: 'pause' });
      }
      s.recall = { runId: s.runId, iteration: n, requestId: 0, frame: null, resumePlaying };
    }
    s.recall.iteration = n;
    s.recall.requestId = ++this.recallRequests;
    this.solver.send({
      type: 'recall',
      runId: s.runId,
      iteration: n,
      requestId: s.recall.requestId,
      sensitivities: this.windowForWorker(),
    });
    s.dirty.history = s.dirty.readout = s.dirty.transport = s.dirty.landscape = true;
    this.clock.request();
  }

  /** Back to the live run; `resume` plays again when scrubbing had paused it. */
  private leaveHistory(resume: boolean): void {
    const s = this.store;
    const r = s.recall;
    if (!r) return;
    s.recall = null;
    if (resume && r.resumePlaying && !s.playing) {
      s.playing = true;
      this.solver.send({ type: 'play' });
    }
    s.dirty.chart = s.dirty.readout = s.dirty.table = s.dirty.keyframes = true;
    s.dirty.history = s.dirty.landscape = s.dirty.transport = true;
    this.clock.request();
  }

  private onWorkerMessage(m: FromWorker): void {
    const s = this.store;
    switch (m.type) {
      case 'frame':
        this.metrics.framesReceived++;
        this.metrics.firstWorkerFrame ??= performance.now();
        this.watchdog.frame(performance.now(), m.runId === s.runId, m.playing && m.stop === null);
        if (m.runId < s.runId) {
          // A stale run's frame: not drawn, but acknowledged so the worker is never left waiting.
          this.solver.send({ type: 'ack', frameId: m.frameId });
          this.watchdog.acked(performance.now());
          return;
        }
        this.inbox.push(m);
        this.clock.request();
        return;
      case 'invalid':
        this.watchdog.message(performance.now());
        if (m.runId !== s.runId) return;
        s.workerProblem = `The solver rejected these settings: ${formatErrors(m.errors)}`;
        s.workerProblemRunId = m.runId;
        s.dirty.readout = true;
        this.clock.request();
        return;
      case 'recalled':
        s.acceptRecalled(m);
        this.clock.request();
        return;
      case 'landscape':
        // The newest run's landscape (an older run's stays until the new one's arrives).
        if (m.runId > s.runId || (s.landscape && m.runId < s.landscape.runId)) return;
        s.landscape = m;
        s.dirty.landscape = true;
        this.clock.request();
        return;
      case 'error':
        // The worker caught a failure of its own and stopped the run: shown until a good frame of a
        // later run, and the run is started again (warm) unless it keeps failing on this scenario.
        this.watchdog.message(performance.now());
        s.workerProblem = `Solver error: ${clipText(String(m.message), 200)}`;
        s.workerProblemRunId = s.runId;
        s.dirty.readout = true;
        this.workerFailed(`reported an error (${clipText(String(m.message), 120)})`);
        return;
      default: {
        // Not a message of the protocol (a bug on the worker's side): shown until the next good frame.
        const never: never = m;
        s.workerProblem = `Solver error: unknown message ${clipText(JSON.stringify(never) ?? String(never), 120)}`;
        s.workerProblemRunId = s.runId - 1;
        s.dirty.readout = true;
        this.clock.request();
      }
    }
  }

  // ----- Render -----------------------------------------------------------------------------------

  private render(now: number): void {
    const t0 = performance.now();
    const s = this.store;
    this.handles.flushDrag();
    this.flushRun(now);
    if (this.mainChart.busy) {
      // Plotly is still drawing the previous frame: keep what arrived for the next animation frame.
      this.clock.request();
      return;
    }
    const frames = this.inbox;
    this.inbox = [];
    for (const f of frames) if (f.runId === s.runId) s.acceptFrame(f);
    const latest = frames.length > 0 ? s.frame : null;
    if (latest && latest.runId === s.runId && latest.stabilityLimit !== null)
      this.stepContext = {
        physics: physicsKey(s.scenario),
        limit: latest.stabilityLimit,
        gradient: latest.gradient,
      };
    // Acknowledged now, though drawn below: the drawing runs in this same task, so nothing can come
    // in between, and the worker prepares its next frame while Plotly draws this one (acknowledging
    // after the draw made every other display frame miss its iterate).
    for (const f of frames) {
      this.solver.send({ type: 'ack', frameId: f.frameId });
      this.watchdog.acked(now);
    }
    if (frames.some((f) => f.runId === s.runId)) this.frameDrawn(now);

    const d = s.dirty;
    // Null while the chart library loads: the chart stays marked dirty and draws once it is there.
    const chartDraw = d.chart || this.mainChart.owesDraw ? this.mainChart.draw(now) : undefined;
    if (chartDraw)
      chartDraw
        .then(() => {
          this.metrics.firstChartDrawn ??= performance.now();
          this.handles.position();
        })
        // A failed draw is a bug: say so on the page (and in the console) instead of failing silently.
        .catch((e: unknown) => {
          console.error(e);
          this.showNotice(`The chart could not be drawn: ${e instanceof Error ? e.message : String(e)}`);
        });
    if (this.mainChart.owesDraw) this.clock.request();
    // The convergence chart is secondary and a Plotly call costs ~7 ms: a few times a second is enough.
    const convergenceDue = now - this.lastConvergenceDraw >= CONVERGENCE_INTERVAL_MS;
    if (d.convergence && convergenceDue && !this.convergence.busy) {
      if (this.convergence.draw(s.history, s.convergenceScope)) {
        this.lastConvergenceDraw = now;
        d.convergence = false;
      }
    } else if (d.convergence) this.clock.request();
    if (d.table && s.tableVisible) {
      this.table.draw();
      if (s.presenting) this.fitTableToScreen();
    }
    if (d.readout || d.transport) this.readout.draw();
    if (d.fields) {
      this.panel.draw();
      if (this.stepNote.textContent !== s.stepNote) this.stepNote.textContent = s.stepNote;
      this.stepNote.hidden = s.stepNote === '';
    }
    this.syncObjectiveTexts();
    if (d.keyframes || frames.length > 0) this.keyframePanel.draw();
    d.keyframes = false;
    if (d.readout || d.fields) this.gauge.draw();
    if (d.transport) this.transport.draw();
    if (d.history || d.readout) this.scrubber.draw();
    this.timeSlider.draw(now);
    d.history = false;
    // The landscape: a few times a second at most (its Plotly call redraws ~15 traces).
    if (d.landscape || d.fields) {
      // While a target is dragged the main chart comes first: the landscape redraws less often then.
      const interval = LANDSCAPE_DRAW_INTERVAL_MS * (s.draggingKeyframe !== null ? 2.5 : 1);
      if (now - this.lastLandscapeDraw >= interval && !this.landscape.busy) {
        this.landscape.draw()?.catch((e: unknown) => {
          console.error(e);
          this.showNotice(`The landscape could not be drawn: ${e instanceof Error ? e.message : String(e)}`);
        });
        this.lastLandscapeDraw = now;
        d.landscape = false;
      } else {
        d.landscape = true;
        this.clock.request();
      }
    }
    this.sendLessonRequest(); // the table highlight or the selected keyframe may have moved the focus step
    if (d.lesson) this.lessonPanel.draw();
    d.lesson = false;
    this.workerStatus.draw();
    if (chartDraw !== null) d.chart = false;
    d.readout = d.fields = d.transport = false;
    if (s.tableVisible) d.table = false;

    if (frames.length > 0) {
      const f = s.frame;
      this.metrics.drawn(
        now,
        performance.now() - t0,
        performance.now(),
        f?.runId ?? -1,
        f?.trajectory ?? null,
        f?.iterationsPerSecond ?? 0,
      );
    }
    this.writeUrl(now);
  }

  /** A good frame of the current run: its scenario ran well, and a "restarted" line may now time out. */
  private frameDrawn(now: number): void {
    const s = this.store;
    if (this.goodScenarios[0] !== s.scenario) {
      this.goodScenarios = [s.scenario, ...this.goodScenarios.filter((g) => g !== s.scenario)].slice(0, 2);
    }
    if (s.workerStatus?.kind === 'restarted' && s.workerStatus.until === null)
      s.workerStatus.until = now + WORKER_RECOVERED_NOTICE_MS;
  }

  private writeUrl(now: number): void {
    // Not while a target is dragged: history.replaceState costs 10-15 ms here, a dropped frame each
    // time; the drag's end writes the URL (dragEnd marks it dirty).
    if (this.store.draggingKeyframe !== null) return;
    if (!this.urlDirty || now - this.lastUrlWrite < URL_UPDATE_MS) {
      if (this.urlDirty) this.clock.request();
      return;
    }
    this.urlDirty = false;
    this.lastUrlWrite = now;
    const hash = hashOf(this.store.scenario);
    const atStart = this.store.presetId === 'lecture' && location.hash === '';
    if (hash !== location.hash && !atStart) {
      this.lastHash = hash;
      history.replaceState(null, '', hash);
    }
  }

  // ----- Transport --------------------------------------------------------------------------------

  private togglePlay(): void {
    const s = this.store;
    // Play while looking back: back to the live run, which then plays.
    if (s.recall) this.leaveHistory(false);
    if (s.runEnded() || !this.solver.running) {
      // Play after a stop runs again: on from the current iterate (a fresh iteration budget), or
      // from the initial guess after a divergence.
      this.restart(s.frame?.stop !== 'diverged');
      s.dirty.transport = s.dirty.readout = true;
      this.clock.request();
      return;
    }
    s.playing = !s.playing;
    s.awaitingStep = false;
    this.solver.send({ type: s.playing ? 'play' : 'pause' });
    // Play always brings a frame (the worker's run changes state); pause may not (already paused there).
    if (s.playing) this.watchdog.requested(performance.now());
    s.dirty.transport = s.dirty.readout = true;
    this.clock.request();
  }

  private step(): void {
    const s = this.store;
    if (s.recall) this.leaveHistory(false);
    if (!this.solver.running) this.restart(true);
    this.flushRun();
    s.playing = false;
    s.awaitingStep = false;
    this.solver.send({ type: 'step' });
    this.watchdog.requested(performance.now());
    s.dirty.transport = s.dirty.readout = true;
    this.clock.request();
  }

  private reset(): void {
    this.mainChart.refit();
    this.restart(false);
  }

  private setSpeed(index: number): void {
    const s = this.store;
    s.speedIndex = Math.max(0, Math.min(SPEEDS.length - 1, index));
    if (s.draggingKeyframe === null) this.solver.send({ type: 'speed', speed: s.speed });
    s.dirty.transport = true;
    this.clock.request();
  }

  // ----- Target -----------------------------------------------------------------------------------

  private selectKeyframe(k: number): void {
    const s = this.store;
    if (s.selectedKeyframe === k) return;
    s.selectedKeyframe = k;
    for (const f of FIELDS) {
      if (!f.id.startsWith('target-')) continue;
      s.fieldTexts[f.id] = fieldTextOf(f, s.scenario, k);
      delete s.fieldErrors[f.id];
    }
    s.dirty.fields = s.dirty.chart = true;
    this.clock.request();
  }

  private dragStart(k: number): void {
    const s = this.store;
    this.edits.beginDrag();
    this.selectKeyframe(k);
    s.draggingKeyframe = k;
    // Follow the pointer at full speed: at a teaching pace each move would restart a run that never got going.
    if (s.playing) this.solver.send({ type: 'speed', speed: 'max' });
    s.dirty.readout = true;
    this.clock.request();
  }

  private dragEnd(): void {
    const s = this.store;
    s.draggingKeyframe = null;
    this.edits.endDrag(); // one drag, one undo step
    this.solver.send({ type: 'speed', speed: s.speed });
    this.urlDirty = true;
    s.dirty.readout = s.dirty.chart = true;
    this.clock.request();
  }

  private moveTarget(k: number, x: number, y: number, time: number): void {
    const s = this.store;
    const key = s.scenario.keyframes[k];
    if (!key || key.pinned === true || !Number.isFinite(x) || !Number.isFinite(y)) return;
    if (key.position[0] === x && key.position[1] === y) return;
    if (s.selectedKeyframe !== k) this.selectKeyframe(k);
    s.fieldTexts['target-x'] = String(x);
    s.fieldTexts['target-y'] = String(y);
    this.metrics.move(time, x, y, key.step, s.runId + (this.pendingRun ? 1 : 0));
    this.applyFields();
  }

  // ----- Controls and keyframes (the keyframe panel, presses on the arc) --------------------------

  /** Brings the keyframe panel's texts up to date with a scenario changed elsewhere (drag, fields, preset). */
  private syncObjectiveTexts(): void {
    const s = this.store;
    if (s.scenario === this.seenScenario) return;
    this.seenScenario = s.scenario;
    refreshObjectiveTexts(s.objectiveTexts, s.objectiveErrors, s.scenario);
    if (s.objectiveErrors.controls === undefined) s.controlsText = s.scenario.controls;
    s.dirty.keyframes = true;
  }

  /**
   * Runs a scenario made by the keyframe panel or a press on the arc: the target fields follow it.
   * Cold (warmStart null) when the controls mode changed, since the same u means other things then.
   */
  private useObjectives(next: Scenario, cold: boolean): void {
    const s = this.store;
    const previous = s.scenario;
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
    s.dirty.chart = s.dirty.readout = s.dirty.table = s.dirty.fields = s.dirty.keyframes = true;
    if (cold) this.mainChart.refit();
    this.restart(!cold);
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
    s.dirty.keyframes = true;
    if (check.scenario && JSON.stringify(check.scenario) !== JSON.stringify(s.scenario))
      this.useObjectives(check.scenario, check.scenario.controls !== s.scenario.controls);
    this.clock.request();
  }

  private setControls(mode: ControlMode): void {
    this.store.controlsText = mode;
    this.applyObjectives();
  }

  private effortInput(text: string): void {
    this.store.objectiveTexts.effort = text;
    this.applyObjectives();
  }

  private keyframeInput(i: number, key: KeyframeKey, text: string): void {
    const row = this.store.objectiveTexts.keyframes[i];
    if (!row) return;
    row[key] = text;
    this.applyObjectives();
  }

  private velocityToggle(i: number, on: boolean): void {
    const row = this.store.objectiveTexts.keyframes[i];
    if (!row) return;
    row.velocityOn = on;
    this.applyObjectives();
  }

  /** Pins or unpins keyframe i: no effect on the maths, so the run goes on (only the URL and the look change). */
  private togglePin(i: number): void {
    const s = this.store;
    const k = s.scenario.keyframes[i];
    if (!k || s.draggingKeyframe === i) return;
    s.scenario = withPin(s.scenario, i, k.pinned !== true);
    s.presetId = '';
    this.urlDirty = true;
    s.dirty.chart = s.dirty.keyframes = s.dirty.fields = true;
    this.clock.request();
  }

  /** Removes keyframe i (never the last one). */
  private removeKeyframe(i: number): void {
    const s = this.store;
    if (s.scenario.keyframes.length <= 1 || !s.scenario.keyframes[i] || s.draggingKeyframe !== null) return;
    if (s.selectedKeyframe > i) s.selectedKeyframe--;
    removeKeyframeTexts(s.objectiveTexts, s.objectiveErrors, i); // the other rows keep what is typed
    this.useObjectives(withoutKeyframe(s.scenario, i), false);
    this.handles.position();
  }

  /**
   * A press on the arc at timestep `step`: the unpinned keyframe already at that step, or a new one
   * there with its target under the pointer; null when a pinned one holds that step or there are
   * already as many keyframes as allowed.
   */
  private arcPress(step: number, x: number, y: number): number | null {
    const s = this.store;
    const ks = s.scenario.keyframes;
    const here = ks.findIndex((k) => k.step === step);
    if (here >= 0) return ks[here]!.pinned === true ? null : here;
    if (ks.length >= LIMITS.maxKeyframes) {
      this.showNotice(`At most ${LIMITS.maxKeyframes} keyframes: remove one to add another.`);
      return null;
    }
    this.useAddedKeyframe(withKeyframe(s.scenario, step, x, y));
    return ks.length;
  }

  /** "Add keyframe": at the free timestep nearest the middle, where the arc is now. */
  private addKeyframe(): void {
    const s = this.store;
    const sc = s.scenario;
    if (sc.keyframes.length >= LIMITS.maxKeyframes) return;
    const n = sc.steps;
    const used = new Set(sc.keyframes.map((k) => k.step));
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
    const traj = s.frame?.trajectory;
    let x = sc.start.position[0];
    let y = sc.start.position[1];
    // The arc's point there, when it is a coordinate a scenario may hold (after a divergence it may
    // be astronomically far: then the start position, which always is).
    const inRange = (v: number): boolean => Math.abs(v) <= LIMITS.maxCoordinate;
    if (traj && traj.length === 4 * (n + 1) && inRange(traj[4 * step]!) && inRange(traj[4 * step + 1]!)) {
      x = Number(traj[4 * step]!.toPrecision(6));
      y = Number(traj[4 * step + 1]!.toPrecision(6));
    }
    this.useAddedKeyframe(withKeyframe(sc, step, x, y));
  }

  /** Runs a scenario with one keyframe appended; the rows already there keep what is typed in them. */
  private useAddedKeyframe(next: Scenario): void {
    appendKeyframeTexts(this.store.objectiveTexts, next.keyframes[next.keyframes.length - 1]!);
    this.useObjectives(next, false);
  }

  // ----- Fields and presets -----------------------------------------------------------------------

  private fieldInput(id: FieldId, text: string): void {
    const s = this.store;
    if (id === 'optimizer' && text !== s.scenario.optimizer.method && OPTIMIZER_METHODS.includes(text))
      this.proposeStep(text as OptimizerMethod);
    else if (id === 'step-size') s.stepNote = '';
    s.fieldTexts[id] = text;
    this.applyFields();
  }

  /**
   * A new optimizer gets a step size that suits it (core stepSize.ts: from the stability limit at the
   * current iterate, β for momentum, a length in the controls' units for Adam), written into the
   * step-size field as if typed, with a note saying where it comes from.
   */
  private proposeStep(method: OptimizerMethod): void {
    const s = this.store;
    const c = this.stepContext;
    const proposal =
      c && c.physics === physicsKey(s.scenario)
        ? proposeStepSize(method, {
            limit: c.limit,
            momentum: s.scenario.optimizer.momentum,
            gradient: c.gradient,
          })
        : null;
    if (proposal) {
      s.fieldTexts['step-size'] = String(proposal.stepSize);
      s.stepNote = proposal.note;
    } else
      s.stepNote =
        method === 'gauss-newton'
          ? ''
          : 'The step size is kept: this problem’s stability limit is not known yet (it is not computed for very large problems).';
    s.dirty.fields = true;
  }

  /** Validates every field; runs the result when it is good and differs from what runs now. */
  private applyFields(): void {
    const s = this.store;
    const check = checkFields(s.scenario, s.selectedKeyframe, s.fieldTexts);
    s.fieldErrors = check.fieldErrors;
    s.otherErrors = check.otherErrors;
    s.dirty.fields = true;
    if (check.scenario && JSON.stringify(check.scenario) !== JSON.stringify(s.scenario)) {
      const changed = changedFields(s.scenario, check.scenario, s.selectedKeyframe);
      const warm = changed.every((id) => FIELDS.find((f) => f.id === id)?.warmStart === true);
      s.scenario = check.scenario;
      s.presetId = '';
      s.dirty.chart = s.dirty.readout = s.dirty.table = true;
      if (!warm) this.mainChart.refit();
      this.restart(warm);
      // And the keyframe panel may hold text that was invalid only against the old scenario. Its
      // texts first follow the new scenario (a drag moved a target), then it is checked.
      this.crossCheck(() => {
        this.syncObjectiveTexts();
        this.applyObjectives();
      });
    }
    this.clock.request();
  }

  private choosePreset(id: string): void {
    const p = presetById(id);
    if (!p) {
      this.store.dirty.fields = true;
      this.clock.request();
      return;
    }
    this.useScenario(p.scenario(), p.id);
  }

  private useScenario(scenario: Scenario, presetId: string): void {
    // A preset, a link or a file: what "Reset all" returns to from now on.
    this.base = { scenario: cloneScenario(scenario), presetId, selectedKeyframe: 0 };
    this.store.stepNote = '';
    this.store.setScenario(scenario, presetId);
    this.store.tableStep0 = this.store.tableCol0 = 0;
    this.mainChart.refit();
    this.restart(false);
  }

  /** Reads the scenario from the URL hash, if it holds one. */
  private loadHash(): void {
    const r = scenarioFromHash(location.hash);
    if (!r) return;
    this.lastHash = location.hash;
    if (!r.ok) {
      this.showNotice(`The link’s scenario could not be used: ${r.message}. Showing the lecture example.`);
      this.useScenario(lectureScenario(), 'lecture');
      return;
    }
    const same = PRESETS.find((p) => JSON.stringify(p.scenario()) === JSON.stringify(r.scenario));
    this.useScenario(r.scenario, same?.id ?? '');
    this.showNotice('');
  }

  private showNotice(text: string): void {
    this.notice.textContent = text;
    this.notice.hidden = text === '';
  }

  private async importFile(input: HTMLInputElement): Promise<void> {
    const file = input.files?.[0];
    input.value = '';
    if (!file) return;
    // Refused before reading when too large (or empty): the size is known without reading.
    const refusal = importRefusal(file.name, file.size);
    if (refusal !== null) {
      this.showNotice(refusal);
      return;
    }
    const r = scenarioFromJson(await file.text());
    if (!r.ok) {
      this.showNotice(`${clipText(file.name)} could not be used: ${r.message}`);
      return;
    }
    this.showNotice(`Loaded ${clipText(file.name)}.`);
    this.edits.edit('', () => this.useScenario(r.scenario, ''));
  }

  private async copyLink(): Promise<void> {
    const hash = hashOf(this.store.scenario);
    this.lastHash = hash;
    history.replaceState(null, '', hash);
    try {
      await navigator.clipboard.writeText(location.href);
      this.showNotice('Link copied: it opens this scenario.');
    } catch {
      this.showNotice(`Copy this link: ${location.href}`);
    }
  }

  // ----- Export -----------------------------------------------------------------------------------

  /** The table of the current iterate as CSV, in the CLI's `table --format csv` format. */
  csvOfCurrentIterate(): string | null {
    const s = this.store;
    const f = s.shownFrame;
    // Only an iterate of the run of the current scenario: right after a change (a cold restart, a
    // drag) the frame is still the previous run's, whose controls belong to another problem.
    if (!f || f.runId !== s.runId) return null;
    const problem = new Problem(s.scenario);
    const win = s.tableWindow(s.tableStepColumns, TABLE_CONTROL_COLUMNS, problem.nu);
    // All controls when they are few (the lecture's table); the table's page of them with god forces.
    const block =
      problem.nu <= CSV_ALL_CONTROLS
        ? tableBlock(problem, f.controls, f.iteration)
        : tableBlock(problem, f.controls, f.iteration, win.col0, win.ncols);
    return formatTableCsv([block]);
  }

  private exportCsv(): void {
    const csv = this.csvOfCurrentIterate();
    if (csv === null) {
      this.showNotice('The table is being computed for the new settings: export again in a moment.');
      return;
    }
    download(`sensitivity-table-iteration-${this.store.shownFrame?.iteration ?? 0}.csv`, csv, 'text/csv');
  }

  /** Copies the table's block as shown (its page of steps and controls) as Markdown or LaTeX. */
  private async copyTable(kind: 'md' | 'latex'): Promise<void> {
    const s = this.store;
    const f = s.frame;
    const win = s.tableWindow(TABLE_STEP_COLUMNS, TABLE_CONTROL_COLUMNS, controlCount(s.scenario));
    const block = f && f.runId === s.runId ? shownBlock(f, win) : null;
    if (!f || !block) {
      this.showNotice('The table is still filling in: copy it again in a moment.');
      return;
    }
    const name = kind === 'md' ? 'Markdown' : 'LaTeX';
    const text = kind === 'md' ? formatTableMarkdown([block]) : formatTableLatex([block]);
    const how = await this.copyDialog.copy(text, `the table (iteration ${f.iteration}) as ${name}`);
    if (how === 'clipboard') this.showNotice(`Copied the table (iteration ${f.iteration}) as ${name}.`);
  }

  // ----- Undo, redo, reset all ------------------------------------------------------------------

  /** "Reset all": back to the preset (or link, or file) the scenario came from, as one undo step. */
  private resetAll(): void {
    if (this.store.draggingKeyframe !== null) return;
    const base = this.base;
    this.edits.edit('', () => this.useScenario(base.scenario, base.presetId));
  }

  /** Shows a snapshot: warm when only targets or settings moved, cold when N or the controls changed. */
  private restore(snap: Snapshot): void {
    const s = this.store;
    const previous = s.scenario;
    s.selectedKeyframe = Math.min(snap.selectedKeyframe, snap.scenario.keyframes.length - 1);
    s.stepNote = '';
    s.setScenario(snap.scenario, snap.presetId);
    const cold = previous.steps !== snap.scenario.steps || previous.controls !== snap.scenario.controls;
    if (cold) {
      s.tableStep0 = s.tableCol0 = 0;
      this.mainChart.refit();
    }
    this.handles.position();
    this.restart(!cold);
  }

  private toggleConvergenceScope(): void {
    const s = this.store;
    s.convergenceScope = s.convergenceScope === 'run' ? 'all' : 'run';
    const all = s.convergenceScope === 'all';
    this.scopeButton.setAttribute('aria-pressed', String(all));
    byId('convergence-subtitle').textContent = CONVERGENCE_SUBTITLE[s.convergenceScope];
    s.dirty.convergence = true;
    this.lastConvergenceDraw = -Infinity;
    this.clock.request();
  }
}

/** The scenario without its optimizer: what the stability limit of a problem depends on. */
function physicsKey(s: Scenario): string {
  return JSON.stringify({ ...s, optimizer: null });
}
