// Differential tests against three.js as an oracle, for the products and the matrix conversions:
// multiply, rotateVector, fromRotationMatrix and toRotationMatrix, 10,000 seeded cases each, edge
// cases first (slerp, Euler angles and rotationBetween are in three-oracle-rotations.test.ts).
// three.js stores (x, y, z, w) and column-major matrices; Matrix4.set takes row-major arguments, so
// the layouts meet there. three.js computes these four in double precision with the same formulas,
// so the shared tolerance EPS = 1e-12 holds everywhere; no looser tolerance is needed.
import { Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { seededRandom } from '../../src/derivations/random';
import { rotateVector } from '../../src/math/action';
import type { Mat3 } from '../../src/math/mat3';
import * as Q from '../../src/math/quaternion';
import type { Quat } from '../../src/math/quaternion';
import { fromRotationMatrix, toRotationMatrix } from '../../src/math/rotation-matrix';
import type { Vec3 } from '../../src/math/vec3';
import { SEED, expectClose, expectCloseUpToSign } from '../support/close';

const CASES = 10_000;

/** Edge cases every comparison starts with: identity, −1, the units, 180° turns, tiny turns. */
const EDGES: Quat[] = [
  Q.IDENTITY,
  Q.quat(-1, 0, 0, 0),
  Q.I,
  Q.J,
  Q.K,
  Q.normalize(Q.quat(0, 1, 1, 0)),
  Q.normalize(Q.quat(0, 1, -2, 3)),
  Q.normalize(Q.quat(1, 1e-9, 0, 0)),
  Q.normalize(Q.quat(1e-9, 0, 0, 1)),
  Q.normalize(Q.quat(1e-12, 1, 1, 1)),
  Q.quat(0.5, -0.5, 0.5, -0.5),
];

/** A reproducible stream of unit quaternions: the edge cases, then uniform ones on S³. */
function unitQuats(seed: number): Quat[] {
  const random = seededRandom(seed);
  const out = [...EDGES];
  while (out.length < CASES) {
    const q = Q.quat(2 * random() - 1, 2 * random() - 1, 2 * random() - 1, 2 * random() - 1);
    const n = Q.squaredNorm(q);
    if (n > 0.01 && n <= 1) out.push(Q.normalize(q)); // rejection sampling: uniform on S³
  }
  return out;
}

/** Vectors: the axes, zero, tiny and large ones, then random ones in [−10, 10]³. */
function vectors(seed: number): Vec3[] {
  const random = seededRandom(seed);
  const out: Vec3[] = [
    { x: 0, y: 0, z: 0 },
    { x: 1, y: 0, z: 0 },
    { x: 0, y: -1, z: 0 },
    { x: 0, y: 0, z: 1 },
    { x: 1e-10, y: -1e-10, z: 1e-10 },
    { x: 1e6, y: 2e6, z: -3e6 },
  ];
  while (out.length < CASES)
    out.push({ x: 20 * random() - 10, y: 20 * random() - 10, z: 20 * random() - 10 });
  return out;
}

const toThree = (q: Quat) => new Quaternion(q.x, q.y, q.z, q.w);
const fromThree = (q: Quaternion): Quat => Q.quat(q.w, q.x, q.y, q.z);
/** Our row-major 3×3 as the upper-left block of a three.js Matrix4 (set() takes rows). */
const toThreeMatrix = (m: Mat3) =>
  new Matrix4().set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1);
/** The upper-left 3×3 of a three.js Matrix4 (column-major elements) as our row-major Mat3. */
const fromThreeMatrix = (m: Matrix4): Mat3 => {
  const e = m.elements;
  return [e[0]!, e[4]!, e[8]!, e[1]!, e[5]!, e[9]!, e[2]!, e[6]!, e[10]!];
};

describe('three.js as an oracle', () => {
  it('multiply agrees with Quaternion.multiplyQuaternions (10,000 pairs, non-unit ones too)', () => {
    const as = unitQuats(SEED);
    const bs = unitQuats(SEED + 1).reverse();
    const random = seededRandom(SEED + 2);
    for (let i = 0; i < CASES; i++) {
      // Every third pair is scaled off the unit sphere: the product is defined for any q.
      const s = i % 3 === 0 ? 0.1 + 5 * random() : 1;
      const a = Q.scale(as[i]!, s);
      const b = bs[i]!;
      const theirs = fromThree(new Quaternion().multiplyQuaternions(toThree(a), toThree(b)));
      expectClose(Q.multiply(a, b), theirs); // the same product, so no sign freedom
    }
  });

  it('rotateVector agrees with Vector3.applyQuaternion (10,000 rotations)', () => {
    const qs = unitQuats(SEED + 3);
    const vs = vectors(SEED + 4);
    for (let i = 0; i < CASES; i++) {
      const v = vs[i]!;
      const theirs = new Vector3(v.x, v.y, v.z).applyQuaternion(toThree(qs[i]!));
      // expectClose is relative to the largest component (≥ |v|/√3), so large vectors pass too.
      expectClose(rotateVector(qs[i]!, v), { x: theirs.x, y: theirs.y, z: theirs.z });
    }
  });

  it('fromRotationMatrix agrees with Quaternion.setFromRotationMatrix, sign-blind (10,000 matrices)', () => {
    const qs = unitQuats(SEED + 5);
    for (let i = 0; i < CASES; i++) {
      // Half the matrices are ours, half three.js's own makeRotationFromQuaternion.
      const m =
        i % 2 === 0
          ? toRotationMatrix(qs[i]!)
          : fromThreeMatrix(new Matrix4().makeRotationFromQuaternion(toThree(qs[i]!)));
      const theirs = fromThree(new Quaternion().setFromRotationMatrix(toThreeMatrix(m)));
      const ours = fromRotationMatrix(m);
      expectCloseUpToSign(ours, theirs); // q and −q are the same rotation: the sign is free
      expectCloseUpToSign(ours, qs[i]!);
    }
  });

  it('toRotationMatrix agrees with Matrix4.makeRotationFromQuaternion (10,000 quaternions)', () => {
    const qs = unitQuats(SEED + 6);
    for (let i = 0; i < CASES; i++) {
      const theirs = fromThreeMatrix(new Matrix4().makeRotationFromQuaternion(toThree(qs[i]!)));
      expectClose(toRotationMatrix(qs[i]!), theirs);
    }
    expect(CASES).toBeGreaterThanOrEqual(10_000);
  });
});
