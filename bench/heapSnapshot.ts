// Heap snapshots of the page over CDP and their comparison, for finding what a long soak keeps
// (bench/ui-heap.bench.ts, issue 10 §5): take a snapshot (HeapProfiler.takeHeapSnapshot, streamed in
// chunks), fold it into counts and self sizes per (node type, constructor or string class), and diff two
// such summaries, largest growth first. Also finds a few retainer paths of one class's nodes, so a growing
// class can be traced to whoever holds it.
import type { CDPSession } from '@playwright/test';

/** A parsed V8 heap snapshot (the fields this file reads). */
interface RawSnapshot {
  snapshot: {
    meta: {
      node_fields: string[];
      node_types: [string[], ...unknown[]];
      edge_fields: string[];
      edge_types: [string[], ...unknown[]];
    };
  };
  nodes: number[];
  edges: number[];
  strings: string[];
}

/** Count and self size (bytes) per class, keyed "type:name". */
export type HeapSummary = Map<string, { count: number; bytes: number }>;

/** Takes a heap snapshot of the page (after a forced GC: takeHeapSnapshot collects first) and parses it. */
export async function takeSnapshot(cdp: CDPSession): Promise<RawSnapshot> {
  await cdp.send('HeapProfiler.enable');
  const chunks: string[] = [];
  const onChunk = (e: { chunk: string }): void => void chunks.push(e.chunk);
  cdp.on('HeapProfiler.addHeapSnapshotChunk', onChunk);
  await cdp.send('HeapProfiler.takeHeapSnapshot', { reportProgress: false, captureNumericValue: false });
  cdp.off('HeapProfiler.addHeapSnapshotChunk', onChunk);
  return JSON.parse(chunks.join('')) as RawSnapshot;
}

/**
 * The class of a node: its type and, for objects, closures and native nodes, its name (the
 * constructor); strings are grouped by their first 40 characters' shape (so many copies of one text
 * show up as one class), numbers and code by type only.
 */
function classOf(type: string, name: string): string {
  if (type === 'string' || type === 'concatenated string' || type === 'sliced string')
    return `${type}:${name.slice(0, 40).replace(/\d/g, '#')}`;
  if (type === 'object' || type === 'closure' || type === 'native' || type === 'array' || type === 'hidden')
    return `${type}:${name.slice(0, 60)}`;
  return type;
}

/** Node ids of a snapshot (stable across snapshots of one session: V8 keeps an object's id). */
export function nodeIds(s: RawSnapshot): Set<number> {
  const f = s.snapshot.meta.node_fields;
  const iId = f.indexOf('id');
  const ids = new Set<number>();
  for (let i = 0; i < s.nodes.length; i += f.length) ids.add(s.nodes[i + iId]!);
  return ids;
}

/**
 * Counts and self sizes per class of the nodes of `s`; with `onlyNewSince`, only of those whose id is
 * not in that set (the objects allocated since an earlier snapshot and still alive: what grows).
 */
export function summarize(s: RawSnapshot, onlyNewSince?: Set<number>): HeapSummary {
  const f = s.snapshot.meta.node_fields;
  const stride = f.length;
  const iType = f.indexOf('type');
  const iName = f.indexOf('name');
  const iSize = f.indexOf('self_size');
  const iId = f.indexOf('id');
  const types = s.snapshot.meta.node_types[0];
  const out: HeapSummary = new Map();
  for (let i = 0; i < s.nodes.length; i += stride) {
    if (onlyNewSince?.has(s.nodes[i + iId]!)) continue;
    const key = classOf(types[s.nodes[i + iType]!]!, s.strings[s.nodes[i + iName]!]!);
    const e = out.get(key);
    if (e) {
      e.count++;
      e.bytes += s.nodes[i + iSize]!;
    } else out.set(key, { count: 1, bytes: s.nodes[i + iSize]! });
  }
  return out;
}

/** Classes whose self size grew most from `a` to `b`, with their count change. */
export function diffSummaries(
  a: HeapSummary,
  b: HeapSummary,
  top = 25,
): { key: string; dCount: number; dBytes: number; count: number }[] {
  const keys = new Set([...a.keys(), ...b.keys()]);
  const rows = [...keys].map((key) => {
    const x = a.get(key) ?? { count: 0, bytes: 0 };
    const y = b.get(key) ?? { count: 0, bytes: 0 };
    return { key, dCount: y.count - x.count, dBytes: y.bytes - x.bytes, count: y.count };
  });
  rows.sort((p, q) => q.dBytes - p.dBytes);
  return rows.slice(0, top);
}

/**
 * Up to `paths` retainer chains (node <- holder <- holder ...) of nodes of class `key`, each up to
 * `depth` links, skipping weak edges: who keeps them alive.
 */
export function retainerPaths(
  s: RawSnapshot,
  key: string,
  paths = 3,
  depth = 8,
  onlyNewSince?: Set<number>,
): string[] {
  const nf = s.snapshot.meta.node_fields;
  const ef = s.snapshot.meta.edge_fields;
  const ns = nf.length;
  const es = ef.length;
  const iType = nf.indexOf('type');
  const iName = nf.indexOf('name');
  const iEdges = nf.indexOf('edge_count');
  const iId = nf.indexOf('id');
  const eType = ef.indexOf('type');
  const eName = ef.indexOf('name_or_index');
  const eTo = ef.indexOf('to_node');
  const types = s.snapshot.meta.node_types[0];
  const edgeTypes = s.snapshot.meta.edge_types[0];
  const nodeCount = s.nodes.length / ns;
  // Reverse edges: for each node, its retainers (node index, edge index).
  const firstEdge = new Int32Array(nodeCount + 1);
  for (let n = 0; n < nodeCount; n++) firstEdge[n + 1] = firstEdge[n]! + s.nodes[n * ns + iEdges]!;
  const retainers: { from: number; edge: number }[][] = Array.from({ length: nodeCount }, () => []);
  for (let n = 0; n < nodeCount; n++) {
    for (let e = firstEdge[n]!; e < firstEdge[n + 1]!; e++) {
      const t = edgeTypes[s.edges[e * es + eType]!]!;
      if (t === 'weak') continue;
      retainers[s.edges[e * es + eTo]! / ns]!.push({ from: n, edge: e });
    }
  }
  const label = (n: number): string =>
    `${types[s.nodes[n * ns + iType]!]}:${s.strings[s.nodes[n * ns + iName]!]!.slice(0, 50)}`;
  const edgeLabel = (e: number): string => {
    const t = edgeTypes[s.edges[e * es + eType]!]!;
    const v = s.edges[e * es + eName]!;
    return t === 'element' || t === 'hidden' ? `[${v}]` : `.${s.strings[v]}`;
  };
  const out: string[] = [];
  for (let n = 0; n < nodeCount && out.length < paths; n++) {
    if (onlyNewSince?.has(s.nodes[n * ns + iId]!)) continue;
    if (classOf(types[s.nodes[n * ns + iType]!]!, s.strings[s.nodes[n * ns + iName]!]!) !== key) continue;
    const parts = [label(n)];
    let cur = n;
    const seen = new Set([n]);
    for (let d = 0; d < depth; d++) {
      const r = retainers[cur]!.find((x) => !seen.has(x.from));
      if (!r) break;
      parts.push(`${edgeLabel(r.edge)} of ${label(r.from)}`);
      seen.add(r.from);
      cur = r.from;
    }
    out.push(parts.join('  <-  '));
  }
  return out;
}

/** Up to `n` distinct full texts of the strings of class `key` (new since `onlyNewSince` when given). */
export function sampleStrings(s: RawSnapshot, key: string, n = 8, onlyNewSince?: Set<number>): string[] {
  const f = s.snapshot.meta.node_fields;
  const iType = f.indexOf('type');
  const iName = f.indexOf('name');
  const iId = f.indexOf('id');
  const types = s.snapshot.meta.node_types[0];
  const out = new Set<string>();
  for (let i = 0; i < s.nodes.length && out.size < n; i += f.length) {
    if (onlyNewSince?.has(s.nodes[i + iId]!)) continue;
    const name = s.strings[s.nodes[i + iName]!]!;
    if (classOf(types[s.nodes[i + iType]!]!, name) === key) out.add(name);
  }
  return [...out];
}
