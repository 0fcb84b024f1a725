// Tests of src/math/quaternion-path.ts: the paths of the double-cover scenes are continuous on S³
// (a 360° turn ends at −1, a 720° turn at +1, the long way of a slerp at −to, a drag runs through
// its samples), and the belt trick's family of loops shrinks the 720° turn to no turn, ends held at 1.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fromAxisRotationAngle } from '../../src/math/action';
import { NonFiniteError, ZeroLengthError } from '../../src/math/errors';
import { pathAt, samplePath, untangleLoop, type PathSpec } from '../../src/math/quaternion-path';
import * as Q from '../../src/math/quaternion';
import type { Quat } from '../../src/math/quaternion';
import * as V from '../../src/math/vec3';
import type { Vec3 } from '../../src/math/vec3';
import { EPS, expectClose } from '../support/close';
import { RUNS, near, parts, unitInterval, unitQuat, unitVec } from './arbitraries';

const PI = Math.PI;
const ONE = Q.IDENTITY;
const MINUS_ONE = Q.quat(-1, 0, 0, 0);
/** The 4-D angle between unit quaternions: the length of the great-circle arc between them. */
const angle4 = (a: Quat, b: Quat): number =>
  2 * Math.atan2(Q.length(Q.subtract(a, b)), Q.length(Q.add(a, b)));
const turn = (axis: Vec3, degrees: number): PathSpec => ({ kind: 'turn', axis, degrees });

const turnSpec = fc
  .tuple(
    unitVec,
    fc.oneof(fc.double({ min: 0, max: 720, noNaN: true }), fc.constantFrom(0, 360, 720)),
  )
  .map(([axis, degrees]) => turn(axis, degrees));
const slerpSpec = fc
  .tuple(unitQuat, unitQuat, fc.constantFrom('short' as const, 'long' as const), unitInterval)
  .map(([from, to, way, t]): PathSpec => ({ kind: 'slerp', from, to, way, t }));
const dragSpec = fc
  .array(unitQuat, { minLength: 1, maxLength: 6 })
  .map((samples): PathSpec => ({ kind: 'drag', samples }));

/** The largest speed of the path on S³ (arc length per unit of s): each step of 1/n covers at most this/n. */
function topSpeed(spec: PathSpec): number {
  switch (spec.kind) {
    case 'turn':
      return (Math.abs(spec.degrees) * PI) / 360; // q(s) turns by s·degrees: half of it on S³
    case 'slerp':
      return angle4(pathAt(spec, 0), pathAt(spec, 1));
    case 'drag': {
      const q = spec.samples;
      let top = 0;
      for (let i = 1; i < q.length; i++) top = Math.max(top, angle4(q[i - 1]!, q[i]!));
      return top * (q.length - 1);
    }
  }
}

describe('pathAt: a turn', () => {
  it('a 360° turn ends at −1 (the object is back, its quaternion is not); 720° ends at +1', () => {
    fc.assert(
      fc.property(unitVec, (axis) => {
        expect(parts(pathAt(turn(axis, 360), 0))).toEqual([1, 0, 0, 0]);
        expectClose(pathAt(turn(axis, 360), 1), MINUS_ONE);
        expectClose(pathAt(turn(axis, 720), 1), ONE);
        expectClose(pathAt(turn(axis, 720), 0.5), MINUS_ONE);
      }),
      RUNS,
    );
  });

  it('at s it has turned by s·degrees about the axis; s outside [0, 1] is held at the ends', () => {
    fc.assert(
      fc.property(turnSpec, unitInterval, (spec, s) => {
        if (spec.kind !== 'turn') return false;
        const expected = fromAxisRotationAngle(spec.axis, (s * spec.degrees * PI) / 180);
        return (
          near(pathAt(spec, s), expected) &&
          near(pathAt(spec, -3), pathAt(spec, 0)) &&
          near(pathAt(spec, 7), pathAt(spec, 1))
        );
      }),
      RUNS,
    );
  });
});

describe('pathAt: a slerp, the short way or the long way', () => {
  it("the long way ends at the antipode of the short way's end: −to, one rotation with to", () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (from, to) => {
        const spec = (way: 'short' | 'long'): PathSpec => ({ kind: 'slerp', from, to, way, t: 1 });
        const short = pathAt(spec('short'), 1);
        const long = pathAt(spec('long'), 1);
        expectClose(long, Q.scale(short, -1));
        expect(Q.sameRotation(short, to)).toBe(true);
        // The short way ends at whichever of ±to is nearer to `from`, the long way at the other.
        expect(Q.dot(from, short)).toBeGreaterThanOrEqual(-EPS);
        expect(Q.dot(from, long)).toBeLessThanOrEqual(EPS);
        expectClose(pathAt(spec('long'), 0), from);
      }),
      RUNS,
    );
  });

  it('goes only as far as t: pathAt(t, s) is the full slerp at s·t', () => {
    fc.assert(
      fc.property(slerpSpec, unitInterval, (spec, s) => {
        if (spec.kind !== 'slerp') return false;
        return near(pathAt(spec, s), pathAt({ ...spec, t: 1 }, s * spec.t));
      }),
      RUNS,
    );
  });
});

describe('pathAt: a drag', () => {
  it('passes through its samples, in order, from the first at s = 0 to the last at s = 1', () => {
    fc.assert(
      fc.property(dragSpec, (spec) => {
        if (spec.kind !== 'drag') return false;
        const n = spec.samples.length;
        if (n === 1) return near(pathAt(spec, 0.3), spec.samples[0]!);
        return spec.samples.every((q, i) => near(pathAt(spec, i / (n - 1)), q));
      }),
      RUNS,
    );
  });

  it('an empty drag throws ZeroLengthError', () => {
    expect(() => pathAt({ kind: 'drag', samples: [] }, 0.5)).toThrow(ZeroLengthError);
  });
});

describe('samplePath', () => {
  it('gives n + 1 points from s = 0 to s = 1, each within one step of arc of the last: no jump to −q', () => {
    fc.assert(
      fc.property(fc.oneof(turnSpec, slerpSpec, dragSpec), (spec) => {
        const points = samplePath(spec, 400);
        expect(points).toHaveLength(401);
        expectClose(points[0]!, pathAt(spec, 0));
        expectClose(points[400]!, pathAt(spec, 1));
        let longest = 0; // the longest step, as a chord of S³
        for (let i = 1; i < points.length; i++) {
          if (!Q.isUnit(points[i]!)) return false;
          longest = Math.max(longest, Q.length(Q.subtract(points[i]!, points[i - 1]!)));
        }
        expect(longest).toBeLessThanOrEqual(topSpeed(spec) / 400 + 1e-12);
      }),
      { ...RUNS, numRuns: 200 },
    );
  });
});

describe('untangleLoop (the belt trick)', () => {
  /** An axis and a unit vector perpendicular to it. */
  const frame = fc
    .tuple(unitVec, unitVec)
    .map(([n, v]) => [n, V.subtract(v, V.scale(n, V.dot(v, n)))] as const)
    .filter(([, p]) => V.length(p) > 1e-3)
    .map(([n, p]) => [n, V.normalize(p)] as const);

  it('every loop of the family starts and ends at +1', () => {
    fc.assert(
      fc.property(frame, unitInterval, ([n, p], u) => {
        expect(parts(untangleLoop(n, p, u, 0))).toEqual([1, 0, 0, 0]);
        expectClose(untangleLoop(n, p, u, 1), ONE);
      }),
      RUNS,
    );
  });

  it('at u = 0 it is the 720° turn, at u = 1 no turn at all, for every s', () => {
    fc.assert(
      fc.property(frame, unitInterval, ([n, p], s) => {
        expectClose(untangleLoop(n, p, 0, s), pathAt({ kind: 'turn', axis: n, degrees: 720 }, s));
        expectClose(untangleLoop(n, p, 1, s), ONE);
      }),
      RUNS,
    );
  });

  it('is continuous in u: a step of δ in u moves each point of the loop by at most πδ', () => {
    fc.assert(
      fc.property(frame, unitInterval, ([n, p], s) => {
        const steps = 200;
        let last = untangleLoop(n, p, 0, s);
        let longest = 0;
        for (let i = 1; i <= steps; i++) {
          const next = untangleLoop(n, p, i / steps, s);
          longest = Math.max(longest, Q.length(Q.subtract(next, last)));
          last = next;
        }
        expect(longest).toBeLessThanOrEqual(PI / steps + 1e-12);
      }),
      { ...RUNS, numRuns: 200 },
    );
  });

  it("holds u and s to [0, 1], so a huge s is the loop's end, 1, not an overflow", () => {
    const [n, p] = [V.Z_AXIS, V.X_AXIS];
    expectClose(untangleLoop(n, p, 0.3, 1e308), untangleLoop(n, p, 0.3, 1));
    expectClose(untangleLoop(n, p, 0.3, -2), ONE);
    expectClose(untangleLoop(n, p, 5, 0.25), untangleLoop(n, p, 1, 0.25));
  });
});

describe('errors', () => {
  it('NaN or ±Infinity in s, degrees, u or a quaternion throws NonFiniteError', () => {
    for (const bad of [NaN, Infinity, -Infinity]) {
      expect(() => pathAt(turn(V.X_AXIS, 360), bad)).toThrow(NonFiniteError);
      expect(() => pathAt(turn(V.X_AXIS, bad), 0.5)).toThrow(NonFiniteError);
      expect(() => pathAt(turn(V.vec3(bad, 0, 0), 90), 0.5)).toThrow(NonFiniteError);
      const from = Q.quat(bad, 0, 0, 0);
      expect(() => pathAt({ kind: 'slerp', from, to: ONE, way: 'long', t: 1 }, 0.5)).toThrow(
        NonFiniteError,
      );
      expect(() => untangleLoop(V.X_AXIS, V.Y_AXIS, bad, 0.5)).toThrow(NonFiniteError);
      expect(() => untangleLoop(V.X_AXIS, V.Y_AXIS, 0.5, bad)).toThrow(NonFiniteError);
    }
  });

  it('a zero axis throws ZeroLengthError', () => {
    expect(() => pathAt(turn(V.ZERO3, 90), 0.5)).toThrow(ZeroLengthError);
    expect(() => untangleLoop(V.ZERO3, V.X_AXIS, 0.5, 0.5)).toThrow(ZeroLengthError);
  });

  it('a huge finite number of degrees gives a unit quaternion, not an overflow', () => {
    expect(Q.isUnit(pathAt(turn(V.X_AXIS, 1.7e308), 0.9))).toBe(true);
  });
});
