// The action scene's numbers ("Action of a Quaternion" … "Interpretation"): q = (cos θ, v sin θ) from
// the dragged axis and the slider's θ, the point p and its image q p q⁻¹, the proof's split of p
// (along v, and w across it), the basis (v, ŵ, n̂), the angle from w to w′ MEASURED in the (ŵ, n̂)
// plane, and which part of the picture each proof panel's step talks about. Pure: no DOM, no three.js.
import {
  decompose,
  findBasis,
  fromAxisHalfAngle,
  rotatePoint,
  type Basis,
} from '../../math/action';
import type { Quat } from '../../math/quaternion';
import * as V from '../../math/vec3';
import type { Vec3 } from '../../math/vec3';
import { clampLatitude, wrapLongitude } from '../shared/sphere-angles';

/** The axis as longitude (about +Y, from +X towards −Z) and latitude (up from the XZ plane), radians. */
export interface AxisAngles {
  readonly lon: number;
  readonly lat: number;
}

/** The unit axis v for longitude and latitude (latitude clamped to ±85°). */
export function axisFromAngles(a: AxisAngles): Vec3 {
  const lat = clampLatitude(a.lat); // short of the poles, so ←/→ (longitude) always move the axis
  return V.vec3(Math.cos(lat) * Math.cos(a.lon), Math.sin(lat), -Math.cos(lat) * Math.sin(a.lon));
}

/** The axis moved by a drag or key step (radians): longitude wraps into (−π, π], latitude is clamped. */
export function moveAxis(a: AxisAngles, dLon: number, dLat: number): AxisAngles {
  return { lon: wrapLongitude(a.lon + dLon), lat: clampLatitude(a.lat + dLat) };
}

/** Everything the picture and the readouts show for one axis, θ and point. */
export interface ActionPicture {
  /** q = (cos θ, v sin θ) ("Action of a Quaternion"). */
  readonly q: Quat;
  readonly axis: Vec3;
  readonly halfAngle: number;
  readonly p: Vec3;
  /** p′ = q p q⁻¹, by the sandwich itself. */
  readonly image: Vec3;
  /** (p·v)v: the foot of p on the axis; stays put ("Action on v"). */
  readonly along: Vec3;
  /** w = p − (p·v)v, across the axis ("Finding a Basis"). */
  readonly perpendicular: Vec3;
  /** w′ = p′ − (p·v)v: the part across the axis after the turn ("Action on w"). */
  readonly perpendicularImage: Vec3;
  /** (v, ŵ, n̂) with n̂ = v × ŵ ("Finding a Basis"). */
  readonly basis: Basis;
  /** The angle from w to w′ in the (ŵ, n̂) plane, measured (atan2), unwrapped to the turn nearest 2θ. */
  readonly measuredTurn: number;
  /** |p′ − along| − |w|: the part across keeps its length (Lemma 5); ~1e-16. */
  readonly lengthChange: number;
}

/**
 * The picture's numbers: q from (axis, θ); p′ = q p q⁻¹ by rotatePoint; the split and the basis by
 * decompose and findBasis; the turn measured as atan2(w′·n̂, w′·ŵ) (so a wrong action would show).
 * The measured angle is only defined mod 360°; it is unwrapped to the value nearest 2θ.
 */
export function actionPicture(axis: Vec3, halfAngle: number, p: Vec3): ActionPicture {
  const q = fromAxisHalfAngle(axis, halfAngle);
  const image = rotatePoint(q, p);
  const { along, perpendicular } = decompose(p, axis);
  const basis = findBasis(p, axis);
  const perpendicularImage = V.subtract(image, along);
  const raw = Math.atan2(V.dot(perpendicularImage, basis.n), V.dot(perpendicularImage, basis.w));
  const turns = Math.round((2 * halfAngle - raw) / (2 * Math.PI));
  return {
    q,
    axis: basis.v,
    halfAngle,
    p,
    image,
    along,
    perpendicular,
    perpendicularImage,
    basis,
    measuredTurn: raw + 2 * Math.PI * turns,
    lengthChange: V.length(perpendicularImage) - V.length(perpendicular),
  };
}

/**
 * Points of the arc from w to w′ about the axis, drawn at the foot of p: along + |w|(cos φ ŵ + sin φ n̂)
 * for φ from 0 to the turn, `segments` + 1 points. A turn of 0 gives one repeated point.
 */
export function turnArc(pic: ActionPicture, turn: number, radius: number, segments = 64): Vec3[] {
  const out: Vec3[] = [];
  for (let i = 0; i <= segments; i++) {
    const phi = (turn * i) / segments;
    const dir = V.add(V.scale(pic.basis.w, Math.cos(phi)), V.scale(pic.basis.n, Math.sin(phi)));
    out.push(V.add(pic.along, V.scale(dir, radius)));
  }
  return out;
}

/** The parts of the picture a proof step can point at. */
export type ActionPart =
  'axis' | 'sandwich' | 'points' | 'along' | 'perpendicular' | 'basis' | 'turn';

/** What each highlighted part is called in the caption under the picture. */
export const PART_NAMES: Readonly<Record<ActionPart, string>> = {
  axis: 'the axis v and θ, which make q = (cos θ, v sin θ)',
  sandwich: 'p and p′ = q p q⁻¹ (scaling q changes nothing)',
  points: 'p and its image p′, both vectors of the same length',
  along: 'the part of p along v, which stays put',
  perpendicular: 'w, the part of p across the axis',
  basis: 'the basis (v, ŵ, n̂)',
  turn: 'w turned by 2θ in the (ŵ, n̂) plane',
};

/** Panel id → the part it is about, with step-level exceptions (step id → part). */
const PANELS: Readonly<
  Record<string, { part: ActionPart; steps?: Readonly<Record<string, ActionPart>> }>
> = {
  'lemma-1': { part: 'axis' },
  'lemma-2': { part: 'sandwich' },
  'lemma-3': { part: 'along' },
  'lemma-4': { part: 'points' },
  'lemma-5': { part: 'points' },
  theorem: {
    part: 'turn',
    steps: { 'lemma-1': 'axis', 'lemma-2': 'sandwich', homogeneous: 'points', 'lemma-5': 'points' },
  },
  'finding-a-basis': { part: 'basis', steps: { perpendicular: 'perpendicular', 'unit-v': 'axis' } },
  'action-on-v': { part: 'along' },
  'action-on-w': { part: 'turn', steps: { basis: 'basis', 'basis-2': 'basis' } },
  interpretation: {
    part: 'turn',
    steps: { perpendicular: 'perpendicular', 'perpendicular-distribute': 'perpendicular' },
  },
};

/** The part of the picture that a proof panel's step points at, or undefined for other panels. */
export function partForStep(
  derivation: string,
  stepId: string | undefined,
): ActionPart | undefined {
  const panel = PANELS[derivation];
  if (!panel) return undefined;
  return (stepId !== undefined && panel.steps?.[stepId]) || panel.part;
}

/** The derivation ids the scene follows. */
export const LINKED_PANELS: readonly string[] = Object.keys(PANELS);
