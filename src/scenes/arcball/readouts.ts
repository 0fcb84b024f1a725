// The arcball scene's readouts, in one place: the words and numbers (readout rows, the θ / "Object
// turned" table, the note after each drag, the sentence the live region reads out), as pure functions,
// and the DOM they are shown in (buildReadouts). Degrees only here, in the UI.
import { toAxisAngle } from '../../math/action';
import * as Q from '../../math/quaternion';
import * as V from '../../math/vec3';
import type { Quat } from '../../math/quaternion';
import { liveNote, readout, type SceneHintText } from '../../widgets/controls';
import {
  degToRad,
  formatDegrees,
  formatNumber,
  formatQuat,
  formatVec3,
} from '../../widgets/numbers';
import type { SceneView } from '../../host/scene-types';
import { mappingOf, type Pane } from './layout';
import {
  CONTROLLERS,
  FINE_BALL_STEP,
  KEY_BALL_STEP,
  START_ORIENTATION,
  ballStep,
  dragReadout,
  shownControllers,
  type ControllerId,
  type DragKind,
  type DragReadout,
  type DragSession,
  type Orientations,
  type ShowMode,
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
 * and the turn it makes from the model's rest pose (the start pose, before any drag, says it is one).
 * Named q_total, not q: q is one drag's quaternion.
 * Where q_total's own angle passes 180° (w < 0), the line says both angles and why they differ: q and
 * −q are the same rotation (the double cover), and the rotation's angle is the smaller one, 360° minus
 * q_total's, about the opposite axis. (Not "2θ": θ in this scene is the angle on the ball.)
 */
export function describeOrientation(q: Quat): string {
  const { axis, rotationAngle } = toAxisAngle(q);
  const shown = `q_total = ${formatQuat(q, 4)}`;
  // Before any drag (and after Reset) the objects are not at rest: say why they are turned.
  if (Q.equals(q, START_ORIENTATION))
    return `${shown}, the start pose: turned ${formatDegrees(rotationAngle)} from the rest pose about ${formatVec3(axis, 2)}, so that three faces show`;
  if (rotationAngle < 1e-9) return `${shown}, turned ${formatDegrees(0)} from the rest pose`;
  if (rotationAngle <= Math.PI)
    return `${shown}, turned ${formatDegrees(rotationAngle)} from the rest pose about ${formatVec3(axis, 2)}`;
  const own = formatDegrees(rotationAngle);
  const turn = formatDegrees(2 * Math.PI - rotationAngle);
  return (
    `${shown}, turned ${turn} from the rest pose about ${formatVec3(V.scale(axis, -1), 2)}.` +
    ` q_total’s own angle is ${own} about ${formatVec3(axis, 2)}, past 180°. −q_total is the same rotation` +
    ` (q and −q always are: the double cover), and the rotation’s angle is the smaller one, 360° − ${own} = ${turn}`
  );
}

/** One line per shown controller: its name and its orientation. */
export function orientationLines(o: Orientations, shown: readonly ControllerId[]): string[] {
  return shown.map((c) => `${CONTROLLER_NAMES[c].name}: ${describeOrientation(o[c])}.`);
}

/** The picture's hint: drag on a ball; an arrow key is a drag of θ on the ball, and Shoemake's object turns 2θ. */
export const keyHint = (): SceneHintText => ({
  drag: 'Drag on a ball (mouse, touch or pen).',
  keys:
    'Or focus the picture and press the arrow keys: each is a drag of ' +
    `${formatDegrees(KEY_BALL_STEP)} on the ball (Shift: ${formatDegrees(FINE_BALL_STEP)}), so Shoemake’s object turns ` +
    `${formatDegrees(2 * KEY_BALL_STEP, 0)} (${formatDegrees(2 * FINE_BALL_STEP, 0)}).`,
});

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

/** A follow turn this far from θ (0.05°, a readout's last digit) is a curved path's, not rounding. */
const CURVED_TOLERANCE = degToRad(0.05);

/** Under the follow-the-cursor row after a curved drag: why its turn differs from θ on the ball. */
export const CURVED_NOTE =
  'Not θ, and not an error: this version is applied step by step along your curved drag, and its steps add up to a different angle.';

/** The θ / "Object turned" table and the speed-up line, as text: the drag in progress, else the last drag. */
export interface DragTable {
  /** The table's caption: which drag the figures are from. */
  readonly caption: string;
  /** Per controller: θ on the ball, the object's turn, and a note under its row ('' for none). */
  readonly cells: Readonly<Record<ControllerId, { ball: string; turn: string; turnNote: string }>>;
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
  // Why a curved drag gives 1.97×, not 2×: the follow version turns step by step, and its steps
  // do not add up to the end points' θ; Shoemake's steps q_v q_u⁻¹ telescope to exactly 2θ.
  const curved =
    r !== undefined &&
    shown.includes('follow') &&
    Math.abs(r.turn.follow - r.ball.follow) > CURVED_TOLERANCE;
  // The row says so too, in plain words, where the reader compares its two figures (175.1° on the
  // ball, 179.5° turned), so that the difference does not read as a fault.
  const cell = (c: ControllerId) => ({
    ball: r ? formatDegrees(r.ball[c]) : '—',
    turn: r ? formatDegrees(r.turn[c]) : '—',
    turnNote: c === 'follow' && curved ? CURVED_NOTE : '',
  });
  const caption = live
    ? 'This drag (live)'
    : last
      ? 'Last drag (until the next press or Reset)'
      : 'No drag yet: press on a ball and drag';
  const ratio = shown.length === 2 && r ? formatSpeedUp(r.speedUp) : '—';
  const why = curved
    ? ' (the follow-the-cursor object turns step by step, and on a curved path its steps do not add up to θ; Shoemake’s steps q_v q_u⁻¹ telescope, so its object turns exactly 2θ)'
    : '';
  return {
    caption,
    cells: { follow: cell('follow'), shoemake: cell('shoemake') },
    speedUp: `2θ speed-up, Shoemake ÷ follow${!live && last ? ' (last drag)' : ''}: ${ratio}${why}`,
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

/** The mapping line: the cursor in the pane, (x′, y′), and the point on the ball; a hint when idle. */
export function mappingText(cursor: { pane: Pane; x: number; y: number } | undefined): string {
  if (!cursor) return 'Mapping: press on a ball to see the cursor lifted onto it, (x′, y′, z).';
  const { pane, x, y } = cursor;
  const m = mappingOf(pane, x, y);
  const at = `cursor (${formatNumber(x - (pane.cx - pane.r), 0)}, ${formatNumber(y - (pane.cy - pane.r), 0)}) px`;
  return `${at} → (x′, y′) = (${formatNumber(m.xPrime)}, ${formatNumber(m.yPrime)})${m.outside ? ', outside: pushed onto the rim' : ''} → on the ball ${formatVec3(m.ball)}`;
}

/** The composition line: during a drag, q_total = q_drag q_start for controller `c`. */
export function compositionText(drag: DragSession | undefined, c: ControllerId): string {
  if (!drag) return 'Each drag composes: q_total = q_drag q_start.';
  const d = drag.controllers[c];
  const q = Q.multiply(d.current, Q.conjugate(d.start));
  return `${CONTROLLER_NAMES[c].name}: q_total = q_drag q_start = ${formatQuat(q, 3)} · ${formatQuat(d.start, 3)}`;
}

/** What the readouts show: the scene's state (mount.ts). */
export interface ReadoutState {
  readonly orientations: Orientations;
  readonly mode: ShowMode;
  readonly drag: DragSession | undefined;
  /** The pane the drag started in and the cursor (picture pixels), while dragging. */
  readonly cursor: { pane: Pane; x: number; y: number } | undefined;
  readonly lastDrag: DragReadout | undefined;
  readonly note: string;
}

/** The readouts in the panel: `show` fills them from the state, `announce` speaks a note. */
export interface ArcballReadouts {
  show(s: ReadoutState): void;
  /** Puts the note and each shown object's orientation into the live region. */
  announce(note: string, s: ReadoutState): void;
}

const full = (q: Quat) => [q.w, q.x, q.y, q.z].map(String).join(' ');

/**
 * Builds the readouts ("Arcball Version"): the θ / "Object turned" table and the note into
 * view.controls, at the picture; the mapping, the speed-up, the composition, the orientations and
 * the things to try into `more`; and the live region. `show` also sets the frame's data attributes
 * (qFollow, qShoemake, dragging, turnFollow, turnShoemake).
 */
export function buildReadouts(view: SceneView, more: HTMLElement): ArcballReadouts {
  const doc = view.frame.ownerDocument;
  const table = doc.createElement('table');
  table.className = 'arcball-table';
  table.innerHTML =
    '<thead><tr><th scope="col">Controller</th><th scope="col">θ on the ball</th><th scope="col">Object turned</th></tr></thead>';
  const caption = table.createCaption();
  caption.className = 'arcball-caption';
  const body = doc.createElement('tbody');
  table.append(body);
  const rows = {} as Record<
    ControllerId,
    {
      row: HTMLTableRowElement;
      ball: HTMLElement;
      turn: HTMLElement;
      noteRow: HTMLTableRowElement;
      note: HTMLElement;
    }
  >;
  for (const c of CONTROLLERS) {
    const row = doc.createElement('tr');
    row.dataset.controller = c;
    const name = doc.createElement('th');
    name.scope = 'row';
    name.textContent = `${CONTROLLER_NAMES[c].name} (${CONTROLLER_NAMES[c].turns})`;
    const ball = doc.createElement('td');
    const turn = doc.createElement('td');
    row.append(name, ball, turn);
    // The row's note, on a line of its own just under it and as wide as the table (a phone's
    // column would be too narrow for a sentence): hidden while there is nothing to say.
    const noteRow = doc.createElement('tr');
    noteRow.className = 'arcball-note-row';
    noteRow.dataset.noteFor = c;
    const note = doc.createElement('td');
    note.className = 'arcball-turn-note';
    note.colSpan = 3;
    noteRow.append(note);
    body.append(row, noteRow);
    rows[c] = { row, ball, turn, noteRow, note };
  }
  view.controls.append(table);
  const note = readout(view, view.controls, 'scene-note arcball-note');
  const speedUp = readout(view, more, 'scene-readout arcball-speedup');
  const mapping = readout(view, more, 'scene-readout arcball-mapping');
  const composition = readout(view, more, 'scene-readout arcball-composition');
  const orientation = readout(view, more, 'scene-readout arcball-orientation');

  const tries = doc.createElement('ul');
  tries.className = 'arcball-tries scene-study';
  tries.innerHTML =
    '<li><strong>A full turn:</strong> drag from the left edge of a ball straight through its centre to the right edge.</li>' +
    '<li><strong>A loop:</strong> drag round a closed loop and let go where you pressed.</li>' +
    '<li><strong>Composition:</strong> several drags in a row; each is q_total = q_drag q_start.</li>';
  const triesTitle = doc.createElement('p');
  triesTitle.className = 'arcball-tries-title scene-study';
  triesTitle.textContent = 'Why is the double angle useful? Try:';
  more.append(triesTitle, tries);

  const live = liveNote(view, view.controls);
  live.classList.add('arcball-live', 'visually-hidden');
  return {
    show(s) {
      const shown = shownControllers(s.mode);
      const data = view.frame.dataset;
      data.qFollow = full(s.orientations.follow);
      data.qShoemake = full(s.orientations.shoemake);
      data.dragging = String(s.drag !== undefined);
      const now = s.drag ? dragReadout(s.drag) : undefined;
      const t = dragTable(now, s.lastDrag, shown);
      caption.textContent = t.caption;
      for (const c of CONTROLLERS) {
        rows[c].row.hidden = !shown.includes(c);
        rows[c].ball.textContent = t.cells[c].ball;
        rows[c].turn.textContent = t.cells[c].turn;
        rows[c].note.textContent = t.cells[c].turnNote;
        rows[c].noteRow.hidden = rows[c].row.hidden || t.cells[c].turnNote === '';
        data[`turn${c === 'follow' ? 'Follow' : 'Shoemake'}`] = t.readout
          ? String(t.readout.turn[c])
          : '';
      }
      speedUp.textContent = t.speedUp;
      mapping.textContent = mappingText(s.drag ? s.cursor : undefined);
      composition.textContent = compositionText(
        s.drag,
        shown.includes('shoemake') ? 'shoemake' : 'follow',
      );
      orientation.textContent = orientationLines(s.orientations, shown).join('\n');
      note.textContent = now ? draggingNote(now, shown) : s.note;
    },
    announce(text, s) {
      live.textContent = announcement(text, s.orientations, shownControllers(s.mode));
    },
  };
}
