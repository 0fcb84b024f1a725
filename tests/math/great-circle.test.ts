import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { rotateVector } from '../../src/math/action';
import { NonFiniteError, ZeroLengthError } from '../../src/math/errors';
import { greatCircleBasis, greatCirclePoint, rotationBetween } from '../../src/math/great-circle';
import * as Q from '../../src/math/quaternion';
import * as V from '../../src/math/vec3';
import type { Vec3 } from '../../src/math/vec3';
import { EPS, SEED, expectClose } from '../support/close';
import { unitInterval, unitVec } from './arbitraries';

const X = V.X_AXIS;
const Y = V.Y_AXIS;
const Z = V.Z_AXIS;
const neg = (v: Vec3): Vec3 => V.scale(v, -1);

/** Pairs (u, v) that include v = u, v = −u and v a hair away from −u. */
const pair = fc.oneof(
  { weight: 7, arbitrary: fc.tuple(unitVec, unitVec) },
  { weight: 1, arbitrary: unitVec.map((u) => [u, u] as const) },
  { weight: 1, arbitrary: unitVec.map((u) => [u, neg(u)] as const) },
  {
    weight: 1,
    arbitrary: fc.tuple(unitVec, fc.constantFrom(1e-3, 1e-6, 1e-9, 1e-13)).map(([u, eps]) => {
      const p = V.anyPerpendicular(u);
      return [u, V.normalize(V.add(neg(u), V.scale(p, eps)))] as const;
    }),
  },
);

describe('rotationBetween ("Great Circle Rotation")', () => {
  it('turns u onto v, about n = u × v, by the angle between them', () => {
    fc.assert(
      fc.property(pair, ([u, v]) => {
        const q = rotationBetween(u, v);
        expect(Q.isUnit(q)).toBe(true);
        expectClose(rotateVector(q, u), v, 4 * EPS);
        // The turn is the great-circle one: its axis is perpendicular to u and v.
        const axis = Q.vectorPart(q);
        expect(Math.abs(V.dot(axis, u))).toBeLessThanOrEqual(4 * EPS);
        expect(Math.abs(V.dot(axis, v))).toBeLessThanOrEqual(4 * EPS);
        // cos(turn) = u·v, with w = cos(turn/2) ≥ 0 (to rounding).
        expect(q.w).toBeGreaterThanOrEqual(-EPS);
        expect(2 * q.w * q.w - 1).toBeCloseTo(V.dot(u, v), 12);
      }),
      { numRuns: 1000, seed: SEED },
    );
  });

  it('u = v gives exactly the identity', () => {
    expect(rotationBetween(Y, Y)).toEqual(Q.IDENTITY);
  });

  it('u = −v gives a half turn about an axis perpendicular to u, not NaN', () => {
    for (const u of [X, Y, Z, neg(X), V.normalize(V.vec3(1, 2, 3))]) {
      const q = rotationBetween(u, neg(u));
      expect(q.w).toBe(0);
      expect(V.dot(Q.vectorPart(q), u)).toBeCloseTo(0, 15);
      expectClose(rotateVector(q, u), neg(u));
    }
  });

  it('is continuous towards u = −v: the axis stays n = u × v', () => {
    const u = X;
    const v = V.normalize(V.vec3(-1, 1e-7, 0));
    const q = rotationBetween(u, v);
    expectClose(Q.vectorPart(q), Z, 1e-7);
    expectClose(rotateVector(q, u), v);
  });

  it('normalizes its inputs and refuses zero vectors by name', () => {
    expectClose(
      rotationBetween(V.vec3(3, 0, 0), V.vec3(0, 0.5, 0)),
      Q.quat(Math.SQRT1_2, 0, 0, Math.SQRT1_2),
    );
    expect(() => rotationBetween(V.ZERO3, X)).toThrow(ZeroLengthError);
  });

  it('writes into out, which may be reused', () => {
    const out = { w: 9, x: 9, y: 9, z: 9 };
    expect(rotationBetween(X, Y, out)).toBe(out);
    expectClose(out, Q.quat(Math.SQRT1_2, 0, 0, Math.SQRT1_2));
    rotationBetween(X, neg(X), out);
    expect(Q.isUnit(out)).toBe(true);
  });
});

describe('greatCircleBasis: n = u × v, w = v × n', () => {
  it("is orthonormal, with n ⟂ u, v and w in their plane on u's side", () => {
    fc.assert(
      fc.property(pair, ([u, v]) => {
        const { n, w, degenerate } = greatCircleBasis(u, v);
        expect(V.length(n)).toBeCloseTo(1, 14);
        expect(V.length(w)).toBeCloseTo(1, 14);
        expect(V.dot(n, w)).toBeCloseTo(0, 14);
        expect(V.dot(w, v)).toBeCloseTo(0, 14);
        expect(V.dot(n, v)).toBeCloseTo(0, 14);
        if (!degenerate) {
          expect(V.dot(n, u)).toBeCloseTo(0, 12);
          expect(V.dot(w, u)).toBeGreaterThanOrEqual(0);
        }
      }),
      { numRuns: 1000, seed: SEED },
    );
  });

  it("is the slide's basis for u = x, v = y", () => {
    expect(greatCircleBasis(X, Y)).toEqual({ n: Z, w: X, degenerate: false });
  });

  it('flags u ∥ v, where any great circle through v fits', () => {
    expect(greatCircleBasis(X, X).degenerate).toBe(true);
    expect(greatCircleBasis(X, neg(X)).degenerate).toBe(true);
    expect(V.dot(greatCircleBasis(X, neg(X)).n, X)).toBe(0);
  });
});

describe('greatCirclePoint', () => {
  it('runs from u to v along the great circle at constant speed', () => {
    fc.assert(
      fc.property(pair, unitInterval, ([u, v], t) => {
        const p = greatCirclePoint(u, v, t);
        expect(V.length(p)).toBeCloseTo(1, 14);
        const total = Math.acos(Math.max(-1, Math.min(1, V.dot(u, v))));
        const travelled = Math.atan2(V.length(V.cross(u, p)), V.dot(u, p));
        expect(travelled).toBeCloseTo(t * total, 7);
      }),
      { numRuns: 1000, seed: SEED },
    );
    expect(() => greatCirclePoint(X, Y, NaN)).toThrow(NonFiniteError);
    expect(greatCirclePoint(X, Y, 0)).toEqual(X);
    expect(greatCirclePoint(X, Y, 1)).toEqual(Y);
    expectClose(greatCirclePoint(X, Y, 0.5), V.vec3(Math.SQRT1_2, Math.SQRT1_2, 0));
  });
});
