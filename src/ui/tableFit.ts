/**
 * Presentation mode shows the sensitivity table's block without scrolling: when its numbers are too
 * wide for the screen (drag's −0.06282 against the lecture's 9), one timestep column fewer per page,
 * down to PRESENT_TABLE_MIN_STEP_COLUMNS. It only shrinks while the problem's shape and the window
 * stay the same (no back and forth as numbers change width); a new shape or size starts again from the
 * most, and so does a scroller grown wider than at the last fit (a transient layout narrowed it: a lazy
 * view arriving, fonts, the chart not yet sized). The width is read after the fit, so a fit that
 * changes the scroller's own width does not trigger another one. Narrowing never drops a keyframe's
 * step that was on the page: the page then starts later.
 */
import { controlCount } from '../core/index.ts';
import type { RunController } from './runController.ts';
import {
  PRESENT_TABLE_MIN_STEP_COLUMNS,
  PRESENT_TABLE_STEP_COLUMNS,
  TABLE_CONTROL_COLUMNS,
  TABLE_STEP_COLUMNS,
} from './settings.ts';
import type { AppStore } from './store.ts';
import type { LazyView } from './views/lazyView.ts';
import type { SensitivityTable } from './views/sensitivityTable.ts';

export class TableFit {
  /** The problem shape and window width the table's page width was fitted for. */
  private fitKey = '';
  /** The table scroller's clientWidth in px when the fit last ran (it re-fits from the most if wider). */
  private fitWidthPx = 0;

  constructor(
    private readonly store: AppStore,
    private readonly table: LazyView<SensitivityTable>,
    private readonly runs: RunController,
  ) {}

  /** The layout changed (a view arrived, presentation mode came or went): fit afresh at the next draw. */
  reset(): void {
    this.fitKey = '';
  }

  /** Presentation mode came or went: the table's page width follows. */
  presenting(on: boolean): void {
    const s = this.store;
    s.tableStepColumns = on ? PRESENT_TABLE_STEP_COLUMNS : TABLE_STEP_COLUMNS;
    this.table.now?.setStepColumns(s.tableStepColumns);
    this.fitKey = '';
  }

  /** Fits the page width to the screen (called after the table drew, while presenting). */
  fit(): void {
    const s = this.store;
    const key = `${s.scenario.system}|${s.scenario.steps}|${s.scenario.controls}|${window.innerWidth}`;
    if (key !== this.fitKey) {
      this.fitKey = key;
      if (s.tableStepColumns !== PRESENT_TABLE_STEP_COLUMNS) this.setStepColumns(PRESENT_TABLE_STEP_COLUMNS);
      return;
    }
    // Narrowed and redrawn at once (a few synchronous layouts), not one column per worker frame.
    const table = this.table.now;
    if (!table) return;
    const scroller = table.scroller;
    if (scroller.clientWidth > this.fitWidthPx + 1 && s.tableStepColumns < PRESENT_TABLE_STEP_COLUMNS) {
      this.setStepColumns(PRESENT_TABLE_STEP_COLUMNS);
      table.draw();
    }
    while (
      scroller.scrollWidth > scroller.clientWidth + 1 &&
      s.tableStepColumns > PRESENT_TABLE_MIN_STEP_COLUMNS
    ) {
      this.setStepColumns(s.tableStepColumns - 1);
      table.draw();
    }
    this.fitWidthPx = scroller.clientWidth;
  }

  private setStepColumns(n: number): void {
    const s = this.store;
    // A keyframe's step on the page before stays on it after (the lecture's step 9 of 0-9 is what the
    // room looks at): the page starts later, so that step is its last column if need be.
    const nu = controlCount(s.scenario);
    const before = s.tableWindow(s.tableStepColumns, TABLE_CONTROL_COLUMNS, nu);
    const kept = s.scenario.keyframes.map((k) => k.step).filter((k) => k >= before.step0 && k < before.step1);
    const last = kept.length > 0 ? Math.max(...kept) : -1;
    if (last >= s.tableStep0 + n) s.tableStep0 = last - n + 1;
    s.tableStepColumns = n;
    this.table.now?.setStepColumns(n);
    s.touch('tableWindow');
    this.runs.sendSensitivityWindow();
  }
}
