/**
 * Finds a Chromium for the browser tests, so `npm test` works on any machine (issue 9 §3). Looked for,
 * in this order:
 *   1. $CHROMIUM_PATH (an explicit choice wins);
 *   2. Playwright's own download cache ($PLAYWRIGHT_BROWSERS_PATH or ~/.cache/ms-playwright), newest first;
 *   3. /usr/bin/chromium (Debian's package);
 *   4. `chromium-browser`, then `google-chrome`, on the PATH.
 * Run as a script (`tsx scripts/find-browser.ts`, the first step of `npm test`): prints the browser
 * found; when there is none and it runs as root on a machine with apt, installs Debian's `chromium`
 * (about 20 s) and says so; otherwise stops with exit code 1 and one line saying what to run.
 * playwright.config.ts calls `findBrowser()` for its executablePath, so both agree.
 */
import { accessSync, constants, existsSync, readdirSync } from 'node:fs';
import { homedir } from 'node:os';
import { delimiter, join } from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

/** Where a candidate came from, for the message. */
export interface FoundBrowser {
  path: string;
  source: string;
}

const isExecutable = (path: string): boolean => {
  try {
    accessSync(path, constants.X_OK);
    return true;
  } catch {
    return false;
  }
};

/** Executables inside Playwright's cache folder, newest revision first (chromium-1234/chrome-linux64/chrome). */
function playwrightCache(): string[] {
  const root = process.env.PLAYWRIGHT_BROWSERS_PATH || join(homedir(), '.cache', 'ms-playwright');
  if (!existsSync(root)) return [];
  const revision = (dir: string): number => Number(dir.split('-').pop()) || 0;
  const dirs = readdirSync(root)
    .filter((d) => d.startsWith('chromium'))
    .sort((a, b) => revision(b) - revision(a));
  const inside = [
    ['chrome-linux64', 'chrome'],
    ['chrome-linux', 'chrome'],
    ['chrome-linux', 'headless_shell'],
    ['chrome-headless-shell-linux64', 'chrome-headless-shell'],
    ['chrome-mac', 'Chromium.app', 'Contents', 'MacOS', 'Chromium'],
  ];
  return dirs.flatMap((d) => inside.map((parts) => join(root, d, ...parts)));
}

/** The first `name` on the PATH, or null. */
function onPath(name: string): string | null {
  for (const dir of (process.env.PATH ?? '').split(delimiter)) {
    if (dir === '') continue;
    const p = join(dir, name);
    if (isExecutable(p)) return p;
  }
  return null;
}

/** The browser to use, or null when none is installed. Looks only; installs nothing. */
export function findBrowser(): FoundBrowser | null {
  const explicit = process.env.CHROMIUM_PATH;
  if (explicit) return isExecutable(explicit) ? { path: explicit, source: '$CHROMIUM_PATH' } : null;
  for (const p of playwrightCache()) if (isExecutable(p)) return { path: p, source: "Playwright's cache" };
  if (isExecutable('/usr/bin/chromium')) return { path: '/usr/bin/chromium', source: "Debian's chromium" };
  for (const name of ['chromium-browser', 'google-chrome']) {
    const p = onPath(name);
    if (p) return { path: p, source: name };
  }
  return null;
}

const LOOKED_AT = "$CHROMIUM_PATH, Playwright's cache, /usr/bin/chromium, chromium-browser, google-chrome";

function main(): number {
  const explicit = process.env.CHROMIUM_PATH;
  if (explicit && !isExecutable(explicit)) {
    console.error(`find-browser: CHROMIUM_PATH=${explicit} is not an executable file; fix it or unset it.`);
    return 1;
  }
  let found = findBrowser();
  const root = typeof process.getuid === 'function' && process.getuid() === 0;
  if (!found && root && onPath('apt-get')) {
    console.log(
      `find-browser: no Chromium found (looked at ${LOOKED_AT}); installing Debian's chromium with apt-get (about 20 s)`,
    );
    const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
    const update = spawnSync('apt-get', ['update', '-qq'], { stdio: 'inherit', env });
    const install =
      update.status === 0
        ? spawnSync('apt-get', ['install', '-y', '-qq', 'chromium'], {
            stdio: ['ignore', 'ignore', 'inherit'],
            env,
          })
        : update;
    if (install.status !== 0) {
      console.error(
        'find-browser: apt-get could not install chromium; install a Chromium and set CHROMIUM_PATH to it.',
      );
      return 1;
    }
    found = findBrowser();
  }
  if (!found) {
    console.error(
      `find-browser: no Chromium for the browser tests (looked at ${LOOKED_AT}): run \`sudo apt-get install -y chromium\`, or set CHROMIUM_PATH=/path/to/chrome, then npm test again.`,
    );
    return 1;
  }
  console.log(`find-browser: ${found.path} (${found.source})`);
  return 0;
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) process.exitCode = main();
