/**
 * The smoke's hold after a drag, in Node (issue 22: "after the target is dragged and held still, the
 * density's objective falls to within 10 % of what 200 cold L-BFGS iterations reach, within 5 s at
 * n = 64, N = 60"). "Move the puff" (483,840 controls), its target dragged as bench/ui-smoke.bench.ts
 * drags it on the page: a loop of radius 0.1 from (0.68, 0.62) drifting to (0.55, 0.7), held there.
 * Prints, asserting nothing:
 *   1. 200 cold L-BFGS iterations on the held target: the reference, and the iterations,
 *      evaluations and CPU time a cold start needs to come within 10 % of it;
 *   2. the optimizer alone: 15 iterations on the preset's target, 30 drag moves of one iteration each
 *      (Problem.retarget, restart keeping the curvature pairs, as the worker does), then the hold:
 *      iterations, evaluations and CPU time until within 10 %;
 *   3. the worker (solver and inbox on a Node worker thread, bench/solverThread.ts) driven as the page
 *      drives it: a 3 s warm-up, a 3 s drag (a configure when the run has shown progress or 50 ms
 *      after the last, frames acknowledged 16 ms after they arrive), then the hold: when the held
 *      run's first frame came, the wall time and the worker's CPU time until its objective is within
 *      10 %, and the objective after 1, 2, 5 and 10 s. On a loaded machine the CPU time is the figure
 *      that compares (the wall time is the share of the cores the bench got).
 * SOLVER_SETTINGS_JSON overrides the worker's settings for a before/after comparison, e.g. the pacing
 * before the checks waited for their cost and the race started at once and kept its rival:
 * '{"gradientCheckCostFactor":0,"raceProgressFactor":1e300,"raceBehindAfterIterations":1e9}'.
 * `npx tsx bench/smoke-hold.bench.ts` (about a minute and a half on a quiet machine).
 */
import { loadavg } from 'node:os';
import { Worker } from 'node:worker_threads';
import { Problem, createOptimizer, loadSystems, presetById } from '../src/core/index.ts';
import type { Optimizer, Scenario } from '../src/core/index.ts';
import type { Frame, FromWorker, ToWorker } from '../src/worker/protocol.ts';

const COLD_ITERATIONS = 200;
const WITHIN = 1.1;
const START: [number, number] = [0.68, 0.62];
const HELD: [number, number] = [0.55, 0.7];
const RADIUS = 0.1;
const CORE_WARMUP_ITERATIONS = 15;
const CORE_MOVES = 30;
const WARMUP_MS = 3000;
const DRAG_MS = 3000;
const HOLD_MS = Number(process.env.HOLD_MS ?? 15_000);
/** The page's RUN_PROGRESS_WAIT_MS: a drag's next configure waits at most this long for progress. */
const PROGRESS_WAIT_MS = 50;

await loadSystems();
const preset = presetById('smoke-move')!.scenario();
const at = ([x, y]: readonly [number, number]): Scenario => ({
  ...preset,
  keyframes: [{ ...preset.keyframes[0]!, position: [x, y] }],
});
/** The drag's target at u in [0, 1]: the loop of bench/ui-smoke.bench.ts in unit-square coordinates. */
const dragTarget = (u: number): [number, number] => {
  const a = 2 * Math.PI * u;
  return [
    START[0] + RADIUS * Math.sin(a) + u * (HELD[0] - START[0]),
    START[1] + RADIUS * (1 - Math.cos(a)) + u * (HELD[1] - START[1]),
  ];
};
const cpuMs = (): number => {
  const c = process.cpuUsage();
  return (c.user + c.system) / 1000;
};
const e = (v: number): string => v.toExponential(3);

console.log(
  `The smoke's hold: "Move the puff", n = 64, N = 60, per-face forces (483,840 controls), L-BFGS; held at (${HELD.join(', ')}); load average ${loadavg()[0]!.toFixed(1)}`,
);

// 1. The cold reference.
const held = at(HELD);
const coldProblem = new Problem(held);
const cold = createOptimizer(coldProblem, coldProblem.initialControls(), {
  ...held.optimizer,
  maxIterations: COLD_ITERATIONS,
});
const coldAt: { objective: number; evaluations: number; cpu: number }[] = [];
const c0 = cpuMs();
coldAt.push({ objective: cold.objective, evaluations: cold.evaluations, cpu: 0 });
while (cold.step() === null || coldAt.length <= cold.iteration)
  coldAt.push({ objective: cold.objective, evaluations: cold.evaluations, cpu: cpuMs() - c0 });
const reference = cold.objective;
const goal = WITHIN * reference;
const coldReach = coldAt.findIndex((c) => c.objective <= goal);
console.log(
  `1. ${cold.iteration} cold iterations: objective ${e(reference)} (${cold.stopReason}); within 10 % (${e(goal)}) after ${coldReach} iterations, ${coldAt[coldReach]!.evaluations} evaluations, ${(coldAt[coldReach]!.cpu / 1000).toFixed(1)} s CPU (${(coldAt[coldReach]!.cpu / coldReach).toFixed(0)} ms per iteration)`,
);
console.log(
  `   cold objective after 10, 20, 30, 50, 100 iterations: ${[10, 20, 30, 50, 100].map((k) => coldAt[k]!.objective.toExponential(2)).join(', ')}`,
);

// 2. The optimizer alone: warm-up, drag moves, hold.
const problem = new Problem(at(START));
const o: Optimizer = createOptimizer(problem, problem.initialControls(), preset.optimizer);
for (let k = 0; k < CORE_WARMUP_ITERATIONS; k++) o.step();
for (let m = 1; m <= CORE_MOVES; m++) {
  problem.retarget(at(dragTarget(m / CORE_MOVES)));
  o.restart(null, 'curvature');
  o.step();
}
const afterDrag = o.objective;
problem.retarget(held);
o.restart(null, 'curvature');
const heldStart = o.objective;
const e0 = o.evaluations - 1; // the restart's evaluation counts
const h0 = cpuMs();
while (o.objective > goal && o.step() === null);
console.log(
  `2. optimizer: ${CORE_WARMUP_ITERATIONS} iterations, ${CORE_MOVES} drag moves of one iteration (objective ${e(afterDrag)}), held: from ${e(heldStart)} within 10 % after ${o.iteration} iterations, ${o.evaluations - e0} evaluations, ${((cpuMs() - h0) / 1000).toFixed(1)} s CPU${o.objective > goal ? ` (not reached: ${o.stopReason})` : ''}`,
);

// 3. The worker, driven as the page drives it.
const worker = new Worker(new URL('./solverThread.mjs', import.meta.url), { env: process.env });
const frames: { t: number; cpu: number; f: Frame }[] = [];
let runId = 1;
let shownProgress = false;
worker.on('message', (m: FromWorker & { cpuMs: number }) => {
  if (m.type !== 'frame') return;
  frames.push({ t: performance.now(), cpu: m.cpuMs, f: m });
  if (m.runId === runId && m.iteration > 0) shownProgress = true;
  const frameId = m.frameId;
  setTimeout(() => worker.postMessage({ type: 'ack', frameId } satisfies ToWorker), 16);
});
const configure = (s: Scenario, warmStart: 'previous' | null): void => {
  shownProgress = false;
  worker.postMessage({
    type: 'configure',
    runId,
    scenario: s,
    warmStart,
    playing: true,
    speed: 'max',
    sensitivities: null,
  } satisfies ToWorker);
};
const sleep = (ms: number): Promise<void> => new Promise((resolve) => setTimeout(resolve, ms));
configure(at(START), null);
await sleep(WARMUP_MS);
const dragStart = performance.now();
let lastSent = -Infinity;
let moves = 0;
for (;;) {
  const u = Math.min(1, (performance.now() - dragStart) / DRAG_MS);
  if (shownProgress || performance.now() - lastSent >= PROGRESS_WAIT_MS || u >= 1) {
    runId++;
    moves++;
    configure(at(u >= 1 ? HELD : dragTarget(u)), 'previous');
    lastSent = performance.now();
  }
  if (u >= 1) break;
  await sleep(16);
}
const heldRun = runId;
const t0 = performance.now();
await sleep(HOLD_MS);
await worker.terminate();
const heldFrames = frames.filter((x) => x.f.runId === heldRun);
const cpu0 = frames.filter((x) => x.t <= t0).at(-1)?.cpu ?? NaN;
const reached = heldFrames.find((x) => x.f.objective <= goal);
const drawnAt = (s: number): string => {
  let v = NaN;
  for (const x of heldFrames) if (x.t - t0 <= s * 1000) v = x.f.objective;
  return Number.isFinite(v) ? v.toExponential(2) : '–';
};
const first = heldFrames[0];
console.log(
  `3. worker: ${moves} configures in the ${DRAG_MS / 1000} s drag; the held run's first frame after ${first ? ((first.t - t0) / 1000).toFixed(2) : '–'} s (iteration ${first?.f.iteration ?? '–'}, ${first ? e(first.f.objective) : '–'})`,
);
console.log(
  `   within 10 %: ${reached ? `after ${((reached.t - t0) / 1000).toFixed(2)} s, ${((reached.cpu - cpu0) / 1000).toFixed(2)} s of CPU, at the held run's iteration ${reached.f.iteration}` : `not within ${HOLD_MS / 1000} s (last ${heldFrames.length > 0 ? e(heldFrames.at(-1)!.f.objective) : 'none'}, iteration ${heldFrames.at(-1)?.f.iteration ?? '–'})`}   (goal: within 5 s)`,
);
console.log(`   drawn objective after 1, 2, 5, 10 s: ${[1, 2, 5, 10].map(drawnAt).join(', ')}`);
