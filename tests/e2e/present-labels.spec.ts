// The main chart's labels on a projector: the view on god forces fits the converged arc, not the
// iteration-0 ghost that fell to y = −110 m (it squeezed the arc, its arrows and three rings into
// ~15 px), and the timestep numbers along it neither pile up nor sit on a target.
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { chartDrawn, openApp } from './helpers.ts';

test.use({ viewport: { width: 1024, height: 768 }, deviceScaleFactor: 1 });

interface Rect {
  text: string;
  l: number;
  r: number;
  t: number;
  b: number;
}

/** The drawn text labels of the main chart and its target markers, in page px. */
function drawnLabels(page: Page): Promise<{ texts: Rect[]; rings: Rect[] }> {
  return page.evaluate(() => {
    const chart = document.querySelector('[data-testid="main-chart"]')!;
    const rect = (e: Element, text: string) => {
      const r = e.getBoundingClientRect();
      return { text, l: r.left, r: r.right, t: r.top, b: r.bottom };
    };
    // Blank entries (a number or an arc label left out: ' ') write nothing.
    const texts = Array.from(chart.querySelectorAll('.textpoint text'))
      .filter((t) => t.getBoundingClientRect().width > 0 && (t.textContent ?? '').trim() !== '')
      .map((t) => rect(t, t.textContent ?? ''));
    // The target trace's markers (the rings under the "k = …" labels).
    const rings = Array.from(chart.querySelectorAll('.scatterlayer .trace')).flatMap((g) =>
      Array.from(g.querySelectorAll('.textpoint text')).some((t) => /^k = /.test(t.textContent ?? ''))
        ? Array.from(g.querySelectorAll('.points path')).map((p) => rect(p, 'ring'))
        : [],
    );
    return { texts, rings };
  });
}

const overlap = (a: Rect, b: Rect): boolean =>
  Math.min(a.r, b.r) - Math.max(a.l, b.l) > 1 && Math.min(a.b, b.b) - Math.max(a.t, b.t) > 1;

test('god forces on a projector: the view fits the converged arc, its numbers apart and off the targets', async ({
  page,
}) => {
  test.setTimeout(90_000);
  const errors = await openApp(page, '/?present=1&preset=god-forces');
  await expect(page.getByTestId('readout-stop')).toHaveText(/Converged|compromise/i, { timeout: 30_000 });
  await chartDrawn(page);
  const fill = async (): Promise<number> =>
    page.evaluate(() => {
      const gd = document.querySelector('[data-testid="main-chart"]') as unknown as {
        data: { name: string; y: (number | null)[] }[];
        _fullLayout: { yaxis: { range: [number, number] } };
      };
      const arc = gd.data.find((d) => d.name === 'arc')!.y.filter((v): v is number => v !== null);
      const [y0, y1] = gd._fullLayout.yaxis.range;
      return (Math.max(...arc) - Math.min(...arc)) / (y1 - y0);
    });
  // The converged arc is ~12 m tall: it fills most of the view's height (beside the −110 m ghost: 10 %).
  await expect.poll(fill, { timeout: 15_000 }).toBeGreaterThan(0.6);
  await expect
    .poll(
      async () => {
        const { texts, rings } = await drawnLabels(page);
        const numbers = texts.filter((t) => /^\d+$/.test(t.text));
        const piled: string[] = [];
        for (let i = 0; i < numbers.length; i++) {
          for (let j = i + 1; j < numbers.length; j++)
            if (overlap(numbers[i]!, numbers[j]!)) piled.push(`${numbers[i]!.text} on ${numbers[j]!.text}`);
          for (const r of rings) if (overlap(numbers[i]!, r)) piled.push(`${numbers[i]!.text} on a target`);
          for (const t of texts.filter((x) => /^k = /.test(x.text)))
            if (overlap(numbers[i]!, t)) piled.push(`${numbers[i]!.text} on ${t.text}`);
        }
        return { shown: numbers.length >= 5, piled };
      },
      { timeout: 15_000 },
    )
    .toEqual({ shown: true, piled: [] });
  expect(errors).toEqual([]);
});

test.describe('the start on a short projector chart', () => {
  test.use({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });

  test('the lecture at 1280×720: the "start" label under its marker is inside the plot, not cut', async ({
    page,
  }) => {
    const errors = await openApp(page, '/?present=1&play=0');
    await chartDrawn(page);
    // The view holds the label: it ends above the plot area's bottom edge (the x axis at y = 0 sat on it).
    await expect
      .poll(
        () =>
          page.evaluate(() => {
            const chart = document.querySelector('[data-testid="main-chart"]')!;
            const label = Array.from(chart.querySelectorAll('.textpoint text')).find(
              (t) => t.textContent === 'start',
            );
            const plot = chart.querySelector('.nsewdrag');
            if (!label || !plot) return 'not drawn';
            const l = label.getBoundingClientRect();
            const p = plot.getBoundingClientRect();
            return l.bottom <= p.bottom && l.top >= p.top ? 'inside' : `${l.bottom} under ${p.bottom}`;
          }),
        { timeout: 10_000 },
      )
      .toBe('inside');
    expect(errors).toEqual([]);
  });
});

for (const [width, height] of [
  [1280, 720],
  [1024, 768],
] as const) {
  test.describe(`the compromise notice at ${width}×${height}`, () => {
    test.use({ viewport: { width, height }, deviceScaleFactor: 1 });

    test('god forces: the notice says the cause, the remedy and every miss in its box, unscrolled', async ({
      page,
    }) => {
      test.setTimeout(90_000);
      const errors = await openApp(page, '/?present=1&preset=god-forces');
      const notice = page.getByTestId('compromise');
      await expect(notice).toBeVisible({ timeout: 60_000 });
      await expect(notice).toContainText('lower it');
      await expect(notice).toContainText('k = 20, 40, 60');
      for (let i = 0; i < 3; i++) await expect(page.getByTestId(`compromise-residual-${i}`)).toBeVisible();
      // All of it in sight: the box does not scroll (it held 94 px in a 52 px box at 1280×720).
      const box = await notice.evaluate((e) => ({
        scroll: e.scrollHeight,
        client: e.clientHeight,
        px: parseFloat(getComputedStyle(e).fontSize),
      }));
      expect(box.scroll, `${box.scroll} px of text in a ${box.client} px box`).toBeLessThanOrEqual(
        box.client + 1,
      );
      expect(box.px).toBeGreaterThanOrEqual(18);
      expect(errors).toEqual([]);
    });
  });
}

test("the tour's first stop at 1024×768: the target's label turns inward at the chart's right edge, not cut", async ({
  page,
}) => {
  // The lesson beside it leaves the chart ~340 px wide and the target at x = 16 on its right edge: a
  // label to the target's right ran past the chart's edge ("k = 9" lost its 9).
  const errors = await openApp(page, '/?present=1&tour=1&stop=1');
  await chartDrawn(page);
  await expect
    .poll(
      () =>
        page.evaluate(() => {
          const chart = document.querySelector('[data-testid="main-chart"]')!;
          const label = Array.from(chart.querySelectorAll('.textpoint text')).find(
            (t) => t.textContent === 'k = 9',
          );
          if (!label) return 'not drawn';
          const l = label.getBoundingClientRect();
          const c = chart.getBoundingClientRect();
          return l.left >= c.left && l.right <= c.right ? 'inside' : `${l.right} past ${c.right}`;
        }),
      { timeout: 10_000 },
    )
    .toBe('inside');
  expect(errors).toEqual([]);
});
