// The great-circle scene's figure as the reader sees it: u turns onto v along the circle through
// both, every roll still lands u on v (the roll about v is free), drags keep handles on the sphere.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { rotateVector } from '../../../src/math/action';
import * as Q from '../../../src/math/quaternion';
import * as V from '../../../src/math/vec3';
import * as logic from '../../../src/scenes/great-circle/logic';
import { SEED, expectClose } from '../../support/close';

const unit = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1)
  .map(([x, y, z]) => V.normalize(V.vec3(x, y, z)));
const angle = fc.oneof(
  fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
  fc.constantFrom(0, Math.PI, -Math.PI),
);

describe('figure', () => {
  it('n = u × v normalized, w = v × n, and u lands on v at t = 1 (the slide)', () => {
    const s: logic.CircleState = { ...logic.START, t: 1 };
    const f = logic.figure(s);
    expectClose(f.basis.n, V.normalize(V.cross(s.u, s.v)), 1e-12);
    expectClose(f.basis.w, V.cross(s.v, f.basis.n), 1e-12);
    expectClose(f.uAt, s.v, 1e-12);
    expectClose(f.phi, Math.acos(V.dot(s.u, s.v)), 1e-12);
    expect(f.landingError).toBeLessThan(1e-12);
    expect(logic.circleMessage(s, f)).toMatch(/What if we want to roll at the same time\?/);
  });

  it('every roll still takes u to v, the rotations differ, and the message says the roll is free', () => {
    fc.assert(
      fc.property(unit, unit, angle, (u, v, roll) => {
        const f = logic.figure({ u, v, roll, t: 1 });
        expect(f.landingError).toBeLessThan(1e-9);
        expectClose(f.uAt, v, 1e-9);
        expect(V.dot(rotateVector(f.qRoll, v), v)).toBeCloseTo(1, 9); // a roll about v keeps v
      }),
      { numRuns: 1000, seed: SEED },
    );
    const a = logic.figure({ ...logic.START, roll: 0, t: 1 });
    const b = logic.figure({ ...logic.START, roll: Math.PI / 2, t: 1 });
    expect(Q.sameRotation(a.q, b.q, 1e-6)).toBe(false); // two rotations, both taking u to v
    expect(logic.circleMessage({ ...logic.START, roll: Math.PI / 2 }, b)).toMatch(
      /roll about v is free.*quaternion/,
    );
  });

  it('halfway, u sits on the arc (the great circle) whatever the roll; the single turn leaves it when rolling', () => {
    for (const roll of [0, 1, -2.5]) {
      const f = logic.figure({ ...logic.START, roll, t: 0.5 });
      expect(Math.abs(V.dot(f.uAt, f.basis.n))).toBeLessThan(1e-12);
      expectClose(f.uAt, logic.arcPoints(logic.START.u, logic.START.v, 2)[1]!, 1e-12);
    }
    const flat = logic.singleTurnPath(
      logic.figure({ ...logic.START, roll: 0 }).q,
      logic.START.u,
      20,
    );
    for (const p of flat)
      expect(Math.abs(V.dot(p, logic.figure(logic.START).basis.n))).toBeLessThan(1e-12);
    const rolled = logic.singleTurnPath(
      logic.figure({ ...logic.START, roll: 1.5 }).q,
      logic.START.u,
      20,
    );
    expect(
      Math.max(...rolled.map((p) => Math.abs(V.dot(p, logic.figure(logic.START).basis.n)))),
    ).toBeGreaterThan(0.05);
    expectClose(rolled[20]!, logic.START.v, 1e-12);
  });

  it('the great circle passes through u and v and lies in the plane normal to n', () => {
    const f = logic.figure(logic.START);
    const pts = logic.circlePoints(f.basis, logic.START.v, 96);
    for (const p of pts) {
      expect(Math.abs(V.dot(p, f.basis.n))).toBeLessThan(1e-12);
      expectClose(V.length(p), 1, 1e-12);
    }
    expect(Math.min(...pts.map((p) => V.length(V.subtract(p, logic.START.u))))).toBeLessThan(0.04); // a sample near u
  });

  it('u = −v and u = v: no NaN, a message that says so', () => {
    const opposite = { ...logic.START, v: V.scale(logic.START.u, -1), t: 1 };
    const f = logic.figure(opposite);
    expect(f.basis.degenerate).toBe(true);
    expectClose(f.uAt, opposite.v, 1e-12);
    expect(logic.circleMessage(opposite, f)).toMatch(/v = −u/);
    // The half turn is about the n the message names and the picture draws: q_arc = (0, n).
    expectClose(f.qArc, Q.fromVector(f.basis.n), 0);
    const same = logic.figure({ ...logic.START, v: logic.START.u });
    for (const x of [same.phi, same.q.w, same.uAt.x, same.single.rotationAngle])
      expect(Number.isFinite(x)).toBe(true);
    expect(logic.circleMessage({ ...logic.START, v: logic.START.u }, same)).toMatch(/u = v/);
  });
});

describe('input', () => {
  const axes = { right: V.X_AXIS, up: V.Y_AXIS };
  it('a drag on the near side (+z) moves the handle with the cursor, and keeps it on the sphere', () => {
    const p = logic.dragOnSphere(V.Z_AXIS, 10, 0, axes, 100); // 10 px right at 100 px per unit
    expect(p.x).toBeCloseTo(Math.sin(0.1), 12);
    const q = logic.dragOnSphere(V.Z_AXIS, 0, 10, axes, 100); // 10 px down
    expect(q.y).toBeCloseTo(-Math.sin(0.1), 12);
    fc.assert(
      fc.property(
        unit,
        fc.double({ min: -500, max: 500, noNaN: true }),
        fc.double({ min: -500, max: 500, noNaN: true }),
        (h, dx, dy) => {
          expectClose(V.length(logic.dragOnSphere(h, dx, dy, axes, 80)), 1, 1e-12);
        },
      ),
      { numRuns: 1000, seed: SEED },
    );
  });

  it('pickHandle takes the nearer handle within reach, else none', () => {
    const handles = { u: { x: 100, y: 100 }, v: { x: 140, y: 100 } };
    expect(logic.pickHandle({ x: 105, y: 100 }, handles, 28)).toBe('u');
    expect(logic.pickHandle({ x: 130, y: 104 }, handles, 28)).toBe('v');
    expect(logic.pickHandle({ x: 300, y: 300 }, handles, 28)).toBeUndefined();
  });
});
