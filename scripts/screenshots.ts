// Makes the README's screenshots from the built app (run `npx vite build` first, then
// `npx tsx scripts/screenshots.ts`): the god-forces preset with its keyframes and force arrows, and
// presentation mode at 1280×720 on the lecture (docs/presentation.png). Uses Debian's Chromium, like
// the browser tests.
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
  // Presentation mode as a projector shows it: 1280×720 at device scale 1, a few iterations in.
  const projector = await browser.newPage({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });
  await projector.goto(`${server.url}?present=1`);
  await projector
    .getByTestId('readout-iteration')
    .filter({ hasText: /^[4-9]$/ })
    .waitFor({ timeout: 20_000 });
  await projector.getByTestId('play').click();
  await projector.getByTestId('play').filter({ hasText: 'Play' }).waitFor();
  await projector.screenshot({ path: 'docs/presentation.png' });
  const phone = await browser.newPage({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 2 });
  await phone.goto(server.url);
  await phone.waitForTimeout(2500);
  await phone.screenshot({ path: '/tmp/phone.png' });
  await browser.close();
} finally {
  server.stop();
}
