// The "Show on S³" link's state (src/scenes/shared/s3-url-state.ts): q₀ and q₁ round-trip through
// the query, and every unreadable link gets a message in words, never thrown.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as Q from '../../../src/math/quaternion';
import {
  FRAME_HASH,
  encodeUrlState,
  readUrlState,
  s3Href,
} from '../../../src/scenes/shared/s3-url-state';
import { SEED, expectClose } from '../../support/close';

const unitQuat = fc
  .tuple(...[0, 1, 2, 3].map(() => fc.double({ min: -1, max: 1, noNaN: true })))
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) > 0.1)
  .map(([w, x, y, z]) => Q.normalize(Q.quat(w, x, y, z)));

describe('hypersphere URL state', () => {
  it('round-trips q₀ and q₁ through the link (6 decimals)', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        const href = s3Href('', a, b);
        const read = readUrlState(href.split('#')[0]!);
        expect(read.kind).toBe('ok');
        if (read.kind !== 'ok') return;
        expectClose(read.from, a, 1e-5);
        expectClose(read.to, b, 1e-5);
      }),
      { seed: SEED, numRuns: 200 },
    );
  });

  it('writes readable values, lands on the frame in the page, and opens the scene alone when embedded', () => {
    const q1 = Q.quat(0, 0, -1, 0);
    expect(encodeUrlState(Q.IDENTITY, q1)).toBe('1,0,0,0;0,0,-1,0');
    expect(s3Href('', Q.IDENTITY, q1)).toBe(`?s3=1,0,0,0;0,0,-1,0${FRAME_HASH}`);
    expect(s3Href('?present&s3=old&calc-q1=1,2,3,4', Q.IDENTITY, q1)).toBe(
      `?present&calc-q1=1,2,3,4&s3=1,0,0,0;0,0,-1,0${FRAME_HASH}`,
    );
    const alone = s3Href('?embed=interpolation&debug', Q.IDENTITY, q1);
    expect(alone).toBe('?embed=hypersphere&debug&s3=1,0,0,0;0,0,-1,0');
    expect(new URLSearchParams(alone).get('embed')).toBe('hypersphere');
  });

  it('reads nothing from a query without s3, normalizes non-unit input and says so', () => {
    expect(readUrlState('?embed=hypersphere').kind).toBe('none');
    const read = readUrlState('?s3=2,0,0,0;0,0,0,1');
    expect(read.kind).toBe('ok');
    if (read.kind !== 'ok') return;
    expect(read.from).toEqual(Q.IDENTITY);
    expect(read.note).toMatch(/q₀ \(length 2\) is not unit/);
    expect((readUrlState('?s3=1,0,0,0;0,1,0,0') as { note: string }).note).toBe('');
    // a true minus and spaces after the commas read too
    expect(readUrlState('?s3=0,%E2%88%921,0,0;%200.6,%200.8,0,0').kind).toBe('ok');
  });

  it('tells the reader in words what it cannot read, and never throws', () => {
    const cases: [string, RegExp][] = [
      ['?s3=', /has 1 part, not two/],
      ['?s3=1,0,0,0', /has 1 part, not two/],
      ['?s3=1,0,0;0,1,0,0', /q₀: Type 4 numbers separated by commas \(this has 3/],
      ['?s3=1,0,0,0;NaN,0,0,0', /q₁: Number 1: .*NaN/],
      ['?s3=1,0,0,0;0,0,0,0', /q₁ has length 0/],
      [
        '?s3=1e308,1e308,0,0;1,0,0,0',
        /q₀ is too large: keep each number between −1,000,000 and 1,000,000/,
      ],
      ['?s3=1,0,0,0;1,0,0,0;1,0,0,0', /has 3 parts, not two/],
      ['?s3=<script>;x', /q₀: /],
    ];
    for (const [search, message] of cases) {
      const read = readUrlState(search);
      expect(read.kind, search).toBe('bad');
      if (read.kind !== 'bad') continue;
      expect(read.message).toMatch(message);
      expect(read.message).toMatch(/It starts from its own path instead\.$/);
    }
    fc.assert(
      fc.property(fc.string(), (text) => {
        const read = readUrlState(`?s3=${encodeURIComponent(text)}`);
        expect(['ok', 'bad']).toContain(read.kind);
      }),
      { seed: SEED, numRuns: 300 },
    );
  });
});
