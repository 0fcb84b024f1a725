// The hypersphere scene's pure logic (the link's state: tests/scenes/shared/s3-url-state.test.ts): the
// clipping of the map, the grid (through-pole circles drawn as lines, the others as circles), the
// figure of each path, and the words (never NaN, "off the map" where a point is near the pole).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fromStereographic, type Pole } from '../../../src/math/hypersphere';
import * as Q from '../../../src/math/quaternion';
import type { Quat } from '../../../src/math/quaternion';
import * as V from '../../../src/math/vec3';
import type { Vec3 } from '../../../src/math/vec3';
import {
  GRID,
  MAP_RADIUS,
  clippedRuns,
  greatCircle,
  gridRuns,
  onMap,
  s3Figure,
  throughPole,
} from '../../../src/scenes/hypersphere/logic';
import { START } from '../../../src/scenes/hypersphere/mount';
import { hypersphereWords, loopState } from '../../../src/scenes/hypersphere/readouts';
import { SEED, expectClose } from '../../support/close';

const unitQuat = fc
  .tuple(...[0, 1, 2, 3].map(() => fc.double({ min: -1, max: 1, noNaN: true })))
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) > 0.1)
  .map(([w, x, y, z]) => Q.normalize(Q.quat(w, x, y, z)));
const POLES: readonly Pole[] = [-1, 1];

describe('the map: stereographic projection clipped to |p| ≤ MAP_RADIUS', () => {
  it('puts the pole’s antipode at the centre and keeps the pole (and near it) off the map', () => {
    for (const pole of POLES) {
      expect(onMap(Q.fromScalar(-pole), pole)).toEqual({ onMap: true, p: V.ZERO3 });
      expect(onMap(Q.fromScalar(pole), pole).onMap).toBe(false);
      expect(onMap(Q.normalize(Q.quat(pole, 1e-9, 0, 0)), pole).onMap).toBe(false);
    }
  });

  it('is on the map exactly when |p| ≤ MAP_RADIUS, and then p maps back to q', () => {
    fc.assert(
      fc.property(unitQuat, fc.constantFrom(...POLES), (q, pole) => {
        const m = onMap(q, pole);
        const d = 1 - pole * q.w;
        const r = d > 0 ? Math.sqrt((1 + pole * q.w) / d) : Infinity; // |v|/d for unit q
        if (Math.abs(r - MAP_RADIUS) < 1e-9) return;
        expect(m.onMap).toBe(r <= MAP_RADIUS);
        if (m.onMap) expectClose(fromStereographic(m.p, pole), q, 1e-9);
      }),
      { seed: SEED, numRuns: 300 },
    );
  });

  it('cuts a path where it leaves the map, ending each run exactly on the edge', () => {
    // turns about x from 0° to 720° pass through −1 once: from −1 two runs meet the edge
    const turns = Array.from({ length: 721 }, (_, i) => {
      const h = (i * Math.PI) / 360;
      return Q.quat(Math.cos(h), Math.sin(h), 0, 0);
    });
    const runs = clippedRuns(turns, -1);
    expect(runs).toHaveLength(2);
    expect(V.length(runs[0]!.at(-1)!)).toBeCloseTo(MAP_RADIUS, 6);
    expect(V.length(runs[1]![0]!)).toBeCloseTo(MAP_RADIUS, 6);
    for (const run of runs)
      for (const p of run) expect(V.length(p)).toBeLessThanOrEqual(MAP_RADIUS + 1e-6);
  });
});

/** The largest distance of the points from the line through the first two far-apart ones. */
function offLine(points: readonly Vec3[]): number {
  const a = points[0]!;
  const b = points.reduce((far, p) =>
    V.length(V.subtract(p, a)) > V.length(V.subtract(far, a)) ? p : far,
  );
  const dir = V.normalize(V.subtract(b, a));
  return Math.max(...points.map((p) => V.length(V.cross(V.subtract(p, a), dir))));
}

/** The spread of the points' distances from their circle's centre (0: on one circle), and its radius. */
function offCircle(points: readonly Vec3[]): { spread: number; radius: number } {
  // The centre of the circle through three spread-out points, then every point's distance to it.
  const [a, b, c] = [0, 1, 2].map((i) => points[Math.floor((i * points.length) / 3)]!) as [
    Vec3,
    Vec3,
    Vec3,
  ];
  const ab = V.subtract(b, a);
  const ac = V.subtract(c, a);
  const n = V.cross(ab, ac);
  const centre = V.add(
    a,
    V.scale(
      V.add(V.scale(V.cross(n, ab), V.dot(ac, ac)), V.scale(V.cross(ac, n), V.dot(ab, ab))),
      1 / (2 * V.dot(n, n)),
    ),
  );
  const d = points.map((p) => V.length(V.subtract(p, centre)));
  return { spread: Math.max(...d) - Math.min(...d), radius: d[0]! };
}

describe('the grid', () => {
  it('has great circles of S³ (every sample unit), three through ±1 and five that miss both', () => {
    for (const c of GRID) {
      expect(Q.dot(c.a, c.b)).toBeCloseTo(0, 12);
      for (const q of greatCircle(c.a, c.b, 32)) expect(Q.length(q)).toBeCloseTo(1, 12);
    }
    for (const pole of POLES)
      expect(GRID.map((c) => throughPole(c.a, c.b, pole))).toEqual([
        true,
        true,
        true,
        false,
        false,
        false,
        false,
        false,
      ]);
  });

  it('draws the through-pole circles as lines through the centre and the others as circles', () => {
    for (const pole of POLES) {
      for (const c of gridRuns(pole)) {
        const points = c.runs.flat();
        if (c.line) {
          // cut at the pole, where it goes to infinity: every run ends on the map's edge or joins the next
          expect(c.runs.length, c.name).toBeLessThanOrEqual(2);
          const ends = c.runs.flatMap((r) => [r[0]!, r.at(-1)!]).map(V.length);
          expect(
            ends.filter((r) => Math.abs(r - MAP_RADIUS) < 1e-6),
            c.name,
          ).toHaveLength(2);
          expect(offLine(points), c.name).toBeLessThan(1e-6);
          expect(Math.min(...points.map(V.length)), c.name).toBeLessThan(1e-12); // through the centre
        } else {
          expect(c.runs, c.name).toHaveLength(1); // whole: it misses the pole, so never leaves the map
          const { spread, radius } = offCircle(points);
          expect(spread, c.name).toBeLessThan(1e-6);
          expect(radius, c.name).toBeGreaterThan(0.5);
        }
      }
    }
    // the w = 0 circles are the unit circles of the coordinate planes, from either pole
    for (const pole of POLES)
      for (const c of gridRuns(pole).slice(3, 6))
        for (const p of c.runs.flat()) expect(V.length(p)).toBeCloseTo(1, 12);
  });
});

describe('the figure and its words', () => {
  const words = (s: typeof START) => hypersphereWords(s, s3Figure(s, s.pole));

  it('at the start q = 1 is at the centre and −q = −1 is off the map; from +1 the other way round', () => {
    const f = s3Figure(START, -1);
    expect(f.qAt).toEqual({ onMap: true, p: V.ZERO3 });
    expect(f.minusQAt.onMap).toBe(false);
    expect(words(START).minusQ).toMatch(/−q is near the pole: off the map/);
    const plus = { ...START, pole: 1 as const };
    expect(s3Figure(plus, 1).qAt.onMap).toBe(false);
    expect(words(plus).q).toMatch(/q is near the pole: off the map/);
    expect(words(plus).pole).toMatch(/pole \+1: p = v\/\(1 − w\)\. −1 is the centre/);
  });

  it('a turn’s great circle is a line through the centre; 360° ends at −1, 720° at 1', () => {
    for (const axis of ['x', 'y', 'z', 'diagonal'] as const) {
      const f = s3Figure({ ...START, axis, degrees: 200 }, -1);
      expect(f.circle).toHaveLength(2);
      expect(offLine(f.circle.flat())).toBeLessThan(1e-6);
    }
    expect(words({ ...START, degrees: 360 }).turn).toMatch(/360\.0°; the path is at −1/);
    expect(words({ ...START, degrees: 720 }).turn).toMatch(/720\.0°; the path is at 1 again/);
  });

  it('a slerp draws both ways, on one great circle, to q₁ and to −q₁', () => {
    const from = Q.normalize(Q.quat(0.8, 0.3, -0.4, 0.2));
    const to = Q.normalize(Q.quat(-0.1, 0.5, 0.6, -0.5));
    const s = { ...START, mode: 'slerp' as const, from, to, way: 'long' as const, t: 1 };
    const f = s3Figure(s, -1);
    expect(f.chosenWay.length).toBeGreaterThan(0);
    expect(f.otherWay.length).toBeGreaterThan(0);
    const ends = f.ends!;
    expect(ends.q0.onMap && ends.end.onMap && ends.otherEnd.onMap).toBe(true);
    expect(ends.endIsTo).toBe(Q.dot(from, to) < 0); // the long way ends at q₁ as given here
    expect(offCircle([...f.chosenWay.flat(), ...f.otherWay.flat()]).spread).toBeLessThan(1e-6);
    expectClose(f.q, Q.dot(from, to) >= 0 ? Q.scale(to, -1) : to, 1e-12);
  });

  it('a drag that leaves its start and comes back within 1e-3 has closed its loop; words never show NaN', () => {
    const a = Q.IDENTITY;
    const b = Q.normalize(Q.quat(0.9, 0.3, 0.1, 0));
    const base = { ...START, mode: 'drag' as const, dragFrom: a, dragAway: true };
    const closed = { ...base, drag: [a, b, Q.normalize(Q.quat(1, 1e-4, 0, 0))] };
    expect(loopState(closed, s3Figure(closed, -1).q)).toBe('closed');
    expect(words(closed).note).toMatch(/the path has come back to its start/i);
    const open = { ...base, drag: [a, b] };
    expect(loopState(open, b)).toBe('open');
    expect(words(open).note).toMatch(/from where it began/);
    const notYet = { ...base, dragAway: false, drag: [a] };
    expect(loopState(notYet, a)).toBe('open');
    for (const s of [START, closed, open, notYet, { ...START, degrees: 360 }]) {
      for (const text of Object.values(words(s)))
        expect(text).not.toMatch(/NaN|undefined|Infinity/);
    }
  });
});

/** A quaternion from the link's text, for readability of the expectations above. */
export const q = (w: number, x: number, y: number, z: number): Quat => Q.quat(w, x, y, z);
