/**
 * `solve --density-out DIR`: the density of a field system (the smoke) at the start and at each
 * keyframe of the final iterate, with each keyframe's target beside it, as greyscale images for a
 * handout. Binary PGM (P5): the simplest image format every viewer and converter reads (ImageMagick,
 * GIMP, Python's PIL; LaTeX after `convert x.pgm x.png`), written without a library. Density 0 is
 * black and 1 (the puff's) white, clamped, the same scale for every image, so two images compare by
 * eye; row 0 of the file is the top of the unit square, each cell a square of `scale` pixels.
 */
import type { Problem } from '../core/index.ts';

/** Pixels per cell side: at least 256 pixels per image side (a 64 × 64 grid: 4, 110 × 110: 3). */
export function pixelsPerCell(n: number): number {
  return Math.max(1, Math.ceil(256 / n));
}

/**
 * A P5 PGM of the n × n cells v[o + j n + i] (row 0 at the bottom of the square, so drawn last),
 * each value clamped to [0, 1] and written as round(255 v) (NaN as 0), every cell `scale` × `scale`
 * pixels.
 */
export function pgm(v: ArrayLike<number>, o: number, n: number, scale = pixelsPerCell(n)): Uint8Array {
  const side = n * scale;
  const header = new TextEncoder().encode(`P5\n${side} ${side}\n255\n`);
  const out = new Uint8Array(header.length + side * side);
  out.set(header);
  let p = header.length;
  for (let row = 0; row < side; row++) {
    const j = n - 1 - Math.floor(row / scale);
    for (let col = 0; col < side; col++) {
      const x = v[o + j * n + Math.floor(col / scale)]!;
      out[p++] = x > 0 ? Math.round(255 * Math.min(1, x)) : 0;
    }
  }
  return out;
}

/** One file to write: its name in the directory and its bytes. */
export interface ImageFile {
  name: string;
  bytes: Uint8Array;
}

/** Why `problem` has no density images (its system's state is not a field), or null when it has. */
export function densityImagesProblem(problem: Problem): string | null {
  return problem.model.field === undefined
    ? `--density-out writes a field system's density (the smoke's); ${problem.system.id} has none`
    : null;
}

/**
 * The images of the trajectory x (stride nx, the problem's final iterate): `start.pgm` (step 0) and,
 * for keyframe q at step s, `keyframe-<q+1>-step-<s>.pgm` (the density reached) and
 * `keyframe-<q+1>-target.pgm` (its target as the keyframe terms compare it, before any blur).
 * Throws when the system has no field (densityImagesProblem says so first).
 */
export function densityImages(problem: Problem, x: Float64Array): ImageFile[] {
  const field = problem.model.field;
  const why = densityImagesProblem(problem);
  if (field === undefined || why !== null) throw new Error(why ?? 'no field');
  const n = field.side;
  const nx = problem.model.nx;
  const s = problem.scenario;
  const files: ImageFile[] = [{ name: 'start.pgm', bytes: pgm(x, field.offset, n) }];
  s.keyframes.forEach((k, q) => {
    files.push({
      name: `keyframe-${q + 1}-step-${k.step}.pgm`,
      bytes: pgm(x, nx * k.step + field.offset, n),
    });
    const target = problem.system.targetImage?.(new Float64Array(n * n), n, k, s.params);
    if (target) files.push({ name: `keyframe-${q + 1}-target.pgm`, bytes: pgm(target, 0, n) });
  });
  return files;
}
