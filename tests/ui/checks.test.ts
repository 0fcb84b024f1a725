// Live numeric checks: both sides evaluated, compared within tolerance, and shown equal when equal.
import { describe, expect, it } from 'vitest';
import type { Step } from '../../src/derivations/types';
import {
  angleDifference,
  checkStep,
  formatValue,
  tupleOrder,
  valuesAgree,
} from '../../src/ui/checks';
import { fixtureDerivation } from '../lecture/fixtures';

const [, expand, iSquared, ratio] = fixtureDerivation.steps;

/** A step whose check always gives these two sides. */
const stepOf = (lhs: number[], rhs: number[]): Step => ({
  id: 'p',
  tex: 'p',
  why: 'p',
  check: () => [lhs, rhs],
});

describe('checks', () => {
  it('formats at four decimals with a true minus sign and no negative zero', () => {
    expect(formatValue(1.23456)).toBe('1.2346');
    expect(formatValue(-2)).toBe('−2.0000');
    expect(formatValue(-1e-9)).toBe('0.0000');
    expect(formatValue([1, -0.5])).toBe('(1.0000, −0.5000)');
    expect(formatValue(Infinity)).toBe('∞');
    expect(formatValue([NaN, -Infinity])).toBe('(—, −∞)');
  });

  it('compares tuples element by element and rejects mismatched shapes', () => {
    expect(valuesAgree([1, 2], [1, 2 + 1e-12])).toBe(true);
    expect(valuesAgree([1, 2], [1, 2.001])).toBe(false);
    expect(valuesAgree([1, 2], [1, 2, 3])).toBe(false);
    expect(valuesAgree(1, [1])).toBe(false);
    expect(valuesAgree(NaN, NaN)).toBe(false);
  });

  it('compares angles modulo 2π', () => {
    expect(valuesAgree(Math.PI - 0.1, -Math.PI - 0.1, 'angle')).toBe(true);
    expect(valuesAgree(Math.PI - 0.1, -Math.PI - 0.1, 'value')).toBe(false);
    expect(angleDifference(3 * Math.PI, 0)).toBeCloseTo(Math.PI, 12);
  });

  it('shows both sides of a correct step equal at the shown precision', () => {
    const r = checkStep(expand, { a1: 0.7, b1: -1.3 });
    expect(r.status).toBe('equal');
    if (r.status !== 'equal') return;
    expect(r.lhs).toBe(r.rhs);
    expect(r.lhs).toBe('(−1.2000, −1.8200)');
  });

  it('the slide version of an erratum step fails its check, and reads different', () => {
    const v = { a1: 0.7, b1: -1.3 };
    expect(checkStep(iSquared, v).status).toBe('equal');
    const r = checkStep(iSquared, v, true);
    expect(r.status).toBe('differ');
    if (r.status === 'differ') expect(r.lhs).not.toBe(r.rhs);
    // The slide's version is named by its own expression.
    expect(r).toMatchObject({ sides: iSquared.erratum?.sides ?? iSquared.sides });
    expect(checkStep(stepOf([1], [1]), {})).toMatchObject({ sides: ['left', 'right'] });
  });

  it('says the assumption fails instead of checking', () => {
    expect(checkStep(ratio, { a1: 0, b1: 1 }).status).toBe('assumption');
    expect(checkStep(ratio, { a1: 2, b1: 1 }).status).toBe('equal');
  });

  it('checks the slide version even where the correct step’s assumption fails', () => {
    const guarded: Step = { ...iSquared, assumes: { tex: 'a_1 > 0', holds: (v) => v.a1 > 0 } };
    expect(checkStep(guarded, { a1: -1, b1: 1 }).status).toBe('assumption');
    expect(checkStep(guarded, { a1: -1, b1: 1 }, true).status).toBe('differ');
  });

  it('names the order of a tuple’s components, from the step or else the derivation', () => {
    const quad = stepOf([1, 2, 3, 4], [1, 2, 3, 4]);
    expect(checkStep(quad, {})).toMatchObject({ status: 'equal', order: '' });
    expect(checkStep(quad, {}, false, ['x', 'y', 'z', 'w'])).toMatchObject({
      order: '(x, y, z, w)',
    });
    expect(
      checkStep({ ...quad, components: ['w', 'x', 'y', 'z'] }, {}, false, ['x', 'y', 'z', 'w']),
    ).toMatchObject({
      order: '(w, x, y, z)',
    });
    // Names that do not fit the tuple (or a plain number) name nothing.
    expect(tupleOrder([1, 2, 3], ['w', 'x', 'y', 'z'])).toBe('');
    expect(tupleOrder(1, ['w'])).toBe('');
  });

  it('a failing check says where its sides differ, by the components’ names', () => {
    const quad = stepOf([1, 2, 3, 4], [1, -2, 3, 4.5]);
    expect(checkStep(quad, {}, false, ['w', 'x', 'y', 'z'])).toMatchObject({
      status: 'differ',
      differ: ['x', 'z'],
      where: ' in x and z',
    });
    // Unnamed components are counted from 1; equal sides name nothing.
    expect(checkStep(quad, {})).toMatchObject({ differ: ['entry 2', 'entry 4'] });
    expect(checkStep(expand, { a1: 0.7, b1: -1.3 })).toMatchObject({ differ: [], where: '' });
    const where = (lhs: number[], rhs: number[], names?: string[]) => {
      const r = checkStep(stepOf(lhs, rhs), {}, false, names);
      return r.status === 'differ' ? r.where : r.status;
    };
    expect(where([1, 2, 3, 4], [1, 0, 0, 0], ['w', 'x', 'y', 'z'])).toBe(' in x, y and z');
    expect(where([1, 2, 3], [0, 2, 0])).toBe(' in entries 1 and 3');
    expect(where([1, 2, 3], [1, 0, 3])).toBe(' in entry 2');
    expect(where([1, 2, 3, 4, 5, 6], [0, 0, 0, 0, 0, 6])).toBe(' in 5 of 6 entries');
  });

  it('a matrix step gives its entries by rows, names a differing entry a_rc, and no tuple order', () => {
    const identity = [1, 0, 0, 0, 1, 0, 0, 0, 1];
    const m: Step = {
      id: 'm',
      tex: 'm',
      why: 'm',
      matrix: 3,
      check: () => [identity, identity.map((x, i) => (i === 7 ? 0.5 : x))],
    };
    const r = checkStep(m, {}, false, ['w', 'x', 'y', 'z']);
    expect(r).toMatchObject({ status: 'differ', order: '', differ: ['a₃₂'], where: ' in a₃₂' });
    if (r.status !== 'differ') return;
    expect(r.matrix).toEqual({
      size: 3,
      lhs: identity.map((x) => formatValue(x)),
      rhs: identity.map((x, i) => formatValue(i === 7 ? 0.5 : x)),
      differs: identity.map((_x, i) => (i === 7 ? 'a₃₂' : '')),
    });
    // A 4×4 entry by row and column: a₃₄ is the twelfth.
    const m4 = checkStep(
      {
        ...stepOf(
          Array(16).fill(0),
          Array.from({ length: 16 }, (_x, i) => (i === 11 ? 1 : 0)),
        ),
        matrix: 4,
      },
      {},
    );
    expect(m4).toMatchObject({ differ: ['a₃₄'] });
  });

  it('reports a throwing check as an error with its message', () => {
    const step: Step = {
      id: 'x',
      tex: 'x',
      why: 'x',
      check: () => {
        throw new Error('zero length');
      },
    };
    expect(checkStep(step, {})).toEqual({ status: 'error', message: 'zero length' });
  });
});
