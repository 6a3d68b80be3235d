/**
 * The System interface is the only seam (issue 11 §1): a made-up test-only system with nx = 6 and
 * na = 3 (tests/unit/fixtures/springBall3d.ts), registered here and nowhere else, goes through the
 * scenario format, Problem, every gradient method (forward = adjoint to 1e-10, both = central finite
 * differences to 1e-6), the residual products, Gauss-Newton, the solver worker and the CLI's run
 * functions.
 */
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { SolveOutput } from '../../src/cli/run.ts';
import { runCli as cli } from './cliHarness.ts';
import type { ConcreteGradientMethod, ControlMode, Scenario } from '../../src/core/index.ts';
import {
  Problem,
  SYSTEMS,
  createOptimizer,
  forwardSensitivities,
  parseScenario,
  registerSystem,
  simulate,
  stabilityNumber,
  systemById,
  tableBlock,
  validateProblem,
} from '../../src/core/index.ts';
import type { Frame, FromWorker, PortLike } from '../../src/worker/protocol.ts';
import { createSolver } from '../../src/worker/solver.ts';
import { SPRING_BALL_PRESETS, springBall3d, springBallScenario } from './fixtures/springBall3d.ts';
import { maxAbs, relDiff } from './arrays.ts';

const ID = springBall3d.id;
let unregister: () => void = () => {};
beforeAll(() => {
  unregister = registerSystem(springBall3d);
});
afterAll(() => unregister());

/** A version-2 scenario of the test system: 24 steps of 0.05 s, two keyframes (one with a velocity). */
function scenario(controls: ControlMode, effort = 0): Scenario {
  const r = parseScenario({
    version: 2,
    name: 'spring ball',
    system: ID,
    steps: 24,
    dt: 0.05,
    params: { stiffness: 6, drag: 0.08 },
    start: { position: [0, 1], velocity: [3, 6] },
    controls,
    effort,
    keyframes: [
      { step: 10, position: [1.8, 2.5], weight: 2 },
      { step: 24, position: [4, 1], velocity: [2, -1] },
    ],
    optimizer: { method: 'gauss-newton', stepSize: 0.01, momentum: 0.9, maxIterations: 60 },
    gradient: 'adjoint',
  });
  if (!r.ok) throw new Error(JSON.stringify(r.errors));
  return r.scenario;
}

/** Deterministic controls near the initial guess: u0 + 0.3 sin(1.3 j + seed). */
function controlsNear(p: Problem, seed: number): Float64Array {
  const u = p.initialControls();
  for (let j = 0; j < u.length; j++) u[j]! += 0.3 * Math.sin(1.3 * j + seed);
  return u;
}

describe('the registry and the scenario format know the test system', () => {
  test('registered, listed, with its defaults filled in and its ranges checked', () => {
    expect(systemById(ID)).toBe(springBall3d);
    expect(SYSTEMS.map((s) => s.id)).toEqual(['point-mass', 'bounce', 'rope', 'smoke', ID]);
    const s = scenario('initial-velocity');
    expect(s.system).toBe(ID);
    expect(s.params).toEqual({ gravity: 9.8, stiffness: 6, drag: 0.08 });
    const bad = parseScenario({ ...s, version: 2, params: { stiffness: 80, wind: [0, 0] } });
    expect(bad.ok).toBe(false);
    const errors = bad.ok ? [] : bad.errors;
    expect(errors).toContainEqual({
      field: 'params.stiffness',
      message: 'must be at least 0 and at most 50, got 80',
    });
    expect(errors.find((e) => e.field === 'params.wind')?.message).toMatch(
      /is not a parameter of the system test-spring-ball-3d \(known: gravity, stiffness, drag\)/,
    );
    const body = parseScenario({ ...s, version: 2, keyframes: [{ step: 3, position: [0, 0], body: 1 }] });
    expect(body.ok ? [] : body.errors).toEqual([
      {
        field: 'keyframes[0].body',
        message: `must be a whole body index from 0 to 0 (${ID} has 1 body), got 1`,
      },
    ]);
  });

  test('a round trip through JSON keeps the scenario', () => {
    const s = scenario('both', 0.01);
    const again = parseScenario(JSON.parse(JSON.stringify({ version: 2, ...s })));
    expect(again).toEqual({ ok: true, scenario: s });
  });
});

describe('Problem and every gradient method on nx = 6, na = 3', () => {
  test.each([
    ['initial-velocity', 3],
    ['forces', 3 * 24],
    ['both', 3 + 3 * 24],
  ] as const)('%s: %i controls, stride 6, the initial guess from the start', (controls, nu) => {
    const p = new Problem(scenario(controls, 0.01));
    expect(p.model.nx).toBe(6);
    expect(p.nu).toBe(nu);
    expect(p.x.length).toBe(6 * 25);
    const u = p.initialControls();
    simulate(p, u);
    // x_0 = [0, 1, 0.5, 3, 6, 0]: the initial-state controls are the three velocity components.
    expect(Array.from(p.x.subarray(0, 6))).toEqual([0, 1, 0.5, 3, 6, 0]);
    expect(Array.from(u.subarray(0, controls === 'forces' ? 0 : 3))).toEqual(
      controls === 'forces' ? [] : [3, 6, 0],
    );
    expect(stabilityNumber(p)).toBeCloseTo(6 * 0.05 * 0.05, 15);
  });

  test.each(['initial-velocity', 'forces', 'both'] as const)(
    '%s: forward = adjoint to 1e-10 and both = central finite differences to 1e-6',
    (controls) => {
      const p = new Problem(scenario(controls, 0.02));
      for (const seed of [0, 1, 2]) {
        const u = controlsNear(p, seed);
        const grads = {} as Record<ConcreteGradientMethod, Float64Array>;
        const values: number[] = [];
        for (const m of ['forward', 'adjoint', 'fd'] as const) {
          grads[m] = new Float64Array(p.nu);
          values.push(p.valueAndGradient(u, grads[m], m));
        }
        expect(values[1]).toBe(values[0]);
        expect(Math.abs(values[2]! - values[0]!)).toBeLessThanOrEqual(1e-12 * values[0]!);
        expect(maxAbs(grads.adjoint)).toBeGreaterThan(0.1); // a real gradient, not a trivial zero
        // |a - b|_inf relative to max(1, |b|_inf).
        expect(relDiff(grads.forward, grads.adjoint, 1)).toBeLessThan(1e-10);
        expect(relDiff(grads.fd, grads.adjoint, 1)).toBeLessThan(1e-6);
      }
    },
  );

  test('stored sensitivities match central differences of the trajectory (hidden z included)', () => {
    const p = new Problem(scenario('both'));
    const u = controlsNear(p, 4);
    const sens = forwardSensitivities(p, u).slice();
    const h = 1e-6;
    for (const j of [0, 2, 3 + 3 * 5 + 2]) {
      const up = Float64Array.from(u);
      const um = Float64Array.from(u);
      up[j]! += h;
      um[j]! -= h;
      const xp = simulate(p, up).slice();
      const xm = simulate(p, um).slice();
      for (let i = 0; i <= 24; i++)
        for (let r = 0; r < 6; r++) {
          const fd = (xp[6 * i + r]! - xm[6 * i + r]!) / (2 * h);
          expect(Math.abs(sens[6 * (i * p.nu + j) + r]! - fd)).toBeLessThan(1e-6 * Math.max(1, Math.abs(fd)));
        }
    }
  });

  test('<J v, w> = <v, J^T w> and grad = 2 J^T r', () => {
    const p = new Problem(scenario('both', 0.05));
    const u = controlsNear(p, 7);
    const r = p.residuals(u, new Float64Array(p.residualCount));
    const v = Float64Array.from({ length: p.nu }, (_, j) => Math.cos(0.7 * j));
    const w = Float64Array.from({ length: p.residualCount }, (_, k) => Math.sin(0.9 * k + 1));
    const jv = p.residualJvp(v, new Float64Array(p.residualCount));
    const jtw = p.residualVjp(w, new Float64Array(p.nu));
    let a = 0;
    let b = 0;
    for (let k = 0; k < w.length; k++) a += jv[k]! * w[k]!;
    for (let j = 0; j < v.length; j++) b += v[j]! * jtw[j]!;
    expect(Math.abs(a - b)).toBeLessThan(1e-12 * Math.max(1, Math.abs(a)));
    const jtr = p.residualVjp(r, new Float64Array(p.nu));
    const grad = new Float64Array(p.nu);
    p.valueAndGradient(u, grad, 'adjoint');
    for (let j = 0; j < p.nu; j++) expect(grad[j]).toBeCloseTo(2 * jtr[j]!, 10);
  });

  test('Gauss-Newton meets both keyframes with per-step forces', () => {
    const s = scenario('both', 1e-6);
    const p = new Problem(s);
    const o = createOptimizer(p, p.initialControls(), s.optimizer);
    const start = o.objective;
    while (o.stopReason === null) o.step();
    expect(o.stopReason).toBe('converged');
    expect(start).toBeGreaterThan(1);
    simulate(p, o.u);
    const errors = p.keyframeErrors();
    expect(maxAbs(errors)).toBeLessThan(1e-3);
  });

  test('the table names the six state rows from the body layout', () => {
    const p = new Problem(scenario('initial-velocity'));
    const b = tableBlock(p, p.initialControls(), 0);
    expect(b.rows.slice(0, 6).map((r) => r.label)).toEqual(['xpos', 'ypos', 'x[2]', 'xvel', 'yvel', 'x[5]']);
    expect(b.rows.length).toBe(6 + 6 * 3);
    expect(b.rows[6]!.label).toBe('dxpos/dc1');
  });
});

describe("the CLI's run functions", () => {
  test('--system and --param pick the system and its parameters; solve --format json converges', () => {
    const r = cli([
      'solve',
      '--system',
      ID,
      '--param',
      'stiffness=6',
      '--gravity',
      '9.81',
      '--dt',
      '0.05',
      '--steps',
      '24',
      '--keyframe',
      '24:4,1',
      '--optimizer',
      'gauss-newton',
      '--iterations',
      '20',
      '--format',
      'json',
    ]);
    expect(r.stderr).toBe('');
    expect(r.code).toBe(0);
    const out = JSON.parse(r.stdout) as SolveOutput;
    expect(out.scenario.system).toBe(ID);
    expect(out.scenario.params).toEqual({ gravity: 9.81, stiffness: 6, drag: 0.05 });
    const first = out.iterations[0]!;
    // --system alone starts from the system's first preset, as the app's system menu does: its
    // start (3, 6) m/s, z0 = 0.5, and its own mode (the throw, then 3 pushes per step).
    expect(first.trajectory[0]).toEqual([0, 0, 0.5, 3, 6, 0]);
    expect(first.controls.slice(0, 3)).toEqual([3, 6, 0]);
    expect(out.scenario.controls).toBe('throw-and-push-3d');
    const last = out.iterations[out.iterations.length - 1]!;
    expect(last.objective).toBeLessThan(1e-10);
    expect(last.trajectory[24]![0]).toBeCloseTo(4, 4);
    expect(last.trajectory[24]![1]).toBeCloseTo(1, 4);
  });

  test('--scenario reads a version-2 file of the system; scenario writes version 2 back', () => {
    const file = JSON.stringify({ version: 2, ...scenario('forces', 0.01) });
    const r = cli(['scenario', '--scenario', 'ball.json'], { 'ball.json': file });
    expect(r.code).toBe(0);
    const back = JSON.parse(r.stdout) as Record<string, unknown>;
    expect(back.version).toBe(2);
    expect(back.system).toBe(ID);
    expect(parseScenario(back)).toEqual({ ok: true, scenario: scenario('forces', 0.01) });
    const t = cli([
      'table',
      '--scenario',
      'ball.json',
      '--iterations',
      '1',
      '--controls',
      'initial-velocity',
    ]);
    expect(t.stderr).toMatch(/cannot read/); // (the file only exists in the first call's file system)
    const table = cli(
      ['table', '--scenario', 'ball.json', '--iterations', '1', '--controls', 'initial-velocity'],
      {
        'ball.json': file,
      },
    );
    expect(table.code).toBe(0);
    const rows = table.stdout.trimEnd().split('\n');
    expect(rows[0]).toMatch(/^iteration,row,0,1,/);
    const names = ['xpos', 'ypos', 'x[2]', 'xvel', 'yvel', 'x[5]'];
    expect(rows.filter((l) => l.startsWith('0,')).map((l) => l.split(',')[1])).toEqual([
      ...names,
      ...[1, 2, 3].flatMap((c) => names.map((n) => `d${n}/dc${c}`)),
    ]);
  });

  test('a parameter the system lacks, and an unknown system, are named on one line', () => {
    const wind = cli(['solve', '--system', ID, '--wind', '1,0']);
    expect(wind.code).toBe(2);
    expect(wind.stderr).toMatch(/^error: --wind: the system test-spring-ball-3d has no such parameter/);
    const param = cli(['solve', '--system', ID, '--param', 'spring=3']);
    expect(param.stderr).toBe(
      'error: --param the system test-spring-ball-3d has no parameter "spring" (known: gravity, stiffness, drag)\n',
    );
    const unknown = cli(['solve', '--system', 'pendulum']);
    expect(unknown.code).toBe(2);
    expect(unknown.stderr).toMatch(
      /^error: --system \(system\) must be one of the known systems point-mass, bounce, rope, smoke, test-spring-ball-3d, got "pendulum"/,
    );
    expect(validateProblem(scenario('both'))).toEqual([]);
  });
});

describe('the solver worker', () => {
  test('streams frames of the test system (layout nx = 6, sensitivities, stability number) until Gauss-Newton converges', () => {
    // A fake clock and task queue (the worker's timers), and a UI port that acknowledges each frame.
    let now = 0;
    const tasks: (() => void)[] = [];
    const messages: FromWorker[] = [];
    const port: PortLike = {
      postMessage: (m: FromWorker) => {
        messages.push(m);
        if (m.type === 'frame') tasks.push(() => solver.handle({ type: 'ack', frameId: m.frameId }));
      },
    };
    const solver = createSolver(port, {
      now: () => (now += 0.05),
      schedule: (cb) => {
        tasks.push(cb);
        return () => {
          const at = tasks.indexOf(cb);
          if (at >= 0) tasks.splice(at, 1);
        };
      },
    });
    const s = scenario('both', 1e-6);
    const window = { col0: 0, ncols: 3, step0: 8, step1: 12 };
    solver.handle({
      type: 'configure',
      runId: 1,
      scenario: s,
      warmStart: null,
      playing: true,
      speed: 'max',
      sensitivities: window,
    });
    const frames = (): Frame[] => messages.filter((m): m is Frame => m.type === 'frame');
    for (let k = 0; k < 20_000 && frames().at(-1)?.stop == null; k++) tasks.shift()?.();
    solver.dispose();
    expect(messages.filter((m) => m.type === 'error')).toEqual([]);
    const f = frames().at(-1)!;
    expect(f.stop).toBe('converged');
    expect(f.layout).toEqual({ nx: 6, bodies: [{ name: 'ball', x: 0, y: 1, vx: 3, vy: 4 }], defaultBody: 0 });
    expect(f.trajectory.length).toBe(6 * 25);
    expect(f.controls.length).toBe(3 + 3 * 24);
    expect(f.contacts).toEqual([]);
    expect(f.stabilityNumber).toBeCloseTo(6 * 0.05 * 0.05, 15);
    expect(f.stabilityLabel).toBe('k·dt²');
    // The frame's trajectory and sensitivity block are those of its controls, at stride 6.
    const p = new Problem(s);
    expect(Array.from(f.trajectory)).toEqual(Array.from(simulate(p, f.controls)));
    const all = forwardSensitivities(p, f.controls, 0, 3);
    expect(f.sensitivities?.values.length).toBe(4 * 3 * 6);
    expect(Array.from(f.sensitivities!.values)).toEqual(Array.from(all.subarray(8 * 3 * 6, 12 * 3 * 6)));
    expect(f.keyframes.every((k) => k.positionError < 1e-3)).toBe(true);
  });
});

describe('its own preset and control mode (the product half of the seam)', () => {
  test('the preset joins the menu with the system and leaves with it', async () => {
    const { PRESETS, presetById } = await import('../../src/core/index.ts');
    expect(presetById('test-spring-ball-window')).toBe(SPRING_BALL_PRESETS[0]);
    expect(PRESETS.at(-1)).toBe(SPRING_BALL_PRESETS[0]);
    // Preset ids are unique over all systems: a second system with the same preset is refused.
    expect(() => registerSystem({ ...springBall3d, id: 'test-copy' })).toThrow(
      "system 'test-copy': a preset with id 'test-spring-ball-window' is registered",
    );
    expect(systemById('test-copy')).toBeUndefined();
  });

  test('its mode frees the 3-D throw and the pushes; Gauss-Newton brings the ball to the window', () => {
    const s = springBallScenario();
    expect(parseScenario(s)).toEqual({ ok: true, scenario: s });
    const p = new Problem(s);
    expect(p.layout.velocityOffset).toBe(0);
    expect(p.layout.forceOffset).toBe(3);
    expect(p.nu).toBe(3 + 3 * 30);
    const u0 = p.initialControls();
    expect(Array.from(u0.subarray(0, 3))).toEqual([3, 6, 0]);
    const o = createOptimizer(p, u0, s.optimizer);
    while (o.stopReason === null) o.step();
    expect(o.objective).toBeLessThan(1e-3 * p.value(u0));
    const x = simulate(p, o.u);
    expect(x[6 * 30]).toBeCloseTo(4, 1);
    expect(x[6 * 30 + 1]).toBeCloseTo(1, 1);
  });
});
