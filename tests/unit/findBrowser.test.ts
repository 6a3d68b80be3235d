/**
 * The test browser lookup (scripts/find-browser.ts, issue 9 §3): $CHROMIUM_PATH first, then
 * Playwright's cache (newest revision first), then the system's Chromium; a missing or non-executable
 * $CHROMIUM_PATH is not silently replaced by another browser.
 */
import { chmodSync, mkdirSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterEach, describe, expect, test } from 'vitest';
import { findBrowser } from '../../scripts/find-browser.ts';

const saved = {
  CHROMIUM_PATH: process.env.CHROMIUM_PATH,
  PLAYWRIGHT_BROWSERS_PATH: process.env.PLAYWRIGHT_BROWSERS_PATH,
};
afterEach(() => {
  for (const [k, v] of Object.entries(saved)) {
    if (v === undefined) delete process.env[k];
    else process.env[k] = v;
  }
});

/** An executable stub file at dir/...parts. */
function stub(dir: string, ...parts: string[]): string {
  const path = join(dir, ...parts);
  mkdirSync(join(path, '..'), { recursive: true });
  writeFileSync(path, '#!/bin/sh\n');
  chmodSync(path, 0o755);
  return path;
}

describe('findBrowser', () => {
  test('$CHROMIUM_PATH wins over everything else', () => {
    const dir = mkdtempSync(join(tmpdir(), 'stc-browser-'));
    process.env.CHROMIUM_PATH = stub(dir, 'my-chrome');
    process.env.PLAYWRIGHT_BROWSERS_PATH = dir;
    stub(dir, 'chromium-1200', 'chrome-linux64', 'chrome');
    expect(findBrowser()).toEqual({ path: join(dir, 'my-chrome'), source: '$CHROMIUM_PATH' });
  });

  test('a $CHROMIUM_PATH that is not executable gives none (the script then says so)', () => {
    const dir = mkdtempSync(join(tmpdir(), 'stc-browser-'));
    writeFileSync(join(dir, 'not-executable'), '');
    process.env.CHROMIUM_PATH = join(dir, 'not-executable');
    expect(findBrowser()).toBeNull();
  });

  test("Playwright's cache comes next, newest revision first", () => {
    delete process.env.CHROMIUM_PATH;
    const dir = mkdtempSync(join(tmpdir(), 'stc-browser-'));
    process.env.PLAYWRIGHT_BROWSERS_PATH = dir;
    stub(dir, 'chromium-999', 'chrome-linux', 'chrome');
    const newest = stub(dir, 'chromium-1200', 'chrome-linux64', 'chrome');
    expect(findBrowser()).toEqual({ path: newest, source: "Playwright's cache" });
  });

  test('then the system Chromium (this machine has Debian’s)', () => {
    delete process.env.CHROMIUM_PATH;
    process.env.PLAYWRIGHT_BROWSERS_PATH = mkdtempSync(join(tmpdir(), 'stc-empty-'));
    expect(findBrowser()).toEqual({ path: '/usr/bin/chromium', source: "Debian's chromium" });
  });
});
