// Vite configuration: the app is a static page plus one module Web Worker (src/worker).
import { defineConfig } from 'vite';

export default defineConfig({
  base: './',
  worker: { format: 'es' },
  build: { target: 'es2022', sourcemap: true, chunkSizeWarningLimit: 5000 },
  server: { strictPort: true },
  preview: { strictPort: true },
});
