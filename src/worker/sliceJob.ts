/**
 * The discontinuity lab in the worker: decides when a slice is due, computes it (the core's
 * SliceComputation, src/core/slice.ts) in units between the optimizer's slices, and builds the
 * `sliceResult` message (protocol.ts). It follows landscapeJob.ts's pattern:
 *
 * When. Only while the UI shows the lab (`request.on`). A slice is due when the run, its problem or
 * the request changed, or when the run's iterate moved on (the slice goes through the current
 * iterate); it starts at most every max(intervalMs, costFactor x the last slice's cost), so at large N
 * it takes at most about 1/costFactor of the worker's time. Latest wins: a slice of a replaced run or
 * of an older request is dropped unfinished; one whose iterate has moved on is finished and sent (it
 * is still a true slice of an iterate of this run) and the next starts after the interval.
 *
 * Work. Each pump spends about `sliceMs` on units of the computation (one sample, about 6 N model
 * steps, or one bisection iteration, N steps), reading the clock between units.
 */
import { SliceComputation, contactCounterOf, summarizeSlice, usesNaiveContacts } from '../core/index.ts';
import type { Optimizer, Problem, SliceDirection } from '../core/index.ts';
import type { SliceFrame, SliceRequest } from './protocol.ts';
import { finite } from './protocol.ts';
import { physicalReference } from './physicalReference.ts';

export interface SliceSettings {
  /** Least time between two slices in ms (a few a second while the run iterates). */
  intervalMs: number;
  /** Work per pump in ms (half the solver's slice: the optimizer keeps most of the time). */
  sliceMs: number;
  /** A slice waits at least this many times the last slice's cost, so it takes ≤ 1/costFactor of the time. */
  costFactor: number;
}

export const SLICE_SETTINGS: SliceSettings = { intervalMs: 200, sliceMs: 4, costFactor: 10 };

/** The part of a solver run the slice reads. */
export interface SliceRun {
  runId: number;
  problem: Problem;
  optimizer: Optimizer;
}

interface Computing {
  run: SliceRun;
  requestId: number;
  iteration: number;
  direction: SliceDirection;
  note: string;
  computation: SliceComputation;
  hasContacts: boolean;
  ms: number;
}

const finiteCopy = (a: Float64Array): Float64Array => a.map(finite);

export class SliceJob {
  request: SliceRequest | null = null;
  private computing: Computing | null = null;
  private lastStart = -Infinity;
  private lastMs = 0;
  /** What the last sent slice was of. */
  private sent: { runId: number; requestId: number; iteration: number; problem: Problem } | null = null;

  constructor(
    private readonly now: () => number,
    private readonly settings: SliceSettings = SLICE_SETTINGS,
  ) {}

  private get on(): boolean {
    return this.request?.on === true;
  }

  private interval(): number {
    return Math.max(this.settings.intervalMs, this.settings.costFactor * this.lastMs);
  }

  /** Whether the last sent slice is not of this run's current iterate under the current request. */
  private stale(run: SliceRun): boolean {
    const s = this.sent;
    const req = this.request!;
    return (
      s === null ||
      s.runId !== run.runId ||
      s.problem !== run.problem ||
      s.requestId !== req.requestId ||
      s.iteration !== run.optimizer.iteration
    );
  }

  /** Whether a slice being computed no longer answers the run or the request (latest wins). */
  private dropped(c: Computing, run: SliceRun): boolean {
    return (
      c.run.runId !== run.runId || c.run.problem !== run.problem || c.requestId !== this.request!.requestId
    );
  }

  /** ms until `pump` has work (0: now), or Infinity. */
  wakeDelay(run: SliceRun | null, t: number): number {
    if (!this.on || !run) return Infinity;
    if (this.computing && !this.dropped(this.computing, run)) return 0;
    if (!this.stale(run)) return Infinity;
    // A new run or request starts at once; a moved iterate waits for the interval.
    const s = this.sent;
    const fresh = s === null || s.runId !== run.runId || s.requestId !== this.request!.requestId;
    return fresh ? 0 : Math.max(0, this.lastStart + this.interval() - t);
  }

  /** One pump of slice work for the current run; returns a message to post, or null. */
  pump(run: SliceRun | null): SliceFrame | null {
    if (!this.on || !run) {
      this.computing = null;
      return null;
    }
    if (this.computing && this.dropped(this.computing, run)) this.computing = null;
    const t0 = this.now();
    if (!this.computing) {
      if (this.wakeDelay(run, t0) > 0) return null;
      this.start(run);
    }
    const c = this.computing!;
    let more = true;
    while (more) {
      more = c.computation.step();
      if (this.now() - t0 >= this.settings.sliceMs) break;
    }
    c.ms += this.now() - t0;
    if (more) return null;
    this.computing = null;
    this.lastMs = c.ms;
    this.sent = {
      runId: c.run.runId,
      requestId: c.requestId,
      iteration: c.iteration,
      problem: c.run.problem,
    };
    return this.message(c);
  }

  private start(run: SliceRun): void {
    const req = this.request!;
    const p = run.problem;
    let direction = req.direction;
    let note = '';
    if (direction.kind === 'control' && !(direction.index >= 0 && direction.index < p.nu)) {
      note = `control ${direction.index + 1} does not exist (this scenario has ${p.nu} controls): along the gradient instead`;
      direction = { kind: 'gradient' };
    }
    const counter = contactCounterOf(p, p.model);
    const zoom = Number.isFinite(req.zoom) && req.zoom > 0 ? req.zoom : 1;
    this.lastStart = this.now();
    this.computing = {
      run,
      requestId: req.requestId,
      iteration: run.optimizer.iteration,
      direction: req.direction,
      note,
      // A naive-contact model: FD of the physical (time-of-impact) motion, which its gradient claims to be.
      computation: new SliceComputation(p, counter, run.optimizer.u, direction, {
        zoom,
        reference: physicalReference(p) ?? undefined,
      }),
      hasContacts: counter !== null,
      ms: 0,
    };
  }

  private message(c: Computing): SliceFrame {
    const k = c.computation;
    const p = c.run.problem;
    const params = p.scenario.params;
    return {
      type: 'sliceResult',
      runId: c.run.runId,
      requestId: c.requestId,
      iteration: c.iteration,
      direction: c.direction,
      directionUsed: k.directionUsed,
      controlIndex: k.controlIndex,
      controlName: k.controlIndex >= 0 ? p.layout.shortName(k.controlIndex) : '',
      note: c.note,
      phi0: finite(k.phi0),
      gradientNorm: finite(k.gradientNorm),
      slope0: finite(k.slope0),
      sBottom: finite(k.sBottom),
      halfWidth: finite(k.halfWidth),
      tolerance: finite(k.tolerance),
      s: finiteCopy(k.s),
      phi: finiteCopy(k.phi),
      adjointSlope: finiteCopy(k.adjointSlope),
      forwardSlope: finiteCopy(k.forwardSlope),
      fdSlope: finiteCopy(k.fdSlope),
      fdStep: finiteCopy(k.fdStep),
      contacts: k.contacts.slice(),
      stencilCrossesChange: k.stencilCrossesChange.slice(),
      changes: k.changes.map((ch) => ({
        sLeft: finite(ch.sLeft),
        sRight: finite(ch.sRight),
        countLeft: ch.countLeft,
        countRight: ch.countRight,
        phiLeft: finite(ch.phiLeft),
        phiRight: finite(ch.phiRight),
        slopeLeft: finite(ch.slopeLeft),
        slopeRight: finite(ch.slopeRight),
      })),
      changesTruncated: k.changesTruncated,
      hasContacts: c.hasContacts,
      naiveContacts: c.hasContacts && usesNaiveContacts(p.system, params),
      referencePhi: k.referencePhi ? finiteCopy(k.referencePhi) : null,
      summary: sanitizeSummary(summarizeSlice(k)),
      modelSteps: k.modelSteps,
      computeMs: c.ms,
    };
  }
}

function sanitizeSummary(s: ReturnType<typeof summarizeSlice>): ReturnType<typeof summarizeSlice> {
  return {
    ...s,
    worstAdjointForward: finite(s.worstAdjointForward),
    worstAdjointFd: finite(s.worstAdjointFd),
    changes: s.changes.map((ch) => ({ ...ch, s: finite(ch.s), jump: finite(ch.jump) })),
  };
}
