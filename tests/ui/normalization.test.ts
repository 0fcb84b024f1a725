// The panel's note on how normalization changed the reader's values, in plain words.
import { describe, expect, it } from 'vitest';
import { describeNormalization } from '../../src/ui/normalization';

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
