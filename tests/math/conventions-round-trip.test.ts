// Issue 15's main test: a rotation written in any convention, converted to any other and back, is
// the same rotation to 1e-12 (quaternions compared up to sign, as rotations).
//
// THE CONVENTIONS (58): the 32 ways to write a quaternion (2 orders × 2 rules × 2 senses × the
// lecture, Unity, ROS and Blender frames; src/math/conventions.ts), the 12 Euler sequences ×
// intrinsic / extrinsic (quatToSequence, then sequenceToQuat), the rotation matrix
// (toRotationMatrix / fromRotationMatrix) and axis-angle (toAxisAngle / fromAxisRotationAngle).
//
// THE SAMPLES: 10,000 unit quaternions drawn by fast-check with the fixed SEED (from four normals,
// Box–Muller; lengths below 1e-3 are redrawn, then normalised), plus 8 special rotations (±1,
// 180° turns, w = 0, a tiny turn) and, for each of the 24 Euler conventions, 48 rotations AT and
// NEAR gimbal lock (middle angle ±90° for Tait–Bryan, 0 and π for proper Euler, exactly and
// within 1e-13, 1e-10 and 1e-7), with seeded outer angles: 11,160 in all. At the lock only the
// rotation must come back, not the angles, and only the rotation is compared anywhere.
//
// WHY NOT EVERY PAIR AT EVERY SAMPLE: 58 × 58 = 3,364 ordered pairs × 11,160 samples is 37 million
// pair round trips (six conversions each), minutes on a slow machine. Every conversion A → B goes
// through the lecture's q (B.from(A.to(a))), so a pair's round trip is two hub round trips chained.
// The test therefore runs
//   1. every sample through the hub of every convention (q → A → q: 58 round trips a sample);
//   2. every sample through ONE pair A → B → A, the pairs taken in turn, so each of the 3,364
//      ordered pairs (A = B included) runs on at least 3 samples;
//   3. every pair on a smaller set of 204: the special rotations, four lock rotations of each
//      Euler convention (at the lock and 1e-13, 1e-10, 1e-7 from it) and the first 100 samples.
// Each keeps the 1e-12 bound, on the worst error found. The inner loops call no expect (building
// a message per check is what makes property tests slow): they keep the worst case, which the
// assertion names. About 1.5 s on this 2-core machine (2 s with the file's start-up); the timeout
// leaves room for a machine several times slower.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fromAxisRotationAngle, toAxisAngle } from '../../src/math/action';
import { LECTURE_FRAME, readQuat, writeQuat } from '../../src/math/conventions';
import type {
  AxisFrame,
  ComponentOrder,
  ProductRule,
  QuatConvention,
  RotationSense,
} from '../../src/math/conventions';
import {
  EULER_FRAMES,
  EULER_SEQUENCES,
  isProperEuler,
  quatToSequence,
  sequenceToQuat,
} from '../../src/math/euler';
import type { EulerTriple } from '../../src/math/euler';
import * as Q from '../../src/math/quaternion';
import type { Quat } from '../../src/math/quaternion';
import { fromRotationMatrix, toRotationMatrix } from '../../src/math/rotation-matrix';
import { EPS, SEED } from '../support/close';

const PI = Math.PI;
const SAMPLES = 10_000;
const FULL_SWEEP_RANDOM = 100;

/** One way to write a rotation: from the lecture's q, and back to a quaternion. */
interface Convention {
  readonly name: string;
  readonly from: (q: Quat) => unknown;
  readonly to: (x: unknown) => Quat;
}
const convention = <T>(name: string, from: (q: Quat) => T, to: (x: T) => Quat): Convention => ({
  name,
  from,
  to: to as (x: unknown) => Quat,
});

const FRAMES: Record<string, AxisFrame> = {
  lecture: LECTURE_FRAME,
  unity: ['+x', '+y', '-z'],
  ros: ['-z', '-x', '+y'],
  blender: ['+x', '-z', '+y'],
};
const quatConventions: Convention[] = (['wxyz', 'xyzw'] as ComponentOrder[]).flatMap((order) =>
  (['hamilton', 'jpl'] as ProductRule[]).flatMap((rule) =>
    (['active', 'passive'] as RotationSense[]).flatMap((sense) =>
      Object.entries(FRAMES).map(([frameName, frame]) => {
        const c: QuatConvention = { order, rule, sense, frame };
        return convention(
          `${order} ${rule} ${sense} ${frameName}`,
          (q) => writeQuat(q, c),
          (n) => readQuat(n, c),
        );
      }),
    ),
  ),
);
const eulerConventions: Convention[] = EULER_SEQUENCES.flatMap((seq) =>
  EULER_FRAMES.map((frame) =>
    convention(
      `Euler ${seq} ${frame}`,
      (q) => quatToSequence(q, seq, frame).angles,
      (a) => sequenceToQuat(a, seq, frame),
    ),
  ),
);
const CONVENTIONS: Convention[] = [
  ...quatConventions,
  ...eulerConventions,
  convention('rotation matrix', (q) => toRotationMatrix(q), fromRotationMatrix),
  convention('axis-angle', toAxisAngle, (a) => fromAxisRotationAngle(a.axis, a.rotationAngle)),
];

/** max |a − b| over the components, for the nearer of b and −b: the error as a rotation. */
function rotationError(a: Quat, b: Quat): number {
  const plus = Math.max(
    Math.abs(a.w - b.w),
    Math.abs(a.x - b.x),
    Math.abs(a.y - b.y),
    Math.abs(a.z - b.z),
  );
  const minus = Math.max(
    Math.abs(a.w + b.w),
    Math.abs(a.x + b.x),
    Math.abs(a.y + b.y),
    Math.abs(a.z + b.z),
  );
  const e = Math.min(plus, minus);
  return e === e ? e : Infinity; // NaN counts as the worst
}

/** A standard normal from two uniforms (Box–Muller), u in (0, 1]. */
const normal = fc
  .tuple(
    fc.double({ min: 2 ** -52, max: 1, noNaN: true }),
    fc.double({ min: 0, max: 1, noNaN: true }),
  )
  .map(([u, v]) => Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * PI * v));
/** A unit quaternion, uniform on S³: four normals, normalised (tiny lengths redrawn). */
const rotation = fc
  .tuple(normal, normal, normal, normal)
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) > 1e-3)
  .map(([w, x, y, z]) => Q.normalize(Q.quat(w, x, y, z)));

const random = fc.sample(rotation, { numRuns: SAMPLES, seed: SEED });

const SPECIAL: Quat[] = [
  Q.IDENTITY,
  Q.quat(-1, 0, 0, 0),
  Q.I,
  Q.J,
  Q.K,
  Q.normalize(Q.quat(0, 1, -1, 0.5)), // a 180° turn, w = 0
  Q.normalize(Q.quat(1, 1e-9, 0, 0)), // a tiny turn
  Q.normalize(Q.quat(1e-9, 0, 1, 1)), // almost a half turn
];

/** Rotations at and near each Euler convention's lock, with seeded outer angles. */
const outer = fc.sample(fc.tuple(fc.double({ min: -PI, max: PI, noNaN: true }), fc.double({ min: -PI, max: PI, noNaN: true })), { numRuns: 4, seed: SEED }); // prettier-ignore
const LOCKED: Quat[] = EULER_SEQUENCES.flatMap((seq) => {
  const near = [0, 1e-13, 1e-10, 1e-7];
  const middles = isProperEuler(seq)
    ? near.flatMap((d) => [d, PI - d, -d])
    : near.flatMap((d) => [PI / 2 - d, -PI / 2 + d, PI / 2 + d]);
  return EULER_FRAMES.flatMap((frame) =>
    middles.flatMap((m) =>
      outer.map(([a, c]) => sequenceToQuat([a, m, c] as EulerTriple, seq, frame)),
    ),
  );
});

/**
 * For the full pair sweep, four of each Euler convention's 48: at the lock and 1e-13, 1e-10, 1e-7
 * from it (LOCKED holds 3 middle angles per distance, each with 4 outer angle pairs).
 */
const LOCK_SWEEP = LOCKED.filter((_, n) => n % 12 === 0);

/** The worst case seen by a loop, to report once. */
interface Worst {
  error: number;
  where: string;
}
const track = (worst: Worst, error: number, where: () => string): void => {
  if (error > worst.error) {
    worst.error = error;
    worst.where = where();
  }
};
/** A → B → A from q: the rotation A reads after the trip. */
const pairTrip = (a: Convention, b: Convention, q: Quat): Quat =>
  a.to(a.from(b.to(b.from(a.to(a.from(q))))));

describe('round trips between every pair of conventions (issue 15)', { timeout: 60_000 }, () => {
  const samples = [...SPECIAL, ...LOCKED, ...random];
  const pairs = CONVENTIONS.flatMap((a) => CONVENTIONS.map((b) => [a, b] as const));

  it('covers what it says', () => {
    expect(CONVENTIONS).toHaveLength(32 + 24 + 2);
    expect(new Set(CONVENTIONS.map((c) => c.name)).size).toBe(CONVENTIONS.length);
    expect(random).toHaveLength(SAMPLES);
    expect(samples.length).toBeGreaterThanOrEqual(pairs.length);
    expect(LOCKED.length).toBe(12 * 2 * 12 * outer.length);
    expect(LOCK_SWEEP).toHaveLength(96);
  });

  it('1. every rotation → every convention → back (the hub of every pair)', () => {
    const worst: Worst = { error: 0, where: '' };
    for (const q of samples)
      for (const c of CONVENTIONS)
        track(worst, rotationError(c.to(c.from(q)), q), () => `${c.name} at ${Q.describe(q)}`);
    expect(worst.error, worst.where).toBeLessThanOrEqual(EPS);
  });

  it('2. every rotation through one pair A → B → A, the 3,364 pairs in turn', () => {
    const worst: Worst = { error: 0, where: '' };
    samples.forEach((q, n) => {
      const [a, b] = pairs[n % pairs.length]!;
      track(worst, rotationError(pairTrip(a, b, q), q), () => `${a.name} → ${b.name} at ${Q.describe(q)}`); // prettier-ignore
    });
    expect(worst.error, worst.where).toBeLessThanOrEqual(EPS);
  });

  it('3. every pair, on the special rotations, four lock rotations a convention, the first random ones', () => {
    const worst: Worst = { error: 0, where: '' };
    for (const q of [...SPECIAL, ...LOCK_SWEEP, ...random.slice(0, FULL_SWEEP_RANDOM)])
      for (const [a, b] of pairs)
        track(worst, rotationError(pairTrip(a, b, q), q), () => `${a.name} → ${b.name} at ${Q.describe(q)}`); // prettier-ignore
    expect(worst.error, worst.where).toBeLessThanOrEqual(EPS);
  });
});
