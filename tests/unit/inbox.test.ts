// The worker's inbox (src/worker/inbox.ts): configures that a newer one replaces before the solver
// got to them are dropped, other messages keep their order behind a pending configure (ack, speed and
// field pass at once), and a drag's run is replaced only after its first iteration
// (Solver.mayReplaceRun). Then, end to end on the solver with "Move the puff" at a small size: a
// burst of drag configures that queued behind a busy worker costs one restart, not one each.
import { describe, expect, test } from 'vitest';
import { loadSystems, presetById } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import { INBOX_RETRY_MS, Inbox } from '../../src/worker/inbox.ts';
import type { FromWorker, PortLike, ToWorker } from '../../src/worker/protocol.ts';
import { createSolver } from '../../src/worker/solver.ts';

const configure = (
  runId: number,
  scenario = {} as Scenario,
  warmStart: 'previous' | null = 'previous',
): ToWorker => ({
  type: 'configure',
  runId,
  scenario,
  warmStart,
  playing: true,
  speed: 'max',
  sensitivities: null,
});

/** An inbox whose wake-ups run when `wake()` is called, and the messages it delivered. */
function setup(ready = (): boolean => true): { inbox: Inbox; got: string[]; wake: () => void } {
  const got: string[] = [];
  const wakes: (() => void)[] = [];
  const inbox = new Inbox(
    (m) => got.push(m.type === 'configure' ? `configure ${m.runId}` : m.type),
    (f) => wakes.push(f),
    ready,
  );
  return { inbox, got, wake: () => wakes.splice(0).forEach((f) => f()) };
}

describe('Inbox', () => {
  test('of configures that arrive together only the newest is handled, at the wake-up', () => {
    const { inbox, got, wake } = setup();
    for (let id = 1; id <= 5; id++) inbox.push(configure(id));
    expect(got).toEqual([]);
    expect(inbox.waiting).toBe(true);
    wake();
    expect(got).toEqual(['configure 5']);
    expect(inbox.dropped).toBe(4);
    expect(inbox.waiting).toBe(false);
  });

  test('ack, speed and field pass a pending configure; others wait behind it in order', () => {
    const { inbox, got, wake } = setup();
    inbox.push(configure(1));
    inbox.push({ type: 'ack', frameId: 7 });
    inbox.push({ type: 'speed', speed: 5 });
    inbox.push({ type: 'step' });
    inbox.push({ type: 'pause' });
    expect(got).toEqual(['ack', 'speed']);
    wake();
    expect(got).toEqual(['ack', 'speed', 'configure 1', 'step', 'pause']);
  });

  test('a configure with a Step behind it is handled with the Step before a newer configure waits', () => {
    const { inbox, got, wake } = setup();
    inbox.push(configure(1));
    inbox.push({ type: 'step' });
    inbox.push(configure(2));
    expect(got).toEqual(['configure 1', 'step']);
    expect(inbox.dropped).toBe(0);
    wake();
    expect(got).toEqual(['configure 1', 'step', 'configure 2']);
  });

  test('without a pending configure every message is handled at once', () => {
    const { inbox, got } = setup();
    inbox.push({ type: 'play' });
    inbox.push({ type: 'step' });
    expect(got).toEqual(['play', 'step']);
  });

  test('while the solver may not replace its run the wake-up leaves the configure to the next slice', () => {
    let ready = false;
    const { inbox, got, wake } = setup(() => ready);
    inbox.push(configure(1));
    wake();
    expect(got).toEqual([]);
    inbox.push(configure(2));
    ready = true;
    inbox.takePending(); // what the solver's beforeSlice does once its run has iterated
    expect(got).toEqual(['configure 2']);
    expect(inbox.dropped).toBe(1);
  });

  test('a wake-up that finds the solver not ready tries again, so a run that stops without another slice still gets the configure', () => {
    let ready = false;
    const got: string[] = [];
    const wakes: { f: () => void; delayMs: number }[] = [];
    const inbox = new Inbox(
      (m) => got.push(m.type === 'configure' ? `configure ${m.runId}` : m.type),
      (f, delayMs) => wakes.push({ f, delayMs }),
      () => ready,
    );
    inbox.push(configure(1));
    expect(wakes.map((w) => w.delayMs)).toEqual([0]);
    wakes.shift()!.f();
    // Not ready (the drag's run has not iterated): a retry is scheduled, nothing handled yet.
    expect(got).toEqual([]);
    expect(wakes.map((w) => w.delayMs)).toEqual([INBOX_RETRY_MS]);
    // The run stops (no slice will come): the retry hands the configure over.
    ready = true;
    wakes.shift()!.f();
    expect(got).toEqual(['configure 1']);
    expect(wakes).toEqual([]);
  });
});

describe('the solver behind the inbox', () => {
  test('a burst of drag moves queued behind a busy worker costs one restart; the run iterates before it is replaced', async () => {
    await loadSystems();
    const base = presetById('smoke-move')!.scenario();
    const small: Scenario = {
      ...base,
      steps: 8,
      dt: 1 / 8,
      params: { ...base.params, cells: 12 },
      keyframes: [{ ...base.keyframes[0]!, step: 8 }],
    };
    const moved = (k: number): Scenario => ({
      ...small,
      keyframes: [{ ...small.keyframes[0]!, position: [0.6 - 0.01 * k, 0.6] }],
    });
    const messages: FromWorker[] = [];
    const slices: (() => void)[] = [];
    const wakes: (() => void)[] = [];
    let t = 0;
    const port: PortLike = { postMessage: (m: FromWorker) => messages.push(m) };
    const solver = createSolver(port, {
      now: () => (t += 0.01),
      schedule: (f) => {
        slices.push(f);
        return () => undefined;
      },
      beforeSlice: () => {
        if (solver.mayReplaceRun()) inbox.takePending();
      },
    });
    const inbox = new Inbox(
      (m) => solver.handle(m),
      (f) => wakes.push(f),
      () => solver.mayReplaceRun(),
    );
    const frameAcks = (): void => {
      for (const m of messages.splice(0))
        if (m.type === 'frame') inbox.push({ type: 'ack', frameId: m.frameId });
    };
    const runSlice = (): void => {
      slices.shift()?.();
      frameAcks();
    };

    inbox.push(configure(1, small, null));
    wakes.splice(0).forEach((f) => f());
    frameAcks();
    for (let k = 0; k < 4; k++) runSlice(); // the first run iterates
    // A drag: run 2 replaces it (the first run was not retargeted), then ten moves arrive together.
    inbox.push(configure(2, moved(0)));
    wakes.splice(0).forEach((f) => f());
    for (let k = 3; k <= 12; k++) inbox.push(configure(k, moved(k)));
    expect(inbox.dropped).toBe(9);
    // Run 2 has not iterated since its restart: the wake-up leaves run 12 waiting.
    wakes.splice(0).forEach((f) => f());
    expect(inbox.waiting).toBe(true);
    expect(solver.mayReplaceRun()).toBe(false);
    // Its next slice makes run 2's first iteration; the slice after hands over run 12.
    const frames: [number, number][] = [];
    for (let k = 0; k < 8; k++) {
      const f = slices.shift();
      if (!f) break;
      f();
      for (const m of messages.splice(0))
        if (m.type === 'frame') {
          frames.push([m.runId, m.iteration]);
          inbox.push({ type: 'ack', frameId: m.frameId });
        }
    }
    expect(inbox.waiting).toBe(false);
    const runs = [...new Set(frames.map(([id]) => id))];
    // Run 2 showed its first iteration, then run 12 came; none of the nine moves between was started.
    expect(frames.some(([id, it]) => id === 2 && it >= 1)).toBe(true);
    expect(runs.filter((id) => id !== 2)).toEqual([12]);
    solver.dispose();
  });
});
