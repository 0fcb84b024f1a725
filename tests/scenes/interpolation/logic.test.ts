// The interpolation scene's logic, as the reader sees it: n ghost copies r^k q₀ ending at q₁, lying
// evenly on slerp's great circle; nlerp on the same circle but unevenly; the matrix lerp shrinks;
// the Euler lerp leaves the circle; the sign of q₁ picks the short or the long arc.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fromAxisRotationAngle, rotateVector } from '../../../src/math/action';
import { slerp } from '../../../src/math/interpolation';
import * as Q from '../../../src/math/quaternion';
import * as V from '../../../src/math/vec3';
import {
  MAX_STEPS,
  PRESETS,
  ghostPoses,
  poseAt,
  signedEnd,
  speeds,
  stepTurns,
  steps,
  traceAt,
  turnKey,
  type Keys,
} from '../../../src/scenes/interpolation/logic';
import { isConstant } from '../../../src/scenes/shared/speed-plot';
import { RUNS, unitQuat } from '../../math/arbitraries';
import { expectClose, expectCloseUpToSign } from '../../support/close';

const deg = (d: number) => (d * Math.PI) / 180;
const keys: Keys = PRESETS[0]!.keys; // 120° about a tilted axis
const nose = V.vec3(0, 0, -1);
const distinct = fc
  .tuple(unitQuat, unitQuat)
  .filter(([a, b]) => Math.abs(Q.dot(a, b)) < 0.999 && Math.abs(Q.dot(a, b)) > 1e-3)
  .map(([start, end]) => ({ start, end }));
const stepCount = fc.integer({ min: 1, max: MAX_STEPS });

describe('the n steps r = (cos θ/n, v sin θ/n)', () => {
  it('r is the formula on the slide, and rⁿ is the whole turn', () => {
    const s = steps(keys, 'short', 4);
    expect(s.halfAngle).toBeCloseTo(deg(60), 12);
    expectClose(
      s.r,
      Q.quat(
        Math.cos(deg(15)),
        ...([s.axis.x, s.axis.y, s.axis.z].map((c) => c * Math.sin(deg(15))) as [
          number,
          number,
          number,
        ]),
      ),
    );
    expect(s.stepRotation).toBeCloseTo(deg(30), 12);
    let p = Q.IDENTITY;
    for (let k = 0; k < 4; k++) p = Q.multiply(s.r, p);
    expectClose(p, s.total);
  });
  it('there are n ghosts, the last is q₁, and they lie on slerp at t = k/n (both arcs)', () => {
    fc.assert(
      fc.property(
        distinct,
        stepCount,
        fc.constantFrom('short' as const, 'long' as const),
        (k, n, arc) => {
          const g = ghostPoses(k, arc, n);
          expect(g).toHaveLength(n);
          expectCloseUpToSign(g[n - 1]!, k.end, 1e-9);
          const q1 = signedEnd(k, arc);
          g.forEach((q, i) =>
            expectCloseUpToSign(q, slerp(k.start, q1, (i + 1) / n, 'as-given'), 1e-9),
          );
        },
      ),
      RUNS,
    );
  });
  it('the ghosts are evenly spaced: each turns by 2θ/n from the one before', () => {
    fc.assert(
      fc.property(distinct, stepCount, (k, n) => {
        const turns = stepTurns('slerp', k, 'short', n);
        const expected = steps(k, 'short', n).stepRotation;
        for (const t of turns) expect(t).toBeCloseTo(expected, 8);
      }),
      RUNS,
    );
  });
});

describe('the short and the long way round', () => {
  it('the short arc turns by less than 180°, the long one by 360° minus that', () => {
    fc.assert(
      fc.property(distinct, (k) => {
        const short = 2 * steps(k, 'short', 1).halfAngle;
        const long = 2 * steps(k, 'long', 1).halfAngle;
        expect(short).toBeLessThanOrEqual(Math.PI + 1e-12);
        expect(short + long).toBeCloseTo(2 * Math.PI, 9);
        expect(Q.dot(k.start, signedEnd(k, 'short'))).toBeGreaterThanOrEqual(0);
        expect(Q.dot(k.start, signedEnd(k, 'long'))).toBeLessThan(0);
      }),
      RUNS,
    );
  });
  it('the slerp halfway pose differs between the two arcs (it is a different path)', () => {
    const a = poseAt('slerp', keys, 'short', 0.5).q!;
    const b = poseAt('slerp', keys, 'long', 0.5).q!;
    expect(Q.sameRotation(a, b, 1e-6)).toBe(false);
    expect(Q.sameRotation(poseAt('slerp', keys, 'long', 1).q!, keys.end, 1e-12)).toBe(true);
  });
});

describe('the alternatives', () => {
  it('slerp’s speed is constant, nlerp’s is not (faster in the middle)', () => {
    const s = speeds(keys, 'short');
    expect(isConstant(s.slerp, 1e-5)).toBe(true);
    expect(isConstant(s.nlerp, 1e-2)).toBe(false);
    const mid = s.nlerp.speed[Math.floor(s.nlerp.speed.length / 2)]!;
    expect(mid).toBeGreaterThan(s.nlerp.speed[0]!);
    expect(s.slerp.total).toBeCloseTo(deg(120), 4);
  });
  it('nlerp stays on slerp’s great circle but its equally timed dots are unevenly spaced', () => {
    const n = 6;
    const turns = stepTurns('nlerp', keys, 'short', n);
    expect(Math.max(...turns) - Math.min(...turns)).toBeGreaterThan(deg(2));
    const axis = steps(keys, 'short', 1).axis;
    for (const p of traceAt('nlerp', keys, 'short', nose, 1, 20)) {
      const start = rotateVector(keys.start, nose);
      // on the circle swept by the start point about the slerp axis: same height along the axis
      expect(V.dot(p, axis)).toBeCloseTo(V.dot(start, axis), 9);
      expect(V.length(p)).toBeCloseTo(1, 12);
    }
  });
  it('the matrix lerp shrinks and shears the object between the ends, exact at the ends', () => {
    expect(poseAt('matrix', keys, 'short', 0).orthogonality).toBeLessThan(1e-15);
    expect(poseAt('matrix', keys, 'short', 1).determinant).toBeCloseTo(1, 14);
    const mid = poseAt('matrix', keys, 'short', 0.5);
    expect(mid.determinant).toBeLessThan(0.9);
    expect(mid.orthogonality).toBeGreaterThan(0.1);
    expect(mid.q).toBeUndefined();
    // its traced point dips inside the sphere
    expect(V.length(traceAt('matrix', keys, 'short', nose, 1, 2)[1]!)).toBeLessThan(0.95);
  });
  it('the Euler lerp leaves the great circle (the "Euler detour" preset), and reaches q₁', () => {
    const k = PRESETS[2]!.keys;
    const axis = steps(k, 'short', 1).axis;
    const h = V.dot(rotateVector(k.start, nose), axis);
    const off = Math.max(
      ...traceAt('euler', k, 'short', nose, 1, 40).map((p) => Math.abs(V.dot(p, axis) - h)),
    );
    expect(off).toBeGreaterThan(0.05);
    expect(Q.sameRotation(poseAt('euler', k, 'short', 1).q!, k.end, 1e-9)).toBe(true);
  });
  it('nlerp from q to −q is undefined halfway, and the scene says so rather than showing NaN', () => {
    const k = { start: Q.IDENTITY, end: Q.IDENTITY };
    const p = poseAt('nlerp', k, 'long', 0.5);
    expect(p.undefinedHere).toBe(true);
    expect(p.m.every(Number.isFinite)).toBe(true);
    expect(poseAt('nlerp', k, 'long', 0.25).undefinedHere).toBeUndefined();
  });
  it('every pose is finite for any keyframes, method, arc and t', () => {
    fc.assert(
      fc.property(
        unitQuat,
        unitQuat,
        fc.constantFrom('slerp' as const, 'nlerp' as const, 'matrix' as const, 'euler' as const),
        fc.constantFrom('short' as const, 'long' as const),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (start, end, m, arc, t) => {
          const p = poseAt(m, { start, end }, arc, t);
          expect([...p.m, p.determinant, p.orthogonality].every(Number.isFinite)).toBe(true);
        },
      ),
      RUNS,
    );
  });
});

describe('turning a keyframe', () => {
  it('turns by the angle about the world axis and stays unit', () => {
    const q = turnKey(Q.IDENTITY, V.Y_AXIS, deg(90));
    expectClose(q, fromAxisRotationAngle(V.Y_AXIS, deg(90)));
    fc.assert(
      fc.property(unitQuat, fc.double({ min: -4, max: 4, noNaN: true }), (a, angle) => {
        expect(Q.isUnit(turnKey(a, V.X_AXIS, angle), 1e-12)).toBe(true);
      }),
      RUNS,
    );
  });
});

describe('framingDistance: the camera frames the ball of ghosts', () => {
  it('puts a ball of the given radius inside both half-fields of view, wide or tall', async () => {
    const { framingDistance } = await import('../../../src/scenes/interpolation/logic');
    const fov = (30 * Math.PI) / 180;
    for (const aspect of [4 / 3, 1, 0.6, 2.5]) {
      const d = framingDistance(2.87, fov, aspect);
      const half = Math.min(fov / 2, Math.atan(Math.tan(fov / 2) * aspect));
      expect(Math.asin(2.87 / d)).toBeLessThan(half);
    }
    expect(framingDistance(2.87, fov, 4 / 3)).toBeGreaterThan(10); // the old distance 10 cut ghosts off
  });
});
