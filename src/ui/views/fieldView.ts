/**
 * The view of a field system (a frame whose layout has `field`: the smoke): the density at the shown
 * step as an image on a canvas in a colour map that reads on a projector (dark to bright, with a
 * colour bar), each keyframe's target as an outline over it, the wind as a thinned arrow field
 * (toggle), and a short line of numbers (each keyframe's miss, the controls, the time per
 * iteration). It takes the main chart's place (`data-field` on the root element; style.css).
 *
 * Input, by the tool chosen beside the image:
 * - Move: a press grabs the nearest target and drags it (pointer capture); the arrow keys on the
 *   focused image move the selected target by a cell (Shift: five).
 * - Paint / Erase: a press and drag (mouse, pen or touch) paints or erases the selected keyframe's
 *   target with a round brush of the chosen size (Keyframe.strokes, one stroke per press); on the
 *   focused image the arrow keys move the brush (drawn as a circle) and Space or Enter dabs there.
 *   Clear painting removes the target's strokes. Each stroke is one undo step (Undo, Ctrl+Z).
 * Each change goes through the editor as a target drag, so the worker re-optimises warm (a retarget),
 * the latest run winning. A stroke past the brush's LIMITS is refused with a line beside the image.
 *
 * It tells the worker which steps it draws (the `field` message): the time slider's step and the
 * keyframes' steps, or every step while the motion plays, so a frame carries only those.
 */
import type { Scenario, TargetStroke } from '../../core/index.ts';
import { LIMITS, cloneScenario } from '../../core/scenario.ts';
import { systemById } from '../../core/systems/index.ts';
import type { FieldFrame, FieldRequest } from '../../worker/protocol.ts';
import { shownTimestep } from '../bodyChain.ts';
import { formatNumber } from '../format.ts';
import type { AppStore } from '../store.ts';
import { formatCount } from '../numberLocale.ts';
import { FIELD_OUTLINE, fieldColourMap, palette } from '../theme.ts';
import { tr } from '../words.ts';

export interface FieldViewHost {
  /** Sends the worker the steps drawn. */
  send(request: FieldRequest): void;
  dragStart(k: number): void;
  dragMove(k: number, x: number, y: number, time: number): void;
  dragEnd(): void;
  /** Runs `next`, the scenario with a keyframe's brush strokes changed (between dragStart and dragEnd). */
  paint(next: Scenario): void;
  /** A key moved target k to (x, y) (one undo step per key press run). */
  nudge(k: number, x: number, y: number): void;
  /** The view drew its first image (the page's lazy views may come now). */
  firstDrawn(): void;
  request(): void;
}

// The colour map (theme.ts fieldColourMap: inferno, or cividis in high contrast) and the targets'
// outline colour (theme.ts FIELD_OUTLINE: cyan, far from every colour of the map) follow the palette.

/** Cells a key press moves a target (Shift: five times as far). */
const NUDGE_CELLS = 1;

/** What a press on the image does. */
export type FieldTool = 'move' | 'paint' | 'erase';

/** The brush sizes offered: radius in cells. */
export const BRUSH_SIZES: readonly { readonly label: string; readonly cells: number }[] = [
  { label: 'Small', cells: 1.5 },
  { label: 'Medium', cells: 3 },
  { label: 'Large', cells: 6 },
];

/** Offsets are kept to 4 decimals (a tenth of a millimetre of the unit square): short links. */
const round4 = (v: number): number => Math.round(v * 1e4) / 1e4;

/**
 * Appends (x, y) (offsets in m) to a stroke's points when it is at least `spacing` from the last
 * point, so a stroke keeps a point per half brush radius however fast the pointer reports. Returns
 * whether it was added.
 */
export function addStrokePoint(points: number[], x: number, y: number, spacing: number): boolean {
  const m = points.length;
  if (m >= 2 && Math.hypot(x - points[m - 2]!, y - points[m - 1]!) < spacing) return false;
  points.push(round4(x), round4(y));
  return true;
}

/** Brush points on a target, all its strokes together (LIMITS.maxStrokePoints bounds them). */
export const strokePoints = (strokes: readonly TargetStroke[]): number =>
  strokes.reduce((sum, s) => sum + s.points.length / 2, 0);

/**
 * Marching squares at `level` over an n × n image of cell-centre values (cell (i, j) at j n + i,
 * centre ((i + ½)/n, (j + ½)/n)): the outline as segments [x0, y0, x1, y1, …] in unit-square
 * coordinates, linearly interpolated along the cell edges. Outside the image counts as 0, so a shape
 * touching the wall is closed.
 */
export function outlineSegments(img: ArrayLike<number>, n: number, level: number): number[] {
  const out: number[] = [];
  const at = (i: number, j: number): number => (i < 0 || j < 0 || i >= n || j >= n ? 0 : img[j * n + i]!);
  const h = 1 / n;
  for (let j = -1; j < n; j++)
    for (let i = -1; i < n; i++) {
      const a = at(i, j),
        b = at(i + 1, j),
        c = at(i + 1, j + 1),
        d = at(i, j + 1);
      const code = (a >= level ? 1 : 0) | (b >= level ? 2 : 0) | (c >= level ? 4 : 0) | (d >= level ? 8 : 0);
      if (code === 0 || code === 15) continue;
      const x0 = (i + 0.5) * h,
        y0 = (j + 0.5) * h;
      const t = (p: number, q: number): number => (p === q ? 0.5 : (level - p) / (q - p));
      // Edge points: bottom (a-b), right (b-c), top (d-c), left (a-d).
      const B = [x0 + t(a, b) * h, y0];
      const R = [x0 + h, y0 + t(b, c) * h];
      const T = [x0 + t(d, c) * h, y0 + h];
      const L = [x0, y0 + t(a, d) * h];
      const seg = (p: number[], q: number[]): void => void out.push(p[0]!, p[1]!, q[0]!, q[1]!);
      switch (code) {
        case 1:
        case 14:
          seg(L, B);
          break;
        case 2:
        case 13:
          seg(B, R);
          break;
        case 3:
        case 12:
          seg(L, R);
          break;
        case 4:
        case 11:
          seg(R, T);
          break;
        case 6:
        case 9:
          seg(B, T);
          break;
        case 7:
        case 8:
          seg(L, T);
          break;
        case 5:
          seg(L, T);
          seg(B, R);
          break;
        case 10:
          seg(L, B);
          seg(R, T);
          break;
      }
    }
  return out;
}

/** The index in `field.steps` of the carried step nearest to `step` (the frame may lag the slider). */
export function carriedIndex(field: FieldFrame, step: number): number {
  let best = 0;
  for (let q = 1; q < field.steps.length; q++)
    if (Math.abs(field.steps[q]! - step) < Math.abs(field.steps[best]! - step)) best = q;
  return best;
}

export class FieldView {
  readonly el: HTMLElement;
  private readonly canvas: HTMLCanvasElement;
  private readonly bar: HTMLCanvasElement;
  private readonly barTop: HTMLElement;
  private readonly info: HTMLElement;
  private readonly arrowsToggle: HTMLButtonElement;
  private readonly image: HTMLCanvasElement;
  private arrowsOn = false;
  private sent = '';
  private sentAt = -Infinity;
  private drawnOnce = false;
  /** What the canvas shows now (a redraw only when it changes). */
  private shown = '';
  /** The colour map the colour bar was painted in (painted afresh when the palette changes). */
  private barLut: Uint8ClampedArray | null = null;
  /** The square's place on the canvas in CSS px. */
  private box = { left: 0, top: 0, size: 1 };
  private drag: { k: number; dx: number; dy: number; pointer: number } | null = null;
  /** The press's tool (Move: a drag of the target). */
  private tool: FieldTool = 'move';
  /** The brush's radius in cells. */
  private brushCells = BRUSH_SIZES[1]!.cells;
  /** The stroke being painted: its keyframe, the strokes before it, and its own points. */
  private stroke: { k: number; pointer: number; before: TargetStroke[]; now: TargetStroke } | null = null;
  /** The brush's place in the unit square (the pointer's, or the keys'), or null when not shown. */
  private cursor: [number, number] | null = null;
  private readonly toolButtons = new Map<FieldTool, HTMLButtonElement>();
  private readonly clearButton: HTMLButtonElement;
  private readonly brushNote: HTMLElement;
  /** Target images per keyframe, by their scenario's keyframe (recomputed when it changes). */
  private outlines = new Map<string, number[]>();

  constructor(
    wrap: HTMLElement,
    private readonly store: AppStore,
    private readonly host: FieldViewHost,
  ) {
    const el = document.createElement('div');
    el.className = 'field-view';
    el.dataset.testid = 'field-view';
    const canvas = document.createElement('canvas');
    canvas.className = 'field-canvas';
    canvas.dataset.testid = 'field-canvas';
    canvas.tabIndex = 0;
    canvas.setAttribute('role', 'img');
    const side = document.createElement('div');
    side.className = 'field-side';
    const barBox = document.createElement('div');
    barBox.className = 'field-bar';
    this.barTop = document.createElement('span');
    this.barTop.dataset.testid = 'field-bar-max';
    const bar = document.createElement('canvas');
    bar.width = 1;
    bar.height = 256;
    bar.setAttribute('aria-hidden', 'true');
    const barBottom = document.createElement('span');
    barBottom.textContent = '0';
    const barLabel = document.createElement('span');
    barLabel.className = 'field-bar-label';
    barLabel.textContent = 'density ρ';
    barBox.append(this.barTop, bar, barBottom, barLabel);
    const arrows = document.createElement('button');
    arrows.type = 'button';
    arrows.dataset.testid = 'field-arrows';
    arrows.textContent = 'Wind arrows';
    arrows.setAttribute('aria-pressed', 'false');
    arrows.title = 'Show the wind that steers the shown step (the controls), thinned to a 16 × 16 lattice';
    arrows.addEventListener('click', () => {
      this.arrowsOn = !this.arrowsOn;
      arrows.setAttribute('aria-pressed', String(this.arrowsOn));
      this.shown = '';
      host.request();
    });
    // The keyframes' misses and the cost are the readout's lines (its card, beside the other numbers
    // of the current iterate): the side keeps only the tools, so it fits its card in any language.
    this.info = document.getElementById('readout-field') ?? document.createElement('p');
    // The tools: Move, Paint, Erase (one pressed), the brush's size, Clear painting, and a note.
    const tools = document.createElement('div');
    tools.className = 'field-tools';
    tools.setAttribute('role', 'group');
    tools.setAttribute('aria-label', 'What a press on the image does');
    const toolInfo: [FieldTool, string, string][] = [
      ['move', 'Move', 'Drag the target (arrow keys move it)'],
      [
        'paint',
        'Paint',
        'Paint the selected target with the brush (arrow keys move the brush, Space paints)',
      ],
      [
        'erase',
        'Erase',
        'Erase from the selected target with the brush (arrow keys move the brush, Space erases)',
      ],
    ];
    for (const [tool, label, title] of toolInfo) {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = label;
      b.title = title;
      b.dataset.testid = `field-tool-${tool}`;
      b.setAttribute('aria-pressed', String(tool === this.tool));
      b.addEventListener('click', () => this.chooseTool(tool));
      this.toolButtons.set(tool, b);
      tools.append(b);
    }
    const sizeLabel = document.createElement('label');
    sizeLabel.className = 'field-brush-size';
    sizeLabel.textContent = 'Brush ';
    const size = document.createElement('select');
    size.dataset.testid = 'field-brush-size';
    for (const b of BRUSH_SIZES) {
      const o = document.createElement('option');
      o.value = String(b.cells);
      o.textContent = b.label;
      o.selected = b.cells === this.brushCells;
      size.append(o);
    }
    size.addEventListener('change', () => {
      this.brushCells = Number(size.value);
      this.shown = '';
      host.request();
    });
    sizeLabel.append(size);
    const clear = document.createElement('button');
    clear.type = 'button';
    clear.dataset.testid = 'field-clear-paint';
    clear.textContent = 'Clear painting';
    clear.title = "Remove the brush strokes from the selected keyframe's target (Undo brings them back)";
    clear.addEventListener('click', () => this.clearPainting());
    this.brushNote = document.createElement('p');
    this.brushNote.className = 'field-brush-note';
    this.brushNote.dataset.testid = 'field-brush-note';
    this.brushNote.setAttribute('role', 'status');
    side.append(barBox, tools, sizeLabel, clear, this.brushNote, arrows);
    this.clearButton = clear;
    canvas.dataset.tool = this.tool;
    el.append(canvas, side);
    wrap.append(el);
    this.el = el;
    this.canvas = canvas;
    this.bar = bar;
    this.arrowsToggle = arrows;
    this.image = document.createElement('canvas');
    this.paintBar();
    new ResizeObserver(() => {
      this.shown = '';
      host.request();
    }).observe(el);
    this.wireInput();
  }

  /** Whether the shown frame is a field's (this view then replaces the chart). */
  get active(): boolean {
    return this.store.shownFrame?.layout.field !== undefined;
  }

  draw(now: number): void {
    const s = this.store;
    const frame = s.shownFrame;
    const field = frame?.field;
    const on = field !== undefined;
    const root = document.documentElement;
    if (on !== (root.dataset.field === '1')) {
      if (on) root.dataset.field = '1';
      else delete root.dataset.field;
      this.shown = '';
    }
    if (!on || !frame) return;
    const sc = s.scenario;
    const step = shownTimestep(s.timeStep, sc.steps, sc.keyframes);
    this.sendRequest(now, step, field);
    const key = `${frame.runId}:${frame.frameId}:${frame.iteration}:${step}:${this.arrowsOn}:${JSON.stringify(sc.keyframes)}:${this.canvas.clientWidth}x${this.canvas.clientHeight}:${s.recall?.iteration ?? ''}:${this.tool}:${this.brushCells}:${this.cursor?.join(',') ?? ''}:${palette()}`;
    if (key === this.shown) return;
    this.shown = key;
    this.paint(field, step);
    this.drawInfo(field, step);
    this.drawTools();
    if (!this.drawnOnce) {
      this.drawnOnce = true;
      this.host.firstDrawn();
    }
  }

  /** Asks the worker for the steps drawn when they change (and again when a frame lacks them). */
  private sendRequest(now: number, step: number, field: FieldFrame): void {
    const s = this.store;
    const steps = s.timePlay ? ('all' as const) : [step, ...s.scenario.keyframes.map((k) => k.step)];
    const request: FieldRequest = {
      steps,
      arrowStep: this.arrowsOn ? Math.min(step, Math.max(0, s.scenario.steps - 1)) : null,
    };
    const json = JSON.stringify(request);
    const missing = !field.steps.includes(step) && now - this.sentAt > 1000;
    if (json === this.sent && !missing) return;
    this.sent = json;
    this.sentAt = now;
    this.host.send(request);
  }

  /** The colour bar: the colour map bottom (0) to top (255), in the palette it was painted in. */
  private paintBar(): void {
    const lut = fieldColourMap();
    this.barLut = lut;
    const barCtx = this.bar.getContext('2d')!;
    const barImg = barCtx.createImageData(1, 256);
    for (let v = 0; v < 256; v++)
      for (let c = 0; c < 4; c++) barImg.data[4 * (255 - v) + c] = lut[4 * v + c]!;
    barCtx.putImageData(barImg, 0, 0);
  }

  private paint(field: FieldFrame, step: number): void {
    const COLOUR_MAP = fieldColourMap();
    if (this.barLut !== COLOUR_MAP) this.paintBar();
    const canvas = this.canvas;
    const dpr = window.devicePixelRatio || 1;
    const cw = canvas.clientWidth,
      ch = canvas.clientHeight;
    if (cw === 0 || ch === 0) return;
    if (canvas.width !== Math.round(cw * dpr) || canvas.height !== Math.round(ch * dpr)) {
      canvas.width = Math.round(cw * dpr);
      canvas.height = Math.round(ch * dpr);
    }
    const size = Math.min(cw, ch);
    const left = (cw - size) / 2,
      top = (ch - size) / 2;
    this.box = { left, top, size };
    const ctx = canvas.getContext('2d')!;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, cw, ch);
    // The density: one pixel per cell, row 0 at the bottom, scaled up smoothly.
    const n = field.side;
    const img = this.image;
    if (img.width !== n) {
      img.width = n;
      img.height = n;
    }
    const ictx = img.getContext('2d')!;
    const data = ictx.createImageData(n, n);
    const q = carriedIndex(field, step);
    const o = q * n * n;
    for (let j = 0; j < n; j++)
      for (let i = 0; i < n; i++) {
        const v = field.cells[o + j * n + i]!;
        const p = 4 * ((n - 1 - j) * n + i);
        data.data[p] = COLOUR_MAP[4 * v]!;
        data.data[p + 1] = COLOUR_MAP[4 * v + 1]!;
        data.data[p + 2] = COLOUR_MAP[4 * v + 2]!;
        data.data[p + 3] = 255;
      }
    ictx.putImageData(data, 0, 0);
    ctx.imageSmoothingEnabled = true;
    ctx.drawImage(img, left, top, size, size);
    const X = (x: number): number => left + x * size;
    const Y = (y: number): number => top + (1 - y) * size;
    // The targets of the keyframes at the shown step (all of them, dashed, when none is there).
    const keyframes = this.store.scenario.keyframes;
    const here = keyframes.some((k) => k.step === step);
    ctx.lineJoin = 'round';
    keyframes.forEach((k, i) => {
      const segs = this.outline(i, n);
      ctx.lineWidth = Math.max(2, size / 200);
      ctx.setLineDash(here && k.step !== step ? [6, 6] : here ? [] : [6, 6]);
      ctx.globalAlpha = !here || k.step === step ? 1 : 0.5;
      ctx.beginPath();
      for (let s = 0; s < segs.length; s += 4) {
        ctx.moveTo(X(segs[s]!), Y(segs[s + 1]!));
        ctx.lineTo(X(segs[s + 2]!), Y(segs[s + 3]!));
      }
      // High contrast: a dark casing under the light outline, seen on every colour of the map.
      if (FIELD_OUTLINE.casing) {
        const width = ctx.lineWidth;
        ctx.strokeStyle = FIELD_OUTLINE.casing;
        ctx.lineWidth = width + 3;
        ctx.stroke();
        ctx.lineWidth = width;
      }
      ctx.strokeStyle = FIELD_OUTLINE.color;
      ctx.stroke();
    });
    ctx.setLineDash([]);
    ctx.globalAlpha = 1;
    // The brush: a circle of its radius where it would paint (white ring on a dark one: any colour).
    if (this.tool !== 'move' && this.cursor) {
      const r = (this.brushCells / n) * size;
      for (const [colour, width] of [
        ['#000', 4],
        [this.tool === 'paint' ? '#fff' : '#fca5a5', 2],
      ] as const) {
        ctx.strokeStyle = colour;
        ctx.lineWidth = width;
        ctx.setLineDash(this.tool === 'erase' ? [4, 3] : []);
        ctx.beginPath();
        ctx.arc(X(this.cursor[0]), Y(this.cursor[1]), r, 0, 2 * Math.PI);
        ctx.stroke();
      }
      ctx.setLineDash([]);
    }
    // The wind, thinned: arrows scaled so the longest is one lattice cell.
    if (this.arrowsOn && field.arrows.length > 0) {
      const m = field.arrowSide;
      let big = 0;
      for (let a = 0; a < field.arrows.length; a += 2)
        big = Math.max(big, Math.hypot(field.arrows[a]!, field.arrows[a + 1]!));
      if (big > 0) {
        const cell = size / m;
        const k = (0.9 * cell) / big;
        ctx.strokeStyle = '#e6fffa';
        ctx.fillStyle = '#e6fffa';
        ctx.lineWidth = Math.max(1.5, size / 400);
        ctx.beginPath();
        for (let J = 0; J < m; J++)
          for (let I = 0; I < m; I++) {
            const ax = field.arrows[2 * (J * m + I)]!,
              ay = field.arrows[2 * (J * m + I) + 1]!;
            const len = Math.hypot(ax, ay) * k;
            if (len < 1) continue;
            const cx = left + (I + 0.5) * cell,
              cy = top + size - (J + 0.5) * cell;
            const ux = (ax * k) / len,
              uy = (-ay * k) / len;
            const x1 = cx + (ux * len) / 2,
              y1 = cy + (uy * len) / 2;
            ctx.moveTo(cx - (ux * len) / 2, cy - (uy * len) / 2);
            ctx.lineTo(x1, y1);
            const head = Math.min(len / 3, cell / 4);
            ctx.moveTo(x1, y1);
            ctx.lineTo(x1 - head * (ux + 0.5 * uy), y1 - head * (uy - 0.5 * ux));
            ctx.moveTo(x1, y1);
            ctx.lineTo(x1 - head * (ux - 0.5 * uy), y1 - head * (uy + 0.5 * ux));
          }
        ctx.stroke();
      }
    }
    this.barTop.textContent = formatNumber(field.max, 3);
    this.canvas.setAttribute(
      'aria-label',
      `${systemById(this.store.scenario.system)?.title ?? 'The'} density at step ${step} of ${this.store.scenario.steps} on the ${n} × ${n} grid, the targets outlined; ${
        this.tool === 'move'
          ? 'press and drag, or use the arrow keys, to move the selected target'
          : `press and drag to ${this.tool} the selected target, or move the brush with the arrow keys and press Space to ${this.tool}`
      }`,
    );
  }

  /** The outline of keyframe k's target (cached per keyframe and grid size). */
  private outline(k: number, n: number): number[] {
    const s = this.store.scenario;
    const key = s.keyframes[k]!;
    const system = systemById(s.system);
    if (!system?.targetImage) return [];
    const id = `${n}:${JSON.stringify(s.params)}:${JSON.stringify(key)}`;
    let segs = this.outlines.get(id);
    if (!segs) {
      segs = outlineSegments(system.targetImage(new Float64Array(n * n), n, key, s.params), n, 0.5);
      if (this.outlines.size > 64) this.outlines.clear();
      this.outlines.set(id, segs);
    }
    return segs;
  }

  private drawInfo(field: FieldFrame, _step: number): void {
    const s = this.store;
    const f = s.shownFrame!;
    const parts: string[] = [];
    s.scenario.keyframes.forEach((k, i) => {
      const r = f.keyframes[i];
      if (r && !s.frameSuperseded)
        parts.push(`Keyframe ${i + 1} (step ${k.step}): RMS miss ${formatNumber(r.positionError, 3)}`);
    });
    const controls = f.thinnedControls?.count ?? f.controls.length;
    parts.push(`${formatCount(controls)} controls`);
    parts.push(`${formatNumber(f.evaluationMs, 3)} ms per value + gradient (adjoint)`);
    // Line by line in the page's language (the lines keep their breaks).
    const text = parts.map((p) => tr(p)).join('\n');
    if (this.info.textContent !== text) this.info.textContent = text;
    void field;
  }

  // ----- The brush --------------------------------------------------------------------------------

  private chooseTool(tool: FieldTool): void {
    this.tool = tool;
    for (const [t, b] of this.toolButtons) b.setAttribute('aria-pressed', String(t === tool));
    this.canvas.dataset.tool = tool;
    this.note('');
    // The keys' brush starts on the target it paints.
    const key = this.store.scenario.keyframes[this.paintIndex()];
    if (tool !== 'move' && !this.cursor && key) this.cursor = [key.position[0], key.position[1]];
    this.shown = '';
    this.host.request();
  }

  /** The keyframe the brush paints: the selected one. */
  private paintIndex(): number {
    return Math.min(this.store.selectedKeyframe, this.store.scenario.keyframes.length - 1);
  }

  private note(text: string): void {
    if (this.brushNote.textContent !== text) this.brushNote.textContent = text;
  }

  /**
   * A press of the brush at (x, y): a new stroke on the selected keyframe's target, one undo step
   * until endStroke. False (with the note saying why) when the target holds all the strokes or
   * points it may.
   */
  private beginStroke(x: number, y: number, pointer: number): boolean {
    const k = this.paintIndex();
    const key = this.store.scenario.keyframes[k];
    if (!key) return false;
    const before = key.strokes ?? [];
    if (before.length >= LIMITS.maxStrokes || strokePoints(before) >= LIMITS.maxStrokePoints) {
      this.note(
        before.length >= LIMITS.maxStrokes
          ? `This target holds ${LIMITS.maxStrokes} strokes, the most it may: undo some, or clear the painting.`
          : `This target holds ${formatCount(LIMITS.maxStrokePoints)} brush points, the most it may: undo some strokes, or clear the painting.`,
      );
      return false;
    }
    const n = this.store.shownFrame?.field?.side ?? 64;
    const now: TargetStroke = {
      mode: this.tool === 'erase' ? 'erase' : 'paint',
      radius: round4(this.brushCells / n),
      points: [],
    };
    addStrokePoint(now.points, x - key.position[0], y - key.position[1], 0);
    this.stroke = { k, pointer, before, now };
    this.note('');
    this.host.dragStart(k);
    this.sendStroke();
    return true;
  }

  /** The brush moved to (x, y) while pressed: the stroke goes on (a point per half radius). */
  private extendStroke(x: number, y: number): void {
    const st = this.stroke!;
    const key = this.store.scenario.keyframes[st.k];
    if (!key) return;
    if (strokePoints(st.before) + st.now.points.length / 2 >= LIMITS.maxStrokePoints) {
      this.note(
        `A target may hold ${formatCount(LIMITS.maxStrokePoints)} brush points: the stroke ends here.`,
      );
      return;
    }
    const dx = x - key.position[0],
      dy = y - key.position[1];
    if (addStrokePoint(st.now.points, dx, dy, st.now.radius / 2)) this.sendStroke();
  }

  private sendStroke(): void {
    const st = this.stroke!;
    this.apply(st.k, [...st.before, { ...st.now, points: [...st.now.points] }]);
  }

  /**
   * Runs the scenario whose keyframe k has `strokes` (none: the shape alone). The system's check
   * comes first: strokes it refuses change nothing, and its message is the note.
   */
  private apply(k: number, strokes: TargetStroke[]): void {
    const next = cloneScenario(this.store.scenario);
    const key = next.keyframes[k];
    if (!key) return;
    if (strokes.length > 0) key.strokes = strokes;
    else delete key.strokes;
    const bad = strokes.length > 0 ? systemById(next.system)?.strokesProblem?.(strokes) : null;
    if (bad) {
      this.note(`The brush: strokes${bad.path} ${bad.message}.`);
      return;
    }
    this.host.paint(next);
  }

  private endStroke(): void {
    if (!this.stroke) return;
    this.stroke = null;
    this.host.dragEnd();
  }

  /** Clear painting: the selected target without strokes, one undo step. */
  private clearPainting(): void {
    const k = this.paintIndex();
    if (!this.store.scenario.keyframes[k]?.strokes?.length) return;
    this.host.dragStart(k);
    this.apply(k, []);
    this.host.dragEnd();
    this.note('');
  }

  /** The tools' state: Clear painting only when the selected target has strokes. */
  private drawTools(): void {
    const strokes = this.store.scenario.keyframes[this.paintIndex()]?.strokes?.length ?? 0;
    this.clearButton.disabled = strokes === 0;
  }

  /** A point of the canvas (CSS px from its corner) in the unit square. */
  private toUnit(px: number, py: number): [number, number] {
    const b = this.box;
    return [(px - b.left) / b.size, 1 - (py - b.top) / b.size];
  }

  /** The keyframe whose target is nearest to (x, y), unpinned ones only; -1 when none. */
  private nearest(x: number, y: number): number {
    let best = -1,
      bestD = Infinity;
    this.store.scenario.keyframes.forEach((k, i) => {
      if (k.pinned === true) return;
      const d = Math.hypot(k.position[0] - x, k.position[1] - y);
      if (d < bestD) {
        bestD = d;
        best = i;
      }
    });
    return best;
  }

  /**
   * The brush's keys on the focused image: the arrows move it by a cell (Shift: five), Space or
   * Enter paints (erases) one dab there as a stroke of its own. True when the key was the brush's.
   */
  private brushKey(e: KeyboardEvent): boolean {
    const dir: Record<string, [number, number]> = {
      ArrowLeft: [-1, 0],
      ArrowRight: [1, 0],
      ArrowUp: [0, 1],
      ArrowDown: [0, -1],
    };
    const key = this.store.scenario.keyframes[this.paintIndex()];
    const at = this.cursor ?? (key ? [key.position[0], key.position[1]] : [0.5, 0.5]);
    const v = dir[e.key];
    if (v) {
      const n = this.store.shownFrame?.field?.side ?? 64;
      const h = (NUDGE_CELLS * (e.shiftKey ? 5 : 1)) / n;
      const clamp = (t: number): number => Math.min(1, Math.max(0, round4(t)));
      this.cursor = [clamp(at[0] + v[0] * h), clamp(at[1] + v[1] * h)];
      this.host.request();
      return true;
    }
    if (e.key !== ' ' && e.key !== 'Enter') return false;
    if (e.repeat) return true;
    this.cursor = [at[0], at[1]];
    if (this.beginStroke(at[0], at[1], -1)) this.endStroke();
    this.host.request();
    return true;
  }

  private wireInput(): void {
    const c = this.canvas;
    const clamp = (v: number): number => Math.min(1, Math.max(0, v));
    c.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      const r = c.getBoundingClientRect();
      const [x, y] = this.toUnit(e.clientX - r.left, e.clientY - r.top);
      if (x < 0 || x > 1 || y < 0 || y > 1) return;
      if (this.tool !== 'move') {
        e.preventDefault();
        c.focus();
        this.cursor = [x, y];
        if (this.beginStroke(x, y, e.pointerId)) c.setPointerCapture(e.pointerId);
        this.host.request();
        return;
      }
      const k = this.nearest(x, y);
      if (k < 0) return;
      e.preventDefault();
      c.focus();
      c.setPointerCapture(e.pointerId);
      const key = this.store.scenario.keyframes[k]!;
      this.drag = { k, dx: key.position[0] - x, dy: key.position[1] - y, pointer: e.pointerId };
      this.host.dragStart(k);
    });
    c.addEventListener('pointermove', (e) => {
      if (this.tool !== 'move') {
        const r = c.getBoundingClientRect();
        const [x, y] = this.toUnit(e.clientX - r.left, e.clientY - r.top);
        this.cursor = [clamp(x), clamp(y)];
        if (this.stroke && e.pointerId === this.stroke.pointer) this.extendStroke(clamp(x), clamp(y));
        this.host.request();
        return;
      }
      const d = this.drag;
      if (!d || e.pointerId !== d.pointer) return;
      const r = c.getBoundingClientRect();
      const [x, y] = this.toUnit(e.clientX - r.left, e.clientY - r.top);
      this.host.dragMove(d.k, clamp(x + d.dx), clamp(y + d.dy), e.timeStamp);
    });
    const end = (e: PointerEvent): void => {
      if (this.stroke && e.pointerId === this.stroke.pointer) this.endStroke();
      const d = this.drag;
      if (!d || e.pointerId !== d.pointer) return;
      this.drag = null;
      this.host.dragEnd();
    };
    c.addEventListener('pointerup', end);
    c.addEventListener('pointercancel', end);
    c.addEventListener('pointerleave', () => {
      if (this.stroke || this.tool === 'move') return;
      this.cursor = null;
      this.host.request();
    });
    c.addEventListener('keydown', (e) => {
      if (this.tool !== 'move' && this.brushKey(e)) e.preventDefault();
    });
    c.addEventListener('keydown', (e) => {
      if (e.defaultPrevented || this.tool !== 'move') return;
      const dir: Record<string, [number, number]> = {
        ArrowLeft: [-1, 0],
        ArrowRight: [1, 0],
        ArrowUp: [0, 1],
        ArrowDown: [0, -1],
      };
      const v = dir[e.key];
      if (!v) return;
      const s = this.store.scenario;
      const k = Math.min(this.store.selectedKeyframe, s.keyframes.length - 1);
      const key = s.keyframes[k];
      if (!key || key.pinned === true) return;
      e.preventDefault();
      const n = this.store.shownFrame?.field?.side ?? 64;
      const h = (NUDGE_CELLS * (e.shiftKey ? 5 : 1)) / n;
      const round = (t: number): number => Number(clamp(t).toFixed(6));
      this.host.nudge(k, round(key.position[0] + v[0] * h), round(key.position[1] + v[1] * h));
    });
  }
}
