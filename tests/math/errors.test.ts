// Tests of src/math/errors.ts's promise: every checked function of src/math, over the whole double
// range (±0, subnormals, 1e-308 … 1e308, magnitudes mixed within one input, any finite t), returns
// finite values or throws a named error of the module; and where a reference is exact (scaling by
// powers of two, hypot-based norms), it is accurate to 1e-12. Plus the regression tests of issue 12.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as A from '../../src/math/action';
import * as B from '../../src/math/arcball';
import * as C from '../../src/math/complex';
import * as CV from '../../src/math/conventions';
import {
  IllConditionedError,
  NonFiniteError,
  NotARotationError,
  ZeroLengthError,
} from '../../src/math/errors';
import * as EU from '../../src/math/euler';
import * as X from '../../src/math/exponential';
import * as G from '../../src/math/great-circle';
import * as H from '../../src/math/hypersphere';
import * as I from '../../src/math/interpolation';
import * as Q from '../../src/math/quaternion';
import type { Quat } from '../../src/math/quaternion';
import * as M3 from '../../src/math/mat3';
import * as P from '../../src/math/quaternion-path';
import * as R from '../../src/math/rotation-matrix';
import { ldexp } from '../../src/math/scaling';
import * as V from '../../src/math/vec3';
import type { Vec3 } from '../../src/math/vec3';
import { EPS, SEED } from '../support/close';

const RUNS = { numRuns: 1000, seed: SEED } as const;
const NAMED = [NonFiniteError, ZeroLengthError, NotARotationError, IllConditionedError, RangeError];

/** Any finite double, unbounded: fast-check's own mix of ±0, subnormals, huge and ordinary values. */
const finite = fc.double({ noNaN: true, noDefaultInfinity: true });
/** ±m·2^e with e anywhere in the double range: each component of one input its own magnitude. */
const anyMagnitude = fc
  .tuple(
    fc.double({ min: 1, max: 2, noNaN: true }),
    fc.integer({ min: -1074, max: 1023 }),
    fc.boolean(),
  )
  .map(([m, e, neg]) => (neg ? -1 : 1) * ldexp(m, e))
  .filter(Number.isFinite);
const component = fc.oneof(finite, anyMagnitude, fc.constantFrom(0, -0, 1, -1, 5e-324));
const quat = fc
  .tuple(component, component, component, component)
  .map(([w, x, y, z]) => Q.quat(w, x, y, z));
const vec = fc.tuple(component, component, component).map(([x, y, z]) => V.vec3(x, y, z));
const mat = fc.array(component, { minLength: 9, maxLength: 9 }) as unknown as fc.Arbitrary<
  [number, number, number, number, number, number, number, number, number]
>;
const pole = fc.constantFrom(1, -1);
const smallInt = fc.integer({ min: -9, max: 9 });
/** A quaternion with small integer components (not all zero): its products and N(q) are exact. */
const intQuat = fc
  .tuple(smallInt, smallInt, smallInt, smallInt)
  .filter((c) => c.some((v) => v !== 0))
  .map(([w, x, y, z]) => Q.quat(w, x, y, z));
/** A convention that changes everything: xyzw, JPL, passive, the ROS frame. */
const JPL_ROS: CV.QuatConvention = {
  order: 'xyzw',
  rule: 'jpl',
  sense: 'passive',
  frame: ['-z', '-x', '+y'],
};
const exponent = fc.integer({ min: -1000, max: 1000 });

/** Every number in a result (numbers, booleans, arrays, nested records). */
function numbers(v: unknown): number[] {
  if (typeof v === 'number') return [v];
  if (typeof v === 'boolean' || v === undefined) return [];
  if (Array.isArray(v)) return v.flatMap(numbers);
  return Object.values(v as Record<string, unknown>).flatMap(numbers);
}

/** The rule: f() returns only finite numbers, or throws one of the module's named errors with a message. */
function keepsThePromise(f: () => unknown): boolean {
  try {
    return numbers(f()).every(Number.isFinite);
  } catch (e) {
    return NAMED.some((E) => e instanceof E) && (e as Error).message.length > 10;
  }
}

/** Normwise relative error of a quaternion or vector result against a reference. */
function normwise(a: object, b: object): number {
  const x = numbers(a);
  const y = numbers(b);
  const scale = Math.max(...y.map(Math.abs));
  return Math.max(...x.map((v, i) => Math.abs(v - y[i]!))) / scale;
}

const checks: [string, fc.Arbitrary<unknown[]>, (...args: never[]) => unknown][] = [
  ['multiply', fc.tuple(quat, quat), Q.multiply],
  ['normalize', fc.tuple(quat), Q.normalize],
  ['inverse', fc.tuple(quat), Q.inverse],
  ['exp', fc.tuple(quat), X.exp],
  ['log', fc.tuple(quat), X.log],
  ['pow', fc.tuple(quat, finite), X.pow],
  ['sqrt', fc.tuple(quat), X.sqrt],
  ['nthRoot', fc.tuple(quat, fc.integer({ min: 1, max: 5 })), X.nthRoot],
  ['nStep', fc.tuple(quat, fc.integer({ min: 1, max: 5 })), X.nStep],
  ['slerp', fc.tuple(quat, quat, finite), (a: Quat, b: Quat, t: number) => I.slerp(a, b, t)],
  [
    'slerp as-given',
    fc.tuple(quat, quat, finite),
    (a: Quat, b: Quat, t: number) => I.slerp(a, b, t, 'as-given'),
  ],
  ['nlerp', fc.tuple(quat, quat, finite), (a: Quat, b: Quat, t: number) => I.nlerp(a, b, t)],
  ['rotationAngleBetween', fc.tuple(quat, quat), I.rotationAngleBetween],
  ['lerpEuler', fc.tuple(vec, vec, finite), I.lerpEuler],
  ['lerpMatrix', fc.tuple(mat, mat, finite), I.lerpMatrix],
  ['rotateVector', fc.tuple(quat, vec), A.rotateVector],
  ['act', fc.tuple(quat, quat), A.act],
  ['rotatePoint', fc.tuple(quat, vec), A.rotatePoint],
  ['fromAxisHalfAngle', fc.tuple(vec, finite), A.fromAxisHalfAngle],
  ['fromAxisRotationAngle', fc.tuple(vec, finite), A.fromAxisRotationAngle],
  ['toAxisAngle', fc.tuple(quat), A.toAxisAngle],
  ['decompose', fc.tuple(vec, vec), A.decompose],
  ['findBasis', fc.tuple(vec, vec), A.findBasis],
  ['screenToBall', fc.tuple(finite, finite, finite, finite), B.screenToBall],
  [
    'screenToBallInCircle',
    fc.tuple(finite, finite, finite, finite, finite),
    B.screenToBallInCircle,
  ],
  ['followCursorQuat', fc.tuple(vec, vec), B.followCursorQuat],
  ['shoemakeQuat', fc.tuple(vec, vec), B.shoemakeQuat],
  ['composeDrag', fc.tuple(quat, quat), B.composeDrag],
  ['constrainToAxis', fc.tuple(vec, vec), B.constrainToAxis],
  ['turnAngle', fc.tuple(quat), B.turnAngle],
  ['greatCircleBasis', fc.tuple(vec, vec), G.greatCircleBasis],
  ['rotationBetween', fc.tuple(vec, vec), G.rotationBetween],
  ['greatCirclePoint', fc.tuple(vec, vec, finite), G.greatCirclePoint],
  [
    'complex multiply',
    fc.tuple(finite, finite, finite, finite),
    (a: number, b: number, c: number, d: number) => C.multiply(C.complex(a, b), C.complex(c, d)),
  ],
  [
    'complex add',
    fc.tuple(finite, finite, finite, finite),
    (a: number, b: number, c: number, d: number) => C.add(C.complex(a, b), C.complex(c, d)),
  ],
  ['toPolar', fc.tuple(finite, finite), (a: number, b: number) => C.toPolar(C.complex(a, b))],
  ['fromPolar', fc.tuple(finite, finite), C.fromPolar],
  ['eulerToQuat', fc.tuple(vec), (a: Vec3) => EU.eulerToQuat(a, 'XYZ', 'intrinsic')],
  ['eulerToMatrix', fc.tuple(vec), (a: Vec3) => EU.eulerToMatrix(a, 'ZYX', 'extrinsic')],
  ['isGimbalLock', fc.tuple(vec), (a: Vec3) => EU.isGimbalLock(a, 'XYZ', 'intrinsic')],
  ['quatToEuler', fc.tuple(quat), (q: Quat) => EU.quatToEuler(q, 'YXZ', 'intrinsic')],
  ['matrixToEuler', fc.tuple(mat), (m: never) => EU.matrixToEuler(m, 'XYZ', 'extrinsic')],
  [
    'sequenceToQuat',
    fc.tuple(vec),
    (a: Vec3) => EU.sequenceToQuat([a.x, a.y, a.z], 'ZXZ', 'intrinsic'),
  ],
  [
    'sequenceToMatrix',
    fc.tuple(vec),
    (a: Vec3) => EU.sequenceToMatrix([a.x, a.y, a.z], 'YZY', 'extrinsic'),
  ],
  [
    'isSequenceGimbalLock',
    fc.tuple(vec),
    (a: Vec3) => EU.isSequenceGimbalLock([a.x, a.y, a.z], 'XYX'),
  ],
  ['quatToSequence', fc.tuple(quat), (q: Quat) => EU.quatToSequence(q, 'ZYZ', 'extrinsic')],
  ['matrixToSequence', fc.tuple(mat), (m: never) => EU.matrixToSequence(m, 'XZX', 'intrinsic')],
  ['conventions writeQuat', fc.tuple(quat), (q: Quat) => CV.writeQuat(q, JPL_ROS)],
  ['conventions readQuat', fc.tuple(quat), (q: Quat) => CV.readQuat([q.w, q.x, q.y, q.z], JPL_ROS)],
  ['vectorToFrame', fc.tuple(vec), (v: Vec3) => CV.vectorToFrame(v, JPL_ROS.frame)],
  ['vectorFromFrame', fc.tuple(vec), (v: Vec3) => CV.vectorFromFrame(v, JPL_ROS.frame)],
  ['matrixToFrame', fc.tuple(mat), (m: never) => CV.matrixToFrame(m, JPL_ROS.frame)],
  ['matrixFromFrame', fc.tuple(mat), (m: never) => CV.matrixFromFrame(m, JPL_ROS.frame)],
  ['productByRule', fc.tuple(quat, quat), (a: Quat, b: Quat) => CV.productByRule(a, b, 'jpl')],
  ['toRotationMatrix', fc.tuple(quat), (q: Quat) => R.toRotationMatrix(q)],
  ['toRotationMatrix4', fc.tuple(quat), R.toRotationMatrix4],
  ['rightInverseMatrix', fc.tuple(quat), R.rightInverseMatrix],
  ['fromRotationMatrix', fc.tuple(mat), (m: never) => R.fromRotationMatrix(m)],
  ['fromRotationMatrixTrace', fc.tuple(mat), (m: never) => R.fromRotationMatrixTrace(m)],
  ['vec3 normalize', fc.tuple(vec), (v: Vec3) => V.normalize(v)],
  ['anyPerpendicular', fc.tuple(vec), V.anyPerpendicular],
  ['stereographic', fc.tuple(quat, pole), H.stereographic],
  ['fromStereographic', fc.tuple(vec, pole), H.fromStereographic],
  ['toRotationVector', fc.tuple(quat), H.toRotationVector],
  ['fromRotationVector', fc.tuple(vec), H.fromRotationVector],
  [
    'pathAt turn',
    fc.tuple(vec, finite, finite),
    (axis: Vec3, degrees: number, s: number) => P.pathAt({ kind: 'turn', axis, degrees }, s),
  ],
  ['untangleLoop', fc.tuple(vec, vec, finite, finite), P.untangleLoop],
];

describe('the promise of errors.ts: finite input → finite output or a named error', () => {
  for (const [name, args, f] of checks) {
    it(`${name}, over the whole double range`, () => {
      fc.assert(
        fc.property(args, (xs) =>
          keepsThePromise(() => (f as (...a: unknown[]) => unknown)(...xs)),
        ),
        RUNS,
      );
    });
  }

  it('rotationDefect and orthogonalityError are verdicts: Infinity for an overflowing matrix, never NaN', () => {
    fc.assert(
      fc.property(
        mat,
        (m) => !Number.isNaN(R.rotationDefect(m)) && !Number.isNaN(M3.orthogonalityError(m)),
      ),
      RUNS,
    );
  });

  it('NaN and ±Infinity in give NonFiniteError, also on the early returns (nlerp at t = 0, 1; nthRoot n = 1)', () => {
    for (const bad of [NaN, Infinity, -Infinity]) {
      const q = Q.quat(bad, 0, 0, 0);
      expect(() => I.nlerp(q, Q.IDENTITY, 0)).toThrow(NonFiniteError);
      expect(() => I.nlerp(Q.IDENTITY, q, 1)).toThrow(NonFiniteError);
      expect(() => X.nthRoot(q, 1)).toThrow(NonFiniteError);
      expect(() => I.slerp(q, Q.IDENTITY, 0)).toThrow(NonFiniteError);
      expect(() => Q.multiply(q, Q.IDENTITY)).toThrow(/first quaternion/);
      expect(() => A.rotateVector(Q.IDENTITY, V.vec3(0, bad, 0))).toThrow(/rotateVector: v/);
    }
  });
});

describe('accuracy where the reference is exact (powers of two, small integers)', () => {
  const scaled = (q: Quat, k: number) => Q.scaledBy(q, k);

  it('multiply(2^j a, 2^k b) = 2^(j+k) a·b exactly, for integer a, b', () => {
    fc.assert(
      fc.property(intQuat, intQuat, exponent, exponent, (a, b, j, k) => {
        const exact = Q.multiply(a, b); // small integers (≤ 324): exact, and 2^(j+k)·them normal
        if (Math.abs(j + k) > 1000) return true;
        return normwise(Q.multiply(scaled(a, j), scaled(b, k)), scaled(exact, j + k)) === 0;
      }),
      RUNS,
    );
  });

  it('inverse(2^k q) = 2^−k q*/N(q), normalize(2^k q) = q/|q|', () => {
    fc.assert(
      fc.property(intQuat, exponent, (q, k) => {
        const n = Q.squaredNorm(q); // an exact integer
        const inv = Q.quat(q.w / n, -q.x / n, -q.y / n, -q.z / n);
        const len = Math.hypot(q.w, q.x, q.y, q.z);
        const unit = Q.quat(q.w / len, q.x / len, q.y / len, q.z / len);
        return (
          normwise(Q.inverse(scaled(q, k)), scaled(inv, -k)) <= EPS &&
          normwise(Q.normalize(scaled(q, k)), unit) <= EPS
        );
      }),
      RUNS,
    );
  });

  it('log(2^k q) = (ln|q| + k ln 2, the angle and axis of q); sqrt(4^k q) = 2^k sqrt(q)', () => {
    fc.assert(
      fc.property(intQuat, exponent, (q, k) => {
        const l = X.log(scaled(q, k));
        const ref = X.log(q);
        const lnOk =
          Math.abs(l.w - (Math.log(Math.hypot(q.w, q.x, q.y, q.z)) + k * Math.LN2)) <=
          EPS * Math.max(1, Math.abs(l.w));
        const vOk =
          normwise(
            [l.x, l.y, l.z],
            [ref.x, ref.y, ref.z].map((v) => v + 0 || 0),
          ) <= EPS ||
          (ref.x === 0 && ref.y === 0 && ref.z === 0 && l.x === 0 && l.y === 0 && l.z === 0);
        const half = Math.trunc(k / 2);
        const sOk = normwise(X.sqrt(scaled(q, 2 * half)), scaled(X.sqrt(q), half)) <= EPS;
        return lnOk && vOk && sOk;
      }),
      RUNS,
    );
  });

  it('|pow(2^k q, t)| = e^(t ln|2^k q|) and its direction is that of pow(q, t)', () => {
    fc.assert(
      fc.property(intQuat, exponent, fc.double({ min: -3, max: 3, noNaN: true }), (q, k, t) => {
        const lnNorm = t * (Math.log(Math.hypot(q.w, q.x, q.y, q.z)) + k * Math.LN2);
        if (!(Math.abs(lnNorm) < 690)) return keepsThePromise(() => X.pow(scaled(q, k), t));
        const p = X.pow(scaled(q, k), t);
        const n = Math.hypot(p.w, p.x, p.y, p.z);
        const d = X.pow(q, t);
        const dn = Math.hypot(d.w, d.x, d.y, d.z);
        const dir = (u: Quat, m: number) => Q.quat(u.w / m, u.x / m, u.y / m, u.z / m);
        return Math.abs(n / Math.exp(lnNorm) - 1) <= EPS && normwise(dir(p, n), dir(d, dn)) <= EPS;
      }),
      RUNS,
    );
  });

  it('|exp(w, 2^k v)| = e^w, and rotateVector(q, 2^k v) = 2^k rotateVector(q, v)', () => {
    fc.assert(
      fc.property(intQuat, exponent, fc.double({ min: -700, max: 700, noNaN: true }), (q, k, w) => {
        const e = X.exp(Q.quat(w, ldexp(q.x, k), ldexp(q.y, k), ldexp(q.z, k)));
        const normOk = Math.abs(Math.hypot(e.w, e.x, e.y, e.z) / Math.exp(w) - 1) <= EPS;
        const u = Q.normalize(q);
        const v = V.vec3(q.x, q.y, q.w);
        if (v.x === 0 && v.y === 0 && v.z === 0) return normOk;
        const big = (a: Vec3) => V.vec3(ldexp(a.x, k), ldexp(a.y, k), ldexp(a.z, k));
        const rotOk = normwise(A.rotateVector(u, big(v)), big(A.rotateVector(u, v))) <= EPS;
        return normOk && rotOk;
      }),
      RUNS,
    );
  });

  it('slerp, nlerp, screenToBall and composeDrag give unit results for any finite input', () => {
    const unitLength = (q: object) => Math.abs(Math.hypot(...numbers(q)) - 1) <= EPS;
    const unitOrNamed = (f: () => object) => {
      try {
        return unitLength(f());
      } catch (e) {
        return NAMED.some((E) => e instanceof E);
      }
    };
    fc.assert(
      fc.property(
        quat,
        quat,
        finite,
        (a, b, t) =>
          unitOrNamed(() => I.slerp(a, b, t)) &&
          unitOrNamed(() => I.slerp(a, b, t, 'as-given')) &&
          unitOrNamed(() => I.nlerp(a, b, t)) &&
          unitOrNamed(() => B.composeDrag(a, b)) &&
          unitOrNamed(() => B.screenToBall(a.w, a.x, Math.abs(b.w), Math.abs(b.x))),
      ),
      RUNS,
    );
  });
});

describe('regression tests: the examples of issue 12', () => {
  const q = Q.quat;
  it('inverse: N(q) under- and overflow', () => {
    expect(Q.inverse(q(1e155, 0, 0, 0)).w).toBeCloseTo(1e-155, 165);
    expect(Q.inverse(q(1e-160, 0, 0, 0)).w / 1e160).toBeCloseTo(1, 14);
    expect(Q.inverse(q(1e-300, 0, 0, 0)).w / 1e300).toBeCloseTo(1, 14);
    expect(() => Q.inverse(q(5e-324, 0, 0, 0))).toThrow(/inverse: .*5e-324.*overflows/);
  });
  it('exp, log, sqrt, nthRoot: |v| neither under- nor overflows', () => {
    expect(X.log(q(0, 1e-200, 0, 0)).x).toBe(Math.PI / 2);
    const e = X.exp(q(0, 1e155, 0, 0));
    expect(Math.hypot(e.w, e.x, e.y, e.z)).toBeCloseTo(1, 14);
    expect(X.sqrt(q(0, 1e200, 0, 0)).x / (Math.SQRT1_2 * 1e100)).toBeCloseTo(1, 14);
    const r = X.nthRoot(q(0, 0, 2e154, 0), 2);
    expect(r.y / 1e77).toBeCloseTo(1, 14);
    expect(r.w / 1e77).toBeCloseTo(1, 14);
  });
  it('pow: no intermediate overflow; a result that overflows throws NonFiniteError', () => {
    expect(X.pow(q(0, 1e100, 0, 0), 2.5).x / (-Math.SQRT1_2 * 1e250)).toBeCloseTo(1, 14);
    expect(() => X.pow(q(0, 1e200, 0, 0), 2.5)).toThrow(NonFiniteError);
    expect(() => X.exp(q(710, 0, 0, 0))).toThrow(NonFiniteError);
    // e^710 alone overflows, e^710·cos(π/4) = 1.58e308 fits
    expect(
      X.exp(q(710, Math.PI / 4, 0, 0)).w / (Math.exp(355) * Math.SQRT1_2 * Math.exp(355)),
    ).toBeCloseTo(1, 13);
  });
  it('slerp: non-unit inputs are normalized; an enormous t stays on the unit circle', () => {
    const s = I.slerp(q(2, 0, 0, 0), q(0, 2, 0, 0), 0.5);
    expect(s.w).toBeCloseTo(Math.SQRT1_2, 15);
    expect(s.x).toBeCloseTo(Math.SQRT1_2, 15);
    const big = I.slerp(Q.IDENTITY, Q.I, 1e308);
    expect(Math.hypot(big.w, big.x, big.y, big.z)).toBeCloseTo(1, 14);
    expect(() => I.slerp(q(0, 0, 0, 0), Q.I, 0.5)).toThrow(/slerp: q0 is the zero quaternion/);
  });
  it('multiply and rotateVector check each component: no false overflow', () => {
    expect(Q.multiply(q(1.5e308, 0, 0, 0), q(0.9, 0.9, 0, 0))).toEqual(q(1.35e308, 1.35e308, 0, 0));
    const v = A.rotateVector(Q.normalize(q(1, 1, 0, 0)), V.vec3(0, 1.5e308, 1.5e308));
    expect(numbers(v).every(Number.isFinite)).toBe(true);
  });
  it('the arcball: far points land on the rim; a tiny canvas that passes the check gives no NaN', () => {
    expect(B.screenToBall(0, -1e200, 800, 600)).toEqual(V.vec3(-3.0000000000000005e-198, 1, 0));
    expect(B.screenToBall(1e308, 0, 5e-324, 600)).toEqual(V.vec3(1, 0, 0));
    expect(B.screenToBall(5e-324, 0, 1e-323, 600)).toEqual(V.vec3(0, 1, 0));
  });
});
