/**
 * The browser suite under load (issue 10 §7: "the whole suite passes 5 times in a row while two
 * CPU-bound processes run beside it"), as one command: `npm run test:e2e:load` (after a build; set
 * RUNS, default 5, and BUSY, default 2). It starts BUSY busy-loop processes, runs the whole Playwright
 * suite RUNS times in a row against the build in $PW_DIST (default dist), stops at the first red run,
 * and prints one line per run (passed, failed, minutes, load average) and the verdict. The busy loops
 * are killed however it ends.
 *
 * Why busy loops and not `stress`: they need nothing installed, and two of them keep both cores of a
 * CI machine at 100 % as a second test run would, which is the load the suite must stand.
 */
import { spawn, spawnSync } from 'node:child_process';
import type { ChildProcess } from 'node:child_process';
import { loadavg } from 'node:os';

const RUNS = Number(process.env.RUNS ?? 5);
const BUSY = Number(process.env.BUSY ?? 2);

const busy: ChildProcess[] = [];
const stopBusy = (): void => {
  for (const p of busy) p.kill('SIGKILL');
  busy.length = 0;
};
process.on('exit', stopBusy);
process.on('SIGINT', () => process.exit(130));
process.on('SIGTERM', () => process.exit(143));

for (let i = 0; i < BUSY; i++) busy.push(spawn(process.execPath, ['-e', 'for (;;) {}'], { stdio: 'ignore' }));

const load = (): string =>
  loadavg()
    .map((v) => v.toFixed(1))
    .join(', ');

let green = 0;
for (let run = 1; run <= RUNS; run++) {
  const t0 = Date.now();
  const startLoad = load();
  const r = spawnSync('npx', ['playwright', 'test', '--reporter=line'], {
    encoding: 'utf8',
    stdio: ['ignore', 'pipe', 'inherit'],
    maxBuffer: 64 * 1024 * 1024,
  });
  const out = r.stdout ?? '';
  const passed = /(\d+) passed/.exec(out)?.[1] ?? '0';
  const failed = /(\d+) failed/.exec(out)?.[1] ?? '0';
  const flaky = /(\d+) flaky/.exec(out)?.[1] ?? '0';
  const minutes = ((Date.now() - t0) / 60_000).toFixed(1);
  console.log(
    `run ${run}/${RUNS}: ${passed} passed, ${failed} failed, ${flaky} flaky in ${minutes} min ` +
      `(load average at start ${startLoad}, at end ${load()}; ${BUSY} busy loops beside it)`,
  );
  if (r.status !== 0) {
    // The failing tests' own lines, so the log says what broke without a second run.
    for (const line of out.split('\n')) if (/✘|\d+\) |Error:/.test(line)) console.log(`  ${line.trim()}`);
    break;
  }
  green++;
}
stopBusy();
console.log(`${green} of ${RUNS} runs green in a row`);
process.exit(green === RUNS ? 0 : 1);
