import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS } from '../playwright.config.ts';
import { startPreview } from './preview.ts';
const server = await startPreview();
try {
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
  for (const [w, h] of [[1280, 720], [1024, 768], [390, 844]] as const) {
    const page = await browser.newPage({ viewport: { width: w, height: h } });
    await page.goto(server.url);
    await page.getByTestId('lesson').waitFor({ timeout: 30000 });
    await page.getByTestId('keyframe-list').waitFor({ state: 'attached', timeout: 30000 });
    await page.screenshot({ path: `/tmp/shot-${w}.png`, fullPage: true });
    await page.close();
  }
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  await page.route(/(lessonPanel|keyframePanel|landscapeChart|sensitivityTable|stabilityGauge)-[^/]*\.js$/, () => undefined);
  await page.goto(server.url);
  await page.locator('[data-testid="main-chart"] .main-svg').first().waitFor({ timeout: 30000 });
  await page.screenshot({ path: `/tmp/shot-loading.png`, fullPage: true });
  await page.unroute(/(lessonPanel|keyframePanel|landscapeChart|sensitivityTable|stabilityGauge)-[^/]*\.js$/);
  const p2 = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  await p2.route(/discontinuityLab-[^/]*\.js$/, (r) => r.abort('failed'));
  await p2.goto(server.url);
  await p2.locator('[data-testid="main-chart"] .main-svg').first().waitFor({ timeout: 30000 });
  await p2.getByTestId('lab-toggle').click();
  await p2.getByText('could not be loaded').waitFor({ timeout: 20000 });
  await p2.screenshot({ path: `/tmp/shot-failed.png` });
  await browser.close();
} finally {
  server.stop();
}
