/**
 * The smoke's presets: a puff of smoke steered by wind into a target density image at the last step.
 * "DiffTaichi's task" is DiffTaichi's smoke example in this app's terms (110 × 110 cells, 100 steps,
 * the initial velocity field as the controls, 6 Jacobi sweeps for the pressure), so the two can be
 * compared; the others use per-face forces on the default 64 × 64 grid over 60 steps of 1/60 s.
 */
import type { Keyframe, Preset, Scenario } from '../../scenarioTypes.ts';
import { smokeParams } from './params.ts';

interface SmokeSetup {
  name: string;
  steps?: number;
  params?: Partial<Record<string, number | string>>;
  start: [number, number];
  controls?: Scenario['controls'];
  effort?: number;
  keyframes: Keyframe[];
  maxIterations?: number;
}

/** A smoke scenario: dt = 1 / N (one second), L-BFGS, the adjoint. */
export function smokeScenario(o: SmokeSetup): Scenario {
  const steps = o.steps ?? 60;
  return {
    name: o.name,
    system: 'smoke',
    steps,
    dt: 1 / steps,
    params: { ...smokeParams(o.params) } as Scenario['params'],
    start: { position: o.start, velocity: [0, 0] },
    controls: o.controls ?? 'forces',
    effort: o.effort ?? 1e-7,
    keyframes: o.keyframes,
    optimizer: { method: 'lbfgs', stepSize: 1000, momentum: 0.9, maxIterations: o.maxIterations ?? 200 },
    gradient: 'adjoint',
  };
}

const target = (step: number, position: [number, number], shape: string): Keyframe => ({
  step,
  position,
  velocity: null,
  weight: 1,
  shape,
});

export const SMOKE_PRESETS: readonly Preset[] = [
  {
    id: 'smoke-move',
    label: 'Smoke: move the puff',
    scenario: () =>
      smokeScenario({
        name: 'Move the puff',
        // Blurred: the target does not overlap the start, and unblurred it would not pull.
        params: { blur: 0.08 },
        start: [0.3, 0.35],
        keyframes: [target(60, [0.68, 0.62], 'puff')],
      }),
  },
  {
    id: 'smoke-ring',
    label: 'Smoke: puff to ring',
    scenario: () =>
      smokeScenario({
        name: 'Puff to ring',
        start: [0.5, 0.5],
        keyframes: [target(60, [0.5, 0.5], 'ring')],
      }),
  },
  {
    id: 'smoke-split',
    label: 'Smoke: split in two',
    scenario: () =>
      smokeScenario({
        name: 'Split in two',
        start: [0.5, 0.5],
        keyframes: [target(60, [0.5, 0.5], 'two-puffs')],
      }),
  },
  {
    id: 'smoke-letter',
    label: 'Smoke: form a letter',
    scenario: () =>
      smokeScenario({
        name: 'Form a letter',
        start: [0.5, 0.5],
        keyframes: [target(60, [0.5, 0.5], 'letter-A')],
      }),
  },
  {
    id: 'smoke-difftaichi',
    label: "Smoke: DiffTaichi's task (initial velocity, 110 × 110, 6 Jacobi sweeps)",
    scenario: () =>
      smokeScenario({
        name: "DiffTaichi's task",
        steps: 100,
        params: { cells: 110, projection: 'jacobi', jacobiSweeps: 6 },
        start: [0.5, 0.5],
        controls: 'initial-velocity',
        effort: 0,
        keyframes: [target(100, [0.5, 0.5], 'letter-T')],
        maxIterations: 150,
      }),
  },
];
