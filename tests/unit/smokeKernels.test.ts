/**
 * The smoke grid's kernels (src/core/systems/smoke/grid.ts), one contract per case: each tangent
 * against central differences of its kernel, each adjoint against its tangent by the dot-product test
 * <J v, w> = <v, Jᵀ w> to 1e-12 relative, the exact projection divergence-free to 1e-10, the Jacobi
 * projection's adjoint exact for its own operator, and a uniform velocity with u dt = h moving the
 * density by exactly one cell per step; each with solid walls and on the periodic square (where the
 * shift wraps).
 */
import { describe, expect, it } from 'vitest';
import { SmokeGrid } from '../../src/core/systems/smoke/grid.ts';
import { relDiffNumber as relDiff } from './arrays.ts';

/** A seeded generator (mulberry32), uniform in [-1, 1). */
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

function random(len: number, r: () => number, scale = 1): Float64Array {
  const v = new Float64Array(len);
  for (let i = 0; i < len; i++) v[i] = scale * r();
  return v;
}

function dot(a: Float64Array, b: Float64Array): number {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += a[i]! * b[i]!;
  return s;
}

const N = 12;
const DT = 0.05; // dt n = 0.6: backtraces of about a cell, some clamped at the walls

for (const periodic of [false, true])
  describe(`smoke grid kernels, ${periodic ? 'periodic' : 'walls'}`, () => {
    // Speed 1.5 moves a sample up to 0.9 cells; speed 4 up to 2.4, so that backtraces leave the square
    // in every direction and every clamp of the walls is taken (and its zero derivative checked).
    for (const speed of [1.5, 4])
      it(`velocity advection at speeds up to ${speed}: the adjoint is the tangent transposed (1e-12) and the tangent matches central differences`, () => {
        const g = new SmokeGrid(N, DT, 0, 0, periodic);
        const r = rng(1);
        const w = random(g.nvel, r, speed);
        const v = random(g.nvel, r);
        const l = random(g.nvel, r);
        const jv = new Float64Array(g.nvel);
        g.advectVelocityTangent(jv, 0, w, 0, v, 0);
        const jtl = new Float64Array(g.nvel);
        g.advectVelocityAdjoint(jtl, 0, w, 0, l, 0);
        expect(relDiff(dot(jv, l), dot(v, jtl))).toBeLessThan(1e-12);
        const eps = 1e-6;
        const plus = new Float64Array(g.nvel),
          minus = new Float64Array(g.nvel);
        const wp = w.map((x, i) => x + eps * v[i]!),
          wm = w.map((x, i) => x - eps * v[i]!);
        g.advectVelocity(plus, 0, wp, 0);
        g.advectVelocity(minus, 0, wm, 0);
        const fd = dot(
          plus.map((x, i) => (x - minus[i]!) / (2 * eps)),
          l,
        );
        expect(relDiff(fd, dot(jv, l))).toBeLessThan(1e-6);
      });

    for (const speed of [1.5, 4])
      it(`density advection at speeds up to ${speed}: the adjoint is the tangent transposed in both ρ and u (1e-12), the tangent matches central differences`, () => {
        const g = new SmokeGrid(N, DT, 0, 0, periodic);
        const r = rng(2);
        const rho = random(g.cells, r);
        const vel = random(g.nvel, r, speed);
        const dRho = random(g.cells, r);
        const dVel = random(g.nvel, r);
        const l = random(g.cells, r);
        const jv = new Float64Array(g.cells);
        g.advectDensityTangent(jv, 0, rho, 0, vel, 0, dRho, 0, dVel, 0);
        const lRho = new Float64Array(g.cells),
          lVel = new Float64Array(g.nvel);
        g.advectDensityAdjoint(lRho, 0, lVel, 0, rho, 0, vel, 0, l, 0);
        expect(relDiff(dot(jv, l), dot(dRho, lRho) + dot(dVel, lVel))).toBeLessThan(1e-12);
        const eps = 1e-6;
        const plus = new Float64Array(g.cells),
          minus = new Float64Array(g.cells);
        g.advectDensity(
          plus,
          0,
          rho.map((x, i) => x + eps * dRho[i]!),
          0,
          vel.map((x, i) => x + eps * dVel[i]!),
          0,
        );
        g.advectDensity(
          minus,
          0,
          rho.map((x, i) => x - eps * dRho[i]!),
          0,
          vel.map((x, i) => x - eps * dVel[i]!),
          0,
        );
        const fd = dot(
          plus.map((x, i) => (x - minus[i]!) / (2 * eps)),
          l,
        );
        expect(relDiff(fd, dot(jv, l))).toBeLessThan(1e-6);
      });

    it('buoyancy: <B v, w> = <v, Bᵀ w> to 1e-12', () => {
      const g = new SmokeGrid(N, DT, 3.5, 0, periodic);
      const r = rng(3);
      const x = new Float64Array(g.nx);
      const rho = random(g.cells, r);
      x.set(rho, g.ro);
      const out = new Float64Array(g.nvel);
      g.addBuoyancy(out, 0, x, 0);
      const l = random(g.nvel, r);
      const lRho = new Float64Array(g.nx);
      g.addBuoyancyAdjoint(lRho, 0, l, 0);
      expect(relDiff(dot(out, l), dot(rho, lRho.subarray(g.ro)))).toBeLessThan(1e-12);
      expect(dot(out, out)).toBeGreaterThan(0);
    });

    for (const sweeps of [0, 6, 7]) {
      const name = sweeps === 0 ? 'exact projection' : `${sweeps} Jacobi sweeps`;
      it(`${name}: <P v, w> = <v, Pᵀ w> to 1e-12`, () => {
        const g = new SmokeGrid(N, DT, 0, sweeps, periodic);
        const r = rng(4 + sweeps);
        const v = random(g.nvel, r);
        const l = random(g.nvel, r);
        const pv = new Float64Array(g.nvel),
          ptl = new Float64Array(g.nvel);
        g.project(pv, 0, v, 0);
        g.projectAdjoint(ptl, 0, l, 0);
        expect(relDiff(dot(pv, l), dot(v, ptl))).toBeLessThan(1e-12);
        // The Jacobi operator is not symmetric in general: its adjoint is its own, not P again.
        if (sweeps > 0) {
          const pl = new Float64Array(g.nvel);
          g.project(pl, 0, l, 0);
          expect(relDiff(dot(pv, l), dot(v, pl))).toBeLessThan(1e-12);
        }
      });
    }

    for (const n of [8, 13, 64, 110]) {
      it(`exact projection at n = ${n}: max |div u| <= 1e-10 and P is a projection (P P v = P v)`, () => {
        const g = new SmokeGrid(n, 1 / n, 0, 0, periodic);
        const r = rng(n);
        const v = random(g.nvel, r, 3);
        const pv = new Float64Array(g.nvel);
        g.project(pv, 0, v, 0);
        const d = g.divergence(new Float64Array(g.cells), pv, 0);
        let maxDiv = 0;
        for (const x of d) maxDiv = Math.max(maxDiv, Math.abs(x) * n); // per unit length: (Δu) / h
        expect(maxDiv).toBeLessThan(1e-10);
        // Before: the random field is far from divergence-free.
        const d0 = g.divergence(new Float64Array(g.cells), v, 0);
        expect(Math.max(...d0.map(Math.abs)) * n).toBeGreaterThan(1);
        const ppv = new Float64Array(g.nvel);
        g.project(ppv, 0, pv, 0);
        let diff = 0;
        for (let i = 0; i < g.nvel; i++) diff = Math.max(diff, Math.abs(ppv[i]! - pv[i]!));
        expect(diff).toBeLessThan(1e-11);
      });
    }

    it('Jacobi sweeps leave a divergence that shrinks with more sweeps (not exact)', () => {
      const divAfter = (sweeps: number): number => {
        const g = new SmokeGrid(16, 1 / 16, 0, sweeps, periodic);
        const v = random(g.nvel, rng(9), 1);
        const pv = new Float64Array(g.nvel);
        g.project(pv, 0, v, 0);
        return Math.hypot(...g.divergence(new Float64Array(g.cells), pv, 0));
      };
      expect(divAfter(50)).toBeLessThan(divAfter(6));
      expect(divAfter(6)).toBeGreaterThan(1e-3);
    });

    it('a uniform velocity with u dt = h moves the density by exactly one cell per step', () => {
      const n = 16;
      const g = new SmokeGrid(n, 1 / n, 0, 0, periodic); // dt = 1/16 = h, u = 1
      const vel = new Float64Array(g.nvel);
      for (const f of g.faces) if (f < g.vo) vel[f] = 1;
      const rho = new Float64Array(g.cells);
      const r = rng(11);
      // A blob (cells 3..8; periodic: also across the right edge, cells 13..15), values arbitrary.
      for (let j = 3; j < 9; j++) for (let i = 3; i < 9; i++) rho[j * n + i] = 0.5 + 0.5 * r();
      if (periodic)
        for (let j = 3; j < 9; j++) for (let i = 13; i < 16; i++) rho[j * n + i] = 0.5 + 0.5 * r();
      let cur = rho;
      for (let step = 1; step <= 4; step++) {
        const next = new Float64Array(g.cells);
        g.advectDensity(next, 0, cur, 0, vel, 0);
        for (let j = 0; j < n; j++)
          for (let i = 0; i < n; i++) {
            const src = periodic ? (i - step + n) % n : i - step;
            const want = src >= 0 ? rho[j * n + src]! : 0;
            if (periodic || (i >= 1 && i < n - 1)) expect(next[j * n + i]).toBe(want);
          }
        cur = next;
      }
      // The projection keeps the uniform flow: it is divergence-free (periodic: exactly; walls: not at the walls).
      if (periodic) {
        const pv = new Float64Array(g.nvel);
        g.project(pv, 0, vel, 0);
        for (let q = 0; q < g.nvel; q++) expect(Math.abs(pv[q]! - vel[q]!)).toBeLessThan(1e-12);
      }
    });
  });
