// The chart's label spacing (src/ui/labelSpacing.ts, used by views/lessonTraces.ts timestepTrace): a
// timestep number whose box would overlap an already kept one is left out, at the exact pixel
// thresholds of the box estimate (0.6 em per character, 1.2 em high, 2 px gap); the data-to-pixel map is
// the chart's linear one; the targets' labels are obstacles placed beside their rings as Plotly
// places them; equal scales widen a range as Plotly does; and on an arc that moves, then
// stands still from step 10 to 30, the numbers 12 … 30 go while 0 … 10 stay (and between Plotly
// calls the numbers Plotly drew stay, see lessonTraces.ts). Direct labels at arcs' ends (arcEndLabels)
// walk back from a taken end; a line colour becomes text colour at 4.5:1 (theme.ts textColorOn).
import { describe, expect, it } from 'vitest';
import type { Frame } from '../../src/worker/protocol.ts';
import {
  LABEL_GAP_PX,
  TEXT_ONLY_OFFSET_PX,
  arcEndLabels,
  labelAxisMap,
  markerLabelBoxes,
  spacedLabels,
} from '../../src/ui/labelSpacing.ts';
import { COLORS, LESSON_COLORS, contrastRatio, textColorOn } from '../../src/ui/theme.ts';
import { AppStore } from '../../src/ui/store.ts';
import { POINT_MASS_LAYOUT } from '../../src/ui/stateLayout.ts';
import { BLANK_LABEL, timestepTrace } from '../../src/ui/views/lessonTraces.ts';

/** 100 px per metre on both axes, y up: data (x, y) sits at px (100 x, 100 (10 - y)). */
const MAP = { x0: 0, x1: 10, y0: 0, y1: 10, width: 1000, height: 1000 };
const FONT_PX = 10;

describe('spacedLabels', () => {
  it('keeps labels that are apart, and drops one on top of a kept one', () => {
    expect(spacedLabels([1, 2, 3], [1, 1, 1], ['1', '2', '3'], MAP, FONT_PX)).toEqual([0, 1, 2]);
    // Five labels on one point: only the first stays.
    expect(
      spacedLabels([5, 5, 5, 5, 5], [5, 5, 5, 5, 5], ['10', '20', '30', '40', '50'], MAP, FONT_PX),
    ).toEqual([0]);
  });

  it('drops at the box’s exact edges: two characters are 12 px wide and 12 px high (the line box, 1.2 em), plus the 2 px gap', () => {
    expect(LABEL_GAP_PX).toBe(2);
    // Side by side at the same height: overlapping while the distance is below 12 + 2 = 14 px.
    const side = (px: number): number[] =>
      spacedLabels([1, 1 + px / 100], [5, 5], ['10', '20'], MAP, FONT_PX);
    expect(side(13.9)).toEqual([0]);
    expect(side(14.1)).toEqual([0, 1]);
    // The second to the left of the first: the first's box (12 px wide) now is the one in the way.
    expect(spacedLabels([1, 1 - 0.139], [5, 5], ['10', '20'], MAP, FONT_PX)).toEqual([0]);
    expect(spacedLabels([1, 1 - 0.141], [5, 5], ['10', '20'], MAP, FONT_PX)).toEqual([0, 1]);
    // A longer text reaches further left: '100' is 18 px wide, so a label to its left must be more
    // than 18 + 2 = 20 px away.
    expect(spacedLabels([1, 1 - 0.199], [5, 5], ['100', '2'], MAP, FONT_PX)).toEqual([0]);
    expect(spacedLabels([1, 1 - 0.201], [5, 5], ['100', '2'], MAP, FONT_PX)).toEqual([0, 1]);
    // One above the other: overlapping while |dy| is below 12 + 2 = 14 px.
    const above = (px: number): number[] =>
      spacedLabels([1, 1], [5, 5 + px / 100], ['10', '20'], MAP, FONT_PX);
    expect(above(13.9)).toEqual([0]);
    expect(above(14.1)).toEqual([0, 1]);
  });

  it('decides in the given order (a dropped label blocks nothing)', () => {
    // 0 and 1 overlap, 1 and 2 overlap, 0 and 2 are 16 px apart: 1 goes, 2 stays.
    expect(spacedLabels([1, 1.08, 1.16], [5, 5, 5], ['10', '20', '30'], MAP, FONT_PX)).toEqual([0, 2]);
  });

  it('uses the axis ranges and the plot size: the same data apart on a large plot, together on a small one', () => {
    const xs = [0, 1];
    const ys = [0, 0];
    expect(spacedLabels(xs, ys, ['10', '20'], { ...MAP, width: 1000 }, FONT_PX)).toEqual([0, 1]); // 100 px apart
    expect(spacedLabels(xs, ys, ['10', '20'], { ...MAP, width: 100 }, FONT_PX)).toEqual([0]); // 10 px apart
    expect(spacedLabels(xs, ys, ['10', '20'], { ...MAP, x1: 100, width: 1000 }, FONT_PX)).toEqual([0]); // 10 px
  });

  it('drops non-finite points, and keeps every finite label while the plot has no size yet', () => {
    expect(spacedLabels([1, NaN, 3], [1, 1, Infinity], ['a', 'b', 'c'], MAP, FONT_PX)).toEqual([0]);
    expect(spacedLabels([5, 5, NaN], [5, 5, 5], ['a', 'b', 'c'], { ...MAP, width: 0 }, FONT_PX)).toEqual([
      0, 1,
    ]);
  });
});

describe('obstacles: the targets’ labels', () => {
  it('places a marker’s label off it by r / 0.8 + 1 px on the side its position names', () => {
    // A 20 px ring at px (100, 500): off = 10 / 0.8 + 1 = 13.5 px; 'k = 9' is 5 · 0.6 · 10 = 30 px wide.
    const box = (pos: string) => markerLabelBoxes([1], [5], ['k = 9'], [pos], MAP, FONT_PX, 20)[0];
    expect(box('top right')).toEqual({ l: 113.5, r: 143.5, t: 474.5, b: 486.5 });
    expect(box('bottom left')).toEqual({ l: 56.5, r: 86.5, t: 513.5, b: 525.5 });
    expect(box('bottom center')).toEqual({ l: 85, r: 115, t: 513.5, b: 525.5 });
    expect(markerLabelBoxes([NaN], [5], ['k = 9'], ['top right'], MAP, FONT_PX, 20)).toEqual([]);
  });

  it('drops a number whose box would overlap an obstacle, by the same 2 px gap', () => {
    // A number at px (100, 500) takes [88, 100] x [488, 500]; an obstacle just right of it:
    const at = (l: number): number[] =>
      spacedLabels([1], [5], ['10'], MAP, FONT_PX, [{ l, r: l + 30, t: 480, b: 520 }]);
    expect(at(101.9)).toEqual([]);
    expect(at(102.1)).toEqual([0]);
    // Above it: its top is 488, so an obstacle ending at 486.1 px is too close, at 485.9 it is clear.
    const above = (b: number): number[] =>
      spacedLabels([1], [5], ['10'], MAP, FONT_PX, [{ l: 80, r: 120, t: b - 10, b }]);
    expect(above(486.1)).toEqual([]);
    expect(above(485.9)).toEqual([0]);
  });
});

describe('labelAxisMap', () => {
  it('is the view on the plot size, and with equal scales widens the range with fewer metres per pixel', () => {
    const view = { x0: 0, x1: 10, y0: 0, y1: 2 };
    expect(labelAxisMap(view, { width: 500, height: 500 }, false)).toEqual({
      ...view,
      width: 500,
      height: 500,
    });
    // 10 m / 500 px = 0.02 m/px on x, 2 m / 500 px on y: y widens to 10 m about its centre y = 1.
    expect(labelAxisMap(view, { width: 500, height: 500 }, true)).toEqual({
      x0: 0,
      x1: 10,
      y0: -4,
      y1: 6,
      width: 500,
      height: 500,
    });
  });
});

describe('timestepTrace', () => {
  it('numbers every other step of an arc that stands still from step 10 on, without the pile-up', () => {
    const N = 30;
    // The ball moves 1 m right per step until step 10, then stays at (10, 0).
    const trajectory = new Float64Array(4 * (N + 1));
    for (let i = 0; i <= N; i++) trajectory[4 * i] = Math.min(i, 10);
    const store = new AppStore();
    store.frame = { trajectory, layout: POINT_MASS_LAYOUT } as unknown as Frame;
    store.scenario = { ...store.scenario, steps: N };
    // 0 … 12 m on 600 px: 50 px per metre, 100 px per labelled step (every 2nd of 0..30).
    const plot = { x0: 0, x1: 12, y0: -1, y1: 1, width: 600, height: 300 };
    const all = timestepTrace(store) as { text: string[]; x: number[] };
    expect(all.text).toEqual(Array.from({ length: 16 }, (_, k) => String(2 * k)));
    // The numbers written (the trace's other entries are blanks, one entry per labelled step).
    const written = (t: { text: string[]; x: number[] }): { text: string[]; x: number[] } => ({
      text: t.text.filter((s) => s !== BLANK_LABEL),
      x: t.x.filter((_, k) => t.text[k] !== BLANK_LABEL),
    });
    const spaced = timestepTrace(store, { plot, obstacles: [] }) as { text: string[]; x: number[] };
    expect(written(spaced)).toEqual({ text: ['0', '2', '4', '6', '8', '10'], x: [0, 2, 4, 6, 8, 10] });
    // Every labelled step keeps its entry at its point, written or not: the count of text elements
    // stays whatever is written (moves in place rewrite them; a new count needs a whole Plotly call).
    expect(spaced.text).toHaveLength(16);
    expect(spaced.x).toEqual(all.x);
    // Between Plotly calls the numbers Plotly drew stay (the SVG moves in place), even on one spot ...
    const drawn = ['0', '2', '12', '14'];
    const kept = timestepTrace(store, { plot, obstacles: [] }, drawn) as { text: string[]; x: number[] };
    expect(written(kept)).toEqual({ text: drawn, x: [0, 2, 10, 10] });
    expect(kept.text).toHaveLength(16);
    // ... unless one of them is no longer on the arc: then they are spaced afresh.
    const again = timestepTrace(store, { plot, obstacles: [] }, ['0', '31']) as {
      text: string[];
      x: number[];
    };
    expect(again.text).toEqual(spaced.text);
  });

  it('keeps one entry per labelled step on a thinned arc, a blank where two steps share a held state', () => {
    // A thinned trajectory at N = 100 holding steps 0, 3, 50, 97 and 100 only: the labelled steps
    // 0, 5, 10, ..., 100 go to their nearest held steps, several to the same one.
    const N = 100;
    const held = [0, 3, 50, 97, 100];
    const trajectory = new Float64Array(4 * held.length);
    held.forEach((step, k) => (trajectory[4 * k] = step / 10));
    const store = new AppStore();
    store.frame = {
      trajectory,
      layout: POINT_MASS_LAYOUT,
      trajectorySteps: Int32Array.from(held),
    } as unknown as Frame;
    store.scenario = { ...store.scenario, steps: N };
    const t = timestepTrace(store) as { text: string[]; x: number[] };
    // 21 labelled steps, 21 entries; each held step is numbered once, at its first entry.
    expect(t.text).toHaveLength(21);
    expect(t.text.filter((s) => s !== BLANK_LABEL)).toEqual(['0', '3', '50', '97', '100']);
    expect(t.text[0]).toBe('0');
    expect(t.text[1]).toBe('3'); // step 5's nearest held step
    expect(t.text[2]).toBe(BLANK_LABEL); // step 10's nearest is 3 too (or 0): taken
    expect(t.x[2]).toBeCloseTo(t.x[1]!, 12);
  });
});

describe('arcEndLabels: direct labels at the ends of arcs', () => {
  // "it. 3" at 10 px: 5 characters × 6 px = 30 px wide, 12 px high, centred above its point 4.75 px off.
  const TEXT = 'it. 3';
  const line = (y: number): { x: number[]; y: number[] } => ({
    x: [1, 2, 3, 4, 5, 6, 7, 8, 9, 9.5],
    y: Array.from({ length: 10 }, () => y),
  });

  it('writes each label at its arc’s end when that is free, its box centred above the point', () => {
    const r = arcEndLabels([line(2), line(5)], [TEXT, TEXT], MAP, FONT_PX);
    expect(r.index).toEqual([9, 9]);
    // (9.5, 2) m is px (950, 800): the box [935, 965] × [800 − 4.75 − 12, 800 − 4.75].
    expect(r.boxes[0]!.l).toBeCloseTo(935, 12);
    expect(r.boxes[0]!.r).toBeCloseTo(965, 12);
    expect(r.boxes[0]!.b).toBeCloseTo(800 - TEXT_ONLY_OFFSET_PX, 12);
    expect(r.boxes[0]!.t).toBeCloseTo(800 - TEXT_ONLY_OFFSET_PX - 12, 12);
  });

  it('walks back along an arc whose end is taken, first come first placed, and leaves out one with no free place', () => {
    // Two arcs with the same end: the second label steps back to the first point whose box is 2 px
    // clear of the first's (its box spans x 935…965: at 9 m the box is 885…915, clear by 20 px).
    const a = line(2);
    const b = { x: [...a.x], y: [...a.y] };
    const r = arcEndLabels([a, b], [TEXT, TEXT], MAP, FONT_PX);
    expect(r.index).toEqual([9, 8]);
    // Only the end and the 30 % of the points before it are tried (indices 9, 8, 7, 6 of 10, boxes
    // from 935, 885, 785 and 685 px to 30 px right of that): a wall from 600 or 700 px to the right
    // edge leaves no free place, one from 720 px the place at index 6, one from 850 px index 7.
    const wall = { l: 600, r: 1000, t: 0, b: 1000 };
    expect(arcEndLabels([a], [TEXT], MAP, FONT_PX, [wall]).index).toEqual([-1]);
    expect(arcEndLabels([a], [TEXT], MAP, FONT_PX, [{ ...wall, l: 700 }]).index).toEqual([-1]);
    expect(arcEndLabels([a], [TEXT], MAP, FONT_PX, [{ ...wall, l: 720 }]).index).toEqual([6]);
    expect(arcEndLabels([a], [TEXT], MAP, FONT_PX, [{ ...wall, l: 850 }]).index).toEqual([7]);
  });

  it('keeps a label inside the plot area, skips gaps and non-finite ends', () => {
    // An arc ending at the right edge (10 m = 1000 px): the label's box would reach 1015 px.
    const edge = { x: [7, 8, 9, 10], y: [5, 5, 5, 5] };
    expect(arcEndLabels([edge], [TEXT], MAP, FONT_PX).index).toEqual([2]);
    // Ends with a gap and a NaN: the last finite point is the end.
    const gapped = { x: [1, 2, 3, null, Number.NaN], y: [5, 5, 5, null, 5] };
    expect(arcEndLabels([gapped], [TEXT], MAP, FONT_PX).index).toEqual([2]);
    expect(arcEndLabels([{ x: [null], y: [null] }], [TEXT], MAP, FONT_PX).index).toEqual([-1]);
    // Before the chart is laid out (no size) every label goes to its end.
    expect(arcEndLabels([edge, edge], [TEXT, TEXT], { ...MAP, width: 0 }, FONT_PX).index).toEqual([3, 3]);
  });
});

describe('textColorOn: a line colour as readable text', () => {
  it('keeps a colour that holds 4.5:1 and darkens one that does not, in its own hue', () => {
    expect(contrastRatio('#000000', '#ffffff')).toBeCloseTo(21, 12);
    expect(contrastRatio('#ffffff', '#ffffff')).toBeCloseTo(1, 12);
    // The ghosts' blue is 6.4:1 on white: kept.
    expect(contrastRatio(COLORS.ghostLabel, COLORS.paper)).toBeGreaterThan(6.3);
    expect(textColorOn('#1c5bbf', '#ffffff')).toBe('#1c5bbf');
    // Okabe-Ito's orange is 2.25:1 on white; 65 % of it, #966700 (4.96:1), is the first 5 % step at
    // 4.5:1 or more.
    expect(contrastRatio('#e69f00', '#ffffff')).toBeCloseTo(2.2523, 4);
    const dark = textColorOn('#e69f00', '#ffffff');
    expect(dark).toBe('#966700');
    expect(contrastRatio(dark, '#ffffff')).toBeCloseTo(4.9564, 4);
    const step = textColorOn('#e69f00', '#ffffff', contrastRatio(dark, '#ffffff') + 1e-9);
    expect(contrastRatio(step, '#ffffff')).toBeGreaterThan(contrastRatio(dark, '#ffffff'));
    // Every colour of the Trajectories figure becomes readable text.
    for (const c of LESSON_COLORS.iterations)
      expect(contrastRatio(textColorOn(c, '#ffffff'), '#ffffff')).toBeGreaterThanOrEqual(4.5);
  });
});
