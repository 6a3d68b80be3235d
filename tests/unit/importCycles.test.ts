// The import graph of src/ has no cycle through the System seam: the registry of systems, the System
// interface, the systems' modules and the scenario format import one way (scenarioTypes.ts, a leaf,
// <- system.ts <- systems/* <- systems/index.ts <- scenario.ts). Type-only imports count: a type
// cycle is still one module that cannot be read without the other. The scan reads every `import` and
// `export ... from` of a TS file (static ones; a dynamic import() is a lazy chunk, not a dependency).
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { describe, expect, test } from 'vitest';

const ROOT = resolve(import.meta.dirname, '../..');
const SRC = join(ROOT, 'src');

function tsFiles(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) =>
    e.isDirectory() ? tsFiles(join(dir, e.name)) : e.name.endsWith('.ts') ? [join(dir, e.name)] : [],
  );
}

/** The relative imports of each file, as paths from the repository root. */
function importGraph(): Map<string, string[]> {
  const graph = new Map<string, string[]>();
  const spec = /^\s*(?:import|export)\s[^'";]*?from\s+['"](\.[^'"]+)['"]/gm;
  const bare = /^\s*import\s+['"](\.[^'"]+)['"]/gm;
  for (const file of tsFiles(SRC)) {
    const text = readFileSync(file, 'utf8');
    const deps = new Set<string>();
    for (const re of [spec, bare])
      for (const m of text.matchAll(re)) deps.add(relative(ROOT, resolve(dirname(file), m[1]!)));
    graph.set(
      relative(ROOT, file),
      [...deps].filter((d) => d.endsWith('.ts')),
    );
  }
  return graph;
}

/** The strongly connected components with more than one file (Tarjan's algorithm). */
function cycles(graph: Map<string, string[]>): string[][] {
  let next = 0;
  const index = new Map<string, number>();
  const low = new Map<string, number>();
  const stack: string[] = [];
  const onStack = new Set<string>();
  const out: string[][] = [];
  const visit = (v: string): void => {
    index.set(v, next);
    low.set(v, next++);
    stack.push(v);
    onStack.add(v);
    for (const w of graph.get(v) ?? []) {
      if (!graph.has(w)) continue;
      if (!index.has(w)) {
        visit(w);
        low.set(v, Math.min(low.get(v)!, low.get(w)!));
      } else if (onStack.has(w)) low.set(v, Math.min(low.get(v)!, index.get(w)!));
    }
    if (low.get(v) === index.get(v)) {
      const component: string[] = [];
      let w: string;
      do {
        w = stack.pop()!;
        onStack.delete(w);
        component.push(w);
      } while (w !== v);
      if (component.length > 1) out.push(component.sort());
    }
  };
  for (const v of graph.keys()) if (!index.has(v)) visit(v);
  return out;
}

describe('import cycles', () => {
  const graph = importGraph();

  test('the scan sees the seam (a scan that finds no imports proves nothing)', () => {
    expect(graph.get('src/core/scenario.ts')).toContain('src/core/systems/index.ts');
    expect(graph.get('src/core/systems/index.ts')).toContain('src/core/systems/pointMass/pointMass.ts');
    expect(graph.get('src/core/system.ts')).toEqual(['src/core/scenarioTypes.ts']);
  });

  test('the scan finds a cycle when there is one', () => {
    const g = new Map([
      ['a.ts', ['b.ts']],
      ['b.ts', ['c.ts']],
      ['c.ts', ['a.ts']],
      ['d.ts', ['a.ts']],
    ]);
    expect(cycles(g)).toEqual([['a.ts', 'b.ts', 'c.ts']]);
  });

  test('no cycle runs through the scenario format, the System interface or a system', () => {
    const seam = (f: string): boolean =>
      f.startsWith('src/core/systems/') ||
      ['src/core/system.ts', 'src/core/scenario.ts', 'src/core/scenarioTypes.ts'].includes(f);
    expect(cycles(graph).filter((c) => c.some(seam))).toEqual([]);
  });
});
