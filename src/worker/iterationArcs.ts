/**
 * The arcs of a run's first iterations, for the slide's "Trajectories" figure (iterations 0, 1, 2, ...
 * of one run, each in its own colour). The worker records iteration k's positions right after the
 * update that made it, so no iteration is missed however fast the run goes or however seldom frames
 * leave; frames carry the arcs not sent before.
 *
 * Bounded: at most `maxArcs` iterations per run (the figure stays readable, and the slide shows a
 * handful), each thinned to at most `maxPoints` positions (steps 0, stride, 2 stride, ..., and N). The
 * buffer is allocated once per run; recording allocates nothing.
 */
import { simulate } from '../core/index.ts';
import type { Problem } from '../core/index.ts';
import type { IterationArc } from './protocol.ts';
import { finite } from './protocol.ts';

export class IterationArcs {
  private readonly problem: Problem;
  private readonly maxArcs: number;
  /** Every stride-th step is kept, and the last. */
  readonly stride: number;
  /** Positions per arc: [x, y] pairs. */
  private readonly points: number;
  /** maxArcs arcs of `points` positions, flat. */
  private readonly buffer: Float64Array;
  /** Iteration of each recorded arc, in recording order. */
  private readonly iterations: Int32Array;
  private count = 0;
  private sent = 0;

  constructor(problem: Problem, maxArcs: number, maxPoints: number) {
    this.problem = problem;
    this.maxArcs = maxArcs;
    const n1 = problem.steps + 1;
    this.stride = Math.max(1, Math.ceil((n1 - 1) / Math.max(1, maxPoints - 1)));
    // Steps 0, stride, ..., the last multiple below N, then N itself.
    this.points = Math.floor((n1 - 1) / this.stride) + 1 + ((n1 - 1) % this.stride === 0 ? 0 : 1);
    this.buffer = new Float64Array(maxArcs * 2 * this.points);
    this.iterations = new Int32Array(maxArcs);
  }

  /** Forgets every arc: a new run on the same problem (a target moved; the buffer is kept). */
  reset(): void {
    this.count = 0;
    this.sent = 0;
  }

  /** Whether iteration `iteration` would still be recorded. */
  wants(iteration: number): boolean {
    return this.count < this.maxArcs && iteration < this.maxArcs;
  }

  /** Records the arc of controls u as iteration `iteration` (simulates u; leaves its trajectory in the problem). */
  record(iteration: number, u: Float64Array): void {
    if (!this.wants(iteration)) return;
    const x = simulate(this.problem, u);
    const n = this.problem.steps;
    // The arc of the model's default body (the ball; a rope's tip), at the model's stride.
    const model = this.problem.model;
    const nx = model.nx;
    const body = model.bodies[model.defaultBody]!;
    const ix = body.x,
      iy = body.y;
    let w = 2 * this.points * this.count;
    for (let i = 0; i <= n; i += this.stride) {
      this.buffer[w++] = finite(x[nx * i + ix]!);
      this.buffer[w++] = finite(x[nx * i + iy]!);
    }
    if (n % this.stride !== 0) {
      this.buffer[w] = finite(x[nx * n + ix]!);
      this.buffer[w + 1] = finite(x[nx * n + iy]!);
    }
    this.iterations[this.count++] = iteration;
  }

  /** Fresh copies of the arcs recorded since the last take. */
  take(): IterationArc[] {
    const out: IterationArc[] = [];
    for (; this.sent < this.count; this.sent++) {
      const o = 2 * this.points * this.sent;
      out.push({
        iteration: this.iterations[this.sent]!,
        positions: this.buffer.slice(o, o + 2 * this.points),
        stride: this.stride,
      });
    }
    return out;
  }
}
