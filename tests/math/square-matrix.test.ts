// Tests of src/math/square-matrix.ts: what mat3 and mat4 share, at any size n.
import { describe, expect, it } from 'vitest';
import { entriesEqual, orthogonalityErrorN } from '../../src/math/square-matrix';

describe('orthogonalityErrorN', () => {
  it('is 0 for an orthonormal n×n matrix, the worst |MᵀM − I| entry otherwise', () => {
    expect(orthogonalityErrorN([0, -1, 1, 0], 2)).toBe(0); // a quarter turn
    expect(orthogonalityErrorN([1], 1)).toBe(0);
    expect(orthogonalityErrorN([2, 0, 0, 1], 2)).toBe(3); // column 1 has length² 4
    expect(orthogonalityErrorN([1, 1, 0, 1], 2)).toBe(1); // (MᵀM)₁₂ = 1, (MᵀM)₂₂ = 2
  });
  it('reads the matrix row-major: columns are strided by n', () => {
    // Rows (1, 0, 0), (0, 0, 1), (0, 1, 0): orthonormal, although no row equals its column.
    expect(orthogonalityErrorN([1, 0, 0, 0, 0, 1, 0, 1, 0], 3)).toBe(0);
    // Rows (1, 1), (0, 0): columns (1, 0) and (1, 0) are parallel.
    expect(orthogonalityErrorN([1, 1, 0, 0], 2)).toBe(1);
  });
  it('is Infinity, never NaN, for NaN or ±Infinity entries', () => {
    expect(orthogonalityErrorN([NaN, 0, 0, 1], 2)).toBe(Infinity);
    expect(orthogonalityErrorN([Infinity, 0, 0, 1], 2)).toBe(Infinity);
  });
});

describe('entriesEqual', () => {
  it('compares every entry within eps, and never equals NaN', () => {
    expect(entriesEqual([1, 2, 3], [1, 2, 3 + 1e-13], 1e-12)).toBe(true);
    expect(entriesEqual([1, 2, 3], [1, 2.1, 3], 1e-12)).toBe(false);
    expect(entriesEqual([1, 2, 3], [1, 2.1, 3], 0.2)).toBe(true);
    expect(entriesEqual([NaN], [NaN], 1)).toBe(false);
  });
});
