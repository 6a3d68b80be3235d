/**
 * File and link actions: the scenario in the URL (written at most every URL_UPDATE_MS and never
 * during a drag, read back on load and on hashchange), Copy link, Export / Import scenario (with the
 * size refusals of urlState.ts), and the table's exports: Export CSV in the CLI's format and Copy
 * Markdown / LaTeX of the block shown. Every refusal is said in the notice line; the app keeps the
 * scenario it was running.
 */
import {
  LAZY_SYSTEMS,
  LIMITS,
  PRESETS,
  clipText,
  defaultPreset,
  defaultScenario,
  systemById,
} from '../core/index.ts';
import type { Scenario } from '../core/index.ts';
import { lazySystemsNamedIn, loadSystemsNamedIn } from '../core/systems/index.ts';
import { download, slug } from './files.ts';
import { URL_UPDATE_MS } from './settings.ts';
import type { AppStore } from './store.ts';
import type * as TableExportsModule from './tableExports.ts';

type TableExports = typeof TableExportsModule;
import {
  hashOf,
  importRefusal,
  presetParam,
  scenarioFromHash,
  scenarioFromJson,
  scenarioJson,
} from './urlState.ts';

/** What the file actions need from the rest of the app. */
export interface FileHost {
  /** Asks for a render at the next animation frame. */
  request(): void;
  /** Says something in the notice line ('' hides it). */
  notice(text: string): void;
  /** Opens a scenario (a link's, a file's) as a preset would. */
  openScenario(scenario: Scenario, presetId: string): void;
  /** Runs an action as one undo step (an import can be undone). */
  undoable(action: () => void): void;
}

/** The page's buttons and file input the actions are wired to. */
export interface FileElements {
  exportCsv: HTMLElement;
  copyMarkdown: HTMLElement;
  copyLatex: HTMLElement;
  exportScenario: HTMLElement;
  importScenario: HTMLElement;
  importFile: HTMLInputElement;
  copyLink: HTMLElement;
}

export class FileActions {
  private urlDirty = false;
  private lastUrlWrite = -Infinity;
  private lastHash = '';
  /** A link opened on the page waits for its system's chunk: the URL is not written meanwhile. */
  private linkPending = false;
  private linkGeneration = 0;

  constructor(
    private readonly store: AppStore,
    private readonly host: FileHost,
    el: FileElements,
  ) {
    el.exportCsv.addEventListener('click', () => void this.exportCsv());
    el.copyMarkdown.addEventListener('click', () => void this.copyTable('md'));
    el.copyLatex.addEventListener('click', () => void this.copyTable('latex'));
    el.exportScenario.addEventListener('click', () =>
      download(
        `${slug(store.scenario.name)}.scenario.json`,
        scenarioJson(store.scenario),
        'application/json',
      ),
    );
    el.importScenario.addEventListener('click', () => el.importFile.click());
    el.importFile.addEventListener('change', () => void this.importFile(el.importFile));
    el.copyLink.addEventListener('click', () => void this.copyLink());
    // A link opened on this page (a same-document navigation: a clicked #scenario= link, a hash
    // typed into the address bar, Back or Forward between two of them) replaces the user's work, so
    // it is one undo step, as Import is; the page's first load is not (nothing to go back to).
    window.addEventListener('hashchange', () => {
      if (location.hash !== this.lastHash) this.loadHash(true);
    });
  }

  // ----- The link ---------------------------------------------------------------------------------

  /** The scenario changed: the URL follows at the next write. */
  markUrlDirty(): void {
    this.urlDirty = true;
  }

  /** Writes the scenario into the URL when it changed, at most every URL_UPDATE_MS (called per render). */
  writeUrl(now: number): void {
    // Not while a target is dragged: history.replaceState is slow enough to drop a frame each
    // time; the drag's end writes the URL (dragEnd marks it dirty).
    if (this.store.draggingKeyframe !== null || this.linkPending) return;
    // The address changed under us: a link was opened on this page (a same-document navigation) and
    // its hashchange event is still queued behind this frame. Writing now would replace the link's
    // scenario with the older one this write was for, and the event would then see our own hash and
    // do nothing: the link's scenario wins instead, as the event would have had it.
    if (location.hash !== this.lastHash && scenarioFromHash(location.hash)) {
      this.loadHash(true);
      return;
    }
    if (!this.urlDirty || now - this.lastUrlWrite < URL_UPDATE_MS) {
      if (this.urlDirty) this.host.request();
      return;
    }
    this.urlDirty = false;
    this.lastUrlWrite = now;
    const hash = hashOf(this.store.scenario);
    const atStart = this.store.presetId === defaultPreset().id && location.hash === '';
    if (hash !== location.hash && !atStart) {
      history.replaceState(null, '', hash);
      this.lastHash = location.hash; // as the browser spells it (the check above compares with it)
    }
  }

  /**
   * Reads the scenario from the URL hash, if it holds one. `undoable`: a link opened on the page
   * after it loaded, whose scenario (or the lecture, for a bad link) replaces the user's: one undo
   * step, so Undo brings their work back.
   */
  loadHash(undoable = false): void {
    // A system whose description is a chunk of its own comes first (the page's first load waited
    // for it in main.ts); meanwhile the link's hash stays as it is, and is read when the chunk is in.
    // The latest link wins: one opened while another waits supersedes it.
    const hash = location.hash;
    const generation = ++this.linkGeneration;
    this.linkPending = false;
    let text = '';
    try {
      // A link too long to be read is refused undecoded by scenarioFromHash: no system to load.
      if (hash.length <= 3 * LIMITS.maxScenarioBytes) text = decodeURIComponent(hash);
    } catch {
      // not URL text: scenarioFromHash says so
    }
    if (lazySystemsNamedIn(text).some((id) => systemById(id) === undefined)) {
      this.linkPending = true;
      this.lastHash = hash;
      void loadSystemsNamedIn(text)
        .catch((e: unknown) => console.error(e))
        .then(() => {
          if (generation !== this.linkGeneration) return;
          this.linkPending = false;
          this.readHash(hash, undoable);
        });
      return;
    }
    this.readHash(hash, undoable);
  }

  private readHash(hash: string, undoable: boolean): void {
    const open = (scenario: Scenario, presetId: string): void => {
      if (undoable) this.host.undoable(() => this.host.openScenario(scenario, presetId));
      else this.host.openScenario(scenario, presetId);
    };
    const r = scenarioFromHash(hash);
    if (!r) {
      this.loadPresetParam(open);
      return;
    }
    this.lastHash = hash;
    if (!r.ok) {
      this.host.notice(
        `The link’s scenario could not be used: ${r.message}. Showing the lecture example${undoable ? ' (Undo returns to your scenario)' : ''}.`,
      );
      open(defaultScenario(), defaultPreset().id);
      return;
    }
    const same = PRESETS.find((p) => JSON.stringify(p.scenario()) === JSON.stringify(r.scenario));
    open(r.scenario, same?.id ?? '');
    this.host.notice(undoable ? 'Opened the link’s scenario (Undo returns to yours).' : '');
  }

  /**
   * `preset=ID` in a link without a saved scenario opens that preset (a short link for a worksheet
   * or a slide: `?preset=unstable&play=0`); an unknown id is named in the notice, with the known ones.
   */
  private loadPresetParam(open: (scenario: Scenario, presetId: string) => void): void {
    const id = presetParam(location.search, location.hash);
    if (id === null) return;
    const preset = PRESETS.find((p) => p.id === id);
    if (!preset) {
      // Every shipped preset is named, the lazily loaded systems' too (loaded or not).
      const ids = new Set([...PRESETS.map((p) => p.id), ...LAZY_SYSTEMS.flatMap((l) => l.presets)]);
      this.host.notice(
        `The link's preset= names "${clipText(id, 40)}", which is not a preset (showing the lecture example; presets: ${[...ids].join(', ')}).`,
      );
      return;
    }
    open(preset.scenario(), preset.id);
  }

  private async copyLink(): Promise<void> {
    const hash = hashOf(this.store.scenario);
    history.replaceState(null, '', hash);
    this.lastHash = location.hash;
    try {
      await navigator.clipboard.writeText(location.href);
      this.host.notice('Link copied: it opens this scenario.');
    } catch {
      this.host.notice(`Copy this link: ${location.href}`);
    }
  }

  // ----- Scenario files ---------------------------------------------------------------------------

  private async importFile(input: HTMLInputElement): Promise<void> {
    const file = input.files?.[0];
    input.value = '';
    if (!file) return;
    // Refused before reading when too large (or empty): the size is known without reading.
    const refusal = importRefusal(file.name, file.size);
    if (refusal !== null) {
      this.host.notice(refusal);
      return;
    }
    const text = await file.text();
    // A system whose description is a chunk of its own is loaded before the file is read; a chunk
    // that fails leaves the file refused as naming an unknown system, with the reason logged.
    await loadSystemsNamedIn(text).catch((e: unknown) => console.error(e));
    const r = scenarioFromJson(text);
    if (!r.ok) {
      this.host.notice(`${clipText(file.name)} could not be used: ${r.message}`);
      return;
    }
    this.host.notice(`Loaded ${clipText(file.name)}.`);
    this.host.undoable(() => this.host.openScenario(r.scenario, ''));
  }

  // ----- The table's exports (their code is in tableExports.ts's chunk, loaded at the first press) --

  /** The table of the current iterate as CSV (tableExports.ts), or null while it is not whole. */
  async csvOfCurrentIterate(): Promise<string | null> {
    return (await import('./tableExports.ts')).csvOfShownIterate(this.store);
  }

  private async exports(what: string): Promise<TableExports | null> {
    return import('./tableExports.ts').catch((e: unknown) => {
      this.host.notice(`${what} could not be loaded (${e instanceof Error ? e.message : String(e)}).`);
      return null;
    });
  }

  private async exportCsv(): Promise<void> {
    (await this.exports('Export CSV'))?.exportCsv(this.store, this.host);
  }

  private async copyTable(kind: 'md' | 'latex'): Promise<void> {
    await (
      await this.exports(`Copy ${kind === 'md' ? 'Markdown' : 'LaTeX'}`)
    )?.copyTable(kind, this.store, this.host);
  }
}
