/**
 * The draggable, focusable targets: one button per keyframe laid over the main chart exactly where
 * Plotly draws its target marker. Pointer events with pointer capture give positions during the drag
 * (Plotly's editable shapes do not, see ../shared/TOOLCHAIN.md); the arrow keys nudge the focused target
 * (Shift for ten times further). Being real buttons, the targets are reachable with Tab, show a focus
 * ring and have a spoken label. This module turns input into events in data coordinates (m); the
 * controller decides what they do.
 */
import type { AppStore } from '../store.ts';
import { dataToPixel, pixelToData, plotGeometry } from '../plotlyAxes.ts';
import type { PlotGeometry } from '../plotlyAxes.ts';
import { NUDGE_FRACTION, NUDGE_SHIFT_FACTOR } from '../settings.ts';
import { formatNumber } from '../format.ts';

export interface TargetHandleEvents {
  dragStart(keyframe: number): void;
  /** `time` is the event's timestamp (performance.now() clock), for latency measurements. */
  dragMove(keyframe: number, x: number, y: number, time: number): void;
  dragEnd(keyframe: number): void;
  nudge(keyframe: number, x: number, y: number): void;
  select(keyframe: number): void;
}

/** The 1-2-5 number nearest above v (for tidy nudge steps and drag rounding). */
export function niceStep(v: number): number {
  if (!(v > 0) || !Number.isFinite(v)) return 1;
  const e = Math.pow(10, Math.floor(Math.log10(v)));
  const m = v / e;
  return (m <= 1 ? 1 : m <= 2 ? 2 : m <= 5 ? 5 : 10) * e;
}

/** v rounded to a multiple of `grid`, without binary noise (0.1 + 0.2 prints as 0.3). */
export function roundTo(v: number, grid: number): number {
  const decimals = Math.max(0, -Math.floor(Math.log10(grid)) + 1);
  return Number((Math.round(v / grid) * grid).toFixed(Math.min(decimals, 15)));
}

export class TargetHandles {
  private readonly overlay: HTMLElement;
  private readonly gd: HTMLElement;
  private readonly store: AppStore;
  private readonly events: TargetHandleEvents;
  private handles: HTMLButtonElement[] = [];
  private dragPointer: number | null = null;

  constructor(overlay: HTMLElement, gd: HTMLElement, store: AppStore, events: TargetHandleEvents) {
    this.overlay = overlay;
    this.gd = gd;
    this.store = store;
    this.events = events;
  }

  /** Focuses the selected keyframe's target (keyboard shortcut T). */
  focus(): void {
    this.handles[this.store.selectedKeyframe]?.focus();
  }

  /** Places the buttons over the targets; called after every chart draw and resize. */
  position(): void {
    const s = this.store.scenario;
    this.ensureCount(s.keyframes.length);
    const g = plotGeometry(this.gd);
    s.keyframes.forEach((k, i) => {
      const h = this.handles[i]!;
      const label = `Target of step ${k.step} at x ${formatNumber(k.position[0], 6)} m, y ${formatNumber(k.position[1], 6)} m. Drag it, or use the arrow keys (Shift moves further).`;
      if (h.getAttribute('aria-label') !== label) h.setAttribute('aria-label', label);
      h.classList.toggle('selected', i === this.store.selectedKeyframe);
      if (!g) {
        h.hidden = true;
        return;
      }
      const { px, py } = dataToPixel(g, k.position[0], k.position[1]);
      const inside =
        px >= g.left - 1 && px <= g.left + g.width + 1 && py >= g.top - 1 && py <= g.top + g.height + 1;
      // While dragging keep it visible even outside, so the pointer capture is not lost.
      h.hidden = !inside && this.dragPointer === null;
      h.style.transform = `translate(${px}px, ${py}px)`;
    });
  }

  private ensureCount(n: number): void {
    while (this.handles.length < n) {
      const i = this.handles.length;
      const h = document.createElement('button');
      h.type = 'button';
      h.className = 'target-handle';
      h.dataset.testid = i === 0 ? 'target-handle' : `target-handle-${i}`;
      h.dataset.keyframe = String(i);
      h.addEventListener('pointerdown', (e) => this.onPointerDown(e, i));
      h.addEventListener('pointermove', (e) => this.onPointerMove(e, i));
      h.addEventListener('pointerup', (e) => this.onPointerEnd(e, i));
      h.addEventListener('pointercancel', (e) => this.onPointerEnd(e, i));
      h.addEventListener('lostpointercapture', (e) => this.onPointerEnd(e, i));
      h.addEventListener('keydown', (e) => this.onKeyDown(e, i));
      h.addEventListener('focus', () => this.events.select(i));
      this.overlay.appendChild(h);
      this.handles.push(h);
    }
    while (this.handles.length > n) this.handles.pop()!.remove();
  }

  private geometry(): PlotGeometry | null {
    return plotGeometry(this.gd);
  }

  private dataAt(e: PointerEvent): { x: number; y: number } | null {
    const g = this.geometry();
    if (!g) return null;
    const r = this.gd.getBoundingClientRect();
    const p = pixelToData(g, e.clientX - r.left, e.clientY - r.top);
    // Round to a tenth of a pixel's worth of metres: tidy numbers in the fields, no visible snapping.
    const grid = niceStep((g.x1 - g.x0) / g.width / 10);
    return { x: roundTo(p.x, grid), y: roundTo(p.y, grid) };
  }

  private onPointerDown(e: PointerEvent, i: number): void {
    if (e.pointerType === 'mouse' && e.button !== 0) return;
    e.preventDefault();
    const h = this.handles[i]!;
    h.focus({ preventScroll: true });
    h.setPointerCapture(e.pointerId);
    this.dragPointer = e.pointerId;
    h.classList.add('dragging');
    this.events.dragStart(i);
  }

  private onPointerMove(e: PointerEvent, i: number): void {
    if (this.dragPointer !== e.pointerId) return;
    const p = this.dataAt(e);
    if (p) this.events.dragMove(i, p.x, p.y, e.timeStamp);
  }

  private onPointerEnd(e: PointerEvent, i: number): void {
    if (this.dragPointer !== e.pointerId) return;
    this.dragPointer = null;
    const h = this.handles[i]!;
    h.classList.remove('dragging');
    if (h.hasPointerCapture(e.pointerId)) h.releasePointerCapture(e.pointerId);
    this.events.dragEnd(i);
  }

  private onKeyDown(e: KeyboardEvent, i: number): void {
    const dirs: Record<string, [number, number]> = {
      ArrowLeft: [-1, 0],
      ArrowRight: [1, 0],
      ArrowUp: [0, 1],
      ArrowDown: [0, -1],
    };
    const d = dirs[e.key];
    if (!d) return;
    e.preventDefault();
    e.stopPropagation();
    const g = this.geometry();
    const extent = g ? g.x1 - g.x0 : 40;
    const base = niceStep(extent * NUDGE_FRACTION);
    const step = base * (e.shiftKey ? NUDGE_SHIFT_FACTOR : 1);
    const k = this.store.scenario.keyframes[i];
    if (!k) return;
    this.events.nudge(
      i,
      roundTo(k.position[0] + d[0] * step, base),
      roundTo(k.position[1] + d[1] * step, base),
    );
  }
}
