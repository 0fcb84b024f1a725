// Euler and Cardan angles with the angles NAMED BY AXIS, {x, y, z}: the six Tait–Bryan orders,
// each axis turned about once. Slides "Euler Angles", "Cardan Angles" and "Keyframe Interpolation".
// Each function here names the angles and calls its positional twin in euler-sequence.ts (all 12
// sequences, proper Euler 'ZXZ' included, angles[n] about seq[n]): one implementation of the math.
// This file also re-exports that module, so every Euler name is imported from here.
//
// The frames (see euler-sequence.ts), with the order spelled out (always a required argument):
// - intrinsic 'XYZ': turn about X, then about the NEW (body) Y, then about the new Z.
//   The matrix is M = Rx(x) · Ry(y) · Rz(z). three.js's Euler orders are intrinsic.
// - extrinsic 'XYZ': turn about the fixed (world) X, then the fixed Y, then the fixed Z.
//   The matrix is M = Rz(z) · Ry(y) · Rx(x), so extrinsic 'XYZ' is intrinsic 'ZYX'.
// The lecture's "rotate around global x, y, z" is the extrinsic reading.
import { wrapAngle } from './angles';
import { assertFinite } from './errors';
import {
  EULER_ORDERS,
  EULER_SEQUENCES,
  isEulerSequence,
  isSequenceGimbalLock,
  matrixToSequence,
  quatToSequence,
  sequenceToMatrix,
  sequenceToQuat,
} from './euler-sequence';
import type { EulerFrame, EulerOrder, EulerTriple, SequenceDecomposition } from './euler-sequence';
import type { Mat3 } from './mat3';
import type { Quat } from './quaternion';

// The positional API of all 12 sequences, and the names both files share (documented there).
export {
  EULER_FRAMES,
  EULER_ORDERS,
  EULER_SEQUENCES,
  GIMBAL_LOCK_EPSILON,
  isEulerSequence,
  isProperEuler,
  isSequenceGimbalLock,
  matrixToSequence,
  quatToSequence,
  sequenceToMatrix,
  sequenceToQuat,
} from './euler-sequence';
export type {
  EulerFrame,
  EulerOrder,
  EulerSequence,
  EulerTriple,
  ProperEulerOrder,
  SequenceDecomposition,
} from './euler-sequence';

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

/** An angle's name in EulerAngles, which is also its axis. */
type Axis = 'x' | 'y' | 'z';
const AXIS_OF = { X: 'x', Y: 'y', Z: 'z' } as const;

/**
 * Throws RangeError unless `order` is one of the six Tait–Bryan orders: axis-named angles cannot
 * hold a proper Euler sequence's two angles about one axis (use the positional sequence* API).
 */
function assertOrder(order: EulerOrder): void {
  if (EULER_ORDERS.includes(order)) return;
  if (isEulerSequence(order))
    throw new RangeError(
      `Euler order ${order} turns about ${order[0]} twice, so its angles cannot be named by axis; ` +
        `use sequenceToQuat, sequenceToMatrix, quatToSequence or matrixToSequence`,
    );
  throw new RangeError(
    `unknown Euler order ${String(order)}; use one of ${EULER_SEQUENCES.join(', ')} ` +
      `(axis-named angles: ${EULER_ORDERS.join(', ')})`,
  );
}

/** The axis names of `order`, in written order. */
function axesOf(order: EulerOrder): readonly [Axis, Axis, Axis] {
  assertOrder(order);
  return [AXIS_OF[order[0] as 'X'], AXIS_OF[order[1] as 'X'], AXIS_OF[order[2] as 'X']];
}

/** Axis-named angles as the positional triple of `order`: angles about order[0], [1], [2]. */
function positional(what: string, angles: EulerAngles, order: EulerOrder): EulerTriple {
  assertFinite(what, angles.x, angles.y, angles.z);
  const [a, b, c] = axesOf(order);
  return [angles[a], angles[b], angles[c]];
}

/** A positional decomposition of `order` back under the axis names. */
function named(order: EulerOrder, d: SequenceDecomposition): EulerDecomposition {
  const [a, b, c] = axesOf(order);
  const out = { x: 0, y: 0, z: 0 };
  out[a] = d.angles[0];
  out[b] = d.angles[1];
  out[c] = d.angles[2];
  return { angles: out, gimbalLock: d.gimbalLock };
}

/**
 * The unit quaternion of three turns ("Cardan Angles"): intrinsic (a, b, c) gives qa·qb·qc,
 * extrinsic gives qc·qb·qa, where qa = (cos a/2, e_a sin a/2). Throws NonFiniteError for NaN angles.
 */
export function eulerToQuat(angles: EulerAngles, order: EulerOrder, frame: EulerFrame): Quat {
  return sequenceToQuat(positional('eulerToQuat: angles', angles, order), order, frame);
}

/**
 * The rotation matrix of three turns ("Euler Angles"): intrinsic 'XYZ' is Rx·Ry·Rz,
 * extrinsic 'XYZ' is Rz·Ry·Rx. Row-major, acting on column vectors. Throws NonFiniteError for NaN.
 */
export function eulerToMatrix(angles: EulerAngles, order: EulerOrder, frame: EulerFrame): Mat3 {
  return sequenceToMatrix(positional('eulerToMatrix: angles', angles, order), order, frame);
}

/**
 * True when the angles are at gimbal lock ("Euler Angles"): the middle angle is ±90° to within
 * |cos| < eps, so the first and last axes coincide. The middle axis is the same in both frames.
 */
export function isGimbalLock(
  angles: EulerAngles,
  order: EulerOrder,
  frame: EulerFrame,
  eps?: number,
): boolean {
  const triple = positional('isGimbalLock: angles', angles, order);
  assertFrameName(frame);
  return isSequenceGimbalLock(triple, order, eps);
}

/** Throws RangeError for a frame that is not 'intrinsic' or 'extrinsic' (isGimbalLock's check). */
function assertFrameName(frame: EulerFrame): void {
  if (frame !== 'intrinsic' && frame !== 'extrinsic')
    throw new RangeError(`unknown Euler frame ${String(frame)}; use 'intrinsic' or 'extrinsic'`);
}

/**
 * The angles of a rotation matrix ("Cardan Angles", read back). The middle angle is in [−π/2, π/2],
 * the others in [−π, π]. At gimbal lock (|cos middle| < GIMBAL_LOCK_EPSILON) only the sum or
 * difference of the first and last angles is defined: the angle about the order's LAST axis
 * (order[2], in both frames) is set to 0, the other takes the whole turn, and gimbalLock is true.
 * Throws NotARotationError (rotation-matrix.ts's assertRotation) for a matrix that is not a rotation.
 */
export function matrixToEuler(m: Mat3, order: EulerOrder, frame: EulerFrame): EulerDecomposition {
  assertOrder(order);
  return named(order, matrixToSequence(m, order, frame));
}

/**
 * The angles of a unit quaternion, as matrixToEuler (same ranges, same gimbal-lock rule); q and −q
 * give the same angles. q is normalized first; ZeroLengthError / NonFiniteError for 0 or NaN.
 */
export function quatToEuler(q: Quat, order: EulerOrder, frame: EulerFrame): EulerDecomposition {
  assertOrder(order);
  return named(order, quatToSequence(q, order, frame));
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
