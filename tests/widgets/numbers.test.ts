// The one number formatter and parser: true minus signs, no "−0", "∞" (never "Infinity" or
// "NaN"), decimal input only, and clear messages for bad input.
import { describe, expect, it } from 'vitest';
import * as M from '../../src/math/angles';
import * as N from '../../src/widgets/numbers';
import { quatOrder } from '../../src/state/quaternion-order';

describe('formatNumber', () => {
  it('uses a true minus and never shows −0', () => {
    expect(N.formatNumber(-1.5, 2)).toBe('\u22121.50');
    expect(N.formatNumber(-0.0001, 3)).toBe('0.000');
    expect(N.formatNumber(-0, 1)).toBe('0.0');
    expect(N.formatNumber(2, 0)).toBe('2');
  });
  it('shows ±Infinity as ∞ and NaN as a dash, never the words NaN, Infinity or undefined', () => {
    expect(N.formatNumber(NaN)).toBe('—');
    expect(N.formatNumber(Infinity)).toBe('∞');
    expect(N.formatNumber(-Infinity, 1)).toBe('\u2212∞');
    for (const x of [NaN, Infinity, -Infinity]) {
      expect(N.formatNumber(x)).not.toMatch(/NaN|Infinity|undefined/);
      expect(N.formatQuat({ w: x, x: 0, y: 0, z: 0 })).not.toMatch(/NaN|Infinity|undefined/);
    }
  });
  it('formatShort drops trailing zeros, keeps a true minus and never shows −0', () => {
    expect(N.formatShort(0.5)).toBe('0.5');
    expect(N.formatShort(-2)).toBe('\u22122');
    expect(N.formatShort(900)).toBe('900');
    expect(N.formatShort(1.23456)).toBe('1.2346');
    expect(N.formatShort(-0.00001)).toBe('0');
    expect(N.formatShort(10, 0)).toBe('10');
    expect(N.formatShort(Infinity)).toBe('∞');
  });
});

describe('angles', () => {
  it('re-exports the one conversion of src/math, for the scenes', () => {
    expect(N.degToRad).toBe(M.degToRad);
    expect(N.radToDeg).toBe(M.radToDeg);
  });
  it('formats radians as degrees, and quaternions named, in the page-wide order', () => {
    expect(N.formatDegrees(Math.PI / 2)).toBe('90.0°');
    const q = { w: 1, x: 0, y: -0.5, z: 0 };
    expect(N.formatQuat(q, 2)).toBe('(w 1.00, x 0.00, y \u22120.50, z 0.00)');
    quatOrder.set({ order: 'xyzw' });
    try {
      expect(N.formatQuat(q, 2)).toBe('(x 0.00, y \u22120.50, z 0.00, w 1.00)');
    } finally {
      quatOrder.set({ order: 'wxyz' });
    }
    expect(N.orderedQuat({ w: 'a', x: 'b', y: 'c', z: 'd' }, 'xyzw')).toBe('(x b, y c, z d, w a)');
    expect(N.quatNames('wxyz')).toEqual(['w', 'x', 'y', 'z']);
    expect(N.quatNames('xyzw')).toEqual(['x', 'y', 'z', 'w']);
  });
});

describe('parseDegrees', () => {
  it('reads plain, signed, true-minus, degree-marked and exponent forms', () => {
    expect(N.parseDegrees(' 45 ', -90, 90)).toEqual({ ok: true, value: 45 });
    expect(N.parseDegrees('\u221230.5', -90, 90)).toEqual({ ok: true, value: -30.5 });
    expect(N.parseDegrees('12°', -90, 90)).toEqual({ ok: true, value: 12 });
    expect(N.parseDegrees('1e1', -90, 90)).toEqual({ ok: true, value: 10 });
  });
  it('rejects empty text, words, NaN, huge values and out-of-range values with a message', () => {
    for (const text of ['', '   ', 'abc', 'NaN', '1e400', 'Infinity', '91', '-90.5']) {
      const r = N.parseDegrees(text, -90, 90);
      expect(r.ok, text).toBe(false);
      if (!r.ok) expect(r.message.length).toBeGreaterThan(5);
    }
    const r = N.parseDegrees('120', -90, 90);
    expect(!r.ok && r.message).toContain('−90° to 90°');
  });
  it('is decimal only, as every input: "0x10" is not 16°, "1,5" is not 1.5°', () => {
    expect(N.parseDegrees('0x10', -90, 90)).toEqual({
      ok: false,
      message: 'Type a decimal number (“0x10” is written in hexadecimal)',
    });
    expect(N.parseDegrees('0b1°', -90, 90)).toMatchObject({ ok: false });
    expect(N.parseDegrees('0o7', -90, 90)).toMatchObject({ ok: false });
    const comma = N.parseDegrees('1,5', -90, 90);
    expect(!comma.ok && comma.message).toContain('“1,5”');
    expect(N.parseDegrees('', -90, 90)).toEqual({ ok: false, message: 'Type a number of degrees' });
  });
});

describe('parseDecimal', () => {
  it('is the grammar parseInput and parseDegrees share, with no limit of its own', () => {
    expect(N.parseDecimal('2e6')).toEqual({ ok: true, value: 2e6 });
    expect(N.parseDecimal('7.')).toEqual({ ok: true, value: 7 });
    expect(N.parseDecimal('0x10')).toEqual(N.parseInput('0x10'));
    expect(N.parseDecimal('1e400')).toMatchObject({ ok: false, tooLarge: true });
    expect(N.parseDecimal('1,5')).toEqual({
      ok: false,
      message: 'Type a number with a decimal point (“1,5” has a comma)',
    });
  });
});

describe('parseInput', () => {
  it('accepts plain, signed, decimal and exponent numbers, and the typographic minus', () => {
    expect(N.parseInput('1.5')).toEqual({ ok: true, value: 1.5 });
    expect(N.parseInput(' -2 ')).toEqual({ ok: true, value: -2 });
    expect(N.parseInput('\u22123')).toEqual({ ok: true, value: -3 });
    expect(N.parseInput('.25')).toEqual({ ok: true, value: 0.25 });
    expect(N.parseInput('1e-3')).toEqual({ ok: true, value: 0.001 });
    expect(N.parseInput('-0')).toEqual({ ok: true, value: 0 });
    expect(Object.is((N.parseInput('-0') as { value: number }).value, 0)).toBe(true);
    expect(N.parseInput(String(N.INPUT_LIMIT))).toEqual({ ok: true, value: N.INPUT_LIMIT });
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
      const r = N.parseInput(text);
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
      expect(N.parseInput(text)).toEqual({
        ok: false,
        message: `Type a decimal number (“${text}” is written in ${base})`,
      });
    }
    // Leading zeros stay decimal, as today: "010" is ten, "0.5" and "0e0" are fine.
    expect(N.parseInput('010')).toEqual({ ok: true, value: 10 });
    expect(N.parseInput('0.5')).toEqual({ ok: true, value: 0.5 });
    expect(N.parseInput('0e0')).toEqual({ ok: true, value: 0 });
    expect(N.parseInput('+3')).toEqual({ ok: true, value: 3 });
    expect(N.parseInput('1E3')).toEqual({ ok: true, value: 1000 });
  });

  it('refuses a non-zero size below `smallest` when given one (the calculator’s 0.000001), never 0', () => {
    expect(N.parseInput('1e-7')).toEqual({ ok: true, value: 1e-7 }); // the panels: no lower bound
    expect(N.parseInput('1e-7', N.INPUT_LIMIT, 1e-6)).toEqual({
      ok: false,
      message: '1e-7 is too small: use 0 or a size of at least 0.000001',
    });
    expect(N.parseInput('−1e-7', N.INPUT_LIMIT, 1e-6)).toMatchObject({ ok: false });
    expect(N.parseInput('0', N.INPUT_LIMIT, 1e-6)).toEqual({ ok: true, value: 0 });
    expect(N.parseInput('1e-6', N.INPUT_LIMIT, 1e-6)).toEqual({ ok: true, value: 1e-6 });
  });

  it('says that a value beyond the double range is too large, without the word Infinity', () => {
    expect(N.parseDecimal('1e400')).toEqual({
      ok: false,
      message: '1e400 is too large: beyond ±1.8 × 10³⁰⁸, no number can be stored',
      tooLarge: true,
    });
    // A bounded box names its own range, as for any other number beyond it.
    expect(N.parseInput('1e400')).toEqual({
      ok: false,
      message: '1e400 is too large: keep it between −1,000,000 and 1,000,000',
    });
    expect(N.parseInput('-1e400')).toMatchObject({
      ok: false,
      message: '-1e400 is too large: keep it between −1,000,000 and 1,000,000',
    });
    expect(N.parseDegrees('1e400', -90, 90)).toEqual({
      ok: false,
      message: 'Use a value from −90° to 90°',
    });
  });

  it('refuses magnitudes beyond the limit', () => {
    const r = N.parseInput('2e6');
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toBe('2e6 is too large: keep it between −1,000,000 and 1,000,000');
    expect(N.parseInput('-1000001').ok).toBe(false);
    expect(N.parseInput('1', 2.5)).toEqual({ ok: true, value: 1 });
    expect(N.parseInput('3', 2.5)).toEqual({
      ok: false,
      message: '3 is too large: keep it between −2.5 and 2.5',
    });
  });

  it('writes numbers for people in messages: digit groups, a true minus, no exponent', () => {
    expect(N.readableNumber(1e6)).toBe('1,000,000');
    expect(N.readableNumber(-1e6)).toBe('−1,000,000');
    expect(N.readableNumber(0.25)).toBe('0.25');
    for (const x of [1e6, 1e9, 123456.5]) expect(N.readableNumber(x)).not.toMatch(/e/i);
  });
});

describe('parseNumbers', () => {
  it('reads a list as a reader types it: commas, spaces, parentheses, true minus signs, degrees', () => {
    expect(N.parseNumbers('1, −2, 0.5, 3', 4)).toEqual({ ok: true, values: [1, -2, 0.5, 3] });
    expect(N.parseNumbers('(1 0 0 1)', 4)).toEqual({ ok: true, values: [1, 0, 0, 1] });
    expect(N.parseNumbers('[0.5; -0.5]', 2)).toEqual({ ok: true, values: [0.5, -0.5] });
    expect(N.parseNumbers(' 90° ', 1)).toEqual({ ok: true, values: [90] });
  });

  it('says what is wrong: nothing typed, too few numbers, which number is not one', () => {
    expect(N.parseNumbers('', 4)).toEqual({ ok: false, message: 'Type 4 numbers' });
    expect(N.parseNumbers('  ', 1)).toEqual({ ok: false, message: 'Type a number' });
    expect(N.parseNumbers('1, 2', 4)).toEqual({
      ok: false,
      message: 'Type 4 numbers separated by commas (this has 2)',
    });
    expect(N.parseNumbers('0,5, 1,5', 2)).toEqual({
      ok: false,
      message:
        'Type 2 numbers separated by commas (this has 4; write decimals with a point, as in 0.5)',
    });
    expect(N.parseNumbers('cos 45, 0, 0, sin 45', 4)).toEqual({
      ok: false,
      message: 'Number 1: Type a number (“cos 45” is not a number)',
    });
    expect(N.parseNumbers('1, x, 3', 3)).toEqual({
      ok: false,
      message: 'Number 2: Type a number (“x” is not a number)',
    });
    expect(N.parseNumbers('0,5', 1)).toEqual({
      ok: false,
      message: 'Type a number with a decimal point (“0,5” has a comma)',
    });
  });
});
