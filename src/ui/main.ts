/**
 * Entry point of the browser app: loads the styles, starts the controller (which starts the solver
 * worker and the views), exposes the test and benchmark hook `window.__stc`, and registers the
 * offline cache (offline.ts).
 */
import './style.css';
import { App } from './app.ts';
import type { DebugHook } from './app.ts';
import { registerOfflineCache } from './offline.ts';

declare global {
  interface Window {
    __stc?: DebugHook & { app: App };
  }
}

const app = new App();
window.__stc = { ...app.debugHook(), app };
registerOfflineCache();
