// The rotation-ball scene's readouts: q(t), its point θn̂ in the ball, the turn so far, the surface
// crossings, whether q is +1, −1 or neither, the shrinking loop; the live note saying why the loop
// can or cannot shrink; and the frame's data attributes for tests. Text only; numbers from logic.ts.
import type { SceneView } from '../../host/scene-types';
import { liveNote, readout } from '../../widgets/controls';
import {
  formatDegrees,
  formatNumber,
  formatQuat,
  formatVec3,
  radToDeg,
} from '../../widgets/numbers';
import { endSign, pathEnd, turnedDegrees } from '../shared/path-state';
import * as V from '../../math/vec3';
import { ballMessage, shrinkable, type BallPicture, type BallState } from './logic';

/** What each sign of the end says. */
const SIGN_TEXT = {
  '+1': 'q = +1: back at no turn, where the path started in S³',
  '−1': 'q = −1: the same rotation as +1, but not back at +1',
  neither: 'q is neither +1 nor −1: not back at no turn',
} as const;

/** The readouts and the note ("Uniqueness"): `show` writes a state and its picture into them. */
export interface BallReadouts {
  show(s: BallState, pic: BallPicture): void;
}

/**
 * Builds the note and the readouts in `parent`, q, its sign and θn̂ in `more` (the fold), and writes
 * the angle so far and the crossings into `onPicture` (a caption over the picture).
 */
export function ballReadouts(
  view: SceneView,
  parent: HTMLElement,
  more: HTMLElement,
  onPicture: HTMLElement,
): BallReadouts {
  const note = liveNote(view, parent);
  const counts = readout(view, parent, 'scene-readout scene-lines');
  const loop = readout(view, parent, 'scene-readout scene-lines');
  const quat = readout(view, more, 'scene-readout scene-lines');
  let lastMessage = '';
  return {
    show(s, pic) {
      const q = pathEnd(s);
      const r = pic.path.end;
      const theta = V.length(r);
      const sign = endSign(s);
      const turned = turnedDegrees(s);
      const crossings = pic.path.jumps.length;
      const answer = shrinkable(sign);
      const axis = theta > 1e-9 ? formatVec3(V.scale(r, 1 / theta)) : 'any (no turn)';
      quat.textContent =
        `turned so far: ${formatNumber(turned, 1)}°; ${SIGN_TEXT[sign ?? 'neither']}\n` +
        `q(t) = ${formatQuat(q, 4)}\n` +
        `θn̂ = ${formatVec3(r)} (θ in radians, so |θn̂| ≤ π)\n` +
        `θ = ${formatDegrees(theta)} about n̂ = ${axis}`;
      counts.textContent =
        `crosses the surface: ${crossings} (${crossings % 2 === 0 ? 'even' : 'odd'})\n` +
        `shrinkable to a point: ${answer}`;
      onPicture.textContent = `turned ${formatNumber(turned, 1)}° · crosses ${crossings}`;
      const k = pic.shown.jumps.length;
      loop.textContent = pic.shrinking
        ? `shrunk by u = ${formatNumber(s.u, 2)}: the shrinking loop crosses it ${k} time${k === 1 ? '' : 's'}` +
          ` and reaches θ = ${formatDegrees(pic.shown.reach)}` +
          (pic.shown.reach < 1e-9 ? ': a single point' : '') +
          (pic.turns === 1 ? `; its end is ${formatNumber(pic.endMoved, 1)}° from no turn` : '')
        : '';
      loop.hidden = !pic.shrinking; // the note says what to press first
      const message = ballMessage(s, pic, sign, turned);
      if (message !== lastMessage) note.textContent = lastMessage = message;
      note.classList.toggle('scene-note-alert', sign === '−1');

      const data = view.frame.dataset;
      data.crossings = String(crossings);
      data.shrinkable = answer === 'not a loop' ? 'not-a-loop' : String(answer === 'yes');
      data.endSign = sign ?? '';
      data.turnedDeg = formatNumber(turned, 3);
      data.shrinkU = formatNumber(s.u, 2);
      data.loopCrossings = String(k);
      data.loopReachDeg = formatNumber(radToDeg(pic.shown.reach), 3);
    },
  };
}
