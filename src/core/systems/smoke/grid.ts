/**
 * The smoke's grid and its kernels, each beside its tangent and adjoint: a 2-D incompressible fluid on
 * an n × n grid over the unit square (cell size h = 1/n), solid walls, in Bridson's conventions
 * ("Fluid Simulation for Computer Graphics", 2nd ed., ch. 2-5): a staggered (MAC) velocity and a
 * cell-centred density. docs/model.md, section "Smoke", has every formula in words.
 *
 * Layout of one state x (flat Float64Array, nx = 2 n (n + 1) + n²):
 *   u  x-velocity on the vertical faces, u(i, j) at (i h, (j + ½) h), i = 0..n, j = 0..n-1,
 *      index U(i, j) = j (n + 1) + i
 *   v  y-velocity on the horizontal faces, v(i, j) at ((i + ½) h, j h), i = 0..n-1, j = 0..n,
 *      index vo + V(i, j) = vo + j n + i, vo = n (n + 1)
 *   ρ  density at the cell centres ((i + ½) h, (j + ½) h), index ro + j n + i, ro = 2 n (n + 1).
 * Velocities are in side lengths of the square per second (m/s on a 1 m square); the kernels work in
 * index coordinates, so a velocity u moves a sample by dt n u cells per step.
 *
 * Walls: the faces on the boundary (u at i = 0, n; v at j = 0, n) carry zero normal velocity. Every
 * kernel writes 0 there; the free ("interior") faces are listed in `faces` (u faces first, row by row,
 * then v faces), which is also the order of the per-step forces and of the initial-velocity controls.
 *
 * One step S(x_i, a_i), in this order (the model):
 *   1. w1 = u_i + dt F a_i                      forces on the interior faces (F: identity on `faces`,
 *                                               or the wind basis, a k × k lattice of smooth bumps)
 *   2. w2 = w1 + dt β B ρ_i                     buoyancy: v faces get β times the mean density of
 *                                               their two cells (β in 1/s² per unit density)
 *   3. w3 = A(w2; w2)                           semi-Lagrangian self-advection (backtrace by the
 *                                               face's own velocity, bilinear sampling, clamped)
 *   4. u_{i+1} = P w3                           pressure projection (exact, or K Jacobi sweeps)
 *   5. ρ_{i+1} = R(ρ_i; u_{i+1})                semi-Lagrangian advection of density by u_{i+1}
 * Steps 3 and 5 are nonlinear (the sample point moves with the velocity); 1, 2 and 4 are linear.
 *
 * Semi-Lagrangian sampling (steps 3 and 5). A sample at index position (i, j) of its own grid moves
 * back to g = (i - dt n U_x, j - dt n U_y), where U is the velocity at the sample (the face's own
 * component and the mean of the four nearest faces of the other component; for a cell, the mean of
 * its two faces in each direction). g is clamped to the grid's extent (u: [0, n] × [0, n-1];
 * v: [0, n-1] × [0, n]; ρ: [0, n-1]²): a backtrace that leaves the square samples its edge, and a
 * clamped coordinate has zero derivative. The value is bilinear in the four samples around g:
 *   q(g) = (1-fx)(1-fy) q00 + fx (1-fy) q10 + (1-fx) fy q01 + fx fy q11,   (i0, j0) = ⌊g⌋, (fx, fy) = g - (i0, j0)
 * with i0 at most the last cell's start (so g on the far edge takes fx = 1). Its derivative in g is
 * the cell's slope, ∂q/∂gx = (1-fy)(q10 - q00) + fy (q11 - q01), the same in y; the tangent and the
 * adjoint add that path, ∂g/∂U = -dt n, to the sampled values' own.
 *
 * Projection (step 4). With the divergence d = D w (d(c) = u(i+1,j) - u(i,j) + v(i,j+1) - v(i,j), the
 * wall faces read as 0) and the gradient G φ on interior faces (u(i,j) face: φ(i,j) - φ(i-1,j)),
 * D = -Gᵀ and D G = -L, L the cells' graph Laplacian with Neumann walls ((L φ)(c) = Σ over the
 * neighbours c' of φ(c) - φ(c')). P w = w - G φ with L φ = -d gives D P w = d + L φ = 0.
 *   exact:  φ = -L⁺ d by a fast Poisson solve: the orthonormal DCT-II in y (C(p, j) = s_p cos(π p
 *           (j + ½)/n), s_0 = √(1/n), s_p = √(2/n)) diagonalises L's y part with eigenvalues
 *           λ_p = 2 - 2 cos(π p / n); each mode p is then a tridiagonal system in x,
 *           (λ_p + L_x) φ̂_p = r̂_p, solved by Thomas' algorithm with factors computed once. Mode 0 is
 *           L_x alone, singular (constants): φ̂_0 at i = 0 is pinned to 0, which picks one of the
 *           solutions (they differ by a constant, whose gradient is 0), and the compatible right side
 *           (Σ d = 0, the walls' flux) makes it exact. The divergence after is 0 to rounding. The
 *           DCT runs by FFT (fft.ts: Makhoul's reordering, a mixed-radix or Bluestein FFT of length
 *           n), O(n² log n) for any n.
 *   jacobi: K sweeps of φ ← (-d + Σ_{c'} φ(c')) / deg(c) from φ = 0 (DiffTaichi's setting): a fixed
 *           linear map of d, not divergence-free.
 * Both are fixed linear operators, so P's adjoint is exact: Pᵀ = I - Dᵀ Mᵀ Gᵀ = I - G Mᵀ D with M
 * the map d ↦ φ. M is symmetric for both (the solve: Cᵀ T⁻¹ C with T symmetric; Jacobi: Σ_m
 * (Dg⁻¹ N)^m Dg⁻¹, transposed by running the sweeps backwards), and the adjoint kernels apply Mᵀ as
 * such, so the dot-product test holds to rounding.
 *
 * Every kernel is allocation-free; the scratch arrays belong to the grid. Kernels that scatter
 * (adjoints of the samplers) add into their output, which the caller zeroes.
 */

import { BatchFft, ColumnDct } from './fft.ts';

/**
 * One sampled grid of the state (u faces, v faces or cells): W × H samples in rows of W, the samples
 * an advection writes (i0 ≤ i < i1, j0 ≤ j < j1), and the backtrace table `trace` fills for them (the
 * three grids share one table's arrays: they are traced one at a time).
 */
interface Sampled {
  readonly W: number;
  readonly H: number;
  readonly i0: number;
  readonly i1: number;
  readonly j0: number;
  readonly j1: number;
  readonly base: Int32Array;
  readonly fx: Float64Array;
  readonly fy: Float64Array;
  readonly flags: Uint8Array;
}

/** The grid sizes and indices shared by every kernel. */
export class SmokeGrid {
  /** Cells per side. */
  readonly n: number;
  /** Walls (false) or a periodic square (true). */
  readonly periodic: boolean;
  /** u samples (n + 1) n, v samples n (n + 1): the velocity's length. */
  readonly nu: number;
  readonly nvel: number;
  /** Offsets in a state: v after u, ρ after v. */
  readonly vo: number;
  readonly ro: number;
  /** Cells n². */
  readonly cells: number;
  /** State size 2 n (n + 1) + n². */
  readonly nx: number;
  /**
   * The free faces, as state indices: u faces row by row, then v faces (walls: u at i = 1..n-1, v at
   * j = 1..n-1; periodic: u at i = 0..n-1, v at j = 0..n-1).
   */
  readonly faces: Int32Array;
  /** [dt n, dt, β, jacobi sweeps (0: exact)]: the scalars the hot loops read (see adding-a-system.md). */
  readonly scalars: Float64Array;
  /** The orthonormal DCT-II along y (j) of every column, by FFT (fft.ts). */
  readonly dctY: ColumnDct;
  /** Thomas factors of y mode p at cell i, at p n + i: 1 / den (0 at the pinned i = 0 of mode 0). */
  readonly invDen: Float64Array;
  /** Periodic: the FFT of length n over n columns, and 1 / (λ_p + λ_q) at q n + p (0 at mode (0, 0)). */
  private readonly fftY: BatchFft | null;
  private readonly invEigen: Float64Array;
  /** Each cell's number of neighbours (Jacobi's diagonal), and its inverse. */
  readonly invDegree: Float64Array;
  /** The sampled grids of u, v and ρ (advection). */
  private readonly uGrid: Sampled;
  private readonly vGrid: Sampled;
  private readonly cellGrid: Sampled;
  // Scratch (never read between calls).
  readonly div: Float64Array;
  readonly phi: Float64Array;
  readonly phi2: Float64Array;
  readonly modes: Float64Array;
  private readonly modes2: Float64Array;
  private readonly modes3: Float64Array;
  /** A velocity component at the samples of one grid ((n + 1) n), and a second one for cells. */
  private readonly avg: Float64Array;
  private readonly avg2: Float64Array;
  /** n² zeros (the right side of the transposed sweeps). */
  private readonly zeros: Float64Array;

  constructor(n: number, dt: number, buoyancy: number, jacobiSweeps: number, periodic = false) {
    if (!Number.isInteger(n) || n < 4) throw new RangeError(`the smoke grid needs n >= 4 cells, got ${n}`);
    this.n = n;
    this.periodic = periodic;
    this.nu = (n + 1) * n;
    this.nvel = 2 * this.nu;
    this.vo = this.nu;
    this.ro = this.nvel;
    this.cells = n * n;
    this.nx = this.nvel + this.cells;
    const first = periodic ? 0 : 1; // the first free face of a row (u) or column (v)
    const faces = new Int32Array(2 * n * (n - first));
    let q = 0;
    for (let j = 0; j < n; j++) for (let i = first; i < n; i++) faces[q++] = j * (n + 1) + i;
    for (let j = first; j < n; j++) for (let i = 0; i < n; i++) faces[q++] = this.vo + j * n + i;
    this.faces = faces;
    this.scalars = Float64Array.of(dt * n, dt, buoyancy, jacobiSweeps);
    this.dctY = new ColumnDct(n);
    this.invDen = new Float64Array(n * n);
    for (let p = 0; p < n; p++) {
      const lambda = 2 - 2 * Math.cos((Math.PI * p) / n);
      let prev = 0; // 1 / den of the cell before (0 before cell 0, and at mode 0's pinned cell 0)
      for (let i = 0; i < n; i++) {
        const b = lambda + (i === 0 || i === n - 1 ? 1 : 2);
        const inv = p === 0 && i === 0 ? 0 : 1 / (b - prev);
        this.invDen[p * n + i] = inv;
        prev = inv;
      }
    }
    this.fftY = periodic ? new BatchFft(n, n) : null;
    this.invEigen = new Float64Array(periodic ? n * n : 0);
    if (periodic)
      for (let q2 = 0; q2 < n; q2++)
        for (let p = 0; p < n; p++) {
          const e = 4 - 2 * Math.cos((2 * Math.PI * p) / n) - 2 * Math.cos((2 * Math.PI * q2) / n);
          this.invEigen[q2 * n + p] = p === 0 && q2 === 0 ? 0 : 1 / e;
        }
    this.invDegree = new Float64Array(this.cells);
    for (let j = 0; j < n; j++)
      for (let i = 0; i < n; i++) {
        const deg = periodic
          ? 4
          : (i > 0 ? 1 : 0) + (i < n - 1 ? 1 : 0) + (j > 0 ? 1 : 0) + (j < n - 1 ? 1 : 0);
        this.invDegree[j * n + i] = 1 / deg;
      }
    this.div = new Float64Array(this.cells);
    this.phi = new Float64Array(this.cells);
    this.phi2 = new Float64Array(this.cells);
    this.modes = new Float64Array(this.cells);
    this.modes2 = new Float64Array(periodic ? this.cells : 0);
    this.modes3 = new Float64Array(periodic ? this.cells : 0);
    this.avg = new Float64Array(this.nu);
    this.avg2 = new Float64Array(this.cells);
    this.zeros = new Float64Array(this.cells);
    const table = {
      base: new Int32Array(this.nu),
      fx: new Float64Array(this.nu),
      fy: new Float64Array(this.nu),
      flags: new Uint8Array(this.nu),
    };
    this.uGrid = { W: n + 1, H: n, i0: first, i1: n, j0: 0, j1: n, ...table };
    this.vGrid = { W: n, H: n + 1, i0: 0, i1: n, j0: first, j1: n, ...table };
    this.cellGrid = { W: n, H: n, i0: 0, i1: n, j0: 0, j1: n, ...table };
  }

  // ---------------------------------------------------------------------------------------------
  // 2. Buoyancy: v(i, j) += dt β (ρ(i, j-1) + ρ(i, j)) / 2 on the free v faces (linear in ρ).

  /** w[wo + vo ..] += dt β B ρ[ro ..] (ρ read at x[xo + ro ..]). Also the tangent, with dρ for ρ. */
  addBuoyancy(w: Float64Array, wo: number, x: Float64Array, xo: number): void {
    const n = this.n;
    const c = this.scalars[1]! * this.scalars[2]! * 0.5;
    if (c === 0) return;
    const v0 = wo + this.vo,
      r0 = xo + this.ro;
    for (let j = this.vGrid.j0; j < n; j++) {
      const below = r0 + (j === 0 ? n - 1 : j - 1) * n;
      for (let i = 0; i < n; i++) w[v0 + j * n + i]! += c * (x[below + i]! + x[r0 + j * n + i]!);
    }
  }

  /** Adjoint: lRho[lo + ro ..] += dt β Bᵀ l[o + vo ..] (the v faces' adjoint pushed to their two cells). */
  addBuoyancyAdjoint(lRho: Float64Array, lo: number, l: Float64Array, o: number): void {
    const n = this.n;
    const c = this.scalars[1]! * this.scalars[2]! * 0.5;
    if (c === 0) return;
    const v0 = o + this.vo,
      r0 = lo + this.ro;
    for (let j = this.vGrid.j0; j < n; j++) {
      const below = r0 + (j === 0 ? n - 1 : j - 1) * n;
      for (let i = 0; i < n; i++) {
        const g = c * l[v0 + j * n + i]!;
        lRho[below + i]! += g;
        lRho[r0 + j * n + i]! += g;
      }
    }
  }

  // ---------------------------------------------------------------------------------------------
  // 3 and 5. Semi-Lagrangian advection. Each of the three sampled grids (u faces, v faces, cells) is
  // advected by the same four loops over its samples: `trace` (the backtrace into a table), `gather`
  // (the bilinear value), `gatherTangent` and `scatter` (its adjoint). What differs between grids is
  // only the velocity at a sample, made by the `velocityAt…` loops (and their transposes). With solid
  // walls (the default) the value and the adjoint, which every gradient runs once per step, take
  // fused loops of their own instead (`advect…Walls`, below): the same arithmetic without the table.

  /** out[oo .. oo + nvel) = A(w[wo ..]; w[wo ..]); the unused faces 0. out must not overlap w. */
  advectVelocity(out: Float64Array, oo: number, w: Float64Array, wo: number): void {
    if (!this.periodic) {
      this.advectUWalls(out, oo, w, wo);
      this.advectVWalls(out, oo, w, wo);
      this.zeroUnusedFaces(out, oo);
      return;
    }
    const su = this.uGrid,
      sv = this.vGrid;
    this.velocityAtUFaces(this.avg, w, wo);
    this.trace(su, w, wo, this.avg, 0);
    this.gather(su, out, oo, w, wo);
    this.velocityAtVFaces(this.avg, w, wo);
    this.trace(sv, this.avg, 0, w, wo + this.vo);
    this.gather(sv, out, oo + this.vo, w, wo + this.vo);
    this.zeroUnusedFaces(out, oo);
  }

  /** Tangent: out = (∂A/∂w) dw at w (both paths: the sampled values and the moved sample points). */
  advectVelocityTangent(
    out: Float64Array,
    oo: number,
    w: Float64Array,
    wo: number,
    dw: Float64Array,
    dwo: number,
  ): void {
    const su = this.uGrid,
      sv = this.vGrid,
      avg = this.avg;
    const vo = this.vo;
    this.velocityAtUFaces(avg, w, wo);
    this.trace(su, w, wo, avg, 0);
    this.velocityAtUFaces(avg, dw, dwo);
    this.gatherTangent(su, out, oo, w, wo, dw, dwo, dw, dwo, avg, 0);
    this.velocityAtVFaces(avg, w, wo);
    this.trace(sv, avg, 0, w, wo + vo);
    this.velocityAtVFaces(avg, dw, dwo);
    this.gatherTangent(sv, out, oo + vo, w, wo + vo, dw, dwo + vo, avg, 0, dw, dwo + vo);
    this.zeroUnusedFaces(out, oo);
  }

  /**
   * Adjoint: lw[lwo ..] += (∂A/∂w)ᵀ l[lo ..] at w (lw zeroed by the caller; it must not overlap l or w).
   * Each face's adjoint g goes to its four samples with the bilinear weights, and g (∂q/∂g)(-dt n) to
   * the velocity components that moved its sample point.
   */
  advectVelocityAdjoint(
    lw: Float64Array,
    lwo: number,
    w: Float64Array,
    wo: number,
    l: Float64Array,
    lo: number,
  ): void {
    if (!this.periodic) {
      this.advectUWallsAdjoint(lw, lwo, w, wo, l, lo);
      this.advectVWallsAdjoint(lw, lwo, w, wo, l, lo);
      return;
    }
    const su = this.uGrid,
      sv = this.vGrid,
      avg = this.avg;
    const vo = this.vo;
    this.velocityAtUFaces(avg, w, wo);
    this.trace(su, w, wo, avg, 0);
    avg.fill(0);
    this.scatter(su, lw, lwo, l, lo, w, wo, lw, lwo, avg, 0);
    this.velocityAtUFacesAdjoint(lw, lwo, avg);
    this.velocityAtVFaces(avg, w, wo);
    this.trace(sv, avg, 0, w, wo + vo);
    avg.fill(0);
    this.scatter(sv, lw, lwo + vo, l, lo + vo, w, wo + vo, avg, 0, lw, lwo + vo);
    this.velocityAtVFacesAdjoint(lw, lwo, avg);
  }

  /** out[oo .. oo + n²) = R(rho[ro ..]; vel[velo ..]). out must not overlap rho. */
  advectDensity(
    out: Float64Array,
    oo: number,
    rho: Float64Array,
    rho0: number,
    vel: Float64Array,
    velo: number,
  ): void {
    if (!this.periodic) {
      this.advectCellsWalls(out, oo, rho, rho0, vel, velo);
      return;
    }
    const sc = this.cellGrid;
    this.velocityAtCells(this.avg, this.avg2, vel, velo);
    this.trace(sc, this.avg, 0, this.avg2, 0);
    this.gather(sc, out, oo, rho, rho0);
  }

  /** Tangent: out = (∂R/∂ρ) dρ + (∂R/∂u) du (du null: the velocity does not move). */
  advectDensityTangent(
    out: Float64Array,
    oo: number,
    rho: Float64Array,
    rho0: number,
    vel: Float64Array,
    velo: number,
    dRho: Float64Array,
    dRho0: number,
    dVel: Float64Array | null,
    dVelo: number,
  ): void {
    const sc = this.cellGrid;
    this.velocityAtCells(this.avg, this.avg2, vel, velo);
    this.trace(sc, this.avg, 0, this.avg2, 0);
    if (dVel !== null) {
      this.velocityAtCells(this.avg, this.avg2, dVel, dVelo);
      this.gatherTangent(sc, out, oo, rho, rho0, dRho, dRho0, this.avg, 0, this.avg2, 0);
    } else this.gather(sc, out, oo, dRho, dRho0);
  }

  /**
   * Adjoint: lRho[lro ..] += (∂R/∂ρ)ᵀ l and, when lVel is given, lVel[lvo ..] += (∂R/∂u)ᵀ l, for the
   * density adjoint l[lo .. lo + n²) (outputs zeroed by the caller; no overlap with l, rho or vel).
   */
  advectDensityAdjoint(
    lRho: Float64Array,
    lro: number,
    lVel: Float64Array | null,
    lvo: number,
    rho: Float64Array,
    r0: number,
    vel: Float64Array,
    velo: number,
    l: Float64Array,
    lo: number,
  ): void {
    if (!this.periodic) {
      this.advectCellsWallsAdjoint(lRho, lro, lVel, lvo, rho, r0, vel, velo, l, lo);
      return;
    }
    const sc = this.cellGrid;
    this.velocityAtCells(this.avg, this.avg2, vel, velo);
    this.trace(sc, this.avg, 0, this.avg2, 0);
    if (lVel === null) {
      this.scatter(sc, lRho, lro, l, lo, rho, r0, null, 0, null, 0);
      return;
    }
    this.avg.fill(0);
    this.avg2.fill(0);
    this.scatter(sc, lRho, lro, l, lo, rho, r0, this.avg, 0, this.avg2, 0);
    this.velocityAtCellsAdjoint(lVel, lvo, this.avg, this.avg2);
  }

  // The same advections with solid walls, each fused into one loop over its samples: the velocity at
  // the sample, the backtrace, its clamp and the bilinear value (or, in the adjoints, its scatter and
  // the moved sample point's path) without the backtrace table. The arithmetic is `trace`'s,
  // `gather`'s and `scatter`'s term for term (the tangent, which runs on the table, checks them by the
  // dot-product test); a table costs as much memory traffic again as the samples it describes. The
  // clamps are Math.min/max of doubles, not a reassignment to an integer bound: a variable that held
  // either was kept boxed by the compiler, a heap number allocated per sample.

  /** The u faces of advectVelocity with walls: out[oo + U(i, j)] = w(g), g the face's backtrace. */
  private advectUWalls(out: Float64Array, oo: number, w: Float64Array, wo: number): void {
    const dtn = this.scalars[0]!;
    const n = this.n,
      W = n + 1,
      xMax = n, // the u grid's extent: [0, n] × [0, n-1]
      yMax = n - 1,
      iMax = n - 1, // the last cell's start
      jMax = n - 2;
    const v = wo + this.vo;
    for (let j = 0; j < n; j++) {
      const r0 = v + j * n,
        r1 = r0 + n,
        row = j * W;
      for (let i = 1; i < n; i++) {
        const uy = 0.25 * (w[r0 + i - 1]! + w[r0 + i]! + w[r1 + i - 1]! + w[r1 + i]!);
        const gx = Math.min(Math.max(i - dtn * w[wo + row + i]!, 0), xMax),
          gy = Math.min(Math.max(j - dtn * uy, 0), yMax);
        let i0 = gx | 0,
          j0 = gy | 0;
        if (i0 > iMax) i0 = iMax;
        if (j0 > jMax) j0 = jMax;
        const fx = gx - i0,
          fy = gy - j0;
        const a = wo + j0 * W + i0;
        out[oo + row + i] =
          (1 - fx) * ((1 - fy) * w[a]! + fy * w[a + W]!) + fx * ((1 - fy) * w[a + 1]! + fy * w[a + W + 1]!);
      }
    }
  }

  /** The v faces of advectVelocity with walls: out[oo + vo + V(i, j)] = w_v(g). */
  private advectVWalls(out: Float64Array, oo: number, w: Float64Array, wo: number): void {
    const dtn = this.scalars[0]!;
    const n = this.n,
      n1 = n + 1,
      W = n,
      xMax = n - 1, // the v grid's extent: [0, n-1] × [0, n]
      yMax = n,
      iMax = n - 2,
      jMax = n - 1;
    const v = wo + this.vo,
      ov = oo + this.vo;
    for (let j = 1; j < n; j++) {
      const r0 = wo + (j - 1) * n1,
        r1 = r0 + n1,
        row = j * W;
      for (let i = 0; i < n; i++) {
        const ux = 0.25 * (w[r0 + i]! + w[r0 + i + 1]! + w[r1 + i]! + w[r1 + i + 1]!);
        const gx = Math.min(Math.max(i - dtn * ux, 0), xMax),
          gy = Math.min(Math.max(j - dtn * w[v + row + i]!, 0), yMax);
        let i0 = gx | 0,
          j0 = gy | 0;
        if (i0 > iMax) i0 = iMax;
        if (j0 > jMax) j0 = jMax;
        const fx = gx - i0,
          fy = gy - j0;
        const a = v + j0 * W + i0;
        out[ov + row + i] =
          (1 - fx) * ((1 - fy) * w[a]! + fy * w[a + W]!) + fx * ((1 - fy) * w[a + 1]! + fy * w[a + W + 1]!);
      }
    }
  }

  /** advectDensity with walls: out[oo + c] = ρ(g), g the cell centre's backtrace by the cell's velocity. */
  private advectCellsWalls(
    out: Float64Array,
    oo: number,
    rho: Float64Array,
    rho0: number,
    vel: Float64Array,
    velo: number,
  ): void {
    const dtn = this.scalars[0]!;
    const n = this.n,
      n1 = n + 1,
      max = n - 1, // the cells' extent [0, n-1]², the last cell's start n - 2
      cMax = n - 2;
    const v = velo + this.vo;
    for (let j = 0; j < n; j++) {
      const ru = velo + j * n1,
        rb = v + j * n,
        rt = rb + n,
        row = j * n;
      for (let i = 0; i < n; i++) {
        const ux = 0.5 * (vel[ru + i]! + vel[ru + i + 1]!),
          uy = 0.5 * (vel[rb + i]! + vel[rt + i]!);
        const gx = Math.min(Math.max(i - dtn * ux, 0), max),
          gy = Math.min(Math.max(j - dtn * uy, 0), max);
        let i0 = gx | 0,
          j0 = gy | 0;
        if (i0 > cMax) i0 = cMax;
        if (j0 > cMax) j0 = cMax;
        const fx = gx - i0,
          fy = gy - j0;
        const a = rho0 + j0 * n + i0;
        out[oo + row + i] =
          (1 - fx) * ((1 - fy) * rho[a]! + fy * rho[a + n]!) +
          fx * ((1 - fy) * rho[a + 1]! + fy * rho[a + n + 1]!);
      }
    }
  }

  /**
   * The adjoint of advectUWalls: for the adjoint g = l[lo + U(i, j)] of each u face, lw (u part) gets
   * the bilinear weights times g at the four samples and g ∂q/∂gx (-dt n) at the face itself (its own
   * x velocity moved the sample point), and each of the four v faces averaged into its y velocity a
   * quarter of g ∂q/∂gy (-dt n). A clamped coordinate passes nothing.
   */
  private advectUWallsAdjoint(
    lw: Float64Array,
    lwo: number,
    w: Float64Array,
    wo: number,
    l: Float64Array,
    lo: number,
  ): void {
    const dtn = this.scalars[0]!;
    const n = this.n,
      W = n + 1,
      xMax = n,
      yMax = n - 1,
      iMax = n - 1,
      jMax = n - 2;
    const v = wo + this.vo,
      lv = lwo + this.vo;
    for (let j = 0; j < n; j++) {
      const r0 = j * n,
        r1 = r0 + n,
        row = j * W;
      for (let i = 1; i < n; i++) {
        const g = l[lo + row + i]!;
        const uy = 0.25 * (w[v + r0 + i - 1]! + w[v + r0 + i]! + w[v + r1 + i - 1]! + w[v + r1 + i]!);
        const bx = i - dtn * w[wo + row + i]!,
          by = j - dtn * uy;
        const gx = Math.min(Math.max(bx, 0), xMax),
          gy = Math.min(Math.max(by, 0), yMax);
        // 1 where the coordinate moves with the velocity, 0 where it was clamped.
        const mx = gx === bx ? 1 : 0,
          my = gy === by ? 1 : 0;
        let i0 = gx | 0,
          j0 = gy | 0;
        if (i0 > iMax) i0 = iMax;
        if (j0 > jMax) j0 = jMax;
        const fx = gx - i0,
          fy = gy - j0;
        const b = j0 * W + i0,
          d = lwo + b,
          a = wo + b;
        lw[d]! += (1 - fx) * (1 - fy) * g;
        lw[d + 1]! += fx * (1 - fy) * g;
        lw[d + W]! += (1 - fx) * fy * g;
        lw[d + W + 1]! += fx * fy * g;
        const q00 = w[a]!,
          q10 = w[a + 1]!,
          q01 = w[a + W]!,
          q11 = w[a + W + 1]!;
        lw[lwo + row + i]! -= dtn * g * mx * ((1 - fy) * (q10 - q00) + fy * (q11 - q01));
        const gv = -0.25 * (dtn * g * my * ((1 - fx) * (q01 - q00) + fx * (q11 - q10)));
        lw[lv + r0 + i - 1]! += gv;
        lw[lv + r0 + i]! += gv;
        lw[lv + r1 + i - 1]! += gv;
        lw[lv + r1 + i]! += gv;
      }
    }
  }

  /** The adjoint of advectVWalls (advectUWallsAdjoint with the components' roles swapped). */
  private advectVWallsAdjoint(
    lw: Float64Array,
    lwo: number,
    w: Float64Array,
    wo: number,
    l: Float64Array,
    lo: number,
  ): void {
    const dtn = this.scalars[0]!;
    const n = this.n,
      n1 = n + 1,
      W = n,
      xMax = n - 1,
      yMax = n,
      iMax = n - 2,
      jMax = n - 1;
    const vo = this.vo,
      v = wo + vo,
      lv = lwo + vo;
    for (let j = 1; j < n; j++) {
      const r0 = (j - 1) * n1,
        r1 = r0 + n1,
        row = j * W;
      for (let i = 0; i < n; i++) {
        const g = l[lo + vo + row + i]!;
        const ux = 0.25 * (w[wo + r0 + i]! + w[wo + r0 + i + 1]! + w[wo + r1 + i]! + w[wo + r1 + i + 1]!);
        const bx = i - dtn * ux,
          by = j - dtn * w[v + row + i]!;
        const gx = Math.min(Math.max(bx, 0), xMax),
          gy = Math.min(Math.max(by, 0), yMax);
        // 1 where the coordinate moves with the velocity, 0 where it was clamped.
        const mx = gx === bx ? 1 : 0,
          my = gy === by ? 1 : 0;
        let i0 = gx | 0,
          j0 = gy | 0;
        if (i0 > iMax) i0 = iMax;
        if (j0 > jMax) j0 = jMax;
        const fx = gx - i0,
          fy = gy - j0;
        const b = j0 * W + i0,
          d = lv + b,
          a = v + b;
        lw[d]! += (1 - fx) * (1 - fy) * g;
        lw[d + 1]! += fx * (1 - fy) * g;
        lw[d + W]! += (1 - fx) * fy * g;
        lw[d + W + 1]! += fx * fy * g;
        const q00 = w[a]!,
          q10 = w[a + 1]!,
          q01 = w[a + W]!,
          q11 = w[a + W + 1]!;
        const gu = -0.25 * (dtn * g * mx * ((1 - fy) * (q10 - q00) + fy * (q11 - q01)));
        lw[lv + row + i]! -= dtn * g * my * ((1 - fx) * (q01 - q00) + fx * (q11 - q10));
        lw[lwo + r0 + i]! += gu;
        lw[lwo + r0 + i + 1]! += gu;
        lw[lwo + r1 + i]! += gu;
        lw[lwo + r1 + i + 1]! += gu;
      }
    }
  }

  /**
   * The adjoint of advectCellsWalls: lRho gets each cell's adjoint g with the bilinear weights at its
   * four samples; lVel (unless null) half of g ∂ρ/∂gx (-dt n) on each of the cell's two u faces, and
   * likewise in y. A cell whose adjoint is 0 passes nothing and is skipped (the density's adjoint is 0
   * wherever the smoke and the target both are, a large part of the square near a keyframe).
   */
  private advectCellsWallsAdjoint(
    lRho: Float64Array,
    lro: number,
    lVel: Float64Array | null,
    lvo: number,
    rho: Float64Array,
    r0: number,
    vel: Float64Array,
    velo: number,
    l: Float64Array,
    lo: number,
  ): void {
    const dtn = this.scalars[0]!;
    const n = this.n,
      n1 = n + 1,
      max = n - 1,
      cMax = n - 2;
    const vo = this.vo,
      v = velo + vo;
    for (let j = 0; j < n; j++) {
      const ru = j * n1,
        rb = j * n,
        rt = rb + n;
      for (let i = 0; i < n; i++) {
        const g = l[lo + rb + i]!;
        if (g === 0) continue;
        const ux = 0.5 * (vel[velo + ru + i]! + vel[velo + ru + i + 1]!),
          uy = 0.5 * (vel[v + rb + i]! + vel[v + rt + i]!);
        const bx = i - dtn * ux,
          by = j - dtn * uy;
        const gx = Math.min(Math.max(bx, 0), max),
          gy = Math.min(Math.max(by, 0), max);
        // 1 where the coordinate moves with the velocity, 0 where it was clamped.
        const mx = gx === bx ? 1 : 0,
          my = gy === by ? 1 : 0;
        let i0 = gx | 0,
          j0 = gy | 0;
        if (i0 > cMax) i0 = cMax;
        if (j0 > cMax) j0 = cMax;
        const fx = gx - i0,
          fy = gy - j0;
        const b = j0 * n + i0,
          d = lro + b;
        lRho[d]! += (1 - fx) * (1 - fy) * g;
        lRho[d + 1]! += fx * (1 - fy) * g;
        lRho[d + n]! += (1 - fx) * fy * g;
        lRho[d + n + 1]! += fx * fy * g;
        if (lVel === null) continue;
        const a = r0 + b;
        const q00 = rho[a]!,
          q10 = rho[a + 1]!,
          q01 = rho[a + n]!,
          q11 = rho[a + n + 1]!;
        const gu = -0.5 * (dtn * g * mx * ((1 - fy) * (q10 - q00) + fy * (q11 - q01)));
        const gv = -0.5 * (dtn * g * my * ((1 - fx) * (q01 - q00) + fx * (q11 - q10)));
        lVel[lvo + ru + i]! += gu;
        lVel[lvo + ru + i + 1]! += gu;
        lVel[lvo + vo + rb + i]! += gv;
        lVel[lvo + vo + rt + i]! += gv;
      }
    }
  }

  /**
   * The backtrace of every sample of grid S by the velocity (ux, uy) at the samples (ux[uxo + s],
   * uy[uyo + s] for sample s = j W + i): g = (i - dt n ux, j - dt n uy). Walls: g is clamped to the
   * grid's extent and the cell (i0, j0) = ⌊g⌋ to its last; a clamped coordinate has zero derivative.
   * Periodic: g is wrapped into [0, n)² and the cell's far neighbours wrap too. The table keeps, per
   * sample, the cell's first index, (fx, fy) = g - (i0, j0), and the flags: bit 0 and 1, the x and y
   * coordinate moves with the velocity (not clamped); bit 2 and 3, the cell's x and y neighbour wraps
   * to the grid's first column or row.
   */
  private trace(S: Sampled, ux: Float64Array, uxo: number, uy: Float64Array, uyo: number): void {
    const dtn = this.scalars[0]!;
    const W = S.W,
      H = S.H,
      n = this.n;
    const base = S.base,
      fxs = S.fx,
      fys = S.fy,
      flags = S.flags;
    if (this.periodic) {
      for (let j = S.j0; j < S.j1; j++)
        for (let i = S.i0; i < S.i1; i++) {
          const s = j * W + i;
          let gx = i - dtn * ux[uxo + s]!,
            gy = j - dtn * uy[uyo + s]!;
          gx -= Math.floor(gx / n) * n;
          gy -= Math.floor(gy / n) * n;
          if (gx >= n) gx -= n; // rounding of a tiny negative g
          if (gy >= n) gy -= n;
          const i0 = gx | 0,
            j0 = gy | 0;
          base[s] = j0 * W + i0;
          fxs[s] = gx - i0;
          fys[s] = gy - j0;
          flags[s] = 3 | (i0 === n - 1 ? 4 : 0) | (j0 === n - 1 ? 8 : 0);
        }
      return;
    }
    for (let j = S.j0; j < S.j1; j++)
      for (let i = S.i0; i < S.i1; i++) {
        const s = j * W + i;
        let gx = i - dtn * ux[uxo + s]!,
          gy = j - dtn * uy[uyo + s]!;
        let f = 3;
        if (gx < 0) {
          gx = 0;
          f = 2;
        } else if (gx > W - 1) {
          gx = W - 1;
          f = 2;
        }
        if (gy < 0) {
          gy = 0;
          f &= 1;
        } else if (gy > H - 1) {
          gy = H - 1;
          f &= 1;
        }
        let i0 = gx | 0,
          j0 = gy | 0;
        if (i0 > W - 2) i0 = W - 2;
        if (j0 > H - 2) j0 = H - 2;
        base[s] = j0 * W + i0;
        fxs[s] = gx - i0;
        fys[s] = gy - j0;
        flags[s] = f;
      }
  }

  /**
   * out[oo + s] = q(g_s), bilinear in the four samples of q[qo ..] around each traced g_s:
   *   q(g) = (1-fx)(1-fy) q00 + fx (1-fy) q10 + (1-fx) fy q01 + fx fy q11.
   */
  private gather(S: Sampled, out: Float64Array, oo: number, q: Float64Array, qo: number): void {
    const W = S.W,
      wrapX = 1 - this.n,
      wrapY = (1 - this.n) * W;
    const base = S.base,
      fxs = S.fx,
      fys = S.fy,
      flags = S.flags;
    for (let j = S.j0; j < S.j1; j++)
      for (let i = S.i0; i < S.i1; i++) {
        const s = j * W + i;
        const f = flags[s]!;
        const a = qo + base[s]!,
          ox = f & 4 ? wrapX : 1,
          oy = f & 8 ? wrapY : W;
        const fx = fxs[s]!,
          fy = fys[s]!;
        out[oo + s] =
          (1 - fx) * ((1 - fy) * q[a]! + fy * q[a + oy]!) +
          fx * ((1 - fy) * q[a + ox]! + fy * q[a + ox + oy]!);
      }
  }

  /**
   * out[oo + s] = (bilinear of dq at g_s) + ∂q/∂gx (-dt n) dux_s + ∂q/∂gy (-dt n) duy_s, the slopes
   * ∂q/∂gx = (1-fy)(q10 - q00) + fy (q11 - q01) (likewise in y), 0 for a clamped coordinate.
   */
  private gatherTangent(
    S: Sampled,
    out: Float64Array,
    oo: number,
    q: Float64Array,
    qo: number,
    dq: Float64Array,
    dqo: number,
    dux: Float64Array,
    duxo: number,
    duy: Float64Array,
    duyo: number,
  ): void {
    const dtn = this.scalars[0]!;
    const W = S.W,
      wrapX = 1 - this.n,
      wrapY = (1 - this.n) * W;
    const base = S.base,
      fxs = S.fx,
      fys = S.fy,
      flags = S.flags;
    for (let j = S.j0; j < S.j1; j++)
      for (let i = S.i0; i < S.i1; i++) {
        const s = j * W + i;
        const f = flags[s]!;
        const b = base[s]!,
          ox = f & 4 ? wrapX : 1,
          oy = f & 8 ? wrapY : W;
        const fx = fxs[s]!,
          fy = fys[s]!;
        const a = qo + b,
          d = dqo + b;
        const q00 = q[a]!,
          q10 = q[a + ox]!,
          q01 = q[a + oy]!,
          q11 = q[a + ox + oy]!;
        const sampled =
          (1 - fx) * ((1 - fy) * dq[d]! + fy * dq[d + oy]!) +
          fx * ((1 - fy) * dq[d + ox]! + fy * dq[d + ox + oy]!);
        const slopeX = (f & 1) * ((1 - fy) * (q10 - q00) + fy * (q11 - q01));
        const slopeY = ((f >> 1) & 1) * ((1 - fx) * (q01 - q00) + fx * (q11 - q10));
        out[oo + s] = sampled - dtn * (slopeX * dux[duxo + s]! + slopeY * duy[duyo + s]!);
      }
  }

  /**
   * The adjoint of gatherTangent: for the adjoint g = l[lo + s] of each sample, lq[lqo ..] += the
   * bilinear weights times g at its four samples, and lux[luxo + s] += g ∂q/∂gx (-dt n), likewise
   * luy (skipped when lux is null: the velocity does not move). lq must not overlap l or q.
   */
  private scatter(
    S: Sampled,
    lq: Float64Array,
    lqo: number,
    l: Float64Array,
    lo: number,
    q: Float64Array,
    qo: number,
    lux: Float64Array | null,
    luxo: number,
    luy: Float64Array | null,
    luyo: number,
  ): void {
    const dtn = this.scalars[0]!;
    const W = S.W,
      wrapX = 1 - this.n,
      wrapY = (1 - this.n) * W;
    const base = S.base,
      fxs = S.fx,
      fys = S.fy,
      flags = S.flags;
    const moves = lux !== null && luy !== null;
    const lx = lux ?? lq,
      ly = luy ?? lq;
    for (let j = S.j0; j < S.j1; j++)
      for (let i = S.i0; i < S.i1; i++) {
        const s = j * W + i;
        const g = l[lo + s]!;
        const f = flags[s]!;
        const b = base[s]!,
          ox = f & 4 ? wrapX : 1,
          oy = f & 8 ? wrapY : W;
        const fx = fxs[s]!,
          fy = fys[s]!;
        const d = lqo + b;
        lq[d]! += (1 - fx) * (1 - fy) * g;
        lq[d + ox]! += fx * (1 - fy) * g;
        lq[d + oy]! += (1 - fx) * fy * g;
        lq[d + ox + oy]! += fx * fy * g;
        if (moves) {
          const a = qo + b;
          const q00 = q[a]!,
            q10 = q[a + ox]!,
            q01 = q[a + oy]!,
            q11 = q[a + ox + oy]!;
          lx[luxo + s]! -= dtn * g * (f & 1) * ((1 - fy) * (q10 - q00) + fy * (q11 - q01));
          ly[luyo + s]! -= dtn * g * ((f >> 1) & 1) * ((1 - fx) * (q01 - q00) + fx * (q11 - q10));
        }
      }
  }

  /**
   * The y velocity at the u faces, avg[s] for u sample s = j (n + 1) + i: the mean of the four nearest
   * v faces, v(i-1, j), v(i, j), v(i-1, j+1), v(i, j+1) (indices wrap when periodic).
   */
  private velocityAtUFaces(avg: Float64Array, w: Float64Array, wo: number): void {
    const n = this.n,
      n1 = n + 1,
      S = this.uGrid,
      per = this.periodic;
    const v = wo + this.vo;
    for (let j = S.j0; j < S.j1; j++) {
      const r0 = v + j * n,
        r1 = v + (per && j === n - 1 ? 0 : j + 1) * n;
      for (let i = S.i0; i < S.i1; i++) {
        const im = i === 0 ? n - 1 : i - 1;
        avg[j * n1 + i] = 0.25 * (w[r0 + im]! + w[r0 + i]! + w[r1 + im]! + w[r1 + i]!);
      }
    }
  }

  /** lw[lwo + vo ..] += the transpose of velocityAtUFaces applied to bar (by u sample). */
  private velocityAtUFacesAdjoint(lw: Float64Array, lwo: number, bar: Float64Array): void {
    const n = this.n,
      n1 = n + 1,
      S = this.uGrid,
      per = this.periodic;
    const v = lwo + this.vo;
    for (let j = S.j0; j < S.j1; j++) {
      const r0 = v + j * n,
        r1 = v + (per && j === n - 1 ? 0 : j + 1) * n;
      for (let i = S.i0; i < S.i1; i++) {
        const im = i === 0 ? n - 1 : i - 1;
        const g = 0.25 * bar[j * n1 + i]!;
        lw[r0 + im]! += g;
        lw[r0 + i]! += g;
        lw[r1 + im]! += g;
        lw[r1 + i]! += g;
      }
    }
  }

  /**
   * The x velocity at the v faces, avg[s] for v sample s = j n + i: the mean of u(i, j-1), u(i+1, j-1),
   * u(i, j), u(i+1, j) (wrapping when periodic).
   */
  private velocityAtVFaces(avg: Float64Array, w: Float64Array, wo: number): void {
    const n = this.n,
      n1 = n + 1,
      S = this.vGrid,
      per = this.periodic;
    for (let j = S.j0; j < S.j1; j++) {
      const r0 = wo + (j === 0 ? n - 1 : j - 1) * n1,
        r1 = wo + j * n1;
      for (let i = S.i0; i < S.i1; i++) {
        const ip = per && i === n - 1 ? 0 : i + 1;
        avg[j * n + i] = 0.25 * (w[r0 + i]! + w[r0 + ip]! + w[r1 + i]! + w[r1 + ip]!);
      }
    }
  }

  /** lw[lwo ..] (u part) += the transpose of velocityAtVFaces applied to bar (by v sample). */
  private velocityAtVFacesAdjoint(lw: Float64Array, lwo: number, bar: Float64Array): void {
    const n = this.n,
      n1 = n + 1,
      S = this.vGrid,
      per = this.periodic;
    for (let j = S.j0; j < S.j1; j++) {
      const r0 = lwo + (j === 0 ? n - 1 : j - 1) * n1,
        r1 = lwo + j * n1;
      for (let i = S.i0; i < S.i1; i++) {
        const ip = per && i === n - 1 ? 0 : i + 1;
        const g = 0.25 * bar[j * n + i]!;
        lw[r0 + i]! += g;
        lw[r0 + ip]! += g;
        lw[r1 + i]! += g;
        lw[r1 + ip]! += g;
      }
    }
  }

  /** The velocity at the cell centres: ax = (u(i, j) + u(i+1, j)) / 2, ay = (v(i, j) + v(i, j+1)) / 2. */
  private velocityAtCells(ax: Float64Array, ay: Float64Array, vel: Float64Array, velo: number): void {
    const n = this.n,
      n1 = n + 1,
      per = this.periodic;
    const v = velo + this.vo;
    for (let j = 0; j < n; j++) {
      const ru = velo + j * n1,
        r0 = v + j * n,
        r1 = v + (per && j === n - 1 ? 0 : j + 1) * n;
      for (let i = 0; i < n; i++) {
        const ip = per && i === n - 1 ? 0 : i + 1;
        ax[j * n + i] = 0.5 * (vel[ru + i]! + vel[ru + ip]!);
        ay[j * n + i] = 0.5 * (vel[r0 + i]! + vel[r1 + i]!);
      }
    }
  }

  /** lVel[lvo ..] += the transpose of velocityAtCells applied to (bx, by). */
  private velocityAtCellsAdjoint(lVel: Float64Array, lvo: number, bx: Float64Array, by: Float64Array): void {
    const n = this.n,
      n1 = n + 1,
      per = this.periodic;
    const v = lvo + this.vo;
    for (let j = 0; j < n; j++) {
      const ru = lvo + j * n1,
        r0 = v + j * n,
        r1 = v + (per && j === n - 1 ? 0 : j + 1) * n;
      for (let i = 0; i < n; i++) {
        const ip = per && i === n - 1 ? 0 : i + 1;
        const gx = 0.5 * bx[j * n + i]!,
          gy = 0.5 * by[j * n + i]!;
        lVel[ru + i]! += gx;
        lVel[ru + ip]! += gx;
        lVel[r0 + i]! += gy;
        lVel[r1 + i]! += gy;
      }
    }
  }

  /** The faces no kernel advects (walls: u at i = 0, n and v at j = 0, n; periodic: u at i = n, v at j = n) set to 0. */
  zeroUnusedFaces(out: Float64Array, oo: number): void {
    const n = this.n,
      n1 = n + 1,
      per = this.periodic;
    for (let j = 0; j < n; j++) {
      if (!per) out[oo + j * n1] = 0;
      out[oo + j * n1 + n] = 0;
    }
    const v = oo + this.vo;
    for (let i = 0; i < n; i++) {
      if (!per) out[v + i] = 0;
      out[v + n * n + i] = 0;
    }
  }

  // ---------------------------------------------------------------------------------------------
  // 4. Pressure projection: out = P w = w - G φ, φ = M d, d = D w (walls read as 0, written as 0).

  /** out[oo ..] = P w[wo ..] (velocity only). out may be w. Also the tangent (P is linear). */
  project(out: Float64Array, oo: number, w: Float64Array, wo: number): void {
    this.divergence(this.div, w, wo);
    this.solvePressure(this.phi, this.div);
    this.subtractGradient(out, oo, w, wo, this.phi);
  }

  /**
   * Adjoint: out = Pᵀ l = Z l - G Mᵀ D Z l (Z zeroes the unused faces, which P neither reads nor
   * keeps). Mᵀ = M for both solvers (the header), applied by `solvePressureAdjoint`. out may be l.
   */
  projectAdjoint(out: Float64Array, oo: number, l: Float64Array, lo: number): void {
    this.divergence(this.div, l, lo);
    this.solvePressureAdjoint(this.phi, this.div);
    this.subtractGradient(out, oo, l, lo, this.phi);
  }

  /**
   * d(c) = u(i+1, j) - u(i, j) + v(i, j+1) - v(i, j) of w[wo ..]: walls read as 0; periodic, the
   * faces at i = n and j = n are those at 0.
   */
  divergence(d: Float64Array, w: Float64Array, wo: number): Float64Array {
    const n = this.n,
      n1 = n + 1,
      per = this.periodic;
    const vo = wo + this.vo;
    if (!per) {
      // Walls: the same sums with the wall faces left out of the loop's body (the first and last
      // cell of a row, the first and last row), so the inner loop has no branch.
      for (let j = 0; j < n; j++) {
        const ru = wo + j * n1,
          rb = vo + j * n,
          rt = rb + n,
          o = j * n;
        const inner = j > 0 && j < n - 1;
        if (inner) {
          d[o] = w[ru + 1]! + w[rt]! - w[rb]!;
          for (let i = 1; i < n - 1; i++) d[o + i] = w[ru + i + 1]! - w[ru + i]! + w[rt + i]! - w[rb + i]!;
          d[o + n - 1] = 0 - w[ru + n - 1]! + w[rt + n - 1]! - w[rb + n - 1]!;
          continue;
        }
        for (let i = 0; i < n; i++) {
          const ul = i > 0 ? w[ru + i]! : 0;
          const ur = i < n - 1 ? w[ru + i + 1]! : 0;
          const vb = j > 0 ? w[rb + i]! : 0;
          const vt = j < n - 1 ? w[rt + i]! : 0;
          d[o + i] = ur - ul + vt - vb;
        }
      }
      return d;
    }
    for (let j = 0; j < n; j++) {
      const ru = wo + j * n1,
        rb = vo + j * n,
        rt = vo + (per && j === n - 1 ? 0 : j + 1) * n;
      const bottom = per || j > 0,
        top = per || j < n - 1;
      for (let i = 0; i < n; i++) {
        const ul = per || i > 0 ? w[ru + i]! : 0;
        const ur = i < n - 1 ? w[ru + i + 1]! : per ? w[ru]! : 0;
        const vb = bottom ? w[rb + i]! : 0;
        const vt = top ? w[rt + i]! : 0;
        d[j * n + i] = ur - ul + vt - vb;
      }
    }
    return d;
  }

  /** out = w - G φ on the free faces (u(i, j): φ(i, j) - φ(i-1, j), wrapping), 0 on the others (out may be w). */
  private subtractGradient(
    out: Float64Array,
    oo: number,
    w: Float64Array,
    wo: number,
    phi: Float64Array,
  ): void {
    const n = this.n,
      n1 = n + 1;
    if (!this.periodic) {
      // Walls: the free faces have both neighbour cells, so no index wraps.
      for (let j = 0; j < n; j++) {
        const r = j * n1,
          c = j * n;
        for (let i = 1; i < n; i++) out[oo + r + i] = w[wo + r + i]! - (phi[c + i]! - phi[c + i - 1]!);
      }
      const ov = oo + this.vo,
        wv = wo + this.vo;
      for (let j = 1; j < n; j++) {
        const c = j * n,
          below = c - n;
        for (let i = 0; i < n; i++) out[ov + c + i] = w[wv + c + i]! - (phi[c + i]! - phi[below + i]!);
      }
      this.zeroUnusedFaces(out, oo);
      return;
    }
    const su = this.uGrid,
      sv = this.vGrid;
    for (let j = 0; j < n; j++) {
      const r = j * n1;
      for (let i = su.i0; i < n; i++) {
        const left = i === 0 ? n - 1 : i - 1;
        out[oo + r + i] = w[wo + r + i]! - (phi[j * n + i]! - phi[j * n + left]!);
      }
    }
    const ov = oo + this.vo,
      wv = wo + this.vo;
    for (let j = sv.j0; j < n; j++) {
      const below = (j === 0 ? n - 1 : j - 1) * n;
      for (let i = 0; i < n; i++)
        out[ov + j * n + i] = w[wv + j * n + i]! - (phi[j * n + i]! - phi[below + i]!);
    }
    this.zeroUnusedFaces(out, oo);
  }

  /** φ = M d: the solve of L φ = -d (exact) or K Jacobi sweeps, by the grid's setting (φ must not be d). */
  solvePressure(phi: Float64Array, d: Float64Array): Float64Array {
    const sweeps = this.scalars[3]!;
    if (sweeps > 0) return this.jacobi(phi, d, sweeps);
    return this.periodic ? this.poissonPeriodic(phi, d) : this.poisson(phi, d);
  }

  /** φ = Mᵀ d. */
  solvePressureAdjoint(phi: Float64Array, d: Float64Array): Float64Array {
    const sweeps = this.scalars[3]!;
    // The exact solves are their own transposes (Cᵀ T⁻¹ C with T symmetric; F⁻¹ Λ⁻¹ F with Λ real and
    // even), so they are reused.
    if (sweeps > 0) return this.jacobiAdjoint(phi, d, sweeps);
    return this.periodic ? this.poissonPeriodic(phi, d) : this.poisson(phi, d);
  }

  /**
   * φ = -L⁺ d (pinned at cell (0, 0) in mode 0): the DCT-II along y, Thomas along x per mode, the
   * inverse DCT.
   */
  private poisson(phi: Float64Array, d: Float64Array): Float64Array {
    const n = this.n;
    const inv = this.invDen,
      m = this.modes;
    this.dctY.forward(m, d, -1); // r̂(p, i) = -Σ_j C(p, j) d(j, i)
    // (λ_p + L_x) φ̂_p = r̂_p: z_i = (r_i + z_{i-1}) / den_i, then φ_i = z_i + φ_{i+1} / den_i.
    for (let p = 0; p < n; p++) {
      const r = p * n;
      let z = m[r]! * inv[r]!;
      m[r] = z;
      for (let i = 1; i < n; i++) {
        z = (m[r + i]! + z) * inv[r + i]!;
        m[r + i] = z;
      }
      for (let i = n - 2; i >= 0; i--) {
        z = m[r + i]! + z * inv[r + i]!;
        m[r + i] = z;
      }
    }
    this.dctY.inverse(phi, m);
    return phi;
  }

  /**
   * Periodic: φ = -L⁺ d by the 2-D DFT, where L is diagonal with eigenvalues
   * λ_p + λ_q = 4 - 2 cos(2πp/n) - 2 cos(2πq/n); the constant mode (0, 0) is set to 0 (φ has mean 0;
   * d has mean 0, the periodic square's flux). FFT along y, transpose, FFT along x, divide, and back
   * (the inverse DFT as the conjugate of the forward of the conjugate).
   */
  private poissonPeriodic(phi: Float64Array, d: Float64Array): Float64Array {
    const n = this.n,
      cells = this.cells;
    const fft = this.fftY!,
      ie = this.invEigen;
    const re = this.modes,
      im = this.modes2,
      tr = this.phi2,
      ti = this.modes3;
    for (let c = 0; c < cells; c++) {
      re[c] = -d[c]!;
      im[c] = 0;
    }
    fft.forward(re, im);
    transpose(tr, re, n);
    transpose(ti, im, n);
    fft.forward(tr, ti);
    const scale = 1 / cells;
    for (let c = 0; c < cells; c++) {
      const f = ie[c]! * scale;
      tr[c] = tr[c]! * f;
      ti[c] = -ti[c]! * f; // conjugated for the inverse
    }
    fft.forward(tr, ti);
    transpose(re, tr, n);
    transpose(im, ti, n);
    fft.forward(re, im);
    for (let c = 0; c < cells; c++) phi[c] = re[c]!; // the real part (conjugation leaves it)
    return phi;
  }

  /**
   * One sweep out = (N a - d) ⊙ inv (d null: N a ⊙ inv), N the neighbour sum: Σ over the neighbours c'
   * of c of a[c'] (walls: the cells that exist; periodic: wrapping). N is symmetric, so the sweep
   * serves the iteration and its transpose alike. Rows with both neighbour rows run branch-free, and
   * their inner cells have four neighbours (inv = 1/4) with walls and periodic alike. When acc is
   * given, acc -= out row by row (the transposed sweeps' running sum, while the row is in cache).
   */
  private sweep(
    out: Float64Array,
    a: Float64Array,
    d: Float64Array | null,
    inv: Float64Array,
    acc: Float64Array | null,
  ): void {
    const n = this.n,
      per = this.periodic;
    const rhs = d ?? this.zeros;
    for (let j = 0; j < n; j++) {
      const r = j * n;
      const up = j > 0 ? r - n : per ? (n - 1) * n : -1,
        dn = j < n - 1 ? r + n : per ? 0 : -1;
      if (up >= 0 && dn >= 0) {
        out[r] = (a[r + 1]! + (per ? a[r + n - 1]! : 0) + a[up]! + a[dn]! - rhs[r]!) * inv[r]!;
        for (let i = 1; i < n - 1; i++)
          out[r + i] = (a[r + i - 1]! + a[r + i + 1]! + a[up + i]! + a[dn + i]! - rhs[r + i]!) * 0.25;
        const e = r + n - 1;
        out[e] = (a[e - 1]! + (per ? a[r]! : 0) + a[up + n - 1]! + a[dn + n - 1]! - rhs[e]!) * inv[e]!;
        if (acc !== null) for (let i = 0; i < n; i++) acc[r + i] = acc[r + i]! - out[r + i]!;
        continue;
      }
      for (let i = 0; i < n; i++) {
        const c = r + i;
        let s = -rhs[c]!;
        if (i > 0) s += a[c - 1]!;
        else if (per) s += a[c + n - 1]!;
        if (i < n - 1) s += a[c + 1]!;
        else if (per) s += a[r]!;
        if (up >= 0) s += a[up + i]!;
        if (dn >= 0) s += a[dn + i]!;
        out[c] = s * inv[c]!;
      }
      if (acc !== null) for (let i = 0; i < n; i++) acc[r + i] = acc[r + i]! - out[r + i]!;
    }
  }

  /** K Jacobi sweeps on L φ = -d from φ = 0: φ_1 = -d / deg, φ_{k+1} = (N φ_k - d) / deg. */
  private jacobi(phi: Float64Array, d: Float64Array, sweeps: number): Float64Array {
    const cells = this.cells;
    const inv = this.invDegree;
    // Ping-pong between phi and a scratch array, started so that the last sweep writes phi (phi must
    // not be d).
    let a = (sweeps - 1) % 2 === 0 ? phi : this.phi2,
      b = a === phi ? this.phi2 : phi;
    firstSweep(a, null, d, inv, cells);
    for (let k = 1; k < sweeps; k++) {
      this.sweep(b, a, d, inv, null);
      const t = a;
      a = b;
      b = t;
    }
    return phi;
  }

  /**
   * Transpose of `jacobi`'s map d ↦ φ_K: with D = diag(1/deg), φ_K = -Σ_{k<K} (D N)^k D d, so
   * Mᵀ s = -Σ_k t_k with t_0 = D s, t_{k+1} = D N t_k (N symmetric). out receives Mᵀ seed.
   */
  private jacobiAdjoint(out: Float64Array, seed: Float64Array, sweeps: number): Float64Array {
    const cells = this.cells;
    const inv = this.invDegree;
    let t = this.modes,
      next = this.phi2;
    firstSweep(out, t, seed, inv, cells);
    for (let k = 1; k < sweeps; k++) {
      this.sweep(next, t, null, inv, out);
      const tmp = t;
      t = next;
      next = tmp;
    }
    return out;
  }
}

/**
 * The first Jacobi sweep from φ = 0: out = -d ⊙ inv, and t = d ⊙ inv when given (the transposed
 * sweeps' first term). A function of its own, not a loop inside `jacobi` and `jacobiAdjoint`: V8
 * compiles a long first loop on the stack (on-stack replacement) before the code after it has run
 * once, and that code then left the compiled function on every call (a deoptimization loop: 600 in
 * one benchmark of DiffTaichi's task run after the exact projection, which made it 1.6 times slower).
 */
function firstSweep(
  out: Float64Array,
  t: Float64Array | null,
  d: Float64Array,
  inv: Float64Array,
  cells: number,
): void {
  if (t === null) for (let c = 0; c < cells; c++) out[c] = -d[c]! * inv[c]!;
  else
    for (let c = 0; c < cells; c++) {
      const tc = d[c]! * inv[c]!;
      t[c] = tc;
      out[c] = -tc;
    }
}

/** out[i n + j] = a[j n + i] (n × n). */
function transpose(out: Float64Array, a: Float64Array, n: number): void {
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) out[i * n + j] = a[j * n + i]!;
}
