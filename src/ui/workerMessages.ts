/**
 * The page's one check of what it reads from the solver worker: the shape of every message
 * (protocol.ts's FromWorker), as the worker validates `configure`. The worker is our own code, but
 * a bug there (or a fault injected by a test) must never become an exception somewhere in a view:
 * a message that fails this check is a worker fault (the controller shows the banner and restarts
 * the worker), and what passes is safe to read as its type says.
 *
 * What is checked: the type tag, every field the page reads with its kind (number, string, boolean,
 * typed array, list, object or null), and the lengths that views index by (a frame's gradient as
 * long as its controls, a thinned frame's indices as long as both, a trajectory a whole number of
 * states, the thinned steps one per state). Values are not judged (the worker sends the overflow
 * sentinel for non-finite numbers, and the views show it). The cost is a few dozen property reads
 * per message, independent of N: buffers are checked by their kind and length, never entry by entry.
 */
import type { FromWorker } from '../worker/protocol.ts';

export type ReadResult = { ok: true; message: FromWorker } | { ok: false; problem: string };

type Rec = Record<string, unknown>;

const isRecord = (v: unknown): v is Rec => typeof v === 'object' && v !== null && !Array.isArray(v);

/** Collects the first problem found; every check returns whether the value passed. */
class Reader {
  problem: string | null = null;

  fail(what: string): false {
    this.problem ??= what;
    return false;
  }

  number(o: Rec, key: string, where: string): boolean {
    return typeof o[key] === 'number' || this.fail(`${where}.${key} is not a number`);
  }

  numberOrNull(o: Rec, key: string, where: string): boolean {
    return (
      o[key] === null || typeof o[key] === 'number' || this.fail(`${where}.${key} is not a number or null`)
    );
  }

  string(o: Rec, key: string, where: string): boolean {
    return typeof o[key] === 'string' || this.fail(`${where}.${key} is not a string`);
  }

  stringOrNull(o: Rec, key: string, where: string): boolean {
    return (
      o[key] === null || typeof o[key] === 'string' || this.fail(`${where}.${key} is not a string or null`)
    );
  }

  boolean(o: Rec, key: string, where: string): boolean {
    return typeof o[key] === 'boolean' || this.fail(`${where}.${key} is not true or false`);
  }

  float64(o: Rec, key: string, where: string): boolean {
    return o[key] instanceof Float64Array || this.fail(`${where}.${key} is not a Float64Array`);
  }

  int32(o: Rec, key: string, where: string): boolean {
    return o[key] instanceof Int32Array || this.fail(`${where}.${key} is not an Int32Array`);
  }

  record(o: Rec, key: string, where: string): boolean {
    return isRecord(o[key]) || this.fail(`${where}.${key} is not an object`);
  }

  /** A list whose every entry passes `entry` (checked up to the first failure). */
  list(o: Rec, key: string, where: string, entry: (e: Rec, at: string) => boolean): boolean {
    const v = o[key];
    if (!Array.isArray(v)) return this.fail(`${where}.${key} is not a list`);
    for (let i = 0; i < v.length; i++) {
      const e: unknown = v[i];
      const at = `${where}.${key}[${i}]`;
      if (!isRecord(e)) return this.fail(`${at} is not an object`);
      if (!entry(e, at)) return false;
    }
    return true;
  }

  optional(o: Rec, key: string, check: () => boolean): boolean {
    return o[key] === undefined || check();
  }
}

/** The fields of an iterate shared by a frame and a recalled iterate (protocol.ts). */
function iterateFields(r: Reader, o: Rec, where: string): boolean {
  if (!(
    r.float64(o, 'controls', where) &&
    r.float64(o, 'trajectory', where) &&
    r.float64(o, 'gradient', where) &&
    r.number(o, 'objective', where) &&
    r.number(o, 'gradientNorm', where) &&
    r.record(o, 'layout', where) &&
    r.list(o, 'contacts', where, (c, at) => r.number(c, 'step', at) && r.number(c, 'body', at)) &&
    r.optional(
      o,
      'contactTotals',
      () =>
        r.record(o, 'contactTotals', where) &&
        r.number(o.contactTotals as Rec, 'count', `${where}.contactTotals`) &&
        r.number(o.contactTotals as Rec, 'capped', `${where}.contactTotals`),
    ) &&
    r.list(o, 'keyframes', where, (k, at) => r.number(k, 'positionError', at) && r.number(k, 'term', at)) &&
    r.optional(o, 'trajectorySteps', () => r.int32(o, 'trajectorySteps', where)) &&
    (o.sensitivities === null ||
      (r.record(o, 'sensitivities', where) &&
        r.record(o.sensitivities as Rec, 'window', `${where}.sensitivities`) &&
        r.float64(o.sensitivities as Rec, 'values', `${where}.sensitivities`)))
  ))
    return false;
  // A field's cells: side² bytes per step carried (the rest of it the field view reads as it can).
  const f = o.field as Rec | undefined;
  if (
    f &&
    !(
      f.cells instanceof Uint8Array &&
      f.steps instanceof Int32Array &&
      f.arrows instanceof Float64Array &&
      f.cells.length === f.steps.length * (f.side as number) ** 2
    )
  )
    return r.fail(`${where}.field is malformed`);
  const layout = o.layout as Rec;
  if (!(r.number(layout, 'nx', `${where}.layout`) && r.list(layout, 'bodies', `${where}.layout`, () => true)))
    return false;
  const nx = layout.nx as number;
  if (!(Number.isInteger(nx) && nx > 0)) return r.fail(`${where}.layout.nx is not a positive whole number`);
  const bodies = layout.bodies as Rec[];
  for (let b = 0; b < bodies.length; b++) {
    const at = `${where}.layout.bodies[${b}]`;
    if (!(r.number(bodies[b]!, 'x', at) && r.number(bodies[b]!, 'y', at))) return false;
  }
  const trajectory = o.trajectory as Float64Array;
  if (trajectory.length % nx !== 0)
    return r.fail(`${where}.trajectory holds ${trajectory.length} numbers, not whole states of ${nx}`);
  const steps = o.trajectorySteps as Int32Array | undefined;
  if (steps && steps.length !== trajectory.length / nx)
    return r.fail(`${where}.trajectorySteps has ${steps.length} steps for ${trajectory.length / nx} states`);
  if ((o.gradient as Float64Array).length !== (o.controls as Float64Array).length)
    return r.fail(`${where}.gradient and ${where}.controls differ in length`);
  return true;
}

function readFrame(r: Reader, m: Rec): boolean {
  const w = 'frame';
  if (!(
    r.number(m, 'runId', w) &&
    r.number(m, 'frameId', w) &&
    r.number(m, 'iteration', w) &&
    iterateFields(r, m, w) &&
    r.float64(m, 'historyIterations', w) &&
    r.float64(m, 'historyObjective', w) &&
    r.float64(m, 'historyGradientNorm', w) &&
    r.stringOrNull(m, 'stop', w) &&
    r.string(m, 'stopDetail', w) &&
    r.stringOrNull(m, 'compromise', w) &&
    r.boolean(m, 'playing', w) &&
    r.string(m, 'gradientMethod', w) &&
    r.number(m, 'evaluationMs', w) &&
    r.list(
      m,
      'gradientChecks',
      w,
      (c, at) => r.string(c, 'method', at) && r.number(c, 'maxRelativeDifference', at),
    ) &&
    r.string(m, 'checkCase', w) &&
    r.numberOrNull(m, 'stabilityLimit', w) &&
    r.number(m, 'stabilityNumber', w) &&
    r.string(m, 'stabilityLabel', w) &&
    r.number(m, 'iterationsPerSecond', w) &&
    r.number(m, 'recallFrom', w) &&
    r.optional(m, 'lesson', () => m.lesson === null || r.record(m, 'lesson', w)) &&
    r.optional(
      m,
      'predicted',
      () =>
        m.predicted === null ||
        (r.record(m, 'predicted', w) && r.float64(m.predicted as Rec, 'trajectory', `${w}.predicted`)),
    ) &&
    r.optional(m, 'iterationArcs', () =>
      r.list(m, 'iterationArcs', w, (a, at) => r.number(a, 'iteration', at) && r.float64(a, 'positions', at)),
    )
  ))
    return false;
  const h = (m.historyIterations as Float64Array).length;
  if (
    (m.historyObjective as Float64Array).length !== h ||
    (m.historyGradientNorm as Float64Array).length !== h
  )
    return r.fail('frame history arrays differ in length');
  if (m.thinnedControls === undefined) return true;
  if (!r.record(m, 'thinnedControls', w)) return false;
  const t = m.thinnedControls as Rec;
  const at = `${w}.thinnedControls`;
  if (!(r.int32(t, 'indices', at) && r.number(t, 'count', at) && r.number(t, 'gradientMaxAbs', at)))
    return false;
  if ((t.indices as Int32Array).length !== (m.controls as Float64Array).length)
    return r.fail('frame.thinnedControls.indices and frame.controls differ in length');
  return true;
}

function readRecalled(r: Reader, m: Rec): boolean {
  const w = 'recalled';
  return (
    r.number(m, 'runId', w) &&
    r.number(m, 'requestId', w) &&
    r.number(m, 'iteration', w) &&
    r.number(m, 'recallFrom', w) &&
    (m.iterate === null ||
      (r.record(m, 'iterate', w) &&
        iterateFields(r, m.iterate as Rec, `${w}.iterate`) &&
        ((m.iterate as Rec).lesson === null || r.record(m.iterate as Rec, 'lesson', `${w}.iterate`))))
  );
}

function readLandscape(r: Reader, m: Rec): boolean {
  const w = 'landscape';
  return (
    r.number(m, 'runId', w) &&
    r.string(m, 'mode', w) &&
    r.string(m, 'note', w) &&
    r.number(m, 'iteration', w) &&
    (Array.isArray(m.axes) && m.axes.length === 2 ? true : r.fail('landscape.axes is not a pair')) &&
    ['a0', 'a1', 'b0', 'b1', 'side', 'pathFrom', 'gridSteps', 'computeMs'].every((k) => r.number(m, k, w)) &&
    ['logPhi', 'levels', 'lineXY', 'path'].every((k) => r.float64(m, k, w)) &&
    ['lineStarts', 'lineLevel'].every((k) => r.int32(m, k, w)) &&
    (m.hessian === null || r.record(m, 'hessian', w)) &&
    r.numberOrNull(m, 'stabilityLimit', w) &&
    (m.plane === null ||
      (r.record(m, 'plane', w) &&
        ['origin', 'd1', 'd2'].every((k) => r.float64(m.plane as Rec, k, `${w}.plane`))))
  );
}

function readSlice(r: Reader, m: Rec): boolean {
  const w = 'sliceResult';
  return (
    ['runId', 'requestId', 'iteration', 'controlIndex', 'phi0', 'gradientNorm', 'slope0', 'sBottom'].every(
      (k) => r.number(m, k, w),
    ) &&
    ['halfWidth', 'tolerance', 'modelSteps', 'computeMs'].every((k) => r.number(m, k, w)) &&
    ['directionUsed', 'controlName', 'note'].every((k) => r.string(m, k, w)) &&
    r.record(m, 'direction', w) &&
    ['s', 'phi', 'adjointSlope', 'forwardSlope', 'fdSlope', 'fdStep'].every((k) => r.float64(m, k, w)) &&
    r.int32(m, 'contacts', w) &&
    (m.stencilCrossesChange instanceof Uint8Array ||
      r.fail('sliceResult.stencilCrossesChange is not a Uint8Array')) &&
    r.list(m, 'changes', w, (c, at) => r.number(c, 'sLeft', at) && r.number(c, 'sRight', at)) &&
    r.boolean(m, 'changesTruncated', w) &&
    r.boolean(m, 'hasContacts', w) &&
    r.boolean(m, 'naiveContacts', w) &&
    (m.referencePhi === null || r.float64(m, 'referencePhi', w)) &&
    r.record(m, 'summary', w) &&
    r.list(m.summary as Rec, 'changes', `${w}.summary`, () => true)
  );
}

/** Checks one message from the worker; `ok` with it typed, or the first problem found, in words. */
export function readWorkerMessage(data: unknown): ReadResult {
  if (!isRecord(data))
    return { ok: false, problem: `the message is ${data === null ? 'null' : typeof data}` };
  const r = new Reader();
  let ok: boolean;
  switch (data.type) {
    case 'frame':
      ok = readFrame(r, data);
      break;
    case 'checkpoint':
      ok =
        r.number(data, 'runId', 'checkpoint') &&
        r.number(data, 'iteration', 'checkpoint') &&
        r.number(data, 'objective', 'checkpoint') &&
        r.float64(data, 'controls', 'checkpoint');
      break;
    case 'progress':
      ok =
        r.number(data, 'runId', 'progress') &&
        r.number(data, 'busyMs', 'progress') &&
        r.number(data, 'evaluationMs', 'progress');
      break;
    case 'recalled':
      ok = readRecalled(r, data);
      break;
    case 'landscape':
      ok = readLandscape(r, data);
      break;
    case 'sliceResult':
      ok = readSlice(r, data);
      break;
    case 'invalid':
      ok =
        r.number(data, 'runId', 'invalid') &&
        r.list(data, 'errors', 'invalid', (e, at) => r.string(e, 'field', at) && r.string(e, 'message', at));
      break;
    case 'error':
      ok = r.number(data, 'runId', 'error') && r.string(data, 'message', 'error');
      break;
    default:
      ok = r.fail(
        typeof data.type === 'string'
          ? `unknown message type ${JSON.stringify(data.type.slice(0, 40))}`
          : 'the message has no type',
      );
  }
  return ok
    ? { ok: true, message: data as unknown as FromWorker }
    : { ok: false, problem: r.problem ?? 'malformed' };
}
