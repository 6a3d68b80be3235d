/**
 * The readout: iteration, objective, controls, gradient and its norm, and the run's status (running,
 * paused, or why it stopped), with the solver's vital signs (gradient method, cost per evaluation,
 * iterations per second, stability limit of the step size). Plain text in fixed elements, so screen
 * readers and tests read the same thing people see.
 */
import { OPTIMIZERS } from '../../core/optimizerMethods.ts';
import { CHECK_TOLERANCE, checkCaseText } from '../../core/checkVerdict.ts';
import { systemById } from '../../core/systems/index.ts';
import type { AppStore } from '../store.ts';
import { formatNumber, formatVector } from '../format.ts';
import { controlCountOf, stepGradient } from '../frameStates.ts';
import { bounceSummary, sceneOf } from './surfaces.ts';
import { setAttr, setHidden, setText } from '../domPatch.ts';
import { localDecimal } from '../numberLocale.ts';
import { tr } from '../words.ts';

export interface ReadoutElements {
  iteration: HTMLElement;
  objective: HTMLElement;
  controls: HTMLElement;
  /** The controls' label: "u = v₀" in the lecture's case, "u" with god forces. */
  controlsLabel: HTMLElement;
  gradient: HTMLElement;
  gradientNorm: HTMLElement;
  stop: HTMLElement;
  solver: HTMLElement;
  /** The plain banner over the chart for divergence and other stops that need attention. */
  banner: HTMLElement;
  /** Beside the banner: the one-click remedy of a fixed step above the stability limit (its step in data-step). */
  bannerFix?: HTMLButtonElement;
  /** Beside the gradient selector: the method that computed the gradient and its cost per evaluation. */
  gradientInfo?: HTMLElement;
  /** The live gradient check against the other methods. */
  gradientCheck?: HTMLElement;
  /** The number of bounces (systems with contacts; its row is hidden for the others). */
  bounces?: HTMLElement;
  bouncesRow?: HTMLElement;
}

/** How the gradient methods are named on screen. */
export const METHOD_NAMES = {
  forward: 'forward sensitivities',
  adjoint: 'adjoint',
  fd: 'finite differences',
} as const;

/** A duration in ms as people read it: ns, µs, ms or s with 3 significant digits. */
export function formatDuration(ms: number): string {
  if (!(ms > 0) || !Number.isFinite(ms)) return '–';
  if (ms < 1e-3) return `${formatNumber(ms * 1e6, 3)} ns`;
  if (ms < 1) return `${formatNumber(ms * 1e3, 3)} µs`;
  if (ms < 1000) return `${formatNumber(ms, 3)} ms`;
  return `${formatNumber(ms / 1000, 3)} s`;
}

/**
 * The stalled run's banner: the method found no lower objective although the linearized model (the
 * Gauss-Newton model of the residuals) reaches far lower, so the keyframes may still be met.
 */
export function stallText(method: string, objective: number, linearized: number | null): string {
  const model =
    linearized !== null && Number.isFinite(linearized)
      ? `, yet the linearized model reaches φ = ${formatNumber(linearized, 3)} from here`
      : '';
  return (
    `Stalled, not converged: ${method} found no step that lowers φ = ${formatNumber(objective, 6)}${model}. ` +
    `The objective has a kink here (a contact moving from one step to the next, say): this shows no ` +
    `compromise, and the keyframes may still be met from elsewhere.`
  );
}

/**
 * "check: forward sensitivities agrees (difference 0). But finite differences differs (0.43): <why>."
 * The checks that agree (within CHECK_TOLERANCE) in one sentence, those that differ in the next, with
 * the reason: one sentence held a match and a mismatch.
 */
export function splitCheckText(
  checks: readonly {
    method: keyof typeof METHOD_NAMES;
    maxRelativeDifference: number;
    directional: boolean;
  }[],
  why: string,
): string {
  // The lists' items in the page's language (a catalogue pattern cannot take a list apart), the
  // sentences around them translated whole when written.
  const names = (cs: typeof checks): string => cs.map((c) => tr(METHOD_NAMES[c.method])).join(tr(' and '));
  const values = (cs: typeof checks): string =>
    cs
      .map((c) =>
        tr(`${formatRelative(c.maxRelativeDifference)}${c.directional ? ' along one direction' : ''}`),
      )
      .join(', ');
  const agree = checks.filter((c) => c.maxRelativeDifference <= CHECK_TOLERANCE);
  const differ = checks.filter((c) => !(c.maxRelativeDifference <= CHECK_TOLERANCE));
  const verb = (cs: typeof checks, one: string, many: string): string => (cs.length === 1 ? one : many);
  const first =
    agree.length > 0
      ? `check: ${names(agree)} ${verb(agree, 'agrees', 'agree')} (difference ${values(agree)}). But `
      : 'check: ';
  return `${first}${names(differ)} ${verb(differ, 'differs', 'differ')} (${values(differ)}): ${why}.`;
}

/** A relative difference in short exponent form ("3e-16", "2.1e-10"; "2,1e-10" in a comma language). */
function formatRelative(v: number): string {
  if (v === 0) return '0';
  const [m = '', e = ''] = v.toExponential(1).split('e');
  return localDecimal(`${m.replace(/\.0$/, '')}e${e.replace('+', '')}`);
}

/** The characters of two lines of the banner at 1024×768 in presentation mode (540 px at 20 px bold). */
const WALL_BANNER_CHARS = 85;

/**
 * The banner of a run stopped by its iteration limit, which is neither a convergence nor a compromise:
 * how much φ still fell over the last tenth of the run (from the convergence history), and why a run
 * may crawl. Keyframes on different bodies of one chain (a lasso's tip and a middle particle) ask for
 * positions the bodies can only reach together through the links between them: each step gains
 * little where those asks pull against each other. `names`: the keyed bodies, in keyframe order;
 * `wall`: the projector's form, the reason alone in at most WALL_BANNER_CHARS characters.
 */
export function limitText(
  history: { readonly iterations: readonly number[]; readonly objective: readonly number[] },
  iteration: number,
  objective: number,
  names: readonly string[],
  wall = false,
): string {
  const window = Math.max(1, Math.round(iteration / 10));
  let then = -1;
  for (let i = history.iterations.length - 1; i >= 0; i--)
    if (history.iterations[i]! <= iteration - window) {
      then = i;
      break;
    }
  const before = then >= 0 ? history.objective[then]! : NaN;
  const since = iteration - (then >= 0 ? history.iterations[then]! : iteration);
  const last = since === 1 ? 'the last iteration' : `the last ${since} iterations`;
  const bodies = [...new Set(names)];
  const share = (100 * (before - objective)) / before;
  const falling = Number.isFinite(before) && before > 0 && since > 0;
  // On a projector: two lines of the banner at 1024×768 (about 85 characters at its 20 px), so the
  // chart keeps its height; the reason first (the bodies that pull against each other), else the
  // evidence and the remedy. The desk's full text is the banner's tooltip there.
  if (wall) {
    const head = `Not converged in ${iteration} iterations`;
    const named = `${head}: ${bodies[0]} and ${bodies[1]} pull against each other.`;
    if (bodies.length === 2 && named.length <= WALL_BANNER_CHARS) return named;
    if (bodies.length >= 2) return `${head}: keyframes on ${bodies.length} bodies pull against each other.`;
    return falling
      ? `${head}, φ still falling: raise the limit in Settings.`
      : `${head}: raise the limit in Settings, or move a keyframe.`;
  }
  const fell = falling
    ? ` It is still falling slowly: φ went from ${formatNumber(before, 4)} to ${formatNumber(objective, 4)} over ${last} (${formatNumber(share, 2)} %).`
    : '';
  const why =
    bodies.length > 1
      ? ` The keyframes are on ${bodies.length} different bodies (${bodies.join(', ')}), which reach their targets only together: where those targets pull against each other each step gains little, and the best may be a compromise the method approaches slowly.`
      : ' Each step gains little here: the objective is long and flat along some direction of the controls.';
  return (
    `Stopped at the limit of ${iteration} iterations, not converged (φ = ${formatNumber(objective, 6)}).${fell}${why} ` +
    'Raise the iteration limit in Settings to go on, or move a keyframe.'
  );
}

const STOP_LABEL = {
  converged: 'Converged',
  stalled: 'Stalled',
  'iteration-limit': 'Iteration limit',
  diverged: 'Diverged',
} as const;

export class Readout {
  private readonly el: ReadoutElements;
  private readonly store: AppStore;

  constructor(el: ReadoutElements, store: AppStore) {
    this.el = el;
    this.store = store;
  }

  /** Where the gradient info and check go (slots the parameter panel made beside the gradient selector). */
  showGradientIn(info: HTMLElement, check: HTMLElement): void {
    this.el.gradientInfo = info;
    this.el.gradientCheck = check;
  }

  /**
   * The status line alone: whether the run is running, paused, following a dragged target or stopped,
   * and why. Drawn at every frame also while a drag redraws the other numbers less often (viewTable.ts,
   * PANEL_DRAG_INTERVAL_MS): it must never claim the stop of a run that a drag move has superseded.
   */
  drawStatus(): void {
    const { el, store } = this;
    const f = store.shownFrame;
    if (!f) return;
    const set = setText;
    let status: string;
    // A superseded run's stop (converged for the target before the last move) is not the current run's.
    const stop = store.frameSuperseded ? null : f.stop;
    if (store.workerStatus?.kind === 'stopped') status = 'Solver stopped (see the message at the top)';
    // Presentation mode: the short label on the wall; the full reason in the tooltip (and on the full page).
    else if (stop && store.presenting) status = STOP_LABEL[stop];
    else if (stop) status = f.stopDetail ? `Stopped: ${f.stopDetail}` : STOP_LABEL[stop];
    // Never claim work that is not happening: paused, a drag moves the target and the arc waits.
    else if (!store.playing && (store.draggingKeyframe !== null || store.awaitingStep))
      status = 'Paused: press Step or Play';
    else if (store.draggingKeyframe !== null) status = 'Following the target (solving at full speed)';
    else status = store.playing ? 'Running' : 'Paused';
    if (store.recall) status = store.historyNote();
    set(el.stop, status);
    setAttr(el.stop, 'title', stop && f.stopDetail ? `Stopped: ${f.stopDetail}` : '');
    setAttr(
      el.stop,
      'data-stop',
      store.recall ? 'history' : (stop ?? (store.playing ? 'running' : 'paused')),
    );
  }

  draw(): void {
    const { el, store } = this;
    const f = store.shownFrame;
    // Drawn every display frame while the run moves: only what changed is written (domPatch.ts).
    const set = setText;
    if (!f) {
      set(el.iteration, '–');
      set(el.objective, '–');
      set(el.controls, '–');
      set(el.gradient, '–');
      set(el.gradientNorm, '–');
      set(el.stop, store.workerProblem || 'starting…');
      setHidden(el.banner, store.workerProblem === '');
      set(el.banner, store.workerProblem);
      setAttr(el.banner, 'title', null);
      return;
    }
    const controlsLabel = store.scenario.controls === 'initial-velocity' ? 'Controls u = v₀' : 'Controls u';
    set(el.controlsLabel, controlsLabel);
    // A diverged run keeps (and shows) its best iterate, an earlier one than its last update.
    set(
      el.iteration,
      f.shownIteration !== f.iteration
        ? `${f.shownIteration} (the best kept; diverged at ${f.iteration})`
        : String(f.iteration),
    );
    set(el.objective, formatNumber(f.objective, 8));
    // On a projector a long vector shows its first two entries (the table pages through the rest) and,
    // if still long, in smaller type (data-long), so the readout keeps to its box beside the chart.
    // A thinned frame (src/ui/frameStates.ts) holds the first controls and gradient entries, and nu.
    const nu = controlCountOf(f);
    const vector = (v: Float64Array): string =>
      store.presenting && nu > 2
        ? formatVector(v, 4, 2, nu).replace(` (${nu} values)`, ` of ${nu}`)
        : formatVector(v, 8, 4, nu);
    set(el.controls, vector(f.controls));
    set(el.gradient, vector(f.gradient));
    for (const e of [el.controls, el.gradient])
      e.toggleAttribute('data-long', (e.textContent ?? '').length > 24);
    set(el.gradientNorm, formatNumber(f.gradientNorm, 6));
    if (el.bounces && el.bouncesRow) {
      const shown = sceneOf(store.scenario).solids.length > 0 || f.contacts.length > 0;
      setHidden(el.bouncesRow, !shown);
      if (shown) set(el.bounces, bounceSummary(f.contacts, f.contactTotals ?? null));
    }

    this.drawStatus();

    this.drawGradient();
    const parts: string[] = [OPTIMIZERS[store.scenario.optimizer.method].name];
    // "measured": the worker's actual rate, beside the header's "Speed set" (the pace asked for).
    if (f.iterationsPerSecond > 0) parts.push(`measured ${formatNumber(f.iterationsPerSecond, 3)} it/s`);
    const step = store.scenario.optimizer.stepSize;
    const method = OPTIMIZERS[store.scenario.optimizer.method];
    const context = {
      limit: f.stabilityLimit,
      momentum: store.scenario.optimizer.momentum,
      gradient: stepGradient(f),
    };
    if (f.stabilityLimit !== null && method.fixedStep) {
      const above = step > f.stabilityLimit;
      parts.push(
        `step ${formatNumber(step, 4)} ${above ? '>' : '≤'} stability limit ${formatNumber(f.stabilityLimit, 4)}`,
      );
    }
    set(el.solver, parts.join(' · '));

    let banner = store.workerProblem;
    if (!banner && f.stabilityNumber > 1) {
      // The simulation itself is unstable: no step size of the optimizer can fix that.
      const shown =
        f.stabilityNumber >= Number.MAX_VALUE ? 'overflows' : `reaches ${formatNumber(f.stabilityNumber, 3)}`;
      // The system's own advice (System.stabilityAdvice), else its warning before a run
      // (System.stabilityWarning), else the timestep's.
      const system = systemById(store.scenario.system);
      const lead = `The simulation itself is unstable: ${f.stabilityLabel} ${shown} along the arc, and `;
      banner =
        system?.stabilityAdvice !== undefined
          ? lead + system.stabilityAdvice
          : (system?.stabilityWarning?.(store.scenario.params, store.scenario.dt)?.message ??
            lead + 'its time discretization needs it below 1. Lower the timestep dt.');
      if (f.stop === 'diverged') banner = `The optimization ${f.stopDetail}. ${banner}`;
    } else if (!banner && f.stop === 'diverged') {
      // The divergence in the method's own terms (OPTIMIZERS, optimizerMethods.ts): its own limit, or Adam's step length.
      const advice = method.divergenceAdvice(step, context);
      banner = `The optimization ${f.stopDetail}. ${advice || 'The best arc of the run is shown. Lower the step size, or press Reset.'}`;
    }
    // A stall is not a compromise (optimizer.ts): said in plain words, with its remedy beside it.
    const stalled = !banner && f.stop === 'stalled' && !store.frameSuperseded && !store.recall;
    if (stalled) banner = stallText(method.name, f.objective, f.linearizedObjective);
    // The iteration limit says why the run did not get there, with the evidence of its last stretch.
    const limited = !banner && f.stop === 'iteration-limit' && !store.frameSuperseded && !store.recall;
    // On a projector the banner is short; the desk's full text is its tooltip.
    let bannerTitle: string | null = null;
    if (limited) {
      const bodies = f.layout.bodies;
      const fallback = f.layout.defaultBody ?? 0;
      const names = store.scenario.keyframes.map((k) => bodies[k.body ?? fallback]?.name ?? '');
      banner = limitText(store.history.run, f.iteration, f.objective, names, store.presenting);
      if (store.presenting) bannerTitle = limitText(store.history.run, f.iteration, f.objective, names);
    }
    set(el.banner, banner);
    setAttr(el.banner, 'title', bannerTitle);
    setHidden(el.banner, banner === '');
    el.banner.classList.toggle('warning', stalled || limited);
    // A method's own proposal (half its stability limit; Adam: a length in the controls' units) as a
    // one-click restart, when the run diverged with a larger step.
    if (el.bannerFix) {
      const proposal =
        !store.workerProblem && f.stop === 'diverged' && f.stabilityNumber <= 1
          ? method.proposeStepSize(context)
          : null;
      const fix = proposal !== null && proposal.stepSize < step ? proposal.stepSize : null;
      setHidden(el.bannerFix, fix === null && !stalled);
      el.bannerFix.classList.toggle('warning', stalled);
      if (stalled) {
        // The method's remedy (OPTIMIZERS: Gauss-Newton solves the linearized problem that says the
        // goal is in reach); for that method itself, a nudge of the controls moves the next search off
        // the kink.
        const remedy = method.stallRemedy === null ? null : OPTIMIZERS[method.stallRemedy];
        const text =
          remedy === null ? 'Nudge the controls and go on' : `Switch to ${remedy.subject} and go on`;
        const note =
          remedy === null
            ? 'Moves every control by 1 % of their size in a fixed random direction and runs again from there'
            : `Runs ${remedy.longName} from this iterate${remedy.switchNote ? `: ${remedy.switchNote}` : ''}`;
        set(el.bannerFix, text);
        setAttr(el.bannerFix, 'data-action', remedy === null ? 'nudge' : 'switch');
        setAttr(el.bannerFix, 'data-method', remedy === null ? null : remedy.id);
        setAttr(el.bannerFix, 'data-step', null);
        setAttr(el.bannerFix, 'title', note);
        setAttr(el.bannerFix, 'aria-label', `${text}. ${note}`);
      } else if (fix !== null) {
        setAttr(el.bannerFix, 'data-action', 'step');
        setAttr(el.bannerFix, 'data-method', null);
        const why = method.proposalWords;
        const text = `Use step ${fix} (${why}) and start again`;
        set(el.bannerFix, text);
        setAttr(el.bannerFix, 'data-step', String(fix));
        setAttr(el.bannerFix, 'title', proposal!.note);
        setAttr(el.bannerFix, 'aria-label', `${text}. ${proposal!.note}`);
      }
    }
  }

  /** Which method computed the gradient ("auto → adjoint"), its cost, and the live check. */
  private drawGradient(): void {
    const { el, store } = this;
    const f = store.shownFrame;
    if (!f || !el.gradientInfo || !el.gradientCheck) return;
    const chosen = store.scenario.gradient;
    const used = METHOD_NAMES[f.gradientMethod];
    const method = chosen === 'auto' ? `auto → ${used}` : used;
    const cost = f.evaluationMs > 0 ? `${formatDuration(f.evaluationMs)} per value + gradient` : 'timing…';
    setText(el.gradientInfo, `Gradient by ${method} · ${cost}`);
    setAttr(el.gradientInfo, 'data-method', f.gradientMethod);
    setAttr(el.gradientInfo, 'data-evaluation-ms', String(f.evaluationMs));
    const checks = f.gradientChecks;
    const text =
      checks.length === 0
        ? 'check: the other methods cost too much at this size'
        : `check: ${checks.map((c) => tr(`${METHOD_NAMES[c.method]} ${formatRelative(c.maxRelativeDifference)}${c.directional ? ' (along one direction)' : ''}`)).join(', ')}`;
    setAttr(
      el.gradientCheck,
      'title',
      'Largest relative difference max_j |g_j − g′_j| / max_j |g_j| between this gradient and the other methods’ at the same iterate; ' +
        'for a method too costly in full, |g·d − φ′(u)[d]| / (|g| |d|) along one fixed direction d',
    );
    for (const m of ['forward', 'adjoint', 'fd'] as const) {
      const c = checks.find((x) => x.method === m);
      setAttr(el.gradientCheck, `data-${m}`, c ? String(c.maxRelativeDifference) : null);
    }
    // Not a bare "mismatch": which case it is (src/core/checkVerdict.ts), said after the numbers.
    const worst = Math.max(0, ...checks.map((c) => c.maxRelativeDifference));
    const verdict = f.checkCase ?? (worst > CHECK_TOLERANCE ? 'disagreement' : 'agree');
    // A gradient said to be wrong: the methods that agree and those that differ in sentences of their
    // own (one sentence held a match and a mismatch), the explanation after the differing ones.
    const said =
      verdict === 'agree'
        ? text
        : verdict === 'naive-contacts' || verdict === 'disagreement'
          ? splitCheckText(checks, checkCaseText(verdict))
          : `${text}: ${checkCaseText(verdict)}`;
    setText(el.gradientCheck, said);
    setAttr(el.gradientCheck, 'data-case', verdict);
    // Red for a gradient that is wrong (a real disagreement, or the naive contacts' instructive one).
    el.gradientCheck.classList.toggle('bad', verdict === 'disagreement' || verdict === 'naive-contacts');
    el.gradientCheck.classList.toggle(
      'explained',
      verdict === 'round-off' || verdict === 'contact-in-stencil' || verdict === 'fd-truncation',
    );
  }
}
