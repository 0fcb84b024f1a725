// Readout numbers and typed angles: true minus signs, no "−0", clear messages for bad input.
import { describe, expect, it } from 'vitest';
import {
  degToRad,
  formatDegrees,
  formatNumber,
  formatQuat,
  parseDegrees,
  radToDeg,
} from '../../src/widgets/numbers';

describe('formatNumber', () => {
  it('uses a true minus and never shows −0', () => {
    expect(formatNumber(-1.5, 2)).toBe('\u22121.50');
    expect(formatNumber(-0.0001, 3)).toBe('0.000');
    expect(formatNumber(-0, 1)).toBe('0.0');
    expect(formatNumber(2, 0)).toBe('2');
  });
  it('shows non-finite values as themselves instead of hiding them', () => {
    expect(formatNumber(NaN)).toBe('NaN');
  });
});

describe('angles', () => {
  it('90° is exactly π/2, so a slider at 90 reaches the lock exactly', () => {
    expect(degToRad(90)).toBe(Math.PI / 2);
    expect(degToRad(-90)).toBe(-Math.PI / 2);
    expect(radToDeg(Math.PI)).toBe(180);
  });
  it('formats radians as degrees and quaternions scalar first', () => {
    expect(formatDegrees(Math.PI / 2)).toBe('90.0°');
    expect(formatQuat({ w: 1, x: 0, y: -0.5, z: 0 }, 2)).toBe('(1.00, 0.00, \u22120.50, 0.00)');
  });
});

describe('parseDegrees', () => {
  it('reads plain, signed, true-minus, degree-marked and exponent forms', () => {
    expect(parseDegrees(' 45 ', -90, 90)).toEqual({ ok: true, value: 45 });
    expect(parseDegrees('\u221230.5', -90, 90)).toEqual({ ok: true, value: -30.5 });
    expect(parseDegrees('12°', -90, 90)).toEqual({ ok: true, value: 12 });
    expect(parseDegrees('1e1', -90, 90)).toEqual({ ok: true, value: 10 });
  });
  it('rejects empty text, words, NaN, huge values and out-of-range values with a message', () => {
    for (const text of ['', '   ', 'abc', 'NaN', '1e400', 'Infinity', '91', '-90.5']) {
      const r = parseDegrees(text, -90, 90);
      expect(r.ok, text).toBe(false);
      if (!r.ok) expect(r.message.length).toBeGreaterThan(5);
    }
    const r = parseDegrees('120', -90, 90);
    expect(!r.ok && r.message).toContain('−90° to 90°');
  });
});
