// The data of the small angular-speed plot ("Keyframe Interpolation": Euler's speed varies, slerp's
// is constant), and the SVG path text that draws it. Pure: no DOM.
import { rotationAngleBetween } from '../../math/interpolation';
import { formatNumber } from '../../widgets/numbers';
import { sampleTimes, type PosePath } from './sphere-trace';

/** Step of the central difference, in units of t (error ~ h² of the speed). */
export const SPEED_STEP = 1e-4;

/**
 * The angular speed |ω| of a path at time t, in radians per unit of t: the turn between the poses
 * at t − h and t + h, divided by 2h (one-sided at the ends). Sign-blind (q and −q are one pose).
 */
export function angularSpeed(path: PosePath, t: number, h = SPEED_STEP): number {
  const a = Math.max(0, t - h);
  const b = Math.min(1, t + h);
  return rotationAngleBetween(path(a), path(b)) / (b - a);
}

/** One plotted series: the speed at each sample time, radians per unit of t. */
export interface SpeedSeries {
  readonly t: readonly number[];
  readonly speed: readonly number[];
  readonly min: number;
  readonly max: number;
  /** The whole turn along the path, radians (the integral of the speed, trapezoid rule). */
  readonly total: number;
}

/** Samples the angular speed of a path at t = 0, 1/n, …, 1. */
export function speedSeries(path: PosePath, samples: number): SpeedSeries {
  const t = sampleTimes(samples);
  const speed = t.map((ti) => angularSpeed(path, ti));
  let total = 0;
  for (let i = 1; i < t.length; i++)
    total += ((speed[i - 1]! + speed[i]!) / 2) * (t[i]! - t[i - 1]!);
  return { t, speed, min: Math.min(...speed), max: Math.max(...speed), total };
}

/** True when a series is constant to within `relative` of its largest value (slerp's is). */
export const isConstant = (s: SpeedSeries, relative = 1e-6): boolean =>
  s.max - s.min <= relative * Math.max(s.max, 1e-300);

/** The plot's drawing box in SVG units. */
export interface PlotBox {
  readonly left: number;
  readonly top: number;
  readonly width: number;
  readonly height: number;
}

/** A "nice" top for the y axis: 1, 2 or 5 × 10ⁿ at or above `value` (at least `floor`). */
export function niceCeiling(value: number, floor = 1): number {
  const v = Math.max(value, floor);
  const p = 10 ** Math.floor(Math.log10(v));
  for (const m of [1, 2, 5, 10]) if (m * p >= v - 1e-9 * p) return m * p;
  return 10 * p;
}

/** SVG path data of a series scaled to the box, y from 0 (bottom) to yMax (top), clamped inside. */
export function seriesPath(s: SpeedSeries, box: PlotBox, yMax: number, scale = 1): string {
  const parts: string[] = [];
  for (let i = 0; i < s.t.length; i++) {
    const x = box.left + s.t[i]! * box.width;
    const frac = yMax > 0 ? Math.min(1, Math.max(0, (s.speed[i]! * scale) / yMax)) : 0;
    const y = box.top + box.height * (1 - frac);
    parts.push(`${i === 0 ? 'M' : 'L'}${x.toFixed(1)} ${y.toFixed(1)}`);
  }
  return parts.join(' ');
}

/**
 * A series in words for a plot's accessible name, in the plot's units (`toUnits` per radian):
 * "constant at 45.0" or "from 30.0 to 63.6" (the speed plots of "Keyframe Interpolation" and
 * "Spherical Interpolation"). Within 0.5 % of its largest value counts as constant.
 */
export const seriesRangeText = (s: SpeedSeries, toUnits: number): string =>
  s.max - s.min < 0.005 * Math.max(s.max, 1e-9)
    ? `constant at ${formatNumber(s.max * toUnits, 1)}`
    : `from ${formatNumber(s.min * toUnits, 1)} to ${formatNumber(s.max * toUnits, 1)}`;

/**
 * How far the pose at each sample time is from the start pose (radians of turn, sign-blind), in the
 * same shape as a speed series (its `total` is the final distance). Slerp's grows in a straight line.
 */
export function fromStartSeries(path: PosePath, samples: number): SpeedSeries {
  const t = sampleTimes(samples);
  const q0 = path(0);
  const speed = t.map((ti) => rotationAngleBetween(q0, path(ti)));
  return {
    t,
    speed,
    min: Math.min(...speed),
    max: Math.max(...speed),
    total: speed[speed.length - 1]!,
  };
}
