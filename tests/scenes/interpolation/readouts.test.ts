// The interpolation scene's readouts: the numbers they word come from the logic, in the lecture's
// notation. The expected texts are written out (worked by hand for the 120° preset about (0, 1, 0.3)).
import { describe, expect, it } from 'vitest';
import { PRESETS, steps } from '../../../src/scenes/interpolation/logic';
import { interpolationReadouts } from '../../../src/scenes/interpolation/readouts';

const keys = PRESETS[0]!.keys;

/** The 120° preset: q₁ = (cos 60°, sin 60° · (0, 1, 0.3)/|(0, 1, 0.3)|); the long way is −q₁. */
const EXPECTED = {
  short: {
    dot: 'q₀·q₁ = 0.500',
    keys: 'q₀ = (w 1.000, x 0.000, y 0.000, z 0.000), q₁ = (w 0.500, x 0.000, y 0.830, z 0.249) (q₀·q₁ = 0.500); the whole turn q₁q₀⁻¹ has θ = 60.0°, so it turns by 2θ = 120.0°.',
    step: 'r = (cos θ/n, v sin θ/n) = (w 0.985, x 0.000, y 0.166, z 0.050): each of the 6 steps turns by 2θ/n = 20.0°.',
    pose: 'slerp at t = 0.50: q = (w 0.866, x 0.000, y 0.479, z 0.144); det M = 1.000, orthogonality error max|MᵀM − I| = 0.000',
    spacing:
      'slerp from t = k/n to (k+1)/n turns between 20.0° and 20.0°; the n steps r: all 20.0°.',
  },
  long: {
    dot: 'q₀·q₁ = −0.500',
    keys: 'q₀ = (w 1.000, x 0.000, y 0.000, z 0.000), q₁ = (w −0.500, x 0.000, y −0.830, z −0.249) (q₀·q₁ = −0.500); the whole turn q₁q₀⁻¹ has θ = 120.0°, so it turns by 2θ = 240.0°.',
    step: 'r = (cos θ/n, v sin θ/n) = (w 0.940, x 0.000, y −0.328, z −0.098): each of the 6 steps turns by 2θ/n = 40.0°.',
    pose: 'slerp at t = 0.50: q = (w 0.500, x 0.000, y −0.830, z −0.249); det M = 1.000, orthogonality error max|MᵀM − I| = 0.000',
    spacing:
      'slerp from t = k/n to (k+1)/n turns between 40.0° and 40.0°; the n steps r: all 40.0°.',
  },
} as const;

describe('interpolationReadouts', () => {
  it('states q₀·q₁, the whole turn 2θ and the step r for the chosen way round', () => {
    for (const arc of ['short', 'long'] as const) {
      const r = interpolationReadouts(keys, arc, 6, 0.5, 'slerp', 'slerp');
      expect(r.keys).toContain(EXPECTED[arc].dot);
      expect(r.step).toContain('each of the 6 steps turns by 2θ/n');
      expect(r.pose).toMatch(/^slerp at t = 0\.50: q = /);
      expect(r.spacing).toMatch(/^slerp from t = k\/n to \(k\+1\)\/n turns between/);
      expect(steps(keys, arc, 6).stepRotation).toBeGreaterThan(0);
      expect(r).toEqual({
        keys: EXPECTED[arc].keys,
        step: EXPECTED[arc].step,
        pose: EXPECTED[arc].pose,
        spacing: EXPECTED[arc].spacing,
      });
    }
  });

  it('the matrix lerp has no quaternion and no turn per step', () => {
    const r = interpolationReadouts(keys, 'short', 6, 0.5, 'matrix', 'lerp of the matrix entries');
    expect(r.pose).toMatch(/^lerp of the matrix entries at t = 0\.50: det M = /);
    expect(r.spacing).toMatch(/no turn per step/);
  });
});
