/**
 * The physical motion a naive-contact problem stands for: the same scenario with its
 * contact handling set to time of impact (core physicalParams), compiled once per problem and kept
 * while that problem lives (a WeakMap: a replaced run's reference goes with it). The discontinuity
 * lab's finite differences and the readout's check compare the naive gradient with this motion's.
 */
import { Problem, contactCounterOf, physicalParams } from '../core/index.ts';
import type { ContactCounter } from '../core/index.ts';

export interface PhysicalReference {
  problem: Problem;
  counter: ContactCounter | null;
}

const cache = new WeakMap<Problem, PhysicalReference | null>();

/** The time-of-impact twin of a naive-contact problem, or null (nothing naive, or it does not compile). */
export function physicalReference(p: Problem): PhysicalReference | null {
  if (cache.has(p)) return cache.get(p)!;
  let ref: PhysicalReference | null = null;
  const params = physicalParams(p.system, p.scenario.params);
  if (params) {
    try {
      const problem = new Problem(
        { ...p.scenario, params: params as typeof p.scenario.params },
        p.gradientMethod,
      );
      ref = { problem, counter: contactCounterOf(problem, problem.model) };
    } catch {
      ref = null; // a system without a time-of-impact choice: compared with FD of itself only
    }
  }
  cache.set(p, ref);
  return ref;
}
