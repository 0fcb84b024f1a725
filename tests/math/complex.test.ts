// Tests of src/math/complex.ts: "Complex Operations" to "Geometric Interpretation".
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as C from '../../src/math/complex';
import { NonFiniteError } from '../../src/math/errors';
import { expectClose } from '../support/close';
import { RUNS, angle, component } from './arbitraries';

const anyComplex = fc.tuple(component, component).map(([re, im]) => C.complex(re, im));
const TWO_PI = 2 * Math.PI;
/** a − b reduced to (−π, π]: angles that differ by a multiple of 2π are the same. */
const angleDiff = (a: number, b: number) => {
  const d = (((a - b) % TWO_PI) + TWO_PI) % TWO_PI;
  return d > Math.PI ? d - TWO_PI : d;
};

describe('complex numbers', () => {
  it('worked examples: (1 + 2i) + (3 + 4i) = 4 + 6i, (1 + 2i)(3 + 4i) = −5 + 10i, i² = −1', () => {
    expect(C.add(C.complex(1, 2), C.complex(3, 4))).toEqual({ re: 4, im: 6 });
    expect(C.multiply(C.complex(1, 2), C.complex(3, 4))).toEqual({ re: -5, im: 10 });
    expect(C.multiply(C.complex(0, 1), C.complex(0, 1))).toEqual({ re: -1, im: 0 });
    expect(C.conjugate(C.complex(3, 4))).toEqual({ re: 3, im: -4 });
    expect(C.modulus(C.complex(3, 4))).toBe(5);
  });

  it('p p* = a² + b² = r² ("Complex Operations": conjugation, "Spatial Interpretation")', () => {
    fc.assert(
      fc.property(anyComplex, (p) => {
        const r = C.modulus(p);
        expectClose(C.multiply(p, C.conjugate(p)), C.complex(r * r, 0));
      }),
      RUNS,
    );
  });

  it('multiplication multiplies the moduli and adds the arguments, modulo 2π ("Polar Multiplication")', () => {
    fc.assert(
      fc.property(anyComplex, anyComplex, (p, q) => {
        const pq = C.multiply(p, q);
        expectClose(C.modulus(pq), C.modulus(p) * C.modulus(q));
        if (C.modulus(p) > 1e-6 && C.modulus(q) > 1e-6) {
          const d = angleDiff(C.argument(pq), C.argument(p) + C.argument(q));
          expect(Math.abs(d)).toBeLessThan(1e-9);
        }
      }),
      RUNS,
    );
  });

  it("the argument is atan2(b, a): right for a ≤ 0, where the slide's arctan(b/a) is not (ERRATA #9)", () => {
    expect(C.argument(C.complex(-1, 0))).toBe(Math.PI);
    expect(C.argument(C.complex(0, -1))).toBe(-Math.PI / 2);
    expect(C.argument(C.complex(-1, -1))).toBeCloseTo((-3 * Math.PI) / 4, 15);
    expect(Math.atan(-1 / -1)).toBeCloseTo(Math.PI / 4, 15); // the slide's formula: the wrong quadrant
    expect(C.argument(C.complex(0, 0))).toBe(0); // documented fallback
  });

  it('to polar and back returns the number; from polar and back returns (r, θ mod 2π)', () => {
    fc.assert(
      fc.property(
        anyComplex,
        fc.double({ min: 0.01, max: 10, noNaN: true }),
        angle,
        (p, r, theta) => {
          const polar = C.toPolar(p);
          expectClose(C.fromPolar(polar.r, polar.theta), p);
          const back = C.toPolar(C.fromPolar(r, theta));
          expectClose(back.r, r);
          expect(Math.abs(angleDiff(back.theta, theta))).toBeLessThan(1e-12);
          expect(back.theta).toBeGreaterThan(-Math.PI - 1e-15);
          expect(back.theta).toBeLessThanOrEqual(Math.PI);
        },
      ),
      RUNS,
    );
  });

  it('NaN or ±Infinity anywhere gives NonFiniteError, never NaN', () => {
    expect(() => C.complex(NaN, 0)).toThrow(NonFiniteError);
    expect(() => C.fromPolar(1, Infinity)).toThrow(NonFiniteError);
    expect(() => C.modulus({ re: NaN, im: 1 })).toThrow(NonFiniteError);
    expect(() => C.argument({ re: 1, im: -Infinity })).toThrow(NonFiniteError);
    expect(() => C.multiply(C.complex(1e200, 1e200), C.complex(1e200, 0))).toThrow(NonFiniteError);
  });
});
