// Classroom fixes (issue 8): an honest status while dragging paused, the per-run convergence chart and
// its all-runs view, shortcuts whatever has focus, step sizes proposed per optimizer, the app's table
// agreeing cell for cell with the CLI, copying it as Markdown / LaTeX, saving figures, undo / redo and
// Reset all, and the typed compromise reason. Every wait is a condition with a bound (no sleeps).
import { readFileSync } from 'node:fs';
import AxeBuilder from '@axe-core/playwright';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { run } from '../../src/cli/run.ts';
import { lectureScenario } from '../../src/core/index.ts';
import type { Scenario } from '../../src/core/index.ts';
import { fullSpeed, iteration, openApp, targetAndArc, targetCenter, trace, waitOnTarget } from './helpers.ts';

interface StcState {
  iteration: number | null;
  playing: boolean;
  stop: string | null;
  compromise: string | null;
  targets: { step: number; x: number; y: number }[];
  scenario: Scenario;
}

async function state(page: Page): Promise<StcState> {
  return page.evaluate(() => window.__stc.state());
}

/** The CLI's output for a command line (in-process, as the handouts are made). */
function cli(args: string): string {
  let out = '';
  const code = run(args.split(' '), {
    stdout: (t) => void (out += t),
    stderr: (t) => void (out += t),
    readFile: () => '',
  });
  expect(code).toBe(0);
  return out;
}

/** One iteration's block of `cli table --format md` (from its ### heading to the blank line after the table). */
function mdBlock(md: string, it: number): string {
  const start = md.indexOf(`### Iteration ${it}:`);
  expect(start).toBeGreaterThanOrEqual(0);
  const next = md.indexOf('### Iteration', start + 4);
  return md.slice(start, next < 0 ? undefined : next).trimEnd() + '\n';
}

/** Stops the lecture at iteration 1 (an iteration limit of 1): a fixed iterate to compare with the CLI. */
async function stopAtIterationOne(page: Page): Promise<void> {
  await page.getByTestId('field-max-iterations').fill('1');
  await expect(page.getByTestId('readout-stop')).toContainText('limit of 1 iteration', { timeout: 15_000 });
  await expect(page.getByTestId('readout-iteration')).toHaveText('1', { timeout: 15_000 });
}

/** The convergence chart's objective trace x values and its x axis title, as Plotly holds them. */
async function convergence(page: Page): Promise<{ x: number[]; title: string; marks: number }> {
  return page.evaluate(() => {
    const gd = document.querySelector('[data-testid="convergence-chart"]') as HTMLElement & {
      data?: { x: ArrayLike<number> }[];
      layout?: { xaxis?: { title?: { text?: string } }; shapes?: unknown[] };
    };
    return {
      x: Array.from(gd.data?.[0]?.x ?? [], Number),
      title: gd.layout?.xaxis?.title?.text ?? '',
      marks: gd.layout?.shapes?.length ?? 0,
    };
  });
}

test.describe('dragging while paused (item 1)', () => {
  test('the target moves, the arc waits for Step, and the status says so', async ({ page }) => {
    await openApp(page);
    await page.getByTestId('reset').click();
    await page.getByTestId('play').click(); // pause
    await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
    await page.getByTestId('reset').click();
    await expect(page.getByTestId('readout-iteration')).toHaveText('0');
    await page.getByTestId('step').click();
    await expect(page.getByTestId('readout-iteration')).toHaveText('1');
    const stepped = await targetAndArc(page);
    expect(stepped.arc[0]).toBeCloseTo(20.34, 9);
    expect(stepped.arc[1]).toBeCloseTo(-4.464, 9);

    const c = await targetCenter(page);
    await page.mouse.move(c.x, c.y);
    await page.mouse.down();
    for (let i = 1; i <= 12; i++) await page.mouse.move(c.x + 8 * i, c.y - 8 * i);
    await expect(page.getByTestId('readout-stop')).toHaveText('Paused: press Step or Play');
    await expect
      .poll(async () => (await targetAndArc(page)).target[0], { timeout: 10_000 })
      .toBeGreaterThan(17); // from 16 (the fitted view's scale decides how far 96 px moves it)
    const during = await targetAndArc(page);
    expect(during.arc[0]).toBeCloseTo(20.34, 9); // the arc has not moved
    expect(during.arc[1]).toBeCloseTo(-4.464, 9);
    await page.mouse.up();
    await expect(page.getByTestId('readout-stop')).toHaveText('Paused: press Step or Play');
    const released = await targetAndArc(page);
    expect(released.arc).toEqual(during.arc);

    // Step: one iteration towards the moved target.
    await page.getByTestId('step').click();
    await expect(page.getByTestId('readout-stop')).toHaveText('Paused');
    await expect(page.getByTestId('readout-iteration')).toHaveText('1');
    await expect
      .poll(async () => (await targetAndArc(page)).arc[0], { timeout: 10_000 })
      .not.toBeCloseTo(20.34, 6);
    const after = await targetAndArc(page);
    const before = Math.hypot(during.arc[0] - during.target[0], during.arc[1] - during.target[1]);
    expect(Math.hypot(after.arc[0] - after.target[0], after.arc[1] - after.target[1])).toBeLessThan(before);
  });

  test('while playing, the arc converges during the drag and the status says it follows', async ({
    page,
  }) => {
    await openApp(page);
    // Watched from before the drag: at full speed a held pointer's run may converge within moments.
    const following = page.waitForFunction(
      () =>
        document.querySelector('[data-testid="readout-stop"]')?.textContent ===
        'Following the target (solving at full speed)',
      null,
      { polling: 'raf', timeout: 15_000 },
    );
    const c = await targetCenter(page);
    await page.mouse.move(c.x, c.y);
    await page.mouse.down();
    for (let i = 1; i <= 10; i++) await page.mouse.move(c.x + 6 * i, c.y - 5 * i);
    await following;
    await waitOnTarget(page);
    expect((await targetAndArc(page)).target[0]).toBeGreaterThan(17); // moved from 16 (60 px at the fitted scale)
    await page.mouse.up();
  });
});

test.describe('convergence chart (item 2)', () => {
  test('shows the current run from iteration 0, agreeing with the readout; the toggle shows every run', async ({
    page,
  }) => {
    await openApp(page);
    await fullSpeed(page);
    await expect(page.getByTestId('readout-stop')).toContainText('converged', { timeout: 15_000 });
    // A drag: many runs, one per pointer move.
    const c = await targetCenter(page);
    await page.mouse.move(c.x, c.y);
    await page.mouse.down();
    for (let i = 1; i <= 15; i++) await page.mouse.move(c.x + 4 * i, c.y - 3 * i);
    await page.mouse.up();
    await expect(page.getByTestId('readout-stop')).toContainText('converged', { timeout: 15_000 });
    const readout = await iteration(page);
    await expect.poll(async () => (await convergence(page)).x.at(-1), { timeout: 10_000 }).toBe(readout);
    const run = await convergence(page);
    expect(run.x[0]).toBe(0);
    expect(run.title).toBe('iteration of this run');
    expect(run.marks).toBe(0);
    // Strictly increasing from 0: one run, no sawtooth of earlier runs.
    for (let i = 1; i < run.x.length; i++) expect(run.x[i]!).toBeGreaterThan(run.x[i - 1]!);

    const toggle = page.getByTestId('convergence-scope');
    await expect(toggle).toHaveAttribute('title', /since the page was opened/);
    await expect(toggle).toHaveAttribute('aria-label', /^All runs since the page was opened/);
    await toggle.click();
    await expect(toggle).toHaveAttribute('aria-pressed', 'true');
    await expect
      .poll(async () => (await convergence(page)).title, { timeout: 10_000 })
      .toBe('iteration since the page was opened');
    const all = await convergence(page);
    expect(all.marks).toBeGreaterThan(1); // the first run, the drag's runs
    expect(all.x.at(-1)!).toBeGreaterThan(readout);
    await expect(page.locator('#convergence-subtitle')).toContainText('every run since the page was opened');
    await toggle.click();
    await expect.poll(async () => (await convergence(page)).title).toBe('iteration of this run');
  });
});

test.describe('keyboard shortcuts whatever has focus (item 4)', () => {
  test('Space after clicking Step plays; S, R, [ and ] work on buttons and the slider; text fields keep their keys', async ({
    page,
  }) => {
    await openApp(page);
    const play = page.getByTestId('play');
    await page.getByTestId('step').click(); // pauses and steps; the Step button has focus
    await expect(play).toHaveAttribute('aria-pressed', 'false');
    await expect(page.getByTestId('step')).toBeFocused();
    const paused = await iteration(page);
    await page.keyboard.press('Space');
    await expect(play).toHaveAttribute('aria-pressed', 'true');
    await expect.poll(() => iteration(page), { timeout: 10_000 }).toBeGreaterThan(paused + 1);
    await page.keyboard.press('Space');
    await expect(play).toHaveAttribute('aria-pressed', 'false');

    // ] and [ on the focused Reset button change the speed, not the button.
    await page.getByTestId('reset').focus();
    const label = page.getByTestId('speed-label');
    const speed0 = await label.textContent();
    await page.keyboard.press(']');
    await expect(label).not.toHaveText(speed0 ?? '');
    await page.keyboard.press('[');
    await expect(label).toHaveText(speed0 ?? '');

    // S on the focused speed slider steps once; R resets to iteration 0.
    await page.getByTestId('speed').focus();
    const it = await iteration(page);
    await page.keyboard.press('s');
    await expect(page.getByTestId('readout-iteration')).toHaveText(String(it + 1));
    await page.getByTestId('export-csv').focus();
    await page.keyboard.press('r');
    await expect(page.getByTestId('readout-iteration')).toHaveText('0');

    // Inside a text field Space and S type.
    const field = page.getByTestId('field-target-x');
    await field.focus();
    await page.keyboard.press('End');
    await page.keyboard.type(' s');
    await expect(field).toHaveValue('16 s');
    await expect(play).toHaveAttribute('aria-pressed', 'false');
    await expect(page.getByTestId('readout-iteration')).toHaveText('0');
    await field.fill('16');
  });
});

test.describe('step size per optimizer (item 6)', () => {
  test('momentum gets half its stability limit, Adam a learning rate in the controls’ units', async ({
    page,
  }) => {
    await openApp(page);
    await stopAtIterationOne(page);
    const step = page.getByTestId('field-step-size');
    const note = page.getByTestId('step-note');
    // Adam: a tenth of max|g|/λmax at iteration 1, g = (78.12, −80.352): 80.352 / 162 / 10 = 0.0496.
    await page.getByTestId('field-optimizer').selectOption('adam');
    await expect(step).toHaveValue('0.05');
    await expect(note).toBeVisible();
    await expect(note).toContainText("in the controls' units");
    // Nesterov's limit 2(1+β)/((1+2β)λmax) with λmax = 162, β = 0.9: 0.0083774; half of it.
    await page.getByTestId('field-optimizer').selectOption('momentum');
    await expect(step).toHaveValue('0.0042');
    await expect(note).toContainText('Nesterov momentum: half its stability limit');
    await expect(note).toContainText('0.00838');
    // Typing a step size of one's own removes the note.
    await step.fill('0.03');
    await expect(note).toBeHidden();
  });

  test('momentum converges with its proposal; above its limit the banner explains it in its own terms', async ({
    page,
  }) => {
    await openApp(page);
    await fullSpeed(page);
    await page.getByTestId('field-optimizer').selectOption('momentum');
    await expect(page.getByTestId('field-step-size')).toHaveValue('0.0042');
    await page.getByTestId('reset').click();
    await expect(page.getByTestId('readout-stop')).toContainText('converged', { timeout: 15_000 });
    await page.getByTestId('field-step-size').fill('0.01');
    await page.getByTestId('reset').click();
    const banner = page.getByTestId('banner');
    await expect(banner).toContainText('diverged at iteration', { timeout: 15_000 });
    await expect(banner).toContainText('Nesterov momentum with β = 0.9 is stable only below');
    await expect(banner).toContainText('0.00838');
    const fix = page.getByTestId('banner-fix');
    await expect(fix).toHaveText('Use step 0.0042 (half the limit) and start again');
    await expect(fix).toHaveAttribute('title', /Nesterov/);
    await fix.click();
    await expect(page.getByTestId('readout-stop')).toContainText('converged', { timeout: 15_000 });
  });
});

test.describe('the table agrees with the CLI (items 7 and 8)', () => {
  test('cells, Export CSV, Copy Markdown and Copy LaTeX match `cli table` cell for cell', async ({
    page,
    context,
  }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await openApp(page);
    await stopAtIterationOne(page);
    const table = page.getByTestId('sensitivity-table');
    await table.scrollIntoViewIfNeeded();
    await expect(table.getByTestId('table-objective')).toHaveText('38.762896', { timeout: 15_000 });

    const md = mdBlock(cli('table --preset lecture --iterations 1 --format md --max-iterations 1'), 1);
    // Row by row: the label and the 10 timestep cells (and the gradient cell) as the CLI prints them.
    const cliRows = md
      .split('\n')
      .filter((l) => /^\| [a-z/0-9]+ \|/.test(l) && !l.startsWith('| row'))
      .map((l) =>
        l
          .split('|')
          .slice(1, -1)
          .map((c) => c.trim()),
      );
    expect(cliRows).toHaveLength(12);
    await expect
      .poll(async () => table.locator('tbody tr').nth(4).locator('td').first().textContent(), {
        timeout: 10_000,
      })
      .not.toBe('…');
    const appRows = await table
      .locator('tbody tr')
      .evaluateAll((trs) =>
        trs.map((tr) => [
          tr.querySelector('th')!.textContent,
          ...Array.from(tr.querySelectorAll('td'), (td) => td.textContent ?? ''),
        ]),
      );
    cliRows.forEach((row, r) => {
      // The app's row: label, 10 steps, gradient, objective; the CLI's: label, 10 steps, gradient.
      expect(appRows[r]!.slice(0, 12)).toEqual(row);
    });
    expect(appRows[1]![5]).toBe('96.016'); // ypos at step 4 of iteration 1
    expect(appRows[0]![12]).toBe('38.762896'); // the objective column

    // Export CSV: the CLI's CSV lines of iteration 1 (the shortest decimal within 1e-12).
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.getByTestId('export-csv').click(),
    ]);
    const csv = readFileSync(await download.path(), 'utf8');
    const cliCsv = cli('table --preset lecture --iterations 1 --format csv --max-iterations 1').split('\n');
    expect(csv).toBe([cliCsv[0], ...cliCsv.filter((l) => l.startsWith('1,'))].join('\n') + '\n');
    expect(csv).toContain('1,xpos,0,2.26,4.52,6.78,9.04,11.3,13.56,15.82,18.08,20.34,,38.762896');

    // Copy Markdown and Copy LaTeX: the CLI's block, exactly.
    await page.getByTestId('copy-markdown').click();
    await expect(page.getByTestId('copy-markdown')).toHaveAttribute(
      'aria-label',
      'Copy Markdown: the table as shown',
    );
    await expect
      .poll(() => page.evaluate(() => navigator.clipboard.readText()), { timeout: 10_000 })
      .toBe(md);
    await expect(page.locator('#notice')).toHaveText('Copied the table (iteration 1) as Markdown.');
    const tex = cli('table --preset lecture --iterations 1 --format latex --max-iterations 1');
    const texBlock = tex.slice(tex.indexOf('% Iteration 1:'));
    await page.getByTestId('copy-latex').click();
    await expect
      .poll(() => page.evaluate(() => navigator.clipboard.readText()), { timeout: 10_000 })
      .toBe(texBlock);
    expect(texBlock).toContain('\\begin{tabular}');
  });

  test('without the clipboard the text is shown selected in a dialog', async ({ page }) => {
    await page.addInitScript(() => {
      Object.defineProperty(navigator, 'clipboard', {
        value: { writeText: () => Promise.reject(new Error('denied')) },
      });
    });
    await openApp(page);
    await stopAtIterationOne(page);
    await page.getByTestId('sensitivity-table').scrollIntoViewIfNeeded();
    await expect(page.getByTestId('table-objective')).toHaveText('38.762896', { timeout: 15_000 });
    await page.getByTestId('copy-latex').click();
    const dialog = page.getByTestId('copy-dialog');
    await expect(dialog).toBeVisible();
    await expect(dialog.locator('h2')).toHaveText('Copy the table (iteration 1) as LaTeX');
    const box = page.getByTestId('copy-dialog-text');
    await expect(box).toBeFocused();
    const sel = await box.evaluate((t: HTMLTextAreaElement) => ({
      start: t.selectionStart,
      end: t.selectionEnd,
      length: t.value.length,
      head: t.value.slice(0, 14),
    }));
    expect(sel).toEqual({ start: 0, end: sel.length, length: sel.length, head: '% Iteration 1:' });
    expect(sel.length).toBeGreaterThan(500);
    await page.getByTestId('copy-dialog-close').click();
    await expect(dialog).toBeHidden();
  });
});

/** Width and height of a PNG file from its IHDR chunk. */
function pngSize(bytes: Buffer): { width: number; height: number } {
  expect(bytes.subarray(1, 4).toString('latin1')).toBe('PNG');
  return { width: bytes.readUInt32BE(16), height: bytes.readUInt32BE(20) };
}

test.describe('saving figures (item 9)', () => {
  test('Save PNG at 2× and Save SVG, named after the scenario and iteration, for both charts', async ({
    page,
  }) => {
    await openApp(page);
    await stopAtIterationOne(page);
    for (const [chart, name] of [
      ['main-chart', 'trajectory'],
      ['convergence-chart', 'convergence'],
    ] as const) {
      const png = page.getByTestId(`${chart}-save-png`);
      await expect(png).toBeVisible();
      await expect(png).toHaveAttribute('title', /^Save PNG: .* at 2× its size on screen/);
      await expect(png).toHaveAttribute('aria-label', /PNG/);
      const size = await page
        .getByTestId(chart)
        .evaluate((el) => ({ w: el.clientWidth, h: el.clientHeight }));
      const [pngDownload] = await Promise.all([page.waitForEvent('download'), png.click()]);
      expect(pngDownload.suggestedFilename()).toBe(`lecture-example-${name}-iteration-1.png`);
      const dims = pngSize(readFileSync(await pngDownload.path()));
      expect(dims).toEqual({ width: 2 * size.w, height: 2 * size.h });

      const svg = page.getByTestId(`${chart}-save-svg`);
      await expect(svg).toHaveAttribute('aria-label', /SVG/);
      const [svgDownload] = await Promise.all([page.waitForEvent('download'), svg.click()]);
      expect(svgDownload.suggestedFilename()).toBe(`lecture-example-${name}-iteration-1.svg`);
      const text = readFileSync(await svgDownload.path(), 'utf8');
      expect(text).toMatch(/^<svg /);
    }
  });
});

/** Page pixel of the arc's point at timestep `step` (from the drawn axes' range and plot area). */
async function arcPixel(page: Page, step: number): Promise<{ x: number; y: number }> {
  return page.evaluate((k) => {
    interface Axis {
      range: number[];
      _offset: number;
      _length: number;
    }
    const gd = document.querySelector('[data-testid="main-chart"]') as HTMLElement & {
      data: { name?: string; x: number[]; y: number[] }[];
      _fullLayout: { xaxis: Axis; yaxis: Axis };
    };
    const arc = gd.data.find((t) => t.name === 'arc')!;
    const { xaxis: xa, yaxis: ya } = gd._fullLayout;
    const r = gd.getBoundingClientRect();
    return {
      x: r.left + xa._offset + ((arc.x[k]! - xa.range[0]!) / (xa.range[1]! - xa.range[0]!)) * xa._length,
      y: r.top + ya._offset + ((ya.range[1]! - arc.y[k]!) / (ya.range[1]! - ya.range[0]!)) * ya._length,
    };
  }, step);
}

test.describe('undo, redo and Reset all (item 10)', () => {
  test('one drag is one undo step; Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y and the buttons', async ({ page }) => {
    await openApp(page);
    await fullSpeed(page);
    const undo = page.getByTestId('undo');
    const redo = page.getByTestId('redo');
    await expect(undo).toBeDisabled();
    await expect(undo).toHaveAttribute('title', /Ctrl\+Z/);
    const c = await targetCenter(page);
    await page.mouse.move(c.x, c.y);
    await page.mouse.down();
    for (let i = 1; i <= 12; i++) await page.mouse.move(c.x + 5 * i, c.y - 4 * i);
    await page.mouse.up();
    await expect.poll(async () => (await state(page)).targets[0]!.x).toBeGreaterThan(17);
    const moved = (await state(page)).targets[0]!;
    await expect(undo).toBeEnabled();
    await expect(undo).toHaveAttribute('data-depth', '1'); // twelve moves, one step

    await page.locator('h1').click();
    await page.keyboard.press('Control+z');
    await expect
      .poll(async () => (await state(page)).targets[0])
      .toEqual({ step: 9, x: 16, y: 0, pinned: false });
    await waitOnTarget(page);
    await expect(undo).toBeDisabled();
    await expect(redo).toBeEnabled();
    await page.keyboard.press('Control+Shift+Z');
    await expect.poll(async () => (await state(page)).targets[0]).toEqual(moved);
    await page.keyboard.press('Control+z');
    await expect.poll(async () => (await state(page)).targets[0]!.x).toBe(16);
    await page.keyboard.press('Control+y');
    await expect.poll(async () => (await state(page)).targets[0]).toEqual(moved);
    await undo.click();
    await expect.poll(async () => (await state(page)).targets[0]!.x).toBe(16);
    await redo.click();
    await expect.poll(async () => (await state(page)).targets[0]).toEqual(moved);
  });

  test('a press on the arc that adds a keyframe and drags it is one undo step', async ({ page }) => {
    await openApp(page);
    await fullSpeed(page);
    await expect(page.getByTestId('readout-stop')).toContainText('converged', { timeout: 15_000 });
    const p = await arcPixel(page, 5);
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(p.x + 4 * i, p.y + 3 * i);
    await page.mouse.up();
    await expect.poll(async () => (await state(page)).targets.map((t) => t.step)).toEqual([9, 5]);
    await expect(page.getByTestId('undo')).toHaveAttribute('data-depth', '1');
    await page.getByTestId('undo').click();
    await expect
      .poll(async () => (await state(page)).targets)
      .toEqual([{ step: 9, x: 16, y: 0, pinned: false }]);
  });

  test('field and keyframe edits undo one at a time; Reset all returns to the preset', async ({ page }) => {
    await openApp(page);
    const stepField = page.getByTestId('field-step-size');
    // Typed keystroke by keystroke: one undo step for the field.
    await stepField.fill('');
    await stepField.pressSequentially('0.005');
    await expect.poll(async () => (await state(page)).scenario.optimizer.stepSize).toBe(0.005);
    await page.getByTestId('kf-add').click();
    await expect.poll(async () => (await state(page)).targets.length).toBe(2);

    await page.locator('h1').click();
    await page.keyboard.press('Control+z');
    await expect.poll(async () => (await state(page)).targets.length).toBe(1);
    expect((await state(page)).scenario.optimizer.stepSize).toBe(0.005);
    await page.keyboard.press('Control+z');
    await expect.poll(async () => (await state(page)).scenario.optimizer.stepSize).toBe(0.01);
    await expect(stepField).toHaveValue('0.01');
    await expect(page.getByTestId('undo')).toBeDisabled();

    // Several edits, then Reset all: the lecture preset exactly; Reset all itself can be undone.
    await page.getByTestId('field-gravity').fill('5');
    await page.getByTestId('field-steps').fill('12');
    await expect.poll(async () => (await state(page)).scenario.steps).toBe(12);
    const resetAll = page.getByTestId('reset-all');
    await expect(resetAll).toHaveAttribute('aria-label', 'Reset all settings to the current preset');
    await resetAll.click();
    await expect.poll(async () => (await state(page)).scenario).toEqual(lectureScenario());
    await expect(page.getByTestId('preset')).toHaveValue('lecture');
    await page.getByTestId('undo').click();
    await expect.poll(async () => (await state(page)).scenario.steps).toBe(12);
    expect((await state(page)).scenario.params.gravity).toBe(5);
  });
});

test('a keyframe at step 0 is explained as moving the start (the typed compromise reason)', async ({
  page,
}) => {
  const s: Scenario = {
    ...lectureScenario(),
    keyframes: [
      { step: 0, position: [3, 0], velocity: null, weight: 1 },
      { step: 9, position: [16, 0], velocity: null, weight: 1 },
    ],
    optimizer: { ...lectureScenario().optimizer, method: 'gd-line-search' },
  };
  await openApp(page, `/#scenario=${encodeURIComponent(JSON.stringify(s))}`);
  await fullSpeed(page);
  await expect(page.getByTestId('compromise')).toBeVisible({ timeout: 15_000 });
  expect((await state(page)).compromise).toBe('start');
  await expect(page.getByTestId('compromise')).toContainText(
    'a keyframe at step 0 asks to move the start position',
  );
  const arc = await trace(page, 'arc');
  expect(arc.x[9]).toBeCloseTo(16, 6);
});

test('the new controls pass axe-core: figure, scope, copy, undo buttons, the step note and the copy box', async ({
  page,
}) => {
  await page.addInitScript(() => {
    Object.defineProperty(navigator, 'clipboard', {
      value: { writeText: () => Promise.reject(new Error('denied')) },
    });
  });
  await openApp(page);
  await page.getByTestId('convergence-scope').click();
  await page.getByTestId('field-optimizer').selectOption('momentum');
  await expect(page.getByTestId('step-note')).toBeVisible();
  const scan = async (): Promise<void> => {
    const result = await new AxeBuilder({ page })
      .include('#main-chart-actions')
      .include('#convergence-actions')
      .include('.edit-actions')
      .include('.table-actions')
      .include('[data-testid="step-note"]')
      .include('[data-testid="shortcuts"]')
      .analyze();
    expect(
      result.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`),
    ).toEqual([]);
  };
  await scan();
  await page.getByTestId('sensitivity-table').scrollIntoViewIfNeeded();
  await expect(page.getByTestId('table-objective')).not.toHaveText('');
  await page.getByTestId('copy-markdown').click();
  await expect(page.getByTestId('copy-dialog')).toBeVisible();
  const dialog = await new AxeBuilder({ page }).include('[data-testid="copy-dialog"]').analyze();
  expect(dialog.violations.map((v) => v.id)).toEqual([]);
  // The open dialog keeps the keyboard: Space does not toggle play behind it.
  const playing = await page.getByTestId('play').getAttribute('aria-pressed');
  await page.keyboard.press('Space');
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', playing ?? 'true');
  await scan();
});
