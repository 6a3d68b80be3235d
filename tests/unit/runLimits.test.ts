/**
 * Big problems run or are refused before they start: LIMITS' bounds on one evaluation's work and on
 * a run's memory (the trajectory tape, the optimizer's vectors with L-BFGS's pairs), applied by
 * validateProblem (the page, the worker) and by the CLI alike, each refusal naming the limit and the
 * size asked for; and the per-method vector counts the memory estimate uses, held against what the
 * optimizers really allocate.
 */
import { describe, expect, test } from 'vitest';
import {
  LIMITS,
  OPTIMIZER_CONTROL_VECTORS,
  OPTIMIZER_METHODS,
  PRESETS,
  Problem,
  createOptimizer,
  presetById,
  runSize,
  validateProblem,
} from '../../src/core/index.ts';
import type { OptimizerMethod, Scenario } from '../../src/core/index.ts';
import { ropeAtScaleScenario } from '../../src/core/systems/rope/rope.ts';
import { run } from '../../src/cli/run.ts';

/** The scale rope with M particles, N steps, per-step forces and `method`. */
function rope(M: number, N: number, method: OptimizerMethod = 'lbfgs'): Scenario {
  const s = ropeAtScaleScenario();
  return {
    ...s,
    steps: N,
    params: { ...s.params, particles: M },
    keyframes: [{ step: N, position: [3, -6], velocity: null, weight: 1, body: M - 1 }],
    optimizer: { ...s.optimizer, method },
  };
}

function cli(args: string[], files: Record<string, string>): { code: number; stderr: string } {
  let stderr = '';
  const code = run(args, {
    stdout: () => {},
    stderr: (t) => void (stderr += t),
    readFile: (path) => files[path] ?? '',
  });
  return { code, stderr };
}

describe('LIMITS on one evaluation and a run', () => {
  test('the rope at M = 128, N = 100,000: one evaluation of 51.2 million state values is refused, with both numbers', () => {
    const errors = validateProblem(rope(128, 100_000));
    expect(errors).toHaveLength(1);
    expect(errors[0]!.field).toBe('steps');
    expect(errors[0]!.message).toContain('51.2 million state values');
    expect(errors[0]!.message).toContain('limit of 6.5 million');
    expect(runSize(rope(128, 100_000)).evaluationStates).toBe(512 * 100_001);
  });

  test('the rope at M = 128, N = 10,000 with L-BFGS: 840 MB refused against 512 MB; with gd it fits', () => {
    const size = runSize(rope(128, 10_000));
    expect(size.nu).toBe(2_560_000);
    expect(size.tapeBytes).toBe(8 * 512 * 10_001);
    expect(size.controlBytes).toBe(8 * 2_560_000 * 41);
    const errors = validateProblem(rope(128, 10_000));
    expect(errors).toHaveLength(1);
    expect(errors[0]!.message).toContain('a run of 881 MB');
    expect(errors[0]!.message).toContain('limit of 512 MB');
    expect(errors[0]!.message).toContain('2,560,000 controls');
    expect(validateProblem(rope(128, 10_000, 'gd'))).toEqual([]);
  });

  test('every rope size at N = 100,000 either fits or is refused with a message; the presets and the scale rope fit', () => {
    for (let M = 2; M <= 128; M *= 2) {
      const s = rope(M, 100_000, 'gd');
      const errors = validateProblem(s);
      const size = runSize(s);
      const fits =
        size.evaluationStates <= LIMITS.maxEvaluationStates &&
        size.tapeBytes + size.controlBytes <= LIMITS.maxRunBytes;
      expect(errors.length === 0).toBe(fits);
      if (!fits) expect(errors[0]!.message).toMatch(/limit of [\d.]+ (million|MB)/);
    }
    // docs/architecture.md's table: up to M = 8 with gd, M = 4 with L-BFGS.
    expect(validateProblem(rope(8, 100_000, 'gd'))).toEqual([]);
    expect(validateProblem(rope(16, 100_000, 'gd'))).toHaveLength(1);
    expect(validateProblem(rope(4, 100_000, 'lbfgs'))).toEqual([]);
    expect(validateProblem(rope(8, 100_000, 'lbfgs'))).toHaveLength(1);
    expect(validateProblem(rope(128, 12_694, 'gd'))[0]?.message ?? '').not.toContain('state values');
    expect(validateProblem(rope(128, 12_695, 'gd'))[0]!.message).toContain('state values');
    expect(validateProblem(ropeAtScaleScenario())).toEqual([]);
    for (const p of PRESETS) expect(validateProblem(p.scenario()), p.id).toEqual([]);
  });

  test('the CLI refuses the same scenario with the same message (exit 2)', () => {
    const file = JSON.stringify({ version: 2, ...rope(128, 100_000) });
    const r = cli(['solve', '--scenario', 'big.json'], { 'big.json': file });
    expect(r.code).not.toBe(0);
    expect(r.stderr).toContain('51.2 million state values');
    expect(r.stderr).toContain('limit of 6.5 million');
    const lbfgs = cli(['solve', '--scenario', 'b.json'], {
      'b.json': JSON.stringify({ version: 2, ...rope(128, 10_000) }),
    });
    expect(lbfgs.code).not.toBe(0);
    expect(lbfgs.stderr).toContain('limit of 512 MB');
  });
});

/** Bytes of the Float64Arrays of length nu reachable from `root` (not through the problem). */
function controlVectorBytes(root: object, nu: number, problem: object): number {
  const seen = new Set<unknown>([problem]);
  let bytes = 0;
  const walk = (v: unknown, depth: number): void => {
    if (v === null || typeof v !== 'object' || seen.has(v) || depth > 4) return;
    seen.add(v);
    if (v instanceof Float64Array) {
      if (v.length >= nu) bytes += v.byteLength;
      return;
    }
    if (ArrayBuffer.isView(v)) return;
    for (const key of Object.keys(v)) walk((v as Record<string, unknown>)[key], depth + 1);
  };
  walk(root, 0);
  return bytes;
}

describe('OPTIMIZER_CONTROL_VECTORS', () => {
  test('each method keeps at most the vectors counted, also after a stop test ran', () => {
    const s = presetById('rope-whip')?.scenario() ?? rope(4, 50, 'gd');
    for (const method of OPTIMIZER_METHODS) {
      const scenario = { ...s, optimizer: { ...s.optimizer, method, maxIterations: 30 } };
      const problem = new Problem(scenario);
      const o = createOptimizer(problem, problem.initialControls(), scenario.optimizer);
      for (let i = 0; i < 30 && o.stopReason === null; i++) o.step();
      const vectors = controlVectorBytes(o, problem.nu, problem) / (8 * problem.nu);
      expect(vectors, method).toBeLessThanOrEqual(OPTIMIZER_CONTROL_VECTORS[method]);
      expect(vectors, method).toBeGreaterThanOrEqual(OPTIMIZER_CONTROL_VECTORS[method] - 4);
    }
  });
});
