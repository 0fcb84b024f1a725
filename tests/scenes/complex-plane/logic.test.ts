// The complex-plane scene's logic: the picture's coordinates, where drags and keys put a point,
// the product's polar check and the readouts a reader compares.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as C from '../../../src/math/complex';
import * as logic from '../../../src/scenes/complex-plane/logic';
import { SEED, expectClose } from '../../support/close';

const point = fc
  .tuple(fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true }))
  .map(([a, b]) => C.complex(a, b));
const inDisc = point.map(logic.clampPoint);

describe('the picture’s coordinates', () => {
  it('puts 0 in the middle, 1 to the right and i up, and maps back', () => {
    const f = logic.planeFrame(400, 300);
    expect(f.toPx(C.complex(0, 0))).toEqual({ x: 200, y: 150 });
    expect(f.toPx(C.complex(1, 0)).x).toBeGreaterThan(200);
    expect(f.toPx(C.complex(0, 1)).y).toBeLessThan(150);
    fc.assert(
      fc.property(point, (p) => expectClose(f.toPlane(f.toPx(p)), p, 1e-12)),
      { numRuns: 1000, seed: SEED },
    );
  });

  it('keeps the largest product inside the picture', () => {
    const f = logic.planeFrame(360, 270);
    const far = f.toPx(C.fromPolar(logic.MAX_R * logic.MAX_R, Math.PI / 2));
    expect(far.y).toBeGreaterThanOrEqual(0);
  });
});

describe('where drags and keys put a point', () => {
  it('clamps to |p| ≤ MAX_R along the same direction; snapping lands on the grid inside the disc', () => {
    fc.assert(
      fc.property(point, (p) => {
        const c = logic.dragTo(p, false);
        expect(C.modulus(c)).toBeLessThanOrEqual(logic.MAX_R + 1e-12);
        if (C.modulus(p) > 1e-9) expect(Math.abs(C.argument(c) - C.argument(p))).toBeLessThan(1e-9);
        const s = logic.dragTo(p, true);
        expect(C.modulus(s)).toBeLessThanOrEqual(logic.MAX_R);
        expect(Number.isInteger(s.re / logic.GRID) && Number.isInteger(s.im / logic.GRID)).toBe(
          true,
        );
      }),
      { numRuns: 1000, seed: SEED },
    );
    expect(logic.snapPoint(C.complex(1.3, 0.74))).toEqual(C.complex(1.5, 0.5));
  });

  it('arrows step by 0.1 (Alt 0.01), Shift jumps to the next grid line', () => {
    expect(logic.keyStep(C.complex(1, 0.5), 1, 0, false, false)).toEqual(C.complex(1.1, 0.5));
    expect(logic.keyStep(C.complex(1, 0.5), 0, -1, false, true)).toEqual(C.complex(1, 0.49));
    expect(logic.keyStep(C.complex(0.3, 0.2), 1, 0, true, false)).toEqual(C.complex(0.5, 0));
    expect(logic.keyStep(C.complex(0.5, 0), 1, 0, true, false)).toEqual(C.complex(1, 0));
    expect(logic.keyStep(C.complex(-0.5, 0), -1, 0, true, false)).toEqual(C.complex(-1, 0));
    expect(C.modulus(logic.keyStep(C.complex(1.8, 0), 1, 0, false, false))).toBeLessThanOrEqual(
      logic.MAX_R,
    );
  });

  it('× i keeps the length and turns by 90°', () => {
    fc.assert(
      fc.property(inDisc, (p) => {
        const q = logic.timesI(p);
        expectClose(C.modulus(q), C.modulus(p));
        expectClose(q, C.complex(-p.im, p.re));
      }),
      { numRuns: 1000, seed: SEED },
    );
  });
});

describe('the product check', () => {
  it('r3 = r1 r2 and θ3 = θ1 + θ2 up to whole turns', () => {
    fc.assert(
      fc.property(inDisc, inDisc, (a, b) => {
        const c = logic.productCheck(a, b);
        expectClose(c.product, C.multiply(a, b), 0);
        expectClose(c.r3, c.r1 * c.r2, 1e-12);
        if (c.r3 > 1e-9) {
          expect(Math.abs(c.theta1 + c.theta2 - c.wrap - c.theta3)).toBeLessThan(1e-9);
          expect([0, 2 * Math.PI, -2 * Math.PI]).toContain(c.wrap);
        }
      }),
      { numRuns: 1000, seed: SEED },
    );
  });

  it('says when θ1 + θ2 left (−180°, 180°] and names the equivalent angle', () => {
    const [, angles] = logic.productLines(
      logic.productCheck(
        C.fromPolar(1, (150 * Math.PI) / 180),
        C.fromPolar(1, (100 * Math.PI) / 180),
      ),
    );
    expect(angles).toBe('θ₃ = θ₁ + θ₂: 150.0° + 100.0° = 250.0° ≡ −110.0° (mod 360°)');
    const [, zero] = logic.productLines(logic.productCheck(C.complex(0, 0), C.complex(1, 1)));
    expect(zero).toMatch(/no angle/);
  });
});

describe('readouts', () => {
  it('say when a point is held on the rim, and why (the product must stay in the picture)', () => {
    const inside = C.complex(1.2, 0.5);
    const rim = logic.dragTo(C.complex(3, 3), false);
    expect(C.modulus(rim)).toBeCloseTo(logic.MAX_R, 12);
    expect(logic.limitNote(inside, inside)).toBe('');
    expect(logic.limitNote(rim, inside)).toBe(
      'p₁ stops at modulus 1.8, so that the product, up to 1.8² = 3.24 from 0, stays in the picture.',
    );
    expect(logic.limitNote(inside, rim)).toMatch(/^p₂ stops at modulus 1\.8, /);
    expect(logic.limitNote(rim, rim)).toMatch(/^p₁ and p₂ stop at modulus 1\.8, /);
  });

  it('say where the points stop, and why, where the reader drags: the hint and the picture', () => {
    // Under the picture, before any point is stopped: the grid runs to 3, the points to 1.8.
    expect(logic.limitHint()).toBe(
      'They go out to modulus 1.8 (the grid runs further), so that the product, up to 1.8² = 3.24 from 0, stays in the picture.',
    );
    // On the picture, beside the dotted rim, only while a point is held on it.
    const inside = C.complex(1.2, 0.5);
    const rim = logic.dragTo(C.complex(-3, 0.2), false);
    expect(logic.onRim(rim)).toBe(true);
    expect(logic.onRim(inside)).toBe(false);
    expect(logic.rimLabel(inside, inside)).toBe('');
    expect(logic.rimLabel(rim, inside)).toBe('p₁ stops at the dotted circle, |p₁| = 1.8');
    expect(logic.rimLabel(inside, rim)).toBe('p₂ stops at the dotted circle, |p₂| = 1.8');
    expect(logic.rimLabel(rim, rim)).toBe('p₁ and p₂ stop at the dotted circle, |p| = 1.8');
    // A key step outwards from the rim stays on it, and the label stays.
    const pushed = logic.keyStep(rim, -1, 0, false, false);
    expect(logic.rimLabel(pushed, inside)).toBe('p₁ stops at the dotted circle, |p₁| = 1.8');
  });

  it('Cartesian and polar text, with a true minus and no −0', () => {
    expect(logic.cartesianText(C.complex(-0.25, -1))).toBe('−0.250 − 1.000i');
    expect(logic.cartesianText(C.complex(1, -0.0001))).toBe('1.000 + 0.000i');
    expect(logic.polarText(C.complex(0, 2))).toBe('r = 2.000, θ = 90.0°');
    expect(logic.polarText(C.complex(0, 0))).toMatch(/undefined at 0/);
  });

  it('p p* = r², real', () => {
    expect(logic.conjugateLine(C.complex(1, 0.5), 'p')).toBe(
      'p* = 1.000 − 0.500i; pp* = 1.250 + 0.000i = r² = 1.250',
    );
  });

  it('names the slide’s arctan(b/a) mistake in the left half-plane and on the imaginary axis only', () => {
    expect(logic.slideArctanNote(C.complex(1, 1), 'p')).toBe('');
    expect(logic.slideArctanNote(C.complex(-1, 1), 'p')).toMatch(
      /arctan\(b\/a\) = −45.0° points the opposite way; atan2\(b, a\) = 135.0°/,
    );
    expect(logic.slideArctanNote(C.complex(0, 1), 'p')).toMatch(/divides by zero/);
  });

  it('arcs are drawn in either direction and vanish when empty; never NaN', () => {
    const f = logic.planeFrame(400, 300);
    expect(logic.arcPath(f, 1, 0, 0)).toBe('');
    for (const [a, b] of [
      [0, 3],
      [0, -3],
      [2, 2 + 2 * Math.PI - 0.01],
    ] as const) {
      const d = logic.arcPath(f, 1, a, b);
      expect(d.startsWith('M ')).toBe(true);
      expect(d).not.toMatch(/NaN|Infinity/);
    }
  });
});
