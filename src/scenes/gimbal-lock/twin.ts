// The gimbal-lock scene's quaternion twin, with no drawing ("Euler Angles": "gimbal lock: ambiguous
// roll & yaw"). Beside the rig, the same orientation is held as a unit quaternion q and turned
// directly: by an arcball drag (src/math/arcball.ts) or by a turn about the axis the locked rig has
// lost. The rig then shows q's Euler angles (quatToEuler), and where q moves a little and the angles
// cannot, the rig follows by a jump, which is recorded here so the readouts can say so.
import { fromAxisRotationAngle, rotateVector } from '../../math/action';
import { composeDrag, shoemakeQuat, turnAngle } from '../../math/arcball';
import { wrapAngle } from '../../math/angles';
import { quatToEuler } from '../../math/euler';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import { formatDegrees } from '../../widgets/numbers';
import {
  GIMBAL_FRAME,
  GIMBAL_ORDER,
  ease,
  lockState,
  ringOrientations,
  type GimbalAngles,
} from './logic';

/** The twin's state: its quaternion, and what the rig did while the twin last turned (or null). */
export interface TwinState {
  readonly q: Quat;
  readonly follow: FollowRecord | null;
}

/** How the rig followed one turn of the twin (a drag, a key step or the lost-axis turn). */
export interface FollowRecord {
  /** What turned the twin: 'drag', 'key' or 'turn' (about the lost axis). */
  readonly by: 'drag' | 'key' | 'turn';
  /** q when the turn began, and the rig's angles then. */
  readonly startQ: Quat;
  readonly start: GimbalAngles;
  /** The angle q has turned from startQ so far, and the most it turned in one step (radians). */
  readonly turned: number;
  readonly largestQStep: number;
  /** The step in which an angle changed most: the angles before and after it, and q's turn in it. */
  readonly largest: {
    readonly from: GimbalAngles;
    readonly to: GimbalAngles;
    readonly qStep: number;
  };
}

/** q written with the rig's quaternion q_yaw·q_pitch·q_roll. */
export const quatOfAngles = (a: GimbalAngles): Quat => ringOrientations(a).rollRing;

/**
 * The rig's angles for the orientation q (src/math's quatToEuler, order YXZ intrinsic): pitch in
 * [−90°, 90°], yaw and roll in [−180°, 180°]. At the lock only yaw − roll (or yaw + roll) is
 * defined; quatToEuler then sets roll to 0 and yaw takes the whole turn.
 */
export function anglesOfQuat(q: Quat): GimbalAngles {
  const { x, y, z } = quatToEuler(q, GIMBAL_ORDER, GIMBAL_FRAME).angles;
  return { yaw: y, pitch: x, roll: z };
}

/** q or −q, whichever is nearer `near` (the same rotation; the readout stays continuous). */
export const nearestSign = (q: Quat, near: Quat): Quat => (Q.dot(q, near) < 0 ? Q.scale(q, -1) : q);

/** The twin for the rig's angles a: q = ±q_yaw·q_pitch·q_roll, the sign nearest the twin's q so far. */
export function twinForAngles(a: GimbalAngles, previous: Quat = Q.IDENTITY): Quat {
  return nearestSign(quatOfAngles(a), previous);
}

/** True when the twin's q and the rig's angles are the same orientation (within eps). */
export const agrees = (q: Quat, a: GimbalAngles, eps = 1e-9): boolean =>
  Q.sameRotation(q, quatOfAngles(a), eps);

/**
 * The axis the rig loses at pitch ±90°, in world coordinates: q_yaw·Z, horizontal and at right
 * angles to both the yaw axle (vertical) and the pitch axle (q_yaw·X). No ring turns about it when
 * the roll axle has swung onto the yaw axle; away from the lock all three rings together still can.
 */
export const lostAxis = (a: GimbalAngles): Vec3 =>
  V.normalize(rotateVector(ringOrientations(a).yawRing, V.Z_AXIS));

/** The angle between two orientations, radians in [0, π] (sign-blind: q and −q are one). */
export const turnBetween = (a: Quat, b: Quat): number => turnAngle(Q.multiply(b, Q.conjugate(a)));

/** The largest change of yaw or roll from a to b, radians, across the ±180° seam (wrapped). */
export const yawRollStep = (a: GimbalAngles, b: GimbalAngles): number =>
  Math.max(Math.abs(wrapAngle(b.yaw - a.yaw)), Math.abs(wrapAngle(b.roll - a.roll)));

/** The largest change of any of the three angles from a to b, radians (yaw and roll wrapped). */
export const angleStep = (a: GimbalAngles, b: GimbalAngles): number =>
  Math.max(yawRollStep(a, b), Math.abs(b.pitch - a.pitch));

/**
 * The twin turned to `to` while the rig showed `rig`: the rig's new angles (q's, from quatToEuler)
 * and the twin with its record. `continues` carries on the record of the same kind of turn (the
 * moves of one drag, the frames of one lost-axis turn); otherwise a new record starts. Returns null
 * when q did not move (the rig keeps its angles: at the lock they are one of many names for q).
 */
export function followStep(
  rig: GimbalAngles,
  twin: TwinState,
  to: Quat,
  by: FollowRecord['by'],
  continues: boolean,
): { angles: GimbalAngles; twin: TwinState } | null {
  const q = nearestSign(Q.normalize(to), twin.q);
  const qStep = turnBetween(twin.q, q);
  if (!(qStep > 1e-12)) return null;
  const angles = anglesOfQuat(q);
  const step = { from: rig, to: angles, qStep };
  const previous = continues && twin.follow?.by === by ? twin.follow : null;
  const startQ = previous ? previous.startQ : twin.q;
  const keepOld =
    previous !== null &&
    angleStep(previous.largest.from, previous.largest.to) >= angleStep(rig, angles);
  const follow: FollowRecord = {
    by,
    startQ,
    start: previous ? previous.start : rig,
    turned: turnBetween(startQ, q),
    largestQStep: Math.max(previous?.largestQStep ?? 0, qStep),
    largest: keepOld ? previous.largest : step,
  };
  return { angles, twin: { q, follow } };
}

/** A change of yaw or roll of at least this much in one step is a jump (radians): 20°. */
export const JUMP = (20 * Math.PI) / 180;

/** True when the record holds a jump: yaw or roll changed by JUMP or more in one step. */
export const hasJump = (f: FollowRecord): boolean =>
  yawRollStep(f.largest.from, f.largest.to) >= JUMP;

/** Below 0.1° a step of q is written with three decimals (0.006°, not 0.0°). */
const SMALL_STEP = (0.1 * Math.PI) / 180;

/** The readout line saying how the rig followed the twin (the jump, when there was one). */
export function followText(f: FollowRecord): string {
  const what =
    f.by === 'turn' ? 'about the lost axis' : f.by === 'drag' ? 'by the drag' : 'by the key';
  const head = `q turned ${formatDegrees(f.turned)} ${what}, at most ${formatDegrees(f.largestQStep)} a step.`;
  const { from, to, qStep } = f.largest;
  if (!hasJump(f)) {
    return `${head} The rig followed smoothly: its angles moved at most ${formatDegrees(angleStep(from, to))} a step.`;
  }
  // "yaw jumped from 40.0° to 130.0°, roll from 15.0° to 105.0°": each angle that jumped.
  const which = (['yaw', 'roll'] as const)
    .filter((k) => Math.abs(wrapAngle(to[k] - from[k])) >= JUMP)
    .map(
      (k, i) =>
        `${k}${i === 0 ? ' jumped' : ''} from ${formatDegrees(from[k])} to ${formatDegrees(to[k])}`,
    )
    .join(', ');
  return `${head} The rig could only follow by a jump: ${which}, in one step where q turned ${formatDegrees(qStep, qStep < SMALL_STEP ? 3 : 1)}.`;
}

/** Length of the lost-axis turn, in seconds, and its angle (radians). */
export const LOST_TURN_SECONDS = 2;
export const LOST_TURN_ANGLE = (30 * Math.PI) / 180;

/**
 * q `elapsed` seconds into a turn of `angle` about the world axis `axis` from `start`, eased (starts
 * and ends at rest): q(t) = q_axis(angle·ease(t))·start. Done at the end; duration 0 (reduced
 * motion) is at the end at once.
 */
export function lostTurnAt(
  start: Quat,
  axis: Vec3,
  elapsed: number,
  duration = LOST_TURN_SECONDS,
  angle = LOST_TURN_ANGLE,
): { q: Quat; done: boolean } {
  const t = duration <= 0 ? 1 : Math.min(1, elapsed / duration);
  const q = Q.normalize(Q.multiply(fromAxisRotationAngle(axis, angle * ease(t)), start));
  return { q, done: t >= 1 };
}

/**
 * An arcball drag on the twin ("Arcball Version"): from ball point u to v (view coordinates: x right,
 * y up, z towards the reader), Shoemake's q_drag = q_v q_u⁻¹ turned into world coordinates by the
 * camera's orientation c (c·q_drag·c⁻¹), composed onto q at the press: q = q_drag·q_start.
 */
export function arcballTwin(start: Quat, u: Vec3, v: Vec3, camera: Quat): Quat {
  const inView = shoemakeQuat(u, v);
  const inWorld = Q.multiply(Q.multiply(camera, inView), Q.conjugate(camera));
  return composeDrag(inWorld, start);
}

/** How close to the lock the lost axis is drawn: the roll axle within 20° of the yaw axle. */
const SHOW_AXIS_GAP = (20 * Math.PI) / 180;

/**
 * The lost axis to draw through the twin, or null: the axis of the twin's last turn about it (a
 * key step or the lost-axis turn: the rig's lost axis when it began), else the rig's own lost axis
 * when the rig is within 20° of the lock.
 */
export function shownLostAxis(a: GimbalAngles, follow: FollowRecord | null): Vec3 | null {
  if (follow && follow.by !== 'drag') return lostAxis(follow.start);
  return lockState(a).axisGap <= SHOW_AXIS_GAP ? lostAxis(a) : null;
}
