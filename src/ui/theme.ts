/**
 * Visual theme: colours and fonts of the charts, chosen to read on a projector (strong contrast, thick
 * lines) and for colour-blind viewers (blue / orange / green / dark grey are distinguishable). Behaviour
 * constants are in settings.ts; physics constants are in the scenario.
 */
export const COLORS = {
  arc: '#1c5bbf',
  ghost: '#1c5bbf',
  /** The ghost arcs' numbers at their ends ("it. 3"): the ghosts' blue at full strength, 6.4:1 on white. */
  ghostLabel: '#1c5bbf',
  start: '#343a40',
  /** Also the target labels' text: 5.2:1 on white (#d9480f was 4.3:1). */
  target: '#c2410c',
  velocity: '#2b8a3e',
  highlight: '#f59f00',
  /** God-force arrows along the arc. */
  force: '#862e9c',
  /** Pinned keyframe targets. */
  pinned: '#343a40',
  objective: '#1c5bbf',
  gradientNorm: '#c2410c',
  grid: '#e3e6ea',
  /** The x = 0 and y = 0 lines of the main chart. */
  zeroline: '#adb5bd',
  /** Text of the highlighted timestep's label (the highlight's amber as text: 5.9:1 on white). */
  highlightText: '#8a5a00',
  axis: '#495057',
  text: '#212529',
  paper: '#ffffff',
  /** A rope's chain at the slider's timestep (7.2:1 on white) and its faint ghosts at other timesteps. */
  chain: '#0b7285',
  chainGhost: '#868e96',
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
/** Sizes of the main chart's type, lines and markers, in px: at a desk, and on a projector. */
export interface ChartStyle {
  /** Tick labels and axis titles. */
  font: number;
  /** Target and start labels. */
  labelFont: number;
  margin: { l: number; r: number; t: number; b: number };
  arcWidth: number;
  arcMarker: number;
  ghostWidth: number;
  /** Opacity of the oldest and of the newest ghost arc (linear in between). */
  ghostOpacity: readonly [number, number];
}

const DESK_STYLE: ChartStyle = {
  font: FONT.size,
  labelFont: FONT.size + 2,
  // Room above and right of the plot for target labels (drawn unclipped, cliponaxis: false).
  margin: { l: 56, r: 40, t: 24, b: 48 },
  arcWidth: 3,
  arcMarker: 8,
  ghostWidth: 2,
  ghostOpacity: [GHOST_OPACITY / 3, GHOST_OPACITY],
};

/**
 * Presentation mode: read from the back row of a lecture room at 1280×720 (ticks ≥ 16 px, arc ≥ 3 px,
 * ghosts never below 0.35 opacity, which a projector's washed-out contrast still shows).
 */
const PROJECTOR_STYLE: ChartStyle = {
  font: 18,
  labelFont: 20,
  margin: { l: 68, r: 44, t: 28, b: 58 },
  arcWidth: 4,
  arcMarker: 10,
  ghostWidth: 3,
  ghostOpacity: [0.35, 0.6],
};

export function chartStyle(presenting: boolean): ChartStyle {
  return presenting ? PROJECTOR_STYLE : DESK_STYLE;
}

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

/** The bouncing ball's surfaces (views/surfaces.ts): solid ground and walls, the ledge, bounce points. */
export const SURFACE_COLORS = {
  /** Edges of the floor, walls and ledge: 4.7:1 on white, as a graphic must be at least 3:1. */
  edge: '#5c636a',
  /** The solid region under the floor and beyond a wall. */
  fill: 'rgba(173, 181, 189, 0.35)',
  /** Each bounce point on the arc: teal, apart from the arc's blue and the target's orange. */
  bounce: '#0b7285',
} as const;

/**
 * The discontinuity lab: phi, the three slopes (Okabe-Ito blue, vermillion, bluish green: told apart
 * by colour-blind viewers, and by line style too: solid, dashed, dotted), the contact-change marks.
 */
export const LAB_COLORS = {
  phi: '#212529',
  adjoint: '#0072b2',
  forward: '#d55e00',
  fd: '#009e73',
  change: '#7f3c8d',
  current: '#c2410c',
  stencil: '#7f3c8d',
} as const;

/** Relative luminance of an sRGB colour '#rrggbb' (WCAG 2.x: linearised channels, 0.2126 R + 0.7152 G + 0.0722 B). */
export function luminance(hex: string): number {
  const v = parseInt(hex.slice(1, 7), 16);
  const lin = (c: number): number => {
    const s = c / 255;
    return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
  };
  return 0.2126 * lin((v >> 16) & 255) + 0.7152 * lin((v >> 8) & 255) + 0.0722 * lin(v & 255);
}

/** WCAG contrast ratio of two colours '#rrggbb': (L1 + 0.05) / (L2 + 0.05), the lighter over the darker. */
export function contrastRatio(a: string, b: string): number {
  const la = luminance(a);
  const lb = luminance(b);
  return (Math.max(la, lb) + 0.05) / (Math.min(la, lb) + 0.05);
}

/**
 * `color` as text on `background`: itself when it holds `ratio` (WCAG AA's 4.5:1 for text), else
 * mixed towards black in steps of 5 % until it does (the same hue, darker: Okabe-Ito's orange
 * #e69f00 is 2.1:1 on white, a label in it unreadable on a projector).
 */
export function textColorOn(color: string, background: string, ratio = 4.5): string {
  if (!/^#[0-9a-f]{6}$/i.test(color)) return color;
  const v = parseInt(color.slice(1), 16);
  for (let k = 0; k <= 20; k++) {
    const f = 1 - k / 20;
    const c = [(v >> 16) & 255, (v >> 8) & 255, v & 255].map((x) => Math.round(x * f));
    const hex = `#${c.map((x) => x.toString(16).padStart(2, '0')).join('')}`;
    if (contrastRatio(hex, background) >= ratio) return hex;
  }
  return '#000000';
}
