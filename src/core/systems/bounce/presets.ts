/**
 * The bouncing ball's presets (BOUNCE.presets), listed in the app's preset menu and the CLI's
 * `--preset` after the point mass's. Each converges with the optimizer it names
 * and has the number of bounces it is named for (tests/unit/bouncePresets.test.ts):
 *
 * - Bank shot: thrown from 4 m up, the ball must bounce once off the floor to reach a target just
 *   above the top of the ledge (a block on the floor, 1.5 m high over x = 8..14) at t = 2 s.
 * - Two bounces: a target 1 m up at x = 12 at t = 3 s, reached after two floor bounces.
 * - Egg into a cup (Popović et al. 2000, "Interactive manipulation of rigid body simulations"): the
 *   cup is the 0.8 m gap between the ledge's right side (x = 4.2) and the right wall (x = 5), 1.2 m
 *   deep (the ledge's top); the egg is thrown over the ledge at the wall, bounces off it once above
 *   the rim and must arrive at the target inside the cup from above (the keyframe's velocity points
 *   straight down); small god forces and the initial velocity are free. The cup is only surfaces the
 *   ball already has (bounceCup names the gap), so no contact physics is new.
 */
import type { Preset, Scenario } from '../../scenarioTypes.ts';

/** The bouncing ball's parameter values with the defaults of the table (BOUNCE_PARAMS), for presets. */
function bounceParams(over: Scenario['params']): Scenario['params'] {
  return {
    gravity: 9.8,
    drag: 0,
    wind: [0, 0],
    contact: 'toi',
    restitution: 0.8,
    friction: 0,
    floor: 0,
    walls: 'none',
    leftWall: -5,
    rightWall: 40,
    ledge: 'off',
    ledgeHeight: 4,
    ledgeLeft: 20,
    ledgeWidth: 8,
    ...over,
  };
}

export function bankShotScenario(): Scenario {
  return {
    name: 'Bank shot',
    system: 'bounce',
    steps: 40,
    dt: 0.05,
    params: bounceParams({ ledge: 'on', ledgeHeight: 1.5, ledgeLeft: 8, ledgeWidth: 6 }),
    start: { position: [0, 4], velocity: [4, 0] },
    controls: 'initial-velocity',
    effort: 0,
    keyframes: [{ step: 40, position: [11, 1.9], velocity: null, weight: 1 }],
    optimizer: { method: 'gauss-newton', stepSize: 0.01, momentum: 0.9, maxIterations: 200 },
    gradient: 'auto',
  };
}

export function twoBouncesScenario(): Scenario {
  return {
    name: 'Two bounces',
    system: 'bounce',
    steps: 60,
    dt: 0.05,
    params: bounceParams({}),
    start: { position: [0, 1], velocity: [3, 2] },
    controls: 'initial-velocity',
    effort: 0,
    keyframes: [{ step: 60, position: [12, 1], velocity: null, weight: 1 }],
    optimizer: { method: 'gauss-newton', stepSize: 0.01, momentum: 0.9, maxIterations: 200 },
    gradient: 'auto',
  };
}

export function eggCupScenario(): Scenario {
  return {
    name: 'Egg into a cup',
    system: 'bounce',
    steps: 22,
    dt: 0.05,
    params: bounceParams({
      restitution: 0.2,
      walls: 'right',
      rightWall: 5,
      ledge: 'on',
      ledgeHeight: 1.2,
      ledgeLeft: 3.2,
      ledgeWidth: 1,
    }),
    start: { position: [0, 2], velocity: [6, 4] },
    controls: 'both',
    effort: 0.0002,
    keyframes: [{ step: 22, position: [4.6, 0.8], velocity: [0, -6], weight: 1 }],
    optimizer: { method: 'gauss-newton', stepSize: 0.01, momentum: 0.9, maxIterations: 200 },
    gradient: 'auto',
  };
}

export const BOUNCE_PRESETS: readonly Preset[] = [
  { id: 'bank-shot', label: 'Bouncing ball: bank shot onto the ledge', scenario: bankShotScenario },
  { id: 'two-bounces', label: 'Bouncing ball: two bounces', scenario: twoBouncesScenario },
  {
    id: 'egg-cup',
    label: 'Bouncing ball: egg into a cup (off the wall, from above)',
    scenario: eggCupScenario,
  },
];
