// The three-vs-four scene's algebra: which terms of (a + bi + cj [+ dk])(conjugate) survive, and
// the i, j, k table, checked against the quaternion product.
import { describe, expect, it } from 'vitest';
import * as Q from '../../../src/math/quaternion';
import {
  UNIT_QUATS,
  asUnit,
  expand,
  termNote,
  tableEntry,
  unitProduct,
  verdict,
  type Unit,
} from '../../../src/scenes/three-vs-four/logic';

describe('the expansion', () => {
  it('with only i² = j² = −1, leaves exactly −bc·ij − bc·ji (the slide "Extending to 3-D")', () => {
    const e = expand('three');
    expect(e.left).toBe('(a + bi + cj)');
    expect(e.right).toBe('(a − bi − cj)');
    expect(e.terms).toHaveLength(9);
    expect(e.result).toBe('a² + b² + c² − bc·ij − bc·ji');
    expect(e.leftovers).toEqual(['−bc·ij', '−bc·ji']);
    expect(
      e.terms
        .filter((t) => t.status === 'cancels')
        .map((t) => t.written)
        .sort(),
    ).toEqual(['+ab·i', '+ac·j', '−ab·i', '−ac·j']);
    expect(verdict(e)).toMatch(/−bc·ij − bc·ji, that is −bc\(ij \+ ji\)/);
  });

  it('once ij = k = −ji, the same two terms cancel', () => {
    const e = expand('three-k');
    expect(e.result).toBe('a² + b² + c²');
    const cross = e.terms.filter((t) => t.cross);
    expect(cross.map((t) => t.simplified)).toEqual(['−bc·k', '+bc·k']);
    expect(cross.every((t) => t.status === 'cancels')).toBe(true);
    expect(e.terms[cross[0]!.partner!]).toBe(cross[1]);
  });

  it('with four coordinates every cross term cancels: qq* = a² + b² + c² + d² ("With Quaternions")', () => {
    const e = expand('four');
    expect(e.terms).toHaveLength(16);
    expect(e.result).toBe('a² + b² + c² + d²');
    expect(e.leftovers).toEqual([]);
    expect(e.terms.filter((t) => t.status === 'square').map((t) => t.simplified)).toEqual([
      '+b²',
      '+c²',
      '+d²',
    ]);
    expect(e.terms.filter((t) => t.status === 'cancels')).toHaveLength(12);
    // Every pair really is opposite: same letters and unit, opposite signs.
    for (const t of e.terms.filter((t) => t.status === 'cancels')) {
      const p = e.terms[t.partner!]!;
      expect(p.key).toBe(t.key);
      expect(p.sign).toBe(-t.sign);
    }
  });
});

describe('each term’s note', () => {
  it('names the rule that made it real, with its own unit, and what the others became', () => {
    const { terms } = expand('four');
    const note = (written: string) =>
      termNote(
        terms.find((t) => t.written === written)!,
        terms,
      );
    expect(note('−b²·i²')).toBe('a square: i² = −1 makes it positive');
    expect(note('−c²·j²')).toBe('a square: j² = −1 makes it positive');
    expect(note('−d²·k²')).toBe('a square: k² = −1 makes it positive');
    const cancelling = terms.find((t) => t.status === 'cancels')!;
    expect(termNote(cancelling, terms)).toBe(
      `cancels with ${terms[cancelling.partner!]!.simplified}`,
    );
    const left = expand('three').terms;
    expect(left.filter((t) => t.status === 'leftover').map((t) => termNote(t, left))).toEqual([
      'left over',
      'left over',
    ]);
  });
});

describe('the i, j, k table', () => {
  const units: Unit[] = ['i', 'j', 'k'];
  it('every entry is the quaternion product of the units, with a reason', () => {
    for (const u of units) {
      for (const v of units) {
        const e = tableEntry(u, v);
        expect(e.value).toEqual(Q.multiply(UNIT_QUATS[u], UNIT_QUATS[v]));
        expect(e.why.length).toBeGreaterThan(20);
      }
    }
    expect(
      ['ij', 'jk', 'ki', 'ji', 'kj', 'ik', 'ii'].map(
        (s) => tableEntry(s[0] as Unit, s[1] as Unit).product,
      ),
    ).toEqual(['k', 'i', 'j', '−k', '−i', '−j', '−1']);
  });

  it('forward along i → j → k → i gives the next unit, backward its negative', () => {
    expect(tableEntry('j', 'k').direction).toBe('forward');
    expect(tableEntry('k', 'i').direction).toBe('forward');
    expect(tableEntry('i', 'k').direction).toBe('backward');
    expect(tableEntry('k', 'k').direction).toBe('square');
    expect(tableEntry('j', 'k').why).toMatch(/jk = j\(−ji\) = −j²i = −\(−1\)i = i/);
  });

  it('leaves ij and ji unknown while only i² = j² = −1 is known', () => {
    expect(unitProduct('i', 'j', 'three')).toEqual({ sign: 1, unknown: 'ij' });
    expect(unitProduct('i', 'i', 'three')).toEqual({ sign: -1, unit: '1' });
    expect(unitProduct('j', 'i', 'three-k')).toEqual({ sign: -1, unit: 'k' });
    expect(() => asUnit(Q.quat(0.5, 0.5, 0, 0))).toThrow(/not a unit/);
  });
});
