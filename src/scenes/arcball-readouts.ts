// The arcball scene's words and numbers: readout rows, the note after each drag, and the sentence
// the live region reads out. Pure (format.ts only formats numbers); degrees only here, in the UI.
import { toAxisAngle } from '../math/action';
import type { Quat } from '../math/quaternion';
import { formatDegrees, formatNumber, formatQuat, formatVec3 } from '../render/format';
import type { ControllerId, DragKind, DragReadout, Orientations } from './arcball-logic';

/** Each controller's name and its drag formula, as the readouts and titles show them. */
export const CONTROLLER_NAMES: Readonly<Record<ControllerId, { name: string; formula: string; turns: string }>> = {
  follow: { name: 'Follows the cursor', formula: 'q = √(−q_v q_u)', turns: 'θ' },
  shoemake: { name: 'Shoemake’s arcball', formula: 'q = q_v q_u⁻¹', turns: '2θ' },
};

/** The orientation as words: quaternion, scalar first, and its turn angle and axis (from the model's rest pose). */
export function describeOrientation(q: Quat): string {
  const { axis, rotationAngle } = toAxisAngle(q);
  const angle = formatDegrees(rotationAngle);
  const about = rotationAngle < 1e-9 ? '' : ` about ${formatVec3(axis, 2)}`;
  return `q = ${formatQuat(q, 4)}, a turn of ${angle}${about}`;
}

/** One line per shown controller: its name and its orientation. */
export function orientationLines(o: Orientations, shown: readonly ControllerId[]): string[] {
  return shown.map((c) => `${CONTROLLER_NAMES[c].name}: ${describeOrientation(o[c])}.`);
}

/** The note after a drag: what the drag did, in the terms of the slide's question "why is this useful?". */
export function dragNote(kind: DragKind, r: DragReadout, shown: readonly ControllerId[]): string {
  const both = shown.length === 2;
  const f = formatDegrees(r.turn.follow);
  const s = formatDegrees(r.turn.shoemake);
  const theta = formatDegrees(r.ball.shoemake);
  if (kind === 'tap') return 'No drag: the press and release were at the same point, so nothing turned.';
  if (kind === 'loop') {
    const parts = [];
    if (shown.includes('shoemake')) parts.push(`Shoemake’s object is back where it started (off by ${s})`);
    if (shown.includes('follow')) parts.push(`the follow-the-cursor object is left turned by ${f}`);
    return `Closed loop: ${parts.join('; ')}.${both ? '' : ' Show both objects to compare.'}`;
  }
  if (kind === 'full-turn' && shown.includes('shoemake')) {
    return `Across the ball: θ = ${theta}, so Shoemake’s object turned 2θ = ${s}, a full turn${both ? `, while the follow-the-cursor object turned ${f}` : ''}.`;
  }
  const turned = shown.map((c) => `${c === 'follow' ? 'follow-the-cursor' : 'Shoemake’s'} turned ${c === 'follow' ? f : s}`);
  return `Last drag: θ = ${theta} on the ball; ${turned.join(', ')}.`;
}

/** The live-region sentence after a drag or key step: the note, then each object's orientation. */
export function announcement(note: string, o: Orientations, shown: readonly ControllerId[]): string {
  return [note, ...orientationLines(o, shown)].filter((t) => t !== '').join(' ');
}

/** The speed-up as the readout shows it ("2.00×"), or a dash while there is nothing to divide. */
export const formatSpeedUp = (speedUp: number | undefined): string => (speedUp === undefined ? '—' : `${formatNumber(speedUp, 2)}×`);
