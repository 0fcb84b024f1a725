// Quaternions q = (w, x, y, z) = w + xi + yj + zk, scalar first as in the lecture.
// Slides "Quaternion Operations" to "Norm & Inverse".
import { assertFinite, NonFiniteError, ZeroLengthError } from './errors';
import type { Vec3 } from './vec3';

/** A quaternion (w, x, y, z): w is the scalar part, (x, y, z) the vector part ("Notation"). */
export interface Quat {
  readonly w: number;
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** A writable quaternion, for the optional destination of hot paths. */
export type MutableQuat = { -readonly [K in keyof Quat]: Quat[K] };

/** Builds q = (w, x, y, z) from its components ("Notation"). */
export const quat = (w: number, x: number, y: number, z: number): Quat => ({ w, x, y, z });

/** The scalar s as the quaternion (s, 0) ("Notation"). */
export const fromScalar = (s: number): Quat => quat(s, 0, 0, 0);

/** The vector v as the pure quaternion (0, v) ("Notation"). */
export const fromVector = (v: Vec3): Quat => quat(0, v.x, v.y, v.z);

/** The vector part (x, y, z) of q ("Notation"). */
export const vectorPart = (q: Quat): Vec3 => ({ x: q.x, y: q.y, z: q.z });

/** The identity rotation 1 = (1, 0, 0, 0). */
export const IDENTITY: Quat = Object.freeze(quat(1, 0, 0, 0));

/** The units i, j, k ("The Fourth Coordinate"). */
export const I: Quat = Object.freeze(quat(0, 1, 0, 0));
export const J: Quat = Object.freeze(quat(0, 0, 1, 0));
export const K: Quat = Object.freeze(quat(0, 0, 0, 1));

/**
 * Writes the components into `out` if given, else returns a new quaternion: the one helper behind
 * every optional destination in src/math (internal to src/math; the app calls the named functions).
 * (`=== undefined`, not `!out`: V8 compiles `!out` on an object of unknown type to a generic
 * truthiness test.)
 */
export function writeQuat(w: number, x: number, y: number, z: number, out?: MutableQuat): Quat {
  if (out === undefined) return { w, x, y, z };
  out.w = w;
  out.x = x;
  out.y = y;
  out.z = z;
  return out;
}

/** Copies q into `out` (or a new object). */
export const copy = (q: Quat, out?: MutableQuat): Quat => writeQuat(q.w, q.x, q.y, q.z, out);

/** q1 + q2, component by component ("Quaternion Operations": addition). */
export const add = (a: Quat, b: Quat, out?: MutableQuat): Quat =>
  writeQuat(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z, out);

/** q1 − q2, component by component. */
export const subtract = (a: Quat, b: Quat, out?: MutableQuat): Quat =>
  writeQuat(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z, out);

/** s·q = (sw, s v) ("Properties": scalar multiplication commutes, sq = qs). */
export const scale = (q: Quat, s: number, out?: MutableQuat): Quat =>
  writeQuat(q.w * s, q.x * s, q.y * s, q.z * s, out);

/** The 4-D dot product w1w2 + x1x2 + y1y2 + z1z2 (cos of the angle between unit quaternions). */
export const dot = (a: Quat, b: Quat): number => a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;

/**
 * The Hamilton product a·b ("Quaternion Operations": multiplication). Not commutative.
 * In vector form ("More Multiplication"): (w1w2 − v1·v2, v1×v2 + w1v2 + w2v1).
 * `out` may be a or b itself. Throws NonFiniteError if the result is not finite (NaN or
 * ±Infinity in, or overflow), before anything is written to `out`.
 */
export function multiply(a: Quat, b: Quat, out?: MutableQuat): Quat {
  // The product goes to a scratch quaternion first, so `out` (which may be a or b) is written only
  // with a finite result, and the inputs are still there to name in the error.
  const r = multiplyUnchecked(a, b, scratch);
  // A NaN or ±Infinity anywhere in a or b reaches the sum; x·0 is 0 exactly when x is finite.
  if ((r.w + r.x + r.y + r.z) * 0 !== 0) throwNonFinite('multiply', a, b);
  return writeQuat(r.w, r.x, r.y, r.z, out);
}

/** multiply's scratch: where the product waits for its check (not shared with any other function). */
const scratch: MutableQuat = { w: 0, x: 0, y: 0, z: 0 };

/**
 * The Hamilton product as in multiply, WITHOUT its finite check ("Quaternion Operations"): the
 * one implementation of the product, which multiply checks. NaN or ±Infinity in a or b comes
 * out as NaN or ±Infinity, as with three.js's multiplyQuaternions: for hot loops over values
 * known to be finite; anywhere else use multiply. `out` is required (nothing is allocated) and
 * may be a or b itself.
 */
export function multiplyUnchecked(a: Quat, b: Quat, out: MutableQuat): Quat {
  // The slide's names: q1 = a1 + b1 i + c1 j + d1 k, q2 = a2 + b2 i + c2 j + d2 k.
  const { w: a1, x: b1, y: c1, z: d1 } = a;
  const { w: a2, x: b2, y: c2, z: d2 } = b;
  out.w = a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2; // 1
  out.x = a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2; // i
  out.y = a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2; // j
  out.z = a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2; // k
  return out;
}

/** Throws NonFiniteError naming which input of `op` was not finite (the cold path of hot functions). */
function throwNonFinite(op: string, a: Quat, b: Quat): never {
  assertFiniteQuat(`${op}: the first quaternion`, a);
  assertFiniteQuat(`${op}: the second quaternion`, b);
  throw new NonFiniteError(`${op}: the result overflowed (inputs too large to multiply)`);
}

/** q* = (w, −v) ("Conjugation"). */
export const conjugate = (q: Quat, out?: MutableQuat): Quat =>
  writeQuat(q.w, -q.x, -q.y, -q.z, out);

/**
 * N(q) = q q* = w² + x² + y² + z², the lecture's norm ("Norm & Inverse").
 * It is the SQUARED length: N(q) = |q|². See `length` for |q|.
 */
export const squaredNorm = (q: Quat): number => q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;

/** |q| = √N(q), the Euclidean length of q as a 4-vector. */
export const length = (q: Quat): number => Math.hypot(q.w, q.x, q.y, q.z);

/** Throws NonFiniteError unless all four components of q are finite. */
export const assertFiniteQuat = (what: string, q: Quat): void =>
  assertFinite(what, q.w, q.x, q.y, q.z);

/**
 * q/|q|, the unit quaternion with the direction of q ("Lemma 2": same action). Throws
 * ZeroLengthError for the zero quaternion, NonFiniteError for NaN or ±Infinity.
 */
export function normalize(q: Quat, out?: MutableQuat): Quat {
  if (out === undefined) return normalize(q, { w: 0, x: 0, y: 0, z: 0 }); // as in multiply
  const w = q.w;
  const x = q.x;
  const y = q.y;
  const z = q.z;
  const n = w * w + x * x + y * y + z * z;
  // Fast path: N(q) comfortably inside the double range, so √N(q) loses nothing.
  if (!(n > 1e-290 && n < 1e290)) return normalizeCarefully(q, out);
  const s = 1 / Math.sqrt(n);
  out.w = w * s; // all of q was read above, so out may be q itself
  out.x = x * s;
  out.y = y * s;
  out.z = z * s;
  return out;
}

/**
 * The cold path of normalize: NaN, ±Infinity, zero, or components so tiny or huge that their
 * squares under- or overflow; hypot scales internally, so (1e-200, 0, 0, 0) still gives (1, 0, 0, 0).
 */
function normalizeCarefully(q: Quat, out: MutableQuat): Quat {
  assertFiniteQuat('normalize: q', q);
  const len = length(q);
  if (len === 0)
    throw new ZeroLengthError('cannot normalize the zero quaternion: it has no direction');
  return writeQuat(q.w / len, q.x / len, q.y / len, q.z / len, out);
}

/**
 * q⁻¹ = q* / N(q) ("Norm & Inverse"), so q q⁻¹ = 1. Throws ZeroLengthError for q = 0, which
 * has no inverse because N(0) = 0.
 */
export function inverse(q: Quat, out?: MutableQuat): Quat {
  assertFiniteQuat('inverse: q', q);
  const n = squaredNorm(q);
  if (n === 0)
    throw new ZeroLengthError(
      'the zero quaternion has no inverse: N(0) = 0, and q* / N(q) divides by it',
    );
  return writeQuat(q.w / n, -q.x / n, -q.y / n, -q.z / n, out);
}

/** True when every component of a and b differs by at most `eps`. */
export const equals = (a: Quat, b: Quat, eps = 1e-12): boolean =>
  Math.abs(a.w - b.w) <= eps &&
  Math.abs(a.x - b.x) <= eps &&
  Math.abs(a.y - b.y) <= eps &&
  Math.abs(a.z - b.z) <= eps;

/**
 * True when unit quaternions a and b give the same rotation: a = b or a = −b, componentwise
 * within `eps` ("Uniqueness", corrected: q and −q act alike, ERRATA #4).
 */
export const sameRotation = (a: Quat, b: Quat, eps = 1e-12): boolean =>
  equals(a, b, eps) ||
  (Math.abs(a.w + b.w) <= eps &&
    Math.abs(a.x + b.x) <= eps &&
    Math.abs(a.y + b.y) <= eps &&
    Math.abs(a.z + b.z) <= eps);

/** True when N(q) = 1 within `eps`. */
export const isUnit = (q: Quat, eps = 1e-12): boolean => Math.abs(squaredNorm(q) - 1) <= eps;
