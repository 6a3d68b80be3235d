/**
 * Brings the main chart's scene traces (sceneTraces.ts) when a figure needs them: a system with
 * surroundings or many bodies. The chart waits for them (draws nothing) until they come, as it waits
 * for the chart library, so its first drawing of such a system is already whole; a chunk that cannot
 * be fetched leaves the figure without them (the arc, the targets and the numbers still drawn).
 */
import type * as SceneTracesModule from './sceneTraces.ts';

export type SceneTraces = typeof SceneTracesModule;

let loaded: SceneTraces | null = null;
let pending = false;
let failed = false;

/**
 * The trace builders when `needed`: the module, or 'wait' while its chunk is on its way (`arrived`
 * is called when it has come or failed); null when not needed or not to be had.
 */
export function sceneTraces(needed: boolean, arrived: () => void): SceneTraces | 'wait' | null {
  if (loaded) return loaded;
  if (!needed || failed) return null;
  if (!pending) {
    pending = true;
    import('./sceneTraces.ts').then(
      (m) => {
        loaded = m;
        arrived();
      },
      (e: unknown) => {
        console.error(e);
        failed = true;
        arrived();
      },
    );
  }
  return 'wait';
}
