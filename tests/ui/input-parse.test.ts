import { describe, expect, it } from 'vitest';
import { describeNormalization, INPUT_LIMIT, parseInput } from '../../src/ui/input-parse';

describe('parseInput', () => {
  it('accepts plain, signed, decimal and exponent numbers, and the typographic minus', () => {
    expect(parseInput('1.5')).toEqual({ ok: true, value: 1.5 });
    expect(parseInput(' -2 ')).toEqual({ ok: true, value: -2 });
    expect(parseInput('\u22123')).toEqual({ ok: true, value: -3 });
    expect(parseInput('.25')).toEqual({ ok: true, value: 0.25 });
    expect(parseInput('1e-3')).toEqual({ ok: true, value: 0.001 });
    expect(parseInput('-0')).toEqual({ ok: true, value: 0 });
    expect(Object.is((parseInput('-0') as { value: number }).value, 0)).toBe(true);
    expect(parseInput(String(INPUT_LIMIT))).toEqual({ ok: true, value: INPUT_LIMIT });
  });

  it('refuses empty and non-numeric text with "Type a number"', () => {
    for (const text of ['', '   ', 'abc', '1e', '-', '1.2.3', 'NaN', 'Infinity', '0x10', '1,5']) {
      const r = parseInput(text);
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.message).toMatch(/^Type a number/);
    }
  });

  it('says that a value overflowing to Infinity is too large', () => {
    expect(parseInput('1e400')).toEqual({ ok: false, message: '1e400 is too large: it overflows to Infinity' });
    expect(parseInput('-1e400')).toMatchObject({ ok: false, message: '-1e400 is too large: it overflows to Infinity' });
  });

  it('refuses magnitudes beyond the limit', () => {
    const r = parseInput('2e6');
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toMatch(/^2e6 is too large/);
    expect(parseInput('-1000001').ok).toBe(false);
  });
});

describe('describeNormalization', () => {
  const q = ['qw', 'qx', 'qy', 'qz'];
  it('is empty when nothing changed (up to the shown digits)', () => {
    expect(describeNormalization({ qw: 1, qx: 0, qy: 0, qz: 0 }, { qw: 1, qx: 0, qy: 0, qz: 0 }, q)).toBe('');
    expect(describeNormalization({ qw: 0.7071, qx: 0.7071, qy: 0, qz: 0 }, { qw: Math.SQRT1_2, qx: Math.SQRT1_2, qy: 0, qz: 0 }, q)).toBe('');
  });

  it('names the zero quaternion that has no direction', () => {
    const text = describeNormalization({ qw: 0, qx: 0, qy: 0, qz: 0 }, { qw: 1, qx: 0, qy: 0, qz: 0 }, q);
    expect(text).toBe('A unit quaternion is needed: (0, 0, 0, 0) has no direction, so the checks use q = (1, 0, 0, 0).');
  });

  it('says when a quaternion or vector is scaled to length 1', () => {
    const text = describeNormalization({ qw: 2, qx: 0, qy: 0, qz: 0 }, { qw: 1, qx: 0, qy: 0, qz: 0 }, q);
    expect(text).toContain('is scaled to length 1');
    const v = describeNormalization({ vx: 0, vy: 0, vz: 0 }, { vx: 1, vy: 0, vz: 0 }, ['vx', 'vy', 'vz']);
    expect(v).toMatch(/^A unit vector is needed: \(0, 0, 0\) has no direction/);
  });

  it('lists any other changed field', () => {
    expect(describeNormalization({ ux: 900, uy: 1 }, { ux: 640, uy: 1 }, ['ux', 'uy'])).toBe(
      'ux = 900 is changed to 640 to fit the derivation.',
    );
  });
});
