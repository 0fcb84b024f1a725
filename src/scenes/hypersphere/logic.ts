// The hypersphere scene's geometry ("Spherical Interpolation"): unit quaternions drawn by the
// stereographic projection of src/math/hypersphere.ts, clipped to a ball (points near the pole go to
// infinity and are "off the map"), the grid of great circles, and the paths of the shared path
// state. Every drawn point is a point of S³ projected here. Pure: no DOM, no three.js.
import { stereographicUnchecked, type Pole } from '../../math/hypersphere';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import { samplePath } from '../../math/quaternion-path';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import { AXES, pathEnd, pathSpec, type PathState } from '../shared/path-state';

/** The map's edge: projected points with |p| beyond it are not drawn ("off the map"). */
export const MAP_RADIUS = 3;

/** Points per great circle drawn (the grid, the turn circle, each slerp arc). */
export const CIRCLE_SAMPLES = 512;

/** Where q lands: on the map at p, or off it (too near the pole, |p| > MAP_RADIUS). */
export type MapPoint = { readonly onMap: true; readonly p: Vec3 } | { readonly onMap: false };

/** The projection of unit q from `pole` if it lands within `radius`, else off the map (never ±Infinity). */
export function onMap(q: Quat, pole: Pole, radius = MAP_RADIUS): MapPoint {
  const u = Q.normalize(q);
  // |p|² = (1 − w²)/(1 − pole·w)² = (1 + pole·w)/(1 − pole·w): compared without dividing by ~0.
  const d = 1 - pole * u.w;
  if (1 + pole * u.w > radius * radius * d) return { onMap: false };
  return { onMap: true, p: stereographicUnchecked(u, pole, { x: 0, y: 0, z: 0 }) };
}

/** The point of the great circle from unit a to unit b (adjacent samples) a fraction s of the way. */
const between = (a: Quat, b: Quat, s: number): Quat =>
  Q.normalize(Q.add(Q.scale(a, 1 - s), Q.scale(b, s)));

/** Where, between an on-map sample a and an off-map sample b, the circle crosses the map's edge. */
function edgePoint(a: Quat, b: Quat, pole: Pole, radius: number): Vec3 {
  let lo = 0;
  let hi = 1;
  for (let i = 0; i < 30; i++) {
    const mid = (lo + hi) / 2;
    if (onMap(between(a, b, mid), pole, radius).onMap) lo = mid;
    else hi = mid;
  }
  const p = onMap(between(a, b, lo), pole, radius);
  return p.onMap ? p.p : V.ZERO3; // lo always stays on the map (a is)
}

/**
 * The projections of a path of unit quaternions, cut where it leaves the map: the runs of on-map
 * points, each run ending exactly on the map's edge where the path crosses it.
 */
export function clippedRuns(points: readonly Quat[], pole: Pole, radius = MAP_RADIUS): Vec3[][] {
  const runs: Vec3[][] = [];
  let run: Vec3[] = [];
  let last: Quat | undefined;
  let lastOn = false;
  for (const q of points) {
    const m = onMap(q, pole, radius);
    if (m.onMap) {
      if (last && !lastOn) run.push(edgePoint(q, last, pole, radius));
      run.push(m.p);
    } else if (last && lastOn) {
      run.push(edgePoint(last, q, pole, radius));
      runs.push(run);
      run = [];
    }
    last = q;
    lastOn = m.onMap;
  }
  if (run.length > 0) runs.push(run);
  return runs.filter((r) => r.length > 1);
}

/** n + 1 points of the great circle cos t·a + sin t·b, t from 0 to 2π (a, b orthonormal in R⁴). */
export function greatCircle(a: Quat, b: Quat, n = CIRCLE_SAMPLES): Quat[] {
  return Array.from({ length: n + 1 }, (_, i) => {
    const t = (2 * Math.PI * i) / n;
    return Q.add(Q.scale(a, Math.cos(t)), Q.scale(b, Math.sin(t)));
  });
}

/** True when the great circle through orthonormal a, b passes through the pole: it projects to a line. */
export const throughPole = (a: Quat, b: Quat, pole: Pole): boolean =>
  Math.abs(Q.dot(a, Q.fromScalar(pole)) ** 2 + Q.dot(b, Q.fromScalar(pole)) ** 2 - 1) < 1e-9;

/** One great circle of the grid: its name and the orthonormal pair that spans it. */
export interface GridCircle {
  readonly name: string;
  readonly a: Quat;
  readonly b: Quat;
}

const tilted = (degrees: number, axis: Vec3, other: Vec3): GridCircle => {
  const r = (degrees * Math.PI) / 180;
  return {
    name: `tilted ${degrees}° towards ${axis === V.X_AXIS ? 'i' : 'k'}`,
    a: Q.quat(Math.cos(r), axis.x * Math.sin(r), axis.y * Math.sin(r), axis.z * Math.sin(r)),
    b: Q.fromVector(other),
  };
};

/**
 * The grid: the circles of turns about x, y and z (through 1 and −1, so through either pole: lines),
 * the unit circles w = 0 in the (i, j), (j, k) and (k, i) planes, and two tilted circles that
 * miss both poles (circles).
 */
export const GRID: readonly GridCircle[] = [
  { name: 'turns about x', a: Q.IDENTITY, b: Q.I },
  { name: 'turns about y', a: Q.IDENTITY, b: Q.J },
  { name: 'turns about z', a: Q.IDENTITY, b: Q.K },
  { name: 'w = 0 in (i, j)', a: Q.I, b: Q.J },
  { name: 'w = 0 in (j, k)', a: Q.J, b: Q.K },
  { name: 'w = 0 in (k, i)', a: Q.K, b: Q.I },
  tilted(45, V.X_AXIS, V.Y_AXIS),
  tilted(60, V.Z_AXIS, V.X_AXIS),
];

/** The grid as drawn from `pole`: each circle's clipped runs, and whether it is a line. */
export function gridRuns(pole: Pole): { name: string; line: boolean; runs: Vec3[][] }[] {
  return GRID.map((c) => ({
    name: c.name,
    line: throughPole(c.a, c.b, pole),
    runs: clippedRuns(greatCircle(c.a, c.b), pole),
  }));
}

/** What the picture shows for a path state: every run already projected and clipped. */
export interface S3Figure {
  readonly q: Quat;
  readonly minusQ: Quat;
  readonly qAt: MapPoint;
  readonly minusQAt: MapPoint;
  /** The path so far (strong). */
  readonly path: Vec3[][];
  /** Turn: the whole great circle of turns about the axis (faint); else empty. */
  readonly circle: Vec3[][];
  /** Slerp: the way not taken, from q₀ to q₁ (faint); else empty. */
  readonly otherWay: Vec3[][];
  /** Slerp: the way taken, all of it from q₀ to q₁ (medium); else empty. */
  readonly chosenWay: Vec3[][];
  /**
   * Slerp: q₀, the end of the way taken and the end of the other way (opposite points: the same
   * rotation), and whether the way taken ends at q₁ as given (else at −q₁).
   */
  readonly ends?: {
    readonly q0: MapPoint;
    readonly end: MapPoint;
    readonly otherEnd: MapPoint;
    readonly endIsTo: boolean;
  };
}

/** The picture of state `s` projected from `pole` ("Spherical Interpolation"). */
export function s3Figure(s: PathState, pole: Pole): S3Figure {
  const q = pathEnd(s);
  const minusQ = Q.scale(q, -1);
  const spec = pathSpec(s);
  const none: Vec3[][] = [];
  const samples = s.mode === 'drag' ? s.drag.map((d) => Q.normalize(d)) : samplePath(spec, 180);
  let circle = none;
  let chosenWay = none;
  let otherWay = none;
  let ends: S3Figure['ends'];
  if (s.mode === 'turn') {
    circle = clippedRuns(
      samplePath({ kind: 'turn', axis: AXES[s.axis], degrees: 720 }, CIRCLE_SAMPLES),
      pole,
    );
  } else if (s.mode === 'slerp') {
    const way = (w: 'short' | 'long') =>
      samplePath({ kind: 'slerp', from: s.from, to: s.to, way: w, t: 1 }, CIRCLE_SAMPLES / 2);
    const chosen = way(s.way);
    const other = way(s.way === 'short' ? 'long' : 'short');
    const end = chosen[chosen.length - 1]!;
    chosenWay = clippedRuns(chosen, pole);
    otherWay = clippedRuns(other, pole);
    ends = {
      q0: onMap(chosen[0]!, pole),
      end: onMap(end, pole),
      otherEnd: onMap(other[other.length - 1]!, pole),
      endIsTo: Q.dot(end, s.to) >= 0,
    };
  }
  return {
    q,
    minusQ,
    qAt: onMap(q, pole),
    minusQAt: onMap(minusQ, pole),
    path: clippedRuns(samples, pole),
    circle,
    otherWay,
    chosenWay,
    ends,
  };
}

/** The distance in R⁴ from which a drag counts as having left its start (then may come back). */
export const AWAY = 0.05;
/** How near its start a drag must end to have come back (|q − q_start| in R⁴). */
export const BACK = 1e-3;

/** The 4-D distance |a − b| (so q and −q are 2 apart: the same rotation, opposite points). */
export const distance4 = (a: Quat, b: Quat): number => Q.length(Q.subtract(a, b));

/**
 * How far a camera must stand so a ball of `radius` fits the picture with `margin` to spare: its
 * half-angle asin(radius / d) must fit the smaller half-field of view.
 */
export function framingDistance(radius: number, fovY: number, aspect: number, margin = 1.02) {
  const halfY = fovY / 2;
  const halfX = Math.atan(Math.tan(halfY) * (aspect > 0 ? aspect : 1));
  return (radius * margin) / Math.sin(Math.min(halfY, halfX));
}
