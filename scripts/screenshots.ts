// Makes the README's screenshots from the built app (run `npx vite build` first, then
// `npx tsx scripts/screenshots.ts`): the lecture after a drag, and the god-forces preset with its
// keyframes and force arrows. Uses Debian's Chromium, like the browser tests.
import { chromium } from '@playwright/test';
import { spawn } from 'node:child_process';
import { CHROMIUM_ARGS } from '../playwright.config.ts';

const PORT = 4191;
const server = spawn(
  'node',
  [
    'node_modules/vite/bin/vite.js',
    'preview',
    '--host',
    '127.0.0.1',
    '--port',
    String(PORT),
    '--strictPort',
    '--bypass-lock',
  ],
  { stdio: 'ignore' },
);
try {
  await new Promise((r) => setTimeout(r, 1500));
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  await page.goto(`http://127.0.0.1:${PORT}/`);
  await page.getByTestId('preset').selectOption('god-forces');
  await page.waitForTimeout(2500);
  await page.screenshot({ path: 'docs/screenshot.png' });
  await page.screenshot({ path: 'docs/screenshot-full.png', fullPage: true });
  const phone = await browser.newPage({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 2 });
  await phone.goto(`http://127.0.0.1:${PORT}/`);
  await phone.waitForTimeout(2500);
  await phone.screenshot({ path: '/tmp/phone.png' });
  await browser.close();
} finally {
  server.kill();
}
