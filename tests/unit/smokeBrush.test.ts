/**
 * The smoke's target brush (Keyframe.strokes): strokes paint and erase the target image by the rule
 * of targets.ts, a painted target is a retarget (the run continues warm, the objective sees the new
 * target), the scenario keeps its strokes through a file and the CLI, and bad strokes are refused
 * with one message each (LIMITS).
 */
import { describe, expect, test } from 'vitest';
import { run } from '../../src/cli/run.ts';
import type { Scenario, TargetStroke } from '../../src/core/index.ts';
import { LIMITS, Problem, parseScenario } from '../../src/core/index.ts';
import { SMOKE } from '../../src/core/systems/smoke/smoke.ts';
import { smokeScenario } from '../../src/core/systems/smoke/presets.ts';
import { drawShape, paintStrokes } from '../../src/core/systems/smoke/targets.ts';

const n = 16;
const R = 0.12;

function small(strokes?: TargetStroke[]): Scenario {
  return smokeScenario({
    name: 'brush',
    steps: 4,
    params: { cells: n, puffRadius: R },
    start: [0.5, 0.5],
    keyframes: [
      {
        step: 4,
        position: [0.5, 0.5],
        velocity: null,
        weight: 1,
        shape: 'puff',
        ...(strokes ? { strokes } : {}),
      },
    ],
  });
}

/** Cell (i, j)'s value of an n × n image. */
const at = (img: Float64Array, i: number, j: number): number => img[j * n + i]!;

describe('the target brush', () => {
  test('paint raises the cells under the brush to 1, erase lowers them to 0, anti-aliased at the edge', () => {
    const img = drawShape(new Float64Array(n * n), 0, n, 'puff', 0.5, 0.5, R);
    const puff = Float64Array.from(img);
    expect(at(img, 1, 8)).toBe(0);
    expect(at(img, 8, 8)).toBe(1);
    // A horizontal stroke at y = 0.5 + 0 from x = 0.05 to 0.3 (offsets from the centre), radius 0.05,
    // and an erase dab of radius 0.06 at the centre.
    paintStrokes(
      img,
      0,
      n,
      [
        { mode: 'paint', radius: 0.05, points: [-0.45, 0.03125, -0.2, 0.03125] },
        { mode: 'erase', radius: 0.06, points: [0.03125, 0.03125] },
      ],
      0.5,
      0.5,
    );
    // Cell (1, 8): centre (0.09375, 0.53125), on the stroke's path: d = 0, covered.
    expect(at(img, 1, 8)).toBe(1);
    // Cell (1, 9): centre y = 0.59375, d = 0.0625 from the path: c = (0.05 - 0.0625) · 16 + ½ = 0.3.
    expect(at(img, 1, 9)).toBeCloseTo(0.3, 12);
    // Cell (1, 10): d = 0.125, uncovered.
    expect(at(img, 1, 10)).toBe(0);
    // The erase dab at (0.53125, 0.53125), cell (8, 8): d = 0, cleared; cell (9, 8): d = 0.0625,
    // c = (0.06 - 0.0625) · 16 + ½ = 0.46, so the puff's 1 becomes 0.54.
    expect(at(img, 8, 8)).toBe(0);
    expect(at(img, 9, 8)).toBeCloseTo(0.54, 12);
    // Cells far from both keep the puff.
    expect(at(puff, 6, 8)).toBeGreaterThan(0.8);
    expect(at(img, 6, 8)).toBe(at(puff, 6, 8));
    // The system's targetImage draws the same: shape, then strokes.
    const k = small([
      { mode: 'paint', radius: 0.05, points: [-0.45, 0.03125, -0.2, 0.03125] },
      { mode: 'erase', radius: 0.06, points: [0.03125, 0.03125] },
    ]).keyframes[0]!;
    const viaSystem = SMOKE.targetImage!(new Float64Array(n * n), n, k, small().params);
    expect(Array.from(viaSystem)).toEqual(Array.from(img));
  });

  test('a painted target is a retarget: the same problem continues with the new target', () => {
    const p = new Problem(small());
    const u = p.initialControls().map((_, i) => 5 * Math.sin(0.7 * i));
    const before = p.value(u);
    const painted = small([{ mode: 'paint', radius: 0.1, points: [-0.3, 0.3, 0.3, 0.3] }]);
    expect(p.retarget(painted)).toBe(true);
    const after = p.value(u);
    // The fresh problem of the painted scenario has exactly that objective.
    expect(after).toBe(new Problem(painted).value(u));
    expect(after).toBeGreaterThan(before); // paint where there is no smoke: a bigger miss
    // Dragging the painted target moves the painting with it (its points are offsets).
    const moved = small([{ mode: 'paint', radius: 0.1, points: [-0.3, 0.3, 0.3, 0.3] }]);
    moved.keyframes[0]!.position = [0.4, 0.45];
    const a = SMOKE.targetImage!(new Float64Array(n * n), n, painted.keyframes[0]!, painted.params);
    const b = SMOKE.targetImage!(new Float64Array(n * n), n, moved.keyframes[0]!, moved.params);
    let mass = 0,
      massMoved = 0;
    for (let c = 0; c < n * n; c++) {
      mass += a[c]!;
      massMoved += b[c]!;
    }
    expect(Math.abs(massMoved - mass) / mass).toBeLessThan(0.01); // (anti-aliasing differs by a cell)
    expect(Array.from(b)).not.toEqual(Array.from(a));
  });

  test('strokes survive a file round trip and the CLI; bad strokes get one message each', () => {
    const s = small([{ mode: 'erase', radius: 0.04, points: [0, 0, 0.1, 0] }]);
    const parsed = parseScenario(JSON.parse(JSON.stringify({ version: 2, ...s })));
    expect(parsed.ok && parsed.scenario.keyframes[0]!.strokes).toEqual(s.keyframes[0]!.strokes);
    let out = '';
    const code = run(['scenario', '--scenario', 'f.json'], {
      stdout: (t) => void (out += t),
      stderr: () => {},
      readFile: () => JSON.stringify(s),
    });
    expect(code).toBe(0);
    expect((JSON.parse(out) as Scenario).keyframes[0]!.strokes).toEqual(s.keyframes[0]!.strokes);

    const bad = (strokes: unknown): string[] => {
      const r = parseScenario({ ...small(), keyframes: [{ ...small().keyframes[0], strokes }] });
      return r.ok ? [] : r.errors.map((e) => `${e.field} ${e.message}`);
    };
    const stroke = { mode: 'paint', radius: 0.05, points: [0, 0] };
    expect(bad([stroke])).toEqual([]);
    expect(bad('x')).toEqual(['keyframes[0].strokes must be a list of brush strokes, got "x"']);
    expect(bad([{ ...stroke, mode: 'spray' }])).toEqual([
      'keyframes[0].strokes[0].mode must be paint or erase, got "spray"',
    ]);
    expect(bad([{ ...stroke, radius: 2 }])).toEqual([
      `keyframes[0].strokes[0].radius must be a brush radius from ${LIMITS.minBrushRadius} to ${LIMITS.maxBrushRadius} m, got 2`,
    ]);
    expect(bad([{ ...stroke, points: [0, 0, 1] }])).toEqual([
      'keyframes[0].strokes[0].points must be a list of offsets [dx, dy, …] (at least one pair), got a list',
    ]);
    expect(bad([stroke, { ...stroke, points: [0, 1e9] }])).toEqual([
      `keyframes[0].strokes[1].points[1] must be an offset from the target's position of at most ${LIMITS.maxStrokeOffset} m, got 1000000000`,
    ]);
    expect(bad([{ ...stroke, size: 3 }])).toEqual([
      'keyframes[0].strokes[0].size is not a brush stroke field (known: mode, radius, points)',
    ]);
    expect(bad(Array.from({ length: LIMITS.maxStrokes + 1 }, () => stroke))).toEqual([
      `keyframes[0].strokes may hold at most ${LIMITS.maxStrokes} brush strokes, got ${LIMITS.maxStrokes + 1}`,
    ]);
    const many = { ...stroke, points: new Array<number>(2 * LIMITS.maxStrokePoints).fill(0) };
    expect(bad([many])).toEqual([]);
    expect(bad([many, stroke])).toEqual([
      `keyframes[0].strokes[1].points make more than ${LIMITS.maxStrokePoints.toLocaleString('en-US')} brush points on one target; fewer or shorter strokes`,
    ]);
    // Strokes on a system of bodies.
    const pm = parseScenario({
      version: 2,
      system: 'point-mass',
      keyframes: [{ step: 9, position: [1, 1], strokes: [stroke] }],
    });
    expect(pm.ok ? [] : pm.errors.map((e) => `${e.field} ${e.message}`)).toEqual([
      'keyframes[0].strokes is not used by point-mass (its keyframes address bodies, not images)',
    ]);
  });
});
