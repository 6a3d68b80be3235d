// Makes the README's screenshots from the built app (run `npx vite build` first, then
// `npx tsx scripts/screenshots.ts`): the lecture after a drag, and the god-forces preset with its
// keyframes and force arrows. Uses Debian's Chromium, like the browser tests.
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS } from '../playwright.config.ts';
import { startPreview } from './preview.ts';

const server = await startPreview();
try {
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  await page.goto(server.url);
  await page.getByTestId('preset').selectOption('god-forces');
  await page.waitForTimeout(2500);
  await page.screenshot({ path: 'docs/screenshot.png' });
  await page.screenshot({ path: 'docs/screenshot-full.png', fullPage: true });
  const phone = await browser.newPage({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 2 });
  await phone.goto(server.url);
  await phone.waitForTimeout(2500);
  await phone.screenshot({ path: '/tmp/phone.png' });
  await browser.close();
} finally {
  server.stop();
}
