// The keyframe-interpolation scene's logic, with no drawing ("Keyframe Interpolation"): two keyframes
// given as angles; the Euler path lerps the angles, (1−t)a + t b, the quaternion path slerps between
// the two orientations. Traces, speeds and readouts come from here.
import { eulerToQuat, otherName, quatToEuler } from '../../math/euler';
import type { EulerAngles, EulerFrame, EulerOrder } from '../../math/euler';
import { lerpEuler, rotationAngleBetween, slerp } from '../../math/interpolation';
import type { Quat } from '../../math/quaternion';
import { degToRad, formatDegrees, formatNumber, formatQuat, radToDeg } from '../../widgets/numbers';
import { fromStartSeries, isConstant, speedSeries, type SpeedSeries } from '../shared/speed-plot';
import type { PosePath } from '../shared/sphere-trace';

/** The lecture turns about the global axes ("rotate around global x, y, z"): the extrinsic reading. */
export const KEYFRAME_FRAME: EulerFrame = 'extrinsic';

/** The two keyframes (angles in radians: pitch = x, yaw = y, roll = z) and the order of the turns. */
export interface Keyframes {
  readonly start: EulerAngles;
  readonly end: EulerAngles;
  readonly order: EulerOrder;
}

/** Angles from degrees (pitch, yaw, roll). */
export const anglesDeg = (pitch: number, yaw: number, roll: number): EulerAngles => ({
  x: degToRad(pitch),
  y: degToRad(yaw),
  z: degToRad(roll),
});

/** The angles of the Euler path at t: each angle slid evenly from start to end (src/math lerpEuler). */
export const eulerAnglesAt = (k: Keyframes, t: number): EulerAngles => lerpEuler(k.start, k.end, t);

/** The two paths of orientations, t in [0, 1]. */
export interface Paths {
  readonly euler: PosePath;
  readonly slerp: PosePath;
  readonly q0: Quat;
  readonly q1: Quat;
}

/** The Euler path (angles lerped, then turned into a quaternion) and the slerp between the same ends. */
export function paths(k: Keyframes): Paths {
  const q0 = eulerToQuat(k.start, k.order, KEYFRAME_FRAME);
  const q1 = eulerToQuat(k.end, k.order, KEYFRAME_FRAME);
  return {
    q0,
    q1,
    euler: (t) => eulerToQuat(eulerAnglesAt(k, t), k.order, KEYFRAME_FRAME),
    slerp: (t) => slerp(q0, q1, t),
  };
}

/** Samples of the speed plot and of the traces. */
export const PLOT_SAMPLES = 120;
export const TRACE_SAMPLES = 160;

/** The plot's data for both paths: angular speed (radians per unit of t) and the turn from the start pose. */
export interface PlotData {
  readonly euler: SpeedSeries;
  readonly slerp: SpeedSeries;
  readonly eulerFromStart: SpeedSeries;
  readonly slerpFromStart: SpeedSeries;
}

/** The speed plot's data: angular speed of both paths over t, and how far each is from the start. */
export function speedData(k: Keyframes): PlotData {
  const p = paths(k);
  return {
    euler: speedSeries(p.euler, PLOT_SAMPLES),
    slerp: speedSeries(p.slerp, PLOT_SAMPLES),
    eulerFromStart: fromStartSeries(p.euler, PLOT_SAMPLES),
    slerpFromStart: fromStartSeries(p.slerp, PLOT_SAMPLES),
  };
}

/** The middle angle of the order (the one whose ±90° locks the gimbal). */
const middleKey = (order: EulerOrder): keyof EulerAngles =>
  order[1]!.toLowerCase() as keyof EulerAngles;

/** The times in [0, 1] where the Euler path's middle angle is ±90° (mod 180°): it passes through gimbal lock. */
export function lockTimes(k: Keyframes): number[] {
  const key = middleKey(k.order);
  const a = k.start[key];
  const b = k.end[key];
  const times: number[] = [];
  if (Math.abs(b - a) < 1e-12) {
    if (Math.abs(Math.cos(a)) < 1e-9) times.push(0);
    return times;
  }
  const lo = Math.min(a, b);
  const hi = Math.max(a, b);
  for (
    let m = Math.ceil((lo - Math.PI / 2) / Math.PI - 1e-9);
    Math.PI / 2 + m * Math.PI <= hi + 1e-9;
    m++
  ) {
    const t = (Math.PI / 2 + m * Math.PI - a) / (b - a);
    if (t >= -1e-12 && t <= 1 + 1e-12) times.push(Math.min(1, Math.max(0, t)));
  }
  return times.sort((a, b) => a - b);
}

/** What the readouts show at time t. */
export interface Readings {
  readonly eulerAngles: EulerAngles;
  readonly eulerQuat: Quat;
  readonly slerpQuat: Quat;
  /** The slerp pose read back as angles in the same order (the "name" it would get). */
  readonly slerpAngles: EulerAngles;
  /** How far each pose is from the start pose, radians (the turn between them). */
  readonly eulerFromStart: number;
  readonly slerpFromStart: number;
}

/** The readings at time t. */
export function readingsAt(k: Keyframes, t: number, p: Paths = paths(k)): Readings {
  const eulerQuat = p.euler(t);
  const slerpQuat = p.slerp(t);
  return {
    eulerAngles: eulerAnglesAt(k, t),
    eulerQuat,
    slerpQuat,
    slerpAngles: quatToEuler(slerpQuat, k.order, KEYFRAME_FRAME).angles,
    eulerFromStart: rotationAngleBetween(p.q0, eulerQuat),
    slerpFromStart: rotationAngleBetween(p.q0, slerpQuat),
  };
}

/** A named pair of keyframes. */
export interface Preset {
  readonly label: string;
  readonly keys: Keyframes;
}

/** The lecture's example first, then a path through gimbal lock, then a turn across ±180°. */
export const PRESETS: readonly Preset[] = [
  {
    label: 'Lecture: (0, 0, 0) → (180°, 180°, 0)',
    keys: { start: anglesDeg(0, 0, 0), end: anglesDeg(180, 180, 0), order: 'XYZ' },
  },
  {
    label: 'Through gimbal lock: (0, 60°, 0) → (180°, 120°, 150°)',
    keys: { start: anglesDeg(0, 60, 0), end: anglesDeg(180, 120, 150), order: 'XYZ' },
  },
  {
    label: 'Across ±180°: yaw 179° → −179°',
    keys: { start: anglesDeg(0, 179, 0), end: anglesDeg(0, -179, 0), order: 'XYZ' },
  },
];

/** Seconds the timeline takes from 0 to 1 at speed 1×. */
export const DURATION_SECONDS = 4;

/** The timeline after dt seconds of play at `speed`× (clamped to 1; dt is capped so a stalled tab does not jump). */
export function advance(t: number, dtSeconds: number, speed: number): number {
  const dt = Math.min(Math.max(dtSeconds, 0), 0.1);
  return Math.min(1, t + (dt * speed) / DURATION_SECONDS);
}

/** radians per unit of t → degrees per second at 1×. */
export const TO_DEG_PER_S = radToDeg(1) / DURATION_SECONDS;

/** The note under the plot: the whole turn of each path, a steady Euler rate, and where it locks. */
export function pathNote(k: Keyframes, d: PlotData): string {
  const locks = lockTimes(k);
  const lockText = locks.length
    ? ` The Euler path passes through gimbal lock at t = ${locks.map((t) => formatNumber(t, 2)).join(', ')} ` +
      `(the middle angle, ${k.order[1]}, at ±90°).`
    : '';
  const steady =
    isConstant(d.euler, 1e-4) && d.slerp.max > 1e-9
      ? ` Here the Euler object also turns at a steady rate, ${formatNumber(d.euler.max / d.slerp.max, 2)} times ` +
        "slerp's, but about an axis that keeps moving, so it drifts away from slerp's path (plot the turn from the start)."
      : '';
  return (
    `Slerp turns ${formatDegrees(d.slerp.total)} in all, at a constant speed; the Euler path turns ` +
    `${formatDegrees(d.euler.total)} in all to reach the same pose.${steady}${lockText}`
  );
}

const anglesText = (a: EulerAngles) =>
  `(${formatDegrees(a.x)}, ${formatDegrees(a.y)}, ${formatDegrees(a.z)})`;

/**
 * Slerp's pose as angles, with its plainer second name where it has one ("Cardan Interpolation":
 * one orientation, multiple representations): the readout keeps the middle angle within ±90°, so a
 * plain 180° yaw reads (180°, 0°, 180°), and the line says right there that this is one pose with
 * two Euler triples, the page's "many names for one pose", not a different pose.
 */
function slerpAnglesText(a: EulerAngles, order: EulerOrder): string {
  const other = otherName(a, order);
  const size = (e: EulerAngles) => Math.abs(e.x) + Math.abs(e.y) + Math.abs(e.z);
  return size(other) < size(a) - 1e-6
    ? `${anglesText(a)}, which is ${anglesText(other)} by another name: the same orientation has ` +
        'different Euler triples (many names for one pose: Cardan angles are not unique)'
    : anglesText(a);
}

/** The two live readout lines at time t: angles, quaternion, distance from the start, speed. */
export function readoutLines(
  k: Keyframes,
  t: number,
  p: Paths,
  d: PlotData,
): { euler: string; slerp: string } {
  const r = readingsAt(k, t, p);
  const at = Math.round(Math.min(1, Math.max(0, t)) * (d.euler.speed.length - 1));
  const speed = (x: number) => `${formatNumber(x * TO_DEG_PER_S, 1)}°/s`;
  return {
    euler:
      `Euler (left): angles ${anglesText(r.eulerAngles)}, q = ${formatQuat(r.eulerQuat, 3)}; ` +
      `${formatDegrees(r.eulerFromStart)} from the start, speed ${speed(d.euler.speed[at]!)}`,
    slerp:
      `Slerp (right): q = ${formatQuat(r.slerpQuat, 3)}, as angles ${slerpAnglesText(r.slerpAngles, k.order)}; ` +
      `${formatDegrees(r.slerpFromStart)} from the start, speed ${speed(d.slerp.speed[at]!)}`,
  };
}
