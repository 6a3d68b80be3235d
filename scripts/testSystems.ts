// Test-only systems in the browser: the page (src/ui/main.ts) and the solver worker
// (src/worker/solver.worker.ts) each import `virtual:test-systems` first. This Vite plugin resolves it.
// In the app's builds (vite.config.ts, vite.single.config.ts) it is an empty module: nothing ships.
// In the test build (vite.test-systems.config.ts) it is a module under tests/ that registers made-up
// systems (registerSystem) in both the page and the worker before either reads the registry, so a
// browser test can pick one from the system menu. docs/architecture.md, "Test-only systems".
import { resolve } from 'node:path';
import type { Plugin } from 'vite';

export const TEST_SYSTEMS_ID = 'virtual:test-systems';
const RESOLVED = '\0virtual:test-systems';

/** The plugin: `entry` null for the app (an empty module), else the registering module's path. */
export function testSystemsPlugin(entry: string | null): Plugin {
  return {
    name: 'spacetime:test-systems',
    enforce: 'pre',
    resolveId(id) {
      if (id !== TEST_SYSTEMS_ID) return null;
      return entry === null ? RESOLVED : resolve(import.meta.dirname, '..', entry);
    },
    load(id) {
      return id === RESOLVED ? 'export {};\n' : null;
    },
  };
}
