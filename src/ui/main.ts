/**
 * Entry point of the browser app: lays out the parts of the page the link asks for (pageParts.ts:
 * `embed=`, `hide=`), loads the styles, starts the controller (which starts the solver worker and the
 * views), exposes the test and benchmark hook `window.__stc`, wires Share → Embed, registers the
 * offline cache (offline.ts), and chooses the page's language (`lang=`, else the browser's).
 */
// Test-only systems: empty in the app's builds; the test build registers made-up systems here,
// before anything reads the registry (scripts/testSystems.ts, docs/architecture.md).
import 'virtual:test-systems';
import './style.css';
import './tour/tour.css';
import { App } from './app.ts';
import { loadSystemsNamedIn } from '../core/systems/index.ts';
import type { DebugHook } from './app.ts';
import { numberLocale } from './numberLocale.ts';
import { registerOfflineCache } from './offline.ts';
import type { PageParts } from './pageParts.ts';
import type { Catalogue } from './translate.ts';

/** The languages besides English: one catalogue file each (translate.ts), loaded only when chosen. */
const CATALOGUES = import.meta.glob<{ default: Catalogue }>('./i18n/*.ts');
const LANGS = ['en', ...Object.keys(CATALOGUES).map((path) => path.slice('./i18n/'.length, -'.ts'.length))];

declare global {
  interface Window {
    __stc?: DebugHook & { app: App };
  }
}

function start(parts: PageParts | null): void {
  // The link's language, else the browser's when the page has it, else English.
  const browser = navigator.language.split('-')[0]!.toLowerCase();
  const lang = parts?.lang ?? (LANGS.includes(browser) ? browser : 'en');
  const catalogue = CATALOGUES[`./i18n/${lang}.ts`];
  if (!catalogue) {
    run(parts);
    return;
  }
  numberLocale.comma = new Intl.NumberFormat(lang).format(1.5).includes(',');
  numberLocale.lang = lang;
  // The catalogue is in place before the app writes a word or loads the chart library (translate.ts);
  // a chunk that fails leaves the page in English.
  void Promise.all([import('./translate.ts'), catalogue()])
    .then(([t, c]) => t.translatePage(c.default, numberLocale.comma))
    .catch((e: unknown) => console.error(e))
    .finally(() => run(parts));
}

function run(parts: PageParts | null): void {
  const app = new App();
  void app.debugHook().then((hook) => (window.__stc = { ...hook, app }));
  const notice = document.getElementById('notice');
  if (parts && parts.ignored.length > 0 && notice) {
    // One text node per line, so each is translated as the sentence it is.
    notice.replaceChildren(...parts.ignored.flatMap((line, i) => (i === 0 ? [line] : [' ', line])));
    notice.hidden = false;
  }
  // Share → Embed: the dialog's code comes on first use.
  const embedOpen = document.getElementById('embed-open');
  embedOpen?.addEventListener('click', () => {
    void import('./embedDialog.ts').then((m) =>
      m.openEmbedDialog(
        embedOpen,
        () => app.store.scenario,
        () => `Spacetime Control: ${document.getElementById('subtitle')?.textContent?.trim() ?? ''}`,
      ),
    );
  });
  // The measuring tools: their code comes on first use.
  const measure = document.getElementById('measure-toggle');
  const measureSlot = document.getElementById('measure-slot');
  measure?.addEventListener('click', () => {
    void import('./measure/measureTools.ts').then((m) => {
      if (!measureSlot) return;
      const on = m.toggleMeasureTools(app.store, measureSlot);
      measure.setAttribute('aria-pressed', String(on));
      if (on) measureSlot.scrollIntoView({ block: 'nearest' });
    });
  });
  registerOfflineCache();
  const locks = parts?.lock ?? [];
  if (locks.length > 0) void import('./locks.ts').then((m) => m.applyLocks(app.store, locks));
}

// A link that names a system whose description is a chunk of its own (its scenario's system, a
// preset of it) waits for that chunk, so the link's scenario is read with the system registered;
// a chunk that fails leaves the link to be refused with a message as naming an unknown system.
let link = location.search + location.hash;
try {
  link = decodeURIComponent(link);
} catch {
  // read as it is
}
const systems = loadSystemsNamedIn(link).catch((e: unknown) => console.error(e));
// The parts are laid out before the App starts, so the charts size themselves to the boxes the parts
// leave them; only a link that names parts waits for their (small) chunk.
if (/[?&#](embed|hide|lock|lang)=/.test(location.search + location.hash)) {
  void import('./pageParts.ts').then((m) => {
    const parts = m.pagePartsOf(location.search, location.hash, LANGS);
    m.applyPageParts(document.documentElement, parts);
    void systems.then(() => start(parts));
  });
} else void systems.then(() => start(null));
