// The build step that leaves unused trace types and components out of Plotly (scripts/plotlyTrim.ts):
// on the installed bundle it takes bar, pie and the calendars out of the basic bundle's register list
// and the unused layout components out of the core's, keeps every other entry in its order, takes out
// the call that would inject MapLibre's style sheet, cuts the colour library to what Plotly's colour
// module reads and the rgb, hsl and lrgb spaces, marks the module wrappers pure, and refuses code where a module or list is not found exactly once. The
// browser suite draws every chart of the app with the trimmed bundle; bundle.spec holds its size.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { describe, expect, it } from 'vitest';
import {
  COLOR_MODES_KEPT,
  UNUSED_COMPONENTS,
  UNUSED_TRACES,
  dropMapStyles,
  trimColorModes,
  trimPlotly,
} from '../../scripts/plotlyTrim.ts';

const bundlePath = createRequire(import.meta.url).resolve('plotly.js-basic-dist-min');
const code = readFileSync(bundlePath, 'utf8');

/** The bare calls of every `register([...])`-shaped list, as written in the bundle. */
function registerLists(text: string): string[] {
  return [...text.matchAll(/(?:\$c|\.register)\(\[((?:[\w$]+\(\),?)*)\]\)/g)].map((m) => m[1]!);
}

describe('trimPlotly on the installed Plotly 4.1.2 basic bundle', () => {
  const out = trimPlotly(code);

  it('takes bar, pie and the calendars out of the list the basic bundle registers', () => {
    // lib/index-basic.js: register([bar, pie, calendars]) through one-line re-exporting modules.
    expect(code).toContain('AO.register([rH(),XH(),TO()]);kO.exports=AO');
    expect(out).toContain('AO.register([]);kO.exports=AO');
    expect(UNUSED_TRACES).toEqual(['bar', 'pie']);
  });

  it("takes the unused layout components out of the core's list and keeps the rest in order", () => {
    const before = '$c([Pz(),Wz(),nu(),vF(),AF(),XF(),cN(),DN(),XN(),jN(),mI(),Yg(),SI(),LI(),Si(),M5()])';
    expect(code).toContain(before);
    // annotations3d Wz, images AF, updatemenus XF, sliders cN, rangeslider DN, rangeselector XN,
    // grid jN, errorbars mI and colorbar SI go; annotations, selections, shapes, colorscale, legend,
    // fx and the mode bar stay.
    expect(out).toContain('$c([Pz(),nu(),vF(),Yg(),LI(),Si(),M5()])');
    expect(UNUSED_COMPONENTS).toHaveLength(10);
    // scatter and the locales are registered as before.
    expect(out).toContain('$c(sz());');
    expect(out).toContain('$c([EI(),RI()])');
    expect(registerLists(out)).toHaveLength(registerLists(code).length);
  });

  it('marks every module wrapper call pure and changes nothing else', () => {
    const wrappers = (code.match(/=J\(/g) ?? []).length + (code.match(/=Pt\(/g) ?? []).length;
    expect(wrappers).toBe(377 + 25);
    expect((out.match(/=\/\*@__PURE__\*\/(?:J|Pt)\(/g) ?? []).length).toBe(wrappers);
    // Without the pure marks, the output is the bundle with exactly the edits the other tests name.
    const exportList = /LG\(I_,\{a98:\(\)=>MZ,[^}]*\}\)/.exec(code)![0];
    const edited = code
      .replace('AO.register([rH(),XH(),TO()])', 'AO.register([])')
      .replace(
        '$c([Pz(),Wz(),nu(),vF(),AF(),XF(),cN(),DN(),XN(),jN(),mI(),Yg(),SI(),LI(),Si(),M5()])',
        '$c([Pz(),nu(),vF(),Yg(),LI(),Si(),M5()])',
      )
      .replace('s==="map"&&Aw()', 'void 0')
      .replace(
        exportList,
        'LG(I_,{converter:()=>xt,formatHex:()=>_W,formatRgb:()=>MW,wcagContrast:()=>wZ,wcagLuminance:()=>Om})',
      );
    expect(out.replaceAll('/*@__PURE__*/', '')).toBe(edited);
  });

  it('cuts the colour library to the five functions Plotly reads and the rgb, hsl and lrgb spaces', () => {
    // Plotly's colour module is the library's only user, and reads five names from it.
    expect(code).toContain(
      'var{converter:S8,formatHex:oJ,formatRgb:sJ,wcagContrast:uJ,wcagLuminance:fJ}=x8()',
    );
    expect(code.match(/[^\w$.]x8\(\)/g)).toHaveLength(1);
    // The library's ~200 exports become those five.
    expect(code).toMatch(/LG\(I_,\{a98:\(\)=>MZ,average:/);
    expect(out).toContain(
      'LG(I_,{converter:()=>xt,formatHex:()=>_W,formatRgb:()=>MW,wcagContrast:()=>wZ,wcagLuminance:()=>Om})',
    );
    // Of its 30 spaces, rgb (Uo), hsl (Wm) and lrgb (E7) are still registered on load; the other 27
    // registrations, and the 11 spaces declared as copies of another, are pure and go unused.
    expect(COLOR_MODES_KEPT).toEqual(['rgb', 'hsl', 'lrgb']);
    expect(code).toContain('var MZ=ft(K_),TZ=ft(t7),');
    for (const keptSpace of ['SZ=ft(Wm)', 'BZ=ft(E7)', 'ZZ=ft(Uo)']) expect(out).toContain(`,${keptSpace},`);
    expect(out).toContain('var MZ=/*@__PURE__*/ft(K_),TZ=/*@__PURE__*/ft(t7),');
    expect(out.match(/=\/\*@__PURE__\*\/ft\(/g)).toHaveLength(27);
    expect(out).toContain('vV=/*@__PURE__*/Ct(/*@__PURE__*/ot({},Uo),{mode:"a98"');
    expect(out.match(/=\/\*@__PURE__\*\/Ct\(\/\*@__PURE__\*\/ot\(\{\},/g)).toHaveLength(11);
    // Only inside the library: Plotly's colour module copies colours with the same helpers, unmarked.
    expect(out).toContain('Ct(ot({},e),{r:Ay(e.r)');
  });

  it('refuses a colour space the library lacks, and a library with another user', () => {
    expect(() => trimColorModes(code, 'J', ['rgb', 'cmyk'])).toThrow(/the colour library has no modeCmyk/);
    expect(() => trimColorModes(code.replace('Ka=e=>e>0', 'Ka=(x8(),e=>e>0)'), 'J')).toThrow(
      /the colour library x8 is called 2 times/,
    );
  });

  it("takes out the call that injects MapLibre's style sheet, so its module can go", () => {
    // The registry injects the style sheet when a trace on a `map` subplot registers (none does).
    const call = 'var o=e.basePlotModule,s=o.name;s==="map"&&Aw(),(s==="geo"||s==="map")';
    expect(code).toContain(call);
    expect(code).toMatch(
      /var Aw=J\(\(\)=>\{\(function\(\)\{if\(!document\.getElementById\("[0-9a-f]+"\)\)\{var e=document\.createElement\("style"\);e\.id="[0-9a-f]+",e\.textContent='\.maplibregl-map\{/,
    );
    expect(out).toContain('var o=e.basePlotModule,s=o.name;void 0,(s==="geo"||s==="map")');
    // Nothing else calls the style sheet's module: with the call gone, tree-shaking drops it.
    expect(out).not.toMatch(/[^\w$]Aw\(\)/);
    expect(out).toContain('var Aw=/*@__PURE__*/J(');
  });

  it('refuses a bundle without the helpers, and a module it cannot find', () => {
    expect(() => trimPlotly('var a = 1;')).toThrow(
      /__commonJS helper was found 0 times.*scripts\/plotlyTrim\.ts/,
    );
    expect(() => trimPlotly(code, ['heatmap'], [])).toThrow(/"heatmap"/);
    // A trace the bundle has but no register list names (scatter is registered on its own).
    expect(() => trimPlotly(code, ['scatter'], [])).toThrow(
      /register list naming the trace scatter was found 0 times/,
    );
    // A bundle whose map call runs something that is not MapLibre's style sheet is refused.
    expect(() =>
      dropMapStyles('var a=J(()=>{(function(){if(!document.getElementById("x")){}})()});s==="map"&&a()'),
    ).toThrow(/the module a is not MapLibre's style sheet/);
    expect(() => dropMapStyles('s==="geo"&&a()')).toThrow(/map style sheet call was found 0 times/);
  });
});
