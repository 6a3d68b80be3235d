// Vite configuration: the app is a static page plus one module Web Worker (src/worker). The Plotly
// bundle's text-measurement cache is capped at build time (scripts/plotlyTextCache.ts, issue 10 §5).
import { defineConfig } from 'vite';
import { plotlyTextCachePlugin } from './scripts/plotlyTextCache.ts';

export default defineConfig({
  base: './',
  plugins: [plotlyTextCachePlugin()],
  worker: { format: 'es' },
  build: { target: 'es2022', sourcemap: true, chunkSizeWarningLimit: 5000 },
  server: { strictPort: true },
  preview: { strictPort: true },
});
