// Browser tests of the page's language: `lang=de` (or a German browser) shows the German catalogue's
// words (src/ui/i18n/de.ts, loaded only then), number fields read a decimal comma ("1,5" is 1.5) and
// numbers on screen are written with one, while exports keep the CLI's formats; English pages keep
// the point and refuse the comma; an unknown lang= is named in the notice.
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { presetById } from '../../src/core/index.ts';
import { fullSpeed, lectureIteration, openApp } from './helpers.ts';

const link = (s: unknown): string => `/#scenario=${encodeURIComponent(JSON.stringify(s))}`;

test('lang=de: German words, a decimal comma read and shown, exports in the CLI format', async ({ page }) => {
  await openApp(page, '/?lang=de&play=0');
  await expect(page.getByTestId('step')).toContainText('Schritt');
  await expect(page.locator('label[for="field-dt"]')).toHaveText('Zeitschritt dt');
  await expect(page.locator('label[for="field-optimizer"]')).toHaveText('Optimierer');
  expect(await page.evaluate(() => document.documentElement.lang)).toBe('de');
  // Iteration 0 of the lecture: φ = 100.84, shown with a comma; the step size's field too.
  await expect(page.getByTestId('readout-objective')).toHaveText('100,84');
  await expect(page.getByTestId('field-step-size')).toHaveValue('0,01');
  // "0,005" typed is 0.005.
  await page.getByTestId('field-step-size').fill('0,005');
  await expect
    .poll(() => page.evaluate(() => window.__stc.app.store.scenario.optimizer.stepSize))
    .toBe(0.005);
  await page.getByTestId('field-dt').fill('1,5');
  await expect.poll(() => page.evaluate(() => window.__stc.app.store.scenario.dt)).toBe(1.5);
  await expect(page.getByTestId('error-dt')).toBeHidden();
  // The CSV export keeps the CLI's points.
  await page.getByTestId('field-dt').fill('1');
  await expect.poll(() => page.evaluate(() => window.__stc.app.store.scenario.dt)).toBe(1);
  await page.getByTestId('reset').click();
  await expect(page.getByTestId('readout-objective')).toHaveText('100,84');
  const csv = await page.evaluate(() => window.__stc.app.csvOfCurrentIterate());
  expect(csv).toContain('7.2');
  expect(csv).not.toContain('7,2');
});

test('English keeps the point and refuses a decimal comma with a message', async ({ page }) => {
  await openApp(page, '/?play=0');
  await expect(page.getByTestId('step')).toContainText('Step');
  await expect(page.getByTestId('readout-objective')).toHaveText('100.84');
  await page.getByTestId('field-dt').fill('1,5');
  await expect(page.getByTestId('error-dt')).toBeVisible();
  expect(await page.evaluate(() => window.__stc.app.store.scenario.dt)).toBe(1);
});

test.describe('a German browser', () => {
  test.use({ locale: 'de-DE' });
  test('gets German without lang=', async ({ page }) => {
    await openApp(page, '/?play=0');
    await expect(page.getByTestId('step')).toContainText('Schritt');
    await expect(page.getByTestId('readout-objective')).toHaveText('100,84');
  });
});

test('an unknown lang= is named in the notice and the page stays English', async ({ page }) => {
  await openApp(page, '/?lang=tlh&play=0');
  await expect(page.locator('#notice')).toContainText('lang= names "tlh"');
  await expect(page.locator('#notice')).toContainText('allowed: en, de');
  await expect(page.getByTestId('step')).toContainText('Step');
});

test('lang=de: the charts speak German (axis titles, legend, hover) and write a decimal comma', async ({
  page,
}) => {
  await openApp(page, '/?lang=de&play=0');
  await page.getByTestId('step').click();
  await expect(page.getByTestId('readout-iteration')).toHaveText('1');
  // The convergence chart's legend and axis title as Plotly drew them (its SVG text).
  const conv = page.getByTestId('convergence-chart');
  await expect(conv.locator('.legendtext').first()).toHaveText('Zielfunktion φ');
  await expect(conv.locator('.xtitle')).toHaveText('Iteration dieses Laufs');
  // The main chart: its hover template and its number separators (a comma in the tick labels).
  const main = await page.evaluate(() => {
    const gd = document.querySelector('[data-testid="main-chart"]') as unknown as {
      data: { name?: string; hovertemplate?: string }[];
      layout: { separators?: string };
    };
    return {
      hover: gd.data.find((d) => d.name === 'arc')?.hovertemplate,
      separators: gd.layout.separators,
      ticks: Array.from(document.querySelectorAll('[data-testid="main-chart"] .ytick text')).map(
        (t) => t.textContent,
      ),
    };
  });
  expect(main.hover).toMatch(/^Schritt %\{customdata\}/);
  expect(main.separators).toBe(',.');
  expect(main.ticks.join(' ')).not.toMatch(/\d\.\d/);
  // Hovering a dot of the arc shows German.
  const dot = await page.evaluate(() => {
    const pts = document.querySelectorAll('[data-testid="main-chart"] .scatterlayer .point');
    const r = pts[3]?.getBoundingClientRect();
    return r ? { x: r.x + r.width / 2, y: r.y + r.height / 2 } : null;
  });
  if (!dot) throw new Error('no dot on the arc');
  await page.mouse.move(dot.x, dot.y);
  await expect(page.locator('[data-testid="main-chart"] .hovertext').first()).toContainText('Schritt', {
    timeout: 5000,
  });
});

/**
 * The English sentences left under `root` (the whole page by default): every visible text (the
 * charts' SVG text and the lesson's worked prose too, formulas left out: their letters are symbols),
 * with the words that only English has; with `attributes`, every title, aria-label and placeholder
 * under it too, shown or not (a tool tip and an accessible name are read when the element is), and
 * every menu's choices.
 */
async function englishOnPage(page: Page, root = 'body', attributes = false): Promise<string[]> {
  return page.evaluate(
    ({ root, attributes }) => {
      const english =
        /\b(the|of|and|is|are|with|from|this|that|to|at|by|its|for|on|when|has|along|values|step|steps|iterations|target|targets|press|drag|click|run|controls|objective|miss|paused|running|stopped|converged|diverged|loading|waiting|slide|snippet|show|shown|iterate|previous|next|exit|download|copy|hover|particle|timestep|solver|lecture|motion|stalled)\b/i;
      const out = new Set<string>();
      const top = document.querySelector(root);
      if (!top) return [`(nothing matches ${root})`];
      const skipped = 'script, style, textarea, math, [data-no-translate]';
      const walk = document.createTreeWalker(top, NodeFilter.SHOW_TEXT | NodeFilter.SHOW_ELEMENT);
      for (let n = walk.nextNode(); n; n = walk.nextNode()) {
        if (n.nodeType === Node.ELEMENT_NODE) {
          if (!attributes || (n as Element).closest(skipped)) continue;
          for (const a of ['title', 'aria-label', 'placeholder']) {
            const v = (n as Element).getAttribute(a);
            if (v && english.test(v)) out.add(`${a}="${v}"`);
          }
          // A closed menu's choices are read when it opens.
          const option = n.nodeName === 'OPTION' ? (n.textContent ?? '') : '';
          if (english.test(option) || /^(None|Left|Right|Both|Off|On|Free|Walls)$/.test(option))
            out.add(`option "${option}"`);
          continue;
        }
        const el = n.parentElement;
        if (!el || el.closest(skipped)) continue;
        const text = (n.nodeValue ?? '').trim().replace(/\s+/g, ' ');
        if (!english.test(text)) continue;
        if (el.getClientRects().length === 0 || getComputedStyle(el).visibility === 'hidden') continue;
        out.add(text);
      }
      return [...out];
    },
    { root, attributes },
  );
}

test('lang=de: the lesson’s five steps in German, worked prose and notes', async ({ page }) => {
  test.setTimeout(180_000);
  // The lecture (fixed-step GD, no drag), drag and wind (line search, the drag's terms), god forces
  // (per-step controls, the effort term, two of many controls shown).
  for (const preset of ['lecture', 'drag', 'god-forces']) {
    await openApp(page, `/?lang=de&preset=${preset}&play=0`);
    await page.getByTestId('step').click();
    // One step: Gauss–Newton is done after it on the linear god-forces problem.
    await expect(page.getByTestId('readout-iteration')).toHaveText('1', { timeout: 30_000 });
    await page.evaluate(() => document.getElementById('lesson-slot')?.scrollIntoView());
    const found = new Set<string>();
    for (let k = 1; k <= 5; k++) {
      await page.getByTestId(`lesson-tab-${k}`).click();
      await expect(page.getByTestId(`lesson-step-${k}`)).toBeVisible();
      await expect(page.getByTestId(`lesson-step-${k}`)).not.toBeEmpty();
      for (const t of await englishOnPage(page, '#lesson-slot', true)) found.add(t);
    }
    expect([...found], preset).toEqual([]);
  }
  // The lecture's worked step in German, its numbers with the decimal comma.
  await openApp(page, '/?lang=de&play=0');
  await page.getByTestId('step').click();
  await expect(page.getByTestId('readout-iteration')).toHaveText('1', { timeout: 30_000 });
  await page.getByTestId('lesson-tab-1').click();
  await expect(page.getByTestId('lesson-step-1')).toContainText(
    'Die Zeit läuft in N = 9 Schritten zu Δt = 1 s, g = 9,8 m/s².',
  );
  await page.getByTestId('lesson-tab-5').click();
  await expect(page.getByTestId('lesson-step-5')).toContainText(
    'Gradientenabstieg mit fester Schrittweite α = 0,01:',
  );
  await expect(page.getByTestId('lesson-step-5')).toContainText('Warum α = 0,01 schwingt');
  // A system without the lecture's numbers says so in German.
  await openApp(page, '/?lang=de&preset=bank-shot&play=0');
  await expect(page.getByTestId('lesson-where')).toContainText('Das Modell „springender Ball“ folgt');
});

test('lang=de: the settings of the four systems in German, tool tips and choices too', async ({ page }) => {
  test.setTimeout(180_000);
  for (const preset of ['lecture', 'bank-shot', 'rope-whip', 'smoke-move']) {
    await openApp(page, `/?lang=de&preset=${preset}&play=0`);
    // The gradient's line and its check are written once the first frame has come.
    await expect(page.getByTestId('gradient-check')).toContainText('Prüfung', { timeout: 30_000 });
    const found = new Set<string>();
    for (const root of ['section.card.params', 'section.card.keyframes'])
      for (const t of await englishOnPage(page, root, true)) found.add(t);
    expect([...found], preset).toEqual([]);
  }
  // A tool tip of a system's parameter and a pair's component, and a menu's choices.
  await openApp(page, '/?lang=de&preset=bank-shot&play=0');
  await expect(page.getByTestId('field-restitution')).toHaveAttribute(
    'title',
    /^Die Normalgeschwindigkeit nach einem Aufprall/,
  );
  await expect(page.locator('#field-wind-x')).toHaveAttribute('title', /\(x-Komponente\)$/);
  await expect(page.locator('#field-walls option')).toHaveText(['Keine', 'Links', 'Rechts', 'Beide']);
});

test('lang=de: the discontinuity lab and the smoke’s view in German', async ({ page }) => {
  test.setTimeout(180_000);
  await openApp(page, '/?lang=de&preset=bank-shot&play=0');
  await page.getByTestId('lab-toggle').click();
  await expect(page.getByTestId('lab-caption')).toContainText('φ auf der Geraden', { timeout: 60_000 });
  await expect(page.getByTestId('discontinuity-lab')).toContainText('Aufprall', { timeout: 60_000 });
  expect(await englishOnPage(page, '#lab-slot', true)).toEqual([]);
  await openApp(page, '/?lang=de&preset=smoke-move&play=0');
  await expect(page.getByTestId('field-info')).toContainText('Steuergrößen', { timeout: 60_000 });
  await expect(page.getByTestId('field-canvas')).toHaveAttribute('aria-label', /^Rauchdichte bei Schritt/);
  expect(await englishOnPage(page, '[data-testid="field-view"]', true)).toEqual([]);
});

test('lang=de: no English sentence on the main views of the three systems', async ({ page }) => {
  test.setTimeout(300_000);
  // Every title, aria-label and placeholder too (the table's tool tips and pager, the copy and export
  // buttons, the targets' names, Plotly's mode bar); the last run in presentation mode.
  for (const preset of [
    'lecture',
    'unstable',
    'god-forces',
    'bank-shot',
    'rope-whip',
    'bank-shot&present=1',
  ]) {
    await openApp(page, `/?lang=de&preset=${preset}&play=0`);
    const found = new Set(await englishOnPage(page, 'body', true));
    await page.getByTestId('step').click();
    await expect(page.getByTestId('readout-iteration')).not.toHaveText('0', { timeout: 30_000 });
    if (!preset.includes('present')) {
      await page.getByTestId('measure-toggle').click();
      await expect(page.getByTestId('measure')).toBeVisible();
      await page.evaluate(() => document.getElementById('landscape-slot')?.scrollIntoView());
      await expect(page.getByTestId('alpha-factors')).toHaveAttribute('data-factors', /.+/, {
        timeout: 30_000,
      });
    }
    // The table is drawn once it is on screen: its caption, headers, tool tips and pager.
    await page.getByTestId('sensitivity-table').scrollIntoViewIfNeeded();
    await expect(page.locator('#table-caption')).toContainText('Iteration', { timeout: 30_000 });
    await expect(page.getByTestId('sensitivity-table').locator('th').first()).toBeAttached();
    // Playing to the end: the status and the stop line in their final words.
    await page.getByTestId('play').click();
    await expect(page.getByTestId('readout-stop')).not.toBeEmpty({ timeout: 60_000 });
    for (const t of await englishOnPage(page, 'body', true)) found.add(t);
    // A hover label on the arc.
    const dot = await page.evaluate(() => {
      const r = document
        .querySelector('[data-testid="main-chart"] .scatterlayer .point')
        ?.getBoundingClientRect();
      return r ? { x: r.x + r.width / 2, y: r.y + r.height / 2 } : null;
    });
    if (dot) {
      await page.getByTestId('main-chart').scrollIntoViewIfNeeded();
      await page.mouse.move(dot.x, dot.y);
      for (const t of await englishOnPage(page)) found.add(t);
    }
    expect([...found], preset).toEqual([]);
  }
  // Plotly's own tool tip, from the catalogue's small dictionary for the library.
  await expect(
    page.getByTestId('main-chart').locator('.modebar-btn[data-title="Diagramm als PNG herunterladen"]'),
  ).toBeAttached();
});

test('lang=de: the bounces, three and more, and the rope’s targets by their particle', async ({ page }) => {
  test.setTimeout(120_000);
  // A ball dropped sideways from 4 m bounces on the floor again and again: the readout lists the
  // first three contacts and counts the rest.
  const drop = {
    version: 2,
    system: 'bounce',
    steps: 400,
    dt: 0.05,
    params: { ledge: 'off' },
    start: { position: [0, 4], velocity: [4, 0] },
    keyframes: [{ step: 400, position: [11, 1.9], velocity: null, weight: 1 }],
    optimizer: { method: 'gauss-newton', stepSize: 0.01, momentum: 0.9, maxIterations: 200 },
    gradient: 'auto',
  };
  await openApp(page, `/?lang=de&play=0${link(drop).slice(1)}`);
  await expect(page.getByTestId('readout-bounces')).toHaveText(
    /^\d+ \(Boden bei Schritt \d+, Boden bei Schritt \d+, Boden bei Schritt \d+(, … \d+ weitere)?\)$/,
    { timeout: 30_000 },
  );
  await openApp(page, '/?lang=de&preset=rope-whip&play=0');
  await expect(page.getByTestId('target-handle')).toHaveAttribute(
    'aria-label',
    /^Ziel von Teilchen 16 von 16 \(Spitze\) bei Schritt 120 bei x 2,5 m, y 0,5 m\. Ziehen/,
  );
  await expect(page.getByTestId('target-handle')).toHaveAttribute(
    'title',
    'Ziel von Teilchen 16 von 16 (Spitze) bei Schritt 120: ziehen oder Pfeiltasten',
  );
});

test('lang=de: the iteration limit says why in German, on the desk and on a projector', async ({ page }) => {
  test.setTimeout(150_000);
  // The run of ropekeys.spec.ts: the lasso's tip and its middle particle pull against each other and
  // the run stops at a limit of 60 iterations.
  const s = presetById('rope-lasso')!.scenario();
  s.keyframes.push({ step: 50, position: [-1, -3], velocity: null, weight: 1, body: 7 });
  s.optimizer = { ...s.optimizer, maxIterations: 60 };
  await openApp(page, `/?lang=de&play=0${link({ version: 2, ...s }).slice(1)}`);
  await fullSpeed(page);
  await page.getByTestId('play').click();
  await expect(page.getByTestId('readout-stop')).toHaveAttribute('data-stop', 'iteration-limit', {
    timeout: 120_000,
  });
  const banner = page.getByTestId('banner');
  await expect(banner).toContainText('Am Limit von 60 Iterationen angehalten, nicht konvergiert (φ = ');
  await expect(banner).toContainText(/φ sank über die letzten 6 Iterationen von \d+,\d+ auf \d+,\d+/);
  await expect(banner).toContainText('Die Keyframes liegen auf 2 verschiedenen Körpern (Spitze, Teilchen 8)');
  await expect(banner).toContainText('Das Iterationslimit in den Einstellungen erhöhen');
  await expect(page.getByTestId('readout-stop')).toHaveText(
    'Angehalten: das Limit von 60 Iterationen erreicht',
  );
  expect(await englishOnPage(page, '[data-testid="banner"]', true)).toEqual([]);
  // On a projector: the short form, the desk's text its tool tip.
  await page.keyboard.press('f');
  await expect(banner).toHaveText(
    'Nach 60 Iterationen nicht konvergiert: Spitze und Teilchen 8 ziehen gegeneinander.',
    { timeout: 15_000 },
  );
  await expect(banner).toHaveAttribute('title', /^Am Limit von 60 Iterationen angehalten/);
});

test('lang=de: the solver’s notices, the link’s bad values and the palette’s in German', async ({ page }) => {
  test.setTimeout(120_000);
  // The worker's script held back: the table waits for the first iterate, in German.
  let release: () => void = () => {};
  const held = new Promise<void>((r) => (release = r));
  await page.route(/solver\.worker-[^/]*\.js$/, async (route) => {
    await held;
    await route.continue();
  });
  await openApp(page, '/?lang=de&play=0', 'page');
  await page.getByTestId('sensitivity-table').scrollIntoViewIfNeeded();
  await expect(page.locator('#table-caption')).toHaveText('Warte auf die erste Iterierte…', {
    timeout: 30_000,
  });
  release();
  await expect(page.getByTestId('readout-iteration')).not.toHaveText('–', { timeout: 30_000 });
  // A worker that spins: the watchdog replaces it and says so.
  await fullSpeed(page);
  await expect.poll(() => page.workers().length, { timeout: 10_000 }).toBeGreaterThan(0);
  await page.workers()[page.workers().length - 1]!.evaluate(() => {
    setTimeout(() => {
      for (;;) {
        // spins until terminated
      }
    }, 0);
  });
  await page.getByTestId('reset').click();
  await expect(page.getByTestId('worker-status')).toHaveText(
    /^Der Löser antwortete 3 s lang nicht; ein neuer wurde gestartet und (macht bei|beginnt bei)/,
    { timeout: 20_000 },
  );
  expect(await englishOnPage(page, '[data-testid="worker-status"]', true)).toEqual([]);
  // A link's values the page does not have, each said in German.
  await openApp(page, '/?lang=de&play=0&palette=neon');
  await expect(page.locator('#notice')).toContainText(
    'Der Link nennt palette=neon, keine Palette: die Standardfarben werden gezeigt (palette=standard oder palette=contrast).',
  );
  await openApp(page, '/?lang=de&play=0&hide=foo,bar');
  await expect(page.locator('#notice')).toHaveText(
    /^Der Link nennt bei hide= "foo", "bar", was die Seite nicht hat \(ignoriert; erlaubt: /,
  );
});

test('lang=de: the embed dialog, the lecture tour, the history and the time slider in German', async ({
  page,
}) => {
  test.setTimeout(180_000);
  await openApp(page, '/?lang=de&play=0');
  // Share → Embed: the dialog's words and its menu of frame sizes (the snippet itself is code).
  await page.getByTestId('embed-open').click();
  await expect(page.getByTestId('embed-dialog')).toBeVisible({ timeout: 15_000 });
  await expect(page.getByTestId('embed-dialog').locator('h2')).toHaveText('Dieses Szenario einbetten');
  await expect(page.getByTestId('embed-size').locator('option').first()).toHaveText('960 × 540 (16:9-Folie)');
  expect(await englishOnPage(page, '[data-testid="embed-dialog"]', true)).toEqual([]);
  await page.getByTestId('embed-close').click();
  // The history: an earlier iterate shown, said in German on the scrubber and the status line.
  await page.getByTestId('play').click();
  await expect
    .poll(() => page.evaluate(() => window.__stc.state().iteration ?? 0), { timeout: 30_000 })
    .toBeGreaterThanOrEqual(5);
  await page.getByTestId('history').fill('3');
  await expect(page.getByTestId('history-status')).toContainText(
    'Gezeigt: Iteration 3, nicht der laufende Lauf',
  );
  await expect(page.getByTestId('readout-stop')).toHaveText(/^Verlauf: Iteration 3, nicht der laufende Lauf/);
  expect(await englishOnPage(page, 'body', true)).toEqual([]);
  // The lecture tour: its bar, the stop's words and the rope's facts.
  await openApp(page, '/?lang=de&play=0');
  await page.getByTestId('tour-toggle').click();
  await expect(page.getByTestId('tour-bar')).toBeVisible({ timeout: 60_000 });
  await expect(page.getByTestId('tour-where')).toHaveText(/^1\/\d+ · Diskretisieren:$/);
  await expect(page.getByTestId('tour-say')).toHaveText(/^Die Simulation ist eine Funktion/);
  for (let k = 0; k < 3; k++) {
    for (const t of await englishOnPage(page, '[data-testid="tour-bar"]', true)) expect(t).toBe('');
    await page.keyboard.press('PageDown');
  }
  await expect(page.getByTestId('tour-where')).toHaveText(/^4\/\d+ · Sensitivitäten: ein Schritt:$/);
  await expect(page.getByTestId('tour-toggle')).toHaveText('Tour beenden');
  // The rope's time slider.
  await openApp(page, '/?lang=de&preset=rope-whip&play=0');
  await expect(page.getByTestId('time-play')).toHaveText('Bewegung abspielen', { timeout: 30_000 });
  expect(await englishOnPage(page, '[data-testid="time-slider"]', true)).toEqual([]);
});

test('lang=de: a field’s message for bad text and for a value out of range is German', async ({ page }) => {
  await openApp(page, '/?lang=de&play=0');
  const dt = page.getByTestId('field-dt');
  const error = page.getByTestId('error-dt');
  await dt.fill('abc');
  await expect(error).toHaveText(/^„abc“ ist keine Zahl; eine Zahl (von|größer als) [\d,]+/);
  await dt.fill('1e9');
  await expect(error).toHaveText(/^Muss (mindestens|größer als) [\d,]+ und höchstens [\d,]+ sein, war /);
  await dt.fill('');
  await expect(error).toHaveText(/^Einen Wert eingeben: eine Zahl/);
  // The app keeps the last good settings.
  expect(await page.evaluate(() => window.__stc.app.store.scenario.dt)).toBe(1);
  expect(await englishOnPage(page, 'section.card.params', true)).toEqual([]);
});

/** The legend entries of the main chart's saved SVG (Save SVG), as the file has them. */
async function savedLegend(page: Page): Promise<string[]> {
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.getByTestId('main-chart-save-svg').click(),
  ]);
  const svg = readFileSync(await download.path(), 'utf8');
  return [...svg.matchAll(/class="legendtext"[^>]*>([^<]*)</g)].map((m) => m[1]!);
}

test('lang=de: the saved figure’s legend in German, the scene’s solids too', async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page, '/?lang=de&play=0');
  await lectureIteration(page, 3);
  // The entries of figures.spec.ts's English figure, in German.
  await expect
    .poll(() => savedLegend(page), { timeout: 15_000 })
    .toEqual([
      'frühere Iterationen (It. n an ihren Enden)',
      'Abweichung bei Schritt k',
      'aktuelle Bahn, Iteration 3',
      'Anfangsgeschwindigkeit v₀',
      'Start (Schritt 0)',
      'Ziel bei Schritt k (Quadrat: festgesteckt)',
      'vorhergesagte Bahn (erste Ordnung in Δu)',
    ]);
  // The bouncing ball's bank shot: its floor and ledge (Scene.legend) and its bounces.
  await openApp(page, '/?lang=de&preset=bank-shot&play=0');
  await page.getByTestId('step').click();
  await expect(page.getByTestId('readout-iteration')).toHaveText('1', { timeout: 30_000 });
  const entries = await savedLegend(page);
  expect(entries).toContain('Boden und Sims');
  expect(entries).toContain('Aufprall');
  const english =
    /\b(the|of|and|at|step|iteration|arc|target|floor|ledge|walls?|bounce|start|miss|earlier|initial|predicted|current)\b/;
  expect(entries.filter((e) => english.test(e))).toEqual([]);
});

test('lang=de: the core’s messages in German: a link’s problems, a field’s, a keyframe’s, the rope’s', async ({
  page,
}) => {
  test.setTimeout(120_000);
  // A link whose scenario the core refuses: each problem in German after its field's name.
  await openApp(page, `/?lang=de&play=0${link({ version: 2, dt: -1, effort: 'x' }).slice(1)}`);
  await expect(page.locator('#notice')).toContainText(
    'Das Szenario des Links war nicht verwendbar: dt muss größer als 0 und höchstens 1000 sein, war -1; effort muss eine endliche Zahl sein, war "x".',
  );
  expect(await englishOnPage(page, '#notice', true)).toEqual([]);
  // A floor put above the ball's start: the core's start check, at the floor's field.
  await openApp(page, '/?lang=de&preset=bank-shot&play=0');
  await page.getByTestId('field-floor').fill('50');
  await expect(page.getByTestId('error-floor')).toHaveText(
    /^Liegt bei y = 50 m, über dem Start \(y = [\d,]+ m\): der Ball startete im Boden/,
  );
  expect(await englishOnPage(page, 'section.card.params', true)).toEqual([]);
  // The rope by explicit Euler: the stability warning and its remedies; a keyframe on the held end.
  const rope = presetById('rope-whip')!.scenario();
  rope.params = { ...rope.params, integrator: 'explicit' };
  rope.keyframes.push({ step: 10, position: [0, 0], velocity: null, weight: 1, body: 0 });
  await openApp(page, `/?lang=de&play=0${link({ version: 2, ...rope }).slice(1)}`);
  await expect(page.getByTestId('stability-warning')).toContainText(
    'Der explizite Euler ist auf diesem Seil instabil',
    { timeout: 30_000 },
  );
  await expect(page.locator('.kf-warning').filter({ hasText: /\S/ }).first()).toHaveText(
    /^Warnung: Keyframe \d+ liegt auf Teilchen 1, das die Hand hält/,
  );
  for (const root of ['section.card.params', 'section.card.keyframes'])
    expect(await englishOnPage(page, root, true), root).toEqual([]);
});
