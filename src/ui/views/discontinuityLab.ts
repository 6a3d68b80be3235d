/**
 * The discontinuity lab (card data-testid="discontinuity-lab", in #lab-slot): phi along a
 * line u0 + s d through the current iterate (trace `phi`), with short segments of slope dphi/ds at each
 * sample for the adjoint (`adjoint slope`, solid), the forward sensitivities (`forward slope`, dashed)
 * and central finite differences (`fd slope`, dotted), vertical marks where the number of contacts
 * changes (`contact change`, with the counts written), crosses where FD's stencil straddles a change
 * (`fd straddles`), and the current iterate at s = 0 (`current`). A direction chooser (the gradient or
 * one control), a range (narrower / wider / automatic) and a sentence saying what the chart shows.
 *
 * Opened by its button under the main chart (#lab-toggle, beside True proportions; the app builds the
 * lab from its own chunk, lazyView.ts, at the first press or after the first chart): on the full page
 * the card appears under the landscape; in presentation mode it takes the chart's place (like the
 * landscape's tab) and its own Close button gives the chart back. The worker computes
 * slices only while the card is on screen (an IntersectionObserver; the request goes through the
 * store's `sliceRequest`). Everything drawn comes from the worker's `sliceResult` (src/worker/sliceJob.ts);
 * this file turns it into Plotly `scatter` traces only (the basic bundle has no other type).
 */
import type { Config, Data, Layout } from 'plotly.js-dist-min';
import { OPTIMIZERS, controlLayoutOf } from '../../core/index.ts';
import type { SliceFrame, SliceRequest } from '../../worker/protocol.ts';
import { plotlyNow } from '../plotly.ts';
import type { AppStore } from '../store.ts';
import { drawable, formatNumber } from '../format.ts';
import { controlCountOf } from '../frameStates.ts';
import { labAxisTitle, labCaption, labSentence } from '../labText.ts';
import { setText } from '../domPatch.ts';
import { LAB_MENU_CONTROLS, LAB_ZOOM_LIMIT } from '../settings.ts';
import { COLORS, FONT, LAB_COLORS } from '../theme.ts';

/** The lab's type on a projector, px: the room's least size (ticks, legend, the contact marks). */
const PRESENT_FONT_PX = 18;

export interface LabEvents {
  /** The request changed (direction, range, on screen or not): send it to the worker. */
  request(r: SliceRequest): void;
  /** The lab was opened or closed by its button (the app places it, e.g. in presentation mode). */
  opened(open: boolean): void;
}

/** A change's mark: the counts on either side, or, with the count the same, that a bounce changed step. */
const changeLabel = (ch: { countLeft: number; countRight: number }): string =>
  ch.countLeft === ch.countRight ? `${ch.countLeft}: next step` : `${ch.countLeft} → ${ch.countRight}`;

export class DiscontinuityLab {
  readonly card: HTMLElement;
  /** The graph div (data-testid lab-chart). */
  readonly el: HTMLElement;
  private readonly toggle: HTMLButtonElement;
  private readonly store: AppStore;
  private readonly events: LabEvents;
  private readonly direction: HTMLSelectElement;
  private readonly controlField: HTMLInputElement;
  private readonly controlLabel: HTMLLabelElement;
  private readonly controlError: HTMLElement;
  private readonly rangeText: HTMLElement;
  private readonly summary: HTMLElement;
  private readonly caption: HTMLElement;
  private menuFor = -1;
  private drawing: Promise<unknown> | null = null;
  private onScreen = false;
  private readonly config: Partial<Config> = {
    responsive: true,
    displaylogo: false,
    scrollZoom: false,
    modeBarButtonsToRemove: ['select2d', 'lasso2d', 'sendChartToCloud'],
    toImageButtonOptions: { filename: 'spacetime-control-discontinuity-lab', scale: 2 },
  };

  constructor(slot: HTMLElement, toggle: HTMLButtonElement, store: AppStore, events: LabEvents) {
    this.store = store;
    this.events = events;
    this.toggle = toggle;
    this.card = document.createElement('section');
    this.card.className = 'card lab';
    this.card.id = 'discontinuity-lab';
    this.card.dataset.testid = 'discontinuity-lab';
    this.card.setAttribute('aria-label', 'Discontinuity lab');
    this.card.hidden = true;
    const h = document.createElement('h2');
    h.textContent = 'Discontinuity lab ';
    const sub = document.createElement('small');
    sub.textContent = 'φ along a line through the current iterate, with three slopes';
    h.append(sub);

    const tools = document.createElement('div');
    tools.className = 'lab-tools';
    const dirLabel = document.createElement('label');
    dirLabel.htmlFor = 'lab-direction';
    dirLabel.textContent = 'Along';
    this.direction = document.createElement('select');
    this.direction.id = 'lab-direction';
    this.direction.dataset.testid = 'lab-direction';
    this.direction.addEventListener('change', () => this.directionChosen());
    this.controlLabel = document.createElement('label');
    this.controlLabel.htmlFor = 'lab-control';
    this.controlLabel.textContent = 'control number';
    this.controlField = document.createElement('input');
    this.controlField.id = 'lab-control';
    this.controlField.dataset.testid = 'lab-control';
    this.controlField.type = 'text';
    this.controlField.inputMode = 'numeric';
    this.controlField.size = 7;
    this.controlField.setAttribute('aria-describedby', 'lab-control-error');
    this.controlField.addEventListener('input', () => this.directionChosen());
    this.controlError = document.createElement('span');
    this.controlError.id = 'lab-control-error';
    this.controlError.className = 'field-error';
    this.controlError.dataset.testid = 'lab-control-error';
    this.controlError.setAttribute('aria-live', 'polite');
    const narrower = this.button('Narrower', 'Narrower: half the range of s', () => this.zoom(0.5));
    const wider = this.button('Wider', 'Wider: twice the range of s', () => this.zoom(2));
    const auto = this.button(
      'Auto range',
      'Auto range: twice the way to the bottom of φ along the line',
      () => this.zoom(0),
    );
    // In presentation mode the lab covers the chart and its tools (where its button is): it closes itself.
    const close = this.button('Close', 'Close the discontinuity lab', () => {
      this.setOpen(false);
      this.toggle.focus();
    });
    close.dataset.testid = 'lab-close';
    close.className = 'lab-close';
    narrower.dataset.testid = 'lab-narrower';
    wider.dataset.testid = 'lab-wider';
    auto.dataset.testid = 'lab-auto-range';
    this.rangeText = document.createElement('span');
    this.rangeText.className = 'lab-range';
    this.rangeText.dataset.testid = 'lab-range';
    tools.append(
      dirLabel,
      this.direction,
      this.controlLabel,
      this.controlField,
      this.controlError,
      narrower,
      wider,
      auto,
      this.rangeText,
      close,
    );

    this.el = document.createElement('div');
    this.el.className = 'chart chart-lab';
    this.el.dataset.testid = 'lab-chart';
    this.summary = document.createElement('p');
    this.summary.className = 'lab-summary';
    this.summary.dataset.testid = 'lab-summary';
    this.summary.textContent = 'Computing the slice…';
    this.caption = document.createElement('p');
    this.caption.className = 'caption lab-caption';
    this.caption.dataset.testid = 'lab-caption';
    this.card.append(h, tools, this.el, this.summary, this.caption);
    slot.append(this.card);

    // Its button (#lab-toggle) is wired by app.ts and viewTable.ts, which loads this file's chunk on the first press.
    // Slices cost the worker about 6 simulations per sample: ask for them only while on screen.
    new IntersectionObserver((entries) => {
      this.onScreen = entries.some((e) => e.isIntersecting);
      this.sendIfChanged();
    }).observe(this.el);
    // In presentation mode the landscape's tab takes the chart's place too: the lab then closes.
    new MutationObserver(() => {
      const view = document.documentElement.dataset.presentView;
      if (this.store.presenting && this.store.labOpen && view !== 'lab') this.setOpen(false);
    }).observe(document.documentElement, { attributes: true, attributeFilter: ['data-present-view'] });
    this.drawToggle();
    this.drawMenu();
  }

  private button(text: string, tip: string, onClick: () => void): HTMLButtonElement {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = text;
    b.title = tip;
    b.setAttribute('aria-label', tip);
    b.addEventListener('click', onClick);
    return b;
  }

  /** Whether a draw is still in progress (the render loop then tries again later). */
  get busy(): boolean {
    return this.drawing !== null;
  }

  /** Opens or closes the lab (its button, or the app). */
  setOpen(open: boolean): void {
    const s = this.store;
    if (open === s.labOpen) return;
    s.labOpen = open;
    this.card.hidden = !open;
    this.events.opened(open);
    this.place();
    this.drawToggle();
    if (open && !s.presenting) this.card.scrollIntoView({ block: 'nearest' });
    s.touch('slice');
    this.sendIfChanged();
  }

  /** Presentation mode entered or left: the lab follows (in the chart's place while open there). */
  place(): void {
    const root = document.documentElement;
    if (this.store.presenting && this.store.labOpen) root.dataset.presentView = 'lab';
    else if (root.dataset.presentView === 'lab') delete root.dataset.presentView;
    window.dispatchEvent(new Event('resize'));
  }

  /** A fresh worker knows nothing of the lab: tell it again. */
  resend(): void {
    this.events.request({ ...this.store.sliceRequest });
  }

  private drawToggle(): void {
    const open = this.store.labOpen;
    this.toggle.setAttribute('aria-pressed', String(open));
    const tip = open
      ? 'Discontinuity lab: close it'
      : this.store.presenting
        ? "Discontinuity lab: φ along a line with three slopes, in the chart's place"
        : 'Discontinuity lab: φ along a line through the current iterate with three slopes and the contact changes';
    this.toggle.title = tip;
    this.toggle.setAttribute('aria-label', tip);
  }

  /** Sends the request when its `on` changed (visibility). */
  private sendIfChanged(): void {
    const s = this.store;
    const on = this.onScreen && s.labOpen && !this.card.hidden;
    s.labVisible = on;
    if (s.sliceRequest.on === on) return;
    this.update({ on });
  }

  private update(change: Partial<Omit<SliceRequest, 'requestId'>>): void {
    const s = this.store;
    s.sliceRequest = { ...s.sliceRequest, ...change, requestId: s.sliceRequest.requestId + 1 };
    this.events.request({ ...s.sliceRequest });
    s.touch('slice');
  }

  /** Range: ×factor, or 0 for the automatic range. */
  private zoom(factor: number): void {
    const z = factor === 0 ? 1 : this.store.sliceRequest.zoom * factor;
    this.update({ zoom: Math.min(LAB_ZOOM_LIMIT, Math.max(1 / LAB_ZOOM_LIMIT, z)) });
  }

  /** The direction menu: the gradient, then each control (few controls) or one by number (many). */
  private drawMenu(): void {
    const nu = this.controlCount();
    if (nu === this.menuFor) return;
    this.menuFor = nu;
    const options: [string, string][] = [['gradient', 'the gradient ∇φ']];
    const names = this.store.frame ? this.controlNames(nu) : [];
    if (nu <= LAB_MENU_CONTROLS) names.forEach((n, j) => options.push([`control-${j}`, `${n} alone`]));
    else options.push(['control', 'one control (by number)']);
    const current = this.direction.value;
    this.direction.replaceChildren(
      ...options.map(([value, text]) => {
        const o = document.createElement('option');
        o.value = value;
        o.textContent = text;
        return o;
      }),
    );
    this.direction.value = options.some(([v]) => v === current) ? current : 'gradient';
    if (this.direction.value !== current && current !== '') this.directionChosen();
    this.drawControlField();
  }

  private controlCount(): number {
    const f = this.store.frame;
    return f ? controlCountOf(f) : 0;
  }

  /** Short names as the table's pager writes them (v0x, v0y, a12x, …): the core's control layout. */
  private controlNames(nu: number): string[] {
    const layout = controlLayoutOf(this.store.scenario);
    if (layout.nu !== nu) return Array.from({ length: nu }, (_, j) => `control ${j + 1}`);
    return Array.from({ length: nu }, (_, j) => layout.shortName(j));
  }

  private drawControlField(): void {
    const byNumber = this.direction.value === 'control';
    this.controlField.hidden = !byNumber;
    this.controlLabel.hidden = !byNumber;
    if (!byNumber) this.controlError.textContent = '';
    this.controlError.hidden = !byNumber || this.controlError.textContent === '';
  }

  /** The user chose a direction: validate a control number where it was typed, then ask for it. */
  private directionChosen(): void {
    const v = this.direction.value;
    this.drawControlField();
    if (v === 'gradient') {
      this.update({ direction: { kind: 'gradient' } });
      return;
    }
    if (v.startsWith('control-')) {
      this.update({ direction: { kind: 'control', index: Number(v.slice('control-'.length)) } });
      return;
    }
    const nu = this.controlCount();
    const text = this.controlField.value.trim();
    const n = Number(text);
    let error = '';
    if (text === '') error = `Enter a control number from 1 to ${nu}.`;
    else if (!Number.isInteger(n) || n < 1 || n > nu)
      error = `“${text.slice(0, 20)}” is not a control number: enter a whole number from 1 to ${nu}. The lab keeps its last direction.`;
    this.controlError.textContent = error;
    this.controlError.hidden = error === '';
    this.controlField.setAttribute('aria-invalid', String(error !== ''));
    if (error === '') this.update({ direction: { kind: 'control', index: n - 1 } });
  }

  draw(): Promise<unknown> | null {
    this.drawMenu();
    const f = this.store.slice;
    const s = this.store;
    const zoom = s.sliceRequest.zoom;
    const rangeText = zoom === 1 ? 'automatic range' : `range × ${formatNumber(zoom, 4)}`;
    if (this.rangeText.textContent !== rangeText) this.rangeText.textContent = rangeText;
    if (!s.labOpen) return null;
    if (!f || f.requestId !== s.sliceRequest.requestId) {
      if (!f) this.summary.textContent = 'Computing the slice…';
      if (!f) return null;
    }
    const sentence = labSentence(f);
    setText(this.summary, sentence);
    const caption = labCaption(
      f,
      s.scenario.optimizer.stepSize,
      OPTIMIZERS[s.scenario.optimizer.method].fixedStep,
    );
    setText(this.caption, caption);
    this.card.dataset.agree = String(f.summary.counts.agree);
    this.card.dataset.changes = String(f.changes.length);
    const Plotly = plotlyNow();
    if (!Plotly) return null;
    const { data, layout } = this.figure(f);
    const p = Plotly.react(this.el, data, layout, this.config).finally(() => {
      if (this.drawing === p) this.drawing = null;
    });
    this.drawing = p;
    return p;
  }

  private figure(f: SliceFrame): { data: Data[]; layout: Partial<Layout> } {
    const m = f.s.length;
    // phi through the samples and, at each located change, the two ends of its bracket; the line is
    // broken across a jump (drawing the jump as a steep line would show a slope that is not there).
    const points: { s: number; phi: number; count: number; breakBefore: boolean }[] = [];
    for (let k = 0; k < m; k++)
      if (drawable(f.phi[k]!))
        points.push({ s: f.s[k]!, phi: f.phi[k]!, count: f.contacts[k]!, breakBefore: false });
    f.changes.forEach((ch, i) => {
      const jump = f.summary.changes[i]?.kind === 'jump';
      if (drawable(ch.phiLeft))
        points.push({ s: ch.sLeft, phi: ch.phiLeft, count: ch.countLeft, breakBefore: false });
      if (drawable(ch.phiRight))
        points.push({ s: ch.sRight, phi: ch.phiRight, count: ch.countRight, breakBefore: jump });
    });
    points.sort((a, b) => a.s - b.s || (a.breakBefore ? 1 : 0) - (b.breakBefore ? 1 : 0));
    const sx: (number | null)[] = [];
    const py: (number | null)[] = [];
    const counts: (number | null)[] = [];
    let lo = Infinity;
    let hi = -Infinity;
    for (const q of points) {
      if (q.breakBefore && sx.length > 0) {
        sx.push(null);
        py.push(null);
        counts.push(null);
      }
      sx.push(q.s);
      py.push(q.phi);
      counts.push(q.count);
      lo = Math.min(lo, q.phi);
      hi = Math.max(hi, q.phi);
    }
    if (!(hi >= lo)) {
      lo = 0;
      hi = 1;
    }
    const pad = 0.08 * Math.max(hi - lo, 1e-12 * Math.max(1, Math.abs(hi)));
    const y0 = lo - pad;
    const y1 = hi + pad;
    // Each slope as a short segment centred on its sample: half-length 0.4 of the sample spacing.
    const half = m > 1 ? (0.4 * (f.s[m - 1]! - f.s[0]!)) / (m - 1) : 0.1 * f.halfWidth;
    const segments = (
      slope: Float64Array,
      base: Float64Array = f.phi,
    ): { x: (number | null)[]; y: (number | null)[]; c: (number | null)[] } => {
      const x: (number | null)[] = [];
      const y: (number | null)[] = [];
      const c: (number | null)[] = [];
      for (let k = 0; k < m; k++) {
        const g = slope[k]!;
        const v = base[k]!;
        if (!drawable(g) || !drawable(v)) continue;
        x.push(f.s[k]! - half, f.s[k]! + half, null);
        y.push(v - g * half, v + g * half, null);
        c.push(g, g, null);
      }
      return { x, y, c };
    };
    const data: Data[] = [
      {
        type: 'scatter',
        mode: m <= 61 ? 'lines+markers' : 'lines',
        name: 'phi',
        legendrank: 1,
        x: sx,
        y: py,
        customdata: counts,
        line: { color: LAB_COLORS.phi, width: 2 },
        marker: { color: LAB_COLORS.phi, size: 5 },
        hovertemplate: 's = %{x:.6g}<br>φ = %{y:.8g}<br>contacts: %{customdata}<extra></extra>',
      },
    ];
    const styles = [
      {
        name: 'adjoint slope',
        label: 'adjoint g·d',
        slope: f.adjointSlope,
        color: LAB_COLORS.adjoint,
        width: 6,
        dash: 'solid',
        opacity: 0.55,
      },
      {
        name: 'forward slope',
        label: 'forward 2r·(J d)',
        slope: f.forwardSlope,
        color: LAB_COLORS.forward,
        width: 3,
        dash: 'dash',
        opacity: 1,
      },
      {
        name: 'fd slope',
        label: 'finite differences',
        slope: f.fdSlope,
        color: LAB_COLORS.fd,
        width: 2,
        dash: 'dot',
        opacity: 1,
      },
    ] as const;
    // With naive contacts FD is of the physical motion: its segments sit on that motion's phi.
    const ref = f.referencePhi;
    styles.forEach((st, i) => {
      const seg = segments(st.slope, st.name === 'fd slope' && ref ? ref : f.phi);
      data.push({
        type: 'scatter',
        mode: 'lines',
        name: st.name,
        legendrank: 2 + i,
        x: seg.x,
        y: seg.y,
        customdata: seg.c,
        opacity: st.opacity,
        line: { color: st.color, width: st.width, dash: st.dash },
        hovertemplate: `${st.label}: dφ/ds = %{customdata:.8g}<extra></extra>`,
      });
    });
    if (ref) {
      const rx: number[] = [];
      const ry: number[] = [];
      for (let k = 0; k < m; k++)
        if (drawable(ref[k]!)) {
          rx.push(f.s[k]!);
          ry.push(ref[k]!);
        }
      data.push({
        type: 'scatter',
        mode: 'lines',
        name: 'motion phi',
        legendrank: 1.5,
        x: rx,
        y: ry,
        line: { color: COLORS.axis, width: 1.5, dash: 'dashdot' },
        hovertemplate: 's = %{x:.6g}<br>φ of the motion (time of impact) = %{y:.8g}<extra></extra>',
      });
    }
    // Where FD's stencil straddles a change: a cross on phi.
    const stencilX: number[] = [];
    const stencilY: number[] = [];
    for (let k = 0; k < m; k++)
      if (f.stencilCrossesChange[k] && drawable(f.phi[k]!)) {
        stencilX.push(f.s[k]!);
        stencilY.push(f.phi[k]!);
      }
    data.push({
      type: 'scatter',
      mode: 'markers',
      name: 'fd straddles',
      legendrank: 5,
      x: stencilX,
      y: stencilY,
      marker: { symbol: 'x', size: 11, color: LAB_COLORS.stencil, line: { width: 1 } },
      hovertemplate: 'finite differences straddle a contact change here<extra></extra>',
      showlegend: stencilX.length > 0,
    });
    // Contact changes: a vertical mark each, with the counts on either side written at its top.
    const cx: (number | null)[] = [];
    const cy: (number | null)[] = [];
    const cText: (string | null)[] = [];
    for (const ch of f.summary.changes) {
      cx.push(ch.s, ch.s, null);
      cy.push(y0, y1, null);
      cText.push(changeLabel(ch), changeLabel(ch), null);
    }
    data.push({
      type: 'scatter',
      mode: 'lines',
      name: 'contact change',
      legendrank: 6,
      x: cx,
      y: cy,
      text: cText,
      line: { color: LAB_COLORS.change, width: 2, dash: 'longdash' },
      hovertemplate: 'contacts %{text} at s = %{x:.6g}<extra></extra>',
      showlegend: cx.length > 0,
    } as Data);
    data.push({
      type: 'scatter',
      mode: 'markers',
      name: 'current',
      legendrank: 7,
      x: [0],
      y: [f.phi0],
      marker: {
        symbol: 'diamond',
        size: 13,
        color: LAB_COLORS.current,
        line: { color: COLORS.text, width: 1 },
      },
      hovertemplate: `the current iterate (iteration ${f.iteration}): φ = %{y:.8g}<extra></extra>`,
      showlegend: true,
    });
    const annotations = f.summary.changes.slice(0, 8).map((ch, i) => ({
      x: ch.s,
      y: y1,
      yref: 'y' as const,
      text: changeLabel(ch),
      showarrow: false,
      yanchor: 'top' as const,
      bgcolor: COLORS.paper,
      yshift: -(i % 2) * (this.store.presenting ? 22 : 16),
      font: { color: LAB_COLORS.change, size: this.store.presenting ? PRESENT_FONT_PX : FONT.size - 1 },
    }));
    const axis = {
      gridcolor: COLORS.grid,
      zeroline: false,
      linecolor: COLORS.axis,
      tickfont: { color: COLORS.text },
      automargin: true,
    };
    // The legend says which is which in words (as well as by colour and line style); `uid` keeps
    // each trace's id for readers of the graph div's data (the browser tests).
    const legend: Record<string, string> = {
      phi: ref ? 'φ(s), naive contacts' : 'φ(s)',
      'motion phi': 'φ of the motion (time of impact)',
      'adjoint slope': 'adjoint slope (solid)',
      'forward slope': 'forward slope (dashed)',
      'fd slope': ref ? 'finite differences of the motion (dotted)' : 'finite differences (dotted)',
      'fd straddles': 'FD straddles a change (×)',
      'contact change': 'contacts change (count or step)',
      current: 'current iterate (s = 0)',
    };
    for (const d of data as { name?: string; uid?: string }[]) {
      d.uid = d.name;
      d.name = legend[d.name ?? ''] ?? d.name;
    }
    const layout: Partial<Layout> = {
      font: {
        family: FONT.family,
        size: this.store.presenting ? PRESENT_FONT_PX : FONT.size,
        color: COLORS.text,
      },
      paper_bgcolor: COLORS.paper,
      plot_bgcolor: COLORS.paper,
      margin: { l: 64, r: 16, t: 10, b: 50 },
      dragmode: false,
      hovermode: 'closest',
      showlegend: true,
      // Above the plot, clear of the axis title at any width; on a projector in the room's 18 px.
      legend: {
        orientation: 'h',
        x: 0,
        y: 1.02,
        yanchor: 'bottom',
        font: { size: this.store.presenting ? PRESENT_FONT_PX : FONT.size - 1 },
      },
      xaxis: { ...axis, title: { text: labAxisTitle(f) }, range: [f.s[0]! - half, f.s[m - 1]! + half] },
      yaxis: { ...axis, title: { text: 'φ' }, range: [y0, y1] },
      annotations,
      uirevision: `${f.runId}|${f.requestId}`,
    };
    return { data, layout };
  }
}
