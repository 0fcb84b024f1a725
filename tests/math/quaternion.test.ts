// Tests of src/math/quaternion.ts: the slides "Quaternion Operations" to "Norm & Inverse".
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { NonFiniteError, ZeroLengthError } from '../../src/math/errors';
import * as Q from '../../src/math/quaternion';
import type { Quat } from '../../src/math/quaternion';
import * as V from '../../src/math/vec3';
import { EPS, expectClose } from '../support/close';
import { RUNS, anyQuat, anyVec, component, nonZeroQuat, parts, unitQuat } from './arbitraries';

const { I, J, K } = Q;
const minus = (q: Quat) => Q.scale(q, -1);
const ONE = Q.IDENTITY;

/**
 * The "More Multiplication" vector form (w1w2 − v1·v2, v1×v2 + w1v2 + w2v1), written out here
 * from vec3 operations so that it is independent of Q.multiply's component formula.
 */
function vectorFormProduct(a: Quat, b: Quat): Quat {
  const v1 = Q.vectorPart(a);
  const v2 = Q.vectorPart(b);
  const v = V.add(V.cross(v1, v2), V.add(V.scale(v2, a.w), V.scale(v1, b.w)));
  return Q.quat(a.w * b.w - V.dot(v1, v2), v.x, v.y, v.z);
}

/**
 * The component formula as the slide "Quaternion Operations" writes it, for q1 = a1 + b1 i + c1 j + d1 k
 * and q2 = a2 + b2 i + c2 j + d2 k, written out here so that a wrong sign in Q.multiply would fail.
 */
function slideProduct(q1: Quat, q2: Quat): Quat {
  const [a1, b1, c1, d1] = [q1.w, q1.x, q1.y, q1.z];
  const [a2, b2, c2, d2] = [q2.w, q2.x, q2.y, q2.z];
  return Q.quat(
    a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2,
    a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2,
    a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2,
    a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2,
  );
}

describe('worked examples ("The Fourth Coordinate")', () => {
  it('ij = k = −ji, jk = i = −kj, ki = j = −ik, exactly', () => {
    expect(parts(Q.multiply(I, J))).toEqual(parts(K));
    expect(parts(Q.multiply(J, I))).toEqual(parts(minus(K)));
    expect(parts(Q.multiply(J, K))).toEqual(parts(I));
    expect(parts(Q.multiply(K, J))).toEqual(parts(minus(I)));
    expect(parts(Q.multiply(K, I))).toEqual(parts(J));
    expect(parts(Q.multiply(I, K))).toEqual(parts(minus(J)));
  });

  it('i² = j² = k² = ijk = −1, exactly', () => {
    for (const u of [I, J, K]) expect(parts(Q.multiply(u, u))).toEqual([-1, 0, 0, 0]);
    expect(parts(Q.multiply(Q.multiply(I, J), K))).toEqual([-1, 0, 0, 0]);
  });

  it('the component formula on numbers: (1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k) = −60 + 12i + 30j + 24k', () => {
    expect(parts(Q.multiply(Q.quat(1, 2, 3, 4), Q.quat(5, 6, 7, 8)))).toEqual([-60, 12, 30, 24]);
  });

  it('q q⁻¹ = 1 for q = 1 + 2i + 3j + 4k, and N(q) = 30 is the squared length (|q| = √30)', () => {
    const q = Q.quat(1, 2, 3, 4);
    expect(Q.squaredNorm(q)).toBe(30);
    expect(Q.length(q)).toBeCloseTo(Math.sqrt(30), 14);
    expectClose(Q.multiply(q, Q.inverse(q)), ONE);
    expectClose(Q.multiply(Q.inverse(q), q), ONE);
  });

  it('notation: scalar (s, 0), vector (0, v), and the vector part', () => {
    expect(parts(Q.fromScalar(3))).toEqual([3, 0, 0, 0]);
    expect(parts(Q.fromVector(V.vec3(1, 2, 3)))).toEqual([0, 1, 2, 3]);
    expect(Q.vectorPart(Q.quat(9, 1, 2, 3))).toEqual({ x: 1, y: 2, z: 3 });
  });
});

describe('multiplication', () => {
  it('the component formula agrees with the vector form (w1w2 − v1·v2, v1×v2 + w1v2 + w2v1)', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (a, b) =>
        expectClose(Q.multiply(a, b), vectorFormProduct(a, b)),
      ),
      RUNS,
    );
  });

  it('two pure vectors multiply to (−v1·v2, v1×v2) ("Vector Multiplication", ERRATA #1)', () => {
    fc.assert(
      fc.property(anyVec, anyVec, (v1, v2) => {
        const c = V.cross(v1, v2);
        expectClose(
          Q.multiply(Q.fromVector(v1), Q.fromVector(v2)),
          Q.quat(-V.dot(v1, v2), c.x, c.y, c.z),
        );
      }),
      RUNS,
    );
  });

  it('is associative, (pq)r = p(qr)', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, anyQuat, (p, q, r) =>
        expectClose(Q.multiply(Q.multiply(p, q), r), Q.multiply(p, Q.multiply(q, r))),
      ),
      RUNS,
    );
  });

  it('distributes over addition, p(q + r) = pq + pr and (q + r)p = qp + rp', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, anyQuat, (p, q, r) => {
        expectClose(Q.multiply(p, Q.add(q, r)), Q.add(Q.multiply(p, q), Q.multiply(p, r)));
        expectClose(Q.multiply(Q.add(q, r), p), Q.add(Q.multiply(q, p), Q.multiply(r, p)));
      }),
      RUNS,
    );
  });

  it('is not commutative: pq ≠ qp happens, exactly when the vector parts are not parallel', () => {
    let differed = 0;
    fc.assert(
      fc.property(anyQuat, anyQuat, (p, q) => {
        const commutator = Q.subtract(Q.multiply(p, q), Q.multiply(q, p));
        // pq − qp = (0, 2 v1×v2): the only difference is twice the cross product of the vector parts.
        const c = V.cross(Q.vectorPart(p), Q.vectorPart(q));
        expectClose(commutator, Q.quat(0, 2 * c.x, 2 * c.y, 2 * c.z));
        if (!Q.equals(Q.multiply(p, q), Q.multiply(q, p), 1e-6)) differed++;
      }),
      RUNS,
    );
    expect(differed).toBeGreaterThan(RUNS.numRuns / 10); // fast-check favours small, often parallel, inputs
  });

  it('scalars commute with everything: sq = qs = (sw, s v) ("Properties")', () => {
    fc.assert(
      fc.property(component, anyQuat, (s, q) => {
        expectClose(Q.multiply(Q.fromScalar(s), q), Q.scale(q, s));
        expectClose(Q.multiply(q, Q.fromScalar(s)), Q.scale(q, s));
      }),
      RUNS,
    );
  });

  it('writes into out, also when out is one of the inputs', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (a, b) => {
        const expected = Q.multiply(a, b);
        const outA = { ...a };
        expect(Q.multiply(outA, b, outA)).toBe(outA);
        expect(parts(outA)).toEqual(parts(expected));
        const outB = { ...b };
        Q.multiply(a, outB, outB);
        expect(parts(outB)).toEqual(parts(expected));
        const both = { ...a };
        Q.multiply(both, both, both);
        expect(parts(both)).toEqual(parts(Q.multiply(a, a)));
      }),
      RUNS,
    );
  });

  it('throws NonFiniteError for NaN or ±Infinity, and leaves out untouched', () => {
    const out = { w: 7, x: 7, y: 7, z: 7 };
    for (const bad of [NaN, Infinity, -Infinity]) {
      for (let i = 0; i < 4; i++) {
        const c = [0.5, 0.5, 0.5, 0.5];
        c[i] = bad;
        const q = Q.quat(c[0]!, c[1]!, c[2]!, c[3]!);
        expect(() => Q.multiply(q, ONE, out)).toThrow(NonFiniteError);
        expect(() => Q.multiply(Q.quat(0, 0, 0, 0), q, out)).toThrow(NonFiniteError);
      }
    }
    expect(out).toEqual({ w: 7, x: 7, y: 7, z: 7 });
    expect(() => Q.multiply(Q.quat(1e200, 0, 0, 0), Q.quat(1e200, 0, 0, 0))).toThrow(/overflow/);
  });

  it("multiplyUnchecked is the slide's component formula and the vector form, multiply adds only its check; NaN passes through as documented", () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (a, b) => {
        const out = { w: 0, x: 0, y: 0, z: 0 };
        expect(Q.multiplyUnchecked(a, b, out)).toBe(out);
        // Independent oracles: the formula as the slide writes it, and the "More Multiplication" form.
        expectClose(out, slideProduct(a, b));
        expectClose(out, vectorFormProduct(a, b));
        expect(out).toEqual(Q.multiply(a, b));
        const alias = { ...a };
        Q.multiplyUnchecked(alias, b, alias);
        expect(alias).toEqual(out);
      }),
      RUNS,
    );
    const out = { w: 0, x: 0, y: 0, z: 0 };
    Q.multiplyUnchecked(Q.quat(NaN, 0, 0, 0), ONE, out);
    expect(Number.isNaN(out.w)).toBe(true);
  });
});

describe('conjugate, N(q) and inverse ("Conjugation", "Norm & Inverse")', () => {
  it('(w, v)* = (w, −v), and q + q* = (2w, 0)', () => {
    expect(parts(Q.conjugate(Q.quat(1, 2, -3, 4)))).toEqual([1, -2, 3, -4]);
    fc.assert(
      fc.property(anyQuat, (q) => expectClose(Q.add(q, Q.conjugate(q)), Q.quat(2 * q.w, 0, 0, 0))),
      RUNS,
    );
  });

  it('(pq)* = q* p* (the slide calls it anti-commutativity; it is the conjugate of a product, ERRATA #2)', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (p, q) =>
        expectClose(Q.conjugate(Q.multiply(p, q)), Q.multiply(Q.conjugate(q), Q.conjugate(p))),
      ),
      RUNS,
    );
  });

  it('N(q) = q q* = q* q = w² + v·v, N(q*) = N(q), and N(pq) = N(p) N(q)', () => {
    fc.assert(
      fc.property(anyQuat, anyQuat, (p, q) => {
        const n = Q.squaredNorm(q);
        expectClose(Q.multiply(q, Q.conjugate(q)), Q.quat(n, 0, 0, 0));
        expectClose(Q.multiply(Q.conjugate(q), q), Q.quat(n, 0, 0, 0));
        expect(Q.squaredNorm(Q.conjugate(q))).toBe(n);
        const npq = Q.squaredNorm(Q.multiply(p, q));
        expect(Math.abs(npq - Q.squaredNorm(p) * n)).toBeLessThanOrEqual(EPS * Math.max(1, npq));
      }),
      RUNS,
    );
  });

  it('q⁻¹ = q*/N(q), so q q⁻¹ = q⁻¹ q = 1; for unit q, q⁻¹ = q*', () => {
    fc.assert(
      fc.property(nonZeroQuat, unitQuat, (q, u) => {
        expectClose(Q.multiply(q, Q.inverse(q)), ONE, 1e-9);
        expectClose(Q.multiply(Q.inverse(q), q), ONE, 1e-9);
        expectClose(Q.inverse(u), Q.conjugate(u));
      }),
      RUNS,
    );
  });

  it('the zero quaternion has no inverse and no direction: named errors, never NaN', () => {
    const zero = Q.quat(0, 0, 0, 0);
    expect(() => Q.inverse(zero)).toThrow(ZeroLengthError);
    expect(() => Q.inverse(zero)).toThrow(/N\(0\) = 0/);
    expect(() => Q.normalize(zero)).toThrow(ZeroLengthError);
    expect(() => Q.inverse(Q.quat(NaN, 0, 0, 1))).toThrow(NonFiniteError);
    expect(() => Q.normalize(Q.quat(1, Infinity, 0, 0))).toThrow(NonFiniteError);
  });

  it('conjugate and inverse may write into their input', () => {
    const q = Q.quat(1, 2, 3, 4);
    const c = { ...q };
    Q.conjugate(c, c);
    expect(parts(c)).toEqual([1, -2, -3, -4]);
    const inv = { ...q };
    Q.inverse(inv, inv);
    expectClose(inv, Q.inverse(q));
  });
});

describe('add, subtract, scale, dot, normalize', () => {
  it('work component by component, with out aliasing an input', () => {
    const a = Q.quat(1, 2, 3, 4);
    const b = Q.quat(0.5, -1, 2, 0);
    expect(parts(Q.add(a, b))).toEqual([1.5, 1, 5, 4]);
    expect(parts(Q.subtract(a, b))).toEqual([0.5, 3, 1, 4]);
    expect(parts(Q.scale(a, 2))).toEqual([2, 4, 6, 8]);
    expect(Q.dot(a, b)).toBe(0.5 - 2 + 6);
    const o = { ...a };
    Q.add(o, b, o);
    Q.subtract(o, b, o);
    Q.scale(o, 3, o);
    expect(parts(o)).toEqual([3, 6, 9, 12]);
    expect(parts(Q.copy(a))).toEqual(parts(a));
  });

  it('normalize gives a unit quaternion in the same direction, also for tiny and huge q', () => {
    fc.assert(
      fc.property(nonZeroQuat, (q) => {
        const u = Q.normalize(q);
        expect(Q.isUnit(u, 1e-14)).toBe(true);
        expectClose(Q.scale(u, Q.length(q)), q);
      }),
      RUNS,
    );
    expect(parts(Q.normalize(Q.quat(1e-200, 0, 0, 0)))).toEqual([1, 0, 0, 0]);
    expect(parts(Q.normalize(Q.quat(0, 0, -3e200, 0)))).toEqual([0, 0, -1, 0]);
    expectClose(Q.normalize(Q.quat(3e-170, 4e-170, 0, 0)), Q.quat(0.6, 0.8, 0, 0));
    const o = Q.quat(0, 3, 0, 4) as Q.MutableQuat;
    Q.normalize(o, o);
    expectClose(o, Q.quat(0, 0.6, 0, 0.8));
  });

  it('normalizeUnchecked is q/|q| in range, normalize adds only its range check; out of range it loses the result, as documented', () => {
    fc.assert(
      fc.property(nonZeroQuat, (q) => {
        fc.pre(Q.squaredNorm(q) > 1e-290 && Q.squaredNorm(q) < 1e290);
        const out = { w: 0, x: 0, y: 0, z: 0 };
        expect(Q.normalizeUnchecked(q, out)).toBe(out);
        expect(out).toEqual(Q.normalize(q));
        const alias = { ...q };
        Q.normalizeUnchecked(alias, alias);
        expect(alias).toEqual(out);
      }),
      RUNS,
    );
    const out = { w: 0, x: 0, y: 0, z: 0 };
    Q.normalizeUnchecked(Q.quat(0, 0, 0, 0), out);
    expect(Number.isNaN(out.w)).toBe(true);
    Q.normalizeUnchecked(Q.quat(1e200, 0, 0, 0), out); // N(q) overflows: the direction is lost
    expect(out.w).toBe(0);
  });
});

describe('equals and sameRotation', () => {
  it('equals compares within a tolerance', () => {
    expect(Q.equals(Q.quat(1, 0, 0, 0), Q.quat(1 + 1e-13, 0, 0, 0))).toBe(true);
    expect(Q.equals(Q.quat(1, 0, 0, 0), Q.quat(1 + 1e-9, 0, 0, 0))).toBe(false);
    expect(Q.equals(Q.quat(1, 0, 0, 0), Q.quat(1 + 1e-9, 0, 0, 0), 1e-8)).toBe(true);
    expect(Q.equals(Q.quat(NaN, 0, 0, 0), Q.quat(NaN, 0, 0, 0))).toBe(false);
  });

  it('sameRotation is sign-blind: q and −q are the same rotation (ERRATA #4), other q are not', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expect(Q.sameRotation(q, q)).toBe(true);
        expect(Q.sameRotation(q, minus(q))).toBe(true);
        expect(Q.sameRotation(q, Q.multiply(q, I))).toBe(false); // differs by a 180° turn
      }),
      RUNS,
    );
  });

  it('isUnit checks N(q) = 1', () => {
    expect(Q.isUnit(Q.IDENTITY)).toBe(true);
    expect(Q.isUnit(Q.quat(0.5, 0.5, 0.5, 0.5))).toBe(true);
    expect(Q.isUnit(Q.quat(1, 1, 0, 0))).toBe(false);
  });
});
