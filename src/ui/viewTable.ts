/**
 * The views, and the one table the render scheduler draws them from (renderScheduler.ts). Each view
 * is built here from its element in index.html, with its chunk of its own where it is lazy
 * (lazyView.ts), and registered once as a row: what it reads (store topics, topics.ts), what a draw
 * costs (a Plotly call or DOM writes) and how often it may draw when idle and while a target is
 * dragged. The rows' order is the drawing order: the main chart first (it has the frame's Plotly call),
 * the panels, the secondary charts. A new view is one file plus one row (docs/architecture.md).
 */
import type { Metrics } from './metrics.ts';
import type { Drawable, Pace, ViewRow } from './renderScheduler.ts';
import { EVERY_FRAME } from './renderScheduler.ts';
import type { RunController } from './runController.ts';
import type { ScenarioEditor } from './scenarioEditor.ts';
import {
  CONVERGENCE_DRAG_INTERVAL_MS,
  CONVERGENCE_INTERVAL_MS,
  LAB_DRAW_INTERVAL_MS,
  LANDSCAPE_DRAW_INTERVAL_MS,
  PANEL_DRAG_INTERVAL_MS,
  TABLE_CONTROL_COLUMNS,
} from './settings.ts';
import type { AppStore } from './store.ts';
import type { TableFit } from './tableFit.ts';
import { PRESENT_TABLE_STEP_COLUMNS, TABLE_STEP_COLUMNS } from './settings.ts';
import type { Topic } from './topics.ts';
import { isChain } from './bodyChain.ts';
import { loadSystem } from '../core/systems/index.ts';
import { ChartLoading } from './views/chartLoading.ts';
import type { CompromiseNotice } from './views/compromiseNotice.ts';
import type { ConvergenceChart } from './views/convergenceChart.ts';
import type { DiscontinuityLab } from './views/discontinuityLab.ts';
import type { FieldView } from './views/fieldView.ts';
import { HistoryScrubber } from './views/historyScrubber.ts';
import type { KeyframePanel } from './views/keyframePanel.ts';
import type { LandscapeChart } from './views/landscapeChart.ts';
import { LazyView } from './views/lazyView.ts';
import type { LazyViewOptions } from './views/lazyView.ts';
import { lessonRequestOf } from './views/lessonNav.ts';
import type { LessonPanel } from './views/lessonPanel.ts';
import { LazyMainChart } from './views/mainChartLoader.ts';
import { ParameterPanel } from './views/parameterPanel.ts';
import { Readout } from './views/readout.ts';
import type { SensitivityTable } from './views/sensitivityTable.ts';
import type { StabilityGauge } from './views/stabilityGauge.ts';
import { Subtitle } from './views/subtitle.ts';
import type { TargetHandles } from './views/targetHandles.ts';
import type { TimeSlider } from './views/timeSlider.ts';
import { Transport } from './views/transport.ts';
import { WorkerStatusLine } from './views/workerStatus.ts';

/** The elements the app needs from index.html. */
export function byId<T extends HTMLElement = HTMLElement>(id: string): T {
  const el = document.getElementById(id);
  if (!el) throw new Error(`index.html has no element #${id}`);
  return el as T;
}

// What each kind of view reads. A topic names what changed (topics.ts); these lists say who shows it.
const SHOWN: Topic[] = ['scenario', 'frame', 'recall'];
const CHART: Topic[] = [
  ...SHOWN,
  'selection',
  'drag',
  'edit',
  'highlight',
  'timeStep',
  'lesson',
  'charts',
  'chartView',
  'plotlySync',
];
const READOUT: Topic[] = [...SHOWN, 'status', 'transport', 'drag', 'edit'];
const FIELDS: Topic[] = ['scenario', 'selection', 'edit', 'fieldTexts'];
const TABLE: Topic[] = [...SHOWN, 'edit', 'highlight', 'tableWindow'];
const KEYFRAMES: Topic[] = [...SHOWN, 'objectiveTexts', 'edit'];
const LANDSCAPE: Topic[] = ['recall', 'landscape', 'charts', ...FIELDS];

/**
 * The panels around the chart share one pace: every frame, but while a target is dragged ten times a
 * second (settings.ts PANEL_DRAG_INTERVAL_MS says why); what they skip is drawn at the frame after.
 */
const PANELS: Pace = { idleMs: 0, draggingMs: PANEL_DRAG_INTERVAL_MS };

/** What the rest of the app asks of the targets; nothing until their chunk has arrived. */
export interface Handles {
  position(): void;
  flushDrag(): void;
  focus(): void;
}

/** What the views need from the rest of the app. */
export interface ViewHost {
  store: AppStore;
  runs: RunController;
  editor: ScenarioEditor;
  metrics: Metrics;
  request(): void;
  notice(text: string): void;
  /** The chart library is wanted again (its Retry button). */
  loadCharts(): void;
  /** The first chart was drawn: the lazy views' chunks may come now. */
  firstChartDrawn(): void;
  reset(): void;
  /** The lab's chunk arrived; `opened`: it was opened or closed. */
  labArrived(lab: DiscontinuityLab): void;
  labOpened(open: boolean): void;
  /** The lab's Close after a failure to load it. */
  labClose(): void;
}

export class Views {
  /** The main chart (its code comes beside the chart library: mainChartLoader.ts). */
  readonly mainChart: LazyMainChart;
  /** The draggable targets (their chunk comes right after the first chart, see `Handles`). */
  readonly handles: Handles;
  readonly lazyHandles: LazyView<TargetHandles>;
  readonly compromise: LazyView<CompromiseNotice>;
  readonly readout: Readout;
  readonly panel: ParameterPanel;
  readonly chartLoading: ChartLoading;
  readonly convergence: LazyView<ConvergenceChart>;
  readonly table: LazyView<SensitivityTable>;
  /** The table's fit to a projector's width (TableFit, once its chunk has come). */
  readonly tableFit: Pick<TableFit, 'reset' | 'fit' | 'presenting'>;
  readonly gauge: LazyView<StabilityGauge>;
  readonly keyframePanel: LazyView<KeyframePanel>;
  readonly landscape: LazyView<LandscapeChart>;
  readonly lab: LazyView<DiscontinuityLab>;
  readonly timeSlider: LazyView<TimeSlider>;
  readonly lessonPanel: LazyView<LessonPanel>;
  /** A field system's image in the chart's place (the smoke); its chunk comes with its first frame. */
  readonly field: LazyView<FieldView>;
  /** The one table (renderScheduler.ts): drawn in this order. */
  readonly rows: ViewRow[];

  constructor(host: ViewHost) {
    const { store, runs, editor } = host;
    const edits = editor.edits;
    const request = (): void => host.request();
    /** A lazy view: a row that is empty until its chunk arrives, which asks for a frame to draw it. */
    const lazy = <T>(o: LazyViewOptions<T>): LazyView<T> =>
      new LazyView({
        ...o,
        ready: (v) => {
          o.ready?.(v);
          request();
        },
      });

    const gd = byId('main-chart');
    const mainChart = (this.mainChart = new LazyMainChart(gd, store, byId('chart-legend')));
    // The targets come in a chunk of their own: nothing can be dragged before the first chart is
    // drawn, so their code need not be in the page's first script. They are asked for after it
    // (App.prefetchViews) and placed over the chart when they arrive.
    const handlesRoot = byId('handles');
    const lazyHandles = (this.lazyHandles = lazy({
      slot: handlesRoot,
      what: 'the targets',
      statusClass: 'view-status',
      ready: (h) => {
        handlesRoot.dataset.ready = 'true'; // the browser tests' sign that the targets can be dragged
        h.position();
      },
      create: () =>
        import('./views/targetHandles.ts').then(
          (m) =>
            new m.TargetHandles(handlesRoot, gd, store, {
              dragStart: (k) => editor.dragStart(k),
              dragMove: (k, x, y, t) => editor.moveTarget(k, x, y, t),
              dragPending: request,
              dragEnd: () => editor.dragEnd(),
              nudge: (k, x, y) =>
                edits.edit(`nudge-${k}`, () => editor.moveTarget(k, x, y, performance.now())),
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
            }),
        ),
    }));
    this.handles = {
      position: () => lazyHandles.now?.position(),
      flushDrag: () => lazyHandles.now?.flushDrag(),
      focus: () => lazyHandles.now?.focus(),
    };
    // The compromise notice is only ever shown at a stop: its chunk comes after the first chart.
    const compromiseEl = byId('compromise');
    this.compromise = lazy({
      slot: compromiseEl,
      what: 'the compromise notice',
      statusClass: 'view-status',
      create: () =>
        import('./views/compromiseNotice.ts').then((m) => new m.CompromiseNotice(compromiseEl, store)),
    });
    const keyframeRoot = byId('keyframe-panel');
    this.keyframePanel = lazy({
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
    });
    // The convergence chart's code comes when its card is on screen or after the first chart; its
    // area says "Loading charts…" (below) until it has drawn.
    const convergenceEl = byId('convergence-chart');
    this.convergence = lazy({
      slot: convergenceEl,
      what: 'the convergence chart',
      statusClass: 'view-status',
      whenVisible: true,
      create: () =>
        import('./views/convergenceChart.ts').then((m) => new m.ConvergenceChart(convergenceEl, store)),
    });
    // Plotly arrives in its own chunk (src/ui/plotly.ts): the page and the solver start without it.
    this.chartLoading = new ChartLoading([gd, convergenceEl], () => host.loadCharts());
    // The table is built when its card comes on screen (at once in presentation mode) or after the
    // first chart; until then its box says "Loading the sensitivity table…". Its fit to a projector's
    // width (tableFit.ts) comes with it: until then presentation mode's page width is all there is.
    const tableEl = byId<HTMLTableElement>('sensitivity-table');
    let fitter: TableFit | null = null;
    const fitterCode = (): Promise<void> =>
      import('./tableFit.ts').then((m) => {
        fitter = new m.TableFit(store, this.table, runs);
        fitter.presenting(store.presenting);
      });
    this.table = lazy({
      slot: tableEl.parentElement ?? tableEl,
      what: 'the sensitivity table',
      statusAtStart: true,
      statusClass: 'view-status',
      create: () =>
        Promise.all([import('./views/sensitivityTable.ts'), fitterCode()]).then(
          ([m]) =>
            new m.SensitivityTable(
              tableEl,
              byId('table-caption'),
              byId('table-pager'),
              store,
              {
                hoverStep: (i) => {
                  if (store.highlightStep === i) return;
                  store.highlightStep = i;
                  store.touch('highlight');
                },
                page: (step0, col0) => {
                  store.tableStep0 = step0;
                  store.tableCol0 = col0;
                  store.touch('tableWindow');
                  runs.sendSensitivityWindow();
                },
              },
              store.tableStepColumns,
              TABLE_CONTROL_COLUMNS,
            ),
        ),
      ready: () => this.tableFit.reset(), // presenting: fit its page width afresh
    });
    this.tableFit = {
      reset: () => fitter?.reset(),
      fit: () => fitter?.fit(),
      presenting: (on) => {
        if (fitter) fitter.presenting(on);
        else store.tableStepColumns = on ? PRESENT_TABLE_STEP_COLUMNS : TABLE_STEP_COLUMNS;
      },
    };
    const readout = (this.readout = new Readout(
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
    ));
    const panel = (this.panel = new ParameterPanel(
      byId('fields'),
      byId<HTMLSelectElement>('system-select'),
      byId<HTMLSelectElement>('preset'),
      byId('other-errors'),
      byId('target-legend'),
      store,
      {
        fieldInput: (id, text) => edits.edit(`field-${id}`, () => editor.fieldInput(id, text)),
        preset: (id) => edits.edit('', () => editor.choosePreset(id)),
        // A lazily loaded system's description comes first (once); a chunk that fails is said.
        system: (id) =>
          void loadSystem(id).then(
            () => edits.edit('', () => editor.chooseSystem(id)),
            (e: unknown) => host.notice(`The system could not be loaded: ${String(e)}`),
          ),
      },
    ));
    // The gradient info and the stability gauge sit in the panel, beside the fields they explain.
    readout.showGradientIn(panel.gradientInfo, panel.gradientCheck);
    const gaugeSlot = panel.gaugeSlot;
    this.gauge = lazy({
      slot: gaugeSlot,
      what: 'the stability gauge',
      statusAtStart: true,
      statusClass: 'view-status',
      whenVisible: true,
      create: () => import('./views/stabilityGauge.ts').then((m) => new m.StabilityGauge(gaugeSlot, store)),
    });
    // Under the step-size field: where a proposed step size came from (optimizer switch).
    const stepNote = document.createElement('p');
    stepNote.className = 'step-note';
    stepNote.dataset.testid = 'step-note';
    stepNote.setAttribute('aria-live', 'polite');
    stepNote.hidden = true;
    panel.gaugeSlot.before(stepNote);
    const transport = new Transport(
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
        reset: () => host.reset(),
        speed: (i) => runs.setSpeed(i),
      },
    );
    const landscapeSlot = byId('landscape-slot');
    this.landscape = lazy({
      slot: landscapeSlot,
      what: 'the loss landscape',
      statusAtStart: true,
      create: () =>
        import('./views/landscapeChart.ts').then((m) => new m.LandscapeChart(landscapeSlot, store)),
    });
    const historySlot = byId('history-slot');
    // Only a rope (a chain of bodies) has a time slider: its chunk comes with the first rope frame.
    this.timeSlider = lazy({
      slot: historySlot,
      statusClass: 'view-status',
      what: 'the time slider',
      create: () =>
        import('./views/timeSlider.ts').then(
          (m) => new m.TimeSlider(historySlot.parentElement!, historySlot, store, request),
        ),
    });
    const wrap = gd.parentElement!;
    this.field = lazy({
      slot: wrap,
      statusClass: 'view-status',
      what: 'the field view',
      create: () =>
        import('./views/fieldView.ts').then(
          (m) =>
            new m.FieldView(wrap, store, {
              send: (request) => runs.solver.send({ type: 'field', request }),
              dragStart: (k) => editor.dragStart(k),
              dragMove: (k, x, y, t) => editor.moveTarget(k, x, y, t),
              dragEnd: () => editor.dragEnd(),
              paint: (next) => editor.useObjectives(next, false),
              nudge: (k, x, y) =>
                edits.edit(`nudge-${k}`, () => editor.moveTarget(k, x, y, performance.now())),
              firstDrawn: () => host.firstChartDrawn(),
              request,
            }),
        ),
    });
    const scrubber = new HistoryScrubber(historySlot, store, {
      scrub: (n) => runs.scrubTo(n),
      live: () => runs.leaveHistory(true),
    });
    const labSlot = byId('lab-slot');
    const labToggle = byId<HTMLButtonElement>('lab-toggle');
    this.lab = lazy({
      slot: labSlot,
      what: 'the discontinuity lab',
      create: () =>
        import('./views/discontinuityLab.ts').then(
          (m) =>
            new m.DiscontinuityLab(labSlot, labToggle, store, {
              request: (r) => {
                runs.sendSlice(r);
                request();
              },
              opened: (open) => {
                host.labOpened(open);
                request();
              },
            }),
        ),
      ready: (lab) => host.labArrived(lab),
      close: () => host.labClose(),
    });
    const lessonSlot = byId('lesson-slot');
    this.lessonPanel = lazy({
      slot: lessonSlot,
      what: 'the lesson',
      statusAtStart: true,
      create: () =>
        import('./views/lessonPanel.ts').then(
          (m) =>
            new m.LessonPanel(
              lessonSlot,
              store,
              { requestChanged: () => runs.sendLessonRequest(), redrawChart: () => store.touch('lesson') },
              gd,
            ),
        ),
      // Presenting, the panel's arrival changes the layout: the table's page width is fitted afresh.
      ready: () => this.tableFit.reset(),
    });
    const workerStatus = new WorkerStatusLine(byId('worker-status'), store, () => runs.openGoodScenario());
    const subtitle = new Subtitle(byId('subtitle'), store);

    // Views that are drawn through a few lines of glue: the table fits itself to a projector, the
    // fields come with the step-size note, the lazy charts report their draws' failures.
    const some = <T>(v: LazyView<T>, d: (t: T) => Drawable): (() => Drawable | null) => {
      const made = new Map<T, Drawable>();
      return () => {
        const t = v.now;
        if (t === null) return null;
        let out = made.get(t);
        if (!out) made.set(t, (out = d(t)));
        return out;
      };
    };
    const chartDrawable: Drawable = {
      // A field is drawn by its own view (below): no Plotly call for it.
      draw: (now) =>
        store.shownFrame?.layout.field
          ? null
          : (mainChart.draw(now)?.then(() => {
              host.metrics.firstChartDrawn ??= performance.now();
              this.handles.position();
              host.firstChartDrawn();
            }) ?? null),
      get busy() {
        return mainChart.busy;
      },
      get owesDraw() {
        return mainChart.owesDraw;
      },
      get plotlyCalls() {
        return mainChart.plotlyCalls;
      },
    };
    const fields: Drawable = {
      draw: () => {
        panel.draw();
        if (stepNote.textContent !== store.stepNote) stepNote.textContent = store.stepNote;
        stepNote.hidden = store.stepNote === '';
      },
    };
    const always = (name: string, draw: (now: number) => void): ViewRow => {
      const d: Drawable = { draw };
      return { name, view: () => d, reads: 'always', cost: 'dom', every: EVERY_FRAME };
    };
    const dom = (name: string, d: Drawable, reads: Topic[], every = PANELS): ViewRow => ({
      name,
      view: () => d,
      reads,
      cost: 'dom',
      every,
    });

    this.rows = [
      {
        name: 'main chart',
        view: () => chartDrawable,
        reads: CHART,
        cost: 'plotly',
        every: EVERY_FRAME,
        holdsFrames: true,
        what: 'The chart',
      },
      {
        // Never during a drag: every move starts a new series, each a full Plotly call.
        name: 'convergence',
        view: () => this.convergence.now,
        reads: ['scenario', 'frame', 'charts', 'convergenceScope', 'plotlySync'],
        cost: 'plotly',
        every: { idleMs: CONVERGENCE_INTERVAL_MS, draggingMs: CONVERGENCE_DRAG_INTERVAL_MS },
      },
      {
        name: 'table',
        view: some(this.table, (t) => ({
          draw: () => {
            t.draw();
            if (store.presenting) this.tableFit.fit();
          },
        })),
        reads: TABLE,
        cost: 'dom',
        every: PANELS,
        when: () => store.tableVisible,
      },
      // Between the panels' draws during a drag its status line is drawn every frame all the same:
      // it must never show a converged run's stop beside the arc of the run the next move started.
      { ...dom('readout', readout, READOUT), between: () => readout.drawStatus() },
      dom('fields', fields, FIELDS),
      always('objective texts', () => editor.syncObjectiveTexts()),
      {
        name: 'keyframe panel',
        view: () => this.keyframePanel.now,
        reads: KEYFRAMES,
        cost: 'dom',
        every: PANELS,
      },
      {
        name: 'compromise',
        view: () => this.compromise.now,
        reads: KEYFRAMES,
        cost: 'dom',
        every: PANELS,
      },
      {
        name: 'gauge',
        view: () => this.gauge.now,
        reads: [...READOUT, ...FIELDS],
        cost: 'dom',
        every: PANELS,
      },
      dom('transport', transport, [...SHOWN, 'transport'], EVERY_FRAME),
      dom('history', scrubber, READOUT),
      always('time slider', (now) => {
        const t = this.timeSlider.now;
        const layout = store.shownFrame?.layout;
        const many = isChain(layout) || !!layout?.field;
        // Presentation mode lays out a chain or a field without the table block (style.css).
        document.documentElement.toggleAttribute('data-many-bodies', many);
        if (t) t.draw(now);
        else if (many) void this.timeSlider.load();
      }),
      always('field', (now) => {
        const f = this.field.now;
        if (f) f.draw(now);
        else if (store.shownFrame?.layout.field) void this.field.load();
      }),
      {
        // While a target is dragged the main chart comes first: the landscape redraws less often then.
        name: 'landscape',
        view: some(this.landscape, (l) => ({
          draw: () => l.draw() ?? undefined,
          get busy() {
            return l.busy;
          },
        })),
        reads: LANDSCAPE,
        cost: 'plotly',
        every: { idleMs: LANDSCAPE_DRAW_INTERVAL_MS, draggingMs: LANDSCAPE_DRAW_INTERVAL_MS * 2.5 },
        what: 'The landscape',
      },
      {
        name: 'lab',
        view: some(this.lab, (l) => ({
          draw: () => l.draw() ?? undefined,
          get busy() {
            return l.busy;
          },
        })),
        reads: ['scenario', 'slice'],
        cost: 'plotly',
        every: { idleMs: LAB_DRAW_INTERVAL_MS, draggingMs: LAB_DRAW_INTERVAL_MS },
        when: () => store.labOpen,
        what: 'The discontinuity lab',
      },
      // The table highlight or the selected keyframe may have moved the lesson's focus step.
      always('lesson request', () => runs.sendLessonRequest()),
      {
        name: 'lesson',
        view: () => this.lessonPanel.now,
        reads: [...SHOWN, 'lesson'],
        cost: 'dom',
        every: EVERY_FRAME,
      },
      always('worker status', () => workerStatus.draw()),
      always('subtitle', () => subtitle.draw()),
    ];
  }

  /** What the lesson panel needs in frames now (before its chunk: what the store says). */
  lessonRequest(store: AppStore): ReturnType<typeof lessonRequestOf> {
    return this.lessonPanel.now?.request() ?? lessonRequestOf(store, null);
  }
}
