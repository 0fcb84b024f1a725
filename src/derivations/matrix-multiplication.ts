// "Left-Multiplication" and "Right-Multiplication": q p and p q⁻¹ expanded term by term into the
// matrices L(q) and R(q⁻¹). Points are p = (px, py, pz, pw), w LAST as on the slides, so every
// value here is the homogeneous tuple [i, j, k, 1] = [x, y, z, w] of a quaternion.
import * as M4 from '../math/mat4';
import * as Q from '../math/quaternion';
import { quatEdge, quatInputs, withUnitQuat } from './action-common';
import { chain, qmul, qsum } from './helpers';
import {
  entries,
  h,
  hlProduct,
  hlRows,
  joinSigned,
  L_MATRIX,
  matrixTex,
  P_INPUTS,
  P_TERMS,
  pOf,
  pVec,
  q,
  qc,
  Q_TERMS,
  R_MATRIX,
  rows,
  sumOf,
  TABLE,
  tableValue,
  type Term,
  unitTex,
  UNITS,
  XYZW,
} from './matrix-terms';
import type { Derivation, Inputs } from './types';

/** q p = L(q) p, expanded term by term ("Left-Multiplication"). */
export const leftMultiplication: Derivation = {
  id: 'left-multiplication',
  title: 'Left-multiplication as a matrix L(q)',
  slide: 'Left-Multiplication',
  components: XYZW,
  inputs: [...quatInputs('q', 'q'), ...P_INPUTS],
  steps: chain(
    (v) => h(Q.multiply(q(v), pOf(v))),
    [
      {
        id: 'sums',
        name: '(xi + yj + zk + w)(px i + py j + pz k + pw)',
        tex: 'qp = (xi + yj + zk + w) * (p_x i + p_y j + p_z k + p_w)',
        why: 'write both as sums; the point $p = (p_x, p_y, p_z, p_w)$ has $w$ last ("Quaternion to Matrix")',
        value: (v) => h(Q.multiply(sumOf(Q_TERMS, v), sumOf(P_TERMS, v))),
      },
      {
        id: 'expand',
        name: 'the 16 products xi·pxi + xi·pyj + … + w·pw',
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
        name: 'the 16 terms scalars first, x·px i² + x·py ij + …',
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
        name: 'the 16 terms with i², ij, … worked out',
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
        name: 'the four sums (w·px − z·py + y·pz + x·pw)i + …',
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
        name: 'L(q)p',
        tex: '= \\hl{' + matrixTex(L_MATRIX) + '}',
        why: 'the same four sums, as a matrix $L(q)$ times the column $p$',
        value: (v) => [...M4.apply(entries(L_MATRIX, v), pVec(v))],
      },
    ],
    'qp',
  ),
  edgeNames: ['q = 1', 'q = 0', 'q = i, p = 1', 'p a vector'],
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
/** "−p_x i x i": the sign of the q⁻¹ term, then p's coefficient and unit, then q⁻¹'s. */
const rTerm = (b: string, a: string, tail: string): string =>
  a.startsWith('-') ? `-${b}${tail.replace('#', a.slice(1))}` : `${b}${tail.replace('#', a)}`;

/** p q⁻¹ = R(q⁻¹) p for a unit q, expanded term by term ("Right-Multiplication", ERRATA #5). */
export const rightMultiplication: Derivation = {
  id: 'right-multiplication',
  title: 'Right-multiplication by q⁻¹ as a matrix R(q⁻¹)',
  slide: 'Right-Multiplication',
  components: XYZW,
  inputs: [...quatInputs('q', 'q'), ...P_INPUTS],
  normalizeInputs: (v) => withUnitQuat(v, 'q'),
  steps: chain(
    (v) => h(Q.multiply(pOf(v), Q.inverse(q(v)))),
    [
      {
        id: 'sums',
        name: '(px i + py j + pz k + pw)(−xi − yj − zk + w)',
        tex: 'pq^{-1} = (p_x i + p_y j + p_z k + p_w) * (-xi - yj - zk + w)',
        why: '$q^{-1} = q^* = (w, -x, -y, -z)$ for a unit $q$',
        value: (v) => h(Q.multiply(sumOf(P_TERMS, v), sumOf(QINV_TERMS, v))),
        slide: {
          name: 'p times the slide’s (xi − yj − zk + w)',
          number: 5,
          slideTex: 'pq^{-1} = (p_x i + p_y j + p_z k + p_w) * (\\hl{xi} - yj - zk + w)',
          note: 'the slide writes q⁻¹ as (xi − yj − zk + w); correct is q⁻¹ = q* = (−xi − yj − zk + w) for a unit q (its own next line already uses −x).',
          value: (v) => h(Q.multiply(sumOf(P_TERMS, v), Q.quat(q(v).w, q(v).x, -q(v).y, -q(v).z))),
        },
      },
      {
        id: 'expand',
        name: 'the 16 products −pxi·xi − pxi·yj − … + pw·w',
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
        name: 'the 16 terms scalars first, −px·x i² − px·y ij − …',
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
        name: 'the 16 terms with i², ij, … worked out',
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
        name: 'the four sums (w·px − z·py + y·pz − x·pw)i + …',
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
          name: 'the slide’s four sums, the k sum ending + w·pw',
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
        name: 'R(q⁻¹)p',
        tex: '= \\hl{' + matrixTex(R_MATRIX) + '}',
        why: 'the same four sums, as a matrix $R(q^{-1})$ times the column $p$',
        value: (v) => [...M4.apply(entries(R_MATRIX, v), pVec(v))],
      },
    ],
    'pq⁻¹',
  ),
  edgeNames: ['q = 1', 'q = i, p = 1', 'q = k', 'p a vector'],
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
