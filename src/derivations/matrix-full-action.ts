// "Full Action": q p q⁻¹ = L(q) R(q⁻¹) p, the rotation matrix in both of the slide's forms.
// Points are p = (px, py, pz, pw), w LAST as on the slides; values are the homogeneous tuple [x, y, z, w].
import * as M4 from '../math/mat4';
import * as Q from '../math/quaternion';
import { quatEdge, quatInputs, withUnitQuat } from './action-common';
import { chain, qmul } from './helpers';
import {
  bmatrix,
  h,
  L_MATRIX,
  P_INPUTS,
  P_TEX,
  pOf,
  pVec,
  q,
  R_MATRIX,
  XYZW,
} from './matrix-terms';
import type { Derivation } from './types';

const L_TEX = bmatrix(L_MATRIX);
const R_TEX = bmatrix(R_MATRIX);

/** The slide's L(q), row-major. */
export function slideLeftMatrix(a: Q.Quat): M4.Mat4 {
  const { w, x, y, z } = a;
  return M4.mat4(w, -z, y, x, z, w, -x, y, -y, x, w, z, -x, -y, -z, w);
}
/** The slide's R(q⁻¹) for a unit q, row-major. */
export function slideRightInverseMatrix(a: Q.Quat): M4.Mat4 {
  const { w, x, y, z } = a;
  return M4.mat4(w, -z, y, -x, z, w, -x, -y, -y, x, w, -z, x, y, z, w);
}
/** The slide's first form of the product, with w² + x² − y² − z² on the diagonal. */
function squaresForm(a: Q.Quat): M4.Mat4 {
  const { w, x, y, z } = a;
  // prettier-ignore
  return M4.mat4(
    w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y), 0,
    2 * (x * y + w * z), w * w + y * y - x * x - z * z, 2 * (y * z - x * w), 0,
    2 * (x * z - w * y), 2 * (x * w + y * z), w * w + z * z - x * x - y * y, 0,
    0, 0, 0, 1,
  );
}
/** The slide's second form, with 1 − 2(y² + z²) on the diagonal ("Full Action", "Rot. Matrix to Quaternion"). */
export function unitForm(a: Q.Quat): M4.Mat4 {
  const { w, x, y, z } = a;
  // prettier-ignore
  return M4.mat4(
    1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), 0,
    2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w), 0,
    2 * (x * z - w * y), 2 * (x * w + y * z), 1 - 2 * (x * x + y * y), 0,
    0, 0, 0, 1,
  );
}
const SQUARES_TEX = bmatrix([
  ['w^2 + x^2 - y^2 - z^2', '2(xy - wz)', '2(xz + wy)', '0'],
  ['2(xy + wz)', 'w^2 + y^2 - x^2 - z^2', '2(yz - xw)', '0'],
  ['2(xz - wy)', '2(xw + yz)', 'w^2 + z^2 - x^2 - y^2', '0'],
  ['0', '0', '0', '1'],
]);
const UNIT_TEX = bmatrix([
  ['1 - 2(y^2 + z^2)', '2(xy - wz)', '2(xz + wy)', '0'],
  ['2(xy + wz)', '1 - 2(x^2 + z^2)', '2(yz - xw)', '0'],
  ['2(xz - wy)', '2(xw + yz)', '1 - 2(x^2 + y^2)', '0'],
  ['0', '0', '0', '1'],
]);

/** q p q⁻¹ = L(q)(R(q⁻¹) p) = (L(q) R(q⁻¹)) p = the rotation matrix times p ("Full Action"). */
export const fullAction: Derivation = {
  id: 'full-action',
  title: 'The full action q p q⁻¹ as one matrix',
  slide: 'Full Action',
  components: XYZW,
  inputs: [...quatInputs('q', 'q'), ...P_INPUTS],
  normalizeInputs: (v) => withUnitQuat(v, 'q'),
  steps: chain(
    (v) => h(qmul(q(v), pOf(v), Q.inverse(q(v)))),
    [
      {
        id: 'two-matrices',
        name: 'L(q)(R(q⁻¹)p)',
        tex: `qpq^{-1} = ${L_TEX} \\left(${R_TEX} ${P_TEX} \\right)`,
        why: '$qpq^{-1} = q(pq^{-1})$: Right-Multiplication first, then Left-Multiplication',
        value: (v) => [
          ...M4.apply(slideLeftMatrix(q(v)), M4.apply(slideRightInverseMatrix(q(v)), pVec(v))),
        ],
      },
      {
        id: 'associate',
        name: '(L(q)R(q⁻¹))p',
        tex: `= \\hl{\\left(${L_TEX} ${R_TEX} \\right)} ${P_TEX}`,
        why: 'matrix multiplication is associative',
        value: (v) => [
          ...M4.apply(M4.multiply(slideLeftMatrix(q(v)), slideRightInverseMatrix(q(v))), pVec(v)),
        ],
      },
      {
        id: 'multiply',
        name: 'the matrix with w² + x² − y² − z², … times p',
        tex: `= \\hl{${SQUARES_TEX}} ${P_TEX}`,
        why: 'multiply the matrices out; the corner $w^2 + x^2 + y^2 + z^2 = 1$',
        value: (v) => [...M4.apply(squaresForm(q(v)), pVec(v))],
      },
      {
        id: 'unit',
        name: 'the matrix with 1 − 2(y² + z²), … times p',
        tex: `= \\hl{${UNIT_TEX}} ${P_TEX}`,
        why: '$w^2 = 1 - x^2 - y^2 - z^2$ for a unit $q$, so $w^2 + x^2 - y^2 - z^2 = 1 - 2(y^2 + z^2)$',
        value: (v) => [...M4.apply(unitForm(q(v)), pVec(v))],
      },
    ],
    'qpq⁻¹',
  ),
  edgeNames: ['q = 1', 'q = −1', 'q = i', '90° about z'],
  edges: [
    { ...quatEdge('q', 1, 0, 0, 0), px: 1, py: 2, pz: 3, pw: 1 },
    { ...quatEdge('q', -1, 0, 0, 0), px: 1, py: 2, pz: 3, pw: 1 },
    { ...quatEdge('q', 0, 1, 0, 0), px: 0, py: 1, pz: 0, pw: 1 },
    { ...quatEdge('q', Math.SQRT1_2, 0, 0, Math.SQRT1_2), px: 1, py: 0, pz: 0, pw: 0 },
  ],
};
