/**
 * The measuring tools (a chunk of their own, loaded by the Measure button), for a class that asks
 * "how far off is it, what would this u give, why does it oscillate":
 *  - the miss ruler: from the arc's point at a keyframe's step to its target, drawn on the main chart
 *    with its length (the keyframe's miss |x_k − target|; with one keyframe of weight 1 and no effort,
 *    φ = miss², as the readout says);
 *  - the probe: a click on the loss landscape picks a u; its arc is drawn on the main chart (dashed)
 *    and its φ shown, computed by the core's Problem (the same φ the worker minimizes). With two
 *    controls the landscape is the (u1, u2) plane; with more it is a slice through the current
 *    iterate, u = origin + a d1 + b d2 (the worker sends the plane), and the click's (a, b) is that u;
 *  - the step-size slider: for a step α, 1 − αλ for both of the Hessian's eigen-directions at the
 *    current iterate (fixed-step GD multiplies the error along eigenvector j by 1 − αλ_j per
 *    iteration: |1 − αλ| < 1 converges, negative flips sign), and the GD path with that α from the
 *    initial guess drawn on the landscape, live while the slider moves. In a slice the two λ are the
 *    slice's (the Hessian restricted to it, which lie between the full Hessian's extremes), and the
 *    path is GD in all the controls, drawn as its projection onto the slice's plane;
 *  - the gradient plot: the first two components of dφ/du over the iterations the page showed, with
 *    their signs, so "it flips sign every iteration" is seen.
 * The tools read the store and draw on overlays (SVG over the charts, pointer-transparent), once per
 * animation frame while open and only when what they show changed; they never change the scenario.
 */
import { planeCoordinates } from '../../core/landscape.ts';
import { Problem } from '../../core/problem.ts';
import type { Scenario } from '../../core/scenario.ts';
import { formatNumber, formatVector } from '../format.ts';
import { dataToPixel, pixelToData, plotGeometry } from '../plotlyAxes.ts';
import type { PlotGeometry } from '../plotlyAxes.ts';
import { bodyPosition, isWholeArc } from '../stateLayout.ts';
import type { AppStore } from '../store.ts';

const SVG = 'http://www.w3.org/2000/svg';
/** GD iterations the step-size slider's path shows. */
const PATH_ITERATIONS = 40;
/** Iterations the gradient plot keeps (the newest). */
const GRADIENT_KEPT = 60;
/** Problems larger than this many steps × controls are not simulated on the page (the probe, the path). */
const MAX_PAGE_WORK = 2_000_000;
/** Most model steps (iterations × steps) the slider's GD path may cost per new α or scenario. */
const PATH_WORK = 200_000;

/** One recorded gradient: iteration and its first two components. */
interface GradientPoint {
  iteration: number;
  g: [number, number];
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, cls: string, text = ''): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text) e.textContent = text;
  return e;
}

/** An SVG over a chart's graph div, in its pixels, never taking the pointer. */
class Overlay {
  readonly svg: SVGSVGElement;
  constructor(readonly gd: HTMLElement) {
    this.svg = document.createElementNS(SVG, 'svg');
    this.svg.classList.add('measure-overlay');
    this.svg.setAttribute('aria-hidden', 'true');
    const parent = gd.parentElement;
    // The overlay is placed in the graph div's parent, which must be its containing block.
    if (parent && getComputedStyle(parent).position === 'static') parent.style.position = 'relative';
    parent?.append(this.svg);
  }
  /** Places the overlay on the graph div; its geometry, or null before the chart is drawn. */
  fit(): PlotGeometry | null {
    const g = plotGeometry(this.gd);
    const s = this.svg.style;
    s.left = `${this.gd.offsetLeft}px`;
    s.top = `${this.gd.offsetTop}px`;
    s.width = `${this.gd.offsetWidth}px`;
    s.height = `${this.gd.offsetHeight}px`;
    return g;
  }
  clear(): void {
    this.svg.replaceChildren();
  }
  polyline(g: PlotGeometry, pts: [number, number][], cls: string, testid: string): SVGPolylineElement {
    const p = document.createElementNS(SVG, 'polyline');
    p.setAttribute(
      'points',
      pts
        .map(([x, y]) => dataToPixel(g, x, y))
        .map(({ px, py }) => `${px.toFixed(1)},${py.toFixed(1)}`)
        .join(' '),
    );
    p.setAttribute('class', cls);
    p.dataset.testid = testid;
    this.svg.append(p);
    return p;
  }
  label(g: PlotGeometry, x: number, y: number, text: string, cls: string): void {
    const t = document.createElementNS(SVG, 'text');
    const { px, py } = dataToPixel(g, x, y);
    t.setAttribute('x', (px + 6).toFixed(1));
    t.setAttribute('y', (py - 6).toFixed(1));
    t.setAttribute('class', cls);
    t.textContent = text;
    this.svg.append(t);
  }
  remove(): void {
    this.svg.remove();
  }
}

export class MeasureTools {
  readonly card: HTMLElement;
  private readonly rulerOn: HTMLInputElement;
  private readonly rulerKey: HTMLSelectElement;
  private readonly rulerOut: HTMLElement;
  private readonly probeOut: HTMLElement;
  private readonly slider: HTMLInputElement;
  private readonly stepOut: HTMLElement;
  private readonly factorsOut: HTMLElement;
  private readonly gradientSvg: SVGSVGElement;
  private readonly signsOut: HTMLElement;
  private readonly main: Overlay;
  /** The landscape's overlay, once its chart exists (its chunk comes when it is first on screen). */
  private land: Overlay | null = null;
  /** The probed controls (all of them), or null. */
  private probeU: Float64Array | null = null;
  private probeArc: [number, number][] = [];
  private gradients: GradientPoint[] = [];
  private seen: { frame: unknown; landscape: unknown; scenario: unknown; alpha: string; probe: unknown } = {
    frame: null,
    landscape: null,
    scenario: null,
    alpha: '',
    probe: null,
  };
  private raf = 0;
  private problem: { scenario: Scenario; problem: Problem } | null = null;
  /** The slider's GD path in all the controls, for the scenario and α it was computed at. */
  private path: { scenario: Scenario; alpha: number; us: Float64Array[] } | null = null;
  private readonly ab = new Float64Array(2);

  constructor(
    private readonly store: AppStore,
    slot: HTMLElement,
  ) {
    const card = (this.card = el('section', 'card measure'));
    card.setAttribute('aria-label', 'Measuring tools');
    card.dataset.testid = 'measure';
    card.append(el('h2', '', 'Measuring tools'));

    // The miss ruler.
    const ruler = el('fieldset', 'measure-tool');
    ruler.append(el('legend', '', 'Miss ruler'));
    const rulerLabel = el('label', 'measure-row');
    this.rulerOn = el('input', '');
    this.rulerOn.type = 'checkbox';
    this.rulerOn.checked = true;
    this.rulerOn.dataset.testid = 'ruler-on';
    rulerLabel.append(this.rulerOn, document.createTextNode(' from the arc at step k to its target'));
    this.rulerKey = el('select', '');
    this.rulerKey.dataset.testid = 'ruler-keyframe';
    this.rulerKey.setAttribute('aria-label', 'Keyframe the ruler measures');
    this.rulerOut = el('p', 'measure-out');
    this.rulerOut.dataset.testid = 'ruler-distance';
    this.rulerOut.setAttribute('aria-live', 'off');
    ruler.append(rulerLabel, this.rulerKey, this.rulerOut);

    // The probe.
    const probe = el('fieldset', 'measure-tool');
    probe.append(el('legend', '', 'Probe'));
    probe.append(
      el(
        'p',
        'measure-help',
        'Click a point of the loss landscape: its arc is drawn on the chart. With more than two controls the landscape is a slice through the current iterate, and the point is that slice’s u.',
      ),
    );
    this.probeOut = el('p', 'measure-out');
    this.probeOut.dataset.testid = 'probe-out';
    probe.append(this.probeOut);

    // The step-size slider.
    const step = el('fieldset', 'measure-tool');
    step.append(el('legend', '', 'Step size on the landscape'));
    const sliderLabel = el('label', 'measure-row', 'α ');
    this.slider = el('input', '');
    this.slider.type = 'range';
    this.slider.min = '0';
    this.slider.max = '1';
    this.slider.step = 'any';
    this.slider.dataset.testid = 'alpha-slider';
    this.stepOut = el('output', 'measure-alpha');
    this.stepOut.dataset.testid = 'alpha';
    sliderLabel.append(this.slider, this.stepOut);
    this.factorsOut = el('p', 'measure-out');
    this.factorsOut.dataset.testid = 'alpha-factors';
    step.append(sliderLabel, this.factorsOut);

    // The gradient's components.
    const grad = el('fieldset', 'measure-tool');
    grad.append(el('legend', '', 'Gradient components over the iterations'));
    this.gradientSvg = document.createElementNS(SVG, 'svg');
    this.gradientSvg.classList.add('measure-gradient');
    this.gradientSvg.setAttribute('viewBox', '0 0 300 120');
    this.gradientSvg.setAttribute('role', 'img');
    this.gradientSvg.setAttribute('aria-label', 'dφ/du₁ and dφ/du₂ per iteration, with their signs');
    this.gradientSvg.dataset.testid = 'gradient-plot';
    this.signsOut = el('p', 'measure-signs');
    this.signsOut.dataset.testid = 'gradient-signs';
    grad.append(this.gradientSvg, this.signsOut);

    card.append(ruler, probe, step, grad);
    slot.append(card);

    this.main = new Overlay(document.getElementById('main-chart')!);
    this.rulerOn.addEventListener('change', () => this.invalidate());
    this.rulerKey.addEventListener('change', () => this.invalidate());
    this.slider.addEventListener('input', () => this.invalidate());
    this.gradients = [];
    this.tick();
  }

  /** Closes the tools: the card and the overlays go. */
  close(): void {
    cancelAnimationFrame(this.raf);
    this.card.remove();
    this.main.remove();
    this.land?.remove();
  }

  private invalidate(): void {
    this.seen.frame = null;
  }

  /** Once per animation frame: draws again when the frame, the landscape, the scenario or a control changed. */
  private tick(): void {
    this.raf = requestAnimationFrame(() => this.tick());
    const s = this.store;
    const f = s.frame;
    if (!this.land) {
      const landEl = document.querySelector<HTMLElement>('[data-testid="landscape"]');
      if (landEl) {
        this.land = new Overlay(landEl);
        landEl.addEventListener('click', (e) => this.probeAt(landEl, e));
        this.invalidate();
      }
    }
    if (f && f.runId === s.runId && (this.gradients.at(-1)?.iteration ?? -1) !== f.iteration) {
      if (this.gradients.length > 0 && f.iteration < this.gradients.at(-1)!.iteration) this.gradients = [];
      this.gradients.push({ iteration: f.iteration, g: [f.gradient[0] ?? NaN, f.gradient[1] ?? NaN] });
      if (this.gradients.length > GRADIENT_KEPT) this.gradients.shift();
    }
    const seen = this.seen;
    if (
      seen.frame === f &&
      seen.landscape === s.landscape &&
      seen.scenario === s.scenario &&
      seen.alpha === this.slider.value &&
      seen.probe === this.probeU
    )
      return;
    if (seen.scenario !== s.scenario) {
      this.probeU = null;
      this.probeArc = [];
    }
    this.seen = {
      frame: f,
      landscape: s.landscape,
      scenario: s.scenario,
      alpha: this.slider.value,
      probe: this.probeU,
    };
    this.drawMain();
    this.drawLandscape();
    this.drawGradients();
  }

  /** The core's Problem of the scenario that runs (made again when the scenario changes), or null when too large. */
  private problemNow(): Problem | null {
    const sc = this.store.scenario;
    if (this.problem?.scenario === sc) return this.problem.problem;
    try {
      const p = new Problem(sc);
      if (p.steps * Math.max(1, p.nu) > MAX_PAGE_WORK) return null;
      this.problem = { scenario: sc, problem: p };
      return p;
    } catch {
      return null;
    }
  }

  /** The ruler and the probe's arc on the main chart. */
  private drawMain(): void {
    const s = this.store;
    const o = this.main;
    o.clear();
    const g = o.fit();
    if (!g) this.invalidate();
    const keys = s.scenario.keyframes;
    if (this.rulerKey.options.length !== keys.length) {
      this.rulerKey.replaceChildren(
        ...keys.map((k, i) => new Option(`keyframe ${i + 1} (step ${k.step})`, String(i))),
      );
    }
    const f = s.frame;
    const k = Number(this.rulerKey.value || 0);
    const key = keys[k];
    const body = key?.body ?? 0;
    const p =
      f && key && isWholeArc(f.trajectory, f.layout, s.scenario.steps)
        ? bodyPosition(f.trajectory, f.layout, f.layout.bodies.length > 1 ? body : 0, key.step)
        : null;
    if (this.rulerOn.checked && key && p) {
      const dx = key.position[0] - p[0];
      const dy = key.position[1] - p[1];
      const d = Math.hypot(dx, dy);
      this.rulerOut.textContent = `step ${key.step}: ${formatNumber(d, 6)} m (Δx ${formatNumber(dx, 6)}, Δy ${formatNumber(dy, 6)})`;
      this.rulerOut.dataset.distance = String(d);
      if (g) {
        o.polyline(
          g,
          [
            [p[0], p[1]],
            [key.position[0], key.position[1]],
          ],
          'measure-ruler',
          'ruler-line',
        );
        o.label(
          g,
          (p[0] + key.position[0]) / 2,
          (p[1] + key.position[1]) / 2,
          `${formatNumber(d, 4)} m`,
          'measure-ruler-label',
        );
      }
    } else {
      this.rulerOut.textContent = this.rulerOn.checked ? 'waiting for the arc…' : 'off';
      delete this.rulerOut.dataset.distance;
    }
    if (g && this.probeArc.length > 1) o.polyline(g, this.probeArc, 'measure-probe', 'probe-arc');
  }

  /** A click on the landscape: the u under the pointer (in the plane, or the slice's u), its φ and arc. */
  private probeAt(gd: HTMLElement, e: MouseEvent): void {
    const land = this.store.landscape;
    const g = plotGeometry(gd);
    if (!g || !land) return;
    const r = gd.getBoundingClientRect();
    const { x, y } = pixelToData(g, e.clientX - r.left, e.clientY - r.top);
    if (land.mode === 'plane') this.probe([x, y]);
    else if (land.mode === 'slice' && land.plane) {
      const { origin, d1, d2 } = land.plane;
      const u = new Float64Array(origin.length);
      for (let j = 0; j < u.length; j++) u[j] = origin[j]! + x * d1[j]! + y * d2[j]!;
      this.probe(u);
    } else
      this.probeOut.textContent =
        land.mode === 'off'
          ? 'The probe needs the landscape, which is off for this problem.'
          : 'The probe needs the slice’s plane, which is not sent for this many controls.';
  }

  /** Probes the controls u (all of them): its φ (the core's) and its arc. Public for the browser tests. */
  probe(u: ArrayLike<number>): void {
    const p = this.problemNow();
    if (!p || p.nu !== u.length) {
      this.probeOut.textContent = p
        ? `The probe needs ${p.nu} controls; this point has ${u.length}.`
        : 'This problem is too large to simulate on the page.';
      return;
    }
    const uu = Float64Array.from(u);
    const phi = p.value(uu);
    const arc: [number, number][] = [];
    const f = this.store.frame;
    const key = this.store.scenario.keyframes[0];
    const layout = f?.layout;
    const body = layout && layout.bodies.length > 1 ? (key?.body ?? 0) : 0;
    const nx = p.model.nx;
    for (let i = 0; i <= p.steps; i++) {
      const q: [number, number] | null =
        layout && layout.nx === nx ? bodyPosition(p.x, layout, body, i) : [p.x[nx * i]!, p.x[nx * i + 1]!];
      if (q) arc.push(q);
    }
    this.probeU = uu;
    this.probeArc = arc;
    const land = this.store.landscape;
    let where = `u = ${formatVector(uu, 5)}`;
    if (p.nu > 2 && land?.plane) {
      planeCoordinates(uu, 0, land.plane, this.ab, 0);
      where = `(d1, d2) = (${formatNumber(this.ab[0]!, 5)}, ${formatNumber(this.ab[1]!, 5)}) in the slice: ${where}`;
    }
    this.probeOut.textContent = `${where} · φ = ${formatNumber(phi, 8)}`;
    this.probeOut.dataset.phi = String(phi);
    this.probeOut.dataset.u = JSON.stringify(Array.from(uu));
  }

  /** The slider's GD path from the initial guess in all the controls (kept while α and the scenario stay). */
  private gdPath(p: Problem, alpha: number): Float64Array[] {
    const sc = this.store.scenario;
    if (this.path?.scenario === sc && this.path.alpha === alpha) return this.path.us;
    const u = p.initialControls();
    const grad = new Float64Array(p.nu);
    const us = [Float64Array.from(u)];
    const iterations = Math.min(PATH_ITERATIONS, Math.floor(PATH_WORK / Math.max(1, p.steps)));
    for (let i = 0; i < iterations; i++) {
      p.valueAndGradient(u, grad);
      let size = 0;
      for (let j = 0; j < u.length; j++) {
        u[j] = u[j]! - alpha * grad[j]!;
        size += Math.abs(u[j]!);
      }
      if (!Number.isFinite(size) || size > 1e9) break;
      us.push(Float64Array.from(u));
    }
    this.path = { scenario: sc, alpha, us };
    return us;
  }

  /** The step-size slider's factors, and on the landscape its GD path and the probe's point. */
  private drawLandscape(): void {
    const land = this.store.landscape;
    const h = land?.hessian ?? null;
    const limit = land?.stabilityLimit ?? null;
    // The slider spans 0 .. 1.5 × the stability limit (so both sides of 2/λmax are in reach).
    const max = limit && Number.isFinite(limit) ? 1.5 * limit : 0.03;
    if (this.slider.max !== String(max)) {
      const keep =
        this.slider.dataset.set === '1' ? Number(this.slider.value) : this.store.scenario.optimizer.stepSize;
      this.slider.max = String(max);
      this.slider.value = String(Math.min(keep, max));
    }
    this.slider.dataset.set = '1';
    const alpha = Number(this.slider.value);
    this.stepOut.textContent = formatNumber(alpha, 4);
    if (h) {
      const f1 = 1 - alpha * h.lambda1;
      const f2 = 1 - alpha * h.lambda2;
      const word = (v: number): string =>
        Math.abs(v) < 1
          ? v < 0
            ? 'converges, flipping sign'
            : 'converges'
          : Math.abs(v) === 1
            ? 'neither grows nor shrinks'
            : 'diverges';
      const slice = land?.mode === 'slice' ? 'In the slice (d1, d2): ' : '';
      this.factorsOut.textContent = `${slice}1 − αλ₁ = ${formatNumber(f1, 6)} (λ₁ = ${formatNumber(h.lambda1, 6)}: ${word(f1)}) · 1 − αλ₂ = ${formatNumber(f2, 6)} (λ₂ = ${formatNumber(h.lambda2, 6)}: ${word(f2)})`;
      this.factorsOut.dataset.factors = JSON.stringify([f1, f2]);
    } else this.factorsOut.textContent = 'The Hessian is known once the landscape is drawn (scroll to it).';
    const o = this.land;
    if (!o) return;
    o.clear();
    const g = o.fit();
    // The chart draws after its data arrives: until it has axes, try again next frame.
    if (!g && land) this.invalidate();
    if (!g || !land || land.mode === 'off') return;
    const plane = land.mode === 'slice' ? land.plane : null;
    const p = this.problemNow();
    // A point of the chart: (u1, u2) in the plane, the projection onto the slice's plane otherwise.
    const onChart = (u: Float64Array): [number, number] | null => {
      if (!plane) return u.length === 2 ? [u[0]!, u[1]!] : null;
      if (plane.origin.length !== u.length) return null;
      planeCoordinates(u, 0, plane, this.ab, 0);
      return [this.ab[0]!, this.ab[1]!];
    };
    if (p && (p.nu === 2 || plane)) {
      const path = this.gdPath(p, alpha)
        .map(onChart)
        .filter((q): q is [number, number] => q !== null);
      const line = o.polyline(g, path, 'measure-path', 'alpha-path');
      line.dataset.path = JSON.stringify(path.slice(0, 4));
    }
    const probe = this.probeU ? onChart(this.probeU) : null;
    if (probe) o.polyline(g, [probe, probe], 'measure-probe-point', 'probe-point');
  }

  /** dφ/du₁ and dφ/du₂ per iteration: a line each, a dot coloured by sign, and the signs as text. */
  private drawGradients(): void {
    const svg = this.gradientSvg;
    svg.replaceChildren();
    const pts = this.gradients;
    if (pts.length === 0) {
      this.signsOut.textContent = 'Step or play: each iteration shown adds its gradient.';
      return;
    }
    const w = 300;
    const hgt = 120;
    const mid = hgt / 2;
    const axis = document.createElementNS(SVG, 'line');
    axis.setAttribute('x1', '0');
    axis.setAttribute('x2', String(w));
    axis.setAttribute('y1', String(mid));
    axis.setAttribute('y2', String(mid));
    axis.setAttribute('class', 'measure-axis');
    svg.append(axis);
    const big = Math.max(
      ...pts.flatMap((p) => p.g.map((v) => (Number.isFinite(v) ? Math.abs(v) : 0))),
      1e-300,
    );
    const dx = w / Math.max(1, pts.length - 1 || 1);
    for (const c of [0, 1] as const) {
      const line = document.createElementNS(SVG, 'polyline');
      const xy = pts.map((p, i) => [i * dx, mid - (p.g[c] / big) * (mid - 6)] as const);
      line.setAttribute('points', xy.map(([x, y]) => `${x.toFixed(1)},${y.toFixed(1)}`).join(' '));
      line.setAttribute('class', `measure-g${c + 1}`);
      svg.append(line);
      for (const [i, [x, y]] of xy.entries()) {
        const dot = document.createElementNS(SVG, 'circle');
        dot.setAttribute('cx', x.toFixed(1));
        dot.setAttribute('cy', y.toFixed(1));
        dot.setAttribute('r', '3');
        dot.setAttribute('class', pts[i]!.g[c] >= 0 ? 'measure-plus' : 'measure-minus');
        svg.append(dot);
      }
    }
    const sign = (v: number): string => (Number.isNaN(v) ? '?' : v >= 0 ? '+' : '−');
    const last = pts.slice(-12);
    const firstTwo = (this.store.frame?.gradient.length ?? 0) > 2 ? ' (the first two components)' : '';
    this.signsOut.textContent = `iterations ${last[0]!.iteration}–${last.at(-1)!.iteration}: dφ/du₁ ${last.map((p) => sign(p.g[0])).join(' ')} · dφ/du₂ ${last.map((p) => sign(p.g[1])).join(' ')}${firstTwo}`;
    this.signsOut.dataset.points = JSON.stringify(pts.map((p) => [p.iteration, ...p.g]));
  }
}

let open: MeasureTools | null = null;

/** The Measure button: opens the tools (into `slot`), or closes them; returns whether they are open. */
export function toggleMeasureTools(store: AppStore, slot: HTMLElement): boolean {
  if (open) {
    open.close();
    open = null;
    return false;
  }
  open = new MeasureTools(store, slot);
  return true;
}

/** The open tools (for the browser tests). */
export function measureTools(): MeasureTools | null {
  return open;
}
