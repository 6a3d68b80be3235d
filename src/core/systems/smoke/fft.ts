/**
 * Fast transforms for the smoke's pressure solve: a batched complex FFT of any length (mixed radix
 * 4, 2, 3 and any small prime, Bluestein's chirp convolution for a length with a large prime factor)
 * and, on top of it, the orthonormal DCT-II and its inverse of every column of an n × n array at once
 * (the transform runs along the rows' index j, the n columns i are the batch). O(n² log n) for every
 * n, where a matrix DCT costs n³.
 *
 * Batched layout: B sequences of length L are stored split-complex (re, im), element k of sequence b
 * at k B + b, so every butterfly's inner loop runs over B·(stride) contiguous numbers with one twiddle
 * factor: the loop the JIT makes fast. Every buffer is allocated in the constructor; the transforms
 * allocate nothing.
 */

/** Largest prime factor a length may have before Bluestein's algorithm is used instead. */
const MAX_DIRECT_PRIME = 13;

function factorize(n: number): number[] {
  const f: number[] = [];
  let m = n;
  while (m % 4 === 0) {
    f.push(4);
    m /= 4;
  }
  if (m % 2 === 0) {
    f.push(2);
    m /= 2;
  }
  for (let p = 3; m > 1; p += 2) {
    while (m % p === 0) {
      f.push(p);
      m /= p;
    }
  }
  return f;
}

/**
 * The forward DFT X_k = Σ_j x_j e^{-2πi jk/L} of B sequences of length L at once, in place on (re, im)
 * (length L B each). Stockham's self-sorting algorithm, decimation in frequency: with len the length
 * still to split and s the stride (B at the start), a stage of radix r (m = len / r) maps
 *   y[q + s (r p + t)] = ω_len^{p t} Σ_k x[q + s (p + k m)] ω_r^{k t},   p < m, t < r, q < s,
 * then len ← m, s ← r s; after the last stage the output is in natural order.
 */
export class BatchFft {
  readonly length: number;
  readonly batch: number;
  private readonly radices: number[];
  /** Per stage: cos and sin of the twiddles ω_len^{p t} at (p (r - 1) + t - 1) (t = 1..r-1). */
  private readonly twCos: Float64Array[];
  private readonly twSin: Float64Array[];
  /** ω_r^{k} for the generic radices (k < r), by radix. */
  private readonly rootCos = new Map<number, Float64Array>();
  private readonly rootSin = new Map<number, Float64Array>();
  private readonly yRe: Float64Array;
  private readonly yIm: Float64Array;
  /** Scratch of one generic butterfly (r complex inputs). */
  private readonly aRe: Float64Array;
  private readonly aIm: Float64Array;
  // Bluestein (null when the length factors into small primes).
  private readonly blue: BatchFft | null = null;
  private readonly chirpCos: Float64Array = new Float64Array(0);
  private readonly chirpSin: Float64Array = new Float64Array(0);
  private readonly kernelRe: Float64Array = new Float64Array(0);
  private readonly kernelIm: Float64Array = new Float64Array(0);
  private readonly padRe: Float64Array = new Float64Array(0);
  private readonly padIm: Float64Array = new Float64Array(0);

  constructor(length: number, batch: number) {
    if (!Number.isInteger(length) || length < 1)
      throw new RangeError(`an FFT needs a length >= 1, got ${length}`);
    this.length = length;
    this.batch = batch;
    const radices = factorize(length);
    const largest = radices.length === 0 ? 1 : Math.max(...radices);
    if (largest > MAX_DIRECT_PRIME) {
      // Bluestein: X_k = c_k Σ_j (x_j c_j) conj(c_{k-j}), c_k = e^{-iπ k²/L}, a cyclic convolution of
      // length M (a power of two ≥ 2L - 1) done by FFTs of length M.
      let M = 1;
      while (M < 2 * length - 1) M *= 2;
      this.radices = [];
      this.blue = new BatchFft(M, batch);
      this.chirpCos = new Float64Array(length);
      this.chirpSin = new Float64Array(length);
      for (let k = 0; k < length; k++) {
        const angle = (Math.PI * ((k * k) % (2 * length))) / length; // k² mod 2L keeps the angle exact
        this.chirpCos[k] = Math.cos(angle);
        this.chirpSin[k] = -Math.sin(angle);
      }
      // The kernel b_j = conj(c_j) on j and M - j, transformed once and divided by M (the inverse's 1/M).
      const kr = new Float64Array(M * batch),
        ki = new Float64Array(M * batch);
      for (let j = 0; j < length; j++) {
        for (const jj of j === 0 ? [0] : [j, M - j]) {
          for (let b = 0; b < batch; b++) {
            kr[jj * batch + b] = this.chirpCos[j]!;
            ki[jj * batch + b] = -this.chirpSin[j]!;
          }
        }
      }
      this.blue.forward(kr, ki);
      this.kernelRe = new Float64Array(M);
      this.kernelIm = new Float64Array(M);
      for (let k = 0; k < M; k++) {
        this.kernelRe[k] = kr[k * batch]! / M;
        this.kernelIm[k] = ki[k * batch]! / M;
      }
      this.padRe = new Float64Array(M * batch);
      this.padIm = new Float64Array(M * batch);
      this.twCos = [];
      this.twSin = [];
      this.yRe = new Float64Array(0);
      this.yIm = new Float64Array(0);
      this.aRe = new Float64Array(0);
      this.aIm = new Float64Array(0);
      return;
    }
    this.radices = radices;
    this.twCos = [];
    this.twSin = [];
    let len = length;
    for (const r of radices) {
      const m = len / r;
      const c = new Float64Array(m * (r - 1)),
        s = new Float64Array(m * (r - 1));
      for (let p = 0; p < m; p++)
        for (let t = 1; t < r; t++) {
          const angle = (-2 * Math.PI * ((p * t) % len)) / len;
          c[p * (r - 1) + t - 1] = Math.cos(angle);
          s[p * (r - 1) + t - 1] = Math.sin(angle);
        }
      this.twCos.push(c);
      this.twSin.push(s);
      if (r > 4 && !this.rootCos.has(r)) {
        const rc = new Float64Array(r),
          rs = new Float64Array(r);
        for (let k = 0; k < r; k++) {
          rc[k] = Math.cos((-2 * Math.PI * k) / r);
          rs[k] = Math.sin((-2 * Math.PI * k) / r);
        }
        this.rootCos.set(r, rc);
        this.rootSin.set(r, rs);
      }
      len = m;
    }
    this.yRe = new Float64Array(length * batch);
    this.yIm = new Float64Array(length * batch);
    const rmax = radices.length === 0 ? 1 : Math.max(...radices);
    this.aRe = new Float64Array(rmax);
    this.aIm = new Float64Array(rmax);
  }

  /** In place: (re, im) ← DFT(re, im), every one of the batch sequences. */
  forward(re: Float64Array, im: Float64Array): void {
    if (this.blue !== null) {
      this.bluestein(re, im);
      return;
    }
    let xr = re,
      xi = im,
      yr = this.yRe,
      yi = this.yIm;
    let len = this.length,
      s = this.batch;
    for (let st = 0; st < this.radices.length; st++) {
      const r = this.radices[st]!;
      const m = len / r;
      if (r === 4) this.radix4(xr, xi, yr, yi, m, s, this.twCos[st]!, this.twSin[st]!);
      else if (r === 2) this.radix2(xr, xi, yr, yi, m, s, this.twCos[st]!, this.twSin[st]!);
      else if (r === 3) this.radix3(xr, xi, yr, yi, m, s, this.twCos[st]!, this.twSin[st]!);
      else this.radixGeneric(xr, xi, yr, yi, r, m, s, this.twCos[st]!, this.twSin[st]!);
      const tr = xr,
        ti = xi;
      xr = yr;
      xi = yi;
      yr = tr;
      yi = ti;
      len = m;
      s *= r;
    }
    if (xr !== re) {
      re.set(xr);
      im.set(xi);
    }
  }

  private radix2(
    xr: Float64Array,
    xi: Float64Array,
    yr: Float64Array,
    yi: Float64Array,
    m: number,
    s: number,
    wc: Float64Array,
    ws: Float64Array,
  ): void {
    for (let p = 0; p < m; p++) {
      const c = wc[p]!,
        sn = ws[p]!;
      const a0 = s * p,
        a1 = s * (p + m),
        b0 = s * 2 * p,
        b1 = b0 + s;
      for (let q = 0; q < s; q++) {
        const ar = xr[a0 + q]!,
          ai = xi[a0 + q]!,
          br = xr[a1 + q]!,
          bi = xi[a1 + q]!;
        yr[b0 + q] = ar + br;
        yi[b0 + q] = ai + bi;
        const dr = ar - br,
          di = ai - bi;
        yr[b1 + q] = dr * c - di * sn;
        yi[b1 + q] = dr * sn + di * c;
      }
    }
  }

  private radix3(
    xr: Float64Array,
    xi: Float64Array,
    yr: Float64Array,
    yi: Float64Array,
    m: number,
    s: number,
    wc: Float64Array,
    ws: Float64Array,
  ): void {
    const h = Math.sqrt(3) / 2;
    for (let p = 0; p < m; p++) {
      const c1 = wc[2 * p]!,
        s1 = ws[2 * p]!,
        c2 = wc[2 * p + 1]!,
        s2 = ws[2 * p + 1]!;
      const a0 = s * p,
        a1 = s * (p + m),
        a2 = s * (p + 2 * m),
        b0 = s * 3 * p,
        b1 = b0 + s,
        b2 = b1 + s;
      for (let q = 0; q < s; q++) {
        const x0r = xr[a0 + q]!,
          x0i = xi[a0 + q]!;
        const x1r = xr[a1 + q]!,
          x1i = xi[a1 + q]!;
        const x2r = xr[a2 + q]!,
          x2i = xi[a2 + q]!;
        const sr = x1r + x2r,
          si = x1i + x2i,
          dr = x1r - x2r,
          di = x1i - x2i;
        yr[b0 + q] = x0r + sr;
        yi[b0 + q] = x0i + si;
        const mr = x0r - 0.5 * sr,
          mi = x0i - 0.5 * si;
        // t = 1: m - i h d; t = 2: m + i h d (ω_3 = -½ - i √3/2).
        const t1r = mr + h * di,
          t1i = mi - h * dr,
          t2r = mr - h * di,
          t2i = mi + h * dr;
        yr[b1 + q] = t1r * c1 - t1i * s1;
        yi[b1 + q] = t1r * s1 + t1i * c1;
        yr[b2 + q] = t2r * c2 - t2i * s2;
        yi[b2 + q] = t2r * s2 + t2i * c2;
      }
    }
  }

  private radix4(
    xr: Float64Array,
    xi: Float64Array,
    yr: Float64Array,
    yi: Float64Array,
    m: number,
    s: number,
    wc: Float64Array,
    ws: Float64Array,
  ): void {
    for (let p = 0; p < m; p++) {
      const c1 = wc[3 * p]!,
        s1 = ws[3 * p]!,
        c2 = wc[3 * p + 1]!,
        s2 = ws[3 * p + 1]!,
        c3 = wc[3 * p + 2]!,
        s3 = ws[3 * p + 2]!;
      const a0 = s * p,
        a1 = s * (p + m),
        a2 = s * (p + 2 * m),
        a3 = s * (p + 3 * m),
        b0 = s * 4 * p,
        b1 = b0 + s,
        b2 = b1 + s,
        b3 = b2 + s;
      for (let q = 0; q < s; q++) {
        const x0r = xr[a0 + q]!,
          x0i = xi[a0 + q]!;
        const x1r = xr[a1 + q]!,
          x1i = xi[a1 + q]!;
        const x2r = xr[a2 + q]!,
          x2i = xi[a2 + q]!;
        const x3r = xr[a3 + q]!,
          x3i = xi[a3 + q]!;
        const e0r = x0r + x2r,
          e0i = x0i + x2i,
          e1r = x0r - x2r,
          e1i = x0i - x2i;
        const o0r = x1r + x3r,
          o0i = x1i + x3i,
          o1r = x1r - x3r,
          o1i = x1i - x3i;
        // t = 0: e0 + o0; t = 2: e0 - o0; t = 1: e1 - i o1; t = 3: e1 + i o1 (ω_4 = -i).
        yr[b0 + q] = e0r + o0r;
        yi[b0 + q] = e0i + o0i;
        const t1r = e1r + o1i,
          t1i = e1i - o1r;
        const t2r = e0r - o0r,
          t2i = e0i - o0i;
        const t3r = e1r - o1i,
          t3i = e1i + o1r;
        yr[b1 + q] = t1r * c1 - t1i * s1;
        yi[b1 + q] = t1r * s1 + t1i * c1;
        yr[b2 + q] = t2r * c2 - t2i * s2;
        yi[b2 + q] = t2r * s2 + t2i * c2;
        yr[b3 + q] = t3r * c3 - t3i * s3;
        yi[b3 + q] = t3r * s3 + t3i * c3;
      }
    }
  }

  /** A stage of any radix r by its r × r DFT matrix (r a prime ≤ MAX_DIRECT_PRIME). */
  private radixGeneric(
    xr: Float64Array,
    xi: Float64Array,
    yr: Float64Array,
    yi: Float64Array,
    r: number,
    m: number,
    s: number,
    wc: Float64Array,
    ws: Float64Array,
  ): void {
    const rc = this.rootCos.get(r)!,
      rs = this.rootSin.get(r)!;
    const ar = this.aRe,
      ai = this.aIm;
    for (let p = 0; p < m; p++) {
      for (let q = 0; q < s; q++) {
        for (let k = 0; k < r; k++) {
          ar[k] = xr[s * (p + k * m) + q]!;
          ai[k] = xi[s * (p + k * m) + q]!;
        }
        for (let t = 0; t < r; t++) {
          let sr = 0,
            si = 0;
          for (let k = 0; k < r; k++) {
            const e = (k * t) % r;
            const c = rc[e]!,
              sn = rs[e]!;
            sr += ar[k]! * c - ai[k]! * sn;
            si += ar[k]! * sn + ai[k]! * c;
          }
          const out = s * (r * p + t) + q;
          if (t === 0) {
            yr[out] = sr;
            yi[out] = si;
          } else {
            const c = wc[p * (r - 1) + t - 1]!,
              sn = ws[p * (r - 1) + t - 1]!;
            yr[out] = sr * c - si * sn;
            yi[out] = sr * sn + si * c;
          }
        }
      }
    }
  }

  /** Bluestein's algorithm: chirp, zero-pad to M, convolve with the kernel by FFTs of length M, chirp. */
  private bluestein(re: Float64Array, im: Float64Array): void {
    const L = this.length,
      B = this.batch;
    const fft = this.blue!;
    const M = fft.length;
    const pr = this.padRe,
      pi = this.padIm;
    const cc = this.chirpCos,
      cs = this.chirpSin;
    for (let k = 0; k < L; k++) {
      const c = cc[k]!,
        s = cs[k]!;
      for (let b = 0; b < B; b++) {
        const xr = re[k * B + b]!,
          xi = im[k * B + b]!;
        pr[k * B + b] = xr * c - xi * s;
        pi[k * B + b] = xr * s + xi * c;
      }
    }
    pr.fill(0, L * B);
    pi.fill(0, L * B);
    fft.forward(pr, pi);
    // Multiply by the kernel's transform and conjugate, so that a forward FFT gives the inverse (conj).
    const kr = this.kernelRe,
      ki = this.kernelIm;
    for (let k = 0; k < M; k++) {
      const c = kr[k]!,
        s = ki[k]!;
      for (let b = 0; b < B; b++) {
        const xr = pr[k * B + b]!,
          xi = pi[k * B + b]!;
        pr[k * B + b] = xr * c - xi * s;
        pi[k * B + b] = -(xr * s + xi * c);
      }
    }
    fft.forward(pr, pi);
    for (let k = 0; k < L; k++) {
      const c = cc[k]!,
        s = cs[k]!;
      for (let b = 0; b < B; b++) {
        const xr = pr[k * B + b]!,
          xi = -pi[k * B + b]!;
        re[k * B + b] = xr * c - xi * s;
        im[k * B + b] = xr * s + xi * c;
      }
    }
  }
}

/**
 * The orthonormal DCT-II along j of the n columns of an n × n array a[j n + i], and its inverse
 * (DCT-III), by one complex FFT of length n over ⌈n/2⌉ columns (Makhoul 1980; two real columns
 * packed as one complex one):
 *   X_p = s_p Σ_j a_j cos(π p (j + ½)/n),   s_0 = √(1/n), s_p = √(2/n),
 *   with v_k = a_{2k}, v_{n-1-k} = a_{2k+1} (the even rows, then the odd ones backwards), V = DFT(v):
 *   X_p = s_p Re(e^{-iπp/(2n)} V_p).
 * Inverse: V_p = e^{iπp/(2n)} (Y_p - i Y_{n-p}) (Y_n = 0) with Y_0 = s_0 X_0, Y_p = s_p X_p / 2, then
 * v = Σ_p V_p e^{2πi pk/n} is real and a is v un-permuted.
 * Columns i < H = ⌈n/2⌉ go in the real parts, columns H + i in the imaginary parts; a real column's
 * spectrum is Hermitian, so Z = V_a + i V_b splits as V_a = (Z_p + conj Z_{n-p})/2,
 * V_b = (Z_p - conj Z_{n-p})/(2i).
 */
export class ColumnDct {
  readonly n: number;
  private readonly half: number;
  private readonly fft: BatchFft;
  private readonly re: Float64Array;
  private readonly im: Float64Array;
  /** s_p cos(πp/(2n)) and s_p sin(πp/(2n)) (the forward's post-twiddle). */
  private readonly wc: Float64Array;
  private readonly ws: Float64Array;
  /** cos(πp/(2n)), sin(πp/(2n)), and the inverse's weights s_p (p = 0) or s_p / 2. */
  private readonly cos: Float64Array;
  private readonly sin: Float64Array;
  private readonly yw: Float64Array;

  constructor(n: number) {
    this.n = n;
    this.half = (n + 1) >> 1;
    this.fft = new BatchFft(n, this.half);
    this.re = new Float64Array(n * this.half);
    this.im = new Float64Array(n * this.half);
    this.wc = new Float64Array(n);
    this.ws = new Float64Array(n);
    this.cos = new Float64Array(n);
    this.sin = new Float64Array(n);
    this.yw = new Float64Array(n);
    for (let p = 0; p < n; p++) {
      const s = p === 0 ? Math.sqrt(1 / n) : Math.sqrt(2 / n);
      this.cos[p] = Math.cos((Math.PI * p) / (2 * n));
      this.sin[p] = Math.sin((Math.PI * p) / (2 * n));
      this.wc[p] = s * this.cos[p]!;
      this.ws[p] = s * this.sin[p]!;
      this.yw[p] = p === 0 ? s : 0.5 * s;
    }
  }

  /** out[p n + i] = scale X_p of column i of a[j n + i]. out must not be a. */
  forward(out: Float64Array, a: Float64Array, scale: number): void {
    const n = this.n,
      H = this.half,
      nb = n - H; // columns in the imaginary parts
    const re = this.re,
      im = this.im;
    for (let k = 0; k < n; k++) {
      const j = 2 * k < n ? 2 * k : 2 * (n - 1 - k) + 1;
      const src = j * n,
        dst = k * H;
      for (let b = 0; b < H; b++) re[dst + b] = a[src + b]!;
      for (let b = 0; b < nb; b++) im[dst + b] = a[src + H + b]!;
      if (nb < H) im[dst + nb] = 0;
    }
    this.fft.forward(re, im);
    const wc = this.wc,
      ws = this.ws;
    for (let p = 0; p < n; p++) {
      const q = p === 0 ? 0 : n - p;
      const c = scale * wc[p]!,
        s = scale * ws[p]!;
      const zp = p * H,
        zq = q * H,
        o = p * n;
      // Re(e^{-iθ} V) = cos θ Re V + sin θ Im V.
      for (let b = 0; b < H; b++) {
        const pr = re[zp + b]!,
          pim = im[zp + b]!,
          qr = re[zq + b]!,
          qi = im[zq + b]!;
        // V_a = ((pr + qr) + i (pim - qi)) / 2
        out[o + b] = 0.5 * (c * (pr + qr) + s * (pim - qi));
      }
      for (let b = 0; b < nb; b++) {
        const pr = re[zp + b]!,
          pim = im[zp + b]!,
          qr = re[zq + b]!,
          qi = im[zq + b]!;
        // V_b = ((pim + qi) - i (pr - qr)) / 2
        out[o + H + b] = 0.5 * (c * (pim + qi) - s * (pr - qr));
      }
    }
  }

  /** out[j n + i] = the inverse DCT along p of column i of x[p n + i]. out must not be x. */
  inverse(out: Float64Array, x: Float64Array): void {
    const n = this.n,
      H = this.half,
      nb = n - H;
    const re = this.re,
      im = this.im;
    const cos = this.cos,
      sin = this.sin,
      yw = this.yw;
    for (let p = 0; p < n; p++) {
      // V_p = (cos θ + i sin θ)(Y_p - i Y_{n-p}), Y_p = yw_p X_p, Y_n = 0.
      const c = cos[p]!,
        s = sin[p]!,
        wp = yw[p]!,
        wq = p === 0 ? 0 : yw[n - p]!;
      const xp = p * n,
        xq = p === 0 ? 0 : (n - p) * n,
        z = p * H;
      for (let b = 0; b < H; b++) {
        const yp = wp * x[xp + b]!,
          yq = wq * x[xq + b]!;
        re[z + b] = c * yp + s * yq;
        im[z + b] = s * yp - c * yq;
      }
      for (let b = 0; b < nb; b++) {
        const yp = wp * x[xp + H + b]!,
          yq = wq * x[xq + H + b]!;
        // Z = V_a + i V_b
        re[z + b] = re[z + b]! - (s * yp - c * yq);
        im[z + b] = im[z + b]! + (c * yp + s * yq);
      }
      // Conjugated, so that the forward transform gives Σ_p V_p e^{+2πi pk/n} (conjugated back below).
      for (let b = 0; b < H; b++) im[z + b] = -im[z + b]!;
    }
    this.fft.forward(re, im);
    for (let k = 0; k < n; k++) {
      const j = 2 * k < n ? 2 * k : 2 * (n - 1 - k) + 1;
      const dst = j * n,
        src = k * H;
      for (let b = 0; b < H; b++) out[dst + b] = re[src + b]!;
      for (let b = 0; b < nb; b++) out[dst + H + b] = -im[src + b]!;
    }
  }
}
