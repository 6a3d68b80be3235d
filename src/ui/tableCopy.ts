/**
 * The sensitivity table's block as shown, as the core's TableBlock, from the worker's frame alone (no
 * physics on the main thread): the state rows from the frame's trajectory, the sensitivity rows from
 * the block the worker sent for the table's window, the gradient components of the window's controls
 * and the objective. The core's formatters then write it as Markdown or LaTeX with the same digits
 * as `cli table --format md|latex` and the table on screen (numberFormat.ts).
 */
import type { TableBlock } from '../core/index.ts';
import type { Frame, SensitivityWindow } from '../worker/protocol.ts';
import { gradientAt, stateAt, stateIndexOf } from './frameStates.ts';
import { stateNames } from './stateLayout.ts';

/**
 * The block of the shown window, or null when the frame does not hold that window's sensitivities
 * yet (the table shows "…" then, and a copy would not be what is shown).
 */
export function shownBlock(f: Frame, win: SensitivityWindow): TableBlock | null {
  const sw = f.sensitivities?.window;
  if (win.ncols > 0) {
    if (!f.sensitivities || !sw || sw.col0 !== win.col0 || sw.ncols !== win.ncols || sw.step0 !== win.step0)
      return null;
    if (sw.step1 < win.step1) return null;
  }
  const steps = win.step1 - win.step0;
  // A thinned trajectory must hold every row of the window (the worker adds them), else there is no block yet.
  for (let c = 0; c < steps; c++) if (stateIndexOf(f, win.step0 + c) < 0) return null;
  // Entries of the state per timestep on the wire: the frame's layout.nx (protocol.ts).
  const nx = f.layout.nx;
  const names = stateNames(f.layout);
  const rows: TableBlock['rows'] = [];
  for (let r = 0; r < nx; r++) {
    const values: number[] = [];
    for (let c = 0; c < steps; c++) values.push(stateAt(f, win.step0 + c, r));
    rows.push({ label: names[r]!, values });
  }
  const gradientRow: number[] = [];
  const gradient: number[] = [];
  for (let jj = 0; jj < win.ncols; jj++) {
    gradientRow.push(rows.length);
    gradient.push(gradientAt(f, win.col0 + jj));
    for (let r = 0; r < nx; r++) {
      const values: number[] = [];
      for (let c = 0; c < steps; c++) values.push(f.sensitivities!.values[(c * sw!.ncols + jj) * nx + r]!);
      rows.push({ label: `d${names[r]!}/dc${win.col0 + jj + 1}`, values });
    }
  }
  return { iteration: f.iteration, rows, gradient, objective: f.objective, gradientRow, step0: win.step0 };
}
