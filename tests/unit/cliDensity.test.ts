/**
 * The CLI's smoke outputs: `solve --density-out DIR` writes PGM images whose header and pixels decode
 * to the run's densities and targets, and `scenario` keeps a smoke keyframe's target shape so a
 * scenario round-trips through its own file.
 */
import { describe, expect, test } from 'vitest';
import { densityImages, pgm, pixelsPerCell } from '../../src/cli/densityImages.ts';
import { run } from '../../src/cli/run.ts';
import { Problem, presetById, simulate } from '../../src/core/index.ts';
import { drawShape } from '../../src/core/systems/smoke/targets.ts';
import { runCli as cli } from './cliHarness.ts';

/** A decoded binary PGM: its size, maximum value and pixels (row 0 at the top). */
function decodePgm(bytes: Uint8Array): { width: number; height: number; max: number; pixels: Uint8Array } {
  const text = new TextDecoder('latin1').decode(bytes.subarray(0, 32));
  const m = /^P5\n(\d+) (\d+)\n(\d+)\n/.exec(text);
  if (m === null) throw new Error(`not a P5 PGM: ${JSON.stringify(text)}`);
  const width = Number(m[1]),
    height = Number(m[2]);
  const pixels = bytes.subarray(m[0].length);
  expect(pixels.length).toBe(width * height);
  return { width, height, max: Number(m[3]), pixels };
}

describe('density images (PGM)', () => {
  test('the header names the size and 255; pixels are round(255 ρ), clamped, the top row first', () => {
    // 2 × 2 cells, row 0 at the bottom: (0,0) = 0, (1,0) = 0.5, (0,1) = 1, (1,1) = 2 (clamped).
    const img = decodePgm(pgm([0, 0.5, 1, 2], 0, 2, 3));
    expect([img.width, img.height, img.max]).toEqual([6, 6, 255]);
    const at = (row: number, col: number): number => img.pixels[row * 6 + col]!;
    expect([at(0, 0), at(2, 2), at(0, 3), at(2, 5)]).toEqual([255, 255, 255, 255]); // the top row j = 1
    expect([at(3, 0), at(5, 2)]).toEqual([0, 0]); // (0, 0)
    expect([at(3, 3), at(5, 5)]).toEqual([128, 128]); // (1, 0): round(127.5)
    expect(decodePgm(pgm([-0.2, NaN, 0.25, 1], 0, 2, 1)).pixels).toEqual(Uint8Array.from([64, 255, 0, 0]));
    expect([pixelsPerCell(64), pixelsPerCell(110), pixelsPerCell(300)]).toEqual([4, 3, 1]);
  });

  test('densityImages: the start, each keyframe reached and its target, at the trajectory’s cells', () => {
    const s = presetById('smoke-letter')!.scenario();
    s.params.cells = 16;
    s.steps = 6;
    s.keyframes[0]!.step = 6;
    const p = new Problem(s);
    // A swirl (a uniform force in a closed box is a pressure gradient, projected away).
    const u = p.initialControls().map((_, i) => 60 * Math.sin(0.37 * i));
    const x = simulate(p, u);
    const files = densityImages(p, x);
    expect(files.map((f) => f.name)).toEqual(['start.pgm', 'keyframe-1-step-6.pgm', 'keyframe-1-target.pgm']);
    const field = p.model.field!;
    const n = 16,
      scale = pixelsPerCell(n);
    /** The pixel at the centre of cell (i, j) of an image. */
    const cell = (bytes: Uint8Array, i: number, j: number): number => {
      const img = decodePgm(bytes);
      expect(img.width).toBe(n * scale);
      return img.pixels[((n - 1 - j) * scale + 1) * img.width + i * scale + 1]!;
    };
    const expected = (v: number): number => Math.round(255 * Math.min(1, Math.max(0, v)));
    const target = drawShape(
      new Float64Array(n * n),
      0,
      n,
      'letter-A',
      0.5,
      0.5,
      s.params.puffRadius as number,
    );
    let lit = 0;
    for (let j = 0; j < n; j++)
      for (let i = 0; i < n; i++) {
        expect(cell(files[0]!.bytes, i, j)).toBe(expected(x[field.offset + j * n + i]!));
        expect(cell(files[1]!.bytes, i, j)).toBe(expected(x[p.model.nx * 6 + field.offset + j * n + i]!));
        expect(cell(files[2]!.bytes, i, j)).toBe(expected(target[j * n + i]!));
        if (cell(files[2]!.bytes, i, j) === 255) lit++;
      }
    expect(lit).toBeGreaterThan(4); // the letter's strokes are in the image, not a black square
    // The density moved: the image of the keyframe is not the start's.
    expect(files[1]!.bytes).not.toEqual(files[0]!.bytes);
  });

  test('solve --density-out writes the final iterate’s images and says where', () => {
    const r = cli(
      'solve --preset smoke-move --param cells=8 --steps 6 --target-step 6 --iterations 3 --density-out out/h',
    );
    expect(r.code).toBe(0);
    expect([...r.written.keys()]).toEqual([
      'out/h/start.pgm',
      'out/h/keyframe-1-step-6.pgm',
      'out/h/keyframe-1-target.pgm',
    ]);
    expect(r.stderr).toContain('density images: out/h/start.pgm, out/h/keyframe-1-step-6.pgm');
    // The images are those of the last iterate the text reports.
    const json = cli(
      'solve --preset smoke-move --param cells=8 --steps 6 --target-step 6 --iterations 3 --format json --density-out j',
    );
    expect(json.code).toBe(0);
    const out = JSON.parse(json.stdout) as { iterations: { trajectory: number[][] }[] };
    const last = out.iterations[out.iterations.length - 1]!.trajectory[6]!;
    const offset = 2 * 8 * 9;
    const img = decodePgm(json.written.get('j/keyframe-1-step-6.pgm')!);
    const scale = pixelsPerCell(8);
    for (let j = 0; j < 8; j++)
      for (let i = 0; i < 8; i++)
        expect(img.pixels[(7 - j) * scale * img.width + i * scale]).toBe(
          Math.round(255 * Math.min(1, Math.max(0, last[offset + j * 8 + i]!))),
        );
    expect(json.written.get('j/keyframe-1-step-6.pgm')).toEqual(r.written.get('out/h/keyframe-1-step-6.pgm'));
    // The text names each keyframe's shape and its density mismatch (not a body's position).
    expect(r.stdout).toMatch(
      /keyframe 0 at step 6: target puff at \(0\.68, 0\.62\), RMS density mismatch 0\.\d+/,
    );
  });

  test('--density-out is refused with one line where it cannot apply', () => {
    const pm = cli('solve --preset lecture --iterations 1 --density-out d');
    expect([pm.code, pm.stderr]).toEqual([
      2,
      "error: --density-out writes a field system's density (the smoke's); point-mass has none\n",
    ]);
    expect(pm.written.size).toBe(0);
    const table = cli('table --preset smoke-move --density-out d');
    expect([table.code, table.stderr]).toEqual([2, 'error: --density-out belongs to solve, not table\n']);
    let failed = '';
    const code = run(
      ['solve', '--preset', 'smoke-move', '--param', 'cells=8', '--iterations', '0', '--density-out', 'ro'],
      {
        stdout: () => {},
        stderr: (t) => void (failed += t),
        readFile: () => '',
        writeFile: () => {
          throw Object.assign(new Error('EACCES: permission denied'), { code: 'EACCES' });
        },
      },
    );
    expect([code, failed]).toEqual([
      2,
      'error: --density-out: cannot write "ro/start.pgm": permission denied\n',
    ]);
  });
});

describe('cli scenario --system smoke', () => {
  test('a smoke scenario keeps its keyframes’ target shapes and round-trips through its file', () => {
    const first = cli('scenario --preset smoke-letter');
    expect(first.code).toBe(0);
    const data = JSON.parse(first.stdout) as { keyframes: { shape?: string }[] };
    expect(data.keyframes.map((k) => k.shape)).toEqual(['letter-A']);
    const again = cli('scenario --scenario letter.json', { 'letter.json': first.stdout });
    expect(again.stdout).toBe(first.stdout);
    // The shape survives a change of flags too, and solve reads it from the file.
    const moved = cli('scenario --scenario letter.json --target 0.4,0.6', { 'letter.json': first.stdout });
    expect(
      (JSON.parse(moved.stdout) as { keyframes: { shape?: string; position: number[] }[] }).keyframes[0],
    ).toMatchObject({
      shape: 'letter-A',
      position: [0.4, 0.6],
    });
    const solved = cli(
      'solve --scenario letter.json --param cells=8 --steps 4 --target-step 4 --iterations 0',
      {
        'letter.json': first.stdout,
      },
    );
    expect(solved.stdout).toContain('target letter-A at (0.5, 0.5)');
    // --system smoke alone starts from the smoke's first preset (the app's system menu does), a
    // scenario that runs, with its shape; it used to keep the lecture's settings and be refused.
    const sys = cli('scenario --system smoke');
    expect([sys.code, sys.stderr]).toEqual([0, '']);
    expect(JSON.parse(sys.stdout)).toMatchObject({
      name: 'Move the puff',
      system: 'smoke',
      keyframes: [{ step: 60, position: [0.68, 0.62], shape: 'puff' }],
    });
    expect(cli('scenario --system point-mass').stdout).toBe(cli('scenario').stdout);
  });
});
