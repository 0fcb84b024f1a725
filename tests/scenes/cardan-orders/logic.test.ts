// Overlap detection of the cardan-orders scene, as the reader sees it: the slide's two triples
// overlap with q_B = −q_A, the same numbers in two orders do not, and the second name of a pose does.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { EULER_FRAMES, EULER_ORDERS, eulerToQuat } from '../../../src/math/euler';
import {
  PRESETS,
  compare,
  comparisonMessage,
  distinctOrientations,
  otherTriple,
  toEulerAngles,
  tripleDeg,
  type CardanState,
} from '../../../src/scenes/cardan-orders/logic';
import { SEED, expectClose, expectCloseUpToSign } from '../../support/close';

const state = (
  a: [number, number, number],
  b: [number, number, number],
  orderA = 'XYZ',
  orderB = orderA,
  frame = 'extrinsic',
): CardanState =>
  ({
    a: { angles: tripleDeg(...a), order: orderA },
    b: { angles: tripleDeg(...b), order: orderB },
    frame,
  }) as CardanState;
const anyAngle = fc.oneof(
  fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
  fc.constantFrom(0, Math.PI, -Math.PI, Math.PI / 2, -Math.PI / 2),
);
const anyTriple = fc.record({ pitch: anyAngle, yaw: anyAngle, roll: anyAngle });

describe('compare', () => {
  it('the slide: (pitch 180°, yaw 180°, 0) overlaps (0, 0, 180°), equal matrices, q_B = −q_A, in every order and frame', () => {
    for (const order of EULER_ORDERS) {
      for (const frame of EULER_FRAMES) {
        const c = compare(state([180, 180, 0], [0, 0, 180], order, order, frame));
        expect(c.overlap).toBe(true);
        expect(c.relation).not.toBe('different');
        expect(c.matrixGap).toBeLessThan(1e-12);
        expectCloseUpToSign(c.qa, c.qb);
        expectClose(c.ma, [-1, 0, 0, 0, -1, 0, 0, 0, 1]);
      }
    }
    const c = compare(PRESETS[0]!.state);
    expect(c.relation).toBe('opposite');
    expectClose(c.qa, { w: 0, x: 0, y: 0, z: -1 });
    expectClose(c.qb, { w: 0, x: 0, y: 0, z: 1 });
    expect(comparisonMessage(PRESETS[0]!.state, c)).toMatch(
      /overlap.*equal up to sign.*q_B = −q_A/,
    );
  });

  it('the same triple in two different orders does not overlap, and the message says how far apart', () => {
    const s = PRESETS[1]!.state;
    const c = compare(s);
    expect(c.overlap).toBe(false);
    expect(c.relation).toBe('different');
    expect(c.angleBetween).toBeGreaterThan(0.1);
    expect(c.matrixGap).toBeGreaterThan(0.05);
    expect(comparisonMessage(s, c)).toMatch(
      /^Different orientations \(A turns in order XYZ, B in order ZYX\): a turn of \d+\.\d° takes A onto B\.$/,
    );
  });

  it('a triple and its own copy overlap with equal quaternions', () => {
    const c = compare(state([10, 20, 30], [10, 20, 30]));
    expect(c).toMatchObject({ overlap: true, relation: 'equal', angleBetween: 0, matrixGap: 0 });
    expect(comparisonMessage(state([10, 20, 30], [10, 20, 30]), c)).toMatch(
      /quaternions are equal too/,
    );
  });

  it('a tenth of a degree apart is seen as different (the tolerance is far below what a reader can set)', () => {
    expect(compare(state([10, 20, 30], [10, 20, 30.1])).overlap).toBe(false);
  });

  it("the slide's second name (α+180°, 180°−β, γ+180°) is the same pose, in every order and frame", () => {
    fc.assert(
      fc.property(
        anyTriple,
        fc.constantFrom(...EULER_ORDERS),
        fc.constantFrom(...EULER_FRAMES),
        (t, order, frame) => {
          const c = compare({
            a: { angles: t, order },
            b: { angles: otherTriple(t, order), order },
            frame,
          });
          expect(c.overlap).toBe(true);
          expect(c.matrixGap).toBeLessThan(1e-9);
        },
      ),
      { numRuns: 1000, seed: SEED },
    );
    expect(compare(PRESETS[2]!.state).overlap).toBe(true);
    expectClose(otherTriple(tripleDeg(30, 40, 50), 'XYZ'), tripleDeg(-150, 140, -130), 1e-12);
    expectClose(otherTriple(tripleDeg(30, 40, 50), 'YXZ'), tripleDeg(150, -140, -130), 1e-12);
  });

  it('overlap agrees with the quaternions being ±equal (random triples and orders)', () => {
    fc.assert(
      fc.property(
        anyTriple,
        anyTriple,
        fc.constantFrom(...EULER_ORDERS),
        fc.constantFrom(...EULER_ORDERS),
        (a, b, oa, ob) => {
          const c = compare({
            a: { angles: a, order: oa },
            b: { angles: b, order: ob },
            frame: 'extrinsic',
          });
          const qa = eulerToQuat(toEulerAngles(a), oa, 'extrinsic');
          const qb = eulerToQuat(toEulerAngles(b), ob, 'extrinsic');
          const gap = Math.min(
            Math.hypot(qa.w - qb.w, qa.x - qb.x, qa.y - qb.y, qa.z - qb.z),
            Math.hypot(qa.w + qb.w, qa.x + qb.x, qa.y + qb.y, qa.z + qb.z),
          );
          expect(c.overlap).toBe(gap < 1e-9);
          for (const x of [c.angleBetween, c.matrixGap, c.qa.w, c.qb.z])
            expect(Number.isFinite(x)).toBe(true);
        },
      ),
      { numRuns: 1000, seed: SEED },
    );
  });
});

describe('distinctOrientations', () => {
  it('half turns commute: (180°, 180°, 0) is one orientation in all six orders; (30°, 45°, 60°) is six', () => {
    expect(distinctOrientations(tripleDeg(180, 180, 0), 'extrinsic')).toBe(1);
    expect(distinctOrientations(tripleDeg(0, 0, 0), 'intrinsic')).toBe(1);
    expect(distinctOrientations(tripleDeg(0, 40, 0), 'intrinsic')).toBe(1); // one turn: no order to speak of
    expect(distinctOrientations(tripleDeg(30, 45, 60), 'extrinsic')).toBe(6);
  });
});
