// The interpolation scene's readouts: the numbers they word come from the logic, in the lecture's notation.
import { describe, expect, it } from 'vitest';
import { dot } from '../../../src/math/quaternion';
import { formatNumber } from '../../../src/widgets/numbers';
import { PRESETS, signedEnd, steps } from '../../../src/scenes/interpolation/logic';
import { interpolationReadouts } from '../../../src/scenes/interpolation/readouts';

const keys = PRESETS[0]!.keys;

describe('interpolationReadouts', () => {
  it('states q₀·q₁, the whole turn 2θ and the step r for the chosen way round', () => {
    for (const arc of ['short', 'long'] as const) {
      const r = interpolationReadouts(keys, arc, 6, 0.5, 'slerp', 'slerp');
      expect(r.keys).toContain(`q₀·q₁ = ${formatNumber(dot(keys.start, signedEnd(keys, arc)), 3)}`);
      expect(r.step).toContain('each of the 6 steps turns by 2θ/n');
      expect(r.pose).toMatch(/^slerp at t = 0\.50: q = /);
      expect(r.spacing).toMatch(/^slerp from t = k\/n to \(k\+1\)\/n turns between/);
      expect(steps(keys, arc, 6).stepRotation).toBeGreaterThan(0);
    }
  });

  it('the matrix lerp has no quaternion and no turn per step', () => {
    const r = interpolationReadouts(keys, 'short', 6, 0.5, 'matrix', 'lerp of the matrix entries');
    expect(r.pose).toMatch(/^lerp of the matrix entries at t = 0\.50: det M = /);
    expect(r.spacing).toMatch(/no turn per step/);
  });
});
