import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fromAxisRotationAngle } from '../../src/math/action';
import {
  LECTURE_CONVENTION,
  LECTURE_FRAME,
  assertFrame,
  handedness,
  matrixFromFrame,
  matrixToFrame,
  productByRule,
  readQuat,
  vectorFromFrame,
  vectorToFrame,
  writeQuat,
} from '../../src/math/conventions';
import type {
  AxisFrame,
  ComponentOrder,
  ProductRule,
  QuatConvention,
  RotationSense,
} from '../../src/math/conventions';
import { NonFiniteError } from '../../src/math/errors';
import * as M3 from '../../src/math/mat3';
import * as Q from '../../src/math/quaternion';
import type { Quat } from '../../src/math/quaternion';
import { toRotationMatrix } from '../../src/math/rotation-matrix';
import { SEED, expectClose } from '../support/close';
import { RUNS, near, unitQuat, unitVec } from './arbitraries';

const UNITY: AxisFrame = ['+x', '+y', '-z'];
const ROS: AxisFrame = ['-z', '-x', '+y'];
const BLENDER: AxisFrame = ['+x', '-z', '+y'];
const FRAMES = { lecture: LECTURE_FRAME, unity: UNITY, ros: ROS, blender: BLENDER };
const ORDERS: ComponentOrder[] = ['wxyz', 'xyzw'];
const RULES: ProductRule[] = ['hamilton', 'jpl'];
const SENSES: RotationSense[] = ['active', 'passive'];
const ALL: QuatConvention[] = ORDERS.flatMap((order) =>
  RULES.flatMap((rule) =>
    SENSES.flatMap((sense) =>
      Object.values(FRAMES).map((frame) => ({ order, rule, sense, frame })),
    ),
  ),
);
const hamiltonActive = (frame: AxisFrame, order: ComponentOrder = 'wxyz'): QuatConvention => ({
  order,
  rule: 'hamilton',
  sense: 'active',
  frame,
});
/** The matrix the rule's formula builds from numbers (w, x, y, z): Hamilton's, or its transpose. */
const ruleMatrix = (n: Quat, rule: ProductRule) =>
  rule === 'hamilton' ? toRotationMatrix(n) : M3.transpose(toRotationMatrix(n));
const asQuat = (n: readonly number[]): Quat => Q.quat(n[0]!, n[1]!, n[2]!, n[3]!);
/** Equal to the last bit (0 and −0 alike: a sign flip of 0 is −0). */
const expectExact = (actual: object, expected: object) => expectClose(actual, expected, 0);
const finite = fc.double({ min: -10, max: 10, noNaN: true });
const fourNumbers = fc.tuple(finite, finite, finite, finite);

describe('frames', () => {
  it('the lecture, ROS and Blender are right-handed; Unity is left-handed', () => {
    expect(handedness(LECTURE_FRAME)).toBe('right');
    expect(handedness(ROS)).toBe('right');
    expect(handedness(BLENDER)).toBe('right');
    expect(handedness(UNITY)).toBe('left');
    expect(handedness(['+y', '+x', '+z'])).toBe('left');
    expect(handedness(['-x', '-y', '-z'])).toBe('left');
  });

  it('refuses a frame that names an axis twice or is not three signed axes', () => {
    expect(() => handedness(['+x', '-x', '+z'])).toThrow(RangeError);
    expect(() => assertFrame(['+x', '+y', 'z' as '+z'])).toThrow(RangeError);
    expect(() => assertFrame(['+x', '+y'] as unknown as AxisFrame)).toThrow(RangeError);
    expect(() => assertFrame(BLENDER)).not.toThrow();
  });

  it("Blender's up is the lecture's y, and the lecture's viewer direction is Blender's −y", () => {
    expectExact(vectorToFrame({ x: 0, y: 1, z: 0 }, BLENDER), { x: 0, y: 0, z: 1 });
    expectExact(vectorToFrame({ x: 0, y: 0, z: 1 }, BLENDER), { x: 0, y: -1, z: 0 });
    // ROS's x is forward, into the screen: the lecture's −z.
    expectExact(vectorFromFrame({ x: 1, y: 0, z: 0 }, ROS), { x: 0, y: 0, z: -1 });
  });

  it.each(Object.entries(FRAMES))(
    'vectors and matrices go to the %s frame and back exactly',
    (_, frame) => {
      fc.assert(
        fc.property(unitVec, unitQuat, (v, q) => {
          const m = toRotationMatrix(q);
          expect(vectorFromFrame(vectorToFrame(v, frame), frame)).toEqual(v);
          expect(matrixFromFrame(matrixToFrame(m, frame), frame)).toEqual(m);
          // P R Pᵀ acts on tool coordinates as R on lecture ones: (P R Pᵀ)(P v) = P (R v).
          return near(
            M3.apply(matrixToFrame(m, frame), vectorToFrame(v, frame)),
            vectorToFrame(M3.apply(m, v), frame),
          );
        }),
        RUNS,
      );
    },
  );
});

describe('writeQuat and readQuat', () => {
  it("Unity's numbers: (w, x, y, z) → (w, −x, −y, z), a pseudovector in a mirrored frame", () => {
    const q = Q.normalize(Q.quat(0.5, 0.1, -0.7, 0.3));
    expect(writeQuat(q, hamiltonActive(UNITY))).toEqual([q.w, -q.x, -q.y, q.z]);
    expect(writeQuat(q, hamiltonActive(UNITY, 'xyzw'))).toEqual([-q.x, -q.y, q.z, q.w]);
  });

  it("Unity → ROS through the lecture is ros-sharp's Unity2Ros", () => {
    const unity = hamiltonActive(UNITY, 'xyzw');
    const ros = hamiltonActive(ROS, 'xyzw');
    fc.assert(
      fc.property(unitVec, unitQuat, (p, q) => {
        expectExact(vectorToFrame(vectorFromFrame(p, UNITY), ROS), { x: p.z, y: -p.x, z: p.y });
        const n = [q.x, q.y, q.z, q.w] as const; // Unity's (x, y, z, w)
        expectExact(writeQuat(readQuat(n, unity), ros), [-q.z, q.x, -q.y, q.w]);
      }),
      RUNS,
    );
  });

  it.each(Object.entries(FRAMES))(
    "the %s frame's numbers give, by Hamilton's formula, the matrix P R Pᵀ",
    (_, frame) => {
      fc.assert(
        fc.property(unitQuat, (q) =>
          near(
            toRotationMatrix(asQuat(writeQuat(q, hamiltonActive(frame)))),
            matrixToFrame(toRotationMatrix(q), frame),
          ),
        ),
        RUNS,
      );
    },
  );

  it('jpl + passive writes the same numbers as hamilton + active; the other two write q*', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const write = (rule: ProductRule, sense: RotationSense) =>
          writeQuat(q, { order: 'wxyz', rule, sense, frame: LECTURE_FRAME });
        const conj = [q.w, -q.x, -q.y, -q.z];
        expect(write('jpl', 'passive')).toEqual(write('hamilton', 'active'));
        expect(write('hamilton', 'active')).toEqual([q.w, q.x, q.y, q.z]);
        expect(write('hamilton', 'passive')).toEqual(conj);
        expect(write('jpl', 'active')).toEqual(conj);
      }),
      RUNS,
    );
  });

  it.each(RULES.flatMap((r) => SENSES.map((s) => [r, s] as const)))(
    'a 90° turn about z, written %s + %s: active moves x̂ to ŷ, passive re-expresses x̂ as −ŷ',
    (rule, sense) => {
      const q = fromAxisRotationAngle({ x: 0, y: 0, z: 1 }, Math.PI / 2);
      const n = writeQuat(q, { order: 'wxyz', rule, sense, frame: LECTURE_FRAME });
      const toolSees = M3.apply(ruleMatrix(asQuat(n), rule), { x: 1, y: 0, z: 0 });
      expectClose(toolSees, { x: 0, y: sense === 'active' ? 1 : -1, z: 0 });
    },
  );

  it('every one of the 32 conventions: the rotation the tool builds is the lecture’s q', () => {
    fc.assert(
      fc.property(unitQuat, fc.constantFrom(...ALL), (q, c) => {
        const m = ruleMatrix(asQuat(writeQuat(q, { ...c, order: 'wxyz' })), c.rule);
        const rotation = c.sense === 'active' ? m : M3.transpose(m);
        return near(rotation, matrixToFrame(toRotationMatrix(q), c.frame));
      }),
      { numRuns: 5000, seed: SEED },
    );
  });

  it('writeQuat(readQuat(n, c), c) = n exactly, for every convention and any numbers', () => {
    fc.assert(
      fc.property(fourNumbers, fc.constantFrom(...ALL), (n, c) => {
        expect(writeQuat(readQuat(n, c), c)).toEqual(n);
      }),
      { numRuns: 5000, seed: SEED },
    );
  });

  it('reads without normalising, and refuses NaN and an unknown order, rule or sense', () => {
    expect(readQuat([0, 0, 0, 2], { ...LECTURE_CONVENTION, order: 'xyzw' })).toEqual(
      Q.quat(2, 0, 0, 0),
    );
    expect(() => readQuat([NaN, 0, 0, 1], LECTURE_CONVENTION)).toThrow(NonFiniteError);
    expect(() => writeQuat(Q.quat(Infinity, 0, 0, 0), LECTURE_CONVENTION)).toThrow(NonFiniteError);
    const bad = (c: object) => () =>
      writeQuat(Q.IDENTITY, { ...LECTURE_CONVENTION, ...c } as QuatConvention);
    expect(bad({ order: 'wzyx' })).toThrow(RangeError);
    expect(bad({ rule: 'shuster' })).toThrow(RangeError);
    expect(bad({ sense: 'global' })).toThrow(RangeError);
    expect(bad({ frame: ['+x', '+x', '+x'] })).toThrow(RangeError);
  });
});

describe('productByRule', () => {
  it('Hamilton: ij = k; JPL: ij = −k', () => {
    expect(productByRule(Q.I, Q.J, 'hamilton')).toEqual(Q.K);
    expect(Q.equals(productByRule(Q.I, Q.J, 'jpl'), Q.scale(Q.K, -1), 0)).toBe(true);
    expect(Q.equals(productByRule(Q.J, Q.K, 'jpl'), Q.scale(Q.I, -1), 0)).toBe(true);
    expect(() => productByRule(Q.I, Q.J, 'shuster' as ProductRule)).toThrow(RangeError);
  });

  it("each rule's matrix composes in its own product's order: J(a ⊗ b) = J(a) J(b)", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) =>
        RULES.every((rule) =>
          near(
            ruleMatrix(productByRule(a, b, rule), rule),
            M3.multiply(ruleMatrix(a, rule), ruleMatrix(b, rule)),
          ),
        ),
      ),
      RUNS,
    );
  });
});
