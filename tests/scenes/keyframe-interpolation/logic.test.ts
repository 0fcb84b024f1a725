// The keyframe scene's numbers as the reader sees them: the lecture's example (halfway at 120° about
// (1, 1, −1)/√3, gimbal lock at t = 1/2), slerp's constant speed, the lock preset's varying speed.
import { describe, expect, it } from 'vitest';
import { toAxisAngle } from '../../../src/math/action';
import { eulerToQuat, quatToEuler } from '../../../src/math/euler';
import { rotationAngleBetween } from '../../../src/math/interpolation';
import {
  DURATION_SECONDS,
  KEYFRAME_FRAME,
  PRESETS,
  advance,
  anglesDeg,
  eulerAnglesAt,
  lockTimes,
  paths,
  readingsAt,
  readoutLines,
  speedData,
  type Keyframes,
} from '../../../src/scenes/keyframe-interpolation/logic';
import { isConstant } from '../../../src/scenes/shared/speed-plot';
import { expectClose, expectCloseUpToSign } from '../../support/close';

const deg = (d: number) => (d * Math.PI) / 180;
const lecture = PRESETS[0]!.keys;
const lock = PRESETS[1]!.keys;
const across = PRESETS[2]!.keys;

describe("the lecture's example (0, 0, 0) → (180°, 180°, 0)", () => {
  it('goes through (n, n, 0); halfway it is turned 120° about (1, 1, −1)/√3, as the page says', () => {
    expectClose(eulerAnglesAt(lecture, 0.5), anglesDeg(90, 90, 0));
    const half = readingsAt(lecture, 0.5);
    const { axis, rotationAngle } = toAxisAngle(half.eulerQuat);
    expectClose(rotationAngle, deg(120), 1e-12);
    expectClose(axis, { x: 1 / Math.sqrt(3), y: 1 / Math.sqrt(3), z: -1 / Math.sqrt(3) }, 1e-12);
    // The page's distances from the start: about 42° at n = 30°, 83° at 60°, 120° at 90°.
    for (const [n, far] of [
      [30, 42],
      [60, 83],
      [90, 120],
    ] as const) {
      expect(Math.round((readingsAt(lecture, n / 180).eulerFromStart * 180) / Math.PI)).toBe(far);
    }
  });

  it('both paths end on the same pose, a roll of 180°; slerp is halfway at 90° about z', () => {
    const p = paths(lecture);
    expectCloseUpToSign(p.euler(1), eulerToQuat(anglesDeg(0, 0, 180), 'XYZ', KEYFRAME_FRAME));
    expectCloseUpToSign(p.slerp(1), p.euler(1));
    const { axis, rotationAngle } = toAxisAngle(p.slerp(0.5));
    expectClose(rotationAngle, deg(90), 1e-12);
    expectClose(Math.abs(axis.z), 1, 1e-12);
  });

  it('passes through gimbal lock at t = 1/2 (yaw, the middle angle of XYZ, is 90°)', () => {
    expect(lockTimes(lecture)).toEqual([0.5]);
    expect(quatToEuler(paths(lecture).euler(0.5), 'XYZ', KEYFRAME_FRAME).gimbalLock).toBe(true);
  });

  it('speed plot: slerp constant at 180°/4 s = 45°/s; Euler constant too here, √2 times faster, 254.6° in all', () => {
    const d = speedData(lecture);
    expect(isConstant(d.slerp)).toBe(true);
    expectClose(d.slerp.max, Math.PI, 1e-7);
    expectClose((d.slerp.max * 180) / Math.PI / DURATION_SECONDS, 45, 1e-6);
    // |ω|² = ẋ² + ẏ² + ż² − 2ẋż sin y with ż = 0: a steady √2 π per unit of t.
    expect(isConstant(d.euler, 1e-6)).toBe(true);
    expectClose(d.euler.max, Math.SQRT2 * Math.PI, 1e-6);
    expectClose(d.euler.total, Math.SQRT2 * Math.PI, 1e-6);
    expectClose(d.slerp.total, Math.PI, 1e-6);
    // The turn from the start: slerp's grows in a straight line, Euler's does not.
    d.slerpFromStart.speed.forEach((a, i) =>
      expectClose(a, Math.PI * d.slerpFromStart.t[i]!, 1e-9),
    );
    expect(Math.abs(d.eulerFromStart.speed[40]! - (Math.PI * 40) / 120)).toBeGreaterThan(deg(5));
  });
});

describe('the gimbal-lock preset (0, 60°, 0) → (180°, 120°, 150°)', () => {
  it('is a 30° turn for slerp, but the Euler speed varies and is slowest at the lock (t = 1/2)', () => {
    const p = paths(lock);
    expectClose(rotationAngleBetween(p.q0, p.q1), deg(30), 1e-12);
    expect(lockTimes(lock)).toHaveLength(1);
    expectClose(lockTimes(lock)[0]!, 0.5);
    const d = speedData(lock);
    expect(isConstant(d.slerp)).toBe(true);
    expectClose(d.slerp.max, deg(30), 1e-7);
    expect(isConstant(d.euler, 0.01)).toBe(false);
    // |ω|² = 180² + 60² + 150² − 2·180·150·sin y (degrees per unit t): sin y = 1 at the lock.
    const expected = (y: number) =>
      deg(Math.sqrt(180 ** 2 + 60 ** 2 + 150 ** 2 - 2 * 180 * 150 * Math.sin(deg(y))));
    expectClose(d.euler.speed[60]!, expected(90), 1e-6);
    expectClose(d.euler.speed[0]!, expected(60), 1e-4);
    expect(d.euler.min).toBeCloseTo(d.euler.speed[60]!, 12);
    expect(d.euler.total).toBeGreaterThan(2.5 * d.slerp.total); // 82° of turning for a 30° change
  });
});

describe('other keyframes', () => {
  it('yaw 179° → −179°: slerp turns 2°, the angles slide 358° the long way, through the lock at ±90°', () => {
    const d = speedData(across);
    expectClose(d.slerp.total, deg(2), 1e-6);
    expectClose(d.euler.total, deg(358), 1e-6);
    expectClose(lockTimes(across), [89 / 358, 269 / 358]);
  });

  it('lockTimes finds every crossing of ±90° and an end that sits on the lock', () => {
    const k = (y0: number, y1: number): Keyframes => ({
      start: anglesDeg(0, y0, 0),
      end: anglesDeg(0, y1, 0),
      order: 'XYZ',
    });
    expect(lockTimes(k(0, 45))).toEqual([]);
    expect(lockTimes(k(0, 360)).map((t) => Math.round(t * 1000) / 1000)).toEqual([0.25, 0.75]);
    expect(lockTimes(k(90, 90))).toEqual([0]);
    expect(lockTimes(k(-90, 0))).toEqual([0]);
    const zMiddle: Keyframes = {
      start: anglesDeg(0, 0, 0),
      end: anglesDeg(0, 0, 180),
      order: 'XZY',
    };
    expect(lockTimes(zMiddle)).toEqual([0.5]);
  });

  it('equal keyframes: both objects stand still, speeds 0, no NaN anywhere', () => {
    const still: Keyframes = {
      start: anglesDeg(10, 20, 30),
      end: anglesDeg(10, 20, 30),
      order: 'ZYX',
    };
    const d = speedData(still);
    expect(d.euler.max).toBeLessThan(1e-9);
    expect(d.slerp.max).toBeLessThan(1e-9);
    const r = readingsAt(still, 0.3);
    for (const x of [r.eulerFromStart, r.slerpFromStart, r.slerpQuat.w, r.slerpAngles.x])
      expect(Number.isFinite(x)).toBe(true);
  });
});

describe('advance', () => {
  it('moves t by dt·speed/duration, stops at 1, and caps a long stall at 0.1 s', () => {
    expectClose(advance(0, 1, 1), 1 / DURATION_SECONDS / 10);
    expectClose(advance(0, 0.05, 2), 0.1 / DURATION_SECONDS);
    expect(advance(0.99, 0.1, 2)).toBe(1);
    expect(advance(0.5, -1, 1)).toBe(0.5);
  });
});

describe('the slerp readout', () => {
  it('gives slerp’s angles their plainer name where they have one, and only there', () => {
    // Across ±180°, halfway: a plain 180° turn about the middle axis reads (180°, 0°, 180°).
    const half = readoutLines(across, 0.5, paths(across), speedData(across)).slerp;
    // Next to the triple, the line says it is the same orientation under another Euler triple.
    expect(half).toContain(
      'as angles (180.0°, 0.0°, 180.0°), which is (0.0°, 180.0°, 0.0°) by another name: the same orientation ' +
        'has different Euler triples (many names for one pose: Cardan angles are not unique);',
    );
    // Its end, yaw −179°, reads (180°, −1°, −180°): the same note, with the keyframe's own name.
    const end = readoutLines(across, 1, paths(across), speedData(across)).slerp;
    expect(end).toContain(
      'as angles (180.0°, −1.0°, −180.0°), which is (0.0°, −179.0°, 0.0°) by another name: the same orientation',
    );
    expect(end).not.toMatch(/NaN|Infinity|undefined/);
    const start = readoutLines(lecture, 0, paths(lecture), speedData(lecture)).slerp;
    expect(start).toContain('as angles (0.0°, 0.0°, 0.0°);');
    expect(start).not.toContain('another name');
  });
});
