// Seeded input data for the benchmark, generated once as plain doubles and then converted into
// each library's own representation, so all three libraries are fed exactly the same numbers.
import { Matrix4, Quaternion, Vector3 } from 'three';
import { mat3 as glMat3, quat as glQuat, vec3 as glVec3 } from 'gl-matrix';
import { quat } from '../../src/math/quaternion';
import { vec3 } from '../../src/math/vec3';
import { seededRandom } from '../../src/derivations/random';

/** The tests' seed (tests/support/close.ts), repeated here because that file imports vitest. */
export const BENCH_SEED = 20261214;

/** How many distinct inputs each operation cycles through (a power of two, fits in L1/L2). */
export const N = 1024;

type Q4 = [w: number, x: number, y: number, z: number];
type V3 = [x: number, y: number, z: number];
/** A 3×3 matrix, ROW-major (a11 a12 a13 a21 …), as in src/math/mat3.ts. */
type M9 = [number, number, number, number, number, number, number, number, number];

/** The raw data: doubles only, no library types. */
export interface RawInputs {
  /** Unit quaternions (w, x, y, z), uniform on S³. */
  readonly a: readonly Q4[];
  readonly b: readonly Q4[];
  /** Non-unit quaternions (lengths 0.1 … 10), for normalize. */
  readonly loose: readonly Q4[];
  /** Unit vectors. */
  readonly v: readonly V3[];
  /** Interpolation parameters in [0, 1]. */
  readonly t: readonly number[];
  /** Rotation matrices of `a`, row-major. */
  readonly m: readonly M9[];
}

function unitQuat(rand: () => number): Q4 {
  for (;;) {
    const q: Q4 = [2 * rand() - 1, 2 * rand() - 1, 2 * rand() - 1, 2 * rand() - 1];
    const n = Math.hypot(...q);
    if (n > 0.1 && n <= 1) return q.map((c) => c / n) as Q4;
  }
}

function unitVec(rand: () => number): V3 {
  for (;;) {
    const v: V3 = [2 * rand() - 1, 2 * rand() - 1, 2 * rand() - 1];
    const n = Math.hypot(...v);
    if (n > 0.1 && n <= 1) return v.map((c) => c / n) as V3;
  }
}

/** The rotation matrix of a unit quaternion, row-major (written out here, independent of src/math). */
function matrixOf([w, x, y, z]: Q4): M9 {
  // prettier-ignore
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
    2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
    2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y),
  ];
}

/** Generates the seeded raw inputs. */
export function rawInputs(seed = BENCH_SEED): RawInputs {
  const rand = seededRandom(seed);
  const a: Q4[] = [];
  const b: Q4[] = [];
  const loose: Q4[] = [];
  const v: V3[] = [];
  const t: number[] = [];
  for (let i = 0; i < N; i++) {
    a.push(unitQuat(rand));
    b.push(unitQuat(rand));
    const s = 0.1 * Math.pow(100, rand());
    loose.push(unitQuat(rand).map((c) => c * s) as Q4);
    v.push(unitVec(rand));
    t.push(rand());
  }
  return { a, b, loose, v, t, m: a.map(matrixOf) };
}

// ---- Each library's view of the same numbers --------------------------------------------------

/** Our representation, made by our own constructors: quat(), vec3(), row-major 9-arrays. */
export function oursInputs(raw: RawInputs) {
  const q = ([w, x, y, z]: Q4) => quat(w, x, y, z);
  return {
    a: raw.a.map(q),
    b: raw.b.map(q),
    loose: raw.loose.map(q),
    v: raw.v.map(([x, y, z]) => vec3(x, y, z)),
    t: Float64Array.from(raw.t),
    m: raw.m.map((m) => [...m]),
  };
}

/** gl-matrix's default Float32 build: quat is [x, y, z, w]; mat3 is column-major. */
export function glInputs(raw: RawInputs) {
  const q = ([w, x, y, z]: Q4) => glQuat.fromValues(x, y, z, w);
  return {
    a: raw.a.map(q),
    b: raw.b.map(q),
    loose: raw.loose.map(q),
    v: raw.v.map(([x, y, z]) => glVec3.fromValues(x, y, z)),
    t: Float64Array.from(raw.t),
    // fromValues takes column-major order: m00 m01 m02 = the first COLUMN.
    m: raw.m.map((m) => glMat3.fromValues(m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8])),
  };
}

/** three.js: Quaternion(x, y, z, w), Vector3, and Matrix4 (what setFromRotationMatrix reads). */
export function threeInputs(raw: RawInputs) {
  const q = ([w, x, y, z]: Q4) => new Quaternion(x, y, z, w);
  return {
    a: raw.a.map(q),
    b: raw.b.map(q),
    loose: raw.loose.map(q),
    v: raw.v.map(([x, y, z]) => new Vector3(x, y, z)),
    t: Float64Array.from(raw.t),
    // Matrix4.set takes ROW-major arguments.
    m: raw.m.map((m) =>
      new Matrix4().set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1),
    ),
  };
}
