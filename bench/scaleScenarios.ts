// The scenarios the UI benchmarks at scale share (bench/ui-scale.bench.ts, ui-profile.bench.ts,
// ui-longtasks.bench.ts): the point mass over N steps with per-step forces and the rope of issue 12.
import { lectureScenario, ropeAtScaleScenario } from '../src/core/index.ts';
import type { Scenario } from '../src/core/index.ts';

/**
 * The lecture's point mass over `steps` steps of dt = 10 s / steps with per-step forces ('both'
 * controls: 2·steps + 2 of them), an effort term, the adjoint and line search, two keyframes.
 */
export function pointsAtScaleScenario(steps = 100_000): Scenario {
  return {
    ...lectureScenario(),
    name: `Scale: ${steps.toLocaleString('en')} steps of god forces`,
    steps,
    dt: 10 / steps,
    controls: 'both',
    effort: 1e-4,
    gradient: 'auto',
    keyframes: [
      { step: steps / 2, position: [5, 5], velocity: null, weight: 1 },
      { step: steps, position: [10, 0], velocity: null, weight: 1 },
    ],
    optimizer: { method: 'gd-line-search', stepSize: 0.01, momentum: 0.9, maxIterations: 1_000_000 },
  };
}

/** The rope of issue 12's browser goal (rope.ts ropeAtScaleScenario): M = 32, N = 1,000, god forces. */
export const ropeScenario: Scenario = ropeAtScaleScenario();

/**
 * The bouncing ball at N = 100,000 of issue 19's hostile user: it settles into about 11,500 contacts
 * on the floor and the ledge (tests/e2e/bounce-scale.spec.ts draws at most 128 of them).
 */
export const bounceAtScaleScenario = {
  version: 2,
  system: 'bounce',
  steps: 100_000,
  dt: 0.05,
  params: { ledge: 'on', ledgeHeight: 1.5, ledgeLeft: 8, ledgeWidth: 6 },
  start: { position: [0, 4], velocity: [4, 0] },
  keyframes: [{ step: 100_000, position: [11, 1.9], velocity: null, weight: 1 }],
  optimizer: { method: 'gauss-newton', stepSize: 0.01, momentum: 0.9, maxIterations: 200 },
  gradient: 'auto',
} as const;
