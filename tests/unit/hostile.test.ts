/**
 * Hostile and unlucky scenario files and links (issue 10 §3): every case gives one short message (at
 * most three problems, each under ~300 characters, plus a count), in the app's reader (urlState.ts:
 * files and links) and in the CLI (--scenario), and nothing carries megabytes onwards. The size limit
 * is checked before a file is read. Timings are in `npm run bench` (bench/limits.bench.ts), not here.
 */
import { describe, expect, test } from 'vitest';
import { run } from '../../src/cli/run.ts';
import {
  LIMITS,
  formatErrors,
  lectureScenario,
  parseScenario,
  validateScenario,
} from '../../src/core/index.ts';
import { hashOf, importRefusal, scenarioFromHash, scenarioFromJson } from '../../src/ui/urlState.ts';

/** The hostile files of the issue, by name (built lazily: some are tens of MB). */
const HOSTILE: Record<string, () => string> = {
  'invalid JSON': () => '{"steps": 9, "dt": }',
  binary: () =>
    String.fromCharCode(0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13) + '\u0000'.repeat(500),
  'nested 10^6 deep': () => '['.repeat(1e6) + ']'.repeat(1e6),
  'nested objects 10^5 deep': () => '{"a":'.repeat(1e5) + '1' + '}'.repeat(1e5),
  '10^6 unknown fields': () => `{${Array.from({ length: 1e6 }, (_, i) => `"f${i}":1`).join(',')}}`,
  '10^6 keyframes': () =>
    JSON.stringify({ keyframes: Array.from({ length: 1e6 }, () => ({ step: 9, position: [16, 0] })) }),
  'steps 10^9': () => JSON.stringify({ steps: 1e9 }),
  '__proto__ keys': () =>
    '{"__proto__": {"steps": 5, "polluted": true}, "start": {"__proto__": {"x": 1}}, "keyframes": [{"step": 9, "position": [16, 0], "__proto__": {"weight": -1}}]}',
  '50 MB name': () => JSON.stringify({ name: 'x'.repeat(50e6) }),
};

/** What the app's reader says about a text (a file's or a link's). */
function appMessage(text: string): string {
  const r = scenarioFromJson(text);
  expect(r.ok).toBe(false);
  return r.ok ? '' : r.message;
}

/** Runs the CLI in-process on one file; the size is reported like statSync's. */
function cliOn(text: string): { code: number; stdout: string; stderr: string } {
  let stdout = '';
  let stderr = '';
  const code = run(['scenario', '--scenario', 'hostile.json'], {
    stdout: (t) => void (stdout += t),
    stderr: (t) => void (stderr += t),
    readFile: () => text,
    fileSize: () => Buffer.byteLength(text, 'utf8'),
  });
  return { code, stdout, stderr };
}

describe('each hostile file gives one short message, in the app and the CLI', () => {
  for (const [name, make] of Object.entries(HOSTILE)) {
    test(name, () => {
      const text = make();
      const bytes = Buffer.byteLength(text, 'utf8');
      // The app: files over the limit are refused before reading; smaller ones get a short message.
      const refusal = importRefusal(`${name}.json`, bytes);
      if (bytes > LIMITS.maxScenarioBytes) {
        expect(refusal).toMatch(/ is [\d.]+ MB: a scenario file may be at most 1 MB/);
      } else {
        expect(refusal).toBeNull();
        const message = appMessage(text);
        expect(message.length).toBeGreaterThan(10);
        expect(message.length).toBeLessThan(1000);
      }
      // A link holding the same text (no 1 MB refusal at import there: the hash limit or the checks).
      const link = scenarioFromHash(`#scenario=${encodeURIComponent(text)}`);
      expect(link?.ok).toBe(false);
      if (link && !link.ok) expect(link.message.length).toBeLessThan(1000);
      // The CLI: exit 2, one line, nothing on stdout.
      const r = cliOn(text);
      expect(r.code).toBe(2);
      expect(r.stdout).toBe('');
      expect(r.stderr.trimEnd().split('\n')).toHaveLength(1);
      expect(r.stderr.length).toBeLessThan(600);
      if (bytes > LIMITS.maxScenarioBytes) expect(r.stderr).toMatch(/at most 1 MB/);
    });
  }

  test('deep nesting is refused before JSON.parse, in the app and the CLI', () => {
    expect(appMessage('[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]')).toBe(
      'it nests lists or objects deeper than 16 levels; a scenario needs 3',
    );
    expect(cliOn('{"a":'.repeat(17) + '1' + '}'.repeat(17)).stderr).toBe(
      'error: --scenario: "hostile.json" nests lists or objects deeper than 16 levels; a scenario needs 3\n',
    );
    // Brackets inside strings (even after an escaped quote) do not count.
    expect(scenarioFromJson(JSON.stringify({ name: '"[' + '['.repeat(100) })).ok).toBe(true);
  });

  test('the messages say what is wrong', () => {
    expect(appMessage(HOSTILE['invalid JSON']!())).toMatch(/^not JSON \(/);
    expect(appMessage(HOSTILE.binary!())).toMatch(/^not JSON \(/);
    expect(appMessage(HOSTILE['steps 10^9']!())).toBe(
      'steps must be at least 1 and at most 100000, got 1000000000',
    );
    expect(appMessage(JSON.stringify({ keyframes: Array.from({ length: 65 }, () => ({})) }))).toBe(
      'keyframes must hold 1 to 64 keyframes, got 65',
    );
    // A name over 200 characters: the message says how long it is, without quoting it.
    const long = appMessage(JSON.stringify({ name: 'x'.repeat(201) }));
    expect(long).toBe('name must be at most 200 characters, got 201');
    expect(appMessage(JSON.stringify({ name: 'x'.repeat(900_000) }))).toBe(
      'name must be at most 200 characters, got 900,000',
    );
    expect(cliOn(JSON.stringify({ name: 'x'.repeat(201) })).stderr).toBe(
      'error: --scenario hostile.json: name must be at most 200 characters, got 201\n',
    );
  });

  test('__proto__ keys are unknown fields and pollute nothing', () => {
    const message = appMessage(HOSTILE['__proto__ keys']!());
    expect(message).toMatch(/^__proto__ is not a scenario field \(known: name, steps/);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(({} as Record<string, unknown>).steps).toBeUndefined();
    // Inside a keyframe and start, too (when the top level is clean).
    const inner = parseScenario(
      JSON.parse(
        '{"start": {"__proto__": {"x": 1}}, "keyframes": [{"step": 9, "position": [16, 0], "__proto__": {}}]}',
      ),
    );
    expect(inner.ok).toBe(false);
    if (!inner.ok)
      expect(inner.errors.map((e) => e.field)).toEqual(['start.__proto__', 'keyframes[0].__proto__']);
  });

  test('10^6 unknown fields: ten listed, the rest counted, the known list given once', () => {
    const data = JSON.parse(
      `{${Array.from({ length: 200_000 }, (_, i) => `"f${i}":1`).join(',')}}`,
    ) as unknown;
    const r = parseScenario(data);
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.errors).toHaveLength(LIMITS.maxListedErrors + 1);
    expect(r.errors[LIMITS.maxListedErrors]!.omitted).toBe(200_000 - LIMITS.maxListedErrors);
    expect(r.errors.filter((e) => e.message.includes('known:'))).toHaveLength(1);
    const line = formatErrors(r.errors);
    expect(line).toMatch(
      /^f0 is not a scenario field \(known: .*\); f1 is not a scenario field; f2 is not a scenario field \(and 199,997 more\)$/,
    );
    expect(line.length).toBeLessThan(400);
    // The CLI counts the same way.
    const cli = cliOn(
      JSON.stringify(Object.fromEntries(Array.from({ length: 5000 }, (_, i) => [`g${i}`, 1]))),
    );
    expect(cli.stderr).toMatch(/: g0 is not a scenario field \(known: .*\) \(and 4,999 more\)\n$/);
  });

  test('long field names and values are clipped in messages', () => {
    const key = 'k'.repeat(10_000);
    const r = parseScenario({ [key]: 1 });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors[0]!.field).toBe(`${'k'.repeat(60)}… (10,000 characters)`);
    const errors = validateScenario({ ...lectureScenario(), controls: 'c'.repeat(5000) });
    expect(errors).toHaveLength(1);
    expect(errors[0]!.message.length).toBeLessThan(200);
    expect(errors[0]!.message).toMatch(
      /^must be one of initial-velocity, forces, both, got "c+… \(5,002 characters\)$/,
    );
  });

  test('a 100,000-character parameter key is reported with its real length, wherever it sits', () => {
    const key = 'k'.repeat(100_000);
    const clipped = `${'k'.repeat(60)}… (100,000 characters)`;
    const s = lectureScenario() as unknown as Record<string, unknown>;
    const withParam = { version: 2, ...s, params: { ...(s.params as object), [key]: 1 } };
    const r = parseScenario(withParam);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors[0]!.field).toBe(`params.${clipped}`);
    // The app's reader and the CLI say the same, never "(82 characters)" (the clip clipped again).
    const text = JSON.stringify(withParam);
    expect(appMessage(text)).toBe(
      `params.${clipped} is not a parameter of the system point-mass (known: gravity, drag, wind)`,
    );
    expect(cliOn(text).stderr).toContain(`params.${clipped} is not a parameter`);
    const inStart = parseScenario({
      ...withParam,
      params: s.params,
      start: { ...(s.start as object), [key]: 1 },
    });
    if (!inStart.ok) expect(inStart.errors[0]!.field).toBe(`start.${clipped}`);
    expect(inStart.ok).toBe(false);
  });

  test('links: over 3 MB refused undecoded, over 1 MB decoded refused, each with its size and limit', () => {
    const long = scenarioFromHash(`#scenario=${'%20'.repeat(1_100_000)}`);
    expect(long).toEqual({
      ok: false,
      message:
        'the link is 3.3 MB long; a link may be at most 3 MB (a scenario of at most 1 MB, as a file, percent-encoded)',
    });
    const justOver = scenarioFromHash(`#scenario=${'x'.repeat(3 * LIMITS.maxScenarioBytes - 8)}`);
    expect(justOver).toEqual({
      ok: false,
      message:
        'the link is 3,000,001 bytes long; a link may be at most 3 MB (a scenario of at most 1 MB, as a file, percent-encoded)',
    });
    // 2.5 MB of unencoded text is within the link's limit but twice the scenario's: said as such
    // (before, it was parsed whatever its size).
    const decoded = scenarioFromHash(
      `#scenario=${encodeURIComponent(' '.repeat(2_500_000))}`.replace(/%20/g, ' '),
    );
    expect(decoded).toEqual({
      ok: false,
      message: 'the link’s scenario is 2.5 MB (decoded); a scenario may be at most 1 MB, as a file',
    });
  });

  test('a name at the limit still loads, and its link stays short', () => {
    const s = { ...lectureScenario(), name: 'n'.repeat(LIMITS.maxTextLength) };
    const r = scenarioFromJson(JSON.stringify(s));
    expect(r.ok).toBe(true);
    expect(hashOf(s).length).toBeLessThan(1000);
  });

  test('an empty file is refused before reading, with a message', () => {
    expect(importRefusal('empty.json', 0)).toBe(
      'empty.json is empty: a scenario file holds one JSON object.',
    );
    expect(appMessage('')).toMatch(/^not JSON \(/);
    expect(cliOn('').stderr).toMatch(/^error: --scenario: "hostile\.json" is not valid JSON: /);
    expect(importRefusal('ok.json', LIMITS.maxScenarioBytes)).toBeNull();
    expect(importRefusal('big.json', LIMITS.maxScenarioBytes + 1)).toBe(
      'big.json is 1,000,001 bytes: a scenario file may be at most 1 MB (a real one is a few kB).',
    );
    expect(importRefusal('big.json', 1_200_000)).toBe(
      'big.json is 1.2 MB: a scenario file may be at most 1 MB (a real one is a few kB).',
    );
  });

  test('the CLI refuses an over-size file unread (its size only)', () => {
    let read = false;
    let stderr = '';
    const code = run(['solve', '--scenario', 'big.json'], {
      stdout: () => undefined,
      stderr: (t) => void (stderr += t),
      readFile: () => {
        read = true;
        return '{}';
      },
      fileSize: () => 11_200_000,
    });
    expect(code).toBe(2);
    expect(read).toBe(false);
    expect(stderr).toBe(
      'error: --scenario: "big.json" is 11.2 MB; a scenario file may be at most 1 MB (a real one is a few kB)\n',
    );
  });
});
