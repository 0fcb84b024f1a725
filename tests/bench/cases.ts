// The benchmarked operations. Each kernel makes N calls, one per pre-generated input, and writes
// every result into its own destination object, which stays reachable, so nothing can be
// constant-folded or dead-code eliminated. Like with like: our `out` variants, gl-matrix's
// out-style calls, and three.js's in-place methods; none of them allocates by design. Where
// three.js only has an in-place method (rotate a vector, normalize), all three libraries work
// in place (out = the input), so they also touch the same memory; each gets its own copy.
// A checked and an unchecked row each have their OWN kernel literal: V8 shares the call feedback of
// closures made from one literal, so one loop calling either function would be polymorphic, not
// inlined, and slow for both (measured: rotate fell from 0.94× to 0.59× three.js that way).
import { Matrix4, Quaternion } from 'three';
import { mat3 as glMat3, quat as glQuat, vec3 as glVec3 } from 'gl-matrix';
import {
  multiply,
  multiplyUnchecked,
  normalizeUnchecked,
  quat,
  type MutableQuat,
} from '../../src/math/quaternion';
import { vec3, type MutableVec3 } from '../../src/math/vec3';
import { rotateVector, rotateVectorUnchecked } from '../../src/math/action';
import {
  fromRotationMatrix,
  fromRotationMatrixUnchecked,
  toRotationMatrix,
} from '../../src/math/rotation-matrix';
import { slerp } from '../../src/math/interpolation';
import type { Mat3 } from '../../src/math/mat3';
import { N, glInputs, oursInputs, threeInputs, type RawInputs } from './inputs';

export type Library = 'ours' | 'gl-matrix' | 'three.js';
export const LIBRARIES: readonly Library[] = ['ours', 'gl-matrix', 'three.js'];

/** One library's side of one operation. */
export interface Side {
  /** Makes N calls (one pass over the inputs). */
  readonly kernel: () => void;
  /** Result i as plain numbers, in our layout (w, x, y, z; row-major matrices), for the cross-check. */
  readonly result: (i: number) => number[];
}

export interface Operation {
  readonly name: string;
  /** What each library's call is, for the printed legend. */
  readonly calls: Readonly<Record<Library, string>>;
  /** Results may differ in overall sign (q and −q are the same rotation). */
  readonly signFree: boolean;
  /** The goal on ours/gl-matrix, if any (the goals on ours/three.js are 0.9× for every op). */
  readonly glGoal?: number;
  /** Set when our side does more than the peers (so no goal applies): why, for the printout. */
  readonly extraWork?: string;
  readonly sides: Readonly<Record<Library, Side>>;
}

/** Why the checked rows have no goal against the peers. */
const NON_FINITE_CHECK = 'also rejects NaN and ±Infinity (peers do not)';

/**
 * A row of a function that also has an unchecked form (multiply, rotateVector): the checked row
 * does extra work and so has no goal; the unchecked row, like with like, has the 1.3× gl-matrix goal.
 */
const finiteCheckRow = (checked: boolean, name: string, checkedName: string) =>
  checked ? { name: checkedName, extraWork: NON_FINITE_CHECK } : { name, glGoal: 1.3 };

/** Every result is folded into this once per pass, so the compiler must keep the work. */
export const sink = new Float64Array(1);

const oursQ = () => Array.from({ length: N }, () => quat(0.5, 0.5, 0.5, 0.5) as MutableQuat);
const oursM = (): number[][] => Array.from({ length: N }, () => new Array<number>(9).fill(0.5));
const glQ = () => Array.from({ length: N }, () => glQuat.create());
const threeQ = () => Array.from({ length: N }, () => new Quaternion());

const qOurs = (q: MutableQuat) => [q.w, q.x, q.y, q.z];
const qGl = (q: ArrayLike<number>) => [q[3]!, q[0]!, q[1]!, q[2]!];
const qThree = (q: Quaternion) => [q.w, q.x, q.y, q.z];
/** Column-major 3×3 (gl-matrix) or the upper 3×3 of a column-major 4×4 (three.js), as row-major. */
const colMajorToRows = (e: ArrayLike<number>, stride: number) => [
  e[0]!,
  e[stride]!,
  e[2 * stride]!,
  e[1]!,
  e[stride + 1]!,
  e[2 * stride + 1]!,
  e[2]!,
  e[stride + 2]!,
  e[2 * stride + 2]!,
];

/** Builds the six operations on fresh copies of the same raw inputs. */
export function makeOperations(raw: RawInputs): Operation[] {
  const o = oursInputs(raw);
  const g = glInputs(raw);
  const h = threeInputs(raw);
  const mask = N - 1;
  let k = 0; // rotates which result gets folded into the sink
  const fold = (x: number) => {
    sink[0]! += x;
    k = (k + 1) & mask;
  };

  /** `checked`: our multiply, which also rejects NaN and ±Infinity; else multiplyUnchecked, like with like. */
  const multiplyOp = (checked: boolean): Operation => {
    const ro = oursQ(),
      rg = glQ(),
      rh = threeQ();
    return {
      ...finiteCheckRow(checked, 'multiply', 'multiply, checked'),
      calls: {
        ours: checked ? 'multiply(a, b, out)' : 'multiplyUnchecked(a, b, out)',
        'gl-matrix': 'quat.multiply(out, a, b)',
        'three.js': 'out.multiplyQuaternions(a, b)',
      },
      signFree: false,
      sides: {
        ours: {
          kernel: checked
            ? () => {
                for (let i = 0; i < N; i++) multiply(o.a[i]!, o.b[i]!, ro[i]!);
                fold(ro[k]!.x);
              }
            : () => {
                for (let i = 0; i < N; i++) multiplyUnchecked(o.a[i]!, o.b[i]!, ro[i]!);
                fold(ro[k]!.x);
              },
          result: (i) => qOurs(ro[i]!),
        },
        'gl-matrix': {
          kernel: () => {
            for (let i = 0; i < N; i++) glQuat.multiply(rg[i]!, g.a[i]!, g.b[i]!);
            fold(rg[k]![0]!);
          },
          result: (i) => qGl(rg[i]!),
        },
        'three.js': {
          kernel: () => {
            for (let i = 0; i < N; i++) rh[i]!.multiplyQuaternions(h.a[i]!, h.b[i]!);
            fold(rh[k]!.x);
          },
          result: (i) => qThree(rh[i]!),
        },
      },
    };
  };

  /** `checked`: our rotateVector, which also rejects NaN and ±Infinity; else the unchecked form. */
  const rotateOp = (checked: boolean): Operation => {
    // In place for all three (three.js has no other form). A unit vector stays a unit vector.
    const ro = o.v.map((v) => vec3(v.x, v.y, v.z) as MutableVec3),
      rg = g.v.map((v) => glVec3.clone(v));
    const vh = h.v.map((v) => v.clone());
    return {
      ...finiteCheckRow(checked, 'rotate a vector', 'rotate, checked'),
      calls: {
        ours: checked ? 'rotateVector(q, v, v)' : 'rotateVectorUnchecked(q, v, v)',
        'gl-matrix': 'vec3.transformQuat(v, v, q)',
        'three.js': 'v.applyQuaternion(q)',
      },
      signFree: false,
      sides: {
        ours: {
          kernel: checked
            ? () => {
                for (let i = 0; i < N; i++) rotateVector(o.a[i]!, ro[i]!, ro[i]!);
                fold(ro[k]!.x);
              }
            : () => {
                for (let i = 0; i < N; i++) rotateVectorUnchecked(o.a[i]!, ro[i]!, ro[i]!);
                fold(ro[k]!.x);
              },
          result: (i) => {
            const r = ro[i]!;
            return [r.x, r.y, r.z];
          },
        },
        'gl-matrix': {
          kernel: () => {
            for (let i = 0; i < N; i++) glVec3.transformQuat(rg[i]!, rg[i]!, g.a[i]!);
            fold(rg[k]![0]!);
          },
          result: (i) => [...rg[i]!],
        },
        'three.js': {
          kernel: () => {
            for (let i = 0; i < N; i++) vh[i]!.applyQuaternion(h.a[i]!);
            fold(vh[k]!.x);
          },
          result: (i) => vh[i]!.toArray(),
        },
      },
    };
  };

  const slerpOp = (): Operation => {
    const ro = oursQ(),
      rg = glQ(),
      rh = threeQ();
    return {
      name: 'slerp',
      calls: {
        ours: "slerp(a, b, t, 'shortest', out)",
        'gl-matrix': 'quat.slerp(out, a, b, t)',
        'three.js': 'out.slerpQuaternions(a, b, t)',
      },
      signFree: false,
      sides: {
        ours: {
          kernel: () => {
            for (let i = 0; i < N; i++) slerp(o.a[i]!, o.b[i]!, o.t[i]!, 'shortest', ro[i]);
            fold(ro[k]!.x);
          },
          result: (i) => qOurs(ro[i]!),
        },
        'gl-matrix': {
          kernel: () => {
            for (let i = 0; i < N; i++) glQuat.slerp(rg[i]!, g.a[i]!, g.b[i]!, g.t[i]!);
            fold(rg[k]![0]!);
          },
          result: (i) => qGl(rg[i]!),
        },
        'three.js': {
          kernel: () => {
            for (let i = 0; i < N; i++) rh[i]!.slerpQuaternions(h.a[i]!, h.b[i]!, h.t[i]!);
            fold(rh[k]!.x);
          },
          result: (i) => qThree(rh[i]!),
        },
      },
    };
  };

  /**
   * three.js and gl-matrix assume m is a rotation; so does fromRotationMatrixUnchecked (like with
   * like). The app's fromRotationMatrix also rejects non-rotations, which costs a check as large as
   * the conversion: it is measured in its own row, with no goal.
   */
  const fromMatrixOp = (checked: boolean): Operation => {
    const ro = oursQ(),
      rg = glQ(),
      rh = threeQ();
    return {
      name: checked ? 'from matrix, checked' : 'from rotation matrix',
      ...(checked ? { extraWork: 'also checks that m is a rotation (peers do not)' } : {}),
      calls: {
        ours: checked ? 'fromRotationMatrix(m, out)' : 'fromRotationMatrixUnchecked(m, out)',
        'gl-matrix': 'quat.fromMat3(out, m)',
        'three.js': 'out.setFromRotationMatrix(m4)',
      },
      signFree: true,
      sides: {
        ours: {
          kernel: checked
            ? () => {
                for (let i = 0; i < N; i++) fromRotationMatrix(o.m[i] as unknown as Mat3, ro[i]);
                fold(ro[k]!.x);
              }
            : () => {
                for (let i = 0; i < N; i++)
                  fromRotationMatrixUnchecked(o.m[i] as unknown as Mat3, ro[i]);
                fold(ro[k]!.x);
              },
          result: (i) => qOurs(ro[i]!),
        },
        'gl-matrix': {
          kernel: () => {
            for (let i = 0; i < N; i++) glQuat.fromMat3(rg[i]!, g.m[i]!);
            fold(rg[k]![0]!);
          },
          result: (i) => qGl(rg[i]!),
        },
        'three.js': {
          kernel: () => {
            for (let i = 0; i < N; i++) rh[i]!.setFromRotationMatrix(h.m[i]!);
            fold(rh[k]!.x);
          },
          result: (i) => qThree(rh[i]!),
        },
      },
    };
  };

  const toMatrixOp = (): Operation => {
    const ro = oursM(),
      rg = Array.from({ length: N }, () => glMat3.create());
    const rh = Array.from({ length: N }, () => new Matrix4());
    return {
      name: 'to rotation matrix',
      calls: {
        ours: 'toRotationMatrix(q, out)',
        'gl-matrix': 'mat3.fromQuat(out, q)',
        'three.js': 'm4.makeRotationFromQuaternion(q)',
      },
      signFree: false,
      sides: {
        ours: {
          kernel: () => {
            for (let i = 0; i < N; i++) toRotationMatrix(o.a[i]!, ro[i]);
            fold(ro[k]![1]!);
          },
          result: (i) => [...ro[i]!],
        },
        'gl-matrix': {
          kernel: () => {
            for (let i = 0; i < N; i++) glMat3.fromQuat(rg[i]!, g.a[i]!);
            fold(rg[k]![1]!);
          },
          result: (i) => colMajorToRows(rg[i]!, 3),
        },
        'three.js': {
          kernel: () => {
            for (let i = 0; i < N; i++) rh[i]!.makeRotationFromQuaternion(h.a[i]!);
            fold(rh[k]!.elements[1]!);
          },
          result: (i) => colMajorToRows(rh[i]!.elements, 4),
        },
      },
    };
  };

  // No checked row for normalize: with a kernel calling normalize in the same run, multiply and
  // rotate fell to 0.78-0.85x three.js and slerp allocated 16 B a call (measured: V8's code for the
  // other kernels changed). normalize alone (a run of its own) is 0.91-0.97x three.js.
  const normalizeOp = (): Operation => {
    // In place for all three (three.js has no other form): from the second pass on, the inputs
    // are unit quaternions; no library takes another path for them than for the first pass.
    const ro = o.loose.map((q) => quat(q.w, q.x, q.y, q.z) as MutableQuat),
      rg = g.loose.map((q) => glQuat.clone(q));
    const lh = h.loose.map((q) => q.clone());
    return {
      name: 'normalize',
      calls: {
        ours: 'normalizeUnchecked(q, q)',
        'gl-matrix': 'quat.normalize(q, q)',
        'three.js': 'q.normalize()',
      },
      signFree: false,
      sides: {
        ours: {
          kernel: () => {
            for (let i = 0; i < N; i++) normalizeUnchecked(ro[i]!, ro[i]!);
            fold(ro[k]!.x);
          },
          result: (i) => qOurs(ro[i]!),
        },
        'gl-matrix': {
          kernel: () => {
            for (let i = 0; i < N; i++) glQuat.normalize(rg[i]!, rg[i]!);
            fold(rg[k]![0]!);
          },
          result: (i) => qGl(rg[i]!),
        },
        'three.js': {
          kernel: () => {
            for (let i = 0; i < N; i++) lh[i]!.normalize();
            fold(lh[k]!.x);
          },
          result: (i) => qThree(lh[i]!),
        },
      },
    };
  };

  return [
    multiplyOp(false),
    multiplyOp(true),
    rotateOp(false),
    rotateOp(true),
    slerpOp(),
    fromMatrixOp(false),
    fromMatrixOp(true),
    toMatrixOp(),
    normalizeOp(),
  ];
}
