// The cardan-orders scene's logic, with no drawing ("Cardan Angles", "Cardan Interpolation"): two
// angle triples, each turned in an order the reader picks, give two orientations; they overlap when
// the rotations are the same, and then the quaternions are equal or opposite (q and −q).
import { EULER_ORDERS, eulerToMatrix, eulerToQuat, otherName } from '../../math/euler';
import type { EulerAngles, EulerFrame, EulerOrder } from '../../math/euler';
import { rotationAngleBetween } from '../../math/interpolation';
import type { Mat3 } from '../../math/mat3';
import * as Q from '../../math/quaternion';
import type { Quat } from '../../math/quaternion';
import { degToRad, radToDeg } from '../../widgets/numbers';

/** One triple in radians (the UI shows degrees): pitch about x, yaw about y, roll about z. */
export interface Triple {
  readonly pitch: number;
  readonly yaw: number;
  readonly roll: number;
}

/** One ghost object: its triple and the order its three turns are made in. */
export interface Ghost {
  readonly angles: Triple;
  readonly order: EulerOrder;
}

/** The scene's angle state: two ghosts and the frame both orders are read in. */
export interface CardanState {
  readonly a: Ghost;
  readonly b: Ghost;
  readonly frame: EulerFrame;
}

/** A triple from degrees (pitch, yaw, roll). */
export const tripleDeg = (pitch: number, yaw: number, roll: number): Triple => ({
  pitch: degToRad(pitch),
  yaw: degToRad(yaw),
  roll: degToRad(roll),
});

/** The math module's names: pitch = x, yaw = y, roll = z. */
export const toEulerAngles = (t: Triple): EulerAngles => ({ x: t.pitch, y: t.yaw, z: t.roll });

/** The unit quaternion of a ghost (src/math's eulerToQuat). */
export const ghostQuat = (g: Ghost, frame: EulerFrame): Quat =>
  eulerToQuat(toEulerAngles(g.angles), g.order, frame);

/** The rotation matrix of a ghost (src/math's eulerToMatrix, row-major). */
export const ghostMatrix = (g: Ghost, frame: EulerFrame): Mat3 =>
  eulerToMatrix(toEulerAngles(g.angles), g.order, frame);

/**
 * Two orientations closer than this (radians of turn between them) count as the same: far below
 * what the eye sees, far above the rounding of a product of three half-angle sines and cosines.
 */
export const SAME_TOLERANCE = 1e-9;

/** How the two quaternions relate: the same, opposite (same rotation, −q), or different rotations. */
export type Relation = 'equal' | 'opposite' | 'different';

/** Everything the readouts show about the two ghosts. */
export interface Comparison {
  readonly qa: Quat;
  readonly qb: Quat;
  readonly ma: Mat3;
  readonly mb: Mat3;
  /** True when the two ghosts have the same orientation (they overlap in the picture). */
  readonly overlap: boolean;
  readonly relation: Relation;
  /** The turn (radians, [0, π]) that takes A's orientation to B's; 0 when they overlap. */
  readonly angleBetween: number;
  /** The largest entry of |M_A − M_B|. */
  readonly matrixGap: number;
}

/** Compares the two ghosts: overlap (same orientation), the sign relation, and how far apart. */
export function compare(s: CardanState): Comparison {
  const qa = ghostQuat(s.a, s.frame);
  const qb = ghostQuat(s.b, s.frame);
  const ma = ghostMatrix(s.a, s.frame);
  const mb = ghostMatrix(s.b, s.frame);
  const angleBetween = rotationAngleBetween(qa, qb);
  const overlap = angleBetween <= SAME_TOLERANCE;
  const relation: Relation = !overlap ? 'different' : Q.dot(qa, qb) >= 0 ? 'equal' : 'opposite';
  let matrixGap = 0;
  for (let i = 0; i < 9; i++) matrixGap = Math.max(matrixGap, Math.abs(ma[i]! - mb[i]!));
  return { qa, qb, ma, mb, overlap, relation, angleBetween: overlap ? 0 : angleBetween, matrixGap };
}

/** How many different orientations the six orders make of one triple (1: the order does not matter). */
export function distinctOrientations(t: Triple, frame: EulerFrame): number {
  const found: Quat[] = [];
  for (const order of EULER_ORDERS) {
    const q = eulerToQuat(toEulerAngles(t), order, frame);
    if (!found.some((p) => rotationAngleBetween(p, q) <= SAME_TOLERANCE)) found.push(q);
  }
  return found.length;
}

const fmt = (radians: number): string => {
  const d = radToDeg(radians);
  const r = Math.round(d * 10) / 10;
  return `${Math.abs(r) < 0.05 ? '0.0' : r.toFixed(1).replace('-', '\u2212')}°`;
};

/** The live message under the picture: overlap or not, and what the signs say. */
export function comparisonMessage(s: CardanState, c: Comparison): string {
  if (c.overlap) {
    const signs =
      c.relation === 'equal'
        ? 'the quaternions are equal too.'
        : 'the quaternions are equal up to sign: q_B = −q_A, the same rotation.';
    return `Same orientation: the two objects overlap. Equal matrices, and ${signs}`;
  }
  const orders =
    s.a.order === s.b.order ? '' : ` (A turns in order ${s.a.order}, B in order ${s.b.order})`;
  return `Different orientations${orders}: a turn of ${fmt(c.angleBetween)} takes A onto B.`;
}

/** A line about one triple: does the order of its three turns matter? */
export function orderNote(name: string, t: Triple, frame: EulerFrame): string {
  const n = distinctOrientations(t, frame);
  if (n === 1) return `Triple ${name}: all six orders give the same orientation.`;
  return `Triple ${name}: the six orders give ${n} different orientations. The order matters.`;
}

/** The slide's second name of a triple (see otherName in src/math/euler.ts): the same pose. */
export function otherTriple(t: Triple, order: EulerOrder): Triple {
  const { x, y, z } = otherName(toEulerAngles(t), order);
  return { pitch: x, yaw: y, roll: z };
}

/** A named starting point for the scene. */
export interface Preset {
  readonly label: string;
  readonly state: CardanState;
}

/** The slide's example first: (pitch 180°, yaw 180°, roll 0) against (0, 0, 180°). */
export const PRESETS: readonly Preset[] = [
  {
    label: 'Slide: (180°, 180°, 0) against (0, 0, 180°)',
    state: {
      a: { angles: tripleDeg(180, 180, 0), order: 'XYZ' },
      b: { angles: tripleDeg(0, 0, 180), order: 'XYZ' },
      frame: 'extrinsic',
    },
  },
  {
    label: 'Same three angles, two orders',
    state: {
      a: { angles: tripleDeg(30, 45, 60), order: 'XYZ' },
      b: { angles: tripleDeg(30, 45, 60), order: 'ZYX' },
      frame: 'extrinsic',
    },
  },
  {
    label: 'Two names for one pose',
    state: {
      a: { angles: tripleDeg(30, 40, 50), order: 'XYZ' },
      b: { angles: otherTriple(tripleDeg(30, 40, 50), 'XYZ'), order: 'XYZ' },
      frame: 'extrinsic',
    },
  },
];
