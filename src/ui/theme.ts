/**
 * Visual theme: colours and fonts of the charts, chosen to read on a projector (strong contrast, thick
 * lines) and for colour-blind viewers (blue / orange / green / dark grey are distinguishable). Behaviour
 * constants are in settings.ts; physics constants are in the scenario.
 */
export const COLORS = {
  arc: '#1c5bbf',
  ghost: '#1c5bbf',
  start: '#343a40',
  target: '#d9480f',
  velocity: '#2b8a3e',
  highlight: '#f59f00',
  /** God-force arrows along the arc. */
  force: '#862e9c',
  /** Pinned keyframe targets. */
  pinned: '#343a40',
  objective: '#1c5bbf',
  gradientNorm: '#d9480f',
  grid: '#e3e6ea',
  axis: '#495057',
  text: '#212529',
  paper: '#ffffff',
} as const;

export const FONT = {
  family: 'system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, sans-serif',
  size: 14,
} as const;

/** Opacity of the newest ghost arc; older ones fade linearly towards 0. */
export const GHOST_OPACITY = 0.45;

/** The loss landscape: contour lines from low phi (dark) to high (light), the path, the Hessian's axes. */
export const LANDSCAPE_COLORS = {
  contourLow: [8, 48, 107],
  contourHigh: [140, 190, 225],
  path: '#d9480f',
  current: '#212529',
  hessian: '#2b8a3e',
  recalled: '#f59f00',
} as const;

/**
 * The lesson's marks on the main chart: the predicted arc (dashed, orange against the blue arc), the
 * highlight behind the controls' arrows, and one colour per iteration of the "Trajectories" figure
 * (Okabe-Ito's colour-blind-safe set first, then darker extras, all readable on white).
 */
export const LESSON_COLORS = {
  predicted: '#e8590c',
  controlsHalo: '#ffd43b',
  timestep: '#495057',
  iterations: [
    '#0072b2',
    '#e69f00',
    '#009e73',
    '#d55e00',
    '#cc79a7',
    '#56b4e9',
    '#000000',
    '#8c564b',
    '#7f3c8d',
    '#11a579',
    '#3969ac',
    '#b8860b',
  ],
} as const;
