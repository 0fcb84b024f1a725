// Degrees and radians: the one conversion, exact where the UI relies on it.
import { describe, expect, it } from 'vitest';
import { degToRad, radToDeg, wrapAngle } from '../../src/math/angles';
import { expectClose } from '../support/close';

describe('angles', () => {
  it('90° is exactly π/2, so a slider at 90 reaches the lock exactly', () => {
    expect(degToRad(90)).toBe(Math.PI / 2);
    expect(degToRad(-90)).toBe(-Math.PI / 2);
    expect(radToDeg(Math.PI)).toBe(180);
  });
  it('round-trips the angles the sliders and fields use', () => {
    for (const d of [-180, -90, -7.5, 0, 7.5, 45, 120, 360])
      expect(radToDeg(degToRad(d))).toBeCloseTo(d, 12);
  });
});

describe('wrapAngle', () => {
  it('wraps into (−180°, 180°] and keeps 180°', () => {
    expectClose(wrapAngle(Math.PI), Math.PI);
    expectClose(wrapAngle(-Math.PI), Math.PI);
    expectClose(wrapAngle((210 * Math.PI) / 180), (-150 * Math.PI) / 180);
    expectClose(wrapAngle(0.3), 0.3);
  });
});
