// The arcball scene's drag logic as the reader meets it: θ on the ball, θ and 2θ on the objects, a loop
// that brings Shoemake's object back and leaves the other turned, constraints, keys, long sessions.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { rotateVector } from '../../../src/math/action';
import { shoemakeQuat, screenToBallInCircle } from '../../../src/math/arcball';
import * as Q from '../../../src/math/quaternion';
import * as V from '../../../src/math/vec3';
import type { Vec3 } from '../../../src/math/vec3';
import {
  ballAngle,
  beginDrag,
  chooseConstraint,
  classifyDrag,
  constraintAxis,
  dragReadout,
  keyStep,
  moveDrag,
  nearestAxis,
  sessionOrientations,
  turnSince,
  type AxisKey,
  type DragSession,
  type Orientations,
} from '../../../src/scenes/arcball/logic';
import { EPS, SEED, expectClose, expectCloseUpToSign } from '../../support/close';

/** Both objects at the identity. */
const IDENTITY_ORIENTATIONS: Orientations = { follow: Q.IDENTITY, shoemake: Q.IDENTITY };

const deg = (d: number) => (d * Math.PI) / 180;
/** A ball point from disc coordinates (x′, y′), as the scene lifts a pixel (outside → rim). */
const ball = (x: number, y: number): Vec3 =>
  screenToBallInCircle(100 + 100 * x, 100 - 100 * y, 100, 100, 100);
/** Drags from the first point through the others. */
const dragThrough = (
  points: readonly Vec3[],
  axisKey?: AxisKey,
  from = IDENTITY_ORIENTATIONS,
): DragSession => points.slice(1).reduce(moveDrag, beginDrag(points[0]!, from, axisKey));
/** n + 1 disc points on the segment a → b. */
const segment = (a: [number, number], b: [number, number], n = 100): Vec3[] =>
  Array.from({ length: n + 1 }, (_, i) =>
    ball(a[0] + ((b[0] - a[0]) * i) / n, a[1] + ((b[1] - a[1]) * i) / n),
  );
/** A closed loop: a circle of radius r round (cx, cy) on the disc, ending where it began. */
const loop = (cx: number, cy: number, r: number, n = 200): Vec3[] =>
  Array.from({ length: n + 1 }, (_, i) =>
    ball(cx + r * Math.cos((2 * Math.PI * i) / n), cy + r * Math.sin((2 * Math.PI * i) / n)),
  );

describe('a drag along a great circle', () => {
  it('turns the follow-the-cursor object by θ and Shoemake’s by 2θ, θ being the angle on the ball', () => {
    const s = dragThrough(segment([0, 0], [0.5, 0])); // through the centre: a great circle
    const r = dragReadout(s);
    const theta = Math.asin(0.5);
    expect(r.ball.follow).toBeCloseTo(theta, 12);
    expect(r.turn.follow).toBeCloseTo(theta, 12);
    expect(r.turn.shoemake).toBeCloseTo(2 * theta, 12);
    expect(r.speedUp).toBeCloseTo(2, 10);
  });

  it('straight across the ball, rim to rim: θ = 180°, Shoemake’s object turns a full 360°', () => {
    const s = dragThrough(segment([-1, 0], [1, 0], 400));
    const r = dragReadout(s);
    expect(r.ball.shoemake).toBeCloseTo(Math.PI, 12);
    expect(r.turn.shoemake).toBeCloseTo(2 * Math.PI, 10);
    expect(r.turn.follow).toBeCloseTo(Math.PI, 10);
    expectClose(sessionOrientations(s).shoemake, Q.quat(-1, 0, 0, 0), 1e-10); // −1: the same pose, a full turn on
    expect(classifyDrag(s, r)).toBe('full-turn');
  });
});

describe('a closed loop', () => {
  it('returns Shoemake’s object exactly and leaves the follow-the-cursor object turned', () => {
    const s = dragThrough(loop(0.1, 0.1, 0.5));
    const r = dragReadout(s);
    expectClose(sessionOrientations(s).shoemake, Q.IDENTITY, 1e-13);
    expect(r.turn.shoemake).toBeLessThan(1e-12);
    expect(r.turn.follow).toBeGreaterThan(deg(5)); // the leftover angle the note reports
    expect(classifyDrag(s, r)).toBe('loop');
  });

  it('holds for any seeded polygon loop, also one that leaves the ball (points pushed onto the rim)', () => {
    const corner = fc.tuple(
      fc.double({ min: -1.6, max: 1.6, noNaN: true }),
      fc.double({ min: -1.6, max: 1.6, noNaN: true }),
    );
    fc.assert(
      fc.property(fc.array(corner, { minLength: 2, maxLength: 8 }), (corners) => {
        const path = [...corners, corners[0]!].map(([x, y]) => ball(x, y));
        const q = sessionOrientations(dragThrough(path)).shoemake;
        expectCloseUpToSign(q, Q.IDENTITY, 1e-12);
      }),
      { numRuns: 1000, seed: SEED },
    );
  });
});

describe('composition, q_total = q_drag q_start', () => {
  it('Shoemake’s drags are path independent: u → v → t equals u → t', () => {
    const [u, v, t] = [ball(-0.3, 0.2), ball(0.4, 0.5), ball(0.1, -0.6)];
    const start = { follow: Q.IDENTITY, shoemake: Q.normalize(Q.quat(0.9, 0.1, -0.3, 0.2)) };
    const twoDrags = sessionOrientations(
      dragThrough([v, t], undefined, sessionOrientations(dragThrough([u, v], undefined, start))),
    );
    const direct = Q.multiply(shoemakeQuat(u, t), start.shoemake);
    expectCloseUpToSign(twoDrags.shoemake, direct);
  });

  it('stays a unit quaternion, never NaN, over 100,000 random steps (degenerate ones mixed in)', () => {
    let seed = SEED;
    const rand = () =>
      ((seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0) / 2 ** 32) * 3.2 - 1.6;
    let s = beginDrag(ball(0, 0), IDENTITY_ORIENTATIONS, undefined);
    let worst = 0;
    for (let i = 0; i < 100_000; i++) {
      const previous = s.rawV;
      const p =
        i % 97 === 0 ? previous : i % 89 === 0 ? V.scale(previous, -1) : ball(rand(), rand());
      s = i % 1000 === 0 ? beginDrag(p, sessionOrientations(s), undefined) : moveDrag(s, p);
      for (const q of Object.values(sessionOrientations(s)))
        worst = Math.max(worst, Math.abs(Q.length(q) - 1));
    }
    expect(worst).toBeLessThan(1e-12);
    for (const q of Object.values(sessionOrientations(s)))
      expect([q.w, q.x, q.y, q.z].every(Number.isFinite)).toBe(true);
  });
});

describe('degenerate drags', () => {
  it('u = v turns nothing; u = −v (rim to opposite rim in one step) gives finite readouts', () => {
    const still = dragThrough([ball(0.2, 0.3), ball(0.2, 0.3)]);
    expect(dragReadout(still).turn.shoemake).toBe(0);
    expect(classifyDrag(still, dragReadout(still))).toBe('tap');
    const jump = dragThrough([ball(-1, 0), ball(1, 0)]);
    const r = dragReadout(jump);
    for (const x of [r.ball.follow, r.turn.follow, r.turn.shoemake])
      expect(Number.isFinite(x)).toBe(true);
    expect(r.turn.follow).toBeCloseTo(Math.PI, 12);
  });

  it('a cursor far off the canvas lands on the rim, with z = 0', () => {
    const p = ball(40, -30);
    expectClose(p, V.vec3(0.8, -0.6, 0));
  });
});

describe('constraints', () => {
  it('a constrained drag turns each object about its own chosen axis only', () => {
    const start = {
      follow: Q.normalize(Q.quat(0.8, 0.3, 0.4, -0.2)),
      shoemake: Q.normalize(Q.quat(0.6, -0.5, 0.2, 0.4)),
    };
    for (const key of ['x', 'y', 'z', 'view'] as const) {
      const s = dragThrough(segment([-0.6, -0.7], [0.7, 0.6], 60), key, start);
      for (const c of ['follow', 'shoemake'] as const) {
        const d = s.controllers[c];
        const turn = Q.multiply(d.current, Q.conjugate(d.start));
        const axis = constraintAxis(key, start[c]);
        expectClose(rotateVector(turn, axis), axis, 1e-11);
        expect(Math.abs(V.dot(d.v, axis))).toBeLessThan(1e-12); // v stays on the constraint circle
      }
    }
  });

  it('crossing the point where the projection flips to the front, no step jumps by half a turn', () => {
    const tilted = {
      follow: Q.normalize(Q.quat(Math.cos(deg(-27)), Math.sin(deg(-27)), 0, 0)),
      shoemake: Q.IDENTITY,
    };
    const path = segment([-0.88, -0.45], [0.88, -0.45], 200); // its projections cross onto the back and are flipped
    let s = beginDrag(path[0]!, { follow: tilted.follow, shoemake: tilted.follow }, 'y');
    for (const p of path.slice(1)) {
      const before = sessionOrientations(s);
      s = moveDrag(s, p);
      const after = sessionOrientations(s);
      for (const c of ['follow', 'shoemake'] as const)
        expect(turnSince(before[c], after[c])).toBeLessThan(deg(10));
    }
  });

  it('Shift with no axis chosen takes the nearest axis; a chosen axis wins over Shift', () => {
    const tilt = Q.normalize(Q.quat(Math.cos(deg(22.5)), Math.sin(deg(22.5)), 0, 0)); // 45° about x
    expect(nearestAxis(ball(0.95, 0), Q.IDENTITY)).toBe('y'); // on the horizontal circle, ⊥ y
    expect(nearestAxis(ball(0, 0.95), Q.IDENTITY)).toBe('x');
    expect(nearestAxis(ball(0.7, 0.7), tilt)).toBe('view'); // near the rim: the view circle
    expect(chooseConstraint('none', false, ball(0.7, 0.7), tilt)).toBeUndefined();
    expect(chooseConstraint('none', true, ball(0.7, 0.7), tilt)).toBe('view');
    expect(chooseConstraint('y', true, ball(0.7, 0.7), tilt)).toBe('y');
    expect(chooseConstraint('nearest', false, ball(0.7, 0.7), tilt)).toBe('view');
  });
});

describe('keyboard steps', () => {
  it('an arrow is a drag of 7.5° on the ball: follow turns 7.5°, Shoemake 15°; Shift: 0.5° and 1°', () => {
    const o = keyStep(IDENTITY_ORIENTATIONS, 1, 0, false);
    expect(turnSince(Q.IDENTITY, o.follow)).toBeCloseTo(deg(7.5), 12);
    expect(turnSince(Q.IDENTITY, o.shoemake)).toBeCloseTo(deg(15), 12);
    const fine = keyStep(IDENTITY_ORIENTATIONS, 0, -1, true);
    expect(turnSince(Q.IDENTITY, fine.shoemake)).toBeCloseTo(deg(1), 12);
    // → turns about +y (the front moves right), ↑ about −x (the front moves up).
    expectClose(
      rotateVector(o.shoemake, V.Z_AXIS),
      V.vec3(Math.sin(deg(15)), 0, Math.cos(deg(15))),
    );
  });

  it('under a chosen axis, arrows turn about it; 24 steps of 15° make a full turn', () => {
    let o = IDENTITY_ORIENTATIONS;
    for (let i = 0; i < 24; i++) o = keyStep(o, 1, 0, false, 'view');
    expectCloseUpToSign(o.shoemake, Q.IDENTITY, 1e-12);
    expect(Math.abs(Q.length(o.shoemake) - 1)).toBeLessThan(EPS);
    const one = keyStep(IDENTITY_ORIENTATIONS, -1, 0, false, 'x');
    expectClose(rotateVector(one.shoemake, V.X_AXIS), V.X_AXIS);
  });
});

describe('ballAngle', () => {
  it('is the angle between ball points, exact at 0 and π', () => {
    expect(ballAngle(V.X_AXIS, V.X_AXIS)).toBe(0);
    expect(ballAngle(V.X_AXIS, V.scale(V.X_AXIS, -1))).toBe(Math.PI);
    expect(ballAngle(V.X_AXIS, V.Y_AXIS)).toBeCloseTo(Math.PI / 2, 15);
  });
});
