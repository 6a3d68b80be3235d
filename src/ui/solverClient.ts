/**
 * The main thread's end of the solver worker: starts the module worker, sends typed messages and hands
 * the worker's messages to the controller. The UI knows the worker only through the protocol's types.
 *
 * A worker can die (a crash, `self.close()`, terminate) or stall; the controller notices (watchdog.ts)
 * and calls `restart()`, which terminates this worker and starts a fresh one. Messages and errors of
 * a replaced worker are dropped (each worker's handlers check they still belong to the current one).
 * Every message is checked for its shape here, once (workerMessages.ts): the controller sees only
 * well-formed messages, and a malformed one is reported as a fault of the worker.
 */
import type { FromWorker, ToWorker } from '../worker/protocol.ts';
import { startSolverWorker } from './solverWorker.ts';
import { readWorkerMessage } from './workerMessages.ts';

export interface SolverHandlers {
  onMessage(message: FromWorker): void;
  /** The worker threw outside its own error handling, or could not start. */
  onFailure(message: string): void;
  /** A message from the worker could not be read (structured clone failed). */
  onUnreadable(): void;
  /** A message from the worker is not of the protocol's shape (`problem` says how, in words). */
  onMalformed(problem: string): void;
}

export class SolverClient {
  private worker: Worker | null = null;
  /** Workers started so far (1 after the constructor; each restart adds one). */
  started = 0;

  constructor(private readonly handlers: SolverHandlers) {
    this.restart();
  }

  /** Terminates the current worker (if any) and starts a fresh one; it knows nothing until `configure`. */
  restart(): void {
    this.worker?.terminate();
    const worker = startSolverWorker();
    this.worker = worker;
    this.started++;
    worker.onmessage = (e: MessageEvent<unknown>) => {
      if (this.worker === worker) this.deliver(e.data);
    };
    worker.onerror = (e: ErrorEvent) => {
      e.preventDefault();
      if (this.worker === worker) this.handlers.onFailure(e.message || 'the solver worker failed to start');
    };
    worker.onmessageerror = () => {
      if (this.worker === worker) this.handlers.onUnreadable();
    };
  }

  /**
   * Hands a message of the current worker to the controller once its shape is checked; the browser
   * tests inject malformed ones through it (`__stc.faults.receiveRaw`).
   */
  deliver(data: unknown): void {
    const read = readWorkerMessage(data);
    if (read.ok) this.handlers.onMessage(read.message);
    else this.handlers.onMalformed(read.problem);
  }

  /** Whether a worker is running (false after `stop`). */
  get running(): boolean {
    return this.worker !== null;
  }

  send(message: ToWorker, transfer: Transferable[] = []): void {
    this.worker?.postMessage(message, transfer);
  }

  /** Ends the worker for good (until `restart`): used when it is not restarted after repeated failures. */
  stop(): void {
    this.worker?.terminate();
    this.worker = null;
  }

  /**
   * Kills the worker without telling anyone, as a crash would (`__stc.app.solver.terminate()` from
   * the console, and the browser tests): the watchdog must notice.
   */
  terminate(): void {
    this.worker?.terminate();
  }
}
