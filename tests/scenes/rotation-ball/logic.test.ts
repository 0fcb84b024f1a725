// The rotation ball as the reader sees it: a turn's trace jumps across the surface once per half turn
// past 180° (360° once, 720° twice, less than 180° never), each jump's two marks are antipodal points
// of the surface, the family that shrinks the 720° loop ends at the single point 0, and the note says
// why a loop can or cannot shrink.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fromAxisRotationAngle } from '../../../src/math/action';
import { fromRotationVector, toRotationVector } from '../../../src/math/hypersphere';
import * as Q from '../../../src/math/quaternion';
import { samplePath } from '../../../src/math/quaternion-path';
import * as V from '../../../src/math/vec3';
import * as logic from '../../../src/scenes/rotation-ball/logic';
import { AXES, type AxisName } from '../../../src/scenes/shared/path-state';
import { SEED, expectClose } from '../../support/close';

const AXIS_NAMES: readonly AxisName[] = ['x', 'y', 'z', 'diagonal'];
const unit = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1)
  .map(([x, y, z]) => V.normalize(V.vec3(x, y, z)));

/** The trace of a turn by `degrees` about `axis`, as the scene samples it. */
const turn = (axis: V.Vec3, degrees: number, samples = logic.PATH_SAMPLES) =>
  logic.traceInBall(samplePath({ kind: 'turn', axis, degrees }, samples));

const state = (patch: Partial<logic.BallState>): logic.BallState => ({
  ...logic.BALL_START,
  ...patch,
});

/** Every jump's marks are antipodal points of the surface: |exit| = π and entry = −exit. */
function expectAntipodal(trace: logic.BallTrace): void {
  for (const j of trace.jumps) {
    expect(V.length(j.exit)).toBeCloseTo(Math.PI, 12);
    expectClose(j.entry, V.scale(j.exit, -1), 1e-15);
    // one rotation: the same rotation matrix up to sign of the quaternion
    expect(Q.sameRotation(fromRotationVector(j.exit), fromRotationVector(j.entry), 1e-12)).toBe(
      true,
    );
  }
}

/** Consecutive points of a piece are close: the drawn line never cuts across the ball. */
function expectContinuousPieces(trace: logic.BallTrace, step: number): void {
  for (const piece of trace.pieces) {
    for (let i = 1; i < piece.length; i++)
      expect(V.length(V.subtract(piece[i]!, piece[i - 1]!))).toBeLessThan(step);
  }
}

describe('traceInBall: jumps across the surface', () => {
  it('a 360° turn about each axis crosses exactly once, from πn̂ to −πn̂, and ends at the centre', () => {
    for (const name of AXIS_NAMES) {
      const t = turn(AXES[name], 360);
      expect(t.jumps.length, name).toBe(1);
      expectClose(t.jumps[0]!.exit, V.scale(AXES[name], Math.PI), 1e-9);
      expect(V.length(t.end)).toBeLessThan(1e-12);
      expect(t.pieces.length).toBe(2);
      expectAntipodal(t);
      expectContinuousPieces(t, 0.1);
    }
  });

  it('a 360° turn about any axis crosses once and a 720° turn twice; their marks are antipodal', () => {
    fc.assert(
      fc.property(unit, (axis) => {
        const once = turn(axis, 360);
        const twice = turn(axis, 720);
        expect(once.jumps.length).toBe(1);
        expect(twice.jumps.length).toBe(2);
        expectAntipodal(once);
        expectAntipodal(twice);
        expectContinuousPieces(twice, 0.1);
      }),
      { seed: SEED, numRuns: 60 },
    );
  });

  it('turns of 0° to 359° about x never cross; at 180° the path ends on the surface without crossing', () => {
    for (let d = 0; d < 360; d++) {
      const t = turn(V.X_AXIS, d, 180);
      expect(t.jumps.length, `${d}°`).toBe(d <= 180 ? 0 : 1);
    }
    expect(V.length(turn(V.X_AXIS, 180).end)).toBeCloseTo(Math.PI, 12);
  });

  it('turns of 0° to 359° about any axis cross only once they pass 180°, and never below', () => {
    fc.assert(
      fc.property(unit, fc.integer({ min: 0, max: 359 }), (axis, d) => {
        expect(turn(axis, d).jumps.length).toBe(d <= 180 ? 0 : 1);
      }),
      { seed: SEED, numRuns: 200 },
    );
  });

  it('the count is the number of half turns past 180°: 181° once, 540° once, 541° twice', () => {
    for (const [d, n] of [
      [179, 0],
      [181, 1],
      [359, 1],
      [539, 1],
      [540, 1],
      [541, 2],
      [720, 2],
    ] as const)
      expect(turn(AXES.diagonal, d).jumps.length, `${d}°`).toBe(n);
  });

  it('points are toRotationVector of the samples, but a surface point takes the side it came from', () => {
    const q = fromAxisRotationAngle(V.X_AXIS, Math.PI);
    const r = toRotationVector(q);
    expectClose(logic.ballPoint(q), r);
    expectClose(logic.ballPoint(q, V.scale(r, -0.9)), V.scale(r, -1));
    const inside = fromAxisRotationAngle(V.Y_AXIS, 2);
    expectClose(logic.ballPoint(inside, V.vec3(0, -3, 0)), toRotationVector(inside));
  });
});

describe('the shrinking family of the 720° loop', () => {
  it('at u = 0 it is the 720° turn itself, crossing twice', () => {
    for (const name of AXIS_NAMES) {
      const loop = logic.shrinkLoop(AXES[name], 0);
      expect(loop.jumps.length).toBe(2);
      const path = turn(AXES[name], 720, logic.LOOP_SAMPLES);
      expectClose(loop.jumps[0]!.exit, path.jumps[0]!.exit, 1e-9);
      expectAntipodal(loop);
    }
  });

  it('at u = 1 the loop is the single point 0', () => {
    for (const name of AXIS_NAMES) {
      const loop = logic.shrinkLoop(AXES[name], 1);
      expect(loop.jumps).toEqual([]);
      expect(loop.reach).toBeLessThan(1e-12);
      for (const p of loop.pieces.flat()) expect(V.length(p)).toBeLessThan(1e-12);
    }
  });

  it('every loop starts and ends at 0 and crosses an even number of times: twice before u = 0.5, never after', () => {
    fc.assert(
      fc.property(unit, fc.double({ min: 0, max: 1, noNaN: true }), (axis, u) => {
        const loop = logic.shrinkLoop(axis, u);
        const n = loop.jumps.length;
        expect(n % 2).toBe(0);
        if (u < 0.45) expect(n).toBe(2);
        if (u > 0.55) expect(n).toBe(0);
        expect(V.length(loop.pieces[0]![0]!)).toBeLessThan(1e-12);
        expect(V.length(loop.end)).toBeLessThan(1e-9);
        expectAntipodal(loop);
      }),
      { seed: SEED, numRuns: 100 },
    );
  });

  it('at u = 0.5 the loop only touches the surface: no jump, though it reaches θ = π', () => {
    const loop = logic.shrinkLoop(V.X_AXIS, 0.5);
    expect(loop.jumps).toEqual([]);
    expect(loop.reach).toBeCloseTo(Math.PI, 9);
  });

  it('ballPicture draws the family at the 720° turn (and the 360° one), ghosts for the earlier u', () => {
    const at720 = logic.ballPicture(state({ degrees: 720, u: 0.6 }));
    expect(at720.shrinking).toBe(true);
    expect(at720.path.jumps.length).toBe(2);
    expect(at720.shown.jumps.length).toBe(0);
    expect(at720.ghosts.length).toBe(3);
    expect(at720.endMoved).toBe(0);
    const at300 = logic.ballPicture(state({ degrees: 300, u: 0.6 }));
    expect(at300.shrinking).toBe(false);
    expect(at300.shown).toBe(at300.path);
    expect(at300.ghosts).toEqual([]);
  });

  it('the 360° loop shrinks only by letting its end go, up to 180° from no turn, and says so', () => {
    const ends = [0, 0.25, 0.5, 0.75, 1].map(
      (u) => logic.ballPicture(state({ degrees: 360, u })).endMoved,
    );
    expect(ends[0]).toBeCloseTo(0, 9);
    expect(ends[2]).toBeCloseTo(180, 9);
    expect(ends[4]).toBeCloseTo(0, 6);
    const s = state({ degrees: 360, u: 0.5 });
    expect(logic.ballMessage(s, logic.ballPicture(s), '−1', 360)).toMatch(
      /only by letting go of its end: the end is now 180° from no turn/,
    );
  });
});

describe('marks and labels', () => {
  it('a 720° turn about x jumps twice at the same diameter: the labels merge', () => {
    const labels = logic.jumpLabels(turn(V.X_AXIS, 720).jumps);
    expect(labels.map((l) => l.text)).toEqual(['out 1, 2', 'in 1, 2']);
    expectClose(labels[0]!.at, V.vec3(Math.PI, 0, 0), 1e-9);
    expectClose(labels[1]!.at, V.vec3(-Math.PI, 0, 0), 1e-9);
  });

  it('a jump’s dashed half circle runs outside the ball from its exit to its entry, open to the camera', () => {
    const [jump] = turn(V.Z_AXIS, 360).jumps;
    const arc = logic.jumpArc(jump!, V.X_AXIS, V.Y_AXIS, 24);
    expect(arc.length).toBe(25);
    for (const p of arc) expect(V.length(p)).toBeCloseTo(1.08 * Math.PI, 12);
    expectClose(V.normalize(arc[0]!), V.normalize(jump!.exit), 1e-12);
    expectClose(V.normalize(arc[24]!), V.normalize(jump!.entry), 1e-12);
    expect(arc[12]!.y).toBeGreaterThan(3); // bows towards the side asked for
    for (const p of arc) expect(p.x).toBeCloseTo(0, 12); // in the plane facing +x
    // seen along its own exit (the camera behind the jump), it still bows to the side asked for
    const along = logic.jumpArc(jump!, V.Z_AXIS, V.Y_AXIS, 24);
    expect(along[12]!.y).toBeGreaterThanOrEqual(0);
    expect(V.length(along[12]!)).toBeCloseTo(1.08 * Math.PI, 12);
  });

  it('the outline is where the camera’s sight lines graze the ball', () => {
    const pose = { yaw: 0.5, elevation: 0.3, distance: 3.9, target: V.ZERO3, fov: 0.6 };
    const camera = V.vec3(
      3.9 * Math.sin(0.5) * Math.cos(0.3),
      3.9 * Math.sin(0.3),
      3.9 * Math.cos(0.5) * Math.cos(0.3),
    );
    for (const p of logic.silhouette(pose, 16)) {
      expect(V.length(p)).toBeCloseTo(logic.BALL_RADIUS, 12);
      expect(V.dot(V.subtract(p, camera), p)).toBeCloseTo(0, 12);
    }
  });
});

describe('the note and the answer', () => {
  const messageAt = (
    patch: Partial<logic.BallState>,
    turned: number,
    sign: '+1' | '−1' | undefined,
  ) => {
    const s = state(patch);
    return logic.ballMessage(s, logic.ballPicture(s), sign, turned);
  };

  it('at 360° it says the loop crosses once, stays odd and cannot shrink', () => {
    const m = messageAt({ degrees: 360 }, 360, '−1');
    expect(m).toMatch(/crosses the surface once/);
    expect(m).toMatch(/odd/);
    expect(m).toMatch(/never shrink/);
  });

  it('at 720° it says twice and that two crossings cancel; at u = 1 the loop is a point', () => {
    expect(messageAt({ degrees: 720 }, 720, '+1')).toMatch(/crosses the surface twice/);
    expect(messageAt({ degrees: 720, u: 0.3 }, 720, '+1')).toMatch(/slide towards each other/);
    expect(messageAt({ degrees: 720, u: 0.7 }, 720, '+1')).toMatch(/cancelled/);
    expect(messageAt({ degrees: 720, u: 1 }, 720, '+1')).toMatch(/single point 0/);
  });

  it('a path that is not a loop is told to turn to 360° or 720°; no turn is the centre', () => {
    expect(messageAt({ degrees: 200 }, 200, undefined)).toMatch(/360°.*720°/);
    expect(messageAt({ degrees: 0 }, 0, '+1')).toMatch(/No turn yet/);
  });

  it('shrinkable: +1 yes, −1 no, anything else is not a loop', () => {
    expect(logic.shrinkable('+1')).toBe('yes');
    expect(logic.shrinkable('−1')).toBe('no');
    expect(logic.shrinkable(undefined)).toBe('not a loop');
    expect([0, 1, 2, 5].map(logic.times)).toEqual(['never', 'once', 'twice', '5 times']);
  });
});
