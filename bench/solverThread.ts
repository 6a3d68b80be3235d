// The solver worker (src/worker/solver.worker.ts) on a Node worker thread, for benchmarks that drive
// it as the page does (bench/smoke-hold.bench.ts): the same solver and inbox wiring
// (src/worker/solverBehindInbox.ts), on parentPort.
// Every message it posts carries `cpuMs`, the process's CPU time (user + system, ms) when it left, so
// a bench on a loaded machine can read the work done as well as the wall time. Started through
// solverThread.mjs, which registers tsx in the thread first.
import { parentPort } from 'node:worker_threads';
import type { ToWorker } from '../src/worker/protocol.ts';
import type { SolverSettings } from '../src/worker/settings.ts';
import { solverBehindInbox } from '../src/worker/solverBehindInbox.ts';

const port = parentPort!;
/** Overrides of SOLVER_SETTINGS, as JSON in SOLVER_SETTINGS_JSON (a bench's before/after). */
const settings = JSON.parse(process.env.SOLVER_SETTINGS_JSON ?? '{}') as Partial<SolverSettings>;
const take = solverBehindInbox(
  {
    postMessage(m: unknown, transfer?: ArrayBuffer[]): void {
      const c = process.cpuUsage();
      (m as { cpuMs?: number }).cpuMs = (c.user + c.system) / 1000;
      port.postMessage(m, transfer ?? []);
    },
  },
  settings,
);
port.on('message', (m: ToWorker) => take(m));
