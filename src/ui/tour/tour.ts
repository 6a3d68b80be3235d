/**
 * The lecture tour (docs/tour.md): the lecture walked from a clicker. A tour is data (tourFormat.ts,
 * the default in lectureTour.ts); this controller stands at one position of it at a time and brings
 * the app there: presentation mode, the stop's preset, its views and layout (`data-tour-views` on the
 * root, style.css), the lesson step open, the run paused at the stop's iteration or playing from the
 * initial guess, and the stop's sentence in the tour bar. The keys a clicker sends move it: PageDown,
 * → and N to the next position, PageUp, ← and B back (tourLoader.ts takes them while touring); the
 * position is in the link (`tour=1&stop=N`), so a link opens the lecture at any stop.
 *
 * Reaching an iteration: from the one before, paused, it is one Step (the table's rows one press
 * each); from anywhere else the run restarts at the initial guess and steps there, each Step sent when
 * the previous one's frame has arrived (the solver is deterministic: the same preset and the same
 * number of steps give the lecture's numbers).
 */
import type { AppStore } from '../store.ts';
import { SPEEDS } from '../settings.ts';
import { withLaunchParam } from '../urlState.ts';
import { controlCount } from '../../core/index.ts';
import type { Tour, TourPosition, TourStop } from './tourFormat.ts';
import { tourPositions } from './tourFormat.ts';

/** What the tour drives: app.ts supplies these from its controllers and views. */
export interface TourHost {
  readonly store: AppStore;
  /** Enters presentation mode (loading its code); `fromUser` also asks for fullscreen. */
  present(fromUser: boolean): Promise<void>;
  choosePreset(id: string): void;
  /** A new run from the initial guess (Reset). */
  reset(): void;
  step(): void;
  /** Play (true) or pause (false) the current run. */
  setPlaying(on: boolean): void;
  setSpeedIndex(index: number): void;
  showLesson(on: boolean): void;
  showLandscape(on: boolean): void;
  setLab(on: boolean): void;
  setTrajectories(on: boolean): void;
  setLessonStep(k: number): void;
  /** Redraw at the next animation frame. */
  request(): void;
  /** The tour ended (its End button, or a tour that could not be read). */
  ended(): void;
}

/** Longest wait for one Step's frame before the tour says the solver does not answer. */
const STEP_WAIT_MS = 15_000;
/** The lesson's type size on the wall, px: never under 18 (the room's rule), at most 30. */
const LESSON_MIN_PX = 18;
const LESSON_MAX_PX = 30;

export class TourController {
  private readonly host: TourHost;
  private readonly tour: Tour;
  private readonly positions: TourPosition[];
  private readonly bar: HTMLElement;
  private readonly barSlot: HTMLElement;
  private readonly where: HTMLElement;
  private readonly say: HTMLElement;
  private readonly facts: HTMLElement;
  private readonly prevButton: HTMLButtonElement;
  private readonly nextButton: HTMLButtonElement;
  private index = -1;
  /** Bumped at every move: an older move's stepping stops when a newer one begins. */
  private generation = 0;
  /** The position the run was last brought to (for the one-Step move), or null. */
  private reached: { stop: number; iteration: number; runId: number } | null = null;
  private factsTimer = 0;
  private fitObserver: ResizeObserver | null = null;
  private readonly observed = new WeakSet<Element>();
  private fitPending = false;
  /** False once the tour has ended. */
  private active = true;

  constructor(host: TourHost, tour: Tour, barSlot: HTMLElement) {
    this.host = host;
    this.barSlot = barSlot;
    this.tour = tour;
    this.positions = tourPositions(tour);
    const bar = document.createElement('section');
    bar.className = 'tour-bar';
    bar.dataset.testid = 'tour-bar';
    bar.setAttribute('aria-label', `Lecture tour: ${tour.title}`);
    bar.innerHTML = `
      <button type="button" class="tour-prev" data-testid="tour-prev" aria-keyshortcuts="PageUp ArrowLeft B" title="Previous stop (PageUp, ← or B)" aria-label="Previous stop (PageUp, ← or B)">◀</button>
      <div class="tour-text">
        <p class="tour-say"><strong class="tour-where" data-testid="tour-where"></strong> <span data-testid="tour-say"></span></p>
        <p class="tour-facts" data-testid="tour-facts" hidden></p>
      </div>
      <button type="button" class="tour-next" data-testid="tour-next" aria-keyshortcuts="PageDown ArrowRight N" title="Next stop (PageDown, → or N)" aria-label="Next stop (PageDown, → or N)">▶</button>
      <button type="button" class="tour-end" data-testid="tour-end" title="End the tour (the app stays as it is)" aria-label="End the tour (the app stays as it is)">End tour</button>`;
    bar.setAttribute('aria-live', 'polite');
    barSlot.appendChild(bar);
    this.bar = bar;
    this.where = bar.querySelector('.tour-where')!;
    this.say = bar.querySelector('[data-testid="tour-say"]')!;
    this.facts = bar.querySelector('.tour-facts')!;
    this.prevButton = bar.querySelector('.tour-prev')!;
    this.nextButton = bar.querySelector('.tour-next')!;
    this.prevButton.addEventListener('click', () => this.move(-1));
    this.nextButton.addEventListener('click', () => this.move(1));
    bar.querySelector('.tour-end')!.addEventListener('click', () => this.end());
  }

  get count(): number {
    return this.positions.length;
  }

  /** The position shown (0-based). */
  get position(): number {
    return this.index;
  }

  get stop(): TourStop | null {
    const p = this.positions[this.index];
    return p ? this.tour.stops[p.stop]! : null;
  }

  /** One position on (+1) or back (−1); at either end it stays. */
  move(delta: number): void {
    const next = Math.max(0, Math.min(this.positions.length - 1, this.index + delta));
    if (next !== this.index) void this.go(next);
  }

  /** Brings the app to position `k` (0-based) and writes it into the link. */
  async go(k: number, fromUser = false): Promise<void> {
    const pos = this.positions[k];
    if (!pos) return;
    if (!this.active) {
      // Started again after an end: the bar comes back.
      this.active = true;
      this.barSlot.appendChild(this.bar);
    }
    const from = this.index;
    this.index = k;
    const gen = ++this.generation;
    const stop = this.tour.stops[pos.stop]!;
    const root = document.documentElement;
    root.dataset.tour = '1';
    this.drawBar(pos, stop);
    history.replaceState(
      history.state,
      '',
      withLaunchParam(withLaunchParam(location.href, 'tour', '1'), 'stop', String(k + 1)),
    );
    await this.host.present(fromUser);
    if (gen !== this.generation) return;
    this.layout(stop);
    const h = this.host;
    const s = h.store;
    const prev = this.positions[from];
    if (stop.run.kind === 'play') {
      this.reached = null;
      // A playing stop always starts from the initial guess: the motion is what the room watches.
      // Playing is set first, so the new run's configure carries it.
      const speed = stop.run.speed;
      const index = speed === null ? -1 : speed === 'max' ? SPEEDS.length - 1 : nearestSpeed(speed);
      if (index >= 0) h.setSpeedIndex(index);
      h.setPlaying(true);
      if (s.presetId !== stop.preset) h.choosePreset(stop.preset);
      else h.reset();
    } else {
      const target = pos.iteration ?? 0;
      const r = this.reached;
      const fresh = s.presetId !== stop.preset;
      const at = (n: number): boolean =>
        !fresh &&
        r !== null &&
        prev !== undefined &&
        r.runId === s.runId &&
        r.iteration === n &&
        !s.playing &&
        s.frame?.runId === s.runId &&
        s.frame.iteration === n;
      const there = at(target);
      const oneOn = at(target - 1);
      h.setPlaying(false);
      if (!there) {
        // A new run (the preset's, or a reset) gets the next run id when it is sent.
        let minRunId = s.runId;
        if (fresh) {
          h.choosePreset(stop.preset);
          minRunId = s.runId + 1;
        } else if (!oneOn) {
          h.reset();
          minRunId = s.runId + 1;
        }
        const ok = await this.stepTo(target, minRunId, gen);
        if (!ok || gen !== this.generation) return;
      }
      this.reached = { stop: pos.stop, iteration: target, runId: s.runId };
    }
    h.request();
    this.scheduleFit();
    // A new stop starts at its top: the lesson and the slots scroll back (their content changed).
    for (const el of document.querySelectorAll<HTMLElement>(
      '#lesson-slot, .lesson-body, #landscape-slot, #lab-slot',
    ))
      el.scrollTop = 0;
    window.scrollTo(0, 0);
  }

  /** Steps the current run, paused, until its frame shows iteration `target`; false when superseded or stuck. */
  private async stepTo(target: number, minRunId: number, gen: number): Promise<boolean> {
    const s = this.host.store;
    // The run the reset or the preset asked for is sent at the next animation frame: wait for its iteration 0.
    const current = (): number | null =>
      s.frame && s.runId >= minRunId && s.frame.runId === s.runId ? s.frame.iteration : null;
    if (!(await this.until(() => current() !== null && !s.playing, gen))) return false;
    const it = current()!;
    if (it > target) return false;
    // The worker takes each Step message as one iteration, in order: all of them at once, then the
    // frame of the last (frames in between may be skipped, as while playing).
    for (let k = it; k < target; k++) this.host.step();
    return this.until(() => current() === target || (current() ?? -1) > target, gen).then(
      (ok) => ok && current() === target,
    );
  }

  /** Resolves true once `cond` holds (checked each animation frame), false if superseded or timed out. */
  private until(cond: () => boolean, gen: number): Promise<boolean> {
    const t0 = performance.now();
    return new Promise((resolve) => {
      const tick = (): void => {
        if (gen !== this.generation) return resolve(false);
        if (cond()) return resolve(true);
        if (performance.now() - t0 > STEP_WAIT_MS) return resolve(false);
        requestAnimationFrame(tick);
      };
      tick();
    });
  }

  /** Fits the lesson step to its box at the next animation frame (and whenever either changes size). */
  private scheduleFit(): void {
    this.observeLesson();
    if (this.fitPending) return;
    this.fitPending = true;
    requestAnimationFrame(() => {
      this.fitPending = false;
      // The panel comes in a chunk of its own and may have come since the request: its body and
      // steps are watched from the frame that first sees them, or a later growth goes unfitted.
      this.observeLesson();
      this.fitLesson();
      // Until the panel is here, look again next frame.
      if (!document.querySelector('.lesson-body') && this.stop?.views === 'lesson') this.scheduleFit();
    });
  }

  /**
   * Watches the lesson's body and every step in it now: a change of either's size, and the panel's
   * rewrites of its steps as the worker's numbers arrive, fit again. The panel builds its steps after
   * the body, and a step grows later without a mutation of its own (its numbers shown, a font come);
   * observing an observed element again does nothing.
   */
  private observeLesson(): void {
    const body = document.querySelector<HTMLElement>('.lesson-body');
    if (!body) return;
    if (!this.fitObserver) this.fitObserver = new ResizeObserver(() => this.scheduleFit());
    if (!this.observed.has(body)) {
      this.observed.add(body);
      this.fitObserver.observe(body);
      new MutationObserver(() => this.scheduleFit()).observe(body, { childList: true, subtree: true });
    }
    for (const step of body.querySelectorAll<HTMLElement>('.lesson-step')) this.fitObserver.observe(step);
  }

  /**
   * The lesson step's type size: the largest of LESSON_MIN_PX..LESSON_MAX_PX at which the step fits
   * its box with no scrolling (a short step grows for the room, a tall one shrinks, never below 18 px;
   * a step taller than its box even then is split over two stops, `lessonPart`).
   */
  private fitLesson(): void {
    const body = document.querySelector<HTMLElement>('.lesson-body');
    if (!body) return;
    if (this.stop?.views !== 'lesson' || !this.active) {
      body.style.removeProperty('--tour-lesson-px');
      return;
    }
    // A formula wider than the box scrolls inside its own `.math-scroll`: that does not fit either.
    const wide = Array.from(body.querySelectorAll<HTMLElement>('.lesson-step:not([hidden]) .math-scroll'));
    const fits = (px: number): boolean => {
      body.style.setProperty('--tour-lesson-px', `${px}px`);
      return (
        body.scrollHeight <= body.clientHeight + 1 &&
        body.scrollWidth <= body.clientWidth + 1 &&
        wide.every((m) => m.offsetParent === null || m.scrollWidth <= m.clientWidth + 1)
      );
    };
    let lo = LESSON_MIN_PX;
    let hi = LESSON_MAX_PX;
    if (fits(hi)) return;
    while (hi - lo > 0.5) {
      const mid = (lo + hi) / 2;
      if (fits(mid)) lo = mid;
      else hi = mid;
    }
    fits(Math.floor(lo * 2) / 2);
  }

  private layout(stop: TourStop): void {
    const h = this.host;
    const root = document.documentElement;
    root.dataset.tourViews = stop.views;
    if (stop.lessonPart !== null) root.dataset.tourPart = String(stop.lessonPart);
    else delete root.dataset.tourPart;
    // The landscape first: leaving it clears the stage's view, which the lab then takes.
    h.showLandscape(stop.views === 'landscape');
    h.showLesson(stop.views === 'lesson');
    h.setLab(stop.views === 'lab');
    h.setTrajectories(stop.views === 'trajectories');
    if (stop.lesson !== null) h.setLessonStep(stop.lesson);
    window.dispatchEvent(new Event('resize'));
  }

  private drawBar(pos: TourPosition, stop: TourStop): void {
    const k = this.index;
    const sub = stop.run.kind === 'steps' && pos.iteration !== null ? ` · iteration ${pos.iteration}` : '';
    this.where.textContent = `${k + 1}/${this.positions.length} · ${stop.title}${sub}:`;
    this.say.textContent = stop.say;
    this.prevButton.disabled = k <= 0;
    this.nextButton.disabled = k >= this.positions.length - 1;
    this.facts.hidden = stop.facts === null;
    window.clearInterval(this.factsTimer);
    if (stop.facts === 'gradient-cost') {
      this.drawFacts();
      // The cost is measured by the worker as the run goes: the line follows it twice a second.
      this.factsTimer = window.setInterval(() => this.drawFacts(), 500);
    }
  }

  /** The gradient's method and cost for the room, against what forward sensitivities would take. */
  private drawFacts(): void {
    const s = this.host.store;
    const f = s.frame;
    const nu = controlCount(s.scenario);
    let text: string;
    if (!f || f.runId !== s.runId) text = `u has ${nu} numbers: waiting for the first iterate…`;
    else {
      const ms =
        f.evaluationMs > 0
          ? `${f.evaluationMs < 10 ? f.evaluationMs.toFixed(2) : f.evaluationMs.toFixed(1)} ms`
          : 'timing…';
      if (f.gradientMethod === 'adjoint')
        text = `u has ${nu} numbers. φ and all of dφ/du by the adjoint: ${ms} per iterate, one sweep forward and one back. Forward sensitivities would carry ${nu} columns through every step, about ${nu} times the work.`;
      else if (f.gradientMethod === 'forward')
        text = `u has ${nu} numbers. φ and dφ/du by forward sensitivities, ${nu} columns through every step: ${ms} per iterate. The adjoint would take one sweep back.`;
      else text = `u has ${nu} numbers. dφ/du by finite differences: ${ms} per iterate.`;
    }
    if (this.facts.textContent !== text) this.facts.textContent = text;
  }

  /** Leaves the tour: the app stays where it is (presenting), the bar and the link's tour go. */
  end(): void {
    this.generation++;
    this.active = false;
    this.fitLesson();
    window.clearInterval(this.factsTimer);
    const root = document.documentElement;
    delete root.dataset.tour;
    delete root.dataset.tourViews;
    delete root.dataset.tourPart;
    this.host.setTrajectories(false);
    this.bar.remove();
    history.replaceState(
      history.state,
      '',
      withLaunchParam(withLaunchParam(location.href, 'tour', null), 'stop', null),
    );
    window.dispatchEvent(new Event('resize'));
    this.host.ended();
  }
}

/** Index of SPEEDS nearest `itPerSecond` (on a log scale). */
function nearestSpeed(itPerSecond: number): number {
  let best = 0;
  let bestGap = Infinity;
  SPEEDS.forEach((v, i) => {
    if (v === 'max') return;
    const gap = Math.abs(Math.log(v / itPerSecond));
    if (gap < bestGap) {
      bestGap = gap;
      best = i;
    }
  });
  return best;
}
