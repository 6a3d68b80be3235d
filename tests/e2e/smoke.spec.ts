// Smoke test: the built page loads in Chromium with no console errors.
import { expect, test } from '@playwright/test';

test('page loads without console errors', async ({ page }) => {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/');
  await expect(page.locator('#app')).toContainText('Spacetime Control');
  expect(errors).toEqual([]);
});
