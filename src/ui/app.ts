/**
 * The composition of the app: builds the store, the run controller, the scenario editor, the file
 * actions and the views (viewTable.ts), wires their events, and starts the render scheduler.
 * Each part's purpose is in its own file:
 *  - runController.ts: the run lifecycle (configure, run ids, frames and acks, play / pause / step,
 *    the history scrubber's recalls, the worker's health and restarts);
 *  - scenarioEditor.ts: every edit of the scenario (drags, keyframes, fields, presets, undo);
 *  - fileActions.ts: the URL, Copy link, scenario files, the table's exports;
 *  - keyboardActions.ts: the keyboard map's handlers;
 *  - viewTable.ts: every view and its row (what it reads, what it costs, how often it draws);
 *  - renderScheduler.ts: once per animation frame, draws the views whose topics changed;
 *  - onScreen.ts: which views are on screen (the worker's landscape and table work), resized charts.
 * The main thread runs no optimization: the worker owns the loop.
 *
 * Timing, in one place:
 *  - Input changes the store at once, which bumps the topics it changed and asks for a frame; a new
 *    run (`configure`) is sent at the start of the next animation frame, so a burst of pointer moves
 *    costs one configure per frame.
 *  - Worker frames are kept (latest wins) and drawn in requestAnimationFrame; each is acknowledged
 *    when the scheduler takes it, which is the worker's credit to send the next. The UI never waits on it.
 */
import type { Scenario } from '../core/index.ts';
import { RenderClock } from './clock.ts';
import type { DebugHook } from './debugHook.ts';
import { FileActions } from './fileActions.ts';
import { wireKeyboard } from './keyboardActions.ts';
import { Metrics } from './metrics.ts';
import { loadPlotly } from './plotly.ts';
import { watchOnScreen } from './onScreen.ts';
import { LazyPresentation } from './presentationLoader.ts';
import { RenderScheduler } from './renderScheduler.ts';
import { RunController } from './runController.ts';
import { ScenarioEditor } from './scenarioEditor.ts';
import type { SolverClient } from './solverClient.ts';
import { AppStore } from './store.ts';
import { launchOptions } from './urlState.ts';
import { byId, Views } from './viewTable.ts';
import { addFigureButtons, figureName } from './views/figureButtons.ts';
import { applyPalette, otherPalette, paletteParam } from './palette.ts';
import { setLessonStep, wireLessonKeys } from './views/lessonNav.ts';
import { TourLoader, tourLaunch } from './tour/tourLoader.ts';
import type { LazyMainChart } from './views/mainChartLoader.ts';

export type { DebugHook } from './debugHook.ts';

export class App {
  readonly store = new AppStore();
  readonly metrics = new Metrics();
  private readonly runs: RunController;
  private readonly editor: ScenarioEditor;
  private readonly files: FileActions;
  private readonly clock: RenderClock;
  private readonly scheduler: RenderScheduler;
  private readonly views: Views;
  private readonly presentation: LazyPresentation;
  private readonly tour: TourLoader;
  /** The lab's button was pressed while its chunk loads: open it when it arrives. */
  private labWanted = false;
  /** Whether the lazily loaded views' chunks were asked for after the first chart (prefetchViews). */
  private prefetched = false;
  private readonly notice: HTMLElement;
  private readonly scopeButton: HTMLButtonElement;
  /** When the current animation frame's work began (performance.now), for the metrics. */
  private frameStart = 0;

  constructor() {
    const store = this.store;
    this.notice = byId('notice');
    this.clock = new RenderClock((now) => this.scheduler.frame(now));
    const request = (): void => this.clock.request();
    // Every change of the store asks for a frame; the scheduler draws the views that read it.
    store.topics.changed = request;
    const openScenario = (scenario: Scenario, presetId: string): void =>
      this.editor.useScenario(scenario, presetId);
    this.runs = new RunController(store, this.metrics, {
      request,
      lessonRequest: () => this.views.lessonRequest(store),
      runRequested: () => this.files.markUrlDirty(),
      openScenario,
      progressArrived: () => {
        this.views.handles.flushDrag();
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
        refitChart: () => this.views.mainChart.refit(),
        positionHandles: () => this.views.handles.position(),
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
    const views = (this.views = new Views({
      store,
      runs,
      editor,
      metrics: this.metrics,
      request,
      notice: (text) => this.showNotice(text),
      loadCharts: () => this.loadCharts(),
      firstChartDrawn: () => this.prefetchViews(),
      reset: () => this.reset(),
      labArrived: (lab) => {
        if (this.labWanted) lab.setOpen(true);
        this.labWanted = false;
      },
      // In presentation mode the lab takes the chart's place, where the landscape's tab would be.
      labOpened: (open) => {
        if (open) this.presentation.now?.showLandscape(false);
      },
      labClose: () => this.toggleLab(),
    }));
    this.scheduler = new RenderScheduler(views.rows, store.topics, {
      begin: (now) => {
        this.frameStart = performance.now();
        runs.beginDisplayFrame();
        views.handles.flushDrag();
        runs.flushRun(now);
      },
      // Taken into the store and acknowledged now, though drawn after (runController.ts says why).
      takeFrames: (now) => runs.takeFrames(now).length,
      end: (now, taken) => this.frameDrawn(now, taken),
      dragging: () => store.draggingKeyframe !== null,
      request,
      // A failed draw is a bug: say so on the page (and in the console) instead of failing silently.
      failed: (row, e) => {
        console.error(e);
        this.showNotice(
          `${row.what ?? `The ${row.name}`} could not be drawn: ${e instanceof Error ? e.message : String(e)}`,
        );
      },
    });
    this.loadCharts();
    // The banner's remedy: after a divergence the suggested step, as if typed into the step-size
    // field; after a stall the method's remedy as if chosen in the optimizer menu, or a nudge of the controls.
    byId<HTMLButtonElement>('banner-fix').addEventListener('click', (e) => {
      const { action, step, method } = (e.currentTarget as HTMLButtonElement).dataset;
      if (action === 'switch' && method !== undefined)
        edits.edit('', () => editor.fieldInput('optimizer', method));
      else if (action === 'nudge') this.runs.nudge();
      else if (step !== undefined) edits.edit('', () => editor.fieldInput('step-size', step));
    });
    const landscapeSlot = byId('landscape-slot');
    const labToggle = byId<HTMLButtonElement>('lab-toggle');
    labToggle.addEventListener('click', () => this.toggleLab());
    const gd = byId('main-chart');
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
        landscapeSlot,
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
      views.mainChart.refit();
      store.touch('chartView');
    });
    // The tour's keys come first (window, capture): while touring, PageDown/PageUp walk its stops.
    this.tour = new TourLoader(
      {
        store,
        present: (fromUser) => this.presentation.set(true, fromUser),
        choosePreset: (id) => edits.edit('', () => editor.choosePreset(id)),
        reset: () => this.reset(),
        step: () => runs.step(),
        setPlaying: (on) => runs.setPlaying(on),
        setSpeedIndex: (i) => runs.setSpeed(i),
        showLesson: (on) => {
          this.presentation.now?.showLesson(on);
          if (on) void views.lessonPanel.load();
        },
        showLandscape: (on) => this.presentation.now?.showLandscape(on),
        setLab: (on) => {
          if (on !== (store.labOpen || this.labWanted)) this.toggleLab();
        },
        setTrajectories: (on) => {
          store.showTrajectories = on;
          store.touch('lesson');
        },
        setLessonStep: (k) => {
          setLessonStep(store, k);
        },
        request,
        ended: () => this.clock.request(),
      },
      byId<HTMLButtonElement>('tour-toggle'),
      byId('tour-slot'),
      (text) => this.showNotice(text),
    );
    // The lesson's keys work before its panel has loaded: the step is the store's, drawn when it comes.
    wireLessonKeys(window, store, () => {
      store.touch('lesson');
      void views.lessonPanel.load();
    });
    byId('lesson-toggle').addEventListener('click', () => void views.lessonPanel.load());
    runs.sendLessonRequest();

    const report = (message: string): void => this.showNotice(message);
    addFigureButtons(
      byId('main-chart-actions'),
      gd,
      'the trajectory chart',
      () => figureName(store, 'trajectory'),
      report,
      // With a legend for every trace it shows (MainChart.savedFigure).
      () => this.views.mainChart.now?.savedFigure() ?? null,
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
    // The palette: the link's, then the settings' checkbox and the key C (palette.ts).
    const repaint = (): void => {
      views.mainChart.refit();
      store.touchAll();
    };
    const linked = paletteParam(location.search, location.hash);
    if (linked.error) this.showNotice(linked.error);
    if (linked.palette) applyPalette(linked.palette, document.documentElement, repaint, false);
    const togglePalette = (): void => applyPalette(otherPalette(), document.documentElement, repaint);
    byId<HTMLInputElement>('palette-toggle').addEventListener('change', togglePalette);
    wireKeyboard(document, byId('shortcut-list'), store, runs, editor, {
      reset: () => this.reset(),
      focusTarget: () => views.handles.focus(),
      togglePalette,
    });
    watchOnScreen(store, runs, views, { landscapeSlot, table: byId('sensitivity-table'), chart: gd });

    // The link's launch options: `play=0` opens paused at iteration 0, `present=1` in presentation mode.
    const launch = launchOptions(location.search, location.hash);
    if (launch.play === false) store.playing = false;
    if (launch.present) void this.presentation.set(true, false);
    this.files.loadHash();
    runs.restart(false);
    // `tour=1&stop=N`: the lecture tour at stop N (it enters presentation mode and sets the run).
    const tour = tourLaunch(location.search, location.hash);
    if (tour.tour) void this.tour.start(tour.stop, false);
    this.clock.request();
  }

  /** The end of an animation frame's drawing: the metrics of a drawn worker frame, the link. */
  private frameDrawn(now: number, framesTaken: number): void {
    if (framesTaken > 0) {
      const f = this.store.frame;
      this.metrics.drawn(
        now,
        performance.now() - this.frameStart,
        performance.now(),
        f?.runId ?? -1,
        f?.trajectory ?? null,
        f?.layout ?? null,
        f?.iterationsPerSecond ?? 0,
        f?.trajectorySteps,
        f?.iteration ?? -1,
      );
    }
    this.files.writeUrl(now);
  }

  /** Presentation mode came or went: the table's page width, the chart's sizes and view change. */
  private presentationChanged(on: boolean): void {
    this.views.tableFit.presenting(on);
    this.views.mainChart.refit();
    this.views.lab.now?.place(); // an open lab takes the chart's place while presenting
    this.store.touchAll();
    this.runs.sendSensitivityWindow();
    // Plotly resizes its charts on window resize (responsive: true); the layout changed without one.
    requestAnimationFrame(() => window.dispatchEvent(new Event('resize')));
  }

  /**
   * Loads the chart library and the main chart's code beside it; once both are there every chart
   * draws (a failure of either is said in the chart areas, whose Retry calls this again).
   */
  private loadCharts(): void {
    Promise.all([loadPlotly(), this.views.mainChart.load()]).then(
      () => {
        this.views.chartLoading.done();
        this.metrics.chartsLoaded = performance.now();
        this.store.touch('charts');
      },
      (e: unknown) => {
        console.error(e);
        this.views.chartLoading.failed(e instanceof Error ? e.message : String(e));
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
    const v = this.views;
    // The targets say nothing while they come; a failure says so in one line with Retry.
    void v.lazyHandles.load(false).then((h) => h ?? v.lazyHandles.load(true));
    void v.compromise.load(false).then((c) => c ?? v.compromise.load(true));
    void v.table.load();
    void v.gauge.load();
    void v.convergence.load(false);
    void v.keyframePanel.load();
    void v.lessonPanel.load();
    void v.landscape.load();
    void v.lab.load(false);
    this.presentation.prefetch();
  }

  /**
   * The lab's button: opens or closes the lab; before its chunk has arrived, says "Loading the
   * discontinuity lab…" where the lab goes (in presentation mode in the chart's place) and opens it
   * once loaded; a second press (or Close after a failure) takes that back.
   */
  private toggleLab(): void {
    const lazyLab = this.views.lab;
    const lab = lazyLab.now;
    if (lab) {
      lab.setOpen(!this.store.labOpen);
      return;
    }
    const root = document.documentElement;
    if (this.labWanted || lazyLab.statusShown) {
      this.labWanted = false;
      lazyLab.hideStatus();
      if (root.dataset.presentView === 'lab') delete root.dataset.presentView;
      return;
    }
    this.labWanted = true;
    if (this.store.presenting) {
      this.presentation.now?.showLandscape(false);
      root.dataset.presentView = 'lab';
    }
    void lazyLab.load(true);
    if (!this.store.presenting) byId('lab-slot').scrollIntoView({ block: 'nearest' });
  }

  /** The hook for tests and the benchmark (debugHook.ts, in a chunk of its own: users never need it). */
  async debugHook(): Promise<DebugHook> {
    const { debugHook } = await import('./debugHook.ts');
    return debugHook(this.store, this.metrics, this.runs.solver, () => this.runs.checkpoint);
  }

  /** The solver worker's client (runController.ts); the browser tests kill its worker through it. */
  get solver(): SolverClient {
    return this.runs.solver;
  }

  /** The main chart (viewTable.ts): the browser tests count its Plotly calls. */
  get mainChart(): LazyMainChart {
    return this.views.mainChart;
  }

  /** The table of the current iterate as CSV (fileActions.ts), for the browser tests. */
  csvOfCurrentIterate(): Promise<string | null> {
    return this.files.csvOfCurrentIterate();
  }

  private reset(): void {
    this.views.mainChart.refit();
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
    this.scheduler.expedite('convergence');
    s.touch('convergenceScope');
  }
}
