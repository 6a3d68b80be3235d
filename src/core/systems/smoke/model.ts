/**
 * The smoke's kernels as a Model (the description and sizes are SmokeLayout in smoke.ts; the grid's
 * kernels and their derivatives in grid.ts; the keyframe terms in targets.ts). A chunk of its own:
 * loadSystems() imports it (src/core/systems/index.ts), so the page's script does not carry it.
 */
import type { Keyframe } from '../../scenarioTypes.ts';
import type { FieldView, ModelSetup } from '../../system.ts';
import { SmokeGrid } from './grid.ts';
import { SmokeLayout, setSmokeKernels } from './smoke.ts';
import { DensityKeyframes, drawShape } from './targets.ts';

/** One compiled smoke: the grid, the control map, scratch and the Model kernels. */
export class SmokeModel extends SmokeLayout {
  readonly grid: SmokeGrid;
  // Wind basis, separable: gx[b (n + 1) + i] at the u faces' x = i / n, gc[b n + i] at cell centres.
  private readonly gFace: Float64Array;
  private readonly gCell: Float64Array;
  // Scratch (velocity-sized unless said).
  private readonly s1: Float64Array;
  private readonly s2: Float64Array;
  private readonly t1: Float64Array;
  private readonly t2: Float64Array;
  private readonly next: Float64Array;
  private readonly rhoTmp: Float64Array;
  private readonly lRho: Float64Array;
  private readonly windTmp: Float64Array;
  /** What the app draws (Model.field). */
  readonly field: FieldView;
  /** dt s χ: the density the source adds per step (s the rate, χ the anti-aliased disk), or null. */
  private readonly source: Float64Array | null;

  constructor(setup: ModelSetup) {
    super(setup);
    const p = setup.params;
    const n = this.n;
    const jacobi = p.projection === 'jacobi' ? (p.jacobiSweeps as number) : 0;
    this.grid = new SmokeGrid(n, setup.dt, p.buoyancy as number, jacobi, this.periodic);
    const k = this.lattice;
    const sigma = 0.6 / k;
    const bump = (s: number, b: number): number => Math.exp(-0.5 * ((s - (b + 0.5) / k) / sigma) ** 2);
    this.gFace = new Float64Array(k * (n + 1));
    this.gCell = new Float64Array(k * n);
    for (let b = 0; b < k; b++) {
      for (let i = 0; i <= n; i++) this.gFace[b * (n + 1) + i] = bump(i / n, b);
      for (let i = 0; i < n; i++) this.gCell[b * n + i] = bump((i + 0.5) / n, b);
    }
    const nvel = this.grid.nvel;
    this.s1 = new Float64Array(nvel);
    this.s2 = new Float64Array(nvel);
    this.t1 = new Float64Array(nvel);
    this.t2 = new Float64Array(nvel);
    this.next = new Float64Array(nvel);
    this.rhoTmp = new Float64Array(this.grid.cells);
    this.lRho = new Float64Array(this.grid.cells);
    this.windTmp = new Float64Array(k * (n + 1));
    this.field = new SmokeField(this);
    this.source = null;
    if (this.sourceRate > 0) {
      const src = drawShape(new Float64Array(n * n), 0, n, 'puff', ...this.sourceCentre, this.sourceRadius);
      for (let c = 0; c < n * n; c++) src[c] = src[c]! * setup.dt * this.sourceRate;
      this.source = src;
    }
  }

  /** s[0 .. nvel) += F a[ao ..]: the controls' acceleration on every face (for drawing the wind). */
  controlAcceleration(s: Float64Array, a: Float64Array, ao: number): void {
    this.addControls(s, 0, a, ao, 1);
  }

  override initialState(
    out: Float64Array,
    o: number,
    position: readonly [number, number],
    velocity: readonly [number, number],
  ): Float64Array {
    const g = this.grid;
    for (let r = 0; r < g.nvel; r++) out[o + r] = 0;
    const faces = g.faces;
    for (let q = 0; q < faces.length; q++) out[o + faces[q]!] = faces[q]! < g.vo ? velocity[0] : velocity[1];
    drawShape(out, o + g.ro, g.n, 'puff', position[0], position[1], this.puffRadius);
    return out;
  }

  override keyframeTerms(keyframes: readonly Keyframe[]): DensityKeyframes {
    return new DensityKeyframes(keyframes, this.n, this.grid.ro, this.blurWidth, this.puffRadius);
  }

  // ---------------------------------------------------------------------------------------------
  // Step 1: the controls' acceleration on the faces, s[face] += dt (F a)[face].

  /** s[so ..] (velocity) += scale F a[ao ..]: forces face by face, or the wind bumps summed. */
  private addControls(s: Float64Array, so: number, a: Float64Array, ao: number, scale: number): void {
    if (this.na === 0) return;
    const g = this.grid;
    if (this.mode === 'forces') {
      const faces = g.faces;
      for (let q = 0; q < faces.length; q++) s[so + faces[q]!]! += scale * a[ao + q]!;
      return;
    }
    // Wind: field(face) = Σ_{by, bx} c[by k + bx] gx_bx(face x) gy_by(face y), per component.
    const n = g.n,
      n1 = n + 1,
      k = this.lattice,
      first = this.periodic ? 0 : 1; // the first free face of a row (u) or column (v)
    const tmp = this.windTmp;
    const gF = this.gFace,
      gC = this.gCell;
    // u faces: x = i / n (faces), y = (j + ½) / n (cells). tmp[by n1 + i] = Σ_bx c[by k + bx] gF[bx n1 + i].
    for (let by = 0; by < k; by++)
      for (let i = 0; i <= n; i++) {
        let t = 0;
        for (let bx = 0; bx < k; bx++) t += a[ao + by * k + bx]! * gF[bx * n1 + i]!;
        tmp[by * n1 + i] = t;
      }
    for (let j = 0; j < n; j++)
      for (let i = first; i < n; i++) {
        let f = 0;
        for (let by = 0; by < k; by++) f += gC[by * n + j]! * tmp[by * n1 + i]!;
        s[so + j * n1 + i]! += scale * f;
      }
    // v faces: x = (i + ½) / n (cells), y = j / n (faces).
    const co = ao + k * k;
    for (let by = 0; by < k; by++)
      for (let i = 0; i < n; i++) {
        let t = 0;
        for (let bx = 0; bx < k; bx++) t += a[co + by * k + bx]! * gC[bx * n + i]!;
        tmp[by * n1 + i] = t;
      }
    const vo = so + g.vo;
    for (let j = first; j < n; j++)
      for (let i = 0; i < n; i++) {
        let f = 0;
        for (let by = 0; by < k; by++) f += gF[by * n1 + j]! * tmp[by * n1 + i]!;
        s[vo + j * n + i]! += scale * f;
      }
  }

  /** outA[oa ..] = scale Fᵀ l[lo ..] (the adjoint of addControls). */
  private controlsAdjoint(outA: Float64Array, oa: number, l: Float64Array, lo: number, scale: number): void {
    if (this.na === 0) return;
    const g = this.grid;
    if (this.mode === 'forces') {
      const faces = g.faces;
      for (let q = 0; q < faces.length; q++) outA[oa + q] = scale * l[lo + faces[q]!]!;
      return;
    }
    const n = g.n,
      n1 = n + 1,
      k = this.lattice,
      first = this.periodic ? 0 : 1;
    const tmp = this.windTmp;
    const gF = this.gFace,
      gC = this.gCell;
    // u: tmp[by n1 + i] = Σ_j gC[by n + j] l_u(i, j); c[by k + bx] = scale Σ_i gF[bx n1 + i] tmp[by n1 + i].
    for (let by = 0; by < k; by++)
      for (let i = 0; i <= n; i++) {
        let t = 0;
        if (i >= first && i < n) for (let j = 0; j < n; j++) t += gC[by * n + j]! * l[lo + j * n1 + i]!;
        tmp[by * n1 + i] = t;
      }
    for (let by = 0; by < k; by++)
      for (let bx = 0; bx < k; bx++) {
        let c = 0;
        for (let i = 0; i <= n; i++) c += gF[bx * n1 + i]! * tmp[by * n1 + i]!;
        outA[oa + by * k + bx] = scale * c;
      }
    const vo = lo + g.vo,
      co = oa + k * k;
    for (let by = 0; by < k; by++)
      for (let i = 0; i < n; i++) {
        let t = 0;
        for (let j = first; j < n; j++) t += gF[by * n1 + j]! * l[vo + j * n + i]!;
        tmp[by * n1 + i] = t;
      }
    for (let by = 0; by < k; by++)
      for (let bx = 0; bx < k; bx++) {
        let c = 0;
        for (let i = 0; i < n; i++) c += gC[bx * n + i]! * tmp[by * n1 + i]!;
        outA[co + by * k + bx] = scale * c;
      }
  }

  /** s1 = u_i + dt F a_i + dt β B ρ_i: the velocity that step 3 advects. */
  private preAdvection(x: Float64Array, xo: number, a: Float64Array, ao: number): Float64Array {
    const s1 = this.s1;
    const nvel = this.grid.nvel;
    for (let r = 0; r < nvel; r++) s1[r] = x[xo + r]!;
    this.addControls(s1, 0, a, ao, this.dt);
    this.grid.addBuoyancy(s1, 0, x, xo);
    return s1;
  }

  // ---------------------------------------------------------------------------------------------
  // The Model kernels.

  override step(
    out: Float64Array,
    o: number,
    x: Float64Array,
    xo: number,
    a: Float64Array,
    ao: number,
  ): Float64Array {
    const g = this.grid;
    const s1 = this.preAdvection(x, xo, a, ao);
    g.advectVelocity(this.s2, 0, s1, 0);
    const rho = this.rhoTmp;
    for (let c = 0; c < g.cells; c++) rho[c] = x[xo + g.ro + c]!;
    g.project(out, o, this.s2, 0);
    g.advectDensity(out, o + g.ro, rho, 0, out, o);
    this.addSource(out, o);
    return out;
  }

  /**
   * Step 5's source: ρ_{i+1} += dt s χ (x[o ..] a state). A constant, so the step's tangent and adjoint
   * do not see it.
   */
  private addSource(x: Float64Array, o: number): void {
    const src = this.source;
    if (src === null) return;
    const r = o + this.grid.ro;
    for (let c = 0; c < src.length; c++) x[r + c]! += src[c]!;
  }

  override stepTangent(
    out: Float64Array,
    o: number,
    x: Float64Array,
    xo: number,
    a: Float64Array,
    ao: number,
    dx: Float64Array,
    dxo: number,
    da: Float64Array | null,
    dao: number,
  ): Float64Array {
    const g = this.grid;
    const s1 = this.preAdvection(x, xo, a, ao);
    g.advectVelocity(this.s2, 0, s1, 0);
    g.project(this.next, 0, this.s2, 0);
    this.tangentAt(out, o, x, xo, this.next, 0, s1, dx, dxo, da, dao);
    return out;
  }

  /**
   * The tangent of one step given its pre-advection velocity s1 and its result's velocity next[no ..]:
   *   ds1 = du_i + dt F da + dt β B dρ_i,  du_{i+1} = P (∂A/∂w) ds1,  dρ_{i+1} = (∂R/∂ρ) dρ_i + (∂R/∂u) du_{i+1}.
   * out may be dx.
   */
  private tangentAt(
    out: Float64Array,
    o: number,
    x: Float64Array,
    xo: number,
    next: Float64Array,
    no: number,
    s1: Float64Array,
    dx: Float64Array,
    dxo: number,
    da: Float64Array | null,
    dao: number,
  ): void {
    const g = this.grid;
    const t1 = this.t1,
      t2 = this.t2;
    for (let r = 0; r < g.nvel; r++) t1[r] = dx[dxo + r]!;
    if (da !== null) this.addControls(t1, 0, da, dao, this.dt);
    g.addBuoyancy(t1, 0, dx, dxo);
    g.advectVelocityTangent(t2, 0, s1, 0, t1, 0);
    g.project(t2, 0, t2, 0);
    const dRho = this.rhoTmp;
    for (let c = 0; c < g.cells; c++) dRho[c] = dx[dxo + g.ro + c]!;
    g.advectDensityTangent(out, o + g.ro, x, xo + g.ro, next, no, dRho, 0, t2, 0);
    for (let r = 0; r < g.nvel; r++) out[o + r] = t2[r]!;
  }

  override stepAdjoint(
    outL: Float64Array,
    lo: number,
    outA: Float64Array | null,
    oa: number,
    x: Float64Array,
    xo: number,
    a: Float64Array,
    ao: number,
    l: Float64Array,
    lio: number,
  ): void {
    const g = this.grid;
    const s1 = this.preAdvection(x, xo, a, ao);
    g.advectVelocity(this.s2, 0, s1, 0);
    g.project(this.next, 0, this.s2, 0);
    this.adjointAt(outL, lo, outA, oa, x, xo, this.next, 0, s1, l, lio);
  }

  /**
   * The adjoint of one step (l: the adjoint of x_{i+1}; outL receives that of x_i), in reverse order:
   *   ρ̄_i = (∂R/∂ρ)ᵀ ρ̄',  ū' += (∂R/∂u)ᵀ ρ̄',  w̄3 = Pᵀ ū',  w̄2 = (∂A/∂w)ᵀ w̄3,
   *   ρ̄_i += dt β Bᵀ w̄2,  ū_i = w̄2,  ā_i = dt Fᵀ w̄2.
   * outL may be l.
   */
  private adjointAt(
    outL: Float64Array,
    lo: number,
    outA: Float64Array | null,
    oa: number,
    x: Float64Array,
    xo: number,
    next: Float64Array,
    no: number,
    s1: Float64Array,
    l: Float64Array,
    lio: number,
  ): void {
    const g = this.grid;
    const nvel = g.nvel;
    const lVel = this.t1,
      lw = this.t2,
      lRho = this.lRho;
    for (let r = 0; r < nvel; r++) lVel[r] = l[lio + r]!;
    lRho.fill(0);
    g.advectDensityAdjoint(lRho, 0, lVel, 0, x, xo + g.ro, next, no, l, lio + g.ro);
    g.projectAdjoint(lVel, 0, lVel, 0);
    lw.fill(0);
    g.advectVelocityAdjoint(lw, 0, s1, 0, lVel, 0);
    if (outA !== null) this.controlsAdjoint(outA, oa, lw, 0, this.dt);
    for (let r = 0; r < nvel; r++) outL[lo + r] = lw[r]!;
    for (let c = 0; c < g.cells; c++) outL[lo + g.ro + c] = lRho[c]!;
    g.addBuoyancyAdjoint(outL, lo, lw, 0);
  }

  override simulateSweep(
    x: Float64Array,
    from: number,
    to: number,
    inputs: Float64Array,
    io: number,
    stride: number,
  ): void {
    const g = this.grid,
      nx = this.nx;
    for (let i = from; i < to; i++) {
      const xo = nx * i,
        next = xo + nx;
      const s1 = this.preAdvection(x, xo, inputs, io + stride * i);
      g.advectVelocity(this.s2, 0, s1, 0);
      g.project(x, next, this.s2, 0);
      g.advectDensity(x, next + g.ro, x, xo + g.ro, x, next);
      this.addSource(x, next);
    }
  }

  override tangentSweep(
    dx: Float64Array,
    o: number,
    x: Float64Array,
    inputs: Float64Array,
    io: number,
    stride: number,
    from: number,
    to: number,
    da: Float64Array | null,
    dao: number,
  ): void {
    const nx = this.nx,
      na = this.na;
    for (let i = from; i < to; i++) {
      const xo = nx * i;
      const s1 = this.preAdvection(x, xo, inputs, io + stride * i);
      this.tangentAt(dx, o, x, xo, x, xo + nx, s1, dx, o, da, dao + na * i);
    }
  }

  override adjointSweep(
    l: Float64Array,
    lo: number,
    outA: Float64Array | null,
    oa: number,
    x: Float64Array,
    inputs: Float64Array,
    io: number,
    stride: number,
    from: number,
    to: number,
  ): void {
    const nx = this.nx,
      na = this.na;
    for (let i = to - 1; i >= from; i--) {
      const xo = nx * i;
      const s1 = this.preAdvection(x, xo, inputs, io + stride * i);
      this.adjointAt(l, lo, outA, oa + na * i, x, xo, x, xo + nx, s1, l, lo);
    }
  }
}

/**
 * What the app draws of a smoke (Model.field): the density cells, and the wind as a thinned arrow
 * field: the face values of the controls' acceleration F a_s (or, in the initial-velocity mode, the
 * state's velocity) interpolated to the cell centres, ((u_{i,j} + u_{i+1,j}) / 2, (v_{i,j} + v_{i,j+1}) / 2),
 * and averaged over each lattice cell.
 */
class SmokeField implements FieldView {
  readonly side: number;
  readonly offset: number;
  private readonly wind: Float64Array;

  constructor(private readonly model: SmokeModel) {
    this.side = model.n;
    this.offset = model.grid.ro;
    this.wind = new Float64Array(model.grid.nvel);
  }

  arrows(
    out: Float64Array,
    o: number,
    m: number,
    x: Float64Array,
    inputs: Float64Array,
    io: number,
    stride: number,
    step: number,
  ): void {
    const model = this.model;
    const g = model.grid;
    const n = g.n,
      n1 = n + 1;
    let f: Float64Array = this.wind;
    let fo = 0;
    if (model.na > 0) {
      f.fill(0);
      model.controlAcceleration(f, inputs, io + stride * step);
    } else {
      f = x;
      fo = model.nx * step;
    }
    for (let J = 0; J < m; J++) {
      const j0 = Math.floor((J * n) / m),
        j1 = Math.floor(((J + 1) * n) / m);
      for (let I = 0; I < m; I++) {
        const i0 = Math.floor((I * n) / m),
          i1 = Math.floor(((I + 1) * n) / m);
        let ax = 0,
          ay = 0;
        for (let j = j0; j < j1; j++)
          for (let i = i0; i < i1; i++) {
            ax += f[fo + j * n1 + i]! + f[fo + j * n1 + i + 1]!;
            ay += f[fo + g.vo + j * n + i]! + f[fo + g.vo + (j + 1) * n + i]!;
          }
        const count = 2 * Math.max(1, (j1 - j0) * (i1 - i0));
        out[o + 2 * (J * m + I)] = ax / count;
        out[o + 2 * (J * m + I) + 1] = ay / count;
      }
    }
  }
}

/** The constructor SMOKE.compile takes once this module is loaded. */
export function createSmokeModel(setup: ModelSetup): SmokeModel {
  return new SmokeModel(setup);
}

setSmokeKernels(createSmokeModel);
