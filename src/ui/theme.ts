/**
 * Visual theme: colours and fonts of the charts, chosen to read on a projector (strong contrast, thick
 * lines) and for colour-blind viewers (blue / orange / green / dark grey are distinguishable). Behaviour
 * constants are in settings.ts; physics constants are in the scenario.
 */
const STANDARD_COLORS = {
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
};

/** The colours' roles (one entry each), for the palettes below. */
export type ColorRoles = Record<keyof typeof STANDARD_COLORS, string>;

/**
 * The high-contrast palette for projectors (a washed-out beamer, a sunlit room) and colour-blind
 * viewers: Paul Tol's "high contrast" scheme (blue #004488, yellow #ddaa33, red #bb5566, told apart
 * in every colour-vision deficiency and in grey by lightness) with his muted green and wine for the
 * arrows, black text, axes and start, and darker grid lines. Every colour used as text holds at least
 * 7:1 on white (WCAG AAA), every line colour at least 4.5:1.
 */
const CONTRAST_COLORS: ColorRoles = {
  arc: '#004488',
  ghost: '#004488',
  ghostLabel: '#004488',
  start: '#000000',
  target: '#8f2f42',
  velocity: '#117733',
  highlight: '#ddaa33',
  force: '#882255',
  pinned: '#000000',
  objective: '#004488',
  gradientNorm: '#8f2f42',
  grid: '#c8c8c8',
  zeroline: '#6e6e6e',
  highlightText: '#5c4300',
  axis: '#000000',
  text: '#000000',
  paper: '#ffffff',
  chain: '#004488',
  chainGhost: '#6e6e6e',
};

/** The charts' colours by role, in the palette chosen (setPalette writes them in place). */
export const COLORS: ColorRoles = { ...STANDARD_COLORS };

export const FONT = {
  family: 'system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, sans-serif',
  size: 14,
} as const;

/** Opacity of the newest ghost arc; older ones fade linearly towards 0. */
export const GHOST_OPACITY = 0.45;

/** The loss landscape: contour lines from low phi (dark) to high (light), the path, the Hessian's axes. */
const STANDARD_LANDSCAPE = {
  contourLow: [8, 48, 107] as readonly number[],
  contourHigh: [140, 190, 225] as readonly number[],
  path: '#d9480f',
  current: '#212529',
  hessian: '#2b8a3e',
  recalled: '#f59f00',
};
/** High contrast: contours from black to mid grey-blue, the path in Tol's red, the axes in his green. */
const CONTRAST_LANDSCAPE: typeof STANDARD_LANDSCAPE = {
  contourLow: [0, 0, 0],
  contourHigh: [110, 140, 170],
  path: '#bb5566',
  current: '#000000',
  hessian: '#117733',
  recalled: '#ddaa33',
};
export const LANDSCAPE_COLORS: typeof STANDARD_LANDSCAPE = { ...STANDARD_LANDSCAPE };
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
const STANDARD_LESSON = {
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
  ] as readonly string[],
};
/** High contrast: the prediction in Tol's yellow-brown, black numbers, Okabe-Ito's set led by black and blue. */
const CONTRAST_LESSON: typeof STANDARD_LESSON = {
  predicted: '#b35c00',
  controlsHalo: '#ddaa33',
  timestep: '#000000',
  iterations: [
    '#000000',
    '#0072b2',
    '#d55e00',
    '#009e73',
    '#cc79a7',
    '#e69f00',
    '#56b4e9',
    '#004488',
    '#bb5566',
    '#117733',
    '#882255',
    '#ddaa33',
  ],
};
export const LESSON_COLORS: typeof STANDARD_LESSON = { ...STANDARD_LESSON };

/** The bouncing ball's surfaces (views/surfaces.ts): solid ground and walls, the ledge, bounce points. */
const STANDARD_SURFACE = {
  /** Edges of the floor, walls and ledge: 4.7:1 on white, as a graphic must be at least 3:1. */
  edge: '#5c636a',
  /** The solid region under the floor and beyond a wall. */
  fill: 'rgba(173, 181, 189, 0.35)',
  /** Each bounce point on the arc: teal, apart from the arc's blue and the target's orange. */
  bounce: '#0b7285',
};
const CONTRAST_SURFACE: typeof STANDARD_SURFACE = {
  edge: '#000000',
  fill: 'rgba(110, 110, 110, 0.35)',
  bounce: '#ddaa33',
};
export const SURFACE_COLORS: typeof STANDARD_SURFACE = { ...STANDARD_SURFACE };

/**
 * The discontinuity lab: phi, the three slopes (Okabe-Ito blue, vermillion, bluish green: told apart
 * by colour-blind viewers, and by line style too: solid, dashed, dotted), the contact-change marks.
 */
const STANDARD_LAB = {
  phi: '#212529',
  adjoint: '#0072b2',
  forward: '#d55e00',
  fd: '#009e73',
  change: '#7f3c8d',
  current: '#c2410c',
  stencil: '#7f3c8d',
};
const CONTRAST_LAB: typeof STANDARD_LAB = {
  phi: '#000000',
  adjoint: '#004488',
  forward: '#bb5566',
  fd: '#117733',
  change: '#882255',
  current: '#8f2f42',
  stencil: '#882255',
};
export const LAB_COLORS: typeof STANDARD_LAB = { ...STANDARD_LAB };

/** The palettes: the standard one, and high contrast for projectors and colour-blind viewers. */
export const PALETTES = ['standard', 'contrast'] as const;
export type PaletteName = (typeof PALETTES)[number];

/**
 * The density map of a field (the smoke's canvas) as RGB stops at equal spacing: standard after
 * matplotlib's "inferno" (black through purple, red and orange to pale yellow); high contrast
 * "cividis" (dark blue to yellow, made for colour-vision deficiency: Nuñez et al. 2018), both
 * perceptually ordered and readable in grey.
 */
const FIELD_STOPS: Record<PaletteName, readonly (readonly number[])[]> = {
  standard: [
    [0, 0, 4],
    [40, 11, 84],
    [101, 21, 110],
    [159, 42, 99],
    [212, 72, 66],
    [245, 125, 21],
    [250, 193, 39],
    [252, 255, 164],
  ],
  contrast: [
    [0, 32, 77],
    [0, 52, 110],
    [62, 77, 108],
    [98, 97, 112],
    [135, 126, 120],
    [176, 157, 113],
    [219, 191, 91],
    [255, 233, 69],
  ],
};

/** The outline of a field's targets over the density: cyan, or white in high contrast (on a black casing). */
export const FIELD_OUTLINE: { color: string; casing: string | null } = { color: '#22d3ee', casing: null };

let current: PaletteName = 'standard';
const luts = new Map<PaletteName, Uint8ClampedArray>();

/** The palette in use. */
export function palette(): PaletteName {
  return current;
}

/** 256 RGBA entries of the field's colour map in the palette in use (made once per palette). */
export function fieldColourMap(): Uint8ClampedArray {
  let lut = luts.get(current);
  if (!lut) {
    const stops = FIELD_STOPS[current];
    lut = new Uint8ClampedArray(256 * 4);
    for (let v = 0; v < 256; v++) {
      const t = (v / 255) * (stops.length - 1);
      const a = Math.min(stops.length - 2, Math.floor(t));
      const f = t - a;
      for (let c = 0; c < 3; c++) lut[4 * v + c] = stops[a]![c]! * (1 - f) + stops[a + 1]![c]! * f;
      lut[4 * v + 3] = 255;
    }
    luts.set(current, lut);
  }
  return lut;
}

/**
 * Switches every chart colour to `name`'s, in place (the views read these objects at each draw, so
 * their next draw is in the new colours; the caller asks for it). The page's own colours follow the
 * root element's `data-palette` (style.css).
 */
export function setPalette(name: PaletteName): void {
  current = name;
  const contrast = name === 'contrast';
  Object.assign(COLORS, contrast ? CONTRAST_COLORS : STANDARD_COLORS);
  Object.assign(LANDSCAPE_COLORS, contrast ? CONTRAST_LANDSCAPE : STANDARD_LANDSCAPE);
  Object.assign(LESSON_COLORS, contrast ? CONTRAST_LESSON : STANDARD_LESSON);
  Object.assign(SURFACE_COLORS, contrast ? CONTRAST_SURFACE : STANDARD_SURFACE);
  Object.assign(LAB_COLORS, contrast ? CONTRAST_LAB : STANDARD_LAB);
  FIELD_OUTLINE.color = contrast ? '#ffffff' : '#22d3ee';
  FIELD_OUTLINE.casing = contrast ? '#000000' : null;
}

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
