// The main chart as a figure for the room and for slides: the earlier iterations' arcs are numbered at
// their ends ("it. 0" on the ghost arcs, and on the "Trajectories" figure's arcs in their colours),
// direct labels that neither pile up nor sit on a target, a timestep number or the start, at a desk
// and on a projector (≥ 18 px) at 1280×720 and 1024×768.
import { readFileSync, writeFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { GHOST_COUNT } from '../../src/ui/settings.ts';
import { lectureIteration, openApp, trace } from './helpers.ts';

interface ArcLabels {
  /** The labels written (the trace's blank entries left out), with their points and colours. */
  x: number[];
  y: number[];
  text: string[];
  color: string[];
  /** The trace's entries, blanks included: one per ghost arc slot (GHOST_COUNT) or per figure arc. */
  entries: number;
}

/** The `arc labels` trace as Plotly holds it (no labels while the chart lacks the trace). */
function arcLabels(page: Page): Promise<ArcLabels> {
  return page.evaluate(() => {
    const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
      data?: { name?: string; x: number[]; y: number[]; text: string[]; textfont: { color: string[] } }[];
    };
    const t = gd.data?.find((d) => d.name === 'arc labels');
    if (!t) return { x: [], y: [], text: [], color: [], entries: 0 };
    const k = t.text.flatMap((s, i) => (s.trim() === '' ? [] : [i]));
    return {
      x: k.map((i) => t.x[i]!),
      y: k.map((i) => t.y[i]!),
      text: k.map((i) => t.text[i]!),
      color: k.map((i) => t.textfont.color[i]!),
      entries: t.text.length,
    };
  });
}

interface Rect {
  text: string;
  size: number;
  l: number;
  r: number;
  t: number;
  b: number;
}

/** Every drawn text label of the main chart, in page px, with its font size. */
function drawnTexts(page: Page): Promise<Rect[]> {
  return page.evaluate(() =>
    Array.from(document.querySelectorAll('[data-testid="main-chart"] .textpoint text'))
      // Blank entries (' ': a label left out) write nothing.
      .filter((t) => t.getBoundingClientRect().width > 0 && (t.textContent ?? '').trim() !== '')
      .map((t) => {
        const r = t.getBoundingClientRect();
        const size = parseFloat(getComputedStyle(t).fontSize);
        return { text: t.textContent ?? '', size, l: r.left, r: r.right, t: r.top, b: r.bottom };
      }),
  );
}

const overlap = (a: Rect, b: Rect): boolean =>
  Math.min(a.r, b.r) - Math.max(a.l, b.l) > 1 && Math.min(a.b, b.b) - Math.max(a.t, b.t) > 1;

/** Each drawn "it. n" label against every other drawn label: the pairs that overlap. */
function piledUp(texts: Rect[]): string[] {
  const labels = texts.filter((t) => /^it\. \d+$/.test(t.text));
  return labels.flatMap((a) =>
    texts.filter((b) => b !== a && overlap(a, b)).map((b) => `${a.text} on ${b.text}`),
  );
}

/** Whether (x, y) is one of the points of the ghost traces (`ghosts 1` … `ghosts 3`). */
async function onAGhost(page: Page, x: number, y: number): Promise<boolean> {
  for (const name of ['ghosts 1', 'ghosts 2', 'ghosts 3']) {
    const g = await trace(page, name);
    if (g.x.some((gx, i) => gx === x && g.y[i] === y)) return true;
  }
  return false;
}

test('the ghost arcs are numbered at their ends: iteration 0 at its x_9 = (9, 7.2), none on another label', async ({
  page,
}) => {
  await openApp(page, '/?play=0');
  await lectureIteration(page, 3);
  // The ghosts of iteration 3 are iterations 0, 1 and 2 (the current arc is the fourth).
  await expect.poll(async () => (await arcLabels(page)).text).toEqual(['it. 0', 'it. 1', 'it. 2']);
  const labels = await arcLabels(page);
  // One entry per ghost arc the chart can show, blanks for the three not there yet: the count stays
  // while a run's first iterates come in, so each new number is written in place.
  expect(labels.entries).toBe(GHOST_COUNT);
  // Iteration 0 (the initial guess) ends at x_9 = (9, 7.2) m, a free place: its label is there.
  expect(labels.x[0]).toBeCloseTo(9, 9);
  expect(labels.y[0]).toBeCloseTo(7.2, 9);
  // Each label sits on a point of a ghost arc, in the ghosts' blue.
  for (let i = 0; i < labels.text.length; i++)
    expect(await onAGhost(page, labels.x[i]!, labels.y[i]!)).toBe(true);
  expect(new Set(labels.color)).toEqual(new Set(['#1c5bbf']));
  // Drawn: three labels, none on a timestep number, a target's "k = 9", the start or each other.
  await expect
    .poll(async () => (await drawnTexts(page)).filter((t) => t.text.startsWith('it. ')).length)
    .toBe(3);
  expect(piledUp(await drawnTexts(page))).toEqual([]);
  // A new run (Reset) has no earlier iterations: no numbers.
  await page.getByTestId('reset').click();
  await expect(page.getByTestId('readout-iteration')).toHaveText('0');
  await expect.poll(async () => (await arcLabels(page)).text).toEqual([]);
  expect((await arcLabels(page)).entries).toBe(GHOST_COUNT);
});

test('the “Trajectories” figure numbers its arcs at their ends in their colours, darkened to text contrast', async ({
  page,
}) => {
  await openApp(page, '/?play=0');
  await lectureIteration(page, 3);
  await page.getByTestId('toggle-trajectories').check();
  // Its arcs 0…2 are labelled (the ghosts' numbers give way to them); arc 3 is the current arc, whose
  // end carries the timestep numbers 7, 8, 9 and the target: no free place, so no label written over
  // them, only a blank entry (one entry per arc, so a label finding room or losing it while a run
  // streams is moved in place, not a Plotly call of the whole chart).
  await expect
    .poll(async () => {
      const l = await arcLabels(page);
      return { text: l.text, entries: l.entries };
    })
    .toEqual({ text: ['it. 0', 'it. 1', 'it. 2'], entries: 4 });
  const labels = await arcLabels(page);
  const it0 = await trace(page, 'iteration 0');
  expect(labels.x[0]).toBe(it0.x[9]);
  expect(labels.y[0]).toBe(it0.y[9]);
  // Okabe-Ito's blue #0072b2 (5.1:1 on white) stays; its orange #e69f00 (2.25:1) is written #966700 (4.96:1).
  expect(labels.color[0]).toBe('#0072b2');
  expect(labels.color[1]).toBe('#966700');
  expect(piledUp(await drawnTexts(page))).toEqual([]);
  await page.getByTestId('main-chart').screenshot({ path: test.info().outputPath('trajectories.png') });
});

for (const size of [
  { width: 1280, height: 720 },
  { width: 1024, height: 768 },
]) {
  test(`on a projector at ${size.width}×${size.height} the ghosts’ numbers are ≥ 18 px and clear of every other label`, async ({
    page,
  }) => {
    await page.setViewportSize(size);
    await openApp(page, '/?present=1&play=0');
    await lectureIteration(page, 3);
    await expect.poll(async () => (await arcLabels(page)).text).toEqual(['it. 0', 'it. 1', 'it. 2']);
    await expect
      .poll(async () => (await drawnTexts(page)).filter((t) => t.text.startsWith('it. ')).length)
      .toBe(3);
    const texts = await drawnTexts(page);
    for (const t of texts.filter((t) => t.text.startsWith('it. '))) expect(t.size).toBeGreaterThanOrEqual(18);
    expect(piledUp(texts)).toEqual([]);
  });
}

/** Width and height of a PNG from its IHDR chunk. */
function pngSize(png: Buffer): { width: number; height: number } {
  return { width: png.readUInt32BE(16), height: png.readUInt32BE(20) };
}

test('Save SVG and Save PNG carry a legend for every trace they show, and the ghosts’ numbers', async ({
  page,
}) => {
  await openApp(page, '/?play=0');
  await lectureIteration(page, 3);
  await expect.poll(async () => (await arcLabels(page)).text).toEqual(['it. 0', 'it. 1', 'it. 2']);
  const [svgDownload] = await Promise.all([
    page.waitForEvent('download'),
    page.getByTestId('main-chart-save-svg').click(),
  ]);
  const svg = readFileSync(await svgDownload.path(), 'utf8');
  // The legend's entries, in the page legend's words, one per trace drawn (the ghosts' three traces
  // one entry; the predicted arc is on by default): the lecture's throw has no god forces and no
  // highlighted step, so those have none, nor have the timestep numbers and the arcs' labels.
  const entries = [...svg.matchAll(/class="legendtext"[^>]*>([^<]*)</g)].map((m) => m[1]);
  expect(entries).toEqual([
    'earlier iterations (it. n at their ends)',
    'miss at step k',
    'current arc, iteration 3',
    'initial velocity v₀',
    'start (step 0)',
    'target at step k (square: pinned)',
    'predicted arc (first order in Δu)',
  ]);
  for (const label of ['it. 0', 'it. 1', 'it. 2']) expect(svg).toContain(`>${label}<`);
  // The chart on screen keeps its own look: no legend there (the page's legend is beside it).
  expect(
    await page.evaluate(() => document.querySelectorAll('[data-testid="main-chart"] .legend').length),
  ).toBe(0);
  const size = await page
    .getByTestId('main-chart')
    .evaluate((el) => ({ w: el.clientWidth, h: el.clientHeight }));
  const [pngDownload] = await Promise.all([
    page.waitForEvent('download'),
    page.getByTestId('main-chart-save-png').click(),
  ]);
  const png = readFileSync(await pngDownload.path());
  expect(pngSize(png)).toEqual({ width: 2 * size.w, height: 2 * size.h });
  writeFileSync(test.info().outputPath('saved.png'), png);
});

/** The page legend's entries on screen (their `data-legend` keys, in order). */
function legendShown(page: Page): Promise<string> {
  return page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('#chart-legend li')]
      .filter((li) => !li.hidden && li.offsetParent !== null)
      .map((li) => li.dataset.legend)
      .join(','),
  );
}

test('the page legend names what the figure draws and nothing else', async ({ page }) => {
  // The lecture's throw at iteration 0: no earlier iterations yet, no god forces, nothing pinned,
  // no chain and no bounce.
  const errors = await openApp(page, '/?play=0');
  await expect.poll(() => legendShown(page)).toBe('arc,target,residual,velocity');
  // Two steps later the earlier iterations are drawn, and named.
  await page.getByTestId('step').click();
  await page.getByTestId('step').click();
  await expect.poll(() => legendShown(page)).toBe('arc,ghost,target,residual,velocity');
  // A pinned target is a square of its own.
  await page.getByTestId('target-handle').focus();
  await page.keyboard.press('p');
  await expect.poll(() => legendShown(page)).toBe('arc,ghost,target,residual,velocity,pinned');
  // One step into each preset: god forces (zero at the initial guess, so no arrows there) draw arrows
  // along the arc; the rope draws its chain and has no start velocity to show; the bouncing ball marks
  // its bounces.
  for (const [preset, first, shown] of [
    ['god-forces', 'arc,target,residual,velocity', 'arc,ghost,target,residual,velocity,forces'],
    ['rope-hang', 'arc,chain,target,residual', 'arc,ghost,chain,target,residual'],
    ['bank-shot', 'arc,target,residual,velocity,bounce', 'arc,ghost,target,residual,velocity,bounce'],
  ] as const) {
    errors.push(...(await openApp(page, `/?preset=${preset}&play=0`)));
    await expect.poll(() => legendShown(page), { timeout: 20_000 }).toBe(first);
    await expect(page.getByTestId('readout-iteration')).toHaveText('0');
    await page.getByTestId('step').click();
    await expect.poll(() => legendShown(page), { timeout: 20_000 }).toBe(shown);
  }
  expect(errors).toEqual([]);
});
