// Seeded fast-check generators shared by math-B's tests (Euler, great circle, interpolation,
// arcball, and the three.js oracle), with the edge values the issue asks for mixed in.
import fc from 'fast-check';
import * as Q from '../../src/math/quaternion';
import type { Quat } from '../../src/math/quaternion';
import type { Vec3 } from '../../src/math/vec3';
import { EPS, flatten, relativeError } from '../support/close';

const PI = Math.PI;

/** Any finite angle in [−π, π], with 0, ±π, ±π/2 and tiny angles mixed in. */
export const angle = fc.oneof(
  { weight: 8, arbitrary: fc.double({ min: -PI, max: PI, noNaN: true }) },
  { weight: 2, arbitrary: fc.constantFrom(0, PI, -PI, PI / 2, -PI / 2, 1e-9, -1e-12, PI - 1e-9) },
);

/** A middle Euler angle in [−π/2, π/2], with exact and near gimbal lock mixed in. */
export const middleAngle = fc.oneof(
  { weight: 8, arbitrary: fc.double({ min: -PI / 2, max: PI / 2, noNaN: true }) },
  {
    weight: 2,
    arbitrary: fc.constantFrom(
      0,
      PI / 2,
      -PI / 2,
      PI / 2 - 1e-7,
      -PI / 2 + 1e-10,
      PI / 2 - 1e-3,
      1e-9,
    ),
  },
);

/** An interpolation parameter in [0, 1], with the ends and points near them mixed in. */
export const unitInterval = fc.oneof(
  { weight: 8, arbitrary: fc.double({ min: 0, max: 1, noNaN: true }) },
  { weight: 2, arbitrary: fc.constantFrom(0, 1, 0.5, 1e-12, 1 - 1e-12) },
);

const coordinates = fc.tuple(
  fc.double({ min: -1, max: 1, noNaN: true }),
  fc.double({ min: -1, max: 1, noNaN: true }),
  fc.double({ min: -1, max: 1, noNaN: true }),
  fc.double({ min: -1, max: 1, noNaN: true }),
);

/** A unit quaternion: random directions plus ±1, ±i, ±j, ±k and a turn by a tiny angle. */
export const unitQuat: fc.Arbitrary<Quat> = fc.oneof(
  {
    weight: 9,
    arbitrary: coordinates
      .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) > 1e-3)
      .map(([w, x, y, z]) => Q.normalize(Q.quat(w, x, y, z))),
  },
  {
    weight: 1,
    arbitrary: fc.constantFrom(
      Q.IDENTITY,
      Q.quat(-1, 0, 0, 0),
      Q.I,
      Q.J,
      Q.K,
      Q.quat(0, -Math.SQRT1_2, 0, Math.SQRT1_2),
      Q.normalize(Q.quat(1, 1e-9, 0, 0)),
      Q.normalize(Q.quat(1e-9, 0, 1, 0)),
    ),
  },
);

/** A unit vector: random directions plus the axes and their negatives. */
export const unitVec: fc.Arbitrary<Vec3> = fc.oneof(
  {
    weight: 9,
    arbitrary: coordinates
      .filter(([x, y, z]) => Math.hypot(x, y, z) > 1e-3)
      .map(([x, y, z]) => {
        const n = Math.hypot(x, y, z);
        return { x: x / n, y: y / n, z: z / n };
      }),
  },
  {
    weight: 1,
    arbitrary: fc.constantFrom<Vec3>(
      { x: 1, y: 0, z: 0 },
      { x: -1, y: 0, z: 0 },
      { x: 0, y: 1, z: 0 },
      { x: 0, y: 0, z: -1 },
      { x: Math.SQRT1_2, y: -Math.SQRT1_2, z: 0 },
    ),
  },
);

/** The absolute angular difference of two angles, taken modulo 2π (so π and −π agree). */
export const angleGap = (a: number, b: number): number =>
  Math.abs(Math.atan2(Math.sin(a - b), Math.cos(a - b)));

/**
 * expectClose's test without its message, for properties run thousands of times (building the
 * message on every call is what makes them slow); fast-check reports the failing input.
 */
export const near = (actual: object | number, expected: object | number, eps = EPS): boolean =>
  relativeError(actual, expected) <= eps;

/** As near, but q and −q count as equal (expectCloseUpToSign's test). */
export const nearUpToSign = (actual: object, expected: object, eps = EPS): boolean =>
  near(actual, expected, eps) ||
  near(
    actual,
    flatten(expected).map((v) => -v),
    eps,
  );
