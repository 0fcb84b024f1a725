// What the 3×3 and 4×4 matrices share: an n×n matrix as a row-major array of n² entries
// (src/math/mat3.ts and mat4.ts), checked for orthonormality and compared entry by entry.

/**
 * max |MᵀM − I| over the n² entries of the n×n row-major matrix m: 0 for an orthonormal matrix
 * (rows and columns unit and perpendicular, "Rot. Matrix to Quaternion" assumes it). Returns
 * Infinity when m holds NaN or ±Infinity, never NaN.
 */
export function orthogonalityErrorN(m: ArrayLike<number>, n: number): number {
  let worst = 0;
  for (let r = 0; r < n; r++) {
    for (let c = r; c < n; c++) {
      // (MᵀM)_rc is the dot product of columns r and c.
      let d = 0;
      for (let k = 0; k < n; k++) d += m[n * k + r]! * m[n * k + c]!;
      d -= r === c ? 1 : 0;
      if (Number.isNaN(d)) return Infinity;
      worst = Math.max(worst, Math.abs(d));
    }
  }
  return worst;
}

/** True when every entry of a and b (of equal length) differs by at most `eps`; never for NaN (mat3's and mat4's matEquals). */
export function entriesEqual(a: ArrayLike<number>, b: ArrayLike<number>, eps: number): boolean {
  for (let i = 0; i < a.length; i++) if (!(Math.abs(a[i]! - b[i]!) <= eps)) return false;
  return true;
}
