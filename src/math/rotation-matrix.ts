// Quaternions as matrices and back. Slides "Quaternion to Matrix" to "Rot. Matrix to Quaternion".
// Homogeneous points are p = (px, py, pz, pw), w LAST, as on the slides; matrices are row-major.
import { IllConditionedError, NotARotationError } from './errors';
import type { Mat3, MutableMat3 } from './mat3';
import * as M3 from './mat3';
import type { Mat4 } from './mat4';
import * as M4 from './mat4';
import * as Q from './quaternion';
import type { MutableQuat, Quat } from './quaternion';

/**
 * L(q), the matrix of p ↦ q p for p = (px, py, pz, pw) ("Left-Multiplication"):
 * rows (w −z y x), (z w −x y), (−y x w z), (−x −y −z w). Plain, not checked (errors.ts).
 */
export function leftMatrix(q: Quat): Mat4 {
  const { w, x, y, z } = q;
  // prettier-ignore
  return M4.mat4(
     w, -z,  y, x,
     z,  w, -x, y,
    -y,  x,  w, z,
    -x, -y, -z, w,
  );
}

/** R(r), the matrix of p ↦ p r for p = (px, py, pz, pw), any r ("Right-Multiplication"). Plain, not checked. */
export function rightMatrix(r: Quat): Mat4 {
  const { w, x, y, z } = r;
  // prettier-ignore
  return M4.mat4(
     w,  z, -y, x,
    -z,  w,  x, y,
     y, -x,  w, z,
    -x, -y, -z, w,
  );
}

/**
 * R(q⁻¹), the matrix of p ↦ p q⁻¹ ("Right-Multiplication"). For a unit q, q⁻¹ = q* and this is
 * the slide's final matrix, rows (w −z y −x), (z w −x −y), (−y x w −z), (x y z w); the slide's
 * q⁻¹ = (xi − yj − zk + w) and k-term "+ wp_w" are typos (ERRATA #5). Throws for q = 0.
 */
export const rightInverseMatrix = (q: Quat): Mat4 => rightMatrix(Q.inverse(q));

/**
 * The "Full Action" matrix L(q) R(q⁻¹) of p ↦ q p q⁻¹: the 3×3 rotation in the top left,
 * (0, 0, 0, 1) as the last row and column, so pw is kept ("Full Action", "Lemma 3").
 */
export function toRotationMatrix4(q: Quat): Mat4 {
  const m = toRotationMatrix(q);
  // prettier-ignore
  return M4.mat4(
    m[0], m[1], m[2], 0,
    m[3], m[4], m[5], 0,
    m[6], m[7], m[8], 0,
    0,    0,    0,    1,
  );
}

/**
 * The 3×3 rotation matrix of q ("Full Action"): 1 − 2(y² + z²), 2(xy − wz), 2(xz + wy) in the
 * first row and so on, with 2 replaced by 2/N(q), so any non-zero q gives its rotation
 * ("Lemma 2"). `out` may be any 9-element array. Throws ZeroLengthError for q = 0 and
 * NonFiniteError for NaN or ±Infinity, before writing `out`.
 */
export function toRotationMatrix(q: Quat, out?: MutableMat3 | number[]): Mat3 {
  // Settle the destination first: the body stays small enough for V8 to inline (`npm run bench`).
  if (out === undefined) return toRotationMatrix(q, [0, 0, 0, 0, 0, 0, 0, 0, 0]);
  const w = q.w;
  const x = q.x;
  const y = q.y;
  const z = q.z;
  const n = w * w + x * x + y * y + z * z;
  // Cold path: NaN, ±Infinity, 0, or N(q) under- or overflowing; normalize throws or rescales.
  if (!(n > 1e-290 && n < 1e290)) return toRotationMatrix(Q.normalize(q), out);
  const s = 2 / n; // = 2 for a unit q
  const xs = x * s;
  const ys = y * s;
  const zs = z * s;
  const wx = w * xs;
  const wy = w * ys;
  const wz = w * zs;
  const xx = x * xs;
  const xy = x * ys;
  const xz = x * zs;
  const yy = y * ys;
  const yz = y * zs;
  const zz = z * zs;
  out[0] = 1 - (yy + zz);
  out[1] = xy - wz;
  out[2] = xz + wy;
  out[3] = xy + wz;
  out[4] = 1 - (xx + zz);
  out[5] = yz - wx;
  out[6] = xz - wy;
  out[7] = yz + wx;
  out[8] = 1 - (xx + yy);
  return out as unknown as Mat3;
}

/** The default tolerance of assertRotation: generous enough for matrices stored as Float32. */
export const ROTATION_TOLERANCE = 1e-6;

/**
 * How far m is from a rotation: the root of the summed squared deviations of rows 1 and 2 from
 * unit length and perpendicularity, and of row 3 from row1 × row2 (0 exactly for a rotation; a
 * reflection, det = −1, is ≈ 2 away). Infinity when m holds NaN or ±Infinity, never NaN.
 */
export function rotationDefect(m: Mat3): number {
  const d = squaredDefect(m);
  return d <= Infinity ? Math.sqrt(d) : Infinity;
}

/** rotationDefect(m)², without the root: cheap enough for the hot path of fromRotationMatrix. */
function squaredDefect(m: Mat3): number {
  const a11 = m[0], a12 = m[1], a13 = m[2]; // prettier-ignore
  const a21 = m[3], a22 = m[4], a23 = m[5]; // prettier-ignore
  const d1 = a11 * a11 + a12 * a12 + a13 * a13 - 1; // |row 1|² − 1
  const d2 = a21 * a21 + a22 * a22 + a23 * a23 - 1; // |row 2|² − 1
  const d12 = a11 * a21 + a12 * a22 + a13 * a23; // row 1 · row 2
  const c1 = a12 * a23 - a13 * a22 - m[6]; // row1 × row2 − row 3
  const c2 = a13 * a21 - a11 * a23 - m[7];
  const c3 = a11 * a22 - a12 * a21 - m[8];
  return d1 * d1 + d2 * d2 + d12 * d12 + c1 * c1 + c2 * c2 + c3 * c3; // NaN if m holds NaN
}

/**
 * Throws NotARotationError, saying what is wrong, unless m is a rotation within `tolerance`:
 * finite, orthonormal (MᵀM = I) and with det M = +1 ("Rot. Matrix to Quaternion": "for a pure
 * rotation matrix R").
 */
export function assertRotation(m: Mat3, tolerance = ROTATION_TOLERANCE): void {
  if (rotationDefect(m) <= tolerance) return;
  if (m.length !== 9 || !m.every(Number.isFinite)) {
    throw new NotARotationError(
      `not a rotation: the matrix must hold 9 finite numbers, got [${m.join(', ')}]`,
    );
  }
  const ortho = M3.orthogonalityError(m);
  const det = M3.determinant(m);
  const why =
    ortho > tolerance
      ? `it is not orthonormal (max |MᵀM − I| = ${ortho.toExponential(2)})`
      : `its determinant is ${det.toPrecision(6)}, not 1${det < 0 ? ' (a reflection)' : ''}`;
  throw new NotARotationError(`not a rotation: ${why}; tolerance ${tolerance}`);
}

/** The smallest w the trace formula accepts by default: below it, its error grows like 1e-16/w² (w itself comes from √(4w²)), about 1e-4 at w = 1e-6. */
export const TRACE_FORMULA_MIN_W = 1e-6;

/**
 * The slide's trace formula, corrected (ERRATA #6): w = ½√(a11 + a22 + a33 + 1), then
 * x = (a32 − a23)/(4w), y = (a13 − a31)/(4w), z = (a21 − a12)/(4w) (the slide divides by 2w).
 * It FAILS as w → 0 (rotations near 180°): the division amplifies rounding, and at w = 0 it
 * divides by zero. So it throws IllConditionedError when w < minW, rather than return garbage.
 * Throws NotARotationError for a matrix that is not a rotation. The app uses fromRotationMatrix.
 */
export function fromRotationMatrixTrace(m: Mat3, minW = TRACE_FORMULA_MIN_W): Quat {
  assertRotation(m);
  const w = 0.5 * Math.sqrt(Math.max(0, m[0] + m[4] + m[8] + 1));
  if (!(w > 0 && w >= minW)) {
    throw new IllConditionedError(
      `the trace formula divides by 4w, and w = ${w.toExponential(2)} < ${minW} here ` +
        `(a rotation by nearly 180°); use fromRotationMatrix, which picks the largest of w, x, y, z`,
    );
  }
  const f = 1 / (4 * w);
  return Q.quat(w, (m[7] - m[5]) * f, (m[2] - m[6]) * f, (m[3] - m[1]) * f);
}

/**
 * The unit quaternion of rotation matrix m, robustly (Shepperd's method, ERRATA #6): of
 * 4w² = 1 + a11 + a22 + a33, 4x² = 1 + a11 − a22 − a33, 4y² = 1 − a11 + a22 − a33 and
 * 4z² = 1 − a11 − a22 + a33 it takes the largest, so it never divides by less than ½.
 * Returns the sign with w ≥ 0. Throws NotARotationError (before writing `out`) unless m is a
 * rotation within ROTATION_TOLERANCE.
 */
export function fromRotationMatrix(m: Mat3, out?: MutableQuat): Quat {
  if (!(squaredDefect(m) <= ROTATION_TOLERANCE * ROTATION_TOLERANCE)) assertRotation(m);
  return fromRotationMatrixUnchecked(m, out);
}

/**
 * Shepperd's method as in fromRotationMatrix, WITHOUT checking that m is a rotation
 * ("Rot. Matrix to Quaternion"). m is assumed to be a rotation, as three.js's
 * setFromRotationMatrix assumes: use it only for matrices built from rotations (hot paths);
 * for anything a reader typed or a product that may have drifted, use fromRotationMatrix.
 */
export function fromRotationMatrixUnchecked(m: Mat3, out?: MutableQuat): Quat {
  if (out === undefined) return fromRotationMatrixUnchecked(m, { w: 0, x: 0, y: 0, z: 0 });
  const a11 = m[0], a12 = m[1], a13 = m[2]; // prettier-ignore
  const a21 = m[3], a22 = m[4], a23 = m[5]; // prettier-ignore
  const a31 = m[6], a32 = m[7], a33 = m[8]; // prettier-ignore
  const t0 = 1 + a11 + a22 + a33; // 4w²
  const t1 = 1 + a11 - a22 - a33; // 4x²
  const t2 = 1 - a11 + a22 - a33; // 4y²
  const t3 = 1 - a11 - a22 + a33; // 4z²
  let w: number, x: number, y: number, z: number; // prettier-ignore
  if (t0 >= t1 && t0 >= t2 && t0 >= t3) {
    const r = Math.sqrt(t0); // = 2|w|; each of the other three is (difference) / (4w)
    const f = 0.5 / r;
    w = 0.5 * r;
    x = (a32 - a23) * f; // 4wx
    y = (a13 - a31) * f; // 4wy
    z = (a21 - a12) * f; // 4wz
  } else if (t1 >= t2 && t1 >= t3) {
    const r = Math.sqrt(t1);
    const f = 0.5 / r;
    x = 0.5 * r;
    w = (a32 - a23) * f; // 4wx
    y = (a12 + a21) * f; // 4xy
    z = (a13 + a31) * f; // 4xz
  } else if (t2 >= t3) {
    const r = Math.sqrt(t2);
    const f = 0.5 / r;
    y = 0.5 * r;
    w = (a13 - a31) * f; // 4wy
    x = (a12 + a21) * f; // 4xy
    z = (a23 + a32) * f; // 4yz
  } else {
    const r = Math.sqrt(t3);
    const f = 0.5 / r;
    z = 0.5 * r;
    w = (a21 - a12) * f; // 4wz
    x = (a13 + a31) * f; // 4xz
    y = (a23 + a32) * f; // 4yz
  }
  if (w < 0) {
    w = -w;
    x = -x;
    y = -y;
    z = -z;
  }
  out.w = w;
  out.x = x;
  out.y = y;
  out.z = z;
  return out;
}
