// Reading three angles back out of a rotation matrix ("Cardan Angles", "Euler Angles": one
// orientation, many representations). Used by euler-sequence.ts; kept apart so each file stays
// readable.
//
// Tait–Bryan (three distinct axes, "Cardan Angles"). For an intrinsic order with axis indices
// (i, j, k) and angles (α, β, γ), M = Ri(α) Rj(β) Rk(γ).
// Let e = +1 when (i, j, k) is cyclic (XYZ, YZX, ZXY) and −1 otherwise. Then row i of M is
//   M[i][i] = cos β cos γ,   M[i][j] = −e cos β sin γ,   M[i][k] = e sin β,
// so β = atan2(e M[i][k], √(M[i][i]² + M[i][j]²)) and γ = atan2(−e M[i][j], M[i][i]).
// With γ known, N = M Rk(γ)ᵀ = Ri(α) Rj(β), whose column j is Ri(α) e_j = (…, cos α, e sin α):
//   α = atan2(e N[k][j], N[j][j]),  N[r][j] = M[r][j] cos γ + e M[r][i] sin γ.
// Taking α from N (not from M's entries, which all shrink with cos β) keeps the round trip exact
// to rounding even close to the lock: any error in γ is absorbed by α.
import type { Mat3 } from './mat3';

/** The three angles in intrinsic application order, and whether the middle one is at ±90°. */
export interface IntrinsicAngles {
  readonly first: number;
  readonly middle: number;
  readonly last: number;
  readonly gimbalLock: boolean;
}

/**
 * Angles (α, β, γ) with m = Ri(α) Rj(β) Rk(γ), for distinct axis indices i, j, k.
 * At lock (cos β < lockEps) the angle named by `zeroAtLock` is set to 0 and the other carries the
 * whole turn about the (now shared) first/last axis.
 */
export function decomposeIntrinsic(
  m: Mat3,
  i: number,
  j: number,
  k: number,
  lockEps: number,
  zeroAtLock: 'first' | 'last',
): IntrinsicAngles {
  const e = (j - i + 3) % 3 === 1 ? 1 : -1;
  const at = (r: number, c: number): number => m[3 * r + c]!;
  const cosBeta = Math.sqrt(at(i, i) * at(i, i) + at(i, j) * at(i, j));
  const middle = Math.atan2(e * at(i, k), cosBeta);
  const gimbalLock = cosBeta < lockEps;

  if (gimbalLock && zeroAtLock === 'first') {
    // α = 0, so M = Rj(β) Rk(γ); row j of M is row j of Rk(γ) = (e sin γ at i, cos γ at j).
    return { first: 0, middle, last: Math.atan2(e * at(j, i), at(j, j)), gimbalLock };
  }
  const last = gimbalLock ? 0 : Math.atan2(-e * at(i, j), at(i, i));
  const c = Math.cos(last);
  const s = Math.sin(last);
  const njj = at(j, j) * c + e * at(j, i) * s;
  const nkj = at(k, j) * c + e * at(k, i) * s;
  return { first: Math.atan2(e * nkj, njj), middle, last, gimbalLock };
}

// Proper Euler ("Euler Angles": the classical z-x-z kind), intrinsic M = Ri(α) Rj(β) Ri(γ) with
// i ≠ j, k the third index and e as above. Column i is Ri(α) Rj(β) e_i, row i is e_iᵀ Rj(β) Ri(γ):
//   M[i][i] = cos β,   M[i][j] = sin β sin γ,   M[i][k] = e sin β cos γ,
//   M[j][i] = sin α sin β,   M[k][i] = −e cos α sin β,
// so β = atan2(√(M[i][j]² + M[i][k]²), M[i][i]) in [0, π] and γ = atan2(M[i][j], e M[i][k]).
// The same trick as for Tait–Bryan: N = M Ri(γ)ᵀ = Ri(α) Rj(β), whose column j is again
// Ri(α) e_j = (…, cos α at j, e sin α at k), and column j of Ri(γ)ᵀ is cos γ e_j − e sin γ e_k:
//   α = atan2(e N[k][j], N[j][j]),  N[r][j] = M[r][j] cos γ − e M[r][k] sin γ.
// Near the lock (β near 0 or π) γ loses digits (its entries shrink with sin β), but an error δ in
// γ only moves N by about δ·sin β away from the form Ri(α) Rj(β), which stays at rounding level.

/**
 * Angles (α, β, γ) with m = Ri(α) Rj(β) Ri(γ), for axis indices i ≠ j: β in [0, π], α and γ in
 * [−π, π]. At lock (sin β < lockEps) the angle named by `zeroAtLock` is set to 0 and the other
 * carries the whole turn about axis i ("Euler Angles": the first and last axes coincide).
 */
export function decomposeProper(
  m: Mat3,
  i: number,
  j: number,
  lockEps: number,
  zeroAtLock: 'first' | 'last',
): IntrinsicAngles {
  const k = 3 - i - j;
  const e = (j - i + 3) % 3 === 1 ? 1 : -1;
  const at = (r: number, c: number): number => m[3 * r + c]!;
  const sinBeta = Math.sqrt(at(i, j) * at(i, j) + at(i, k) * at(i, k));
  const middle = Math.atan2(sinBeta, at(i, i));
  const gimbalLock = sinBeta < lockEps;

  if (gimbalLock && zeroAtLock === 'first') {
    // α = 0, so M = Rj(β) Ri(γ); row j of M is row j of Ri(γ) = (cos γ at j, −e sin γ at k).
    return { first: 0, middle, last: Math.atan2(-e * at(j, k), at(j, j)), gimbalLock };
  }
  const last = gimbalLock ? 0 : Math.atan2(at(i, j), e * at(i, k));
  const c = Math.cos(last);
  const s = Math.sin(last);
  const njj = at(j, j) * c - e * at(j, k) * s;
  const nkj = at(k, j) * c - e * at(k, k) * s;
  return { first: Math.atan2(e * nkj, njj), middle, last, gimbalLock };
}
