/**
 * The live sensitivity table of the current iterate in the lecture's layout: timesteps as columns; rows
 * xpos, ypos, xvel, yvel, then for each control c_j the rows dxpos/dc_j, dypos/dc_j, dxvel/dc_j,
 * dyvel/dc_j; beside them the gradient component dφ/dc_j (on control j's first row) and the objective
 * (on the first row). State rows come from the frame's trajectory, sensitivity rows from the block the
 * worker sends while the table is on screen. Long trajectories and many controls page.
 *
 * Numbers have the handouts' 8 significant digits (TABLE_DIGITS), so a cell reads exactly as in
 * `cli table --format md` and in Copy Markdown / LaTeX.
 *
 * The table's cells are built once per shape and then only their text changes, so a pointer resting
 * on a column keeps its hover while the numbers stream.
 */
import { TABLE_DIGITS, controlCount, controlLayoutOf } from '../../core/index.ts';
import type { StateLayout } from '../../worker/protocol.ts';
import { POINT_MASS_LAYOUT, controlPlaces, stateNames } from '../stateLayout.ts';
import type { AppStore } from '../store.ts';
import { formatNumber, formatPresented } from '../format.ts';

/** Below this the presentation table writes the objective with an exponent. */
const PRESENT_OBJECTIVE_EXPONENT_BELOW = 1e-3;
import { PRESENT_OBJECTIVE_DIGITS, PRESENT_TABLE_DIGITS, PRESENT_TABLE_EXACT_DIGITS } from '../settings.ts';
import { gradientAt, stateIndexOf } from '../frameStates.ts';
import { setText } from '../domPatch.ts';

export interface TableEvents {
  hoverStep(step: number | null): void;
  page(step0: number, col0: number): void;
}

export class SensitivityTable {
  private readonly table: HTMLTableElement;
  private readonly caption: HTMLElement;
  private readonly pager: HTMLElement;
  /** The pager markup last written, so an unchanged pager is not rebuilt under the user. */
  /** The pager's content as last built (JSON of its PagerNodes), to rebuild only on change. */
  private pagerHtml = '';
  private readonly store: AppStore;
  private shape = '';
  private cells: HTMLTableCellElement[][] = [];
  private gradientCells: HTMLTableCellElement[] = [];
  private objectiveCell: HTMLTableCellElement | null = null;
  private headerCells: HTMLTableCellElement[] = [];
  private stepColumns: number;
  private controlColumns: number;

  constructor(
    table: HTMLTableElement,
    caption: HTMLElement,
    pager: HTMLElement,
    store: AppStore,
    events: TableEvents,
    stepColumns: number,
    controlColumns: number,
  ) {
    this.table = table;
    this.caption = caption;
    this.pager = pager;
    this.store = store;
    this.stepColumns = stepColumns;
    this.controlColumns = controlColumns;
    table.addEventListener('pointerover', (e) => {
      const cell = (e.target as HTMLElement).closest<HTMLElement>('[data-step]');
      events.hoverStep(cell ? Number(cell.dataset.step) : null);
    });
    table.addEventListener('pointerleave', () => events.hoverStep(null));
    table.addEventListener('focusin', (e) => {
      const cell = (e.target as HTMLElement).closest<HTMLElement>('[data-step]');
      if (cell) events.hoverStep(Number(cell.dataset.step));
    });
    table.addEventListener('focusout', (e) => {
      // Focus leaving the table clears the highlight, as the pointer leaving it does.
      if (!(e.relatedTarget instanceof Node && table.contains(e.relatedTarget))) events.hoverStep(null);
    });
    pager.addEventListener('click', (e) => {
      const b = (e.target as HTMLElement).closest<HTMLButtonElement>('button[data-page]');
      if (!b) return;
      const s = this.store;
      const nu = controlCount(s.scenario);
      const n1 = s.scenario.steps + 1;
      let step0 = s.tableStep0;
      let col0 = s.tableCol0;
      switch (b.dataset.page) {
        case 'steps-prev':
          step0 = Math.max(0, step0 - this.stepColumns);
          break;
        case 'steps-next':
          step0 = Math.min(Math.max(0, n1 - this.stepColumns), step0 + this.stepColumns);
          break;
        case 'controls-prev':
          col0 = Math.max(0, col0 - this.controlColumns);
          break;
        case 'controls-next':
          col0 = Math.min(Math.max(0, nu - this.controlColumns), col0 + this.controlColumns);
          break;
        case 'forces-here': {
          // The force acting from the first shown step: a_{step0} = u[offset + na step0 ..].
          const places = controlPlaces(s.scenario);
          if (places.forceOffset < 0) break;
          col0 = Math.min(
            Math.max(0, nu - this.controlColumns),
            places.forceOffset + places.forceStride * Math.min(step0, s.scenario.steps - 1),
          );
          break;
        }
      }
      events.page(step0, col0);
    });
    // Jumps: type a timestep or a control number (applied on change or Enter, so typing is not
    // interrupted).
    pager.addEventListener('keydown', (e) => {
      if (e.key === 'Enter' && e.target instanceof HTMLInputElement && e.target.dataset.jump)
        e.target.dispatchEvent(new Event('change', { bubbles: true }));
    });
    pager.addEventListener('change', (e) => {
      const input = (e.target as HTMLElement).closest<HTMLInputElement>('input[data-jump]');
      if (!input) return;
      const v = Math.round(Number(input.value));
      if (!Number.isFinite(v)) return;
      const s = this.store;
      const nu = controlCount(s.scenario);
      const n1 = s.scenario.steps + 1;
      if (input.dataset.jump === 'step') {
        events.page(Math.max(0, Math.min(Math.max(0, n1 - this.stepColumns), v)), s.tableCol0);
      } else {
        events.page(s.tableStep0, Math.max(0, Math.min(Math.max(0, nu - this.controlColumns), v - 1)));
      }
    });
  }

  /** The table's horizontal scroller (presentation mode checks that the block fits it). */
  get scroller(): HTMLElement {
    return this.table.parentElement ?? this.table;
  }

  /** Shows `n` timestep columns per page from the next draw on (presentation mode shows fewer). */
  setStepColumns(n: number): void {
    this.stepColumns = n;
    this.shape = '';
  }

  draw(): void {
    const s = this.store;
    const f = s.shownFrame;
    const nu = controlCount(s.scenario);
    const win = s.tableWindow(this.stepColumns, this.controlColumns, nu);
    // Rows follow the shown frame's state layout (before the first frame: the lecture's point mass).
    const layout = f?.layout ?? POINT_MASS_LAYOUT;
    const nx = layout.nx;
    const rowNames = stateNames(layout);
    const shape = `${win.step0}:${win.step1}:${win.col0}:${win.ncols}:${s.scenario.steps}:${nu}:${rowNames.join(',')}`;
    if (shape !== this.shape) this.build(win.step0, win.step1, win.col0, win.ncols, nu, layout);
    this.shape = shape;

    const targetSteps = new Set(s.scenario.keyframes.map((k) => k.step));
    this.headerCells.forEach((th, c) => {
      const i = win.step0 + c;
      th.classList.toggle('highlight', s.highlightStep === i);
      th.classList.toggle('target-step', targetSteps.has(i));
    });
    for (const row of this.cells) {
      row.forEach((td, c) => td.classList.toggle('highlight', s.highlightStep === win.step0 + c));
    }
    if (!f) {
      this.caption.textContent = 'Waiting for the first iterate…';
      return;
    }
    setText(
      this.caption,
      `Iteration ${f.iteration}: states and their sensitivities to the controls at each timestep`,
    );
    const traj = f.trajectory;
    const ncolsBlock = f.sensitivities?.window.ncols ?? 0;
    const sw = f.sensitivities?.window;
    const sameWindow = sw && sw.col0 === win.col0 && sw.step0 === win.step0 && sw.ncols === win.ncols;
    // Significant digits of the cells: on a projector a short exact decimal as the slides print it
    // (38.704, −10.296), else fewer digits, so a whole block fits 1024 px at 18 px type.
    const cell = (v: number): string =>
      s.presenting
        ? formatPresented(v, PRESENT_TABLE_DIGITS, PRESENT_TABLE_EXACT_DIGITS)
        : formatNumber(v, TABLE_DIGITS);
    const objectiveDigits = s.presenting ? PRESENT_OBJECTIVE_DIGITS : TABLE_DIGITS;
    for (let c = 0; c < win.step1 - win.step0; c++) {
      const i = win.step0 + c;
      // A thinned trajectory (large N) holds the rows the worker was asked for: '…' until it has them.
      const j = stateIndexOf(f, i);
      for (let r = 0; r < nx; r++) setText(this.cells[r]![c]!, j < 0 ? '…' : cell(traj[nx * j + r] ?? NaN));
      for (let jj = 0; jj < win.ncols; jj++) {
        for (let r = 0; r < nx; r++) {
          const target = this.cells[nx + nx * jj + r]![c]!;
          if (sameWindow && f.sensitivities) {
            const v = f.sensitivities.values[(c * ncolsBlock + jj) * nx + r];
            setText(target, v === undefined ? '' : cell(v));
          } else setText(target, '…');
        }
      }
    }
    this.gradientCells.forEach((td, jj) => {
      setText(td, cell(gradientAt(f, win.col0 + jj)));
    });
    // Presenting, a small objective (a converged run: 2.2917e-5, not 0.000022917482, which grows a
    // digit with every decade and pushes a step column off the projector's table) has an exponent.
    const phi = f.objective;
    const smallPhi = s.presenting && phi !== 0 && Math.abs(phi) < PRESENT_OBJECTIVE_EXPONENT_BELOW;
    if (this.objectiveCell)
      this.objectiveCell.textContent = smallPhi
        ? formatPresented(phi, PRESENT_TABLE_DIGITS + 2, 0)
        : formatNumber(phi, objectiveDigits);
  }

  private build(
    step0: number,
    step1: number,
    col0: number,
    ncols: number,
    nu: number,
    state: StateLayout,
  ): void {
    const rowNames = stateNames(state);
    const nx = state.nx;
    const t = this.table;
    t.replaceChildren();
    const thead = t.createTHead();
    const hr = thead.insertRow();
    const corner = document.createElement('th');
    corner.scope = 'col';
    corner.textContent = 'step →';
    hr.appendChild(corner);
    this.headerCells = [];
    for (let i = step0; i < step1; i++) {
      const th = document.createElement('th');
      th.scope = 'col';
      th.textContent = String(i);
      th.dataset.step = String(i);
      th.tabIndex = 0;
      th.title = `Timestep ${i}: hover to highlight it on the arc`;
      hr.appendChild(th);
      this.headerCells.push(th);
    }
    // On a projector one edge column with the short name (the readout spells it out), φ on its first
    // rows, which hold no gradient: ten timestep columns at the slides' digits must fit 1024 px.
    const presenting = this.store.presenting;
    for (const label of presenting ? ['dφ/dc'] : ['dφ/dc', 'φ']) {
      const th = document.createElement('th');
      th.scope = 'col';
      th.className = 'edge';
      if (presenting) th.textContent = label;
      else th.textContent = label === 'dφ/dc' ? 'gradient' : 'objective';
      th.title =
        label === 'dφ/dc'
          ? presenting
            ? 'gradient dφ/dc_j; objective φ on the first rows'
            : 'gradient dφ/dc_j'
          : 'objective φ';
      hr.appendChild(th);
    }
    const tbody = t.createTBody();
    this.cells = [];
    this.gradientCells = [];
    this.objectiveCell = null;
    const labels: { label: string; title: string; block: number }[] = rowNames.map((n) => ({
      label: n,
      title: `${n} at each timestep`,
      block: -1,
    }));
    const layout = controlLayoutOf(this.store.scenario);
    for (let jj = 0; jj < ncols; jj++) {
      const j = col0 + jj;
      const name = layout.shortName(j);
      for (const n of rowNames)
        labels.push({
          label: `d${n}/dc${j + 1}`,
          title: `How ${n} changes with control c${j + 1} = ${name}`,
          block: jj,
        });
    }
    labels.forEach((row, r) => {
      const tr = tbody.insertRow();
      if (row.block >= 0 && r % nx === 0) tr.className = 'block-start';
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = row.label;
      th.title = row.title;
      tr.appendChild(th);
      const cells: HTMLTableCellElement[] = [];
      for (let i = step0; i < step1; i++) {
        const td = tr.insertCell();
        td.dataset.step = String(i);
        cells.push(td);
      }
      this.cells.push(cells);
      const g = tr.insertCell();
      g.className = 'edge';
      const o = presenting ? g : tr.insertCell();
      o.className = 'edge';
      if (row.block >= 0 && r % nx === 0) {
        g.title = `dφ/dc${col0 + row.block + 1}`;
        g.dataset.testid = `gradient-c${col0 + row.block + 1}`;
        this.gradientCells.push(g);
      }
      // On a projector φ is named on the first row and its value is on the second (the block's
      // widest number stays its value, not "φ = 38.762896").
      const objectiveRow = presenting && nx > 1 ? 1 : 0;
      if (presenting && objectiveRow === 1 && r === 0) {
        o.textContent = 'φ =';
        o.classList.add('objective-name');
      }
      if (r === objectiveRow) {
        o.dataset.testid = 'table-objective';
        if (presenting) o.title = 'objective φ';
        this.objectiveCell = o;
      }
    });

    const n1 = step1 - step0;
    // The pager as data first (built with DOM calls below, never innerHTML, so no text is markup).
    const pages: { testid: string; nodes: PagerNode[] }[] = [];
    const total = this.store.scenario.steps + 1;
    if (total > n1 || step0 > 0) {
      pages.push({
        testid: 'pager-steps',
        nodes: [
          {
            kind: 'button',
            page: 'steps-prev',
            text: '◀ steps',
            disabled: step0 === 0,
            title: 'Previous steps (the page before)',
          },
          { kind: 'text', text: `steps ${step0}–${step1 - 1} of 0–${total - 1}` },
          {
            kind: 'button',
            page: 'steps-next',
            text: 'steps ▶',
            disabled: step1 >= total,
            title: 'Next steps (the page after)',
          },
          {
            kind: 'jump',
            label: 'from step ',
            jump: 'step',
            testid: 'table-step0',
            min: 0,
            max: total - 1,
            value: step0,
          },
        ],
      });
    }
    if (nu > ncols) {
      const s = this.store.scenario;
      const layout = controlLayoutOf(s);
      const names = `${layout.shortName(col0)}${ncols > 1 ? `, ${layout.shortName(col0 + ncols - 1)}` : ''}`;
      const group: PagerNode[] = [
        {
          kind: 'button',
          page: 'controls-prev',
          text: '◀ controls',
          disabled: col0 === 0,
          title: 'Previous controls',
        },
        { kind: 'text', text: `controls c${col0 + 1}–c${col0 + ncols} (${names}) of ${nu}` },
        {
          kind: 'button',
          page: 'controls-next',
          text: 'controls ▶',
          disabled: col0 + ncols >= nu,
          title: 'Next controls',
        },
        {
          kind: 'jump',
          label: 'from c ',
          jump: 'control',
          testid: 'table-col0',
          min: 1,
          max: nu,
          value: col0 + 1,
        },
      ];
      if (s.controls !== 'initial-velocity')
        group.push({
          kind: 'button',
          page: 'forces-here',
          text: `force at step ${Math.min(step0, s.steps - 1)}`,
          title: `force at step ${Math.min(step0, s.steps - 1)}: show the sensitivities to the force acting from the first shown step`,
        });
      pages.push({ testid: 'pager-controls', nodes: group });
    }
    // Rebuild the pager only when its content changes, and keep what the user is typing in a jump
    // box across a rebuild (a frame can arrive between a keystroke and Enter).
    const key = JSON.stringify(pages);
    if (key !== this.pagerHtml) {
      const typing = document.activeElement;
      const jump =
        typing instanceof HTMLInputElement && this.pager.contains(typing)
          ? (typing.dataset.jump ?? null)
          : null;
      const typed = jump !== null ? (typing as HTMLInputElement).value : '';
      this.pager.replaceChildren(...pages.map((p) => pagerGroup(p.nodes, p.testid)));
      this.pagerHtml = key;
      if (jump !== null) {
        const again = this.pager.querySelector<HTMLInputElement>(`input[data-jump="${jump}"]`);
        if (again) {
          again.value = typed;
          again.focus();
        }
      }
    }
    this.pager.hidden = pages.length === 0;
  }
}

/** One item of the table's pager: a page button, a text, or a "jump to" number box. */
type PagerNode =
  | { kind: 'button'; page: string; text: string; disabled?: boolean; title?: string }
  | { kind: 'text'; text: string }
  | { kind: 'jump'; label: string; jump: string; testid: string; min: number; max: number; value: number };

/** A pager group built with DOM calls (the click and change handlers find items by data-page/data-jump). */
function pagerGroup(nodes: readonly PagerNode[], testid: string): HTMLSpanElement {
  const group = document.createElement('span');
  group.className = 'pager-group';
  group.dataset.testid = testid;
  for (const n of nodes) {
    if (n.kind === 'button') {
      const b = document.createElement('button');
      b.type = 'button';
      b.dataset.page = n.page;
      b.textContent = n.text;
      b.disabled = n.disabled === true;
      if (n.title !== undefined) {
        b.title = n.title;
        b.setAttribute('aria-label', n.title);
      }
      group.append(b);
    } else if (n.kind === 'text') {
      const t = document.createElement('span');
      t.textContent = n.text;
      group.append(t);
    } else {
      const label = document.createElement('label');
      const input = document.createElement('input');
      input.type = 'number';
      input.dataset.jump = n.jump;
      input.dataset.testid = n.testid;
      input.min = String(n.min);
      input.max = String(n.max);
      input.value = String(n.value);
      label.append(n.label, input);
      group.append(label);
    }
  }
  return group;
}
