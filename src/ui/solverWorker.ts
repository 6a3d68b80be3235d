/**
 * Starts the solver's module worker. The one place the page names the worker's file: the normal
 * build emits the worker as its own chunk next to the page (the `new URL(…, import.meta.url)` idiom
 * Vite bundles); the single-file build (vite.single.config.ts) replaces this module with
 * solverWorker.inline.ts, which carries the worker's code inside the page and starts it from a blob.
 */
export function startSolverWorker(): Worker {
  return new Worker(new URL('../worker/solver.worker.ts', import.meta.url), { type: 'module' });
}
