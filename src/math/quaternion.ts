// Quaternions q = (w, x, y, z) = w + xi + yj + zk, scalar first as in the lecture.
// Slides "Quaternion Operations" to "Norm & Inverse".
import { assertFinite, NonFiniteError, ZeroLengthError } from './errors';
import { binaryExponent, ldexp } from './scaling';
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

/** Copies q into `out` (or a new object). Plain: not checked (see errors.ts). */
export const copy = (q: Quat, out?: MutableQuat): Quat => writeQuat(q.w, q.x, q.y, q.z, out);

/**
 * q1 + q2, component by component ("Quaternion Operations": addition). Plain arithmetic, not
 * checked: NaN or ±Infinity passes through, and a sum beyond ±1.8e308 is ±Infinity (errors.ts).
 */
export const add = (a: Quat, b: Quat, out?: MutableQuat): Quat =>
  writeQuat(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z, out);

/** q1 − q2, component by component ("Quaternion Operations"). Plain, not checked, as add. */
export const subtract = (a: Quat, b: Quat, out?: MutableQuat): Quat =>
  writeQuat(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z, out);

/** s·q = (sw, s v) ("Properties": scalar multiplication commutes, sq = qs). Plain, not checked, as add. */
export const scale = (q: Quat, s: number, out?: MutableQuat): Quat =>
  writeQuat(q.w * s, q.x * s, q.y * s, q.z * s, out);

/**
 * The 4-D dot product w1w2 + x1x2 + y1y2 + z1z2, cos of the angle between unit quaternions
 * ("Spherical Interpolation"). Plain, not checked, as add.
 */
export const dot = (a: Quat, b: Quat): number => a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;

/**
 * The Hamilton product a·b ("Quaternion Operations": multiplication). Not commutative.
 * In vector form ("More Multiplication"): (w1w2 − v1·v2, v1×v2 + w1v2 + w2v1).
 * `out` may be a or b itself. Throws NonFiniteError if a or b is not finite, or if the product
 * itself overflows, before anything is written to `out`.
 */
export function multiply(a: Quat, b: Quat, out?: MutableQuat): Quat {
  // The product goes to a scratch quaternion first, so `out` (which may be a or b) is written only
  // with a finite result, and the inputs are still there to name in the error.
  const r = multiplyUnchecked(a, b, scratch);
  // Each component on its own: c − c is 0 exactly when c is finite, NaN for NaN or ±Infinity.
  // (Summing the components first would overflow for a finite product near 1.8e308.)
  if (!(r.w - r.w + (r.x - r.x) + (r.y - r.y) + (r.z - r.z) === 0))
    return multiplyCarefully(a, b, out ?? { w: 0, x: 0, y: 0, z: 0 });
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

/**
 * multiply's cold path: names an input that is not finite; else an intermediate product
 * overflowed, so it multiplies a·2^−j and b·2^−k (exact) and scales back by 2^(j+k), and throws
 * only if the product itself is beyond the double range.
 */
function multiplyCarefully(a: Quat, b: Quat, out: MutableQuat): Quat {
  assertFiniteQuat('multiply: the first quaternion', a);
  assertFiniteQuat('multiply: the second quaternion', b);
  const j = binaryExponent(a.w, a.x, a.y, a.z);
  const k = binaryExponent(b.w, b.x, b.y, b.z);
  const p = multiplyUnchecked(scaledBy(a, -j), scaledBy(b, -k), { w: 0, x: 0, y: 0, z: 0 });
  const r = scaledBy(p, j + k);
  if (!isFiniteQuat(r))
    throw new NonFiniteError(
      `multiply: the product of ${describe(a)} and ${describe(b)} overflows the double range`,
    );
  return writeQuat(r.w, r.x, r.y, r.z, out);
}

/** q·2^k, exactly (unless a component leaves the normal range): the scaled copies of cold paths. */
export const scaledBy = (q: Quat, k: number): Quat =>
  quat(ldexp(q.w, k), ldexp(q.x, k), ldexp(q.y, k), ldexp(q.z, k));

/** True when all four components are finite. */
export const isFiniteQuat = (q: Quat): boolean =>
  Number.isFinite(q.w) && Number.isFinite(q.x) && Number.isFinite(q.y) && Number.isFinite(q.z);

/** "(w, x, y, z)" with every digit, to name an input in an error message. */
export const describe = (q: Quat): string => `(${q.w}, ${q.x}, ${q.y}, ${q.z})`;

/** q* = (w, −v) ("Conjugation"). Plain, not checked, as add. */
export const conjugate = (q: Quat, out?: MutableQuat): Quat =>
  writeQuat(q.w, -q.x, -q.y, -q.z, out);

/**
 * N(q) = q q* = w² + x² + y² + z², the lecture's norm ("Norm & Inverse").
 * It is the SQUARED length: N(q) = |q|². See `length` for |q|. Plain, not checked: NaN passes
 * through, and the squares under- or overflow for components beyond about 1e±154.
 */
export const squaredNorm = (q: Quat): number => q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;

/**
 * |q| = √N(q), the Euclidean length of q as a 4-vector ("Norm & Inverse"). Math.hypot, so no
 * squares under- or overflow; plain, not checked: NaN passes through, and |q| > 1.8e308 is Infinity.
 */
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
  const n = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  // Fast path: N(q) comfortably inside the double range, so √N(q) loses nothing.
  if (!(n > 1e-290 && n < 1e290)) return normalizeCarefully(q, out);
  return normalizeUnchecked(q, out);
}

/**
 * q/|q| as in normalize, WITHOUT its range check ("Lemma 2"): the one implementation of the
 * formula, which normalize guards. Right for 1e-145 < |q| < 1e145; the zero quaternion gives NaN,
 * and beyond that range digits or the whole result are lost, as with three.js's normalize: for hot
 * loops over values known to be in range; anywhere else use normalize. `out` is required and may
 * be q itself.
 */
export function normalizeUnchecked(q: Quat, out: MutableQuat): Quat {
  const w = q.w;
  const x = q.x;
  const y = q.y;
  const z = q.z;
  const s = 1 / Math.sqrt(w * w + x * x + y * y + z * z);
  out.w = w * s; // all of q was read above, so out may be q itself
  out.x = x * s;
  out.y = y * s;
  out.z = z * s;
  return out;
}

/**
 * The cold path of normalize: NaN, ±Infinity, zero, or components so tiny or huge that their
 * squares under- or overflow. q·2^−k (exact) has components near 1, so (1e-200, 0, 0, 0) and
 * (1.5e308, 1.5e308, 0, 0) have a length, and subnormal components keep all their digits.
 */
function normalizeCarefully(q: Quat, out: MutableQuat): Quat {
  assertFiniteQuat('normalize: q', q);
  const s = scaledBy(q, -binaryExponent(q.w, q.x, q.y, q.z));
  const len = length(s);
  if (len === 0)
    throw new ZeroLengthError('cannot normalize the zero quaternion: it has no direction');
  return writeQuat(s.w / len, s.x / len, s.y / len, s.z / len, out);
}

/**
 * q⁻¹ = q* / N(q) ("Norm & Inverse"), so q q⁻¹ = 1. Throws ZeroLengthError for q = 0, which
 * has no inverse because N(0) = 0, and NonFiniteError when q⁻¹ is beyond the double range
 * (|q| below about 5.6e-309).
 */
export function inverse(q: Quat, out?: MutableQuat): Quat {
  assertFiniteQuat('inverse: q', q);
  const n = squaredNorm(q);
  // Fast path: N(q) comfortably inside the double range, as in normalize.
  if (n > 1e-290 && n < 1e290) return writeQuat(q.w / n, -q.x / n, -q.y / n, -q.z / n, out);
  if (n === 0 && q.w === 0 && q.x === 0 && q.y === 0 && q.z === 0)
    throw new ZeroLengthError(
      'the zero quaternion has no inverse: N(0) = 0, and q* / N(q) divides by it',
    );
  // N(q) under- or overflows: q = 2^k s with s near 1, so q⁻¹ = 2^−k s* / N(s), exactly scaled.
  const k = binaryExponent(q.w, q.x, q.y, q.z);
  const s = scaledBy(q, -k);
  const m = squaredNorm(s);
  const r = scaledBy(quat(s.w / m, -s.x / m, -s.y / m, -s.z / m), -k);
  if (!isFiniteQuat(r))
    throw new NonFiniteError(`inverse: q⁻¹ of q = ${describe(q)} overflows the double range`);
  return writeQuat(r.w, r.x, r.y, r.z, out);
}

/** True when every component of a and b differs by at most `eps` ("Notation"); false for NaN. */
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

/** True when N(q) = 1 within `eps` ("Norm & Inverse": unit quaternions); false for NaN. */
export const isUnit = (q: Quat, eps = 1e-12): boolean => Math.abs(squaredNorm(q) - 1) <= eps;
