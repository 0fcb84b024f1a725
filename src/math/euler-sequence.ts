// All 12 Euler sequences, with POSITIONAL angles: angles[n] is the turn about axis seq[n].
// Slides "Euler Angles" (the classical z-x-z kind: first and last axis the same) and "Cardan
// Angles" (three distinct axes, also called Tait–Bryan). The one implementation of Euler angles:
// euler.ts's axis-named functions (angles {x, y, z}, Tait–Bryan only) call these.
//
// Both frames, with the sequence spelled out (it is always a required argument):
// - intrinsic 'ABC' with angles (a, b, c): turn a about A, then b about the NEW (body) B, then
//   c about the new C. M = R_A(a) · R_B(b) · R_C(c). three.js's Euler orders are intrinsic.
// - extrinsic 'ABC': turn a about the fixed (world) A first, then b about the fixed B, then c
//   about the fixed C. M = R_C(c) · R_B(b) · R_A(a), so extrinsic 'ABC' with (a, b, c) is
//   intrinsic 'CBA' with (c, b, a). The lecture's "rotate around global x, y, z" is extrinsic.
// A proper sequence such as 'ZXZ' has two angles about z, which is why the angles are positional.
import { assertFinite } from './errors';
import { decomposeIntrinsic, decomposeProper } from './euler-decompose';
import type { IntrinsicAngles } from './euler-decompose';
import type { Mat3 } from './mat3';
import * as M3 from './mat3';
import * as Q from './quaternion';
import type { Quat } from './quaternion';
import { assertRotation, toRotationMatrix } from './rotation-matrix';

/** The six orders of three distinct axes ("Cardan Angles": rotation about x, y, z in a fixed order). */
export type EulerOrder = 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX';

/** The six proper Euler orders, first axis = last axis ("Euler Angles": z, x′, z″). */
export type ProperEulerOrder = 'XYX' | 'XZX' | 'YXY' | 'YZY' | 'ZXZ' | 'ZYZ';

/** Any of the 12 sequences: 6 Tait–Bryan (EulerOrder) + 6 proper Euler. */
export type EulerSequence = EulerOrder | ProperEulerOrder;

/** Whether each turn is about the turned (body) axes or the fixed (world) axes ("Euler Angles"). */
export type EulerFrame = 'intrinsic' | 'extrinsic';

/** Angles in radians, POSITIONAL: angles[i] is the turn about axis seq[i] (so ZXZ has two z angles). */
export type EulerTriple = readonly [number, number, number];

/** Angles read back from a rotation ("Euler Angles"), and whether the rotation is gimbal locked. */
export interface SequenceDecomposition {
  readonly angles: EulerTriple;
  /** True when the first and last axes line up (see isSequenceGimbalLock). */
  readonly gimbalLock: boolean;
}

/** The six Tait–Bryan orders, for loops in the UI and the tests ("Cardan Angles"). */
export const EULER_ORDERS: readonly EulerOrder[] = Object.freeze([
  'XYZ',
  'XZY',
  'YXZ',
  'YZX',
  'ZXY',
  'ZYX',
]);

/** All 12 sequences ("Euler Angles", "Cardan Angles"): EULER_ORDERS first, then the proper ones. */
export const EULER_SEQUENCES: readonly EulerSequence[] = Object.freeze([
  ...EULER_ORDERS,
  'XYX',
  'XZX',
  'YXY',
  'YZY',
  'ZXZ',
  'ZYZ',
] as EulerSequence[]);

/** Both frames, for loops in the UI and the tests. */
export const EULER_FRAMES: readonly EulerFrame[] = Object.freeze(['intrinsic', 'extrinsic']);

/**
 * The lock threshold ("Euler Angles": gimbal lock): when |cos middle| (Tait–Bryan) or |sin middle|
 * (proper Euler) is below this, the first and last axes line up and only the sum (or difference)
 * of the first and last angles is defined. It is this small so that setting one of them to 0
 * moves the rotation by < 1e-12; a scene that wants to warn earlier passes its own eps.
 */
export const GIMBAL_LOCK_EPSILON = 1e-12;

/** True for the six proper Euler orders, whose first and last axes are the same ("Euler Angles"). */
export const isProperEuler = (s: EulerSequence): s is ProperEulerOrder => s[0] === s[2];

/** True when s is one of the 12 sequences, spelled exactly in upper case (e.g. from a URL). */
export function isEulerSequence(s: string): s is EulerSequence {
  return (EULER_SEQUENCES as readonly string[]).includes(s);
}

const INDEX_OF = { X: 0, Y: 1, Z: 2 } as const;

/** Throws RangeError for a sequence or frame that is not one of the 12 × 2 conventions. */
function assertSequence(seq: EulerSequence, frame?: EulerFrame): void {
  if (!isEulerSequence(seq))
    throw new RangeError(
      `unknown Euler sequence ${String(seq)}; use one of ${EULER_SEQUENCES.join(', ')}`,
    );
  if (frame !== undefined && !EULER_FRAMES.includes(frame))
    throw new RangeError(`unknown Euler frame ${String(frame)}; use 'intrinsic' or 'extrinsic'`);
}

/** The axis indices (0 = x, 1 = y, 2 = z) of seq's INTRINSIC reading: reversed when extrinsic. */
function intrinsicIndices(
  seq: EulerSequence,
  frame: EulerFrame,
): readonly [number, number, number] {
  assertSequence(seq, frame);
  const [a, b, c] = [INDEX_OF[seq[0] as 'X'], INDEX_OF[seq[1] as 'X'], INDEX_OF[seq[2] as 'X']];
  return frame === 'intrinsic' ? [a, b, c] : [c, b, a];
}

/** The angles in the order of the intrinsic reading: reversed when extrinsic, as the axes are. */
const intrinsicAngles = (a: EulerTriple, frame: EulerFrame): EulerTriple =>
  frame === 'intrinsic' ? a : [a[2], a[1], a[0]];

/** The quaternion of a turn by `angle` about coordinate axis `axis`: (cos angle/2, e sin angle/2). */
function axisQuat(axis: number, angle: number): Quat {
  const c = Math.cos(angle / 2);
  const s = Math.sin(angle / 2);
  return axis === 0 ? Q.quat(c, s, 0, 0) : axis === 1 ? Q.quat(c, 0, s, 0) : Q.quat(c, 0, 0, s);
}

/** The 3×3 matrix (row-major) of a turn by `angle` about coordinate axis `axis` ("Euler Angles"). */
function axisMatrix(axis: number, angle: number): Mat3 {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  if (axis === 0) return [1, 0, 0, 0, c, -s, 0, s, c];
  if (axis === 1) return [c, 0, s, 0, 1, 0, -s, 0, c];
  return [c, -s, 0, s, c, 0, 0, 0, 1];
}

function assertFiniteTriple(what: string, a: EulerTriple): void {
  assertFinite(what, a[0], a[1], a[2]);
}

/**
 * The unit quaternion of three turns ("Euler Angles", "Cardan Angles"): intrinsic (a, b, c) gives
 * qa·qb·qc, extrinsic gives qc·qb·qa, where qa = (cos a/2, e_A sin a/2). Throws NonFiniteError
 * for NaN or ±Infinity, RangeError for an unknown sequence or frame.
 */
export function sequenceToQuat(angles: EulerTriple, seq: EulerSequence, frame: EulerFrame): Quat {
  assertFiniteTriple('sequenceToQuat: angles', angles);
  const [i, j, k] = intrinsicIndices(seq, frame);
  const [a, b, c] = intrinsicAngles(angles, frame);
  return Q.multiply(Q.multiply(axisQuat(i, a), axisQuat(j, b)), axisQuat(k, c));
}

/**
 * The rotation matrix of three turns ("Euler Angles"): intrinsic 'ABC' is R_A·R_B·R_C, extrinsic
 * 'ABC' is R_C·R_B·R_A. Row-major, acting on column vectors. Errors as sequenceToQuat.
 */
export function sequenceToMatrix(angles: EulerTriple, seq: EulerSequence, frame: EulerFrame): Mat3 {
  assertFiniteTriple('sequenceToMatrix: angles', angles);
  const [i, j, k] = intrinsicIndices(seq, frame);
  const [a, b, c] = intrinsicAngles(angles, frame);
  return M3.multiply(M3.multiply(axisMatrix(i, a), axisMatrix(j, b)), axisMatrix(k, c));
}

/**
 * True when the angles are at gimbal lock ("Euler Angles"): the first and last axes coincide,
 * i.e. |cos middle| < eps for Tait–Bryan (middle ±90°), |sin middle| < eps for proper Euler
 * (middle 0 or 180°). The middle axis is the same in both frames, so no frame is needed.
 */
export function isSequenceGimbalLock(
  angles: EulerTriple,
  seq: EulerSequence,
  eps = GIMBAL_LOCK_EPSILON,
): boolean {
  assertFiniteTriple('isSequenceGimbalLock: angles', angles);
  assertSequence(seq);
  return Math.abs(isProperEuler(seq) ? Math.sin(angles[1]) : Math.cos(angles[1])) < eps;
}

/** −π as π: proper Euler's outer angles are read back in (−π, π]. */
const halfOpen = (a: number): number => (a === -Math.PI ? Math.PI : a);

/** matrixToSequence without the rotation check, for a matrix known to be a rotation. */
function rotationMatrixToSequence(
  m: Mat3,
  seq: EulerSequence,
  frame: EulerFrame,
): SequenceDecomposition {
  const [i, j, k] = intrinsicIndices(seq, frame);
  // seq[2] is the intrinsic reading's last axis when intrinsic, its first when extrinsic.
  const zeroAtLock = frame === 'intrinsic' ? 'last' : 'first';
  let d: IntrinsicAngles;
  if (i === k) {
    const p = decomposeProper(m, i, j, GIMBAL_LOCK_EPSILON, zeroAtLock);
    d = { ...p, first: halfOpen(p.first), last: halfOpen(p.last) };
  } else {
    d = decomposeIntrinsic(m, i, j, k, GIMBAL_LOCK_EPSILON, zeroAtLock);
  }
  const angles: EulerTriple =
    frame === 'intrinsic' ? [d.first, d.middle, d.last] : [d.last, d.middle, d.first];
  return { angles, gimbalLock: d.gimbalLock };
}

/**
 * The angles of a rotation matrix ("Euler Angles", "Cardan Angles", read back). Tait–Bryan: the
 * middle angle in [−π/2, π/2], the others in [−π, π]. Proper Euler: the middle angle in [0, π],
 * the others in (−π, π]. At gimbal lock (isSequenceGimbalLock) only the sum or difference of the
 * first and last angles is defined: angles[2], the one about seq's LAST-written axis (in both
 * frames), is set to 0, the other takes the whole turn, and gimbalLock is true. Throws
 * NotARotationError (assertRotation) for a matrix that is not a rotation.
 */
export function matrixToSequence(
  m: Mat3,
  seq: EulerSequence,
  frame: EulerFrame,
): SequenceDecomposition {
  assertRotation(m);
  return rotationMatrixToSequence(m, seq, frame);
}

/**
 * The angles of a quaternion, as matrixToSequence (same ranges, same gimbal-lock rule); q and −q
 * give the same angles. q is normalized first; ZeroLengthError / NonFiniteError for 0 or NaN.
 */
export function quatToSequence(
  q: Quat,
  seq: EulerSequence,
  frame: EulerFrame,
): SequenceDecomposition {
  return rotationMatrixToSequence(toRotationMatrix(Q.normalize(q)), seq, frame);
}
