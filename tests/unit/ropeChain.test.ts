/**
 * The pure helpers the app draws a rope with (src/ui/bodyChain.ts): the chain of every body at a
 * timestep read through the layout, the timestep the slider shows, the ghost timesteps and the
 * played timestep, on a real rope trajectory from the core.
 */
import { describe, expect, test } from 'vitest';
import { Problem, presetById } from '../../src/core/index.ts';
import { chainAt, ghostTimesteps, isChain, playedTimestep, shownTimestep } from '../../src/ui/bodyChain.ts';

describe('the rope chain in the app', () => {
  test('chainAt reads every particle at a timestep through the layout (hand mode: nx = 4 M + 2)', () => {
    const s = presetById('rope-whip')!.scenario();
    const p = new Problem(s);
    p.value(p.initialControls());
    const layout = { nx: p.model.nx, bodies: [...p.model.bodies] };
    expect(isChain(layout)).toBe(true);
    expect(isChain({ nx: 4, bodies: [{ name: 'ball', x: 0, y: 1, vx: 2, vy: 3 }] })).toBe(false);
    const c = chainAt(p.x, layout, 120);
    expect(c.x).toHaveLength(16);
    // At rest the rope hangs straight down from the hand at the origin, the tip at -4.534 m.
    expect(c.x.every((v) => Math.abs(v) < 1e-12)).toBe(true);
    expect(c.y[0]).toBe(0);
    expect(c.y[15]).toBeCloseTo(-4.534, 12);
    expect(chainAt(p.x, layout, 121)).toEqual({ x: [], y: [] });
    expect(chainAt(p.x, layout, -1)).toEqual({ x: [], y: [] });
  });

  test('the shown timestep: the chosen one clamped, else the first keyframe, else N', () => {
    expect(shownTimestep(null, 120, [{ step: 80 }])).toBe(80);
    expect(shownTimestep(null, 120, [])).toBe(120);
    expect(shownTimestep(500, 120, [{ step: 80 }])).toBe(120);
    expect(shownTimestep(-3, 120, [])).toBe(0);
    expect(shownTimestep(12.4, 120, [])).toBe(12);
  });

  test('ghost timesteps spread over 0..N without the shown one; playing runs at one step per dt', () => {
    expect(ghostTimesteps(120, 5, 60)).toEqual([0, 30, 90, 120]);
    expect(ghostTimesteps(3, 5, 0)).toEqual([1, 2, 3]);
    expect(ghostTimesteps(0, 5, 0)).toEqual([]);
    expect(playedTimestep(10, 250, 0.01, 120)).toBe(35);
    expect(playedTimestep(10, 5000, 0.01, 120)).toBe(120);
  });
});
