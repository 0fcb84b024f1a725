// Tests of src/math/mat4.ts: row-major 4×4 matrices on homogeneous points (px, py, pz, pw).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as M from '../../src/math/mat4';
import type { Mat4, Vec4 } from '../../src/math/mat4';
import { expectClose } from '../support/close';
import { RUNS, component } from './arbitraries';

/** The 4×4 identity matrix. */
const IDENTITY4: Mat4 = M.mat4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);

const anyMat4: fc.Arbitrary<Mat4> = fc
  .array(component, { minLength: 16, maxLength: 16 })
  .map((a) => a as unknown as Mat4);
const anyVec4: fc.Arbitrary<Vec4> = fc.tuple(component, component, component, component);

// prettier-ignore
const A = M.mat4(
  2, 0, 1, 0,
  1, 3, 0, 1,
  0, 1, 4, 0,
  1, 0, 0, 5,
);
/** det by recursive Laplace expansion along the first row, an independent oracle. */
function laplace(m: readonly number[], n: number): number {
  if (n === 1) return m[0]!;
  let sum = 0;
  for (let c = 0; c < n; c++) {
    const minor: number[] = [];
    for (let r = 1; r < n; r++) for (let k = 0; k < n; k++) if (k !== c) minor.push(m[r * n + k]!);
    sum += (c % 2 === 0 ? 1 : -1) * m[c]! * laplace(minor, n - 1);
  }
  return sum;
}
const SWAP = M.mat4(0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1); // swaps x and y

describe('mat4', () => {
  it('identity, transpose and apply: worked examples', () => {
    expect(M.multiply(IDENTITY4, A)).toEqual(A);
    expect(M.multiply(A, IDENTITY4)).toEqual(A);
    expect(M.transpose(A)).toEqual([2, 1, 0, 1, 0, 3, 1, 0, 1, 0, 4, 0, 0, 1, 0, 5]);
    expect(M.apply(A, [1, 2, 3, 1])).toEqual([5, 8, 14, 6]);
    expect(M.apply(SWAP, [1, 2, 3, 4])).toEqual([2, 1, 3, 4]);
  });

  it('determinant: diag(1, 2, 3, 4) = 24, a swap = −1, a worked example', () => {
    expect(M.determinant(M.mat4(1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4))).toBe(24);
    expect(M.determinant(SWAP)).toBe(-1);
    expect(M.determinant(A)).toBe(124);
    fc.assert(
      fc.property(anyMat4, (m) => expectClose(M.determinant(m), laplace(m, 4), 1e-12)),
      RUNS,
    );
  });

  it('is associative, det(AB) = det A det B, (AB)p = A(Bp), det Aᵀ = det A', () => {
    fc.assert(
      fc.property(anyMat4, anyMat4, anyMat4, anyVec4, (a, b, c, p) => {
        expectClose(M.multiply(M.multiply(a, b), c), M.multiply(a, M.multiply(b, c)), 1e-11);
        expectClose(M.determinant(M.multiply(a, b)), M.determinant(a) * M.determinant(b), 1e-10);
        expectClose(M.determinant(M.transpose(a)), M.determinant(a), 1e-12);
        expectClose(M.apply(M.multiply(a, b), p), M.apply(a, M.apply(b, p)), 1e-11);
      }),
      RUNS,
    );
  });

  it('orthogonalityError: 0 for permutations, Infinity (not NaN) for NaN', () => {
    expect(M.orthogonalityError(SWAP)).toBe(0);
    expect(M.orthogonalityError(IDENTITY4)).toBe(0);
    expect(M.orthogonalityError(A)).toBeGreaterThan(1);
    expect(M.orthogonalityError([NaN, ...IDENTITY4.slice(1)] as unknown as Mat4)).toBe(Infinity);
    expect(M.matEquals(A, A)).toBe(true);
    expect(M.matEquals(A, SWAP)).toBe(false);
  });
});
