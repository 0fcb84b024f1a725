// The traced paths on the sphere: they start and end where the object points, stay on the sphere,
// slerp's nose path is one circle, and the travelled part ends exactly at the current point.
import { describe, expect, it } from 'vitest';
import { rotateVector } from '../../../src/math/action';
import * as V from '../../../src/math/vec3';
import { NOSE_TIP, RIGHT_WINGTIP } from '../../../src/scenes/shared/aeroplane';
import {
  PRESETS,
  paths,
  type Keyframes,
  anglesDeg,
} from '../../../src/scenes/keyframe-interpolation/logic';
import {
  sampleTimes,
  tracePath,
  tracePoint,
  travelled,
} from '../../../src/scenes/shared/sphere-trace';
import { expectClose } from '../../support/close';

const R = 1.55;

/** The great-circle length of a traced path, in radians of arc (the sum of its steps' arcs). */
function arcLength(points: readonly V.Vec3[]): number {
  let total = 0;
  for (let i = 1; i < points.length; i++) {
    const a = points[i - 1]!;
    const b = points[i]!;
    total += Math.atan2(V.length(V.cross(a, b)), V.dot(a, b));
  }
  return total;
}

describe('tracePath', () => {
  it('starts at q0·dir and ends at q1·dir, every point on the sphere', () => {
    for (const { keys } of PRESETS) {
      const p = paths(keys);
      for (const path of [p.euler, p.slerp]) {
        for (const body of [NOSE_TIP, RIGHT_WINGTIP]) {
          const pts = tracePath(path, body, R, 160);
          expect(pts).toHaveLength(161);
          expectClose(pts[0]!, V.scale(rotateVector(path(0), V.normalize(body)), R));
          expectClose(pts[160]!, V.scale(rotateVector(path(1), V.normalize(body)), R));
          for (const q of pts) expectClose(V.length(q), R, 1e-12);
        }
      }
    }
  });

  it('lecture example: slerp turns about the nose line, so the nose stays put while the wingtip sweeps a half circle', () => {
    const p = paths(PRESETS[0]!.keys);
    const nose = tracePath(p.slerp, NOSE_TIP, R, 160);
    for (const q of nose) expectClose(q, V.vec3(0, 0, -R), 1e-12);
    const wing = tracePath(p.slerp, RIGHT_WINGTIP, R, 160);
    // The wingtip's circle has the radius of its distance from the nose line.
    const r = (R * Math.hypot(RIGHT_WINGTIP.x, RIGHT_WINGTIP.y)) / V.length(RIGHT_WINGTIP);
    for (const q of wing) expectClose(Math.hypot(q.x, q.y), r, 1e-12);
    // Euler's nose path wanders far off (up to 90° away from where it starts and ends).
    const eulerNose = tracePath(p.euler, NOSE_TIP, R, 160);
    const worst = Math.max(...eulerNose.map((q) => Math.acos(Math.min(1, -q.z / R))));
    expect((worst * 180) / Math.PI).toBeGreaterThan(80);
    expect(arcLength(eulerNose)).toBeGreaterThan(2);
    expect(arcLength(nose)).toBeLessThan(1e-12);
  });

  it('slerp paths lie in one plane (a circle): every point has the same component along the turn axis', () => {
    const k: Keyframes = {
      start: anglesDeg(10, 20, 30),
      end: anglesDeg(-40, 70, 100),
      order: 'ZYX',
    };
    const p = paths(k);
    const pts = tracePath(p.slerp, RIGHT_WINGTIP, R, 100);
    const d = pts.map((q) => V.subtract(q, pts[0]!));
    const normal = V.normalize(V.cross(d[30]!, d[70]!));
    for (const q of d) expect(Math.abs(V.dot(q, normal))).toBeLessThan(1e-9);
  });
});

describe('travelled', () => {
  const pts = sampleTimes(4).map((t) => V.vec3(t, 0, 0));
  const out = new Float32Array(3 * 6);
  it('holds the samples before t, then the exact current point', () => {
    expect(travelled(pts, V.vec3(0, 0, 0), 0, out)).toBe(1);
    expect(travelled(pts, V.vec3(0.6, 1, 0), 0.6, out)).toBe(4); // samples 0, 0.25, 0.5, then the point
    expect([...out.slice(0, 12)]).toEqual([
      0, 0, 0, 0.25, 0, 0, 0.5, 0, 0, 0.6000000238418579, 1, 0,
    ]);
    expect(travelled(pts, V.vec3(1, 0, 0), 1, out)).toBe(5);
    expect(travelled(pts, V.vec3(0.5, 0, 0), 0.5, out)).toBe(3);
  });

  it('tracePoint at a sample time is that sample', () => {
    const p = paths(PRESETS[1]!.keys);
    const all = tracePath(p.euler, NOSE_TIP, R, 160);
    expectClose(tracePoint(p.euler, NOSE_TIP, R, 0.5), all[80]!);
  });
});
