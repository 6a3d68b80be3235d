/**
 * Hostile inputs at the limits (`npm run bench`, issue 10 §3). Prints, median of 5:
 *  - the app's reader (urlState.scenarioFromJson: JSON.parse + parseScenario + validateProblem) on
 *    files just under LIMITS.maxScenarioBytes (1 MB): unknown fields, a long list of bad keyframes, a
 *    deep nesting, and a plain scenario; the goal is under 200 ms each (the page is blocked meanwhile);
 *  - the CLI (`solve --scenario`) on the 11 MB file with 10^6 unknown fields, refused by its size
 *    before it is read, in-process and as a real process (`tsx src/cli/main.ts`, including start-up);
 *    the goal is well under a second (5.2-6.2 s before the limit).
 * Figures only, nothing asserted.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { run } from '../src/cli/run.ts';
import { LIMITS, lectureScenario } from '../src/core/index.ts';
import { scenarioFromJson } from '../src/ui/urlState.ts';

const median = (xs: number[]): number => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)]!;

function timeMs(f: () => void, samples = 5): number {
  const ts: number[] = [];
  for (let i = 0; i < samples; i++) {
    const t0 = performance.now();
    f();
    ts.push(performance.now() - t0);
  }
  return median(ts);
}

/** The largest text built by `make(n)` that stays within the limit (n found by doubling, then bisection). */
function atLimit(make: (n: number) => string): string {
  let lo = 1;
  let hi = 2;
  while (make(hi).length <= LIMITS.maxScenarioBytes) hi *= 2;
  while (hi - lo > 1) {
    const mid = Math.floor((lo + hi) / 2);
    if (make(mid).length <= LIMITS.maxScenarioBytes) lo = mid;
    else hi = mid;
  }
  return make(lo);
}

const files: Record<string, string> = {
  'unknown fields': atLimit((n) => `{${Array.from({ length: n }, (_, i) => `"f${i}":1`).join(',')}}`),
  'bad keyframes': atLimit((n) =>
    JSON.stringify({ keyframes: Array.from({ length: n }, () => ({ step: -1, position: [1, 2] })) }),
  ),
  'nested lists': atLimit((n) => '['.repeat(n) + ']'.repeat(n)),
  'long name': atLimit((n) => JSON.stringify({ ...lectureScenario(), name: 'x'.repeat(n) })),
  'a real scenario': JSON.stringify(lectureScenario()),
};

console.log(
  `app reader (JSON.parse + validation), files up to ${LIMITS.maxScenarioBytes / 1e6} MB, goal < 200 ms:`,
);
for (const [name, text] of Object.entries(files)) {
  let message = '';
  const ms = timeMs(() => {
    const r = scenarioFromJson(text);
    message = r.ok ? 'ok' : r.message;
  });
  console.log(
    `  ${name.padEnd(16)} ${(text.length / 1e6).toFixed(2)} MB  ${ms.toFixed(1).padStart(7)} ms  message ${message.length} chars`,
  );
}

// The CLI on the 10^6-field file (11 MB).
const dir = mkdtempSync(join(tmpdir(), 'stc-limits-'));
const big = join(dir, 'fields.json');
writeFileSync(big, `{${Array.from({ length: 1e6 }, (_, i) => `"f${i}":1`).join(',')}}`);
const inProcess = timeMs(() =>
  run(['solve', '--scenario', big], {
    stdout: () => undefined,
    stderr: () => undefined,
    readFile: () => {
      throw new Error('read although over the size limit');
    },
    fileSize: () => 11e6,
  }),
);
// The process's start-up alone (tsx compiles the CLI on each start), for comparison.
const h0 = performance.now();
execFileSync(process.execPath, ['node_modules/tsx/dist/cli.mjs', 'src/cli/main.ts', 'help'], {
  stdio: 'ignore',
});
const startupMs = performance.now() - h0;
const t0 = performance.now();
let stderr = '';
try {
  execFileSync(
    process.execPath,
    ['node_modules/tsx/dist/cli.mjs', 'src/cli/main.ts', 'solve', '--scenario', big],
    {
      stdio: ['ignore', 'ignore', 'pipe'],
    },
  );
} catch (e) {
  stderr = String((e as { stderr?: Buffer }).stderr ?? '').trim();
}
const processMs = performance.now() - t0;
console.log(
  `CLI on the 11 MB file with 10^6 unknown fields (goal well under 1 s): in-process ${inProcess.toFixed(2)} ms; ` +
    `as a process ${processMs.toFixed(0)} ms, of which start-up (\`cli help\`) ${startupMs.toFixed(0)} ms: ${stderr}`,
);
