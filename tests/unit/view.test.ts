// Contracts of the main chart's view (src/ui/view.ts) and of the link's launch options
// (src/ui/urlState.ts): the default view fits the lecture's arc with the padding on each axis (no
// spike), equal scales are the option, every target stays inside (while dragging too), blown-up
// numbers never reach the bounds, and the hysteresis keeps a view the content still fills.
import { describe, expect, it } from 'vitest';
import { lectureScenario, Problem, simulate } from '../../src/core/index.ts';
import type { Box, LabelPosition, ViewOptions } from '../../src/ui/view.ts';
import {
  addGhostBox,
  addPoint,
  contains,
  emptyBox,
  fitView,
  nextView,
  TARGET_MARGIN,
  labelsInside,
  targetLabels,
  trajectoryBox,
} from '../../src/ui/view.ts';
import { POINT_MASS_LAYOUT as PM } from '../../src/ui/stateLayout.ts';
import { launchOptions, scenarioFromHash, withLaunchParam, hashOf } from '../../src/ui/urlState.ts';

const FREE: ViewOptions = { padding: 0.12, minExtent: 1, minAspect: 0.1, shrinkBelow: 0.35, equal: false };
const EQUAL: ViewOptions = { ...FREE, equal: true };

/** The lecture's initial-guess arc (u = (1, 40), dt = 1, g = 9.8, N = 9), x_i at 4i. */
function lectureArc(): Float64Array {
  const p = new Problem(lectureScenario());
  simulate(p, Float64Array.from([1, 40]));
  return Float64Array.from(p.x);
}

const box = (x0: number, x1: number, y0: number, y1: number): Box => ({ x0, x1, y0, y1 });

describe('fitView', () => {
  it('fits the lecture arc and target with 12% padding on each axis (the arc fills the plot)', () => {
    const traj = lectureArc();
    // y_i = 40 i − 9.8 i(i−1)/2: top y_5 = 102, y_9 = 7.2; x_i = i.
    const b = trajectoryBox(traj, PM);
    expect(b.x0).toBe(0);
    expect(b.x1).toBe(9);
    expect(b.y0).toBe(0);
    expect(b.y1).toBeCloseTo(102, 12);
    const content = addPoint({ ...b }, 16, 0); // the target (16, 0)
    const v = fitView(content, FREE);
    expect(v.x0).toBeCloseTo(-0.12 * 16, 12);
    expect(v.x1).toBeCloseTo(16 + 0.12 * 16, 12);
    expect(v.y0).toBeCloseTo(-0.12 * 102, 12);
    expect(v.y1).toBeCloseTo(102 * 1.12, 12);
    // The content spans 1/1.24 of the view on both axes: no empty margins beside a thin spike.
    expect(16 / (v.x1 - v.x0)).toBeCloseTo(1 / 1.24, 12);
    expect(102 / (v.y1 - v.y0)).toBeCloseTo(1 / 1.24, 12);
  });

  it('gives a flat arc at least a tenth of its length in height, and a point a 1 m scale', () => {
    const v = fitView(box(0, 100, 0, 0.001), FREE);
    expect(v.y1 - v.y0).toBeCloseTo(10 * 1.24, 9);
    const p = fitView(box(3, 3, 4, 4), FREE);
    expect([p.x0, p.x1, p.y0, p.y1]).toEqual([3 - 0.62, 3 + 0.62, 4 - 0.62, 4 + 0.62]);
  });
});

describe('addGhostBox', () => {
  it('keeps a ghost near the content, leaves out one that would squash it (god forces’ iteration 0 at y = −110 m)', () => {
    // The converged god-forces arc: 60 m wide, about 12 m tall; iteration 0 fell to −110 m.
    const content = (): Box => ({ x0: 0, x1: 60, y0: -1, y1: 11 });
    const near: Box = { x0: 0, x1: 58, y0: -3, y1: 13 };
    const far: Box = { x0: 0, x1: 30, y0: -110, y1: 14 };
    expect(addGhostBox(content(), near, 1.5, 1)).toEqual({ x0: 0, x1: 60, y0: -3, y1: 13 });
    expect(addGhostBox(content(), far, 1.5, 1)).toEqual(content());
    // Growth is measured against the content without ghosts: two ghosts cannot stretch it in turn.
    const b = content();
    const base = { ...b };
    addGhostBox(b, { x0: 0, x1: 60, y0: -6, y1: 11 }, 1.5, 1, base);
    addGhostBox(b, { x0: 0, x1: 60, y0: -12, y1: 11 }, 1.5, 1, base);
    expect(b).toEqual({ x0: 0, x1: 60, y0: -6, y1: 11 });
  });
});

describe('nextView', () => {
  const content = box(0, 16, 0, 101.2);
  const targets = box(16, 16, 0, 0);

  it('keeps a view the content still fills, refits one it no longer fills', () => {
    const v = fitView(content, FREE);
    expect(nextView({ previous: v, content, targets, dragging: false }, FREE)).toBe(v);
    // The arc converged to something a fifth of the height: refit (free scales judge each axis).
    const small = box(0, 16, 0, 15);
    const w = nextView({ previous: v, content: small, targets, dragging: false }, FREE);
    expect(w).not.toBe(v);
    expect(w.y1).toBeCloseTo(15 * 1.12, 9);
  });

  it('with equal scales judges the better-filled axis against the ranges Plotly shows', () => {
    const v = fitView(content, EQUAL);
    // Plotly widened x to the plot's aspect: x spans 300 m on screen, y stays as fitted.
    const shown = { ...v, x0: -142, x1: 158 };
    expect(nextView({ previous: v, content, targets, dragging: false, shown }, EQUAL)).toBe(v);
  });

  it('refits when the content leaves the view', () => {
    const v = fitView(content, FREE);
    const out = box(0, 40, 0, 101.2);
    const w = nextView({ previous: v, content: out, targets, dragging: false }, FREE);
    expect(contains(w, out)).toBe(true);
  });

  it('is frozen while dragging, but grows so a target dragged past the edge stays inside', () => {
    const v = fitView(content, FREE);
    const near = box(15, 15, 5, 5);
    expect(nextView({ previous: v, content, targets: near, dragging: true }, FREE)).toBe(v);
    const past = box(40, 40, -30, -30);
    const w = nextView({ previous: v, content, targets: past, dragging: true }, FREE);
    expect(contains(w, past, TARGET_MARGIN)).toBe(true);
    // It only grows: the part of the old view is still shown (the pointer's surroundings stay).
    expect(contains(w, v)).toBe(true);
  });

  it('ignores blown-up numbers: the drag preset at dt = 1, c = 0.5 keeps its target in view', () => {
    // An unstable drag simulation overflows: the worker sends ±Number.MAX_VALUE, and NaN may appear.
    const traj = new Float64Array(4 * 6);
    const xs = [0, 3, 40, 1e9, Number.MAX_VALUE, NaN];
    const ys = [0, 8, -60, -1e13, -Number.MAX_VALUE, Infinity];
    xs.forEach((x, i) => {
      traj[4 * i] = x;
      traj[4 * i + 1] = ys[i]!;
    });
    const b = trajectoryBox(traj, PM);
    // 1e9 m is drawable (≤ 1e12) but its y, −1e13, is not: that point is left out whole.
    expect(b).toEqual({ x0: 0, x1: 40, y0: -60, y1: 8 });
    const t = box(20, 20, 5, 5);
    const all = addPoint({ ...b }, 20, 5);
    const v = nextView({ previous: null, content: all, targets: t, dragging: false }, FREE);
    expect(Object.values(v).every(Number.isFinite)).toBe(true);
    expect(contains(v, t, TARGET_MARGIN)).toBe(true);
  });

  it('falls back to the targets when the content spans more than doubles can pad', () => {
    const huge = box(-1e308, 1e308, 0, 1);
    const t = box(1, 2, 3, 4);
    const v = nextView({ previous: null, content: huge, targets: t, dragging: false }, FREE);
    expect(Object.values(v).every(Number.isFinite)).toBe(true);
    expect(contains(v, t)).toBe(true);
    expect(nextView({ previous: box(NaN, 1, 0, 1), content: t, targets: t, dragging: true }, FREE)).toEqual(
      fitView(t, FREE),
    );
  });

  it('an empty box adds nothing', () => {
    expect(contains(box(0, 1, 0, 1), emptyBox())).toBe(true);
  });
});

describe('labelsInside', () => {
  const margin = { l: 68, r: 44 };
  it('turns a label at the right edge to the left of its target (the tour at 1024: k = 9 was cut)', () => {
    // "k = 9" at 18 px reaches 10 + 0.6 · 18 · 5 = 64 px right of its target: at x = 230 of a 236 px
    // plot it would end 58 px past the plot, 14 px past the 44 px margin.
    const p = labelsInside(
      ['top right', 'bottom right'],
      ['k = 9', 'k = 3'],
      [230, 100],
      236,
      margin,
      18,
      20,
    );
    expect(p).toEqual(['top left', 'bottom right']);
  });
  it('turns a label at the left edge to the right, and keeps one that fits', () => {
    // "k = 12" at 13 px reaches 10 + 0.6 · 13 · 6 = 56.8 px: from x = 4 past a 48 px left margin.
    const p = labelsInside(
      ['top left', 'top right'],
      ['k = 12', 'k = 4'],
      [4, 260],
      400,
      { l: 48, r: 40 },
      13,
      20,
    );
    expect(p).toEqual(['top right', 'top right']);
  });
  it('returns the same list when nothing turns, and leaves a label with no room on either side', () => {
    const same: LabelPosition[] = ['top right'];
    expect(labelsInside(same, ['k = 9'], [10], 400, margin, 18, 20)).toBe(same);
    const wide = labelsInside(same, ['k = 9 · #1 · pinned and far too long'], [50], 100, margin, 18, 20);
    expect(wide).toBe(same);
  });
});

describe('targetLabels', () => {
  it('tells two keyframes at one step apart and puts their labels on different sides', () => {
    const l = targetLabels([{ step: 9 }, { step: 5, pinned: true }, { step: 9 }]);
    expect(l.text).toEqual(['k = 9 · #1', 'k = 5 · pinned', 'k = 9 · #3']);
    expect(l.position).toEqual(['top right', 'top right', 'bottom right']);
  });
  it('keeps the plain label for a step of its own', () => {
    expect(targetLabels([{ step: 9 }]).text).toEqual(['k = 9']);
  });
  it('puts the labels of keyframes at one place (the rope hang: four steps) on different sides', () => {
    const at = (step: number, x: number): { step: number; position: [number, number] } => ({
      step,
      position: [x, -2],
    });
    const l = targetLabels([at(50, 1), at(100, 1), at(150, 3), at(200, 1), at(250, 1), at(300, 1)]);
    expect(l.text).toEqual(['k = 50', 'k = 100', 'k = 150', 'k = 200', 'k = 250', 'k = 300']);
    // The one at x = 3 has the first side; the five at x = 1 cycle through the four sides.
    expect(l.position).toEqual([
      'top right',
      'bottom right',
      'top right',
      'top left',
      'bottom left',
      'top right',
    ]);
  });
});

describe('launch options in the link', () => {
  it('reads present=1 and play=0 from the query and after the scenario in the hash', () => {
    expect(launchOptions('?present=1&play=0', '')).toEqual({ present: true, play: false });
    expect(launchOptions('', '#scenario=%7B%7D&present=1')).toEqual({ present: true, play: null });
    expect(launchOptions('?play=1', '')).toEqual({ present: false, play: true });
    expect(launchOptions('?present=maybe&play=later', '')).toEqual({ present: false, play: null });
  });

  it('keeps saved #scenario= links working, with launch parameters after them too', () => {
    const s = lectureScenario();
    s.params.gravity = 9.81;
    const hash = hashOf(s);
    const plain = scenarioFromHash(hash);
    const withParams = scenarioFromHash(`${hash}&present=1&play=0`);
    expect(plain?.ok && plain.scenario.params.gravity).toBe(9.81);
    expect(withParams?.ok && withParams.scenario.params.gravity).toBe(9.81);
  });

  it('sets and removes a query parameter and keeps the hash', () => {
    const href = 'http://127.0.0.1:4201/?play=0#scenario=%7B%7D';
    const on = withLaunchParam(href, 'present', '1');
    expect(on).toBe('http://127.0.0.1:4201/?play=0&present=1#scenario=%7B%7D');
    expect(withLaunchParam(on, 'present', null)).toBe(href);
  });
});
