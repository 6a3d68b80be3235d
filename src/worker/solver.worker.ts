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
import type { ToWorker } from './protocol.ts';
import { solverBehindInbox } from './solverBehindInbox.ts';

declare const self: DedicatedWorkerGlobalScope;

const take = solverBehindInbox(self);
self.onmessage = (event: MessageEvent<ToWorker>): void => take(event.data);
