// The keyframe scene's small SVG plot: angular speed over time for the Euler path (solid) and the
// slerp (dashed), a cursor at the current time. Its accessible name states the numbers.
import { formatNumber } from '../render/format';
import { niceCeiling, seriesPath, type PlotBox, type SpeedSeries } from './speed-plot';

const SVG_NS = 'http://www.w3.org/2000/svg';
const W = 320;
const H = 138;
const BOX: PlotBox = { left: 38, top: 16, width: 270, height: 90 };

/** The plot: `draw` redraws the curves (when the keyframes change), `cursor` moves the time line. */
export interface SpeedPlot {
  readonly element: SVGSVGElement;
  draw(euler: SpeedSeries, slerp: SpeedSeries, toUnits: number, unit: string, what: string): void;
  cursor(t: number): void;
}

/** Builds the plot into `parent` (draw gives it its curves, unit and title). */
export function createSpeedPlot(parent: HTMLElement): SpeedPlot {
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
  const title = make('text', { x: 4, y: 11 }, '');
  const top = make('text', { x: BOX.left - 4, y: BOX.top + 4, 'text-anchor': 'end' }, '');
  make('text', { x: BOX.left - 4, y: bottom + 4, 'text-anchor': 'end' }, '0');
  make('text', { x: BOX.left, y: bottom + 14 }, 'start');
  make('text', { x: BOX.left + BOX.width, y: bottom + 14, 'text-anchor': 'end' }, 'end');
  make('text', { x: BOX.left + BOX.width / 2, y: bottom + 14, 'text-anchor': 'middle' }, 'time');
  const euler = make('path', { class: 'plot-euler', d: '' });
  const slerp = make('path', { class: 'plot-slerp', d: '' });
  const cursor = make('line', {
    class: 'plot-cursor',
    x1: BOX.left,
    x2: BOX.left,
    y1: BOX.top,
    y2: bottom,
  });
  make('line', { class: 'plot-euler', x1: 60, x2: 80, y1: H - 6, y2: H - 6 });
  make('text', { x: 84, y: H - 2 }, 'Euler lerp');
  make('line', { class: 'plot-slerp', x1: 170, x2: 190, y1: H - 6, y2: H - 6 });
  make('text', { x: 194, y: H - 2 }, 'slerp');
  parent.append(svg);

  return {
    element: svg,
    draw(e, s, toUnits, unit, what) {
      title.textContent = `${what}, ${unit}`;
      const yMax = niceCeiling(Math.max(e.max, s.max) * toUnits * 1.1, 1);
      top.textContent = formatNumber(yMax, 0);
      euler.setAttribute('d', seriesPath(e, BOX, yMax, toUnits));
      slerp.setAttribute('d', seriesPath(s, BOX, yMax, toUnits));
      const range = (x: SpeedSeries) =>
        x.max - x.min < 0.005 * Math.max(x.max, 1e-9)
          ? `constant at ${formatNumber(x.max * toUnits, 1)}`
          : `from ${formatNumber(x.min * toUnits, 1)} to ${formatNumber(x.max * toUnits, 1)}`;
      svg.setAttribute(
        'aria-label',
        `${what} in ${unit}: Euler lerp ${range(e)}; slerp ${range(s)}.`,
      );
    },
    cursor(t) {
      const x = (BOX.left + Math.min(1, Math.max(0, t)) * BOX.width).toFixed(1);
      cursor.setAttribute('x1', x);
      cursor.setAttribute('x2', x);
    },
  };
}
