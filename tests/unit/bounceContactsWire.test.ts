/**
 * The bouncing ball at N = 100,000 (the hostile user's repro: it settles on the floor and the ledge
 * into thousands of contacts): a frame carries at most WIRE_CONTACTS of them, evenly spread, with the
 * totals, and thinning keeps only their steps, so the page draws ~2,000 states and 128 markers
 * instead of 24,335 states and a marker per contact. decimateContacts itself on small lists.
 */
import { describe, expect, test } from 'vitest';
import { parseScenario } from '../../src/core/index.ts';
import type { Contact } from '../../src/core/index.ts';
import { WIRE_CONTACTS, decimateContacts } from '../../src/core/thin.ts';
import { bounceSummary } from '../../src/ui/views/surfaces.ts';
import { readWorkerMessage } from '../../src/ui/workerMessages.ts';
import type { Frame, FromWorker } from '../../src/worker/protocol.ts';
import { createSolver } from '../../src/worker/solver.ts';

const REPRO = {
  version: 2,
  system: 'bounce',
  steps: 100000,
  dt: 0.05,
  params: { ledge: 'on', ledgeHeight: 1.5, ledgeLeft: 8, ledgeWidth: 6 },
  start: { position: [0, 4], velocity: [4, 0] },
  keyframes: [{ step: 100000, position: [11, 1.9], velocity: null, weight: 1 }],
  optimizer: { method: 'gauss-newton', stepSize: 0.01, momentum: 0.9, maxIterations: 200 },
  gradient: 'auto',
};

const contact = (step: number, capped = false): Contact => ({
  step,
  fraction: 0.5,
  body: 0,
  surface: 'floor',
  x: step,
  y: 0,
  ...(capped ? { capped: true as const } : {}),
});

describe('decimateContacts', () => {
  test('all of a short list; of a long one the first and last, evenly spread, capped ones first', () => {
    const few = [1, 2, 3].map((s) => contact(s));
    expect(decimateContacts(few, 4)).toEqual({ contacts: few, totals: null });
    const many = Array.from({ length: 1001 }, (_, i) => contact(i, i === 500 || i === 501));
    const d = decimateContacts(many, 11);
    expect(d.totals).toEqual({ count: 1001, capped: 2 });
    // 11 at most (a spread pick may fall on a capped one).
    expect(d.contacts.length).toBeLessThanOrEqual(11);
    expect(d.contacts.length).toBeGreaterThanOrEqual(10);
    const steps = d.contacts.map((c) => c.step);
    expect(steps).toEqual([...steps].sort((a, b) => a - b)); // in step order
    expect(steps).toContain(0);
    expect(steps).toContain(500); // the capped ones
    expect(steps).toContain(501);
    expect(steps[0]).toBe(0);
  });
});

describe('the bouncing ball at N = 100,000', () => {
  test('a frame carries at most 128 contacts with the totals, and about 2,000 states', () => {
    const parsed = parseScenario(REPRO);
    if (!parsed.ok) throw new Error(JSON.stringify(parsed.errors));
    let t = 0;
    const messages: FromWorker[] = [];
    const solver = createSolver(
      { postMessage: (m: FromWorker) => void messages.push(m) },
      // No stability estimate (41 passes of 100,000 steps, not what is tested here).
      { now: () => (t += 0.01), schedule: () => () => {}, settings: { stabilityMaxStates: 0 } },
    );
    solver.handle({
      type: 'configure',
      runId: 1,
      scenario: parsed.scenario,
      warmStart: null,
      playing: false,
      speed: 'max',
      sensitivities: null,
    });
    const frame = messages.find((m): m is Frame => m.type === 'frame')!;
    expect(frame.contactTotals).toBeDefined();
    const total = frame.contactTotals!.count;
    expect(total).toBeGreaterThan(1000); // the ball settles into thousands
    expect(frame.contacts.length).toBe(WIRE_CONTACTS);
    // Thinning: ~2,048 states by min/max, plus each carried contact's step and the next.
    expect(frame.trajectorySteps!.length).toBeLessThanOrEqual(2048 + 2 * WIRE_CONTACTS + 4);
    expect(readWorkerMessage(frame)).toEqual({ ok: true, message: frame });
    expect(bounceSummary(frame.contacts, frame.contactTotals)).toContain(
      `${total.toLocaleString('en-US')} (`,
    );
    expect(bounceSummary(frame.contacts, frame.contactTotals)).toContain('128 of them marked');
    solver.dispose();
  });
});
