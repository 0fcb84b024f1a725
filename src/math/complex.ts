// Complex numbers a + bi, the 2-D warm-up for quaternions.
// Slides "Complex Operations" to "Geometric Interpretation".
import { assertFinite, NonFiniteError } from './errors';
import { sumOfProducts } from './scaling';

/** A complex number re + im·i, drawn as the point (re, im) ("Spatial Interpretation"). */
export interface Complex {
  readonly re: number;
  readonly im: number;
}

/** A complex number in polar form: r (modulus) and θ (argument, radians in (−π, π]). */
export interface Polar {
  readonly r: number;
  readonly theta: number;
}

/** Builds re + im·i; throws NonFiniteError for NaN or ±Infinity ("Quaternions": a + bi). */
export function complex(re: number, im: number): Complex {
  assertFinite('complex: components', re, im);
  return { re, im };
}

/** (a1 + b1 i) + (a2 + b2 i) = (a1 + a2) + (b1 + b2)i, a translation ("Spatial Addition"). */
export const add = (p: Complex, q: Complex): Complex => complex(p.re + q.re, p.im + q.im);

/**
 * (a1 + b1 i)(a2 + b2 i) = (a1a2 − b1b2) + (a1b2 + b1a2)i, using i² = −1 ("Complex Operations").
 * In polar form it multiplies the moduli and adds the arguments ("Polar Multiplication").
 */
export function multiply(p: Complex, q: Complex): Complex {
  const re = p.re * q.re - p.im * q.im;
  const im = p.re * q.im + p.im * q.re;
  if (re - re + (im - im) === 0) return complex(re, im);
  assertFinite('multiply: p and q', p.re, p.im, q.re, q.im);
  // A product overflowed: sumOfProducts keeps each product as mantissa and exponent.
  return complex(sumOfProducts(p.re, q.re, -p.im, q.im), sumOfProducts(p.re, q.im, p.im, q.re));
}

/** (a + bi)* = a − bi, the mirror image in the real axis ("Complex Operations": conjugation). */
export const conjugate = (p: Complex): Complex => complex(p.re, -p.im);

/** r = √(a² + b²) = √(p p*), the distance from 0 ("Spatial Interpretation"); NonFiniteError beyond 1.8e308. */
export function modulus(p: Complex): number {
  assertFinite('modulus: components', p.re, p.im);
  const r = Math.hypot(p.re, p.im);
  if (r === Infinity)
    throw new NonFiniteError(`modulus: |${p.re} + ${p.im}i| overflows the double range`);
  return r;
}

/**
 * θ = atan2(b, a) in (−π, π], the angle from the positive real axis ("Spatial Interpretation").
 * The slide's arctan(b/a) is right only for a > 0 (ERRATA #9): atan2 also covers a ≤ 0.
 * The argument of 0 is undefined; this returns 0 there (the documented fallback).
 */
export function argument(p: Complex): number {
  assertFinite('argument: components', p.re, p.im);
  return Math.atan2(p.im, p.re);
}

/** The polar form (r, θ) of p ("Spatial Interpretation"); θ = 0 for p = 0. */
export const toPolar = (p: Complex): Polar => ({ r: modulus(p), theta: argument(p) });

/** r(cos θ + i sin θ), the point at distance r and angle θ ("Spatial Interpretation"). */
export function fromPolar(r: number, theta: number): Complex {
  assertFinite('fromPolar: r and theta', r, theta);
  return complex(r * Math.cos(theta), r * Math.sin(theta));
}
