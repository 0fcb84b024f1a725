// The drift experiment of the why-quaternions lab: compose many copies of one small rotation, as a
// quaternion and as a 3×3 matrix, in float32 or float64, with or without repairing after each step,
// and record |q| − 1 against the matrix's orthogonality error. Pure: no DOM.
import { fromAxisRotationAngle } from '../../math/action';
import { determinant, IDENTITY3, orthogonalityError, type Mat3 } from '../../math/mat3';
import { IDENTITY, type Quat } from '../../math/quaternion';
import { toRotationMatrix } from '../../math/rotation-matrix';
import * as V from '../../math/vec3';
import {
  arithmetic,
  gramSchmidt,
  matMultiply,
  quatMultiply,
  quatNormalize,
  type Precision,
} from './logic';

/** What to run. */
export interface DriftSettings {
  readonly precision: Precision;
  /** Renormalize q (one square root) and Gram–Schmidt M after every step. */
  readonly renormalize: boolean;
  /** How many small rotations to compose. */
  readonly steps: number;
  /** The turn of each small rotation, radians. */
  readonly stepAngle: number;
}

/** The axis of the small rotation: a slanted one, so every entry of M takes part. */
export const DRIFT_AXIS = V.normalize(V.vec3(1, 2, 3));

/** One recorded sample: after `step` compositions. */
export interface DriftSample {
  readonly step: number;
  /** |q| − 1, measured in float64 from the stored components. */
  readonly quatError: number;
  /** max |MᵀM − I|, measured in float64 from the stored entries. */
  readonly matrixError: number;
  /** det M (1 for a rotation). */
  readonly determinant: number;
}

/** The whole run: the samples, and the final q and M. */
export interface DriftRun {
  readonly settings: DriftSettings;
  readonly samples: readonly DriftSample[];
  readonly q: Quat;
  readonly m: Mat3;
}

/** The quaternion's length in float64, minus 1 (its drift). */
export const quatDrift = (q: Quat): number => Math.hypot(q.w, q.x, q.y, q.z) - 1;

const roundQuat = (r: (a: number) => number, q: Quat): Quat => ({
  w: r(q.w),
  x: r(q.x),
  y: r(q.y),
  z: r(q.z),
});
const roundMat = (r: (a: number) => number, m: Mat3): Mat3 => m.map(r) as unknown as Mat3;

/**
 * Composes `steps` copies of the small rotation (q ← s q and M ← S M), stored in the chosen precision,
 * and records about `samples` evenly spaced samples (always the first and the last). Throws
 * RangeError for a negative or non-integer number of steps.
 */
export function runDrift(settings: DriftSettings, samples = 200): DriftRun {
  const { steps, precision, renormalize, stepAngle } = settings;
  if (!Number.isInteger(steps) || steps < 0)
    throw new RangeError(`runDrift: steps must be a whole number ≥ 0, got ${steps}`);
  const A = arithmetic(precision);
  const s = roundQuat(A.round, fromAxisRotationAngle(DRIFT_AXIS, stepAngle));
  const S = roundMat(A.round, toRotationMatrix(fromAxisRotationAngle(DRIFT_AXIS, stepAngle)));
  let q: Quat = IDENTITY;
  let m: Mat3 = IDENTITY3;
  const every = Math.max(1, Math.ceil(steps / Math.max(1, samples)));
  const out: DriftSample[] = [];
  const record = (step: number) =>
    out.push({
      step,
      quatError: quatDrift(q),
      matrixError: orthogonalityError(m),
      determinant: determinant(m),
    });
  record(0);
  for (let i = 1; i <= steps; i++) {
    q = quatMultiply(A, s, q);
    m = matMultiply(A, S, m);
    if (renormalize) {
      q = quatNormalize(A, q);
      m = gramSchmidt(A, m);
    }
    if (i % every === 0 || i === steps) record(i);
  }
  return { settings, samples: out, q, m };
}

/** The sample nearest to `step` (for the plot's cursor). */
export function sampleAt(run: DriftRun, step: number): DriftSample {
  let best = run.samples[0]!;
  for (const s of run.samples) if (Math.abs(s.step - step) < Math.abs(best.step - step)) best = s;
  return best;
}

/** The log-scale plot's floor: smaller errors (and exact zeros) are drawn on it. */
export const LOG_FLOOR = 1e-17;

/** log10 of |e|, never below the floor (so an exact 0 has a place on a log axis). */
export const logError = (e: number): number => Math.log10(Math.max(Math.abs(e), LOG_FLOOR));

/** SVG path data of one error series on a log axis from 10^lo (bottom) to 10^hi (top). */
export function logSeriesPath(
  points: readonly { step: number; value: number }[],
  box: { left: number; top: number; width: number; height: number },
  maxStep: number,
  lo: number,
  hi: number,
): string {
  return points
    .map((p, i) => {
      const x = box.left + (maxStep > 0 ? p.step / maxStep : 0) * box.width;
      const frac = Math.min(1, Math.max(0, (logError(p.value) - lo) / (hi - lo)));
      const y = box.top + box.height * (1 - frac);
      return `${i === 0 ? 'M' : 'L'}${x.toFixed(1)} ${y.toFixed(1)}`;
    })
    .join(' ');
}
