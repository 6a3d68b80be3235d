/**
 * What the app draws of the smoke: the field frame the worker sends (the cells at the requested
 * steps as bytes, the colour bar's top, the thinned wind arrows against the controls' own
 * acceleration), the small wire trajectory, the outline of a target (marching squares), and the page's
 * loading of the smoke's description from the system menu or a link.
 */
import { describe, expect, it } from 'vitest';
import { Problem } from '../../src/core/problem.ts';
import { simulate } from '../../src/core/simulate.ts';
import { LAZY_SYSTEMS, lazySystemsNamedIn, loadSystem } from '../../src/core/systems/index.ts';
import { SMOKE } from '../../src/core/systems/smoke/smoke.ts';
import { smokeScenario } from '../../src/core/systems/smoke/presets.ts';
import { fieldFrame, fieldSteps, fieldWire } from '../../src/worker/fieldFrame.ts';
import { carriedIndex, outlineSegments } from '../../src/ui/views/fieldView.ts';

function small(controls: 'forces' | 'wind' | 'initial-velocity' = 'forces'): Problem {
  return new Problem(
    smokeScenario({
      name: 'small',
      steps: 6,
      params: { cells: 12 },
      start: [0.45, 0.5],
      controls,
      keyframes: [{ step: 6, position: [0.6, 0.5], velocity: null, weight: 1, shape: 'puff' }],
    }),
  );
}

describe('field frame', () => {
  it('carries the requested steps (and N) as bytes scaled to the largest density', () => {
    const p = small();
    const u = Float64Array.from({ length: p.nu }, (_, j) => 0.3 * Math.sin(j));
    simulate(p, u);
    const field = p.model.field!;
    expect(field.side).toBe(12);
    const f = fieldFrame(p, field, { steps: [2, 9, -1, 2.5], arrowStep: null });
    expect([...f.steps]).toEqual([2, 6]);
    expect(f.cells.length).toBe(2 * 144);
    let max = 0;
    for (let i = 0; i <= 6; i++)
      for (let c = 0; c < 144; c++) max = Math.max(max, p.x[p.model.nx * i + field.offset + c]!);
    expect(f.max).toBe(max);
    // Cell 70 of step 6, as the byte says within half a level.
    const v = p.x[p.model.nx * 6 + field.offset + 70]!;
    expect(Math.abs((f.cells[144 + 70]! / 255) * max - Math.max(0, v))).toBeLessThanOrEqual(
      max / 510 + 1e-15,
    );
    expect(f.arrows.length).toBe(0);
    expect([...fieldSteps({ steps: 'all', arrowStep: null }, 6)]).toEqual([0, 1, 2, 3, 4, 5, 6]);
  });

  it('thins the wind to the mean of the controls’ acceleration over each lattice cell', () => {
    const p = small('forces');
    const u = Float64Array.from({ length: p.nu }, (_, j) => Math.cos(0.7 * j));
    simulate(p, u);
    const f = fieldFrame(p, p.model.field!, { steps: [], arrowStep: 3 });
    expect(f.arrowSide).toBe(12); // at most 16 per side: one per cell here
    expect(f.arrowStep).toBe(3);
    // Cell (i, j) = (4, 7): its x arrow is the mean of the forces on its left and right u faces.
    const n = 12;
    const na = p.model.na;
    const face = (i: number, j: number): number => j * (n - 1) + (i - 1); // u faces i = 1..n-1, by rows
    const a = (q: number): number => u[p.layout.forceOffset + na * 3 + q]!;
    expect(f.arrows[2 * (7 * n + 4)]).toBeCloseTo((a(face(4, 7)) + a(face(5, 7))) / 2, 12);
    // v faces (after the u faces): j = 1..n-1, by rows.
    const vface = (i: number, j: number): number => n * (n - 1) + (j - 1) * n + i;
    expect(f.arrows[2 * (7 * n + 4) + 1]).toBeCloseTo((a(vface(4, 7)) + a(vface(4, 8))) / 2, 12);
  });

  it('in the initial-velocity mode draws the state’s velocity; the wire trajectory holds the body only', () => {
    const p = small('initial-velocity');
    const u = Float64Array.from({ length: p.nu }, (_, j) => Math.sin(j));
    simulate(p, u);
    const f = fieldFrame(p, p.model.field!, { steps: [0], arrowStep: 0 });
    expect(f.arrows.some((v) => v !== 0)).toBe(true);
    const w = fieldWire(p, p.model.field!);
    expect(w.layout.nx).toBe(4);
    expect(w.layout.field).toEqual({ side: 12 });
    expect(w.trajectory.length).toBe(4 * 7);
  });
});

describe('target outline', () => {
  it('traces a disk at level ½ within a cell of its radius, closed at the walls', () => {
    const n = 32;
    const img = SMOKE.targetImage!(
      new Float64Array(n * n),
      n,
      {
        step: 1,
        position: [0.5, 0.5],
        velocity: null,
        weight: 1,
        shape: 'puff',
      },
      { puffRadius: 0.2 },
    );
    const segs = outlineSegments(img, n, 0.5);
    expect(segs.length).toBeGreaterThan(40);
    for (let s = 0; s < segs.length; s += 2)
      expect(Math.abs(Math.hypot(segs[s]! - 0.5, segs[s + 1]! - 0.5) - 0.2)).toBeLessThan(1 / n);
    // A full image: its outline runs along the wall (outside counts as 0).
    const full = outlineSegments(new Float64Array(16).fill(1), 4, 0.5);
    expect(full.length).toBe(4 * 4 * 4);
  });

  it('finds the carried step nearest to the one asked', () => {
    const f = { steps: Int32Array.from([0, 30, 60]) } as Parameters<typeof carriedIndex>[0];
    expect(carriedIndex(f, 44)).toBe(1);
    expect(carriedIndex(f, 46)).toBe(2);
  });
});

describe('lazily loaded systems', () => {
  it('names the smoke in a link by its scenario or a preset, and loads its description', async () => {
    expect(lazySystemsNamedIn('?preset=smoke-letter&play=0')).toEqual(['smoke']);
    expect(lazySystemsNamedIn('#s={"version":2,"name":"x","system":"smoke"}')).toEqual(['smoke']);
    expect(lazySystemsNamedIn('?preset=god-forces')).toEqual([]);
    const lazy = LAZY_SYSTEMS.find((s) => s.id === 'smoke')!;
    expect((await loadSystem('smoke'))?.title).toBe(lazy.title);
    expect(await loadSystem('no-such')).toBeUndefined();
    // The menu's list of the smoke's presets is the loaded system's.
    expect(lazy.presets).toEqual((SMOKE.presets ?? []).map((p) => p.id));
  });
});
