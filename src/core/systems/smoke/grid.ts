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
 *   exact:  φ = -L⁺ d by a fast Poisson solve: the orthonormal DCT-II in x (C(p, i) = s_p cos(π p
 *           (i + ½)/n), s_0 = √(1/n), s_p = √(2/n)) diagonalises L's x part with eigenvalues
 *           λ_p = 2 - 2 cos(π p / n); each mode p is then a tridiagonal system in y,
 *           (λ_p + L_y) φ̂_p = r̂_p, solved by Thomas' algorithm with factors computed once. Mode 0 is
 *           L_y alone, singular (constants): φ̂_0 at j = 0 is pinned to 0, which picks one of the
 *           solutions (they differ by a constant, whose gradient is 0), and the compatible right side
 *           (Σ d = 0, the walls' flux) makes it exact. The divergence after is 0 to rounding.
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

/** The grid sizes and indices shared by every kernel. */
export class SmokeGrid {
  /** Cells per side. */
  readonly n: number;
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
  /** Interior faces, as state indices: u faces (i = 1..n-1) row by row, then v faces (j = 1..n-1). */
  readonly faces: Int32Array;
  /** [dt n, dt, β, jacobi sweeps (0: exact)]: the scalars the hot loops read (see adding-a-system.md). */
  readonly scalars: Float64Array;
  /** DCT-II matrix C(p, i) at p n + i (orthonormal). */
  readonly dct: Float64Array;
  /** Thomas factors of mode p at row j, at j n + p: 1 / den (0 at the pinned j = 0 of mode 0). */
  readonly invDen: Float64Array;
  /** Each cell's number of neighbours (Jacobi's diagonal), and its inverse. */
  readonly invDegree: Float64Array;
  // Scratch (never read between calls).
  readonly div: Float64Array;
  readonly phi: Float64Array;
  readonly phi2: Float64Array;
  readonly modes: Float64Array;

  constructor(n: number, dt: number, buoyancy: number, jacobiSweeps: number) {
    if (!Number.isInteger(n) || n < 4) throw new RangeError(`the smoke grid needs n >= 4 cells, got ${n}`);
    this.n = n;
    this.nu = (n + 1) * n;
    this.nvel = 2 * this.nu;
    this.vo = this.nu;
    this.ro = this.nvel;
    this.cells = n * n;
    this.nx = this.nvel + this.cells;
    const faces = new Int32Array(2 * n * (n - 1));
    let q = 0;
    for (let j = 0; j < n; j++) for (let i = 1; i < n; i++) faces[q++] = j * (n + 1) + i;
    for (let j = 1; j < n; j++) for (let i = 0; i < n; i++) faces[q++] = this.vo + j * n + i;
    this.faces = faces;
    this.scalars = Float64Array.of(dt * n, dt, buoyancy, jacobiSweeps);
    this.dct = new Float64Array(n * n);
    for (let p = 0; p < n; p++) {
      const s = p === 0 ? Math.sqrt(1 / n) : Math.sqrt(2 / n);
      for (let i = 0; i < n; i++) this.dct[p * n + i] = s * Math.cos((Math.PI * p * (i + 0.5)) / n);
    }
    this.invDen = new Float64Array(n * n);
    for (let p = 0; p < n; p++) {
      const lambda = 2 - 2 * Math.cos((Math.PI * p) / n);
      let prev = 0; // 1 / den of the row before (0 before row 0, and at mode 0's pinned row 0)
      for (let j = 0; j < n; j++) {
        const b = lambda + (j === 0 || j === n - 1 ? 1 : 2);
        const inv = p === 0 && j === 0 ? 0 : 1 / (b - prev);
        this.invDen[j * n + p] = inv;
        prev = inv;
      }
    }
    this.invDegree = new Float64Array(this.cells);
    for (let j = 0; j < n; j++)
      for (let i = 0; i < n; i++) {
        const deg = (i > 0 ? 1 : 0) + (i < n - 1 ? 1 : 0) + (j > 0 ? 1 : 0) + (j < n - 1 ? 1 : 0);
        this.invDegree[j * n + i] = 1 / deg;
      }
    this.div = new Float64Array(this.cells);
    this.phi = new Float64Array(this.cells);
    this.phi2 = new Float64Array(this.cells);
    this.modes = new Float64Array(this.cells);
  }

  // ---------------------------------------------------------------------------------------------
  // 2. Buoyancy: v(i, j) += dt β (ρ(i, j-1) + ρ(i, j)) / 2 on the interior v faces (linear in ρ).

  /** w[wo + vo ..] += dt β B ρ[ro ..] (ρ read at x[xo + ro ..]). Also the tangent, with dρ for ρ. */
  addBuoyancy(w: Float64Array, wo: number, x: Float64Array, xo: number): void {
    const n = this.n;
    const c = this.scalars[1]! * this.scalars[2]! * 0.5;
    if (c === 0) return;
    const v0 = wo + this.vo,
      r0 = xo + this.ro;
    for (let j = 1; j < n; j++)
      for (let i = 0; i < n; i++) w[v0 + j * n + i]! += c * (x[r0 + (j - 1) * n + i]! + x[r0 + j * n + i]!);
  }

  /** Adjoint: lRho[lo + ro ..] += dt β Bᵀ l[o + vo ..] (the v faces' adjoint pushed to their two cells). */
  addBuoyancyAdjoint(lRho: Float64Array, lo: number, l: Float64Array, o: number): void {
    const n = this.n;
    const c = this.scalars[1]! * this.scalars[2]! * 0.5;
    if (c === 0) return;
    const v0 = o + this.vo,
      r0 = lo + this.ro;
    for (let j = 1; j < n; j++)
      for (let i = 0; i < n; i++) {
        const g = c * l[v0 + j * n + i]!;
        lRho[r0 + (j - 1) * n + i]! += g;
        lRho[r0 + j * n + i]! += g;
      }
  }

  // ---------------------------------------------------------------------------------------------
  // 3. Semi-Lagrangian self-advection of the velocity: out = A(w; w).

  /** out[oo .. oo + nvel) = A(w[wo ..]; w[wo ..]); wall faces 0. out must not overlap w. */
  advectVelocity(out: Float64Array, oo: number, w: Float64Array, wo: number): void {
    this.advectVelocityKernel(out, oo, w, wo, null, 0, 0);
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
    this.advectVelocityKernel(out, oo, w, wo, dw, dwo, 1);
  }

  /**
   * Forward (mode 0) or tangent (mode 1, dw given) of the velocity advection; one loop so the two
   * cannot drift apart. In tangent mode out = W dw + (∂q/∂g)(-dt n) dU, W the bilinear weights.
   */
  private advectVelocityKernel(
    out: Float64Array,
    oo: number,
    w: Float64Array,
    wo: number,
    dw: Float64Array | null,
    dwo: number,
    mode: number,
  ): void {
    const n = this.n,
      n1 = n + 1;
    const dtn = this.scalars[0]!;
    const uo = wo,
      vo = wo + this.vo;
    const du = dwo,
      dv = dwo + this.vo;
    const t = mode === 1 && dw !== null ? dw : w;
    // u faces: sample the u grid ((n + 1) × n, x index 0..n, y index 0..n-1).
    for (let j = 0; j < n; j++) {
      const row = j * n1;
      out[oo + row] = 0;
      out[oo + row + n] = 0;
      for (let i = 1; i < n; i++) {
        const ux = w[uo + row + i]!;
        const va = j * n + i - 1,
          vb = (j + 1) * n + i - 1;
        const vy = 0.25 * (w[vo + va]! + w[vo + va + 1]! + w[vo + vb]! + w[vo + vb + 1]!);
        let gx = i - dtn * ux,
          gy = j - dtn * vy;
        let sx = 1,
          sy = 1;
        if (gx < 0) {
          gx = 0;
          sx = 0;
        } else if (gx > n) {
          gx = n;
          sx = 0;
        }
        if (gy < 0) {
          gy = 0;
          sy = 0;
        } else if (gy > n - 1) {
          gy = n - 1;
          sy = 0;
        }
        let i0 = gx | 0,
          j0 = gy | 0;
        if (i0 > n - 1) i0 = n - 1;
        if (j0 > n - 2) j0 = n - 2;
        const fx = gx - i0,
          fy = gy - j0;
        const a = uo + j0 * n1 + i0;
        const q00 = w[a]!,
          q10 = w[a + 1]!,
          q01 = w[a + n1]!,
          q11 = w[a + n1 + 1]!;
        if (mode === 0) {
          out[oo + row + i] = (1 - fx) * ((1 - fy) * q00 + fy * q01) + fx * ((1 - fy) * q10 + fy * q11);
        } else {
          const b = du + j0 * n1 + i0;
          const sampled =
            (1 - fx) * ((1 - fy) * t[b]! + fy * t[b + n1]!) +
            fx * ((1 - fy) * t[b + 1]! + fy * t[b + n1 + 1]!);
          const dux = t[du + row + i]!;
          const dvy = 0.25 * (t[dv + va]! + t[dv + va + 1]! + t[dv + vb]! + t[dv + vb + 1]!);
          const slopeX = sx * ((1 - fy) * (q10 - q00) + fy * (q11 - q01));
          const slopeY = sy * ((1 - fx) * (q01 - q00) + fx * (q11 - q10));
          out[oo + row + i] = sampled - dtn * (slopeX * dux + slopeY * dvy);
        }
      }
    }
    // v faces: sample the v grid (n × (n + 1), x index 0..n-1, y index 0..n).
    const ov = oo + this.vo;
    for (let i = 0; i < n; i++) {
      out[ov + i] = 0;
      out[ov + n * n + i] = 0;
    }
    for (let j = 1; j < n; j++) {
      const row = j * n;
      for (let i = 0; i < n; i++) {
        const vy = w[vo + row + i]!;
        const ua = (j - 1) * n1 + i,
          ub = j * n1 + i;
        const ux = 0.25 * (w[uo + ua]! + w[uo + ua + 1]! + w[uo + ub]! + w[uo + ub + 1]!);
        let gx = i - dtn * ux,
          gy = j - dtn * vy;
        let sx = 1,
          sy = 1;
        if (gx < 0) {
          gx = 0;
          sx = 0;
        } else if (gx > n - 1) {
          gx = n - 1;
          sx = 0;
        }
        if (gy < 0) {
          gy = 0;
          sy = 0;
        } else if (gy > n) {
          gy = n;
          sy = 0;
        }
        let i0 = gx | 0,
          j0 = gy | 0;
        if (i0 > n - 2) i0 = n - 2;
        if (j0 > n - 1) j0 = n - 1;
        const fx = gx - i0,
          fy = gy - j0;
        const a = vo + j0 * n + i0;
        const q00 = w[a]!,
          q10 = w[a + 1]!,
          q01 = w[a + n]!,
          q11 = w[a + n + 1]!;
        if (mode === 0) {
          out[ov + row + i] = (1 - fx) * ((1 - fy) * q00 + fy * q01) + fx * ((1 - fy) * q10 + fy * q11);
        } else {
          const b = dv + j0 * n + i0;
          const sampled =
            (1 - fx) * ((1 - fy) * t[b]! + fy * t[b + n]!) + fx * ((1 - fy) * t[b + 1]! + fy * t[b + n + 1]!);
          const dvy = t[dv + row + i]!;
          const dux = 0.25 * (t[du + ua]! + t[du + ua + 1]! + t[du + ub]! + t[du + ub + 1]!);
          const slopeX = sx * ((1 - fy) * (q10 - q00) + fy * (q11 - q01));
          const slopeY = sy * ((1 - fx) * (q01 - q00) + fx * (q11 - q10));
          out[ov + row + i] = sampled - dtn * (slopeX * dux + slopeY * dvy);
        }
      }
    }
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
    const n = this.n,
      n1 = n + 1;
    const dtn = this.scalars[0]!;
    const uo = wo,
      vo = wo + this.vo;
    const lu = lwo,
      lv = lwo + this.vo;
    for (let j = 0; j < n; j++) {
      const row = j * n1;
      for (let i = 1; i < n; i++) {
        const g = l[lo + row + i]!;
        if (g === 0) continue;
        const ux = w[uo + row + i]!;
        const va = j * n + i - 1,
          vb = (j + 1) * n + i - 1;
        const vy = 0.25 * (w[vo + va]! + w[vo + va + 1]! + w[vo + vb]! + w[vo + vb + 1]!);
        let gx = i - dtn * ux,
          gy = j - dtn * vy;
        let sx = 1,
          sy = 1;
        if (gx < 0) {
          gx = 0;
          sx = 0;
        } else if (gx > n) {
          gx = n;
          sx = 0;
        }
        if (gy < 0) {
          gy = 0;
          sy = 0;
        } else if (gy > n - 1) {
          gy = n - 1;
          sy = 0;
        }
        let i0 = gx | 0,
          j0 = gy | 0;
        if (i0 > n - 1) i0 = n - 1;
        if (j0 > n - 2) j0 = n - 2;
        const fx = gx - i0,
          fy = gy - j0;
        const a = j0 * n1 + i0;
        const q00 = w[uo + a]!,
          q10 = w[uo + a + 1]!,
          q01 = w[uo + a + n1]!,
          q11 = w[uo + a + n1 + 1]!;
        lw[lu + a]! += (1 - fx) * (1 - fy) * g;
        lw[lu + a + 1]! += fx * (1 - fy) * g;
        lw[lu + a + n1]! += (1 - fx) * fy * g;
        lw[lu + a + n1 + 1]! += fx * fy * g;
        const gX = -dtn * g * sx * ((1 - fy) * (q10 - q00) + fy * (q11 - q01));
        const gY = -0.25 * dtn * g * sy * ((1 - fx) * (q01 - q00) + fx * (q11 - q10));
        lw[lu + row + i]! += gX;
        lw[lv + va]! += gY;
        lw[lv + va + 1]! += gY;
        lw[lv + vb]! += gY;
        lw[lv + vb + 1]! += gY;
      }
    }
    const ov = lo + this.vo;
    for (let j = 1; j < n; j++) {
      const row = j * n;
      for (let i = 0; i < n; i++) {
        const g = l[ov + row + i]!;
        if (g === 0) continue;
        const vy = w[vo + row + i]!;
        const ua = (j - 1) * n1 + i,
          ub = j * n1 + i;
        const ux = 0.25 * (w[uo + ua]! + w[uo + ua + 1]! + w[uo + ub]! + w[uo + ub + 1]!);
        let gx = i - dtn * ux,
          gy = j - dtn * vy;
        let sx = 1,
          sy = 1;
        if (gx < 0) {
          gx = 0;
          sx = 0;
        } else if (gx > n - 1) {
          gx = n - 1;
          sx = 0;
        }
        if (gy < 0) {
          gy = 0;
          sy = 0;
        } else if (gy > n) {
          gy = n;
          sy = 0;
        }
        let i0 = gx | 0,
          j0 = gy | 0;
        if (i0 > n - 2) i0 = n - 2;
        if (j0 > n - 1) j0 = n - 1;
        const fx = gx - i0,
          fy = gy - j0;
        const a = j0 * n + i0;
        const q00 = w[vo + a]!,
          q10 = w[vo + a + 1]!,
          q01 = w[vo + a + n]!,
          q11 = w[vo + a + n + 1]!;
        lw[lv + a]! += (1 - fx) * (1 - fy) * g;
        lw[lv + a + 1]! += fx * (1 - fy) * g;
        lw[lv + a + n]! += (1 - fx) * fy * g;
        lw[lv + a + n + 1]! += fx * fy * g;
        const gX = -0.25 * dtn * g * sx * ((1 - fy) * (q10 - q00) + fy * (q11 - q01));
        const gY = -dtn * g * sy * ((1 - fx) * (q01 - q00) + fx * (q11 - q10));
        lw[lv + row + i]! += gY;
        lw[lu + ua]! += gX;
        lw[lu + ua + 1]! += gX;
        lw[lu + ub]! += gX;
        lw[lu + ub + 1]! += gX;
      }
    }
  }

  // ---------------------------------------------------------------------------------------------
  // 5. Semi-Lagrangian advection of the density by a velocity field: out = R(ρ; u).

  /** out[oo .. oo + n²) = R(rho[ro ..]; vel[velo ..]). out must not overlap rho. */
  advectDensity(
    out: Float64Array,
    oo: number,
    rho: Float64Array,
    rho0: number,
    vel: Float64Array,
    velo: number,
  ): void {
    this.advectDensityKernel(out, oo, rho, rho0, vel, velo, null, 0, null, 0);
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
    this.advectDensityKernel(out, oo, rho, rho0, vel, velo, dRho, dRho0, dVel, dVelo);
  }

  private advectDensityKernel(
    out: Float64Array,
    oo: number,
    rho: Float64Array,
    r0: number,
    vel: Float64Array,
    velo: number,
    dRho: Float64Array | null,
    dr0: number,
    dVel: Float64Array | null,
    dvo: number,
  ): void {
    const n = this.n,
      n1 = n + 1;
    const dtn = this.scalars[0]!;
    const uo = velo,
      vo = velo + this.vo;
    const tangent = dRho !== null;
    const dR = dRho ?? rho;
    const dV = dVel ?? vel;
    const moves = dVel !== null;
    for (let j = 0; j < n; j++) {
      for (let i = 0; i < n; i++) {
        const ua = j * n1 + i,
          va = j * n + i;
        const ux = 0.5 * (vel[uo + ua]! + vel[uo + ua + 1]!);
        const vy = 0.5 * (vel[vo + va]! + vel[vo + va + n]!);
        let gx = i - dtn * ux,
          gy = j - dtn * vy;
        let sx = 1,
          sy = 1;
        if (gx < 0) {
          gx = 0;
          sx = 0;
        } else if (gx > n - 1) {
          gx = n - 1;
          sx = 0;
        }
        if (gy < 0) {
          gy = 0;
          sy = 0;
        } else if (gy > n - 1) {
          gy = n - 1;
          sy = 0;
        }
        let i0 = gx | 0,
          j0 = gy | 0;
        if (i0 > n - 2) i0 = n - 2;
        if (j0 > n - 2) j0 = n - 2;
        const fx = gx - i0,
          fy = gy - j0;
        const a = j0 * n + i0;
        if (!tangent) {
          out[oo + va] =
            (1 - fx) * ((1 - fy) * rho[r0 + a]! + fy * rho[r0 + a + n]!) +
            fx * ((1 - fy) * rho[r0 + a + 1]! + fy * rho[r0 + a + n + 1]!);
        } else {
          let d =
            (1 - fx) * ((1 - fy) * dR[dr0 + a]! + fy * dR[dr0 + a + n]!) +
            fx * ((1 - fy) * dR[dr0 + a + 1]! + fy * dR[dr0 + a + n + 1]!);
          if (moves) {
            const q00 = rho[r0 + a]!,
              q10 = rho[r0 + a + 1]!,
              q01 = rho[r0 + a + n]!,
              q11 = rho[r0 + a + n + 1]!;
            const dux = 0.5 * (dV[dvo + ua]! + dV[dvo + ua + 1]!);
            const dvy = 0.5 * (dV[dvo + this.vo + va]! + dV[dvo + this.vo + va + n]!);
            const slopeX = sx * ((1 - fy) * (q10 - q00) + fy * (q11 - q01));
            const slopeY = sy * ((1 - fx) * (q01 - q00) + fx * (q11 - q10));
            d -= dtn * (slopeX * dux + slopeY * dvy);
          }
          out[oo + va] = d;
        }
      }
    }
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
    const n = this.n,
      n1 = n + 1;
    const dtn = this.scalars[0]!;
    const uo = velo,
      vo = velo + this.vo;
    for (let j = 0; j < n; j++) {
      for (let i = 0; i < n; i++) {
        const va = j * n + i;
        const g = l[lo + va]!;
        if (g === 0) continue;
        const ua = j * n1 + i;
        const ux = 0.5 * (vel[uo + ua]! + vel[uo + ua + 1]!);
        const vy = 0.5 * (vel[vo + va]! + vel[vo + va + n]!);
        let gx = i - dtn * ux,
          gy = j - dtn * vy;
        let sx = 1,
          sy = 1;
        if (gx < 0) {
          gx = 0;
          sx = 0;
        } else if (gx > n - 1) {
          gx = n - 1;
          sx = 0;
        }
        if (gy < 0) {
          gy = 0;
          sy = 0;
        } else if (gy > n - 1) {
          gy = n - 1;
          sy = 0;
        }
        let i0 = gx | 0,
          j0 = gy | 0;
        if (i0 > n - 2) i0 = n - 2;
        if (j0 > n - 2) j0 = n - 2;
        const fx = gx - i0,
          fy = gy - j0;
        const a = j0 * n + i0;
        lRho[lro + a]! += (1 - fx) * (1 - fy) * g;
        lRho[lro + a + 1]! += fx * (1 - fy) * g;
        lRho[lro + a + n]! += (1 - fx) * fy * g;
        lRho[lro + a + n + 1]! += fx * fy * g;
        if (lVel !== null) {
          const q00 = rho[r0 + a]!,
            q10 = rho[r0 + a + 1]!,
            q01 = rho[r0 + a + n]!,
            q11 = rho[r0 + a + n + 1]!;
          const gX = -0.5 * dtn * g * sx * ((1 - fy) * (q10 - q00) + fy * (q11 - q01));
          const gY = -0.5 * dtn * g * sy * ((1 - fx) * (q01 - q00) + fx * (q11 - q10));
          lVel[lvo + ua]! += gX;
          lVel[lvo + ua + 1]! += gX;
          lVel[lvo + this.vo + va]! += gY;
          lVel[lvo + this.vo + va + n]! += gY;
        }
      }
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
   * Adjoint: out = Pᵀ l = Z l - G Mᵀ D Z l (Z zeroes the wall faces, which P neither reads nor keeps).
   * Mᵀ = M for both solvers (the header), applied by `solvePressureAdjoint`. out may be l.
   */
  projectAdjoint(out: Float64Array, oo: number, l: Float64Array, lo: number): void {
    this.divergence(this.div, l, lo);
    this.solvePressureAdjoint(this.phi, this.div);
    this.subtractGradient(out, oo, l, lo, this.phi);
  }

  /** d(c) = u(i+1, j) - u(i, j) + v(i, j+1) - v(i, j) of w[wo ..], with the wall faces read as 0. */
  divergence(d: Float64Array, w: Float64Array, wo: number): Float64Array {
    const n = this.n,
      n1 = n + 1;
    const uo = wo,
      vo = wo + this.vo;
    for (let j = 0; j < n; j++) {
      for (let i = 0; i < n; i++) {
        const ul = i > 0 ? w[uo + j * n1 + i]! : 0;
        const ur = i < n - 1 ? w[uo + j * n1 + i + 1]! : 0;
        const vb = j > 0 ? w[vo + j * n + i]! : 0;
        const vt = j < n - 1 ? w[vo + (j + 1) * n + i]! : 0;
        d[j * n + i] = ur - ul + vt - vb;
      }
    }
    return d;
  }

  /** out = w - G φ on the interior faces, 0 on the walls (out may be w). */
  private subtractGradient(
    out: Float64Array,
    oo: number,
    w: Float64Array,
    wo: number,
    phi: Float64Array,
  ): void {
    const n = this.n,
      n1 = n + 1;
    for (let j = 0; j < n; j++) {
      const row = j * n1;
      out[oo + row] = 0;
      for (let i = 1; i < n; i++)
        out[oo + row + i] = w[wo + row + i]! - (phi[j * n + i]! - phi[j * n + i - 1]!);
      out[oo + row + n] = 0;
    }
    const ov = oo + this.vo,
      wv = wo + this.vo;
    for (let i = 0; i < n; i++) {
      out[ov + i] = 0;
      out[ov + n * n + i] = 0;
    }
    for (let j = 1; j < n; j++)
      for (let i = 0; i < n; i++)
        out[ov + j * n + i] = w[wv + j * n + i]! - (phi[j * n + i]! - phi[(j - 1) * n + i]!);
  }

  /** φ = M d: the solve of L φ = -d (exact) or K Jacobi sweeps, by the grid's setting. */
  solvePressure(phi: Float64Array, d: Float64Array): Float64Array {
    const sweeps = this.scalars[3]!;
    return sweeps > 0 ? this.jacobi(phi, d, sweeps) : this.poisson(phi, d);
  }

  /** φ = Mᵀ d. */
  solvePressureAdjoint(phi: Float64Array, d: Float64Array): Float64Array {
    const sweeps = this.scalars[3]!;
    // The exact solve's code is its own transpose (Cᵀ T⁻¹ C, T symmetric), so it is reused.
    return sweeps > 0 ? this.jacobiAdjoint(phi, d, sweeps) : this.poisson(phi, d);
  }

  /**
   * φ = -L⁺ d (pinned at cell (0, 0) in mode 0): DCT-II along x, Thomas along y per mode, inverse
   * DCT. The DCT's even/odd symmetry C(p, n-1-i) = (-1)^p C(p, i) halves its multiplications.
   */
  private poisson(phi: Float64Array, d: Float64Array): Float64Array {
    const n = this.n;
    const C = this.dct,
      inv = this.invDen,
      m = this.modes;
    const half = n >> 1,
      odd = n & 1;
    // r̂(j, p) = -Σ_i C(p, i) d(j, i)
    for (let j = 0; j < n; j++) {
      const r = j * n;
      for (let p = 0; p < n; p++) {
        const c = p * n;
        let s = 0;
        if ((p & 1) === 0) {
          for (let i = 0; i < half; i++) s += C[c + i]! * (d[r + i]! + d[r + n - 1 - i]!);
        } else {
          for (let i = 0; i < half; i++) s += C[c + i]! * (d[r + i]! - d[r + n - 1 - i]!);
        }
        if (odd === 1) s += C[c + half]! * d[r + half]!;
        m[r + p] = -s;
      }
    }
    // Thomas in y, all modes at once: z_j = (r_j + z_{j-1}) / den_j, then φ_j = z_j + φ_{j+1} / den_j.
    for (let p = 0; p < n; p++) m[p] = m[p]! * inv[p]!;
    for (let j = 1; j < n; j++) {
      const r = j * n,
        q = r - n;
      for (let p = 0; p < n; p++) m[r + p] = (m[r + p]! + m[q + p]!) * inv[r + p]!;
    }
    for (let j = n - 2; j >= 0; j--) {
      const r = j * n,
        q = r + n;
      for (let p = 0; p < n; p++) m[r + p] = m[r + p]! + m[q + p]! * inv[r + p]!;
    }
    // φ(j, i) = Σ_p C(p, i) φ̂(j, p): even p give the symmetric part, odd p the antisymmetric.
    for (let j = 0; j < n; j++) {
      const r = j * n;
      for (let i = 0; i < half + odd; i++) {
        let even = 0,
          oddSum = 0;
        for (let p = 0; p < n; p += 2) even += C[p * n + i]! * m[r + p]!;
        for (let p = 1; p < n; p += 2) oddSum += C[p * n + i]! * m[r + p]!;
        phi[r + i] = even + oddSum;
        phi[r + n - 1 - i] = even - oddSum;
      }
    }
    return phi;
  }

  /** K Jacobi sweeps on L φ = -d from φ = 0: φ ← (-d + Σ_{c'} φ(c')) / deg (ping-pong buffers). */
  private jacobi(phi: Float64Array, d: Float64Array, sweeps: number): Float64Array {
    const n = this.n;
    const inv = this.invDegree;
    let a = this.phi2,
      b = this.modes;
    a.fill(0);
    for (let k = 0; k < sweeps; k++) {
      for (let j = 0; j < n; j++)
        for (let i = 0; i < n; i++) {
          const c = j * n + i;
          let s = -d[c]!;
          if (i > 0) s += a[c - 1]!;
          if (i < n - 1) s += a[c + 1]!;
          if (j > 0) s += a[c - n]!;
          if (j < n - 1) s += a[c + n]!;
          b[c] = s * inv[c]!;
        }
      const t = a;
      a = b;
      b = t;
    }
    for (let c = 0; c < this.cells; c++) phi[c] = a[c]!;
    return phi;
  }

  /**
   * Transpose of `jacobi`'s map d ↦ φ_K: the sweeps backwards. With t = φ̄ / deg, each sweep gives
   * d̄ -= t and φ̄ ← N t (N the neighbour sum, symmetric). phi receives d̄ = Mᵀ d.
   */
  private jacobiAdjoint(out: Float64Array, seed: Float64Array, sweeps: number): Float64Array {
    const n = this.n;
    const inv = this.invDegree;
    const t = this.modes;
    const bar = this.phi2;
    for (let c = 0; c < this.cells; c++) {
      bar[c] = seed[c]!;
      out[c] = 0;
    }
    for (let k = 0; k < sweeps; k++) {
      for (let c = 0; c < this.cells; c++) {
        const tc = bar[c]! * inv[c]!;
        t[c] = tc;
        out[c] = out[c]! - tc;
      }
      if (k === sweeps - 1) break; // φ_0 = 0 is a constant: its adjoint is not needed
      for (let j = 0; j < n; j++)
        for (let i = 0; i < n; i++) {
          const c = j * n + i;
          let s = 0;
          if (i > 0) s += t[c - 1]!;
          if (i < n - 1) s += t[c + 1]!;
          if (j > 0) s += t[c - n]!;
          if (j < n - 1) s += t[c + n]!;
          bar[c] = s;
        }
    }
    return out;
  }
}
