/**
 * The sensitivity table's exports, in a chunk of their own: Export CSV builds the current
 * iterate's block with the core's `Problem` and `tableBlock` (forward sensitivities of the frame's
 * controls) and writes it in the CLI's `table --format csv` format; Copy Markdown / LaTeX write the
 * block shown in the CLI's other two formats, through the clipboard or, without it, the copy dialog.
 * fileActions.ts loads this at the first press, so the page's own script carries none of it.
 */
// Straight from the core's modules, not its index: what only this chunk uses stays in this chunk.
import { Problem } from '../core/problem.ts';
import type { Scenario } from '../core/scenario.ts';
import { formatTableCsv, formatTableLatex, formatTableMarkdown, tableBlock } from '../core/table.ts';
import type { TableBlock } from '../core/table.ts';
import { CopyDialog } from './views/copyDialog.ts';

/**
 * The CSV of one iterate's block: every control when there are at most `allControls`, otherwise the
 * controls col0 .. col0 + ncols − 1 (the table's page of them).
 */
export function csvOfIterate(
  scenario: Scenario,
  controls: Float64Array,
  iteration: number,
  allControls: number,
  page: { col0: number; ncols: number },
): string {
  const problem = new Problem(scenario);
  const block =
    problem.nu <= allControls
      ? tableBlock(problem, controls, iteration)
      : tableBlock(problem, controls, iteration, page.col0, page.ncols);
  return formatTableCsv([block]);
}

/** The block as Markdown or LaTeX (the CLI's `table --format md|latex`). */
export function formatBlock(kind: 'md' | 'latex', block: TableBlock): string {
  return kind === 'md' ? formatTableMarkdown([block]) : formatTableLatex([block]);
}

let dialog: CopyDialog | null = null;

/** Copies `text` (what: how the fallback dialog names it); 'dialog' when it had to be shown. */
export function copyText(text: string, what: string): Promise<'clipboard' | 'dialog'> {
  dialog ??= new CopyDialog(document);
  return dialog.copy(text, what);
}
