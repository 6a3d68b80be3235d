/**
 * Share → Embed: a dialog that writes an `<iframe>` snippet for the current scenario, to paste into a
 * slide (an HTML slide deck, a learning platform's page) or a web page. Loaded on first use (it is
 * not part of the page's own script). The snippet's link is the page's own address with `embed=`
 * (the chart and the transport, plus the parts ticked: pageParts.ts), optionally `play=0`, the launch
 * keys of the current link that say what to show (a tour stop, a palette), and the scenario itself
 * in the hash, as Copy link writes it.
 */
import type { Scenario } from '../core/index.ts';
import { EMBED_PARTS } from './pageParts.ts';
import type { EmbedPart } from './pageParts.ts';
import { hashOf } from './urlState.ts';

/** Frame sizes offered, in CSS pixels: a 16:9 slide, a 4:3 one, and two smaller frames. */
const SIZES = [
  { w: 960, h: 540, label: '960 × 540 (16:9 slide)' },
  { w: 800, h: 600, label: '800 × 600 (4:3 slide)' },
  { w: 640, h: 360, label: '640 × 360' },
  { w: 480, h: 320, label: '480 × 320 (the smallest)' },
] as const;

/** Launch keys of the current link that an embed keeps (what it shows, not how this page is laid out). */
const KEPT_KEYS = ['tour', 'stop', 'palette', 'lang', 'lock'];

const PART_LABELS: Record<EmbedPart, string> = {
  readout: 'the current iterate (readout)',
  table: 'the sensitivity table',
  lesson: 'the lesson panel',
  convergence: 'the convergence chart',
};

export interface EmbedChoice {
  parts: readonly EmbedPart[];
  width: number;
  height: number;
  paused: boolean;
}

/** The embed's address: `pageHref` (the page's current address) made an embed of `scenario`. */
export function embedUrl(pageHref: string, scenario: Scenario, choice: EmbedChoice): string {
  const here = new URL(pageHref);
  const url = new URL(here.origin + here.pathname);
  url.searchParams.set('embed', choice.parts.length === 0 ? '1' : choice.parts.join(','));
  if (choice.paused) url.searchParams.set('play', '0');
  for (const key of KEPT_KEYS) {
    const v = here.searchParams.get(key);
    if (v !== null) url.searchParams.set(key, v);
  }
  return `${url.href}${hashOf(scenario)}`;
}

const escapeAttr = (s: string): string =>
  s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** The `<iframe>` element's HTML for an embed of `scenario` titled `title`. */
export function embedSnippet(
  pageHref: string,
  scenario: Scenario,
  choice: EmbedChoice,
  title: string,
): string {
  const src = embedUrl(pageHref, scenario, choice);
  return `<iframe src="${escapeAttr(src)}" width="${choice.width}" height="${choice.height}" style="border: 0; max-width: 100%" title="${escapeAttr(title)}" loading="lazy" allow="fullscreen"></iframe>`;
}

let open: HTMLDialogElement | null = null;

/**
 * Opens the dialog for the scenario `scenario()` returns (read again at every change of the
 * choices); focus returns to `opener` when it closes.
 */
export function openEmbedDialog(opener: HTMLElement, scenario: () => Scenario, title: () => string): void {
  if (open) {
    open.showModal();
    return;
  }
  const dialog = document.createElement('dialog');
  dialog.className = 'embed-dialog';
  dialog.setAttribute('aria-labelledby', 'embed-title');
  dialog.dataset.testid = 'embed-dialog';
  const heading = document.createElement('h2');
  heading.id = 'embed-title';
  heading.textContent = 'Embed this scenario';
  const intro = document.createElement('p');
  intro.textContent =
    'Paste this into a slide or a web page: the chart and the play, step and reset buttons, sized to the frame, with this scenario. Tick what else it shows.';

  const parts = document.createElement('fieldset');
  const legend = document.createElement('legend');
  legend.textContent = 'Also show';
  parts.append(legend);
  const boxes = EMBED_PARTS.map((part) => {
    const label = document.createElement('label');
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.value = part;
    box.dataset.testid = `embed-part-${part}`;
    label.append(box, ` ${PART_LABELS[part]}`);
    parts.append(label);
    return box;
  });

  const sizeLabel = document.createElement('label');
  sizeLabel.className = 'embed-size';
  const size = document.createElement('select');
  size.dataset.testid = 'embed-size';
  for (const [i, s] of SIZES.entries()) size.add(new Option(s.label, String(i)));
  sizeLabel.append('Frame size ', size);

  const pausedLabel = document.createElement('label');
  const paused = document.createElement('input');
  paused.type = 'checkbox';
  paused.checked = true;
  paused.dataset.testid = 'embed-paused';
  pausedLabel.append(paused, ' start paused at iteration 0 (Play or Step in the slide)');

  const codeLabel = document.createElement('label');
  codeLabel.className = 'embed-code';
  codeLabel.htmlFor = 'embed-snippet';
  codeLabel.textContent = 'The snippet';
  const code = document.createElement('textarea');
  code.id = 'embed-snippet';
  code.readOnly = true;
  code.rows = 5;
  code.dataset.testid = 'embed-snippet';

  const status = document.createElement('p');
  status.className = 'embed-status';
  status.setAttribute('role', 'status');
  status.dataset.testid = 'embed-status';

  const actions = document.createElement('div');
  actions.className = 'embed-actions';
  const copy = document.createElement('button');
  copy.type = 'button';
  copy.className = 'primary';
  copy.textContent = 'Copy snippet';
  copy.dataset.testid = 'embed-copy';
  const close = document.createElement('button');
  close.type = 'button';
  close.textContent = 'Close';
  close.dataset.testid = 'embed-close';
  actions.append(copy, close);

  const choice = (): EmbedChoice => {
    const s = SIZES[Number(size.value)] ?? SIZES[0];
    return {
      parts: boxes.filter((b) => b.checked).map((b) => b.value as EmbedPart),
      width: s.w,
      height: s.h,
      paused: paused.checked,
    };
  };
  const update = (): void => {
    code.value = embedSnippet(location.href, scenario(), choice(), title());
    status.textContent = '';
  };
  dialog.addEventListener('change', update);
  copy.addEventListener('click', () => {
    update();
    navigator.clipboard.writeText(code.value).then(
      () => (status.textContent = 'Snippet copied.'),
      () => {
        code.select();
        status.textContent = 'Copying is not allowed here: the snippet is selected, press Ctrl+C.';
      },
    );
  });
  close.addEventListener('click', () => dialog.close());
  dialog.addEventListener('close', () => opener.focus());
  dialog.append(heading, intro, parts, sizeLabel, pausedLabel, codeLabel, code, status, actions);
  document.body.append(dialog);
  open = dialog;
  // Read afresh at each opening: the scenario may have changed since.
  dialog.addEventListener('toggle', () => {
    if (dialog.open) update();
  });
  update();
  dialog.showModal();
}
