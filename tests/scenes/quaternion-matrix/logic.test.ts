// The quaternion-matrix scene: the matrices it shows, the formula of each entry, both recoveries
// (the trace formula refuses near 180° with a message, never NaN) and the error plot's data.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fromAxisRotationAngle } from '../../../src/math/action';
import * as M4 from '../../../src/math/mat4';
import * as Q from '../../../src/math/quaternion';
import {
  leftMatrix,
  rightInverseMatrix,
  toRotationMatrix,
  toRotationMatrix4,
} from '../../../src/math/rotation-matrix';
import * as V from '../../../src/math/vec3';
import {
  closenessText,
  formatW,
  ENTRY_FORMULAS,
  K_MAX,
  REFUSE_K,
  closenessOf,
  cornerOf,
  errorPath,
  errorSeries,
  errorUpToSign,
  evaluateEntry,
  fullAction,
  quatNear180,
  robustRecovery,
  traceRecovery,
} from '../../../src/scenes/quaternion-matrix/logic';
import { SEED, expectClose } from '../../support/close';

const unitQuat = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) > 0.1)
  .map(([w, x, y, z]) => Q.normalize(Q.quat(w, x, y, z)));

describe('the live matrices', () => {
  it('are L(q), R(q⁻¹) and their product, which is the rotation matrix (as src/math computes it)', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const ms = fullAction(q);
        expect(ms.L).toEqual(leftMatrix(q));
        expect(ms.R).toEqual(rightInverseMatrix(q));
        expectClose(ms.LR, toRotationMatrix4(q), 1e-12);
        expectClose(cornerOf(ms.LR), toRotationMatrix(q), 1e-12);
      }),
      { numRuns: 1000, seed: SEED },
    );
  });
  it('each entry’s shown formula, evaluated at q, is that entry', () => {
    expect(ENTRY_FORMULAS.L).toHaveLength(16);
    fc.assert(
      fc.property(unitQuat, (q) => {
        const ms = fullAction(q);
        for (const name of ['L', 'R', 'LR'] as const) {
          for (let i = 0; i < 16; i++)
            expect(Math.abs(evaluateEntry(name, i, q) - ms[name][i]!)).toBeLessThan(1e-12);
        }
      }),
      { numRuns: 1000, seed: SEED },
    );
  });
  it('the product applied to (p, pw) rotates p and keeps pw', () => {
    const q = fromAxisRotationAngle(V.Z_AXIS, Math.PI / 2);
    expectClose(M4.apply(fullAction(q).LR, [1, 0, 0, 7]), [0, 1, 0, 7]);
  });
});

describe('the two recoveries', () => {
  it('both return q (up to sign) away from 180°', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        fc.pre(Math.abs(q.w) > 0.05);
        const m = cornerOf(fullAction(q).LR);
        const t = traceRecovery(m);
        const r = robustRecovery(m);
        expect(t.ok && errorUpToSign(t.q, q) < 1e-12).toBe(true);
        expect(r.ok && errorUpToSign(r.q, q) < 1e-12).toBe(true);
      }),
      { numRuns: 1000, seed: SEED },
    );
  });
  it('near 180° the trace formula refuses with a message; the robust method still returns q', () => {
    for (const k of [6.5, 7, 9]) {
      const q = quatNear180(V.normalize(V.vec3(1, 2, 2)), k);
      const m = cornerOf(fullAction(q).LR);
      const t = traceRecovery(m);
      expect(t.ok).toBe(false);
      if (!t.ok) expect(t.message).toMatch(/w < 10⁻⁶/);
      const r = robustRecovery(m);
      expect(r.ok && errorUpToSign(r.q, q) < 1e-15).toBe(true);
    }
  });
  it('errorUpToSign is sign-blind', () => {
    const q = Q.normalize(Q.quat(1, 2, 3, 4));
    expect(errorUpToSign(q, Q.scale(q, -1))).toBe(0);
    expect(errorUpToSign(q, Q.IDENTITY)).toBeGreaterThan(0.1);
  });
});

describe('toward 180° and the error plot', () => {
  it('quatNear180(k) has w = 10^−k and unit length; closenessOf reads k back', () => {
    for (const k of [0, 1, 3.5, 6, 9]) {
      const q = quatNear180(V.X_AXIS, k);
      expect(q.w).toBeCloseTo(10 ** -k, 15);
      expect(Q.length(q)).toBeCloseTo(1, 14);
      expect(closenessOf(q)).toBeCloseTo(k, 9);
    }
    expect(closenessOf(Q.quat(0, 1, 0, 0))).toBe(K_MAX);
  });
  it('the trace formula’s error grows as w → 0 and it refuses past k = 6; the robust error stays at rounding', () => {
    const s = errorSeries(V.normalize(V.vec3(1, 2, 2)), 90);
    expect(s).toHaveLength(91);
    expect(REFUSE_K).toBeCloseTo(6, 12);
    for (const x of s) {
      expect(x.robust).toBeLessThan(1e-15);
      if (x.k <= REFUSE_K - 1e-9) expect(x.trace).toBeDefined();
      if (x.k > REFUSE_K + 1e-9) expect(x.trace).toBeUndefined();
    }
    const near = (k: number) => s.find((x) => Math.abs(x.k - k) < 1e-9)!.trace!;
    const early = Math.max(...s.filter((x) => x.k <= 1).map((x) => x.trace!));
    const late = Math.max(...s.filter((x) => x.k >= 4.5 && x.k <= 6).map((x) => x.trace!));
    expect(early).toBeLessThan(1e-15);
    expect(late).toBeGreaterThan(1e-13); // ~1e-16 / w: orders of magnitude worse
    expect(near(0)).toBeLessThan(1e-15);
    const path = errorPath(s, 'trace', { left: 0, top: 0, width: 90, height: 100 });
    expect(path).not.toMatch(/NaN/);
    expect(path.startsWith('M')).toBe(true);
  });
});

describe('closenessText', () => {
  it('says the rotation angle with w to two decimals, away from 180°', () => {
    expect(
      closenessText(quatNear180({ x: 0, y: 0, z: 1 }, -Math.log10(Math.cos(Math.PI / 6)))),
    ).toBe('rotation angle 60.00° (w = 0.87)');
  });
  it('near 180° says how far from 180°, with w as a power of ten', () => {
    expect(closenessText(quatNear180({ x: 0, y: 0, z: 1 }, 6))).toBe(
      'rotation angle 180° − 0.00011° (w = 1e−6)',
    );
    expect(formatW(0.5)).toBe('0.50');
    expect(formatW(-1e-9)).toBe('1e−9');
  });
});
