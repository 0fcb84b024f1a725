// "Left-Multiplication" and "Right-Multiplication": q p and p q⁻¹ expanded term by term into the
// matrices L(q) and R(q⁻¹). Points are p = (px, py, pz, pw), w LAST as on the slides, so every
// value here is the homogeneous tuple [i, j, k, 1] = [x, y, z, w] of a quaternion.
import * as M4 from '../math/mat4';
import * as Q from '../math/quaternion';
import { quatEdge, quatIn, quatInputs, withUnitQuat } from './action-common';
import { chain, qmul, qsum } from './helpers';
import type { Derivation, InputSpec, Inputs } from './types';

type Unit = '1' | 'i' | 'j' | 'k';
const UNITS: Readonly<Record<Unit, Q.Quat>> = { '1': Q.IDENTITY, i: Q.I, j: Q.J, k: Q.K };
/** A quaternion as the homogeneous tuple [x, y, z, w] (coefficients of i, j, k, 1). */
const h = (q: Q.Quat): number[] => [q.x, q.y, q.z, q.w];
/** One factor's terms: [coefficient name as typeset, its value, its unit]. */
type Term = readonly [string, (v: Inputs) => number, Unit];
const num =
  (name: string) =>
  (v: Inputs): number =>
    v[name] ?? 0;
const unitTex = (u: Unit): string => (u === '1' ? '' : u);
/** The slides' table of unit products, as written, e.g. "ik = −j". */
const TABLE: Readonly<Record<string, string>> = {
  ii: '-1', ij: 'k', ik: '-j', i1: 'i', ji: '-k', jj: '-1', jk: 'i', j1: 'j',
  ki: 'j', kj: '-i', kk: '-1', k1: 'k', '1i': 'i', '1j': 'j', '1k': 'k', '11': '1',
}; // prettier-ignore
/** A signed unit as written in the table ("−j") as a quaternion. */
function tableValue(entry: string): Q.Quat {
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
function joinSigned(terms: readonly string[]): string {
  return terms
    .map((t, k) => (k === 0 ? t : t.startsWith('-') ? ` - ${t.slice(1)}` : ` + ${t}`))
    .join('');
}
/** Rows of a four-line expansion, as one aligned block. */
const rows = (lines: readonly string[]): string =>
  `\\begin{aligned}[t] ${lines.map((l) => `&${l}`).join(' + \\\\ ')} \\end{aligned}`;
/** The same block, all of it marked as changed. */
const hlRows = (lines: readonly string[]): string => `\\hl{${rows(lines)}}`;
/** A unit product marked as changed, or nothing for 1·1. */
const hlProduct = (a: Unit, b: Unit): string =>
  productTex(a, b) ? `\\hl{${productTex(a, b)}}` : '';
const sumOf = (terms: readonly Term[], v: Inputs): Q.Quat =>
  qsum(...terms.map(([, c, u]) => Q.scale(UNITS[u], c(v))));
const matrixTex = (m: readonly (readonly string[])[]): string =>
  `\\begin{bmatrix} ${m.map((r) => r.join(' & ')).join(' \\\\ ')} \\end{bmatrix} \\begin{bmatrix} p_x \\\\ p_y \\\\ p_z \\\\ p_w \\end{bmatrix}`;

const P_TERMS: readonly Term[] = [
  ['p_x', num('px'), 'i'],
  ['p_y', num('py'), 'j'],
  ['p_z', num('pz'), 'k'],
  ['p_w', num('pw'), '1'],
];
const P_INPUTS: InputSpec[] = ['x', 'y', 'z', 'w'].map((c) => ({
  name: `p${c}`,
  tex: `p_${c}`,
  min: -2,
  max: 2,
}));
const pOf = (v: Inputs): Q.Quat => Q.quat(num('pw')(v), num('px')(v), num('py')(v), num('pz')(v));
const pVec = (v: Inputs): M4.Vec4 => [num('px')(v), num('py')(v), num('pz')(v), num('pw')(v)];
const q = (v: Inputs): Q.Quat => quatIn(v, 'q');
const qc =
  (c: 'w' | 'x' | 'y' | 'z') =>
  (v: Inputs): number =>
    q(v)[c];

const Q_TERMS: readonly Term[] = [
  ['x', qc('x'), 'i'],
  ['y', qc('y'), 'j'],
  ['z', qc('z'), 'k'],
  ['w', qc('w'), '1'],
];
/** The slide's L(q), entry by entry: [tex, value]. */
const L_MATRIX = [
  ['w', '-z', 'y', 'x'],
  ['z', 'w', '-x', 'y'],
  ['-y', 'x', 'w', 'z'],
  ['-x', '-y', '-z', 'w'],
];
/** Evaluates a matrix of entries "w", "−z", … at q. */
function entries(m: readonly (readonly string[])[], v: Inputs): M4.Mat4 {
  const vals = m.flat().map((e) => (e.startsWith('-') ? -q(v)[e.slice(1) as 'w'] : q(v)[e as 'w']));
  return vals as unknown as M4.Mat4;
}

/** q p = L(q) p, expanded term by term ("Left-Multiplication"). */
export const leftMultiplication: Derivation = {
  id: 'left-multiplication',
  title: 'Left-multiplication as a matrix L(q)',
  slide: 'Left-Multiplication',
  inputs: [...quatInputs('q', 'q'), ...P_INPUTS],
  steps: chain(
    (v) => h(Q.multiply(q(v), pOf(v))),
    [
      {
        id: 'sums',
        tex: 'qp = (xi + yj + zk + w) * (p_x i + p_y j + p_z k + p_w)',
        why: 'write both as sums; the point $p = (p_x, p_y, p_z, p_w)$ has $w$ last ("Quaternion to Matrix")',
        value: (v) => h(Q.multiply(sumOf(Q_TERMS, v), sumOf(P_TERMS, v))),
      },
      {
        id: 'expand',
        tex:
          '= ' +
          hlRows(
            Q_TERMS.map(([a, , ua]) =>
              P_TERMS.map(([b, , ub]) => `${a}${unitTex(ua)}${b}${unitTex(ub)}`).join(' + '),
            ),
          ),
        why: 'multiply out: every term of $q$ times every term of $p$',
        value: (v) =>
          h(
            qsum(
              ...Q_TERMS.flatMap(([, a, ua]) =>
                P_TERMS.map(([, b, ub]) =>
                  qmul(Q.fromScalar(a(v)), UNITS[ua], Q.fromScalar(b(v)), UNITS[ub]),
                ),
              ),
            ),
          ),
      },
      {
        id: 'scalars-out',
        tex:
          '= ' +
          rows(
            Q_TERMS.map(([a, , ua]) =>
              P_TERMS.map(([b, , ub]) => `${a}${b}${hlProduct(ua, ub)}`).join(' + '),
            ),
          ),
        why: 'the scalars $p_x, \\ldots$ commute with $i, j, k$',
        value: (v) =>
          h(
            qsum(
              ...Q_TERMS.flatMap(([, a, ua]) =>
                P_TERMS.map(([, b, ub]) => Q.scale(qmul(UNITS[ua], UNITS[ub]), a(v) * b(v))),
              ),
            ),
          ),
      },
      {
        id: 'units',
        tex:
          '= ' +
          rows(
            Q_TERMS.map(([a, , ua]) =>
              P_TERMS.map(([b, , ub]) => `${a}${b}(\\hl{${TABLE[ua + ub]}})`).join(' + '),
            ),
          ),
        why: '$i^2 = j^2 = k^2 = -1$, $ij = k = -ji$, $jk = i = -kj$, $ki = j = -ik$',
        value: (v) =>
          h(
            qsum(
              ...Q_TERMS.flatMap(([, a, ua]) =>
                P_TERMS.map(([, b, ub]) => Q.scale(tableValue(TABLE[ua + ub]!), a(v) * b(v))),
              ),
            ),
          ),
      },
      {
        id: 'collect',
        tex:
          '= ' +
          hlRows([
            '(wp_x - zp_y + yp_z + xp_w)(i)',
            '(zp_x + wp_y - xp_z + yp_w)(j)',
            '(-yp_x + xp_y + wp_z + zp_w)(k)',
            '(-xp_x - yp_y - zp_z + wp_w)(1)',
          ]),
        why: 'collect the $i$, $j$, $k$ and $1$ terms',
        value: (v) => {
          const { w, x, y, z } = q(v);
          const [px, py, pz, pw] = pVec(v);
          return [
            w * px - z * py + y * pz + x * pw,
            z * px + w * py - x * pz + y * pw,
            -y * px + x * py + w * pz + z * pw,
            -x * px - y * py - z * pz + w * pw,
          ];
        },
      },
      {
        id: 'matrix',
        tex: '= \\hl{' + matrixTex(L_MATRIX) + '}',
        why: 'the same four sums, as a matrix $L(q)$ times the column $p$',
        value: (v) => [...M4.apply(entries(L_MATRIX, v), pVec(v))],
      },
    ],
  ),
  edges: [
    { ...quatEdge('q', 1, 0, 0, 0), px: 1, py: 2, pz: 3, pw: 1 },
    { ...quatEdge('q', 0, 0, 0, 0), px: 1, py: 2, pz: 3, pw: 1 },
    { ...quatEdge('q', 0, 1, 0, 0), px: 0, py: 0, pz: 0, pw: 1 },
    { ...quatEdge('q', 0.5, -0.5, 0.5, -0.5), px: -1, py: 0, pz: 2, pw: 0 },
  ],
};

/** The slide's q⁻¹ = (−xi − yj − zk + w): the terms of q* (ERRATA #5: the slide's first sign is +). */
const QINV_TERMS: readonly Term[] = [
  ['-x', (v) => -q(v).x, 'i'],
  ['-y', (v) => -q(v).y, 'j'],
  ['-z', (v) => -q(v).z, 'k'],
  ['w', qc('w'), '1'],
];
const R_MATRIX = [
  ['w', '-z', 'y', '-x'],
  ['z', 'w', '-x', '-y'],
  ['-y', 'x', 'w', '-z'],
  ['x', 'y', 'z', 'w'],
];
/** "−p_x i x i": the sign of the q⁻¹ term, then p's coefficient and unit, then q⁻¹'s. */
const rTerm = (b: string, a: string, tail: string): string =>
  a.startsWith('-') ? `-${b}${tail.replace('#', a.slice(1))}` : `${b}${tail.replace('#', a)}`;

/** p q⁻¹ = R(q⁻¹) p for a unit q, expanded term by term ("Right-Multiplication", ERRATA #5). */
export const rightMultiplication: Derivation = {
  id: 'right-multiplication',
  title: 'Right-multiplication by q⁻¹ as a matrix R(q⁻¹)',
  slide: 'Right-Multiplication',
  inputs: [...quatInputs('q', 'q'), ...P_INPUTS],
  normalizeInputs: (v) => withUnitQuat(v, 'q'),
  steps: chain(
    (v) => h(Q.multiply(pOf(v), Q.inverse(q(v)))),
    [
      {
        id: 'sums',
        tex: 'pq^{-1} = (p_x i + p_y j + p_z k + p_w) * (-xi - yj - zk + w)',
        why: '$q^{-1} = q^* = (w, -x, -y, -z)$ for a unit $q$',
        value: (v) => h(Q.multiply(sumOf(P_TERMS, v), sumOf(QINV_TERMS, v))),
        slide: {
          number: 5,
          slideTex: 'pq^{-1} = (p_x i + p_y j + p_z k + p_w) * (\\hl{xi} - yj - zk + w)',
          note: 'the slide writes q⁻¹ as (xi − yj − zk + w); correct is q⁻¹ = q* = (−xi − yj − zk + w) for a unit q (its own next line already uses −x).',
          value: (v) => h(Q.multiply(sumOf(P_TERMS, v), Q.quat(q(v).w, q(v).x, -q(v).y, -q(v).z))),
        },
      },
      {
        id: 'expand',
        tex:
          '= ' +
          hlRows(
            P_TERMS.map(([b, , ub]) =>
              joinSigned(
                QINV_TERMS.map(([a, , ua]) =>
                  rTerm(b, a, `${unitTex(ub)} #${unitTex(ua)}`).replace(/ (?=[ijk]?$)/, ''),
                ),
              ),
            ),
          ),
        why: 'multiply out: every term of $p$ times every term of $q^{-1}$',
        value: (v) =>
          h(
            qsum(
              ...P_TERMS.flatMap(([, b, ub]) =>
                QINV_TERMS.map(([, a, ua]) =>
                  qmul(Q.fromScalar(b(v)), UNITS[ub], Q.fromScalar(a(v)), UNITS[ua]),
                ),
              ),
            ),
          ),
      },
      {
        id: 'scalars-out',
        tex:
          '= ' +
          rows(
            P_TERMS.map(([b, , ub]) =>
              joinSigned(
                QINV_TERMS.map(([a, , ua]) =>
                  rTerm(b, a, ` #${hlProduct(ub, ua) ? ' ' + hlProduct(ub, ua) : ''}`),
                ),
              ),
            ),
          ),
        why: 'the scalars commute with $i, j, k$',
        value: (v) =>
          h(
            qsum(
              ...P_TERMS.flatMap(([, b, ub]) =>
                QINV_TERMS.map(([, a, ua]) => Q.scale(qmul(UNITS[ub], UNITS[ua]), b(v) * a(v))),
              ),
            ),
          ),
      },
      {
        id: 'units',
        tex:
          '= ' +
          rows(
            P_TERMS.map(([b, , ub]) =>
              joinSigned(QINV_TERMS.map(([a, , ua]) => rTerm(b, a, ` #(\\hl{${TABLE[ub + ua]}})`))),
            ),
          ),
        why: '$i^2 = j^2 = k^2 = -1$, $ij = k = -ji$, $jk = i = -kj$, $ki = j = -ik$',
        value: (v) =>
          h(
            qsum(
              ...P_TERMS.flatMap(([, b, ub]) =>
                QINV_TERMS.map(([, a, ua]) => Q.scale(tableValue(TABLE[ub + ua]!), b(v) * a(v))),
              ),
            ),
          ),
      },
      {
        id: 'collect',
        tex:
          '= ' +
          hlRows([
            '(wp_x - zp_y + yp_z - xp_w)(i)',
            '(zp_x + wp_y - xp_z - yp_w)(j)',
            '(-yp_x + xp_y + wp_z - zp_w)(k)',
            '(xp_x + yp_y + zp_z + wp_w)(1)',
          ]),
        why: 'collect the $i$, $j$, $k$ and $1$ terms',
        value: (v) => collectR(v, false),
        slide: {
          number: 5,
          slideTex:
            '= ' +
            rows([
              '(wp_x - zp_y + yp_z - xp_w)(i)',
              '(zp_x + wp_y - xp_z - yp_w)(j)',
              '(-yp_x + xp_y + wp_z \\hl{+ wp_w})(k)',
              '(xp_x + yp_y + zp_z + wp_w)(1)',
            ]),
          note: 'the slide ends the k-term with "+ wp_w"; correct is "− zp_w" (from −p_w z k); the slide\u2019s final matrix is right.',
          value: (v) => collectR(v, true),
        },
      },
      {
        id: 'matrix',
        tex: '= \\hl{' + matrixTex(R_MATRIX) + '}',
        why: 'the same four sums, as a matrix $R(q^{-1})$ times the column $p$',
        value: (v) => [...M4.apply(entries(R_MATRIX, v), pVec(v))],
      },
    ],
  ),
  edges: [
    { ...quatEdge('q', 1, 0, 0, 0), px: 1, py: 2, pz: 3, pw: 1 },
    { ...quatEdge('q', 0, 1, 0, 0), px: 0, py: 0, pz: 0, pw: 1 },
    { ...quatEdge('q', 0, 0, 0, 1), px: 1, py: 0, pz: 0, pw: 2 },
    { ...quatEdge('q', 0.5, -0.5, 0.5, -0.5), px: -1, py: 0, pz: 2, pw: 0 },
  ],
};

/** The collected four sums of p q⁻¹; `slide` uses the slide's k-term "+ wp_w". */
function collectR(v: Inputs, slide: boolean): number[] {
  const { w, x, y, z } = q(v);
  const [px, py, pz, pw] = pVec(v);
  const kLast = slide ? w * pw : -z * pw;
  return [
    w * px - z * py + y * pz - x * pw,
    z * px + w * py - x * pz - y * pw,
    -y * px + x * py + w * pz + kLast,
    x * px + y * py + z * pz + w * pw,
  ];
}
