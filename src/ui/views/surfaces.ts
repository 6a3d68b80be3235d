/**
 * The surroundings of a system with a scene, in the page's own script: the scene of a scenario
 * (System.scene of its parameters, geometry in m), the points it keeps in view, and the readout's
 * contact summary. Their traces are drawn by sceneTraces.ts, in a chunk of its own.
 */
import type { Scenario } from '../../core/scenarioTypes.ts';
import type { Contact, Scene } from '../../core/system.ts';
import { systemById } from '../../core/systems/index.ts';
import type { ContactTotals } from '../../worker/protocol.ts';
import { contactCapNote } from '../../core/runNotes.ts';
import { formatCount } from '../numberLocale.ts';

const NO_SCENE: Scene = { solids: [], segments: [], keepInView: [] };
const scenes = new WeakMap<object, { system: string; scene: Scene }>();

/**
 * The scenario's scene (System.scene of its validated parameters), remembered per parameter object:
 * the chart asks every frame, and an edit makes a new scenario. None for a system without surroundings.
 */
export function sceneOf(s: Pick<Scenario, 'system' | 'params'>): Scene {
  const known = scenes.get(s.params);
  if (known?.system === s.system) return known.scene;
  const scene = systemById(s.system)?.scene?.(s.params) ?? NO_SCENE;
  scenes.set(s.params, { system: s.system, scene });
  return scene;
}

/** Points the view should show so the surfaces near the arc are on screen (the ledge, the floor). */
export function surfacePoints(scene: Scene, nearX: number): [number, number][] {
  return scene.keepInView.map(([x, y]) => [x ?? nearX, y]);
}

/** "2 (floor at step 14, ledge at step 31)", "none"; the readout's bounce line. */
export function bounceSummary(
  contacts: readonly Contact[],
  totals: ContactTotals | null = null,
  listed = 3,
): string {
  if (contacts.length === 0) return 'none';
  const count = totals?.count ?? contacts.length;
  const parts = contacts.slice(0, listed).map((c) => `${c.surface} at step ${c.step}`);
  const more = count > listed ? `, … ${formatCount(count - listed)} more` : '';
  const drawn = totals ? `; ${contacts.length} of them marked` : '';
  const cap = contactCapNote(contacts, 3, totals?.capped);
  return `${formatCount(count)} (${parts.join(', ')}${more})${drawn}${cap === null ? '' : `; ${cap}`}`;
}
