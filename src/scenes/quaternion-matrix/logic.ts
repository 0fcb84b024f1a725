// The quaternion-matrix scene's numbers ("Quaternion to Matrix" … "Rot. Matrix to Quaternion"): L(q),
// R(q⁻¹) and their product, what each entry's formula is, the two recoveries of q from the matrix
// (the corrected trace formula, ERRATA #6, and the robust method), and the error of each as the
// rotation nears 180° (w → 0). Pure: no DOM, no three.js.
import { toAxisAngle } from '../../math/action';
import { IllConditionedError } from '../../math/errors';
import type { Mat3 } from '../../math/mat3';
import * as M4 from '../../math/mat4';
import type { Mat4 } from '../../math/mat4';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import {
  TRACE_FORMULA_MIN_W,
  fromRotationMatrix,
  fromRotationMatrixTrace,
  leftMatrix,
  rightInverseMatrix,
} from '../../math/rotation-matrix';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import { radToDeg } from '../../widgets/numbers';

/** Which of the three matrices. */
export type MatrixName = 'L' | 'R' | 'LR';

/** The three matrices of "Full Action": L(q), R(q⁻¹) and L(q) R(q⁻¹) (row-major 4×4). */
export function fullAction(q: Quat): Readonly<Record<MatrixName, Mat4>> {
  const L = leftMatrix(q);
  const R = rightInverseMatrix(q);
  return { L, R, LR: M4.multiply(L, R) };
}

/** The entries' formulas as on the slides (unit q), row-major. */
export const ENTRY_FORMULAS: Readonly<Record<MatrixName, readonly string[]>> = {
  L: ['w', '−z', 'y', 'x', 'z', 'w', '−x', 'y', '−y', 'x', 'w', 'z', '−x', '−y', '−z', 'w'],
  R: ['w', '−z', 'y', '−x', 'z', 'w', '−x', '−y', '−y', 'x', 'w', '−z', 'x', 'y', 'z', 'w'],
  LR: [
    '1 − 2(y² + z²)',
    '2(xy − wz)',
    '2(xz + wy)',
    '0',
    '2(xy + wz)',
    '1 − 2(x² + z²)',
    '2(yz − wx)',
    '0',
    '2(xz − wy)',
    '2(yz + wx)',
    '1 − 2(x² + y²)',
    '0',
    '0',
    '0',
    '0',
    '1',
  ],
};

/** The formula of entry `index` (0…15, row-major) evaluated at q, for unit q: same as the matrix. */
export function evaluateEntry(name: MatrixName, index: number, q: Quat): number {
  const { w, x, y, z } = q;
  const values: Record<MatrixName, readonly number[]> = {
    L: [w, -z, y, x, z, w, -x, y, -y, x, w, z, -x, -y, -z, w],
    R: [w, -z, y, -x, z, w, -x, -y, -y, x, w, -z, x, y, z, w],
    LR: [
      1 - 2 * (y * y + z * z),
      2 * (x * y - w * z),
      2 * (x * z + w * y),
      0,
      2 * (x * y + w * z),
      1 - 2 * (x * x + z * z),
      2 * (y * z - w * x),
      0,
      2 * (x * z - w * y),
      2 * (y * z + w * x),
      1 - 2 * (x * x + y * y),
      0,
      0,
      0,
      0,
      1,
    ],
  };
  return values[name][index]!;
}

/** The 3×3 rotation in the top-left corner of L(q) R(q⁻¹): the matrix both recoveries read. */
export function cornerOf(m: Mat4): Mat3 {
  return [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
}

/** A recovery's outcome: the quaternion, or the reason the method refused. */
export type Recovery = { ok: true; q: Quat } | { ok: false; message: string };

/** The corrected trace formula (ERRATA #6); IllConditionedError (w < 1e-6) becomes a message. */
export function traceRecovery(m: Mat3): Recovery {
  try {
    return { ok: true, q: fromRotationMatrixTrace(m) };
  } catch (e) {
    if (e instanceof IllConditionedError) {
      return {
        ok: false,
        message: 'refused: w < 10⁻⁶, and it would divide by 4w ≈ 0 (rotation too near 180°)',
      };
    }
    throw e;
  }
}

/** The robust method (largest of 4w², 4x², 4y², 4z² first): always succeeds for a rotation. */
export const robustRecovery = (m: Mat3): Recovery => ({ ok: true, q: fromRotationMatrix(m) });

/** The distance from a to b up to sign, max over components: min(|a − b|∞, |a + b|∞). */
export function errorUpToSign(a: Quat, b: Quat): number {
  const minus = Math.max(
    Math.abs(a.w - b.w),
    Math.abs(a.x - b.x),
    Math.abs(a.y - b.y),
    Math.abs(a.z - b.z),
  );
  const plus = Math.max(
    Math.abs(a.w + b.w),
    Math.abs(a.x + b.x),
    Math.abs(a.y + b.y),
    Math.abs(a.z + b.z),
  );
  return Math.min(minus, plus);
}

/** The closeness slider's range: w = 10^−k for k in [0, K_MAX]. */
export const K_MAX = 9;

/** The unit quaternion about `axis` with scalar part w = 10^−k: its rotation angle is 2 acos w → 180°. */
export function quatNear180(axis: Vec3, k: number): Quat {
  const w = 10 ** -Math.max(0, Math.min(K_MAX, k));
  const s = Math.sqrt(1 - w * w);
  const a = V.normalize(axis);
  return Q.quat(w, a.x * s, a.y * s, a.z * s);
}

/** Where a quaternion sits on the closeness slider: −log10 |w|, clamped to [0, K_MAX]. */
export function closenessOf(q: Quat): number {
  const w = Math.abs(q.w) / Q.length(q);
  return w <= 0 ? K_MAX : Math.max(0, Math.min(K_MAX, -Math.log10(w)));
}

/** The rotation axis of q, or a default axis for the identity (any axis is right there: ERRATA #3). */
export function axisOf(q: Quat): Vec3 {
  return Math.hypot(q.x, q.y, q.z) === 0 ? DEFAULT_AXIS : toAxisAngle(q).axis;
}

/** The axis used when q has none (the identity). */
export const DEFAULT_AXIS: Vec3 = V.normalize(V.vec3(1, 2, 2));

/** One plotted sample: k, and each method's error up to sign (undefined where the trace refused). */
export interface ErrorSample {
  readonly k: number;
  readonly trace: number | undefined;
  readonly robust: number;
}

/** The errors of both recoveries of q(k) from the corner of L(q) R(q⁻¹), for `samples` + 1 values of k. */
export function errorSeries(axis: Vec3, samples: number): ErrorSample[] {
  const out: ErrorSample[] = [];
  for (let i = 0; i <= samples; i++) {
    const k = (K_MAX * i) / samples;
    const q = quatNear180(axis, k);
    const m = cornerOf(fullAction(q).LR);
    const t = traceRecovery(m);
    const r = robustRecovery(m);
    out.push({
      k,
      trace: t.ok ? errorUpToSign(t.q, q) : undefined,
      robust: r.ok ? errorUpToSign(r.q, q) : Infinity,
    });
  }
  return out;
}

/** The plot's y range: log10 of the error from FLOOR (exact) to CEIL (the trace formula's error grows like 1e−16/w²). */
export const LOG_FLOOR = -17;
export const LOG_CEIL = -2;

/** log10 of an error, clamped into the plot (0 → the floor). */
export const plotLog = (err: number): number =>
  Math.max(LOG_FLOOR, Math.min(LOG_CEIL, Math.log10(Math.max(err, 1e-300))));

/** The plot box in SVG units. */
export interface Box {
  readonly left: number;
  readonly top: number;
  readonly width: number;
  readonly height: number;
}

/** SVG path data of one series; a refused sample breaks the line (pen lifted). */
export function errorPath(
  samples: readonly ErrorSample[],
  key: 'trace' | 'robust',
  box: Box,
): string {
  const parts: string[] = [];
  let pen = false;
  for (const s of samples) {
    const err = s[key];
    if (err === undefined) {
      pen = false;
      continue;
    }
    const x = box.left + (s.k / K_MAX) * box.width;
    const y = box.top + ((LOG_CEIL - plotLog(err)) / (LOG_CEIL - LOG_FLOOR)) * box.height;
    parts.push(`${pen ? 'L' : 'M'}${x.toFixed(1)} ${y.toFixed(1)}`);
    pen = true;
  }
  return parts.join(' ');
}

/** The k at which the trace formula starts refusing (w = TRACE_FORMULA_MIN_W = 10⁻⁶). */
export const REFUSE_K = -Math.log10(TRACE_FORMULA_MIN_W);

/** |w| for reading: two decimals from 0.01 up ("0.87"), else a power of ten ("1e−6", "5e−5"). */
export function formatW(w: number): string {
  const a = Math.abs(w);
  if (a >= 0.01) return a.toFixed(2);
  if (a === 0) return '0';
  return a.toExponential(0).replace('e-', 'e−');
}

/**
 * The closeness readout: "rotation angle 60.00° (w = 0.87)"; within 0.01° of 180° it says how far
 * from 180°, to two significant figures: "180° − 0.00011° (w = 1e−6)".
 */
export function closenessText(q: Quat): string {
  const short = radToDeg(2 * Math.atan2(Math.abs(q.w), Math.hypot(q.x, q.y, q.z)));
  const w = `w = ${formatW(q.w / Q.length(q))}`;
  if (short >= 0.01) return `rotation angle ${(180 - short).toFixed(2)}° (${w})`;
  const gap = Number(short.toPrecision(2)).toString().replace('e-', 'e−');
  return `rotation angle 180° − ${gap}° (${w})`;
}
