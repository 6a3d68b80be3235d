/**
 * Pixel <-> data conversion on a Plotly cartesian chart, for our own pointer handling (Plotly's editable
 * shapes report nothing mid-drag, see ../shared/TOOLCHAIN.md). Uses the axis range and the plot area's
 * offset and length from the graph div's full layout: px = offset + (v - r0) / (r1 - r0) * length
 * (y grows upwards, so its pixel axis is flipped). Pixels are relative to the graph div's top-left corner.
 */

/** The few internals of a Plotly axis used here (present on every drawn cartesian axis). */
interface AxisGeometry {
  range: [number, number];
  _offset: number;
  _length: number;
}

interface GraphGeometry {
  _fullLayout?: { xaxis?: Partial<AxisGeometry>; yaxis?: Partial<AxisGeometry> };
}

export interface PlotGeometry {
  x0: number;
  x1: number;
  y0: number;
  y1: number;
  /** Plot area in px relative to the graph div. */
  left: number;
  top: number;
  width: number;
  height: number;
}

const ok = (a: Partial<AxisGeometry> | undefined): a is AxisGeometry =>
  a !== undefined &&
  Array.isArray(a.range) &&
  Number.isFinite(Number(a.range[0])) &&
  Number.isFinite(Number(a.range[1])) &&
  typeof a._offset === 'number' &&
  typeof a._length === 'number' &&
  a._length > 0;

/** The drawn axes' geometry, or null before the first draw. */
export function plotGeometry(gd: HTMLElement): PlotGeometry | null {
  const fl = (gd as HTMLElement & GraphGeometry)._fullLayout;
  const xa = fl?.xaxis;
  const ya = fl?.yaxis;
  if (!ok(xa) || !ok(ya)) return null;
  return {
    x0: Number(xa.range[0]),
    x1: Number(xa.range[1]),
    y0: Number(ya.range[0]),
    y1: Number(ya.range[1]),
    left: xa._offset,
    top: ya._offset,
    width: xa._length,
    height: ya._length,
  };
}

export function dataToPixel(g: PlotGeometry, x: number, y: number): { px: number; py: number } {
  return {
    px: g.left + ((x - g.x0) / (g.x1 - g.x0)) * g.width,
    py: g.top + ((g.y1 - y) / (g.y1 - g.y0)) * g.height,
  };
}

export function pixelToData(g: PlotGeometry, px: number, py: number): { x: number; y: number } {
  return {
    x: g.x0 + ((px - g.left) / g.width) * (g.x1 - g.x0),
    y: g.y1 - ((py - g.top) / g.height) * (g.y1 - g.y0),
  };
}
