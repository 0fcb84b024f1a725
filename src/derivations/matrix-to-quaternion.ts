// "Rot. Matrix to Quaternion": read w from the trace, then x, y, z from the off-diagonal
// differences, corrected per ERRATA #6 (4w, not 2w), and the robust way near 180° (w → 0).
import * as M3 from '../math/mat3';
import * as M4 from '../math/mat4';
import * as Q from '../math/quaternion';
import { fromRotationMatrix, TRACE_FORMULA_MIN_W } from '../math/rotation-matrix';
import { assume, quatEdge, quatInputs, withUnitQuat } from './action-common';
import { chain, qt, WXYZ } from './helpers';
import { slideLeftMatrix, slideRightInverseMatrix, unitForm } from './matrix-full-action';
import { bmatrix, q } from './matrix-terms';
import type { Derivation, Inputs } from './types';

/** q as a unit quaternion with w ≥ 0: q and −q give the same R (ERRATA #4), and the root below is ≥ 0. */
function normalize(v: Inputs): Record<string, number> {
  const u = withUnitQuat(v, 'q');
  return (u['qw'] ?? 0) < 0
    ? { ...u, qw: -u['qw']!, qx: -u['qx']!, qy: -u['qy']!, qz: -u['qz']! }
    : u;
}
/** The rotation matrix R = L(q) R(q⁻¹) from "Full Action", computed by multiplying the two matrices. */
const R = (v: Inputs): M4.Mat4 => M4.multiply(slideLeftMatrix(q(v)), slideRightInverseMatrix(q(v)));
/** a_rc of R, 1-based as on the slide. */
const a = (v: Inputs, r: number, c: number): number => R(v)[(r - 1) * 4 + (c - 1)]!;
const trace1 = (v: Inputs): number => a(v, 1, 1) + a(v, 2, 2) + a(v, 3, 3) + 1;
/** w = ½√(a11 + a22 + a33 + 1); rounding can take the sum a few ulps below 0 at w = 0. */
const wOf = (v: Inputs): number => 0.5 * Math.sqrt(Math.max(0, trace1(v)));
const W_NONZERO = assume(`w \\neq 0 \\ (w \\geq 10^{-6})`, (v) => wOf(v) >= TRACE_FORMULA_MIN_W);

const A_TEX = bmatrix([
  ['a_{11}', 'a_{12}', 'a_{13}', '0'],
  ['a_{21}', 'a_{22}', 'a_{23}', '0'],
  ['a_{31}', 'a_{32}', 'a_{33}', '0'],
  ['0', '0', '0', '1'],
]);
const Q_TEX = bmatrix([
  ['1 - 2(y^2 + z^2)', '2(xy - wz)', '2(xz + wy)', '0'],
  ['2(xy + wz)', '1 - 2(x^2 + z^2)', '2(yz - wx)', '0'],
  ['2(xz - wy)', '2(yz + wx)', '1 - 2(x^2 + y^2)', '0'],
  ['0', '0', '0', '1'],
]);

/** The two off-diagonal entries each of x, y, z comes from (see Q_TEX). */
const ENTRIES: Readonly<Record<'x' | 'y' | 'z', string>> = {
  x: '2(yz \\pm wx)',
  y: '2(xz \\pm wy)',
  z: '2(xy \\pm wz)',
};

/** One of x, y, z from an off-diagonal difference over 4w (Erratum 6: the slide has 2w). */
function component(
  id: 'x' | 'y' | 'z',
  [r1, c1, r2, c2]: readonly [number, number, number, number],
): Derivation['steps'][number] {
  const diff = (v: Inputs): number => a(v, r1, c1) - a(v, r2, c2);
  const top = `a_{${r1}${c1}} - a_{${r2}${c2}}`;
  const sub = (n: number): string => '₀₁₂₃₄₅₆₇₈₉'[n]!;
  const topText = `a${sub(r1)}${sub(c1)} − a${sub(r2)}${sub(c2)}`;
  // The caption says what the line does, in each version: the slide's line divides by 2w.
  const why = (k: 2 | 4): string =>
    id === 'x' ? `divide by $${k}w$` : `similarly, $${top} = ${k}w${id}$, so divide by $${k}w$`;
  return {
    id,
    tex: `${id} = \\frac{${top}}{4w}`,
    why: why(4),
    check: (v) => [q(v)[id], diff(v) / (4 * wOf(v))],
    sides: [`${id} of q`, `(${topText})/4w`],
    assumes: W_NONZERO,
    erratum: {
      number: 6,
      slideTex: `${id} = \\frac{${top}}{\\hl{2w}}`,
      why: `${why(2)}, as the slide does`,
      note: `the slide divides by $2w$; correct is $${id} = (${top})/(4w)$, since the entries are $${ENTRIES[id]}$.`,
      check: (v) => [q(v)[id], diff(v) / (2 * wOf(v))],
      sides: [`${id} of q`, `the slide’s (${topText})/2w`],
    },
  };
}

/** The entries of R give back q: 4w² from the trace, then x, y, z ("Rot. Matrix to Quaternion", Erratum 6). */
export const matrixToQuaternion: Derivation = {
  id: 'matrix-to-quaternion',
  title: 'From a rotation matrix back to the quaternion',
  slide: 'Rot. Matrix to Quaternion',
  components: WXYZ,
  inputs: quatInputs('q', 'q'),
  normalizeInputs: normalize,
  steps: [
    {
      id: 'matrix',
      tex: `\\text{Let } R = ${A_TEX} = ${Q_TEX}`,
      why: 'the matrix of the Full Action, $L(q)R(q^{-1})$, for a unit $q$',
      check: (v) => [[...R(v)], [...unitForm(q(v))]],
      matrix: 4,
      sides: ['R = L(q)R(q⁻¹)', 'R written in w, x, y, z'],
    },
    ...chain(
      trace1,
      [
        {
          id: 'trace',
          name: '1 − 2(y² + z²) + 1 − 2(x² + z²) + 1 − 2(x² + y²) + 1',
          tex: 'a_{11} + a_{22} + a_{33} + 1 = 1 - 2(y^2 + z^2) + 1 - 2(x^2 + z^2) + 1 - 2(x^2 + y^2) + 1',
          why: 'read the diagonal of $R$',
          value: (v) => {
            const { x, y, z } = q(v);
            return 1 - 2 * (y * y + z * z) + 1 - 2 * (x * x + z * z) + 1 - 2 * (x * x + y * y) + 1;
          },
        },
        {
          id: 'collect',
          name: '4(1 − x² − y² − z²)',
          tex: '= \\hl{4(1 - x^2 - y^2 - z^2)}',
          why: 'each square appears twice',
          value: (v) => {
            const { x, y, z } = q(v);
            return 4 * (1 - x * x - y * y - z * z);
          },
        },
        {
          id: 'four-w-squared',
          name: '4w²',
          tex: '= 4(\\hl{w^2})',
          why: '$w^2 + x^2 + y^2 + z^2 = 1$',
          value: (v) => 4 * q(v).w ** 2,
        },
      ],
      'a₁₁ + a₂₂ + a₃₃ + 1',
    ),
    {
      id: 'w',
      sides: ['w of q', '½√(a₁₁ + a₂₂ + a₃₃ + 1)'],
      tex: 'w = \\frac{1}{2} \\sqrt{a_{11} + a_{22} + a_{33} + 1}',
      why: 'take the root $w \\geq 0$: $q$ and $-q$ give the same $R$',
      check: (v) => [q(v).w, wOf(v)],
    },
    ...chain(
      (v) => a(v, 3, 2) - a(v, 2, 3),
      [
        {
          id: 'x-difference',
          name: '2(yz + wx) − 2(yz − wx)',
          tex: 'a_{32} - a_{23} = 2(yz + wx) - 2(yz - wx)',
          why: 'read the entries of $R$',
          value: (v) => {
            const { w, x, y, z } = q(v);
            return 2 * (y * z + w * x) - 2 * (y * z - w * x);
          },
          slide: {
            name: 'the slide’s (yz + wx) − (yz − wx)',
            number: 6,
            slideTex: 'a_{32} - a_{23} = (yz + wx) - (yz - wx)',
            note: 'the slide drops the factor $2$ of the entries $2(yz + wx)$ and $2(yz - wx)$; correct is $a_{32} - a_{23} = 2(yz + wx) - 2(yz - wx)$.',
            value: (v) => {
              const { w, x, y, z } = q(v);
              return y * z + w * x - (y * z - w * x);
            },
          },
        },
        {
          id: 'x-product',
          name: '4wx',
          tex: '= \\hl{4wx}',
          why: 'the $yz$ terms cancel',
          value: (v) => 4 * q(v).w * q(v).x,
          slide: {
            name: 'the slide’s 2wx',
            number: 6,
            slideTex: '= 2wx',
            note: 'the slide has $a_{32} - a_{23} = 2wx$; correct is $4wx$.',
            value: (v) => 2 * q(v).w * q(v).x,
          },
        },
      ],
      'a₃₂ − a₂₃',
    ),
    component('x', [3, 2, 2, 3]),
    component('y', [1, 3, 3, 1]),
    component('z', [2, 1, 1, 2]),
    {
      id: 'robust',
      sides: ['q', '±q by Shepperd’s method'],
      tex:
        '\\begin{aligned} &\\text{near } w = 0 \\text{, start from the largest of:} \\\\ ' +
        '&4w^2 = 1 + a_{11} + a_{22} + a_{33}, \\quad 4x^2 = 1 + a_{11} - a_{22} - a_{33}, \\\\ ' +
        '&4y^2 = 1 - a_{11} + a_{22} - a_{33}, \\quad 4z^2 = 1 - a_{11} - a_{22} + a_{33} \\end{aligned}',
      why: 'dividing by $4w$ fails for rotations near $180^\\circ$ (Erratum 6); Shepperd\u2019s method recovers $\\pm q$ always',
      check: (v) => {
        const m = R(v);
        const r = fromRotationMatrix(
          M3.mat3(m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]),
        );
        return [qt(q(v)), qt(Q.dot(r, q(v)) < 0 ? Q.scale(r, -1) : r)];
      },
    },
  ],
  edgeNames: ['q = 1', 'q = i', 'w = 0', 'w = 0.001', 'w = 10⁻⁷', 'q = ½(1, 1, 1, 1)'],
  edges: [
    quatEdge('q', 1, 0, 0, 0),
    quatEdge('q', 0, 1, 0, 0),
    quatEdge('q', 0, 0, Math.SQRT1_2, Math.SQRT1_2),
    quatEdge('q', 1e-3, Math.sqrt(1 - 1e-6), 0, 0),
    quatEdge('q', 1e-7, 0, Math.sqrt(1 - 1e-14), 0),
    quatEdge('q', 0.5, 0.5, 0.5, 0.5),
  ],
};
