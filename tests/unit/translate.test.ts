// The page's catalogue lookup (src/ui/translate.ts): exact texts, patterns whose parts are translated
// in turn, the most specific pattern first, numbers in the worker's sentences given a decimal comma
// (but not a count the page grouped itself), and the German catalogue's own patterns compiling.
import { describe, expect, it } from 'vitest';
import de from '../../src/ui/i18n/de.ts';
import { translator } from '../../src/ui/translate.ts';
import { limitText } from '../../src/ui/views/readout.ts';
import { bounceSummary } from '../../src/ui/views/surfaces.ts';
import { numberLocale } from '../../src/ui/numberLocale.ts';
import { notANumber } from '../../src/ui/form.ts';
import { LOCK_REASON } from '../../src/ui/locks.ts';
import { lockList } from '../../src/ui/lockRules.ts';
import type { LockPart } from '../../src/ui/pageParts.ts';
import { CHOICE_FIELDS, FIELDS, systemFields } from '../../src/ui/fields.ts';
import { OPTIMIZERS } from '../../src/core/optimizerMethods.ts';
import { loadSystems, PRESETS, SYSTEMS } from '../../src/core/systems/index.ts';
import type { Catalogue } from '../../src/ui/translate.ts';
import type { Contact } from '../../src/core/system.ts';

const cat: Catalogue = {
  lang: 'de',
  strings: { Paused: 'Angehalten', adjoint: 'adjungiert' },
  patterns: {
    'step {k}': 'Schritt {k}',
    'step {k} of {n}': 'Schritt {k} von {n}',
    'Gradient by {how}': 'Gradient durch {how}',
    'Stopped: {why}': 'Angehalten: {why}',
    'grew to {v}': 'wuchs auf {v}',
    'Grid {count} steps': 'Gitter {count} Schritte',
  },
};

describe('translator', () => {
  const word = translator(cat, true);
  it('translates whole texts and keeps the white space around them', () => {
    expect(word(' Paused\n')).toBe(' Angehalten\n');
    expect(word('Unknown words')).toBeNull();
    expect(word('1.5')).toBeNull();
  });
  it('takes the most specific pattern, whatever the catalogue order', () => {
    expect(word('step 120 of 120')).toBe('Schritt 120 von 120');
    expect(word('step 9')).toBe('Schritt 9');
  });
  it('translates a pattern’s parts, exactly or by another pattern', () => {
    expect(word('Gradient by adjoint')).toBe('Gradient durch adjungiert');
    expect(word('Stopped: grew to 2.5e+8')).toBe('Angehalten: wuchs auf 2,5e+8');
  });
  it('translates a list part item by item, and only when every item translates', () => {
    const lists = translator(
      {
        lang: 'de',
        strings: { tip: 'Spitze' },
        patterns: { 'on {list}': 'auf {list}', 'step {k}': 'Schritt {k}' },
      },
      true,
    );
    expect(lists('on tip, step 3, 2.5')).toBe('auf Spitze, Schritt 3, 2,5');
    expect(lists('on tip, elbow')).toBe('auf tip, elbow');
  });
  it('gives a number part the decimal comma, but not a count', () => {
    expect(word('grew to 100.84')).toBe('wuchs auf 100,84');
    expect(word('Grid 33.489 steps')).toBe('Gitter 33.489 Schritte');
    expect(translator(cat, false)('grew to 100.84')).toBe('wuchs auf 100.84');
  });
  it('compiles the German catalogue, every pattern matching its own key', () => {
    const deWord = translator(de, true);
    for (const [from, to] of Object.entries(de.patterns ?? {})) {
      const names = [...from.matchAll(/\{(\w+)\}/g)].map((m) => m[1]!);
      // Each placeholder filled with a token no entry translates.
      const filled = names.reduce((acc, n, i) => acc.replace(`{${n}}`, `Q${i}q`), from);
      const expected = names.reduce((acc, n, i) => acc.replaceAll(`{${n}}`, `Q${i}q`), to);
      expect(deWord(filled), from).toBe(expected);
    }
  });
});

describe('the iteration limit in German', () => {
  const word = translator(de, true);
  const history = { iterations: [0, 100, 200, 900, 1000], objective: [5.9, 2.1, 2.0, 1.843, 1.832] };
  it('the desk banner: evidence, the keyed bodies and the remedy, every sentence translated', () => {
    expect(word(limitText(history, 1000, 1.832413186479237, ['tip', 'particle 8']))).toBe(
      'Am Limit von 1000 Iterationen angehalten, nicht konvergiert (φ = 1,83241). Es fällt noch langsam: ' +
        'φ sank über die letzten 100 Iterationen von 1,843 auf 1,832 (0,57 %). Die Keyframes liegen auf 2 ' +
        'verschiedenen Körpern (Spitze, Teilchen 8), die ihre Ziele nur gemeinsam erreichen: wo diese Ziele ' +
        'gegeneinander ziehen, gewinnt jeder Schritt wenig, und das Beste ist vielleicht ein Kompromiss, dem ' +
        'sich das Verfahren langsam nähert. Das Iterationslimit in den Einstellungen erhöhen, um ' +
        'weiterzumachen, oder einen Keyframe verschieben.',
    );
    const flat = word(limitText({ iterations: [], objective: [] }, 50, 0.5, ['tip']));
    expect(flat).toMatch(
      /^Am Limit von 50 Iterationen angehalten, nicht konvergiert \(φ = 0,5\)\. Jeder Schritt/,
    );
  });
  it('the projector banner, with and without the bodies', () => {
    expect(word(limitText(history, 1000, 1.832413186479237, ['tip', 'particle 8'], true))).toBe(
      'Nach 1000 Iterationen nicht konvergiert: Spitze und Teilchen 8 ziehen gegeneinander.',
    );
    expect(word(limitText(history, 1000, 1.8, ['tip', 'particle 8', 'particle 9'], true))).toBe(
      'Nach 1000 Iterationen nicht konvergiert: Keyframes auf 3 Körpern ziehen gegeneinander.',
    );
    expect(word(limitText({ iterations: [0, 1], objective: [2, 1] }, 2, 0.5, ['tip'], true))).toBe(
      'Nach 2 Iterationen nicht konvergiert, φ fällt noch: das Limit in den Einstellungen erhöhen.',
    );
    expect(word(limitText({ iterations: [], objective: [] }, 2, 0.5, ['tip'], true))).toBe(
      'Nach 2 Iterationen nicht konvergiert: das Limit in den Einstellungen erhöhen oder einen Keyframe verschieben.',
    );
  });
});

describe('the bounces in German', () => {
  const word = translator(de, true);
  const at = (surface: string, step: number, capped = false): Contact => ({
    surface,
    step,
    fraction: 0.5,
    body: 0,
    x: 0,
    y: 0,
    ...(capped ? { capped: true as const } : {}),
  });
  it('any number of contacts, with the count beyond the list and the marked ones', () => {
    expect(word(bounceSummary([]))).toBe('keine');
    expect(word(bounceSummary([at('floor', 14)]))).toBe('1 (Boden bei Schritt 14)');
    const five = [
      at('floor', 14),
      at('ledge', 31),
      at('right wall', 40),
      at('left wall', 52),
      at('floor', 60),
    ];
    expect(word(bounceSummary(five))).toBe(
      '5 (Boden bei Schritt 14, Sims bei Schritt 31, rechte Wand bei Schritt 40, … 2 weitere)',
    );
    // The page groups a count's digits in its language (formatCount) before the catalogue sees it.
    numberLocale.lang = 'de';
    const many = bounceSummary(five.slice(0, 3), { count: 1234, capped: 0 });
    numberLocale.lang = 'en';
    expect(word(many)).toBe(
      '1.234 (Boden bei Schritt 14, Sims bei Schritt 31, rechte Wand bei Schritt 40, … 1.231 weitere); 3 davon markiert',
    );
  });
  it('the cap of contacts per step', () => {
    const capped = [
      at('floor', 3, true),
      at('ledge side', 7, true),
      at('floor', 9, true),
      at('floor', 12, true),
    ];
    expect(word(bounceSummary(capped))).toBe(
      '4 (Boden bei Schritt 3, Simsseite bei Schritt 7, Boden bei Schritt 9, … 1 weitere); die Grenze der ' +
        'Kontakte je Schritt wurde in 4 Schritten (3, 7, 9, … 1 weiteren) erreicht: der Ball wurde bei seinem ' +
        'letzten Kontakt (Boden bei Schritt 3) für den Rest des Schritts angehalten, statt durch eine Fläche zu gehen',
    );
    expect(word(bounceSummary(capped.slice(0, 1)))).toMatch(/wurde in Schritt 3 erreicht: der Ball/);
  });
});

describe('a field’s and a lock’s messages in German', () => {
  const word = translator(de, true);
  it('bad text, a value out of range and what the field allows', () => {
    expect(word(notANumber('abc', 'a number from 0.001 to 10'))).toBe(
      '„abc“ ist keine Zahl; eine Zahl von 0,001 bis 10 eingeben.',
    );
    expect(word(notANumber(' ', 'a whole number from 1 to 100000'))).toBe(
      'Einen Wert eingeben: eine ganze Zahl von 1 bis 100000.',
    );
    // The core's message (form.ts makes it the field's sentence after translating it).
    expect(word('must be at least 0.001 and at most 10, got 100')).toBe(
      'muss mindestens 0,001 und höchstens 10 sein, war 100',
    );
  });
  it('what a worksheet’s lock kept, one part or a list', () => {
    const sentence = (parts: LockPart[]) =>
      `${LOCK_REASON}: ${lockList(parts)} kept the link’s value${parts.length > 1 ? 's' : ''}.`;
    expect(word(sentence(['stepSize']))).toBe(
      'Durch den Link dieses Arbeitsblatts gesperrt (die Schrittweite): der Wert des Links bleibt.',
    );
    expect(word(sentence(['optimizer', 'stepSize', 'steps']))).toBe(
      'Durch den Link dieses Arbeitsblatts gesperrt (der Optimierer, die Schrittweite und N): die Werte des Links bleiben.',
    );
  });
});

describe('the settings in German', () => {
  const word = translator(de, true);
  it('every field, tool tip and choice of every system, preset, control mode and optimizer', async () => {
    await loadSystems();
    const texts = new Set<string>();
    const add = (...t: (string | undefined)[]): void => t.forEach((x) => x && texts.add(x));
    for (const f of FIELDS) add(f.label, f.help);
    for (const c of CHOICE_FIELDS) {
      add(c.label, c.help);
      c.options.forEach((o) => add(o.label));
    }
    for (const sys of SYSTEMS) {
      add(sys.title, sys.describe, `Physics: ${sys.title.toLowerCase()}`);
      const { numbers, choices } = systemFields(sys);
      for (const f of numbers) add(f.label, f.help);
      for (const c of choices) {
        add(c.label, c.help);
        c.options.forEach((o) => add(o.label));
      }
      sys.controlModes.forEach((m) => add(m.label));
      sys.targetShapes?.forEach((s) => add(s.label));
      sys.lessonText?.forEach((p) => add(p));
    }
    for (const p of PRESETS) add(p.label);
    for (const o of Object.values(OPTIMIZERS)) add(o.label, o.longName, o.stepSize.label, o.stepSize.help);
    const missing = [...texts].filter((t) => /[A-Za-z]{2}/.test(t) && word(t) === null);
    expect(missing).toEqual([]);
    // A pair's component keeps its translated sentence: "(x component)" around the German help.
    expect(word('Constant wind [wx, wy] in m/s (felt only through drag) (x component)')).toBe(
      'Konstanter Wind [wx, wy] in m/s (nur über den Widerstand spürbar) (x-Komponente)',
    );
  });
});
