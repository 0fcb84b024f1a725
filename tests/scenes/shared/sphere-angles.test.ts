// The two angles on a sphere: longitude wraps into (−π, π], latitude stops at ±85°.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as sphere from '../../../src/scenes/shared/sphere-angles';
import { SEED } from '../../support/close';

describe('sphere angles', () => {
  it('wrapLongitude lands in (−π, π] on the same direction', () => {
    expect(sphere.wrapLongitude(0.3)).toBeCloseTo(0.3, 15);
    expect(sphere.wrapLongitude(Math.PI + 0.2)).toBeCloseTo(-Math.PI + 0.2, 12);
    expect(sphere.wrapLongitude(-Math.PI - 0.2)).toBeCloseTo(Math.PI - 0.2, 12);
    fc.assert(
      fc.property(fc.double({ min: -50, max: 50, noNaN: true }), (a) => {
        const w = sphere.wrapLongitude(a);
        expect(Math.abs(w)).toBeLessThanOrEqual(Math.PI);
        expect(Math.cos(w)).toBeCloseTo(Math.cos(a), 12);
        expect(Math.sin(w)).toBeCloseTo(Math.sin(a), 12);
      }),
      { numRuns: 1000, seed: SEED },
    );
  });

  it('clampLatitude keeps ±85° and what lies between', () => {
    expect(sphere.MAX_LATITUDE).toBeCloseTo((85 * Math.PI) / 180, 15);
    expect(sphere.clampLatitude(2)).toBe(sphere.MAX_LATITUDE);
    expect(sphere.clampLatitude(-2)).toBe(-sphere.MAX_LATITUDE);
    expect(sphere.clampLatitude(0.4)).toBe(0.4);
  });
});
