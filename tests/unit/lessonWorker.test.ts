// The solver worker's lesson fields (src/worker/lessonFrame.ts, iterationArcs.ts) driven over a fake
// port with a fake clock: nothing is computed until the UI asks; then frames carry the lecture's
// lesson numbers, the predicted arc of the last step (equal to the frame's own trajectory on the
// lecture, off it with drag) and the first iterations' arcs, every buffer in the transfer list.
import { describe, expect, test } from 'vitest';
import { Problem, createOptimizer, lectureScenario, presetById } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import type { Frame, FromWorker, PortLike, ToWorker } from '../../src/worker/protocol.ts';
import { frameTransferables } from '../../src/worker/protocol.ts';
import { LessonFrames } from '../../src/worker/lessonFrame.ts';
import { createSolver } from '../../src/worker/solver.ts';

/** A port that records messages and acknowledges every frame at once. */
function harness(): { frames: Frame[]; send(m: ToWorker): void; transfersOk: () => boolean } {
  const frames: Frame[] = [];
  let transfersOk = true;
  let pending: (() => void)[] = [];
  const port: PortLike = {
    postMessage(m: FromWorker, transfer?: Transferable[]) {
      if (m.type !== 'frame') throw new Error(`unexpected ${m.type}`);
      frames.push(m);
      const want = frameTransferables(m);
      if (!transfer || transfer.length !== want.length || !want.every((b) => transfer.includes(b)))
        transfersOk = false;
      pending.push(() => solver.handle({ type: 'ack', frameId: m.frameId }));
    },
  };
  // Paused runs and a clock that moves 100 ms per read: only explicit steps iterate, and every frame
  // is past the display interval. Scheduled wake-ups never run (nothing plays).
  let t = 0;
  const solver = createSolver(port, { now: () => (t += 100), schedule: () => () => {} });
  return {
    frames,
    send(m) {
      solver.handle(m);
      for (let guard = 0; pending.length > 0 && guard < 100; guard++) {
        const p = pending;
        pending = [];
        for (const f of p) f();
      }
    },
    transfersOk: () => transfersOk,
  };
}

function configure(scenario: Scenario): ToWorker {
  return {
    type: 'configure',
    runId: 1,
    scenario,
    warmStart: null,
    playing: false,
    speed: 1,
    sensitivities: null,
  };
}

describe('lesson frames', () => {
  test('without a request frames carry no lesson (nothing computed)', () => {
    const h = harness();
    h.send(configure(lectureScenario()));
    h.send({ type: 'step' });
    const f = h.frames[h.frames.length - 1]!;
    expect(f.iteration).toBe(1);
    expect(f.lesson).toBeNull();
    expect(f.predicted).toBeNull();
    expect(f.iterationArcs).toBeUndefined();
  });

  test('the lecture: iteration 1’s numbers, the exact prediction, and the arcs of iterations 0 and 1', () => {
    const h = harness();
    h.send({ type: 'lesson', request: { focusStep: null, predicted: true } });
    h.send(configure(lectureScenario()));
    const f0 = h.frames[h.frames.length - 1]!;
    expect(f0.iteration).toBe(0);
    expect(f0.lesson!.objective).toBeCloseTo(100.84, 10);
    expect(f0.predicted).toBeNull(); // no step taken yet
    expect(f0.iterationArcs!.map((a) => a.iteration)).toEqual([0]);
    h.send({ type: 'step' });
    const f = h.frames[h.frames.length - 1]!;
    expect(f.iteration).toBe(1);
    const l = f.lesson!;
    expect(l.step).toBe(9);
    expect(l.keyframes[0]!.term).toBeCloseTo(38.762896, 10);
    expect(l.gradient[0]).toBeCloseTo(78.12, 10);
    expect(l.gradient[1]).toBeCloseTo(-80.352, 10);
    expect(l.previousControls).toEqual([1, 40]);
    expect(l.nextControls![0]).toBeCloseTo(1.4788, 12);
    // The predicted arc of the step 0 -> 1 is the frame's own trajectory, to 1e-9 m.
    const p = f.predicted!;
    expect(p.fromIteration).toBe(0);
    expect(p.linearModel).toBe(true);
    expect(p.maxGap).toBeLessThan(1e-9);
    for (let i = 0; i < f.trajectory.length; i++)
      expect(Math.abs(p.trajectory[i]! - f.trajectory[i]!)).toBeLessThan(1e-9);
    // Only the new arc: iteration 1, ending at (20.34, -4.464).
    const arcs = f.iterationArcs!;
    expect(arcs.map((a) => a.iteration)).toEqual([1]);
    expect(arcs[0]!.stride).toBe(1);
    expect(arcs[0]!.positions[18]).toBeCloseTo(20.34, 12);
    expect(arcs[0]!.positions[19]).toBeCloseTo(-4.464, 12);
    expect(h.transfersOk()).toBe(true);
  });

  test('the focus step follows the request; turning the prediction off drops it', () => {
    const h = harness();
    h.send({ type: 'lesson', request: { focusStep: 4, predicted: true } });
    h.send(configure(lectureScenario()));
    h.send({ type: 'step' });
    expect(h.frames[h.frames.length - 1]!.lesson!.step).toBe(4);
    h.send({ type: 'lesson', request: { focusStep: 7, predicted: false } });
    const f = h.frames[h.frames.length - 1]!;
    expect(f.lesson!.step).toBe(7);
    expect(f.lesson!.sensitivity.slice(0, 2)).toEqual([7, 0]);
    expect(f.predicted).toBeNull();
  });

  test('with drag the prediction misses the re-simulated arc (linearization), and says so', () => {
    const h = harness();
    h.send({ type: 'lesson', request: { focusStep: null, predicted: true } });
    h.send(configure(presetById('drag')!.scenario()));
    h.send({ type: 'step' });
    const f = h.frames[h.frames.length - 1]!;
    expect(f.iteration).toBe(1);
    expect(f.predicted!.linearModel).toBe(false);
    expect(f.predicted!.maxGap).toBeGreaterThan(1e-3);
    let worst = 0;
    for (let o = 0; o < f.trajectory.length; o += 4)
      worst = Math.max(
        worst,
        Math.hypot(
          f.predicted!.trajectory[o]! - f.trajectory[o]!,
          f.predicted!.trajectory[o + 1]! - f.trajectory[o + 1]!,
        ),
      );
    expect(worst).toBeCloseTo(f.predicted!.maxGap, 12);
    expect(f.lesson!.drag).toBe(0.02);
    expect(f.lesson!.stateJacobian[10]).toBeLessThan(1); // drag damps the velocity
    expect(f.predicted!.nonlinearity).toMatch(/^drag: /);
  });

  test('the predicted arc names what makes each model nonlinear: the rope its springs (it has no drag), the lecture nothing', () => {
    for (const [id, words] of [
      ['rope-whip', /^the springs: /],
      ['two-bounces', /^the contacts: /],
      ['lecture', /^$/],
    ] as const) {
      const h = harness();
      h.send({ type: 'lesson', request: { focusStep: null, predicted: true } });
      h.send(configure(presetById(id)!.scenario()));
      h.send({ type: 'step' });
      const p = h.frames[h.frames.length - 1]!.predicted!;
      expect(p.linearModel).toBe(id === 'lecture');
      expect(p.nonlinearity).toMatch(words);
      expect(p.nonlinearity).not.toMatch(/drag/);
    }
  });

  test('the figure keeps at most 12 iterations, thinned to at most 2000 points at large N', () => {
    const h = harness();
    h.send({ type: 'lesson', request: { focusStep: null, predicted: false } });
    h.send(
      configure({
        ...lectureScenario(),
        steps: 9999,
        keyframes: [{ step: 9999, position: [16, 0], velocity: null, weight: 1 }],
        optimizer: { ...lectureScenario().optimizer, stepSize: 1e-9 },
      }),
    );
    for (let k = 0; k < 14; k++) h.send({ type: 'step' });
    const arcs = h.frames.flatMap((f) => f.iterationArcs ?? []);
    expect(arcs.map((a) => a.iteration)).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]);
    const a = arcs[0]!;
    expect(a.stride).toBe(6);
    expect(a.positions.length / 2).toBeLessThanOrEqual(2001);
    // Steps 0, 6, ..., 9996, then N = 9999 itself: x_N = N * 1 (u = (1, 40), dt = 1).
    expect(a.positions[a.positions.length - 2]).toBeCloseTo(9999, 9);
    expect(a.positions[2]).toBeCloseTo(6, 12);
  });
});

describe('lesson pacing', () => {
  test("while playing the numbers are paced, but a stopped run's frame (its last) always carries them", () => {
    const p = new Problem(lectureScenario());
    const o = createOptimizer(p, p.initialControls(), lectureScenario().optimizer);
    // Every clock read takes 1 ms: the lesson's measured cost is about 1 ms, so it waits 20 ms.
    let clock = 0;
    const lesson = new LessonFrames(() => (clock += 1));
    lesson.request = { focusStep: null, predicted: true };
    o.step();
    const t = 1000;
    const first = lesson.extras(p, o, null, true, t);
    expect(first.lesson!.iteration).toBe(1);
    expect(first.predicted!.fromIteration).toBe(0);
    o.step();
    expect(lesson.extras(p, o, null, true, t + 1)).toEqual({}); // paced: the UI keeps iteration 1's
    while (o.stopReason === null) o.step();
    const last = lesson.extras(p, o, null, true, t + 2);
    expect(last.lesson!.iteration).toBe(o.iteration);
    expect(last.predicted!.fromIteration).toBe(o.iteration - 1);
  });

  test('a prediction measured over budget once, while the machine was busy, comes back once it is cheap again', () => {
    const p = new Problem(lectureScenario());
    const o = createOptimizer(p, p.initialControls(), lectureScenario().optimizer);
    // Each clock read advances by `tick` ms: the prediction's measured cost is one tick.
    let clock = 0;
    let tick = 5;
    const lesson = new LessonFrames(() => (clock += tick));
    lesson.request = { focusStep: null, predicted: true };
    o.step();
    // Measured at 5 ms (over the 1 ms budget) while playing: measured, not sent.
    let t = 1000;
    expect(lesson.extras(p, o, null, true, t).predicted).toBeUndefined();
    tick = 0.01;
    o.step();
    // Too soon to measure again (20 × 5 ms): still none.
    t += 50;
    expect(lesson.extras(p, o, null, true, t).predicted).toBeUndefined();
    o.step();
    // After 100 ms it is measured again, found cheap and sent, for this iterate.
    t += 60;
    const back = lesson.extras(p, o, null, true, t).predicted;
    expect(back?.fromIteration).toBe(o.iteration - 1);
    // And it stays: the next due frame carries the next iterate's.
    o.step();
    t += 60;
    expect(lesson.extras(p, o, null, true, t).predicted?.fromIteration).toBe(o.iteration - 1);
  });
});
