/**
 * What a frame carries of a field system (a Model with `field`, the smoke): the cells at the steps
 * the page draws, as bytes, and the thinned wind arrows of one step, instead of the whole trajectory
 * (12,416 numbers per state at n = 64: 6 MB for 61 states). The page says which steps it draws
 * (the `field` message: the time slider's step and the keyframes' steps, or every step while the
 * motion plays); at n = 64 a frame then holds 4,096 bytes per step drawn and 16 m² bytes of arrows.
 */
import type { Problem } from '../core/index.ts';
import type { FieldView } from '../core/system.ts';
import type { FieldFrame, FieldRequest, StateLayout } from './protocol.ts';

/** Arrows per side of the thinned wind field (m): 16 × 16 arrows at most, fewer on a coarser grid. */
export const ARROWS_PER_SIDE = 16;

/** The page's request before it has sent one: the last step, no arrows. */
export const DEFAULT_FIELD_REQUEST: FieldRequest = { steps: [], arrowStep: null };

/** The steps a frame carries: the requested ones in 0..N, ascending, always including N. */
export function fieldSteps(request: FieldRequest, steps: number): Int32Array {
  if (request.steps === 'all') return Int32Array.from({ length: steps + 1 }, (_, i) => i);
  const set = new Set<number>([steps]);
  for (const s of request.steps) if (Number.isInteger(s) && s >= 0 && s <= steps) set.add(s);
  return Int32Array.from([...set].sort((a, b) => a - b));
}

/** The field frame of the trajectory in p.x (the caller simulated the iterate). */
export function fieldFrame(p: Problem, field: FieldView, request: FieldRequest): FieldFrame {
  const nx = p.model.nx;
  const side = field.side;
  const cells = side * side;
  const states = p.steps + 1;
  let max = 1e-12;
  for (let i = 0; i < states; i++) {
    const o = nx * i + field.offset;
    for (let c = 0; c < cells; c++) {
      const v = p.x[o + c]!;
      if (v > max) max = v; // NaN and -∞ never win; +∞ is the overflow the frame must still carry
    }
  }
  if (!Number.isFinite(max)) max = Number.MAX_VALUE;
  const steps = fieldSteps(request, p.steps);
  const out = new Uint8Array(steps.length * cells);
  const scale = 255 / max;
  for (let q = 0; q < steps.length; q++) {
    const o = nx * steps[q]! + field.offset;
    for (let c = 0; c < cells; c++) {
      const v = p.x[o + c]!;
      // NaN and negatives (semi-Lagrangian advection undershoots a little) as 0.
      out[q * cells + c] = v > 0 ? Math.min(255, Math.round(v * scale)) : 0;
    }
  }
  const m = Math.min(ARROWS_PER_SIDE, side);
  const at =
    typeof request.arrowStep === 'number' && Number.isFinite(request.arrowStep) ? request.arrowStep : null;
  const arrowStep = at === null ? -1 : Math.min(Math.max(0, Math.round(at)), Math.max(0, p.steps - 1));
  let arrows = new Float64Array(0);
  if (at !== null && p.steps > 0) {
    arrows = new Float64Array(2 * m * m);
    field.arrows(arrows, 0, m, p.x, p.inputs, p.inputOffset, p.inputStride, arrowStep);
    for (let j = 0; j < arrows.length; j++) if (!Number.isFinite(arrows[j])) arrows[j] = 0;
  }
  return { side, steps, cells: out, max, arrowStep, arrowSide: m, arrows };
}

/**
 * A field system's wire trajectory and layout: only the bodies' components of each state (the
 * chart's and the readout's reading of it), so the frame stays small; the cells come in `field`.
 */
export function fieldWire(p: Problem, field: FieldView): { trajectory: Float64Array; layout: StateLayout } {
  const bodies = p.model.bodies;
  const nx = p.model.nx;
  const k = 4 * bodies.length;
  const states = p.steps + 1;
  const trajectory = new Float64Array(states * k);
  for (let i = 0; i < states; i++)
    bodies.forEach((b, q) => {
      trajectory[i * k + 4 * q] = p.x[nx * i + b.x]!;
      trajectory[i * k + 4 * q + 1] = p.x[nx * i + b.y]!;
      trajectory[i * k + 4 * q + 2] = p.x[nx * i + b.vx]!;
      trajectory[i * k + 4 * q + 3] = p.x[nx * i + b.vy]!;
    });
  return {
    trajectory,
    layout: {
      nx: k,
      bodies: bodies.map((b, q) => ({ name: b.name, x: 4 * q, y: 4 * q + 1, vx: 4 * q + 2, vy: 4 * q + 3 })),
      defaultBody: p.model.defaultBody,
      field: { side: field.side },
    },
  };
}
