/**
 * Tuning constants of the app's behaviour (not of the physics, which lives in the scenario), each with
 * its unit and why it has that value. Visual theme (colours, fonts) is in theme.ts.
 */
import type { Speed } from '../worker/protocol.ts';
import { FORCE_ARROWS } from '../core/thin.ts';

/** Speeds offered by the slider, in iterations per second; 'max' is as fast as the worker goes. */
export const SPEEDS: readonly Speed[] = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 'max'];

/** Index into SPEEDS at start: 2 it/s, slow enough to follow each step in class, fast enough to see motion. */
export const DEFAULT_SPEED_INDEX = 1;

/** Ghost arcs kept behind the current one: the lecture's "Trajectories" figure shows about this many. */
export const GHOST_COUNT = 6;

/**
 * Least time in ms between two rebuilds of the ghost arcs while iterates stream in: they are faint
 * context, so six frames a second is plenty, and most display frames then redraw only the live arc.
 */
export const GHOST_REDRAW_MS = 150;

/**
 * Time in ms the main chart's SVG is moved in place (src/ui/plotlyInPlace.ts) before a real Plotly
 * call brings its hover data up to date: while the pointer is over the chart (HOVER_SYNC_MAX_MS), and
 * once a stopped run's iterate has stood still this long with the pointer over the chart or the window
 * resized. None during a drag or with the pointer elsewhere (no one hovers then, and at N = 100,000
 * each sync is a long task); the pointer's arrival brings the sync.
 */
export const SYNC_INTERVAL_MS = 250;

/**
 * The main chart syncs every SYNC_INTERVAL_MS while the pointer is over it only when its last Plotly
 * call took at most this long (ms, a long task's threshold): a costlier figure (the rope at M = 32,
 * N = 1,000 redraws in hundreds of ms on a loaded machine) syncs once the iterates stand still, as it
 * does when the pointer is elsewhere, so a hold over the chart is not a long task four times a second
 * taking the core the solver needs.
 */
export const HOVER_SYNC_MAX_MS = 50;

/**
 * At this speed (iterations per second) or slower, and while no target is dragged, every drawn iterate
 * has its timestep numbers spaced afresh (labelSpacing.ts) even when its arc is moved in place: each
 * iterate stays on screen a tenth of a second or more, and numbers moved with the arc onto a target's
 * label (the rope's hang at the default 2 it/s: "90" on "k = 150" at iteration 4) stayed there until
 * the next Plotly call. A different set of numbers is then a Plotly call per iterate, at this pace at
 * most ten a second; faster, the numbers are spaced at the syncs (SYNC_INTERVAL_MS).
 */
export const RESPACE_LABELS_MAX_RATE = 10;

/** Most points drawn per arc; longer trajectories are thinned (every SVG marker costs at each redraw). */
export const MAX_ARC_POINTS = 2000;

/** Markers are drawn on the arc (one per timestep) only up to this many timesteps; beyond, lines only. */
export const MAX_ARC_MARKERS = 200;

/** Most iterations kept in the convergence chart (an SVG line's redraw grows with its points); beyond, every other point is dropped. */
export const MAX_HISTORY_POINTS = 5000;
/**
 * Most run starts the "since the page was opened" convergence view remembers (a drag starts a run per
 * pointer move, ~25 a second); past it every other mark is dropped, so memory stays bounded.
 */
export const MAX_RUN_MARKS = 400;

/** Timestep columns shown at once in the sensitivity table (it pages beyond this). */
export const TABLE_STEP_COLUMNS = 21;

/**
 * Timestep columns in presentation mode: ten (x_0 … x_9, the lecture's whole table) at 18 px type fit
 * 1024 px beside the row names, the gradient and the objective.
 */
export const PRESENT_TABLE_STEP_COLUMNS = 10;

/** Fewest timestep columns presentation mode narrows the table to when its numbers are wide. */
export const PRESENT_TABLE_MIN_STEP_COLUMNS = 4;

/**
 * Significant digits of the table's cells in presentation mode for a number with no short exact
 * decimal (a later iterate's 20.3417…): 4. A number that is a short decimal to 1e-9 (the slides'
 * 38.704, 67.608, 96.016, −10.296) is written in full, up to PRESENT_TABLE_EXACT_DIGITS.
 */
export const PRESENT_TABLE_DIGITS = 4;

/** Most significant digits of a short exact decimal in the presentation table (−10.296, 96.016: 5). */
export const PRESENT_TABLE_EXACT_DIGITS = 6;

/** Significant digits of the objective in the presentation table: the slides' φ = 38.762896. */
export const PRESENT_OBJECTIVE_DIGITS = 8;

/** Controls (c1, c2, ...) shown at once in the sensitivity table. */
export const TABLE_CONTROL_COLUMNS = 2;

/** Keyboard nudge of the target as a fraction of the visible x range; Shift multiplies it by 10. */
export const NUDGE_FRACTION = 0.005;
export const NUDGE_SHIFT_FACTOR = 10;

/** Padding around the content when the main chart picks its view, as a fraction of the content size. */
export const VIEW_PADDING = 0.12;

/**
 * Least time in ms between two growths of the view while a target is dragged against the chart's
 * edge. The frozen view grows to keep the target inside (view.ts), and a pointer held in the edge's
 * margin makes it grow again at once (the same pixel now maps further out): each growth is a Plotly
 * relayout, longer than a display frame (docs/performance.md), so every frame would be a long task. Five steps a second still keep
 * the target on the chart (it may pass the edge by part of a step meanwhile).
 */
export const VIEW_GROW_INTERVAL_MS = 200;

/** The view shrinks only when the content fills less than this fraction of it (hysteresis: no jitter). */
export const VIEW_SHRINK_BELOW = 0.35;

/** A ghost arc joins the view only while it stretches no axis past this many times the current content's extent. */
export const GHOST_VIEW_GROWTH = 1.5;

/** Smallest view extent in m, so a degenerate (all points equal) scene still has a scale. */
export const MIN_VIEW_EXTENT = 1;

/**
 * Smallest extent of one axis as a fraction of the other's when the scales are free: a throw along
 * the ground keeps a y range of at least a tenth of its length, so its tiny bumps are not magnified.
 */
export const VIEW_MIN_ASPECT = 0.1;

/**
 * Longest wait in ms before a moved target replaces a run that has not yet shown progress: three
 * display frames. The worker's first frame of a run is its starting guess, so a run needs about two
 * frames to show where it went.
 */
export const RUN_PROGRESS_WAIT_MS = 50;

/** Least time between two redraws of the convergence chart in ms (each is a whole Plotly call). */
export const CONVERGENCE_INTERVAL_MS = 200;

/**
 * The same while a target is dragged, in ms: never (the chart is drawn again when the target is let
 * go). Every drag move starts a run, so each redraw is a full Plotly.react of a new series with both
 * axes fitted afresh and their labels measured (a long task each time, many times a drag's other
 * frames: docs/performance.md), and its curves would only show a run that lasts until the next move.
 */
export const CONVERGENCE_DRAG_INTERVAL_MS = Infinity;

/**
 * Least time in ms between two redraws of the panels around the chart (the readout, the keyframe
 * panel, the settings fields, the stability gauge, the history scrubber, the table) while a target is
 * dragged; the chart itself follows every display frame. Numbers that change 60 times a second cannot
 * be read, and each redraw is text layout, paint and raster outside the chart: on the rope at M = 32,
 * N = 1,000 the panels took about a quarter of the page's CPU per drawn frame, when the page's CPU per
 * frame was already above a display frame with the worker needing the rest (docs/performance.md).
 * Ten times a second reads as live; everything is drawn at the frame after the drag ends.
 */
export const PANEL_DRAG_INTERVAL_MS = 100;

/** Least time between URL hash updates in ms while dragging (history.replaceState is not free). */
export const URL_UPDATE_MS = 300;

/** Distance from the target in m under which the arc counts as "on target" (bench latency, e2e tests). */
export const ON_TARGET_TOLERANCE = 1e-3;

/** Most god-force arrows drawn along the arc; beyond, every stride-th step's (40 stay readable and cheap; the
 * worker sends the forces of those steps only, so the number lives in src/core/thin.ts). */
export const MAX_FORCE_ARROWS = FORCE_ARROWS;

/** Length of the longest god-force arrow as a fraction of the view's diagonal (the others in proportion). */
export const FORCE_ARROW_FRACTION = 0.08;

/** How near in px a press must be to a point of the arc to grab it (a fingertip is about 20 px). */
export const ARC_HIT_RADIUS_PX = 14;
export const ARC_HIT_RADIUS_TOUCH_PX = 24;

/** Least time between two redraws of the loss landscape in ms (each is a Plotly call of its ~15 traces). */
export const LANDSCAPE_DRAW_INTERVAL_MS = 100;

/** Most path points drawn with a marker each on the landscape (SVG markers are what cost); beyond, a line. */
export const LANDSCAPE_PATH_MARKERS = 300;

// ---- The solver worker's health (watchdog.ts, app.ts). ----

/**
 * Owed silence in ms after which the worker counts as stalled (dead, closed, or stuck in a loop): a
 * frame is due every display frame while a run goes on, and one iteration at N = 100,000 with the
 * adjoint takes a small part of a second (docs/performance.md), so 3 s is far beyond any healthy
 * pause even on a loaded machine. A worker in
 * long work (the biggest problems LIMITS accepts take a good part of a second per evaluation) sends
 * `progress` every half second meanwhile, and that counts as an answer: only silence is a stall.
 */
export const WORKER_STALL_MS = 3000;

/** A frame owed this long (ms) while the worker sends `progress` shows the "slow, not stuck" line. */
export const WORKER_SLOW_MS = 1000;

/** How often the watchdog looks, in ms. */
export const WORKER_CHECK_MS = 500;

/** Two watchdog checks further apart than this (ms) mean the main thread itself was blocked. */
export const WORKER_BLOCKED_GAP_MS = 1500;

/**
 * A worker that fails again within this many ms of an automatic restart on the same scenario is not
 * restarted again (no restart loop); at most WORKER_MAX_RESTARTS automatic restarts in this window.
 */
export const WORKER_RESTART_WINDOW_MS = 10_000;
export const WORKER_MAX_RESTARTS = 3;

/** How long the "solver restarted" line stays after the fresh worker's first good frame, in ms. */
export const WORKER_RECOVERED_NOTICE_MS = 10_000;

/** Most undo steps kept (each a scenario: a few kB at most). */
export const UNDO_LIMIT = 100;
/** Edits of one field closer together than this merge into one undo step (typing a number). */
export const UNDO_MERGE_MS = 1000;

/** Export CSV holds every control's sensitivities up to this many controls (else the table's page of them). */
export const CSV_ALL_CONTROLS = 16;

/** The discontinuity lab redraws at most this often in ms (a slice arrives a few times a second). */
export const LAB_DRAW_INTERVAL_MS = 150;
/** The lab lists every control in its direction menu up to this many; beyond, a number field picks one. */
export const LAB_MENU_CONTROLS = 16;
/** The lab's range multiplier goes from 1/LAB_ZOOM_LIMIT to LAB_ZOOM_LIMIT (powers of 2). */
export const LAB_ZOOM_LIMIT = 1024;
