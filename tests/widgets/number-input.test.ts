import { describe, expect, it } from 'vitest';
import {
  describeNormalization,
  INPUT_LIMIT,
  parseInput,
  readableNumber,
} from '../../src/widgets/number-input';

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
    for (const text of [
      '',
      '   ',
      'abc',
      '1e',
      '-',
      '1.2.3',
      'NaN',
      'Infinity',
      '1,5',
      '0x',
      'x10',
    ]) {
      const r = parseInput(text);
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.message).toMatch(/^Type a number/);
    }
  });

  it('refuses hexadecimal, binary and octal forms, which Number() would read, and names them', () => {
    expect(Number('0x10')).toBe(16); // what the parser must not do
    const cases: [string, string][] = [
      ['0x10', 'hexadecimal'],
      ['0X1f', 'hexadecimal'],
      ['-0x10', 'hexadecimal'],
      ['\u22120x10', 'hexadecimal'],
      ['0b101', 'binary'],
      ['+0B1', 'binary'],
      ['0o17', 'octal'],
    ];
    for (const [text, base] of cases) {
      expect(parseInput(text)).toEqual({
        ok: false,
        message: `Type a decimal number (“${text}” is written in ${base})`,
      });
    }
    // Leading zeros stay decimal, as today: "010" is ten, "0.5" and "0e0" are fine.
    expect(parseInput('010')).toEqual({ ok: true, value: 10 });
    expect(parseInput('0.5')).toEqual({ ok: true, value: 0.5 });
    expect(parseInput('0e0')).toEqual({ ok: true, value: 0 });
    expect(parseInput('+3')).toEqual({ ok: true, value: 3 });
    expect(parseInput('1E3')).toEqual({ ok: true, value: 1000 });
  });

  it('says that a value overflowing to Infinity is too large', () => {
    expect(parseInput('1e400')).toEqual({
      ok: false,
      message: '1e400 is too large: it overflows to Infinity',
    });
    expect(parseInput('-1e400')).toMatchObject({
      ok: false,
      message: '-1e400 is too large: it overflows to Infinity',
    });
  });

  it('refuses magnitudes beyond the limit', () => {
    const r = parseInput('2e6');
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toBe('2e6 is too large: keep it between −1,000,000 and 1,000,000');
    expect(parseInput('-1000001').ok).toBe(false);
    expect(parseInput('1', 2.5)).toEqual({ ok: true, value: 1 });
    expect(parseInput('3', 2.5)).toEqual({
      ok: false,
      message: '3 is too large: keep it between −2.5 and 2.5',
    });
  });

  it('writes numbers for people in messages: digit groups, a true minus, no exponent', () => {
    expect(readableNumber(1e6)).toBe('1,000,000');
    expect(readableNumber(-1e6)).toBe('−1,000,000');
    expect(readableNumber(0.25)).toBe('0.25');
    for (const x of [1e6, 1e9, 123456.5]) expect(readableNumber(x)).not.toMatch(/e/i);
  });
});

describe('describeNormalization', () => {
  const q = ['qw', 'qx', 'qy', 'qz'];
  it('is empty when nothing changed (up to the shown digits)', () => {
    expect(
      describeNormalization({ qw: 1, qx: 0, qy: 0, qz: 0 }, { qw: 1, qx: 0, qy: 0, qz: 0 }, q),
    ).toBe('');
    expect(
      describeNormalization(
        { qw: 0.7071, qx: 0.7071, qy: 0, qz: 0 },
        { qw: Math.SQRT1_2, qx: Math.SQRT1_2, qy: 0, qz: 0 },
        q,
      ),
    ).toBe('');
  });

  it('names the zero quaternion that has no direction', () => {
    const text = describeNormalization(
      { qw: 0, qx: 0, qy: 0, qz: 0 },
      { qw: 1, qx: 0, qy: 0, qz: 0 },
      q,
    );
    expect(text).toBe(
      'A unit quaternion is needed: q = (w, x, y, z) = (0, 0, 0, 0) has no direction, so the checks use (1, 0, 0, 0).',
    );
  });

  it('says when a quaternion or vector is scaled to length 1', () => {
    const text = describeNormalization(
      { qw: 2, qx: 0, qy: 0, qz: 0 },
      { qw: 1, qx: 0, qy: 0, qz: 0 },
      q,
    );
    expect(text).toBe(
      'A unit quaternion is needed: q = (w, x, y, z) = (2, 0, 0, 0) is scaled to length 1, so the checks use (1, 0, 0, 0).',
    );
    const v = describeNormalization({ vx: 0, vy: 0, vz: 0 }, { vx: 1, vy: 0, vz: 0 }, [
      'vx',
      'vy',
      'vz',
    ]);
    expect(v).toMatch(/^A unit vector is needed: v = \(x, y, z\) = \(0, 0, 0\) has no direction/);
    // A point written w last, as the matrix slides do, is named in its own order.
    const p = ['px', 'py', 'pz', 'pw'];
    expect(
      describeNormalization({ px: 0, py: 0, pz: 2, pw: 0 }, { px: 0, py: 0, pz: 1, pw: 0 }, p),
    ).toContain('p = (x, y, z, w) = (0, 0, 2, 0)');
  });

  it('lists any other changed field', () => {
    expect(describeNormalization({ ux: 900, uy: 1 }, { ux: 640, uy: 1 }, ['ux', 'uy'])).toBe(
      'ux = 900 is changed to 640 to fit the derivation.',
    );
  });
});
