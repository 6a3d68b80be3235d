// Playwright configuration: browser tests in the Chromium that scripts/find-browser.ts finds
// ($CHROMIUM_PATH, Playwright's cache, Debian's /usr/bin/chromium, chromium-browser, google-chrome;
// `npm test` runs that script first, which installs Debian's when it can), against the built app
// served by `vite preview`.
import { defineConfig } from '@playwright/test';
import { findBrowser } from './scripts/find-browser.ts';

export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

// PW_PORT and PW_DIST let two checkouts or developers run the browser tests side by side
// (build with `vite build --outDir $PW_DIST`); CI uses the defaults.
const PORT = Number(process.env.PW_PORT ?? 4173);
const DIST = process.env.PW_DIST ?? 'dist';

export default defineConfig({
  testDir: 'tests/e2e',
  workers: 1,
  retries: 0,
  timeout: 60_000,
  reporter: [['list']],
  use: {
    baseURL: `http://127.0.0.1:${PORT}/`,
    launchOptions: { executablePath: findBrowser()?.path ?? '/usr/bin/chromium', args: CHROMIUM_ARGS },
    viewport: { width: 1400, height: 900 },
    // The app registers a service worker for offline use (src/ui/offline.ts); the suite blocks it so
    // every test talks to the server it started, except tests/e2e/offline.spec.ts, which allows it.
    serviceWorkers: 'block',
  },
  webServer: {
    // --bypass-lock: Vite 8 holds a per-project lock, so a second preview of the same project (a
    // developer's, or the UI benchmark's) would otherwise stop the test server from starting.
    command: `node node_modules/vite/bin/vite.js preview --host 127.0.0.1 --port ${PORT} --strictPort --bypass-lock --outDir ${DIST}`,
    url: `http://127.0.0.1:${PORT}/`,
    reuseExistingServer: false,
    timeout: 60_000,
  },
});
