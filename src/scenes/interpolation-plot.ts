// The interpolation scene's speed plot: angular speed over t for slerp (constant), nlerp (faster in
// the middle) and the Euler lerp, with a cursor at the current t. Its accessible name states the numbers.
import { formatNumber } from '../render/format';
import { niceCeiling, seriesPath, type PlotBox, type SpeedSeries } from './speed-plot';

const SVG_NS = 'http://www.w3.org/2000/svg';
// A small viewBox drawn at about its own size, so its 13-unit text shows at 11 px or more (see interpolation.css).
const W = 240;
const H = 150;
const BOX: PlotBox = { left: 34, top: 24, width: 196, height: 86 };
const SERIES = [
  ['slerp', 'slerp', 'plot-slerp'],
  ['nlerp', 'nlerp', 'plot-nlerp'],
  ['euler', 'Euler', 'plot-euler'],
] as const;
type Name = (typeof SERIES)[number][0];

/** The plot: `draw` sets the curves (degrees per unit of t), `cursor` moves the time line. */
export interface InterpolationPlot {
  readonly element: SVGSVGElement;
  draw(series: Record<Name, SpeedSeries>): void;
  cursor(t: number): void;
}

/** Builds the plot into `parent`. */
export function createInterpolationPlot(parent: HTMLElement): InterpolationPlot {
  const doc = parent.ownerDocument;
  const svg = doc.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('class', 'scene-plot');
  svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
  svg.setAttribute('role', 'img');
  const make = <K extends keyof SVGElementTagNameMap>(
    name: K,
    attrs: Record<string, string | number>,
    text?: string,
  ) => {
    const e = doc.createElementNS(SVG_NS, name);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
    if (text !== undefined) e.textContent = text;
    svg.append(e);
    return e;
  };
  const bottom = BOX.top + BOX.height;
  make('path', {
    class: 'plot-axis',
    d: `M${BOX.left} ${BOX.top} V${bottom} H${BOX.left + BOX.width}`,
  });
  make('text', { x: 4, y: 13 }, 'speed, ° per unit of t');
  const top = make('text', { x: BOX.left - 4, y: BOX.top + 4, 'text-anchor': 'end' }, '');
  make('text', { x: BOX.left - 4, y: bottom + 4, 'text-anchor': 'end' }, '0');
  make('text', { x: BOX.left, y: bottom + 16 }, 't = 0');
  make('text', { x: BOX.left + BOX.width, y: bottom + 16, 'text-anchor': 'end' }, '1');
  const lines = new Map<Name, SVGPathElement>();
  SERIES.forEach(([name, label, cls], i) => {
    lines.set(name, make('path', { class: cls, d: '' }));
    const x = 6 + i * 78;
    make('line', { class: cls, x1: x, x2: x + 14, y1: H - 8, y2: H - 8 });
    make('text', { x: x + 18, y: H - 4 }, label);
  });
  const cursor = make('line', {
    class: 'plot-cursor',
    x1: BOX.left,
    x2: BOX.left,
    y1: BOX.top,
    y2: bottom,
  });
  parent.append(svg);
  const toDeg = 180 / Math.PI;

  return {
    element: svg,
    draw(series) {
      const yMax = niceCeiling(Math.max(...SERIES.map(([n]) => series[n].max)) * toDeg * 1.1, 10);
      top.textContent = formatNumber(yMax, 0);
      for (const [name] of SERIES)
        lines.get(name)!.setAttribute('d', seriesPath(series[name], BOX, yMax, toDeg));
      const range = (x: SpeedSeries) =>
        x.max - x.min < 0.005 * Math.max(x.max, 1e-9)
          ? `constant at ${formatNumber(x.max * toDeg, 1)}`
          : `from ${formatNumber(x.min * toDeg, 1)} to ${formatNumber(x.max * toDeg, 1)}`;
      svg.setAttribute(
        'aria-label',
        `Angular speed in degrees per unit of t: slerp ${range(series.slerp)}; nlerp ${range(series.nlerp)}; Euler lerp ${range(series.euler)}.`,
      );
    },
    cursor(t) {
      const x = (BOX.left + Math.min(1, Math.max(0, t)) * BOX.width).toFixed(1);
      cursor.setAttribute('x1', x);
      cursor.setAttribute('x2', x);
    },
  };
}
