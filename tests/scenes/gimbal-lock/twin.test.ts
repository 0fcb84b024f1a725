// The quaternion twin beside the rig: it holds the rig's orientation as q, its own turns give the rig
// q's angles, and at the lock a small turn of q about the lost axis makes yaw and roll jump.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { rotateVector } from '../../../src/math/action';
import { turnAngle } from '../../../src/math/arcball';
import * as Q from '../../../src/math/quaternion';
import * as V from '../../../src/math/vec3';
import { lockState, type GimbalAngles } from '../../../src/scenes/gimbal-lock/logic';
import {
  JUMP,
  LOST_TURN_ANGLE,
  LOST_TURN_SECONDS,
  agrees,
  anglesOfQuat,
  arcballTwin,
  followStep,
  followText,
  hasJump,
  lostAxis,
  lostTurnAt,
  nearestSign,
  quatOfAngles,
  shownLostAxis,
  turnBetween,
  twinForAngles,
  type TwinState,
} from '../../../src/scenes/gimbal-lock/twin';
import { SEED, expectClose } from '../../support/close';

const deg = (d: number) => (d * Math.PI) / 180;
const toDeg = (r: number) => (r * 180) / Math.PI;
const angles = (yaw: number, pitch: number, roll: number): GimbalAngles => ({
  yaw: deg(yaw),
  pitch: deg(pitch),
  roll: deg(roll),
});
const twinAt = (a: GimbalAngles): TwinState => ({ q: quatOfAngles(a), follow: null });

/** Plays the lost-axis turn from the rig's angles a at `fps` frames a second, as the scene does. */
function playTurn(a: GimbalAngles, fps: number, duration = LOST_TURN_SECONDS) {
  let rig = a;
  let twin = twinAt(a);
  const axis = lostAxis(a);
  const from = twin.q;
  const frames: { rig: GimbalAngles; q: Q.Quat }[] = [];
  let continues = false;
  for (let elapsed = 0; ; elapsed += 1 / fps) {
    const { q, done } = lostTurnAt(from, axis, elapsed, duration);
    const r = followStep(rig, twin, q, 'turn', continues);
    if (r) {
      ({ angles: rig, twin } = r);
      continues = true;
      frames.push({ rig, q: twin.q });
    }
    if (done) break;
  }
  return { rig, twin, frames };
}

describe('the twin holds the rig’s orientation', () => {
  it('q for the angles is q_yaw·q_pitch·q_roll, and the angles read back from q give the same rotation', () => {
    const anyAngle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
    const anyPitch = fc.double({ min: -Math.PI / 2, max: Math.PI / 2, noNaN: true });
    fc.assert(
      fc.property(anyAngle, anyPitch, anyAngle, (yaw, pitch, roll) => {
        const q = quatOfAngles({ yaw, pitch, roll });
        expect(agrees(q, anglesOfQuat(q))).toBe(true);
      }),
      { numRuns: 500, seed: SEED },
    );
    // Away from the lock the angles come back as they were.
    expectClose(
      { ...anglesOfQuat(quatOfAngles(angles(30, 20, 15))) },
      { ...angles(30, 20, 15) },
      1e-12,
    );
  });

  it('the twin for new angles keeps the sign nearest its q so far (q and −q are one rotation)', () => {
    const a = angles(179, 10, 0);
    const b = angles(-179, 10, 0); // 2° on, across the slider's seam: q_yaw changes sign there
    const qa = quatOfAngles(a);
    expect(Q.dot(quatOfAngles(b), qa)).toBeLessThan(0);
    const qb = twinForAngles(b, qa);
    expect(Q.dot(qb, qa)).toBeGreaterThan(0);
    expect(turnBetween(qa, qb)).toBeCloseTo(deg(2), 12);
    expect(nearestSign(Q.scale(qa, -1), qa)).toEqual(qa);
  });
});

describe('the lost axis', () => {
  it('is horizontal and at right angles to the yaw axle and the pitch axle', () => {
    const a = angles(40, 90, 15);
    const axis = lostAxis(a);
    expect(axis.y).toBeCloseTo(0, 15);
    const pitchAxle = rotateVector(quatOfAngles({ ...a, pitch: 0, roll: 0 }), V.X_AXIS);
    expect(V.dot(axis, pitchAxle)).toBeCloseTo(0, 15);
    expect(V.length(axis)).toBeCloseTo(1, 15);
  });

  it('at the lock no change of the three angles turns about it, yet the twin turns about it smoothly', () => {
    const a = angles(40, 90, 15);
    const axis = lostAxis(a);
    // The angular velocity of each ring at the lock: yaw about Y, pitch about q_yaw·X, roll about
    // the roll axle (now also along Y). None has a part along the lost axis.
    const s = lockState(a);
    expect(V.dot(axis, s.yawAxis)).toBeCloseTo(0, 12);
    expect(V.dot(axis, s.rollAxis)).toBeCloseTo(0, 12);
    const { frames } = playTurn(a, 60);
    let worst = 0;
    for (let i = 1; i < frames.length; i++)
      worst = Math.max(worst, turnBetween(frames[i - 1]!.q, frames[i]!.q));
    expect(toDeg(worst)).toBeLessThan(1); // at 60 frames a second, under 1° a frame
  });
});

describe('the lost-axis turn', () => {
  it('turns q by 30° about the lost axis, eased, and ends exactly there; duration 0 jumps there', () => {
    const q0 = quatOfAngles(angles(40, 90, 15));
    const axis = lostAxis(angles(40, 90, 15));
    expect(lostTurnAt(q0, axis, 0).q).toEqual(Q.normalize(q0));
    const end = lostTurnAt(q0, axis, LOST_TURN_SECONDS);
    expect(end.done).toBe(true);
    expect(turnBetween(q0, end.q)).toBeCloseTo(LOST_TURN_ANGLE, 12);
    const half = lostTurnAt(q0, axis, LOST_TURN_SECONDS / 2);
    expect(half.done).toBe(false);
    expect(turnBetween(q0, half.q)).toBeCloseTo(LOST_TURN_ANGLE / 2, 12);
    const reduced = lostTurnAt(q0, axis, 0, 0);
    expect(reduced.done).toBe(true);
    expect(Q.sameRotation(reduced.q, end.q, 1e-12)).toBe(true);
  });

  it('at pitch 90° the rig follows by a jump: yaw 40° → 130°, roll 15° → 105°, while q turns a fraction of a degree', () => {
    const { rig, twin, frames } = playTurn(angles(40, 90, 15), 60);
    const f = twin.follow!;
    expect(hasJump(f)).toBe(true);
    expect(toDeg(f.turned)).toBeCloseTo(30, 9);
    expect(toDeg(f.largestQStep)).toBeLessThan(1);
    expect(toDeg(f.largest.from.yaw)).toBeCloseTo(40, 9);
    expect(toDeg(f.largest.to.yaw)).toBeCloseTo(130, 0);
    expect(toDeg(f.largest.to.roll)).toBeCloseTo(105, 0);
    expect(toDeg(f.largest.qStep)).toBeLessThan(0.1);
    // It ends at pitch 60°, yaw and roll where they jumped to; the twin and the rig agree.
    expect(toDeg(rig.pitch)).toBeCloseTo(60, 9);
    expect(toDeg(rig.yaw)).toBeCloseTo(130, 9);
    expect(agrees(twin.q, rig)).toBe(true);
    expect(frames.length).toBeGreaterThan(100);
    expect(followText(f)).toBe(
      'q turned 30.0° about the lost axis, at most 0.4° a step. The rig could only follow by a jump: ' +
        'yaw jumped from 40.0° to 130.0°, roll from 15.0° to 105.0°, in one step where q turned 0.006°.',
    );
  });

  it('away from the lock the same turn is followed smoothly by the angles', () => {
    const { twin } = playTurn(angles(30, 20, 15), 60);
    const f = twin.follow!;
    expect(hasJump(f)).toBe(false);
    expect(followText(f)).toMatch(
      /^q turned 30\.0° about the lost axis, at most 0\.\d° a step\. The rig followed smoothly: its angles moved at most \d\.\d° a step\.$/,
    );
  });

  it('with reduced motion (duration 0) it is one step of 30°, and the text says so', () => {
    const { twin, frames } = playTurn(angles(40, 90, 15), 60, 0);
    expect(frames).toHaveLength(1);
    expect(followText(twin.follow!)).toMatch(
      /at most 30\.0° a step.*yaw jumped from 40\.0° to 130\.0°/,
    );
  });
});

describe('followStep', () => {
  it('does nothing when q does not move (the rig keeps its own name for the lock)', () => {
    const a = angles(40, 90, 15);
    expect(followStep(a, twinAt(a), quatOfAngles(a), 'drag', false)).toBeNull();
  });

  it('a new gesture starts a new record; the moves of one gesture add up', () => {
    const a = angles(30, 20, 15);
    const t = twinAt(a);
    const turn = (q: Q.Quat, d: number) =>
      Q.multiply(Q.quat(Math.cos(deg(d) / 2), 0, Math.sin(deg(d) / 2), 0), q);
    const one = followStep(a, t, turn(t.q, 2), 'drag', false)!;
    const two = followStep(one.angles, one.twin, turn(t.q, 5), 'drag', true)!;
    expect(toDeg(two.twin.follow!.turned)).toBeCloseTo(5, 9);
    expect(toDeg(two.twin.follow!.largestQStep)).toBeCloseTo(3, 9);
    const fresh = followStep(two.angles, two.twin, turn(two.twin.q, 1), 'drag', false)!;
    expect(toDeg(fresh.twin.follow!.turned)).toBeCloseTo(1, 9);
    expect(fresh.twin.follow!.start).toEqual(two.angles);
  });
});

describe('the arcball drag on the twin', () => {
  it('turns by twice the angle between the ball points, about their normal seen through the camera', () => {
    const camera = Q.normalize(Q.quat(0.9, 0.1, 0.4, -0.1));
    const u = V.vec3(0, 0, 1);
    const v = V.normalize(V.vec3(Math.sin(deg(10)), 0, Math.cos(deg(10))));
    const q = arcballTwin(Q.IDENTITY, u, v, camera);
    expect(toDeg(turnAngle(q))).toBeCloseTo(20, 9);
    // The turn's axis is the view's up (u × v), in world coordinates: the camera's own up.
    const up = rotateVector(camera, V.Y_AXIS);
    const axis = V.normalize(V.vec3(q.x, q.y, q.z));
    expectClose({ ...axis }, { ...up }, 1e-12);
    // A drag back to the press point returns to the start (Shoemake's drags do not depend on the path).
    expect(Q.sameRotation(arcballTwin(q, v, v, camera), q, 1e-12)).toBe(true);
  });
});

describe('shownLostAxis', () => {
  it('is drawn near the lock, and during a turn about it, and not otherwise', () => {
    expect(shownLostAxis(angles(30, 20, 15), null)).toBeNull();
    expect(shownLostAxis(angles(30, 75, 15), null)).not.toBeNull();
    const a = angles(40, 90, 15);
    const { twin, rig } = playTurn(a, 30);
    // After the turn the rig's yaw has jumped, but the axis drawn is the one the twin turned about.
    expectClose({ ...shownLostAxis(rig, twin.follow)! }, { ...lostAxis(a) }, 1e-15);
    expect(JUMP).toBeCloseTo(deg(20), 15);
  });
});
