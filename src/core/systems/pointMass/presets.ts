/**
 * The point mass's presets: the lecture's worked example first (the app's default scenario, the first
 * preset of the default system), then its variations (a step above the stability limit, air drag and
 * wind, god forces through three keyframes, two keyframes that disagree).
 */
import type { Preset, Scenario } from '../../scenarioTypes.ts';

/** The lecture's worked example: dt = 1, g = 9.8, u = (1, 40), target (16, 0) at step 9, GD step 0.01. */
export function lectureScenario(): Scenario {
  return {
    name: 'Lecture example',
    system: 'point-mass',
    steps: 9,
    dt: 1,
    params: { gravity: 9.8, drag: 0, wind: [0, 0] },
    start: { position: [0, 0], velocity: [1, 40] },
    controls: 'initial-velocity',
    effort: 0,
    keyframes: [{ step: 9, position: [16, 0], velocity: null, weight: 1 }],
    optimizer: { method: 'gd', stepSize: 0.01, momentum: 0.9, maxIterations: 1000 },
    gradient: 'forward',
  };
}

/** The point mass's presets; the lecture comes first (the app's default scenario). */
export const POINT_MASS_PRESETS: readonly Preset[] = [
  { id: 'lecture', label: 'Lecture example', scenario: lectureScenario },
  {
    id: 'unstable',
    label: 'Lecture, step 0.02 (above the stability limit 1/81)',
    scenario: () => ({
      ...lectureScenario(),
      name: 'Unstable step',
      optimizer: { ...lectureScenario().optimizer, stepSize: 0.02 },
    }),
  },
  {
    id: 'drag',
    label: 'Air drag and head wind',
    scenario: () => ({
      ...lectureScenario(),
      name: 'Air drag and head wind',
      steps: 40,
      dt: 0.25,
      params: { gravity: 9.8, drag: 0.02, wind: [-5, 0] },
      start: { position: [0, 0], velocity: [10, 25] },
      keyframes: [{ step: 20, position: [40, 0], velocity: null, weight: 1 }],
      optimizer: { method: 'gd-line-search', stepSize: 0.01, momentum: 0.9, maxIterations: 1000 },
      gradient: 'auto',
    }),
  },
  {
    id: 'god-forces',
    label: 'God forces through three keyframes',
    scenario: () => ({
      ...lectureScenario(),
      name: 'God forces through three keyframes',
      steps: 60,
      dt: 0.1,
      start: { position: [0, 0], velocity: [5, 10] },
      controls: 'both',
      effort: 0.0005,
      keyframes: [
        { step: 20, position: [8, 12], velocity: null, weight: 1 },
        { step: 40, position: [20, 4], velocity: null, weight: 1 },
        { step: 60, position: [30, 10], velocity: [0, 0], weight: 1 },
      ],
      optimizer: { method: 'gauss-newton', stepSize: 0.01, momentum: 0.9, maxIterations: 200 },
      gradient: 'auto',
    }),
  },
  {
    id: 'compromise',
    label: 'Two keyframes that disagree (compromise)',
    scenario: () => ({
      ...lectureScenario(),
      name: 'Two keyframes that disagree',
      keyframes: [
        { step: 9, position: [16, 0], velocity: null, weight: 1 },
        { step: 9, position: [20, 10], velocity: null, weight: 1 },
      ],
      optimizer: { method: 'gd', stepSize: 0.005, momentum: 0.9, maxIterations: 1000 },
    }),
  },
];
