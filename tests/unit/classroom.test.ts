/**
 * The classroom helpers' contracts (issue 8): the key map (one table, modifiers exact), the bounded
 * undo history (one drag = one step, typing merges, redo cleared by a new edit), the convergence
 * history (the current run from 0, all runs since the page opened, both bounded) and the step sizes
 * proposed per optimizer, checked against the optimizers themselves on the lecture (λmax = 162).
 */
import { describe, expect, test } from 'vitest';
import {
  Problem,
  createOptimizer,
  divergenceAdvice,
  lectureScenario,
  momentumStabilityLimit,
  proposeStepSize,
  runToStop,
} from '../../src/core/index.ts';
import type { OptimizerMethod } from '../../src/core/index.ts';
import {
  formatTableLatex,
  formatTableMarkdown,
  forwardSensitivities,
  tableBlock,
} from '../../src/core/index.ts';
import type { Frame } from '../../src/worker/protocol.ts';
import { ConvergenceHistory } from '../../src/ui/convergenceHistory.ts';
import { shownBlock } from '../../src/ui/tableCopy.ts';
import { KEYMAP, bindingFor } from '../../src/ui/keymap.ts';
import { UndoHistory } from '../../src/ui/undo.ts';

const press = (
  key: string,
  mods: Partial<Record<'ctrlKey' | 'metaKey' | 'altKey' | 'shiftKey', boolean>> = {},
) => ({
  key,
  ctrlKey: false,
  metaKey: false,
  altKey: false,
  shiftKey: false,
  ...mods,
});

describe('key map', () => {
  test('each key runs its action; modifiers must match exactly', () => {
    expect(bindingFor(press(' '))?.action).toBe('togglePlay');
    expect(bindingFor(press('P'))?.action).toBe('togglePlay');
    expect(bindingFor(press('s'))?.action).toBe('step');
    expect(bindingFor(press('ArrowRight'))?.action).toBe('step');
    expect(bindingFor(press('r'))?.action).toBe('reset');
    expect(bindingFor(press('['))?.action).toBe('slower');
    expect(bindingFor(press(']'))?.action).toBe('faster');
    expect(bindingFor(press('z', { ctrlKey: true }))?.action).toBe('undo');
    expect(bindingFor(press('z', { metaKey: true }))?.action).toBe('undo');
    expect(bindingFor(press('Z', { ctrlKey: true, shiftKey: true }))?.action).toBe('redo');
    expect(bindingFor(press('y', { ctrlKey: true }))?.action).toBe('redo');
    // Ctrl+S is the browser's, plain Z nothing, Alt anything nothing.
    expect(bindingFor(press('s', { ctrlKey: true }))).toBeNull();
    expect(bindingFor(press('z'))).toBeNull();
    expect(bindingFor(press(' ', { altKey: true }))).toBeNull();
  });

  test('no key press matches two bindings', () => {
    for (const b of KEYMAP)
      for (const key of b.keys)
        for (const ctrlKey of [false, true])
          for (const shiftKey of [false, true]) {
            const e = press(key, { ctrlKey, shiftKey });
            const hits = KEYMAP.filter((o) => bindingFor(e, [o]) !== null);
            expect(hits.length, `${key} ctrl=${ctrlKey} shift=${shiftKey}`).toBeLessThanOrEqual(1);
          }
  });
});

describe('undo history', () => {
  test('undo and redo walk the states; a new edit clears redo', () => {
    const h = new UndoHistory<string>(100, 1000);
    h.record('a', '', 0);
    h.record('b', '', 10);
    expect(h.undo('c')).toBe('b');
    expect(h.undo('b')).toBe('a');
    expect(h.undo('a')).toBeNull();
    expect(h.redo('a')).toBe('b');
    expect(h.canRedo).toBe(true);
    h.record('b', '', 20);
    expect(h.canRedo).toBe(false);
    expect(h.redo('x')).toBeNull();
  });

  test('edits of one field within the merge time are one step; another source is a new step', () => {
    const h = new UndoHistory<string>(100, 1000);
    h.record('0.01', 'field-step-size', 0);
    h.record('0.0', 'field-step-size', 200);
    h.record('0.00', 'field-step-size', 400);
    expect(h.depth).toBe(1);
    h.record('0.005', 'field-step-size', 2000); // after a pause: a new step
    h.record('9.8', 'field-gravity', 2100);
    expect(h.depth).toBe(3);
    expect(h.undo('5')).toBe('9.8');
    expect(h.undo('9.8')).toBe('0.005');
    expect(h.undo('0.005')).toBe('0.01');
  });

  test('bounded: the oldest steps go', () => {
    const h = new UndoHistory<number>(3, 1000);
    for (let i = 0; i < 10; i++) h.record(i, '', i * 10);
    expect(h.depth).toBe(3);
    expect([h.undo(10), h.undo(9), h.undo(8), h.undo(7)]).toEqual([9, 8, 7, null]);
  });
});

describe('convergence history', () => {
  const its = (a: number, b: number): number[] => Array.from({ length: b - a + 1 }, (_, i) => a + i);
  test('the current run from 0; all runs one after another with their starts marked', () => {
    const h = new ConvergenceHistory(5000, 400);
    const one = its(0, 44);
    h.append(
      1,
      one,
      one.map((i) => 100 * 0.38 ** i),
      one.map(() => 1),
    );
    const two = its(0, 3);
    h.append(
      2,
      two,
      two.map(() => 5),
      two.map(() => 1),
    );
    h.append(2, [4, 5], [4, 3], [1, 1]);
    expect(h.run.iterations).toEqual([0, 1, 2, 3, 4, 5]);
    expect(h.all.iterations.slice(43, 48)).toEqual([43, 44, 45, 46, 47]);
    expect(h.all.last).toBe(44 + 6);
    expect(h.runStarts).toEqual([0, 45]);
  });

  test('bounded memory however many runs and iterations', () => {
    const h = new ConvergenceHistory(500, 50);
    for (let r = 0; r < 2000; r++) {
      const batch = its(0, 30);
      h.append(
        r,
        batch,
        batch.map(() => 1),
        batch.map(() => 1),
      );
    }
    expect(h.all.length).toBeLessThanOrEqual(500);
    expect(h.run.length).toBe(31);
    expect(h.runStarts.length).toBeLessThanOrEqual(50);
    expect(h.runStarts.at(-1)).toBe(1999 * 31); // the newest start is kept
    // Marks stay in order.
    for (let i = 1; i < h.runStarts.length; i++) expect(h.runStarts[i]!).toBeGreaterThan(h.runStarts[i - 1]!);
  });
});

describe('step sizes per optimizer', () => {
  const L = 2 / 162; // the lecture's stability limit 1/81
  const context = { limit: L, momentum: 0.9, gradient: [-126, 129.6] };
  const converges = (method: OptimizerMethod, stepSize: number, momentum = 0.9) => {
    const s = lectureScenario();
    const p = new Problem(s);
    const o = createOptimizer(p, p.initialControls(), { ...s.optimizer, method, stepSize, momentum });
    return runToStop(o).stop;
  };

  test('Nesterov’s limit 2(1+β)/((1+2β)λmax) is where the lecture starts to diverge', () => {
    for (const beta of [0, 0.5, 0.9]) {
      const limit = momentumStabilityLimit(L, beta);
      expect(converges('momentum', limit * 0.98, beta)).toBe('converged');
      expect(converges('momentum', limit * 1.02, beta)).toBe('diverged');
    }
    expect(momentumStabilityLimit(L, 0)).toBe(L); // β = 0 is fixed-step descent
    expect(momentumStabilityLimit(L, 0.9)).toBeCloseTo(0.0083774, 7);
    expect(converges('momentum', 0.01)).toBe('diverged'); // the issue: momentum kept 0.01
  });

  test('the proposals, and each converges on the lecture', () => {
    const momentum = proposeStepSize('momentum', context)!;
    expect(momentum.stepSize).toBe(0.0042);
    expect(momentum.note).toContain('0.00838');
    const adam = proposeStepSize('adam', context)!;
    expect(adam.stepSize).toBe(0.08); // max|g| / λmax / 10 = 129.6 / 162 / 10
    expect(proposeStepSize('gd', context)!.stepSize).toBe(0.0062);
    expect(proposeStepSize('gd-line-search', context)!.stepSize).toBe(0.0062);
    expect(proposeStepSize('gauss-newton', context)).toBeNull();
    expect(proposeStepSize('momentum', { ...context, limit: null })).toBeNull();
    for (const method of ['gd', 'gd-line-search', 'momentum', 'adam'] as const)
      expect(converges(method, proposeStepSize(method, context)!.stepSize)).toBe('converged');
  });

  test('divergence explained in the method’s own terms', () => {
    expect(divergenceAdvice('momentum', 0.01, context)).toMatch(/stable only below .* = 0\.00838/);
    expect(divergenceAdvice('momentum', 0.005, context)).toMatch(/below Nesterov momentum’s limit 0\.00838/);
    expect(divergenceAdvice('gd', 0.02, context)).toContain('above this problem’s stability limit 0.0123');
    expect(divergenceAdvice('gd', 0.01, context)).toBe('');
    expect(divergenceAdvice('adam', 5, context)).toContain('η = 5 per iteration');
  });
});

describe('the table block as shown (Copy Markdown / LaTeX)', () => {
  // A frame as the worker builds it for the lecture's iteration 1, with a sensitivity window.
  const u = new Float64Array([2.26, 38.704]);
  const frameFor = (step0: number, step1: number, col0: number, ncols: number): Frame => {
    const p = new Problem(lectureScenario());
    const gradient = new Float64Array(2);
    const objective = p.valueAndGradient(u, gradient);
    const trajectory = p.x.slice();
    const sens = forwardSensitivities(p, u, col0, ncols);
    const values = new Float64Array((step1 - step0) * ncols * 4);
    for (let c = 0; c < step1 - step0; c++)
      for (let jj = 0; jj < ncols; jj++)
        for (let r = 0; r < 4; r++)
          values[(c * ncols + jj) * 4 + r] = sens[4 * ((step0 + c) * ncols + jj) + r]!;
    return {
      iteration: 1,
      trajectory,
      layout: { nx: p.model.nx, bodies: p.model.bodies.map((b) => ({ ...b })) },
      gradient,
      objective,
      sensitivities: { window: { step0, step1, col0, ncols }, values },
    } as unknown as Frame;
  };

  test('the whole lecture table: exactly the CLI’s block', () => {
    const f = frameFor(0, 10, 0, 2);
    const block = shownBlock(f, { step0: 0, step1: 10, col0: 0, ncols: 2 })!;
    const cli = tableBlock(new Problem(lectureScenario()), u, 1);
    expect(formatTableMarkdown([block])).toBe(formatTableMarkdown([cli]));
    expect(formatTableLatex([block])).toBe(formatTableLatex([cli]));
    expect(formatTableMarkdown([block])).toContain(
      '### Iteration 1: objective 38.762896, gradient (78.12, -80.352)',
    );
  });

  test('a page: its steps and controls, headed by their timesteps; a stale window gives null', () => {
    const f = frameFor(3, 7, 1, 1);
    const block = shownBlock(f, { step0: 3, step1: 7, col0: 1, ncols: 1 })!;
    expect(block.step0).toBe(3);
    expect(block.rows.map((r) => r.label)).toEqual([
      'xpos',
      'ypos',
      'xvel',
      'yvel',
      'dxpos/dc2',
      'dypos/dc2',
      'dxvel/dc2',
      'dyvel/dc2',
    ]);
    expect(block.rows[5]!.values).toEqual([3, 4, 5, 6]); // dypos/dc2 = i
    expect(block.gradient).toEqual([f.gradient[1]]);
    expect(formatTableMarkdown([block])).toContain('| row | 3 | 4 | 5 | 6 | gradient |');
    expect(shownBlock(f, { step0: 0, step1: 4, col0: 1, ncols: 1 })).toBeNull();
    expect(shownBlock(f, { step0: 3, step1: 7, col0: 0, ncols: 1 })).toBeNull();
  });
});
