// Vite configuration: the app is a static page plus one module Web Worker (src/worker). The Plotly
// bundle's text-measurement cache is capped at build time (scripts/plotlyTextCache.ts, issue 10 §5).
import { defineConfig } from 'vite';
import { plotlyTextCachePlugin } from './scripts/plotlyTextCache.ts';

export default defineConfig({
  base: './',
  plugins: [plotlyTextCachePlugin()],
  worker: { format: 'es' },
  build: {
    target: 'es2022',
    sourcemap: true,
    chunkSizeWarningLimit: 5000,
    // Every browser the es2022 target runs supports <link rel=modulepreload> or ignores it harmlessly
    // (the page has one entry script): the polyfill would only add to the page's own script.
    modulePreload: { polyfill: false },
    rolldownOptions: {
      // src/core is pure (no DOM, no globals, nothing done on import: the project's first rule), so the
      // bundler may drop or move any of its modules that a chunk does not use. Without this a core class
      // that `extends Error` counts as a side effect and keeps its module, and everything it imports
      // (the Problem and its solvers), in the page's own script although only a lazy chunk uses it.
      treeshake: { moduleSideEffects: [{ test: /[\\/]src[\\/]core[\\/]/, sideEffects: false }] },
    },
  },
  server: { strictPort: true },
  preview: { strictPort: true },
});
