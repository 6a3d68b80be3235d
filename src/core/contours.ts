/**
 * Contour lines (isolines) of a grid of values by marching squares, joined into polylines so a chart
 * can draw them as plain line traces (the app's Plotly bundle has no `contour` trace).
 *
 * The grid holds values[j nx + i] at the point (i, j). In each cell the sign of (value - level) at
 * the four corners says which edges the line crosses; the crossing on the edge from value v0 to v1 is
 * at the fraction t = (level - v0) / (v1 - v0) (linear interpolation). A saddle cell (opposite corners
 * above) is split by the cell's mean value, the usual disambiguation. Each crossing lies on one edge
 * shared by at most two cells, so segments chain into polylines through their shared edges: open
 * lines end on the grid's border, closed ones return to their start. Cells with a non-finite corner
 * are skipped (a gap in the line, never a wrong line).
 */

/** Polylines in grid coordinates: polyline p is xy[2 starts[p] .. 2 starts[p+1] - 1] as (x, y) pairs. */
export interface Isolines {
  xy: number[];
  /** Start of each polyline in points, plus the total at the end (length polylines + 1). */
  starts: number[];
}

/**
 * Per-edge scratch, allocated once at module scope and reused by every call (grown when a grid is
 * larger). Between calls link0/link1 are all -1 and visited all 0: each call restores the entries it
 * used, so a call costs the grid scan plus its own crossings, not a fill of every edge.
 */
const scratch = {
  px: new Float64Array(0),
  py: new Float64Array(0),
  link0: new Int32Array(0),
  link1: new Int32Array(0),
  visited: new Uint8Array(0),
};

function scratchFor(edges: number): typeof scratch {
  if (scratch.px.length < edges) {
    scratch.px = new Float64Array(edges);
    scratch.py = new Float64Array(edges);
    scratch.link0 = new Int32Array(edges).fill(-1);
    scratch.link1 = new Int32Array(edges).fill(-1);
    scratch.visited = new Uint8Array(edges);
  }
  return scratch;
}

/** The isolines of `values` (nx x ny grid) at `level`, in grid coordinates (i, j). */
export function isolines(values: ArrayLike<number>, nx: number, ny: number, level: number): Isolines {
  // Edge ids: the horizontal edge from (i, j) to (i+1, j) is 2 (j nx + i), the vertical edge from
  // (i, j) to (i, j+1) is 2 (j nx + i) + 1. Per edge: its crossing point and up to two linked edges
  // (flat typed arrays, no maps: a 61 x 61 grid has 7,442 edges).
  const { px, py, link0, link1, visited } = scratchFor(2 * nx * ny);
  const used: number[] = [];
  const v = (i: number, j: number): number => values[j * nx + i]!;
  const crossing = (edge: number): void => {
    if (link0[edge] !== -1) return; // already placed (it has a link)
    const cell = edge >> 1;
    const i = cell % nx;
    const j = (cell - i) / nx;
    const v0 = v(i, j);
    const v1 = (edge & 1) === 0 ? v(i + 1, j) : v(i, j + 1);
    const t = v1 === v0 ? 0.5 : (level - v0) / (v1 - v0);
    if ((edge & 1) === 0) {
      px[edge] = i + t;
      py[edge] = j;
    } else {
      px[edge] = i;
      py[edge] = j + t;
    }
    used.push(edge);
  };
  const attach = (from: number, to: number): void => {
    if (link0[from] === -1) link0[from] = to;
    else link1[from] = to;
  };
  const link = (e1: number, e2: number): void => {
    crossing(e1);
    crossing(e2);
    attach(e1, e2);
    attach(e2, e1);
  };
  for (let j = 0; j + 1 < ny; j++) {
    for (let i = 0; i + 1 < nx; i++) {
      const a = v(i, j); // corner 0: (i, j)
      const b = v(i + 1, j); // corner 1: (i+1, j)
      const c = v(i + 1, j + 1); // corner 2: (i+1, j+1)
      const d = v(i, j + 1); // corner 3: (i, j+1)
      if (!Number.isFinite(a) || !Number.isFinite(b) || !Number.isFinite(c) || !Number.isFinite(d)) continue;
      const code = (a > level ? 1 : 0) | (b > level ? 2 : 0) | (c > level ? 4 : 0) | (d > level ? 8 : 0);
      if (code === 0 || code === 15) continue;
      const bottom = 2 * (j * nx + i);
      const top = 2 * ((j + 1) * nx + i);
      const left = 2 * (j * nx + i) + 1;
      const right = 2 * (j * nx + i + 1) + 1;
      switch (code) {
        case 1:
        case 14:
          link(bottom, left);
          break;
        case 2:
        case 13:
          link(bottom, right);
          break;
        case 3:
        case 12:
          link(left, right);
          break;
        case 4:
        case 11:
          link(top, right);
          break;
        case 6:
        case 9:
          link(bottom, top);
          break;
        case 7:
        case 8:
          link(left, top);
          break;
        case 5:
        case 10: {
          // Saddle: corners 0 and 2 on one side, 1 and 3 on the other; the mean decides which pair joins.
          const centreAbove = (a + b + c + d) / 4 > level;
          const zeroAbove = code === 5;
          if (centreAbove === zeroAbove) {
            // The above-level corners 0 and 2 are connected through the centre.
            link(bottom, right);
            link(top, left);
          } else {
            link(bottom, left);
            link(top, right);
          }
          break;
        }
      }
    }
  }
  // Chain: open lines from their ends first (an edge with one link), then the closed loops.
  const xy: number[] = [];
  const starts: number[] = [];
  const walk = (start: number): void => {
    starts.push(xy.length / 2);
    let at = start;
    for (;;) {
      visited[at] = 1;
      xy.push(px[at]!, py[at]!);
      const a = link0[at]!;
      const b = link1[at]!;
      const next = a !== -1 && visited[a] === 0 ? a : b !== -1 && visited[b] === 0 ? b : -1;
      if (next === -1) {
        // A closed loop (its last edge links back to the start): repeat the first point.
        if (at !== start && (a === start || b === start) && xy.length / 2 - starts[starts.length - 1]! > 2)
          xy.push(px[start]!, py[start]!);
        return;
      }
      at = next;
    }
  };
  for (const edge of used) if (link1[edge] === -1 && visited[edge] === 0) walk(edge);
  for (const edge of used) if (visited[edge] === 0) walk(edge);
  starts.push(xy.length / 2);
  for (const edge of used) {
    link0[edge] = -1;
    link1[edge] = -1;
    visited[edge] = 0;
  }
  return { xy, starts };
}
