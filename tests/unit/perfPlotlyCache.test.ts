// The build step that caps Plotly's text-measurement cache (scripts/plotlyTextCache.ts, issue 10 §5):
// it finds the cache's declaration exactly once in the installed bundle and sets the cap, and it refuses
// code where the declaration is missing or appears twice (a Plotly upgrade must not drop it silently).
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { describe, expect, it } from 'vitest';
import { PLOTLY_TEXT_CACHE_CAP, capPlotlyTextCache } from '../../scripts/plotlyTextCache.ts';

const bundlePath = createRequire(import.meta.url).resolve('plotly.js-basic-dist-min');

describe('capPlotlyTextCache', () => {
  it("sets the cap of the installed bundle's Drawing.savedBBoxes to PLOTLY_TEXT_CACHE_CAP", () => {
    const code = readFileSync(bundlePath, 'utf8');
    expect(code).toContain('savedBBoxes={};var $g=0,Ire=1e4;');
    const out = capPlotlyTextCache(code);
    expect(out).toContain(`savedBBoxes={};var $g=0,Ire=${PLOTLY_TEXT_CACHE_CAP};`);
    expect(out).not.toContain('Ire=1e4');
    // Nothing else changed: the one declaration is 3 characters shorter or longer.
    expect(out.length - code.length).toBe(String(PLOTLY_TEXT_CACHE_CAP).length - 3);
    expect(PLOTLY_TEXT_CACHE_CAP).toBe(1000);
  });

  it("also finds the declaration as the dev server's pre-bundler prints it", () => {
    const dev = 'er.savedBBoxes = {};\n\t\t\t\tvar $g = 0, Ire = 1e4;\n\t\t\t\ter.bBox = function(e, r, t) {';
    expect(capPlotlyTextCache(dev, 500)).toBe(
      'er.savedBBoxes = {};\n\t\t\t\tvar $g = 0, Ire = 500;\n\t\t\t\ter.bBox = function(e, r, t) {',
    );
  });

  it('throws, naming the file to update, when the declaration is missing or found twice', () => {
    expect(() => capPlotlyTextCache('var a = 1;')).toThrow(/found 0 times.*scripts\/plotlyTextCache\.ts/);
    const twice = 'x.savedBBoxes={};var a=0,b=1e4;y.savedBBoxes={};var c=0,d=1e4;';
    expect(() => capPlotlyTextCache(twice)).toThrow(/found 2 times/);
  });
});
