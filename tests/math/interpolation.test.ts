import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fromAxisHalfAngle } from '../../src/math/action';
import { NonFiniteError, ZeroLengthError } from '../../src/math/errors';
import { eulerToMatrix, eulerToQuat } from '../../src/math/euler';
import {
  lerpEuler,
  lerpMatrix,
  nlerp,
  nStep,
  rotationAngleBetween,
  slerp,
} from '../../src/math/interpolation';
import * as M3 from '../../src/math/mat3';
import * as Q from '../../src/math/quaternion';
import type { Quat } from '../../src/math/quaternion';
import { EPS, SEED, expectClose, expectCloseUpToSign } from '../support/close';
import { unitInterval, unitQuat, unitVec } from './arbitraries';

const RUNS = { numRuns: 1000, seed: SEED };
const PI = Math.PI;
/** The 4-D angle between unit quaternions, accurate near 0 and π. */
const angle4 = (a: Quat, b: Quat): number =>
  2 * Math.atan2(Q.length(Q.subtract(a, b)), Q.length(Q.add(a, b)));
/** Pairs including equal, nearly equal, opposite and nearly opposite quaternions. */
const quatPair = fc.oneof(
  { weight: 6, arbitrary: fc.tuple(unitQuat, unitQuat) },
  { weight: 1, arbitrary: unitQuat.map((q) => [q, q] as const) },
  { weight: 1, arbitrary: unitQuat.map((q) => [q, Q.scale(q, -1)] as const) },
  {
    weight: 2,
    arbitrary: fc
      .tuple(unitQuat, unitVec, fc.constantFrom(1e-15, 1e-9, 1e-6, 1e-3))
      .map(([q, v, h]) => [q, Q.multiply(q, fromAxisHalfAngle(v, h))] as const),
  },
);

describe('slerp ("Spherical Interpolation")', () => {
  it('is exact at its endpoints: q0 at t = 0, q1 (or −q1 on the short path) at t = 1', () => {
    fc.assert(
      fc.property(quatPair, ([a, b]) => {
        expect(slerp(a, b, 0)).toEqual(a);
        expect(slerp(a, b, 0, 'as-given')).toEqual(a);
        expect(slerp(a, b, 1, 'as-given')).toEqual(b);
        expect(slerp(a, b, 1)).toEqual(Q.dot(a, b) < 0 ? Q.scale(b, -1) : b);
      }),
      RUNS,
    );
  });

  it('stays on the unit sphere and moves at constant angular speed, both paths', () => {
    fc.assert(
      fc.property(
        quatPair,
        unitInterval,
        unitInterval,
        fc.constantFrom('shortest', 'as-given'),
        ([a, b], s, t, path) => {
          const b1 = path === 'shortest' && Q.dot(a, b) < 0 ? Q.scale(b, -1) : b;
          const total = angle4(a, b1);
          if (total > PI - 1e-6) return; // q1 = −q0: covered below, where the plane is chosen
          const ps = slerp(a, b, s, path);
          const pt = slerp(a, b, t, path);
          expect(Math.abs(Q.length(pt) - 1)).toBeLessThanOrEqual(1e-15);
          expect(Math.abs(angle4(a, pt) - t * total)).toBeLessThanOrEqual(EPS);
          expect(Math.abs(angle4(ps, pt) - Math.abs(t - s) * total)).toBeLessThanOrEqual(EPS);
          expect(Math.abs(angle4(pt, b1) - (1 - t) * total)).toBeLessThanOrEqual(EPS);
        },
      ),
      RUNS,
    );
  });

  it('the short path turns at most 180°; as-given can take the long way round', () => {
    const q0 = Q.IDENTITY;
    const q1 = Q.scale(fromAxisHalfAngle({ x: 0, y: 0, z: 1 }, PI / 3), -1); // a 120° turn, negative sign
    expect(rotationAngleBetween(q0, slerp(q0, q1, 0.5))).toBeCloseTo((2 * PI) / 3 / 2, 12);
    // As given, q0 → q1 is the 240° way round, so half way is a 120° turn the other way.
    expect(rotationAngleBetween(q0, slerp(q0, q1, 0.5, 'as-given'))).toBeCloseTo((2 * PI) / 3, 12);
  });

  it("from q to −q as given is a full extra 360° about q's own axis, without NaN", () => {
    const q = fromAxisHalfAngle({ x: 0, y: 1, z: 0 }, 0.4);
    for (const t of [0.25, 0.5, 0.75]) {
      expectClose(
        slerp(q, Q.scale(q, -1), t, 'as-given'),
        fromAxisHalfAngle({ x: 0, y: 1, z: 0 }, 0.4 + PI * t),
      );
    }
    expectClose(slerp(Q.IDENTITY, Q.quat(-1, 0, 0, 0), 0.5, 'as-given'), Q.I);
    expect(slerp(q, Q.scale(q, -1), 1, 'as-given')).toEqual(Q.scale(q, -1));
  });

  it('keeps every digit for nearly equal quaternions', () => {
    const a = fromAxisHalfAngle({ x: 1, y: 2, z: 3 }, 0.7);
    const b = Q.multiply(a, fromAxisHalfAngle({ x: 0, y: 0, z: 1 }, 1e-9));
    const mid = slerp(a, b, 0.5);
    expect(Math.abs(Q.length(mid) - 1)).toBeLessThanOrEqual(1e-15);
    expectClose(mid, Q.multiply(a, fromAxisHalfAngle({ x: 0, y: 0, z: 1 }, 5e-10)), 1e-15);
    expect(slerp(a, a, 0.3)).toEqual(a);
  });

  it('refuses NaN and ±Infinity by name instead of returning NaN', () => {
    expect(() => slerp(Q.quat(NaN, 0, 0, 0), Q.IDENTITY, 0.5)).toThrow(NonFiniteError);
    expect(() => slerp(Q.IDENTITY, Q.quat(0, Infinity, 0, 0), 0.5)).toThrow(NonFiniteError);
    expect(() => slerp(Q.IDENTITY, Q.I, NaN)).toThrow(NonFiniteError);
    expect(() => nlerp(Q.IDENTITY, Q.I, NaN)).toThrow(NonFiniteError);
    expect(() => rotationAngleBetween(Q.IDENTITY, Q.quat(NaN, 0, 0, 0))).toThrow(NonFiniteError);
    expect(() => lerpEuler({ x: 0, y: 0, z: 0 }, { x: 1, y: 1, z: 1 }, NaN)).toThrow(
      NonFiniteError,
    );
    expect(() => lerpMatrix(M3.IDENTITY3, M3.IDENTITY3, Infinity)).toThrow(NonFiniteError);
  });

  it('writes into out, which may be q0 or q1 itself', () => {
    const a = fromAxisHalfAngle({ x: 1, y: 0, z: 0 }, 0.3);
    const b = fromAxisHalfAngle({ x: 0, y: 1, z: 0 }, 1.1);
    const want = slerp(a, b, 0.4);
    const outA = { ...a };
    expect(slerp(outA, b, 0.4, 'shortest', outA)).toBe(outA);
    expect(outA).toEqual(want);
    const outB = { ...b };
    slerp(a, outB, 0.4, 'shortest', outB);
    expect(outB).toEqual(want);
  });
});

describe('nlerp', () => {
  it("has slerp's endpoints and path, but not its even speed", () => {
    fc.assert(
      fc.property(fc.tuple(unitQuat, unitQuat), unitInterval, ([a, b], t) => {
        const n = nlerp(a, b, t);
        expect(Math.abs(Q.length(n) - 1)).toBeLessThanOrEqual(1e-15);
        // On the same great circle: n is slerp at some t′ in [0, 1].
        const b1 = Q.dot(a, b) < 0 ? Q.scale(b, -1) : b;
        const total = angle4(a, b1);
        if (total < 1e-6) return;
        expectClose(n, slerp(a, b, angle4(a, n) / total), 1e-9);
      }),
      RUNS,
    );
    const a = Q.IDENTITY;
    const b = fromAxisHalfAngle({ x: 0, y: 0, z: 1 }, 1.2);
    expect(nlerp(a, b, 0)).toEqual(a);
    expect(nlerp(a, b, 1)).toEqual(b);
    expect(Math.abs(angle4(a, nlerp(a, b, 0.25)) - 0.25 * 1.2)).toBeGreaterThan(1e-3);
  });

  it('refuses to pass through 0 (q to −q as given, half way) by name', () => {
    expect(() => nlerp(Q.I, Q.scale(Q.I, -1), 0.5, 'as-given')).toThrow(ZeroLengthError);
  });
});

describe('the n-step poses ("Interpolation Hack": the ghost copies)', () => {
  it("its poses lie on slerp's path, evenly, from q0 to q1", () => {
    const q0 = eulerToQuat({ x: 0.2, y: 0.1, z: 0 }, 'XYZ', 'intrinsic');
    const q1 = eulerToQuat({ x: PI, y: PI, z: 0 }, 'XYZ', 'intrinsic');
    // r = nStep(q1 q0⁻¹, 8) applied k times to q0, as the scene's ghost copies are made.
    const r = nStep(Q.multiply(q1, Q.conjugate(q0)), 8);
    const poses = [q0];
    for (let k = 1; k <= 8; k++) poses.push(Q.multiply(r, poses[k - 1]!));
    expect(poses).toHaveLength(9);
    expect(poses[0]).toEqual(q0);
    poses.forEach((p, k) => expectCloseUpToSign(p, slerp(q0, q1, k / 8), 4 * EPS));
    const steps = poses.slice(1).map((p, k) => rotationAngleBetween(poses[k]!, p));
    for (const s of steps) expect(s).toBeCloseTo(steps[0]!, 12);
  });
});

describe('the naive lerps the app compares slerp with', () => {
  it('lerpEuler is exact at the ends and goes through (n, n, 0) ("Keyframe Interpolation")', () => {
    const a = { x: 0, y: 0, z: 0 };
    const b = { x: PI, y: PI, z: 0 };
    expect(lerpEuler(a, b, 0)).toEqual(a);
    expect(lerpEuler(a, b, 1)).toEqual(b);
    expect(lerpEuler(a, b, 0.5)).toEqual({ x: PI / 2, y: PI / 2, z: 0 });
    // The Euler path wanders: half way it is not where slerp is half way.
    const eulerMid = eulerToQuat(lerpEuler(a, b, 0.5), 'XYZ', 'intrinsic');
    const slerpMid = slerp(Q.IDENTITY, eulerToQuat(b, 'XYZ', 'intrinsic'), 0.5);
    expect(rotationAngleBetween(eulerMid, slerpMid)).toBeGreaterThan(0.5);
  });

  it('lerpMatrix is exact at the ends and shrinks and shears in between', () => {
    fc.assert(
      fc.property(fc.tuple(unitQuat, unitQuat), unitInterval, ([a, b], t) => {
        const A = eulerToMatrix({ x: a.x, y: a.y, z: a.z }, 'ZYX', 'extrinsic');
        const B = eulerToMatrix({ x: b.x, y: b.y, z: b.z }, 'ZYX', 'extrinsic');
        expect(lerpMatrix(A, B, 0)).toEqual(A);
        expect(lerpMatrix(A, B, 1)).toEqual(B);
        expect(M3.determinant(lerpMatrix(A, B, t))).toBeLessThanOrEqual(1 + 1e-12);
      }),
      RUNS,
    );
    const half = lerpMatrix(
      M3.IDENTITY3,
      eulerToMatrix({ x: 0, y: 0, z: PI }, 'XYZ', 'intrinsic'),
      0.5,
    );
    expectClose(half, [0, 0, 0, 0, 0, 0, 0, 0, 1]);
    expect(M3.determinant(half)).toBeCloseTo(0, 15);
  });
});
