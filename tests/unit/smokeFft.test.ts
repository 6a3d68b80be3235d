/**
 * The smoke's fast transforms (src/core/systems/smoke/fft.ts): the batched FFT against the DFT's sum
 * for lengths of every path (radix 4, 2, 3, a generic prime, Bluestein for a large prime factor), and
 * the column DCT-II against its matrix C(p, j) = s_p cos(π p (j + ½)/n), with its inverse.
 */
import { describe, expect, it } from 'vitest';
import { BatchFft, ColumnDct } from '../../src/core/systems/smoke/fft.ts';

function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return (((t ^ (t >>> 14)) >>> 0) / 4294967296) * 2 - 1;
  };
}

describe('smoke FFT and DCT', () => {
  // 1, 2, 4, 8, 64, 128: radix 4 and 2; 6, 24, 110: 2, 3, 5, 11; 13: a generic prime; 17, 97, 127: Bluestein.
  for (const L of [1, 2, 4, 6, 8, 13, 17, 24, 64, 97, 110, 127, 128]) {
    it(`length ${L}: the FFT equals the DFT's sum over a batch of 3`, () => {
      const B = 3;
      const r = rng(L);
      const re = Float64Array.from({ length: L * B }, r),
        im = Float64Array.from({ length: L * B }, r);
      const r0 = Float64Array.from(re),
        i0 = Float64Array.from(im);
      new BatchFft(L, B).forward(re, im);
      let err = 0,
        scale = 0;
      for (let k = 0; k < L; k++)
        for (let b = 0; b < B; b++) {
          let sr = 0,
            si = 0;
          for (let j = 0; j < L; j++) {
            const a = (-2 * Math.PI * ((j * k) % L)) / L;
            sr += r0[j * B + b]! * Math.cos(a) - i0[j * B + b]! * Math.sin(a);
            si += r0[j * B + b]! * Math.sin(a) + i0[j * B + b]! * Math.cos(a);
          }
          err = Math.max(err, Math.abs(sr - re[k * B + b]!), Math.abs(si - im[k * B + b]!));
          scale = Math.max(scale, Math.abs(sr), Math.abs(si));
        }
      expect(err / scale).toBeLessThan(1e-13);
    });
  }

  for (const n of [5, 8, 9, 13, 64, 110, 127]) {
    it(`n = ${n}: the column DCT-II equals its matrix and the inverse undoes it`, () => {
      const r = rng(100 + n);
      const a = Float64Array.from({ length: n * n }, r);
      const X = new Float64Array(n * n),
        back = new Float64Array(n * n);
      const dct = new ColumnDct(n);
      dct.forward(X, a, -2);
      let err = 0;
      for (let p = 0; p < n; p++)
        for (let i = 0; i < n; i++) {
          const s = p === 0 ? Math.sqrt(1 / n) : Math.sqrt(2 / n);
          let sum = 0;
          for (let j = 0; j < n; j++) sum += s * Math.cos((Math.PI * p * (j + 0.5)) / n) * a[j * n + i]!;
          err = Math.max(err, Math.abs(-2 * sum - X[p * n + i]!));
        }
      expect(err).toBeLessThan(5e-13); // the sum itself rounds at about n ε
      dct.forward(X, a, 1);
      dct.inverse(back, X);
      let err2 = 0;
      for (let c = 0; c < n * n; c++) err2 = Math.max(err2, Math.abs(back[c]! - a[c]!));
      expect(err2).toBeLessThan(1e-14);
    });
  }
});
