/**
 * Benchmark of the loss landscape (`npm run bench`, after the core's). Prints figures, asserts nothing.
 *
 * For the lecture (N = 9, 61 x 61 grid), the lecture's throw at N = 100,000 (two controls, 14 x 14) and
 * per-step forces at N = 100,000 (200,002 controls, a 14 x 14 slice): the grid's model steps (goal:
 * at most 2e7), its whole cost in ms, the longest single chunk in ms (the worker computes a grid a few
 * points at a time between the optimizer's slices, so this is the longest the iteration stream can wait for
 * it; goal: about the solver's 8 ms slice or less), and the contour tracing time.
 */
import type { Scenario } from '../src/core/index.ts';
import {
  LANDSCAPE_MAX_STEPS,
  Problem,
  controlPlane,
  isolines,
  landscapePoints,
  landscapeRows,
  landscapeSide,
  lectureScenario,
  logLevels,
  sliceDirections,
} from '../src/core/index.ts';
import type { LandscapePlane } from '../src/core/index.ts';

function longScenario(controls: Scenario['controls']): Scenario {
  const s = lectureScenario();
  s.steps = 100_000;
  s.dt = 1e-4;
  s.controls = controls;
  s.gradient = controls === 'initial-velocity' ? 'forward' : 'adjoint';
  s.keyframes = [{ step: 100_000, position: [16, 0], velocity: null, weight: 1 }];
  return s;
}

interface Figures {
  side: number;
  steps: number;
  totalMs: number;
  longestMs: number;
  contourMs: number;
  lines: number;
}

/** One grid computed as the worker does (in chunks), timed. */
function once(scenario: Scenario): Figures {
  const p = new Problem(scenario);
  const side = landscapeSide(p.steps);
  const u = p.initialControls();
  let plane: LandscapePlane;
  if (p.nu === 2) plane = controlPlane();
  else {
    const g = new Float64Array(p.nu);
    p.valueAndGradient(u, g);
    plane = { origin: u, d1: new Float64Array(p.nu), d2: new Float64Array(p.nu) };
    sliceDirections(null, null, g, plane.d1, plane.d2);
  }
  const grid =
    p.nu === 2
      ? { a0: u[0]! - 1, a1: u[0]! + 1, b0: u[1]! - 1, b1: u[1]! + 1, side }
      : { a0: -1, a1: 1, b0: -1, b1: 1, side };
  const out = new Float64Array(side * side);
  const scratch = new Float64Array(p.nu);
  // Warm-up row, then the whole grid point by point, as the worker does.
  landscapeRows(p, plane, grid, out, scratch, 0, 1);
  let steps = 0;
  let longest = 0;
  const t0 = performance.now();
  const chunk = Math.max(1, Math.floor(2000 / p.steps));
  for (let k = 0; k < side * side; k += chunk) {
    const r0 = performance.now();
    steps += landscapePoints(p, plane, grid, out, scratch, k, Math.min(side * side, k + chunk));
    longest = Math.max(longest, performance.now() - r0);
  }
  const total = performance.now() - t0;
  const logs = Array.from(out, (v) => Math.log10(Math.max(v, 1e-300)));
  const c0 = performance.now();
  let lines = 0;
  for (const level of logLevels(Math.min(...logs), Math.max(...logs)))
    lines += isolines(logs, side, side, level).starts.length - 1;
  const contourMs = performance.now() - c0;
  return { side, steps, totalMs: total, longestMs: longest, contourMs, lines };
}

const median = (xs: number[]): number => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)]!;

/** Median (and least) figures of REPEATS grids (the first, with the JIT's warm-up, is left out); on a
 * shared machine the least is the closer to the code's own cost. */
const REPEATS = 5;
function run(label: string, scenario: Scenario): void {
  once(scenario);
  const f: Figures[] = [];
  for (let r = 0; r < REPEATS; r++) f.push(once(scenario));
  const m = (k: keyof Figures): number => median(f.map((x) => x[k]));
  const lo = (k: keyof Figures): number => Math.min(...f.map((x) => x[k]));
  console.log(
    `${label.padEnd(48)} grid ${m('side')} x ${m('side')}  ${m('steps').toExponential(2)} steps (goal <= ${LANDSCAPE_MAX_STEPS.toExponential(0)})  ` +
      `${m('totalMs').toFixed(1)} ms in all, longest chunk ${m('longestMs').toFixed(2)} ms (min ${lo('longestMs').toFixed(2)}), contours ${m('contourMs').toFixed(2)} ms (min ${lo('contourMs').toFixed(2)}) (${m('lines')} lines)`,
  );
}

console.log(
  `Loss landscape (src/core/landscape.ts), medians of ${REPEATS} grids, each computed in chunks of about 2,000 model steps:`,
);
run('lecture, N = 9, 2 controls', lectureScenario());
run('lecture throw, N = 100,000, 2 controls', longScenario('initial-velocity'));
run('per-step forces, N = 100,000, 200,002 controls', longScenario('both'));
