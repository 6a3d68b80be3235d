/**
 * The limits of the target brush (Keyframe.strokes), part of LIMITS (scenario.ts), in a module that
 * imports nothing so that a system's own stroke check (System.strokesProblem) can read them.
 */
export const BRUSH_LIMITS = {
  /** Most brush strokes on one keyframe's target (each is one undo step in the app). */
  maxStrokes: 200,
  /**
   * Most brush points (x, y pairs) on one keyframe's target, all its strokes together: each costs a
   * few cells' work when the target is drawn, and the points travel in every link and file (the app
   * keeps a point per half brush radius, so a stroke across the square is about 50).
   */
  maxStrokePoints: 5000,
  /** Smallest and largest brush radius in m (the unit square's side is 1 m). */
  minBrushRadius: 0.002,
  maxBrushRadius: 0.5,
  /** Largest |offset| in m of a brush point from its keyframe's position. */
  maxStrokeOffset: 2,
} as const;
