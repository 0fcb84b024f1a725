// 4×4 matrices, row-major, acting on homogeneous points p = (px, py, pz, pw) with w LAST, as
// the slides lay them out ("Quaternion to Matrix" to "Full Action").
import { entriesEqual, orthogonalityErrorN } from './square-matrix';

/** A 4×4 matrix as a read-only 16-tuple, ROW-major: index 4(r − 1) + (c − 1) holds a_rc. */
// prettier-ignore
export type Mat4 = readonly [
  number, number, number, number,
  number, number, number, number,
  number, number, number, number,
  number, number, number, number,
];

/** A writable 4×4 matrix, for the optional destination. */
// prettier-ignore
export type MutableMat4 = [
  number, number, number, number,
  number, number, number, number,
  number, number, number, number,
  number, number, number, number,
];

/** A homogeneous point (px, py, pz, pw), w last ("Quaternion to Matrix"). */
export type Vec4 = readonly [number, number, number, number];

/** Builds the matrix from its 16 entries, row by row. */
// prettier-ignore
export const mat4 = (
  a11: number, a12: number, a13: number, a14: number,
  a21: number, a22: number, a23: number, a24: number,
  a31: number, a32: number, a33: number, a34: number,
  a41: number, a42: number, a43: number, a44: number,
): Mat4 => [a11, a12, a13, a14, a21, a22, a23, a24, a31, a32, a33, a34, a41, a42, a43, a44];

/** Scratch space so that multiply and transpose may write into one of their inputs. */
const scratch: MutableMat4 = [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0];

/** Copies the scratch result into `out`, or into a new matrix. */
function emit(out?: MutableMat4): Mat4 {
  const target: MutableMat4 = out ?? [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0];
  for (let i = 0; i < 16; i++) target[i] = scratch[i]!;
  return target;
}

/** The matrix product a·b (apply b first, then a); `out` may be a or b itself ("Full Action"). Plain, not checked (errors.ts). */
export function multiply(a: Mat4, b: Mat4, out?: MutableMat4): Mat4 {
  for (let r = 0; r < 4; r++) {
    for (let c = 0; c < 4; c++) {
      scratch[4 * r + c] =
        a[4 * r]! * b[c]! +
        a[4 * r + 1]! * b[4 + c]! +
        a[4 * r + 2]! * b[8 + c]! +
        a[4 * r + 3]! * b[12 + c]!;
    }
  }
  return emit(out);
}

/** Mᵀ, rows and columns swapped; `out` may be m itself ("Right-Multiplication"). Plain, not checked (errors.ts). */
export function transpose(m: Mat4, out?: MutableMat4): Mat4 {
  for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) scratch[4 * c + r] = m[4 * r + c]!;
  return emit(out);
}

/** det M, by Laplace expansion in 2×2 minors of the top two and bottom two rows. Plain, not checked (errors.ts). */
export function determinant(m: Mat4): number {
  // Minors of rows 1–2 (s) and rows 3–4 (c), columns (i, j).
  const s0 = m[0] * m[5] - m[4] * m[1];
  const s1 = m[0] * m[6] - m[4] * m[2];
  const s2 = m[0] * m[7] - m[4] * m[3];
  const s3 = m[1] * m[6] - m[5] * m[2];
  const s4 = m[1] * m[7] - m[5] * m[3];
  const s5 = m[2] * m[7] - m[6] * m[3];
  const c5 = m[10] * m[15] - m[14] * m[11];
  const c4 = m[9] * m[15] - m[13] * m[11];
  const c3 = m[9] * m[14] - m[13] * m[10];
  const c2 = m[8] * m[15] - m[12] * m[11];
  const c1 = m[8] * m[14] - m[12] * m[10];
  const c0 = m[8] * m[13] - m[12] * m[9];
  return s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
}

/** M p, the matrix applied to the homogeneous column (px, py, pz, pw) ("Quaternion to Matrix"). Plain, not checked (errors.ts). */
export function apply(m: Mat4, p: Vec4): Vec4 {
  const px = p[0];
  const py = p[1];
  const pz = p[2];
  const pw = p[3];
  return [
    m[0] * px + m[1] * py + m[2] * pz + m[3] * pw,
    m[4] * px + m[5] * py + m[6] * pz + m[7] * pw,
    m[8] * px + m[9] * py + m[10] * pz + m[11] * pw,
    m[12] * px + m[13] * py + m[14] * pz + m[15] * pw,
  ];
}

/** max |MᵀM − I| over the 16 entries (0 when orthonormal); Infinity when m holds NaN. */
export const orthogonalityError = (m: Mat4): number => orthogonalityErrorN(m, 4);

/** True when every entry of a and b differs by at most `eps`. */
export const matEquals = (a: Mat4, b: Mat4, eps = 1e-12): boolean => entriesEqual(a, b, eps);
