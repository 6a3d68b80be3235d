/**
 * What a press on the main chart grabs (src/ui/chainHit.ts) and the particle of a keyframe
 * (src/ui/keyframeBodies.ts, the keyframe panel's particle field in objectiveEditing.ts), with exact
 * numbers: a 3-particle chain on a plot of 50 px per metre, distances of 3-4-5 triangles, ties, the hit
 * radius's edge, thinned frames, and the whip preset's 16 particles.
 */
import { describe, expect, test } from 'vitest';
import { lectureScenario, presetById } from '../../src/core/index.ts';
import { chainStates } from '../../src/ui/bodyChain.ts';
import { nearestArcPoint, nearestChainParticle, pressTarget } from '../../src/ui/chainHit.ts';
import type { HitFrame } from '../../src/ui/chainHit.ts';
import { bodyInfoOf, bodyOfKeyframe, parseParticle, particleLabel } from '../../src/ui/keyframeBodies.ts';
import { checkObjectives, objectiveTextsOf, withKeyframe } from '../../src/ui/objectiveEditing.ts';
import type { PlotGeometry } from '../../src/ui/plotlyAxes.ts';
import type { StateLayout } from '../../src/worker/protocol.ts';

// x from 0 to 10 m over 500 px from px 50, y from 0 to 5 m over 250 px from py 20: 50 px per metre,
// so (x, y) m is at px = 50 + 50 x, py = 20 + 50 (5 - y).
const G: PlotGeometry = { x0: 0, x1: 10, y0: 0, y1: 5, left: 50, top: 20, width: 500, height: 250 };

const LAYOUT: StateLayout = {
  nx: 12,
  bodies: [0, 1, 2].map((j) => ({
    name: `particle ${j + 1}`,
    x: 4 * j,
    y: 4 * j + 1,
    vx: 4 * j + 2,
    vy: 4 * j + 3,
  })),
};

/** Three states; in state i particle j is at (j + 1, i + 1) m (a horizontal chain one metre higher each step). */
function frame(steps?: number[]): HitFrame {
  const trajectory = new Float64Array(36);
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 3; j++) {
      trajectory[12 * i + 4 * j] = j + 1;
      trajectory[12 * i + 4 * j + 1] = i + 1;
    }
  return { trajectory, layout: LAYOUT, ...(steps ? { trajectorySteps: Int32Array.from(steps) } : {}) };
}

describe('nearestChainParticle', () => {
  test('the particle nearest the pixel on the drawn chains, with its distance in px', () => {
    // Particle 2 at step 1 is (2, 2) m = (150, 170) px; the press 3 px right and 4 px down is 5 px off.
    expect(nearestChainParticle(frame(), [1], G, 153, 174, 14)).toEqual({
      body: 1,
      step: 1,
      distancePx: 5,
      kind: 'chain',
      x: 2,
      y: 2,
    });
    // Only the states drawn count: with the ghosts 0 and 2 alone, state 0's (2, 1) m = (150, 220) px
    // is sqrt(3² + 46²) = 46.098 px away, state 2's (150, 120) px sqrt(3² + 54²) = 54.083 px.
    expect(nearestChainParticle(frame(), [0, 2], G, 153, 174, 14)).toBeNull();
    const far = nearestChainParticle(frame(), [0, 2], G, 153, 174, 50)!;
    expect([far.body, far.step]).toEqual([1, 0]);
    expect(far.distancePx).toBeCloseTo(Math.sqrt(2125), 12);
  });

  test('the hit radius is inclusive; presses outside the plot area and one-body layouts grab nothing', () => {
    expect(nearestChainParticle(frame(), [1], G, 150, 184, 14)?.distancePx).toBe(14);
    expect(nearestChainParticle(frame(), [1], G, 150, 184.01, 14)).toBeNull();
    // (1, 1) m is at (100, 220) px; px 49 is left of the plot area (it starts at 50).
    expect(nearestChainParticle(frame(), [0], G, 49, 220, 100)).toBeNull();
    const one: HitFrame = {
      trajectory: new Float64Array([1, 1, 0, 0]),
      layout: { nx: 4, bodies: [LAYOUT.bodies[0]!] },
    };
    expect(nearestChainParticle(one, [0], G, 100, 220, 14)).toBeNull();
    // States outside the frame are skipped, not read past its end.
    expect(nearestChainParticle(frame(), [3, -1, 0.5], G, 150, 170, 14)).toBeNull();
  });

  test('a thinned frame reports the state’s own timestep; undrawable points are never hit', () => {
    expect(nearestChainParticle(frame([0, 40, 80]), [1], G, 150, 170, 14)?.step).toBe(40);
    const f = frame();
    f.trajectory[12 + 4] = NaN; // particle 2 at state 1
    const hit = nearestChainParticle(f, [1], G, 150, 170, 60)!;
    expect([hit.body, hit.distancePx]).toEqual([0, 50]); // particle 1, (1, 2) m = (100, 170) px
  });
});

describe('pressTarget: the nearer of the arc and the chains', () => {
  test('ties: the lower body among particles, the arc over a particle', () => {
    // (175, 170) px is 25 px from both (2, 2) m and (3, 2) m at step 1.
    const chain = nearestChainParticle(frame(), [1], G, 175, 170, 30)!;
    expect([chain.body, chain.distancePx]).toEqual([1, 25]);
    // The arc of particle 3 (every step) passes there too, at 25 px: the arc wins the tie.
    expect(pressTarget(frame(), [2], [1], G, 175, 170, 30)).toEqual({
      body: 2,
      step: 1,
      distancePx: 25,
      kind: 'arc',
      x: 3,
      y: 2,
    });
    // One px nearer particle 2: the chain's particle wins.
    expect(pressTarget(frame(), [2], [1], G, 174, 170, 30)).toMatchObject({
      body: 1,
      step: 1,
      kind: 'chain',
    });
    // Without a chain in reach, the arc's point: particle 3's arc at step 2, (200, 120) px, 10 px off.
    expect(nearestArcPoint(frame(), [2], G, 206, 112, 14)).toMatchObject({
      body: 2,
      step: 2,
      distancePx: 10,
    });
    expect(pressTarget(frame(), [2], [0], G, 206, 112, 14)).toMatchObject({ body: 2, step: 2, kind: 'arc' });
    expect(pressTarget(frame(), [2], [0], G, 300, 112, 14)).toBeNull();
  });
});

describe('chainStates and the particle of a keyframe', () => {
  test('the drawn chains of the whip: the slider’s step 120 and ghosts at 0, 30, 60, 90', () => {
    const s = presetById('rope-whip')!.scenario();
    const layout: StateLayout = { nx: 66, bodies: [] };
    const traj = new Float64Array(66 * 121);
    expect(chainStates(traj, layout, s, null)).toEqual({ shown: 120, ghosts: [0, 30, 60, 90] });
    expect(chainStates(traj, layout, s, 30)).toEqual({ shown: 30, ghosts: [0, 60, 90, 120] });
    expect(chainStates(traj, layout, s, 500)).toEqual({ shown: 120, ghosts: [0, 30, 60, 90] });
  });

  test('the whip’s 16 particles, named from 1; the point mass has one body', () => {
    const s = presetById('rope-whip')!.scenario();
    const info = bodyInfoOf(s);
    expect([info.count, info.defaultBody, info.names[0], info.names[15]]).toEqual([16, 15, 'hand', 'tip']);
    expect(particleLabel(info, 7)).toBe('particle 8 of 16');
    expect(particleLabel(info, 15)).toBe('particle 16 of 16 (tip)');
    expect(particleLabel(info, 0)).toBe('particle 1 of 16 (hand)');
    expect(bodyOfKeyframe(s, { body: 7 })).toBe(7);
    expect(bodyOfKeyframe(s, {})).toBe(15); // the model's default: the tip
    expect(bodyInfoOf(lectureScenario()).count).toBe(1);
    expect(parseParticle(' 8 ', info)).toEqual({ body: 7 });
    expect(parseParticle('16', info)).toEqual({ body: 15 });
    for (const bad of ['0', '17', '2.5', 'x', '-1'])
      expect(parseParticle(bad, info)).toEqual({
        message: `Must be a whole particle number from 1 to 16 (1 is the hand, 16 the tip), got “${bad}”.`,
      });
    expect(parseParticle('', info)).toEqual({
      message: 'Enter a whole particle number from 1 to 16 (1 is the hand, 16 the tip).',
    });
  });

  test('the panel’s particle field: 8 puts the keyframe on body 7; 17 is named and the last good body kept', () => {
    const s = withKeyframe(presetById('rope-whip')!.scenario(), 60, 0.5, 1, 15);
    const texts = objectiveTextsOf(s);
    expect(texts.keyframes.map((r) => r.body)).toEqual(['16', '16']);
    texts.keyframes[1]!.body = '8';
    const good = checkObjectives(s, s.controls, texts);
    expect(good.errors).toEqual({});
    expect(good.scenario!.keyframes[1]).toEqual({
      step: 60,
      position: [0.5, 1],
      velocity: null,
      weight: 1,
      body: 7,
    });
    texts.keyframes[1]!.body = '17';
    texts.keyframes[1]!.step = '30';
    const bad = checkObjectives(s, s.controls, texts);
    expect(bad.errors).toEqual({
      'kf-1-body': 'Must be a whole particle number from 1 to 16 (1 is the hand, 16 the tip), got “17”.',
    });
    // The step typed beside it still applies; the particle stays the last good one.
    expect(bad.scenario!.keyframes[1]).toMatchObject({ step: 30, body: 15 });
    // The point mass has no particle field: its keyframes name no body.
    const lecture = withKeyframe(lectureScenario(), 5, 8, 20);
    expect(lecture.keyframes[1]!.body).toBeUndefined();
    const lt = objectiveTextsOf(lecture);
    lt.keyframes[1]!.body = 'anything';
    expect(checkObjectives(lecture, lecture.controls, lt).errors).toEqual({});
  });
});
