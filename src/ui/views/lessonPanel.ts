/**
 * The lesson panel: the lecture's method in its order, five steps (discretize, controls, objective,
 * sensitivities, update), each written as formulas with the current iterate's numbers plugged in,
 * updated live as the target moves or the iteration advances. It shows the worker's `lesson` numbers
 * (src/core/lesson.ts) as MathML; it computes no physics (only the display's own arithmetic, such as
 * x_9 − x̂ for a printed difference).
 *
 * Navigation: Previous / Next buttons, a row of step buttons, and keys N / B or PageDown / PageUp (a
 * presenter's clicker sends those), which act wherever the focus is except inside a text field (bound
 * in lessonNav.ts, so they work before this file's chunk has loaded: app.ts loads it lazily).
 * Options under the steps turn the chart's predicted arc and the "Trajectories" figure on and off.
 */
import type { LessonKeyframe, LessonNumbers } from '../../core/index.ts';
import { optimizerById, systemById, systemHasLesson } from '../../core/index.ts';
import type { LessonRequest } from '../../worker/protocol.ts';
import type { AppStore } from '../store.ts';
import { patchHtml, setAttr, setHidden, setText } from '../domPatch.ts';
import { tr } from '../words.ts';
import { LESSON_STEPS, lessonRequestOf, setLessonStep } from './lessonNav.ts';
import {
  column,
  deriv,
  inline,
  math,
  matrix,
  mi,
  mn,
  mnp,
  mo,
  mrow,
  msub,
  msup,
  mtext,
  num,
  squared,
  sub,
} from '../mathml.ts';

export interface LessonEvents {
  /** Something the worker must know changed (the focus step, the prediction on or off). */
  requestChanged(): void;
  /** The chart must be redrawn (the step's marks, the figure or the prediction toggled). */
  redrawChart(): void;
}

/** Most keyframe terms written out one by one (the rest are summed in one line). */
const MAX_TERMS = 6;

/** The state components' symbols, in the state's order. */
const STATE = ['x', 'y', 'ẋ', 'ẏ'] as const;

/** The part of Plotly's graph div the panel uses: its event hook (present once a plot was drawn). */
type GraphDiv = HTMLElement & {
  on?: (
    event: string,
    cb: (e: { points?: { data?: { name?: string }; customdata?: unknown }[] }) => void,
  ) => void;
};

export class LessonPanel {
  readonly root: HTMLElement;
  private readonly store: AppStore;
  private readonly events: LessonEvents;
  private readonly steps: HTMLElement[] = [];
  private readonly stepButtons: HTMLButtonElement[] = [];
  private readonly prev: HTMLButtonElement;
  private readonly next: HTMLButtonElement;
  private readonly where: HTMLElement;
  private readonly predictedToggle: HTMLInputElement;
  private readonly trajectoriesToggle: HTMLInputElement;
  private readonly predictedNote: HTMLElement;
  private readonly trajectoriesNote: HTMLElement;
  /** Markup last written per step (a frame that changes nothing rewrites nothing). */
  private readonly written: string[] = [];
  /** The main chart's graph div (its hover events choose the timestep), and whether they are hooked. */
  private readonly chart: GraphDiv | null;
  private chartHooked = false;
  /** The arc's timestep under the pointer on the main chart, or null. */
  private hoverStep: number | null = null;
  /** The step last drawn (a change of step scrolls the panel's box back to its top). */
  private drawnStep = 0;

  constructor(slot: HTMLElement, store: AppStore, events: LessonEvents, chart: HTMLElement | null = null) {
    this.store = store;
    this.events = events;
    this.chart = chart;
    const root = document.createElement('section');
    root.className = 'card lesson';
    root.dataset.testid = 'lesson';
    root.setAttribute('aria-labelledby', 'lesson-title');
    root.innerHTML = `
      <div class="lesson-head">
        <h2 id="lesson-title">The method, step by step <small>the lecture’s steps with this iterate’s numbers</small></h2>
        <div class="lesson-nav" role="group" aria-label="Lesson steps">
          <button type="button" class="lesson-prev" data-testid="lesson-prev" aria-keyshortcuts="B PageUp" title="Previous lesson step (B or PageUp)" aria-label="Previous lesson step (B or PageUp)">◀ Previous</button>
          <ol class="lesson-tabs"></ol>
          <button type="button" class="lesson-next" data-testid="lesson-next" aria-keyshortcuts="N PageDown" title="Next lesson step (N or PageDown)" aria-label="Next lesson step (N or PageDown)">Next ▶</button>
        </div>
      </div>
      <p class="lesson-where" data-testid="lesson-where"></p>
      <div class="lesson-body"></div>
      <div class="lesson-options">
        <label><input type="checkbox" data-testid="toggle-predicted" /> predicted arc (dashed)</label>
        <span class="lesson-note" data-testid="predicted-note"></span>
        <label><input type="checkbox" data-testid="toggle-trajectories" /> “Trajectories” figure</label>
        <span class="lesson-note" data-testid="trajectories-note"></span>
      </div>`;
    slot.appendChild(root);
    this.root = root;
    const q = <T extends Element>(sel: string): T => root.querySelector<T>(sel)!;
    this.prev = q('.lesson-prev');
    this.next = q('.lesson-next');
    this.where = q('.lesson-where');
    this.predictedToggle = q('[data-testid="toggle-predicted"]');
    this.trajectoriesToggle = q('[data-testid="toggle-trajectories"]');
    this.predictedNote = q('[data-testid="predicted-note"]');
    this.trajectoriesNote = q('[data-testid="trajectories-note"]');
    const tabs = q<HTMLOListElement>('.lesson-tabs');
    const body = q('.lesson-body');
    LESSON_STEPS.forEach((title, k) => {
      const li = document.createElement('li');
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'lesson-tab';
      b.dataset.testid = `lesson-tab-${k + 1}`;
      b.textContent = `${k + 1}. ${title}`;
      b.title = `${k + 1}. ${title}: show this step of the lesson`;
      b.setAttribute('aria-label', b.title);
      b.addEventListener('click', () => this.go(k + 1));
      li.appendChild(b);
      tabs.appendChild(li);
      this.stepButtons.push(b);
      const sec = document.createElement('section');
      sec.className = 'lesson-step';
      sec.dataset.testid = `lesson-step-${k + 1}`;
      sec.setAttribute('aria-label', `Step ${k + 1}: ${title}`);
      sec.hidden = true;
      body.appendChild(sec);
      this.steps.push(sec);
      this.written.push('');
    });
    this.prev.addEventListener('click', () => this.go(this.store.lessonStep - 1));
    this.next.addEventListener('click', () => this.go(this.store.lessonStep + 1));
    this.predictedToggle.checked = store.showPredicted;
    this.trajectoriesToggle.checked = store.showTrajectories;
    this.predictedToggle.addEventListener('change', () => {
      store.showPredicted = this.predictedToggle.checked;
      store.touch('lesson');
      this.events.requestChanged();
      this.events.redrawChart();
    });
    this.trajectoriesToggle.addEventListener('change', () => {
      store.showTrajectories = this.trajectoriesToggle.checked;
      store.touch('lesson');
      this.events.redrawChart();
    });
  }

  /** What the worker should compute for the panel. */
  request(): LessonRequest {
    return lessonRequestOf(this.store, this.hoverStep);
  }

  /**
   * Hooks Plotly's hover events of the main chart once it has drawn (Plotly adds `on` to the graph
   * div then): the arc's point under the pointer becomes the lesson's timestep i.
   */
  private hookChart(): void {
    const gd = this.chart;
    if (this.chartHooked || !gd || typeof gd.on !== 'function') return;
    this.chartHooked = true;
    gd.on('plotly_hover', (e) => {
      const pt = e.points?.find((p) => p.data?.name === 'arc' || p.data?.name === 'predicted');
      const step = typeof pt?.customdata === 'number' ? pt.customdata : null;
      if (step === null || step === this.hoverStep) return;
      this.hoverStep = step;
      this.events.requestChanged();
    });
    gd.on('plotly_unhover', () => {
      if (this.hoverStep === null) return;
      this.hoverStep = null;
      this.events.requestChanged();
    });
  }

  /** Shows lesson step k (clamped to 1..5). */
  go(k: number): void {
    if (setLessonStep(this.store, k)) this.events.redrawChart();
  }

  draw(): void {
    this.hookChart();
    const s = this.store;
    const active = s.lessonStep;
    // A new step starts at its top: its box (presentation mode's slot, or the panel's body) scrolls back.
    if (active !== this.drawnStep) {
      this.drawnStep = active;
      const slot = this.root.parentElement;
      if (slot && slot.scrollTop !== 0) slot.scrollTop = 0;
      if (this.root.scrollTop !== 0) this.root.scrollTop = 0;
    }
    // Drawn every display frame while the run moves: only what changed is written (domPatch.ts).
    if (this.prev.disabled !== active <= 1) this.prev.disabled = active <= 1;
    if (this.next.disabled !== active >= LESSON_STEPS.length)
      this.next.disabled = active >= LESSON_STEPS.length;
    this.stepButtons.forEach((b, k) => setAttr(b, 'aria-current', k + 1 === active ? 'step' : null));
    // The worked numbers are the lecture's, for the point mass; another system's S(x, u) has no lesson
    // numbers (the core's systemHasLesson, the rule the worker's hasLesson applies: it sends none), so
    // say so instead of leaving the lecture's text up.
    const system = s.scenario.system;
    const own = systemById(system)?.lessonText;
    this.root.classList.toggle('lesson-own', !systemHasLesson(system) && own !== undefined);
    if (!systemHasLesson(system) && own) {
      // The system's own short lesson (its controls, its gradient, its maths) in the steps' place.
      this.steps.forEach((sec) => setHidden(sec, true));
      setText(this.where, own.map((p) => tr(p)).join('\n\n'));
      return;
    }
    if (!systemHasLesson(system)) {
      this.steps.forEach((sec) => setHidden(sec, true));
      const title = systemById(system)?.title ?? system;
      setText(
        this.where,
        `The worked numbers are the lecture’s point mass. The ${title.toLowerCase()} follows the same four steps — discretize into x_{i+1} = S(x_i, u_i), add god forces, write the objective, differentiate it — with its own S; docs/model.md describes it. Choose the point mass in the system menu to see every number.`,
      );
      this.drawNotes();
      return;
    }
    this.steps.forEach((sec, k) => setHidden(sec, k + 1 !== active));
    const l = s.shownLesson;
    setText(
      this.where,
      l
        ? `Iteration ${l.iteration} of this run · timestep i = ${l.step} (point at the arc or a column of the sensitivity table to choose i)`
        : 'Waiting for the solver…',
    );
    if (l) {
      const html = this.stepMarkup(active, l);
      if (html !== this.written[active - 1]) {
        // Morphed, not replaced: from one iterate to the next only numbers change, so only their
        // text nodes are written (a fresh innerHTML rebuilt the layout of every MathML element).
        patchHtml(this.steps[active - 1]!, html);
        this.written[active - 1] = html;
      }
    }
    this.drawNotes();
  }

  private drawNotes(): void {
    // The figure may be switched from elsewhere (the lecture tour): the box shows what is drawn.
    if (this.trajectoriesToggle.checked !== this.store.showTrajectories)
      this.trajectoriesToggle.checked = this.store.showTrajectories;
    const s = this.store;
    const p = s.predicted;
    const f = s.frame;
    let note: string;
    if (!s.showPredicted) note = 'off';
    else if (s.draggingKeyframe !== null) note = 'shown again when the target is let go';
    else if (!f || f.iteration === 0)
      note = 'shown once the optimizer has taken a step (from iteration 1 on)';
    else if (!p || p.fromIteration !== f.iteration - 1)
      note = 'pause or step to see it: at this problem size it is left out while the run plays';
    else if (p.linearModel)
      note = `iteration ${p.fromIteration} → ${f.iteration}: it lies on the re-simulated arc (largest gap ${num(p.maxGap, 2)} m): the model is linear in u, so the first-order prediction is exact`;
    else
      note = `iteration ${p.fromIteration} → ${f.iteration}: up to ${num(p.maxGap, 3)} m from the re-simulated arc: the model is nonlinear in u (${p.nonlinearity || 'its dynamics'}), and the sensitivities only linearize it`;
    setText(this.predictedNote, note);
    const n = s.iterationArcs.length;
    setText(
      this.trajectoriesNote,
      !s.showTrajectories
        ? 'off'
        : n === 0
          ? 'waiting for the run’s first iterate'
          : `iterations 0–${s.iterationArcs[n - 1]!.iteration} of this run, each in its colour (the first 12 are kept; Reset starts a new run)`,
    );
  }

  private stepMarkup(k: number, l: LessonNumbers): string {
    switch (k) {
      case 1:
        return this.discretize(l);
      case 2:
        return this.controls(l);
      case 3:
        return this.objective(l);
      case 4:
        return this.sensitivities(l);
      default:
        return this.update(l);
    }
  }

  // ---- 1. Discretize ----

  private discretize(l: LessonNumbers): string {
    const i = l.step;
    const hasDrag = l.drag !== 0;
    const hasForce = l.inputJacobian !== null;
    const aParts = [mrow(mo('('), mn(0), mo(','), mo('−'), mi('g'), mo(')'))];
    if (hasDrag)
      aParts.push(
        mrow(
          mo('−'),
          mi('c'),
          mo('|'),
          mi('v'),
          mo('−'),
          mi('w'),
          mo('|'),
          mo('('),
          mi('v'),
          mo('−'),
          mi('w'),
          mo(')'),
        ),
      );
    if (hasForce) aParts.push(mrow(mo('+'), sub('a', 'i')));
    const rule = math(
      mrow(
        sub('x', 'i+1'),
        mo('='),
        mi('S'),
        mrow(mo('('), sub('x', 'i'), mo(')')),
        mo(':'),
        column([mrow(sub('x', 'i+1')), mrow(sub('y', 'i+1')), mrow(sub('ẋ', 'i+1')), mrow(sub('ẏ', 'i+1'))]),
        mo('='),
        column([
          mrow(sub('x', 'i'), mo('+'), mi('Δt'), sub('ẋ', 'i')),
          mrow(sub('y', 'i'), mo('+'), mi('Δt'), sub('ẏ', 'i')),
          mrow(sub('ẋ', 'i'), mo('+'), mi('Δt'), sub('a', 'x')),
          mrow(sub('ẏ', 'i'), mo('+'), mi('Δt'), sub('a', 'y')),
        ]),
      ),
    );
    const accel = math(mrow(mi('a'), mo('='), ...aParts));
    const params = [`Δt = ${num(l.dt)} s`, `g = ${num(l.gravity)} m/s²`];
    if (hasDrag)
      params.push(`c = ${num(l.drag)} /m`, tr(`wind w = (${num(l.wind[0]!)}, ${num(l.wind[1]!)}) m/s`));
    // The worked step x_{i-1} -> x_i with this iterate's numbers.
    const a = l.previousState;
    const b = l.state;
    const acc = [0, 1].map(
      (c) => l.gravityAcceleration[c]! + l.dragAcceleration[c]! + l.forceAcceleration[c]!,
    );
    const line = (c: number): string => {
      const v = c < 2 ? a[c + 2]! : acc[c - 2]!;
      const rate = c < 2 ? sub(STATE[c + 2]!, i - 1) : sub('a', c === 2 ? 'x' : 'y');
      return math(
        mrow(
          sub(STATE[c]!, i),
          mo('='),
          sub(STATE[c]!, i - 1),
          mo('+'),
          mi('Δt'),
          rate,
          mo('='),
          mn(a[c]!),
          mo('+'),
          mn(l.dt),
          mo('·'),
          mnp(v),
          mo('='),
          mn(b[c]!),
        ),
      );
    };
    let accText = '';
    if (hasDrag || hasForce) {
      const parts = [
        mrow(mo('('), mn(l.gravityAcceleration[0]!), mo(','), mn(l.gravityAcceleration[1]!), mo(')')),
      ];
      if (hasDrag)
        parts.push(
          mo('+'),
          mrow(mo('('), mn(l.dragAcceleration[0]!, 5), mo(','), mn(l.dragAcceleration[1]!, 5), mo(')')),
        );
      if (hasForce)
        parts.push(
          mo('+'),
          mrow(mo('('), mn(l.forceAcceleration[0]!, 5), mo(','), mn(l.forceAcceleration[1]!, 5), mo(')')),
        );
      accText = math(
        mrow(
          msub(mi('a'), mn(i - 1)),
          mo('='),
          ...parts,
          mo('='),
          mrow(mo('('), mn(acc[0]!, 6), mo(','), mn(acc[1]!, 6), mo(')')),
        ),
      );
      accText = `<p>${tr(`The acceleration during that step (m/s²)${hasDrag ? `: gravity, drag at |v − w| = ${num(l.relativeSpeed, 5)} m/s` : ': gravity'}${hasForce ? ' and the god force' : ''}:`)}</p>${accText}`;
    }
    return `
      <h3>1. Discretize: the simulation is a function applied step by step</h3>
      <p>${tr(`Time runs in N = ${l.steps} steps of ${params.join(', ')}. One step of the model (explicit Euler: the position moves with the <em>old</em> velocity):`)}</p>
      ${rule}${accel}
      <p>Step i = ${i} of this iterate, with its numbers:</p>
      <div class="lesson-lines">${[0, 1, 2, 3].map(line).join('')}</div>
      ${accText}
      <p class="lesson-aside">The dots of the arc are numbered i = 0 … ${l.steps}${l.steps + 1 > 24 ? ' (every few steps when N is large)' : ''}.</p>`;
  }

  // ---- 2. Controls ----

  private controls(l: LessonNumbers): string {
    const names = uNames(l);
    const velocity = l.columnNames[0] === 'v0x';
    const forces = l.inputJacobian !== null;
    const parts: string[] = ['<h3>2. Controls: what the optimizer may change</h3>'];
    if (velocity) {
      parts.push(
        `<p>${tr(`In the lecture’s example u is the initial velocity${forces ? ', and here also a god force per step' : ''}. The <strong>green arrow</strong> on the chart is v₀ (highlighted now).`)}</p>`,
        math(
          mrow(
            mi('u'),
            mo('='),
            mrow(mo('('), names[0]!, mo(','), names[1]!, mo(')')),
            mo('='),
            sub('v', 0),
            mo('='),
            mrow(mo('('), mn(l.controls[0]!), mo(','), mn(l.controls[1]!), mo(')')),
            mtext(' m/s'),
          ),
        ),
        math(
          mrow(
            sub('x', 0),
            mo('='),
            mrow(
              mo('['),
              sub('x', 's'),
              mo(','),
              sub('y', 's'),
              mo(','),
              names[0]!,
              mo(','),
              names[1]!,
              mo(']'),
            ),
            mo('='),
            mrow(mo('['), l.initialState.map((v) => mn(v)).join(mo(',')), mo(']')),
          ),
        ),
      );
    }
    if (forces) {
      const i = l.step;
      parts.push(
        `<p>${tr(`${velocity ? 'Besides' : 'Here'} u holds a <strong>god force</strong> a<sub>i</sub> (an acceleration in m/s²) for every step i = 0 … ${l.steps - 1}: it alters the simulation as it runs, x<sub>i+1</sub> = S<sub>i</sub>(x<sub>i</sub>, a<sub>i</sub>). The <strong>purple arrows</strong> are these forces (highlighted now). In all, u has ${l.controlCount} numbers.`)}</p>`,
        math(
          mrow(
            sub('x', 'i+1'),
            mo('='),
            mi('S'),
            mrow(mo('('), sub('x', 'i'), mo(')')),
            mo('+'),
            column([
              mn(0),
              mn(0),
              mrow(mi('Δt'), msub(mi('a'), mi('i,x'))),
              mrow(mi('Δt'), msub(mi('a'), mi('i,y'))),
            ]),
            mo(','),
            mspaceText(),
            msub(mi('a'), mn(i - 1)),
            mo('='),
            mrow(mo('('), mn(l.forceAcceleration[0]!, 6), mo(','), mn(l.forceAcceleration[1]!, 6), mo(')')),
          ),
        ),
      );
    }
    parts.push(
      `<p class="lesson-aside">${tr('The states follow from u by simulation, x = x(u): the method stacks all of spacetime, x = [x₀, …, x<sub>N</sub>], and changes u so the whole arc meets the goal.')}</p>`,
    );
    return parts.join('');
  }

  // ---- 3. Objective ----

  private objective(l: LessonNumbers): string {
    const kfs = l.keyframes;
    const shown = kfs.slice(0, MAX_TERMS);
    const lines = shown.map((k, n) => keyframeTermLine(k, n, kfs.length));
    const restSum = kfs.slice(MAX_TERMS).reduce((a, k) => a + k.term, 0);
    const general = math(
      mrow(
        mi('φ'),
        mo('='),
        mo('∑'),
        sub('w', 'k'),
        mrow(
          mo('('),
          msup(
            mrow(mo('|'), msub(mi('p'), msub(mi('s'), mi('k'))), mo('−'), msub(mi('p̂'), mi('k')), mo('|')),
            mn(2),
          ),
          kfs.some((k) => k.hasVelocity)
            ? mrow(
                mo('+'),
                msup(
                  mrow(
                    mo('|'),
                    msub(mi('v'), msub(mi('s'), mi('k'))),
                    mo('−'),
                    msub(mi('v̂'), mi('k')),
                    mo('|'),
                  ),
                  mn(2),
                ),
              )
            : '',
          mo(')'),
        ),
        l.effortWeight > 0
          ? mrow(mo('+'), mi('λ'), mo('∑'), msup(mrow(mo('|'), sub('a', 'i'), mo('|')), mn(2)))
          : '',
      ),
    );
    const parts = ['<h3>3. Objective: one number that says how far from the goal</h3>'];
    if (kfs.length === 1 && l.effortWeight === 0) {
      parts.push(
        `<p>The goal: be at the target (x̂, ŷ) at step k = ${kfs[0]!.step}. Lower is better; 0 means the ball is there.</p>`,
        lines[0]!,
      );
    } else {
      parts.push(
        `<p>${tr(`Each keyframe k adds its weighted squared miss at its step s<sub>k</sub>${l.effortWeight > 0 ? '; the effort term keeps the god forces small' : ''}:`)}</p>`,
        general,
        `<div class="lesson-lines">${lines.join('')}</div>`,
      );
      if (kfs.length > MAX_TERMS)
        parts.push(`<p>… and ${kfs.length - MAX_TERMS} more keyframes, adding ${num(restSum)}.</p>`);
      const terms = kfs.map((k) => mn(k.term));
      if (l.effortWeight > 0) {
        parts.push(
          math(
            mrow(
              mi('λ'),
              mo('∑'),
              msup(mrow(mo('|'), sub('a', 'i'), mo('|')), mn(2)),
              mo('='),
              mn(l.effortWeight),
              mo('·'),
              mn(l.effortSum),
              mo('='),
              mn(l.effortTerm),
            ),
          ),
        );
        terms.push(mn(l.effortTerm));
      }
      const shownTerms = terms.length > MAX_TERMS + 1 ? [...terms.slice(0, MAX_TERMS), mo('…')] : terms;
      parts.push(
        math(
          mrow(
            mi('φ'),
            mo('='),
            shownTerms.join(mo('+')),
            mo('='),
            `<mn data-testid="lesson-objective">${num(l.objective)}</mn>`,
          ),
        ),
      );
    }
    return parts.join('');
  }

  // ---- 4. Sensitivities ----

  private sensitivities(l: LessonNumbers): string {
    const i = l.step;
    const n = l.columns.length;
    const names = uNames(l);
    const uVec = mrow(mo('('), names.join(mo(',')), mo(')'));
    const dx = (s: number | string): string => deriv(sub('x', s), mi('u'));
    const parts = [
      '<h3>4. Sensitivities: how each state moves when u moves</h3>',
      // The formula goes in after the translation: it is no part of the sentence's catalogue key.
      `<p>${tr(`Shown for u = {u}${l.controlCount > n ? ` (2 of the ${l.controlCount} controls: ${l.columnNames.join(', ')})` : ''} and timestep i = ${i}. The start:`).replace('{u}', inline(uVec))}</p>`,
      math(mrow(dx(0), mo('='), matrix(l.initialSensitivity, 4, n, 'lesson-dx0du'))),
      `<p>${tr(`One step’s Jacobian at x<sub>${i - 1}</sub>${l.drag !== 0 ? ', its velocity block I + Δt D holding the drag derivative D = −c(|r| I + r rᵀ/|r|)' : ''}:`)}</p>`,
      math(
        mrow(deriv(sub('x', i), sub('x', i - 1)), mo('='), matrix(l.stateJacobian, 4, 4, 'lesson-jacobian')),
      ),
    ];
    if (l.drag !== 0)
      parts.push(
        `<p class="lesson-aside">${tr(`with r = v<sub>${i - 1}</sub> − w = (${num(l.relativeVelocity[0]!, 5)}, ${num(l.relativeVelocity[1]!, 5)}) m/s, |r| = ${num(l.relativeSpeed, 5)} m/s, c = ${num(l.drag)} /m.`)}</p>`,
      );
    const hasExplicit = l.explicitSensitivity.some((v) => v !== 0);
    parts.push(
      // A projector splits this step here (the tour's two stops, tour.css `.lesson-break`).
      '<p class="lesson-break">The recursion runs alongside the simulation (forward sensitivities, one column per control):</p>',
      math(
        mrow(
          dx('i'),
          mo('='),
          deriv(sub('x', 'i'), sub('x', 'i−1')),
          dx('i−1'),
          mo('+'),
          mfracPartial(sub('x', 'i'), mi('u')),
        ),
      ),
      math(
        mrow(
          dx(i),
          mo('='),
          matrix(l.stateJacobian, 4, 4),
          matrix(l.previousSensitivity, 4, n),
          hasExplicit ? mrow(mo('+'), matrix(l.explicitSensitivity, 4, n)) : '',
          mo('='),
          matrix(l.sensitivity, 4, n, 'lesson-dxdu'),
        ),
      ),
    );
    if (!hasExplicit)
      parts.push(
        `<p class="lesson-aside">${tr(`∂x<sub>${i}</sub>/∂u = 0 here: ${l.inputJacobian ? 'these controls act at other steps' : 'u acts only through x₀'}.`)}</p>`,
      );
    parts.push('<p>The chain rule, worked to numbers:</p>');
    for (let jj = 0; jj < n; jj++) parts.push(chainRule(l, jj, names[jj]!));
    return parts.join('');
  }

  // ---- 5. Update ----

  private update(l: LessonNumbers): string {
    const n = l.columns.length;
    const vec = (v: number[]): string => mrow(mo('('), v.map((x) => mn(x)).join(mo(',')), mo(')'));
    const parts = ['<h3>5. Update: move u against the gradient</h3>'];
    const partial =
      l.controlCount > n
        ? ` (shown for ${l.columnNames.join(', ')}, 2 of the ${l.controlCount} controls)`
        : '';
    const method = optimizerById(l.method);
    if (method?.fixedStep === true && l.nextControls) {
      parts.push(
        `<p>Fixed-step gradient descent with α = ${num(l.stepSize)}${partial}:</p>`,
        math(mrow(mi('u'), mo('←'), mi('u'), mo('−'), mi('α'), mo('∇'), mi('φ'))),
        math(
          mrow(
            vec(l.controls),
            mo('−'),
            mn(l.stepSize),
            mo('·'),
            vec(l.gradient),
            mo('='),
            `<mrow data-testid="lesson-next-u">${vec(l.nextControls)}</mrow>`,
          ),
        ),
        `<p>That is u at iteration ${l.iteration + 1}.</p>`,
      );
    } else {
      parts.push(
        `<p>${tr(`The lecture moves u by u ← u − α∇φ. This run uses <strong>${method?.longName ?? l.method}</strong>, which chooses its own step from the same gradient${partial}.`)}</p>`,
        math(mrow(mo('∇'), mi('φ'), mo('='), vec(l.gradient))),
      );
      if (l.previousControls)
        parts.push(
          `<p>Its last step, iteration ${l.iteration - 1} → ${l.iteration}:</p>`,
          math(mrow(vec(l.previousControls), mo('→'), vec(l.controls))),
        );
    }
    // Why the fixed step oscillates: the error factor 1 - alpha lambda_max.
    if (l.lambdaMax !== null && l.stabilityLimit !== null && l.stabilityFactor !== null) {
      const inv = 1 / l.stabilityLimit;
      // 1/81 for the lecture: the limit as a fraction when 1/limit is a whole number.
      const whole = Math.round(inv);
      const fraction =
        Math.abs(inv - whole) < 1e-6 * inv && inv >= 2
          ? mrow(mo('='), `<mfrac>${mn(1)}${mn(whole)}</mfrac>`)
          : '';
      const f = l.stabilityFactor;
      const verdict =
        f <= -1
          ? `below −1: every step overshoots further than the last, so fixed-step descent <strong>diverges</strong>; α must stay under 2/λ<sub>max</sub>.`
          : f < 0
            ? `negative, so every step <strong>overshoots</strong> the answer and the gradient changes sign each iteration: the iterates oscillate. Since |${num(f, 4)}| &lt; 1 they still converge, the error shrinking by that factor per step.`
            : `between 0 and 1: each step lands short of the answer, without overshooting, and the error shrinks by ${num(f, 4)} per step.`;
      parts.push(
        `<h4 class="lesson-break">Why α = ${num(l.stepSize)} ${f < 0 && f > -1 ? 'oscillates' : f <= -1 ? 'diverges' : 'converges smoothly'}</h4>`,
        `<p>${tr(`Near the answer φ is a bowl with curvature (Hessian) 2JᵀJ, and one fixed step multiplies the error by 1 − α λ for each eigenvalue λ. Its largest here is λ<sub>max</sub> = ${num(l.lambdaMax, 6)}, so the step is stable only below`)}</p>`,
        math(
          mrow(
            mi('α'),
            mo('<'),
            mfracText('2', msub(mi('λ'), mi('max'))),
            mo('='),
            `<mn data-testid="lesson-limit">${num(l.stabilityLimit, 6)}</mn>`,
            fraction,
          ),
        ),
        math(
          mrow(
            mn(1),
            mo('−'),
            mi('α'),
            msub(mi('λ'), mi('max')),
            mo('='),
            mn(1),
            mo('−'),
            mn(l.stepSize),
            mo('·'),
            mn(l.lambdaMax, 6),
            mo('='),
            mn(f, 6),
          ),
        ),
        `<p>${tr(`That factor is ${verdict}`)}${method?.fixedStep === true ? '' : ` ${tr('(This limit is about fixed-step GD; the method of this run adapts its step.)')}`}</p>`,
      );
    } else
      parts.push(
        `<p class="lesson-aside">${tr('The stability limit 2/λ<sub>max</sub> is not estimated for a problem of this size.')}</p>`,
      );
    parts.push(
      `<p class="lesson-aside">${tr('On the chart, the dashed arc is what the sensitivities predicted for the step just taken, x<sub>i</sub> + (dx<sub>i</sub>/du) Δu, beside the re-simulated arc (see the note below).')}</p>`,
    );
    return parts.join('');
  }
}

// ---- Formula pieces ----

/** The names of the shown controls: u₁, u₂ (the lecture's), or u_j with the control's name. */
function uNames(l: LessonNumbers): string[] {
  return l.columns.map((j) => msub(mi('u'), mn(j + 1)));
}

/** ∂a/∂b */
function mfracPartial(a: string, b: string): string {
  return `<mfrac><mrow><mo>∂</mo>${a}</mrow><mrow><mo>∂</mo>${b}</mrow></mfrac>`;
}

function mfracText(a: string, b: string): string {
  return `<mfrac><mn>${a}</mn>${b}</mfrac>`;
}

function mspaceText(): string {
  return '<mspace width="0.6em"></mspace>';
}

/** One keyframe's term: w((x_s − x̂)² + (y_s − ŷ)² [+ velocity]) = numbers = term. */
function keyframeTermLine(k: LessonKeyframe, index: number, count: number): string {
  const s = k.step;
  const comps = k.hasVelocity ? 4 : 2;
  const hats = ['x̂', 'ŷ', 'ẋ̂', 'ẏ̂'];
  const symbolic: string[] = [];
  const numeric: string[] = [];
  for (let r = 0; r < comps; r++) {
    const target = count > 1 ? msub(mi(hats[r]!), mn(index + 1)) : mi(hats[r]!);
    symbolic.push(squared(mrow(sub(STATE[r]!, s), mo('−'), target)));
    numeric.push(squared(mrow(mn(k.state[r]!), mo('−'), mnp(k.target[r]!))));
  }
  const w = k.weight !== 1;
  const wrap = (terms: string[], weight: string): string =>
    w ? mrow(weight, mo('·'), mo('('), terms.join(mo('+')), mo(')')) : terms.join(mo('+'));
  const lhs = count > 1 ? msub(mi('φ'), mn(index + 1)) : mi('φ');
  const result = count === 1 ? `<mn data-testid="lesson-objective">${num(k.term)}</mn>` : mn(k.term);
  return math(
    mrow(lhs, mo('='), wrap(symbolic, mi('w')), mo('='), wrap(numeric, mn(k.weight)), mo('='), result),
  );
}

/**
 * dφ/du_j = Σ_k 2 w_k (x_s − x̂) dx_s/du_j (+ 2λ u_j), written symbolically and with numbers, terms
 * whose sensitivity is exactly 0 left out (the lecture: 2 (x_9 − x̂) dx_9/du_1 = 2 · 4.34 · 9 = 78.12).
 */
function chainRule(l: LessonNumbers, jj: number, name: string): string {
  const n = l.columns.length;
  const symbolic: string[] = [];
  const numeric: string[] = [];
  let omitted = 0;
  const many = l.keyframes.length > 1;
  l.keyframes.forEach((k, idx) => {
    const comps = k.hasVelocity ? 4 : 2;
    const hats = ['x̂', 'ŷ', 'ẋ̂', 'ẏ̂'];
    for (let r = 0; r < comps; r++) {
      const sens = k.sensitivity[r * n + jj]!;
      if (sens === 0) continue;
      if (symbolic.length >= MAX_TERMS) {
        omitted++;
        continue;
      }
      const target = many ? msub(mi(hats[r]!), mn(idx + 1)) : mi(hats[r]!);
      const w = k.weight !== 1 ? [mn(k.weight)] : [];
      symbolic.push(
        mrow(
          mn(2),
          ...(k.weight !== 1 ? [msub(mi('w'), mn(idx + 1))] : []),
          mrow(mo('('), sub(STATE[r]!, k.step), mo('−'), target, mo(')')),
          deriv(sub(STATE[r]!, k.step), name),
        ),
      );
      const e = k.state[r]! - k.target[r]!;
      numeric.push(mrow(mn(2), ...w.flatMap((v) => [mo('·'), v]), mo('·'), mnp(e), mo('·'), mnp(sens)));
    }
  });
  if (l.effortGradient[jj] !== 0) {
    symbolic.push(mrow(mn(2), mi('λ'), name));
    numeric.push(mrow(mn(2), mo('·'), mn(l.effortWeight), mo('·'), mnp(l.controls[jj]!)));
  }
  const tail = omitted > 0 ? mrow(mo('+'), mo('…')) : '';
  const lhs = deriv(mi('φ'), name);
  const result = `<mn data-testid="lesson-chain-${jj + 1}">${num(l.gradient[jj]!)}</mn>`;
  if (symbolic.length === 0)
    return math(mrow(lhs, mo('='), result, mtext(' (no keyframe after this control’s step)')));
  return math(
    mrow(lhs, mo('='), symbolic.join(mo('+')), tail, mo('='), numeric.join(mo('+')), tail, mo('='), result),
  );
}
