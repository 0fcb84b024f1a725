// The arcball table through press → move → release: live figures while dragging, the last drag's
// figures kept (labelled) after release, dashes again only after the next press or Reset.
import { describe, expect, it } from 'vitest';
import { screenToBallInCircle } from '../../../src/math/arcball';
import type { Vec3 } from '../../../src/math/vec3';
import {
  START_ORIENTATIONS,
  beginDrag,
  dragReadout,
  moveDrag,
  type DragReadout,
} from '../../../src/scenes/arcball/logic';
import { dragTable, draggingNote, keyHint, keyNote } from '../../../src/scenes/arcball/readouts';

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
