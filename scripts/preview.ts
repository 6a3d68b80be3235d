// Serves the built app (dist/) with `vite preview` on a free loopback port for the benchmarks and
// the screenshot script, and waits until it answers. One place, so the three scripts agree.
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';

async function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const addr = s.address();
      const port = typeof addr === 'object' && addr ? addr.port : 0;
      s.close(() => resolve(port));
    });
  });
}

/** Starts `vite preview` of the build folder (PW_DIST, default dist/) and resolves once it serves; `stop()` ends it. */
export async function startPreview(timeoutMs = 30_000): Promise<{ url: string; stop(): void }> {
  const port = await freePort();
  const url = `http://127.0.0.1:${port}/`;
  // node on vite.js directly (an npx wrapper would outlive a kill); --bypass-lock: another preview
  // of this project (a test run, a developer's) may hold Vite's per-project lock.
  const server = spawn(
    process.execPath,
    [
      'node_modules/vite/bin/vite.js',
      'preview',
      '--host',
      '127.0.0.1',
      '--port',
      String(port),
      '--strictPort',
      '--bypass-lock',
      // PW_DIST: a checkout's own build folder (as for the browser tests), dist/ by default.
      '--outDir',
      process.env.PW_DIST ?? 'dist',
    ],
    { stdio: ['ignore', 'ignore', 'inherit'] },
  );
  const stop = (): void => void server.kill();
  const end = Date.now() + timeoutMs;
  for (;;) {
    try {
      if ((await fetch(url)).ok) return { url, stop };
    } catch {
      // not up yet
    }
    if (Date.now() > end) {
      stop();
      throw new Error(`vite preview did not answer at ${url}`);
    }
    await new Promise((r) => setTimeout(r, 100));
  }
}
