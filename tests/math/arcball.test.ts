import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { rotateVector } from '../../src/math/action';
import {
  composeDrag,
  constrainToAxis,
  followCursorQuat,
  screenToBall,
  screenToBallInCircle,
  shoemakeQuat,
  turnAngle,
} from '../../src/math/arcball';
import { NonFiniteError, ZeroLengthError } from '../../src/math/errors';
import { sqrt } from '../../src/math/interpolation';
import * as Q from '../../src/math/quaternion';
import type { MutableQuat, Quat } from '../../src/math/quaternion';
import * as V from '../../src/math/vec3';
import type { Vec3 } from '../../src/math/vec3';
import { EPS, SEED, expectClose, expectCloseUpToSign } from '../support/close';
import { unitVec } from './arbitraries';

const RUNS = { numRuns: 1000, seed: SEED };
const W = 640;
const H = 480;
const angleBetween = (u: Vec3, v: Vec3): number => Math.atan2(V.length(V.cross(u, v)), V.dot(u, v));
/** A point on the visible half of the ball (z ≥ 0), as screenToBall gives. */
const ballPoint = fc
  .tuple(
    fc.double({ min: -0.2 * W, max: 1.2 * W, noNaN: true }),
    fc.double({ min: -0.2 * H, max: 1.2 * H, noNaN: true }),
  )
  .map(([px, py]) => screenToBall(px, py, W, H));
/** Shoemake's drags along a path of ball points, composed: q_total = q_drag q_start. */
const dragAlong = (points: readonly Vec3[], quat: (u: Vec3, v: Vec3) => Quat): Quat =>
  points.slice(1).reduce<Quat>((q, p, k) => composeDrag(quat(points[k]!, p), q), Q.IDENTITY);

describe('screenToBall ("2D to 3D", corrected per ERRATA #7)', () => {
  it('maps the canvas onto [−1, 1]², y up, and lifts onto the ball', () => {
    expect(screenToBall(W / 2, H / 2, W, H)).toEqual({ x: 0, y: 0, z: 1 });
    expect(screenToBall(0, H / 2, W, H)).toEqual({ x: -1, y: 0, z: 0 }); // the slide's formula gives x′ = 2
    expect(screenToBall(W, H / 2, W, H)).toEqual({ x: 1, y: 0, z: 0 });
    expect(screenToBall(W / 2, 0, W, H)).toEqual({ x: 0, y: 1, z: 0 }); // top of the screen is +y
    expectClose(screenToBall(W * 0.75, H / 2, W, H), V.vec3(0.5, 0, Math.sqrt(0.75)));
  });

  it('pushes points outside the circle, even off the canvas, onto the rim', () => {
    expectClose(screenToBall(0, 0, W, H), V.vec3(-Math.SQRT1_2, Math.SQRT1_2, 0));
    expect(screenToBall(-5000, H / 2, W, H)).toEqual({ x: -1, y: 0, z: 0 });
  });

  it('always gives a unit vector on the front half', () => {
    fc.assert(
      fc.property(ballPoint, (p) => {
        expect(Math.abs(V.length(p) - 1)).toBeLessThanOrEqual(4e-16);
        expect(p.z).toBeGreaterThanOrEqual(0);
      }),
      RUNS,
    );
  });

  it('has a round variant for a circle of given centre and radius', () => {
    expect(screenToBallInCircle(300, 200, 300, 200, 100)).toEqual({ x: 0, y: 0, z: 1 });
    expectClose(screenToBallInCircle(350, 200, 300, 200, 100), V.vec3(0.5, 0, Math.sqrt(0.75)));
    expect(screenToBallInCircle(300, 0, 300, 200, 100)).toEqual({ x: 0, y: 1, z: 0 });
  });

  it('refuses a canvas of zero size and a NaN pointer, by name', () => {
    expect(() => screenToBall(1, 1, 0, H)).toThrow(ZeroLengthError);
    expect(() => screenToBall(NaN, 1, W, H)).toThrow(NonFiniteError);
    expect(() => screenToBallInCircle(0, 0, 0, 0, -1)).toThrow(ZeroLengthError);
  });
});

describe('the two drag quaternions', () => {
  it('follow the cursor: sqrt(−qv qu) turns u onto v, by θ ("Computing a Quaternion")', () => {
    fc.assert(
      fc.property(ballPoint, ballPoint, (u, v) => {
        const q = followCursorQuat(u, v);
        const theta = angleBetween(u, v);
        expectClose(rotateVector(q, u), v, 4 * EPS);
        expect(turnAngle(q)).toBeCloseTo(theta, 12);
        // The slide's formula, literally: the square root of −qv qu = (u·v, u × v).
        const literal = sqrt(Q.multiply(Q.scale(Q.fromVector(v), -1), Q.fromVector(u)));
        if (theta < Math.PI - 1e-6) expectClose(q, literal, 4 * EPS);
      }),
      RUNS,
    );
  });

  it('Shoemake: qv qu⁻¹ turns by 2θ, the square of the follow-the-cursor turn ("Arcball Version")', () => {
    fc.assert(
      fc.property(ballPoint, ballPoint, (u, v) => {
        const q = shoemakeQuat(u, v);
        const theta = angleBetween(u, v);
        expectClose(q, Q.multiply(Q.fromVector(v), Q.inverse(Q.fromVector(u))), 4 * EPS);
        expect(turnAngle(q)).toBeCloseTo(Math.min(2 * theta, 2 * Math.PI - 2 * theta), 12);
        const f = followCursorQuat(u, v);
        expectCloseUpToSign(q, Q.multiply(f, f), 4 * EPS);
      }),
      RUNS,
    );
    // A quarter of the ball's arc is a half turn of the object.
    expect(turnAngle(shoemakeQuat(V.Z_AXIS, V.X_AXIS))).toBeCloseTo(Math.PI, 15);
  });

  it('degenerate drags (u = v, u = −v) give no NaN', () => {
    for (const u of [V.X_AXIS, V.Z_AXIS, V.normalize(V.vec3(1, -2, 0.5))]) {
      const minus = V.scale(u, -1);
      expect(followCursorQuat(u, u)).toEqual(Q.IDENTITY);
      expect(shoemakeQuat(u, u)).toEqual(Q.IDENTITY);
      const half = followCursorQuat(u, minus);
      expectClose(rotateVector(half, u), minus);
      expect(Q.sameRotation(shoemakeQuat(u, minus), Q.IDENTITY)).toBe(true); // a full 360°
    }
    expect(() => shoemakeQuat(V.ZERO3, V.X_AXIS)).toThrow(ZeroLengthError);
    expect(() => composeDrag(Q.quat(NaN, 0, 0, 0), Q.IDENTITY)).toThrow(NonFiniteError);
    expect(() => turnAngle(Q.quat(NaN, 0, 0, 0))).toThrow(NonFiniteError);
  });
});

describe('composing drags, and why the 2θ arcball is useful', () => {
  it("a drag straight across the ball turns Shoemake's object a full 360°", () => {
    const path = Array.from({ length: 65 }, (_, k) => screenToBall((k / 64) * W, H / 2, W, H));
    expectClose(dragAlong(path, shoemakeQuat), Q.quat(-1, 0, 0, 0)); // −1: one full turn
    expectCloseUpToSign(dragAlong(path.slice(0, 33), shoemakeQuat), Q.quat(0, 0, 1, 0)); // half way: 180°
    expect(turnAngle(dragAlong(path, followCursorQuat))).toBeCloseTo(Math.PI, 12); // the cursor's 180°
  });

  it("Shoemake's is path-independent: any closed loop of drags gives the identity", () => {
    fc.assert(
      fc.property(fc.array(ballPoint, { minLength: 1, maxLength: 12 }), (loop) => {
        const q = dragAlong([...loop, loop[0]!], shoemakeQuat);
        expectCloseUpToSign(q, Q.IDENTITY, 1e-12);
      }),
      RUNS,
    );
  });

  it('one drag u → t equals the drags u → v → t, whatever v', () => {
    fc.assert(
      fc.property(ballPoint, ballPoint, ballPoint, (u, v, t) => {
        expectCloseUpToSign(
          composeDrag(shoemakeQuat(v, t), shoemakeQuat(u, v)),
          shoemakeQuat(u, t),
          4 * EPS,
        );
      }),
      RUNS,
    );
  });

  it('the follow-the-cursor arcball is not: a closed loop leaves a net rotation', () => {
    // The cursor goes x → y → centre → x on the ball: three quarter-circle drags around an octant.
    const loop = [V.X_AXIS, V.Y_AXIS, V.Z_AXIS, V.X_AXIS];
    const follow = dragAlong(loop, followCursorQuat);
    // 90° left over about x: the solid angle the loop encloses (4π/8).
    expect(turnAngle(follow)).toBeCloseTo(Math.PI / 2, 12);
    expectClose(V.normalize(Q.vectorPart(follow)), V.X_AXIS);
    expectCloseUpToSign(dragAlong(loop, shoemakeQuat), Q.IDENTITY);
  });

  it('100,000 random drags keep |q| = 1 to 1e-12, with no NaN (renormalized in composeDrag)', () => {
    let seed = SEED >>> 0;
    const random = (): number => {
      seed = (seed + 0x6d2b79f5) >>> 0; // mulberry32
      let r = Math.imul(seed ^ (seed >>> 15), 1 | seed);
      r ^= r + Math.imul(r ^ (r >>> 7), 61 | r);
      return ((r ^ (r >>> 14)) >>> 0) / 4294967296;
    };
    const q: MutableQuat = { w: 1, x: 0, y: 0, z: 0 };
    const drag: MutableQuat = { w: 1, x: 0, y: 0, z: 0 };
    let worst = 0;
    for (let n = 0; n < 100_000; n++) {
      const u = screenToBall(random() * W, random() * H, W, H);
      const kind = n % 50;
      const v =
        kind === 0
          ? u
          : kind === 1
            ? V.scale(u, -1)
            : screenToBall(random() * W, random() * H, W, H);
      if (n % 2 === 0) shoemakeQuat(u, v, drag);
      else followCursorQuat(u, v, drag);
      composeDrag(drag, q, q);
      const err = Math.abs(Q.length(q) - 1);
      if (!(err <= worst)) worst = err; // NaN would stick here
    }
    expect(worst).toBeLessThan(1e-12);
    expect(Number.isNaN(q.w + q.x + q.y + q.z)).toBe(false);
  });

  it('composeDrag may write into its start quaternion', () => {
    const start = { ...shoemakeQuat(V.X_AXIS, V.normalize(V.vec3(1, 1, 1))) };
    const want = composeDrag(shoemakeQuat(V.Y_AXIS, V.Z_AXIS), start);
    expect(composeDrag(shoemakeQuat(V.Y_AXIS, V.Z_AXIS), start, start)).toBe(start);
    expect(start).toEqual(want);
  });
});

describe("constrainToAxis (Shoemake's constraint)", () => {
  it('puts the point on the great circle perpendicular to the axis, so drags turn about the axis', () => {
    fc.assert(
      fc.property(ballPoint, ballPoint, unitVec, (p0, p1, axis) => {
        const a = constrainToAxis(p0, axis);
        const b = constrainToAxis(p1, axis);
        expect(V.length(a)).toBeCloseTo(1, 14);
        expect(V.dot(a, axis)).toBeCloseTo(0, 14);
        const q = shoemakeQuat(a, b);
        // The turn's axis is ±axis (or there is no turn).
        expect(V.length(V.cross(Q.vectorPart(q), axis))).toBeLessThanOrEqual(1e-12);
      }),
      RUNS,
    );
  });

  it('projects as the paper does, flipping a back-half projection to the front', () => {
    expectClose(
      constrainToAxis(V.normalize(V.vec3(1, 1, 1)), V.Y_AXIS),
      V.vec3(Math.SQRT1_2, 0, Math.SQRT1_2),
    );
    expect(constrainToAxis(V.vec3(0.6, 0, 0.8), V.Z_AXIS)).toEqual({ x: 1, y: 0, z: 0 });
    const tilted = V.normalize(V.vec3(0, 1, 1));
    expect(constrainToAxis(V.vec3(0, 1, 0), tilted).z).toBeGreaterThanOrEqual(0);
  });

  it('a point on the axis gets a fixed perpendicular, not NaN', () => {
    const p = constrainToAxis(V.Z_AXIS, V.Z_AXIS);
    expect(V.dot(p, V.Z_AXIS)).toBe(0);
    expect(V.length(p)).toBeCloseTo(1, 15);
    expect(() => constrainToAxis(V.Z_AXIS, V.ZERO3)).toThrow(ZeroLengthError);
  });
});
