/**
 * The composition of the app: builds the store, the run controller, the scenario editor, the file
 * actions and the views from index.html, wires the views' events to them, and runs the render loop.
 * Each part's purpose is in its own file:
 *  - runController.ts: the run lifecycle (configure, run ids, frames and acks, play / pause / step,
 *    the history scrubber's recalls, the worker's health and restarts);
 *  - scenarioEditor.ts: every edit of the scenario (drags, keyframes, fields, presets, undo);
 *  - fileActions.ts: the URL, Copy link, scenario files, the table's exports;
 *  - keyboardActions.ts: the keyboard map's handlers.
 * Physics never runs on this thread: the worker owns the optimization loop.
 *
 * Timing, in one place:
 *  - Input changes the store at once and asks for a render; a new run (`configure`) is sent at the
 *    start of the next animation frame, so a burst of pointer moves costs one configure per frame.
 *  - Worker frames are kept (latest wins) and drawn in requestAnimationFrame; each is acknowledged
 *    when the render takes it, which is the worker's credit to send the next. The UI never waits on it.
 */
import { cloneScenario } from '../core/index.ts';
import type { Scenario } from '../core/index.ts';
import type { ToWorker } from '../worker/protocol.ts';
import { RenderClock } from './clock.ts';
import { FileActions } from './fileActions.ts';
import { wireKeyboard } from './keyboardActions.ts';
import { Metrics } from './metrics.ts';
import { RunController } from './runController.ts';
import { ScenarioEditor } from './scenarioEditor.ts';
import type { SolverClient } from './solverClient.ts';
import {
  CONVERGENCE_DRAG_INTERVAL_MS,
  PANEL_DRAG_INTERVAL_MS,
  CONVERGENCE_INTERVAL_MS,
  LANDSCAPE_DRAW_INTERVAL_MS,
  LAB_DRAW_INTERVAL_MS,
  PRESENT_TABLE_MIN_STEP_COLUMNS,
  PRESENT_TABLE_STEP_COLUMNS,
  TABLE_CONTROL_COLUMNS,
  TABLE_STEP_COLUMNS,
} from './settings.ts';
import { LazyPresentation } from './presentationLoader.ts';
import { bodyX, bodyY, stateCount } from './stateLayout.ts';
import { AppStore } from './store.ts';
import { launchOptions } from './urlState.ts';
import type { ConvergenceChart } from './views/convergenceChart.ts';
import { loadPlotly } from './plotly.ts';
import { ChartLoading } from './views/chartLoading.ts';
import type { TimeSlider } from './views/timeSlider.ts';
import { isChain } from './bodyChain.ts';
import { HistoryScrubber } from './views/historyScrubber.ts';
import type { LandscapeChart } from './views/landscapeChart.ts';
import type { DiscontinuityLab } from './views/discontinuityLab.ts';
import { addFigureButtons, figureName } from './views/figureButtons.ts';
import { CompromiseNotice } from './views/compromiseNotice.ts';
import type { KeyframePanel } from './views/keyframePanel.ts';
import { LazyView } from './views/lazyView.ts';
import { lessonRequestOf, wireLessonKeys } from './views/lessonNav.ts';
import type { LessonPanel } from './views/lessonPanel.ts';
import { MainChart } from './views/mainChart.ts';
import { ParameterPanel } from './views/parameterPanel.ts';
import { Readout } from './views/readout.ts';
import type { SensitivityTable } from './views/sensitivityTable.ts';
import type { StabilityGauge } from './views/stabilityGauge.ts';
import { TargetHandles } from './views/targetHandles.ts';
import { Transport } from './views/transport.ts';
import { WorkerStatusLine } from './views/workerStatus.ts';
import { Subtitle } from './views/subtitle.ts';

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
    /** The run of the shown frame (null before one): below runId while a superseded run's frame is shown. */
    frameRunId: number | null;
    /**
     * Whether the shown frame is the current run's. While it is not (a retarget's superseded run,
     * drawn until the new run has a frame), `stop` is null and the numbers are for the targets that run
     * had: a test that waits for a result waits for `current` too.
     */
    current: boolean;
    iteration: number | null;
    objective: number | null;
    controls: number[];
    gradient: number[];
    targets: { step: number; x: number; y: number; pinned: boolean }[];
    /** Each keyframe's position error |p - p̂| in m at the current iterate (the worker's report). */
    residuals: number[];
    arc: number[][];
    /** The timestep of each arc point when the worker thinned the trajectory (large N), else null. */
    arcSteps: number[] | null;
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

export class App {
  readonly store = new AppStore();
  readonly metrics = new Metrics();
  private readonly runs: RunController;
  private readonly editor: ScenarioEditor;
  private readonly files: FileActions;
  private readonly clock: RenderClock;
  private readonly mainChart: MainChart;
  private readonly convergence: LazyView<ConvergenceChart>;
  private readonly table: LazyView<SensitivityTable>;
  private readonly readout: Readout;
  private readonly panel: ParameterPanel;
  private readonly gauge: LazyView<StabilityGauge>;
  private readonly transport: Transport;
  private readonly handles: TargetHandles;
  private readonly keyframePanel: LazyView<KeyframePanel>;
  private readonly compromise: CompromiseNotice;
  private readonly chartLoading: ChartLoading;
  // Views in chunks of their own (lazyView.ts): built when first wanted or after the first chart.
  private readonly landscape: LazyView<LandscapeChart>;
  private readonly lab: LazyView<DiscontinuityLab>;
  /** The lab's button was pressed while its chunk loads: open it when it arrives. */
  private labWanted = false;
  private lastLabDraw = -Infinity;
  /** Whether the lazily loaded views' chunks were asked for after the first chart (prefetchViews). */
  private prefetched = false;
  private readonly scrubber: HistoryScrubber;
  /** A rope's time slider under the chart (hidden for one body). */
  private readonly timeSlider: LazyView<TimeSlider>;
  private lastLandscapeDraw = -Infinity;
  private readonly presentation: LazyPresentation;
  /** The problem shape and window width the table's presentation page width was fitted for. */
  private tableFitKey = '';
  /** The table scroller's clientWidth in px when the fit last ran (it re-fits from the most if wider). */
  private tableFitWidthPx = 0;
  private readonly lessonPanel: LazyView<LessonPanel>;
  private readonly notice: HTMLElement;
  private lastConvergenceDraw = -Infinity;
  /** When the panels around the chart were last drawn while a target is dragged (PANEL_DRAG_INTERVAL_MS). */
  private lastPanelDraw = -Infinity;
  /** Under the step-size field: where a proposed step size came from (optimizer switch). */
  private readonly stepNote: HTMLElement;
  private readonly scopeButton: HTMLButtonElement;
  private readonly workerStatus: WorkerStatusLine;
  private readonly subtitle: Subtitle;

  constructor() {
    const store = this.store;
    this.notice = byId('notice');
    this.clock = new RenderClock((now) => this.render(now));
    const request = (): void => this.clock.request();
    const openScenario = (scenario: Scenario, presetId: string): void =>
      this.editor.useScenario(scenario, presetId);
    this.runs = new RunController(store, this.metrics, {
      request,
      lessonRequest: () => this.lessonPanel.now?.request() ?? lessonRequestOf(store, null),
      runRequested: () => this.files.markUrlDirty(),
      openScenario,
      progressArrived: () => {
        this.handles.flushDrag();
        this.runs.flushRun();
      },
    });
    this.editor = new ScenarioEditor(
      store,
      this.runs,
      this.metrics,
      {
        request,
        notice: (text) => this.showNotice(text),
        scenarioChanged: () => this.files.markUrlDirty(),
        refitChart: () => this.mainChart.refit(),
        positionHandles: () => this.handles.position(),
      },
      { undo: byId<HTMLButtonElement>('undo'), redo: byId<HTMLButtonElement>('redo') },
    );
    this.files = new FileActions(
      store,
      {
        request,
        notice: (text) => this.showNotice(text),
        openScenario,
        undoable: (action) => this.editor.edits.edit('', action),
      },
      {
        exportCsv: byId('export-csv'),
        copyMarkdown: byId('copy-markdown'),
        copyLatex: byId('copy-latex'),
        exportScenario: byId('export-scenario'),
        importScenario: byId('import-scenario'),
        importFile: byId<HTMLInputElement>('import-file'),
        copyLink: byId('copy-link'),
      },
    );
    const runs = this.runs;
    const editor = this.editor;
    const edits = editor.edits;
    this.workerStatus = new WorkerStatusLine(byId('worker-status'), store, () => runs.openGoodScenario());
    this.subtitle = new Subtitle(byId('subtitle'), store);

    const gd = byId('main-chart');
    this.mainChart = new MainChart(gd, store);
    this.handles = new TargetHandles(byId('handles'), gd, store, {
      dragStart: (k) => editor.dragStart(k),
      dragMove: (k, x, y, t) => editor.moveTarget(k, x, y, t),
      dragPending: request,
      dragEnd: () => editor.dragEnd(),
      nudge: (k, x, y) => edits.edit(`nudge-${k}`, () => editor.moveTarget(k, x, y, performance.now())),
      select: (k) => editor.selectKeyframe(k),
      // A press on the arc adds a keyframe and drags it: one undo step with the drag.
      arcPress: (step, x, y, body) => {
        edits.beginGesture();
        const k = editor.arcPress(step, x, y, body);
        if (k === null) edits.cancelGesture();
        return k;
      },
      remove: (k) => edits.edit('', () => editor.removeKeyframe(k)),
      togglePin: (k) => edits.edit('', () => editor.togglePin(k)),
    });
    this.compromise = new CompromiseNotice(byId('compromise'), store);
    const keyframeRoot = byId('keyframe-panel');
    this.keyframePanel = new LazyView({
      slot: keyframeRoot,
      what: 'the keyframe panel',
      statusAtStart: true,
      create: () =>
        import('./views/keyframePanel.ts').then(
          (m) =>
            new m.KeyframePanel(keyframeRoot, store, {
              controls: (mode) => edits.edit('', () => editor.setControls(mode)),
              effortInput: (text) => edits.edit('effort', () => editor.effortInput(text)),
              keyframeInput: (i, key, text) =>
                edits.edit(`keyframe-${i}-${key}`, () => editor.keyframeInput(i, key, text)),
              velocityToggle: (i, on) => edits.edit('', () => editor.velocityToggle(i, on)),
              togglePin: (i) => edits.edit('', () => editor.togglePin(i)),
              remove: (i) => edits.edit('', () => editor.removeKeyframe(i)),
              add: () => edits.edit('', () => editor.addKeyframe()),
            }),
        ),
      ready: () => {
        store.dirty.keyframes = true;
        this.clock.request();
      },
    });
    // The convergence chart's code comes when its card is on screen or after the first chart; its
    // area says "Loading charts…" (below) until it has drawn.
    const convergenceEl = byId('convergence-chart');
    this.convergence = new LazyView({
      slot: convergenceEl,
      what: 'the convergence chart',
      statusClass: 'view-status',
      whenVisible: true,
      create: () => import('./views/convergenceChart.ts').then((m) => new m.ConvergenceChart(convergenceEl)),
      ready: () => {
        store.dirty.convergence = true;
        this.clock.request();
      },
    });
    // Plotly arrives in its own chunk (src/ui/plotly.ts): the page and the solver start without it.
    this.chartLoading = new ChartLoading([gd, convergenceEl], () => this.loadCharts());
    this.loadCharts();
    // The table is built when its card comes on screen (at once in presentation mode) or after the
    // first chart; until then its box says "Loading the sensitivity table…".
    const tableEl = byId<HTMLTableElement>('sensitivity-table');
    this.table = new LazyView({
      slot: tableEl.parentElement ?? tableEl,
      what: 'the sensitivity table',
      statusAtStart: true,
      statusClass: 'view-status',
      create: () =>
        import('./views/sensitivityTable.ts').then(
          (m) =>
            new m.SensitivityTable(
              tableEl,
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
                  runs.sendSensitivityWindow();
                  this.clock.request();
                },
              },
              store.tableStepColumns,
              TABLE_CONTROL_COLUMNS,
            ),
        ),
      ready: () => {
        store.dirty.table = true;
        this.tableFitKey = ''; // presenting: fit its page width afresh (fitTableToScreen)
        this.clock.request();
      },
    });
    this.readout = new Readout(
      {
        iteration: byId('readout-iteration'),
        objective: byId('readout-objective'),
        controls: byId('readout-controls'),
        controlsLabel: byId('readout-controls-label'),
        gradient: byId('readout-gradient'),
        gradientNorm: byId('readout-gradient-norm'),
        stop: byId('readout-stop'),
        bounces: byId('readout-bounces'),
        bouncesRow: byId('readout-bounces-row'),
        solver: byId('readout-solver'),
        banner: byId('banner'),
        bannerFix: byId<HTMLButtonElement>('banner-fix'),
      },
      store,
    );
    // The banner's remedy: after a divergence the suggested step, as if typed into the step-size
    // field; after a stall Gauss-Newton as if chosen in the optimizer menu, or a nudge of the controls.
    byId<HTMLButtonElement>('banner-fix').addEventListener('click', (e) => {
      const { action, step } = (e.currentTarget as HTMLButtonElement).dataset;
      if (action === 'gauss-newton') edits.edit('', () => editor.fieldInput('optimizer', 'gauss-newton'));
      else if (action === 'nudge') this.runs.nudge();
      else if (step !== undefined) edits.edit('', () => editor.fieldInput('step-size', step));
    });
    this.panel = new ParameterPanel(
      byId('fields'),
      byId<HTMLSelectElement>('system-select'),
      byId<HTMLSelectElement>('preset'),
      byId('other-errors'),
      byId('target-legend'),
      store,
      {
        fieldInput: (id, text) => edits.edit(`field-${id}`, () => editor.fieldInput(id, text)),
        preset: (id) => edits.edit('', () => editor.choosePreset(id)),
        system: (id) => edits.edit('', () => editor.chooseSystem(id)),
      },
    );
    // The gradient info and the stability gauge sit in the panel, beside the fields they explain.
    this.readout.showGradientIn(this.panel.gradientInfo, this.panel.gradientCheck);
    const gaugeSlot = this.panel.gaugeSlot;
    this.gauge = new LazyView({
      slot: gaugeSlot,
      what: 'the stability gauge',
      statusAtStart: true,
      statusClass: 'view-status',
      whenVisible: true,
      create: () => import('./views/stabilityGauge.ts').then((m) => new m.StabilityGauge(gaugeSlot, store)),
      ready: () => {
        store.dirty.fields = true;
        this.clock.request();
      },
    });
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
        togglePlay: () => runs.togglePlay(),
        step: () => runs.step(),
        reset: () => this.reset(),
        speed: (i) => runs.setSpeed(i),
      },
    );

    const landscapeSlot = byId('landscape-slot');
    this.landscape = new LazyView({
      slot: landscapeSlot,
      what: 'the loss landscape',
      statusAtStart: true,
      create: () =>
        import('./views/landscapeChart.ts').then((m) => new m.LandscapeChart(landscapeSlot, store)),
      ready: () => {
        store.dirty.landscape = true;
        this.clock.request();
      },
    });
    const historySlot = byId('history-slot');
    // Only a rope (a chain of bodies) has a time slider: its chunk comes with the first rope frame.
    this.timeSlider = new LazyView({
      slot: historySlot,
      statusClass: 'view-status',
      what: 'the time slider',
      create: () =>
        import('./views/timeSlider.ts').then(
          (m) => new m.TimeSlider(historySlot.parentElement!, historySlot, store, () => this.clock.request()),
        ),
      ready: () => this.clock.request(),
    });
    this.scrubber = new HistoryScrubber(historySlot, store, {
      scrub: (n) => runs.scrubTo(n),
      live: () => runs.leaveHistory(true),
    });
    // The landscape costs the worker grid simulations: ask for it only while it is on screen (its
    // slot: the card, or the loading state before it; on screen, its chunk is wanted now).
    new IntersectionObserver((entries) => {
      const visible = entries.some((e) => e.isIntersecting);
      if (visible) void this.landscape.load();
      if (visible === store.landscapeVisible) return;
      store.landscapeVisible = visible;
      runs.setLandscapeVisible(visible);
      store.dirty.landscape = true;
      this.clock.request();
    }).observe(landscapeSlot);
    const labSlot = byId('lab-slot');
    const labToggle = byId<HTMLButtonElement>('lab-toggle');
    this.lab = new LazyView({
      slot: labSlot,
      what: 'the discontinuity lab',
      create: () =>
        import('./views/discontinuityLab.ts').then(
          (m) =>
            new m.DiscontinuityLab(labSlot, labToggle, store, {
              request: (request) => {
                runs.sendSlice(request);
                this.clock.request();
              },
              // In presentation mode the lab takes the chart's place, where the landscape's tab would be.
              opened: (open) => {
                if (open) this.presentation.now?.showLandscape(false);
                this.clock.request();
              },
            }),
        ),
      ready: (lab) => {
        if (this.labWanted) lab.setOpen(true);
        this.labWanted = false;
      },
      close: () => this.toggleLab(),
    });
    labToggle.addEventListener('click', () => this.toggleLab());
    this.presentation = new LazyPresentation(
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
      (text) => this.showNotice(text),
    );
    const proportions = byId<HTMLButtonElement>('true-proportions');
    proportions.addEventListener('click', () => {
      store.trueProportions = !store.trueProportions;
      proportions.setAttribute('aria-pressed', String(store.trueProportions));
      this.mainChart.refit();
      store.dirty.chart = true;
      this.clock.request();
    });

    const lessonSlot = byId('lesson-slot');
    const redrawChart = (): void => {
      store.dirty.chart = true;
      this.clock.request();
    };
    this.lessonPanel = new LazyView({
      slot: lessonSlot,
      what: 'the lesson',
      statusAtStart: true,
      create: () =>
        import('./views/lessonPanel.ts').then(
          (m) =>
            new m.LessonPanel(
              lessonSlot,
              store,
              { requestChanged: () => runs.sendLessonRequest(), redrawChart },
              gd,
            ),
        ),
      ready: () => {
        store.dirty.lesson = true;
        // Presenting, the panel's arrival changes the layout: the table's page width is fitted afresh.
        this.tableFitKey = '';
        this.clock.request();
      },
    });
    // The lesson's keys work before its panel has loaded: the step is the store's, drawn when it comes.
    wireLessonKeys(window, store, () => {
      redrawChart();
      void this.lessonPanel.load();
    });
    byId('lesson-toggle').addEventListener('click', () => void this.lessonPanel.load());
    runs.sendLessonRequest();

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
    byId('reset-all').addEventListener('click', () => editor.resetAll());
    wireKeyboard(document, byId('shortcut-list'), store, runs, editor, {
      reset: () => this.reset(),
      focusTarget: () => this.handles.focus(),
    });
    // Watches the table's card, not the table: the table is empty (0 px high) until it is first on
    // screen, so at the page's end it could touch the viewport, fill, and push itself out of view.
    new IntersectionObserver((entries) => {
      const visible = entries.some((e) => e.isIntersecting);
      if (visible) void this.table.load();
      if (visible === store.tableVisible) return;
      store.tableVisible = visible;
      store.dirty.table = true;
      runs.sendSensitivityWindow();
      this.clock.request();
    }).observe(byId('sensitivity-table').closest('.table-card') ?? byId('sensitivity-table'));
    new ResizeObserver(() => this.handles.position()).observe(gd);
    // Presenting, the table's box can change width with no window resize (a lazy view arriving, fonts,
    // the chart sizing itself): the next draw fits the table's page width again (fitTableToScreen).
    new ResizeObserver(() => {
      if (!store.presenting) return;
      store.dirty.table = true;
      this.clock.request();
    }).observe(byId('sensitivity-table').parentElement ?? byId('sensitivity-table'));

    // The link's launch options: `play=0` opens paused at iteration 0, `present=1` in presentation mode.
    const launch = launchOptions(location.search, location.hash);
    if (launch.play === false) store.playing = false;
    if (launch.present) void this.presentation.set(true, false);
    this.files.loadHash();
    runs.restart(false);
    this.clock.request();
  }

  /**
   * Presentation mode shows the table block without scrolling: when its numbers are too wide for the
   * screen (drag's −0.06282 against the lecture's 9), one timestep column fewer per page, down to
   * PRESENT_TABLE_MIN_STEP_COLUMNS. It only shrinks while the problem's shape and the window stay the
   * same (no back and forth as numbers change width); a new shape or size starts again from the most,
   * and so does a scroller grown wider than at the last fit (a transient layout narrowed it: a lazy
   * view arriving, fonts, the chart not yet sized). The width is read after the fit, so a fit that
   * changes the scroller's own width does not trigger another one.
   */
  private fitTableToScreen(): void {
    const s = this.store;
    const key = `${s.scenario.system}|${s.scenario.steps}|${s.scenario.controls}|${window.innerWidth}`;
    if (key !== this.tableFitKey) {
      this.tableFitKey = key;
      if (s.tableStepColumns !== PRESENT_TABLE_STEP_COLUMNS)
        this.setTableStepColumns(PRESENT_TABLE_STEP_COLUMNS);
      return;
    }
    // Narrowed and redrawn at once (a few synchronous layouts), not one column per worker frame.
    const table = this.table.now;
    if (!table) return;
    const scroller = table.scroller;
    if (scroller.clientWidth > this.tableFitWidthPx + 1 && s.tableStepColumns < PRESENT_TABLE_STEP_COLUMNS) {
      this.setTableStepColumns(PRESENT_TABLE_STEP_COLUMNS);
      table.draw();
    }
    while (
      scroller.scrollWidth > scroller.clientWidth + 1 &&
      s.tableStepColumns > PRESENT_TABLE_MIN_STEP_COLUMNS
    ) {
      this.setTableStepColumns(s.tableStepColumns - 1);
      table.draw();
    }
    this.tableFitWidthPx = scroller.clientWidth;
  }

  private setTableStepColumns(n: number): void {
    const s = this.store;
    s.tableStepColumns = n;
    this.table.now?.setStepColumns(n);
    s.dirty.table = true;
    this.runs.sendSensitivityWindow();
    this.clock.request();
  }

  /** Presentation mode came or went: the table's page width, the chart's sizes and view change. */
  private presentationChanged(on: boolean): void {
    const s = this.store;
    s.tableStepColumns = on ? PRESENT_TABLE_STEP_COLUMNS : TABLE_STEP_COLUMNS;
    this.table.now?.setStepColumns(s.tableStepColumns);
    this.tableFitKey = '';
    this.mainChart.refit();
    this.lab.now?.place(); // an open lab takes the chart's place while presenting
    s.touchAll();
    this.runs.sendSensitivityWindow();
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
        this.prefetchViews(); // the views do not need Plotly to load (their charts wait for it)
      },
    );
  }

  /**
   * Loads the lazily loaded views' chunks once the first chart is on screen (or the charts failed):
   * after the first paint, so they never delay it, and before most people scroll or press a button.
   */
  private prefetchViews(): void {
    if (this.prefetched) return;
    this.prefetched = true;
    void this.table.load();
    void this.gauge.load();
    void this.convergence.load(false);
    void this.keyframePanel.load();
    void this.lessonPanel.load();
    void this.landscape.load();
    void this.lab.load(false);
    this.presentation.prefetch();
  }

  /**
   * The lab's button: opens or closes the lab; before its chunk has arrived, says "Loading the
   * discontinuity lab…" where the lab goes (in presentation mode in the chart's place) and opens it
   * once loaded; a second press (or Close after a failure) takes that back.
   */
  private toggleLab(): void {
    const lab = this.lab.now;
    if (lab) {
      lab.setOpen(!this.store.labOpen);
      return;
    }
    const root = document.documentElement;
    if (this.labWanted || this.lab.statusShown) {
      this.labWanted = false;
      this.lab.hideStatus();
      if (root.dataset.presentView === 'lab') delete root.dataset.presentView;
      return;
    }
    this.labWanted = true;
    if (this.store.presenting) {
      this.presentation.now?.showLandscape(false);
      root.dataset.presentView = 'lab';
    }
    void this.lab.load(true);
    if (!this.store.presenting) byId('lab-slot').scrollIntoView({ block: 'nearest' });
  }

  /** The hook for tests and the benchmark. */
  debugHook(): DebugHook {
    const store = this.store;
    return {
      state: () => {
        const f = store.frame;
        const arc: number[][] = [];
        // Body 0's positions (the ball), read through the frame's layout.
        if (f)
          for (let i = 0, n1 = stateCount(f.trajectory, f.layout); i < n1; i++)
            arc.push([bodyX(f.trajectory, f.layout, 0, i), bodyY(f.trajectory, f.layout, 0, i)]);
        const current = f !== null && !store.frameSuperseded;
        return {
          runId: store.runId,
          frameRunId: f ? f.runId : null,
          current,
          iteration: f ? f.iteration : null,
          objective: f ? f.objective : null,
          controls: f ? Array.from(f.controls) : [],
          gradient: f ? Array.from(f.gradient) : [],
          arcSteps: f?.trajectorySteps ? Array.from(f.trajectorySteps) : null,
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
          stop: f && current ? f.stop : null,
          stopDetail: f ? f.stopDetail : '',
          compromise: f && current ? f.compromise : null,
          scenario: cloneScenario(store.scenario),
          workersStarted: this.runs.solver.started,
          workerStatus: store.workerStatus?.text ?? '',
          workerProblem: store.workerProblem,
        };
      },
      metrics: this.metrics,
      faults: {
        terminateWorker: () => this.runs.solver.terminate(),
        sendRaw: (message) => this.runs.solver.send(message as ToWorker),
      },
    };
  }

  /** The solver worker's client (runController.ts); the browser tests kill its worker through it. */
  get solver(): SolverClient {
    return this.runs.solver;
  }

  /** The table of the current iterate as CSV (fileActions.ts), for the browser tests. */
  csvOfCurrentIterate(): Promise<string | null> {
    return this.files.csvOfCurrentIterate();
  }

  // ----- Render -----------------------------------------------------------------------------------

  private render(now: number): void {
    const t0 = performance.now();
    const s = this.store;
    this.runs.beginDisplayFrame();
    this.handles.flushDrag();
    this.runs.flushRun(now);
    if (this.mainChart.busy) {
      // Plotly is still drawing the previous frame: keep what arrived for the next animation frame.
      this.clock.request();
      return;
    }
    // Taken into the store and acknowledged now, though drawn below (runController.ts says why).
    const frames = this.runs.takeFrames(now);

    const d = s.dirty;
    // Null while the chart library loads: the chart stays marked dirty and draws once it is there.
    const plotlyCallsBefore = this.mainChart.plotlyCalls;
    const chartDraw = d.chart || this.mainChart.owesDraw ? this.mainChart.draw(now) : undefined;
    // At most one Plotly call per animation frame: two in one (the main chart's sync and the
    // convergence chart's, 25-40 ms and 10-20 ms at N = 100,000) made one task over 50 ms.
    let plotlyBusy = this.mainChart.plotlyCalls !== plotlyCallsBefore;
    if (chartDraw)
      chartDraw
        .then(() => {
          this.metrics.firstChartDrawn ??= performance.now();
          this.handles.position();
          this.prefetchViews();
        })
        // A failed draw is a bug: say so on the page (and in the console) instead of failing silently.
        .catch((e: unknown) => {
          console.error(e);
          this.showNotice(`The chart could not be drawn: ${e instanceof Error ? e.message : String(e)}`);
        });
    if (this.mainChart.owesDraw) this.clock.request();
    // The convergence chart is secondary and a Plotly call costs ~7 ms: a few times a second is enough,
    // less during a drag, and never in the same frame as a real Plotly call of the main chart (a view
    // change, the sync after a drag): its full redraw was the largest part of the drag's heaviest
    // frames (bench/ui-profile.bench.ts; settings.ts CONVERGENCE_DRAG_INTERVAL_MS).
    const convergenceInterval =
      s.draggingKeyframe !== null ? CONVERGENCE_DRAG_INTERVAL_MS : CONVERGENCE_INTERVAL_MS;
    const convergenceDue = now - this.lastConvergenceDraw >= convergenceInterval;
    const convergence = this.convergence.now;
    if (!convergence) {
      // drawn once its chunk is there (ready marks it dirty)
    } else if (d.convergence && convergenceDue && !convergence.busy && !plotlyBusy) {
      if (convergence.draw(s.history, s.convergenceScope)) {
        this.lastConvergenceDraw = now;
        d.convergence = false;
        plotlyBusy = true;
      }
    } else if (d.convergence) this.clock.request();
    // The panels around the chart: every frame, but while a target is dragged at most every
    // PANEL_DRAG_INTERVAL_MS (settings.ts says why); what they skip stays dirty for the next time.
    const panelsDue = s.draggingKeyframe === null || now - this.lastPanelDraw >= PANEL_DRAG_INTERVAL_MS;
    const panelsDirty = d.table || d.readout || d.fields || d.keyframes || d.history || frames.length > 0;
    if (panelsDue && s.draggingKeyframe !== null && panelsDirty) this.lastPanelDraw = now;
    if (!panelsDue) {
      if (frames.length > 0) d.keyframes = true;
      if (panelsDirty) this.clock.request();
    }
    const table = this.table.now;
    if (panelsDue && d.table && s.tableVisible && table) {
      table.draw();
      if (s.presenting) this.fitTableToScreen();
    }
    if (panelsDue && (d.readout || d.transport)) this.readout.draw();
    else if (d.readout || d.transport) this.readout.drawStatus(); // never a superseded run's stop
    if (panelsDue && d.fields) {
      this.panel.draw();
      if (this.stepNote.textContent !== s.stepNote) this.stepNote.textContent = s.stepNote;
      this.stepNote.hidden = s.stepNote === '';
    }
    this.editor.syncObjectiveTexts();
    if (panelsDue && (d.keyframes || frames.length > 0)) {
      this.keyframePanel.now?.draw();
      this.compromise.draw();
    }
    if (panelsDue && this.keyframePanel.now) d.keyframes = false; // else drawn once it is there (ready)
    if (panelsDue && (d.readout || d.fields)) this.gauge.now?.draw();
    if (d.transport) this.transport.draw();
    if (panelsDue && (d.history || d.readout)) this.scrubber.draw();
    const timeSlider = this.timeSlider.now;
    if (timeSlider) timeSlider.draw(now);
    else if (isChain(s.shownFrame?.layout)) void this.timeSlider.load();
    if (panelsDue) d.history = false;
    // The landscape: a few times a second at most (its Plotly call redraws ~15 traces).
    if (d.landscape || d.fields) {
      // While a target is dragged the main chart comes first: the landscape redraws less often then.
      const interval = LANDSCAPE_DRAW_INTERVAL_MS * (s.draggingKeyframe !== null ? 2.5 : 1);
      const landscape = this.landscape.now;
      if (!landscape)
        d.landscape = true; // drawn once its chunk is there (ready marks it dirty)
      else if (now - this.lastLandscapeDraw >= interval && !landscape.busy && !plotlyBusy) {
        landscape.draw()?.catch((e: unknown) => {
          console.error(e);
          this.showNotice(`The landscape could not be drawn: ${e instanceof Error ? e.message : String(e)}`);
        });
        this.lastLandscapeDraw = now;
        d.landscape = false;
        plotlyBusy = true;
      } else {
        d.landscape = true;
        this.clock.request();
      }
    }
    // The discontinuity lab: a few times a second at most, only while open.
    const lab = this.lab.now;
    if (d.lab && s.labOpen && lab) {
      if (now - this.lastLabDraw >= LAB_DRAW_INTERVAL_MS && !lab.busy && !plotlyBusy) {
        lab.draw()?.catch((e: unknown) => {
          console.error(e);
          this.showNotice(
            `The discontinuity lab could not be drawn: ${e instanceof Error ? e.message : String(e)}`,
          );
        });
        this.lastLabDraw = now;
        d.lab = false;
      } else this.clock.request();
    }
    this.runs.sendLessonRequest(); // the table highlight or the selected keyframe may have moved the focus step
    const lesson = this.lessonPanel.now;
    if (d.lesson && lesson) {
      lesson.draw();
      d.lesson = false;
    }
    this.workerStatus.draw();
    this.subtitle.draw();
    if (chartDraw !== null) d.chart = false;
    d.transport = false;
    if (panelsDue) {
      d.readout = d.fields = false;
      if (s.tableVisible && table) d.table = false;
    }

    if (frames.length > 0) {
      const f = s.frame;
      this.metrics.drawn(
        now,
        performance.now() - t0,
        performance.now(),
        f?.runId ?? -1,
        f?.trajectory ?? null,
        f?.layout ?? null,
        f?.iterationsPerSecond ?? 0,
        f?.trajectorySteps,
      );
    }
    this.files.writeUrl(now);
  }

  private reset(): void {
    this.mainChart.refit();
    this.runs.restart(false);
  }

  private showNotice(text: string): void {
    this.notice.textContent = text;
    this.notice.hidden = text === '';
  }

  private toggleConvergenceScope(): void {
    const s = this.store;
    s.convergenceScope = s.convergenceScope === 'run' ? 'all' : 'run';
    const all = s.convergenceScope === 'all';
    this.scopeButton.setAttribute('aria-pressed', String(all));
    // The subtitles are the chart's (its module is loaded by the time its button can be pressed).
    void import('./views/convergenceChart.ts').then(
      (m) => (byId('convergence-subtitle').textContent = m.CONVERGENCE_SUBTITLE[s.convergenceScope]),
    );
    s.dirty.convergence = true;
    this.lastConvergenceDraw = -Infinity;
    this.clock.request();
  }
}
