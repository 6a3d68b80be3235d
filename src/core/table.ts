/**
 * The lecture's table, as data and as text: for one iterate, per timestep i = 0..N (columns), the rows
 *   xpos, ypos, xvel, yvel, dxpos/dc1, dypos/dc1, dxvel/dc1, dyvel/dc1, dxpos/dc2, ...
 * and beside them the gradient component dphi/dc_j (on the first row of control j's block) and the
 * objective (on the first row). The CLI's `table --format csv|md|latex` and the app's Export CSV, Copy
 * Markdown and Copy LaTeX all use `formatTableCsv` / `formatTableMarkdown` / `formatTableLatex` with
 * the number rules of numberFormat.ts, so they agree cell for cell at the same digits.
 */
import type { Problem } from './problem.ts';
import type { BodyLayout } from './system.ts';
import { adjointGradient } from './adjoint.ts';
import { forwardSensitivities, gradientFromSensitivities } from './sensitivity.ts';
import type { NumberFormat } from './numberFormat.ts';
import { cellFormat } from './numberFormat.ts';

export const STATE_ROW_NAMES = ['xpos', 'ypos', 'xvel', 'yvel'] as const;

/**
 * The table's names of the nx state components: each body's position and velocity as the lecture
 * names them (xpos, ypos, xvel, yvel; prefixed with the body's name when there are several), any
 * other component `x[r]`. The point mass's rows are the lecture's.
 */
export function stateRowNames(nx: number, bodies: readonly BodyLayout[]): string[] {
  const names = Array.from({ length: nx }, (_, r) => `x[${r}]`);
  for (const b of bodies) {
    const prefix = bodies.length > 1 ? `${b.name}.` : '';
    [b.x, b.y, b.vx, b.vy].forEach((at, q) => (names[at] = `${prefix}${STATE_ROW_NAMES[q]!}`));
  }
  return names;
}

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
  /** Timestep of the first value column (0 for a whole table; a page of the app's table starts later). */
  step0?: number;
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
  const nx = p.model.nx;
  const names = stateRowNames(nx, p.model.bodies);
  const rows: TableBlock['rows'] = [];
  for (let r = 0; r < nx; r++) {
    const values: number[] = [];
    for (let i = 0; i <= n; i++) values.push(p.x[nx * i + r]!);
    rows.push({ label: names[r]!, values });
  }
  const gradientRow: number[] = [];
  for (let jj = 0; jj < ncols; jj++) {
    gradientRow.push(rows.length);
    for (let r = 0; r < nx; r++) {
      const values: number[] = [];
      for (let i = 0; i <= n; i++) values.push(sens[nx * (i * ncols + jj) + r]!);
      rows.push({ label: `d${names[r]!}/dc${col0 + jj + 1}`, values });
    }
  }
  return { iteration, rows, gradient: Array.from(grad.subarray(col0, col0 + ncols)), objective, gradientRow };
}

/** The timestep labels of a block's value columns. */
function stepLabels(b: TableBlock | undefined): string[] {
  const n = b?.rows[0]?.values.length ?? 0;
  const step0 = b?.step0 ?? 0;
  return Array.from({ length: n }, (_, i) => String(step0 + i));
}

/**
 * CSV: a header `iteration,row,0,1,...,N,gradient,objective`, then per block one line per row; the
 * gradient cell is filled on each control's first sensitivity row, the objective on the block's first row.
 * Numbers: the shortest decimal within 1e-12 relative (numberFormat.ts), or `num` when given.
 */
export function formatTableCsv(blocks: readonly TableBlock[], num: NumberFormat = cellFormat('csv')): string {
  const header = ['iteration', 'row', ...stepLabels(blocks[0]), 'gradient', 'objective'];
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

/** The line that heads a block: "Iteration 1: objective 38.762896, gradient (78.12, -80.352)". */
function blockTitle(b: TableBlock, num: NumberFormat): string {
  return `Iteration ${b.iteration}: objective ${num(b.objective)}, gradient (${b.gradient.map(num).join(', ')})`;
}

/** Markdown: one table per block, headed by the iteration, its objective and gradient (8 significant digits). */
export function formatTableMarkdown(
  blocks: readonly TableBlock[],
  num: NumberFormat = cellFormat('md'),
): string {
  const out: string[] = [];
  for (const b of blocks) {
    const steps = stepLabels(b);
    out.push(`### ${blockTitle(b, num)}`, '');
    out.push(`| row | ${steps.join(' | ')} | gradient |`);
    out.push(`|---|${steps.map(() => '---:').join('|')}|---:|`);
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

/** A number in LaTeX: math mode, so the minus sign is a minus and "1.5e+12" becomes 1.5 × 10^{12}. */
function latexNumber(text: string): string {
  const [m = '', e] = text.split('e');
  if (e === undefined) return `$${m}$`;
  return `$${m} \\times 10^{${Number(e)}}$`;
}

/**
 * LaTeX: one `tabular` per block (the same rows, columns and digits as the Markdown), preceded by a
 * comment line with the block's title; row labels in \texttt, numbers in math mode.
 */
export function formatTableLatex(
  blocks: readonly TableBlock[],
  num: NumberFormat = cellFormat('latex'),
): string {
  const out: string[] = [];
  for (const b of blocks) {
    const steps = stepLabels(b);
    out.push(`% ${blockTitle(b, num)}`);
    out.push(`\\begin{tabular}{l|${'r'.repeat(steps.length)}|r}`);
    out.push(`row & ${steps.join(' & ')} & gradient \\\\`);
    out.push('\\hline');
    b.rows.forEach((row, r) => {
      const g = b.gradientRow.indexOf(r);
      if (r === b.gradientRow[0]) out.push('\\hline'); // between the states and the first control's block
      const cells = row.values.map((v) => latexNumber(num(v)));
      out.push(
        `\\texttt{${row.label}} & ${cells.join(' & ')} & ${g >= 0 ? latexNumber(num(b.gradient[g]!)) : ''} \\\\`,
      );
    });
    out.push('\\end{tabular}', '');
  }
  return out.join('\n');
}
