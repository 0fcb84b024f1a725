// The q-and-minus-q scene's numbers ("Uniqueness"): q and −q give the same rotation (their matrices
// agree bit for bit), and slerp from q to −q (the long way, 'as-given') turns the object a full 360°.
// Pure: no DOM, no three.js.
import { fromAxisHalfAngle, toAxisAngle } from '../../math/action';
import { slerp } from '../../math/interpolation';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import { toRotationMatrix } from '../../math/rotation-matrix';
import type { Mat3 } from '../../math/mat3';
import * as V from '../../math/vec3';

/** The axis of the scene's q: tilted, so the turn is not about a body axis of the aeroplane. */
export const Q_AXIS = V.normalize(V.vec3(0.35, 1, 0.25));

/** q = (cos θ, v sin θ) about Q_AXIS for the lecture's half angle θ ("Uniqueness"). */
export const qFor = (halfAngle: number): Quat => fromAxisHalfAngle(Q_AXIS, halfAngle);

/** −q: every component negated. */
export const negate = (q: Quat): Quat => Q.scale(q, -1);

/**
 * The orientation shown: sign · slerp(q, −q, t) along the long arc ('as-given'). The sign toggle
 * multiplies the whole by −1, so it never moves the object, whatever t is.
 */
export function shownQuat(q: Quat, sign: 1 | -1, t: number): Quat {
  const s = slerp(q, negate(q), t, 'as-given');
  return sign === 1 ? s : negate(s);
}

/**
 * How far the object has turned from q at time t, measured: the rotation angle of r = s(t) q⁻¹,
 * 2·atan2(|r.xyz|, r.w), in [0°, 360°] (360° at t = 1: r = −1, a full turn).
 */
export function turnSoFar(q: Quat, t: number): number {
  const r = Q.multiply(shownQuat(q, 1, t), Q.inverse(q));
  return toAxisAngle(r).rotationAngle;
}

/** The two rotation matrices, and whether they are identical entry for entry (Object.is). */
export function matricesOfBoth(q: Quat): { plus: Mat3; minus: Mat3; identical: boolean } {
  const plus = toRotationMatrix(q);
  const minus = toRotationMatrix(negate(q));
  return { plus, minus, identical: plus.every((x, i) => Object.is(x, minus[i])) };
}

/** Seconds the "Play the 360° turn" animation takes (0 under reduced motion: it jumps). */
export const PLAY_SECONDS = 4;

/** t after `elapsed` seconds of the animation from t = 0 (ends exactly at 1). */
export const playAt = (elapsed: number, duration: number): number =>
  duration <= 0 || elapsed >= duration ? 1 : Math.max(0, elapsed / duration);
