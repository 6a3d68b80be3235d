// A build step that leaves out of Plotly's bundle the trace types and layout components the app never
// draws. `plotly.js-basic-dist-min` registers scatter, bar, pie and the world calendars, and its core
// registers every layout component (range sliders, update menus, 3-D annotations, …); the app draws
// only scatter traces with shapes, annotations, selections, the legend, hover and the mode bar. It also
// leaves out MapLibre's style sheet (no map is drawn) and the colour spaces of the colour library that
// Plotly's colour functions never work in (every colour of ours is hex or rgb()). A custom Plotly
// bundle from its source needs the 162 MB `plotly.js` package (Node ≥ 22), so this plugin edits the
// minified bundle instead: it removes the unused modules from the two `register([...])` lists and
// marks esbuild's lazy module wrappers (`__commonJS` and `__esm`, one letter or two in the minified
// file) as pure calls, so the bundler's tree-shaking drops every module nothing requires any more.
// Plotly is written for partial bundles: every component is reached through
// `Registry.getComponentMethod(name, method)`, which is a no-op for an unregistered one, and the
// calendars through `componentsRegistry.calendars`. A module the app does use must never be listed
// here: a trace type missing from a bundle is drawn silently as scatter.
import type { Plugin } from 'vite';

/** Trace types the bundle registers that the app never draws (every trace of ours is `scatter`). */
export const UNUSED_TRACES: readonly string[] = ['bar', 'pie'];

/**
 * Layout components the app never sets: no non-Gregorian calendars, no 3-D scenes, no update menus,
 * sliders, range sliders or selectors, no subplot grid, no error bars, no layout images, and no
 * colour bars (no trace sets `showscale`; the smoke's colour bar is drawn on its own canvas).
 */
export const UNUSED_COMPONENTS: readonly string[] = [
  'calendars',
  'annotations3d',
  'updatemenus',
  'sliders',
  'rangeslider',
  'rangeselector',
  'grid',
  'errorbars',
  'images',
  'colorbar',
];

const ID = String.raw`[\w$]+`;

function escape(s: string): string {
  return s.replace(/[$]/g, '\\$');
}

/** Where `pattern` (global) matches in `code`, asserting it matches exactly once. */
function once(code: string, pattern: RegExp, what: string): RegExpExecArray {
  const all = [...code.matchAll(pattern)];
  if (all.length !== 1)
    throw new Error(
      `Plotly bundle: ${what} was found ${all.length} times, expected once: update scripts/plotlyTrim.ts for this Plotly version`,
    );
  return all[0]!;
}

/** The variable of the esbuild module wrapper (`v=J((exports,module)=>{…})`) that `at` lies in. */
function enclosingModule(code: string, wrapper: string, at: number): string {
  const head = new RegExp(String.raw`(?:^|[^\w$])(${ID})=${escape(wrapper)}\(\(`, 'g');
  let found: string | null = null;
  for (const m of code.slice(0, at).matchAll(head)) found = m[1]!;
  if (found === null) throw new Error(`Plotly bundle: no module wrapper before offset ${at}`);
  return found;
}

/**
 * Where the module of the trace or component `name` declares itself: `moduleType:"component",name:"grid"`,
 * or, for a component whose name is a constant (`name:X.name` with `X=(init(),toCommonJS(obj))`),
 * where the constant `"updatemenus"` is exported from `obj` under `name`.
 */
function declarationAt(code: string, kind: 'trace' | 'component', name: string): number {
  const literal = [...code.matchAll(new RegExp(`moduleType:"${kind}",name:"${name}"`, 'g'))];
  if (literal.length === 1) return literal[0]!.index;
  if (literal.length > 1)
    throw new Error(`Plotly bundle: ${kind} ${name} is declared ${literal.length} times`);
  const value = once(code, new RegExp(`[,;{]\\s*(${ID})="${name}"`, 'g'), `the constant "${name}"`)[1]!;
  const obj = once(
    code,
    new RegExp(String.raw`${ID}\((${ID}),\{[^}]*?[{,]name:\(\)=>${escape(value)}[,}]`, 'g'),
    `the constants object exporting ${name}`,
  )[1]!;
  const local = once(
    code,
    new RegExp(String.raw`(${ID})=\(${ID}\(\),${ID}\(${escape(obj)}\)\);`, 'g'),
    `the import of ${name}'s constants`,
  )[1]!;
  return once(
    code,
    new RegExp(`moduleType:"${kind}",name:${escape(local)}\\.name[,}]`, 'g'),
    `the ${kind} module named by ${local}.name (${name})`,
  ).index;
}

/**
 * The bundle's code without the trace types and components listed: each is taken out of the
 * `register([...])` list that names it (directly, or through a one-line module that re-exports it,
 * as `lib/bar.js` does), and the module wrappers are marked pure. Throws when anything is not found
 * exactly once (a Plotly upgrade changed the bundle's shape).
 */
export function trimPlotly(
  code: string,
  traces: readonly string[] = UNUSED_TRACES,
  components: readonly string[] = UNUSED_COMPONENTS,
): string {
  // esbuild's helpers: __commonJS `(e,r)=>()=>{try{return r||e(...` and __esm `(e,r,t)=>()=>{if(t)throw`.
  const cjs = once(
    code,
    new RegExp(String.raw`(?:^|[^\w$])(${ID})=\(e,r\)=>\(\)=>\{try\{return r\|\|e\(`, 'g'),
    'the __commonJS helper',
  )[1]!;
  const esm = once(
    code,
    new RegExp(String.raw`(?:^|[^\w$])(${ID})=\(e,r,t\)=>\(\)=>\{if\(t\)throw`, 'g'),
    'the __esm helper',
  )[1]!;

  let out = code;
  const wanted: { kind: 'trace' | 'component'; name: string }[] = [
    ...traces.map((name) => ({ kind: 'trace' as const, name })),
    ...components.map((name) => ({ kind: 'component' as const, name })),
  ];
  for (const { kind, name } of wanted) {
    const module = enclosingModule(out, cjs, declarationAt(out, kind, name));
    // The names a register list may call it by: the module itself or a re-exporting one-liner.
    const aliases = [module];
    const reexport = new RegExp(
      String.raw`(?:^|[^\w$])(${ID})=${escape(cjs)}\(\(${ID},(${ID})\)=>\{"use strict";\2\.exports=${escape(module)}\(\)\}\)`,
      'g',
    );
    for (const m of out.matchAll(reexport)) aliases.push(m[1]!);
    const entry = new RegExp(
      String.raw`(\(\[(?:${ID}\(\),)*?)(?:(?:${aliases.map(escape).join('|')})\(\),?)((?:${ID}\(\),?)*\]\))`,
      'g',
    );
    const site = once(out, entry, `the register list naming the ${kind} ${name}`);
    const replaced = `${site[1]!}${site[2]!}`.replace(/,\]\)$/, '])');
    out = out.slice(0, site.index) + replaced + out.slice(site.index + site[0].length);
  }
  out = dropMapStyles(out);
  out = trimColorModes(out, cjs);
  // Every call of the two helpers only builds a closure: pure, so unreferenced modules can go.
  for (const helper of [cjs, esm])
    out = out.replace(new RegExp(String.raw`=${escape(helper)}\(`, 'g'), `=/*@__PURE__*/${helper}(`);
  return out;
}

/**
 * The bundle's code without the call that injects MapLibre's style sheet (about 84 kB of CSS text):
 * Plotly's registry calls it when a trace type drawn on a `map` subplot is registered, and the basic
 * bundle registers none (nor does the app draw a map), so the call never runs; without it nothing
 * requires the style sheet's module and tree-shaking drops it. Throws when the call, or a module
 * wrapper holding MapLibre's styles behind it, is not found exactly once.
 */
export function dropMapStyles(code: string): string {
  const site = once(
    code,
    new RegExp(String.raw`(?:${ID})==="map"&&(${ID})\(\)`, 'g'),
    'the map style sheet call',
  );
  const styles = once(
    code,
    new RegExp(
      String.raw`(?:^|[^\w$])${escape(site[1]!)}=${ID}\(\(\)=>\{\(function\(\)\{if\(!document\.getElementById\(`,
      'g',
    ),
    `the module ${site[1]!} that the map style sheet call runs`,
  );
  if (!code.slice(styles.index, styles.index + 400).includes('.maplibregl-'))
    throw new Error(`Plotly bundle: the module ${site[1]!} is not MapLibre's style sheet`);
  return code.slice(0, site.index) + `void 0` + code.slice(site.index + site[0].length);
}

/**
 * The colour spaces of the colour library (culori) that Plotly's colour functions need: `rgb` parses
 * every colour the app and Plotly write (hex, `rgb()`/`rgba()`, CSS names, `transparent`), `hsl` is
 * what Color.adjustLightness works in (and parses `hsl()`), `lrgb` (linear RGB) is what the WCAG
 * luminance and contrast that pick a label's text colour are computed in. Every other space (Lab,
 * LCh, OKLab, Display P3, …) is registered by the library only so that its strings parse; no colour
 * of the app is written in one.
 */
export const COLOR_MODES_KEPT: readonly string[] = ['rgb', 'hsl', 'lrgb'];

/**
 * The bundle's code with the colour library cut to what Plotly uses of it. The library is bundled
 * whole (its index exports ~200 functions through one getter list, and registers 30 colour spaces on
 * load), and Plotly's colour module (`src/components/color`) is its only user: it destructures five
 * functions from it. This keeps in the getter list only the names that destructuring reads and marks
 * the registration of every colour space not in `keep` pure, so the minifier drops the rest of the
 * library (interpolators, colour differences, filters, gamut mapping, the other spaces).
 * Throws when the library, its only user or a kept space is not found as expected.
 */
export function trimColorModes(
  code: string,
  cjs: string,
  keep: readonly string[] = COLOR_MODES_KEPT,
): string {
  const list = once(
    code,
    new RegExp(
      String.raw`(${ID})\((${ID}),\{((?:${ID}:\(\)=>${ID},)*?useMode:\(\)=>${ID}(?:,${ID}:\(\)=>${ID})*)\}\)`,
      'g',
    ),
    "the colour library's export list (with useMode)",
  );
  const exports = new Map(list[3]!.split(',').map((entry) => entry.split(':()=>') as [string, string]));
  if (!exports.has('wcagLuminance') || !exports.has('converter'))
    throw new Error("Plotly bundle: the export list with useMode is not the colour library's");
  const library = enclosingModule(code, cjs, list.index);
  // Its only user: `var{converter:a,formatHex:b,…}=library()`, Plotly's colour module.
  const calls = [...code.matchAll(new RegExp(String.raw`(?:^|[^\w$.])${escape(library)}\(\)`, 'g'))];
  const use = once(
    code,
    new RegExp(String.raw`\{((?:${ID}:${ID},?)+)\}=${escape(library)}\(\)`, 'g'),
    `the destructuring of the colour library ${library}`,
  );
  if (calls.length !== 1)
    throw new Error(
      `Plotly bundle: the colour library ${library} is called ${calls.length} times, expected once (by the colour module)`,
    );
  const used = use[1]!.split(',').map((pair) => pair.split(':')[0]!);
  const missing = used.filter((name) => !exports.has(name));
  if (missing.length > 0)
    throw new Error(`Plotly bundle: the colour library does not export ${missing.join(', ')}`);
  const getters = used.map((name) => `${name}:()=>${exports.get(name)!}`).join(',');
  const out =
    code.slice(0, list.index) +
    `${list[1]!}(${list[2]!},{${getters}})` +
    code.slice(list.index + list[0].length);

  const useMode = exports.get('useMode')!;
  const kept = keep.map((mode) => {
    const name = `mode${mode[0]!.toUpperCase()}${mode.slice(1)}`;
    const local = exports.get(name);
    if (local === undefined) throw new Error(`Plotly bundle: the colour library has no ${name}`);
    return local;
  });
  // The library ends by registering every space in one statement, `var a=useMode(modeA98),…`; it and
  // the declarations before it, back to the library's first line, are the only code edited here (a
  // name as short as `useMode`'s minified one is used by other modules for other things).
  const start = out.indexOf(`${library}=${cjs}((`);
  const one = String.raw`${ID}=${escape(useMode)}\(${ID}\)`;
  const registrations = once(
    out,
    new RegExp(String.raw`var (?:${one},)+${one}[;}]`, 'g'),
    "the colour library's registration of its colour spaces",
  );
  const nextModule = out.indexOf(`=${cjs}((`, start + library.length + 1);
  if (start < 0 || registrations.index < start || (nextModule >= 0 && nextModule < registrations.index))
    throw new Error('Plotly bundle: the colour spaces are not registered inside the colour library');
  let registered = 0;
  const keptFound = new Set<string>();
  const registering = registrations[0].replace(
    new RegExp(String.raw`([ ,])(${ID})=${escape(useMode)}\((${ID})\)`, 'g'),
    (all, before: string, name: string, mode: string) => {
      registered++;
      if (kept.includes(mode)) {
        keptFound.add(mode);
        return all;
      }
      return `${before}${name}=/*@__PURE__*/${useMode}(${mode})`;
    },
  );
  if (keptFound.size !== kept.length || registered <= kept.length)
    throw new Error(
      `Plotly bundle: the colour library registers ${registered} colour spaces, ${keptFound.size} of the ${kept.length} kept (${keep.join(', ')})`,
    );
  // A space derived from another is declared as a copy with changes, `X=spreadProps(spreadValues({},
  // base),{mode:"lab65",…})` (esbuild's object-spread helpers, which write only into the fresh `{}`):
  // pure too, so an unregistered one goes as well.
  const body = out.slice(start, registrations.index);
  const marked = body.replace(
    new RegExp(String.raw`=(${ID})\((${ID})\(\{\},(${ID})\),\{mode:"`, 'g'),
    '=/*@__PURE__*/$1(/*@__PURE__*/$2({},$3),{mode:"',
  );
  if (marked === body)
    throw new Error('Plotly bundle: no derived colour space was found in the colour library');
  return (
    out.slice(0, start) + marked + registering + out.slice(registrations.index + registrations[0].length)
  );
}

/** Vite plugin (builds only): applies trimPlotly to the Plotly bundle the app imports. */
export function plotlyTrimPlugin(): Plugin {
  return {
    name: 'plotly-trim',
    // The dev server keeps the whole bundle: the trim only saves bytes, and its pre-bundler reprints it.
    apply: 'build',
    transform(code, id) {
      if (!/plotly\.js-basic-dist-min[\\/]plotly-basic\.min\.js$/.test(id.split('?')[0]!)) return null;
      return { code: trimPlotly(code), map: null };
    },
  };
}
