// Browser tests of the lecturer-facing polish: the header's subtitle says what the current system and
// preset optimize (src/ui/subtitle.ts), follows system and preset changes and Undo, is not rewritten
// during a drag, and stays in the page (visually hidden) in presentation mode. Every wait polls a
// condition with a bound.
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { openApp, targetCenter } from './helpers.ts';

const LECTURE = 'Gradient descent chooses the throw so the ball is at the target at step 9. Drag the target.';
const WHIP =
  'L-BFGS moves the held end of the rope so its tip is at the target at step 120. Drag the target.';
const HANG =
  'L-BFGS pushes every particle of the rope at every step so particle 8 is at the target at steps 50, 100, 150 and 200, keeping the pushes small. Drag a target.';
const BANK =
  'Gauss–Newton chooses the throw so the ball, bouncing off the floor and the ledge, is at the target at step 40. Drag the target.';

/** The scenario's system as the app holds it. */
async function systemOf(page: Page): Promise<string> {
  return page.evaluate(
    () =>
      (window as unknown as { __stc: { state(): { scenario: { system: string } } } }).__stc.state().scenario
        .system,
  );
}

test('the subtitle says what each system and preset optimizes, and follows the menus and Undo', async ({
  page,
}) => {
  const errors = await openApp(page);
  const subtitle = page.getByTestId('subtitle');
  await expect(subtitle).toHaveText(LECTURE);
  await page.getByTestId('system-select').selectOption('rope');
  await expect.poll(() => systemOf(page), { timeout: 15_000 }).toBe('rope');
  await expect(subtitle).toHaveText(WHIP);
  await page.getByTestId('preset').selectOption('rope-hang');
  await expect(subtitle).toHaveText(HANG);
  await page.getByTestId('system-select').selectOption('bounce');
  await expect(subtitle).toHaveText(BANK);
  // Undo returns to the rope's hang preset, and its sentence with it.
  await page.getByTestId('undo').click();
  await expect(subtitle).toHaveText(HANG);
  // Back to the point mass: its first preset is the lecture.
  await page.getByTestId('system-select').selectOption('point-mass');
  await expect(subtitle).toHaveText(LECTURE);
  expect(errors).toEqual([]);
});

test('a drag rewrites no subtitle; presentation mode keeps it for screen readers only', async ({ page }) => {
  await openApp(page);
  const subtitle = page.getByTestId('subtitle');
  await expect(subtitle).toHaveText(LECTURE);
  // Count every change of the subtitle's DOM from here on.
  await page.evaluate(() => {
    const el = document.querySelector('[data-testid="subtitle"]')!;
    const w = window as unknown as { subtitleWrites: number };
    w.subtitleWrites = 0;
    new MutationObserver((records) => (w.subtitleWrites += records.length)).observe(el, {
      childList: true,
      characterData: true,
      subtree: true,
    });
  });
  const start = await page.evaluate(
    () =>
      (window as unknown as { __stc: { state(): { targets: { x: number }[] } } }).__stc.state().targets[0]!.x,
  );
  const c = await targetCenter(page);
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(c.x + 8 * i, c.y - 4 * i);
  await page.mouse.up();
  // The drag changed the scenario (the target moved) ...
  await expect
    .poll(() =>
      page.evaluate(
        () =>
          (window as unknown as { __stc: { state(): { targets: { x: number }[] } } }).__stc.state()
            .targets[0]!.x,
      ),
    )
    .toBeGreaterThan(start + 1);
  // ... but not the sentence, so the subtitle was never written.
  await expect(subtitle).toHaveText(LECTURE);
  expect(await page.evaluate(() => (window as unknown as { subtitleWrites: number }).subtitleWrites)).toBe(0);
  // Presentation mode: the header's brand is clipped to 1 px (the room knows what it is looking at),
  // but the sentence stays in the document for screen readers.
  await page.keyboard.press('f');
  await expect(page.locator('html')).toHaveAttribute('data-present', /.*/);
  await expect
    .poll(async () => {
      const box = await subtitle.evaluate((el) => el.closest('.brand')!.getBoundingClientRect());
      return box.width <= 1 && box.height <= 1;
    })
    .toBe(true);
  await expect(subtitle).toHaveText(LECTURE);
});
