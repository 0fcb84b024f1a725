// The arcball scene's words: the table through press → move → release (live figures while dragging,
// the last drag's figures kept, labelled, after release, dashes again only after the next press or
// Reset), the notes after a drag, why a curved drag is not 2×, and the orientation lines.
import { describe, expect, it } from 'vitest';
import { degToRad } from '../../../src/math/angles';
import { screenToBallInCircle } from '../../../src/math/arcball';
import * as Q from '../../../src/math/quaternion';
import * as V from '../../../src/math/vec3';
import type { Vec3 } from '../../../src/math/vec3';
import {
  START_ORIENTATION,
  START_ORIENTATIONS,
  beginDrag,
  dragReadout,
  moveDrag,
  type DragKind,
  type DragReadout,
  type Orientations,
} from '../../../src/scenes/arcball/logic';
import {
  announcement,
  describeOrientation,
  dragNote,
  dragTable,
  draggingNote,
  formatSpeedUp,
  keyHint,
  keyNote,
} from '../../../src/scenes/arcball/readouts';
import { expectClose } from '../../support/close';

/** Both objects at the identity. */
const IDENTITY_ORIENTATIONS: Orientations = { follow: Q.IDENTITY, shoemake: Q.IDENTITY };

const ball = (x: number, y: number): Vec3 =>
  screenToBallInCircle(100 + 100 * x, 100 - 100 * y, 100, 100, 100);
const BOTH = ['follow', 'shoemake'] as const;
const deg = (t: string) => Number(t.replace('°', ''));

describe('arcball table: press → move → release', () => {
  it('shows the live drag, keeps it after release as "last drag", clears it on the next press', () => {
    // Before any drag: dashes.
    let last: DragReadout | undefined;
    const idle = dragTable(undefined, last, BOTH);
    expect(idle.cells.shoemake.turn).toBe('—');
    expect(idle.speedUp).toMatch(/: —$/);
    // Press, then move: live figures, θ and 2θ, speed-up 2.00×.
    const press = beginDrag(ball(-0.3, 0.1), START_ORIENTATIONS, undefined);
    const moved = moveDrag(press, ball(0.55, 0.35));
    const live = dragReadout(moved);
    const during = dragTable(live, last, BOTH);
    expect(during.caption).toMatch(/live/i);
    expect(deg(during.cells.shoemake.turn)).toBeCloseTo(2 * deg(during.cells.follow.turn), 0);
    expect(deg(during.cells.shoemake.ball)).toBeCloseTo((live.ball.shoemake * 180) / Math.PI, 1);
    expect(during.speedUp).toBe('2θ speed-up, Shoemake ÷ follow: 2.00×');
    const note = draggingNote(live, BOTH);
    expect(note).toMatch(/^Dragging: θ = [\d.]+° on the ball;.*Release to see the result\.$/);
    expect(note).not.toMatch(/Press on a ball/);
    // Release: the same figures stay, labelled as the last drag.
    last = live;
    const after = dragTable(undefined, last, BOTH);
    expect(after.cells).toEqual(during.cells);
    expect(after.caption).toMatch(/^Last drag/);
    expect(after.speedUp).toBe('2θ speed-up, Shoemake ÷ follow (last drag): 2.00×');
    expect(after.readout).toBe(live);
    // The next press clears last; its fresh live readout is a zero drag, not the old figures.
    last = undefined;
    const next = dragTable(
      dragReadout(beginDrag(ball(0, 0), START_ORIENTATIONS, undefined)),
      last,
      BOTH,
    );
    expect(deg(next.cells.shoemake.turn)).toBe(0);
    expect(next.speedUp).toMatch(/: —$/);
    // Reset (last cleared, no drag): dashes again.
    expect(dragTable(undefined, undefined, BOTH).cells.follow.ball).toBe('—');
  });

  it('with one object shown, no speed-up and the note names only that object', () => {
    const r = dragReadout(
      moveDrag(beginDrag(ball(0, 0), START_ORIENTATIONS, undefined), ball(0.5, 0)),
    );
    expect(dragTable(undefined, r, ['shoemake']).speedUp).toMatch(/: —$/);
    const note = draggingNote(r, ['follow']);
    expect(note).toMatch(/follow-the-cursor/);
    expect(note).not.toMatch(/Shoemake/);
  });
});

describe('arcball key step texts', () => {
  it('say the one key step: 7.5° on the ball (Shift 0.5°), Shoemake 15° (1°)', () => {
    expect(keyHint()).toEqual({
      drag: 'Drag on a ball (mouse, touch or pen).',
      keys:
        'Or focus the picture and press the arrow keys: each is a drag of ' +
        '7.5° on the ball (Shift: 0.5°), so Shoemake’s object turns 15° (1°).',
    });
    expect(keyNote(false)).toBe('Arrow key: a drag of θ = 7.5° on the ball.');
    expect(keyNote(true)).toBe('Arrow key: a drag of θ = 0.5° on the ball.');
  });
});

describe('readouts', () => {
  it('say what the drag did, in degrees, without NaN or undefined, for every kind and mode', () => {
    const s = moveDrag(
      beginDrag(V.Z_AXIS, IDENTITY_ORIENTATIONS, undefined),
      V.normalize(V.vec3(1, 0, 1)),
    );
    const r = dragReadout(s);
    for (const kind of ['loop', 'full-turn', 'drag', 'tap'] as DragKind[]) {
      for (const shown of [['follow', 'shoemake'], ['follow'], ['shoemake']] as const) {
        const text = announcement(dragNote(kind, r, shown), IDENTITY_ORIENTATIONS, shown);
        expect(text).not.toMatch(/NaN|undefined|Infinity/);
      }
    }
    expect(dragNote('drag', r, ['follow', 'shoemake'])).toBe(
      'Last drag: θ = 45.0° on the ball; follow-the-cursor turned 45.0°, Shoemake’s turned 90.0°.',
    );
    expect(formatSpeedUp(r.speedUp)).toBe('2.00×');
    expect(formatSpeedUp(undefined)).toBe('—');
  });

  it('say why a curved drag’s speed-up is not 2×: the follow version’s steps do not add up to θ', () => {
    const both = ['follow', 'shoemake'] as const;
    const straight = moveDrag(
      beginDrag(V.Z_AXIS, IDENTITY_ORIENTATIONS, undefined),
      V.normalize(V.vec3(1, 0, 1)),
    );
    expect(dragTable(dragReadout(straight), undefined, both).speedUp).toBe(
      '2θ speed-up, Shoemake ÷ follow: 2.00×',
    );
    // A bend: up towards +y, then across to +x. θ is the end points' angle, 45°.
    let bent = beginDrag(V.Z_AXIS, IDENTITY_ORIENTATIONS, undefined);
    for (const p of [V.vec3(0, 1, 2), V.vec3(1, 1, 2), V.vec3(1, 0, 1)]) bent = moveDrag(bent, p);
    const r = dragReadout(bent);
    expect(r.ball.follow).toBeCloseTo(Math.PI / 4, 12);
    expect(Math.abs(r.turn.follow - r.ball.follow)).toBeGreaterThan(degToRad(0.05));
    expectClose(r.turn.shoemake, 2 * r.ball.shoemake, 1e-9); // Shoemake's steps telescope
    const table = dragTable(undefined, r, both);
    expect(table.speedUp).toMatch(/^2θ speed-up, Shoemake ÷ follow \(last drag\): \d\.\d\d× \(/);
    expect(table.speedUp).toContain('on a curved path its steps do not add up to θ');
    expect(table.speedUp).toContain('telescope, so its object turns exactly 2θ');
    // The follow row says it too, in plain words, so that its figure does not look like a fault;
    // Shoemake's row, and a straight drag's, need no note.
    expect(table.cells.follow.turn).toMatch(/^\d+\.\d°$/);
    expect(table.cells.follow.turnNote).toBe(
      'Not θ, and not an error: this version is applied step by step along your curved drag, and its steps add up to a different angle.',
    );
    expect(table.cells.shoemake.turnNote).toBe('');
    expect(dragTable(dragReadout(straight), undefined, both).cells.follow).toEqual({
      ball: '45.0°',
      turn: '45.0°',
      turnNote: '',
    });
  });

  it('read the orientation as a quaternion and an angle', () => {
    // Before any drag: the tilt the objects start with is named, not left unexplained.
    expect(describeOrientation(START_ORIENTATION)).toBe(
      'q_total = (w 0.9659, x 0.1830, y −0.1830, z 0.0000), the start pose: turned 30.0° from the rest pose about (0.71, −0.71, 0.00), so that three faces show',
    );
    expect(describeOrientation(Q.IDENTITY)).toBe(
      'q_total = (w 1.0000, x 0.0000, y 0.0000, z 0.0000), turned 0.0° from the rest pose',
    );
    const half = Q.quat(Math.SQRT1_2, 0, Math.SQRT1_2, 0);
    expect(describeOrientation(half)).toBe(
      'q_total = (w 0.7071, x 0.0000, y 0.7071, z 0.0000), turned 90.0° from the rest pose about (0.00, 1.00, 0.00)',
    );
    // w < 0: q_total's own angle is 304°, but the object is 56° from rest, the other way round.
    // The line says both, and why: −q_total is the same rotation, and its angle is 360° − 304°.
    const past = Q.quat(Math.cos(degToRad(152)), 0, Math.sin(degToRad(152)), 0);
    expect(describeOrientation(past)).toBe(
      'q_total = (w −0.8829, x 0.0000, y 0.4695, z 0.0000), turned 56.0° from the rest pose about (0.00, −1.00, 0.00).' +
        ' q_total’s own angle is 304.0° about (0.00, 1.00, 0.00), past 180°. −q_total is the same rotation' +
        ' (q and −q always are: the double cover), and the rotation’s angle is the smaller one, 360° − 304.0° = 56.0°',
    );
    // −q_total reads as the same turn: 56.0° from rest, with no second angle to explain.
    expect(describeOrientation(Q.scale(past, -1))).toBe(
      'q_total = (w 0.8829, x 0.0000, y −0.4695, z 0.0000), turned 56.0° from the rest pose about (0.00, −1.00, 0.00)',
    );
    // Near a half turn from either side, and at it, the line never names an angle over 180° as the turn.
    for (const half of [179.9, 180, 180.1]) {
      const h = degToRad(half / 2);
      const text = describeOrientation(Q.quat(Math.cos(h), 0, Math.sin(h), 0));
      expect(text).not.toMatch(/NaN|Infinity|undefined/);
      const turned = Number(/turned ([\d.]+)°/.exec(text)![1]);
      expect(turned).toBeLessThanOrEqual(180);
    }
  });
});
