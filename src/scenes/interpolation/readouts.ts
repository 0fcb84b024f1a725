// The interpolation scene's readouts in words: the two keyframes and the whole turn, the step r,
// the chosen method's pose at t, and how evenly it spaces the n steps. Numbers come from
// interpolation-logic.ts and src/math; this file only words them.
import { dot } from '../../math/quaternion';
import { formatDegrees, formatNumber, formatQuat } from '../../widgets/numbers';
import { poseAt, signedEnd, stepTurns, steps, type Arc, type Keys, type Method } from './logic';

/** The four readout lines ("Spherical Interpolation", "Exponential Solution", "Interpolation Hack"). */
export interface InterpolationReadouts {
  readonly keys: string;
  readonly step: string;
  readonly pose: string;
  readonly spacing: string;
}

/** Words the state: `label` names the method ("slerp", "nlerp", …); n steps, time t. */
export function interpolationReadouts(
  keys: Keys,
  arc: Arc,
  n: number,
  t: number,
  method: Method,
  label: string,
): InterpolationReadouts {
  const st = steps(keys, arc, n);
  const q1 = signedEnd(keys, arc);
  const pose = poseAt(method, keys, arc, t);
  const at = `${label} at t = ${formatNumber(t, 2)}: `;
  const turns = method === 'matrix' ? [] : stepTurns(method, keys, arc, n);
  return {
    keys: `q₀ = ${formatQuat(keys.start)}, q₁ = ${formatQuat(q1)} (q₀·q₁ = ${formatNumber(dot(keys.start, q1), 3)}); the whole turn q₁q₀⁻¹ has θ = ${formatDegrees(st.halfAngle)}, so it turns by 2θ = ${formatDegrees(2 * st.halfAngle)}.`,
    step: `r = (cos θ/n, v sin θ/n) = ${formatQuat(st.r)}: each of the ${n} steps turns by 2θ/n = ${formatDegrees(st.stepRotation)}.`,
    pose:
      (pose.q ? `${at}q = ${formatQuat(pose.q)}; ` : at) +
      `det M = ${formatNumber(pose.determinant, 3)}, orthogonality error max|MᵀM − I| = ${formatNumber(pose.orthogonality, 3)}` +
      (pose.undefinedHere
        ? ' (nlerp is undefined here: the chord from q₀ to −q₀ passes through 0; the start pose is shown)'
        : ''),
    spacing:
      method === 'matrix'
        ? 'The matrix lerp is not a rotation between the ends, so it has no turn per step: its dots fall inside the sphere.'
        : `${label} from t = k/n to (k+1)/n turns between ${formatDegrees(Math.min(...turns))} and ${formatDegrees(Math.max(...turns))}; the n steps r: all ${formatDegrees(st.stepRotation)}.`,
  };
}
