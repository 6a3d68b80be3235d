/**
 * The sensitivity table's exports, in a chunk of their own: Export CSV builds the current
 * iterate's block with the core's `Problem` and `tableBlock` (forward sensitivities of the frame's
 * controls) and writes it in the CLI's `table --format csv` format; Copy Markdown / LaTeX write the
 * block shown in the CLI's other two formats, through the clipboard or, without it, the copy dialog.
 * fileActions.ts loads this at the first press, so the page's own script carries none of it: the
 * checks of what the page holds and the notices are here too.
 */
// Straight from the core's modules, not its index: what only this chunk uses stays in this chunk.
import { Problem } from '../core/problem.ts';
import type { Scenario } from '../core/scenario.ts';
import { formatTableCsv, formatTableLatex, formatTableMarkdown, tableBlock } from '../core/table.ts';
import type { TableBlock } from '../core/table.ts';
import { controlCount } from '../core/problemShape.ts';
import { download } from './files.ts';
import { controlCountOf, holdsAllControls } from './frameStates.ts';
import { CSV_ALL_CONTROLS, TABLE_CONTROL_COLUMNS, TABLE_STEP_COLUMNS } from './settings.ts';
import type { AppStore } from './store.ts';
import { shownBlock } from './tableCopy.ts';
import { CopyDialog } from './views/copyDialog.ts';

/** What the exports say in the page's notice line. */
export interface ExportHost {
  notice(text: string): void;
}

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

/**
 * The table of the shown iterate as CSV, in the CLI's `table --format csv` format, or null while the
 * page does not hold a whole iterate of the current scenario.
 */
export function csvOfShownIterate(s: AppStore): string | null {
  const f = s.shownFrame;
  // Only an iterate of the run of the current scenario: right after a change (a cold restart, a
  // drag) the frame is still the previous run's, whose controls belong to another problem.
  if (!f || f.runId !== s.runId) return null;
  // ... and of as many controls as the scenario has: while a restarted worker takes over, the frame
  // on screen can still be one of the scenario before the edit under the current id.
  if (controlCountOf(f) !== controlCount(s.scenario)) return null;
  // A streaming run's frame above 8,192 controls holds only some of them (frameStates.ts); the
  // table is computed from all, so only once the run stops or pauses (its frame then holds all).
  if (!holdsAllControls(f)) return null;
  const win = s.tableWindow(s.tableStepColumns, TABLE_CONTROL_COLUMNS, controlCount(s.scenario));
  // All controls when they are few (the lecture's table); the table's page of them with god forces.
  return csvOfIterate(s.scenario, f.controls, f.iteration, CSV_ALL_CONTROLS, win);
}

/** Export CSV: downloads the shown iterate's table, or says why not yet. */
export function exportCsv(s: AppStore, host: ExportHost): void {
  const csv = csvOfShownIterate(s);
  if (csv === null) {
    const f = s.shownFrame;
    host.notice(
      f && !holdsAllControls(f)
        ? 'While the run streams only some of its controls reach the page: pause it (or let it converge), then export.'
        : 'The table is being computed for the new settings: export again in a moment.',
    );
    return;
  }
  download(`sensitivity-table-iteration-${s.shownFrame?.iteration ?? 0}.csv`, csv, 'text/csv');
}

/** Copies the table's block as shown (its page of steps and controls) as Markdown or LaTeX. */
export async function copyTable(kind: 'md' | 'latex', s: AppStore, host: ExportHost): Promise<void> {
  const f = s.frame;
  const win = s.tableWindow(TABLE_STEP_COLUMNS, TABLE_CONTROL_COLUMNS, controlCount(s.scenario));
  const block = f && f.runId === s.runId ? shownBlock(f, win) : null;
  if (!f || !block) {
    host.notice('The table is still filling in: copy it again in a moment.');
    return;
  }
  const name = kind === 'md' ? 'Markdown' : 'LaTeX';
  const how = await copyText(formatBlock(kind, block), `the table (iteration ${f.iteration}) as ${name}`);
  if (how === 'clipboard') host.notice(`Copied the table (iteration ${f.iteration}) as ${name}.`);
}
