// The lecture tour's format (src/ui/tour/tourFormat.ts, docs/tour.md): the default tour is valid and
// follows the lecture's order, a teacher's tour with mistakes gets one message per mistake naming the
// stop and the field, and the positions a clicker walks expand a stepping stop into one per iteration.
import { describe, expect, it } from 'vitest';
import { PRESETS } from '../../src/core/index.ts';
import { LECTURE_TOUR } from '../../src/ui/tour/lectureTour.ts';
import { parseTour, positionFromParam, tourPositions } from '../../src/ui/tour/tourFormat.ts';

const IDS = PRESETS.map((p) => p.id);

function stop(extra: Record<string, unknown> = {}): Record<string, unknown> {
  return {
    id: 'a',
    title: 'A',
    preset: 'lecture',
    views: 'table',
    run: { iteration: 0 },
    say: 'Something for the room.',
    ...extra,
  };
}

describe('the default lecture tour', () => {
  const parsed = parseTour(LECTURE_TOUR, IDS);

  it('is valid', () => {
    expect(parsed.ok ? [] : parsed.errors).toEqual([]);
  });

  it('follows the lecture: the five lesson steps, the table rows 1–6, then the figures and systems', () => {
    if (!parsed.ok) throw new Error('invalid');
    const stops = parsed.tour.stops;
    const lessons = stops.filter((s) => s.views === 'lesson').map((s) => s.lesson);
    expect(lessons).toEqual([1, 2, 3, 4, 4, 5, 5]);
    const ids = stops.map((s) => s.id);
    const order = [
      'discretize',
      'table',
      'trajectories',
      'landscape',
      'diverges',
      'god-forces',
      'compromise',
      'bounce',
      'lab',
      'rope',
    ];
    expect(order.map((id) => ids.indexOf(id))).toEqual(
      [...order.map((id) => ids.indexOf(id))].sort((a, b) => a - b),
    );
    expect(order.every((id) => ids.includes(id))).toBe(true);
    const table = stops.find((s) => s.id === 'table')!;
    expect(table.run).toEqual({ kind: 'steps', from: 0, to: 5 });
    expect(stops.find((s) => s.id === 'diverges')!.preset).toBe('unstable');
    expect(stops.find((s) => s.id === 'lab')!.views).toBe('lab');
    expect(stops.find((s) => s.id === 'rope')!.facts).toBe('gradient-cost');
    // The landscape's sentence says the limit the lecture writes.
    expect(stops.find((s) => s.id === 'landscape')!.say).toContain('1/81');
  });

  it('has one position per stop and one per table row', () => {
    if (!parsed.ok) throw new Error('invalid');
    const positions = tourPositions(parsed.tour);
    expect(positions.length).toBe(parsed.tour.stops.length + 5);
    const table = parsed.tour.stops.findIndex((s) => s.id === 'table');
    expect(positions.filter((p) => p.stop === table).map((p) => p.iteration)).toEqual([0, 1, 2, 3, 4, 5]);
  });
});

describe('parseTour', () => {
  it('reads a minimal tour and fills the optional fields', () => {
    const r = parseTour({ title: 'Mine', stops: [stop()] }, IDS);
    expect(r).toEqual({
      ok: true,
      tour: {
        title: 'Mine',
        stops: [
          {
            id: 'a',
            title: 'A',
            preset: 'lecture',
            views: 'table',
            lesson: null,
            lessonPart: null,
            run: { kind: 'iteration', iteration: 0 },
            say: 'Something for the room.',
            facts: null,
          },
        ],
      },
    });
  });

  it('names the stop and the field of every mistake', () => {
    const r = parseTour(
      {
        title: '',
        stops: [
          stop({ preset: 'nope' }),
          stop({ id: 'a', views: 'everything', lesson: 7 }),
          stop({ id: 'c', run: { steps: [5, 2] }, lessonPart: 2 }),
          stop({ id: 'd', run: { play: true, speed: -1 }, colour: 'red' }),
          stop({ id: 'e', say: 'x'.repeat(400) }),
        ],
      },
      IDS,
    );
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.errors).toEqual([
      'title must be a non-empty text',
      expect.stringMatching(/^stop 1 \(a\): preset must be one of lecture, /),
      'stop 2 (a): id is used by an earlier stop',
      expect.stringMatching(/^stop 2 \(a\): views must be one of lesson, table/),
      'stop 2 (a): lesson must be a whole number 1–5 or null',
      'stop 3 (c): lessonPart needs a lesson step',
      'stop 3 (c): run steps must be [from, to], whole numbers 0 ≤ from ≤ to ≤ 200',
      expect.stringMatching(/^stop 4 \(d\): colour is not a stop field/),
      "stop 4 (d): run speed must be iterations a second (0 < speed ≤ 1000) or 'max'",
      'stop 5 (e): say is 400 characters; at most 260 fit the caption',
    ]);
  });

  it('refuses what is not a tour', () => {
    expect(parseTour(null, IDS)).toEqual({
      ok: false,
      errors: ['a tour must be an object { title, stops }'],
    });
    expect(parseTour({ title: 'x', stops: [] }, IDS)).toEqual({
      ok: false,
      errors: ['stops must be a non-empty list'],
    });
    const r = parseTour({ title: 'x', stops: [stop({ run: { iteration: 1, play: true } })] }, IDS);
    expect(r.ok ? [] : r.errors).toEqual([
      "stop 1 (a): run must be { iteration: n }, { steps: [from, to] } or { play: true } (optionally { play: true, speed: it/s | 'max' })",
    ]);
  });
});

describe('positionFromParam', () => {
  it('reads the link’s 1-based stop, clamped; anything else is the first', () => {
    expect(positionFromParam('3', 10)).toBe(2);
    expect(positionFromParam('99', 10)).toBe(9);
    expect(positionFromParam('0', 10)).toBe(0);
    expect(positionFromParam(null, 10)).toBe(0);
    expect(positionFromParam('two', 10)).toBe(0);
    expect(positionFromParam('2.5', 10)).toBe(0);
  });
});
