// Numbers as code writes them: numerals through parseDecimal, π expressions, suffixes, degrees.
import { describe, expect, it } from 'vitest';
import { readCodeNumber } from '../../../src/scenes/conventions/code-number';

const value = (text: string): number => {
  const r = readCodeNumber(text);
  if (!r.ok) throw new Error(`${text} refused: ${JSON.stringify(r)}`);
  return r.value;
};

describe('readCodeNumber', () => {
  it('reads numerals with code suffixes, numpy dots, e-notation and a true minus', () => {
    const cases: [string, number][] = [
      ['0.5f', 0.5],
      ['1.0d', 1],
      ['0.', 0],
      ['-7.0710678e-01', -0.70710678],
      ['\u22120.5', -0.5],
      ['-0', 0],
    ];
    for (const [t, v] of cases) expect(value(t)).toBe(v);
    expect(Object.is(value('-0'), 0)).toBe(true);
  });

  it('reads π expressions in every spelling, without eval', () => {
    const cases: [string, number][] = [
      ['Math.PI/2', Math.PI / 2],
      ['np.pi / 4', Math.PI / 4],
      ['pi/2', Math.PI / 2],
      ['π/2', Math.PI / 2],
      ['-Math.PI', -Math.PI],
      ['2*Math.PI/3', (2 * Math.PI) / 3],
      ['2π/3', (2 * Math.PI) / 3],
      ['M_PI_2', Math.PI / 2],
      ['math.radians(90)', Math.PI / 2],
      ['90 * Mathf.Deg2Rad', Math.PI / 2],
      ['1/sqrt(2)', 1 / Math.sqrt(2)],
    ];
    for (const [t, v] of cases) expect(value(t)).toBe(v);
  });

  it('marks degrees', () => {
    expect(readCodeNumber('90°')).toEqual({ ok: true, value: 90, degrees: true });
  });

  it('refuses what is not a number, saying where and why', () => {
    expect(readCodeNumber('abc')).toEqual({ ok: false, at: 0, expected: 'a number' });
    expect(readCodeNumber('0x10')).toMatchObject({
      ok: false,
      at: 0,
      reason: expect.stringMatching(/hexadecimal/),
    });
    expect(readCodeNumber('1e400')).toMatchObject({
      ok: false,
      reason: expect.stringMatching(/too large/),
    });
    expect(readCodeNumber('pi/0')).toMatchObject({ ok: false, at: 2 });
    expect(readCodeNumber('1e308*pi*10')).toMatchObject({ ok: false });
    expect(readCodeNumber('alert(1)')).toMatchObject({ ok: false, at: 0 });
    expect(readCodeNumber('1 2')).toMatchObject({
      ok: false,
      at: 2,
      expected: 'the end of the number',
    });
    expect(readCodeNumber('sqrt(-1)')).toMatchObject({ ok: false });
  });
});
