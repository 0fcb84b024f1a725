// The why-quaternions lab's formulas: float64 agrees with src/math, float32 rounds every operation,
// and the cost table says what the formulas really do (counted, and as the lecture's prose states).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { rotateVector } from '../../../src/math/action';
import * as M from '../../../src/math/mat3';
import * as Q from '../../../src/math/quaternion';
import { toRotationMatrix } from '../../../src/math/rotation-matrix';
import {
  FLOAT32,
  FLOAT64,
  countingArithmetic,
  gramSchmidt,
  matApply,
  matMultiply,
  operationCounts,
  quatMultiply,
  quatNormalize,
  quatRotateFast,
  quatRotateSandwich,
} from '../../../src/scenes/why-quaternions/logic';
import { RUNS, anyVec, unitQuat } from '../../math/arbitraries';
import { expectClose } from '../../support/close';

const isFloat32 = (x: number) => Math.fround(x) === x;

describe('the formulas in float64 are the app’s math', () => {
  it('quatMultiply is the Hamilton product, bit for bit', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        expect(quatMultiply(FLOAT64, a, b)).toEqual(Q.multiply(a, b));
      }),
      RUNS,
    );
  });
  it('matMultiply and matApply agree with mat3', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, anyVec, (a, b, p) => {
        const ma = toRotationMatrix(a);
        const mb = toRotationMatrix(b);
        expectClose([...matMultiply(FLOAT64, ma, mb)], [...M.multiply(ma, mb)]);
        expectClose(matApply(FLOAT64, ma, p), M.apply(ma, p));
      }),
      RUNS,
    );
  });
  it('both ways of rotating a point agree with rotateVector and with the matrix', () => {
    fc.assert(
      fc.property(unitQuat, anyVec, (q, p) => {
        const expected = rotateVector(q, p);
        expectClose(quatRotateFast(FLOAT64, q, p), expected, 1e-11);
        expectClose(quatRotateSandwich(FLOAT64, q, p), expected, 1e-11);
        expectClose(matApply(FLOAT64, toRotationMatrix(q), p), expected, 1e-11);
      }),
      RUNS,
    );
  });
  it('the repairs give a unit quaternion and an orthonormal matrix', () => {
    const q = Q.quat(1.001, 0.2, -0.3, 0.1);
    expect(Math.abs(Q.length(quatNormalize(FLOAT64, q)) - 1)).toBeLessThan(1e-15);
    const m = M.mat3(1.01, 0.02, 0, -0.01, 0.99, 0.03, 0, 0.01, 1.02);
    const g = gramSchmidt(FLOAT64, m);
    expect(M.orthogonalityError(g)).toBeLessThan(1e-15);
    expect(M.determinant(g)).toBeCloseTo(1, 14);
    // a rotation is left (almost) as it is
    const r = toRotationMatrix(Q.normalize(Q.quat(0.3, 0.1, 0.5, -0.2)));
    expectClose([...gramSchmidt(FLOAT64, r)], [...r], 1e-15);
  });
});

describe('float32 rounds after every operation', () => {
  it('every result is a float32 and close to the float64 one', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        const r = quatMultiply(FLOAT32, a, b);
        for (const c of [r.w, r.x, r.y, r.z]) expect(isFloat32(c)).toBe(true);
        expectClose(r, Q.multiply(a, b), 1e-6);
        const m = matMultiply(FLOAT32, toRotationMatrix(a), toRotationMatrix(b));
        expect(m.every(isFloat32)).toBe(true);
      }),
      RUNS,
    );
  });
  it('a sum that float64 keeps is lost in float32', () => {
    expect(FLOAT64.add(1, 1e-8)).not.toBe(1);
    expect(FLOAT32.add(1, 1e-8)).toBe(1);
    expect(FLOAT32.mul(0.1, 3)).toBe(Math.fround(Math.fround(0.1) * 3));
  });
});

describe('the cost table', () => {
  it('counts what the lecture’s prose says: 16 against 27 to compose, 9 against 15 to 18 to rotate a point', () => {
    const byId = Object.fromEntries(operationCounts().map((c) => [c.id, c]));
    expect(byId['compose-quat']).toMatchObject({ muls: 16, adds: 12 });
    expect(byId['compose-matrix']).toMatchObject({ muls: 27, adds: 18 });
    expect(byId['rotate-matrix']).toMatchObject({ muls: 9, adds: 6 });
    expect(byId['rotate-quat-fast']).toMatchObject({ muls: 18, adds: 12 });
    expect(byId['rotate-quat-sandwich']).toMatchObject({ muls: 32, adds: 24 });
  });
  it('the counter counts every operation once and computes the same values', () => {
    const c = countingArithmetic();
    const a = Q.normalize(Q.quat(1, 2, 3, 4));
    expect(quatMultiply(c, a, a)).toEqual(Q.multiply(a, a));
    expect(c.muls + c.adds).toBe(28);
  });
});
