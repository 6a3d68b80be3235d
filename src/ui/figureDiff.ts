/**
 * The cheapest Plotly call that turns the figure on screen into the next one. A full `Plotly.react`
 * re-derives every trace and the axes; when only some traces' data changed (a new iterate: the arc,
 * its residual, the velocity arrow) and the layout did not (axis ranges frozen while a target is
 * dragged), `Plotly.restyle` of those traces alone is enough, and when nothing changed no call is
 * needed at all. Pure (no DOM, no Plotly), so Node tests check the decisions.
 *
 * Traces are matched by position and must keep their `name` and `type` (the chart's trace registry:
 * a chart builds its traces in a fixed order of names, so another chart's additions slot in). A trace
 * may be restyled when only attributes holding arrays or plain values changed (x, y, text, customdata,
 * hovertemplate, opacity…); a changed nested object (marker, line, textfont), a changed set of
 * attributes, a changed trace list or a changed layout needs the full react.
 */

/** A trace as the charts build it: attribute name to value (Plotly's `Data`, loosely). */
export type TraceLike = Readonly<Record<string, unknown>>;

export type FigurePlan =
  | { kind: 'none' }
  | { kind: 'react' }
  /** Plotly.restyle(gd, update, indices): update[attr][j] is the new value for trace indices[j]. */
  | { kind: 'restyle'; indices: number[]; update: Record<string, unknown[]> };

/** Whether two attribute values are the same: the same reference, equal primitives, or equal arrays of primitives. */
function sameValue(a: unknown, b: unknown): boolean {
  if (a === b) return true;
  if (Array.isArray(a) && Array.isArray(b)) {
    if (a.length !== b.length) return false;
    for (let i = 0; i < a.length; i++) {
      const x: unknown = a[i];
      const y: unknown = b[i];
      if (x === y || (Number.isNaN(x) && Number.isNaN(y))) continue;
      if (typeof x === 'object' && x !== null) {
        if (JSON.stringify(x) !== JSON.stringify(y)) return false;
        continue;
      }
      return false;
    }
    return true;
  }
  if (typeof a === 'object' && a !== null && typeof b === 'object' && b !== null)
    return JSON.stringify(a) === JSON.stringify(b);
  return false;
}

/** A trace's own attributes: not Plotly's additions to the object it was given (uid, _private). */
const ownKeys = (t: TraceLike): string[] => Object.keys(t).filter((k) => k !== 'uid' && !k.startsWith('_'));

/** Values restyle can replace as a whole: arrays and primitives (a nested object would merge oddly). */
const restylable = (v: unknown): boolean => Array.isArray(v) || v === null || typeof v !== 'object';

/**
 * The plan from the drawn figure (`before`, null before the first draw) to the next (`after`).
 * `layoutChanged` says whether the layout differs (the caller compares its own layout key).
 */
export function planFigureUpdate(
  before: readonly TraceLike[] | null,
  after: readonly TraceLike[],
  layoutChanged: boolean,
): FigurePlan {
  if (before === null || layoutChanged || before.length !== after.length) return { kind: 'react' };
  const indices: number[] = [];
  const changedAttrs = new Set<string>();
  for (let i = 0; i < after.length; i++) {
    const a = before[i]!;
    const b = after[i]!;
    if (a === b) continue;
    if (a.name !== b.name || a.type !== b.type) return { kind: 'react' };
    const keysA = ownKeys(a);
    const keysB = ownKeys(b);
    if (keysA.length !== keysB.length) return { kind: 'react' };
    let changed = false;
    for (const k of keysB) {
      if (!(k in a)) return { kind: 'react' };
      if (sameValue(a[k], b[k])) continue;
      if (!restylable(a[k]) || !restylable(b[k])) return { kind: 'react' };
      changedAttrs.add(k);
      changed = true;
    }
    if (changed) indices.push(i);
  }
  if (indices.length === 0) return { kind: 'none' };
  const update: Record<string, unknown[]> = {};
  // Every changed attribute is given for every restyled trace (unchanged ones get their own value
  // again), so one restyle call does it all.
  for (const k of changedAttrs) update[k] = indices.map((i) => after[i]![k]);
  return { kind: 'restyle', indices, update };
}
