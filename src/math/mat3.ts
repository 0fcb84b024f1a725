// 3×3 matrices, row-major: [a11, a12, a13, a21, a22, a23, a31, a32, a33], written as on the
// slides ("Quaternion to Matrix", "Rot. Matrix to Quaternion": a_rc is row r, column c).
import { entriesEqual, orthogonalityErrorN } from './square-matrix';
import { writeVec3, type MutableVec3, type Vec3 } from './vec3';

/** A 3×3 matrix as a read-only 9-tuple, ROW-major: index 3(r − 1) + (c − 1) holds a_rc. */
// prettier-ignore
export type Mat3 = readonly [
  number, number, number,
  number, number, number,
  number, number, number,
];

/** A writable 3×3 matrix, for the optional destination of hot paths. */
// prettier-ignore
export type MutableMat3 = [
  number, number, number,
  number, number, number,
  number, number, number,
];

/** Builds the matrix with rows (a11 a12 a13), (a21 a22 a23), (a31 a32 a33). */
// prettier-ignore
export const mat3 = (
  a11: number, a12: number, a13: number,
  a21: number, a22: number, a23: number,
  a31: number, a32: number, a33: number,
): Mat3 => [a11, a12, a13, a21, a22, a23, a31, a32, a33];

/** The 3×3 identity matrix I. */
export const IDENTITY3: Mat3 = Object.freeze(mat3(1, 0, 0, 0, 1, 0, 0, 0, 1));

/** Writes nine entries (row-major) into `out` if given, else returns a new matrix (see writeQuat). */
// prettier-ignore
function write(
  a11: number, a12: number, a13: number,
  a21: number, a22: number, a23: number,
  a31: number, a32: number, a33: number,
  out?: MutableMat3,
): Mat3 {
  if (out === undefined) return [a11, a12, a13, a21, a22, a23, a31, a32, a33];
  out[0] = a11;
  out[1] = a12;
  out[2] = a13;
  out[3] = a21;
  out[4] = a22;
  out[5] = a23;
  out[6] = a31;
  out[7] = a32;
  out[8] = a33;
  return out;
}

/** The matrix product a·b (apply b first, then a; "Full Action"); `out` may be a or b itself. Plain, not checked (errors.ts). */
export function multiply(a: Mat3, b: Mat3, out?: MutableMat3): Mat3 {
  const a11 = a[0], a12 = a[1], a13 = a[2]; // prettier-ignore
  const a21 = a[3], a22 = a[4], a23 = a[5]; // prettier-ignore
  const a31 = a[6], a32 = a[7], a33 = a[8]; // prettier-ignore
  const b11 = b[0], b12 = b[1], b13 = b[2]; // prettier-ignore
  const b21 = b[3], b22 = b[4], b23 = b[5]; // prettier-ignore
  const b31 = b[6], b32 = b[7], b33 = b[8]; // prettier-ignore
  return write(
    a11 * b11 + a12 * b21 + a13 * b31,
    a11 * b12 + a12 * b22 + a13 * b32,
    a11 * b13 + a12 * b23 + a13 * b33,
    a21 * b11 + a22 * b21 + a23 * b31,
    a21 * b12 + a22 * b22 + a23 * b32,
    a21 * b13 + a22 * b23 + a23 * b33,
    a31 * b11 + a32 * b21 + a33 * b31,
    a31 * b12 + a32 * b22 + a33 * b32,
    a31 * b13 + a32 * b23 + a33 * b33,
    out,
  );
}

/** Mᵀ, rows and columns swapped (for a rotation, Mᵀ = M⁻¹); `out` may be m itself. Plain, not checked (errors.ts). */
export function transpose(m: Mat3, out?: MutableMat3): Mat3 {
  const a12 = m[1], a13 = m[2], a21 = m[3], a23 = m[5], a31 = m[6], a32 = m[7]; // prettier-ignore
  return write(m[0], a21, a31, a12, m[4], a32, a13, a23, m[8], out);
}

/** det M, by expansion along the first row (a rotation has det = 1). Plain, not checked (errors.ts). */
export const determinant = (m: Mat3): number =>
  m[0] * (m[4] * m[8] - m[5] * m[7]) -
  m[1] * (m[3] * m[8] - m[5] * m[6]) +
  m[2] * (m[3] * m[7] - m[4] * m[6]);

/** M v, the matrix applied to the column vector v ("Quaternion to Matrix"); `out` may be v. Plain, not checked (errors.ts). */
export function apply(m: Mat3, v: Vec3, out?: MutableVec3): Vec3 {
  const x = v.x;
  const y = v.y;
  const z = v.z;
  const rx = m[0] * x + m[1] * y + m[2] * z;
  const ry = m[3] * x + m[4] * y + m[5] * z;
  const rz = m[6] * x + m[7] * y + m[8] * z;
  return writeVec3(rx, ry, rz, out);
}

/**
 * max |MᵀM − I| over the nine entries: 0 for an orthonormal matrix (rows and columns unit and
 * perpendicular). Returns Infinity when m holds NaN or ±Infinity, never NaN.
 */
export const orthogonalityError = (m: Mat3): number => orthogonalityErrorN(m, 3);

/** True when every entry of a and b differs by at most `eps`. */
export const matEquals = (a: Mat3, b: Mat3, eps = 1e-12): boolean => entriesEqual(a, b, eps);
