// Tests of src/math/mat3.ts: row-major 3×3 matrices as written on the slides.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as M from '../../src/math/mat3';
import type { Mat3 } from '../../src/math/mat3';
import { expectClose } from '../support/close';
import { RUNS, angle, anyVec, component } from './arbitraries';

const anyMat3: fc.Arbitrary<Mat3> = fc
  .array(component, { minLength: 9, maxLength: 9 })
  .map((a) => M.mat3(a[0]!, a[1]!, a[2]!, a[3]!, a[4]!, a[5]!, a[6]!, a[7]!, a[8]!));
/** The rotation by t about the z-axis, written out by hand. */
const rotZ = (t: number): Mat3 =>
  M.mat3(Math.cos(t), -Math.sin(t), 0, Math.sin(t), Math.cos(t), 0, 0, 0, 1);

const A = M.mat3(1, 2, 3, 4, 5, 6, 7, 8, 10);
const B = M.mat3(0, 1, 0, -1, 0, 0, 0, 0, 2);

describe('mat3', () => {
  it('is row-major: mat3(a11, a12, …) puts a12 at index 1 and a21 at index 3', () => {
    expect(A[1]).toBe(2);
    expect(A[3]).toBe(4);
    expect(M.IDENTITY3).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  });

  it('multiplies rows by columns: a worked example, and I·A = A·I = A', () => {
    expect(M.multiply(A, B)).toEqual([-2, 1, 6, -5, 4, 12, -8, 7, 20]);
    expect(M.multiply(M.IDENTITY3, A)).toEqual(A);
    expect(M.multiply(A, M.IDENTITY3)).toEqual(A);
  });

  it('is associative, and det(AB) = det A · det B, det Aᵀ = det A', () => {
    fc.assert(
      fc.property(anyMat3, anyMat3, anyMat3, (a, b, c) => {
        expectClose(M.multiply(M.multiply(a, b), c), M.multiply(a, M.multiply(b, c)), 1e-11);
        expectClose(M.determinant(M.multiply(a, b)), M.determinant(a) * M.determinant(b), 1e-11);
        expectClose(M.determinant(M.transpose(a)), M.determinant(a));
      }),
      RUNS,
    );
  });

  it('determinant and transpose: worked examples', () => {
    expect(M.determinant(A)).toBe(-3);
    expect(M.determinant(M.IDENTITY3)).toBe(1);
    expect(M.determinant(M.mat3(1, 0, 0, 0, 1, 0, 0, 0, -1))).toBe(-1);
    expect(M.transpose(A)).toEqual([1, 4, 7, 2, 5, 8, 3, 6, 10]);
  });

  it('apply computes M v; (AB)v = A(Bv)', () => {
    expect(M.apply(A, { x: 1, y: 0, z: -1 })).toEqual({ x: -2, y: -2, z: -3 });
    fc.assert(
      fc.property(anyMat3, anyMat3, anyVec, (a, b, v) =>
        expectClose(M.apply(M.multiply(a, b), v), M.apply(a, M.apply(b, v)), 1e-11),
      ),
      RUNS,
    );
  });

  it('orthogonalityError is 0 for rotations, large otherwise, Infinity (not NaN) for NaN', () => {
    fc.assert(
      fc.property(angle, (t) => {
        expect(M.orthogonalityError(rotZ(t))).toBeLessThan(1e-15);
      }),
      RUNS,
    );
    expect(M.orthogonalityError(M.IDENTITY3)).toBe(0);
    expect(M.orthogonalityError(M.mat3(2, 0, 0, 0, 2, 0, 0, 0, 2))).toBe(3);
    expect(M.orthogonalityError(M.mat3(1, 1, 0, 0, 1, 0, 0, 0, 1))).toBe(1);
    expect(M.orthogonalityError(M.mat3(NaN, 0, 0, 0, 1, 0, 0, 0, 1))).toBe(Infinity);
    // A rotation's transpose is its inverse.
    expectClose(M.multiply(M.transpose(rotZ(0.7)), rotZ(0.7)), M.IDENTITY3);
  });

  it('matEquals compares within a tolerance', () => {
    expect(M.matEquals(A, [...A.slice(0, 8), 10 + 1e-13] as unknown as Mat3)).toBe(true);
    expect(M.matEquals(A, B)).toBe(false);
  });
});
