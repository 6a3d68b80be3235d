// Browser test of the frame pipeline during a drag (issue 9 §1 and §6): a drag replaces the run at
// every animation frame, and the arc must still be drawn at most animation frames, not every other
// one (a drawn frame used to need two display frames: the frame of the run a move had just superseded
// was acknowledged but not drawn, and the next configure waited for the new run's frame to be taken).
// The count is the app's drawn frames (window.__stc.metrics.framesDrawn) against the page's own
// requestAnimationFrame ticks while one pointer move is dispatched per tick. Measured at a load average
// of 10 on 2 cores: 0.93 and 0.98 here, 0.57 and 0.58 with the old pipeline (0.5 on a quiet machine,
// a little more under load, when the wait for a run's progress times out). The bound, 0.75, lies
// between, with room for a loaded machine on either side.
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { fullSpeed, openApp, targetCenter, waitOnTarget } from './helpers.ts';

/**
 * Installed before the app's script, so its animation-frame callback runs ahead of the app's render in
 * every frame: while `__drag` is set, one pointer move per animation frame on the grabbed handle (a
 * Lissajous path around the press point), counting the ticks and the app's drawn frames from the first
 * move on. As text: tsx's keepNames would wrap named inner functions in a helper the page lacks.
 */
const RAF_DRAG = `
  window.__drag = null;
  window.__pointerId = null;
  document.addEventListener('pointerdown', (e) => { window.__pointerId = e.pointerId; }, true);
  requestAnimationFrame(function tick() {
    const d = window.__drag;
    if (d && d.sent < d.moves) {
      if (d.sent === 0) d.drawn0 = window.__stc.metrics.framesDrawn;
      else d.ticks++;
      d.sent++;
      const a = (2 * Math.PI * d.sent) / 90;
      document.querySelector('[data-testid="target-handle"]').dispatchEvent(new PointerEvent('pointermove', {
        pointerId: window.__pointerId ?? 1, pointerType: 'mouse', isPrimary: true, bubbles: true,
        clientX: d.cx + 60 * Math.sin(a), clientY: d.cy - 30 * Math.sin(2 * a),
      }));
    } else if (d && d.drawn1 === null) {
      d.ticks++;
      d.drawn1 = window.__stc.metrics.framesDrawn;
    }
    requestAnimationFrame(tick);
  });
`;

interface DragCount {
  /** Animation frames after the first move, up to one after the last. */
  ticks: number;
  /** Frames the app drew in them. */
  drawn: number;
}

/** Drags the grabbed target with one move per animation frame for `moves` frames; counts the frames drawn. */
async function rafDrag(page: Page, center: { x: number; y: number }, moves: number): Promise<DragCount> {
  await page.evaluate(
    ({ cx, cy, n }) => {
      (window as unknown as { __drag: unknown }).__drag = {
        cx,
        cy,
        moves: n,
        sent: 0,
        ticks: 0,
        drawn0: 0,
        drawn1: null,
      };
    },
    { cx: center.x, cy: center.y, n: moves },
  );
  // Bounded: at 5 animation frames a second (a very loaded machine) 150 moves take 30 s.
  const done = await page.waitForFunction(
    () => {
      const d = (window as unknown as { __drag: { ticks: number; drawn0: number; drawn1: number | null } })
        .__drag;
      return d.drawn1 === null ? null : { ticks: d.ticks, drawn: d.drawn1 - d.drawn0 };
    },
    undefined,
    { timeout: 45_000 },
  );
  return (await done.jsonValue())!;
}

test('during a drag with a move every animation frame the arc is drawn at most animation frames, and ends on the target', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await page.addInitScript({ content: RAF_DRAG });
  const errors = await openApp(page);
  await fullSpeed(page);
  await waitOnTarget(page);
  const c = await targetCenter(page);
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  // A short warm-up drag first (the first moves compile code and freeze the view), then the counted one.
  await rafDrag(page, c, 20);
  const count = await rafDrag(page, c, 150);
  await page.mouse.up();
  const ratio = count.drawn / count.ticks;
  test.info().annotations.push({
    type: 'drawn per animation frame',
    description: `${count.drawn} of ${count.ticks} (${ratio.toFixed(2)})`,
  });
  expect(count.ticks).toBeGreaterThanOrEqual(150);
  expect(ratio).toBeGreaterThanOrEqual(0.75);
  // Latest drag wins: after the release the arc meets the target where the last move left it.
  await waitOnTarget(page);
  expect(errors).toEqual([]);
});
