// The page legend's entries are read from the drawn traces: a named trace with a point to see has its
// entry, an empty or all-null one has none, the Trajectories figure replaces the ghosts' entry.
import { describe, expect, it } from 'vitest';
import type { Data } from 'plotly.js-dist-min';
import { legendKeys } from '../../src/ui/views/chartLegend.ts';

const t = (name: string, x: (number | null)[], extra: Record<string, unknown> = {}): Data => ({
  type: 'scatter',
  name,
  x,
  y: x,
  ...extra,
});

describe('legendKeys', () => {
  it('names each drawn kind of mark once, and none that has no point', () => {
    const keys = legendKeys(
      [
        t('ghosts 1', []),
        t('ghosts 2', [null, null]),
        t('arc', [0, 1, 2]),
        t('residual', [2, 3]),
        t('target', [3]),
        t('forces', []),
        t('velocity', [null, 0, 1]),
        t('bounces', [Number.NaN]),
        t('chain', [0, 1], { visible: false }),
        t('timesteps', [0, 1]),
      ],
      false,
    );
    expect([...keys].sort()).toEqual(['arc', 'residual', 'target', 'velocity']);
  });

  it('skips the placeholders: traces whose points paint nothing', () => {
    const ghost = t('ghosts 1', [0, 0]);
    expect(legendKeys([ghost], false).has('ghost')).toBe(true);
    expect(legendKeys([ghost], false, new Set(['ghosts 1'])).has('ghost')).toBe(false);
  });

  it('adds the pinned entry only beside a drawn target', () => {
    expect(legendKeys([t('target', [1])], true).has('pinned')).toBe(true);
    expect(legendKeys([t('target', [])], true).has('pinned')).toBe(false);
    expect(legendKeys([t('target', [1])], false).has('pinned')).toBe(false);
  });

  it('leaves the ghosts to the Trajectories figure when it draws the iterations', () => {
    const ghosts = t('ghosts 3', [0, 1]);
    expect(legendKeys([ghosts], false).has('ghost')).toBe(true);
    const figure = t('iteration 0', [0, 1], { legendgroup: 'trajectories' });
    expect(legendKeys([ghosts, figure], false).has('ghost')).toBe(false);
    const empty = t('iteration 0', [], { legendgroup: 'trajectories' });
    expect(legendKeys([ghosts, empty], false).has('ghost')).toBe(true);
  });
});
