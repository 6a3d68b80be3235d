/**
 * The main chart's traces for a system of many bodies (a rope): the chain of every body at the
 * timestep the time slider shows (trace `chain`, the first body a square: the held or pinned end) and
 * faint chains at a few other timesteps (trace `chain-ghosts`, one trace split by gaps). Each body's
 * arc over time, the trail of the particle under a keyframe, is the chart's own `arc` trace. Nothing
 * is added for a single body (the point mass), so its figure is unchanged.
 */
import type { Data } from 'plotly.js-dist-min';
import type { AppStore } from '../store.ts';
import { chainAt, chainStates, isChain } from '../bodyChain.ts';
import { drawable } from '../view.ts';
import { COLORS } from '../theme.ts';

export function addChainTraces(data: Data[], store: AppStore): void {
  const frame = store.shownFrame;
  if (!frame || !isChain(frame.layout)) return;
  // The same states a press is tested against (chainHit.ts): what is drawn can be grabbed.
  const { shown: step, ghosts } = chainStates(frame.trajectory, frame.layout, store.scenario, store.timeStep);
  const gx: (number | null)[] = [];
  const gy: (number | null)[] = [];
  for (const i of ghosts) {
    const c = chainAt(frame.trajectory, frame.layout, i);
    for (let b = 0; b < c.x.length; b++) {
      gx.push(drawable(c.x[b]!) ? c.x[b]! : null);
      gy.push(drawable(c.y[b]!) ? c.y[b]! : null);
    }
    gx.push(null);
    gy.push(null);
  }
  data.push({
    type: 'scatter',
    mode: 'lines',
    name: 'chain-ghosts',
    x: gx,
    y: gy,
    line: { color: COLORS.chainGhost, width: 2 },
    opacity: 0.5,
    hoverinfo: 'skip',
    showlegend: false,
  });
  const c = chainAt(frame.trajectory, frame.layout, step);
  const n = c.x.length;
  data.push({
    type: 'scatter',
    mode: 'lines+markers',
    name: 'chain',
    x: c.x.map((v) => (drawable(v) ? v : null)),
    y: c.y.map((v) => (drawable(v) ? v : null)),
    customdata: frame.layout.bodies.map((b) => b.name),
    line: { color: COLORS.chain, width: 3 },
    marker: {
      color: COLORS.chain,
      size: c.x.map((_, b) => (b === 0 || b === n - 1 ? 10 : 6)),
      symbol: c.x.map((_, b) => (b === 0 ? 'square' : 'circle')),
    },
    hovertemplate: `%{customdata} at step ${step}<br>x = %{x:.4g} m<br>y = %{y:.4g} m<extra></extra>`,
    showlegend: false,
  });
}
