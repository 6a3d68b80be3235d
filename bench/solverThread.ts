// The solver worker (src/worker/solver.worker.ts) on a Node worker thread, for benchmarks that drive
// it as the page does (bench/smoke-hold.bench.ts): the same solver and inbox wiring, on parentPort.
// Every message it posts carries `cpuMs`, the process's CPU time (user + system, ms) when it left, so
// a bench on a loaded machine can read the work done as well as the wall time. Started through
// solverThread.mjs, which registers tsx in the thread first.
import { parentPort } from 'node:worker_threads';
import { Inbox } from '../src/worker/inbox.ts';
import type { ToWorker } from '../src/worker/protocol.ts';
import { createDefaultScheduler } from '../src/worker/scheduler.ts';
import { createSolver } from '../src/worker/solver.ts';
import type { SolverSettings } from '../src/worker/settings.ts';
import { loadSystems } from '../src/core/systems/index.ts';

const port = parentPort!;
/** Overrides of SOLVER_SETTINGS, as JSON in SOLVER_SETTINGS_JSON (a bench's before/after). */
const settings = JSON.parse(process.env.SOLVER_SETTINGS_JSON ?? '{}') as Partial<SolverSettings>;
const wake = createDefaultScheduler();
const solver = createSolver(
  {
    postMessage(m: unknown, transfer?: ArrayBuffer[]): void {
      const c = process.cpuUsage();
      (m as { cpuMs?: number }).cpuMs = (c.user + c.system) / 1000;
      port.postMessage(m, transfer ?? []);
    },
  },
  {
    settings,
    beforeSlice: () => {
      if (solver.mayReplaceRun()) inbox.takePending();
    },
  },
);
const inbox = new Inbox(
  (msg) => solver.handle(msg),
  (callback, delayMs) => void wake.schedule(callback, delayMs),
  () => solver.mayReplaceRun(),
);
const ready = loadSystems();
port.on('message', (m: ToWorker) => void ready.then(() => inbox.push(m)));
