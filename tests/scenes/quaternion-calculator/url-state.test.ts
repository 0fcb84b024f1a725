// The calculator's URL state: a link reproduces the calculator, and the page's own parameters and
// deep-link hash are never touched.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as Q from '../../../src/math/quaternion';
import { inputOf, readQuat, type QuatInput } from '../../../src/scenes/quaternion-calculator/logic';
import {
  URL_KEYS,
  decodeInput,
  encodeInput,
  readUrlState,
  unreadableLinkNote,
  writeUrlState,
} from '../../../src/scenes/quaternion-calculator/url-state';
import { SEED } from '../../support/close';

const START: readonly [QuatInput, QuatInput] = [inputOf(Q.I), inputOf(Q.J)];
const numbers = (...v: string[]): QuatInput => ({
  mode: 'numbers',
  text: { ...START[0].text, w: v[0]!, x: v[1]!, y: v[2]!, z: v[3]! },
});
const axis = (...v: string[]): QuatInput => ({
  mode: 'axis-angle',
  text: { ...START[0].text, ax: v[0]!, ay: v[1]!, az: v[2]!, angle: v[3]! },
});

describe('calculator URL state', () => {
  it('writes readable parameters of its own and keeps embed, present and debug in order', () => {
    const search = writeUrlState('?embed=quaternion-calculator&debug', [
      numbers('1', '-2', '0.5', '3'),
      axis('0', '0', '1', '90'),
    ]);
    expect(search).toBe(
      '?embed=quaternion-calculator&debug&calc-q1=1,-2,0.5,3&calc-q2=axis:0,0,1,90',
    );
    expect(new URLSearchParams(search).get('embed')).toBe('quaternion-calculator');
  });

  it('round-trips both modes, true minus signs included', () => {
    const inputs: [QuatInput, QuatInput] = [
      numbers('\u22121', '2e-3', '0', '4'),
      axis('1', '1', '0', '\u221245'),
    ];
    const back = readUrlState(writeUrlState('', inputs), START);
    expect(back[0]?.mode).toBe('numbers');
    expect(back[1]?.mode).toBe('axis-angle');
    expect(readQuat(back[0]!)).toEqual(readQuat(inputs[0]));
    expect(readQuat(back[1]!)).toEqual(readQuat(inputs[1]));
  });

  it('removes its parameters when an input is null, leaving the query empty if nothing else is there', () => {
    expect(writeUrlState('?calc-q1=1,0,0,0&calc-q2=0,1,0,0', [null, null])).toBe('');
    expect(writeUrlState('?present&calc-q1=1,0,0,0', [null, null])).toBe('?present');
    expect(writeUrlState('?calc-q1=1,0,0,0&x=%20a', [numbers('2', '0', '0', '0'), null])).toBe(
      '?x=%20a&calc-q1=2,0,0,0',
    );
  });

  it('ignores malformed or bad values instead of showing them', () => {
    for (const value of [
      '1,2,3',
      'axis:0,0,0,90',
      'NaN,0,0,0',
      '1e400,0,0,0',
      'abc',
      '',
      'axis:1,2',
    ]) {
      expect(decodeInput(value, START[0]), value).toBeNull();
    }
    expect(readUrlState('?calc-q1=oops', START)).toEqual([null, null]);
  });

  it('any accepted numbers survive the URL exactly', () => {
    const n = fc
      .double({ min: -1e6, max: 1e6, noNaN: true })
      .filter((x) => x === 0 || Math.abs(x) >= 1e-6);
    fc.assert(
      fc.property(n, n, n, n, (w, x, y, z) => {
        const input = inputOf(Q.quat(w, x, y, z));
        const search = writeUrlState('?embed=x', [input, null]);
        const [back] = readUrlState(search, START);
        expect(back && readQuat(back)).toEqual(readQuat(input));
        expect(encodeInput(back!)).toBe(encodeInput(input));
      }),
      { numRuns: 1000, seed: SEED },
    );
  });

  it('a link it cannot read is named, as it was written, with what the calculator takes', () => {
    expect(unreadableLinkNote('?calc-q1=1,2,3,4&calc-q2=axis:0,0,1,90', START)).toBe('');
    expect(unreadableLinkNote('?embed=quaternion-calculator', START)).toBe('');
    const note = unreadableLinkNote('?calc-q1=1,2,3&calc-q2=<b>x</b>', START);
    expect(note).toContain('“calc-q1=1,2,3” and “calc-q2=<b>x</b>” cannot be read');
    expect(note).toContain('four numbers w,x,y,z');
    expect(note).toContain('It starts from its own values instead.');
    // A zero axis is no rotation: read as written, it is refused too.
    expect(unreadableLinkNote('?calc-q2=axis:0,0,0,90', START)).toContain(
      '“calc-q2=axis:0,0,0,90”',
    );
  });

  it('owns exactly two namespaced keys', () => {
    expect(URL_KEYS).toEqual(['calc-q1', 'calc-q2']);
  });
});
