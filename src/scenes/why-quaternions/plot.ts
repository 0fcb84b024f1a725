// The why-quaternions drift plot: |q| − 1 of the composed quaternion (solid) and the matrix's
// orthogonality error (dashed) against the steps composed, on a log axis from 10⁻¹⁷ to 1, with a
// cursor at the step being read. The scene sets its accessible name from the numbers it states.
import { formatNumber } from '../../widgets/numbers';
import type { SceneView } from '../../host/scene-types';
import { createPlotAxes } from '../shared/plot-axes';
import type { PlotBox } from '../shared/speed-plot';
import { logSeriesPath } from './drift';

/** The log axis: from 10^LO to 10^HI. */
const LO = -17;
const HI = 0;
const TICKS = [0, -4, -8, -12, -16];

/** One error series: the error after each sampled step. */
type ErrorSeries = readonly { step: number; value: number }[];

/** The drift plot ("Uniqueness": "more efficient and numerically stable"). */
export interface DriftPlot {
  readonly element: SVGSVGElement;
  /** Draws both error series for a run of `steps` steps. */
  draw(quat: ErrorSeries, matrix: ErrorSeries, steps: number): void;
  /** Moves the cursor to a fraction 0..1 of the steps. */
  cursor(fraction: number): void;
  /** The fraction of the steps under a point `x` of the way across the plot (0..1), clamped. */
  fractionAt(x: number): number;
}

/** Builds the drift plot into `parent` ("Uniqueness"). */
export function createDriftPlot(view: SceneView, parent: HTMLElement): DriftPlot {
  const axes = createPlotAxes(view, parent, {
    className: 'scene-plot wq-plot',
    left: 44,
    boxAspect: 0.6,
    minBoxHeight: 310,
    titled: false,
    initialWidth: 340,
    yTicks: TICKS.map((e) => ({
      at: (e - LO) / (HI - LO),
      label: e === 0 ? '1' : `1e${e}`,
      grid: true,
    })),
    xLabels: ['0', 'steps composed', ''],
    series: ['wq-quat', 'wq-matrix'],
    legend: [
      ['wq-quat', 'quaternion: |q| − 1'],
      ['wq-matrix', 'matrix: |MᵀM − I|'],
    ],
  });
  let drawn: { quat: ErrorSeries; matrix: ErrorSeries; steps: number } | undefined;
  const paint = (box: PlotBox) => {
    if (!drawn) return;
    axes.series[0]!.setAttribute('d', logSeriesPath(drawn.quat, box, drawn.steps, LO, HI));
    axes.series[1]!.setAttribute('d', logSeriesPath(drawn.matrix, box, drawn.steps, LO, HI));
  };
  axes.onLayout(paint);

  return {
    element: axes.element,
    draw(quat, matrix, steps) {
      drawn = { quat, matrix, steps };
      axes.xLabels[2]!.textContent = formatNumber(steps, 0);
      paint(axes.layout().box);
    },
    cursor: axes.cursor,
    fractionAt(x) {
      const { width, box } = axes.layout();
      return Math.min(1, Math.max(0, (x * width - box.left) / box.width));
    },
  };
}
