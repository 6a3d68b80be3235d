// What is wrong with a presentation-mode screen as shown, for the browser tests: the page scrolls, text
// under 18 px, text outside the screen or cut by a box that clips its overflow, a scroller hiding
// content. Boxes that scroll by design in presentation mode outside a tour (the lesson slot beside
// the chart, the compromise notice's two lines) are left out by selector.
import type { Page } from '@playwright/test';

/**
 * The problems, each a line; `scrollsByDesign` are left out; `scrollers` are the boxes that must show
 * all they hold (a tour adds its bar, the lesson's body, the lab's summary, the compromise).
 */
export function screenProblems(
  page: Page,
  scrollsByDesign: readonly string[] = [],
  scrollers: readonly string[] = ['.table-scroll', '.readout'],
): Promise<string[]> {
  return page.evaluate(
    ([skip, boxes]) => {
      const problems: string[] = [];
      const W = window.innerWidth;
      const H = window.innerHeight;
      const de = document.documentElement;
      if (de.scrollHeight > H || de.scrollWidth > W)
        problems.push(`page is ${de.scrollWidth}×${de.scrollHeight}`);
      const shown = (el: Element): DOMRect | null => {
        const r = el.getBoundingClientRect();
        if (r.width <= 1 || r.height <= 1) return null;
        const cs = getComputedStyle(el);
        if (cs.visibility === 'hidden' || Number(cs.opacity) === 0) return null;
        return r;
      };
      const name = (el: Element): string =>
        `${el.tagName.toLowerCase()}${el.id ? `#${el.id}` : ''} “${(el.textContent ?? '').trim().slice(0, 30)}”`;
      for (const el of Array.from(document.body.querySelectorAll('*'))) {
        const own = Array.from(el.childNodes).some(
          (n) => n.nodeType === 3 && (n.textContent ?? '').trim() !== '',
        );
        if (!own || el.closest('script, style, .modebar, .hoverlayer, [aria-hidden="true"]:not(svg *)'))
          continue;
        if (skip.some((s) => el.closest(s))) continue;
        const r = shown(el);
        if (!r) continue;
        // Kept for screen readers only (a 1-px box that clips its content).
        let srOnly = false;
        for (let a = el.parentElement; a && a !== document.body && !srOnly; a = a.parentElement) {
          const b = a.getBoundingClientRect();
          srOnly = b.width <= 1 || b.height <= 1;
        }
        if (srOnly) continue;
        const px = parseFloat(getComputedStyle(el).fontSize);
        if (px < 17.5) problems.push(`${px} px text: ${name(el)}`);
        if (r.left < -1 || r.top < -1 || r.right > W + 1 || r.bottom > H + 1)
          problems.push(`off screen: ${name(el)}`);
        for (let a = el.parentElement; a && a !== document.body; a = a.parentElement) {
          const cs = getComputedStyle(a);
          if (cs.overflowX === 'visible' && cs.overflowY === 'visible') continue;
          if (a.tagName.toLowerCase() === 'svg') continue; // Plotly's layers: checked by their div
          const b = a.getBoundingClientRect();
          if (r.left < b.left - 1 || r.top < b.top - 1 || r.right > b.right + 1 || r.bottom > b.bottom + 1) {
            problems.push(`clipped by ${name(a).split(' ')[0]}: ${name(el)}`);
            break;
          }
        }
      }
      // Scrollers with content out of sight.
      for (const sel of boxes)
        for (const el of Array.from(document.querySelectorAll<HTMLElement>(sel))) {
          if (shown(el) && (el.scrollHeight > el.clientHeight + 1 || el.scrollWidth > el.clientWidth + 1))
            problems.push(
              `${sel} hides ${el.scrollWidth - el.clientWidth}×${el.scrollHeight - el.clientHeight} px`,
            );
        }
      return problems;
    },
    [scrollsByDesign, scrollers] as const,
  );
}
