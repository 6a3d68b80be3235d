// Browser tests of the lecturer-facing polish: the header's subtitle says what the current system and
// preset optimize (src/ui/subtitle.ts), follows system and preset changes and Undo, is not rewritten
// during a drag, and stays in the page (visually hidden) in presentation mode. Every wait polls a
// condition with a bound.
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { openApp, targetCenter } from './helpers.ts';

const LECTURE = 'Gradient descent chooses the throw so the ball is at the target at step 9. Drag the target.';
const WHIP =
  'L-BFGS moves the held end of the rope so its tip is at the target at step 120. Nothing limits the hand’s speed (effort weight 0), so it may move faster than a real hand could. Drag the target.';
const HANG =
  'L-BFGS pushes every particle of the rope at every step so particle 8 is at the target at steps 50, 100, 150 and 200, keeping the pushes small. Drag a target.';
const BANK =
  'Gauss–Newton chooses the throw so the ball, with the floor to bounce off and the ledge in its way, is at the target at step 40. Drag the target.';

/** The scenario's system as the app holds it. */
async function systemOf(page: Page): Promise<string> {
  return page.evaluate(() => window.__stc.state().scenario.system);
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
  const start = await page.evaluate(() => window.__stc.state().targets[0]!.x);
  const c = await targetCenter(page);
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(c.x + 8 * i, c.y - 4 * i);
  await page.mouse.up();
  // The drag changed the scenario (the target moved) ...
  await expect.poll(() => page.evaluate(() => window.__stc.state().targets[0]!.x)).toBeGreaterThan(start + 1);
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

interface Box {
  l: number;
  r: number;
  t: number;
  b: number;
  text: string;
}

/**
 * The drawn labels' boxes in page pixels: the timestep numbers (and how many the figure holds), then
 * the targets' and the start's labels.
 */
async function labelBoxes(page: Page): Promise<{ inData: number; numbers: Box[]; others: Box[] }> {
  return page.evaluate(() => {
    const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
      data?: { name?: string; text?: string[] }[];
    };
    const data = gd.data ?? [];
    const index = (name: string): number => data.findIndex((d) => d.name === name);
    const boxesOf = (i: number): { l: number; r: number; t: number; b: number; text: string }[] => {
      const out: { l: number; r: number; t: number; b: number; text: string }[] = [];
      for (const g of gd.querySelectorAll('.scatterlayer > g.trace')) {
        const datum = (g as Element & { __data__?: { trace?: { index?: number } }[] }).__data__;
        if (datum?.[0]?.trace?.index !== i) continue;
        for (const t of g.querySelectorAll('g.textpoint > text')) {
          if ((t.textContent ?? '').trim() === '') continue; // a blank entry: no number written
          const r = t.getBoundingClientRect();
          out.push({ l: r.left, r: r.right, t: r.top, b: r.bottom, text: t.textContent ?? '' });
        }
      }
      return out;
    };
    const numbers = index('timesteps');
    return {
      // The numbers written (the trace's blank entries stand for numbers left out).
      inData: numbers >= 0 ? (data[numbers]!.text ?? []).filter((t) => t.trim() !== '').length : -1,
      numbers: boxesOf(numbers),
      others: [...boxesOf(index('target')), ...boxesOf(index('start'))],
    };
  });
}

/** Pairs of drawn boxes that overlap (by more than half a pixel each way). */
function overlaps(boxes: Box[]): string[] {
  const out: string[] = [];
  for (let i = 0; i < boxes.length; i++)
    for (let j = i + 1; j < boxes.length; j++) {
      const a = boxes[i]!;
      const b = boxes[j]!;
      if (Math.min(a.r, b.r) - Math.max(a.l, b.l) > 0.5 && Math.min(a.b, b.b) - Math.max(a.t, b.t) > 0.5)
        out.push(`${a.text}/${b.text}`);
    }
  return out;
}

for (const viewport of [
  { width: 1280, height: 720 },
  { width: 390, height: 844 },
]) {
  test(`the rope hang's labels do not overlap: numbers, targets, start (${viewport.width}×${viewport.height})`, async ({
    page,
  }) => {
    await page.setViewportSize(viewport);
    await openApp(page);
    await page.getByTestId('system-select').selectOption('rope');
    await expect(page.getByTestId('subtitle')).toHaveText(WHIP);
    await page.getByTestId('preset').selectOption('rope-hang');
    await expect(page.getByTestId('subtitle')).toHaveText(HANG);
    // The chart has drawn the hang (its four targets) before the pause: paused at once, the chart
    // can keep the previous preset's drawing (reported; not this test's subject).
    await expect.poll(async () => (await labelBoxes(page)).others.length, { timeout: 20_000 }).toBe(5);
    // Paused past the first iterates: there the tip's path lies on the start's and the targets'
    // labels, and every number is rightly left out (a loaded machine pauses sooner than a quiet one).
    await expect
      .poll(() => page.evaluate(() => window.__stc.state().iteration), { timeout: 60_000 })
      .toBeGreaterThanOrEqual(20);
    // Paused, the chart's next Plotly call spaces the numbers afresh on the arc it shows.
    await page.getByTestId('play').click();
    await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
    await expect
      .poll(
        async () => {
          const { inData, numbers, others } = await labelBoxes(page);
          // Every number of the figure drawn, fewer than the 21 of 0, 10, …, 200, none on another,
          // none on a target's label (four of them at one place) or the start's.
          if (inData <= 0 || numbers.length !== inData) return `not drawn yet (${inData})`;
          if (inData >= 21) return `all ${inData} numbers drawn`;
          if (others.length !== 5) return `${others.length} target and start labels`;
          return overlaps([...numbers, ...others]);
        },
        { timeout: 20_000 },
      )
      .toEqual([]);
  });
}

test("the rope hang at the teaching pace (2 it/s): no drawn iterate's numbers overlap each other or a target's label", async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await openApp(page);
  await page.getByTestId('system-select').selectOption('rope');
  await expect(page.getByTestId('subtitle')).toHaveText(WHIP);
  await page.getByTestId('preset').selectOption('rope-hang');
  await expect(page.getByTestId('subtitle')).toHaveText(HANG);
  await expect(page.getByTestId('speed-label')).toHaveText('2 it/s');
  await expect.poll(async () => (await labelBoxes(page)).others.length, { timeout: 20_000 }).toBe(5);
  // From here on, after every animation frame: the drawn numbers' and labels' boxes, and any overlap,
  // with the iteration the readout shows (a frame Plotly has not finished drawing is skipped).
  await page.evaluate(() => {
    const w = window as unknown as { __overlaps: string[]; __iterations: Set<string>; __watch: boolean };
    w.__overlaps = [];
    w.__iterations = new Set();
    w.__watch = true;
    const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
      data?: { name?: string }[];
    };
    const boxes = (name: string): { l: number; r: number; t: number; b: number; text: string }[] => {
      const i = (gd.data ?? []).findIndex((d) => d.name === name);
      const out: { l: number; r: number; t: number; b: number; text: string }[] = [];
      for (const g of gd.querySelectorAll('.scatterlayer > g.trace')) {
        const datum = (g as Element & { __data__?: { trace?: { index?: number } }[] }).__data__;
        if (i < 0 || datum?.[0]?.trace?.index !== i) continue;
        for (const t of g.querySelectorAll('g.textpoint > text')) {
          if ((t.textContent ?? '').trim() === '') continue; // a blank entry: no number written
          const r = t.getBoundingClientRect();
          if (r.width > 0)
            out.push({ l: r.left, r: r.right, t: r.top, b: r.bottom, text: t.textContent ?? '' });
        }
      }
      return out;
    };
    const tick = (): void => {
      if (!w.__watch) return;
      const iteration = document.querySelector('[data-testid="readout-iteration"]')?.textContent ?? '';
      w.__iterations.add(iteration);
      const all = [...boxes('timesteps'), ...boxes('target'), ...boxes('start')];
      for (let a = 0; a < all.length; a++)
        for (let b = a + 1; b < all.length; b++) {
          const p = all[a]!;
          const q = all[b]!;
          if (Math.min(p.r, q.r) - Math.max(p.l, q.l) > 0.5 && Math.min(p.b, q.b) - Math.max(p.t, q.t) > 0.5)
            w.__overlaps.push(`iteration ${iteration}: ${p.text}/${q.text}`);
        }
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  // Six iterates drawn at 2 it/s (about 3 s), each watched at every frame it was on screen.
  await expect
    .poll(() => page.evaluate(() => (window as unknown as { __iterations: Set<string> }).__iterations.size), {
      timeout: 30_000,
    })
    .toBeGreaterThanOrEqual(7);
  const overlaps = await page.evaluate(() => {
    const w = window as unknown as { __overlaps: string[]; __watch: boolean };
    w.__watch = false;
    return [...new Set(w.__overlaps)];
  });
  expect(overlaps).toEqual([]);
});
