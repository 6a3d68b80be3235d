/**
 * The draggable, focusable targets: one button per keyframe laid over the main chart exactly where
 * Plotly draws its target marker. Pointer events with pointer capture give positions during the drag
 * (Plotly's editable shapes do not, see ../shared/TOOLCHAIN.md); the arrow keys nudge the focused target
 * (Shift for ten times further). Being real buttons, the targets are reachable with Tab, show a focus
 * ring and have a spoken label. On the focused target Delete (or Backspace) removes its keyframe and P
 * pins or unpins it; a pinned target holds: it is neither dragged nor nudged.
 *
 * Pressing on any point of the arc (not on a target) grabs the arc there: the controller makes a
 * keyframe at that point's timestep (or hands back the unpinned one already there), its button is
 * created under the pointer and takes the pointer capture, and the drag goes on as a target drag. On
 * touch screens a press on the arc cancels the page's scrolling (a non-passive touchstart), elsewhere
 * on the chart the page scrolls as usual. This module turns input into events in data coordinates (m);
 * the controller decides what they do.
 *
 * On a system of several bodies (a rope) a press on any particle of a drawn chain (the time slider's
 * or a ghost chain) grabs that particle at that chain's timestep the same way (src/ui/chainHit.ts
 * finds the nearest point, arc or particle); a small ring marks the particle under the mouse.
 */
import type { AppStore } from '../store.ts';
import { dataToPixel, pixelToData, plotGeometry } from '../plotlyAxes.ts';
import type { PlotGeometry } from '../plotlyAxes.ts';
import {
  ARC_HIT_RADIUS_PX,
  ARC_HIT_RADIUS_TOUCH_PX,
  NUDGE_FRACTION,
  NUDGE_SHIFT_FACTOR,
} from '../settings.ts';
import { formatNumber } from '../format.ts';
import { chainStates, isChain } from '../bodyChain.ts';
import { pressTarget } from '../chainHit.ts';
import type { ChainHit } from '../chainHit.ts';
import { bodyInfoOf, bodyOfKeyframe, particleLabel } from '../keyframeBodies.ts';
import { arcBodies } from '../stateLayout.ts';

export interface TargetHandleEvents {
  dragStart(keyframe: number): void;
  /** `time` is the event's timestamp (performance.now() clock), for latency measurements. */
  dragMove(keyframe: number, x: number, y: number, time: number): void;
  /**
   * A pointer move (a drag, or the mouse over the chart) is waiting: the controller asks for an
   * animation frame and calls `flushDrag()` at its start (per-move work stays O(1) however fast the
   * pointer reports).
   */
  dragPending(): void;
  dragEnd(keyframe: number): void;
  nudge(keyframe: number, x: number, y: number): void;
  select(keyframe: number): void;
  /**
   * A press on the arc or on a chain's particle of body `body` at timestep `step`, at (x, y) in m:
   * returns the keyframe to drag from there (a new one, or the unpinned one already on that body at
   * that step), or null when none may be dragged.
   */
  arcPress(step: number, x: number, y: number, body: number): number | null;
  /** Delete / Backspace on a focused target. */
  remove(keyframe: number): void;
  /** P on a focused target. */
  togglePin(keyframe: number): void;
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
  /** The newest pointer position of the drag not yet handed on (client px, event time), or null. */
  private pendingMove: { keyframe: number; clientX: number; clientY: number; time: number } | null = null;
  /** The newest mouse position over the chart not yet judged for the arc's grab cursor, or null. */
  private pendingHover: { clientX: number; clientY: number } | null = null;
  /** The ring over the chain particle under the mouse (hidden when none). */
  private readonly hoverRing: HTMLElement;

  constructor(overlay: HTMLElement, gd: HTMLElement, store: AppStore, events: TargetHandleEvents) {
    this.overlay = overlay;
    this.gd = gd;
    this.store = store;
    this.events = events;
    this.hoverRing = document.createElement('div');
    this.hoverRing.className = 'chain-hover-ring';
    this.hoverRing.dataset.testid = 'chain-hover-ring';
    this.hoverRing.setAttribute('aria-hidden', 'true');
    this.hoverRing.hidden = true;
    overlay.appendChild(this.hoverRing);
    // Capture phase: seen before Plotly's own handlers on the plot's layers.
    gd.addEventListener('pointerdown', (e) => this.onArcPointerDown(e), { capture: true });
    // A grab cursor over the arc says it can be pressed and dragged (class on the overlay's parent).
    // Judged once per animation frame (flushDrag): the test reads the layout and scans every step
    // (100,001 of them at N = 100,000), too much for every move of a fast mouse.
    gd.addEventListener('pointermove', (e) => {
      if (e.pointerType !== 'mouse' || this.dragPointer !== null) return;
      const first = this.pendingHover === null;
      this.pendingHover = { clientX: e.clientX, clientY: e.clientY };
      if (first) this.events.dragPending();
    });
    gd.addEventListener('pointerleave', () => {
      overlay.parentElement?.classList.remove('arc-hover');
      this.hoverRing.hidden = true;
    });
    gd.addEventListener(
      'touchstart',
      (e) => {
        const t = e.touches[0];
        if (e.touches.length === 1 && t && this.hitAt(t.clientX, t.clientY, ARC_HIT_RADIUS_TOUCH_PX) !== null)
          e.preventDefault();
      },
      { passive: false, capture: true },
    );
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
    const info = bodyInfoOf(s);
    s.keyframes.forEach((k, i) => {
      const h = this.handles[i]!;
      const pinned = k.pinned === true;
      // On a rope the target names its particle: "Target of particle 7 of 16 at step 40".
      const of = info.count > 1 ? `${particleLabel(info, bodyOfKeyframe(s, k))} at step` : 'step';
      const label = pinned
        ? `Pinned target of ${of} ${k.step} at x ${formatNumber(k.position[0], 6)} m, y ${formatNumber(k.position[1], 6)} m. It holds; P unpins it, Delete removes it.`
        : `Target of ${of} ${k.step} at x ${formatNumber(k.position[0], 6)} m, y ${formatNumber(k.position[1], 6)} m. Drag it, or use the arrow keys (Shift moves further); P pins it, Delete removes it.`;
      if (h.getAttribute('aria-label') !== label) {
        h.setAttribute('aria-label', label);
        h.title = `${pinned ? 'Pinned target' : 'Target'} of ${of} ${k.step}: ${pinned ? 'P unpins it' : 'drag it, or arrow keys'}`;
      }
      h.classList.toggle('selected', i === this.store.selectedKeyframe);
      h.classList.toggle('pinned', pinned);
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

  private dataAt(e: { clientX: number; clientY: number }): { x: number; y: number } | null {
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
    if (this.store.scenario.keyframes[i]?.pinned === true) return; // it holds
    this.beginDrag(h, e.pointerId, i);
  }

  private beginDrag(h: HTMLButtonElement, pointerId: number, i: number): void {
    h.setPointerCapture(pointerId);
    this.dragPointer = pointerId;
    h.classList.add('dragging');
    this.events.dragStart(i);
  }

  /**
   * What a press at a page position grabs (chainHit.ts): the nearest point within `radius` px of the
   * arcs of the bodies the keyframes address (every step, not only the drawn markers) or of a drawn
   * chain's particles (the slider's chain and the ghosts, the states chainTraces.ts draws), or null.
   */
  private hitAt(clientX: number, clientY: number, radius: number): ChainHit | null {
    const frame = this.store.shownFrame;
    const g = this.geometry();
    if (!frame || !g) return null;
    const { trajectory: traj, layout } = frame;
    const r = this.gd.getBoundingClientRect();
    let states: number[] = [];
    if (isChain(layout)) {
      const c = chainStates(traj, layout, this.store.scenario, this.store.timeStep);
      states = [c.shown, ...c.ghosts];
    }
    const bodies = arcBodies(layout, this.store.scenario.keyframes);
    return pressTarget(frame, bodies, states, g, clientX - r.left, clientY - r.top, radius);
  }

  private onArcPointerDown(e: PointerEvent): void {
    if ((e.pointerType === 'mouse' && e.button !== 0) || this.dragPointer !== null) return;
    const touch = e.pointerType === 'touch' || e.pointerType === 'pen';
    const hit = this.hitAt(e.clientX, e.clientY, touch ? ARC_HIT_RADIUS_TOUCH_PX : ARC_HIT_RADIUS_PX);
    if (hit === null) return;
    const p = this.dataAt(e);
    if (!p) return;
    e.preventDefault();
    e.stopPropagation();
    this.hoverRing.hidden = true;
    const i = this.events.arcPress(hit.step, p.x, p.y, hit.body);
    if (i === null) return;
    this.position(); // creates the new keyframe's button, under the pointer
    const h = this.handles[i];
    if (!h) return;
    h.hidden = false;
    h.focus({ preventScroll: true });
    this.beginDrag(h, e.pointerId, i);
  }

  /**
   * A drag move only notes where the pointer is (a storm of 1,000 moves a second then costs nothing);
   * the move is handed on once per animation frame by flushDrag, with the newest position.
   */
  private onPointerMove(e: PointerEvent, i: number): void {
    if (this.dragPointer !== e.pointerId) return;
    const first = this.pendingMove === null;
    this.pendingMove = { keyframe: i, clientX: e.clientX, clientY: e.clientY, time: e.timeStamp };
    if (first) this.events.dragPending();
  }

  /** Hands on the newest pending drag move and judges the newest hover position (called at the start
   * of an animation frame; the drag move also on release). */
  flushDrag(): void {
    const hover = this.pendingHover;
    if (hover !== null) {
      this.pendingHover = null;
      const hit =
        this.dragPointer === null ? this.hitAt(hover.clientX, hover.clientY, ARC_HIT_RADIUS_PX) : null;
      this.overlay.parentElement?.classList.toggle('arc-hover', hit !== null);
      this.showHoverRing(hit);
    }
    const m = this.pendingMove;
    if (m === null) return;
    this.pendingMove = null;
    const p = this.dataAt(m);
    if (p) this.events.dragMove(m.keyframe, p.x, p.y, m.time);
  }

  /** The ring over a hovered chain particle (what a press would grab); hidden for the arc or nothing. */
  private showHoverRing(hit: ChainHit | null): void {
    const g = hit?.kind === 'chain' ? this.geometry() : null;
    if (!hit || !g) {
      if (!this.hoverRing.hidden) this.hoverRing.hidden = true;
      return;
    }
    const { px, py } = dataToPixel(g, hit.x, hit.y);
    this.hoverRing.style.transform = `translate(${px}px, ${py}px)`;
    this.hoverRing.hidden = false;
  }

  private onPointerEnd(e: PointerEvent, i: number): void {
    if (this.dragPointer !== e.pointerId) return;
    this.flushDrag();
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
    if (e.key === 'Delete' || e.key === 'Backspace') {
      e.preventDefault();
      e.stopPropagation();
      this.events.remove(i);
      // The button of a removed last keyframe is gone: keep the keyboard on the targets.
      const left = this.handles[Math.min(i, this.handles.length - 1)];
      if (left && document.activeElement !== left) left.focus({ preventScroll: true });
      return;
    }
    if ((e.key === 'p' || e.key === 'P') && !e.ctrlKey && !e.metaKey && !e.altKey) {
      e.preventDefault();
      e.stopPropagation();
      this.events.togglePin(i);
      return;
    }
    const d = dirs[e.key];
    if (!d) return;
    e.preventDefault();
    e.stopPropagation();
    if (this.store.scenario.keyframes[i]?.pinned === true) return; // it holds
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
