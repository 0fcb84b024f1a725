// Tests of src/math/rotation-matrix.ts: "Quaternion to Matrix" to "Rot. Matrix to Quaternion".
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as A from '../../src/math/action';
import {
  IllConditionedError,
  NonFiniteError,
  NotARotationError,
  ZeroLengthError,
} from '../../src/math/errors';
import * as M3 from '../../src/math/mat3';
import type { Mat3 } from '../../src/math/mat3';
import * as M4 from '../../src/math/mat4';
import type { Vec4 } from '../../src/math/mat4';
import * as Q from '../../src/math/quaternion';
import type { Quat } from '../../src/math/quaternion';
import * as R from '../../src/math/rotation-matrix';
import * as V from '../../src/math/vec3';
import { expectClose, expectCloseUpToSign } from '../support/close';
import { RUNS, anyQuat, anyVec, nonZeroQuat, unitQuat } from './arbitraries';

/** A quaternion as the slides' homogeneous column (px, py, pz, pw), w last, and back. */
const column = (p: Quat): Vec4 => [p.x, p.y, p.z, p.w];
const fromColumn = (c: Vec4): Quat => Q.quat(c[3], c[0], c[1], c[2]);
const q1234 = Q.quat(1, 2, 3, 4);

describe('L(q) and R(q⁻¹) ("Left-Multiplication", "Right-Multiplication")', () => {
  it("L(q) has the slide's layout, rows (w −z y x), (z w −x y), (−y x w z), (−x −y −z w)", () => {
    // prettier-ignore
    expect(R.leftMatrix(q1234)).toEqual([
      1, -4, 3, 2,
      4, 1, -2, 3,
      -3, 2, 1, 4,
      -2, -3, -4, 1,
    ]);
  });

  it('L(q) p = q p, for any q and p', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (q, p) =>
        expectClose(fromColumn(M4.apply(R.leftMatrix(q), column(p))), Q.multiply(q, p)),
      ),
      RUNS,
    );
  });

  it("R(q⁻¹) of a unit q is the slide's final matrix (w −z y −x), (z w −x −y), (−y x w −z), (x y z w)", () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const { w, x, y, z } = q;
        // prettier-ignore
        expectClose(R.rightInverseMatrix(q), [
          w, -z, y, -x,
          z, w, -x, -y,
          -y, x, w, -z,
          x, y, z, w,
        ]);
      }),
      RUNS,
    );
  });

  it('R(q⁻¹) p = p q⁻¹ for any non-zero q; R(r) p = p r for any r', () => {
    fc.assert(
      fc.property(nonZeroQuat, anyQuat, (q, p) => {
        expectClose(
          fromColumn(M4.apply(R.rightInverseMatrix(q), column(p))),
          Q.multiply(p, Q.inverse(q)),
          1e-9,
        );
        expectClose(fromColumn(M4.apply(R.rightMatrix(q), column(p))), Q.multiply(p, q));
      }),
      RUNS,
    );
  });

  it('ERRATA #5: the slide\'s k-term "… + wp_z + wp_w" is wrong; "+ wp_z − zp_w", its matrix row, is right', () => {
    const q = Q.normalize(q1234);
    const p = Q.quat(0.7, 0.2, -0.3, 0.5); // p = (px, py, pz, pw) = (0.2, −0.3, 0.5, 0.7)
    const k = Q.multiply(p, Q.conjugate(q)).z;
    const { w, x, y, z } = q;
    expect(-y * p.x + x * p.y + w * p.z - z * p.w).toBeCloseTo(k, 15);
    expect(Math.abs(-y * p.x + x * p.y + w * p.z + w * p.w - k)).toBeGreaterThan(0.1);
  });
});

describe('the rotation matrix ("Full Action")', () => {
  it('L(q) R(q⁻¹) is toRotationMatrix4(q), for unit and non-unit q', () => {
    fc.assert(
      fc.property(nonZeroQuat, (q) =>
        expectClose(
          M4.multiply(R.leftMatrix(q), R.rightInverseMatrix(q)),
          R.toRotationMatrix4(q),
          1e-9,
        ),
      ),
      RUNS,
    );
  });

  it("has the slide's entries: w² + x² − y² − z², 2(xy − wz), …, and the last row and column (0, 0, 0, 1)", () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const { w, x, y, z } = q;
        // prettier-ignore
        const slide = [
          w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y), 0,
          2 * (x * y + w * z), w * w + y * y - x * x - z * z, 2 * (y * z - x * w), 0,
          2 * (x * z - w * y), 2 * (x * w + y * z), w * w + z * z - x * x - y * y, 0,
          0, 0, 0, 1,
        ];
        expectClose(R.toRotationMatrix4(q), slide);
        expectClose(M4.multiply(R.leftMatrix(q), R.rightInverseMatrix(q)), slide);
      }),
      RUNS,
    );
    expect(R.toRotationMatrix(Q.I)).toEqual([1, 0, 0, 0, -1, 0, 0, 0, -1]);
  });

  it('is orthonormal with determinant 1, and applying it is rotating by q', () => {
    fc.assert(
      fc.property(unitQuat, nonZeroQuat, anyVec, (q, loose, v) => {
        const m = R.toRotationMatrix(q);
        expect(M3.orthogonalityError(m)).toBeLessThan(1e-14);
        expectClose(M3.determinant(m), 1, 1e-14);
        expect(R.rotationDefect(m)).toBeLessThan(1e-14);
        expectClose(M3.apply(m, v), A.rotateVector(q, v), 1e-12 * Math.max(1, V.length(v)));
        // Any non-zero q gives the rotation of q/|q| (Lemma 2).
        expectClose(R.toRotationMatrix(loose), R.toRotationMatrix(Q.normalize(loose)), 1e-13);
      }),
      RUNS,
    );
  });

  it('writes into out; tiny q works; zero and NaN get named errors and leave out untouched', () => {
    const out = [7, 7, 7, 7, 7, 7, 7, 7, 7];
    expect(R.toRotationMatrix(Q.K, out)).toBe(out);
    expect(out).toEqual([-1, 0, 0, 0, -1, 0, 0, 0, 1]);
    expect(R.toRotationMatrix(Q.quat(1e-200, 0, 0, 1e-200))).toEqual(
      R.toRotationMatrix(Q.normalize(Q.quat(1, 0, 0, 1))),
    );
    const kept = [...out];
    expect(() => R.toRotationMatrix(Q.quat(0, 0, 0, 0), out)).toThrow(ZeroLengthError);
    expect(() => R.toRotationMatrix(Q.quat(NaN, 0, 0, 1), out)).toThrow(NonFiniteError);
    expect(() => R.toRotationMatrix(Q.quat(1, Infinity, 0, 0), out)).toThrow(NonFiniteError);
    expect(out).toEqual(kept);
  });
});

describe('back from a matrix ("Rot. Matrix to Quaternion")', () => {
  it('fromRotationMatrix round-trips every rotation, 180° turns included, with w ≥ 0', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const back = R.fromRotationMatrix(R.toRotationMatrix(q));
        expectCloseUpToSign(back, q);
        expect(back.w).toBeGreaterThanOrEqual(0);
        expect(Q.isUnit(back, 1e-14)).toBe(true);
        expectClose(R.toRotationMatrix(back), R.toRotationMatrix(q));
      }),
      RUNS,
    );
  });

  it('fromRotationMatrix writes into out, which may be any quaternion object', () => {
    const out = { w: 0, x: 0, y: 0, z: 0 };
    expect(R.fromRotationMatrix(R.toRotationMatrix(Q.J), out)).toBe(out);
    expectCloseUpToSign(out, Q.J);
  });

  it("the corrected trace formula, /(4w), agrees away from 180°; the slide's /(2w) doubles x, y, z (ERRATA #6)", () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        fc.pre(Math.abs(q.w) > 0.1);
        const m = R.toRotationMatrix(q);
        expectCloseUpToSign(R.fromRotationMatrixTrace(m), q, 1e-13);
      }),
      RUNS,
    );
    const q = A.fromAxisRotationAngle(V.vec3(1, 2, 2), 1);
    const m = R.toRotationMatrix(q);
    const w = 0.5 * Math.sqrt(m[0] + m[4] + m[8] + 1);
    expect((m[7] - m[5]) / (2 * w)).toBeCloseTo(2 * q.x, 14); // the slide: twice too big
  });

  it('the trace formula fails as w → 0: it loses digits, then throws IllConditionedError', () => {
    const axis = V.normalize(V.vec3(1, -2, 0.5));
    const errors = [1e-2, 1e-4, 1e-5].map((w) => {
      const q = Q.normalize(Q.quat(w, axis.x, axis.y, axis.z));
      const m = R.toRotationMatrix(q);
      const trace = Q.length(Q.subtract(R.fromRotationMatrixTrace(m), q));
      const robust = Q.length(Q.subtract(R.fromRotationMatrix(m), q));
      expect(robust).toBeLessThan(1e-15);
      return trace;
    });
    expect(errors[2]!).toBeGreaterThan(errors[0]!); // the error grows as w shrinks
    expect(errors[2]!).toBeGreaterThan(1e-14);
    const halfTurn = R.toRotationMatrix(Q.quat(0, axis.x, axis.y, axis.z));
    expect(() => R.fromRotationMatrixTrace(halfTurn)).toThrow(IllConditionedError);
    expect(() => R.fromRotationMatrixTrace(halfTurn)).toThrow(/w = 0/);
    expectCloseUpToSign(R.fromRotationMatrix(halfTurn), Q.quat(0, axis.x, axis.y, axis.z));
  });
});

describe('matrices that are not rotations get NotARotationError, never a garbage quaternion', () => {
  const halfway = (): Mat3 => {
    const a = R.toRotationMatrix(Q.IDENTITY);
    const b = R.toRotationMatrix(Q.K);
    return a.map((e, i) => (e + b[i]!) / 2) as unknown as Mat3; // lerping matrices shrinks them
  };
  const cases: [string, Mat3, RegExp][] = [
    ['a scaling', M3.mat3(2, 0, 0, 0, 2, 0, 0, 0, 2), /orthonormal/],
    ['a shear', M3.mat3(1, 0.5, 0, 0, 1, 0, 0, 0, 1), /orthonormal/],
    ['a reflection', M3.mat3(1, 0, 0, 0, 1, 0, 0, 0, -1), /determinant is -1.*reflection/],
    ['a halfway lerp of two rotations', halfway(), /orthonormal/],
    ['NaN', M3.mat3(NaN, 0, 0, 0, 1, 0, 0, 0, 1), /finite/],
    ['Infinity', M3.mat3(1, 0, 0, 0, Infinity, 0, 0, 0, 1), /finite/],
    ['the zero matrix', M3.mat3(0, 0, 0, 0, 0, 0, 0, 0, 0), /orthonormal/],
  ];
  for (const [name, m, message] of cases) {
    it(`${name}: a clear message from assertRotation, fromRotationMatrix and the trace formula`, () => {
      expect(() => R.assertRotation(m)).toThrow(NotARotationError);
      expect(() => R.assertRotation(m)).toThrow(message);
      const out = { w: 7, x: 7, y: 7, z: 7 };
      expect(() => R.fromRotationMatrix(m, out)).toThrow(NotARotationError);
      expect(() => R.fromRotationMatrixTrace(m)).toThrow(NotARotationError);
      expect(out).toEqual({ w: 7, x: 7, y: 7, z: 7 });
      expect(R.rotationDefect(m)).toBeGreaterThan(R.ROTATION_TOLERANCE);
    });
  }

  it('accepts rotations and small (Float32-sized) errors, and reports Infinity defect for NaN', () => {
    expect(() => R.assertRotation(M3.IDENTITY3)).not.toThrow();
    const m = R.toRotationMatrix(Q.normalize(q1234));
    expect(() =>
      R.assertRotation(Array.from(new Float32Array(m)) as unknown as Mat3),
    ).not.toThrow();
    expect(() => R.assertRotation(m.map((e) => e * (1 + 1e-4)) as unknown as Mat3)).toThrow(
      NotARotationError,
    );
    expect(R.rotationDefect(M3.mat3(NaN, 0, 0, 0, 1, 0, 0, 0, 1))).toBe(Infinity);
  });
});
