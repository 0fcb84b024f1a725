// The keyframe scene's small SVG plot: angular speed over time for the Euler path (solid) and the
// slerp (dashed), a cursor at the current time. Its accessible name states the numbers.
import type { SceneView } from '../../host/scene-types';
import { createPlotAxes, speedCurves } from '../shared/plot-axes';
import { seriesRangeText, type SpeedSeries } from '../shared/speed-plot';

/** The plot: `draw` redraws the curves (when the keyframes change), `cursor` moves the time line. */
export interface SpeedPlot {
  readonly element: SVGSVGElement;
  draw(euler: SpeedSeries, slerp: SpeedSeries, toUnits: number, unit: string, what: string): void;
  cursor(t: number): void;
}

/** Builds the plot into `parent` (draw gives it its curves, unit and title). */
export function createSpeedPlot(view: SceneView, parent: HTMLElement): SpeedPlot {
  const axes = createPlotAxes(view, parent, {
    className: 'scene-plot',
    left: 40,
    boxAspect: 1 / 3,
    minBoxHeight: 80,
    titled: true,
    initialWidth: 320,
    yTicks: [
      { at: 1, label: '' },
      { at: 0, label: '0' },
    ],
    xLabels: ['start', 'time', 'end'],
    series: ['plot-euler', 'plot-slerp'],
    legend: [
      ['plot-euler', 'Euler lerp'],
      ['plot-slerp', 'slerp'],
    ],
  });
  const curves = speedCurves(axes, 1);

  return {
    element: axes.element,
    draw(e, s, toUnits, unit, what) {
      axes.title.textContent = `${what}, ${unit}`;
      curves([e, s], toUnits);
      axes.element.setAttribute(
        'aria-label',
        `${what} in ${unit}: Euler lerp ${seriesRangeText(e, toUnits)}; slerp ${seriesRangeText(s, toUnits)}.`,
      );
    },
    cursor: axes.cursor,
  };
}
