/**
 * The solver as a worker runs it: its messages go through the inbox, which drops a configure a newer
 * one replaced before the solver got to it (inbox.ts), and the solver hands over the pending one
 * before each slice. One wiring for the Web Worker (solver.worker.ts) and the benchmarks' Node worker
 * thread (bench/solverThread.ts), so the two cannot drift apart.
 */
import { loadSystems } from '../core/systems/index.ts';
import { Inbox } from './inbox.ts';
import type { PortLike, ToWorker } from './protocol.ts';
import { createDefaultScheduler } from './scheduler.ts';
import type { SolverSettings } from './settings.ts';
import { createSolver } from './solver.ts';

/** Starts the solver on `port`; returns what takes each message from the page (in order). */
export function solverBehindInbox(
  port: PortLike,
  settings: Partial<SolverSettings> = {},
): (message: ToWorker) => void {
  const wake = createDefaultScheduler();
  const solver = createSolver(port, {
    settings,
    beforeSlice: () => {
      if (solver.mayReplaceRun()) inbox.takePending();
    },
  });
  const inbox = new Inbox(
    (msg) => solver.handle(msg),
    (callback, delayMs) => void wake.schedule(callback, delayMs),
    () => solver.mayReplaceRun(),
  );
  // Systems whose kernels are a chunk of their own load first; messages wait for them in order.
  const ready = loadSystems();
  return (message) => void ready.then(() => inbox.push(message));
}
