// A small SVG plot drawn in CSS pixels: its viewBox follows the width it is shown at, so its text is
// PLOT_FONT_PX high from a phone to a laptop. It draws the axes, y ticks (with grid lines if asked),
// the x labels, the series paths, a cursor and the legend, and lays them out again when the width
// changes. The speed plots of "Keyframe Interpolation" and "Spherical Interpolation" and the drift
// plot of "Uniqueness" are built on it; each fills in its own curves and numbers.
import { SVG_NS } from '../../widgets/controls';
import { formatNumber } from '../../widgets/numbers';
import type { SceneView } from '../../host/scene-types';
import {
  PLOT_FONT_PX,
  estimatedTextWidth,
  plotLayout,
  type PlotFrameSpec,
  type PlotLayout,
} from './plot-layout';
import { niceCeiling, seriesPath, type PlotBox, type SpeedSeries } from './speed-plot';
import './plot.css';

/** A y tick: where it sits (0 the bottom of the box, 1 the top), its label, and a grid line or not. */
export interface PlotTick {
  readonly at: number;
  readonly label: string;
  readonly grid?: boolean;
}

/** What a plot shows round its curves (the plots of "Keyframe Interpolation", "Uniqueness", "Spherical Interpolation"). */
export interface PlotSpec extends PlotFrameSpec {
  /** Classes of the <svg>. */
  readonly className: string;
  /** The title above the box (when `titled`); it can be changed later through `title`. */
  readonly title?: string;
  readonly yTicks: readonly PlotTick[];
  /** Under the x axis: at the start, in the middle, at the end. */
  readonly xLabels: readonly [string, string, string];
  /** One path per series, by class, drawn in this order. */
  readonly series: readonly string[];
  /** Legend entries: the series class its swatch takes, and its text. */
  readonly legend: readonly (readonly [className: string, label: string])[];
  /** The width laid out until the plot is shown and measured, CSS px. */
  readonly initialWidth: number;
}

/** A built plot: its texts and series paths to fill in, its box, the cursor. */
export interface PlotAxes {
  readonly element: SVGSVGElement;
  readonly title: SVGTextElement;
  readonly yLabels: readonly SVGTextElement[];
  readonly xLabels: readonly SVGTextElement[];
  readonly series: readonly SVGPathElement[];
  /** The current layout (its box is where the curves go). */
  layout(): PlotLayout;
  /** Moves the cursor to t, a fraction 0..1 across the box. */
  cursor(t: number): void;
  /** Calls `redraw` with the box now and after every change of width. */
  onLayout(redraw: (box: PlotBox) => void): void;
}

/** Builds a plot into `parent` (the plots of "Keyframe Interpolation", "Uniqueness", "Spherical Interpolation"); it stops following its width on dispose. */
export function createPlotAxes(view: SceneView, parent: HTMLElement, spec: PlotSpec): PlotAxes {
  const doc = parent.ownerDocument;
  const svg = doc.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('class', spec.className);
  svg.setAttribute('role', 'img');
  svg.style.fontSize = `${PLOT_FONT_PX}px`;
  const make = <K extends keyof SVGElementTagNameMap>(name: K, text?: string) => {
    const e = doc.createElementNS(SVG_NS, name);
    if (text !== undefined) e.textContent = text;
    svg.append(e);
    return e;
  };
  const set = (e: Element, attrs: Record<string, string | number>) => {
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  };
  const grid = spec.yTicks.map((t) => (t.grid ? make('line') : undefined));
  grid.forEach((g) => g?.setAttribute('class', 'plot-grid'));
  const axis = make('path');
  axis.setAttribute('class', 'plot-axis');
  const title = make('text', spec.title ?? '');
  const yLabels = spec.yTicks.map((t) => make('text', t.label));
  yLabels.forEach((l) => l.setAttribute('text-anchor', 'end'));
  const xLabels = spec.xLabels.map((t) => make('text', t));
  xLabels[1]!.setAttribute('text-anchor', 'middle');
  xLabels[2]!.setAttribute('text-anchor', 'end');
  const series = spec.series.map((cls) => {
    const p = make('path');
    set(p, { class: `plot-series ${cls}`, d: '' });
    return p;
  });
  const cursorLine = make('line');
  cursorLine.setAttribute('class', 'plot-cursor');
  const legend = spec.legend.map(([cls, label]) => {
    const swatch = make('line');
    swatch.setAttribute('class', `plot-series ${cls}`);
    return { swatch, text: make('text', label), label };
  });
  parent.append(svg);

  let current: PlotLayout | undefined;
  let t = 0;
  const redraws: ((box: PlotBox) => void)[] = [];
  const placeCursor = () => {
    const box = current!.box;
    const x = (box.left + Math.min(1, Math.max(0, t)) * box.width).toFixed(1);
    set(cursorLine, { x1: x, x2: x, y1: box.top, y2: box.top + box.height });
  };
  const layOut = (width: number) => {
    const widths = legend.map(
      (e) => e.text.getComputedTextLength?.() || estimatedTextWidth(e.label),
    );
    const l = (current = plotLayout(width, spec, widths));
    const { box } = l;
    const bottom = box.top + box.height;
    const right = box.left + box.width;
    svg.setAttribute('viewBox', `0 0 ${l.width} ${l.height}`);
    set(axis, { d: `M${box.left} ${box.top} V${bottom} H${right}` });
    set(title, { x: 4, y: l.titleY });
    spec.yTicks.forEach((tick, i) => {
      const y = box.top + box.height * (1 - tick.at);
      set(yLabels[i]!, { x: box.left - 4, y: y + 4 });
      if (grid[i]) set(grid[i], { x1: box.left, x2: right, y1: y, y2: y });
    });
    [box.left, box.left + box.width / 2, right].forEach((x, i) =>
      set(xLabels[i]!, { x, y: l.xLabelY }),
    );
    legend.forEach((e, i) => {
      const p = l.legend[i]!;
      set(e.swatch, { x1: p.x, x2: p.x + 16, y1: p.y - 4, y2: p.y - 4 });
      set(e.text, { x: p.textX, y: p.y });
    });
    placeCursor();
    for (const r of redraws) r(box);
  };
  layOut(spec.initialWidth);
  if (typeof ResizeObserver !== 'undefined') {
    const observer = new ResizeObserver(() => {
      const width = Math.round(svg.getBoundingClientRect().width);
      if (width > 0 && width !== current!.width) layOut(width);
    });
    observer.observe(svg);
    view.onDispose(() => observer.disconnect());
  }

  return {
    element: svg,
    title,
    yLabels,
    xLabels,
    series,
    layout: () => current!,
    cursor(to) {
      t = to;
      placeCursor();
    },
    onLayout(redraw) {
      redraws.push(redraw);
      redraw(current!.box);
    },
  };
}

/**
 * Draws speed series into a plot's series paths, in order, `toUnits` per radian, the y axis from 0
 * to a nice top of at least `floor` (its label is the first y tick), again at every width (the speed
 * plots of "Keyframe Interpolation" and "Spherical Interpolation").
 */
export function speedCurves(
  axes: PlotAxes,
  floor: number,
): (series: readonly SpeedSeries[], toUnits: number) => void {
  let drawn: { series: readonly SpeedSeries[]; yMax: number; toUnits: number } | undefined;
  const paint = (box: PlotBox) =>
    drawn?.series.forEach((s, i) =>
      axes.series[i]!.setAttribute('d', seriesPath(s, box, drawn!.yMax, drawn!.toUnits)),
    );
  axes.onLayout(paint);
  return (series, toUnits) => {
    const yMax = niceCeiling(Math.max(...series.map((s) => s.max)) * toUnits * 1.1, floor);
    axes.yLabels[0]!.textContent = formatNumber(yMax, 0);
    drawn = { series, yMax, toUnits };
    paint(axes.layout().box);
  };
}
