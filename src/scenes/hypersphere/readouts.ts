// The hypersphere scene's readouts: the pole and the map, q and −q with their projected points (or
// "off the map"), the turn so far, the slerp's ends, and a note on what the path does. The wording
// is pure (hypersphereWords); buildReadouts puts it on screen and on the frame's data attributes.
import type { Pole } from '../../math/hypersphere';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import type { SceneView } from '../../host/scene-types';
import { liveNote, readout } from '../../widgets/controls';
import { formatNumber, formatQuat, formatVec3 } from '../../widgets/numbers';
import { endSign, turnedDegrees, type PathState } from '../shared/path-state';
import { AXES } from '../shared/path-state';
import { BACK, MAP_RADIUS, distance4, type MapPoint, type S3Figure } from './logic';

/** The hypersphere scene's state: the shared path, the pole, and where the latest drag began. */
export interface HypersphereState extends PathState {
  readonly pole: Pole;
  /** The path's end when the latest drag on the picture began (undefined before any). */
  readonly dragFrom: Quat | undefined;
  /** True once the latest drag has left its start by more than AWAY. */
  readonly dragAway: boolean;
}

/** "−1" or "+1" as the readouts write a pole. */
export const poleName = (pole: Pole): string => (pole === -1 ? '−1' : '+1');

/** Where a drag stands: 'closed' when it left its start and came back within BACK, else 'open'. */
export function loopState(s: HypersphereState, end: Quat): 'closed' | 'open' | 'none' {
  if (s.mode !== 'drag' || !s.dragFrom) return 'none';
  return s.dragAway && distance4(end, s.dragFrom) < BACK ? 'closed' : 'open';
}

/** The readouts' lines and the note, in words. */
export interface HypersphereWords {
  readonly pole: string;
  readonly q: string;
  readonly minusQ: string;
  readonly turn: string;
  readonly note: string;
}

const where = (name: string, q: Quat, at: MapPoint): string =>
  at.onMap
    ? `${name} = ${formatQuat(q)}  →  p = ${formatVec3(at.p)}`
    : `${name} = ${formatQuat(q)}: ${name} is near the pole: off the map (|p| > ${MAP_RADIUS})`;

const AXIS_WORDS = { x: 'x', y: 'y', z: 'z', diagonal: 'the diagonal (1, 1, 1)' } as const;

/** Words the state and its figure ("Spherical Interpolation"). */
export function hypersphereWords(s: HypersphereState, f: S3Figure): HypersphereWords {
  const centre = s.pole === -1 ? '1' : '−1';
  const far = s.pole === -1 ? '−1' : '1';
  const formula = s.pole === -1 ? 'v/(1 + w)' : 'v/(1 − w)';
  const sign = endSign(s);
  const turned = `turned so far: ${formatNumber(turnedDegrees(s), 1)}°`;
  const back =
    turnedDegrees(s) < 1e-9
      ? ''
      : sign === '+1'
        ? '; the path is at 1 again: home on S³ too'
        : sign === '−1'
          ? '; the path is at −1: the object is back, but on S³ this is the other point, −1'
          : '';
  let note: string;
  if (s.mode === 'turn') {
    const axis = AXES[s.axis];
    const at = endSign(s);
    const where =
      s.degrees > 0 && at === '−1' && s.pole === -1
        ? ' At 360° q has run off the map to −1, the point at infinity: the red −q at the centre is the other quaternion of the same rotation, not q come home. Turn on: q comes back in from the other side and reaches 1 again at 720°.'
        : s.degrees > 0 && at === '+1'
          ? ' At 720° q is back at 1: out along the line, through infinity (−1) and back in from the other side, a closed loop.'
          : '';
    note =
      `Turns about ${AXIS_WORDS[s.axis]} run on the great circle through 1 and −1: ` +
      `a line through the centre along ${formatVec3(axis, 2)}.${where}`;
  } else if (s.mode === 'slerp') {
    const d = Q.dot(s.from, s.to);
    const other = s.way === 'short' ? 'long' : 'short';
    const endsAt = (to: boolean) => (to ? 'q₁' : '−q₁');
    const taken = f.ends?.endIsTo ?? true;
    note =
      Math.abs(d) > 1 - 1e-9
        ? `q₁ = ${d > 0 ? 'q₀' : '−q₀'}: the same rotation as q₀. The short way is no path at all; the long way ` +
          'goes half round S³ to the opposite point, and any half great circle from q₀ gets there: slerp turns about q₀’s own axis, a full 360° turn of the object.'
        : `Slerp from q₀ (q₀·q₁ = ${formatNumber(d, 3)}), the ${s.way} way to ${endsAt(taken)} (strong orange); ` +
          `the ${other} way to ${endsAt(!taken)} is faint. q₁ and −q₁ are one rotation, opposite points of S³: ` +
          `the two ways make half of one great circle, from one through q₀ to the other.`;
  } else {
    const loop = loopState(s, f.q);
    const gap = s.dragFrom ? distance4(f.q, s.dragFrom) : 0;
    note =
      loop === 'closed'
        ? `The path has come back to its start: this drag ends where it began (|q − q_start| = ${gap.toExponential(1)}). A closed loop of the cursor closes the path.`
        : loop === 'open' && s.dragAway
          ? `This drag is ${formatNumber(gap, 3)} from where it began (in R⁴): bring the cursor back to its start and the path closes.`
          : 'Each drag on the picture is an arcball drag; its path is drawn in crimson. Drag a closed loop: the path closes.';
  }
  return {
    pole: `Seen from the pole ${poleName(s.pole)}: p = ${formula}. ${centre} is the centre, ${far} is at infinity; the map is cut at |p| = ${MAP_RADIUS}.`,
    q: where('q', f.q, f.qAt),
    minusQ: where('−q', f.minusQ, f.minusQAt),
    turn:
      (s.mode === 'slerp' ? `q₀ = ${formatQuat(s.from)}, q₁ = ${formatQuat(s.to)}; ` : '') +
      turned +
      back,
    note,
  };
}

/**
 * Builds the readouts into `parent` (the map's formula into `more`, the fold beside the pole's
 * choice); `show` fills them and the frame's data attributes.
 */
export function buildReadouts(
  view: SceneView,
  parent: HTMLElement,
  more: HTMLElement = parent,
): { show(s: HypersphereState, f: S3Figure): void } {
  const note = liveNote(view, parent);
  const lines = {
    q: readout(view, parent),
    minusQ: readout(view, parent),
    turn: readout(view, parent),
    pole: readout(view, more),
  };
  let lastNote = '';
  return {
    show(s, f) {
      const words = hypersphereWords(s, f);
      for (const key of ['q', 'minusQ', 'turn', 'pole'] as const)
        lines[key].textContent = words[key];
      if (words.note !== lastNote) note.textContent = lastNote = words.note;
      const data = view.frame.dataset;
      const text = (q: Quat) => [q.w, q.x, q.y, q.z].join(',');
      data.pole = String(s.pole);
      data.mode = s.mode;
      data.q = text(f.q);
      data.minusQ = text(f.minusQ);
      data.qOnMap = String(f.qAt.onMap);
      data.minusQOnMap = String(f.minusQAt.onMap);
      data.loop = loopState(s, f.q);
      data.turned = String(turnedDegrees(s));
    },
  };
}
