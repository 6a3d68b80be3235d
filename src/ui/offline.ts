/**
 * Offline use: registers the service worker the build writes (vite.config.ts, `vite-plugin-pwa`),
 * which precaches every built file, so after one visit the app opens with the network off and can be
 * installed as an app. It registers once the page has loaded and the browser is idle, so the
 * precache never competes with the first chart for the network. Not in development (Vite serves
 * modules, there is no service worker), not from `file://` (the single-file build needs none, and a
 * page on disk cannot register one), and quietly not where the browser refuses: offline use is a
 * bonus, the app works the same without it.
 */
export function registerOfflineCache(): void {
  if (!import.meta.env.PROD || location.protocol === 'file:' || !('serviceWorker' in navigator)) return;
  const register = (): void => {
    navigator.serviceWorker.register('./sw.js', { scope: './' }).catch(() => undefined);
  };
  const whenIdle = (): void => {
    if ('requestIdleCallback' in window) window.requestIdleCallback(register, { timeout: 5000 });
    else setTimeout(register, 1000);
  };
  if (document.readyState === 'complete') whenIdle();
  else window.addEventListener('load', whenIdle, { once: true });
}
