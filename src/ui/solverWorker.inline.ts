/**
 * The single-file build's way to start the solver worker (vite.single.config.ts aliases
 * solverWorker.ts to this file): Vite bundles the worker into the page as text and starts it from a
 * blob: URL, so the page needs no second file and runs from `file://` (where a page cannot load a
 * worker script from disk). The page's content security policy allows `worker-src blob:` for it.
 */
// The one sanctioned reference from the UI to the worker's entry, as solverWorker.ts's `new URL`:
// `?worker` makes Vite bundle the worker on its own and hand back a constructor; none of the
// worker's code joins the page's module graph.
// eslint-disable-next-line @typescript-eslint/no-restricted-imports
import SolverWorker from '../worker/solver.worker.ts?worker&inline';

export function startSolverWorker(): Worker {
  return new SolverWorker();
}
