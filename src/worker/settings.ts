/**
 * The solver worker's tuning: every time slice, interval, cost factor and memory bound of the loop
 * (solver.ts) and its parts, each with its unit and why it has that value. Tests override entries
 * through createSolver's `settings` option.
 */
import { LIMITS, MAX_FORWARD_COST } from '../core/index.ts';

/** Tuning of the solver loop, each with its unit and why it has that value. */
export const SOLVER_SETTINGS = {
  /** Work per slice in ms: half a 60 Hz display frame, so a message waits at most about this long. */
  sliceMs: 8,
  /**
   * Work per slice in ms for a run retargeted from the one before (a drag): the next drag move's
   * `configure` waits for the slice in progress, and that wait is the chart's lag behind the pointer
   * (at least one iteration still runs per slice, several ms on the rope at M = 32, N = 1,000).
   */
  dragSliceMs: 2,
  /**
   * How long in ms a run retargeted from the one before (a drag move) waits, after the frame that
   * shows its first progress, for the next drag move before it iterates on. The UI sends the next
   * move as soon as that frame arrives (or at its next animation frame), so iterating meanwhile only
   * makes that move wait for an iteration in progress (configure -> frame then takes two iterations
   * instead of one) and takes the core the
   * page's drawing shares. One display frame and a half: when no move comes in that time the
   * pointer rests, and the run goes on at full speed.
   */
  dragWaitMs: 25,
  /**
   * Iterations after which a drag's run that is still going races a cold start from the initial
   * guess (holdRace.ts): a warm start that is any good meets the held target in a handful (the rope at
   * M = 32, N = 1,000: 5 after a drag), a cold start in about a dozen.
   */
  raceAfterIterations: 20,
  /**
   * And after this many ms without a newer run: a drag replaces its run every display frame (or every
   * pointer move, a few a second from a slow driver), so only a resting pointer's run races, and the
   * drag itself runs as before.
   */
  raceAfterMs: 500,
  /** Most iterations the cold rival gets to do better than the run before it is dropped. */
  raceIterations: 200,
  /**
   * A race starts only when the run's objective fell by less than raceProgressFactor over its last
   * raceProgressIterations iterations: the rope's stuck warm start after a long drag gains 2 % in 10,
   * the smoke's after a drag (n = 64, N = 60) a factor 2.7 between its iterations 10 and 20.
   */
  raceProgressIterations: 10,
  raceProgressFactor: 2,
  /**
   * The rival is dropped when, after this many iterations or more, its objective is not below the
   * run's after as many: a cold start behind a warm one at equal work (the rope's rival is ahead
   * after 5, by four orders of magnitude; the smoke's is behind at every count).
   */
  raceBehindAfterIterations: 5,
  /** Least time between two frames of a run in ms: one 60 Hz display frame (16.7 ms), a little less
   * so a frame acknowledged in the next requestAnimationFrame is never held back a whole frame. */
  frameIntervalMs: 16,
  /** Frames wait at least this many times what the last one cost to build (copies of u, x and the
   * gradient, the simulation of the iterate; the checks pace themselves), so building frames takes at most about a
   * third of the worker's time: at N = 100,000 with per-step forces a frame costs about a display
   * frame, so frames every 16 ms left the worker almost no time for iterating (docs/performance.md). */
  frameCostFactor: 3,
  /** Least time between two gradient cross-checks in ms (they cost two extra gradients). */
  gradientCheckIntervalMs: 250,
  /**
   * The cross-checks wait at least this many times what they last cost (shapeCache.ts), so they take
   * at most about 1/20 of the worker's time where one costs several evaluations (the smoke's).
   */
  gradientCheckCostFactor: 20,
  /** A cross-check by forward sensitivities or finite differences is skipped above this N * nu
   * (they cost one pass per control; 1e6 tangent steps take a few ms). */
  gradientCheckMaxCost: MAX_FORWARD_COST / 20,
  /** Least time between two stability-limit estimates in ms. */
  stabilityIntervalMs: 500,
  /** Power iterations of one stability estimate (the lecture's example converges in 1; 20 is plenty
   * for a leading eigenvalue that stands apart). */
  stabilityIterations: 20,
  /** Skip the stability estimate (null) above this many state updates, nx (N + 1) (2 iterations + 1):
   * each power iteration is a J v and a J^T w pass over the whole trajectory, so its cost grows with
   * the state's size as well as N (the point mass at N = 100,000: 1.6e7, about 0.1 s in all; the rope
   * at M = 128, N = 10,000 would be 2.1e8, seconds in one uninterruptible piece, so it is skipped). */
  stabilityMaxStates: 2e7,
  /** The periodic estimate waits at least this many times its own last cost, so it takes at most
   * 1/20 of the worker's time at large N. */
  stabilityCostFactor: 20,
  /** A stability estimate at a run's start is skipped (the last value kept) when the previous one
   * took longer than this many ms, so fast drags on long horizons stay fluid; the periodic one runs. */
  stabilityFastMs: 2,
  /** Wall time in ms spent timing value + gradient at a new problem shape (for evaluationMs). */
  calibrationMs: 1,
  /** Most evaluations of that calibration (the lecture's takes about 0.2 µs, so 1 ms is ~5000). */
  calibrationMaxEvaluations: 20_000,
  /** Most iterations in one slice, so a frozen (fake) clock cannot hang the loop. */
  maxIterationsPerSlice: 1 << 20,
  /** Most history entries kept between two frames (3 doubles each); beyond, every other entry is
   * dropped (only reached when the UI does not acknowledge, e.g. a hidden tab). */
  maxHistory: 1 << 20,
  /** Window of iterationsPerSecond in ms. */
  rateWindowMs: 1000,
  /**
   * Least time in ms between two checkpoints (every control, for a restart after a failure) of a run
   * whose frames are thinned while it streams; a stop or a pause sends one at once. At the largest
   * accepted size a checkpoint is a copy of a few MB, so one every 3 s costs nothing noticeable, and a
   * failure loses at most 3 s of optimization.
   */
  checkpointIntervalMs: 3000,
  /**
   * Least time in ms between two `progress` messages, sent from inside long work while nothing else
   * went to the page (protocol.ts): a fifth of the page's stall timeout (3 s), so several arrive in
   * any stall window even when the page's thread is slow to read them.
   */
  progressIntervalMs: 500,
  /** Iterates whose controls are kept for `recall` and the landscape's path (the scrubber's reach). */
  recallIterations: 2048,
  /** At most this many doubles (32 MB, LIMITS.maxHistoryRingBytes) for them at every size: with
   * 200,002 controls that is the last 20 iterates, above 4,194,304 controls none. */
  recallMaxDoubles: LIMITS.maxHistoryRingBytes / 8,
  /** Iterations 0..figureIterations-1 of a run are kept for the "Trajectories" figure (the slide shows ~6). */
  figureIterations: 12,
  /** Most positions per arc of that figure (a line of 2000 points is smooth at any N). */
  figurePoints: 2000,
};

export type SolverSettings = typeof SOLVER_SETTINGS;
