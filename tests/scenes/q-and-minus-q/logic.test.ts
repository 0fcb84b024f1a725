// q and −q: the same rotation (matrices equal bit for bit, points land on the same spot), a toggle that
// never moves the object, and slerp from q to −q that turns the object a full 360°.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { rotatePoint, rotateVector } from '../../../src/math/action';
import * as Q from '../../../src/math/quaternion';
import { toRotationMatrix } from '../../../src/math/rotation-matrix';
import * as V from '../../../src/math/vec3';
import {
  Q_AXIS,
  matricesOfBoth,
  negate,
  playAt,
  qFor,
  shownQuat,
  turnSoFar,
} from '../../../src/scenes/q-and-minus-q/logic';
import { SEED, expectClose } from '../../support/close';

const deg = (d: number) => (d * Math.PI) / 180;

describe('q and −q', () => {
  it('give identical rotation matrices, entry for entry, for any unit q', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: Math.PI, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (theta, t) => {
          const s = shownQuat(qFor(theta), 1, t);
          expect(matricesOfBoth(s).identical).toBe(true);
          expect(toRotationMatrix(shownQuat(qFor(theta), -1, t))).toEqual(toRotationMatrix(s));
        },
      ),
      { numRuns: 1000, seed: SEED },
    );
  });
  it('(−q) p (−q)⁻¹ = q p q⁻¹ (ERRATA #4: q is not the only one)', () => {
    const q = qFor(deg(40));
    const p = V.vec3(0.3, -1.2, 0.8);
    expectClose(rotatePoint(negate(q), p), rotatePoint(q, p));
  });
  it('the toggle multiplies the shown quaternion by −1 at every t, so the object stays put', () => {
    for (const t of [0, 0.1, 0.5, 0.73, 1]) {
      const plus = shownQuat(qFor(deg(40)), 1, t);
      const minus = shownQuat(qFor(deg(40)), -1, t);
      expect(minus).toEqual(negate(plus));
      expectClose(rotateVector(minus, V.Z_AXIS), rotateVector(plus, V.Z_AXIS));
    }
  });
  it('slerp from q to −q starts at q, ends at −q, and turns by 360° × t (a full turn at t = 1)', () => {
    const q = qFor(deg(40));
    expect(shownQuat(q, 1, 0)).toEqual(q);
    expectClose(shownQuat(q, 1, 1), negate(q));
    for (const t of [0, 0.25, 0.5, 0.75, 1])
      expect(turnSoFar(q, t)).toBeCloseTo(2 * Math.PI * t, 9);
    for (const t of [0.25, 0.5, 0.75]) expect(Q.length(shownQuat(q, 1, t))).toBeCloseTo(1, 12);
  });
  it('the turn is about q’s own axis (the nose comes back round a circle)', () => {
    const q = qFor(deg(40));
    const r = Q.multiply(shownQuat(q, 1, 0.3), Q.inverse(q));
    const axis = V.normalize(Q.vectorPart(r));
    expect(Math.abs(V.dot(axis, Q_AXIS))).toBeCloseTo(1, 12);
  });
  it('playAt runs t from 0 to exactly 1; reduced motion jumps to the end', () => {
    expect(playAt(0, 4)).toBe(0);
    expect(playAt(2, 4)).toBe(0.5);
    expect(playAt(5, 4)).toBe(1);
    expect(playAt(0, 0)).toBe(1);
  });
});
