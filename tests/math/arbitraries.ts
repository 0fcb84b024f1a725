// The seeded fast-check generators of the math tests, with the lecture's edge cases mixed in:
// 0, ±1, tiny components, θ = 0, θ = π (w = 0), axis-aligned and antiparallel vectors, angles at
// ±π/2 (gimbal lock) and ±π, and the ends of [0, 1]; and the cheap closeness tests for properties
// run thousands of times.
import fc from 'fast-check';
import * as Q from '../../src/math/quaternion';
import type { Quat } from '../../src/math/quaternion';
import type { Vec3 } from '../../src/math/vec3';
import { EPS, SEED, flatten, relativeError } from '../support/close';

const PI = Math.PI;

/** The options every property uses: at least 1,000 runs, reproducible. */
export const RUNS = { numRuns: 1000, seed: SEED } as const;

/** A component: mostly in [−2, 2], often exactly 0, ±1, ½ or tiny. */
export const component: fc.Arbitrary<number> = fc.oneof(
  { weight: 3, arbitrary: fc.double({ min: -2, max: 2, noNaN: true }) },
  { weight: 1, arbitrary: fc.constantFrom(0, 1, -1, 0.5, -0.5, 1e-9, -1e-9, 1e-300) },
);

/** Any quaternion with moderate components (may be zero). */
export const anyQuat: fc.Arbitrary<Quat> = fc
  .tuple(component, component, component, component)
  .map(([w, x, y, z]) => Q.quat(w, x, y, z));

/** A quaternion whose N(q) is not tiny, so inverses are well conditioned. */
export const nonZeroQuat: fc.Arbitrary<Quat> = anyQuat.filter((q) => Q.squaredNorm(q) > 1e-6);

/** Any vector with moderate components (may be zero). */
export const anyVec: fc.Arbitrary<Vec3> = fc
  .tuple(component, component, component)
  .map(([x, y, z]) => ({ x, y, z }));

/** A vector of length > 1e-3, suitable as an axis. */
export const axisVec: fc.Arbitrary<Vec3> = fc.oneof(
  { weight: 4, arbitrary: anyVec.filter((v) => Math.hypot(v.x, v.y, v.z) > 1e-3) },
  {
    weight: 1,
    arbitrary: fc.constantFrom<Vec3>(
      { x: 1, y: 0, z: 0 },
      { x: 0, y: -1, z: 0 },
      { x: 0, y: 0, z: 1 },
      { x: 1e-3, y: 1e-3, z: 1e-3 },
    ),
  },
);

/** An angle in radians: mostly in [−2π, 2π], often exactly 0, ±π/2, ±π, 2π or tiny. */
export const angle: fc.Arbitrary<number> = fc.oneof(
  { weight: 3, arbitrary: fc.double({ min: -2 * Math.PI, max: 2 * Math.PI, noNaN: true }) },
  {
    weight: 1,
    arbitrary: fc.constantFrom(0, Math.PI, -Math.PI, Math.PI / 2, -Math.PI / 2, 2 * Math.PI, 1e-9),
  },
);

/** A pair of vectors that is often parallel or antiparallel (the degenerate cases). */
export const vecPair: fc.Arbitrary<[Vec3, Vec3]> = fc.oneof(
  fc.tuple(anyVec, anyVec),
  fc
    .tuple(axisVec, fc.constantFrom(1, -1, 2, -0.5))
    .map(([v, s]): [Vec3, Vec3] => [v, { x: v.x * s, y: v.y * s, z: v.z * s }]),
);

/** The components of a quaternion as an array, with −0 turned into 0 for exact comparisons. */
export const parts = (q: Quat): number[] => [q.w + 0, q.x + 0, q.y + 0, q.z + 0];

/** A principal angle, in [−π, π], with 0, ±π, ±π/2 and tiny angles mixed in. */
export const principalAngle = fc.oneof(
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

/** Unit quaternions: random ones, and the special rotations (±1, ±i, j, k, 180° turns, tiny turns). */
export const unitQuat: fc.Arbitrary<Quat> = fc.oneof(
  { weight: 4, arbitrary: nonZeroQuat.map((q) => Q.normalize(q)) },
  {
    weight: 4,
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
      Q.quat(0, -Math.SQRT1_2, 0, Math.SQRT1_2), // a 180° turn, w = 0
      Q.normalize(Q.quat(0, 1, -1, 0.5)), // θ = π/2: a 180° turn, w = 0
      Q.normalize(Q.quat(1, 1e-9, 0, 0)), // a tiny turn
      Q.normalize(Q.quat(1e-9, 0, 1, 0)), // almost a half turn
      Q.normalize(Q.quat(1e-9, 0, 1, 1)), // almost a half turn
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
