// Where the arcball scene draws its balls and curves, and the words of its readouts.
import { describe, expect, it } from 'vitest';
import { degToRad } from '../../../src/math/angles';
import * as Q from '../../../src/math/quaternion';
import * as V from '../../../src/math/vec3';
import {
  arcPoints,
  ballToScreen,
  constraintCirclePoints,
  layoutPanes,
  mappingOf,
  paneAt,
  splitPath,
} from '../../../src/scenes/arcball/layout';
import {
  beginDrag,
  dragReadout,
  moveDrag,
  START_ORIENTATION,
  type DragKind,
  type Orientations,
} from '../../../src/scenes/arcball/logic';
import {
  announcement,
  describeOrientation,
  dragNote,
  dragTable,
  formatSpeedUp,
} from '../../../src/scenes/arcball/readouts';
import { expectClose } from '../../support/close';

/** Both objects at the identity. */
const IDENTITY_ORIENTATIONS: Orientations = { follow: Q.IDENTITY, shoemake: Q.IDENTITY };

describe('layoutPanes', () => {
  it('puts two balls side by side inside a wide picture, one big ball in single mode', () => {
    const both = layoutPanes(800, 400, 'both');
    expect(both.map((p) => p.controller)).toEqual(['follow', 'shoemake']);
    for (const p of both) {
      expect(p.cx - p.r).toBeGreaterThanOrEqual(0);
      expect(p.cx + p.r).toBeLessThanOrEqual(800);
      expect(p.cy + p.r).toBeLessThanOrEqual(400);
      expect(p.cy - p.r).toBeGreaterThanOrEqual(20); // room for the title
    }
    expect(both[0]!.cx + both[0]!.r).toBeLessThanOrEqual(both[1]!.cx - both[1]!.r);
    const one = layoutPanes(800, 600, 'shoemake');
    expect(one).toHaveLength(1);
    expect(one[0]!.r).toBeGreaterThan(layoutPanes(800, 600, 'both')[0]!.r);
  });

  it('stacks the balls on a narrow, tall picture (a 360 px phone) where that makes them bigger', () => {
    const phone = layoutPanes(330, 440, 'both');
    expect(phone[0]!.cx).toBe(phone[1]!.cx);
    expect(phone[0]!.r).toBeGreaterThan(80);
    expect(phone[0]!.cy + phone[0]!.r).toBeLessThanOrEqual(phone[1]!.cy - phone[1]!.r);
  });

  it('paneAt picks the ball nearest the press', () => {
    const panes = layoutPanes(800, 400, 'both');
    expect(paneAt(panes, 100, 200)?.controller).toBe('follow');
    expect(paneAt(panes, 790, 10)?.controller).toBe('shoemake');
  });
});

describe('the mapping and the drawn curves', () => {
  const pane = { controller: 'shoemake' as const, cx: 300, cy: 200, r: 100, w: 400 };

  it('lifts the centre to (0, 0, 1), flips screen y, and pushes points outside onto the rim', () => {
    expectClose(mappingOf(pane, 300, 200).ball, V.Z_AXIS);
    const up = mappingOf(pane, 300, 150);
    expect(up.yPrime).toBe(0.5);
    expect(up.ball.y).toBe(0.5);
    const off = mappingOf(pane, 600, 200);
    expect(off.outside).toBe(true);
    expect(off.xPrime).toBe(3);
    expectClose(off.ball, V.X_AXIS);
  });

  it('draws a ball point where the cursor is, inside the circle', () => {
    const m = mappingOf(pane, 340, 170);
    const at = ballToScreen(pane, m.ball);
    expect(at.x).toBeCloseTo(340, 10);
    expect(at.y).toBeCloseTo(170, 10);
  });

  it('the rubber band runs from u to v; a constraint circle has a front and a dashed back', () => {
    const u = mappingOf(pane, 250, 200).ball;
    const v = mappingOf(pane, 330, 160).ball;
    const arc = arcPoints(u, v);
    expectClose(arc[0]!, u);
    expectClose(arc.at(-1)!, v);
    const band = splitPath(pane, arc);
    expect(band.front).toMatch(/^M250\.0 200\.0 L/);
    expect(band.back).toBe('');
    const circle = splitPath(pane, constraintCirclePoints(V.normalize(V.vec3(0, 1, 1))));
    expect(circle.front).not.toBe('');
    expect(circle.back).not.toBe('');
    expect(`${circle.front}${circle.back}`).not.toMatch(/NaN|undefined/);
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
    // The follow row says it too; Shoemake's row, and a straight drag's, need no note.
    expect(table.cells.follow.turn).toMatch(/^\d+\.\d° \(step by step\)$/);
    expect(table.cells.shoemake.turn).toMatch(/^\d+\.\d°$/);
    expect(dragTable(dragReadout(straight), undefined, both).cells.follow.turn).toBe('45.0°');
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
    const past = Q.quat(Math.cos(degToRad(152)), 0, Math.sin(degToRad(152)), 0);
    expect(describeOrientation(past)).toBe(
      'q_total = (w −0.8829, x 0.0000, y 0.4695, z 0.0000), turned 56.0° from the rest pose about (0.00, −1.00, 0.00)' +
        ' (q_total’s own angle 2θ is 304.0° about (0.00, 1.00, 0.00): the same rotation, since q and −q turn alike)',
    );
  });
});
