/**
 * FROZEN COPY (for bench/core.bench.ts only): the adjoint value + gradient exactly as src/core did it
 * before the System seam (commit 46698a4: simulate.ts, adjoint.ts and objective.ts's state gradient,
 * with the stride-4 literals of that code), over the frozen kernels of pointMassV1.ts. The bench times
 * it interleaved against today's Problem.valueAndGradient(u, g, 'adjoint') through the Model interface.
 * Keyframes are position-only with weight 1 here, as in the bench's scenarios. Do not edit.
 */
import { NA, NX, PointMass2D } from './pointMassV1.ts';

export interface LegacyProblem {
  model: PointMass2D;
  steps: number;
  startPosition: [number, number];
  /** Keyframe steps (ascending, distinct) and their target positions [x, y]. */
  keyframeSteps: number[];
  targets: [number, number][];
  /** True when u = [v0x, v0y, a_0x, a_0y, ...] ('both'); else u = [v0x, v0y]. */
  forces: boolean;
  effort: number;
  x: Float64Array;
  l: Float64Array;
  zeroInput: Float64Array;
}

export function legacyProblem(
  params: { dt: number; gravity: number; drag: number; wind: [number, number] },
  steps: number,
  startPosition: [number, number],
  keyframes: { step: number; position: [number, number] }[],
  forces: boolean,
  effort: number,
): LegacyProblem {
  return {
    model: new PointMass2D(params),
    steps,
    startPosition,
    keyframeSteps: keyframes.map((k) => k.step),
    targets: keyframes.map((k) => k.position),
    forces,
    effort: forces ? effort : 0,
    x: new Float64Array(NX * (steps + 1)),
    l: new Float64Array(NX),
    zeroInput: new Float64Array(NA),
  };
}

/** 2 (p_i - p̂) added to l for the keyframe at step i (the old objective.addStateGradient). */
function addStateGradient(p: LegacyProblem, q: number): void {
  const o = NX * p.keyframeSteps[q]!;
  const t = p.targets[q]!;
  p.l[0]! += 2 * (p.x[o]! - t[0]);
  p.l[1]! += 2 * (p.x[o + 1]! - t[1]);
}

/** The old simulate + adjointGradient: writes dphi/du into grad, returns phi. */
export function legacyAdjointGradient(p: LegacyProblem, u: Float64Array, grad: Float64Array): number {
  const { model, x, steps, l } = p;
  x[0] = p.startPosition[0];
  x[1] = p.startPosition[1];
  x[2] = u[0]!;
  x[3] = u[1]!;
  if (p.forces) model.simulateSweep(x, 0, steps, u, 2, NA);
  else model.simulateSweep(x, 0, steps, p.zeroInput, 0, 0);
  for (let r = 0; r < l.length; r++) l[r] = 0;
  for (let j = 0; j < grad.length; j++) grad[j] = 0;
  const last = p.keyframeSteps.length - 1;
  if (p.keyframeSteps[last] === steps) addStateGradient(p, last);
  const forceGrad = p.forces ? grad : null;
  let to = steps;
  for (let q = last; q >= 0; q--) {
    const s = p.keyframeSteps[q]!;
    if (s >= to) continue;
    model.adjointSweep(l, 0, forceGrad, 2, x, s, to);
    addStateGradient(p, q);
    to = s;
  }
  if (to > 0) model.adjointSweep(l, 0, forceGrad, 2, x, 0, to);
  grad[0]! += l[2]!;
  grad[1]! += l[3]!;
  let phi = 0;
  for (let q = 0; q <= last; q++) {
    const o = NX * p.keyframeSteps[q]!;
    const ex = x[o]! - p.targets[q]![0];
    const ey = x[o + 1]! - p.targets[q]![1];
    phi += ex * ex + ey * ey;
  }
  if (p.effort > 0) {
    const twoLambda = 2 * p.effort;
    let e = 0;
    for (let j = 0; j < NA * steps; j++) {
      const a = u[2 + j]!;
      grad[2 + j]! += twoLambda * a;
      e += a * a;
    }
    phi += p.effort * e;
  }
  return phi;
}
