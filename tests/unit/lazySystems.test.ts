// The systems whose descriptions are chunks of their own (LAZY_SYSTEMS: the bouncing ball, the rope,
// the smoke): the page's registry before any is loaded holds the point mass alone, a link, a file or a
// tour names them by scenario or preset, and loading them in any order keeps the menu's order.
import { describe, expect, it, vi } from 'vitest';
import type * as Registry from '../../src/core/systems/index.ts';

/** A registry as the page's first paint has it: a fresh module, nothing loaded (the setup loads all). */
async function freshRegistry(): Promise<typeof Registry> {
  vi.resetModules();
  return import('../../src/core/systems/index.ts');
}

describe('lazily loaded systems', () => {
  it('the page starts with the point mass alone and lists the others by id, title and presets', async () => {
    const r = await freshRegistry();
    expect(r.SYSTEMS.map((s) => s.id)).toEqual(['point-mass']);
    expect(r.PRESETS.map((p) => p.id)).toEqual(['lecture', 'unstable', 'drag', 'god-forces', 'compromise']);
    expect(r.LAZY_SYSTEMS.map((s) => [s.id, s.title])).toEqual([
      ['bounce', 'Bouncing ball'],
      ['rope', 'Rope'],
      ['smoke', 'Smoke'],
    ]);
    expect(r.presetById('bank-shot')).toBeUndefined();
    expect(r.defaultPreset().id).toBe('lecture');
    // What the menu says before loading is what the loaded system says.
    for (const lazy of r.LAZY_SYSTEMS) {
      const system = await lazy.load();
      expect(system.id).toBe(lazy.id);
      expect(system.title).toBe(lazy.title);
      expect(lazy.presets).toEqual((system.presets ?? []).map((p) => p.id));
    }
  });

  it('names a system by its scenario (as JSON spaces it) or by a whole preset id', async () => {
    const r = await freshRegistry();
    expect(r.lazySystemsNamedIn('?preset=bank-shot&play=0')).toEqual(['bounce']);
    expect(r.lazySystemsNamedIn('?present=1&preset=rope-hang')).toEqual(['rope']);
    expect(r.lazySystemsNamedIn('#scenario={"version":2,"system":"rope"}&preset=egg-cup')).toEqual([
      'bounce',
      'rope',
    ]);
    expect(r.lazySystemsNamedIn('{\n  "version": 2,\n  "system" : "bounce"\n}')).toEqual(['bounce']);
    expect(r.lazySystemsNamedIn('?preset=rope-hanger')).toEqual([]);
    expect(r.lazySystemsNamedIn('?preset=god-forces')).toEqual([]);
    expect(r.lazySystemsNamedIn('{"name":"system","system":"point-mass"}')).toEqual([]);
  });

  it('loads what a text names, and keeps the menu order whatever loads first', async () => {
    const r = await freshRegistry();
    await r.loadSystemsNamedIn('?preset=smoke-ring');
    await r.loadSystemsNamedIn('{"system":"rope"}');
    expect(r.SYSTEMS.map((s) => s.id)).toEqual(['point-mass', 'rope', 'smoke']);
    const bounce = await r.loadSystem('bounce');
    expect(bounce?.title).toBe('Bouncing ball');
    expect(r.SYSTEMS.map((s) => s.id)).toEqual(['point-mass', 'bounce', 'rope', 'smoke']);
    expect(r.PRESETS.map((p) => p.id)).toEqual([
      'lecture',
      'unstable',
      'drag',
      'god-forces',
      'compromise',
      ...r.LAZY_SYSTEMS.flatMap((l) => l.presets),
    ]);
    expect(r.presetById('bank-shot')?.scenario().system).toBe('bounce');
    // Loading again registers nothing twice.
    await r.loadSystem('bounce');
    expect(r.SYSTEMS).toHaveLength(4);
  });

  it('the menu lists the built-in system, the lazy ones loaded or not, then those registered at run time', async () => {
    const r = await freshRegistry();
    r.registerSystem({ ...r.SYSTEMS[0]!, id: 'made-up', title: 'Made up', presets: [] });
    const menu = (): string[] => r.menuSystems().map((s) => s.id);
    expect(menu()).toEqual(['point-mass', 'bounce', 'rope', 'smoke', 'made-up']);
    await r.loadSystem('rope');
    expect(menu()).toEqual(['point-mass', 'bounce', 'rope', 'smoke', 'made-up']);
    expect(r.menuSystems().map((s) => s.title)).toEqual([
      'Point mass',
      'Bouncing ball',
      'Rope',
      'Smoke',
      'Made up',
    ]);
    expect(r.SYSTEMS.map((s) => s.id)).toEqual(['point-mass', 'rope', 'made-up']);
  });
});
