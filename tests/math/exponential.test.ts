import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fromAxisHalfAngle } from '../../src/math/action';
import { NonFiniteError, ZeroLengthError } from '../../src/math/errors';
import { exp, log, nStep, nthRoot, pow, sqrt } from '../../src/math/exponential';
import * as Q from '../../src/math/quaternion';
import type { Quat } from '../../src/math/quaternion';
import { EPS, SEED, expectClose } from '../support/close';
import { unitInterval, unitQuat, unitVec } from './arbitraries';

const RUNS = { numRuns: 1000, seed: SEED };
const PI = Math.PI;
/** qⁿ by n Hamilton products (the lecture's rrr…r). */
const power = (q: Quat, n: number): Quat => {
  let r = Q.IDENTITY;
  for (let k = 0; k < n; k++) r = Q.multiply(r, q);
  return r;
};
/** Any non-zero quaternion, unit or not: scaled units, negative reals, tiny vector parts. */
const anyQuat = fc.oneof(
  {
    weight: 6,
    arbitrary: fc
      .tuple(unitQuat, fc.double({ min: 1e-3, max: 1e3, noNaN: true }))
      .map(([q, s]) => Q.scale(q, s)),
  },
  {
    weight: 1,
    arbitrary: fc.constantFrom(
      Q.quat(-1, 0, 0, 0),
      Q.quat(-4, 0, 0, 0),
      Q.quat(-1, 1e-12, 0, 0),
      Q.quat(2, 0, 0, 0),
    ),
  },
);
describe('exp, log, pow, sqrt, nthRoot ("Exponential Solution")', () => {
  it('keeps a subnormal vector part pointing its way: no overflow to NaN, no axis longer than 1', () => {
    // Found by the merged generators: v/|v| of components near 5e-324 has almost no digits left.
    for (const q of [
      Q.quat(-0.25, 5e-324, 0, 5e-324),
      Q.quat(-0.0033770196328508566, 0, 0, -1.5717277847026288e-162),
      Q.quat(-1, 0, 4.94e-321, -4.94e-321),
    ]) {
      const l = log(q);
      expect(Math.hypot(l.x, l.y, l.z)).toBeCloseTo(Math.atan2(Math.hypot(q.x, q.y, q.z), q.w), 12);
      expectClose(exp(l), q, 4 * EPS);
      expectClose(Q.multiply(sqrt(q), sqrt(q)), q, 4 * EPS);
      expectClose(power(nthRoot(q, 3), 3), q, 16 * EPS);
    }
  });

  it("exp(0, θv) is the lecture's (cos θ, v sin θ)", () => {
    fc.assert(
      fc.property(unitVec, fc.double({ min: -10, max: 10, noNaN: true }), (v, theta) => {
        expectClose(
          exp(Q.quat(0, theta * v.x, theta * v.y, theta * v.z)),
          fromAxisHalfAngle(v, theta),
          1e-14,
        );
      }),
      RUNS,
    );
    expect(exp(Q.quat(1, 0, 0, 0))).toEqual(Q.quat(Math.E, 0, 0, 0));
  });

  it('exp(log q) = q for every non-zero q', () => {
    fc.assert(
      fc.property(anyQuat, (q) => expectClose(exp(log(q)), q, 4 * EPS)),
      RUNS,
    );
  });

  it('log of a unit quaternion is (0, θv), θ in [0, π]', () => {
    expectClose(log(fromAxisHalfAngle({ x: 0, y: 0, z: 2 }, 2)), Q.quat(0, 0, 0, 2));
    expectClose(log(Q.quat(-1, 0, 0, 0)), Q.quat(0, PI, 0, 0));
    expect(() => log(Q.quat(0, 0, 0, 0))).toThrow(ZeroLengthError);
    expect(() => log(Q.quat(NaN, 0, 0, 0))).toThrow(NonFiniteError);
    expect(() => exp(Q.quat(800, 0, 0, 0))).toThrow(NonFiniteError);
  });

  it('sqrt(q)² = q, with w ≥ 0, for every q', () => {
    fc.assert(
      fc.property(anyQuat, (q) => {
        const s = sqrt(q);
        expectClose(Q.multiply(s, s), q, 4 * EPS);
        expect(s.w).toBeGreaterThanOrEqual(0);
      }),
      RUNS,
    );
    expectClose(sqrt(Q.quat(-4, 0, 0, 0)), Q.quat(0, 2, 0, 0));
    expect(sqrt(Q.quat(0, 0, 0, 0))).toEqual(Q.quat(0, 0, 0, 0));
  });

  it('pow(q, s) pow(q, t) = pow(q, s + t), pow(q, 1) = q, pow(q, 0) = 1', () => {
    fc.assert(
      fc.property(unitQuat, unitInterval, unitInterval, (q, s, t) => {
        expectClose(Q.multiply(pow(q, s), pow(q, t)), pow(q, s + t), 4 * EPS);
        expectClose(pow(q, 1), q, 4 * EPS);
        expectClose(pow(q, 0), Q.IDENTITY);
      }),
      RUNS,
    );
  });

  it('nthRoot(q, n)ⁿ = q', () => {
    fc.assert(
      fc.property(anyQuat, fc.integer({ min: 1, max: 12 }), (q, n) =>
        expectClose(power(nthRoot(q, n), n), q, 16 * EPS),
      ),
      RUNS,
    );
    expect(() => nthRoot(Q.I, 0)).toThrow(RangeError);
    expect(() => nthRoot(Q.I, 2.5)).toThrow(RangeError);
  });
});

describe('the n-step r = (cos θ/n, v sin θ/n) ("Interpolation Hack")', () => {
  it("is the lecture's formula, and rⁿ = q", () => {
    fc.assert(
      fc.property(
        unitVec,
        fc.double({ min: 0, max: PI, noNaN: true }),
        fc.integer({ min: 1, max: 50 }),
        (v, theta, n) => {
          const q = fromAxisHalfAngle(v, theta);
          const r = nStep(q, n);
          expectClose(r, fromAxisHalfAngle(v, theta / n), 4 * EPS);
          expectClose(power(r, n), q, 64 * EPS);
        },
      ),
      RUNS,
    );
  });

  it('handles θ = 0 and θ = π (q = −1) without NaN', () => {
    expect(nStep(Q.IDENTITY, 7)).toEqual(Q.IDENTITY);
    expectClose(power(nStep(Q.quat(-1, 0, 0, 0), 4), 4), Q.quat(-1, 0, 0, 0));
    expect(() => nStep(Q.I, -3)).toThrow(RangeError);
  });
});
