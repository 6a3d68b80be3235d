/**
 * The smoke's check of a keyframe's brush strokes (System.strokesProblem): their shape and the
 * brush's limits (BRUSH_LIMITS, part of LIMITS), each refused with one message naming the stroke.
 */
import { BRUSH_LIMITS } from '../../brushLimits.ts';
import { clipText, describeValue } from '../../params.ts';

const bad = (path: string, message: string): { path: string; message: string } => ({ path, message });
const isRecord = (v: unknown): v is Record<string, unknown> =>
  typeof v === 'object' && v !== null && !Array.isArray(v);

/**
 * Checks a keyframe's brush strokes (Keyframe.strokes) against LIMITS: a list of at most maxStrokes
 * {mode, radius, points}, points an even-length list of finite offsets, maxStrokePoints in all.
 * Stops at the first bad stroke (a hostile file gets one message, not thousands). The path is
 * below the keyframe's `strokes` ('' or e.g. '[2].radius').
 */
export function strokesProblem(v: unknown): { path: string; message: string } | null {
  if (!Array.isArray(v)) return bad('', `must be a list of brush strokes, got ${describeValue(v)}`);
  if (v.length > BRUSH_LIMITS.maxStrokes)
    return bad(
      '',
      `may hold at most ${BRUSH_LIMITS.maxStrokes} brush strokes, got ${v.length.toLocaleString('en-US')}`,
    );
  let points = 0;
  for (let i = 0; i < v.length; i++) {
    const s: unknown = v[i];
    const f = `[${i}]`;
    if (!isRecord(s)) return bad(f, `must be an object {mode, radius, points}, got ${describeValue(s)}`);
    for (const key of Object.keys(s))
      if (!['mode', 'radius', 'points'].includes(key))
        return bad(`${f}.${clipText(key)}`, 'is not a brush stroke field (known: mode, radius, points)');
    if (s.mode !== 'paint' && s.mode !== 'erase')
      return bad(`${f}.mode`, `must be paint or erase, got ${describeValue(s.mode)}`);
    const r = s.radius;
    if (
      typeof r !== 'number' ||
      !Number.isFinite(r) ||
      r < BRUSH_LIMITS.minBrushRadius ||
      r > BRUSH_LIMITS.maxBrushRadius
    )
      return bad(
        `${f}.radius`,
        `must be a brush radius from ${BRUSH_LIMITS.minBrushRadius} to ${BRUSH_LIMITS.maxBrushRadius} m, got ${describeValue(r)}`,
      );
    const p = s.points;
    if (!Array.isArray(p) || p.length < 2 || p.length % 2 !== 0)
      return bad(
        `${f}.points`,
        `must be a list of offsets [dx, dy, …] (at least one pair), got ${describeValue(p)}`,
      );
    points += p.length / 2;
    if (points > BRUSH_LIMITS.maxStrokePoints)
      return bad(
        `${f}.points`,
        `make more than ${BRUSH_LIMITS.maxStrokePoints.toLocaleString('en-US')} brush points on one target; fewer or shorter strokes`,
      );
    for (let q = 0; q < p.length; q++) {
      const x: unknown = p[q];
      if (typeof x !== 'number' || !Number.isFinite(x) || Math.abs(x) > BRUSH_LIMITS.maxStrokeOffset)
        return bad(
          `${f}.points[${q}]`,
          `must be an offset from the target's position of at most ${BRUSH_LIMITS.maxStrokeOffset} m, got ${describeValue(x)}`,
        );
    }
  }
  return null;
}
