// Makes docs/smoke-letter.png, the smoke's screenshot in the README and docs/model.md: "Form a letter"
// at 1280×720 (device scale 1, as a projector shows it) after the smoke has formed the letter, the
// run paused so the numbers beside the image are those of the image. Run `npx vite build` first,
// then `npx tsx scripts/screenshot-smoke.ts`. Uses Debian's Chromium, like the browser tests.
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS } from '../playwright.config.ts';
import { startPreview } from './preview.ts';

/** Iterations of L-BFGS before the picture: the letter is legible from about 30 on. */
const ITERATIONS = Number(process.env.SHOT_ITERATIONS ?? 40);

const server = await startPreview();
try {
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });
  await page.goto(`${server.url}?preset=smoke-letter`);
  await page.getByTestId('field-info').filter({ hasText: 'controls' }).waitFor({ timeout: 60_000 });
  await page.waitForFunction(
    (n) => Number(document.querySelector('[data-testid="readout-iteration"]')?.textContent) >= n,
    ITERATIONS,
    { timeout: 600_000, polling: 500 },
  );
  await page.getByTestId('play').click();
  await page.getByTestId('play').filter({ hasText: 'Play' }).waitFor();
  // The image of the paused iterate is drawn on the next frame.
  await page.waitForFunction(() => new Promise((r) => requestAnimationFrame(() => r(true))));
  await page.screenshot({ path: 'docs/smoke-letter.png' });
  const text = await page.getByTestId('field-info').textContent();
  const iteration = await page.getByTestId('readout-iteration').textContent();
  console.log(`docs/smoke-letter.png: iteration ${iteration}; ${text?.replace(/\n/g, '; ')}`);
  await browser.close();
} finally {
  server.stop();
}
