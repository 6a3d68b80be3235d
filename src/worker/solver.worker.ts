/**
 * Entry point of the solver Web Worker: wires the worker scope as the port of the solver
 * (solver.ts) and its messages to the handler. All logic lives in solver.ts so it can be tested in
 * Node over a MessageChannel; this file only touches `self`.
 *
 * The UI starts it in src/ui/solverWorker.ts (a module worker; the single-file build inlines it).
 */
/// <reference lib="webworker" />
// Test-only systems, as in the page (src/ui/main.ts): empty in the app's builds.
import 'virtual:test-systems';
import { Inbox } from './inbox.ts';
import type { ToWorker } from './protocol.ts';
import { createDefaultScheduler } from './scheduler.ts';
import { createSolver } from './solver.ts';
import { loadSystems } from '../core/systems/index.ts';

declare const self: DedicatedWorkerGlobalScope;

// The page's messages go through the inbox, which drops a configure a newer one replaced before the
// solver got to it (inbox.ts); the solver hands over the pending one before each slice.
const wake = createDefaultScheduler();
const solver = createSolver(self, {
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
self.onmessage = (event: MessageEvent<ToWorker>): void => void ready.then(() => inbox.push(event.data));
