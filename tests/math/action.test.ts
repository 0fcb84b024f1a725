// Tests of src/math/action.ts: "Action of a Quaternion" to "Uniqueness".
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as A from '../../src/math/action';
import { NonFiniteError, ZeroLengthError } from '../../src/math/errors';
import * as Q from '../../src/math/quaternion';
import * as V from '../../src/math/vec3';
import type { Vec3 } from '../../src/math/vec3';
import { expectClose } from '../support/close';
import {
  RUNS,
  angle,
  anyVec,
  axisVec,
  component,
  nonZeroQuat,
  unitQuat,
  vecPair,
} from './arbitraries';

const { X_AXIS, Y_AXIS, Z_AXIS } = V;
/** Tolerance scaled to the size of the rotated vectors. */
const near = (a: Vec3, b: Vec3, size: number) => expectClose(a, b, 1e-12 * Math.max(1, size));

/**
 * Rodrigues' rotation by 2θ about v̂ for unit q = (cos θ, v̂ sin θ), in q's components:
 * (w² − s·s) p + 2 (s·p) s + 2w (s × p) with s = (x, y, z). Written out here, independent of the code.
 */
function rodrigues(q: Q.Quat, p: Vec3): Vec3 {
  const { w, x, y, z } = q;
  const ss = x * x + y * y + z * z;
  const sp = x * p.x + y * p.y + z * p.z;
  return V.vec3(
    (w * w - ss) * p.x + 2 * sp * x + 2 * w * (y * p.z - z * p.y),
    (w * w - ss) * p.y + 2 * sp * y + 2 * w * (z * p.x - x * p.z),
    (w * w - ss) * p.z + 2 * sp * z + 2 * w * (x * p.y - y * p.x),
  );
}

describe('constructors: which angle is meant', () => {
  it("fromAxisHalfAngle takes the lecture's θ and turns by 2θ: θ = 45° about z takes x to y", () => {
    const q = A.fromAxisHalfAngle(Z_AXIS, Math.PI / 4);
    expectClose(q, Q.quat(Math.cos(Math.PI / 4), 0, 0, Math.sin(Math.PI / 4)));
    expectClose(A.rotateVector(q, X_AXIS), Y_AXIS);
  });

  it('fromAxisRotationAngle takes the full turn: 90° about z takes x to y', () => {
    expectClose(A.rotateVector(A.fromAxisRotationAngle(Z_AXIS, Math.PI / 2), X_AXIS), Y_AXIS);
    fc.assert(
      fc.property(axisVec, angle, (v, t) =>
        expectClose(A.fromAxisRotationAngle(v, 2 * t), A.fromAxisHalfAngle(v, t)),
      ),
      RUNS,
    );
  });

  it('normalizes the axis, and gives named errors for a zero axis or a non-finite angle', () => {
    expectClose(A.fromAxisHalfAngle(V.vec3(0, 0, 5), 0.3), A.fromAxisHalfAngle(Z_AXIS, 0.3));
    expect(() => A.fromAxisHalfAngle(V.ZERO3, 1)).toThrow(ZeroLengthError);
    expect(() => A.fromAxisRotationAngle(V.ZERO3, 1)).toThrow(ZeroLengthError);
    expect(() => A.fromAxisHalfAngle(X_AXIS, NaN)).toThrow(NonFiniteError);
    expect(() => A.fromAxisRotationAngle(X_AXIS, Infinity)).toThrow(NonFiniteError);
    expect(() => A.fromAxisHalfAngle(V.vec3(NaN, 0, 1), 1)).toThrow(NonFiniteError);
    const out = { w: 0, x: 0, y: 0, z: 0 };
    expect(A.fromAxisRotationAngle(X_AXIS, Math.PI, out)).toBe(out);
    expectClose(out, Q.quat(Math.cos(Math.PI / 2), 1, 0, 0));
  });
});

describe('the action q p q⁻¹ (the Theorem)', () => {
  it('turns a point by 2θ about v: the part along v stays, the perpendicular part turns by 2θ', () => {
    fc.assert(
      fc.property(axisVec, angle, anyVec, (axis, theta, p) => {
        const v = V.normalize(axis);
        const q = A.fromAxisHalfAngle(v, theta);
        const { along, perpendicular: w } = A.decompose(p, v);
        const turned = A.decompose(A.rotatePoint(q, p), v);
        const size = V.length(p);
        near(turned.along, along, size);
        // w' = cos 2θ w + sin 2θ (v × w), the slide's "Action on w" for a w of any length.
        const expected = V.add(
          V.scale(w, Math.cos(2 * theta)),
          V.scale(V.cross(v, w), Math.sin(2 * theta)),
        );
        near(turned.perpendicular, expected, size);
      }),
      RUNS,
    );
  });

  it('"Action on v" and "Action on w": q v q⁻¹ = v and q w q⁻¹ = cos 2θ w + sin 2θ n', () => {
    fc.assert(
      fc.property(vecPair, angle, ([u, axis], theta) => {
        fc.pre(V.length(axis) > 1e-3);
        const { v, w, n } = A.findBasis(u, axis);
        const q = A.fromAxisHalfAngle(v, theta);
        expectClose(A.rotatePoint(q, v), v);
        expectClose(
          A.rotatePoint(q, w),
          V.add(V.scale(w, Math.cos(2 * theta)), V.scale(n, Math.sin(2 * theta))),
        );
      }),
      RUNS,
    );
  });

  it('the fast formula agrees with the sandwich for unit q; the sandwich works for any non-zero q', () => {
    fc.assert(
      fc.property(unitQuat, nonZeroQuat, anyVec, (u, q, p) => {
        const size = V.length(p);
        near(A.rotateVector(u, p), A.rotatePoint(u, p), size);
        near(A.rotatePoint(q, p), A.rotateVector(Q.normalize(q), p), size * 1e2); // Lemma 2
      }),
      RUNS,
    );
  });

  it('preserves lengths and dot products (Lemma 5), and q and −q act the same (ERRATA #4)', () => {
    fc.assert(
      fc.property(unitQuat, anyVec, anyVec, (q, a, b) => {
        const ra = A.rotateVector(q, a);
        const rb = A.rotateVector(q, b);
        const size = Math.max(1, V.length(a) * V.length(b));
        expect(Math.abs(V.length(ra) - V.length(a))).toBeLessThanOrEqual(
          1e-12 * Math.max(1, V.length(a)),
        );
        expect(Math.abs(V.dot(ra, rb) - V.dot(a, b))).toBeLessThanOrEqual(1e-12 * size);
        near(A.rotateVector(Q.scale(q, -1), a), ra, V.length(a));
        near(A.rotatePoint(Q.scale(q, -1), a), A.rotatePoint(q, a), V.length(a));
      }),
      RUNS,
    );
  });

  it('Lemmas 3–5: scalars are fixed, vectors stay vectors, the homogeneous w is kept', () => {
    fc.assert(
      fc.property(nonZeroQuat, component, anyVec, (q, s, u) => {
        expectClose(A.act(q, Q.fromScalar(s)), Q.fromScalar(s), 1e-10);
        expect(Math.abs(A.act(q, Q.fromVector(u)).w)).toBeLessThan(
          1e-10 * Math.max(1, V.length(u)),
        );
        expect(A.act(q, Q.quat(s, u.x, u.y, u.z)).w).toBeCloseTo(s, 10);
      }),
      RUNS,
    );
  });

  it('rotateVector writes into out, also when out is v, and gives NonFiniteError for NaN', () => {
    const q = A.fromAxisRotationAngle(Z_AXIS, Math.PI / 2);
    const v = { x: 1, y: 0, z: 0 };
    expect(A.rotateVector(q, v, v)).toBe(v);
    expectClose(v, Y_AXIS);
    const out = { x: 7, y: 7, z: 7 };
    expect(() => A.rotateVector(Q.quat(NaN, 0, 0, 1), X_AXIS, out)).toThrow(NonFiniteError);
    expect(() => A.rotateVector(q, V.vec3(0, Infinity, 0), out)).toThrow(NonFiniteError);
    expect(out).toEqual({ x: 7, y: 7, z: 7 });
    for (let i = 0; i < 7; i++) {
      for (const bad of [NaN, Infinity, -Infinity]) {
        const c = [0.5, 0.5, 0.5, 0.5, 0, 0, 0];
        c[i] = bad;
        expect(() =>
          A.rotateVector(Q.quat(c[0]!, c[1]!, c[2]!, c[3]!), V.vec3(c[4]!, c[5]!, c[6]!)),
        ).toThrow(NonFiniteError);
      }
    }
    expect(() => A.rotatePoint(Q.quat(0, 0, 0, 0), X_AXIS)).toThrow(ZeroLengthError);
  });

  it("rotateVectorUnchecked is the sandwich q v q⁻¹ and Rodrigues' formula, rotateVector adds only its check; NaN passes through", () => {
    fc.assert(
      fc.property(unitQuat, anyVec, (q, v) => {
        const out = { x: 0, y: 0, z: 0 };
        expect(A.rotateVectorUnchecked(q, v, out)).toBe(out);
        // Independent oracles: the lecture's sandwich of two Hamilton products, and Rodrigues'
        // rotation by 2θ about the axis, written out here.
        expectClose(out, A.rotatePoint(q, v));
        expectClose(out, rodrigues(q, v));
        expect(out).toEqual(A.rotateVector(q, v));
      }),
      RUNS,
    );
    const out = { x: 0, y: 0, z: 0 };
    A.rotateVectorUnchecked(Q.IDENTITY, V.vec3(NaN, 0, 0), out);
    expect(Number.isNaN(out.x)).toBe(true);
  });
});

describe('toAxisAngle (Lemma 1)', () => {
  it('gives back q = (cos θ, v sin θ) with θ in [0, π], and rotationAngle = 2θ', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const { axis, halfAngle, rotationAngle } = A.toAxisAngle(q);
        expect(halfAngle).toBeGreaterThanOrEqual(0);
        expect(halfAngle).toBeLessThanOrEqual(Math.PI);
        expect(rotationAngle).toBe(2 * halfAngle);
        expectClose(V.length(axis), 1);
        expectClose(A.fromAxisHalfAngle(axis, halfAngle), q);
      }),
      RUNS,
    );
  });

  it('recovers axis and angle from fromAxisRotationAngle, including a 180° turn', () => {
    const r = A.toAxisAngle(A.fromAxisRotationAngle(V.vec3(0, 3, 4), 1.2));
    expectClose(r.axis, V.vec3(0, 0.6, 0.8));
    expectClose(r.rotationAngle, 1.2);
    const half = A.toAxisAngle(Q.quat(0, 0, 0, 1)); // k: 180° about z
    expect(half.halfAngle).toBe(Math.PI / 2);
    expect(half.axis).toEqual(Z_AXIS);
  });

  it('handles the identity, where sin θ = 0 and the slide divides by zero (ERRATA #3)', () => {
    const id = A.toAxisAngle(Q.IDENTITY);
    expect(id.halfAngle).toBe(0);
    expect(id.rotationAngle).toBe(0);
    expect(V.length(id.axis)).toBe(1);
    const minusOne = A.toAxisAngle(Q.quat(-1, 0, 0, 0));
    expect(minusOne.halfAngle).toBe(Math.PI); // also no turn: 2π
    expect(V.length(minusOne.axis)).toBe(1);
    // A tiny turn keeps its axis: no cancellation in atan2(|v|, w).
    const tiny = A.toAxisAngle(A.fromAxisHalfAngle(Y_AXIS, 1e-10));
    expectClose(tiny.axis, Y_AXIS);
    expect(tiny.halfAngle).toBeCloseTo(1e-10, 22);
  });

  it('rejects the zero quaternion and non-finite components', () => {
    expect(() => A.toAxisAngle(Q.quat(0, 0, 0, 0))).toThrow(ZeroLengthError);
    expect(() => A.toAxisAngle(Q.quat(NaN, 0, 0, 0))).toThrow(NonFiniteError);
  });
});

describe('decompose and findBasis ("Finding a Basis")', () => {
  it('splits p into a part along v and a part perpendicular to it', () => {
    fc.assert(
      fc.property(anyVec, axisVec, (p, axis) => {
        const { along, perpendicular } = A.decompose(p, axis);
        const size = Math.max(1, V.length(p));
        expectClose(V.add(along, perpendicular), p, 1e-12 * size);
        expect(Math.abs(V.dot(perpendicular, axis))).toBeLessThan(1e-11 * size * V.length(axis));
        expect(V.length(V.cross(along, axis))).toBeLessThan(1e-11 * size * V.length(axis));
      }),
      RUNS,
    );
    expect(A.decompose(V.vec3(1, 2, 3), V.vec3(0, 0, 2))).toEqual({
      along: V.vec3(0, 0, 3),
      perpendicular: V.vec3(1, 2, 0),
    });
    expect(() => A.decompose(X_AXIS, V.ZERO3)).toThrow(ZeroLengthError);
  });

  it('gives an orthonormal right-handed (v, w, n), w in the plane of u and v, even for u ∥ v or u = 0', () => {
    fc.assert(
      fc.property(vecPair, ([u, axis]) => {
        fc.pre(V.length(axis) > 1e-3);
        const { v, w, n } = A.findBasis(u, axis);
        for (const e of [v, w, n]) expectClose(V.length(e), 1);
        expect(Math.abs(V.dot(v, w))).toBeLessThan(1e-12);
        expect(Math.abs(V.dot(v, n))).toBeLessThan(1e-12);
        expect(Math.abs(V.dot(w, n))).toBeLessThan(1e-12);
        expectClose(V.cross(v, w), n);
        expectClose(v, V.normalize(axis));
        // w is the direction of u − (u·v)v, so u = (u·v)v + (u·w)w with no n part.
        expect(Math.abs(V.dot(u, n))).toBeLessThan(1e-11 * Math.max(1, V.length(u)));
        expect(V.dot(u, w)).toBeGreaterThanOrEqual(-1e-12);
      }),
      RUNS,
    );
    expect(A.findBasis(V.vec3(1, 0, 0), V.vec3(1, 0, 0)).w).toBeDefined();
    expect(A.findBasis(V.vec3(0, 2, 0), V.vec3(0, 0, 1))).toEqual({
      v: Z_AXIS,
      w: Y_AXIS,
      n: V.vec3(-1, 0, 0),
    });
  });
});
