/**
 * The loss landscape in the worker: decides when a grid of phi is due, computes it in slices between
 * the optimizer's slices (so the iteration stream never waits more than about `sliceMs` for it), and
 * builds the `landscape` message (protocol.ts) with contour lines, the run's path from the iterate
 * ring and the Hessian's eigen-directions. The numerics are the core's (landscape.ts, contours.ts).
 *
 * When. Only while the UI shows the landscape (`on`). A grid is due when the problem changed (a new
 * run: the target moved, the method or a setting changed), when the path leaves the grid's box (plane
 * mode), or at every new iterate (slice mode: the slice goes through the current iterate); it starts
 * at most every max(intervalMs, costFactor x the last grid's cost), so at large N it takes at most
 * about 1/costFactor of the worker's time, and the latest request wins (a grid of a replaced run is
 * dropped unfinished). Between grids, new iterates are sent as path updates at most every
 * `pathIntervalMs`, with the last grid's contours.
 *
 * Box. Plane mode: the bounding square of the path and of the Newton point u - H^-1 g (the bowl's
 * predicted bottom), padded; kept while its content stays inside (a tenth of its width from the edges)
 * and fills at least a quarter of it, so the axes hold still while the arc converges or the target is
 * dragged a little.
 */
import {
  LANDSCAPE_MAX_STEPS,
  controlPlane,
  gridCoordinate,
  isolines,
  landscapePoints,
  landscapeSide,
  logLevels,
  planeCoordinates,
  planeHessian,
  sliceDirections,
  symmetricEigen2,
} from '../core/index.ts';
import type { LandscapeGrid, LandscapePlane, Optimizer, Problem } from '../core/index.ts';
import type { IterateRing } from './iterateRing.ts';
import type { LandscapeFrame } from './protocol.ts';
import { finite, LANDSCAPE_PLANE_MAX_CONTROLS } from './protocol.ts';

export interface LandscapeSettings {
  /** Least time between two grids in ms (10 a second at most: live while dragging). */
  intervalMs: number;
  /** Least time between two path updates in ms. */
  pathIntervalMs: number;
  /** Work per slice in ms (half the solver's slice: the optimizer keeps most of the time). */
  sliceMs: number;
  /** A grid waits at least this many times the last grid's cost (ms), so it takes ≤ 1/costFactor of the time. */
  costFactor: number;
  /** Model steps one grid may cost (side² N). */
  maxSteps: number;
}

export const LANDSCAPE_SETTINGS: LandscapeSettings = {
  intervalMs: 100,
  pathIntervalMs: 100,
  sliceMs: 4,
  costFactor: 20,
  maxSteps: LANDSCAPE_MAX_STEPS,
};

/** The part of a solver run the landscape reads. */
export interface LandscapeRun {
  runId: number;
  problem: Problem;
  optimizer: Optimizer;
}

/** What a grid is of: its kind, plane, box, the iterate it was centred on and the Hessian there. */
interface GridSetup {
  mode: 'plane' | 'slice';
  note: string;
  axes: [string, string];
  plane: LandscapePlane;
  grid: LandscapeGrid;
  iteration: number;
  hessian: LandscapeFrame['hessian'];
}

/** A finished grid: its plane, box and contour lines (kept for path updates and the next box). */
interface GridResult extends GridSetup {
  runId: number;
  logPhi: Float64Array;
  levels: Float64Array;
  lineXY: Float64Array;
  lineStarts: Int32Array;
  lineLevel: Int32Array;
  gridSteps: number;
  computeMs: number;
  nu: number;
}

/** A grid being computed over several slices. */
interface Computing extends GridSetup {
  run: LandscapeRun;
  phi: Float64Array;
  /** Next grid point to compute (row order). */
  next: number;
  steps: number;
  ms: number;
}

/** log10 phi, finite: floored at 1e-300, overflow and NaN as 308 (above any real level). */
const logOf = (phi: number): number => (Number.isFinite(phi) ? Math.log10(Math.max(phi, 1e-300)) : 308);

export class LandscapeJob {
  /** Whether the UI shows the landscape. */
  on = false;
  private problem: Problem | null = null;
  private gridDue = true;
  private computing: Computing | null = null;
  private result: GridResult | null = null;
  private lastGridTime = -Infinity;
  private lastGridMs = 0;
  private lastSendTime = -Infinity;
  /** Run and newest iteration of the last message (so an unchanged path is not resent). */
  private sentRunId = -1;
  private sentIteration = -1;
  private sentOff = -1;
  // Scratch, grown on demand (one per problem shape).
  private scratchU = new Float64Array(0);
  private jv1 = new Float64Array(0);
  private jv2 = new Float64Array(0);
  private readonly h3 = new Float64Array(3);
  private readonly eig = new Float64Array(4);
  private readonly ab = new Float64Array(2);

  constructor(
    private readonly ring: IterateRing,
    private readonly now: () => number,
    private readonly settings: LandscapeSettings = LANDSCAPE_SETTINGS,
  ) {}

  private interval(): number {
    return Math.max(this.settings.intervalMs, this.settings.costFactor * this.lastGridMs);
  }

  /** Follows the current run: a new problem makes a grid due and drops one being computed. */
  private follow(run: LandscapeRun): void {
    // A grid half computed for an earlier run is dropped: a retargeted run shares its Problem, whose
    // targets moved in place, so finishing it would mix two objectives in one picture.
    if (this.computing && this.computing.run.runId !== run.runId) {
      this.computing = null;
      this.gridDue = true;
    }
    if (run.problem === this.problem) return;
    this.problem = run.problem;
    this.gridDue = true;
    this.computing = null;
    const p = run.problem;
    if (this.scratchU.length !== p.nu) this.scratchU = new Float64Array(p.nu);
    if (this.jv1.length !== p.residualCount) {
      this.jv1 = new Float64Array(p.residualCount);
      this.jv2 = new Float64Array(p.residualCount);
    }
  }

  /** Whether a new grid is wanted now (apart from the rate limit). */
  private wantsGrid(run: LandscapeRun): boolean {
    if (this.gridDue) return true;
    const r = this.result;
    if (!r || r.runId !== run.runId) return true;
    if (r.mode === 'slice') return this.ring.newest !== r.iteration;
    // Plane: the path left the box.
    const { a0, a1, b0, b1 } = r.grid;
    const u = this.ring.data;
    for (let it = this.ring.oldest; it <= this.ring.newest; it++) {
      const o = this.ring.offsetOf(it);
      if (u[o]! < a0 || u[o]! > a1 || u[o + 1]! < b0 || u[o + 1]! > b1) return true;
    }
    return false;
  }

  /** ms until `pump` has work (0: now), or Infinity. */
  wakeDelay(run: LandscapeRun | null, t: number): number {
    if (!this.on || !run || this.ring.count === 0) return Infinity;
    if (this.computing && this.computing.run === run) return 0;
    if (run.problem !== this.problem) return Math.max(0, this.lastGridTime + this.interval() - t);
    if (landscapeSide(run.problem.steps, this.settings.maxSteps) === 0)
      return this.sentOff === run.runId ? Infinity : 0;
    let delay = Infinity;
    if (this.wantsGrid(run)) delay = Math.max(0, this.lastGridTime + this.interval() - t);
    if (this.result && (this.sentRunId !== run.runId || this.sentIteration !== this.ring.newest))
      delay = Math.min(delay, Math.max(0, this.lastSendTime + this.settings.pathIntervalMs - t));
    return delay;
  }

  /** One slice of landscape work for the current run; returns a message to post, or null. */
  pump(run: LandscapeRun | null, stabilityLimit: number | null): LandscapeFrame | null {
    if (!this.on || !run || this.ring.count === 0) return null;
    this.follow(run);
    const p = run.problem;
    const t = this.now();
    const side = landscapeSide(p.steps, this.settings.maxSteps);
    if (side === 0) {
      if (this.sentOff === run.runId) return null;
      this.sentOff = run.runId;
      return this.offFrame(run, side);
    }
    if (!this.computing && this.wantsGrid(run) && t - this.lastGridTime >= this.interval())
      this.start(run, side);
    if (this.computing) {
      if (this.work(t)) return this.message(run, stabilityLimit);
      return null;
    }
    const r = this.result;
    if (!r) return null;
    if (this.sentRunId === run.runId && this.sentIteration === this.ring.newest) return null;
    if (t - this.lastSendTime < this.settings.pathIntervalMs) return null;
    return this.message(run, stabilityLimit);
  }

  /** Chooses the plane and box of a new grid at the newest iterate. */
  private start(run: LandscapeRun, side: number): void {
    const p = run.problem;
    const nu = p.nu;
    const ring = this.ring;
    const iteration = ring.newest;
    const u = Float64Array.from(ring.view(iteration));
    let plane: LandscapePlane;
    let mode: 'plane' | 'slice';
    let note: string;
    let axes: [string, string];
    if (nu === 2) {
      mode = 'plane';
      plane = controlPlane();
      note = '';
      axes = [p.layout.shortName(0), p.layout.shortName(1)];
    } else {
      mode = 'slice';
      plane = { origin: u, d1: new Float64Array(nu), d2: new Float64Array(nu) };
      const step = (k: number): Float64Array | null => {
        if (!ring.has(iteration - k - 1)) return null;
        const a = ring.view(iteration - k);
        const b = ring.view(iteration - k - 1);
        const s = new Float64Array(nu);
        for (let j = 0; j < nu; j++) s[j] = a[j]! - b[j]!;
        return s;
      };
      const basis = sliceDirections(step(0), step(1), run.optimizer.gradient, plane.d1, plane.d2);
      if (basis === null) {
        // No direction at all (a zero gradient before any step): a slice along the first two controls.
        plane.d1[0] = 1;
        plane.d2[1] = 1;
      }
      note = basis ?? 'the first two controls';
      axes = ['d1', 'd2'];
    }
    const hessian = this.hessianAt(p, u, plane);
    // Content: the path and the Newton point, in plane coordinates.
    let a0 = Infinity;
    let a1 = -Infinity;
    let b0 = Infinity;
    let b1 = -Infinity;
    const include = (a: number, b: number): void => {
      if (!Number.isFinite(a) || !Number.isFinite(b)) return;
      a0 = Math.min(a0, a);
      a1 = Math.max(a1, a);
      b0 = Math.min(b0, b);
      b1 = Math.max(b1, b);
    };
    for (let it = ring.oldest; it <= ring.newest; it++) {
      planeCoordinates(ring.data, ring.offsetOf(it), plane, this.ab, 0);
      include(this.ab[0]!, this.ab[1]!);
    }
    planeCoordinates(u, 0, plane, this.ab, 0);
    const ca = this.ab[0]!;
    const cb = this.ab[1]!;
    const pathExtent = Math.max(a1 - a0, b1 - b0, 0);
    let uMax = 0;
    for (let j = 0; j < nu; j++) uMax = Math.max(uMax, Math.abs(u[j]!));
    const minExtent = 0.05 * (1 + uMax);
    // The Newton point of the plane's quadratic model: (a, b) - H^-1 (g.d1, g.d2), unless H is singular
    // or the point is far beyond the path (then the bowl is too flat to show its bottom).
    const g = run.optimizer.gradient;
    let ga = 0;
    let gb = 0;
    for (let j = 0; j < nu; j++) {
      ga += g[j]! * plane.d1[j]!;
      gb += g[j]! * plane.d2[j]!;
    }
    const [h11, h12, h22] = [this.h3[0]!, this.h3[1]!, this.h3[2]!];
    const det = h11 * h22 - h12 * h12;
    // A bottom far beyond the path (a nearly flat direction) is clipped to `reach` from the iterate,
    // towards it, so the box shows the way down without shrinking the path to a dot.
    const reach = 10 * Math.max(pathExtent, minExtent);
    const near = (a: number, b: number): void => {
      const d = Math.hypot(a - ca, b - cb);
      if (!Number.isFinite(d)) return;
      const f = d > reach ? reach / d : 1;
      include(ca + f * (a - ca), cb + f * (b - cb));
    };
    if (det > 1e-12 * (h11 * h11 + h22 * h22) && det > 0)
      near(ca - (h22 * ga - h12 * gb) / det, cb - (-h12 * ga + h11 * gb) / det);
    // And the bottom along each axis alone (a 1-D Newton step), which exists even where the plane's
    // H is singular: a slice along the gradient and a control axis that phi barely feels, say.
    if (h11 > 0) near(ca - ga / h11, cb);
    if (h22 > 0) near(ca, cb - gb / h22);
    include(ca, cb);
    const extent = Math.max(1.3 * Math.max(a1 - a0, b1 - b0), minExtent);
    let grid: LandscapeGrid = {
      a0: (a0 + a1) / 2 - extent / 2,
      a1: (a0 + a1) / 2 + extent / 2,
      b0: (b0 + b1) / 2 - extent / 2,
      b1: (b0 + b1) / 2 + extent / 2,
      side,
    };
    // Plane mode keeps the previous box while the content stays inside, at least a tenth of the box's
    // width from each edge, and fills a quarter of it. The margin keeps the bowl's bottom (the Newton
    // point) away from the edge, so its inner contours are whole rings: a retarget whose new bottom
    // sat 0.08 of the width from the old box's edge showed those rings cut off (a fresh box leaves
    // (1 - 1/1.3) / 2 = 0.115 of its width).
    const prev = this.result;
    if (mode === 'plane' && prev && prev.mode === 'plane' && prev.nu === nu) {
      const q = prev.grid;
      const m = 0.1 * (q.a1 - q.a0);
      const inside = a0 >= q.a0 + m && a1 <= q.a1 - m && b0 >= q.b0 + m && b1 <= q.b1 - m;
      const big = Math.max(a1 - a0, b1 - b0, minExtent) >= 0.25 * (q.a1 - q.a0);
      if (inside && big) grid = { ...q, side };
    }
    this.computing = {
      run,
      mode,
      note,
      axes,
      plane,
      grid,
      iteration,
      hessian,
      phi: new Float64Array(side * side),
      next: 0,
      steps: 0,
      ms: 0,
    };
    this.gridDue = false;
    this.lastGridTime = this.now();
  }

  /** The plane's Hessian at u (into h3) and its eigen-decomposition. */
  private hessianAt(p: Problem, u: Float64Array, plane: LandscapePlane): LandscapeFrame['hessian'] {
    planeHessian(p, u, plane.d1, plane.d2, this.jv1, this.jv2, this.h3);
    const e = symmetricEigen2(this.h3[0]!, this.h3[1]!, this.h3[2]!, this.eig);
    const ok = [e[0]!, e[1]!, e[2]!, e[3]!].every(Number.isFinite);
    return ok ? { lambda1: e[0]!, lambda2: e[1]!, c: e[2]!, s: e[3]! } : null;
  }

  /**
   * Grid points for about sliceMs (a chunk between clock reads of about 2,000 model steps: the whole
   * lecture grid at once, one simulation at a time at N = 100,000); true when the grid is complete
   * (then it becomes the result).
   */
  private work(t0: number): boolean {
    const c = this.computing!;
    const p = c.run.problem;
    const total = c.grid.side * c.grid.side;
    const chunk = Math.max(1, Math.floor(2000 / p.steps));
    while (c.next < total) {
      const end = Math.min(total, c.next + chunk);
      c.steps += landscapePoints(p, c.plane, c.grid, c.phi, this.scratchU, c.next, end);
      c.next = end;
      if (this.now() - t0 >= this.settings.sliceMs) break;
    }
    c.ms += this.now() - t0;
    if (c.next < total) return false;
    this.finish(c);
    return true;
  }

  /** Contour lines of log10 phi for a finished grid. */
  private finish(c: Computing): void {
    const side = c.grid.side;
    const logPhi = new Float64Array(side * side);
    let lo = Infinity;
    let hi = -Infinity;
    for (let k = 0; k < logPhi.length; k++) {
      const l = logOf(c.phi[k]!);
      logPhi[k] = l;
      if (l < 308) {
        lo = Math.min(lo, l);
        hi = Math.max(hi, l);
      }
    }
    const levels = logLevels(lo, hi);
    const xy: number[] = [];
    const starts: number[] = [];
    const levelOf: number[] = [];
    const { a0, a1, b0, b1 } = c.grid;
    levels.forEach((level, li) => {
      const lines = isolines(logPhi, side, side, level);
      for (let q = 0; q + 1 < lines.starts.length; q++) {
        starts.push(xy.length / 2);
        levelOf.push(li);
        for (let k = lines.starts[q]!; k < lines.starts[q + 1]!; k++)
          xy.push(
            gridCoordinate(a0, a1, side, lines.xy[2 * k]!),
            gridCoordinate(b0, b1, side, lines.xy[2 * k + 1]!),
          );
      }
    });
    starts.push(xy.length / 2);
    this.lastGridMs = c.ms;
    this.result = {
      runId: c.run.runId,
      mode: c.mode,
      note: c.note,
      axes: c.axes,
      plane: c.plane,
      grid: c.grid,
      iteration: c.iteration,
      logPhi,
      levels: Float64Array.from(levels),
      lineXY: Float64Array.from(xy),
      lineStarts: Int32Array.from(starts),
      lineLevel: Int32Array.from(levelOf),
      hessian: c.hessian,
      gridSteps: c.steps,
      computeMs: c.ms,
      nu: c.run.problem.nu,
    };
    this.computing = null;
  }

  /** The message for the current run: the last grid, the path now, the Hessian at the newest iterate. */
  private message(run: LandscapeRun, stabilityLimit: number | null): LandscapeFrame {
    const r = this.result!;
    const ring = this.ring;
    const path = new Float64Array(2 * ring.count);
    for (let it = ring.oldest, k = 0; it <= ring.newest; it++, k++) {
      if (r.mode === 'plane') {
        const o = ring.offsetOf(it);
        path[2 * k] = ring.data[o]!;
        path[2 * k + 1] = ring.data[o + 1]!;
      } else planeCoordinates(ring.data, ring.offsetOf(it), r.plane, path, 2 * k);
    }
    // Plane mode: the Hessian at the newest iterate (cheap: two tangent passes); a slice keeps its own.
    let hessian = r.hessian;
    let iteration = r.iteration;
    if (r.mode === 'plane' && run.problem.nu === 2) {
      hessian = this.hessianAt(run.problem, Float64Array.from(ring.view(ring.newest)), r.plane);
      iteration = ring.newest;
    }
    const limit =
      r.mode === 'plane' ? (hessian && hessian.lambda1 > 0 ? 2 / hessian.lambda1 : null) : stabilityLimit;
    this.sentRunId = run.runId;
    this.sentIteration = ring.newest;
    this.lastSendTime = this.now();
    return {
      type: 'landscape',
      runId: run.runId,
      mode: r.mode,
      note: r.note,
      iteration,
      axes: r.axes,
      a0: r.grid.a0,
      a1: r.grid.a1,
      b0: r.grid.b0,
      b1: r.grid.b1,
      side: r.grid.side,
      logPhi: r.logPhi.slice(),
      levels: r.levels.slice(),
      lineXY: r.lineXY.slice(),
      lineStarts: r.lineStarts.slice(),
      lineLevel: r.lineLevel.slice(),
      path: path.map(finite),
      pathFrom: ring.oldest,
      hessian,
      stabilityLimit: limit !== null && Number.isFinite(limit) ? limit : null,
      gridSteps: r.gridSteps,
      computeMs: r.computeMs,
      plane:
        r.mode === 'slice' && r.plane.origin.length <= LANDSCAPE_PLANE_MAX_CONTROLS
          ? { origin: r.plane.origin.slice(), d1: r.plane.d1.slice(), d2: r.plane.d2.slice() }
          : null,
    };
  }

  private offFrame(run: LandscapeRun, _side: number): LandscapeFrame {
    const n = run.problem.steps;
    return {
      type: 'landscape',
      runId: run.runId,
      mode: 'off',
      note: `Off: at N = ${n} steps even a 9 × 9 grid costs ${(81 * n).toExponential(1)} model steps, above the ${this.settings.maxSteps.toExponential(0)} a landscape may take.`,
      iteration: this.ring.newest,
      axes: ['', ''],
      a0: 0,
      a1: 0,
      b0: 0,
      b1: 0,
      side: 0,
      logPhi: new Float64Array(0),
      levels: new Float64Array(0),
      lineXY: new Float64Array(0),
      lineStarts: new Int32Array(0),
      lineLevel: new Int32Array(0),
      path: new Float64Array(0),
      pathFrom: this.ring.oldest,
      hessian: null,
      stabilityLimit: null,
      gridSteps: 0,
      computeMs: 0,
      plane: null,
    };
  }
}
