import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fromAxisRotationAngle } from '../../src/math/action';
import {
  EULER_FRAMES,
  EULER_ORDERS,
  eulerToMatrix,
  eulerToQuat,
  isGimbalLock,
  matrixToEuler,
  otherName,
  quatToEuler,
} from '../../src/math/euler';
import type { EulerAngles, EulerFrame, EulerOrder } from '../../src/math/euler';
import { NonFiniteError, NotARotationError, ZeroLengthError } from '../../src/math/errors';
import * as M3 from '../../src/math/mat3';
import * as Q from '../../src/math/quaternion';
import { toRotationMatrix } from '../../src/math/rotation-matrix';
import { EPS, SEED, expectClose, expectCloseUpToSign } from '../support/close';
import { angleGap, middleAngle, near, nearUpToSign, principalAngle } from './arbitraries';

const PI = Math.PI;
const CONVENTIONS: [EulerOrder, EulerFrame][] = EULER_ORDERS.flatMap((o) =>
  EULER_FRAMES.map((f) => [o, f] as [EulerOrder, EulerFrame]),
);
const axisKey = (c: string): 'x' | 'y' | 'z' => c.toLowerCase() as 'x' | 'y' | 'z';
const X = { x: 1, y: 0, z: 0 };
const Y = { x: 0, y: 1, z: 0 };
const Z = { x: 0, y: 0, z: 1 };

/** Angles for (order): outer angles anywhere in [−π, π], the middle one in [−π/2, π/2]. */
const anglesFor = (order: EulerOrder): fc.Arbitrary<EulerAngles> =>
  fc.tuple(principalAngle, principalAngle, middleAngle).map(([a, b, m]) => {
    const out = { x: a, y: b, z: 0 };
    const rest = (['x', 'y', 'z'] as const).filter((k) => k !== axisKey(order[1]!));
    out[rest[0]!] = a;
    out[rest[1]!] = b;
    out[axisKey(order[1]!)] = m;
    return out;
  });

describe('the lecture\'s example ("Cardan Angles", "Keyframe Interpolation")', () => {
  it.each(CONVENTIONS)(
    '180° pitch + 180° yaw is the rotation of 180° roll (%s, %s)',
    (order, frame) => {
      const pitchYaw = eulerToQuat({ x: PI, y: PI, z: 0 }, order, frame);
      const roll = eulerToQuat({ x: 0, y: 0, z: PI }, order, frame);
      expectCloseUpToSign(pitchYaw, roll);
      expectClose(
        eulerToMatrix({ x: PI, y: PI, z: 0 }, order, frame),
        [-1, 0, 0, 0, -1, 0, 0, 0, 1],
      );
    },
  );
});

describe('eulerToQuat and eulerToMatrix', () => {
  it('intrinsic XYZ is Rx·Ry·Rz and extrinsic XYZ is Rz·Ry·Rx', () => {
    const a = { x: 0.3, y: -1.1, z: 2.5 };
    const qx = fromAxisRotationAngle(X, a.x);
    const qy = fromAxisRotationAngle(Y, a.y);
    const qz = fromAxisRotationAngle(Z, a.z);
    expectClose(eulerToQuat(a, 'XYZ', 'intrinsic'), Q.multiply(Q.multiply(qx, qy), qz));
    expectClose(eulerToQuat(a, 'XYZ', 'extrinsic'), Q.multiply(Q.multiply(qz, qy), qx));
  });

  it('an extrinsic order is the reversed intrinsic order, in all six orders', () => {
    const a = { x: 0.7, y: 0.2, z: -2.9 };
    for (const order of EULER_ORDERS) {
      const reversed = [...order].reverse().join('') as EulerOrder;
      expectClose(eulerToQuat(a, order, 'extrinsic'), eulerToQuat(a, reversed, 'intrinsic'));
    }
  });

  it('one nonzero angle is one turn about that axis, by the full angle', () => {
    expectClose(
      eulerToQuat({ x: 0, y: 0.8, z: 0 }, 'ZXY', 'intrinsic'),
      Q.quat(Math.cos(0.4), 0, Math.sin(0.4), 0),
    );
    expectClose(
      eulerToMatrix({ x: PI / 2, y: 0, z: 0 }, 'YZX', 'extrinsic'),
      [1, 0, 0, 0, 0, -1, 0, 1, 0],
    );
  });

  it('the quaternion and the matrix agree, in all 12 conventions', () => {
    for (const [order, frame] of CONVENTIONS) {
      fc.assert(
        fc.property(anglesFor(order), (a) => {
          const q = eulerToQuat(a, order, frame);
          return near(toRotationMatrix(q), eulerToMatrix(a, order, frame)) && Q.isUnit(q);
        }),
        { numRuns: 1000, seed: SEED },
      );
    }
  });

  it('refuses an unknown order or frame (say, from a URL) by name', () => {
    expect(() => eulerToQuat({ x: 0, y: 0, z: 0 }, 'xyz' as EulerOrder, 'intrinsic')).toThrow(
      RangeError,
    );
    expect(() => quatToEuler(Q.IDENTITY, 'XYZ', 'global' as EulerFrame)).toThrow(RangeError);
  });

  it('refuses NaN and infinite angles by name', () => {
    expect(() => eulerToQuat({ x: NaN, y: 0, z: 0 }, 'XYZ', 'intrinsic')).toThrow(NonFiniteError);
    expect(() => eulerToMatrix({ x: 0, y: Infinity, z: 0 }, 'XYZ', 'extrinsic')).toThrow(
      NonFiniteError,
    );
  });
});

describe('quatToEuler and matrixToEuler', () => {
  it.each(CONVENTIONS)(
    'round trip returns the angles away from gimbal lock (%s, %s)',
    (order, frame) => {
      fc.assert(
        fc.property(anglesFor(order), (a) => {
          const middle = a[axisKey(order[1]!)];
          const fromQ = quatToEuler(eulerToQuat(a, order, frame), order, frame);
          const fromM = matrixToEuler(eulerToMatrix(a, order, frame), order, frame);
          // Everywhere, lock or not: the angles read back give the same rotation.
          const sameRotation =
            nearUpToSign(eulerToQuat(fromQ.angles, order, frame), eulerToQuat(a, order, frame)) &&
            near(eulerToMatrix(fromM.angles, order, frame), eulerToMatrix(a, order, frame));
          // Away from lock, and off the ±π/2 edge of the middle angle, the angles themselves come back.
          if (!(Math.abs(Math.cos(middle)) > 1e-3)) return sameRotation;
          const gap = Math.max(
            ...(['x', 'y', 'z'] as const).map((k) =>
              Math.max(angleGap(fromQ.angles[k], a[k]), angleGap(fromM.angles[k], a[k])),
            ),
          );
          return sameRotation && gap <= EPS && !fromQ.gimbalLock;
        }),
        { numRuns: 1000, seed: SEED },
      );
    },
  );

  it('q and −q read back the same angles', () => {
    const q = eulerToQuat({ x: 0.4, y: -0.3, z: 2 }, 'ZYX', 'intrinsic');
    expect(quatToEuler(Q.scale(q, -1), 'ZYX', 'intrinsic')).toEqual(
      quatToEuler(q, 'ZYX', 'intrinsic'),
    );
  });

  it.each(CONVENTIONS)(
    'at gimbal lock the last axis gets 0, the lock is flagged, the rotation kept (%s, %s)',
    (order, frame) => {
      const last = axisKey(order[2]!);
      for (const middle of [PI / 2, -PI / 2]) {
        const a = { x: 0.6, y: -1.2, z: 0.9 };
        a[axisKey(order[1]!)] = middle;
        const back = quatToEuler(eulerToQuat(a, order, frame), order, frame);
        expect(back.gimbalLock).toBe(true);
        expect(back.angles[last]).toBe(0);
        expectCloseUpToSign(eulerToQuat(back.angles, order, frame), eulerToQuat(a, order, frame));
        expect(isGimbalLock(a, order, frame)).toBe(true);
      }
    },
  );

  it.each(CONVENTIONS)(
    'at gimbal lock the first and last sliders turn about one axis (%s, %s)',
    (order, frame) => {
      const [first, mid, last] = [axisKey(order[0]!), axisKey(order[1]!), axisKey(order[2]!)];
      const base = { x: 0.5, y: 0.5, z: 0.5, [mid]: PI / 2 } as EulerAngles;
      const nudge = (k: 'x' | 'y' | 'z', d: number): EulerAngles => ({ ...base, [k]: base[k] + d });
      const moveFirst = eulerToQuat(nudge(first, 0.3), order, frame);
      const sameAsLast = [0.3, -0.3].some((d) =>
        Q.sameRotation(moveFirst, eulerToQuat(nudge(last, d), order, frame), 1e-12),
      );
      expect(sameAsLast).toBe(true);
      // Away from lock the two sliders do different things.
      const free = { ...base, [mid]: 0.2 } as EulerAngles;
      const q1 = eulerToQuat({ ...free, [first]: free[first] + 0.3 }, order, frame);
      const q2 = eulerToQuat({ ...free, [last]: free[last] + 0.3 }, order, frame);
      const q3 = eulerToQuat({ ...free, [last]: free[last] - 0.3 }, order, frame);
      expect(Q.sameRotation(q1, q2, 1e-6) || Q.sameRotation(q1, q3, 1e-6)).toBe(false);
    },
  );

  it('isGimbalLock looks only at the middle angle, with a tolerance', () => {
    expect(isGimbalLock({ x: 1, y: PI / 2, z: 2 }, 'XYZ', 'intrinsic')).toBe(true);
    expect(isGimbalLock({ x: PI / 2, y: 0, z: PI / 2 }, 'XYZ', 'intrinsic')).toBe(false);
    expect(isGimbalLock({ x: -PI / 2, y: 0.1, z: 0 }, 'YXZ', 'extrinsic')).toBe(true);
    expect(isGimbalLock({ x: 0, y: PI / 2 - 0.01, z: 0 }, 'ZYX', 'intrinsic')).toBe(false);
    expect(isGimbalLock({ x: 0, y: PI / 2 - 0.01, z: 0 }, 'ZYX', 'intrinsic', 0.02)).toBe(true);
  });

  it('refuses what is not a rotation, by name', () => {
    expect(() => matrixToEuler([1, 0, 0, 0, 1, 0, 0, 0, -1], 'XYZ', 'intrinsic')).toThrow(
      NotARotationError,
    );
    expect(() => matrixToEuler([2, 0, 0, 0, 1, 0, 0, 0, 1], 'XYZ', 'intrinsic')).toThrow(
      NotARotationError,
    );
    expect(() => matrixToEuler([NaN, 0, 0, 0, 1, 0, 0, 0, 1], 'XYZ', 'intrinsic')).toThrow(
      NotARotationError,
    );
    expect(() => quatToEuler(Q.quat(0, 0, 0, 0), 'XYZ', 'intrinsic')).toThrow(ZeroLengthError);
    expect(() => quatToEuler(Q.quat(NaN, 0, 0, 0), 'XYZ', 'intrinsic')).toThrow(NonFiniteError);
  });

  it('a non-unit quaternion is read as its rotation', () => {
    const q = eulerToQuat({ x: 0.1, y: 0.2, z: 0.3 }, 'XZY', 'extrinsic');
    const back = quatToEuler(Q.scale(q, 7), 'XZY', 'extrinsic').angles;
    expectClose(back, { x: 0.1, y: 0.2, z: 0.3 });
    expect(M3.determinant(eulerToMatrix(back, 'XZY', 'extrinsic'))).toBeCloseTo(1, 12);
  });
});

describe('otherName ("Cardan Interpolation": one pose, two names)', () => {
  const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
  it('(α + π, π − β, γ + π) about the order’s middle axis is the same rotation, in every order and frame', () => {
    fc.assert(
      fc.property(
        angle,
        angle,
        angle,
        fc.constantFrom(...EULER_ORDERS),
        fc.constantFrom(...EULER_FRAMES),
        (x, y, z, order, frame) => {
          const a = { x, y, z };
          expectCloseUpToSign(
            eulerToQuat(otherName(a, order), order, frame),
            eulerToQuat(a, order, frame),
            1e-12,
          );
        },
      ),
      { numRuns: 500, seed: SEED },
    );
  });

  it('gives (180°, 0°, 180°) its plainer name, a 180° turn about the middle axis', () => {
    const d = (deg: number) => (deg * Math.PI) / 180;
    expectClose(otherName({ x: d(180), y: 0, z: d(180) }, 'XYZ'), { x: 0, y: d(180), z: 0 }, 1e-12);
    expectClose(
      otherName({ x: d(30), y: d(40), z: d(50) }, 'XYZ'),
      { x: d(-150), y: d(140), z: d(-130) },
      1e-12,
    );
    expectClose(
      otherName({ x: d(30), y: d(40), z: d(50) }, 'YXZ'),
      { x: d(150), y: d(-140), z: d(-130) },
      1e-12,
    );
  });
});
