// Named errors for the calls that can fail. Nothing in src/math silently returns NaN.

/** Thrown when an operation needs a non-zero quaternion or vector and got zero ("Norm & Inverse"). */
export class ZeroLengthError extends Error {
  override readonly name = 'ZeroLengthError';
}

/** Thrown when an input holds NaN or ±Infinity. */
export class NonFiniteError extends Error {
  override readonly name = 'NonFiniteError';
}

/** Thrown when a matrix is not a rotation: not orthonormal, det ≠ 1, or not finite ("Rot. Matrix to Quaternion"). */
export class NotARotationError extends Error {
  override readonly name = 'NotARotationError';
}

/** Throws NonFiniteError unless every value is finite; `what` names the input in the message. */
export function assertFinite(what: string, ...values: number[]): void {
  for (const v of values) {
    if (!Number.isFinite(v)) throw new NonFiniteError(`${what} must be finite, got ${v}`);
  }
}

/**
 * Thrown when a formula is used where it divides by (nearly) zero, e.g. the slide's trace
 * formula for a rotation near 180°, where w → 0 ("Rot. Matrix to Quaternion", ERRATA #6).
 */
export class IllConditionedError extends Error {
  override readonly name = 'IllConditionedError';
}
