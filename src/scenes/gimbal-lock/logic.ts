// The gimbal-lock scene's logic, with no drawing ("Euler Angles": "rotate around global x, y, z …
// but we get gimbal lock: ambiguous roll & yaw"). The rig turns yaw about the vertical Y axis (outer
// ring), then pitch about the turned X axis (middle ring), then roll about the twice-turned Z axis,
// the nose line (inner ring): intrinsic order 'YXZ', q = q_yaw · q_pitch · q_roll. The aeroplane's nose
// points along −Z and its top along +Y, so a positive pitch lifts the nose.
import { rotateVector } from '../../math/action';
import { GIMBAL_LOCK_EPSILON, eulerToQuat, isGimbalLock } from '../../math/euler';
import type { EulerAngles, EulerFrame, EulerOrder } from '../../math/euler';
import type { Quat } from '../../math/quaternion';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import { radToDeg } from '../../widgets/numbers';

/** The rig's order and frame: yaw, then pitch, then roll, each about the turned axes. */
export const GIMBAL_ORDER: EulerOrder = 'YXZ';
export const GIMBAL_FRAME: EulerFrame = 'intrinsic';

/** The three angles in radians (the UI shows degrees). */
export interface GimbalAngles {
  readonly yaw: number;
  readonly pitch: number;
  readonly roll: number;
}

/** Ranges of the sliders, in degrees: pitch stops at the lock, ±90°. */
export const RANGES_DEG = { yaw: [-180, 180], pitch: [-90, 90], roll: [-180, 180] } as const;

/** The angles under the math module's axis names: pitch = x, yaw = y, roll = z. */
export const toEulerAngles = (a: GimbalAngles): EulerAngles => ({
  x: a.pitch,
  y: a.yaw,
  z: a.roll,
});

/** The orientation of each ring: outer = q_yaw, middle = q_yaw q_pitch, inner (and plane) = all three. */
export interface RingOrientations {
  readonly yawRing: Quat;
  readonly pitchRing: Quat;
  readonly rollRing: Quat;
}

/** Each ring's orientation, from src/math's eulerToQuat with the later angles set to 0. */
export function ringOrientations(a: GimbalAngles): RingOrientations {
  return {
    yawRing: eulerToQuat({ x: 0, y: a.yaw, z: 0 }, GIMBAL_ORDER, GIMBAL_FRAME),
    pitchRing: eulerToQuat({ x: a.pitch, y: a.yaw, z: 0 }, GIMBAL_ORDER, GIMBAL_FRAME),
    rollRing: eulerToQuat(toEulerAngles(a), GIMBAL_ORDER, GIMBAL_FRAME),
  };
}

/** The unturned normal of each ring's plane: each plane holds its own axle and the next ring's. */
export const RING_REST_NORMALS = { yaw: V.Z_AXIS, pitch: V.Y_AXIS, roll: V.X_AXIS } as const;

/** What the lock looks like at these angles. */
export interface LockState {
  /** True at pitch ±90° (src/math's isGimbalLock on the middle angle). */
  readonly locked: boolean;
  /** +1 at pitch +90°, −1 at −90°, 0 when not locked. */
  readonly pitchSign: 1 | -1 | 0;
  /** The rings whose planes coincide (the outer and middle rings at the lock), which light up. */
  readonly coplanarRings: readonly ('yaw' | 'pitch')[];
  /** Locked: a roll of +δ does what a yaw of (rollPerYaw · δ) does; 0 when not locked. */
  readonly rollPerYaw: 1 | -1 | 0;
  /** World directions of the yaw axle (vertical) and the roll axle (the nose line). */
  readonly yawAxis: Vec3;
  readonly rollAxis: Vec3;
  /** The angle between the yaw and roll axle lines, radians in [0, π/2]: 0 when locked. */
  readonly axisGap: number;
}

/**
 * Lock detection for the rig: which rings line up, and how roll and yaw relate. The outer and middle
 * rings share a plane when their normals are parallel, |n_yaw × n_pitch| < eps (that length is |cos pitch|).
 */
export function lockState(a: GimbalAngles, eps = GIMBAL_LOCK_EPSILON): LockState {
  const rings = ringOrientations(a);
  const locked = isGimbalLock(toEulerAngles(a), GIMBAL_ORDER, GIMBAL_FRAME, eps);
  const yawNormal = rotateVector(rings.yawRing, RING_REST_NORMALS.yaw);
  const pitchNormal = rotateVector(rings.pitchRing, RING_REST_NORMALS.pitch);
  const coplanar = V.length(V.cross(yawNormal, pitchNormal)) < eps;
  const yawAxis = V.Y_AXIS;
  const rollAxis = rotateVector(rings.pitchRing, V.Z_AXIS);
  const cos = Math.min(1, Math.abs(V.dot(yawAxis, rollAxis)));
  const pitchSign = !locked ? 0 : Math.sin(a.pitch) > 0 ? 1 : -1;
  // At pitch +90° the roll axle points along −Y (the nose line turned up): q = q_yaw(yaw − roll) q_pitch,
  // so roll +δ is yaw −δ; at −90° it points along +Y and roll +δ is yaw +δ.
  const rollPerYaw = !locked ? 0 : V.dot(yawAxis, rollAxis) > 0 ? 1 : -1;
  return {
    locked,
    pitchSign,
    coplanarRings: coplanar ? ['yaw', 'pitch'] : [],
    rollPerYaw,
    yawAxis,
    rollAxis,
    axisGap: Math.acos(cos),
  };
}

/** The live message beside the picture. */
export function lockMessage(a: GimbalAngles): string {
  const s = lockState(a);
  if (s.locked) {
    const sign = s.pitchSign > 0 ? '+90°' : '−90°';
    const same = s.rollPerYaw > 0 ? 'raising' : 'lowering';
    return (
      `Gimbal lock at pitch ${sign}: the outer and middle rings lie in one plane. Yaw and roll now ` +
      `turn about the same axis: raising yaw by 10° does what ${same} roll by 10° does.`
    );
  }
  const gapDeg = Math.round(radToDeg(s.axisGap));
  if (gapDeg <= 20) {
    return `Close to lock: the roll axis is ${gapDeg}° from the yaw axis. At pitch ±90° they line up.`;
  }
  return 'Three independent turns: yaw, then pitch (the middle one), then roll. The middle angle at ±90° locks.';
}

/** Length of the "play into the lock" animation, in seconds. */
export const LOCK_ANIMATION_SECONDS = 1.6;

/** Smoothstep easing on [0, 1]: starts and ends at rest. */
export const ease = (t: number): number => {
  const c = Math.min(1, Math.max(0, t));
  return c * c * (3 - 2 * c);
};

/**
 * The angles `elapsed` seconds into the animation from `start` into the lock: pitch eases to +90°
 * (or −90° if it starts negative) while yaw and roll stay. Returns done = true at the end, exactly
 * at the lock. With duration 0 (reduced motion) it is at the lock at once.
 */
export function lockAnimationAt(
  start: GimbalAngles,
  elapsed: number,
  duration = LOCK_ANIMATION_SECONDS,
): { angles: GimbalAngles; done: boolean } {
  const target = start.pitch < 0 ? -Math.PI / 2 : Math.PI / 2;
  const t = duration <= 0 ? 1 : elapsed / duration;
  if (t >= 1) return { angles: { ...start, pitch: target }, done: true };
  return {
    angles: { ...start, pitch: start.pitch + (target - start.pitch) * ease(t) },
    done: false,
  };
}
