// Named errors for the calls that can fail, and src/math's promise about them.
//
// THE PROMISE. Every function of src/math not listed as plain below, given finite numbers (any
// size: ±0, subnormals, up to ±1.8e308, mixed within one input), returns finite values, or throws
// one of the errors below (or RangeError for a step count or an Euler convention that does not
// exist) with a message naming the input. None returns NaN or ±Infinity. NaN or ±Infinity in
// gives NonFiniteError. Where a result would be beyond the double range, that is NonFiniteError too.
//
// PLAIN, NOT CHECKED: ordinary arithmetic, as fast as the peers; NaN or ±Infinity in comes out,
// and a result beyond ±1.8e308 is ±Infinity (or NaN, e.g. ∞ − ∞ inside a dot product):
// - quaternion.ts: quat, fromScalar, fromVector, vectorPart, writeQuat, copy, add, subtract,
//   scale, dot, conjugate, squaredNorm, length, scaledBy, multiplyUnchecked, and
//   normalizeUnchecked;
// - vec3.ts: vec3, writeVec3, add, subtract, scale, dot, cross, length;
// - mat3.ts and mat4.ts: mat3, mat4, multiply, transpose, determinant, apply;
// - rotation-matrix.ts: leftMatrix, rightMatrix, and fromRotationMatrixUnchecked;
// - action.ts: rotateVectorUnchecked; angles.ts: degToRad, radToDeg; scaling.ts: ldexp,
//   sumOfProducts.
// The comparisons (equals, sameRotation, isUnit, vecEquals, matEquals, isFiniteQuat) answer
// false for NaN; orthogonalityError and rotationDefect answer Infinity for
// NaN, ±Infinity or an overflowing matrix: a verdict, not a value.
// tests/math/errors.test.ts checks the promise over the whole double range.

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
