/**
 * The page's legend under the main chart (index.html `#chart-legend`): an entry for each kind of mark
 * the figure draws now, none for what it does not draw. A throw has no god-force arrows, a run
 * without pinned targets no squares, a point mass no chain, and a legend that names them anyway
 * teaches the room to look for what is not there. The entries are read from the traces the chart last
 * drew (their names, as the saved figure's legend reads them in mainChart.ts), not guessed from the
 * scenario, so the legend and the picture cannot disagree.
 */
import type { Data } from 'plotly.js-dist-min';

/** A legend entry (the `data-legend` of its `li`). */
export type LegendKey =
  'arc' | 'ghost' | 'target' | 'residual' | 'velocity' | 'forces' | 'pinned' | 'chain' | 'bounce';

/** The main chart's trace names (mainChart.ts, chainTraces.ts, sceneTraces.ts) and the entry each shows. */
const TRACE_KEYS: Readonly<Record<string, LegendKey>> = {
  arc: 'arc',
  target: 'target',
  residual: 'residual',
  velocity: 'velocity',
  forces: 'forces',
  chain: 'chain',
  bounces: 'bounce',
};

/** Whether a trace's coordinates hold a point to see (a trace of nulls or of nothing draws nothing). */
function hasPoint(xs: ArrayLike<unknown> | undefined): boolean {
  if (!xs) return false;
  for (let i = 0; i < xs.length; i++) {
    const v = xs[i];
    if (typeof v === 'number' && Number.isFinite(v)) return true;
  }
  return false;
}

/**
 * Whether a trace paints something: a point to see, and not one of the `placeholders` (names of
 * traces whose points paint nothing: mainChart.ts's empty ghost traces hold a zero-length line so
 * that later arcs can be moved in place). The page legend and the saved figure's legend both ask this.
 */
export function tracePaints(
  trace: { name?: string; x?: ArrayLike<unknown> },
  placeholders: ReadonlySet<string>,
): boolean {
  return !placeholders.has(trace.name ?? '') && hasPoint(trace.x);
}

/**
 * The entries a figure's traces call for: each named trace with a point to see. `pinned`: some
 * keyframe is pinned (its target is drawn as a square on the target trace, so its name cannot tell).
 * `placeholders`: as for tracePaints.
 */
export function legendKeys(
  data: readonly Data[],
  pinned: boolean,
  placeholders: ReadonlySet<string> = new Set(),
): Set<LegendKey> {
  const keys = new Set<LegendKey>();
  let iterations = false;
  for (const d of data) {
    const t = d as { name?: string; x?: ArrayLike<unknown>; visible?: unknown; legendgroup?: string };
    if (t.visible === false) continue;
    if (t.legendgroup === 'trajectories') {
      iterations ||= hasPoint(t.x);
      continue;
    }
    const name = t.name ?? '';
    const key = name.startsWith('ghosts ') ? 'ghost' : TRACE_KEYS[name];
    if (key !== undefined && !keys.has(key) && tracePaints(t, placeholders)) keys.add(key);
  }
  if (pinned && keys.has('target')) keys.add('pinned');
  // The Trajectories figure draws the earlier iterations in colours and names each in its own legend:
  // the faint ghosts under them are not what the room sees.
  if (iterations) keys.delete('ghost');
  return keys;
}

/** Shows the list's entries for `keys` and hides the others; writes only when the set changed. */
export class ChartLegend {
  private shown: string | null = null;

  constructor(private readonly list: HTMLElement) {}

  show(keys: ReadonlySet<LegendKey>): void {
    const id = [...keys].sort().join(' ');
    if (id === this.shown) return;
    this.shown = id;
    for (const li of this.list.querySelectorAll<HTMLElement>('[data-legend]'))
      li.hidden = !keys.has(li.dataset.legend as LegendKey);
    this.list.hidden = keys.size === 0;
  }
}
