// three.js as an oracle for the rotations built from other things: slerp, Euler angles (both ways)
// and the rotation between two vectors, at least 10,000 seeded cases each, edge values mixed in
// (the products and matrix conversions are in three-oracle.test.ts). three.js stores quaternions as (x, y, z, w) and
// its Euler orders are intrinsic. Inputs are drawn with fc.sample (seeded) and the worst error is
// asserted once, so the test stays fast; the message names the worst case.
import fc from 'fast-check';
import { Euler, Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { rotateVector } from '../../src/math/action';
import { EULER_ORDERS, eulerToMatrix, eulerToQuat, quatToEuler } from '../../src/math/euler';
import type { EulerAngles, EulerOrder } from '../../src/math/euler';
import { rotationBetween } from '../../src/math/great-circle';
import { slerp } from '../../src/math/interpolation';
import * as Q from '../../src/math/quaternion';
import type { Quat } from '../../src/math/quaternion';
import * as V from '../../src/math/vec3';
import type { Vec3 } from '../../src/math/vec3';
import { EPS, SEED } from '../support/close';
import {
  angleGap,
  middleAngle,
  principalAngle,
  unitInterval,
  unitQuat,
  unitVec,
} from './arbitraries';

const CASES = 10_000;
const toThree = (q: Quat): Quaternion => new Quaternion(q.x, q.y, q.z, q.w);
const fromThree = (t: Quaternion): Quat => Q.quat(t.w, t.x, t.y, t.z);
const maxDiff = (a: Quat, b: Quat): number =>
  Math.max(Math.abs(a.w - b.w), Math.abs(a.x - b.x), Math.abs(a.y - b.y), Math.abs(a.z - b.z));
const signBlindDiff = (a: Quat, b: Quat): number =>
  Math.min(maxDiff(a, b), maxDiff(a, Q.scale(b, -1)));

/** Keeps the worst error seen and the case that caused it, for one readable assertion. */
class Worst {
  error = 0;
  input: unknown = null;
  see(error: number, input: unknown): void {
    if (!(error <= this.error)) {
      this.error = error; // NaN is kept, and fails the assertion
      this.input = input;
    }
  }
  expectAtMost(limit: number, what: string): void {
    expect(
      this.error,
      `${what}: worst ${this.error} at ${JSON.stringify(this.input)}`,
    ).toBeLessThanOrEqual(limit);
  }
}

describe('slerp against three.js slerpQuaternions', () => {
  it(`agrees to 1e-12 on ${CASES} seeded cases (shortest path)`, () => {
    const nearlyEqual = fc
      .tuple(unitQuat, unitVec, fc.constantFrom(1e-12, 1e-8, 1e-5, 1e-2))
      .map(
        ([q, v, h]) =>
          [
            q,
            Q.multiply(
              q,
              Q.quat(Math.cos(h), v.x * Math.sin(h), v.y * Math.sin(h), v.z * Math.sin(h)),
            ),
          ] as const,
      );
    const pairs = fc.oneof(
      { weight: 8, arbitrary: fc.tuple(unitQuat, unitQuat) },
      { weight: 1, arbitrary: nearlyEqual },
      { weight: 1, arbitrary: unitQuat.map((q) => [q, Q.scale(q, -1)] as const) },
    );
    const cases = fc.sample(fc.tuple(pairs, unitInterval), { numRuns: CASES, seed: SEED });
    const exact = new Worst();
    const nlerpBand = new Worst();
    const scratch = new Quaternion();
    let inBand = 0;
    for (const [[a, b], t] of cases) {
      const ours = slerp(a, b, t);
      const theirs = fromThree(scratch.slerpQuaternions(toThree(a), toThree(b), t));
      // three.js switches to nlerp (lerp, then normalize) when |a·b| ≥ 0.9995, a 4-D angle under
      // 1.8°: an approximation whose error grows like Ω³. Those cases get that looser bound.
      if (Math.abs(Q.dot(a, b)) >= 0.9995) {
        inBand++;
        nlerpBand.see(maxDiff(ours, theirs), { a, b, t });
      } else exact.see(maxDiff(ours, theirs), { a, b, t });
    }
    exact.expectAtMost(EPS, 'slerp vs three.js');
    nlerpBand.expectAtMost(2e-6, 'slerp vs three.js nlerp band');
    expect(inBand).toBeGreaterThan(500);
  });
});

/** Angles for an order: outer angles in [−π, π], the middle angle in [−π/2, π/2], near lock mixed in. */
const anglesFor = (order: EulerOrder): fc.Arbitrary<EulerAngles> =>
  fc.tuple(principalAngle, principalAngle, middleAngle).map(([a, b, m]) => {
    const middle = order[1]!.toLowerCase() as 'x' | 'y' | 'z';
    const [p, q] = (['x', 'y', 'z'] as const).filter((k) => k !== middle);
    return { [p]: a, [q]: b, [middle]: m } as unknown as EulerAngles;
  });
const reversed = (order: EulerOrder): EulerOrder => [...order].reverse().join('') as EulerOrder;

describe.each(EULER_ORDERS)(
  'Euler order %s against three.js (whose orders are intrinsic)',
  (order) => {
    const cases = fc.sample(anglesFor(order), { numRuns: CASES, seed: SEED });

    it(`angles → quaternion and matrix agree to 1e-12 on ${CASES} cases, intrinsic and extrinsic`, () => {
      const quat = new Worst();
      const extrinsic = new Worst();
      const matrix = new Worst();
      const q3 = new Quaternion();
      const m4 = new Matrix4();
      for (const a of cases) {
        quat.see(
          signBlindDiff(
            eulerToQuat(a, order, 'intrinsic'),
            fromThree(q3.setFromEuler(new Euler(a.x, a.y, a.z, order))),
          ),
          a,
        );
        const rev = new Euler(a.x, a.y, a.z, reversed(order));
        extrinsic.see(
          signBlindDiff(eulerToQuat(a, order, 'extrinsic'), fromThree(q3.setFromEuler(rev))),
          a,
        );
        const m = eulerToMatrix(a, order, 'intrinsic');
        const te = m4.makeRotationFromEuler(new Euler(a.x, a.y, a.z, order)).elements; // column-major
        for (let r = 0; r < 3; r++)
          for (let c = 0; c < 3; c++) matrix.see(Math.abs(m[3 * r + c]! - te[4 * c + r]!), a);
      }
      quat.expectAtMost(EPS, `eulerToQuat ${order} intrinsic`);
      extrinsic.expectAtMost(EPS, `eulerToQuat ${order} extrinsic = three.js ${reversed(order)}`);
      matrix.expectAtMost(EPS, `eulerToMatrix ${order}`);
    });

    it(`quaternion → angles agree with Euler.setFromQuaternion on ${CASES} cases`, () => {
      const angles = new Worst();
      const extrinsic = new Worst();
      const nearLock = new Worst();
      const oursNearLock = new Worst();
      const e3 = new Euler();
      for (const a of cases) {
        const q = eulerToQuat(a, order, 'intrinsic');
        const ours = quatToEuler(q, order, 'intrinsic').angles;
        const theirs = e3.setFromQuaternion(toThree(q), order);
        const middle = order[1]!.toLowerCase() as 'x' | 'y' | 'z';
        // three.js reads the middle angle by asin and treats |sin| ≥ 0.9999999 (within 0.026° of
        // ±90°) as gimbal lock, setting the last angle to 0. In that band it approximates: compare
        // the rotations its angles give, with a bound of the band's size, and check ours exactly.
        if (Math.abs(Math.sin(ours[middle])) >= 0.9999999) {
          const theirsQ = eulerToQuat(
            { x: theirs.x, y: theirs.y, z: theirs.z },
            order,
            'intrinsic',
          );
          nearLock.see(signBlindDiff(theirsQ, q), a);
          oursNearLock.see(signBlindDiff(eulerToQuat(ours, order, 'intrinsic'), q), a);
          continue;
        }
        const gap = Math.max(
          angleGap(ours.x, theirs.x),
          angleGap(ours.y, theirs.y),
          angleGap(ours.z, theirs.z),
        );
        angles.see(gap, a);
        const oursExtrinsic = quatToEuler(
          eulerToQuat(a, order, 'extrinsic'),
          order,
          'extrinsic',
        ).angles;
        const rev = e3.setFromQuaternion(
          toThree(eulerToQuat(a, order, 'extrinsic')),
          reversed(order),
        );
        extrinsic.see(
          Math.max(
            angleGap(oursExtrinsic.x, rev.x),
            angleGap(oursExtrinsic.y, rev.y),
            angleGap(oursExtrinsic.z, rev.z),
          ),
          a,
        );
      }
      angles.expectAtMost(EPS, `quatToEuler ${order}`);
      extrinsic.expectAtMost(EPS, `quatToEuler ${order} extrinsic`);
      nearLock.expectAtMost(1e-3, `three.js near lock, ${order}`);
      oursNearLock.expectAtMost(EPS, `ours near lock, ${order}`);
      expect(nearLock.input, 'the edge values reach the lock band').not.toBeNull();
    });
  },
);

describe('rotationBetween against three.js setFromUnitVectors', () => {
  it(`agrees to 1e-12 on ${CASES} seeded cases, and does better near u = −v`, () => {
    const nearOpposite = fc
      .tuple(unitVec, fc.constantFrom(1e-2, 1e-4, 1e-6, 1e-9, 0))
      .map(
        ([u, h]) =>
          [u, V.normalize(V.add(V.scale(u, -1), V.scale(V.anyPerpendicular(u), h)))] as const,
      );
    const pairs = fc.oneof(
      { weight: 8, arbitrary: fc.tuple(unitVec, unitVec) },
      { weight: 1, arbitrary: unitVec.map((u) => [u, u] as const) },
      { weight: 1, arbitrary: nearOpposite },
    );
    const cases = fc.sample(pairs, { numRuns: CASES, seed: SEED });
    const agree = new Worst();
    const oursLands = new Worst();
    const theirsLands = new Worst();
    const q3 = new Quaternion();
    let nearCount = 0;
    for (const [u, v] of cases) {
      const ours = rotationBetween(u, v);
      const theirs = fromThree(
        q3.setFromUnitVectors(new Vector3(u.x, u.y, u.z), new Vector3(v.x, v.y, v.z)),
      );
      const lands = (q: Quat): number => V.length(V.subtract(rotateVector(q, u), v as Vec3));
      oursLands.see(lands(ours), { u, v });
      // three.js's 1 + u·v loses digits as u → −v (error ≈ 1e-16 / |u + v|), and below 1e-8 it
      // snaps to a half turn that takes u to −u, not to v. There: check where each one lands.
      if (1 + V.dot(u, v) < 1e-6) {
        nearCount++;
        theirsLands.see(lands(theirs), { u, v });
      } else agree.see(signBlindDiff(ours, theirs), { u, v });
    }
    agree.expectAtMost(EPS, 'rotationBetween vs setFromUnitVectors');
    oursLands.expectAtMost(4 * EPS, 'rotationBetween(u, v) u − v');
    theirsLands.expectAtMost(2e-4, 'three.js near u = −v');
    expect(nearCount).toBeGreaterThan(100);
  });
});
