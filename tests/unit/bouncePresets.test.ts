// The bouncing ball's presets (src/core/systems/bounce/presets.ts): each is a valid scenario that
// survives a JSON round trip, converges with the optimizer it names, and bounces as often (and off
// what) its name says; the bank shot's and the two bounces' targets are met exactly, the egg comes
// down into the cup (the gap between the ledge and the wall) and ends in it.
import { describe, expect, test } from 'vitest';
import {
  BOUNCE_PRESETS,
  PRESETS,
  Problem,
  createOptimizer,
  parseScenario,
  runToStop,
  validateScenario,
} from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import { BOUNCE, bounceCup } from '../../src/core/systems/bounce/bounce.ts';

/** Runs a preset to its stop; its contacts along the final trajectory and the end state. */
function solve(s: Scenario) {
  const p = new Problem(s);
  const result = runToStop(createOptimizer(p, p.initialControls(), s.optimizer));
  p.value(result.controls);
  const contacts = p.model.contacts!(p.x, p.inputs, p.inputOffset, p.inputStride, p.steps);
  const k = s.keyframes[0]!.step;
  const end = Array.from(p.x.subarray(4 * k, 4 * k + 4));
  return { result, contacts, end };
}

const presetScenario = (id: string): Scenario => BOUNCE_PRESETS.find((p) => p.id === id)!.scenario();

describe('the bouncing ball presets', () => {
  test('are in the preset menu, valid, and survive a JSON round trip', () => {
    for (const preset of BOUNCE_PRESETS) {
      expect(PRESETS).toContain(preset);
      const s = preset.scenario();
      expect(s.system).toBe('bounce');
      expect(validateScenario(s)).toEqual([]);
      const back = parseScenario(JSON.parse(JSON.stringify(s)) as unknown);
      expect(back.ok).toBe(true);
      if (back.ok) expect(back.scenario).toEqual(s);
    }
  });

  test('bank shot: converges with one bounce, off the floor, onto the target over the ledge', () => {
    const s = presetScenario('bank-shot');
    const { result, contacts, end } = solve(s);
    expect(result.stop).toBe('converged');
    expect(contacts.map((c) => c.surface)).toEqual(['floor']);
    expect(result.objective).toBeLessThan(1e-12);
    const [tx, ty] = s.keyframes[0]!.position;
    expect(end[0]!).toBeCloseTo(tx, 6);
    expect(end[1]!).toBeCloseTo(ty, 6);
    // The target is over the ledge's top, and the ball comes down onto it.
    const { ledgeLeft, ledgeWidth, ledgeHeight } = s.params as Record<string, number>;
    expect(tx).toBeGreaterThan(ledgeLeft!);
    expect(tx).toBeLessThan(ledgeLeft! + ledgeWidth!);
    expect(ty).toBeGreaterThan(ledgeHeight!);
    expect(end[3]!).toBeLessThan(0);
  });

  test('two bounces: converges with exactly two floor bounces onto the target', () => {
    const { result, contacts, end } = solve(presetScenario('two-bounces'));
    expect(result.stop).toBe('converged');
    expect(contacts.map((c) => c.surface)).toEqual(['floor', 'floor']);
    expect(result.objective).toBeLessThan(1e-12);
    expect(end[0]!).toBeCloseTo(12, 6);
    expect(end[1]!).toBeCloseTo(1, 6);
  });

  test('egg into a cup: converges with one bounce off the wall, into the cup from above', () => {
    const s = presetScenario('egg-cup');
    const { result, contacts, end } = solve(s);
    expect(result.stop).toBe('converged');
    expect(contacts.map((c) => c.surface)).toEqual(['right wall']);
    const [tx, ty] = s.keyframes[0]!.position;
    // Within 10 cm of the cup's mouth (the effort weight buys a small miss) ...
    expect(Math.hypot(end[0]! - tx, end[1]! - ty)).toBeLessThan(0.1);
    // ... moving down into it, within 2 degrees of the vertical, at about the keyframe's 6 m/s.
    expect((Math.atan2(Math.abs(end[2]!), -end[3]!) * 180) / Math.PI).toBeLessThan(2);
    expect(Math.hypot(end[2]!, end[3]!)).toBeCloseTo(6, 0);
  });

  test('egg into a cup: the cup is the gap between the ledge and the right wall, the target and the egg in it', () => {
    const s = presetScenario('egg-cup');
    const cup = bounceCup(s.params)!;
    // 0.8 m wide (the ledge's right side at x = 4.2, the wall at x = 5), 1.2 m deep (the ledge's top).
    expect(cup).toEqual({ wall: 'right', x0: 4.2, x1: 5, floor: 0, rim: 1.2 });
    expect(BOUNCE.scene!(s.params).places?.map((p) => p.name)).toEqual(['cup']);
    const inCup = (x: number, y: number): boolean => x > cup.x0 && x < cup.x1 && y > cup.floor && y < cup.rim;
    const [tx, ty] = s.keyframes[0]!.position;
    expect(inCup(tx, ty)).toBe(true);
    const { end } = solve(s);
    expect(inCup(end[0]!, end[1]!)).toBe(true);
    // It comes in through the mouth: over the ledge, off the wall above the rim, and down between the
    // cup's sides (the optimum touches neither the ledge nor the cup's left side: one contact above).
    const p = new Problem(s);
    p.value(runToStop(createOptimizer(p, p.initialControls(), s.optimizer)).controls);
    const contacts = p.model.contacts!(p.x, p.inputs, p.inputOffset, p.inputStride, p.steps);
    expect(contacts[0]!.y).toBeGreaterThan(cup.rim);
    const below = [];
    for (let i = 0; i <= s.steps; i++) if (p.x[4 * i + 1]! < cup.rim) below.push(i);
    expect(below.length).toBeGreaterThan(0);
    for (const i of below) expect(inCup(p.x[4 * i]!, p.x[4 * i + 1]!), `step ${i}`).toBe(true);
  });
});

describe('the core on the bouncing ball (Problem over the Model)', () => {
  test('forward sensitivities = adjoint to 1e-10 and = central FD to 1e-6 on every preset, at its guess and its answer', () => {
    let checked = 0;
    for (const preset of BOUNCE_PRESETS) {
      const s = preset.scenario();
      const p = new Problem(s);
      const answer = runToStop(createOptimizer(p, p.initialControls(), s.optimizer)).controls;
      for (const u of [p.initialControls(), answer]) {
        // Not where an impact sits on a step boundary: φ has a kink there (the egg's optimum does).
        p.value(u);
        const contacts = p.model.contacts!(p.x, p.inputs, p.inputOffset, p.inputStride, p.steps);
        if (contacts.some((c) => c.fraction < 1e-9 || c.fraction > 1 - 1e-9)) continue;
        checked++;
        const gf = new Float64Array(p.nu),
          ga = new Float64Array(p.nu),
          gd = new Float64Array(p.nu);
        p.valueAndGradient(u, gf, 'forward');
        p.valueAndGradient(u, ga, 'adjoint');
        p.valueAndGradient(u, gd, 'fd');
        const scale = Math.max(1, ...Array.from(gf, Math.abs));
        for (let j = 0; j < p.nu; j++) {
          expect(Math.abs(gf[j]! - ga[j]!)).toBeLessThanOrEqual(1e-10 * scale);
          expect(Math.abs(gf[j]! - gd[j]!)).toBeLessThanOrEqual(1e-6 * scale);
        }
      }
    }
    expect(checked).toBeGreaterThanOrEqual(5);
  });
});
