// Euler and Cardan angles: three turns about coordinate axes, in a stated order and frame.
// Slides "Euler Angles", "Cardan Angles" and "Keyframe Interpolation".
//
// Two conventions, both with the order spelled out (it is always a required argument):
// - intrinsic 'XYZ': turn about X, then about the NEW (body) Y, then about the new Z.
//   The matrix is M = Rx(x) · Ry(y) · Rz(z). three.js's Euler orders are intrinsic.
// - extrinsic 'XYZ': turn about the fixed (world) X, then the fixed Y, then the fixed Z.
//   The matrix is M = Rz(z) · Ry(y) · Rx(x), so extrinsic 'XYZ' is intrinsic 'ZYX'.
// The lecture's "rotate around global x, y, z" is the extrinsic reading.
import { wrapAngle } from './angles';
import { assertFinite } from './errors';
import { decomposeIntrinsic } from './euler-decompose';
import type { Mat3 } from './mat3';
import * as M3 from './mat3';
import * as Q from './quaternion';
import type { Quat } from './quaternion';
import { assertRotation, toRotationMatrix } from './rotation-matrix';

/** The six orders of three distinct axes ("Cardan Angles": rotation about x, y, z in a fixed order). */
export type EulerOrder = 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX';

/** Whether each turn is about the turned (body) axes or the fixed (world) axes. */
export type EulerFrame = 'intrinsic' | 'extrinsic';

/**
 * Angles in radians about each axis, whatever the order: pitch = x, yaw = y, roll = z in the UI
 * ("Keyframe Interpolation": pitch, yaw, roll).
 */
export interface EulerAngles {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** The result of reading angles back from a rotation: the angles, and whether it is gimbal locked. */
export interface EulerDecomposition {
  readonly angles: EulerAngles;
  /** True when the middle angle is ±90° (within GIMBAL_LOCK_EPSILON); see quatToEuler. */
  readonly gimbalLock: boolean;
}

/** Every order, for loops in the UI and the tests. */
export const EULER_ORDERS: readonly EulerOrder[] = Object.freeze([
  'XYZ',
  'XZY',
  'YXZ',
  'YZX',
  'ZXY',
  'ZYX',
]);

/** Both frames, for loops in the UI and the tests. */
export const EULER_FRAMES: readonly EulerFrame[] = Object.freeze(['intrinsic', 'extrinsic']);

/**
 * The lock threshold: when |cos(middle angle)| is below this, the first and last axes line up
 * ("Euler Angles": gimbal lock) and only the sum (or difference) of the first and last angles is
 * defined. It is this small so that setting one of them to 0 moves the rotation by < 1e-12; a
 * scene that wants to warn earlier passes its own eps to isGimbalLock.
 */
export const GIMBAL_LOCK_EPSILON = 1e-12;

/** An angle's name in EulerAngles, which is also its axis. */
type Axis = 'x' | 'y' | 'z';
const AXIS_OF = { X: 'x', Y: 'y', Z: 'z' } as const;
const INDEX_OF = { X: 0, Y: 1, Z: 2 } as const;

/** Throws RangeError for an order or frame that is not one of the 12 conventions (e.g. from a URL). */
function assertConvention(order: EulerOrder, frame: EulerFrame): void {
  if (!EULER_ORDERS.includes(order))
    throw new RangeError(
      `unknown Euler order ${String(order)}; use one of ${EULER_ORDERS.join(', ')}`,
    );
  if (!EULER_FRAMES.includes(frame))
    throw new RangeError(`unknown Euler frame ${String(frame)}; use 'intrinsic' or 'extrinsic'`);
}

/** The three axes of `order` in application order of the INTRINSIC reading of (order, frame). */
function intrinsicAxes(order: EulerOrder, frame: EulerFrame): readonly [Axis, Axis, Axis] {
  assertConvention(order, frame);
  const o = frame === 'intrinsic' ? order : (`${order[2]}${order[1]}${order[0]}` as EulerOrder);
  return [AXIS_OF[o[0] as 'X'], AXIS_OF[o[1] as 'X'], AXIS_OF[o[2] as 'X']];
}

/** The axis indices (0 = x, 1 = y, 2 = z) of the intrinsic reading of (order, frame). */
function intrinsicIndices(order: EulerOrder, frame: EulerFrame): readonly [number, number, number] {
  assertConvention(order, frame);
  const o = frame === 'intrinsic' ? order : `${order[2]}${order[1]}${order[0]}`;
  return [INDEX_OF[o[0] as 'X'], INDEX_OF[o[1] as 'X'], INDEX_OF[o[2] as 'X']];
}

/** The quaternion of a turn by `angle` about one coordinate axis: (cos angle/2, e sin angle/2). */
function axisQuat(axis: Axis, angle: number): Quat {
  const c = Math.cos(angle / 2);
  const s = Math.sin(angle / 2);
  return axis === 'x' ? Q.quat(c, s, 0, 0) : axis === 'y' ? Q.quat(c, 0, s, 0) : Q.quat(c, 0, 0, s);
}

/** The 3×3 matrix (row-major) of a turn by `angle` about one coordinate axis ("Euler Angles"). */
function axisMatrix(axis: Axis, angle: number): Mat3 {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  if (axis === 'x') return [1, 0, 0, 0, c, -s, 0, s, c];
  if (axis === 'y') return [c, 0, s, 0, 1, 0, -s, 0, c];
  return [c, -s, 0, s, c, 0, 0, 0, 1];
}

function assertFiniteAngles(what: string, a: EulerAngles): void {
  assertFinite(what, a.x, a.y, a.z);
}

/**
 * The unit quaternion of three turns ("Cardan Angles"): intrinsic (a, b, c) gives qa·qb·qc,
 * extrinsic gives qc·qb·qa, where qa = (cos a/2, e_a sin a/2). Throws NonFiniteError for NaN angles.
 */
export function eulerToQuat(angles: EulerAngles, order: EulerOrder, frame: EulerFrame): Quat {
  assertFiniteAngles('eulerToQuat: angles', angles);
  const [qa, qb, qc] = intrinsicAxes(order, frame).map((e) => axisQuat(e, angles[e]));
  return Q.multiply(Q.multiply(qa, qb), qc);
}

/**
 * The rotation matrix of three turns ("Euler Angles"): intrinsic 'XYZ' is Rx·Ry·Rz,
 * extrinsic 'XYZ' is Rz·Ry·Rx. Row-major, acting on column vectors. Throws NonFiniteError for NaN.
 */
export function eulerToMatrix(angles: EulerAngles, order: EulerOrder, frame: EulerFrame): Mat3 {
  assertFiniteAngles('eulerToMatrix: angles', angles);
  const [ma, mb, mc] = intrinsicAxes(order, frame).map((e) => axisMatrix(e, angles[e]));
  return M3.multiply(M3.multiply(ma, mb), mc);
}

/**
 * True when the angles are at gimbal lock ("Euler Angles"): the middle angle is ±90° to within
 * |cos| < eps, so the first and last axes coincide. The middle axis is the same in both frames.
 */
export function isGimbalLock(
  angles: EulerAngles,
  order: EulerOrder,
  frame: EulerFrame,
  eps = GIMBAL_LOCK_EPSILON,
): boolean {
  assertFiniteAngles('isGimbalLock: angles', angles);
  assertConvention(order, frame);
  return Math.abs(Math.cos(angles[AXIS_OF[order[1] as 'X']])) < eps;
}

/** Puts three angles (a about order's intrinsic first axis, …) back under their axis names. */
function named(
  order: EulerOrder,
  frame: EulerFrame,
  first: number,
  middle: number,
  last: number,
): EulerAngles {
  const [a, b, c] = intrinsicAxes(order, frame);
  const out = { x: 0, y: 0, z: 0 };
  out[a] = first;
  out[b] = middle;
  out[c] = last;
  return out;
}

/** matrixToEuler without the rotation check, for a matrix known to be a rotation ("Cardan Angles"). */
function rotationMatrixToEuler(m: Mat3, order: EulerOrder, frame: EulerFrame): EulerDecomposition {
  const [i, j, k] = intrinsicIndices(order, frame);
  const d = decomposeIntrinsic(
    m,
    i,
    j,
    k,
    GIMBAL_LOCK_EPSILON,
    frame === 'intrinsic' ? 'last' : 'first',
  );
  return { angles: named(order, frame, d.first, d.middle, d.last), gimbalLock: d.gimbalLock };
}

/**
 * The angles of a rotation matrix ("Cardan Angles", read back). The middle angle is in [−π/2, π/2],
 * the others in [−π, π]. At gimbal lock (|cos middle| < GIMBAL_LOCK_EPSILON) only the sum or
 * difference of the first and last angles is defined: the angle about the order's LAST axis
 * (order[2], in both frames) is set to 0, the other takes the whole turn, and gimbalLock is true.
 * Throws NotARotationError (rotation-matrix.ts's assertRotation) for a matrix that is not a rotation.
 */
export function matrixToEuler(m: Mat3, order: EulerOrder, frame: EulerFrame): EulerDecomposition {
  assertRotation(m);
  return rotationMatrixToEuler(m, order, frame);
}

/**
 * The angles of a unit quaternion, as matrixToEuler (same ranges, same gimbal-lock rule); q and −q
 * give the same angles. q is normalized first; ZeroLengthError / NonFiniteError for 0 or NaN.
 */
export function quatToEuler(q: Quat, order: EulerOrder, frame: EulerFrame): EulerDecomposition {
  return rotationMatrixToEuler(toRotationMatrix(Q.normalize(q)), order, frame);
}

/**
 * A pose's second name ("Cardan Interpolation"): with β the angle about the order's middle axis,
 * (α + π, π − β, γ + π), each wrapped into (−π, π]; the same rotation, in any order and either frame.
 */
export function otherName(angles: EulerAngles, order: EulerOrder): EulerAngles {
  const middle = order[1]!.toLowerCase() as keyof EulerAngles;
  const out = {
    x: wrapAngle(angles.x + Math.PI),
    y: wrapAngle(angles.y + Math.PI),
    z: wrapAngle(angles.z + Math.PI),
  };
  out[middle] = wrapAngle(Math.PI - angles[middle]);
  return out;
}
