// The optional destination `out` of every hot path in src/math (writeQuat, writeVec3 and mat3's
// write behind them): given, the result is written into it and it is returned; not given, a new
// value comes back; either way the same numbers; and `out` may be the input itself.
import { describe, expect, it } from 'vitest';
import * as A from '../../src/math/action';
import * as E from '../../src/math/exponential';
import * as L from '../../src/math/interpolation';
import * as M3 from '../../src/math/mat3';
import * as M4 from '../../src/math/mat4';
import * as Q from '../../src/math/quaternion';
import type { MutableQuat, Quat } from '../../src/math/quaternion';
import * as V from '../../src/math/vec3';
import type { MutableVec3, Vec3 } from '../../src/math/vec3';
import { expectClose } from '../support/close';

const q = Q.normalize(Q.quat(0.9, 0.3, -0.2, 0.1));
const r = Q.normalize(Q.quat(0.2, -0.5, 0.7, 0.4));
const u = V.vec3(0.3, -1.2, 2);
const w = V.vec3(-0.7, 0.4, 0.1);
const m = M3.mat3(0, -1, 0, 1, 0, 0, 0, 0, 1);
const n = M3.mat3(1, 2, 3, 4, 5, 6, 7, 8, 10);

/** Quaternion functions of one input (the input is first, so `out` may alias it). */
const quatCases: [string, (a: Quat, out?: MutableQuat) => Quat][] = [
  ['Q.copy', (a, out) => Q.copy(a, out)],
  ['Q.add', (a, out) => Q.add(a, r, out)],
  ['Q.subtract', (a, out) => Q.subtract(a, r, out)],
  ['Q.scale', (a, out) => Q.scale(a, -2.5, out)],
  ['Q.multiply', (a, out) => Q.multiply(a, r, out)],
  ['Q.conjugate', (a, out) => Q.conjugate(a, out)],
  ['Q.normalize', (a, out) => Q.normalize(Q.scale(a, 3), out)],
  ['Q.inverse', (a, out) => Q.inverse(a, out)],
  ['E.exp', (a, out) => E.exp(a, out)],
  ['E.log', (a, out) => E.log(a, out)],
  ['E.pow', (a, out) => E.pow(a, 0.3, out)],
  ['E.sqrt', (a, out) => E.sqrt(a, out)],
  ['E.nthRoot', (a, out) => E.nthRoot(a, 3, out)],
  ['E.nStep', (a, out) => E.nStep(a, 4, out)],
  ['L.slerp', (a, out) => L.slerp(a, r, 0.3, 'shortest', out)],
  ['L.nlerp', (a, out) => L.nlerp(a, r, 0.3, 'shortest', out)],
  ['A.fromAxisHalfAngle', (a, out) => A.fromAxisHalfAngle(Q.vectorPart(a), 0.4, out)],
];

describe('optional destinations', () => {
  it.each(quatCases)('%s writes into out and returns it, the same numbers as without', (_, f) => {
    const fresh = f(q);
    const out = { w: 9, x: 9, y: 9, z: 9 };
    expect(f(q, out)).toBe(out);
    expect(out).toEqual(fresh);
    expect(fresh).not.toBe(q); // without out, a new quaternion: the input is left alone
    expect(q).toEqual(Q.normalize(Q.quat(0.9, 0.3, -0.2, 0.1)));
  });

  it.each(quatCases)('%s may write into its own input', (_, f) => {
    const expected = f(q);
    const a = Q.copy(q, { w: 0, x: 0, y: 0, z: 0 });
    expect(f(a, a)).toBe(a);
    expectClose(a, expected);
  });

  const vecCases: [string, (a: Vec3, out?: MutableVec3) => Vec3][] = [
    ['V.add', (a, out) => V.add(a, w, out)],
    ['V.subtract', (a, out) => V.subtract(a, w, out)],
    ['V.scale', (a, out) => V.scale(a, 0.5, out)],
    ['V.cross', (a, out) => V.cross(a, w, out)],
    ['V.normalize', (a, out) => V.normalize(a, out)],
    ['M3.apply', (a, out) => M3.apply(n, a, out)],
    ['A.rotateVector', (a, out) => A.rotateVector(q, a, out)],
  ];

  it.each(vecCases)('%s writes into out (or its own input) and returns it', (_, f) => {
    const fresh = f(u);
    const out = { x: 9, y: 9, z: 9 };
    expect(f(u, out)).toBe(out);
    expect(out).toEqual(fresh);
    const a = { x: u.x, y: u.y, z: u.z };
    expect(f(a, a)).toBe(a);
    expectClose(a, fresh);
  });

  /** Both matrix types: a·b written into a or b, and the transpose into the matrix itself. */
  function matrixDestinations<T extends readonly number[], U extends number[]>(
    multiply: (a: T, b: T, out?: U) => T,
    transpose: (m: T, out?: U) => T,
    A: T,
    B: T,
  ): void {
    const product = multiply(A, B);
    const out = A.map(() => 0) as unknown as U;
    expect(multiply(A, B, out)).toBe(out);
    expect(out).toEqual(product);
    const a = [...A] as unknown as U;
    expect(multiply(a as unknown as T, B, a)).toBe(a);
    expect(a).toEqual(product);
    const b = [...B] as unknown as U;
    multiply(A, b as unknown as T, b);
    expect(b).toEqual(product);
    const t = [...A] as unknown as U;
    expect(transpose(t as unknown as T, t)).toBe(t);
    expect(t).toEqual(transpose(A));
    expect(multiply(A, B)).not.toBe(multiply(A, B)); // without out, a new matrix each time
  }

  it('mat3 multiply and transpose write into out, also when out is an input', () => {
    matrixDestinations(M3.multiply, M3.transpose, m, n);
    matrixDestinations(M3.multiply, M3.transpose, n, M3.mat3(0, 1, 0, -1, 0, 0, 0, 0, 2));
    const v = { x: 1, y: 0, z: -1 };
    M3.apply(n, v, v);
    expect(v).toEqual({ x: -2, y: -2, z: -3 });
  });

  it('mat4 multiply and transpose write into out, also when out is an input', () => {
    // prettier-ignore
    const A = M4.mat4(
      2, 0, 1, 0,
      1, 3, 0, 1,
      0, 1, 4, 0,
      1, 0, 0, 5,
    );
    const SWAP = M4.mat4(0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1); // swaps x and y
    matrixDestinations(M4.multiply, M4.transpose, A, SWAP);
  });
});
