/**
 * The smoke's keyframe targets: density images drawn on the grid, and the keyframe terms that compare
 * a keyframe's density with its target (the system's own objective terms, src/core/system.ts).
 *
 *   term_k = w_k ‖B ρ_{s_k} - B ρ*_k‖² / n²         residuals r_k = (√w_k / n) (B ρ_{s_k} - B ρ*_k)
 *
 * B is a Gaussian-like blur of width σ (the parameter `blur`, in m; 0: B = I), the heat flow of
 * HeatBlur below. Treuille et al. 2003 compare blurred densities so that a target some distance away
 * still pulls (unblurred, a puff that does not overlap its target feels no gradient towards it).
 *
 * Shapes are centred on the keyframe's `position` (x, y in the unit square), so dragging a target
 * moves it without changing the shape (a retarget). Each is anti-aliased over one cell: a cell whose
 * centre lies a signed distance e inside the shape's edge gets clamp(e / h + ½, 0, 1). Sizes follow
 * the puff radius R, and each target holds about the puff's mass π R², since semi-Lagrangian
 * advection moves density more than it creates it:
 *   puff       a disk of radius R (the start's shape)
 *   ring       an annulus of mid radius 1.3 R and width R / 2.6 (area π R²)
 *   two-puffs  two disks of radius R / √2, 1.5 R either side of the centre
 *   letter-X   the capital X drawn with straight strokes in a box 4 R high, stroke width from the mass
 * Then the keyframe's brush strokes (Keyframe.strokes), in order: a round brush of radius r along
 * each stroke's points covers a cell by c = clamp((r - d) / h + ½, 0, 1), d the cell centre's
 * distance to the stroke's path; paint sets v = max(v, c), erase v = min(v, 1 - c).
 */
import type { Keyframe, TargetStroke } from '../../scenarioTypes.ts';
import type { KeyframeTerms } from '../../system.ts';

/** Straight-stroke capitals in a box [-1, 1]² (y up): polylines of (x, y) pairs. */
const GLYPHS: Readonly<Record<string, readonly (readonly number[])[]>> = {
  A: [
    [-0.8, -1, 0, 1, 0.8, -1],
    [-0.45, -0.15, 0.45, -0.15],
  ],
  E: [
    [0.7, 1, -0.7, 1, -0.7, -1, 0.7, -1],
    [-0.7, 0, 0.4, 0],
  ],
  F: [
    [0.7, 1, -0.7, 1, -0.7, -1],
    [-0.7, 0, 0.4, 0],
  ],
  H: [
    [-0.7, -1, -0.7, 1],
    [0.7, -1, 0.7, 1],
    [-0.7, 0, 0.7, 0],
  ],
  K: [
    [-0.7, -1, -0.7, 1],
    [0.7, 1, -0.7, -0.1, 0.7, -1],
  ],
  L: [[-0.6, 1, -0.6, -1, 0.7, -1]],
  M: [[-0.8, -1, -0.8, 1, 0, 0, 0.8, 1, 0.8, -1]],
  N: [[-0.7, -1, -0.7, 1, 0.7, -1, 0.7, 1]],
  T: [
    [-0.8, 1, 0.8, 1],
    [0, 1, 0, -1],
  ],
  V: [[-0.8, 1, 0, -1, 0.8, 1]],
  W: [[-0.9, 1, -0.45, -1, 0, 0.4, 0.45, -1, 0.9, 1]],
  X: [
    [-0.8, -1, 0.8, 1],
    [-0.8, 1, 0.8, -1],
  ],
  Y: [
    [-0.8, 1, 0, 0, 0.8, 1],
    [0, 0, 0, -1],
  ],
  Z: [[-0.7, 1, 0.7, 1, -0.7, -1, 0.7, -1]],
};

/** Anti-aliased coverage of a cell whose centre is e inside an edge, h the cell size. */
function coverage(e: number, h: number): number {
  const c = e / h + 0.5;
  return c <= 0 ? 0 : c >= 1 ? 1 : c;
}

/** Distance from (px, py) to the segment (ax, ay)-(bx, by). */
function segmentDistance(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax,
    dy = by - ay;
  const len2 = dx * dx + dy * dy;
  let t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  return Math.hypot(px - ax - t * dx, py - ay - t * dy);
}

/**
 * out[o .. o + n²) = the image of `shape` centred at (cx, cy), radius scale R, on the n × n cells
 * (cell (i, j) at out[o + j n + i], centre ((i + ½)/n, (j + ½)/n)). Allocation-free. Throws on an
 * unknown shape (validation refuses it first).
 */
export function drawShape(
  out: Float64Array,
  o: number,
  n: number,
  shape: string,
  cx: number,
  cy: number,
  radius: number,
): Float64Array {
  const h = 1 / n;
  const glyph = shape.startsWith('letter-') ? GLYPHS[shape.slice(7)] : undefined;
  if (shape !== 'puff' && shape !== 'ring' && shape !== 'two-puffs' && glyph === undefined)
    throw new RangeError(`unknown smoke target shape ${JSON.stringify(shape)}`);
  // A glyph's stroke half-width: its strokes' area 2 hw L s matches the puff's π R² (at least a cell).
  const s = 2 * radius; // the glyph box's half-size
  let halfWidth = 0;
  if (glyph !== undefined) {
    let length = 0;
    for (const line of glyph)
      for (let q = 2; q < line.length; q += 2)
        length += Math.hypot(line[q]! - line[q - 2]!, line[q + 1]! - line[q - 1]!);
    halfWidth = Math.max((Math.PI * radius * radius) / (2 * length * s), 0.75 * h);
  }
  const ringMid = 1.3 * radius,
    ringHalf = radius / 5.2;
  const small = radius / Math.SQRT2,
    apart = 1.5 * radius;
  for (let j = 0; j < n; j++) {
    const py = (j + 0.5) * h - cy;
    for (let i = 0; i < n; i++) {
      const px = (i + 0.5) * h - cx;
      let value: number;
      if (shape === 'puff') value = coverage(radius - Math.hypot(px, py), h);
      else if (shape === 'ring') value = coverage(ringHalf - Math.abs(Math.hypot(px, py) - ringMid), h);
      else if (shape === 'two-puffs')
        value = Math.max(
          coverage(small - Math.hypot(px - apart, py), h),
          coverage(small - Math.hypot(px + apart, py), h),
        );
      else {
        let d = Infinity;
        for (const line of glyph!)
          for (let q = 2; q < line.length; q += 2)
            d = Math.min(
              d,
              segmentDistance(px, py, s * line[q - 2]!, s * line[q - 1]!, s * line[q]!, s * line[q + 1]!),
            );
        value = coverage(halfWidth - d, h);
      }
      out[o + j * n + i] = value;
    }
  }
  return out;
}

/**
 * Paints `strokes` over the n × n image at out[o ..], their points offsets from (cx, cy) (the rule in
 * this file's header). Each segment touches only the cells within its radius. Allocation-free.
 */
export function paintStrokes(
  out: Float64Array,
  o: number,
  n: number,
  strokes: readonly TargetStroke[] | undefined,
  cx: number,
  cy: number,
): Float64Array {
  if (strokes === undefined) return out;
  const h = 1 / n;
  for (const stroke of strokes) {
    const r = stroke.radius,
      p = stroke.points,
      erase = stroke.mode === 'erase';
    // A stroke of one point is a dab: its one segment has zero length.
    for (let q = 0; q < p.length; q += 2) {
      const ax = cx + p[q === 0 ? 0 : q - 2]!,
        ay = cy + p[q === 0 ? 1 : q - 1]!,
        bx = cx + p[q]!,
        by = cy + p[q + 1]!;
      const i0 = Math.max(0, Math.floor((Math.min(ax, bx) - r) * n - 1)),
        i1 = Math.min(n - 1, Math.ceil((Math.max(ax, bx) + r) * n)),
        j0 = Math.max(0, Math.floor((Math.min(ay, by) - r) * n - 1)),
        j1 = Math.min(n - 1, Math.ceil((Math.max(ay, by) + r) * n));
      for (let j = j0; j <= j1; j++)
        for (let i = i0; i <= i1; i++) {
          const c = coverage(r - segmentDistance((i + 0.5) * h, (j + 0.5) * h, ax, ay, bx, by), h);
          if (c === 0) continue;
          const at = o + j * n + i;
          const v = out[at]!;
          out[at] = erase ? Math.min(v, 1 - c) : Math.max(v, c);
        }
    }
  }
  return out;
}

/**
 * The blur B = e^{-t L}: the discrete heat flow for a time t = (σ n)² / 2 on the cells with Neumann
 * walls (L the cells' graph Laplacian), which spreads a single cell into a bell of standard deviation
 * σ (in m; σ n cells) and keeps the mass. Diagonal in the 2-D DCT-II basis C (grid.ts):
 *   B = Cᵀ diag(e^{-t (λ_p + λ_q)}) C,   λ_p = 2 - 2 cos(π p / n),
 * so B is symmetric, Bᵀ = B, and `apply` is its own transpose (the same code gives the gradient).
 */
export class HeatBlur {
  private readonly n: number;
  private readonly dct: Float64Array;
  /** e^{-t (λ_p + λ_q)} at q n + p. */
  private readonly factor: Float64Array;
  private readonly a: Float64Array;
  private readonly b: Float64Array;

  constructor(n: number, sigma: number) {
    this.n = n;
    this.dct = new Float64Array(n * n);
    for (let p = 0; p < n; p++) {
      const s = p === 0 ? Math.sqrt(1 / n) : Math.sqrt(2 / n);
      for (let i = 0; i < n; i++) this.dct[p * n + i] = s * Math.cos((Math.PI * p * (i + 0.5)) / n);
    }
    const t = (sigma * n) ** 2 / 2;
    this.factor = new Float64Array(n * n);
    for (let q = 0; q < n; q++)
      for (let p = 0; p < n; p++) {
        const lp = 2 - 2 * Math.cos((Math.PI * p) / n),
          lq = 2 - 2 * Math.cos((Math.PI * q) / n);
        this.factor[q * n + p] = Math.exp(-t * (lp + lq));
      }
    this.a = new Float64Array(n * n);
    this.b = new Float64Array(n * n);
  }

  /** out[oo ..] = B x[xo ..] (n² cells; out may be x). */
  apply(out: Float64Array, oo: number, x: Float64Array, xo: number): void {
    const n = this.n,
      C = this.dct,
      a = this.a,
      b = this.b,
      f = this.factor;
    // a(j, p) = Σ_i C(p, i) x(j, i); b(q, p) = f Σ_j C(q, j) a(j, p)
    for (let j = 0; j < n; j++)
      for (let p = 0; p < n; p++) {
        let s = 0;
        for (let i = 0; i < n; i++) s += C[p * n + i]! * x[xo + j * n + i]!;
        a[j * n + p] = s;
      }
    for (let q = 0; q < n; q++) {
      for (let p = 0; p < n; p++) b[q * n + p] = 0;
      for (let j = 0; j < n; j++) {
        const c = C[q * n + j]!;
        for (let p = 0; p < n; p++) b[q * n + p]! += c * a[j * n + p]!;
      }
      for (let p = 0; p < n; p++) b[q * n + p]! *= f[q * n + p]!;
    }
    // back: a(j, p) = Σ_q C(q, j) b(q, p); out(j, i) = Σ_p C(p, i) a(j, p)
    for (let j = 0; j < n; j++) for (let p = 0; p < n; p++) a[j * n + p] = 0;
    for (let q = 0; q < n; q++)
      for (let j = 0; j < n; j++) {
        const c = C[q * n + j]!;
        for (let p = 0; p < n; p++) a[j * n + p]! += c * b[q * n + p]!;
      }
    for (let j = 0; j < n; j++)
      for (let i = 0; i < n; i++) {
        let s = 0;
        for (let p = 0; p < n; p++) s += C[p * n + i]! * a[j * n + p]!;
        out[oo + j * n + i] = s;
      }
  }
}

/** The density keyframe terms of one objective (Model.keyframeTerms). */
export class DensityKeyframes implements KeyframeTerms {
  private readonly n: number;
  private readonly cells: number;
  /** Offset of ρ in a state. */
  private readonly ro: number;
  /** The blur, or null for none (σ = 0). */
  private readonly blur: HeatBlur | null;
  private readonly radius: number;
  /** √w_k / n per keyframe. */
  private readonly scale: Float64Array;
  /** Each keyframe's shape name. */
  private readonly shapes: string[];
  /** B ρ*_k at k n² (the blurred targets). */
  readonly targets: Float64Array;
  // Scratch.
  private readonly a: Float64Array;

  constructor(keyframes: readonly Keyframe[], n: number, ro: number, blurWidth: number, puffRadius: number) {
    this.n = n;
    this.cells = n * n;
    this.ro = ro;
    this.blur = blurWidth > 0 ? new HeatBlur(n, blurWidth) : null;
    this.radius = puffRadius;
    this.scale = Float64Array.from(keyframes, (k) => Math.sqrt(k.weight) / n);
    this.shapes = keyframes.map((k) => k.shape ?? 'puff');
    this.targets = new Float64Array(keyframes.length * this.cells);
    this.a = new Float64Array(this.cells);
    this.retarget(keyframes);
  }

  retarget(keyframes: readonly Keyframe[]): void {
    const { n, cells } = this;
    keyframes.forEach((k, q) => {
      const o = q * cells;
      drawShape(this.targets, o, n, this.shapes[q]!, k.position[0], k.position[1], this.radius);
      paintStrokes(this.targets, o, n, k.strokes, k.position[0], k.position[1]);
      this.blur?.apply(this.targets, o, this.targets, o);
    });
  }

  /** The unblurred target image of keyframe k into out (for drawing and the CLI's images). */
  targetImage(out: Float64Array, k: number, keyframe: Keyframe): Float64Array {
    const [cx, cy] = keyframe.position;
    drawShape(out, 0, this.n, this.shapes[k]!, cx, cy, this.radius);
    return paintStrokes(out, 0, this.n, keyframe.strokes, cx, cy);
  }

  residualCount(): number {
    return this.cells;
  }

  /** a = B ρ - B ρ*_k (the unscaled residual) at x[xo ..]. */
  private difference(k: number, x: Float64Array, xo: number): Float64Array {
    const a = this.a;
    if (this.blur !== null) this.blur.apply(a, 0, x, xo + this.ro);
    else for (let c = 0; c < this.cells; c++) a[c] = x[xo + this.ro + c]!;
    const t = this.targets,
      o = k * this.cells;
    for (let c = 0; c < this.cells; c++) a[c] = a[c]! - t[o + c]!;
    return a;
  }

  term(k: number, x: Float64Array, xo: number): number {
    const a = this.difference(k, x, xo);
    let s = 0;
    for (let c = 0; c < this.cells; c++) s += a[c]! * a[c]!;
    const sc = this.scale[k]!;
    return sc * sc * s;
  }

  error(k: number, x: Float64Array, xo: number): number {
    const a = this.difference(k, x, xo);
    let s = 0;
    for (let c = 0; c < this.cells; c++) s += a[c]! * a[c]!;
    return Math.sqrt(s / this.cells);
  }

  addGradient(k: number, out: Float64Array, o: number, x: Float64Array, xo: number, scale: number): void {
    const a = this.difference(k, x, xo);
    const sc = this.scale[k]!;
    this.addTransposed(out, o, a, 2 * sc * sc * scale);
  }

  residuals(k: number, out: Float64Array, ro: number, x: Float64Array, xo: number): void {
    const a = this.difference(k, x, xo);
    const sc = this.scale[k]!;
    for (let c = 0; c < this.cells; c++) out[ro + c] = sc * a[c]!;
  }

  /** out[o + ro ..] += f Bᵀ a (a is overwritten). */
  private addTransposed(out: Float64Array, o: number, a: Float64Array, f: number): void {
    this.blur?.apply(a, 0, a, 0); // Bᵀ = B
    const r = o + this.ro;
    for (let c = 0; c < this.cells; c++) out[r + c]! += f * a[c]!;
  }

  residualTangent(k: number, out: Float64Array, ro: number, dx: Float64Array, dxo: number): void {
    const a = this.a;
    if (this.blur !== null) this.blur.apply(a, 0, dx, dxo + this.ro);
    else for (let c = 0; c < this.cells; c++) a[c] = dx[dxo + this.ro + c]!;
    const sc = this.scale[k]!;
    for (let c = 0; c < this.cells; c++) out[ro + c] = sc * a[c]!;
  }

  addResidualAdjoint(k: number, out: Float64Array, o: number, w: Float64Array, wo: number): void {
    const a = this.a;
    const sc = this.scale[k]!;
    for (let c = 0; c < this.cells; c++) a[c] = w[wo + c]!;
    this.addTransposed(out, o, a, sc);
  }
}
