// The interpolation scene's readouts: in words, the two keyframes and the whole turn, the step r,
// the chosen method's pose at t, how evenly it spaces the n steps and what the method does; the speed
// plot; and the frame's data attributes. Numbers come from logic.ts and src/math; this file words them.
import { dot } from '../../math/quaternion';
import { caption, group, liveNote, readout } from '../../widgets/controls';
import { formatDegrees, formatNumber, formatQuat, orderedParts } from '../../widgets/numbers';
import type { SceneView } from '../../host/scene-types';
import {
  EULER_ORDER,
  poseAt,
  signedEnd,
  speeds,
  stepTurns,
  steps,
  type Arc,
  type Keys,
  type Method,
} from './logic';
import { createInterpolationPlot } from './plot';

/** The methods with their names in the Method select (the name before " (" is the method's label). */
export const METHODS = [
  ['slerp', 'slerp (the same path as the n steps)'],
  ['nlerp', 'nlerp (normalized lerp of q)'],
  ['matrix', 'lerp of the matrix entries'],
  ['euler', `lerp of Euler angles (${EULER_ORDER[0]}, ${EULER_ORDER[1]}, ${EULER_ORDER[2]})`],
] as const;

/** A method's label in the readouts: its name in the Method select, before " (" ("slerp", "nlerp", …). */
export const methodLabel = (method: Method): string =>
  METHODS.find(([m]) => m === method)![1].split(' (')[0]!;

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
    step: `r = ${orderedParts('cos θ/n', 'v sin θ/n')} = ${formatQuat(st.r)}: each of the ${n} steps turns by 2θ/n = ${formatDegrees(st.stepRotation)}.`,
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

/** What the chosen method does, in one sentence (the live note). */
export function methodNote(method: Method, keys: Keys, arc: Arc): string {
  switch (method) {
    case 'slerp':
      return 'Slerp passes through every ghost copy: the n equal steps lie on its great circle.';
    case 'nlerp':
      return 'nlerp stays on the great circle but its dots bunch at the ends: it moves faster in the middle (see the speed plot).';
    case 'matrix':
      return (
        `Halfway, the lerped matrix is not a rotation: det M = ${formatNumber(poseAt('matrix', keys, arc, 0.5).determinant, 3)} ` +
        'and the aeroplane shrinks and shears. It ignores the sign of q₁, so it has no long way.'
      );
    case 'euler':
      return 'The Euler-angle path wanders off the great circle (orange against blue), and it ignores the sign of q₁.';
  }
}

/** What the readouts show. */
export interface ReadoutState {
  readonly keys: Keys;
  readonly arc: Arc;
  readonly n: number;
  readonly t: number;
  readonly method: Method;
}

/**
 * Builds the readouts: the step and the pose at t into view.controls, by the picture; the keyframes,
 * the spacing, the speed plot and the live note into `more` (the fold). `show` fills them and the
 * frame's data attributes (ghosts, method, arc, stepRotation, determinant).
 */
export function buildReadouts(view: SceneView, more: HTMLElement): { show(s: ReadoutState): void } {
  const [step, pose] = [0, 1].map(() => readout(view, view.controls));
  const [keys, spacing] = [0, 1].map(() => readout(view, more));
  const lines = [keys!, step!, pose!, spacing!];
  const plot = createInterpolationPlot(view, group(view, more, 'Speed along the way'));
  const note = liveNote(view, more);
  // On the picture, where the eye is: the whole turn 2θ and the n steps it is cut into.
  const turn = caption(view, '', 'left');
  const [turnFull, turnShort] = [...turn.children] as HTMLElement[];
  let plotted: { keys: Keys; arc: Arc } | undefined;
  let lastNote = '';
  return {
    show(s) {
      const words = interpolationReadouts(s.keys, s.arc, s.n, s.t, s.method, methodLabel(s.method));
      [words.keys, words.step, words.pose, words.spacing].forEach(
        (text, i) => (lines[i]!.textContent = text),
      );
      if (plotted?.keys !== s.keys || plotted.arc !== s.arc) {
        plot.draw(speeds(s.keys, s.arc));
        plotted = { keys: s.keys, arc: s.arc };
      }
      plot.cursor(s.t);
      const st = steps(s.keys, s.arc, s.n);
      const whole = `2θ = ${formatDegrees(2 * st.halfAngle)}`;
      turnFull!.textContent = `${whole}, in ${s.n} step${s.n === 1 ? '' : 's'} of ${formatDegrees(st.stepRotation)}`;
      turnShort!.textContent = `${whole}, n = ${s.n}`;
      const message = methodNote(s.method, s.keys, s.arc);
      if (message !== lastNote) note.textContent = lastNote = message;
      const data = view.frame.dataset;
      data.ghosts = String(s.n);
      data.method = s.method;
      data.arc = s.arc;
      data.stepRotation = String(st.stepRotation);
      data.determinant = String(poseAt(s.method, s.keys, s.arc, s.t).determinant);
    },
  };
}
