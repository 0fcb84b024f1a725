// The arcball scene's words and numbers: readout rows, the note after each drag, and the sentence
// the live region reads out. Pure (format.ts only formats numbers); degrees only here, in the UI.
import { toAxisAngle } from '../../math/action';
import type { Quat } from '../../math/quaternion';
import { formatDegrees, formatNumber, formatQuat, formatVec3 } from '../../widgets/numbers';
import {
  FINE_BALL_STEP,
  KEY_BALL_STEP,
  ballStep,
  type ControllerId,
  type DragKind,
  type DragReadout,
  type Orientations,
} from './logic';

/** Each controller's name and its drag formula, as the readouts and titles show them. */
export const CONTROLLER_NAMES: Readonly<
  Record<ControllerId, { name: string; formula: string; turns: string }>
> = {
  follow: { name: 'Follows the cursor', formula: 'q = √(−q_v q_u)', turns: 'θ' },
  shoemake: { name: 'Shoemake’s arcball', formula: 'q = q_v q_u⁻¹', turns: '2θ' },
};

/**
 * The orientation as words: q_total (all drags so far composed with the start pose, scalar first),
 * and the turn it makes from the model's rest pose. Named q_total, not q: q is one drag's quaternion.
 */
export function describeOrientation(q: Quat): string {
  const { axis, rotationAngle } = toAxisAngle(q);
  const angle = formatDegrees(rotationAngle);
  const about = rotationAngle < 1e-9 ? '' : ` about ${formatVec3(axis, 2)}`;
  return `q_total = ${formatQuat(q, 4)}, turned ${angle} from the rest pose${about}`;
}

/** One line per shown controller: its name and its orientation. */
export function orientationLines(o: Orientations, shown: readonly ControllerId[]): string[] {
  return shown.map((c) => `${CONTROLLER_NAMES[c].name}: ${describeOrientation(o[c])}.`);
}

/** The keyboard hint: an arrow is a drag of θ on the ball, and Shoemake's object turns 2θ. */
export const keyHint = (): string =>
  'Drag on a ball (mouse, touch or pen). Or focus the picture and press the arrow keys: each is a drag of ' +
  `${formatDegrees(KEY_BALL_STEP)} on the ball (Shift: ${formatDegrees(FINE_BALL_STEP)}), so Shoemake’s object turns ` +
  `${formatDegrees(2 * KEY_BALL_STEP, 0)} (${formatDegrees(2 * FINE_BALL_STEP, 0)}).`;

/** The note after one arrow press (Shift: the fine step). */
export const keyNote = (fine: boolean): string =>
  `Arrow key: a drag of θ = ${formatDegrees(ballStep(fine))} on the ball.`;

/** The note after a drag: what the drag did, in the terms of the slide's question "why is this useful?". */
export function dragNote(kind: DragKind, r: DragReadout, shown: readonly ControllerId[]): string {
  const both = shown.length === 2;
  const f = formatDegrees(r.turn.follow);
  const s = formatDegrees(r.turn.shoemake);
  const theta = formatDegrees(r.ball.shoemake);
  if (kind === 'tap')
    return 'No drag: the press and release were at the same point, so nothing turned.';
  if (kind === 'loop') {
    const parts = [];
    if (shown.includes('shoemake'))
      parts.push(`Shoemake’s object is back where it started (off by ${s})`);
    if (shown.includes('follow')) parts.push(`the follow-the-cursor object is left turned by ${f}`);
    return `Closed loop: ${parts.join('; ')}.${both ? '' : ' Show both objects to compare.'}`;
  }
  if (kind === 'full-turn' && shown.includes('shoemake')) {
    return `Across the ball: θ = ${theta}, so Shoemake’s object turned 2θ = ${s}, a full turn${both ? `, while the follow-the-cursor object turned ${f}` : ''}.`;
  }
  const turned = shown.map(
    (c) =>
      `${c === 'follow' ? 'follow-the-cursor' : 'Shoemake’s'} turned ${c === 'follow' ? f : s}`,
  );
  return `Last drag: θ = ${theta} on the ball; ${turned.join(', ')}.`;
}

/** The live-region sentence after a drag or key step: the note, then each object's orientation. */
export function announcement(
  note: string,
  o: Orientations,
  shown: readonly ControllerId[],
): string {
  return [note, ...orientationLines(o, shown)].filter((t) => t !== '').join(' ');
}

/** The speed-up as the readout shows it ("2.00×"), or a dash while there is nothing to divide. */
export const formatSpeedUp = (speedUp: number | undefined): string =>
  speedUp === undefined ? '—' : `${formatNumber(speedUp, 2)}×`;

/** The θ / "Object turned" table and the speed-up line, as text: the drag in progress, else the last drag. */
export interface DragTable {
  /** The table's caption: which drag the figures are from. */
  readonly caption: string;
  readonly cells: Readonly<Record<ControllerId, { ball: string; turn: string }>>;
  readonly speedUp: string;
  /** The figures shown (full precision), or undefined when the table shows dashes. */
  readonly readout: DragReadout | undefined;
}

/**
 * What the table shows: the live drag while dragging; after release the last drag's figures stay,
 * labelled "last drag", until the next press (which starts a new live drag) or Reset (which clears last).
 */
export function dragTable(
  live: DragReadout | undefined,
  last: DragReadout | undefined,
  shown: readonly ControllerId[],
): DragTable {
  const r = live ?? last;
  const cell = (c: ControllerId) => ({
    ball: r ? formatDegrees(r.ball[c]) : '—',
    turn: r ? formatDegrees(r.turn[c]) : '—',
  });
  const caption = live
    ? 'This drag (live)'
    : last
      ? 'Last drag (until the next press or Reset)'
      : 'No drag yet: press on a ball and drag';
  const ratio = shown.length === 2 && r ? formatSpeedUp(r.speedUp) : '—';
  return {
    caption,
    cells: { follow: cell('follow'), shoemake: cell('shoemake') },
    speedUp: `2θ speed-up, Shoemake ÷ follow${!live && last ? ' (last drag)' : ''}: ${ratio}`,
    readout: r,
  };
}

/** The note while a drag is in progress: θ on the ball and what each shown object has turned so far. */
export function draggingNote(r: DragReadout, shown: readonly ControllerId[]): string {
  const ball = shown.includes('shoemake') ? r.ball.shoemake : r.ball.follow;
  const turned = shown.map(
    (c) => `${c === 'follow' ? 'follow-the-cursor' : 'Shoemake’s'} ${formatDegrees(r.turn[c])}`,
  );
  return `Dragging: θ = ${formatDegrees(ball)} on the ball; turned so far: ${turned.join(', ')}. Release to see the result.`;
}
