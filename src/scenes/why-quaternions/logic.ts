// The why-quaternions lab's arithmetic ("Uniqueness": quaternions are "more efficient and numerically
// stable"). The formulas are written ONCE over an Arithmetic, so the same code runs in float64, in
// float32 (Math.fround after every operation) and under a counter that reports the multiplies and
// adds the scene shows. Pure: no DOM.
import type { Mat3 } from '../../math/mat3';
import type { Quat } from '../../math/quaternion';
import type { Vec3 } from '../../math/vec3';

/** The three operations the formulas use; `round` stores a value in the arithmetic's precision. */
export interface Arithmetic {
  mul(a: number, b: number): number;
  add(a: number, b: number): number;
  sub(a: number, b: number): number;
  round(a: number): number;
}

/** Plain float64 arithmetic. */
export const FLOAT64: Arithmetic = {
  mul: (a, b) => a * b,
  add: (a, b) => a + b,
  sub: (a, b) => a - b,
  round: (a) => a,
};

const f = Math.fround;
/** float32 arithmetic: each result rounded to the nearest float32, as a GPU or Float32Array would. */
export const FLOAT32: Arithmetic = {
  mul: (a, b) => f(f(a) * f(b)),
  add: (a, b) => f(f(a) + f(b)),
  sub: (a, b) => f(f(a) - f(b)),
  round: f,
};

/** Which precision a run uses. */
export type Precision = 'float32' | 'float64';
export const arithmetic = (p: Precision): Arithmetic => (p === 'float32' ? FLOAT32 : FLOAT64);

/** The Hamilton product a·b in the given arithmetic ("Quaternion Operations"): 16 ×, 12 ±. */
export function quatMultiply(A: Arithmetic, a: Quat, b: Quat): Quat {
  const { mul, add, sub } = A;
  return {
    w: sub(sub(sub(mul(a.w, b.w), mul(a.x, b.x)), mul(a.y, b.y)), mul(a.z, b.z)),
    x: sub(add(add(mul(a.w, b.x), mul(a.x, b.w)), mul(a.y, b.z)), mul(a.z, b.y)),
    y: add(add(sub(mul(a.w, b.y), mul(a.x, b.z)), mul(a.y, b.w)), mul(a.z, b.x)),
    z: add(sub(add(mul(a.w, b.z), mul(a.x, b.y)), mul(a.y, b.x)), mul(a.z, b.w)),
  };
}

/** The matrix product a·b (row-major 3×3) in the given arithmetic: 27 ×, 18 ±. */
export function matMultiply(A: Arithmetic, a: Mat3, b: Mat3): Mat3 {
  const { mul, add } = A;
  const e = (r: number, c: number) =>
    add(add(mul(a[r]!, b[c]!), mul(a[r + 1]!, b[c + 3]!)), mul(a[r + 2]!, b[c + 6]!));
  return [e(0, 0), e(0, 1), e(0, 2), e(3, 0), e(3, 1), e(3, 2), e(6, 0), e(6, 1), e(6, 2)];
}

/** M p, a point rotated by a matrix: 9 ×, 6 ±. */
export function matApply(A: Arithmetic, m: Mat3, p: Vec3): Vec3 {
  const row = (r: number) =>
    A.add(A.add(A.mul(m[3 * r]!, p.x), A.mul(m[3 * r + 1]!, p.y)), A.mul(m[3 * r + 2]!, p.z));
  return { x: row(0), y: row(1), z: row(2) };
}

/** a × b: 6 ×, 3 ±. */
function cross(A: Arithmetic, a: Vec3, b: Vec3): Vec3 {
  return {
    x: A.sub(A.mul(a.y, b.z), A.mul(a.z, b.y)),
    y: A.sub(A.mul(a.z, b.x), A.mul(a.x, b.z)),
    z: A.sub(A.mul(a.x, b.y), A.mul(a.y, b.x)),
  };
}

/**
 * A point rotated by a unit quaternion with the fast form of q p q⁻¹ ("Interpretation", Rodrigues):
 * t = 2 v×p, p′ = p + w t + v×t. 18 ×, 12 ±.
 */
export function quatRotateFast(A: Arithmetic, q: Quat, p: Vec3): Vec3 {
  const v = { x: q.x, y: q.y, z: q.z };
  const c = cross(A, v, p);
  const t = { x: A.mul(2, c.x), y: A.mul(2, c.y), z: A.mul(2, c.z) };
  const u = cross(A, v, t);
  return {
    x: A.add(A.add(p.x, A.mul(q.w, t.x)), u.x),
    y: A.add(A.add(p.y, A.mul(q.w, t.y)), u.y),
    z: A.add(A.add(p.z, A.mul(q.w, t.z)), u.z),
  };
}

/** The sandwich q p q* done as two Hamilton products, as the slide writes it (unit q): 32 ×, 24 ±. */
export function quatRotateSandwich(A: Arithmetic, q: Quat, p: Vec3): Vec3 {
  const r = quatMultiply(A, quatMultiply(A, q, { w: 0, ...p }), {
    w: q.w,
    x: -q.x,
    y: -q.y,
    z: -q.z,
  });
  return { x: r.x, y: r.y, z: r.z };
}

/** q / |q| in the given arithmetic (one square root: the quaternion's whole repair). */
export function quatNormalize(A: Arithmetic, q: Quat): Quat {
  const n2 = A.add(
    A.add(A.add(A.mul(q.w, q.w), A.mul(q.x, q.x)), A.mul(q.y, q.y)),
    A.mul(q.z, q.z),
  );
  const inv = A.round(1 / Math.sqrt(n2));
  return { w: A.mul(q.w, inv), x: A.mul(q.x, inv), y: A.mul(q.y, inv), z: A.mul(q.z, inv) };
}

/** Gram–Schmidt on the columns of m, in the given arithmetic: the matrix's repair (orthonormal again). */
export function gramSchmidt(A: Arithmetic, m: Mat3): Mat3 {
  const { mul, add, sub, round } = A;
  // column 1, made unit
  let k = round(1 / Math.sqrt(add(add(mul(m[0], m[0]), mul(m[3], m[3])), mul(m[6], m[6]))));
  const ax = mul(m[0], k), ay = mul(m[3], k), az = mul(m[6], k); // prettier-ignore
  // column 2, minus its part along e1, made unit
  let d = add(add(mul(m[1], ax), mul(m[4], ay)), mul(m[7], az));
  let bx = sub(m[1], mul(d, ax)), by = sub(m[4], mul(d, ay)), bz = sub(m[7], mul(d, az)); // prettier-ignore
  k = round(1 / Math.sqrt(add(add(mul(bx, bx), mul(by, by)), mul(bz, bz))));
  bx = mul(bx, k);
  by = mul(by, k);
  bz = mul(bz, k);
  // column 3, minus its parts along e1 and e2, made unit
  d = add(add(mul(m[2], ax), mul(m[5], ay)), mul(m[8], az));
  let cx = sub(m[2], mul(d, ax)), cy = sub(m[5], mul(d, ay)), cz = sub(m[8], mul(d, az)); // prettier-ignore
  d = add(add(mul(cx, bx), mul(cy, by)), mul(cz, bz));
  cx = sub(cx, mul(d, bx));
  cy = sub(cy, mul(d, by));
  cz = sub(cz, mul(d, bz));
  k = round(1 / Math.sqrt(add(add(mul(cx, cx), mul(cy, cy)), mul(cz, cz))));
  return [ax, bx, mul(cx, k), ay, by, mul(cy, k), az, bz, mul(cz, k)];
}

/** An Arithmetic that counts: run a formula under it, then read `muls` and `adds` (± together). */
export function countingArithmetic(): Arithmetic & { muls: number; adds: number } {
  const c = {
    muls: 0,
    adds: 0,
    mul: (a: number, b: number) => (c.muls++, a * b),
    add: (a: number, b: number) => (c.adds++, a + b),
    sub: (a: number, b: number) => (c.adds++, a - b),
    round: (a: number) => a,
  };
  return c;
}

/** One row of the cost table: how many multiplies and adds (subtractions counted as adds). */
export interface OperationCount {
  readonly id:
    | 'compose-quat'
    | 'compose-matrix'
    | 'rotate-matrix'
    | 'rotate-quat-fast'
    | 'rotate-quat-sandwich';
  readonly label: string;
  readonly muls: number;
  readonly adds: number;
}

/** The cost table, counted by running the very formulas above under a counting arithmetic. */
export function operationCounts(): OperationCount[] {
  const q: Quat = { w: 0.5, x: 0.5, y: 0.5, z: 0.5 };
  const m: Mat3 = [0, 0, 1, 1, 0, 0, 0, 1, 0];
  const p: Vec3 = { x: 1, y: 2, z: 3 };
  const count = (
    id: OperationCount['id'],
    label: string,
    run: (A: Arithmetic) => unknown,
  ): OperationCount => {
    const c = countingArithmetic();
    run(c);
    return { id, label, muls: c.muls, adds: c.adds };
  };
  return [
    count('compose-quat', 'Compose two rotations: quaternions q₁q₂', (A) => quatMultiply(A, q, q)),
    count('compose-matrix', 'Compose two rotations: 3×3 matrices M₁M₂', (A) =>
      matMultiply(A, m, m),
    ),
    count('rotate-matrix', 'Rotate a point: matrix M p', (A) => matApply(A, m, p)),
    count('rotate-quat-fast', 'Rotate a point: quaternion, fast form', (A) =>
      quatRotateFast(A, q, p),
    ),
    count('rotate-quat-sandwich', 'Rotate a point: quaternion, q p q* as two products', (A) =>
      quatRotateSandwich(A, q, p),
    ),
  ];
}
