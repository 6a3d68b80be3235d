/**
 * The lecture tour's format: a tour is plain data (docs/tour.md), an ordered list of stops, each
 * naming a preset, the views on screen and their layout, the lesson step open, what the run does and
 * one or two sentences for the room. `parseTour` checks untrusted data (a teacher's own tour) field by
 * field and says what is wrong where; `tourPositions` flattens the stops into the positions a clicker
 * walks (a stop that steps through iterations is one position per iteration). No DOM: it runs in Node.
 */

/**
 * How a stop lays out the projector's screen (presentation mode, style.css `data-tour-views`):
 * - `lesson`: the chart and the readout in a column beside the lesson step, which gets most of the width;
 * - `table`: the chart and the readout over the sensitivity table block (presentation mode's own layout);
 * - `trajectories`: the chart with the "Trajectories" figure (iterations in colours, legend shown) and the readout;
 * - `landscape`: the loss landscape in the chart's place, beside the readout;
 * - `lab`: the discontinuity lab in the chart's place, beside the readout;
 * - `chart`: the chart (its legend shown) and the readout, nothing else.
 */
export const TOUR_VIEWS = ['lesson', 'table', 'trajectories', 'landscape', 'lab', 'chart'] as const;
export type TourViews = (typeof TOUR_VIEWS)[number];

/** What the run does at a stop. */
export type TourRun =
  /** Paused at the initial guess, iteration 0. */
  | { kind: 'iteration'; iteration: number }
  /** One position per iteration from..to, each reached by one Step from the one before. */
  | { kind: 'steps'; from: number; to: number }
  /** From the initial guess, playing at `speed` iterations a second (a number) or as fast as it goes. */
  | { kind: 'play'; speed: number | 'max' | null };

export interface TourStop {
  /** A short id (letters, digits, '-'), unique in the tour; a test or a link may name it. */
  id: string;
  /** The stop's title (shown in the tour bar). */
  title: string;
  /** The preset the stop runs (the app's preset menu ids, e.g. 'lecture', 'unstable', 'rope-hang'). */
  preset: string;
  views: TourViews;
  /** The lesson step open (1 discretize … 5 update), or null to leave it as it is. */
  lesson: number | null;
  /** For a lesson step too tall for one screen: which half is shown (1 or 2), or null for all of it. */
  lessonPart: 1 | 2 | null;
  run: TourRun;
  /** One or two sentences for the room. */
  say: string;
  /** A live line under the sentence: the gradient's method and cost against the forward sweep's. */
  facts: 'gradient-cost' | null;
}

export interface Tour {
  title: string;
  stops: TourStop[];
}

/** One place the clicker can stand: a stop, and for a stop that steps, its iteration. */
export interface TourPosition {
  /** Index into `stops`. */
  stop: number;
  /** The iteration the run is paused at, or null for a playing stop. */
  iteration: number | null;
}

export type TourParse = { ok: true; tour: Tour } | { ok: false; errors: string[] };

/** Iterations a stop may ask to reach by stepping (each a Step the worker takes): the lecture needs 6. */
export const MAX_TOUR_ITERATION = 200;
/** Stops in one tour (a lecture has about twenty). */
export const MAX_TOUR_STOPS = 200;
/** Longest sentence for the room, in characters (two lines of a projector's caption). */
export const MAX_SAY_CHARS = 260;

const ID = /^[a-z0-9][a-z0-9-]*$/;

function isRecord(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

function wholeIn(v: unknown, lo: number, hi: number): v is number {
  return typeof v === 'number' && Number.isInteger(v) && v >= lo && v <= hi;
}

/**
 * Reads a tour from untrusted data. `presets` are the ids a stop may name (the app passes its preset
 * menu's). Every problem is reported with the stop's number and field, e.g. `stop 3 (objective): lesson
 * must be a whole number 1–5`.
 */
export function parseTour(data: unknown, presets: readonly string[]): TourParse {
  const errors: string[] = [];
  if (!isRecord(data)) return { ok: false, errors: ['a tour must be an object { title, stops }'] };
  const title = data.title;
  if (typeof title !== 'string' || title.trim() === '') errors.push('title must be a non-empty text');
  const raw = data.stops;
  if (!Array.isArray(raw) || raw.length === 0)
    return { ok: false, errors: [...errors, 'stops must be a non-empty list'] };
  if (raw.length > MAX_TOUR_STOPS) errors.push(`stops: at most ${MAX_TOUR_STOPS}, got ${raw.length}`);
  const stops: TourStop[] = [];
  const seen = new Set<string>();
  raw.slice(0, MAX_TOUR_STOPS).forEach((s, k) => {
    const where = `stop ${k + 1}${isRecord(s) && typeof s.id === 'string' ? ` (${s.id})` : ''}`;
    const bad = (field: string, message: string): void => void errors.push(`${where}: ${field} ${message}`);
    if (!isRecord(s)) {
      errors.push(`${where}: must be an object`);
      return;
    }
    const known = new Set(['id', 'title', 'preset', 'views', 'lesson', 'lessonPart', 'run', 'say', 'facts']);
    for (const key of Object.keys(s))
      if (!known.has(key)) bad(key, `is not a stop field (known: ${[...known].join(', ')})`);
    const before = errors.length;
    if (typeof s.id !== 'string' || !ID.test(s.id)) bad('id', 'must be lower-case letters, digits and -');
    else if (seen.has(s.id)) bad('id', 'is used by an earlier stop');
    else seen.add(s.id);
    if (typeof s.title !== 'string' || s.title.trim() === '') bad('title', 'must be a non-empty text');
    if (typeof s.preset !== 'string' || !presets.includes(s.preset))
      bad('preset', `must be one of ${presets.join(', ')}`);
    if (typeof s.views !== 'string' || !(TOUR_VIEWS as readonly string[]).includes(s.views))
      bad('views', `must be one of ${TOUR_VIEWS.join(', ')}`);
    const lesson = s.lesson ?? null;
    if (lesson !== null && !wholeIn(lesson, 1, 5)) bad('lesson', 'must be a whole number 1–5 or null');
    const part = s.lessonPart ?? null;
    if (part !== null && part !== 1 && part !== 2) bad('lessonPart', 'must be 1, 2 or null');
    if (part !== null && lesson === null) bad('lessonPart', 'needs a lesson step');
    if (typeof s.say !== 'string' || s.say.trim() === '') bad('say', 'must be a non-empty text');
    else if (s.say.length > MAX_SAY_CHARS)
      bad('say', `is ${s.say.length} characters; at most ${MAX_SAY_CHARS} fit the caption`);
    const facts = s.facts ?? null;
    if (facts !== null && facts !== 'gradient-cost') bad('facts', "must be 'gradient-cost' or null");
    const run = parseRun(s.run, (m) => bad('run', m));
    if (errors.length > before || !run) return;
    stops.push({
      id: s.id as string,
      title: (s.title as string).trim(),
      preset: s.preset as string,
      views: s.views as TourViews,
      lesson: lesson as number | null,
      lessonPart: part as 1 | 2 | null,
      run,
      say: (s.say as string).trim(),
      facts: facts as 'gradient-cost' | null,
    });
  });
  if (errors.length > 0) return { ok: false, errors };
  return { ok: true, tour: { title: (title as string).trim(), stops } };
}

function parseRun(v: unknown, bad: (message: string) => void): TourRun | null {
  const shape =
    "must be { iteration: n }, { steps: [from, to] } or { play: true } (optionally { play: true, speed: it/s | 'max' })";
  if (!isRecord(v)) {
    bad(shape);
    return null;
  }
  const keys = Object.keys(v);
  if ('iteration' in v && keys.length === 1) {
    if (!wholeIn(v.iteration, 0, MAX_TOUR_ITERATION)) {
      bad(`iteration must be a whole number 0–${MAX_TOUR_ITERATION}`);
      return null;
    }
    return { kind: 'iteration', iteration: v.iteration };
  }
  if ('steps' in v && keys.length === 1) {
    const s = v.steps;
    if (
      !Array.isArray(s) ||
      s.length !== 2 ||
      !wholeIn(s[0], 0, MAX_TOUR_ITERATION) ||
      !wholeIn(s[1], 0, MAX_TOUR_ITERATION) ||
      s[0] > s[1]
    ) {
      bad(`steps must be [from, to], whole numbers 0 ≤ from ≤ to ≤ ${MAX_TOUR_ITERATION}`);
      return null;
    }
    return { kind: 'steps', from: s[0], to: s[1] };
  }
  if (v.play === true && keys.every((k) => k === 'play' || k === 'speed')) {
    const speed = v.speed ?? null;
    if (speed !== null && speed !== 'max' && !(typeof speed === 'number' && speed > 0 && speed <= 1000)) {
      bad("speed must be iterations a second (0 < speed ≤ 1000) or 'max'");
      return null;
    }
    return { kind: 'play', speed: speed };
  }
  bad(shape);
  return null;
}

/** The positions a clicker walks, in order: one per stop, one per iteration of a stepping stop. */
export function tourPositions(tour: Tour): TourPosition[] {
  const out: TourPosition[] = [];
  tour.stops.forEach((s, stop) => {
    const r = s.run;
    if (r.kind === 'steps') for (let it = r.from; it <= r.to; it++) out.push({ stop, iteration: it });
    else out.push({ stop, iteration: r.kind === 'iteration' ? r.iteration : null });
  });
  return out;
}

/**
 * The position a link's `stop=` names (1-based, as the tour bar counts), clamped into the tour; a
 * missing or unreadable value is the first.
 */
export function positionFromParam(value: string | null, count: number): number {
  const n = value === null ? NaN : Number(value);
  if (!Number.isInteger(n)) return 0;
  return Math.max(0, Math.min(count - 1, n - 1));
}
