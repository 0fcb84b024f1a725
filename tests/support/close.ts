// The one closeness check shared by every test: a single epsilon, sign-blind where asked.
import { expect } from 'vitest';

/** The shared tolerance for double-precision results. */
export const EPS = 1e-12;

/** The seed every property test uses, so failures reproduce. */
export const SEED = 20261214;

/** A number, a tuple, or a record of numbers such as Quat or Vec3 (interfaces have no index signature). */
type Numeric = number | readonly number[] | object;

/** Flattens a number, tuple or {w,x,y,z}-style record into a list (records in key order). */
export function flatten(v: Numeric): number[] {
  if (typeof v === 'number') return [v];
  if (Array.isArray(v)) return [...(v as readonly number[])];
  return Object.values(v as Record<string, number>);
}

/** Largest absolute component difference, scaled by max(1, |largest component|). */
export function relativeError(actual: Numeric, expected: Numeric): number {
  const a = flatten(actual);
  const b = flatten(expected);
  if (a.length !== b.length) return Infinity;
  const scale = Math.max(1, ...b.map(Math.abs));
  let worst = 0;
  for (let i = 0; i < a.length; i++) {
    const d = Math.abs(a[i]! - b[i]!);
    if (!(d <= worst)) worst = d; // NaN propagates as "not <=".
  }
  return worst / scale;
}

/** Asserts actual ≈ expected within eps (relative to the size of expected, at least 1). */
export function expectClose(actual: Numeric, expected: Numeric, eps = EPS): void {
  const err = relativeError(actual, expected);
  if (err <= eps) return; // the message is built only for a failure: property tests call this a lot
  expect(
    err,
    `expected ${JSON.stringify(actual)} ≈ ${JSON.stringify(expected)} (error ${err})`,
  ).toBeLessThanOrEqual(eps);
}

/** Asserts actual ≈ ±expected: for quaternions, where q and −q are the same rotation. */
export function expectCloseUpToSign(actual: Numeric, expected: Numeric, eps = EPS): void {
  const negated = flatten(expected).map((x) => -x);
  const err = Math.min(relativeError(actual, expected), relativeError(actual, negated));
  if (err <= eps) return;
  expect(
    err,
    `expected ${JSON.stringify(actual)} ≈ ±${JSON.stringify(expected)} (error ${err})`,
  ).toBeLessThanOrEqual(eps);
}
