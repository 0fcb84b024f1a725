// The belt trick's ribbon, computed: its ends are held (1 at the fixed frame, q(t) at the object),
// 360° leaves it twisted with no way out, 720° untangles through a family that never moves the
// object, and the untangling ends in a flat ribbon.
import { describe, expect, it } from 'vitest';
import * as Q from '../../../src/math/quaternion';
import {
  objectTurnDegrees,
  untangleTurns,
  largestTwistDegrees,
  ribbonEdges,
  ribbonFrames,
  swingDirection,
  untangling,
  RIBBON_LENGTH,
  RIBBON_SECTIONS,
  RIBBON_WIDTH,
  type BeltState,
} from '../../../src/scenes/belt-trick/logic';
import { PATH_START, pathEnd, type AxisName } from '../../../src/scenes/shared/path-state';
import * as V from '../../../src/math/vec3';
import type { Vec3 } from '../../../src/math/vec3';

const belt = (patch: Partial<BeltState>): BeltState => ({ ...PATH_START, untangle: 0, ...patch });
const AXES: AxisName[] = ['x', 'y', 'z', 'diagonal'];

describe('ribbonFrames', () => {
  it('holds the fixed end at 1 and the object end at the path’s q(t), for every path, and while a 720° turn untangles', () => {
    for (const axis of AXES) {
      for (const degrees of [0, 90, 500, 720]) {
        for (const untangle of [0, 0.3, 1]) {
          const s = belt({ axis, degrees, untangle });
          const frames = ribbonFrames(s);
          expect(frames).toHaveLength(RIBBON_SECTIONS + 1);
          expect(Q.equals(frames[0]!, Q.IDENTITY, 1e-12)).toBe(true);
          expect(Q.equals(frames.at(-1)!, pathEnd(s), 1e-12)).toBe(true);
        }
      }
    }
  });

  it('is the path’s history: the middle of a 360° turn is turned 180°', () => {
    const frames = ribbonFrames(belt({ degrees: 360 }));
    const middle = frames[RIBBON_SECTIONS / 2]!;
    expect(Math.abs(middle.w)).toBeLessThan(1e-12); // cos 90°: a half turn
    expect(largestTwistDegrees(frames)).toBeCloseTo(180, 9);
  });

  it('untangles a 720° turn continuously, to a flat ribbon, without moving the object', () => {
    let previous = ribbonFrames(belt({ degrees: 720 }));
    for (let k = 1; k <= 100; k++) {
      const frames = ribbonFrames(belt({ degrees: 720, untangle: k / 100 }));
      frames.forEach((q, i) => expect(Q.length(Q.subtract(q, previous[i]!))).toBeLessThan(0.1));
      expect(Q.equals(frames.at(-1)!, Q.IDENTITY, 1e-12)).toBe(true);
      previous = frames;
    }
    expect(largestTwistDegrees(previous)).toBeLessThan(1e-4); // acos near 1 leaves ~1e-6°
  });
});

describe('untangling', () => {
  it('after 360° flattens the ribbon only by turning the object, up to 180°, and says why', () => {
    expect(untangling(belt({ degrees: 360 })).kind).toBe('object-turns');
    expect(untangling(belt({ degrees: 360 })).why).toMatch(/q\(t\) = −1/);
    const turned = [0, 0.25, 0.5, 0.75, 1].map((u) =>
      objectTurnDegrees(belt({ degrees: 360, untangle: u })),
    );
    expect(turned[0]).toBeCloseTo(0, 9);
    expect(turned[2]).toBeCloseTo(180, 9); // halfway the object is turned right round
    expect(turned[4]).toBeCloseTo(0, 6); // and back at the end, the ribbon flat
    expect(Math.max(...turned)).toBeCloseTo(180, 9);
    expect(untangling(belt({ degrees: 360, untangle: 0.5 })).why).toMatch(
      /object turns: it is 180°/,
    );
    expect(largestTwistDegrees(ribbonFrames(belt({ degrees: 360, untangle: 1 })))).toBeLessThan(
      1e-4,
    );
  });

  it('after 720° (q = +1) flattens it with the object held all along', () => {
    expect(untangling(belt({ degrees: 720 })).kind).toBe('held');
    for (let k = 0; k <= 20; k++)
      expect(objectTurnDegrees(belt({ degrees: 720, untangle: k / 20 }))).toBeLessThan(1e-6);
  });

  it('offers nothing for other paths, and says what to do', () => {
    expect(untangleTurns(belt({ degrees: 719 }))).toBeUndefined();
    expect(untangling(belt({ degrees: 540 })).kind).toBe('none');
    expect(untangling(belt({ degrees: 540 })).why).toMatch(/not back where it started/);
    expect(untangling(belt({ degrees: 0 })).why).toMatch(/flat/);
  });
});

describe('the ribbon’s shape', () => {
  it('runs from the frame to the object, as wide as the ribbon, centred on its length', () => {
    const { left, right } = ribbonEdges(ribbonFrames(belt({ degrees: 200, axis: 'y' })));
    left.forEach((l, i) => {
      const r = right[i]!;
      expect(V.length(V.subtract(l, r))).toBeCloseTo(RIBBON_WIDTH, 12);
      expect((l.x + r.x) / 2).toBeCloseTo(
        -RIBBON_LENGTH / 2 + (RIBBON_LENGTH * i) / RIBBON_SECTIONS,
        12,
      );
    });
  });

  it('swings through a direction perpendicular to the turn axis', () => {
    for (const axis of AXES) {
      const a = V.normalize(pathAxis(axis));
      expect(Math.abs(V.dot(swingDirection(a), a))).toBeLessThan(1e-12);
    }
  });
});

function pathAxis(name: AxisName): Vec3 {
  return { x: V.vec3(1, 0, 0), y: V.vec3(0, 1, 0), z: V.vec3(0, 0, 1), diagonal: V.vec3(1, 1, 1) }[
    name
  ];
}
