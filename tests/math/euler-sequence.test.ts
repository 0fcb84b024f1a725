import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fromAxisRotationAngle } from '../../src/math/action';
import {
  EULER_FRAMES,
  EULER_ORDERS,
  EULER_SEQUENCES,
  eulerToQuat,
  isEulerSequence,
  isProperEuler,
  isSequenceGimbalLock,
  matrixToSequence,
  quatToSequence,
  sequenceToMatrix,
  sequenceToQuat,
} from '../../src/math/euler';
import type {
  EulerFrame,
  EulerOrder,
  EulerSequence,
  EulerTriple,
  ProperEulerOrder,
} from '../../src/math/euler';
import { NonFiniteError, NotARotationError, ZeroLengthError } from '../../src/math/errors';
import * as M3 from '../../src/math/mat3';
import * as Q from '../../src/math/quaternion';
import { toRotationMatrix } from '../../src/math/rotation-matrix';
import { EPS, SEED, expectClose, expectCloseUpToSign } from '../support/close';
import { angleGap, middleAngle, near, nearUpToSign, principalAngle } from './arbitraries';

const PI = Math.PI;
const PROPER: readonly ProperEulerOrder[] = ['XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];
const CONVENTIONS: [EulerSequence, EulerFrame][] = EULER_SEQUENCES.flatMap((s) =>
  EULER_FRAMES.map((f) => [s, f] as [EulerSequence, EulerFrame]),
);
const AXIS = {
  X: { x: 1, y: 0, z: 0 },
  Y: { x: 0, y: 1, z: 0 },
  Z: { x: 0, y: 0, z: 1 },
} as const;
const turn = (axis: string, a: number) => fromAxisRotationAngle(AXIS[axis as 'X'], a);

/** A proper Euler middle angle in [0, π], with exact and near lock (0 and π) mixed in. */
const properMiddle = fc.oneof(
  { weight: 8, arbitrary: fc.double({ min: 0, max: PI, noNaN: true }) },
  {
    weight: 2,
    arbitrary: fc.constantFrom(0, PI, PI / 2, 1e-7, 1e-10, 1e-13, PI - 1e-9, PI - 1e-13, 1e-3),
  },
);
const tripleFor = (seq: EulerSequence): fc.Arbitrary<EulerTriple> =>
  fc.tuple(principalAngle, isProperEuler(seq) ? properMiddle : middleAngle, principalAngle);

describe('the 12 sequences', () => {
  it('lists the six Tait–Bryan orders first, then the six proper ones', () => {
    expect(EULER_SEQUENCES).toEqual([...EULER_ORDERS, ...PROPER]);
    expect(EULER_SEQUENCES.filter(isProperEuler)).toEqual(PROPER);
  });

  it('recognises exactly the 12 names, in upper case', () => {
    for (const s of EULER_SEQUENCES) expect(isEulerSequence(s)).toBe(true);
    for (const s of ['zxz', 'ZZX', 'XXY', 'XYZW', '', 'ABC'])
      expect(isEulerSequence(s)).toBe(false);
  });
});

describe('sequenceToQuat and sequenceToMatrix', () => {
  it('intrinsic ZXZ is Rz(a)·Rx(b)·Rz(c), extrinsic ZXZ is Rz(c)·Rx(b)·Rz(a)', () => {
    const [a, b, c] = [0.3, 1.1, -2.5];
    const [qa, qb, qc] = [turn('Z', a), turn('X', b), turn('Z', c)];
    expectClose(sequenceToQuat([a, b, c], 'ZXZ', 'intrinsic'), Q.multiply(Q.multiply(qa, qb), qc));
    expectClose(sequenceToQuat([a, b, c], 'ZXZ', 'extrinsic'), Q.multiply(Q.multiply(qc, qb), qa));
  });

  it('extrinsic (a, b, c) is the reversed sequence, intrinsic, with (c, b, a), for all 12', () => {
    const a: EulerTriple = [0.7, 0.2, -2.9];
    for (const s of EULER_SEQUENCES) {
      const reversed = [...s].reverse().join('') as EulerSequence;
      expectClose(
        sequenceToQuat(a, s, 'extrinsic'),
        sequenceToQuat([a[2], a[1], a[0]], reversed, 'intrinsic'),
      );
    }
  });

  it('for Tait–Bryan, the positional angles are the axis-named ones in written order', () => {
    const q = sequenceToQuat([0.1, -0.4, 2], 'ZXY', 'extrinsic');
    expect(q).toEqual(eulerToQuat({ z: 0.1, x: -0.4, y: 2 }, 'ZXY', 'extrinsic'));
  });

  it.each(CONVENTIONS)('the quaternion and the matrix agree (%s, %s)', (seq, frame) => {
    fc.assert(
      fc.property(tripleFor(seq), (a) => {
        const q = sequenceToQuat(a, seq, frame);
        return near(toRotationMatrix(q), sequenceToMatrix(a, seq, frame)) && Q.isUnit(q);
      }),
      { numRuns: 300, seed: SEED },
    );
  });

  it('refuses an unknown sequence by listing the 12, and an unknown frame', () => {
    expect(() => sequenceToQuat([0, 0, 0], 'zxz' as EulerSequence, 'intrinsic')).toThrow(
      /XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, XZX, YXY, YZY, ZXZ, ZYZ/,
    );
    expect(() => sequenceToMatrix([0, 0, 0], 'ZZX' as EulerSequence, 'intrinsic')).toThrow(
      RangeError,
    );
    expect(() => quatToSequence(Q.IDENTITY, 'ZXZ', 'body' as EulerFrame)).toThrow(RangeError);
    expect(() => isSequenceGimbalLock([0, 0, 0], 'XYZX' as EulerSequence)).toThrow(RangeError);
  });

  it('refuses NaN and infinite angles by name', () => {
    expect(() => sequenceToQuat([NaN, 0, 0], 'ZXZ', 'intrinsic')).toThrow(NonFiniteError);
    expect(() => sequenceToMatrix([0, 0, Infinity], 'XYZ', 'extrinsic')).toThrow(NonFiniteError);
  });

  it('the axis-named functions refuse a proper order, pointing to the positional ones', () => {
    expect(() => eulerToQuat({ x: 0, y: 0, z: 0 }, 'ZXZ' as EulerOrder, 'intrinsic')).toThrow(
      /sequenceToQuat/,
    );
  });
});

describe('quatToSequence and matrixToSequence', () => {
  it.each(CONVENTIONS)(
    'round trip: the rotation always (≤ 1e-12), the angles away from lock (%s, %s)',
    (seq, frame) => {
      const proper = isProperEuler(seq);
      fc.assert(
        fc.property(tripleFor(seq), (a) => {
          const q = sequenceToQuat(a, seq, frame);
          const m = sequenceToMatrix(a, seq, frame);
          const fromQ = quatToSequence(q, seq, frame);
          const fromM = matrixToSequence(m, seq, frame);
          const sameRotation =
            nearUpToSign(sequenceToQuat(fromQ.angles, seq, frame), q) &&
            near(sequenceToMatrix(fromM.angles, seq, frame), m);
          const [first, middle, last] = fromQ.angles;
          const inRange = proper
            ? middle >= 0 && middle <= PI && first > -PI && last > -PI
            : Math.abs(middle) <= PI / 2;
          if (!(sameRotation && inRange && Math.abs(first) <= PI && Math.abs(last) <= PI))
            return false;
          // Away from lock (and the middle range's ends) the angles themselves come back.
          const distance = proper ? Math.abs(Math.sin(a[1])) : Math.abs(Math.cos(a[1]));
          if (!(distance > 1e-3)) return true;
          const gap = Math.max(
            ...[0, 1, 2].map((n) =>
              Math.max(angleGap(fromQ.angles[n]!, a[n]!), angleGap(fromM.angles[n]!, a[n]!)),
            ),
          );
          return gap <= EPS && !fromQ.gimbalLock;
        }),
        { numRuns: 1000, seed: SEED },
      );
    },
  );

  it.each(PROPER.flatMap((s) => EULER_FRAMES.map((f) => [s, f] as const)))(
    'at lock (middle 0 or π) the last-written angle is 0 and the rotation kept (%s, %s)',
    (seq, frame) => {
      for (const middle of [0, PI, 1e-13, PI - 1e-13]) {
        const a: EulerTriple = [0.6, middle, -1.2];
        const q = sequenceToQuat(a, seq, frame);
        const back = quatToSequence(q, seq, frame);
        expect(back.gimbalLock).toBe(true);
        expect(back.angles[2]).toBe(0);
        expectCloseUpToSign(sequenceToQuat(back.angles, seq, frame), q);
        expect(isSequenceGimbalLock(a, seq)).toBe(true);
      }
    },
  );

  it.each(CONVENTIONS)(
    'near lock, a matrix with rounding in every entry still round trips to 1e-12 (%s, %s)',
    (seq, frame) => {
      // M = A (Aᵀ M0) for a generic rotation A: every entry of M carries an absolute error of
      // about 1e-16, so the outer angles read from M's shrinking entries alone would be off by
      // 1e-16 / sin β; euler-decompose.ts's second step absorbs that error.
      const A = toRotationMatrix(Q.normalize(Q.quat(0.3, -0.5, 0.7, 0.4)));
      const lock = isProperEuler(seq) ? 0 : PI / 2;
      for (const d of [1e-4, 1e-7, 1e-9, 1e-11]) {
        const a: EulerTriple = [2.1, lock - d, -0.7];
        const m0 = sequenceToMatrix(a, seq, frame);
        const m = M3.multiply(A, M3.multiply(M3.transpose(A), m0));
        const back = matrixToSequence(m, seq, frame);
        expect(back.gimbalLock).toBe(false);
        expectClose(sequenceToMatrix(back.angles, seq, frame), m);
      }
    },
  );

  it('at lock the first and last angles turn about one axis: only their sum or difference counts', () => {
    expectCloseUpToSign(
      sequenceToQuat([0.5, 0, 0.25], 'ZXZ', 'intrinsic'),
      sequenceToQuat([0.75, 0, 0], 'ZXZ', 'intrinsic'),
    );
    expectCloseUpToSign(
      sequenceToQuat([0.5, PI, 0.25], 'YZY', 'extrinsic'),
      sequenceToQuat([0.25, PI, 0], 'YZY', 'extrinsic'),
    );
  });

  it('reads a classical example back: ZXZ (90°, 90°, 0) takes x̂ to ŷ and ŷ to ẑ', () => {
    const m = sequenceToMatrix([PI / 2, PI / 2, 0], 'ZXZ', 'intrinsic');
    expectClose(m, [0, 0, 1, 1, 0, 0, 0, 1, 0]);
    expectClose(matrixToSequence(m, 'ZXZ', 'intrinsic').angles, [PI / 2, PI / 2, 0]);
  });

  it('a −π outer angle is read back as π for proper Euler', () => {
    const back = quatToSequence(
      sequenceToQuat([-PI, 1, -PI], 'XYX', 'intrinsic'),
      'XYX',
      'intrinsic',
    );
    expect(back.angles[0]).toBeGreaterThan(0);
    expect(back.angles[2]).toBeGreaterThan(0);
  });

  it('isSequenceGimbalLock: cos of the middle angle for Tait–Bryan, sin for proper Euler', () => {
    expect(isSequenceGimbalLock([1, PI / 2, 2], 'XYZ')).toBe(true);
    expect(isSequenceGimbalLock([1, 0, 2], 'XYZ')).toBe(false);
    expect(isSequenceGimbalLock([1, 0, 2], 'ZXZ')).toBe(true);
    expect(isSequenceGimbalLock([1, PI, 2], 'ZYZ')).toBe(true);
    expect(isSequenceGimbalLock([1, PI / 2, 2], 'ZXZ')).toBe(false);
    expect(isSequenceGimbalLock([0, 0.01, 0], 'XZX')).toBe(false);
    expect(isSequenceGimbalLock([0, 0.01, 0], 'XZX', 0.02)).toBe(true);
  });

  it('refuses what is not a rotation, by name', () => {
    expect(() => matrixToSequence([1, 0, 0, 0, 1, 0, 0, 0, -1], 'ZXZ', 'intrinsic')).toThrow(
      NotARotationError,
    );
    expect(() => quatToSequence(Q.quat(0, 0, 0, 0), 'ZYZ', 'extrinsic')).toThrow(ZeroLengthError);
  });
});
