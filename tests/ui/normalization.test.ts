// The panel's note on how normalization changed the reader's values, in plain words.
import { describe, expect, it } from 'vitest';
import { describeNormalization } from '../../src/ui/normalization';

/** The note for the fields `names`, typed as `typed` and used as `used` (values in the order of names). */
function note(names: readonly string[], typed: readonly number[], used: readonly number[]): string {
  const values = (xs: readonly number[]) => Object.fromEntries(names.map((n, i) => [n, xs[i]!]));
  return describeNormalization(values(typed), values(used), names);
}

describe('describeNormalization', () => {
  const q = ['qw', 'qx', 'qy', 'qz'];
  it('is empty when nothing changed (up to the shown digits)', () => {
    expect(note(q, [1, 0, 0, 0], [1, 0, 0, 0])).toBe('');
    expect(note(q, [0.7071, 0.7071, 0, 0], [Math.SQRT1_2, Math.SQRT1_2, 0, 0])).toBe('');
  });

  it('names the zero quaternion that has no direction', () => {
    expect(note(q, [0, 0, 0, 0], [1, 0, 0, 0])).toBe(
      'A unit quaternion is needed: q = (w, x, y, z) = (0, 0, 0, 0) has no direction, so the checks use (1, 0, 0, 0).',
    );
  });

  it('says when a quaternion or vector is scaled to length 1', () => {
    expect(note(q, [2, 0, 0, 0], [1, 0, 0, 0])).toBe(
      'A unit quaternion is needed: q = (w, x, y, z) = (2, 0, 0, 0) is scaled to length 1, so the checks use (1, 0, 0, 0).',
    );
    expect(note(['vx', 'vy', 'vz'], [0, 0, 0], [1, 0, 0])).toMatch(
      /^A unit vector is needed: v = \(x, y, z\) = \(0, 0, 0\) has no direction/,
    );
    // A point written w last, as the matrix slides do, is named in its own order.
    expect(note(['px', 'py', 'pz', 'pw'], [0, 0, 2, 0], [0, 0, 1, 0])).toContain(
      'p = (x, y, z, w) = (0, 0, 2, 0)',
    );
  });

  it('lists any other changed field', () => {
    expect(describeNormalization({ ux: 900, uy: 1 }, { ux: 640, uy: 1 }, ['ux', 'uy'])).toBe(
      'ux = 900 is changed to 640 to fit the derivation.',
    );
  });
});
