// The interpolation scene's speed plot: angular speed over t for slerp (constant), nlerp (faster in
// the middle) and the Euler lerp, with a cursor at the current t. Its accessible name states the numbers.
import type { SceneView } from '../../host/scene-types';
import { createPlotAxes, speedCurves } from '../shared/plot-axes';
import { seriesRangeText, type SpeedSeries } from '../shared/speed-plot';
import { radToDeg } from '../../widgets/numbers';

const SERIES = [
  ['slerp', 'slerp', 'plot-slerp'],
  ['nlerp', 'nlerp', 'plot-nlerp'],
  ['euler', 'Euler', 'plot-euler'],
] as const;
type Name = (typeof SERIES)[number][0];
const TO_DEG = radToDeg(1);

/** The plot: `draw` sets the curves (degrees per unit of t), `cursor` moves the time line. */
export interface InterpolationPlot {
  readonly element: SVGSVGElement;
  draw(series: Record<Name, SpeedSeries>): void;
  cursor(t: number): void;
}

/** Builds the plot into `parent`. */
export function createInterpolationPlot(view: SceneView, parent: HTMLElement): InterpolationPlot {
  const axes = createPlotAxes(view, parent, {
    className: 'scene-plot',
    left: 36,
    boxAspect: 0.44,
    minBoxHeight: 80,
    titled: true,
    title: 'speed, ° per unit of t',
    initialWidth: 280,
    yTicks: [
      { at: 1, label: '' },
      { at: 0, label: '0' },
    ],
    xLabels: ['t = 0', '', '1'],
    series: SERIES.map(([, , cls]) => cls),
    legend: SERIES.map(([, label, cls]) => [cls, label] as const),
  });
  const curves = speedCurves(axes, 10);

  return {
    element: axes.element,
    draw(series) {
      curves(
        SERIES.map(([name]) => series[name]),
        TO_DEG,
      );
      const range = (x: SpeedSeries) => seriesRangeText(x, TO_DEG);
      axes.element.setAttribute(
        'aria-label',
        `Angular speed in degrees per unit of t: slerp ${range(series.slerp)}; nlerp ${range(series.nlerp)}; Euler lerp ${range(series.euler)}.`,
      );
    },
    cursor: axes.cursor,
  };
}
