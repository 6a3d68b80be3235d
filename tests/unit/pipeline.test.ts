/**
 * The frame pipeline during a drag (issue 9 §1 and §6): a drag replaces the run every display frame
 * (one retargeting `configure` per animation frame), and the arc must still be drawn at nearly every
 * display frame. Two levels, both on the fake clock and scheduler (workerHarness.ts), so the figures
 * are exact on a loaded machine:
 *  - the worker's credit: a retarget's first frame does not wait for the acknowledgement of an older
 *    run's frame still in flight, yet never more than two frames are unacknowledged;
 *  - the whole loop: the UI's RunController (run ids, the inbox, takeFrames, acks) over a stand-in
 *    Worker wired to the real solver, ticked as requestAnimationFrame would tick the render.
 * Numbers: the lecture (NOTES.md) converges from any nearby start in about 50 iterations of the fixed
 * step 0.01 (error factor -0.62 per iteration), so a run of the drag converges within its first slice.
 */
import { afterEach, beforeEach, describe, expect, test, vi } from 'vitest';
import { cloneScenario, lectureScenario } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import type { Frame, FromWorker, PortLike, ToWorker } from '../../src/worker/protocol.ts';
import { SOLVER_SETTINGS, createSolver } from '../../src/worker/solver.ts';
import type { Solver } from '../../src/worker/solver.ts';
import { RunController } from '../../src/ui/runController.ts';
import { SPEEDS } from '../../src/ui/settings.ts';
import { Metrics } from '../../src/ui/metrics.ts';
import { AppStore } from '../../src/ui/store.ts';
import { CreditLedger, FakeTime } from './workerHarness.ts';

/** A 60 Hz display frame in ms. */
const DISPLAY_MS = 1000 / 60;

/** The lecture with its target moved by (dx, dy) m. */
function moved(dx: number, dy: number, base: Scenario = lectureScenario()): Scenario {
  const s = cloneScenario(base);
  const k = s.keyframes[0]!;
  k.position = [k.position[0] + dx, k.position[1] + dy];
  return s;
}

/** The lecture with a fixed step so small that a run iterates for many slices (it never converges here). */
function slowLecture(): Scenario {
  const s = lectureScenario();
  s.optimizer = { ...s.optimizer, stepSize: 1e-7, maxIterations: 1_000_000 };
  return s;
}

function configure(runId: number, scenario: Scenario, warmStart: 'previous' | null): ToWorker {
  return {
    type: 'configure',
    runId,
    scenario,
    warmStart,
    playing: true,
    speed: 'max',
    sensitivities: null,
  };
}

// ---------- The worker's credit ----------

describe("the worker's credit during a drag", () => {
  const solvers: Solver[] = [];
  afterEach(() => {
    while (solvers.length > 0) solvers.pop()!.dispose();
  });

  /** A solver on the fake clock (each clock read costs `tickMs`, so slices take time) and a UI that acks by hand. */
  function setup(tickMs: number): {
    time: FakeTime;
    solver: Solver;
    frames: Frame[];
    /** The fake clock when each frame was posted. */
    sentAt: number[];
    credit: CreditLedger;
    ack: (f: Frame) => void;
  } {
    const time = new FakeTime(tickMs);
    const frames: Frame[] = [];
    const sentAt: number[] = [];
    const credit = new CreditLedger();
    const port: PortLike = {
      postMessage: (m: FromWorker) => {
        if (m.type !== 'frame') return;
        frames.push(m);
        sentAt.push(time.t);
        credit.received(m.frameId, m.runId);
      },
    };
    const solver = createSolver(port, { now: time.now, schedule: time.schedule });
    solvers.push(solver);
    return {
      time,
      solver,
      frames,
      sentAt,
      credit,
      ack: (f) => {
        credit.acked(f.frameId);
        solver.handle({ type: 'ack', frameId: f.frameId });
      },
    };
  }

  test("a retarget's first frame goes after one slice though an older run's frame is unacknowledged; a third run waits", () => {
    const { time, solver, frames, sentAt, credit, ack } = setup(0.01);
    solver.handle(configure(1, slowLecture(), null));
    const first = frames[0]!; // run 1's iteration 0, sent at once
    expect(first.runId).toBe(1);
    expect(first.iteration).toBe(0);
    time.advance(100);
    expect(frames).toHaveLength(1); // no credit: run 1 iterates, nothing more is sent

    // The drag moves the target: run 2 starts from run 1's iterate. Its first frame waits for an
    // iterate past the start (one slice of work), not for the UI's ack of run 1's frame.
    const t0 = time.t;
    solver.handle(configure(2, moved(0.5, 0.25, slowLecture()), 'previous'));
    time.advance(SOLVER_SETTINGS.sliceMs + 1);
    const second = frames[1]!;
    expect(second.runId).toBe(2);
    expect(second.iteration).toBeGreaterThan(0);
    expect(frames[1]!.controls[1]).not.toBe(first.controls[1]); // warm: from where run 1 had got to
    expect(second.historyIterations[0]).toBe(0);
    expect(credit.inFlight).toBe(2); // run 1's and run 2's
    expect(sentAt[1]! - t0).toBeLessThan(SOLVER_SETTINGS.sliceMs + 1);

    // Run 3 while both are unacknowledged: it must wait (never more than two in flight).
    solver.handle(configure(3, moved(1, 0.5, slowLecture()), 'previous'));
    time.advance(100);
    expect(frames).toHaveLength(2);
    // Acknowledging run 2's frame frees the credit (run 1's is still set aside): run 3's frame goes.
    ack(second);
    time.advance(SOLVER_SETTINGS.sliceMs + 1);
    expect(frames).toHaveLength(3);
    expect(frames[2]!.runId).toBe(3);
    expect(credit.inFlight).toBe(2);
    // Run 3's frame still unacknowledged: run 3 sends nothing more even once run 1's is acknowledged.
    ack(first);
    time.advance(100);
    expect(frames).toHaveLength(3);
    ack(frames[2]!);
    time.advance(SOLVER_SETTINGS.frameIntervalMs + 1);
    expect(frames).toHaveLength(4);
    expect(frames[3]!.runId).toBe(3);
    expect(credit.violations).toBe(0);
    expect(credit.maxInFlight).toBe(2);
  });

  test("a drag whose UI acknowledges late (a busy main thread) still gets the new run's frame every display frame", () => {
    // Every display frame the UI sends a retargeting configure and acknowledges what it took; a frame
    // of an older run that arrives after the configure is acknowledged only 30 ms later (the main
    // thread drawing). Held to the old credit of one, each run's frame waited for that ack.
    const { time, solver, frames, credit, ack } = setup(0.01);
    let runId = 1;
    solver.handle(configure(runId, slowLecture(), null));
    let taken = 0;
    const ticksWithNewFrame: boolean[] = [];
    for (let tick = 1; tick <= 60; tick++) {
      time.advance(tick * DISPLAY_MS - time.t);
      const fresh = frames.slice(taken);
      taken = frames.length;
      ticksWithNewFrame.push(fresh.length > 0);
      for (const f of fresh) {
        if (f.runId === runId) ack(f);
        else time.schedule(() => ack(f), 30);
      }
      runId++;
      solver.handle(configure(runId, moved(0.01 * tick, 0, slowLecture()), 'previous'));
    }
    // After the first two display frames (run 1's iteration 0, then the first retarget), every one.
    expect(ticksWithNewFrame.slice(2).filter((x) => !x)).toHaveLength(0);
    expect(credit.violations).toBe(0);
    expect(credit.maxInFlight).toBeLessThanOrEqual(2);
  });
});

// ---------- The whole loop: RunController, a stand-in Worker, the real solver ----------

/**
 * A stand-in for the browser's Worker: messages cross as fake-clock tasks (as the real thread would
 * get them between its own tasks), the solver runs on the same fake clock. One per test.
 */
class LoopbackWorker {
  static time: FakeTime;
  static last: LoopbackWorker | null = null;
  onmessage: ((e: { data: FromWorker }) => void) | null = null;
  onerror: ((e: unknown) => void) | null = null;
  onmessageerror: (() => void) | null = null;
  private readonly solver: Solver;
  private dead = false;
  constructor() {
    const time = LoopbackWorker.time;
    const port: PortLike = {
      postMessage: (m: FromWorker) => {
        time.schedule(() => {
          if (!this.dead) this.onmessage?.({ data: m });
        }, 0);
      },
    };
    this.solver = createSolver(port, { now: time.now, schedule: time.schedule });
    LoopbackWorker.last = this;
  }
  postMessage(m: ToWorker): void {
    LoopbackWorker.time.schedule(() => {
      if (!this.dead) this.solver.handle(m);
    }, 0);
  }
  terminate(): void {
    this.dead = true;
    this.solver.dispose();
  }
}

describe('the pipeline, RunController to solver and back', () => {
  let time: FakeTime;
  let store: AppStore;
  let runs: RunController;
  /** The run ids of the frames each display frame took (empty: nothing new to draw). */
  let taken: number[][];
  /** A pointer that has moved again whenever the app looks (the drag handles' waiting move), or none. */
  let pointerMove: (() => void) | null = null;

  beforeEach(() => {
    vi.useFakeTimers({ toFake: ['setInterval', 'clearInterval'] });
    time = new FakeTime(0);
    LoopbackWorker.time = time;
    vi.stubGlobal('Worker', LoopbackWorker);
    store = new AppStore();
    runs = new RunController(store, new Metrics(), {
      request: () => undefined,
      lessonRequest: () => null,
      runRequested: () => undefined,
      openScenario: () => undefined,
      // As the app does: the drag handles hand on the pointer's newest move, the pending run goes now.
      progressArrived: () => {
        pointerMove?.();
        runs.flushRun(time.t);
      },
    });
    taken = [];
    pointerMove = null;
  });
  afterEach(() => {
    LoopbackWorker.last?.terminate();
    vi.unstubAllGlobals();
    vi.useRealTimers();
  });

  /** One animation frame of the app's render loop (app.ts render): send the pending run, take frames. */
  function displayFrame(): void {
    time.advance(DISPLAY_MS);
    runs.beginDisplayFrame();
    runs.flushRun(time.t);
    taken.push(runs.takeFrames(time.t).map((f) => f.runId));
  }

  /** What a drag move does (scenarioEditor.ts moveTarget): the target moves, a warm run is asked for. */
  function dragTo(dx: number, dy: number): void {
    store.scenario = moved(dx, dy);
    runs.restart(true);
  }

  /** The lecture at full speed (the benchmark's setting: the speed slider at 'max'). */
  function startLecture(): void {
    store.speedIndex = SPEEDS.length - 1;
    runs.restart(false);
    for (let i = 0; i < 5; i++) displayFrame();
    expect(store.frame?.stop).toBe('converged');
    taken = [];
  }

  test('a drag with a move every display frame draws a new arc at every display frame, newest run first', () => {
    startLecture();
    const TICKS = 120;
    for (let i = 1; i <= TICKS; i++) {
      dragTo(0.02 * i, 0.01 * i);
      displayFrame();
    }
    const drawn = taken.filter((ids) => ids.length > 0).length;
    // Exact on the fake clock: all but the first display frame of the drag (today's main: about half).
    expect(drawn / TICKS).toBeGreaterThanOrEqual((TICKS - 1) / TICKS);
    // Latest wins: the runs drawn only go forward, and each display frame sends one run.
    const ids = taken.flat();
    for (let i = 1; i < ids.length; i++) expect(ids[i]!).toBeGreaterThanOrEqual(ids[i - 1]!);
    expect(store.runId).toBe(1 + TICKS);
    // The arc drawn last is a run at most one move old, on its own target to 1e-6 m (converged); the
    // store says it is superseded, so no view claims its stop for the moved target.
    const f = store.frame!;
    expect(f.runId).toBeGreaterThanOrEqual(store.runId - 1);
    expect(f.keyframes[0]!.positionError).toBeLessThan(1e-6);
    expect(store.frameSuperseded).toBe(f.runId < store.runId);
    // Held still: the next display frames bring the current run's own frame.
    displayFrame();
    displayFrame();
    expect(store.frame!.runId).toBe(store.runId);
    expect(store.frameSuperseded).toBe(false);
    expect(store.frame!.stop).toBe('converged');
  });

  test('a target jump is on the arc at the display frame after the one that sent it', () => {
    startLecture();
    dragTo(1, 0.5);
    displayFrame(); // sends run 2
    expect(taken.at(-1)).toEqual([]);
    displayFrame();
    expect(taken.at(-1)).toEqual([2]);
    const f = store.frame!;
    expect(f.trajectory[4 * 9]).toBeCloseTo(17, 6);
    expect(f.trajectory[4 * 9 + 1]).toBeCloseTo(0.5, 6);
  });

  test("during a drag the next move's run goes as soon as the current run's frame is in, once per display frame", () => {
    startLecture();
    /** A display frame that begins before the current run's frame is in: the waiting run stays. */
    const earlyDisplayFrame = (dx: number, dy: number): void => {
      runs.beginDisplayFrame();
      dragTo(dx, dy);
      runs.flushRun(time.t);
    };
    dragTo(1, 0.5);
    displayFrame(); // sends run 2
    expect(store.runId).toBe(2);
    earlyDisplayFrame(1.2, 0.6);
    expect(store.runId).toBe(2);
    // Not dragging (a typed edit, a nudge): the waiting run goes at the next display frame only.
    time.advance(DISPLAY_MS / 2);
    expect(store.runId).toBe(2);
    displayFrame();
    expect(store.runId).toBe(3);
    // Dragging: run 3's frame arriving mid-display-frame sends run 4 at once...
    store.draggingKeyframe = 0;
    earlyDisplayFrame(1.4, 0.7);
    expect(store.runId).toBe(3);
    time.advance(DISPLAY_MS / 2);
    expect(store.runId).toBe(4);
    // ...but one run per display frame, however fast the pointer: with a move waiting at every frame's
    // arrival, the next frame in the same display frame sends none (the credit holds it too).
    let dx = 1.4;
    pointerMove = () => dragTo((dx += 0.01), 0.7);
    earlyDisplayFrame(dx, 0.7);
    time.advance(DISPLAY_MS / 2);
    expect(store.runId).toBe(5);
    time.advance(DISPLAY_MS / 2);
    expect(store.runId).toBe(5);
    // Held still: the newest target is drawn after the next display frames.
    pointerMove = null;
    displayFrame();
    displayFrame();
    displayFrame();
    expect(store.frame!.runId).toBe(store.runId);
    expect(store.frame!.trajectory[4 * 9]).toBeCloseTo(16 + dx, 6);
    expect(store.frame!.trajectory[4 * 9 + 1]).toBeCloseTo(0.7, 6);
  });

  test("after a cold run (a new problem) the superseded run's frames are never drawn", () => {
    startLecture();
    // Steps 12: a new problem, started cold; a frame of the old run must not come back.
    const s = cloneScenario(store.scenario);
    s.steps = 12;
    store.scenario = s;
    runs.restart(false);
    displayFrame();
    displayFrame();
    expect(taken.flat().every((id) => id === store.runId)).toBe(true);
    expect(store.frame!.runId).toBe(store.runId);
    expect(store.frame!.trajectory.length).toBe(4 * 13);
  });
});
