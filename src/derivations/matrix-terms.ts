// The term machinery of "Left-Multiplication" and "Right-Multiplication": the units 1, i, j, k, the
// slides' table of their products, and the TeX of four-row expansions; with the point p, q, L(q),
// R(q⁻¹) and the typeset matrices that "Full Action" and "Rot. Matrix to Quaternion" use too. Points are p = (px, py, pz, pw),
// w LAST as on the slides, so values are homogeneous tuples [i, j, k, 1] = [x, y, z, w].
import * as M4 from '../math/mat4';
import * as Q from '../math/quaternion';
import { quatIn } from './action-common';
import { qsum } from './helpers';
import type { InputSpec, Inputs } from './types';

/** The units of a quaternion written as a sum: 1, i, j, k. */
export type Unit = '1' | 'i' | 'j' | 'k';
/** Each unit as a quaternion. */
export const UNITS: Readonly<Record<Unit, Q.Quat>> = { '1': Q.IDENTITY, i: Q.I, j: Q.J, k: Q.K };
/** How the tuples of h are named on screen: (x, y, z, w), the slides' p = (px, py, pz, pw). */
export const XYZW: readonly string[] = ['x', 'y', 'z', 'w'];
/** A quaternion as the homogeneous tuple [x, y, z, w] (coefficients of i, j, k, 1). */
export const h = (q: Q.Quat): number[] => [q.x, q.y, q.z, q.w];
/** One factor's terms: [coefficient name as typeset, its value, its unit]. */
export type Term = readonly [string, (v: Inputs) => number, Unit];
/** Reads input `name` (0 if missing). */
export const num =
  (name: string) =>
  (v: Inputs): number =>
    v[name] ?? 0;
export const unitTex = (u: Unit): string => (u === '1' ? '' : u);
/** The slides' table of unit products, as written, e.g. "ik = −j". */
export const TABLE: Readonly<Record<string, string>> = {
  ii: '-1', ij: 'k', ik: '-j', i1: 'i', ji: '-k', jj: '-1', jk: 'i', j1: 'j',
  ki: 'j', kj: '-i', kk: '-1', k1: 'k', '1i': 'i', '1j': 'j', '1k': 'k', '11': '1',
}; // prettier-ignore
/** A signed unit as written in the table ("−j") as a quaternion. */
export function tableValue(entry: string): Q.Quat {
  const negative = entry.startsWith('-');
  const u = UNITS[(negative ? entry.slice(1) : entry) as Unit];
  return negative ? Q.scale(u, -1) : u;
}
/** The unit product as the slides write it before the table: "i^2", "ij", "i", "". */
function productTex(a: Unit, b: Unit): string {
  if (a === b && a !== '1') return `${a}^2`;
  return unitTex(a) + unitTex(b);
}
/** Joins signed terms "−a", "b" into "−a + b − c". */
export function joinSigned(terms: readonly string[]): string {
  return terms
    .map((t, k) => (k === 0 ? t : t.startsWith('-') ? ` - ${t.slice(1)}` : ` + ${t}`))
    .join('');
}
/** Rows of a four-line expansion, as one aligned block. */
export const rows = (lines: readonly string[]): string =>
  `\\begin{aligned}[t] ${lines.map((l) => `&${l}`).join(' + \\\\ ')} \\end{aligned}`;
/** The same block, all of it marked as changed. */
export const hlRows = (lines: readonly string[]): string => `\\hl{${rows(lines)}}`;
/** A unit product marked as changed, or nothing for 1·1. */
export const hlProduct = (a: Unit, b: Unit): string =>
  productTex(a, b) ? `\\hl{${productTex(a, b)}}` : '';
/** The sum of a factor's terms, coefficient times unit. */
export const sumOf = (terms: readonly Term[], v: Inputs): Q.Quat =>
  qsum(...terms.map(([, c, u]) => Q.scale(UNITS[u], c(v))));
/** A matrix of entries, typeset row by row. */
export const bmatrix = (m: readonly (readonly string[])[]): string =>
  `\\begin{bmatrix} ${m.map((r) => r.join(' & ')).join(' \\\\ ')} \\end{bmatrix}`;
/** The column p = (p_x, p_y, p_z, p_w), typeset. */
export const P_TEX = bmatrix([['p_x'], ['p_y'], ['p_z'], ['p_w']]);
/** A 4×4 matrix of entries times the column p, typeset. */
export const matrixTex = (m: readonly (readonly string[])[]): string => `${bmatrix(m)} ${P_TEX}`;

/** The point p = p_x i + p_y j + p_z k + p_w, term by term. */
export const P_TERMS: readonly Term[] = [
  ['p_x', num('px'), 'i'],
  ['p_y', num('py'), 'j'],
  ['p_z', num('pz'), 'k'],
  ['p_w', num('pw'), '1'],
];
/** Input specs for p_x, p_y, p_z, p_w. */
export const P_INPUTS: InputSpec[] = ['x', 'y', 'z', 'w'].map((c) => ({
  name: `p${c}`,
  tex: `p_${c}`,
  min: -2,
  max: 2,
}));
/** p as a quaternion (w, x, y, z) = (p_w, p_x, p_y, p_z). */
export const pOf = (v: Inputs): Q.Quat =>
  Q.quat(num('pw')(v), num('px')(v), num('py')(v), num('pz')(v));
/** p as the homogeneous column [p_x, p_y, p_z, p_w]. */
export const pVec = (v: Inputs): M4.Vec4 => [
  num('px')(v),
  num('py')(v),
  num('pz')(v),
  num('pw')(v),
];
/** The quaternion q of the inputs qw, qx, qy, qz. */
export const q = (v: Inputs): Q.Quat => quatIn(v, 'q');
/** One component of q, as an input reader. */
export const qc =
  (c: 'w' | 'x' | 'y' | 'z') =>
  (v: Inputs): number =>
    q(v)[c];

/** q = xi + yj + zk + w, term by term. */
export const Q_TERMS: readonly Term[] = [
  ['x', qc('x'), 'i'],
  ['y', qc('y'), 'j'],
  ['z', qc('z'), 'k'],
  ['w', qc('w'), '1'],
];
/** The slide's L(q), entry by entry. */
export const L_MATRIX = [
  ['w', '-z', 'y', 'x'],
  ['z', 'w', '-x', 'y'],
  ['-y', 'x', 'w', 'z'],
  ['-x', '-y', '-z', 'w'],
];
/** The slide's R(q⁻¹) for a unit q, entry by entry. */
export const R_MATRIX = [
  ['w', '-z', 'y', '-x'],
  ['z', 'w', '-x', '-y'],
  ['-y', 'x', 'w', '-z'],
  ['x', 'y', 'z', 'w'],
];
/** Evaluates a matrix of entries "w", "−z", … at q. */
export function entries(m: readonly (readonly string[])[], v: Inputs): M4.Mat4 {
  const vals = m.flat().map((e) => (e.startsWith('-') ? -q(v)[e.slice(1) as 'w'] : q(v)[e as 'w']));
  return vals as unknown as M4.Mat4;
}
