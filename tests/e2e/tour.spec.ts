// The lecture tour (issue 21 §1, docs/tour.md) walked as a lecturer with a clicker would, keys only,
// at 1280×720 and 1024×768: at every stop the page does not scroll, no text is under 18 px, nothing
// is clipped by its box or the screen, the stop's boxes do not overlap, and the numbers are the
// lecture's (the slides' φ and gradient at iterations 0–5, the landscape's 1/81, the divergence).
// Back keys and a link to a stop open the same place. TOUR_SCREENSHOTS=1 also writes docs/tour-*.png.
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { openApp } from './helpers.ts';
import { screenProblems as screenCheck } from './screenCheck.ts';

/** What opening the tour waits for (its own waits are long: the first stop brings its preset and views). */
const tourShown = (page: Page): Promise<void> =>
  expect(page.getByTestId('tour-bar')).toBeVisible({ timeout: 60_000 });

/** The slides' φ and gradient per iteration (tests/unit/lecture.test.ts has every cell). */
const LECTURE: { objective: number; gradient: [number, number] }[] = [
  { objective: 100.84, gradient: [-126, 129.6] },
  { objective: 38.762896, gradient: [78.12, -80.352] },
  { objective: 14.900457222, gradient: [-48.4344, 49.81824] },
  { objective: 5.7277357563, gradient: [30.029328, -30.8873088] },
  { objective: 2.2017416247, gradient: [-18.61818336, 19.150131456] },
  { objective: 0.8463494805, gradient: [11.543273683, -11.8730815] },
];

/**
 * The slides' table at iterations 0 and 1 as the presentation table must print it (x, y, ẋ, ẏ at
 * steps 0–9, the gradient, φ): their exact decimals in full (38.704, −10.296), not 4 digits (38.70).
 */
const SLIDE_TABLE: Record<number, { rows: string[]; gradient: [string, string]; objective: string }> = {
  0: {
    rows: [
      '0 1 2 3 4 5 6 7 8 9',
      '0 40 70.2 90.6 101.2 102 93 74.2 45.6 7.2',
      '1 1 1 1 1 1 1 1 1 1',
      '40 30.2 20.4 10.6 0.8 -9 -18.8 -28.6 -38.4 -48.2',
    ],
    gradient: ['-126', '129.6'],
    objective: '100.84',
  },
  1: {
    rows: [
      '0 2.26 4.52 6.78 9.04 11.3 13.56 15.82 18.08 20.34',
      '0 38.704 67.608 86.712 96.016 95.52 85.224 65.128 35.232 -4.464',
      '2.26 2.26 2.26 2.26 2.26 2.26 2.26 2.26 2.26 2.26',
      '38.704 28.904 19.104 9.304 -0.496 -10.296 -20.096 -29.896 -39.696 -49.496',
    ],
    gradient: ['78.12', '-80.352'],
    objective: '38.762896',
  },
};

/** The presentation table as printed: its first `rows` rows' step cells, the gradient, φ (− as -). */
function printedTable(
  page: Page,
  rows: number,
): Promise<{ rows: string[]; gradient: string[]; objective: string }> {
  return page.evaluate((n) => {
    const text = (el: Element | null): string => (el?.textContent ?? '').trim().replace(/\u2212/g, '-');
    const table = document.querySelector('[data-testid="sensitivity-table"]');
    const trs = [...(table?.querySelectorAll('tbody tr') ?? [])].slice(0, n);
    return {
      rows: trs.map((tr) => [...tr.querySelectorAll('td[data-step]')].map(text).join(' ')),
      gradient: ['gradient-c1', 'gradient-c2'].map((id) =>
        text(document.querySelector(`[data-testid="${id}"]`)),
      ),
      objective: text(document.querySelector('[data-testid="table-objective"]')),
    };
  }, rows);
}

/** Stops whose screenshot goes into docs/ (at 1280×720). */
const SHOTS = new Set(['discretize', 'recursion', 'table-1', 'trajectories', 'landscape', 'lab']);

interface Stc {
  iteration: number | null;
  objective: number | null;
  gradient: number[];
  playing: boolean;
  current: boolean;
  stop: string | null;
  scenario: { system: string };
}
const stc = (page: Page): Promise<Stc> => page.evaluate(() => window.__stc.state());

/** The boxes that must show all they hold at a tour's stop (none scrolls there). */
const TOUR_SCROLLERS = [
  '.lesson-body',
  '.table-scroll',
  '.lab-summary',
  '.tour-bar',
  '.readout',
  '.compromise',
];

/**
 * What is wrong with the screen as shown: page scrolling, text under 18 px, text outside its
 * clipping box or the screen, a scroller with hidden overflow (screenCheck.ts), the stop's boxes
 * overlapping.
 */
async function screenProblems(page: Page): Promise<string[]> {
  return [...(await screenCheck(page, [], TOUR_SCROLLERS)), ...(await overlappingBoxes(page))];
}

/** The stop's boxes that lie on top of each other, each pair a line. */
function overlappingBoxes(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const problems: string[] = [];
    const de = document.documentElement;
    const shown = (el: Element): boolean => {
      const r = el.getBoundingClientRect();
      const cs = getComputedStyle(el);
      return r.width > 1 && r.height > 1 && cs.visibility !== 'hidden' && Number(cs.opacity) !== 0;
    };
    // The stop's boxes side by side, never on top of each other (the landscape and the lab take the stage's place).
    const view = de.dataset.presentView;
    const stage = view === 'landscape' ? '#landscape-slot' : view === 'lab' ? '#lab-slot' : '.stage';
    const boxes = ['.tour-bar', '.topbar', stage, 'section.readout', '#lesson-slot', '.table-card']
      .map((sel) => [sel, document.querySelector(sel)] as const)
      .filter((p): p is readonly [string, Element] => p[1] !== null && shown(p[1]));
    for (let i = 0; i < boxes.length; i++)
      for (let j = i + 1; j < boxes.length; j++) {
        const a = boxes[i]![1].getBoundingClientRect();
        const b = boxes[j]![1].getBoundingClientRect();
        const w = Math.min(a.right, b.right) - Math.max(a.left, b.left);
        const h = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
        if (w > 2 && h > 2)
          problems.push(`${boxes[i]![0]} overlaps ${boxes[j]![0]} by ${Math.round(w)}×${Math.round(h)}`);
      }
    return problems;
  });
}

/** The tour bar's "k/n · title" and the stop's id (the link's stop number is k). */
async function where(page: Page): Promise<{ k: number; n: number; text: string }> {
  const text = (await page.getByTestId('tour-where').textContent()) ?? '';
  const m = /^(\d+)\/(\d+) · /.exec(text);
  return { k: Number(m?.[1]), n: Number(m?.[2]), text };
}

/** Waits until the stop shown has settled: its run where the stop puts it, its views drawn. */
async function settled(page: Page, title: string): Promise<void> {
  const table = /^\d+\/\d+ · The table, one iteration at a time · iteration (\d)/.exec(title);
  const lessonStop = /Discretize|Controls|Objective|Sensitivities|Update/.test(title);
  const iteration = table ? Number(table[1]) : /Trajectories/.test(title) ? 5 : lessonStop ? 0 : null;
  const message = `stop “${title}” settles`;
  if (iteration !== null) {
    await expect
      .poll(
        async () => {
          const s = await stc(page);
          return s.current && !s.playing ? s.iteration : null;
        },
        { timeout: 60_000, message },
      )
      .toBe(iteration);
    const s = await stc(page);
    const want = LECTURE[iteration]!;
    expect(Math.abs(s.objective! - want.objective)).toBeLessThanOrEqual(1e-8 * want.objective);
    expect(Math.abs(s.gradient[0]! - want.gradient[0])).toBeLessThanOrEqual(
      1e-8 * Math.abs(want.gradient[0]),
    );
    expect(Math.abs(s.gradient[1]! - want.gradient[1])).toBeLessThanOrEqual(
      1e-8 * Math.abs(want.gradient[1]),
    );
    // And the room reads them: the readout's φ is the slide's to the digits it prints.
    await expect
      .poll(async () => Number((await page.getByTestId('readout-objective').textContent()) ?? 'NaN'), {
        timeout: 20_000,
      })
      .toBeCloseTo(want.objective, 5);
    if (lessonStop)
      await expect(page.locator('.lesson-step:not([hidden]) h3')).toBeVisible({ timeout: 30_000 });
    // The table's stops: the slides' digits in the table itself, every cell of iterations 0 and 1.
    const slide = table ? SLIDE_TABLE[iteration] : undefined;
    if (slide)
      await expect
        .poll(() => printedTable(page, slide.rows.length), {
          timeout: 20_000,
          message: `${message}: the slides' table`,
        })
        .toEqual({ rows: slide.rows, gradient: slide.gradient, objective: slide.objective });
    return;
  }
  if (/landscape/.test(title)) {
    await expect.poll(async () => (await stc(page)).stop, { timeout: 60_000, message }).toBe('converged');
    await expect(page.getByTestId('landscape-caption')).toContainText('1/81', { timeout: 60_000 });
    await expect(page.getByTestId('landscape-caption')).toBeVisible();
    // The optimum and the whole path inside the plot.
    await expect
      .poll(
        () =>
          page.evaluate(() => {
            const gd = document.querySelector('[data-testid="landscape"]') as HTMLElement & {
              data?: { name?: string; x: number[]; y: number[] }[];
              _fullLayout?: { xaxis: { range: number[] }; yaxis: { range: number[] } };
            };
            const path = gd.data?.find((t) => t.name === 'path');
            const L = gd._fullLayout;
            if (!path || !L) return false;
            const [x0, x1] = L.xaxis.range as [number, number];
            const [y0, y1] = L.yaxis.range as [number, number];
            return path.x.every((x, i) => x >= x0 && x <= x1 && path.y[i]! >= y0 && path.y[i]! <= y1);
          }),
        { timeout: 30_000, message: 'the landscape shows the whole path' },
      )
      .toBe(true);
    return;
  }
  if (/diverges/.test(title)) {
    await expect.poll(async () => (await stc(page)).stop, { timeout: 60_000, message }).toBe('diverged');
    return;
  }
  if (/lab/.test(title)) {
    await expect(page.getByTestId('lab-summary')).not.toHaveText('', { timeout: 60_000 });
    await expect
      .poll(
        () =>
          page.evaluate(
            () =>
              (
                (document.querySelector('[data-testid="lab-chart"]') as { data?: unknown[] } | null)?.data ??
                []
              ).length,
          ),
        { timeout: 60_000, message },
      )
      .toBeGreaterThan(0);
    return;
  }
  if (/rope/.test(title)) {
    await expect(page.getByTestId('tour-facts')).toContainText('by the adjoint', { timeout: 60_000 });
    return;
  }
  // God forces, the compromise, the bounce: the run has stopped.
  await expect.poll(async () => (await stc(page)).stop, { timeout: 90_000, message }).not.toBeNull();
}

for (const [width, height] of [
  [1280, 720],
  [1024, 768],
] as const) {
  test.describe(`the lecture tour at ${width}×${height}`, () => {
    test.use({ viewport: { width, height }, deviceScaleFactor: 1 });

    test('walked with a clicker’s keys: every stop fits, reads at 18 px and shows the lecture’s numbers', async ({
      page,
    }) => {
      test.setTimeout(900_000);
      const errors = await openApp(page, '/?tour=1', tourShown);
      const { n } = await where(page);
      expect(n).toBeGreaterThanOrEqual(16);
      // A clicker sends PageDown mostly; some send → or N.
      const nextKeys = ['PageDown', 'ArrowRight', 'n'];
      for (let k = 1; k <= n; k++) {
        await expect(page.getByTestId('tour-where')).toHaveText(new RegExp(`^${k}/${n} · `));
        expect(new URL(page.url()).searchParams.get('stop')).toBe(String(k));
        const { text } = await where(page);
        await settled(page, text);
        await expect
          .poll(() => screenProblems(page), { timeout: 20_000, message: `stop ${text}` })
          .toEqual([]);
        // A new stop starts at its top.
        expect(await page.evaluate(() => window.scrollY)).toBe(0);
        if (process.env.TOUR_SCREENSHOTS && width === 1280) {
          const id = text.includes('iteration') ? `table-${/iteration (\d)/.exec(text)![1]}` : null;
          const stopId = id ?? (await page.evaluate(() => document.documentElement.dataset.tourViews)) ?? '';
          const shot =
            id ??
            (
              { 'Discretize:': 'discretize', 'Sensitivities: the recursion:': 'recursion' } as Record<
                string,
                string
              >
            )[text.replace(/^\d+\/\d+ · /, '')] ??
            (stopId === 'landscape' || stopId === 'lab' || stopId === 'trajectories' ? stopId : null);
          if (shot && SHOTS.has(shot)) await page.screenshot({ path: `docs/tour-${shot}.png` });
        }
        if (k < n) await page.keyboard.press(nextKeys[k % nextKeys.length]!);
      }
      // The last stop holds on a further PageDown; back keys go back a stop each.
      await page.keyboard.press('PageDown');
      await expect(page.getByTestId('tour-where')).toHaveText(new RegExp(`^${n}/${n} · `));
      await page.keyboard.press('PageUp');
      await expect(page.getByTestId('tour-where')).toHaveText(new RegExp(`^${n - 1}/${n} · `));
      await page.keyboard.press('ArrowLeft');
      await page.keyboard.press('b');
      await expect(page.getByTestId('tour-where')).toHaveText(new RegExp(`^${n - 3}/${n} · `));
      expect(errors).toEqual([]);
    });
  });
}

test.describe('the tour’s link and keys', () => {
  test.use({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });

  test('a link opens a table row; back steps to the row before; the tour ends and the keys walk the lesson again', async ({
    page,
  }) => {
    const errors = await openApp(page, '/?tour=1&stop=11', tourShown);
    await expect(page.getByTestId('tour-where')).toHaveText(
      /^11\/\d+ · The table, one iteration at a time · iteration 3/,
      {
        timeout: 30_000,
      },
    );
    await settled(page, (await where(page)).text);
    await page.keyboard.press('PageUp');
    await expect(page.getByTestId('tour-where')).toHaveText(/^10\/\d+ · .* · iteration 2/);
    await settled(page, (await where(page)).text);
    await page.getByTestId('tour-end').click();
    await expect(page.getByTestId('tour-bar')).toHaveCount(0);
    expect(new URL(page.url()).searchParams.get('tour')).toBeNull();
    // Without the tour, N walks the lesson's steps and → is one Step again.
    const step = await page.evaluate(() => window.__stc.app.store.lessonStep);
    await page.keyboard.press('n');
    await expect
      .poll(() => page.evaluate(() => window.__stc.app.store.lessonStep))
      .toBe(Math.min(5, step + 1));
    await page.keyboard.press('ArrowRight');
    await expect.poll(async () => (await stc(page)).iteration, { timeout: 20_000 }).toBe(3);
    expect(errors).toEqual([]);
  });
});
