/**
 * The main thread's end of the solver worker: starts the module worker, sends typed messages and hands
 * the worker's messages to the controller. The UI knows the worker only through the protocol's types.
 */
import type { FromWorker, ToWorker } from '../worker/protocol.ts';

export interface SolverHandlers {
  onMessage(message: FromWorker): void;
  /** The worker could not start or threw outside its own error handling. */
  onFailure(message: string): void;
}

export class SolverClient {
  private readonly worker: Worker;

  constructor(handlers: SolverHandlers) {
    this.worker = new Worker(new URL('../worker/solver.worker.ts', import.meta.url), { type: 'module' });
    this.worker.onmessage = (e: MessageEvent<FromWorker>) => handlers.onMessage(e.data);
    this.worker.onerror = (e: ErrorEvent) => {
      e.preventDefault();
      handlers.onFailure(e.message || 'the solver worker failed to start');
    };
    this.worker.onmessageerror = () => handlers.onFailure('a message from the solver could not be read');
  }

  send(message: ToWorker, transfer: Transferable[] = []): void {
    this.worker.postMessage(message, transfer);
  }

  terminate(): void {
    this.worker.terminate();
  }
}
