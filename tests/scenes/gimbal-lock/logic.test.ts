// Lock detection and the lock's consequences, as the reader sees them in the gimbal-lock scene.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { rotateVector } from '../../../src/math/action';
import { eulerToQuat } from '../../../src/math/euler';
import { sameRotation } from '../../../src/math/quaternion';
import * as V from '../../../src/math/vec3';
import {
  GIMBAL_FRAME,
  GIMBAL_ORDER,
  LOCK_ANIMATION_SECONDS,
  RING_REST_NORMALS,
  lockAnimationAt,
  lockMessage,
  lockState,
  ringOrientations,
  toEulerAngles,
  type GimbalAngles,
} from '../../../src/scenes/gimbal-lock/logic';
import { EPS, SEED, expectClose } from '../../support/close';

const deg = (d: number) => (d * Math.PI) / 180;
const angles = (yaw: number, pitch: number, roll: number): GimbalAngles => ({
  yaw: deg(yaw),
  pitch: deg(pitch),
  roll: deg(roll),
});
const q = (a: GimbalAngles) => eulerToQuat(toEulerAngles(a), GIMBAL_ORDER, GIMBAL_FRAME);
const anyAngle = fc.oneof(
  fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
  fc.constantFrom(0, Math.PI, -Math.PI, 1e-9),
);
const ringNormals = (a: GimbalAngles) => {
  const r = ringOrientations(a);
  return {
    yaw: rotateVector(r.yawRing, RING_REST_NORMALS.yaw),
    pitch: rotateVector(r.pitchRing, RING_REST_NORMALS.pitch),
    roll: rotateVector(r.rollRing, RING_REST_NORMALS.roll),
  };
};

describe('lockState', () => {
  it('is locked at pitch exactly ±90° (as the sliders set it) and not at 89° or 0°', () => {
    expect(lockState(angles(30, 90, 15)).locked).toBe(true);
    expect(lockState(angles(30, -90, 15)).locked).toBe(true);
    expect(lockState(angles(30, 89, 15)).locked).toBe(false);
    expect(lockState(angles(0, 0, 0)).locked).toBe(false);
  });

  it('at the lock the outer and middle rings lie in one plane; elsewhere all three planes differ', () => {
    fc.assert(
      fc.property(anyAngle, anyAngle, fc.constantFrom(90, -90), (yaw, roll, p) => {
        const n = ringNormals({ yaw, pitch: deg(p), roll });
        expect(Math.abs(V.dot(n.yaw, n.pitch))).toBeCloseTo(1, 12);
        expect(lockState({ yaw, pitch: deg(p), roll }).coplanarRings).toEqual(['yaw', 'pitch']);
      }),
      { numRuns: 1000, seed: SEED },
    );
    const n = ringNormals(angles(30, 20, 15));
    expect(Math.abs(V.dot(n.yaw, n.pitch))).toBeLessThan(0.5);
    expect(lockState(angles(30, 20, 15)).coplanarRings).toEqual([]);
    // Near the lock but not at it, the rings are not lit: their planes still differ.
    expect(lockState(angles(30, 89.999, 15)).coplanarRings).toEqual([]);
    expect(lockState(angles(30, 89.999, 15)).locked).toBe(false);
    // With a looser eps (a scene that warns early), the same rings count as coplanar.
    expect(lockState(angles(30, 89.999, 15), 1e-4).coplanarRings).toEqual(['yaw', 'pitch']);
  });

  it('at the lock the roll axle lies along the yaw axle (axis gap 0); at pitch p the gap is 90° − |p|', () => {
    expect(lockState(angles(40, 90, 0)).axisGap).toBeCloseTo(0, 7);
    expectClose(lockState(angles(40, 30, 10)).axisGap, deg(60), 1e-12);
    expectClose(lockState(angles(-70, -75, 10)).axisGap, deg(15), 1e-12);
  });

  it('at the lock, yaw +δ turns the aeroplane exactly as roll + rollPerYaw·δ does', () => {
    fc.assert(
      fc.property(
        anyAngle,
        anyAngle,
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.constantFrom(90, -90),
        (yaw, roll, d, p) => {
          const a = { yaw, pitch: deg(p), roll };
          const s = lockState(a);
          expect(s.rollPerYaw).toBe(p > 0 ? -1 : 1);
          expect(
            sameRotation(
              q({ ...a, yaw: yaw + d }),
              q({ ...a, roll: roll + s.rollPerYaw * d }),
              1e-12,
            ),
          ).toBe(true);
        },
      ),
      { numRuns: 1000, seed: SEED },
    );
  });

  it('away from the lock, yaw and roll do different things', () => {
    const a = angles(10, 40, 20);
    expect(sameRotation(q({ ...a, yaw: a.yaw + 0.2 }), q({ ...a, roll: a.roll - 0.2 }), 1e-6)).toBe(
      false,
    );
    expect(sameRotation(q({ ...a, yaw: a.yaw + 0.2 }), q({ ...a, roll: a.roll + 0.2 }), 1e-6)).toBe(
      false,
    );
    expect(lockState(a).rollPerYaw).toBe(0);
  });

  it('the inner ring carries the whole rotation: q = q_yaw · q_pitch · q_roll', () => {
    const a = angles(30, 20, 15);
    const r = ringOrientations(a);
    expectClose({ ...r.rollRing }, { ...q(a) }, EPS);
    // The aeroplane's nose (−Z) at yaw 0, pitch +90: straight up.
    expectClose(
      { ...rotateVector(ringOrientations(angles(0, 90, 0)).rollRing, V.vec3(0, 0, -1)) },
      { x: 0, y: 1, z: 0 },
      1e-15,
    );
  });
});

describe('lockMessage', () => {
  it('says that yaw and roll turn about the same axis at the lock, with the right sign', () => {
    expect(lockMessage(angles(0, 90, 0))).toMatch(/yaw and roll now turn about the same axis/i);
    expect(lockMessage(angles(0, 90, 0))).toContain('lowering roll');
    expect(lockMessage(angles(0, -90, 0))).toContain('raising roll');
    expect(lockMessage(angles(0, 80, 0))).toMatch(
      /Close to lock: the roll axis is 10° from the yaw axis/,
    );
    expect(lockMessage(angles(0, 10, 0))).toMatch(/independent/);
    expect(lockMessage(angles(0, 10, 0))).toMatch(/middle angle at ±90° locks/); // as the keyframe scene says for its order
  });
});

describe('lockAnimationAt', () => {
  const start = angles(30, 20, 15);
  it('starts where it is, ends exactly at the lock, and keeps yaw and roll', () => {
    expect(lockAnimationAt(start, 0).angles).toEqual(start);
    const end = lockAnimationAt(start, LOCK_ANIMATION_SECONDS);
    expect(end.done).toBe(true);
    expect(end.angles).toEqual({ ...start, pitch: Math.PI / 2 });
    expect(lockState(end.angles).locked).toBe(true);
  });
  it('moves pitch monotonically, and toward −90° from a negative pitch', () => {
    let last = -Infinity;
    for (let t = 0; t <= LOCK_ANIMATION_SECONDS; t += 0.05) {
      const p = lockAnimationAt(start, t).angles.pitch;
      expect(p).toBeGreaterThanOrEqual(last);
      last = p;
    }
    expect(lockAnimationAt(angles(0, -10, 0), 99).angles.pitch).toBe(-Math.PI / 2);
  });
  it('with reduced motion (duration 0) it is at the lock at once', () => {
    const r = lockAnimationAt(start, 0, 0);
    expect(r.done).toBe(true);
    expect(r.angles.pitch).toBe(Math.PI / 2);
  });
});
