// Tests of src/math/hypersphere.ts: the stereographic projection of S³ from a pole ±1 (a bijection
// onto 3-space that keeps angles and sends great circles to circles and lines) and the rotation
// ball (q and −q give one rotation vector; the two ends ±πn̂ of a diameter are one rotation).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fromAxisRotationAngle } from '../../src/math/action';
import { IllConditionedError, NonFiniteError, ZeroLengthError } from '../../src/math/errors';
import {
  fromRotationVector,
  fromStereographic,
  stereographic,
  stereographicUnchecked,
  toRotationVector,
  type Pole,
} from '../../src/math/hypersphere';
import * as Q from '../../src/math/quaternion';
import type { Quat } from '../../src/math/quaternion';
import * as V from '../../src/math/vec3';
import type { Vec3 } from '../../src/math/vec3';
import { EPS, expectClose, expectCloseUpToSign } from '../support/close';
import { RUNS, near, nearUpToSign, nonZeroQuat, unitQuat, unitVec } from './arbitraries';

const PI = Math.PI;
const pole = fc.constantFrom<Pole>(-1, 1);
/** The pole (pole, 0, 0, 0) as a quaternion. */
const poleQuat = (p: Pole): Quat => Q.quat(p, 0, 0, 0);
/** 1 − pole·w: 0 at the pole, 2 at its antipode (half the squared distance to the pole). */
const fromPole = (q: Quat, p: Pole): number => 1 - p * q.w;

/** Unit quaternions, with points a little way from either pole mixed in. */
const sphere = fc.oneof(
  { weight: 4, arbitrary: unitQuat },
  {
    weight: 1,
    arbitrary: fc
      .tuple(pole, unitVec, fc.constantFrom(1e-1, 1e-2, 1e-3, 1e-4))
      .map(([p, v, h]) => Q.normalize(Q.quat(p, h * v.x, h * v.y, h * v.z))),
  },
);

/** A point of 3-space: ±m·10^e with e from −8 to 6 per component, or exactly 0. */
const coordinate = fc.oneof(
  { weight: 4, arbitrary: fc.double({ min: -3, max: 3, noNaN: true }) },
  {
    weight: 2,
    arbitrary: fc
      .tuple(fc.double({ min: 1, max: 10, noNaN: true }), fc.integer({ min: -8, max: 6 }))
      .chain(([m, e]) => fc.constantFrom(m * 10 ** e, -m * 10 ** e)),
  },
  { weight: 1, arbitrary: fc.constantFrom(0, 1, -1) },
);
const point = fc.tuple(coordinate, coordinate, coordinate).map(([x, y, z]) => V.vec3(x, y, z));

/** The part of a perpendicular to the unit quaternions in `basis` (orthonormal), by Gram–Schmidt. */
function orthogonalize(a: Quat, basis: readonly Quat[]): Quat {
  let r = a;
  for (let pass = 0; pass < 2; pass++)
    for (const b of basis) r = Q.subtract(r, Q.scale(b, Q.dot(r, b)));
  return r;
}

/** The point cos t·e1 + sin t·e2 of the great circle through orthonormal e1, e2. */
const onCircle = (e1: Quat, e2: Quat, t: number): Quat =>
  Q.add(Q.scale(e1, Math.cos(t)), Q.scale(e2, Math.sin(t)));

/** The center of the circle through three points of 3-space (in their plane). */
function circumcenter(p0: Vec3, p1: Vec3, p2: Vec3): Vec3 {
  const a = V.subtract(p0, p2);
  const b = V.subtract(p1, p2);
  const n = V.cross(a, b);
  // c = p2 + ((|a|² b − |b|² a) × (a × b)) / (2 |a × b|²)
  const k = V.subtract(V.scale(b, V.dot(a, a)), V.scale(a, V.dot(b, b)));
  return V.add(p2, V.scale(V.cross(k, n), 1 / (2 * V.dot(n, n))));
}

/** The angle between two non-zero vectors of the same dimension, accurate near 0 and π. */
function angleBetween(a: readonly number[], b: readonly number[]): number {
  const na = Math.hypot(...a);
  const nb = Math.hypot(...b);
  const u = a.map((v) => v / na);
  const w = b.map((v) => v / nb);
  const diff = Math.hypot(...u.map((v, i) => v - w[i]!));
  const sum = Math.hypot(...u.map((v, i) => v + w[i]!));
  return 2 * Math.atan2(diff, sum);
}

describe('stereographic and fromStereographic are inverse', () => {
  it('q → p → q gives q back to 1e-12, from either pole, for q away from the pole', () => {
    fc.assert(
      fc.property(sphere, pole, (q, p) => {
        fc.pre(fromPole(q, p) > 1e-6);
        const back = fromStereographic(stereographic(q, p), p);
        return near(back, q) && Q.isUnit(back);
      }),
      RUNS,
    );
  });

  it('p → q → p gives p back to 1e-12 (relative to |p|), from either pole, near and far', () => {
    fc.assert(
      fc.property(point, pole, (x, p) => {
        const q = fromStereographic(x, p);
        return Q.isUnit(q) && near(stereographic(q, p), x);
      }),
      RUNS,
    );
  });

  it("sends the pole's antipode to the origin, the equator w = 0 to the unit sphere", () => {
    fc.assert(
      fc.property(unitVec, pole, (n, p) => {
        expect(V.length(stereographic(Q.quat(-p, 0, 0, 0), p))).toBe(0);
        const image = stereographic(Q.fromVector(n), p);
        expectClose(image, n);
        expectClose(fromStereographic(V.ZERO3, p), Q.quat(-p, 0, 0, 0));
      }),
      RUNS,
    );
  });

  it('projects q/|q| for any non-zero q; the unchecked form agrees on unit q', () => {
    fc.assert(
      fc.property(nonZeroQuat, pole, (q, p) => {
        const u = Q.normalize(q);
        fc.pre(fromPole(u, p) > 1e-2);
        const image = stereographic(q, p);
        const unchecked = stereographicUnchecked(u, p, V.vec3(0, 0, 0));
        return near(image, stereographic(u, p)) && near(unchecked, image);
      }),
      RUNS,
    );
  });

  it('writes into out', () => {
    const v = { x: 9, y: 9, z: 9 };
    expect(stereographic(Q.J, -1, v)).toBe(v);
    expectClose(v, V.Y_AXIS);
    const q = { w: 9, x: 9, y: 9, z: 9 };
    expect(fromStereographic(V.Y_AXIS, -1, q)).toBe(q);
    expectClose(q, Q.J);
  });
});

describe('stereographic: circles of S³ land on circles and lines', () => {
  it('a great circle through the pole lands on a straight line through the origin', () => {
    fc.assert(
      fc.property(unitQuat, pole, (b, p) => {
        const e1 = poleQuat(p);
        const rest = orthogonalize(b, [e1]);
        fc.pre(Q.length(rest) > 1e-3);
        const e2 = Q.normalize(rest);
        // t = 0 is the pole itself; t = π its antipode, which lands on the origin.
        const images = Array.from({ length: 24 }, (_, i) =>
          stereographic(onCircle(e1, e2, 0.1 + (i * (2 * PI - 0.2)) / 23), p),
        );
        const direction = V.normalize(V.subtract(images[0]!, images[23]!));
        // Each image's distance from the line through 0, relative to its own size.
        const off = images.map((x) => V.length(V.cross(x, direction)) / Math.max(1, V.length(x)));
        expect(Math.max(...off)).toBeLessThanOrEqual(1e-9);
      }),
      RUNS,
    );
  });

  it('a great circle not through the pole lands on a circle: coplanar, at one distance from a center', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, pole, (a, b, p) => {
        const e1 = a;
        const rest = orthogonalize(b, [e1]);
        fc.pre(Q.length(rest) > 1e-3);
        const e2 = Q.normalize(rest);
        const P = poleQuat(p);
        // The pole's squared distance from the circle's plane; 0.01 keeps the images within |p| < 20.
        fc.pre(1 - Q.dot(P, e1) ** 2 - Q.dot(P, e2) ** 2 > 0.01);
        const images = Array.from({ length: 24 }, (_, i) =>
          stereographic(onCircle(e1, e2, (i * 2 * PI) / 24), p),
        );
        const [p0, p1, p2] = [images[0]!, images[8]!, images[16]!];
        const center = circumcenter(p0, p1, p2);
        const radius = V.length(V.subtract(p0, center));
        const normal = V.normalize(V.cross(V.subtract(p1, p0), V.subtract(p2, p0)));
        const scale = Math.max(1, radius + V.length(center));
        const offCircle = images.map((x) => Math.abs(V.length(V.subtract(x, center)) - radius));
        const offPlane = images.map((x) => Math.abs(V.dot(V.subtract(x, p0), normal)));
        expect(Math.max(...offCircle) / scale).toBeLessThanOrEqual(1e-9);
        expect(Math.max(...offPlane) / scale).toBeLessThanOrEqual(1e-9);
      }),
      RUNS,
    );
  });
});

describe('stereographic is conformal', () => {
  it('keeps the angle between two tangent directions, stretching both by 1/(1 − pole·w)', () => {
    const h = 1e-6;
    /** The image of tangent direction t at q, by central differences. */
    const push = (q: Quat, t: Quat, p: Pole): number[] => {
      const plus = stereographic(Q.add(q, Q.scale(t, h)), p);
      const minus = stereographic(Q.subtract(q, Q.scale(t, h)), p);
      return [
        (plus.x - minus.x) / (2 * h),
        (plus.y - minus.y) / (2 * h),
        (plus.z - minus.z) / (2 * h),
      ];
    };
    fc.assert(
      fc.property(sphere, nonZeroQuat, nonZeroQuat, pole, (q, a, b, p) => {
        fc.pre(fromPole(q, p) > 0.1);
        const ta = orthogonalize(a, [q]);
        const tb = orthogonalize(b, [q]);
        fc.pre(Q.length(ta) > 1e-3 && Q.length(tb) > 1e-3);
        const t1 = Q.normalize(ta);
        const t2 = Q.normalize(tb);
        const i1 = push(q, t1, p);
        const i2 = push(q, t2, p);
        const before = angleBetween([t1.w, t1.x, t1.y, t1.z], [t2.w, t2.x, t2.y, t2.z]);
        expect(Math.abs(angleBetween(i1, i2) - before)).toBeLessThanOrEqual(1e-5);
        const stretch = 1 / fromPole(q, p);
        expect(Math.hypot(...i1) / stretch).toBeCloseTo(1, 5);
        expect(Math.hypot(...i2) / stretch).toBeCloseTo(1, 5);
      }),
      RUNS,
    );
  });
});

describe('the rotation ball: toRotationVector and fromRotationVector ("Uniqueness")', () => {
  it('q and −q give the same rotation vector, inside the ball of radius π', () => {
    fc.assert(
      fc.property(fc.oneof(unitQuat, nonZeroQuat), (q) => {
        const r = toRotationVector(q);
        return near(toRotationVector(Q.scale(q, -1)), r) && V.length(r) <= PI + EPS;
      }),
      RUNS,
    );
  });

  it('fromRotationVector(toRotationVector(q)) is ±q', () => {
    fc.assert(
      fc.property(unitQuat, (q) => nearUpToSign(fromRotationVector(toRotationVector(q)), q)),
      RUNS,
    );
  });

  it('the two ends ±πn̂ of a diameter of the surface are one rotation (a half turn about n̂)', () => {
    fc.assert(
      fc.property(unitVec, (n) => {
        const r = V.scale(n, PI);
        const a = fromRotationVector(r);
        const b = fromRotationVector(V.scale(r, -1));
        expect(Q.sameRotation(a, b)).toBe(true);
        expectCloseUpToSign(a, Q.fromVector(n));
      }),
      RUNS,
    );
  });

  it('turns by |r| about r/|r|, as fromAxisRotationAngle does; r = 0 is exactly 1', () => {
    fc.assert(
      fc.property(unitVec, fc.double({ min: -2 * PI, max: 2 * PI, noNaN: true }), (n, angle) => {
        fc.pre(angle !== 0);
        const q = fromRotationVector(V.scale(n, angle));
        return Q.isUnit(q) && near(q, fromAxisRotationAngle(n, angle));
      }),
      RUNS,
    );
    expect(fromRotationVector(V.ZERO3)).toEqual(Q.IDENTITY);
    const out = { w: 9, x: 9, y: 9, z: 9 };
    expect(fromRotationVector(V.vec3(0, 0, PI / 2), out)).toBe(out);
    expectClose(out, Q.quat(Math.SQRT1_2, 0, 0, Math.SQRT1_2));
  });

  it('worked examples: 90° about z is (0, 0, π/2), 270° about z is −90° about z, ±1 is 0', () => {
    const z = V.Z_AXIS;
    expectClose(toRotationVector(fromAxisRotationAngle(z, PI / 2)), V.vec3(0, 0, PI / 2));
    expectClose(toRotationVector(fromAxisRotationAngle(z, (3 * PI) / 2)), V.vec3(0, 0, -PI / 2));
    expectClose(toRotationVector(Q.IDENTITY), V.ZERO3);
    expectClose(toRotationVector(Q.quat(-1, 0, 0, 0)), V.ZERO3);
    expectClose(toRotationVector(Q.quat(2, 0, 0, 0)), V.ZERO3);
  });

  it('a half turn (w = 0) picks one end of the diameter, the same for q and −q', () => {
    for (const q of [Q.I, Q.K, Q.quat(0, 0, -3, 4), Q.quat(0, -1, 1, 0)]) {
      const r = toRotationVector(q);
      expect(toRotationVector(Q.scale(q, -1))).toEqual(r);
      expectClose(V.length(r), PI);
      expect(Q.sameRotation(fromRotationVector(r), Q.normalize(q))).toBe(true);
    }
    expectClose(toRotationVector(Q.quat(0, 0, -3, 4)), V.vec3(0, (3 * PI) / 5, (-4 * PI) / 5));
  });
});

describe('errors', () => {
  it('the pole itself, and points within 1e-16 of it, throw IllConditionedError', () => {
    for (const p of [-1, 1] as const) {
      expect(() => stereographic(poleQuat(p), p)).toThrow(IllConditionedError);
      expect(() => stereographic(Q.quat(3 * p, 0, 0, 0), p)).toThrow(IllConditionedError);
      expect(() => stereographic(Q.quat(p, 1e-10, 0, 0), p)).toThrow(IllConditionedError);
      // A little way off, the point is far out, finite and precise: |p| = (√(1 + h²) + 1)/h.
      const h = 1e-4;
      const far = V.length(stereographic(Q.quat(p, h, 0, 0), p));
      expect(far / ((Math.sqrt(1 + h * h) + 1) / h)).toBeCloseTo(1, 14);
    }
    expect(() => stereographic(Q.quat(-1, 0, 0, 0))).toThrow(/pole -1/);
  });

  it('NaN and ±Infinity throw NonFiniteError; the zero quaternion throws ZeroLengthError', () => {
    for (const bad of [NaN, Infinity, -Infinity]) {
      expect(() => stereographic(Q.quat(0, bad, 0, 0))).toThrow(NonFiniteError);
      expect(() => fromStereographic(V.vec3(0, 0, bad), 1)).toThrow(NonFiniteError);
      expect(() => toRotationVector(Q.quat(bad, 0, 0, 0))).toThrow(NonFiniteError);
      expect(() => fromRotationVector(V.vec3(bad, 0, 0))).toThrow(NonFiniteError);
    }
    expect(() => stereographic(Q.quat(0, 0, 0, 0))).toThrow(ZeroLengthError);
    expect(() => toRotationVector(Q.quat(0, 0, 0, 0))).toThrow(ZeroLengthError);
  });

  it('huge inputs stay finite: far points land near the pole, a huge rotation vector is a unit quaternion', () => {
    for (const p of [-1, 1] as const) {
      const q = fromStereographic(V.vec3(1e308, -1e308, 1e308), p);
      expect(Q.isUnit(q)).toBe(true);
      expectClose(q, poleQuat(p));
    }
    const r = fromRotationVector(V.vec3(1e308, 1e308, -1e308));
    expect(Q.isUnit(r)).toBe(true);
  });
});
