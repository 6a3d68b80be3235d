// Every message the core's validation can give (validateScenario, parseScenario, validateProblem,
// keyframeWarnings, a system's stability warning), found by walking every field of every preset of
// every system through values of every wrong kind, and the German catalogue's words for each: the
// page shows them inside its sentences (a link's, a file's, the solver's, a field's), and at lang=de
// no English may be left in them. The core keeps its English (the CLI's words); the page translates a
// message by its shape (src/ui/i18n/de.ts, "The core's validation messages").
import { describe, expect, it } from 'vitest';
import de from '../../src/ui/i18n/de.ts';
import { translator } from '../../src/ui/translate.ts';
import { LIMITS, formatErrors, parseScenario, validateScenario } from '../../src/core/scenario.ts';
import { keyframeWarnings, validateProblem } from '../../src/core/problemShape.ts';
import { PRESETS, SYSTEMS } from '../../src/core/systems/index.ts';

type Json = unknown;

/** Values of every kind a field may be given wrongly (and a few right-looking ones out of range). */
const BAD: Json[] = [
  null,
  'x',
  true,
  [],
  {},
  [1],
  [1, 2, 3],
  ['a', 'b'],
  Number.NaN,
  -1e12,
  1e12,
  0.5,
  -1,
  0,
  1.5,
  2,
  'x'.repeat(300),
];

/** Every path to a value inside `v` ('' is the whole), objects and lists alike. */
function paths(v: Json, at: (string | number)[] = []): (string | number)[][] {
  const out: (string | number)[][] = [at];
  if (Array.isArray(v)) v.forEach((x, i) => out.push(...paths(x, [...at, i])));
  else if (v && typeof v === 'object')
    for (const [k, x] of Object.entries(v)) out.push(...paths(x, [...at, k]));
  return out;
}

/** `v` with the value at `path` replaced (`undefined`: removed). */
function withValue(v: Json, path: (string | number)[], value: Json): Json {
  if (path.length === 0) return value;
  const copy = JSON.parse(JSON.stringify(v)) as Record<string | number, Json>;
  let o = copy;
  for (const k of path.slice(0, -1)) o = o[k] as Record<string | number, Json>;
  const last = path[path.length - 1]!;
  if (value === undefined) delete o[last];
  else o[last] = value;
  return copy;
}

/** Every message found, the message as the core writes it (without its field). */
function walk(): Set<string> {
  const found = new Set<string>();
  const note = (errors: readonly { field: string; message: string }[]): void => {
    for (const e of errors) found.add(e.message);
  };
  const check = (data: Json): void => {
    // validateScenario as the page's fields call it, and parseScenario as a link or a file does.
    note(validateScenario(data));
    const parsed = parseScenario(data);
    if (!parsed.ok) return note(parsed.errors);
    note(validateProblem(parsed.scenario));
    note(keyframeWarnings(parsed.scenario));
    const warning = SYSTEMS.find((y) => y.id === parsed.scenario.system)?.stabilityWarning?.(
      parsed.scenario.params,
      parsed.scenario.dt,
    );
    if (warning) note([{ field: 'params', message: warning.message }]);
  };
  const bases: Record<string, Json>[] = PRESETS.map((p) => ({ version: 2, ...p.scenario() }));
  const smoke = bases.find((b) => b.system === 'smoke')!;
  // A brush target (the smoke's strokes), so that every stroke field is walked too.
  const stroke = { mode: 'paint', radius: 0.1, points: [0, 0, 0.1, 0] };
  bases.push(withValue(smoke, ['keyframes', 0, 'strokes'], [stroke]) as Record<string, Json>);
  // Version 1 (no system, the point mass's parameters at the top level).
  const { version: _v, system: _s, params, ...v1 } = bases[0]!;
  bases.push({ ...v1, ...(params as object) });
  for (const base of bases) {
    for (const path of paths(base)) {
      for (const bad of BAD) check(withValue(base, path, bad));
      check(withValue(base, path, undefined));
      const here = path.reduce<Json>((o, k) => (o as Record<string | number, Json>)[k], base);
      if (here && typeof here === 'object' && !Array.isArray(here)) {
        check(withValue(base, [...path, 'zz'], 1));
        check(withValue(withValue(base, [...path, 'zz'], 1), [...path, 'yy'], 1));
      }
    }
    // Fields a preset may not have: a pin, a body, a shape, strokes, a version-1 or -2 name.
    for (const [key, value] of Object.entries({
      pinned: 'x',
      body: 'x',
      shape: 'x',
      strokes: [stroke],
    }))
      for (const b of [base, withValue(base, ['params'], 'x')])
        check(withValue(b, ['keyframes', 0, key], value));
    check(withValue(base, ['system'], 'x'));
    check({ ...base, gravity: 1, system: 'point-mass' });
    check({ ...v1, version: 1, system: 'point-mass' });
    check(
      withValue(
        base,
        ['keyframes'],
        Array.from({ length: LIMITS.maxKeyframes + 1 }, () => ({})),
      ),
    );
    // Too many problems to list; runs too large for the page; a costly gradient.
    check(
      Object.fromEntries([...Object.entries(base), ...Array.from({ length: 20 }, (_, i) => [`z${i}`, 1])]),
    );
    for (const steps of [1e3, 1e4, 1e5])
      for (const method of ['gd', 'lbfgs'])
        for (const gradient of ['adjoint', 'fd', 'forward'])
          check({
            ...base,
            steps,
            gradient,
            optimizer: { ...(base.optimizer as object), method },
          });
    for (const steps of [1e3, 1e4, 1e5])
      for (const gradient of ['adjoint', 'fd', 'forward', 'auto'])
        check({ ...base, steps, gradient, controls: 'forces' });
  }
  // A bouncing ball started inside each solid; the rope's explicit Euler at many timesteps.
  const bounce = bases.find((b) => b.system === 'bounce')!;
  for (const walls of ['left', 'right', 'both'])
    for (const x of [-50, -5, 0, 1, 3, 5, 8, 12, 50])
      for (const y of [-5, 0.2, 1, 3])
        check({
          ...bounce,
          params: { ...(bounce.params as object), walls, ledge: 'on', floor: 0 },
          start: { position: [x, y], velocity: [1, 1] },
        });
  const rope = bases.find((b) => b.system === 'rope')!;
  for (const airDrag of [0, 0.5])
    for (const dt of [0.001, 0.01, 0.05, 0.2, 1])
      for (const stiffness of [10, 1000, 1e5])
        check({
          ...rope,
          dt,
          params: { ...(rope.params as object), integrator: 'explicit', airDrag, stiffness },
        });
  for (const particles of [64, 128])
    check({ ...rope, steps: 1e5, params: { ...(rope.params as object), particles } });
  return found;
}

/** Words that only English has (the messages' fixed words, in lower case as the core writes them). */
const ENGLISH =
  /\b(must|got|the|is|not|and|or|of|from|to|at|most|least|than|below|above|which|per|fewer|known|field|has|needs|whole|number|list|would|keep|inside|beyond|wall|floor|ledge|ball|makes|limit|vectors|trajectory|particle|keyframe|hand|target|pair|numbers|characters|hold|brush|points|problems|listed|used|its|images|shapes|bodies|timestep|systems|parameter|parameters|compiled|write|it|with|be|are|can|may|more|missing|object|boolean|text|grow|step|steps|Explicit|Symplectic|Switch|Use|No|Warning|bound|rope|chain|grid|cells|smoke|choose|costs|pass|exceeds|levels|decoded|link|empty|file|long|million)\b/;

/**
 * The German of a message with the file's own words taken out (what it quotes, the lists of known
 * fields and allowed values, an object's fields, a system's id, a method's name), where English may stay.
 */
function germanWords(text: string): string {
  return text
    .replace(/"[^"]*("|…)/g, '')
    .replace(/\{[^}]*\}/g, '')
    .replace(/\(bekannt: [^)]*\)/g, '')
    .replace(/eines (der bekannten Systeme |von )[^]*? sein/g, '')
    .replace(/\b(point-mass|bounce|rope|smoke|gd|lbfgs|fd|forward|adjoint|auto|params\.\w+)\b/g, '');
}

describe('the core’s validation messages in German', () => {
  const found = walk();
  const word = translator(de, true);

  it('are all found by the walk (every kind of check gives at least one)', () => {
    // The shapes of message the walk must reach, one of each kind of check at least.
    for (const kind of [
      /^must be a finite number/,
      /^must be a whole number/,
      /^must be greater than/,
      /^must be at least .* and below/,
      /^must be a pair/,
      /^must be one of the known systems/,
      /^must be true or false/,
      /^must be at most \d+ characters/,
      /^must be 1 or 2/,
      /^must hold 1 to/,
      /^must be an object \{/,
      /^must be an object of/,
      /^must be a whole timestep from 0 to N/,
      /^must be a whole body index from 0 to/,
      /^must be a whole body index from 0,/,
      /^is not a scenario field \(known/,
      /^is not a scenario field$/,
      /^is not a field of optimizer/,
      /^is not a keyframe field/,
      /^is not a parameter of the system/,
      /^is a parameter in version 2/,
      /^needs "version": 2/,
      /^has \d+ more problems/,
      /^is not used by point-mass \(its keyframes address bodies, not images\)/,
      /^is not used by point-mass \(its keyframes address bodies, not shapes\)/,
      /^must be a list of brush strokes/,
      /^is not a brush stroke field/,
      /^must be paint or erase/,
      /^must be a brush radius/,
      /^must be a list of offsets/,
      /^must be an offset from the target/,
      /^is inside the floor/,
      /^is inside the ledge/,
      /^puts the ledge's block/,
      /^is beyond the left wall/,
      /^is beyond the right wall/,
      /^is at x = .*, right of the start/,
      /^is at x = .*, left of the start/,
      /^is at y = /,
      /^keyframe \d+ is on particle \d+, which is pinned/,
      /^keyframe \d+ is on particle \d+, which the hand holds/,
      /^makes one evaluation update/,
      /^makes a run of .*fewer controls$/,
      /^makes a run of .*gd keeps/,
      /^needs about .* a smoke run may take/,
      /^is 'fd' \(finite differences\)/,
      /^is 'forward' \(forward sensitivities\)/,
      /^Explicit Euler is unstable .*Symplectic Euler is stable/,
      /^Explicit Euler is unstable .*Symplectic Euler too needs/,
    ])
      expect(
        [...found].some((m) => kind.test(m)),
        String(kind),
      ).toBe(true);
    expect(found.size).toBeGreaterThan(300);
  });

  it('each has the catalogue’s German, with no English word left outside the file’s own words', () => {
    const untranslated: string[] = [];
    for (const m of found) {
      const t = word(m);
      if (t === null || ENGLISH.test(germanWords(t))) untranslated.push(`${m}\n  → ${t}`);
    }
    expect(untranslated).toEqual([]);
  });

  it('inside the page’s sentences: a link’s list of problems, its count, a field’s sentence', () => {
    // formatErrors with the page's words, as urlState.ts writes a link's problems.
    const errors = parseScenario({ version: 2, steps: 0.5, dt: -1, effort: 'x', name: 3, gradient: 'y' });
    expect(errors.ok).toBe(false);
    const line = formatErrors(errors.ok ? [] : errors.errors, 3, (m) => word(m) ?? m);
    expect(line).toBe(
      'name muss Text sein, war 3; steps muss eine ganze Zahl sein, war 0,5; dt muss größer als 0 und höchstens 1000 sein, war -1 (und 2 weitere)',
    );
    expect(word(`The link’s scenario could not be used: ${line}. Showing the lecture example.`)).toBe(
      `Das Szenario des Links war nicht verwendbar: ${line}. Gezeigt wird das Beispiel der Vorlesung.`,
    );
    // A count in the core's digit groups (a {group} part) takes German's.
    expect(word('has 1,000 more problems (not listed)')).toBe(
      'hat 1.000 weitere Probleme (nicht aufgeführt)',
    );
    expect(
      word(
        "needs about 48,200 MB (the trajectory of 60 steps on the 64 × 64 grid and the optimizer's vectors of 483,840 controls), above the 1,024 MB a smoke run may take: fewer steps, fewer cells or a coarser control mode",
      ),
    ).toMatch(/^braucht etwa 48\.200 MB .* mit 483\.840 Steuergrößen\), über den 1\.024 MB,/);
    expect(word('must be at most 200 characters, got 1,234,567')).toBe(
      'darf höchstens 200 Zeichen lang sein, war 1.234.567',
    );
  });
});
