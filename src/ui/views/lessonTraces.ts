/**
 * The lesson's traces on the main chart, each built by its own function from the store (the main
 * chart only appends them): the timestep numbers on the arc (`timesteps`, lesson step 1), a halo
 * behind the initial-velocity and force arrows (`controls-halo`, lesson step 2), the predicted arc
 * x_i + (dx_i/du) Δu of the last step (`predicted`, dashed), and the slide's "Trajectories" figure
 * (`iteration 0`, `iteration 1`, ..., each in its own colour, numbered in the legend). No physics:
 * every number comes from the worker's frames.
 */
import type { Data, Layout } from 'plotly.js-dist-min';
import type { AppStore } from '../store.ts';
import { decimateTrajectoryCached } from '../decimate.ts';
import { nearestStateIndex, stepOfState } from '../frameStates.ts';
import { arcBodies, bodyX, bodyY, keyframeBody, stateCount } from '../stateLayout.ts';
import { MAX_ARC_POINTS } from '../settings.ts';
import { spacedLabels } from '../labelSpacing.ts';
import type { LabelSpace } from '../labelSpacing.ts';
import { FONT, LESSON_COLORS } from '../theme.ts';

/**
 * Every marker costs at each SVG redraw, and the arc already draws up to 200:
 * the predicted arc gets open markers only up to PREDICTED_MARKERS points, each iteration of the
 * Trajectories figure up to FIGURE_MARKERS (12 arcs of 10 dots on the lecture, like the slide).
 */
const PREDICTED_MARKERS = 60;
const FIGURE_MARKERS = 25;

/** Below this chart width in px the figure's legend goes above the plot instead of beside it. */
const NARROW_CHART_PX = 640;

/** Most timestep numbers written along the arc; beyond, every stride-th step's (and N). */
export const MAX_TIMESTEP_LABELS = 24;

/** A coordinate worth drawing (blow-ups beyond 1e12 m are gaps, as in mainChart.ts). */
const drawable = (v: number): boolean => Math.abs(v) <= 1e12;

/** Every stride-th step of 0..N (and N itself), at most about MAX_TIMESTEP_LABELS of them. */
export function labelledSteps(n: number, max = MAX_TIMESTEP_LABELS): number[] {
  const raw = Math.ceil((n + 1) / max);
  // A round stride (1, 2, 5, 10, 20, 50, ...) so the numbers read as a scale.
  let stride = 1;
  for (let m = 1; stride < raw; m *= 10) stride = [m, 2 * m, 5 * m].find((c) => c >= raw) ?? 10 * m;
  const steps: number[] = [];
  for (let i = 0; i <= n; i += stride) steps.push(i);
  if (steps[steps.length - 1] !== n) steps.push(n);
  return steps;
}

/** The text of a timestep number's entry that is not written (a blank: Plotly draws no element for ''). */
export const BLANK_LABEL = ' ';

/**
 * The arc's dots numbered i = 0..N (thinned when N is large). Emphasised on lesson step 1. With the
 * chart's axis mapping and the boxes other labels take (`space`), a number whose box would overlap one
 * of those or a number already placed is left out (labelSpacing.ts: where the body barely moves, as
 * the rope's held middle, they would pile up).
 * With `drawn`, the numbers Plotly last drew, exactly those are kept (at their new places) while each
 * is still one of the arc's: the main chart moves its SVG in place between Plotly calls
 * (plotlyInPlace.ts), which a changed set of labels would turn into a whole Plotly call, so it
 * spaces them afresh only when it makes a Plotly call anyway.
 * The trace has one entry per labelled step (labelledSteps) whatever is written: a number left out,
 * or a step whose nearest held state another labelled step already took (a thinned trajectory at
 * large N), is a blank entry (BLANK_LABEL) at its point. So the count of text elements stays while
 * the arc changes from iterate to iterate, and moves in place can rewrite them; a count that changed
 * (6 and 7 numbers in turn on the bouncing ball at N = 100,000) made a full Plotly call each time.
 */
export function timestepTrace(
  store: AppStore,
  space?: LabelSpace | null,
  drawn?: readonly string[] | null,
): Data {
  const frame = store.shownFrame;
  const x: number[] = [];
  const y: number[] = [];
  /** Each entry's number, or null for a step whose state an earlier entry already numbers. */
  const label: (string | null)[] = [];
  if (frame) {
    const { trajectory: traj, layout } = frame;
    const held = stateCount(traj, layout);
    const n = held > 0 ? stepOfState(frame, held - 1) : -1;
    let previous = -1;
    // The numbers follow the body the selected keyframe addresses (the lecture's ball; a rope's tip,
    // not its held end, where they would pile up; the particle just grabbed). A thinned trajectory
    // (large N) holds some steps only: each dot goes to the held step nearest, labelled with its own number.
    const keyframes = store.scenario.keyframes;
    const selected = keyframes[store.selectedKeyframe];
    const body = selected ? keyframeBody(layout, selected) : (arcBodies(layout, keyframes)[0] ?? 0);
    for (const every of labelledSteps(n)) {
      const j = nearestStateIndex(frame, every);
      if (j < 0) continue;
      const i = stepOfState(frame, j);
      const px = bodyX(traj, layout, body, j);
      const py = bodyY(traj, layout, body, j);
      if (!drawable(px) || !drawable(py)) continue;
      x.push(px);
      y.push(py);
      label.push(i === previous ? null : String(i));
      previous = i;
    }
  }
  const emphasis = store.lessonStep === 1;
  // On a projector the numbers keep the room's 18 px at every lesson step.
  const fontPx = emphasis || store.presenting ? FONT.size + 4 : FONT.size - 1;
  // The entries that can be written (one per step), as spacedLabels sees them.
  const numbered = label.flatMap((t, k) => (t === null ? [] : [k]));
  const texts = numbered.map((k) => label[k]!);
  // The drawn numbers while each is still on the arc, else spaced afresh (all of them without `space`).
  const stay = drawn?.filter((t) => t !== BLANK_LABEL).map((t) => texts.indexOf(t)) ?? null;
  const kept =
    stay && stay.every((i) => i >= 0)
      ? stay
      : space
        ? spacedLabels(
            numbered.map((k) => x[k]!),
            numbered.map((k) => y[k]!),
            texts,
            space.plot,
            fontPx,
            space.obstacles,
          )
        : numbered.map((_, i) => i);
  const written = new Set(kept.map((i) => numbered[i]!));
  return {
    type: 'scatter',
    mode: 'text',
    name: 'timesteps',
    x,
    y,
    text: label.map((t, k) => (t !== null && written.has(k) ? t : BLANK_LABEL)),
    textposition: 'top left',
    textfont: { color: LESSON_COLORS.timestep, size: fontPx },
    hoverinfo: 'skip',
    showlegend: false,
  };
}

/**
 * Halos behind the traces that show u (lesson step 2): the initial-velocity arrow and the god-force
 * arrows, copied from the traces the main chart built (same coordinates, a wide pale line beneath).
 */
export function controlHaloTraces(data: readonly Data[], store: AppStore): Data[] {
  if (store.lessonStep !== 2) return [];
  const out: Data[] = [];
  for (const name of ['velocity', 'forces']) {
    const t = data.find((d) => (d as { name?: string }).name === name) as
      { x?: (number | null)[]; y?: (number | null)[] } | undefined;
    if (!t?.x || t.x.length === 0) continue;
    out.push({
      type: 'scatter',
      mode: 'lines',
      name: 'controls-halo',
      x: t.x,
      y: t.y,
      line: { color: LESSON_COLORS.controlsHalo, width: 14 },
      opacity: 0.75,
      hoverinfo: 'skip',
      showlegend: false,
    });
  }
  return out;
}

/** The start's hover words (the start trace's own): what a predicted-arc placeholder shows, as it sits there. */
export const START_HOVERTEMPLATE = 'start (step 0)<br>x = %{x:.4g} m<br>y = %{y:.4g} m<extra></extra>';

/** The predicted-arc traces handed out as placeholders (see predictedTrace): they paint nothing. */
const placeholders = new WeakSet<object>();

/**
 * Whether a trace just built by predictedTrace is its placeholder (a zero-length line holding the
 * trace's place). Ask it of fresh traces only: a move in place (plotlyInPlace.ts) later writes the
 * prediction into the object Plotly was given, which stays in the set.
 */
export const isPredictedPlaceholder = (trace: object): boolean => placeholders.has(trace);

/**
 * The first-order prediction of the current arc from the previous iterate, dashed, with open markers
 * so it shows even where it lies exactly on the arc (the lecture: the model is linear in u). None when
 * off, and while a target is dragged (each move starts a run whose first frame has a prediction and
 * whose next ones may not: the dashed arc would blink, and the chart's traces change every frame).
 * At a run's start, or when the prediction is of an older iterate than the one drawn, there is no
 * prediction to draw: on a long arc (drawn as a line only, no markers) the trace then holds its place
 * with a zero-length line at the start, as the ghosts do (mainChart.ts ghostData). A stream of
 * iterates brings no prediction until it stops, and a trace first coming then would need a full
 * Plotly pass (a long task at N = 100,000); moving the prediction into the placeholder's path needs
 * none (plotlyInPlace.ts). The placeholder's hover words are the start's, where it sits.
 */
export function predictedTrace(store: AppStore, keepSteps: readonly number[]): Data | null {
  const f = store.shownFrame;
  const p = store.predicted;
  if (!store.showPredicted || store.draggingKeyframe !== null || !f) return null;
  const style = {
    type: 'scatter',
    name: 'predicted',
    // Not simplified: Plotly would merge the placeholder's two equal points into one and draw no path.
    line: { color: LESSON_COLORS.predicted, width: 3, dash: 'dash', simplify: false },
    marker: { symbol: 'circle-open', size: 13, color: LESSON_COLORS.predicted, line: { width: 2 } },
    showlegend: false,
  } as const;
  if (!p || p.fromIteration !== f.iteration - 1 || p.trajectory.length !== f.trajectory.length) {
    if (stateCount(f.trajectory, f.layout) <= PREDICTED_MARKERS) return null;
    const [sx, sy] = store.scenario.start.position;
    const placeholder: Data = {
      ...style,
      mode: 'lines',
      x: [sx, sx],
      y: [sy, sy],
      customdata: [0, 0],
      hovertemplate: START_HOVERTEMPLATE,
    };
    placeholders.add(placeholder);
    return placeholder;
  }
  // The prediction has the shown frame's layout (the same run's states, x_i + (dx_i/du) Δu), and is
  // thinned at the frame's steps when the frame is (the worker does both alike).
  const pts = decimateTrajectoryCached(
    p.trajectory,
    f.layout,
    0,
    MAX_ARC_POINTS,
    keepSteps,
    f.trajectorySteps,
  );
  const few = pts.x.length <= PREDICTED_MARKERS;
  return {
    ...style,
    mode: few ? 'lines+markers' : 'lines',
    x: pts.x.map((v) => (drawable(v) ? v : null)),
    y: pts.y.map((v) => (drawable(v) ? v : null)),
    customdata: pts.step,
    hovertemplate: 'predicted step %{customdata}<br>x = %{x:.6g} m<br>y = %{y:.6g} m<extra></extra>',
  };
}

/** The "Trajectories" figure: one trace per recorded iteration of this run, its number in the legend. */
export function iterationTraces(store: AppStore): Data[] {
  if (!store.showTrajectories) return [];
  const palette = LESSON_COLORS.iterations;
  return store.iterationArcs.map((a, k) => {
    const x: (number | null)[] = [];
    const y: (number | null)[] = [];
    for (let i = 0; i + 1 < a.positions.length; i += 2) {
      const px = a.positions[i]!;
      const py = a.positions[i + 1]!;
      const ok = drawable(px) && drawable(py);
      x.push(ok ? px : null);
      y.push(ok ? py : null);
    }
    const color = palette[k % palette.length]!;
    return {
      type: 'scatter',
      mode: x.length <= FIGURE_MARKERS ? 'lines+markers' : 'lines',
      name: `iteration ${a.iteration}`,
      legendgroup: 'trajectories',
      x,
      y,
      line: { color, width: 3.5 },
      marker: { color, size: 7 },
      hovertemplate: `iteration ${a.iteration}<br>x = %{x:.4g} m<br>y = %{y:.4g} m<extra></extra>`,
      showlegend: true,
    };
  });
}

/**
 * Adds the lesson's traces to the main chart's figure: the halos just beneath the arrows they mark,
 * then on top the iterations, the prediction and the timestep numbers (kept apart in `space`, or the
 * `drawnTimesteps` numbers: see timestepTrace). Only adds; moves nothing else.
 */
export function addLessonTraces(
  data: Data[],
  store: AppStore,
  keepSteps: readonly number[],
  space?: LabelSpace | null,
  drawnTimesteps?: readonly string[] | null,
): void {
  const halos = controlHaloTraces(data, store);
  const first = data.findIndex((d) => ['forces', 'velocity'].includes((d as { name?: string }).name ?? ''));
  data.splice(first >= 0 ? first : data.length, 0, ...halos);
  data.push(...iterationTraces(store));
  const predicted = predictedTrace(store, keepSteps);
  if (predicted) data.push(predicted);
  data.push(timestepTrace(store, space, drawnTimesteps));
}

/** The legend of the "Trajectories" figure (only while it is on), beside the plot, readable from afar. */
export function lessonLayout(layout: Partial<Layout>, store: AppStore, widthPx = Infinity): Partial<Layout> {
  if (!store.showTrajectories || store.iterationArcs.length === 0) return layout;
  // Beside the plot, or above it on a narrow (phone) chart where a side legend would take half the width.
  const place: Partial<Layout['legend']> =
    widthPx < NARROW_CHART_PX
      ? { orientation: 'h', x: 0, xanchor: 'left', y: 1.02, yanchor: 'bottom' }
      : { x: 1.01, xanchor: 'left', y: 1 };
  return {
    ...layout,
    showlegend: true,
    legend: {
      title: { text: 'Iteration' },
      font: { size: FONT.size + 2 },
      ...place,
      bgcolor: 'rgba(255,255,255,0.85)',
      bordercolor: '#dde1e6',
      borderwidth: 1,
    },
  };
}
