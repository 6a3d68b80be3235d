// Long-task attribution: what each main-thread task over 50 ms was made of. Runs the built app in
// Chromium under a performance trace (the DevTools timeline's categories, the garbage collector's and
// the V8 sampling profiler's) and prints, for every task over LONGTASK_MS (default 50) in the window:
// its wall and CPU time, its cause (the deepest function of the app's own code on the stack for at
// least half of its samples: a view's draw, a worker message's handler), the trace events inside it
// (the animation frame's callback, style and layout, paint, garbage collection), and the functions
// on the stack (inclusive) and running (self) in it; then the tasks counted by cause. Figures only,
// nothing asserted. `npx tsx bench/ui-longtasks.bench.ts` after a build; for readable names build
// unminified into another folder (`npx vite build --minify false --outDir /tmp/dist-nomin`) and run
// with `PW_DIST=/tmp/dist-nomin`.
// What runs: TRACE_SCENARIO=points (default: the scale bench's N = 100,000 with per-step forces,
// bench/ui-scale.bench.ts part 1, at full speed, no drag), TRACE_SCENARIO=rope (the rope at M = 32,
// N = 1,000) or TRACE_SCENARIO=bounce (the bouncing ball at N = 100,000 with its thousands of
// contacts); TRACE_MS (default 6,000) of tracing after TRACE_WARMUP_MS (default 3,000) of running;
// TRACE_DRAG=1 drags the first target at 100 moves/s meanwhile; LONGTASK_BY=cpu picks the tasks by
// their CPU time (on a loaded machine every task is long by the wall clock); TRACE_FILE=path also
// writes the raw trace (open it in Chromium's DevTools, Performance panel).
import { writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS } from '../playwright.config.ts';
import { findBrowser } from '../scripts/find-browser.ts';
import { startPreview } from '../scripts/preview.ts';
import { bounceAtScaleScenario, pointsAtScaleScenario, ropeScenario } from './scaleScenarios.ts';
import {
  PROBES,
  endWindow,
  fmt,
  grabTarget,
  longTaskText,
  median,
  pointerStorm,
  startWindow,
} from './benchUtil.ts';

const LONG_MS = Number(process.env.LONGTASK_MS ?? 50);
/** LONGTASK_BY=cpu: a task is long by its thread (CPU) time, not its wall time (on a loaded machine). */
const BY_CPU = process.env.LONGTASK_BY === 'cpu';
const TRACE_MS = Number(process.env.TRACE_MS ?? 6000);
const WARMUP_MS = Number(process.env.TRACE_WARMUP_MS ?? 3000);
const WHICH = process.env.TRACE_SCENARIO ?? 'points';
const DRAG = process.env.TRACE_DRAG === '1';

const CATEGORIES = [
  'devtools.timeline',
  'disabled-by-default-devtools.timeline',
  'disabled-by-default-devtools.timeline.frame',
  'toplevel',
  'v8',
  'v8.execute',
  'blink.user_timing',
  'disabled-by-default-v8.gc',
  'disabled-by-default-v8.cpu_profiler',
];

interface TraceEvent {
  name: string;
  cat: string;
  ph: string;
  ts: number;
  dur?: number;
  /** Thread (CPU) time of the event, µs: what the task itself cost, without the time it waited for a core. */
  tdur?: number;
  pid: number;
  tid: number;
  id?: string;
  args?: { name?: string; data?: Record<string, unknown> };
}

interface ProfileNode {
  id: number;
  parent?: number;
  callFrame: { functionName: string; url?: string; lineNumber?: number };
}

/** One sample of the main thread's sampling profiler: when (trace µs) and which node. */
interface Sample {
  ts: number;
  node: number;
}

/** The main thread of the page's renderer: the CrRendererMain thread that ran the most tasks. */
function mainThread(events: TraceEvent[]): { pid: number; tid: number } {
  const mains = events.filter(
    (e) => e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain',
  );
  let best = { pid: 0, tid: 0, n: -1 };
  for (const m of mains) {
    const n = events.filter((e) => e.pid === m.pid && e.tid === m.tid && e.name === 'RunTask').length;
    if (n > best.n) best = { pid: m.pid, tid: m.tid, n };
  }
  return best;
}

/** The sampling profiler's samples and nodes of one thread (Profile / ProfileChunk events). */
function profileOf(
  events: TraceEvent[],
  pid: number,
  tid: number,
): { nodes: Map<number, ProfileNode>; samples: Sample[] } {
  const nodes = new Map<number, ProfileNode>();
  const samples: Sample[] = [];
  const heads = events.filter((e) => e.name === 'Profile' && e.pid === pid && e.tid === tid);
  for (const head of heads) {
    let t = Number((head.args?.data as { startTime?: number } | undefined)?.startTime ?? head.ts);
    for (const c of events) {
      if (c.name !== 'ProfileChunk' || c.pid !== pid || c.id !== head.id) continue;
      const d = c.args?.data as {
        cpuProfile?: { nodes?: ProfileNode[]; samples?: number[] };
        timeDeltas?: number[];
      };
      for (const n of d.cpuProfile?.nodes ?? []) nodes.set(n.id, n);
      const s = d.cpuProfile?.samples ?? [];
      const dt = d.timeDeltas ?? [];
      for (let i = 0; i < s.length; i++) {
        t += dt[i] ?? 0;
        samples.push({ ts: t, node: s[i]! });
      }
    }
  }
  samples.sort((a, b) => a.ts - b.ts);
  return { nodes, samples };
}

const fileOf = (url: string | undefined): string =>
  ((url ?? '').split('/').pop() ?? '').replace(/-[\w-]{8}\.js$/, '.js');

function frameName(n: ProfileNode): string {
  const f = n.callFrame;
  if (!f.url) return f.functionName || '(native)';
  return `${f.functionName || '(anonymous)'} ${fileOf(f.url)}:${(f.lineNumber ?? 0) + 1}`;
}

/** The named events inside a task, by name (and a function call's function), with total ms. */
function eventsInside(task: TraceEvent, events: TraceEvent[]): [string, number, number][] {
  const end = task.ts + task.dur!;
  const by = new Map<string, number>();
  const cpu = new Map<string, number>();
  for (const e of events) {
    if (e === task || e.ph !== 'X' || e.ts < task.ts || e.ts > end || e.dur === undefined) continue;
    if (e.name === 'RunTask' || e.name === 'ThreadControllerImpl::RunTask') continue;
    if (e.dur < 2000) continue; // under 2 ms: not what makes the task long
    const d = (e.args?.data ?? {}) as { functionName?: string; url?: string; type?: string };
    let key = e.name;
    if (e.name === 'FunctionCall') key += ` ${d.functionName || '(anonymous)'} ${fileOf(d.url ?? '')}`;
    if (e.name === 'EventDispatch') key += ` ${d.type ?? ''}`;
    by.set(key, (by.get(key) ?? 0) + e.dur / 1000);
    if (e.tdur !== undefined) cpu.set(key, (cpu.get(key) ?? 0) + e.tdur / 1000);
  }
  return [...by].sort((a, b) => b[1] - a[1]).map(([k, ms]) => [k, ms, cpu.get(k) ?? NaN]);
}

/** Self and inclusive ms per function over the samples in [t0, t1]. */
function samplesInside(
  t0: number,
  t1: number,
  p: { nodes: Map<number, ProfileNode>; samples: Sample[] },
): { self: [string, number][]; inclusive: [string, number][]; cause: string } {
  const self = new Map<string, number>();
  const incl = new Map<string, number>();
  /** Each function's depth on the stack (its deepest), for the cause. */
  const depth = new Map<string, number>();
  let total = 0;
  const idx = p.samples.findIndex((s) => s.ts >= t0);
  if (idx < 0) return { self: [], inclusive: [], cause: '(no samples)' };
  for (let i = idx; i < p.samples.length && p.samples[i]!.ts <= t1; i++) {
    const s = p.samples[i]!;
    const next = p.samples[i + 1];
    const ms = next ? Math.min(next.ts - s.ts, 5000) / 1000 : 0;
    let n = p.nodes.get(s.node);
    if (!n) continue;
    const k = frameName(n);
    self.set(k, (self.get(k) ?? 0) + ms);
    if (k !== '(idle)') total += ms;
    const stack: string[] = [];
    while (n) {
      stack.push(frameName(n));
      n = n.parent !== undefined ? p.nodes.get(n.parent) : undefined;
    }
    const seen = new Set<string>();
    for (let d = 0; d < stack.length; d++) {
      const name = stack[stack.length - 1 - d]!;
      depth.set(name, Math.max(depth.get(name) ?? 0, d));
      if (!seen.has(name)) {
        seen.add(name);
        incl.set(name, (incl.get(name) ?? 0) + ms);
      }
    }
  }
  // The cause: the deepest function of the app's own code (not Plotly's, not a browser built-in) that
  // was on the stack for at least half of the task's busy samples.
  let cause = "(not in the app's code)";
  let causeDepth = -1;
  for (const [name, ms] of incl) {
    if (!name.includes('.js:') || name.includes('plotly') || ms < 0.5 * total) continue;
    const d = depth.get(name) ?? 0;
    if (d > causeDepth) {
      cause = name;
      causeDepth = d;
    }
  }
  const sort = (m: Map<string, number>): [string, number][] => [...m].sort((a, b) => b[1] - a[1]);
  return { self: sort(self), inclusive: sort(incl), cause };
}

/** Profile nodes carry children, not parents, in the trace: fills each node's parent. */
function linkParents(nodes: Map<number, ProfileNode>): void {
  for (const n of nodes.values()) {
    const children = (n as unknown as { children?: number[] }).children ?? [];
    for (const c of children) {
      const child = nodes.get(c);
      if (child) child.parent = n.id;
    }
  }
}

async function main(): Promise<void> {
  const server = await startPreview();
  const browser = await chromium.launch({
    executablePath: findBrowser()?.path ?? '/usr/bin/chromium',
    args: CHROMIUM_ARGS,
  });
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    await page.addInitScript({ content: PROBES });
    const scenario =
      WHICH === 'rope'
        ? { version: 2, ...ropeScenario }
        : WHICH === 'bounce'
          ? bounceAtScaleScenario
          : pointsAtScaleScenario();
    await page.goto(`${server.url}#scenario=${encodeURIComponent(JSON.stringify(scenario))}`);
    await page.getByTestId('target-handle').first().waitFor({ state: 'visible', timeout: 60_000 });
    const slider = page.getByTestId('speed');
    await slider.fill((await slider.getAttribute('max')) ?? '10');
    await page.waitForTimeout(WARMUP_MS); // running before the window, not a wait for a condition
    const load = loadavg()[0]!.toFixed(1);
    await browser.startTracing(page, { categories: CATEGORIES });
    const t0 = await startWindow(page);
    if (DRAG) {
      await pointerStorm(page, await grabTarget(page), 100, TRACE_MS, 120);
      await page.mouse.up();
    } else await page.waitForTimeout(TRACE_MS); // a measuring window
    const w = await endWindow(page, t0);
    const raw = await browser.stopTracing();
    if (process.env.TRACE_FILE) writeFileSync(process.env.TRACE_FILE, raw);
    const events = (JSON.parse(raw.toString()) as { traceEvents: TraceEvent[] }).traceEvents;
    const { pid, tid } = mainThread(events);
    const mine = events.filter((e) => e.pid === pid && e.tid === tid);
    const prof = profileOf(events, pid, tid);
    linkParents(prof.nodes);
    const tasks = mine
      .filter(
        (e) => e.name === 'RunTask' && e.ph === 'X' && ((BY_CPU ? e.tdur : e.dur) ?? 0) >= LONG_MS * 1000,
      )
      .sort((a, b) => a.ts - b.ts);
    console.log(
      `${WHICH}${DRAG ? ', dragged' : ', running'} ${fmt(w.elapsedMs / 1000, 1)} s, load average ${load}: frames drawn ${fmt(w.drawnFps)}/s (display ${fmt(w.displayFps)}), work per drawn frame median ${fmt(median(w.frameWork))} ms, page's long tasks ${longTaskText(w.longTasks)}`,
    );
    console.log(
      `Trace: ${tasks.length} main-thread tasks over ${LONG_MS} ms, ${prof.samples.length} samples`,
    );
    const base = tasks[0]?.ts ?? 0;
    const causes = new Map<string, { n: number; longest: number }>();
    for (const t of tasks) {
      const s = samplesInside(t.ts, t.ts + t.dur!, prof);
      const c = causes.get(s.cause) ?? { n: 0, longest: 0 };
      causes.set(s.cause, { n: c.n + 1, longest: Math.max(c.longest, t.dur! / 1000) });
      const cpu = t.tdur !== undefined ? `${fmt(t.tdur / 1000, 1)} ms of CPU` : 'CPU time not traced';
      console.log(
        `\ntask at +${fmt((t.ts - base) / 1000, 0)} ms: ${fmt(t.dur! / 1000, 1)} ms (${cpu}), cause ${s.cause}`,
      );
      for (const [k, ms, c] of eventsInside(t, mine).slice(0, 8))
        console.log(`   event  ${fmt(ms, 1).padStart(6)} ms (${fmt(c, 1).padStart(6)} CPU)  ${k}`);
      for (const [k, ms] of s.inclusive.filter(([k]) => k.includes('.js:')).slice(0, 10))
        console.log(`   incl   ${fmt(ms, 1).padStart(6)} ms  ${k}`);
      for (const [k, ms] of s.self.slice(0, 6)) console.log(`   self   ${fmt(ms, 1).padStart(6)} ms  ${k}`);
    }
    console.log(`\nLong tasks by cause (${BY_CPU ? 'CPU' : 'wall'} time over ${LONG_MS} ms):`);
    for (const [k, c] of [...causes].sort((a, b) => b[1].n - a[1].n))
      console.log(`  ${String(c.n).padStart(3)}  longest ${fmt(c.longest, 0).padStart(5)} ms  ${k}`);
  } finally {
    await browser.close();
    server.stop();
  }
}

void main();
