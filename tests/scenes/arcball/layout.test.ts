// Where the arcball scene draws its balls and curves: the panes, the mapping, the rubber band.
import { describe, expect, it } from 'vitest';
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
import { expectClose } from '../../support/close';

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
