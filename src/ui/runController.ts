/**
 * The run lifecycle: everything between the store and the solver worker. It owns the worker client
 * and decides when a run starts (`configure`, warm or cold: at the start of an animation frame, or,
 * during a drag, as soon as a frame of the current run shows progress: the pipelined drag, where the
 * worker already computes the pointer's newest target while the page waits to draw this frame, so a
 * drag move costs one worker iteration rather than that plus the wait for the next display frame), keeps
 * the worker's frames until the render loop takes them (latest wins, each acknowledged as the
 * worker's credit), plays, pauses and steps, recalls earlier iterates for the history scrubber, and
 * watches the worker's health (a dead or stalled worker is replaced; a restart loop is stopped).
 * Physics never runs here: the worker owns the optimization loop.
 */
import {
  PRESETS,
  clipText,
  cloneScenario,
  controlCount,
  formatErrors,
  shapeOf,
  defaultPreset,
  defaultScenario,
  withoutTargets,
} from '../core/index.ts';
import type { Scenario } from '../core/index.ts';
import type {
  Checkpoint,
  Frame,
  FromWorker,
  LessonRequest,
  SensitivityWindow,
  SliceRequest,
} from '../worker/protocol.ts';
import type { Metrics } from './metrics.ts';
import {
  RUN_PROGRESS_WAIT_MS,
  SPEEDS,
  TABLE_CONTROL_COLUMNS,
  WORKER_BLOCKED_GAP_MS,
  WORKER_CHECK_MS,
  WORKER_MAX_RESTARTS,
  WORKER_RECOVERED_NOTICE_MS,
  WORKER_RESTART_WINDOW_MS,
  WORKER_SLOW_MS,
  WORKER_STALL_MS,
} from './settings.ts';
import { controlCountOf, holdsAllControls, stepGradient } from './frameStates.ts';
import { tr } from './words.ts';
import { SolverClient } from './solverClient.ts';
import type { AppStore } from './store.ts';
import { RestartGuard, Watchdog } from './watchdog.ts';

/** What the run controller needs from the rest of the app. */
export interface RunHost {
  /** Asks for a render at the next animation frame. */
  request(): void;
  /** What the lesson panel needs in frames now (sent to the worker when it changes). */
  lessonRequest(): LessonRequest | null;
  /** A new run was asked for: the link should follow the scenario. */
  runRequested(): void;
  /** Opens a scenario as a preset or a link would (the "last good scenario" offer after failures). */
  openScenario(scenario: Scenario, presetId: string): void;
  /**
   * During a drag, a frame of the current run showing progress just arrived: the host hands on the
   * newest pointer move and sends the run it asks for now (flushRun), not at the next animation frame,
   * so the worker computes the next target while this frame waits to be drawn.
   */
  progressArrived(): void;
}

/** The latest stability limit and gradient the worker reported, with the physics they belong to. */
export interface StepContext {
  physics: string;
  limit: number;
  gradient: Float64Array;
}

/** The scenario without its optimizer: what the stability limit of a problem depends on. */
export function physicsKey(s: Scenario): string {
  return JSON.stringify({ ...s, optimizer: null });
}

export class RunController {
  readonly solver: SolverClient;
  /**
   * The latest stability limit and gradient the worker reported, with the physics they belong to (the
   * scenario without its optimizer): a method switched right after another, before the new run's
   * first frame, still gets a proposal.
   */
  stepContext: StepContext | null = null;
  /**
   * Frames received since the last render, oldest first; `acked` when acknowledged on arrival (a
   * superseded run's frame: its credit goes back at once, it is only kept in case it is drawn).
   */
  private inbox: { frame: Frame; acked: boolean }[] = [];
  /**
   * The first run of the current chain of retargeted runs (each differs from the one before only in
   * its targets, warm-started from it): frames of a run in the chain that a newer run superseded may
   * still be drawn (takeFrames). Any other new run starts a chain of its own.
   */
  private chainFromRunId = 0;
  /** The last run sent, its scenario without targets (Problem's `withoutTargets`), for the chain. */
  private sentProblemKey = '';
  /** A run to start at the next animation frame: warm (from the current controls) or cold. */
  private pendingRun: { warm: boolean; nudge?: boolean } | null = null;
  /** A run was sent since the display frame began (beginDisplayFrame): the pipelined drag waits then. */
  private sentThisDisplayFrame = false;
  /** Whether the worker running now was sent a run (else it is fresh and has no iterate of its own). */
  private workerHasRun = false;
  /** When the last `configure` went out (performance.now clock). */
  private lastRunSent = -Infinity;
  /** The lesson request last sent to the worker (JSON), so only changes are sent. */
  private lessonRequestSent = '';
  /** Id of the newest history `recall` request. */
  private recallRequests = 0;
  /** Notices a dead or stalled worker (watchdog.ts); the guard stops a restart loop. */
  private readonly watchdog = new Watchdog(WORKER_STALL_MS, WORKER_BLOCKED_GAP_MS, WORKER_SLOW_MS);
  private readonly restartGuard = new RestartGuard(WORKER_RESTART_WINDOW_MS, WORKER_MAX_RESTARTS);
  /** The scenarios of the last two runs that drew a frame, newest first (offered after a failure). */
  private goodScenarios: Scenario[] = [];
  /**
   * The worker's newest checkpoint (every control of an iterate, protocol.ts) of a run since the last
   * cold run: with the drawn frame, the page's full copy of the controls that a fresh worker
   * resumes from after a failure (frames of a streaming run above 8,192 controls carry only some).
   */
  checkpoint: Checkpoint | null = null;
  /** The run id of the last cold run sent: checkpoints of older runs belong to what it replaced. */
  private checkpointFloor = 0;

  constructor(
    private readonly store: AppStore,
    private readonly metrics: Metrics,
    private readonly host: RunHost,
  ) {
    this.solver = new SolverClient({
      onMessage: (m) => this.onWorkerMessage(m),
      onFailure: (message) => this.workerFailed(`crashed (${clipText(message, 120)})`),
      onMalformed: (problem) => this.workerFailed(`sent a malformed message (${clipText(problem, 120)})`),
      onUnreadable: () => {
        // One lost message: the run goes on (the next frame clears this; the watchdog covers a stall).
        store.workerProblem = 'A message from the solver could not be read.';
        store.workerProblemRunId = store.runId - 1;
        store.touch('status');
        this.host.request();
      },
    });
    setInterval(() => this.checkWorker(), WORKER_CHECK_MS);
  }

  /** The id the next run will have if one is pending now (a drag move's latency is measured from it). */
  get runIdBeforeMove(): number {
    return this.store.runId + (this.pendingRun ? 1 : 0);
  }

  // ----- The worker's health ----------------------------------------------------------------------

  /** Every WORKER_CHECK_MS: a stalled worker is replaced; an old "restarted" line goes. */
  private checkWorker(): void {
    const now = performance.now();
    const st = this.store.workerStatus;
    if (st?.until != null && now > st.until) {
      this.store.workerStatus = null;
      this.host.request();
    }
    if (this.solver.running && this.watchdog.stalled(now)) {
      this.workerFailed(`stopped answering for ${WORKER_STALL_MS / 1000} s`);
      return;
    }
    this.showSlow(this.solver.running ? this.watchdog.slow(now) : null);
  }

  /**
   * The "slow, not stuck" line while the worker owes a frame and keeps saying it is busy (watchdog.ts);
   * it goes with the next frame. Never over a restart's or a refusal's line.
   */
  private showSlow(slow: { owedMs: number; evaluationMs: number } | null): void {
    const s = this.store;
    if (slow === null) {
      if (s.workerStatus?.kind === 'slow') {
        s.workerStatus = null;
        this.host.request();
      }
      return;
    }
    if (s.workerStatus !== null && s.workerStatus.kind !== 'slow') return;
    const seconds = (ms: number): string =>
      `${ms < 10_000 ? (ms / 1000).toFixed(1) : Math.round(ms / 1000)} s`;
    const each = slow.evaluationMs > 0 ? ` (one evaluation takes about ${seconds(slow.evaluationMs)})` : '';
    s.workerStatus = {
      kind: 'slow',
      text: `The solver is slow on this problem, not stuck: working for ${seconds(slow.owedMs)} without a new iterate${each}. It keeps going; fewer steps or bodies run faster.`,
      offer: null,
      until: null,
    };
    this.host.request();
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
          : JSON.stringify(s.scenario) === JSON.stringify(defaultScenario())
            ? 'Try the lecture example again'
            : 'Open the lecture example',
        until: null,
      };
      s.touchAll();
      this.host.request();
      return;
    }
    this.freshWorker();
    const resume = this.resumePoint();
    const from =
      resume === null
        ? 'starts from the initial guess (no full copy of the controls was kept)'
        : resume.from === 'frame'
          ? 'resumes from the last drawn iterate'
          : `resumes from its last checkpoint (iteration ${resume.iteration})`;
    s.workerStatus = {
      kind: 'restarted',
      text: `The solver ${what}; a fresh one was started and ${from}.`,
      offer: null,
      until: null,
    };
    this.restart(true);
  }

  /** Starts a fresh worker and tells it what the old one was told besides runs. */
  private freshWorker(): void {
    this.solver.restart();
    this.lessonRequestSent = ''; // a fresh worker has not been told what the lesson needs
    this.workerHasRun = false;
    this.solver.send({ type: 'landscape', on: this.store.landscapeVisible }); // nor whether the landscape shows
    this.solver.send({ type: 'slice', request: { ...this.store.sliceRequest } }); // nor what the lab asks
  }

  /**
   * The newest full copy of the controls the page holds for the scenario shown: the drawn frame's
   * controls when it carries all of them, or the last checkpoint when that is newer (or the frame is
   * thinned); null when neither has the scenario's number of controls.
   */
  private resumePoint(): { controls: Float64Array; iteration: number; from: 'frame' | 'checkpoint' } | null {
    const s = this.store;
    const nu = controlCount(s.scenario);
    const shown = s.frame;
    const c = this.checkpoint;
    const checkpointFits = c !== null && c.controls.length === nu;
    const frameFits = shown !== null && holdsAllControls(shown) && shown.controls.length === nu;
    const checkpointNewer =
      checkpointFits &&
      (!frameFits || c.runId > shown.runId || (c.runId === shown.runId && c.iteration > shown.iteration));
    if (checkpointNewer) return { controls: c.controls, iteration: c.iteration, from: 'checkpoint' };
    if (frameFits) return { controls: shown.controls, iteration: shown.iteration, from: 'frame' };
    return null;
  }

  /** The "stopped" line's button: the last scenario that ran well, else the lecture example. */
  openGoodScenario(): void {
    const s = this.store;
    const good = this.goodScenarios.find((g) => JSON.stringify(g) !== JSON.stringify(s.scenario));
    const same = good && PRESETS.find((p) => JSON.stringify(p.scenario()) === JSON.stringify(good));
    if (good) this.host.openScenario(good, same?.id ?? '');
    else this.host.openScenario(defaultScenario(), defaultPreset().id);
  }

  /** Before a user's action needs the worker: one that was stopped after failures starts afresh. */
  private ensureWorker(): void {
    if (this.solver.running) return;
    this.freshWorker();
    this.watchdog.reset(performance.now());
    this.store.workerStatus = null;
    this.store.touch('status');
  }

  // ----- Runs -------------------------------------------------------------------------------------

  /**
   * A stalled run's remedy: a new run from the shown controls moved by NUDGE_FRACTION of their RMS
   * size along a fixed pseudo-random direction (the same nudge every time, so a lecture can repeat
   * it), so the next search starts off the kink it stalled at.
   */
  nudge(): void {
    this.restart(true);
    if (this.pendingRun) this.pendingRun.nudge = true;
  }

  /** Asks for a new run at the next animation frame (warm: from the current controls). */
  restart(warm: boolean): void {
    this.pendingRun = { warm: this.pendingRun ? this.pendingRun.warm && warm : warm };
    // Paused, a new run waits at its start for Step or Play (and the status says so).
    if (!this.store.playing) {
      this.store.awaitingStep = true;
      this.store.touch('status');
    }
    this.host.runRequested();
    this.host.request();
  }

  private workerSpeed(): number | 'max' {
    return this.store.draggingKeyframe !== null ? 'max' : this.store.speed;
  }

  private windowForWorker(): SensitivityWindow | null {
    const s = this.store;
    return s.sensitivityWindow(s.tableStepColumns, TABLE_CONTROL_COLUMNS, controlCount(s.scenario));
  }

  /** A display frame begins (renderScheduler.ts): one run may be sent in it (flushRun, or early: progressArrived). */
  beginDisplayFrame(): void {
    this.sentThisDisplayFrame = false;
  }

  /** Sends the pending run, if any (called at the start of each animation frame, and before a Step). */
  flushRun(now = performance.now()): void {
    const pending = this.pendingRun;
    if (!pending) return;
    const s = this.store;
    // A warm restart (the target moved) waits until the current run has drawn an iterate past its
    // start, for at most RUN_PROGRESS_WAIT_MS: the worker's first frame of a run is its starting guess,
    // so replacing runs every display frame would warm-start each from the last one's start, forever.
    const waiting =
      pending.warm &&
      s.playing &&
      !s.runShowedProgress &&
      !this.inboxShowsProgress() &&
      now - this.lastRunSent < RUN_PROGRESS_WAIT_MS;
    if (waiting) {
      this.host.request();
      return;
    }
    this.pendingRun = null;
    this.lastRunSent = now;
    this.sentThisDisplayFrame = true;
    // A new run has its own history: the scrubber returns to live (and to playing, if it paused it).
    if (s.recall) {
      if (s.recall.resumePlaying) s.playing = true;
      s.recall = null;
      s.touch('recall');
    }
    this.ensureWorker();
    s.runId++;
    s.runShowedProgress = false;
    // Warm only from an iterate of the current problem: while a cold run (a reset, a new N or
    // controls mode) has shown nothing yet, s.frame is still the previous problem's, and its
    // controls would undo the reset or mean something else; the new run stays cold then.
    const coldPending = s.coldRunId !== -1;
    // Nor from a diverged run: its controls are the blown-up ones, and every edit would start there.
    const diverged = s.frame?.stop === 'diverged';
    // 'previous': the worker starts from the iterate it has (newer than the one drawn here), and no
    // copy of the controls (200,002 of them at N = 100,000) crosses over per drag move.
    // A fresh worker (after a failure) has no iterate of its own: it gets the drawn controls.
    const shown = s.frame;
    const current = shown?.controls;
    const warm =
      pending.warm &&
      !coldPending &&
      !diverged &&
      shown &&
      controlCountOf(shown) === controlCount(s.scenario);
    // A fresh worker needs the controls themselves: the drawn frame's when it holds them all, else
    // the worker's last checkpoint (a thinned frame, a streaming run above 8,192 controls, holds
    // only some of them: frameStates.ts).
    const nudged =
      pending.nudge === true && warm && current && holdsAllControls(shown) ? nudgedControls(current) : null;
    const resume = warm && !nudged && !this.workerHasRun ? this.resumePoint() : null;
    const warmStart = !warm
      ? null
      : nudged
        ? nudged
        : this.workerHasRun
          ? ('previous' as const)
          : resume
            ? Float64Array.from(resume.controls)
            : null;
    if (!warmStart) {
      s.coldRunId = s.runId;
      // Checkpoints of the runs before are of what this run replaces (a reset, a new problem).
      this.checkpoint = null;
      this.checkpointFloor = s.runId;
    }
    // A retarget (a drag move: only targets moved, warm from the same worker's iterate) continues the
    // chain whose superseded frames may be drawn; anything else starts a new one.
    const problemKey = withoutTargets(s.scenario);
    if (warmStart !== 'previous' || problemKey !== this.sentProblemKey) this.chainFromRunId = s.runId;
    this.sentProblemKey = problemKey;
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
    // Its first answer takes a few evaluations: 20 µs per state number and step allows many times
    // their cost (a smoke at n = 64, N = 60: 15 s).
    this.watchdog.timeoutMs = Math.max(
      this.watchdog.timeoutMs,
      shapeOf(s.scenario).nx * s.scenario.steps * 0.02,
    );
    this.watchdog.requested(now);
  }

  /** Tells the worker what the lesson panel needs (the focus step, the prediction), when it changed. */
  sendLessonRequest(): void {
    const request = this.host.lessonRequest();
    const json = JSON.stringify(request);
    if (json === this.lessonRequestSent) return;
    this.lessonRequestSent = json;
    this.solver.send({ type: 'lesson', request });
  }

  /** Tells the worker which block of the table is on screen (or none). */
  sendSensitivityWindow(): void {
    this.solver.send({ type: 'sensitivities', window: this.windowForWorker() });
    // A recalled iterate's table block is recomputed for the new page too.
    if (this.store.recall) this.scrubTo(this.store.recall.iteration);
  }

  /** Whether the loss landscape is on screen: the worker computes it only then. */
  setLandscapeVisible(visible: boolean): void {
    this.solver.send({ type: 'landscape', on: visible });
  }

  /** What the discontinuity lab asks for (direction, range, on screen): the latest request wins. */
  sendSlice(request: SliceRequest): void {
    this.solver.send({ type: 'slice', request });
  }

  /** A target drag began or ended: the worker follows the pointer at full speed, then returns to the set pace. */
  followDrag(dragging: boolean): void {
    const s = this.store;
    if (dragging) {
      // At a teaching pace each move would restart a run that never got going.
      if (s.playing) this.solver.send({ type: 'speed', speed: 'max' });
    } else this.solver.send({ type: 'speed', speed: s.speed });
  }

  /** Whether a frame of the current run waiting in the inbox shows an iterate past its start (or its stop). */
  private inboxShowsProgress(): boolean {
    const runId = this.store.runId;
    return this.inbox.some(
      (e) => e.frame.runId === runId && (e.frame.iteration > 0 || e.frame.stop !== null),
    );
  }

  /**
   * Whether a frame may be drawn: the current run's always; a superseded run's only when it belongs
   * to the current chain of retargets (same problem, only targets moved), no frame of a newer run is
   * shown yet, and no cold run waits for its first frame. Such a frame is the arc for a target one
   * pointer move old (the new run has none yet): drawing it keeps the arc moving every display frame
   * during a drag, where dropping it left every other display frame without a new arc. Run ids only
   * grow along the chain, so the latest drag still wins: an older run never replaces a newer one's arc.
   */
  private drawable(f: Frame): boolean {
    const s = this.store;
    if (f.runId === s.runId) return true;
    return (
      f.runId < s.runId &&
      f.runId >= this.chainFromRunId &&
      s.coldRunId === -1 &&
      (s.frame === null || f.runId >= s.frame.runId)
    );
  }

  /**
   * The frames that arrived since the last render that may be drawn (drawable), taken into the store,
   * every one acknowledged (the worker's credit for the next) and the taken ones returned. Called once
   * per animation frame when the chart is free to draw.
   */
  takeFrames(now: number): Frame[] {
    const s = this.store;
    const entries = this.inbox;
    this.inbox = [];
    const taken: Frame[] = [];
    for (const e of entries)
      if (this.drawable(e.frame)) {
        s.acceptFrame(e.frame);
        taken.push(e.frame);
      }
    const latest = taken.length > 0 ? s.frame : null;
    if (latest && latest.runId === s.runId && latest.stabilityLimit !== null)
      this.stepContext = {
        physics: physicsKey(s.scenario),
        limit: latest.stabilityLimit,
        gradient: stepGradient(latest),
      };
    // Acknowledged now, though drawn below: the drawing runs in this same task, so nothing can come
    // in between, and the worker prepares its next frame while Plotly draws this one (acknowledging
    // after the draw made every other display frame miss its iterate).
    for (const e of entries) {
      if (e.acked) continue;
      this.solver.send({ type: 'ack', frameId: e.frame.frameId });
      this.watchdog.acked(now);
    }
    if (taken.some((f) => f.runId === s.runId)) this.frameDrawn(now);
    return taken;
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

  // ----- Transport --------------------------------------------------------------------------------

  togglePlay(): void {
    const s = this.store;
    // Play while looking back: back to the live run, which then plays.
    if (s.recall) this.leaveHistory(false);
    const stopped = s.frame !== null && s.frame.runId === s.runId && s.frame.stop !== null;
    if ((!s.playing && stopped) || !this.solver.running) {
      // Play on a stopped run runs it again: on from the current iterate (a fresh iteration budget),
      // or from the initial guess after a divergence.
      s.playing = true;
      s.awaitingStep = false;
      this.restart(s.frame?.stop !== 'diverged');
      s.touch('transport');
      this.host.request();
      return;
    }
    s.playing = !s.playing;
    s.awaitingStep = false;
    this.solver.send({ type: s.playing ? 'play' : 'pause' });
    // Play always brings a frame (the worker's run changes state); pause may not (already paused there).
    if (s.playing) this.watchdog.requested(performance.now());
    s.touch('transport');
    this.host.request();
  }

  /**
   * Plays or pauses the current run as it stands (the tour's stops): unlike togglePlay, a run that has
   * stopped is not started again, so a pause before a new run is only a pause.
   */
  setPlaying(on: boolean): void {
    const s = this.store;
    if (s.playing === on) return;
    if (s.recall) this.leaveHistory(false);
    s.playing = on;
    s.awaitingStep = false;
    this.solver.send({ type: on ? 'play' : 'pause' });
    s.touch('transport');
    this.host.request();
  }

  step(): void {
    const s = this.store;
    if (s.recall) this.leaveHistory(false);
    if (!this.solver.running) this.restart(true);
    this.flushRun();
    s.playing = false;
    s.awaitingStep = false;
    this.solver.send({ type: 'step' });
    this.watchdog.requested(performance.now());
    s.touch('transport');
    this.host.request();
  }

  setSpeed(index: number): void {
    const s = this.store;
    s.speedIndex = Math.max(0, Math.min(SPEEDS.length - 1, index));
    if (s.draggingKeyframe === null) this.solver.send({ type: 'speed', speed: s.speed });
    s.touch('transport');
    this.host.request();
  }

  // ----- History (the scrubber) ---------------------------------------------------------------------

  /** Shows iteration n of the current run (recomputed by the worker); the live end returns to live. */
  scrubTo(iteration: number): void {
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
    s.touch('recall');
    this.host.request();
  }

  /** Back to the live run; `resume` plays again when scrubbing had paused it. */
  leaveHistory(resume: boolean): void {
    const s = this.store;
    const r = s.recall;
    if (!r) return;
    s.recall = null;
    if (resume && r.resumePlaying && !s.playing) {
      s.playing = true;
      this.solver.send({ type: 'play' });
    }
    s.touch('recall');
    this.host.request();
  }

  // ----- The worker's messages --------------------------------------------------------------------

  private onWorkerMessage(m: FromWorker): void {
    const s = this.store;
    switch (m.type) {
      case 'frame':
        this.metrics.framesReceived++;
        this.metrics.firstWorkerFrame ??= performance.now();
        this.watchdog.frame(performance.now(), m.runId === s.runId, m.playing && m.stop === null);
        if (s.workerStatus?.kind === 'slow') this.showSlow(null);
        // An iteration takes a few evaluations (a line search): silence up to 30 of them is healthy.
        this.watchdog.timeoutMs = Math.max(WORKER_STALL_MS, 30 * m.evaluationMs);
        if (m.runId < s.runId) {
          // A superseded run's frame: acknowledged at once so the worker is never left waiting, and
          // kept only if it may still be drawn (a retarget's: takeFrames).
          this.solver.send({ type: 'ack', frameId: m.frameId });
          this.watchdog.acked(performance.now());
          if (this.drawable(m)) {
            this.inbox.push({ frame: m, acked: true });
            this.host.request();
          }
          return;
        }
        this.inbox.push({ frame: m, acked: false });
        // The pipelined drag (see the file's header): the run for the pointer's newest position goes
        // now, at most once per display frame (one configure per display frame, as without it).
        if (s.draggingKeyframe !== null && !this.sentThisDisplayFrame && (m.iteration > 0 || m.stop !== null))
          this.host.progressArrived();
        this.host.request();
        return;
      case 'invalid':
        this.watchdog.message(performance.now());
        if (m.runId !== s.runId) return;
        s.workerProblem = `The solver rejected these settings: ${formatErrors(m.errors, 3, tr)}`;
        s.workerProblemRunId = m.runId;
        s.touch('status');
        this.host.request();
        return;
      case 'progress':
        // Alive and busy: never a stall; the slow line is drawn by checkWorker.
        this.watchdog.progress(performance.now(), m.evaluationMs);
        return;
      case 'checkpoint':
        this.watchdog.heard(performance.now());
        if (m.runId < this.checkpointFloor || m.runId > s.runId) return;
        if (
          this.checkpoint === null ||
          m.runId > this.checkpoint.runId ||
          (m.runId === this.checkpoint.runId && m.iteration >= this.checkpoint.iteration)
        )
          this.checkpoint = m;
        return;
      case 'recalled':
        s.acceptRecalled(m);
        this.host.request();
        return;
      case 'landscape':
        // The newest run's landscape (an older run's stays until the new one's arrives).
        if (m.runId > s.runId || (s.landscape && m.runId < s.landscape.runId)) return;
        s.landscape = m;
        s.touch('landscape');
        this.host.request();
        return;
      case 'sliceResult':
        // The newest run's slice of the newest request (latest wins).
        if (m.runId > s.runId || m.requestId !== s.sliceRequest.requestId) return;
        if (s.slice && m.runId < s.slice.runId && s.slice.requestId === m.requestId) return;
        s.slice = m;
        s.touch('slice');
        this.host.request();
        return;
      case 'error':
        // The worker caught a failure of its own and stopped the run: shown until a good frame of a
        // later run, and the run is started again (warm) unless it keeps failing on this scenario.
        this.watchdog.message(performance.now());
        s.workerProblem = `Solver error: ${clipText(String(m.message), 200)}`;
        s.workerProblemRunId = s.runId;
        s.touch('status');
        this.workerFailed(`reported an error (${clipText(String(m.message), 120)})`);
        return;
      default: {
        // Exhaustive: solverClient.ts passes only messages of the protocol's shape (workerMessages.ts).
        const never: never = m;
        this.workerFailed(`sent an unknown message (${clipText(JSON.stringify(never) ?? '', 120)})`);
      }
    }
  }
}

/** The nudge's size: 1 % of the controls' RMS value (1e-6 when they are all zero). */
export const NUDGE_FRACTION = 0.01;

/**
 * u + NUDGE_FRACTION max(rms(u), 1e-6) xi, xi_j in [-1, 1] from a fixed linear congruential sequence
 * (Numerical Recipes' constants): deterministic, so the same stall is nudged the same way.
 */
export function nudgedControls(u: Float64Array): Float64Array {
  let ss = 0;
  for (let j = 0; j < u.length; j++) ss += u[j]! * u[j]!;
  const size = NUDGE_FRACTION * Math.max(Math.sqrt(ss / Math.max(1, u.length)), 1e-6);
  const out = new Float64Array(u.length);
  let seed = 12345;
  for (let j = 0; j < u.length; j++) {
    seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0;
    out[j] = u[j]! + size * (seed / 2 ** 31 - 1);
  }
  return out;
}
