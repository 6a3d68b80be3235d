// The test build with test-only systems (`npx vite build -c vite.test-systems.config.ts` →
// dist-test-systems/index.html): the single-file build (vite.single.config.ts, opened with file://,
// no server) whose `virtual:test-systems` module registers the made-up systems of
// tests/e2e/fixtures/testSystems.ts in the page and in the worker. Never deployed: the app's builds
// resolve that module to nothing (scripts/testSystems.ts). tests/e2e/testSystems.spec.ts opens it.
import { defineConfig } from 'vite';
import single from './vite.single.config.ts';
import { testSystemsPlugin } from './scripts/testSystems.ts';

export const TEST_SYSTEMS_OUT_DIR = 'dist-test-systems';

const ENTRY = 'tests/e2e/fixtures/testSystems.ts';
const isTestSystemsPlugin = (p: unknown): boolean =>
  typeof p === 'object' && p !== null && 'name' in p && p.name === 'spacetime:test-systems';

export default defineConfig({
  ...single,
  // This build's plugin first (enforce 'pre' as well), the app's empty one removed.
  plugins: [testSystemsPlugin(ENTRY), ...(single.plugins ?? []).filter((p) => !isTestSystemsPlugin(p))],
  worker: { ...single.worker, plugins: () => [testSystemsPlugin(ENTRY)] },
  build: { ...single.build, outDir: TEST_SYSTEMS_OUT_DIR },
});
