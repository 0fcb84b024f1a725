// Tests of src/math/vec3.ts: the vector part of a quaternion ("Notation", "Vector Multiplication").
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { NonFiniteError, ZeroLengthError } from '../../src/math/errors';
import * as V from '../../src/math/vec3';
import { expectClose } from '../support/close';
import { RUNS, axisVec, vecPair } from './arbitraries';

describe('vec3', () => {
  it('adds, subtracts, scales, dots and crosses as on paper', () => {
    const a = V.vec3(1, 2, 3);
    const b = V.vec3(-2, 0.5, 4);
    expect(V.add(a, b)).toEqual({ x: -1, y: 2.5, z: 7 });
    expect(V.subtract(a, b)).toEqual({ x: 3, y: 1.5, z: -1 });
    expect(V.scale(a, -2)).toEqual({ x: -2, y: -4, z: -6 });
    expect(V.dot(a, b)).toBe(-2 + 1 + 12);
    expect(V.cross(a, b)).toEqual({ x: 2 * 4 - 3 * 0.5, y: 3 * -2 - 1 * 4, z: 1 * 0.5 - 2 * -2 });
    expect(V.cross(V.X_AXIS, V.Y_AXIS)).toEqual(V.Z_AXIS);
    expect(V.cross(V.Y_AXIS, V.Z_AXIS)).toEqual(V.X_AXIS);
    expect(V.cross(V.Z_AXIS, V.X_AXIS)).toEqual(V.Y_AXIS);
    expect(V.length(V.vec3(2, 3, 6))).toBe(7);
  });

  it('a × b is perpendicular to both, and antiparallel vectors have a × b = 0', () => {
    fc.assert(
      fc.property(vecPair, ([a, b]) => {
        const c = V.cross(a, b);
        const scale = Math.max(1, V.length(a) * V.length(b));
        expect(Math.abs(V.dot(c, a)) / scale).toBeLessThan(1e-12 * Math.max(1, V.length(a)));
        expect(Math.abs(V.dot(c, b)) / scale).toBeLessThan(1e-12 * Math.max(1, V.length(b)));
      }),
      RUNS,
    );
    expect(V.length(V.cross(V.vec3(1, 2, 3), V.vec3(-2, -4, -6)))).toBe(0);
  });

  it('writes into out, also when out is an input', () => {
    const a = { x: 1, y: 2, z: 3 };
    V.cross(a, V.vec3(0, 0, 1), a);
    expect(a).toEqual({ x: 2, y: -1, z: 0 });
    V.add(a, a, a);
    V.subtract(a, V.vec3(1, 1, 1), a);
    V.scale(a, 2, a);
    expect(a).toEqual({ x: 6, y: -6, z: -2 });
    V.normalize(a, a);
    expectClose(V.length(a), 1);
  });

  it('normalize gives unit vectors, even for tiny and huge ones; zero and NaN get named errors', () => {
    fc.assert(
      fc.property(axisVec, (v) => expectClose(V.length(V.normalize(v)), 1)),
      RUNS,
    );
    expect(V.normalize(V.vec3(0, 1e-300, 0))).toEqual(V.Y_AXIS);
    expect(V.normalize(V.vec3(0, 0, 1e300))).toEqual(V.Z_AXIS);
    // Subnormal components have few digits: the direction still comes out at full precision.
    expectClose(V.normalize(V.vec3(5e-324, 0, 5e-324)), V.vec3(Math.SQRT1_2, 0, Math.SQRT1_2));
    expectClose(
      V.normalize(V.vec3(0, 4.94e-321, -4.94e-321)),
      V.vec3(0, Math.SQRT1_2, -Math.SQRT1_2),
    );
    expect(() => V.normalize(V.ZERO3)).toThrow(ZeroLengthError);
    expect(() => V.normalize(V.vec3(NaN, 0, 1))).toThrow(NonFiniteError);
    expect(() => V.normalize(V.vec3(Infinity, 0, 1))).toThrow(NonFiniteError);
  });

  it('vecEquals compares within a tolerance', () => {
    expect(V.vecEquals(V.vec3(1, 2, 3), V.vec3(1, 2, 3 + 1e-13))).toBe(true);
    expect(V.vecEquals(V.vec3(1, 2, 3), V.vec3(1, 2, 3.001))).toBe(false);
  });

  it('anyPerpendicular is a unit vector perpendicular to any non-zero vector', () => {
    fc.assert(
      fc.property(axisVec, (v) => {
        const p = V.anyPerpendicular(v);
        expectClose(V.length(p), 1);
        expect(Math.abs(V.dot(p, v))).toBeLessThan(1e-12 * V.length(v));
      }),
      RUNS,
    );
    expect(() => V.anyPerpendicular(V.ZERO3)).toThrow(ZeroLengthError);
  });
});
