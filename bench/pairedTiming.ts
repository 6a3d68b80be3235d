/**
 * Timing helpers shared by the core benchmarks (core, bounce, rope): samples timed by this process's
 * CPU time, and ratios measured in interleaved pairs, so that a load which comes and goes on a shared
 * machine hits both sides of a ratio alike.
 *
 * Clock: process.cpuUsage (user + system). On a shared machine the wall clock also counts the time
 * other processes held the CPU (with a load average of 20 on 2 cores a ratio's pairs spread 0.2-0.7 by
 * wall time, 0.40-0.43 by CPU time), while the CPU time of a single-threaded loop is what it costs.
 * BENCH_CLOCK=wall times by the wall clock instead.
 */
import { median } from './benchUtil.ts';

export { median };

/** The clock of every sample, in ms (see the file's comment). */
export const clockMs =
  process.env.BENCH_CLOCK === 'wall'
    ? (): number => performance.now()
    : (): number => {
        const c = process.cpuUsage();
        return (c.user + c.system) / 1000;
      };

/** Calls of `fn` that make one sample last about `sampleMs` (doubling from 1, which warms it up). */
export function calibrate(fn: () => void, sampleMs: number): number {
  let reps = 1;
  for (;;) {
    const t0 = clockMs();
    for (let r = 0; r < reps; r++) fn();
    const ms = clockMs() - t0;
    if (ms >= sampleMs / 2) return Math.max(1, Math.round((reps * sampleMs) / ms));
    reps *= 2;
  }
}

/** ns per call of `fn` over one sample of `reps` calls. */
export function sample(fn: () => void, reps: number): number {
  const t0 = clockMs();
  for (let r = 0; r < reps; r++) fn();
  return ((clockMs() - t0) * 1e6) / reps;
}

/** Median ns per call of `fn` over `samples` samples of about `sampleMs` each. */
export function timePerCall(fn: () => void, sampleMs: number, samples = 7): number {
  const reps = calibrate(fn, sampleMs);
  const ns: number[] = [];
  for (let k = 0; k < samples; k++) ns.push(sample(fn, reps));
  return median(ns);
}

/** A ratio measured in interleaved pairs: its median and spread, and each side's ns per call. */
export interface PairedRatio {
  /** Median over pairs of time(b) / time(a). */
  ratio: number;
  lo: number;
  hi: number;
  /** Each side's median ns per call. */
  nsA: number;
  nsB: number;
  /** Each side's fastest sample, ns per call (the least disturbed by other load). */
  minA: number;
  minB: number;
}

/**
 * time(b) / time(a) per call, from `pairs` interleaved pairs of samples (the order alternates within
 * pairs, A B then B A, so neither side always goes first).
 */
export function pairedRatio(a: () => void, b: () => void, pairs: number, sampleMs: number): PairedRatio {
  const repsA = calibrate(a, sampleMs);
  const repsB = calibrate(b, sampleMs);
  const ratios: number[] = [];
  const nsA: number[] = [];
  const nsB: number[] = [];
  for (let k = 0; k < pairs; k++) {
    let ta: number;
    let tb: number;
    if (k % 2 === 0) {
      ta = sample(a, repsA);
      tb = sample(b, repsB);
    } else {
      tb = sample(b, repsB);
      ta = sample(a, repsA);
    }
    nsA.push(ta);
    nsB.push(tb);
    ratios.push(tb / ta);
  }
  return {
    ratio: median(ratios),
    lo: Math.min(...ratios),
    hi: Math.max(...ratios),
    nsA: median(nsA),
    nsB: median(nsB),
    minA: Math.min(...nsA),
    minB: Math.min(...nsB),
  };
}
