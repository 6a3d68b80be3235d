/**
 * The main chart's update plan (src/ui/figureDiff.ts) and the in-place path geometry
 * (src/ui/plotlyInPlace.ts): which Plotly call a new figure needs, and the pixel path of a polyline.
 */
import { describe, expect, test } from 'vitest';
import { planFigureUpdate } from '../../src/ui/figureDiff.ts';
import type { TraceLike } from '../../src/ui/figureDiff.ts';
import { polylinePath } from '../../src/ui/plotlyInPlace.ts';

const arc = (x: number[], y: number[]): TraceLike => ({
  type: 'scatter',
  name: 'arc',
  mode: 'lines+markers',
  x,
  y,
  marker: { color: '#000', size: 8 },
});
const start: TraceLike = { type: 'scatter', name: 'start', x: [0], y: [0], marker: { size: 12 } };

describe('planFigureUpdate', () => {
  test('react for the first draw, a changed layout and a changed trace list', () => {
    const f = [start, arc([0, 1], [0, 1])];
    expect(planFigureUpdate(null, f, false)).toEqual({ kind: 'react' });
    expect(planFigureUpdate(f, f, true)).toEqual({ kind: 'react' });
    expect(planFigureUpdate(f, [...f, start], false)).toEqual({ kind: 'react' });
    expect(planFigureUpdate(f, [f[1]!, f[0]!], false)).toEqual({ kind: 'react' });
  });

  test('none when only new objects with equal values come', () => {
    const before = [start, arc([0, 1], [0, 1])];
    const after = [{ ...start, marker: { size: 12 } }, arc([0, 1], [0, 1])];
    expect(planFigureUpdate(before, after, false)).toEqual({ kind: 'none' });
  });

  test('restyle of only the traces whose arrays or plain values changed, every changed attribute once', () => {
    const velocity: TraceLike = {
      type: 'scatter',
      name: 'velocity',
      x: [0, 1],
      y: [0, 1],
      hovertemplate: 'a',
    };
    const before = [start, arc([0, 1], [0, 1]), velocity];
    const after = [start, arc([0, 2], [0, 1]), { ...velocity, y: [0, 3], hovertemplate: 'b' }];
    expect(planFigureUpdate(before, after, false)).toEqual({
      kind: 'restyle',
      indices: [1, 2],
      update: {
        x: [
          [0, 2],
          [0, 1],
        ],
        y: [
          [0, 1],
          [0, 3],
        ],
        // The arc has no hovertemplate: undefined, which restyle leaves as it is.
        hovertemplate: [undefined, 'b'],
      },
    });
  });

  test('react when a nested object or the set of attributes changed; Plotly’s uid is ignored', () => {
    const before = [arc([0, 1], [0, 1])];
    expect(
      planFigureUpdate(before, [{ ...arc([0, 1], [0, 1]), marker: { color: '#f00', size: 8 } }], false),
    ).toEqual({
      kind: 'react',
    });
    expect(planFigureUpdate(before, [{ ...arc([0, 1], [0, 1]), opacity: 0.5 }], false)).toEqual({
      kind: 'react',
    });
    const withUid = [{ ...arc([0, 1], [0, 1]), uid: 'abc' }];
    expect(planFigureUpdate(withUid, [arc([0, 1], [0, 1])], false)).toEqual({ kind: 'none' });
  });

  test('gaps (null) compare as values: a gap that moves is a change', () => {
    const before = [arc([0, null as unknown as number, 2], [0, 1, 2])];
    expect(planFigureUpdate(before, [arc([0, null as unknown as number, 2], [0, 1, 2])], false).kind).toBe(
      'none',
    );
    expect(planFigureUpdate(before, [arc([0, 1, null as unknown as number], [0, 1, 2])], false).kind).toBe(
      'restyle',
    );
  });
});

describe('polylinePath', () => {
  const m = { x0: -10, x1: 10, y0: 0, y1: 5, width: 400, height: 100 };
  test('maps data to plot-area pixels: px = (x - x0) / (x1 - x0) * width, py = (y1 - y) / (y1 - y0) * height', () => {
    // (-10, 5) -> (0, 0); (0, 2.5) -> (200, 50); (10, 0) -> (400, 100); 1/3 m -> 206.67 px (two decimals).
    expect(polylinePath([-10, 0, 10, 1 / 3], [5, 2.5, 0, 0], m)).toBe('M0,0L200,50L400,100L206.67,100');
  });
  test('a gap (null or non-finite) starts a new subpath', () => {
    expect(polylinePath([-10, null, 0, 10, NaN, 10], [5, null, 2.5, 0, 1, 5], m)).toBe(
      'M0,0M200,50L400,100M400,0',
    );
  });
});
