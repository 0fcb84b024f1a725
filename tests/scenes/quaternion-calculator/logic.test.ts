// The calculator's parsing and results: what a reader types, what they are told, what they see.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as Q from '../../../src/math/quaternion';
import * as V from '../../../src/math/vec3';
import {
  MAX_MAGNITUDE,
  computeResults,
  copyText,
  formatQuatValue,
  formatValue,
  inputOf,
  inverseOf,
  parseNumber,
  readQuat,
  switchMode,
  type QuatInput,
} from '../../../src/scenes/quaternion-calculator/logic';
import { quatOrder } from '../../../src/state/quaternion-order';
import { parseInput } from '../../../src/widgets/numbers';
import { SEED, expectClose } from '../../support/close';

const message = (text: string): string => {
  const r = parseNumber(text);
  if (r.ok) throw new Error(`"${text}" was accepted as ${r.value}`);
  return r.message;
};

describe('parseNumber', () => {
  it('reads plain, signed, true-minus, padded and e-notation numbers exactly', () => {
    const cases: [string, number][] = [
      ['2', 2],
      [' -0.5 ', -0.5],
      ['\u22123', -3],
      ['+1', 1],
      ['1e-3', 0.001],
      ['.25', 0.25],
      ['7.', 7],
      ['1000000', 1e6],
      ['-0', 0],
    ];
    for (const [text, value] of cases) expect(parseNumber(text)).toEqual({ ok: true, value });
    expect(Object.is((parseNumber('-0') as { value: number }).value, 0)).toBe(true);
  });

  it('gives empty text, words, NaN, Infinity and 1e400 each its own message', () => {
    const messages = [
      '',
      '   ',
      'abc',
      'NaN',
      'nan',
      'Infinity',
      '-inf',
      '1e400',
      '0x10',
      '1,5',
      '1.2.3',
    ].map(message);
    expect(messages[0]).toBe('Type a number');
    expect(messages[1]).toBe('Type a number');
    expect(messages[2]).toMatch(/“abc” is not a number/);
    expect(messages[3]).toMatch(/NaN/);
    expect(messages[4]).toMatch(/NaN/);
    expect(messages[5]).toMatch(/Infinity/);
    expect(messages[6]).toMatch(/Infinity/);
    expect(messages[7]).toBe('1e400 is too large: keep it between −1,000,000 and 1,000,000');
    expect(messages[8]).toMatch(/written in hexadecimal/);
    expect(messages[9]).toMatch(/decimal point/);
    expect(messages[10]).toMatch(/not a number/);
    // The four kinds the issue names get four different messages.
    expect(new Set([messages[0], messages[2], messages[7], messages[3]]).size).toBe(4);
  });

  it('says what a derivation panel’s box says for the same text (the one parser, parseInput)', () => {
    // The panels read each box with parseInput(text) (src/ui/stepper.ts).
    const bad = [
      '1..2',
      'abc',
      '',
      '   ',
      '1e999',
      '-1e999',
      '2e6',
      'NaN',
      'Infinity',
      '0x10',
      '1,5',
    ];
    for (const text of bad) {
      const panel = parseInput(text);
      expect(panel.ok, text).toBe(false);
      expect(parseNumber(text), text).toEqual(panel);
    }
    expect(message('1..2')).toBe('Type a number (“1..2” is not a number)');
    expect(message('1e999')).toBe('1e999 is too large: keep it between −1,000,000 and 1,000,000');
    // Every number a panel takes, the calculator takes too, but for sizes below 0.000001.
    fc.assert(
      fc.property(fc.oneof(fc.string(), fc.double().map(String)), (text) => {
        const panel = parseInput(text);
        const tiny = panel.ok && panel.value !== 0 && Math.abs(panel.value) < 1e-6;
        if (!tiny) expect(parseNumber(text)).toEqual(panel);
      }),
      { numRuns: 1000, seed: SEED },
    );
  });

  it('rejects magnitudes outside [1e-6, 1e6] but accepts 0', () => {
    // The same words as the derivation panels' boxes, for 1e400 and for 1000001 alike.
    expect(message('1000001')).toBe(
      '1000001 is too large: keep it between −1,000,000 and 1,000,000',
    );
    expect(message('-1e400')).toBe('-1e400 is too large: keep it between −1,000,000 and 1,000,000');
    expect(message('1e-7')).toBe('1e-7 is too small: use 0 or a size of at least 0.000001');
    expect(parseNumber('0')).toEqual({ ok: true, value: 0 });
  });

  it('never accepts a non-finite value, and what it accepts reads back from the text', () => {
    fc.assert(
      fc.property(
        fc.oneof(
          fc.string(),
          fc.double().map(String),
          fc.constantFrom('NaN', 'Infinity', '1e309', '-1e400', ''),
        ),
        (text) => {
          const r = parseNumber(text);
          if (r.ok) {
            expect(Number.isFinite(r.value)).toBe(true);
            expect(Math.abs(r.value)).toBeLessThanOrEqual(MAX_MAGNITUDE);
          } else {
            expect(r.message).not.toMatch(/undefined/);
          }
        },
      ),
      { numRuns: 1000, seed: SEED },
    );
  });
});

const numbers = (w: string, x: string, y: string, z: string): QuatInput => ({
  mode: 'numbers',
  text: { w, x, y, z, ax: '0', ay: '0', az: '1', angle: '90' },
});
const axis = (ax: string, ay: string, az: string, angle: string): QuatInput => ({
  mode: 'axis-angle',
  text: { w: '1', x: '0', y: '0', z: '0', ax, ay, az, angle },
});

describe('readQuat', () => {
  it('builds (w, x, y, z) from the number fields', () => {
    expect(readQuat(numbers('1', '2', '3', '4'))).toEqual({ ok: true, q: Q.quat(1, 2, 3, 4) });
  });

  it('builds the unit quaternion (cos(angle/2), axis sin(angle/2)) from an axis and an angle in degrees', () => {
    const r = readQuat(axis('0', '0', '2', '90'));
    if (!r.ok) throw new Error('rejected');
    expectClose(r.q, Q.quat(Math.SQRT1_2, 0, 0, Math.SQRT1_2));
  });

  it('puts each bad field’s message on that field only', () => {
    const r = readQuat(numbers('1', '', 'abc', '1e400'));
    if (r.ok) throw new Error('accepted');
    expect(Object.keys(r.errors).sort()).toEqual(['x', 'y', 'z']);
  });

  it('says once why a zero axis cannot be used, for the three axis fields together', () => {
    const r = readQuat(axis('0', '0', '0', '45'));
    if (r.ok) throw new Error('accepted');
    expect(r.axis).toMatch(/no direction/);
    expect(r.errors).toEqual({});
  });

  it('copies a quaternion in the page’s order, (w, x, y, z) or (x, y, z, w)', () => {
    const q = Q.quat(1, 2, 3, -0.5);
    expect(copyText(q)).toBe('(1, 2, 3, -0.5)');
    quatOrder.set({ order: 'xyzw' });
    try {
      expect(copyText(q)).toBe('(2, 3, -0.5, 1)');
      expect(formatQuatValue(q)).toBe('(x 2, y 3, z −0.5, w 1)');
    } finally {
      quatOrder.set({ order: 'wxyz' });
    }
  });

  it('presets and copied values read back to the same quaternion', () => {
    for (const q of [Q.IDENTITY, Q.I, Q.J, Q.K, Q.quat(-0.5, 1e-6, 123.25, -1e6)]) {
      expect(readQuat(inputOf(q))).toEqual({ ok: true, q });
      const copied = copyText(q).slice(1, -1).split(', ');
      expect(readQuat(numbers(...(copied as [string, string, string, string])))).toEqual({
        ok: true,
        q,
      });
    }
  });
});

describe('switchMode', () => {
  const quatOf = (input: QuatInput): Q.Quat => {
    const r = readQuat(input);
    if (!r.ok) throw new Error(`unreadable: ${JSON.stringify(input.text)}`);
    return r.q;
  };

  it('numbers → axis + angle shows q/|q|, and says so when |q| is not 1', () => {
    const { input, note } = switchMode(numbers('1', '2', '3', '4'), 'axis-angle', 'q₁');
    expect(input.mode).toBe('axis-angle');
    const q = Q.quat(1, 2, 3, 4);
    expectClose(quatOf(input), Q.normalize(q), 1e-5);
    expect(input.text.angle).toBe(
      String(Number(((2 * Math.atan2(Math.sqrt(29), 1) * 180) / Math.PI).toFixed(6))),
    );
    expect(note).toBe(
      'An axis and an angle make unit quaternions: q₁ is now q₁/|q₁| (|q₁| was 5.4772).',
    );
  });

  it('a unit quaternion keeps its value, with nothing to say; axis + angle → numbers gives the four numbers', () => {
    const there = switchMode(axis('0', '0', '2', '90'), 'numbers', 'q₂');
    expect(there.note).toBe('');
    expect([
      there.input.text.w,
      there.input.text.x,
      there.input.text.y,
      there.input.text.z,
    ]).toEqual(['0.707107', '0', '0', '0.707107']);
    const back = switchMode(there.input, 'axis-angle', 'q₂');
    expect(back.note).toBe(''); // 0.707107² · 2 is 1 at the decimals shown
    expect([back.input.text.ax, back.input.text.ay, back.input.text.az]).toEqual(['0', '0', '1']);
    expect(Number(back.input.text.angle)).toBeCloseTo(90, 4);
  });

  it('q = ±|q| has no vector part: any axis will do, so the typed one stays, with 0° or 360°', () => {
    const plus = switchMode(numbers('1', '0', '0', '0'), 'axis-angle', 'q₁').input;
    const minus = switchMode(numbers('-1', '0', '0', '0'), 'axis-angle', 'q₁').input;
    expect([plus.text.ax, plus.text.ay, plus.text.az, plus.text.angle]).toEqual([
      '0',
      '0',
      '1',
      '0',
    ]);
    expect(minus.text.angle).toBe('360');
    expectClose(quatOf(minus), Q.quat(-1, 0, 0, 0), 1e-12);
  });

  it('unreadable fields, or q = 0, leave the other mode its own values, and say why', () => {
    const bad = switchMode(numbers('abc', '0', '0', '0'), 'axis-angle', 'q₁');
    expect(bad.input).toEqual({ ...numbers('abc', '0', '0', '0'), mode: 'axis-angle' });
    expect(bad.note).toBe(
      'The numbers could not be read, so the axis and angle keep their own values.',
    );
    const zero = switchMode(numbers('0', '0', '0', '0'), 'axis-angle', 'q₁');
    expect(zero.input.text.angle).toBe('90');
    expect(zero.note).toBe(
      'q₁ = 0 has no axis and no angle, so the axis and angle keep their own values.',
    );
    const badAxis = switchMode(axis('0', '0', '0', '45'), 'numbers', 'q₂');
    expect(badAxis.note).toMatch(/^The axis and angle could not be read, so the numbers keep/);
    expect(switchMode(badAxis.input, 'numbers', 'q₂').input).toBe(badAxis.input); // already there
  });

  it('numbers → axis + angle → numbers comes back to q/|q| (6 decimals), never to −q', () => {
    const component = fc.double({ min: -100, max: 100, noNaN: true });
    fc.assert(
      fc.property(component, component, component, component, (w, x, y, z) => {
        const q = Q.quat(w, x, y, z);
        fc.pre(Q.length(q) > 1e-3);
        const typed = numbers(
          ...([w, x, y, z].map((c) => String(Number(c.toFixed(6)))) as [
            string,
            string,
            string,
            string,
          ]),
        );
        const there = switchMode(typed, 'axis-angle', 'q').input;
        const back = quatOf(switchMode(there, 'numbers', 'q').input);
        const unit = Q.normalize(quatOf(typed));
        for (const k of ['w', 'x', 'y', 'z'] as const)
          expect(Math.abs(back[k] - unit[k])).toBeLessThan(2e-5);
      }),
      { seed: SEED, numRuns: 300 },
    );
  });
});

describe('computeResults', () => {
  it('shows ij = k and ji = −k, marks only the k component as differing', () => {
    const r = computeResults(Q.I, Q.J);
    expect(r.q1q2).toEqual(Q.K);
    expect(r.q2q1).toEqual(Q.quat(0, 0, 0, -1));
    expect(r.differs).toEqual([false, false, false, true]);
    expect(r.commutator).toEqual(Q.quat(0, 0, 0, 2));
  });

  it('the product by parts equals the Hamilton product, and q1q2 − q2q1 = (0, 2 v1×v2)', () => {
    const component = fc.double({ min: -100, max: 100, noNaN: true });
    const quat = fc
      .tuple(component, component, component, component)
      .map(([w, x, y, z]) => Q.quat(w, x, y, z));
    fc.assert(
      fc.property(
        fc.oneof(quat, fc.constantFrom(Q.IDENTITY, Q.I, Q.J, Q.K, Q.quat(0, 0, 0, 0))),
        quat,
        (a, b) => {
          const r = computeResults(a, b);
          const p = r.parts;
          expectClose({ w: p.scalar, ...p.vector }, r.q1q2, 1e-9);
          expectClose(r.q1q2, Q.multiply(a, b), 0);
          expectClose(
            r.commutator,
            { w: 0, ...V.scale(V.cross(Q.vectorPart(a), Q.vectorPart(b)), 2) },
            1e-9,
          );
          expect(r.sum).toEqual(Q.add(a, b));
        },
      ),
      { numRuns: 1000, seed: SEED },
    );
  });

  it('q q⁻¹ = 1 and N(q) = q q*, and q1q2 = q2q1 exactly when the vector parts are parallel', () => {
    const r = computeResults(Q.quat(1, 2, 3, 4), Q.quat(5, 4, 6, 8));
    expect(r.single[0].norm).toBe(30);
    expect(r.single[0].conjugate).toEqual(Q.quat(1, -2, -3, -4));
    if (!r.single[0].inverse.ok) throw new Error('no inverse');
    expectClose(r.single[0].inverse.check, Q.IDENTITY);
    expect(r.differs.some(Boolean)).toBe(false); // (2, 3, 4) and (4, 6, 8) are parallel
  });

  it('the vector parts multiply to (−v1·v2, v1×v2) and say whether both are pure', () => {
    const r = computeResults(Q.quat(0, 1, 2, 3), Q.quat(0, 4, 5, 6));
    expect(r.vectors.bothPure).toBe(true);
    expect(r.vectors.product).toEqual(Q.quat(-32, -3, 6, -3));
    expect(computeResults(Q.quat(1, 1, 2, 3), Q.I).vectors.bothPure).toBe(false);
  });

  it('the zero quaternion has no inverse, and the reason says N(0) = 0', () => {
    const r = inverseOf(Q.quat(0, 0, 0, 0));
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.reason).toMatch(/N\(0\) = 0/);
    expect(computeResults(Q.quat(0, 0, 0, 0), Q.I).single[0].inverse.ok).toBe(false);
  });
});

describe('formatting', () => {
  it('shows up to 4 decimals, a true minus, never −0, e-notation for extremes, never NaN', () => {
    expect(formatValue(0.70710678)).toBe('0.7071');
    expect(formatValue(-2)).toBe('\u22122');
    expect(formatValue(-0)).toBe('0');
    expect(formatValue(-0.00000001)).toBe('\u22121e\u22128');
    expect(formatValue(4e12)).toBe('4e12');
    expect(formatValue(999999 * 999999)).toBe('9.99998e11'); // not "1e12", as 10¹² itself reads
    expect(formatValue(-1.2345678e-7)).toBe('\u22121.23457e\u22127');
    expect(formatValue(Number.NaN)).not.toMatch(/NaN/);
    expect(formatQuatValue(Q.quat(1, -0, 0.5, 2))).toBe('(w 1, x 0, y 0.5, z 2)');
  });

  it('shows rounding noise as 0 (q q⁻¹ reads (1, 0, 0, 0)) but keeps small true values', () => {
    expect(formatQuatValue(Q.quat(1, 0, 0, -2.776e-17))).toBe('(w 1, x 0, y 0, z 0)');
    const r = computeResults(Q.quat(1, 2, 3, 4), Q.quat(0.1, 0.2, 0.3, 0.7));
    for (const s of r.single)
      if (s.inverse.ok) expect(formatQuatValue(s.inverse.check)).toBe('(w 1, x 0, y 0, z 0)');
    expect(formatQuatValue(Q.quat(1e-6, 0, 0, 0))).toBe('(w 1e\u22126, x 0, y 0, z 0)');
    expect(formatValue(3.5e-18, r.noise)).toBe('0');
  });

  it('no result of accepted input prints NaN, Infinity or undefined', () => {
    const edge = fc.constantFrom(0, 1e6, -1e6, 1e-6, -1e-6);
    const component = fc.oneof(edge, fc.double({ min: -1e6, max: 1e6, noNaN: true }));
    const quat = fc
      .tuple(component, component, component, component)
      .map(([w, x, y, z]) => Q.quat(w, x, y, z));
    fc.assert(
      fc.property(quat, quat, (a, b) => {
        const r = computeResults(a, b);
        const text = [
          r.sum,
          r.q1q2,
          r.q2q1,
          r.commutator,
          r.vectors.product,
          ...r.single.flatMap((s) => (s.inverse.ok ? [s.inverse.inverse, s.inverse.check] : [])),
        ]
          .map(formatQuatValue)
          .join(' ');
        expect(text).not.toMatch(/NaN|Infinity|undefined/);
      }),
      { numRuns: 1000, seed: SEED },
    );
  });
});
