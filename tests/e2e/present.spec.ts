// Presentation mode and the classroom layout (issue 7 §1; issue 8 items 3, 5, 11, 13) in Chromium:
// the projector layout keeps chart, readout and table block on one screen at 1280×720 and 1024×768
// (with the lesson slot empty and holding a 300 px element), type and lines are room-sized, the
// drawer opens and closes from the keyboard, links open presenting or paused at iteration 0, the
// main chart fits the arc and never loses a target, labels do not overlap, every button has a
// tooltip, and a phone gets 44 px tap targets and 16 px input text.
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import {
  chartDrawn,
  fullSpeed,
  iteration,
  openApp,
  stcState,
  targetCenter,
  findTrace,
  trace,
} from './helpers.ts';

/** The plot area and axis ranges of the main chart (Plotly's full layout), in page pixels. */
async function plotArea(page: Page): Promise<{
  left: number;
  top: number;
  width: number;
  height: number;
  x: [number, number];
  y: [number, number];
}> {
  await chartDrawn(page); // the chart library comes in its own chunk, after the page
  return page.evaluate(() => {
    const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
      _fullLayout: {
        xaxis: { range: [number, number]; _offset: number; _length: number };
        yaxis: { range: [number, number]; _offset: number; _length: number };
      };
    };
    const r = gd.getBoundingClientRect();
    const { xaxis, yaxis } = gd._fullLayout;
    return {
      left: r.left + xaxis._offset,
      top: r.top + yaxis._offset,
      width: xaxis._length,
      height: yaxis._length,
      x: [Number(xaxis.range[0]), Number(xaxis.range[1])],
      y: [Number(yaxis.range[0]), Number(yaxis.range[1])],
    };
  });
}

/** Every target lies inside the main chart's axis ranges. */
async function targetsInView(page: Page): Promise<boolean> {
  const a = await plotArea(page);
  const t = await trace(page, 'target');
  return t.x.every((x, i) => {
    const y = t.y[i]!;
    return x !== null && y !== null && x >= a.x[0] && x <= a.x[1] && y >= a.y[0] && y <= a.y[1];
  });
}

/**
 * Checks the projector layout: no page scrolling, and the chart, the readout and the table block fully
 * inside the viewport with nothing clipped (the table's scroller has no hidden overflow).
 */
async function expectOneScreen(page: Page, width: number, height: number): Promise<void> {
  const scroll = await page.evaluate(() => ({
    w: document.documentElement.scrollWidth,
    h: document.documentElement.scrollHeight,
  }));
  expect(scroll.w).toBeLessThanOrEqual(width);
  expect(scroll.h).toBeLessThanOrEqual(height);
  for (const sel of ['[data-testid="main-chart"]', 'section.readout', '[data-testid="sensitivity-table"]']) {
    const box = await page.locator(sel).boundingBox();
    expect(box, sel).not.toBeNull();
    expect(box!.x, sel).toBeGreaterThanOrEqual(0);
    expect(box!.y, sel).toBeGreaterThanOrEqual(0);
    expect(box!.x + box!.width, sel).toBeLessThanOrEqual(width);
    expect(box!.y + box!.height, sel).toBeLessThanOrEqual(height);
    expect(box!.height, sel).toBeGreaterThan(100);
  }
  // Nothing cut off: the table's scroller shows the whole table, the readout's values are not clipped,
  // and the chart's plot area is a real one.
  const clipped = await page.evaluate(() => {
    const scroller = document.querySelector<HTMLElement>('.table-scroll')!;
    const dds = Array.from(document.querySelectorAll<HTMLElement>('.readout dd'));
    const card = document.querySelector('section.readout')!.getBoundingClientRect();
    return {
      table: scroller.scrollWidth - scroller.clientWidth,
      readout: dds.filter((d) => {
        const r = d.getBoundingClientRect();
        return (
          r.right > card.right + 0.5 || r.bottom > card.bottom + 0.5 || d.scrollWidth > d.clientWidth + 1
        );
      }).length,
    };
  });
  expect(clipped.table).toBeLessThanOrEqual(0);
  expect(clipped.readout).toBe(0);
  const area = await plotArea(page);
  expect(area.width).toBeGreaterThan(300);
  expect(area.height).toBeGreaterThan(120);
}

for (const [width, height] of [
  [1280, 720],
  [1024, 768],
] as const) {
  test.describe(`presentation layout at ${width}×${height}`, () => {
    test.use({ viewport: { width, height }, deviceScaleFactor: 1 });

    test('chart, readout and the table block on one screen, with the lesson slot empty or full', async ({
      page,
    }) => {
      const errors = await openApp(page, '/?present=1');
      await expect(page.getByTestId('present-toggle')).toHaveAttribute('aria-pressed', 'true');
      // The table block is drawn (state rows and sensitivities of the current iterate).
      await expect(page.getByTestId('table-objective')).not.toHaveText('');
      await expect(page.locator('#sensitivity-table td').filter({ hasText: '…' })).toHaveCount(0);
      await expectOneScreen(page, width, height);
      // The lecture's whole block: steps 0..9, 4 state rows + 2 × 4 sensitivity rows.
      await expect(page.locator('#sensitivity-table thead th[data-step]')).toHaveCount(10);
      await expect(page.locator('#sensitivity-table tbody tr')).toHaveCount(12);

      // A lesson panel arrives (another view fills the slot): the three still fit.
      await page.evaluate(() => {
        const d = document.createElement('section');
        d.className = 'card';
        d.dataset.testid = 'lesson-dummy';
        d.style.height = '300px';
        d.textContent = 'lesson';
        document.getElementById('lesson-slot')!.appendChild(d);
      });
      await expect(page.getByTestId('lesson-dummy')).toBeAttached();
      await expect(async () => expectOneScreen(page, width, height)).toPass({ timeout: 10_000 });
      // ... and the lesson is on screen, beside the chart (scrolling inside its own box).
      const lesson = await page.locator('#lesson-slot').boundingBox();
      expect(lesson).not.toBeNull();
      expect(lesson!.y + lesson!.height).toBeLessThanOrEqual(height);
      expect(lesson!.height).toBeGreaterThan(0);
      // Shown only with room to read it: below 9rem the slot stays empty, never half a heading.
      const remPx = await page.evaluate(() =>
        parseFloat(getComputedStyle(document.documentElement).fontSize),
      );
      await expect(page.getByTestId('lesson-dummy')).toBeVisible({ visible: lesson!.height >= 9 * remPx });

      // Every preset (long arcs page the table; god forces show long vectors and a compromise notice).
      for (const preset of ['unstable', 'drag', 'god-forces', 'compromise']) {
        await page.getByTestId('settings-open').click();
        await page.getByTestId('preset').selectOption(preset);
        await page.keyboard.press('Escape');
        await expect(page.getByTestId('settings-drawer')).toBeHidden();
        await expect(page.getByTestId('table-objective')).not.toHaveText('');
        await expect(async () => expectOneScreen(page, width, height)).toPass({ timeout: 10_000 });
      }
      expect(errors).toEqual([]);
    });

    test('the transport is one row in English and in German; words give way to icons only there', async ({
      page,
    }) => {
      for (const lang of ['en', 'de']) {
        await openApp(page, `/?present=1&play=0&lang=${lang}`);
        // Every button the mode shows (the landscape's tab comes with its view), in the page's words.
        await expect(page.getByTestId('landscape-toggle')).toBeVisible({ timeout: 30_000 });
        await expect(page.getByTestId('present-toggle')).toHaveText(
          lang === 'de' ? 'Präsentation beenden' : 'Exit presentation',
        );
        const row = () =>
          page.evaluate(() => {
            const bar = document.querySelector<HTMLElement>('.transport')!;
            const shown = (Array.from(bar.children) as HTMLElement[]).filter((c) => c.offsetParent !== null);
            const tops = shown.map((c) => Math.round(c.getBoundingClientRect().top + c.offsetHeight / 2));
            const tallest = Math.max(...shown.map((c) => c.offsetHeight));
            const right = Math.max(...shown.map((c) => c.getBoundingClientRect().right));
            return {
              rows: new Set(tops).size,
              oneRow: bar.clientHeight <= tallest * 1.5,
              inside: right <= document.documentElement.clientWidth,
              compact: bar.dataset.compact ?? '',
            };
          });
        await expect.poll(async () => (await row()).oneRow, `${lang} at ${width}`).toBe(true);
        const r = await row();
        expect(r, `${lang} at ${width}`).toMatchObject({ rows: 1, oneRow: true, inside: true });
        // English keeps every word at both sizes, and German at 1280 px; German at 1024 px shows icons.
        expect(r.compact !== '', `${lang} at ${width}`).toBe(lang === 'de' && width === 1024);
        // An icon's button keeps its words as its accessible name and tool tip, and works.
        const settings = page.getByTestId('settings-open');
        await expect(settings).toHaveAttribute('aria-label', lang === 'de' ? /^Einstellungen/ : /^Settings/);
        await settings.focus();
        await page.keyboard.press('Enter');
        await expect(page.getByTestId('settings-drawer')).toBeVisible();
        await page.keyboard.press('Escape');
        await expect(page.getByTestId('settings-drawer')).toBeHidden();
      }
    });
  });
}

test.describe('presentation type and lines at 1280×720', () => {
  test.use({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });

  test('body ≥ 20 px, key numbers ≥ 28 px, ticks ≥ 16 px, table cells ≥ 18 px, arc ≥ 3 px, ghosts ≥ 0.35', async ({
    page,
  }) => {
    await openApp(page, '/?present=1');
    const px = (sel: string): Promise<number[]> =>
      page.evaluate(
        (s) => Array.from(document.querySelectorAll(s)).map((e) => parseFloat(getComputedStyle(e).fontSize)),
        sel,
      );
    expect(Math.min(...(await px('body')))).toBeGreaterThanOrEqual(20);
    expect(Math.min(...(await px('.readout dt')))).toBeGreaterThanOrEqual(20);
    expect(Math.min(...(await px('#readout-stop')))).toBeGreaterThanOrEqual(20);
    const numbers = await px(
      '#readout-iteration, #readout-objective, #readout-controls, #readout-gradient, #readout-gradient-norm',
    );
    expect(numbers).toHaveLength(5);
    expect(Math.min(...numbers)).toBeGreaterThanOrEqual(28);
    const cells = await px('#sensitivity-table td, #sensitivity-table th');
    expect(cells.length).toBeGreaterThan(100);
    expect(Math.min(...cells)).toBeGreaterThanOrEqual(18);
    // Tick labels as drawn (SVG text), both axes.
    await expect(page.locator('[data-testid="main-chart"] .xtick text').first()).toBeVisible();
    const ticks = await page.evaluate(() =>
      Array.from(
        document.querySelectorAll(
          '[data-testid="main-chart"] .xtick text, [data-testid="main-chart"] .ytick text',
        ),
      ).map((e) => parseFloat((e as SVGTextElement).style.fontSize || getComputedStyle(e).fontSize)),
    );
    expect(ticks.length).toBeGreaterThan(4);
    expect(Math.min(...ticks)).toBeGreaterThanOrEqual(16);
    // Lines: what Plotly was given and what it drew.
    const look = await page.evaluate(() => {
      const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
        data: { name?: string; line?: { width?: number }; opacity?: number }[];
      };
      const arc = gd.data.find((t) => t.name === 'arc')!;
      const ghosts = gd.data.filter((t) => (t.name ?? '').startsWith('ghosts'));
      return { arc: arc.line?.width ?? 0, ghosts: ghosts.map((g) => g.opacity ?? 1) };
    });
    expect(look.arc).toBeGreaterThanOrEqual(3);
    expect(look.ghosts.length).toBeGreaterThan(0);
    expect(Math.min(...look.ghosts)).toBeGreaterThanOrEqual(0.35);
    const drawnWidth = await page
      .locator('[data-testid="main-chart"] .scatterlayer .trace .js-line')
      .evaluateAll((ps) =>
        Math.max(...ps.map((p) => parseFloat((p as SVGPathElement).style.strokeWidth || '0'))),
      );
    expect(drawnWidth).toBeGreaterThanOrEqual(3);
  });
});

test.describe('presentation controls', () => {
  test.use({ viewport: { width: 1280, height: 720 } });

  test('the toggle and F enter and leave; present=1 follows in the URL; the scenario link survives', async ({
    page,
  }) => {
    const errors = await openApp(page, '/#scenario=' + encodeURIComponent(JSON.stringify({ gravity: 9.81 })));
    await expect(page.getByTestId('field-gravity')).toHaveValue('9.81');
    const toggle = page.getByTestId('present-toggle');
    await expect(toggle).toHaveAttribute('aria-pressed', 'false');
    await expect(page.getByTestId('settings-open')).toBeHidden();
    await toggle.click();
    await expect(toggle).toHaveAttribute('aria-pressed', 'true');
    await expect(page.locator('html')).toHaveAttribute('data-present', '1');
    expect(new URL(page.url()).searchParams.get('present')).toBe('1');
    expect(new URL(page.url()).hash).toContain('scenario=');
    // The page no longer scrolls and the settings went into the (closed) drawer.
    await expect(page.locator('section.params')).toBeHidden();
    await page.locator('body').press('f');
    await expect(toggle).toHaveAttribute('aria-pressed', 'false');
    await expect(page.locator('html')).not.toHaveAttribute('data-present', '1');
    expect(new URL(page.url()).searchParams.get('present')).toBeNull();
    await expect(page.locator('section.params')).toBeVisible();
    // The settings card is back in its place, and still works.
    await page.getByTestId('field-gravity').fill('9.8');
    await expect.poll(async () => await stcState(page).then((st) => st.scenario.params.gravity)).toBe(9.8);
    // F typed into a field is a character, not a shortcut.
    await page.getByTestId('field-gravity').press('f');
    await expect(toggle).toHaveAttribute('aria-pressed', 'false');
    expect(errors).toEqual([]);
  });

  test('the settings drawer opens on demand, takes focus, and Escape closes it and gives focus back', async ({
    page,
  }) => {
    await openApp(page, '/?present=1');
    const open = page.getByTestId('settings-open');
    const drawer = page.getByTestId('settings-drawer');
    await expect(drawer).toBeHidden();
    await open.focus();
    await page.keyboard.press('Enter');
    await expect(drawer).toBeVisible();
    await expect(open).toHaveAttribute('aria-expanded', 'true');
    await expect(page.getByTestId('settings-close')).toBeFocused();
    // Its fields work from the keyboard, and Tab stays inside the drawer.
    await expect(drawer.getByTestId('field-step-size')).toBeVisible();
    for (let i = 0; i < 60; i++) await page.keyboard.press('Tab');
    expect(
      await page.evaluate(() => document.getElementById('settings-drawer')!.contains(document.activeElement)),
    ).toBe(true);
    await page.keyboard.press('Escape');
    await expect(drawer).toBeHidden();
    await expect(open).toBeFocused();
    await expect(open).toHaveAttribute('aria-expanded', 'false');
    // And the close button closes it too.
    await open.click();
    await expect(drawer).toBeVisible();
    await page.getByTestId('settings-close').click();
    await expect(drawer).toBeHidden();
  });

  test('the loss landscape is behind a tab in the chart’s place', async ({ page }) => {
    await openApp(page, '/?present=1');
    const tab = page.getByTestId('landscape-toggle');
    // The landscape's card fills its slot at start-up: the tab is offered, the card waits behind it.
    await expect(tab).toBeVisible();
    await expect(page.getByTestId('landscape')).toBeHidden();
    await tab.click();
    await expect(tab).toHaveAttribute('aria-pressed', 'true');
    await expect(page.getByTestId('landscape')).toBeVisible();
    // It takes the chart's place: its box covers the chart's.
    const land = (await page.locator('#landscape-slot').boundingBox())!;
    const chart = (await page.getByTestId('main-chart').boundingBox())!;
    expect(land.x).toBeLessThanOrEqual(chart.x + 1);
    expect(land.x + land.width).toBeGreaterThanOrEqual(chart.x + chart.width - 1);
    expect(land.y + land.height).toBeLessThanOrEqual(720);
    await tab.click();
    await expect(tab).toHaveAttribute('aria-pressed', 'false');
    await expect(page.getByTestId('landscape')).toBeHidden();
    // Leaving presentation mode hides the tab and shows the landscape in its place on the page.
    await page.getByTestId('present-toggle').click();
    await expect(tab).toBeHidden();
    await expect(page.getByTestId('landscape')).toBeVisible();
  });

  test('a browser that refuses fullscreen leaves the mode working', async ({ page }) => {
    await page.addInitScript(() => {
      Element.prototype.requestFullscreen = () => Promise.reject(new Error('denied by policy'));
    });
    const errors = await openApp(page);
    await page.getByTestId('present-toggle').click();
    await expect(page.getByTestId('present-toggle')).toHaveAttribute('aria-pressed', 'true');
    await expect(page.locator('html')).toHaveAttribute('data-present', '1');
    await expectOneScreen(page, 1280, 720);
    const before = await iteration(page);
    await expect.poll(() => iteration(page)).toBeGreaterThan(before);
    expect(errors).toEqual([]);
  });

  test('play=0 opens paused at iteration 0, the lecture’s first row; Step gives the lecture’s iteration 1', async ({
    page,
  }) => {
    await openApp(page, '/?play=0&present=1');
    await expect(page.getByTestId('readout-iteration')).toHaveText('0');
    await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
    // Iteration 0 is the initial guess u = (1, 40): x_9 = 9, y_9 = 7.2, φ = 7² + 7.2² = 100.84.
    await expect(page.getByTestId('readout-objective')).toHaveText('100.84');
    await expect(page.getByTestId('readout-stop')).toHaveText(/Paused/);
    await page.getByTestId('step').click();
    await expect(page.getByTestId('readout-iteration')).toHaveText('1');
    await expect(page.getByTestId('readout-objective')).toHaveText('38.762896');
    await expect(page.getByTestId('readout-gradient')).toHaveText('(78.12, -80.352)');
  });
});

test.describe('the main chart’s view', () => {
  test('fits the lecture’s arc (it fills the plot); true proportions gives equal scales', async ({
    page,
  }) => {
    await openApp(page);
    await expect
      .poll(async () => {
        const a = await plotArea(page);
        const arc = await findTrace(page, 'arc');
        if (!arc) return NaN;
        const xs = arc.x.filter((v): v is number => v !== null);
        const ys = arc.y.filter((v): v is number => v !== null);
        const fx = (Math.max(...xs) - Math.min(...xs)) / (a.x[1] - a.x[0]);
        const fy = (Math.max(...ys) - Math.min(...ys)) / (a.y[1] - a.y[0]);
        return Math.min(fx, fy);
      })
      .toBeGreaterThan(0.5);
    const proportions = page.getByTestId('true-proportions');
    await proportions.click();
    await expect(proportions).toHaveAttribute('aria-pressed', 'true');
    await expect
      .poll(async () => {
        const a = await plotArea(page);
        const mx = a.width / (a.x[1] - a.x[0]);
        const my = a.height / (a.y[1] - a.y[0]);
        return Math.abs(mx / my - 1);
      })
      .toBeLessThan(0.01);
    expect(await targetsInView(page)).toBe(true);
  });

  test('a target dragged past the plot’s edge stays in view, during the drag and after', async ({ page }) => {
    await openApp(page);
    await fullSpeed(page);
    const c = await targetCenter(page);
    const a = await plotArea(page);
    await page.mouse.move(c.x, c.y);
    await page.mouse.down();
    // Right past the plot's right edge and below its bottom, over the readout card.
    const endX = a.left + a.width + 250;
    const endY = a.top + a.height + 120;
    for (let i = 1; i <= 20; i++) {
      await page.mouse.move(c.x + ((endX - c.x) * i) / 20, c.y + ((endY - c.y) * i) / 20);
      await expect.poll(() => targetsInView(page)).toBe(true);
    }
    await page.mouse.up();
    await expect.poll(() => targetsInView(page)).toBe(true);
    const t = await trace(page, 'target');
    expect(t.x[0]!).toBeGreaterThan(a.x[1]); // it did go past the old view's edge
  });

  test('the drag preset with dt = 1, c = 0.5 (unstable) keeps the target in a finite view', async ({
    page,
  }) => {
    const errors = await openApp(page);
    await page.getByTestId('preset').selectOption('drag');
    await page.getByTestId('field-dt').fill('1');
    await page.getByTestId('field-drag').fill('0.5');
    await expect.poll(async () => stcState(page).then((st) => st.scenario.params.drag)).toBe(0.5);
    await expect(page.getByTestId('banner')).toBeVisible();
    await expect
      .poll(async () => {
        const a = await plotArea(page);
        return [...a.x, ...a.y].every(Number.isFinite) && (await targetsInView(page));
      })
      .toBe(true);
    // The target can be grabbed and dragged back.
    const handle = page.getByTestId('target-handle');
    await expect(handle).toBeVisible();
    const box = (await handle.boundingBox())!;
    const a = await plotArea(page);
    expect(box.x + box.width / 2).toBeGreaterThanOrEqual(a.left);
    expect(box.x + box.width / 2).toBeLessThanOrEqual(a.left + a.width);
    expect(box.y + box.height / 2).toBeGreaterThanOrEqual(a.top);
    expect(box.y + box.height / 2).toBeLessThanOrEqual(a.top + a.height);
    expect(errors).toEqual([]);
  });
});

test.describe('labels and figures that do not collide', () => {
  test('two keyframes at one step print two labels that do not overlap', async ({ page }) => {
    await openApp(page);
    await page.getByTestId('kf-add').click();
    await page.getByTestId('kf-1-step').fill('9');
    await page.getByTestId('kf-1-x').fill('16');
    await page.getByTestId('kf-1-y').fill('0');
    await expect.poll(async () => await stcState(page).then((st) => st.targets.length)).toBe(2);
    await expect
      .poll(async () => stcState(page).then((st) => st.targets.map((t) => [t.step, t.x, t.y])))
      .toEqual([
        [9, 16, 0],
        [9, 16, 0],
      ]);
    const labels = page
      .locator('[data-testid="main-chart"] .scatterlayer .trace text')
      .filter({ hasText: 'k = 9' });
    await expect(labels).toHaveCount(2);
    const [a, b] = [(await labels.nth(0).boundingBox())!, (await labels.nth(1).boundingBox())!];
    const overlap =
      Math.max(0, Math.min(a.x + a.width, b.x + b.width) - Math.max(a.x, b.x)) *
      Math.max(0, Math.min(a.y + a.height, b.y + b.height) - Math.max(a.y, b.y));
    expect(overlap).toBe(0);
    await expect(labels.nth(0)).toHaveText('k = 9 · #1');
    await expect(labels.nth(1)).toHaveText('k = 9 · #2');
  });

  test('the convergence chart’s mode bar does not cover its legend', async ({ page }) => {
    await openApp(page);
    const chart = page.getByTestId('convergence-chart');
    await chart.scrollIntoViewIfNeeded();
    await chart.hover();
    const modebar = chart.locator('.modebar');
    await expect(modebar).toBeVisible();
    const legend = chart.locator('.legend');
    await expect(legend).toBeVisible();
    const m = (await modebar.boundingBox())!;
    const l = (await legend.boundingBox())!;
    const separate =
      m.x + m.width <= l.x || l.x + l.width <= m.x || m.y + m.height <= l.y || l.y + l.height <= m.y;
    expect(separate).toBe(true);
  });

  test('the header says the set speed, the status the measured rate', async ({ page }) => {
    await openApp(page);
    await expect(page.locator('label.speed')).toContainText('Speed set');
    await expect(page.getByTestId('speed-label')).toHaveText('2 it/s');
    await expect(page.getByTestId('readout-solver')).toHaveText(/measured [\d.]+ it\/s/);
  });
});

test.describe('tooltips', () => {
  for (const preset of ['lecture', 'god-forces']) {
    test(`every button has a title and an aria-label (${preset}, both modes)`, async ({ page }) => {
      await openApp(page);
      await page.getByTestId('preset').selectOption(preset);
      await expect(page.getByTestId('target-handle').first()).toBeAttached();
      const missing = (): Promise<string[]> =>
        page.evaluate(() =>
          Array.from(document.querySelectorAll('button'))
            // Plotly's mode bar shows its own tooltip from data-title.
            .filter(
              (b) =>
                !(b.title || b.dataset.title || '').trim() || !(b.getAttribute('aria-label') ?? '').trim(),
            )
            .map((b) => b.outerHTML.slice(0, 120)),
        );
      expect(await missing()).toEqual([]);
      await page.getByTestId('present-toggle').click();
      await expect(page.getByTestId('present-toggle')).toHaveAttribute('aria-pressed', 'true');
      expect(await missing()).toEqual([]);
    });
  }
});

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 2 });

  for (const preset of ['lecture', 'god-forces']) {
    test(`every control is at least 44×44 px and input text at least 16 px (${preset})`, async ({ page }) => {
      await openApp(page);
      await page.getByTestId('preset').selectOption(preset);
      await expect(page.getByTestId('target-handle').first()).toBeVisible();
      const small = await page.evaluate(() => {
        const sel = 'button, input, select, textarea, a[href], [tabindex]:not([tabindex="-1"])';
        return Array.from(document.querySelectorAll<HTMLElement>(sel))
          .filter((e) => e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden')
          .map((e) => {
            const r = e.getBoundingClientRect();
            return { what: e.outerHTML.slice(0, 90), w: r.width, h: r.height };
          })
          .filter((r) => r.w < 44 - 0.01 || r.h < 44 - 0.01);
      });
      expect(small).toEqual([]);
      const fonts = await page.evaluate(() =>
        // Text entry (a slider or a checkbox has no text to zoom into).
        Array.from(
          document.querySelectorAll<HTMLElement>(
            'input:not([type="range"]):not([type="checkbox"]):not([type="file"]), select, textarea',
          ),
        )
          .filter((e) => e.getClientRects().length > 0)
          .map((e) => ({ what: e.outerHTML.slice(0, 90), px: parseFloat(getComputedStyle(e).fontSize) }))
          .filter((f) => f.px < 16),
      );
      expect(fonts).toEqual([]);
    });
  }
});

test.describe('the lesson on the projector', () => {
  test.use({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });

  test('the Lesson button shows the live maths in the table’s place, inside the screen, and back', async ({
    page,
  }) => {
    await openApp(page, '/?present=1&play=0');
    const tab = page.getByTestId('lesson-toggle');
    await expect(tab).toBeVisible();
    await expect(page.getByTestId('sensitivity-table')).toBeVisible();
    await tab.click();
    await expect(tab).toHaveAttribute('aria-pressed', 'true');
    await expect(page.getByTestId('sensitivity-table')).toBeHidden();
    const lesson = page.getByTestId('lesson');
    await expect(lesson).toBeVisible();
    // In the viewport, below the chart, at projector size.
    await expect
      .poll(async () => {
        const b = (await page.locator('#lesson-slot').boundingBox())!;
        return b.y >= 0 && b.y + b.height <= 720 && b.height > 150;
      })
      .toBe(true);
    await tab.click();
    await expect(tab).toHaveAttribute('aria-pressed', 'false');
    await expect(page.getByTestId('sensitivity-table')).toBeVisible();
    // Leaving presentation mode hides the button and restores the page.
    await page.getByTestId('present-toggle').click();
    await expect(tab).toBeHidden();
    await expect(lesson).toBeAttached();
  });
});
