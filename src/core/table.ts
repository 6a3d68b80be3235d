/**
 * The lecture's table, as data and as text: for one iterate, per timestep i = 0..N (columns), the rows
 *   xpos, ypos, xvel, yvel, dxpos/dc1, dypos/dc1, dxvel/dc1, dyvel/dc1, dxpos/dc2, ...
 * and beside them the gradient component dphi/dc_j (on the first row of control j's block) and the
 * objective (on the first row). The CLI's `table --format csv|md` and the app's CSV export both use
 * `formatTableCsv` / `formatTableMarkdown`, so the two files are identical.
 */
import { NX } from './pointMass.ts';
import type { Problem } from './problem.ts';
import { adjointGradient } from './adjoint.ts';
import { forwardSensitivities, gradientFromSensitivities } from './sensitivity.ts';

export const STATE_ROW_NAMES = ['xpos', 'ypos', 'xvel', 'yvel'] as const;

/** One iteration's block of the table. */
export interface TableBlock {
  iteration: number;
  /** Row label and values per timestep i = 0..N. */
  rows: { label: string; values: number[] }[];
  /** dphi/dc_j, by control. */
  gradient: number[];
  objective: number;
  /** Index of the row that carries gradient component j (its control's first sensitivity row). */
  gradientRow: number[];
}

/**
 * The table block of iterate u, with the sensitivities of controls col0..col0+ncols-1 (all by
 * default; with per-step forces pick a few). With all columns the gradient is computed from the
 * forward sensitivities exactly as the lecture does (dphi/du = sum_i dphi/dx_i dx_i/du); for a window
 * it comes from the adjoint (equal to 1e-10, see tests/unit/gradients.test.ts).
 */
export function tableBlock(
  p: Problem,
  u: Float64Array,
  iteration: number,
  col0 = 0,
  ncols = p.nu,
): TableBlock {
  const n = p.steps;
  const sens = forwardSensitivities(p, u, col0, ncols);
  const grad = new Float64Array(p.nu);
  if (col0 === 0 && ncols === p.nu) gradientFromSensitivities(p, u, sens, grad);
  else adjointGradient(p, u, grad); // a window of columns cannot give the whole gradient; the adjoint can, in O(N)
  const objective = p.objective.value(p.x, u, p.layout);
  const rows: TableBlock['rows'] = [];
  for (let r = 0; r < NX; r++) {
    const values: number[] = [];
    for (let i = 0; i <= n; i++) values.push(p.x[NX * i + r]!);
    rows.push({ label: STATE_ROW_NAMES[r]!, values });
  }
  const gradientRow: number[] = [];
  for (let jj = 0; jj < ncols; jj++) {
    gradientRow.push(rows.length);
    for (let r = 0; r < NX; r++) {
      const values: number[] = [];
      for (let i = 0; i <= n; i++) values.push(sens[NX * (i * ncols + jj) + r]!);
      rows.push({ label: `d${STATE_ROW_NAMES[r]!}/dc${col0 + jj + 1}`, values });
    }
  }
  return { iteration, rows, gradient: Array.from(grad.subarray(col0, col0 + ncols)), objective, gradientRow };
}

/** Shortest text that reads back as the same double. */
const num = (v: number): string => String(v);

/**
 * CSV: a header `iteration,row,0,1,...,N,gradient,objective`, then per block one line per row; the
 * gradient cell is filled on each control's first sensitivity row, the objective on the block's first row.
 */
export function formatTableCsv(blocks: readonly TableBlock[]): string {
  const n = blocks[0]?.rows[0]?.values.length ?? 0;
  const header = [
    'iteration',
    'row',
    ...Array.from({ length: n }, (_, i) => String(i)),
    'gradient',
    'objective',
  ];
  const lines = [header.join(',')];
  for (const b of blocks) {
    b.rows.forEach((row, r) => {
      const g = b.gradientRow.indexOf(r);
      lines.push(
        [
          String(b.iteration),
          row.label,
          ...row.values.map(num),
          g >= 0 ? num(b.gradient[g]!) : '',
          r === 0 ? num(b.objective) : '',
        ].join(','),
      );
    });
  }
  return lines.join('\n') + '\n';
}

/** Markdown: one table per block, headed by the iteration, its objective and gradient. */
export function formatTableMarkdown(blocks: readonly TableBlock[]): string {
  const out: string[] = [];
  for (const b of blocks) {
    const n = b.rows[0]?.values.length ?? 0;
    out.push(
      `### Iteration ${b.iteration}: objective ${num(b.objective)}, gradient (${b.gradient.map(num).join(', ')})`,
      '',
    );
    out.push(`| row | ${Array.from({ length: n }, (_, i) => String(i)).join(' | ')} | gradient |`);
    out.push(`|---|${Array.from({ length: n }, () => '---:').join('|')}|---:|`);
    b.rows.forEach((row, r) => {
      const g = b.gradientRow.indexOf(r);
      out.push(
        `| ${row.label} | ${row.values.map(num).join(' | ')} | ${g >= 0 ? num(b.gradient[g]!) : ''} |`,
      );
    });
    out.push('');
  }
  return out.join('\n');
}
