// The bouncing ball's scene (BOUNCE.scene: the surfaces its parameters declare, as geometry) and the
// surfaces view's pure parts (src/ui/views/surfaces.ts, sceneTraces.ts): the traces drawn for a scene (regions reaching
// past the view, one marker per bounce), and the readout's bounce summary.
import { describe, expect, test } from 'vitest';
import type { Contact, ParamValues } from '../../src/core/system.ts';
import { BOUNCE } from '../../src/core/systems/bounce/bounce.ts';
import { bounceSummary, sceneOf, surfacePoints } from '../../src/ui/views/surfaces.ts';
import { bounceTrace, surfaceTraces } from '../../src/ui/views/sceneTraces.ts';

const scene = (params: ParamValues) => BOUNCE.scene!(params);

const bounceParams = {
  gravity: 9.8,
  drag: 0,
  wind: [0, 0] as [number, number],
  contact: 'toi',
  restitution: 0.8,
  friction: 0,
  floor: -1,
  walls: 'right',
  leftWall: -5,
  rightWall: 30,
  ledge: 'on',
  ledgeHeight: 2,
  ledgeLeft: 8,
  ledgeWidth: 4,
};

const contact = (step: number, surface: string, x: number, y: number): Contact => ({
  step,
  fraction: 0.25,
  body: 0,
  surface,
  x,
  y,
});

describe('surface geometry', () => {
  test('the bouncing ball: the floor, the walls it has, the ledge span', () => {
    const g = scene(bounceParams);
    // floor, right wall, the ledge block (standing on the floor)
    expect(g.solids.map((r) => r.x)).toEqual([
      [-Infinity, Infinity, Infinity, -Infinity, -Infinity],
      [30, 30, Infinity, Infinity, 30],
      [8, 12, 12, 8, 8],
    ]);
    expect(g.solids[2]!.y).toEqual([-1, -1, 2, 2, -1]);
    expect(g.segments.filter((e) => e.style === 'top')).toEqual([
      { x0: 8, y0: 2, x1: 12, y1: 2, style: 'top', name: 'ledge', label: 'ledge top, y = 2 m' },
    ]);
    expect(surfacePoints(g, 3)).toEqual([
      [3, -1],
      [8, 2],
      [12, 2],
    ]);
    const both = scene({ ...bounceParams, walls: 'both', ledge: 'off' });
    expect(both.solids.map((r) => r.x[0])).toEqual([-Infinity, -5, 30]);
    expect(both.segments.some((e) => e.style === 'top')).toBe(false);
  });

  test('a gap between the ledge and a wall at most twice as wide as deep is a named cup', () => {
    // The ledge spans x = 8..12 up to y = 2 over the floor at y = -1 (3 m deep): a wall at 14 makes a
    // 2 m cup, one at 18 a 6 m cup (the widest), one at 18.5 none; a left wall at 5 a cup on that side.
    const cupAt = (over: ParamValues) => scene({ ...bounceParams, ...over }).places ?? [];
    expect(cupAt({ rightWall: 14 })).toEqual([
      {
        name: 'cup',
        label: 'cup between the ledge and the right wall, 2 m wide and 3 m deep',
        x: [12, 12, 14, 14],
        y: [2, -1, -1, 2],
        at: [12, 2],
        textPosition: 'top left',
      },
    ]);
    expect(cupAt({ rightWall: 18 }).length).toBe(1);
    expect(cupAt({ rightWall: 18.5 })).toEqual([]);
    expect(cupAt({ rightWall: 11 })).toEqual([]); // the wall cuts into the ledge: no gap
    expect(cupAt({ walls: 'left', leftWall: 5 })).toEqual([
      expect.objectContaining({ x: [5, 5, 8, 8], at: [8, 2], textPosition: 'top right' }),
    ]);
    expect(cupAt({ rightWall: 14, ledge: 'off' })).toEqual([]);
    expect(cupAt({})).toEqual([]); // the bank shot's kind of scene: the wall far off
    // Drawn: the outline (hover: its size) and its name, at the chart's font.
    const traces = surfaceTraces(
      scene({ ...bounceParams, rightWall: 14 }),
      { x0: 0, x1: 20, y0: -2, y1: 8 },
      2,
    );
    const outline = traces.find((t) => t.name === 'cup') as {
      x: number[];
      y: number[];
      hovertemplate: string;
    };
    expect(outline.x).toEqual([12, 12, 14, 14]);
    expect(outline.hovertemplate).toBe(
      'cup between the ledge and the right wall, 2 m wide and 3 m deep<extra></extra>',
    );
    const label = traces.find((t) => t.name === 'cup label') as { text: string[]; x: number[]; y: number[] };
    expect(label).toMatchObject({ text: ['cup'], x: [12], y: [2] });
  });

  test('the legend names the solids the scene has, and only those', () => {
    expect(scene(bounceParams).legend).toBe('floor, right wall and ledge');
    expect(scene({ ...bounceParams, walls: 'both' }).legend).toBe('floor, walls and ledge');
    expect(scene({ ...bounceParams, walls: 'none', ledge: 'off' }).legend).toBe('floor');
    expect(scene({ ...bounceParams, walls: 'left', ledge: 'off' }).legend).toBe('floor and left wall');
    const surfaces = surfaceTraces(
      scene({ ...bounceParams, walls: 'none' }),
      { x0: 0, x1: 1, y0: 0, y1: 1 },
      2,
    ).find((t) => t.name === 'surfaces') as { meta?: unknown };
    expect(surfaces.meta).toBe('floor and ledge');
  });

  test('the point mass has no scene, and gets no surface traces', () => {
    const g = sceneOf({ system: 'point-mass', params: { gravity: 9.8, drag: 0, wind: [0, 0] } });
    expect(g).toEqual({ solids: [], segments: [], keepInView: [] });
    expect(surfaceTraces(g, { x0: 0, x1: 1, y0: 0, y1: 1 }, 2)).toEqual([]);
  });
});

describe('traces', () => {
  const view = { x0: 0, x1: 20, y0: -2, y1: 8 };
  const traces = [
    ...surfaceTraces(scene(bounceParams), view, 2),
    bounceTrace([contact(14, 'floor', 5.5, -1), contact(31, 'ledge', 10, 2)], 12),
  ];
  const byName = (name: string) =>
    traces.find((t) => t.name === name) as { x: (number | null)[]; y: (number | null)[] };

  test('the floor region spans a view width beyond each side, the wall reaches past the top, the ledge is a block', () => {
    const floor = byName('surfaces');
    const xs = floor.x.filter((v): v is number => v !== null);
    expect(Math.min(...xs)).toBe(-20);
    expect(Math.max(...xs)).toBe(40);
    expect(floor.y.slice(0, 5)).toEqual([-1, -1, -12, -12, -1]);
    const edges = byName('surface edges');
    // floor, right wall, then the ledge block's two sides (from the floor up to its top)
    expect(edges.x).toEqual([-20, 40, null, 30, 30, null, 8, 8, null, 12, 12, null]);
    expect(edges.y).toEqual([-1, -1, null, -12, 18, null, -1, 2, null, -1, 2, null]);
  });

  test('the ledge is its span, and each bounce is one marker where it happened', () => {
    expect(byName('ledge').x).toEqual([8, 12]);
    expect(byName('ledge').y).toEqual([2, 2]);
    expect(byName('bounces').x).toEqual([5.5, 10]);
    expect(byName('bounces').y).toEqual([-1, 2]);
  });
});

describe('bounce summary', () => {
  test('none, a few listed, many counted', () => {
    expect(bounceSummary([])).toBe('none');
    expect(bounceSummary([contact(14, 'floor', 0, 0)])).toBe('1 (floor at step 14)');
    const many = [1, 2, 3, 4, 5].map((s) => contact(s, 'floor', 0, 0));
    expect(bounceSummary(many)).toBe('5 (floor at step 1, floor at step 2, floor at step 3, … 2 more)');
  });

  test('a step that hit the contacts-per-step cap is said', () => {
    const capped: Contact = { ...contact(0, 'left wall', -0.05, 4.97), capped: true };
    expect(bounceSummary([contact(0, 'right wall', 0.05, 5), capped])).toBe(
      '2 (right wall at step 0, left wall at step 0); the cap of contacts per step was reached in step 0: the ball was stopped at its last contact (left wall at step 0) for the rest of the step instead of passing through a surface',
    );
  });
});
