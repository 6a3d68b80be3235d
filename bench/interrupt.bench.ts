/**
 * How late a newer run gets in while the solver is inside long work (`npm run bench`). Prints
 * figures, asserts nothing.
 *
 * The worker handles a message only between two tasks of its event loop, and its slices end between
 * iterations: a `configure` (a drag move's new run id) that arrives during an iteration waits for that
 * iteration, every evaluation of its line search included, before the new run starts (docs/
 * architecture.md, "Why one evaluation cannot be interrupted"). This bench drives the real solver
 * (createSolver, the real clock and scheduler, acks like the page's) on the largest sizes LIMITS
 * accepts and sends a retargeting `configure` at spread-out moments of a running optimization, then
 * reports the time from the moment the message was due to the new run's first frame:
 *   latency = what is left of the iteration in progress + the new run's first evaluation + its frame.
 * Each case prints the median and worst latency over its samples beside the mean evaluation time
 * and the most evaluations one iteration made, so the worst case can be read off: the longest
 * iteration (a line search of up to 30 trials and its steepest-descent retry) plus one evaluation.
 */
import type { Scenario } from '../src/core/index.ts';
import { LIMITS, Problem, createOptimizer, presetById, runSize, validateProblem } from '../src/core/index.ts';
import { loadSystems } from '../src/core/systems/index.ts';
import type { FromWorker } from '../src/worker/protocol.ts';
import { createSolver } from '../src/worker/solver.ts';

await loadSystems();

const SAMPLES = 8;
/** Iterations of the core alone over which the most evaluations per iteration is counted. */
const ITERATIONS_COUNTED = 8;

interface Case {
  label: string;
  scenario: Scenario;
  /** The dragged keyframe's new position for sample i (a retarget: the same problem shape). */
  moved(i: number): [number, number];
}

/** The preset at `particles` particles, with N the most steps LIMITS.maxEvaluationStates accepts. */
function atLimit(id: string, particles: number, method: Scenario['optimizer']['method']): Scenario {
  const s = presetById(id)!.scenario();
  s.params = { ...s.params, particles };
  s.steps = 100;
  const nx = runSize(s).evaluationStates / (s.steps + 1);
  s.steps = Math.floor(LIMITS.maxEvaluationStates / nx) - 1;
  // The keyframes at the same fractions of the run.
  s.keyframes = s.keyframes.map((k, i, all) => ({
    ...k,
    step: Math.round(((i + 1) / all.length) * s.steps),
  }));
  s.optimizer = { ...s.optimizer, method, maxIterations: 1_000_000 };
  const errors = validateProblem(s);
  if (errors.length > 0) throw new Error(`${id}: ${JSON.stringify(errors)}`);
  return s;
}

const whip = (method: Scenario['optimizer']['method']): Case => {
  const scenario = atLimit('rope-whip', 16, method);
  const k = scenario.keyframes[0]!;
  return {
    label: `rope whip, M = 16, N = ${scenario.steps.toLocaleString('en-US')}, hand controls, ${method}`,
    scenario,
    moved: (i) => [k.position[0] - 0.02 * (i + 1), k.position[1] + 0.01 * (i + 1)],
  };
};

const CASES: Case[] = [whip('lbfgs'), whip('gauss-newton')];

interface Sample {
  latencyMs: number;
}

/** Resolves after `ms` on the event loop (late when the solver holds the thread meanwhile). */
const sleep = (ms: number): Promise<void> => new Promise((resolve) => setTimeout(resolve, ms));

async function measure(c: Case): Promise<void> {
  let solver: ReturnType<typeof createSolver> | null = null;
  let firstFrameOf = new Map<number, number>();
  let evaluationMs = 0;
  const port = {
    postMessage(m: FromWorker): void {
      if (m.type !== 'frame') return;
      const t = performance.now();
      if (!firstFrameOf.has(m.runId)) firstFrameOf.set(m.runId, t);
      evaluationMs = m.evaluationMs;
      // Ack like the page, on a later task.
      setImmediate(() => solver?.handle({ type: 'ack', frameId: m.frameId }));
    },
  };
  solver = createSolver(port);
  const configure = (runId: number, scenario: Scenario): void =>
    solver!.handle({
      type: 'configure',
      runId,
      scenario,
      warmStart: runId === 1 ? null : 'previous',
      playing: true,
      speed: 'max',
      sensitivities: null,
    });
  configure(1, c.scenario);
  // Let the run get going (its first iterations, the stability estimate and checks) before sampling.
  while (!firstFrameOf.has(1)) await sleep(5);
  await sleep(2000);
  const samples: Sample[] = [];
  for (let i = 0; i < SAMPLES; i++) {
    const runId = i + 2;
    // A due time spread over an iteration: the message lands early, midway or late in one.
    const wait = 150 + ((i * 137) % 400);
    const due = performance.now() + wait;
    await sleep(wait);
    const scenario: Scenario = {
      ...c.scenario,
      keyframes: c.scenario.keyframes.map((k, j) => (j === 0 ? { ...k, position: c.moved(i) } : k)),
    };
    configure(runId, scenario);
    while (!firstFrameOf.has(runId)) await sleep(1);
    samples.push({ latencyMs: firstFrameOf.get(runId)! - due });
  }
  solver.dispose();
  solver = null;
  firstFrameOf = new Map();
  // The same run's first iterations in the core alone: the most evaluations one iteration made.
  const problem = new Problem(c.scenario);
  const o = createOptimizer(problem, problem.initialControls(), c.scenario.optimizer);
  let maxEvaluationsPerIteration = 0;
  for (let k = 0; k < ITERATIONS_COUNTED && o.stopReason === null; k++) {
    const before = o.evaluations;
    o.step();
    maxEvaluationsPerIteration = Math.max(maxEvaluationsPerIteration, o.evaluations - before);
  }
  const ls = samples.map((s) => s.latencyMs).sort((a, b) => a - b);
  console.log(
    `${c.label}: configure due -> the new run's first frame, median ${ls[Math.floor(ls.length / 2)]!.toFixed(0)} ms, ` +
      `worst ${ls[ls.length - 1]!.toFixed(0)} ms over ${SAMPLES}; one evaluation ${evaluationMs.toFixed(0)} ms, ` +
      `at most ${maxEvaluationsPerIteration} evaluations in one of its first ${ITERATIONS_COUNTED} iterations`,
  );
}

console.log(
  `latest run wins, at LIMITS.maxEvaluationStates = ${LIMITS.maxEvaluationStates.toLocaleString('en-US')} states per evaluation:`,
);
for (const c of CASES) await measure(c);
