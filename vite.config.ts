// Vite configuration: the app is a static page plus one module Web Worker (src/worker). The Plotly
// bundle's text-measurement cache is capped at build time (scripts/plotlyTextCache.ts), and the trace
// types and layout components the app never draws are left out of it (scripts/plotlyTrim.ts). The build
// also writes a web app manifest and a service worker that precaches every built asset, so after
// one visit the app opens with the network off and can be installed (src/ui/offline.ts registers it).
// `npm run build:single` builds one self-contained HTML file instead (vite.single.config.ts).
import { defineConfig } from 'vite';
import type { UserConfig } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';
import { plotlyTextCachePlugin } from './scripts/plotlyTextCache.ts';
import { plotlyTrimPlugin } from './scripts/plotlyTrim.ts';
import { testSystemsPlugin } from './scripts/testSystems.ts';

/** What both builds share: the worker's format, the target, the tree-shaking rule of the core. */
export const baseConfig: UserConfig = {
  base: './',
  // testSystemsPlugin(null): the page's and the worker's `virtual:test-systems` import is empty here.
  plugins: [plotlyTextCachePlugin(), plotlyTrimPlugin(), testSystemsPlugin(null)],
  worker: { format: 'es', plugins: () => [testSystemsPlugin(null)] },
  build: {
    target: 'es2022',
    sourcemap: true,
    chunkSizeWarningLimit: 5000,
    // No preload helper: it wraps every dynamic import in the page's own script with a list of the
    // chunk's dependencies to fetch at once, and the page has one entry script and a dozen lazy views;
    // a lazy chunk's shared dependencies are fetched when it imports them instead (one round trip
    // more, after the first paint), and the page's own script keeps within its 60 kB.
    modulePreload: false,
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
};

export default defineConfig({
  ...baseConfig,
  plugins: [
    ...(baseConfig.plugins ?? []),
    VitePWA({
      // The page registers the service worker itself, after its first chart (src/ui/offline.ts): an
      // injected register script would compete with the first paint for the network.
      injectRegister: false,
      // A new build takes over at once (skipWaiting + clientsClaim below); the open page keeps its
      // code until it is reloaded, and a reload gets the new build.
      registerType: 'autoUpdate',
      manifest: {
        name: 'Spacetime Control',
        short_name: 'Spacetime',
        description:
          'Gradient-based control of physical simulations: drag the target, watch the optimizer bend the arc.',
        start_url: './',
        scope: './',
        display: 'standalone',
        background_color: '#ffffff',
        theme_color: '#0f172a',
        icons: [
          { src: 'favicon.svg', sizes: 'any', type: 'image/svg+xml', purpose: 'any' },
          { src: 'icon-192.png', sizes: '192x192', type: 'image/png', purpose: 'any' },
          { src: 'icon-512.png', sizes: '512x512', type: 'image/png', purpose: 'any' },
        ],
      },
      workbox: {
        // Every built file the app can ask for (the lazy views and Plotly too), never the source maps;
        // the plugin adds the manifest itself.
        globPatterns: ['**/*.{js,css,html,svg,png}'],
        globIgnores: ['**/*.map'],
        // Plotly's chunk is over the default 2 MiB limit of one precached file.
        maximumFileSizeToCacheInBytes: 8 * 1024 * 1024,
        // A link with a scenario (?present=1, #scenario=…) opens the cached page too.
        navigateFallback: 'index.html',
        cleanupOutdatedCaches: true,
        // A new service worker takes over at once and controls the page that registered it, so the
        // first visit already leaves the app ready for the network to go.
        skipWaiting: true,
        clientsClaim: true,
      },
    }),
  ],
});
