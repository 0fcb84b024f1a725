// How other tools write a quaternion down, and how to read theirs as the lecture's.
// Slides "Notation" (q = (w, x, y, z), scalar first), "Quaternion Operations" (Hamilton's rule
// ij = k), "Action of a Quaternion" (active: q moves vectors, v' = q v q*) and "Full Action" (the
// matrix of q), in a right-handed frame: x right, y up, z toward the viewer.
//
// A tool's four numbers n differ from the lecture's q in up to four independent ways. Reading n
// in convention c = { order, rule, sense, frame } undoes them one at a time:
//
// 1. ORDER. 'wxyz' writes [w, x, y, z], as the lecture; 'xyzw' writes [x, y, z, w] (three.js,
//    Unity, ROS, Eigen's storage, gl-matrix). Nothing else changes.
//
// 2. RULE. The numbers (w, v) build a matrix M by the rule's formula:
//      Hamilton (ij = k, the lecture): M = (2w² − 1) I + 2w [v]× + 2 v vᵀ  (rotation-matrix.ts),
//      JPL (ij = −k):                   M = (2w² − 1) I − 2w [v]× + 2 v vᵀ,
//    and the JPL matrix is the TRANSPOSE of Hamilton's for the same numbers (Trawny &
//    Roumeliotis 2005; Solà 2017 §3.5, "JPL with ij = −k"). Each rule composes in its own order:
//    with a ⊗ b = b·a (JPL's product), J(a ⊗ b) = J(a) J(b), just as H(a·b) = H(a) H(b).
//
// 3. SENSE. 'active': M rotates vectors, v' = M v, so the rotation is R = M. 'passive': M
//    re-expresses a fixed vector in turned axes, v_new = M v, which is the inverse turn, so
//    R = Mᵀ. Transposing the matrix is conjugating the numbers (w, v) → (w, −v), so:
//      hamilton + active  → n = q      (the lecture)
//      hamilton + passive → n = q*
//      jpl      + active  → n = q*
//      jpl      + passive → n = q      (two transposes cancel)
//    The last line is why JPL's usual passive reading gives the SAME numbers as Hamilton's active
//    one: papers that argue over "Hamilton vs JPL" often write identical quaternions.
//
// 4. FRAME. A tool's coordinates are c_tool = P c_lecture, where P is the signed permutation whose
//    ROW i is the lecture direction of the tool's axis i (AxisFrame). A rotation R of the lecture
//    frame is P R Pᵀ in the tool's frame. Its quaternion keeps w and moves the vector part as a
//    PSEUDOVECTOR, v_tool = det(P) · P v: when det P = −1 (a left-handed tool), P = −P′ with P′ a
//    rotation and P R Pᵀ = P′ R P′ᵀ, which turns about P′ v = −P v by the same angle.
//    Examples (the lecture's x right, y up, z toward the viewer):
//      Unity    ['+x', '+y', '-z']  left-handed, z into the screen:  (w, x, y, z) → (w, −x, −y, z)
//      ROS      ['-z', '-x', '+y']  REP 103: x forward (into the screen), y left, z up; right-handed
//      Blender  ['+x', '-z', '+y']  z up, −y toward the viewer; right-handed
//    Unity → ROS through the lecture is ros-sharp's Unity2Ros: (x, y, z) → (z, −x, y) for a
//    position, (x, y, z, w) → (−z, x, −y, w) for a quaternion.
//
// writeQuat applies 4, then 3 (with 2), then 1; readQuat undoes them in reverse. Each step only
// swaps entries and flips signs, so writeQuat(readQuat(n, c), c) = n exactly, for every c.
import { assertFinite } from './errors';
import type { Mat3 } from './mat3';
import * as Q from './quaternion';
import type { Quat } from './quaternion';
import type { Vec3 } from './vec3';

/** Where the scalar goes when the four numbers are written out. */
export type ComponentOrder = 'wxyz' | 'xyzw';

/** Hamilton's ij = k (the lecture) or JPL's ij = −k. */
export type ProductRule = 'hamilton' | 'jpl';

/** Active: the rotation moves vectors. Passive: it re-expresses fixed vectors in turned axes (the inverse). */
export type RotationSense = 'active' | 'passive';

/** One axis of a tool's frame, named in the lecture's frame (x right, y up, z toward the viewer, right-handed). */
export type SignedAxis = '+x' | '-x' | '+y' | '-y' | '+z' | '-z';

/** A tool's frame: entry i is the lecture-frame direction of the tool's axis i (its x, y, z). */
export type AxisFrame = readonly [SignedAxis, SignedAxis, SignedAxis];

/** How a tool writes a rotation as four numbers: order, product rule, sense and axes ("Notation"). */
export interface QuatConvention {
  readonly order: ComponentOrder;
  readonly rule: ProductRule;
  readonly sense: RotationSense;
  readonly frame: AxisFrame;
}

/** The lecture's own axes, x right, y up, z toward the viewer ("Notation"): P = I. */
export const LECTURE_FRAME: AxisFrame = Object.freeze(['+x', '+y', '+z'] as const);

/** The lecture's convention ("Notation", "Action of a Quaternion"): wxyz, Hamilton, active, its frame. */
export const LECTURE_CONVENTION: QuatConvention = Object.freeze({
  order: 'wxyz',
  rule: 'hamilton',
  sense: 'active',
  frame: LECTURE_FRAME,
});

const SIGNED_AXES: readonly string[] = ['+x', '-x', '+y', '-y', '+z', '-z'];
const INDEX_OF: Readonly<Record<string, number>> = { x: 0, y: 1, z: 2 };

/** A frame as its signed permutation: P[i][axis[i]] = sign[i], and det P. */
interface Permutation {
  readonly axis: readonly [number, number, number];
  readonly sign: readonly [number, number, number];
  readonly det: number;
}

/** Checks `frame` and reads it as a signed permutation (RangeError for a malformed frame). */
function permutation(frame: AxisFrame): Permutation {
  if (!Array.isArray(frame) || frame.length !== 3 || !frame.every((a) => SIGNED_AXES.includes(a)))
    throw new RangeError(
      `not an axis frame: ${JSON.stringify(frame)}; use three of ${SIGNED_AXES.join(', ')}`,
    );
  const axis = [INDEX_OF[frame[0][1]!]!, INDEX_OF[frame[1][1]!]!, INDEX_OF[frame[2][1]!]!] as const;
  if (axis[0] === axis[1] || axis[1] === axis[2] || axis[0] === axis[2])
    throw new RangeError(
      `not an axis frame: ${frame.join(', ')} names one lecture axis twice (each must be used once)`,
    );
  const sign = [
    frame[0][0] === '-' ? -1 : 1,
    frame[1][0] === '-' ? -1 : 1,
    frame[2][0] === '-' ? -1 : 1,
  ] as const;
  // A cyclic shift of (0, 1, 2) is an even permutation; the other three are odd.
  const even = (axis[1] - axis[0] + 3) % 3 === 1;
  return { axis, sign, det: (even ? 1 : -1) * sign[0] * sign[1] * sign[2] };
}

/**
 * Throws RangeError unless `frame` names each lecture axis once, with a sign ("Notation": the
 * lecture's axes). For a frame read from a URL or a form.
 */
export function assertFrame(frame: AxisFrame): void {
  permutation(frame);
}

/** 'right' or 'left': the sign of det P for the frame's signed permutation ("Notation": right-handed axes). Throws RangeError for a malformed frame. */
export function handedness(frame: AxisFrame): 'right' | 'left' {
  return permutation(frame).det > 0 ? 'right' : 'left';
}

/** Checks every field of c (RangeError naming the bad one) and returns its frame's permutation. */
function checked(c: QuatConvention): Permutation {
  if (c.order !== 'wxyz' && c.order !== 'xyzw')
    throw new RangeError(`unknown component order ${String(c.order)}; use 'wxyz' or 'xyzw'`);
  if (c.rule !== 'hamilton' && c.rule !== 'jpl')
    throw new RangeError(`unknown product rule ${String(c.rule)}; use 'hamilton' or 'jpl'`);
  if (c.sense !== 'active' && c.sense !== 'passive')
    throw new RangeError(`unknown rotation sense ${String(c.sense)}; use 'active' or 'passive'`);
  return permutation(c.frame);
}

/** The sign applied to the vector part by c's rule and sense: −1 (conjugate) for exactly one of jpl, passive. */
const conjugateSign = (c: QuatConvention): number =>
  (c.rule === 'jpl') !== (c.sense === 'passive') ? -1 : 1;

/**
 * The lecture's rotation q (unit, lecture frame) written as four numbers in convention c
 * ("Notation"): v → det(P)·P v, conjugated for hamilton+passive or jpl+active, then ordered.
 * q is not normalised. Throws NonFiniteError for NaN or ±Infinity, RangeError for a bad c.
 */
export function writeQuat(q: Quat, c: QuatConvention): readonly [number, number, number, number] {
  Q.assertFiniteQuat('writeQuat: q', q);
  const p = checked(c);
  const f = p.det * conjugateSign(c);
  const v = [q.x, q.y, q.z];
  const x = f * p.sign[0] * v[p.axis[0]]!;
  const y = f * p.sign[1] * v[p.axis[1]]!;
  const z = f * p.sign[2] * v[p.axis[2]]!;
  return c.order === 'wxyz' ? [q.w, x, y, z] : [x, y, z, q.w];
}

/** Four numbers written in convention c, read back as the lecture's q (NOT normalised; caller decides). */
export function readQuat(n: readonly [number, number, number, number], c: QuatConvention): Quat {
  assertFinite('readQuat: n', n[0], n[1], n[2], n[3]);
  const p = checked(c);
  const [w, x, y, z] = c.order === 'wxyz' ? n : [n[3], n[0], n[1], n[2]];
  // The inverse of writeQuat: v = f Pᵀ v_tool, since Pᵀ = P⁻¹ and f = ±1 is its own inverse.
  const f = p.det * conjugateSign(c);
  const v = [0, 0, 0];
  v[p.axis[0]] = f * p.sign[0] * x;
  v[p.axis[1]] = f * p.sign[1] * y;
  v[p.axis[2]] = f * p.sign[2] * z;
  return Q.quat(w, v[0]!, v[1]!, v[2]!);
}

/** A lecture-frame vector's coordinates in a tool's frame, c_tool = P v ("Notation"). Exact: only swaps and signs. */
export function vectorToFrame(v: Vec3, frame: AxisFrame): Vec3 {
  assertFinite('vectorToFrame: v', v.x, v.y, v.z);
  const p = permutation(frame);
  const c = [v.x, v.y, v.z];
  return {
    x: p.sign[0] * c[p.axis[0]]!,
    y: p.sign[1] * c[p.axis[1]]!,
    z: p.sign[2] * c[p.axis[2]]!,
  };
}

/** A tool-frame vector's coordinates in the lecture's frame, Pᵀ v (the inverse of vectorToFrame). */
export function vectorFromFrame(v: Vec3, frame: AxisFrame): Vec3 {
  assertFinite('vectorFromFrame: v', v.x, v.y, v.z);
  const p = permutation(frame);
  const out = [0, 0, 0];
  out[p.axis[0]] = p.sign[0] * v.x;
  out[p.axis[1]] = p.sign[1] * v.y;
  out[p.axis[2]] = p.sign[2] * v.z;
  return { x: out[0]!, y: out[1]!, z: out[2]! };
}

/** A lecture-frame rotation matrix as the tool's frame sees it, P R Pᵀ ("Full Action"): entry (r, c) is sign_r sign_c R[axis_r][axis_c]. */
export function matrixToFrame(m: Mat3, frame: AxisFrame): Mat3 {
  assertFinite('matrixToFrame: m', ...m);
  const p = permutation(frame);
  const out = [0, 0, 0, 0, 0, 0, 0, 0, 0];
  for (let r = 0; r < 3; r++)
    for (let c = 0; c < 3; c++)
      out[3 * r + c] = p.sign[r]! * p.sign[c]! * m[3 * p.axis[r]! + p.axis[c]!]!;
  return out as unknown as Mat3;
}

/** A tool-frame rotation matrix back in the lecture's frame, Pᵀ M P (the inverse of matrixToFrame). */
export function matrixFromFrame(m: Mat3, frame: AxisFrame): Mat3 {
  assertFinite('matrixFromFrame: m', ...m);
  const p = permutation(frame);
  const out = [0, 0, 0, 0, 0, 0, 0, 0, 0];
  for (let r = 0; r < 3; r++)
    for (let c = 0; c < 3; c++)
      out[3 * p.axis[r]! + p.axis[c]!] = p.sign[r]! * p.sign[c]! * m[3 * r + c]!;
  return out as unknown as Mat3;
}

/** The product as rule `rule` computes it from components: hamilton = Q.multiply(a, b); jpl: ij = −k, which equals Q.multiply(b, a). */
export function productByRule(a: Quat, b: Quat, rule: ProductRule): Quat {
  if (rule === 'hamilton') return Q.multiply(a, b);
  if (rule === 'jpl') return Q.multiply(b, a); // (a0b0 − a·b, a0 b + b0 a − a × b)
  throw new RangeError(`unknown product rule ${String(rule)}; use 'hamilton' or 'jpl'`);
}
