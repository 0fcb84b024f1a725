// Exact scaling by powers of two: how src/math keeps squares and products inside the double range.
// q·2^−k has the same direction as q, and multiplying by a power of two loses no digit (unless the
// result leaves the normal range), so a formula can work on a scaled copy and scale back.

/** x·2^k, exact unless the result under- or overflows, for any integer k (2^k alone overflows past 1023). */
export function ldexp(x: number, k: number): number {
  while (k > 1000) {
    x *= 2 ** 1000;
    k -= 1000;
  }
  while (k < -1000) {
    x *= 2 ** -1000;
    k += 1000;
  }
  return x * 2 ** k;
}

/**
 * u·a + v·b for finite numbers, where the two products or their sum may overflow although the
 * result does not: each product as mantissas times 2^(its exponent), summed at the larger
 * exponent, then scaled back. Returns ±Infinity only if the result itself is beyond the range.
 */
export function sumOfProducts(u: number, a: number, v: number, b: number): number {
  const e1 = binaryExponent(u) + binaryExponent(a);
  const e2 = binaryExponent(v) + binaryExponent(b);
  const e = Math.max(e1, e2);
  const m1 = ldexp(u, -binaryExponent(u)) * ldexp(a, -binaryExponent(a));
  const m2 = ldexp(v, -binaryExponent(v)) * ldexp(b, -binaryExponent(b));
  return ldexp(ldexp(m1, e1 - e) + ldexp(m2, e2 - e), e);
}

/**
 * An integer k ≈ log2 max |values|, so that values·2^−k have their largest magnitude in [1/2, 4)
 * (0 when all are zero; Math.log2 may round across a power of two). For finite values only.
 */
export function binaryExponent(...values: number[]): number {
  let m = 0;
  for (const v of values) m = Math.max(m, Math.abs(v));
  return m === 0 ? 0 : Math.floor(Math.log2(m));
}
