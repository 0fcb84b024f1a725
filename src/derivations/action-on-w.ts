// "Action on w": q = (cos θ, sin θ v) turns the unit w ⊥ v into cos 2θ w + sin 2θ n, n = v × w.
// Every line is evaluated as written, with the vector-form product of "More Multiplication".
// Values are quaternions as tuples [w, x, y, z].
import * as Q from '../math/quaternion';
import * as V from '../math/vec3';
import {
  pairProduct,
  pq,
  vecEdge,
  vecIn,
  vecInputs,
  vsum,
  withUnitPerpendicular,
  withUnitVec,
} from './action-common';
import { chain, qmul, qt, WXYZ } from './helpers';
import type { Derivation, Inputs } from './types';

const theta = (v: Inputs): number => v['theta'] ?? 0;
const c = (v: Inputs): number => Math.cos(theta(v));
const s = (v: Inputs): number => Math.sin(theta(v));
const axis = (v: Inputs): V.Vec3 => vecIn(v, 'v');
const w = (v: Inputs): V.Vec3 => vecIn(v, 'w');
const n = (v: Inputs): V.Vec3 => V.cross(axis(v), w(v));
const sv = (v: Inputs): V.Vec3 => V.scale(axis(v), s(v));
const msv = (v: Inputs): V.Vec3 => V.scale(axis(v), -s(v));
const q = (v: Inputs): Q.Quat => pq(c(v), sv(v));
/** The slide's right factor (cos θ, −sin θ v) = q* = q⁻¹. */
const qStar = (v: Inputs): Q.Quat => pq(c(v), msv(v));
/** sin θ n + cos θ w, the vector part after the first product. */
const mid = (v: Inputs): V.Vec3 => V.add(V.scale(n(v), s(v)), V.scale(w(v), c(v)));

/** q w q⁻¹ = (0, cos 2θ w + sin 2θ n) ("Action on w"). */
export const actionOnW: Derivation = {
  id: 'action-on-w',
  title: 'The action on w, perpendicular to the axis',
  slide: 'Action on \\vec{w}',
  components: WXYZ,
  inputs: [
    { name: 'theta', tex: '\\theta', min: -Math.PI, max: Math.PI },
    ...vecInputs('v', '\\vec{v}'),
    ...vecInputs('w', '\\vec{w}'),
  ],
  normalizeInputs: (v) => withUnitPerpendicular(withUnitVec(v, 'v'), 'w', 'v'),
  steps: chain(
    (v) => qt(qmul(q(v), Q.fromVector(w(v)), Q.inverse(q(v)))),
    [
      {
        id: 'sandwich',
        tex: 'q\\vec{w}q^{-1} = (\\cos\\theta, \\sin\\theta\\vec{v})(0, \\vec{w})(\\cos\\theta, -\\sin\\theta\\vec{v})',
        why: '$q^{-1} = q^* = (\\cos\\theta, -\\sin\\theta\\vec v)$ for a unit $q$',
        value: (v) => qt(qmul(q(v), Q.fromVector(w(v)), qStar(v))),
      },
      {
        id: 'first-product',
        tex: '= \\hl{(0\\cos\\theta - (\\sin\\theta\\vec{v}) \\cdot \\vec{w}, (\\sin\\theta\\vec{v}) \\times \\vec{w} + \\cos\\theta\\vec{w} + 0(\\sin\\theta\\vec{v}))}(\\cos\\theta, -\\sin\\theta\\vec{v})',
        why: '"More Multiplication": $(w_1w_2 - \\vec v_1 \\cdot \\vec v_2,\\ \\vec v_1 \\times \\vec v_2 + w_1\\vec v_2 + w_2\\vec v_1)$',
        value: (v) => qt(Q.multiply(pairProduct(c(v), sv(v), 0, w(v)), qStar(v))),
      },
      {
        id: 'pull-out',
        tex: '= (\\hl{0 - \\sin\\theta(\\vec{v} \\cdot \\vec{w})}, \\hl{\\sin\\theta(\\vec{v} \\times \\vec{w})} + \\cos\\theta\\vec{w} + \\hl{\\vec{0}})(\\cos\\theta, -\\sin\\theta\\vec{v})',
        why: 'scalars come out of dot and cross products',
        value: (v) => {
          const left = pq(
            0 - s(v) * V.dot(axis(v), w(v)),
            vsum(V.scale(V.cross(axis(v), w(v)), s(v)), V.scale(w(v), c(v)), V.ZERO3),
          );
          return qt(Q.multiply(left, qStar(v)));
        },
      },
      {
        id: 'basis',
        tex: '= (-\\sin\\theta\\hl{(0)}, \\sin\\theta\\hl{(\\vec{n})} + \\cos\\theta\\vec{w})(\\cos\\theta, -\\sin\\theta\\vec{v})',
        why: '$\\vec v \\cdot \\vec w = 0$ and $\\vec v \\times \\vec w = \\vec n$ ("Finding a Basis")',
        value: (v) =>
          qt(Q.multiply(pq(-s(v) * 0, V.add(V.scale(n(v), s(v)), V.scale(w(v), c(v)))), qStar(v))),
      },
      {
        id: 'simplify',
        tex: '= (\\hl{0}, \\hl{\\sin\\theta\\vec{n} + \\cos\\theta\\vec{w}})(\\cos\\theta, -\\sin\\theta\\vec{v})',
        why: 'simplify',
        value: (v) => qt(Q.multiply(pq(0, mid(v)), qStar(v))),
      },
      {
        id: 'second-product',
        tex:
          '= \\hl{\\begin{pmatrix} 0\\cos\\theta - (\\sin\\theta\\vec{n} + \\cos\\theta\\vec{w}) \\cdot (-\\sin\\theta\\vec{v}), \\\\ ' +
          '(\\sin\\theta\\vec{n} + \\cos\\theta\\vec{w}) \\times (-\\sin\\theta\\vec{v}) + 0(-\\sin\\theta\\vec{v}) + \\cos\\theta(\\sin\\theta\\vec{n} + \\cos\\theta\\vec{w}) \\end{pmatrix}}',
        why: '"More Multiplication" again',
        value: (v) => qt(pairProduct(0, mid(v), c(v), msv(v))),
      },
      {
        id: 'expand',
        tex:
          '= \\begin{pmatrix} \\hl{\\sin^2\\theta(\\vec{n} \\cdot \\vec{v}) + \\sin\\theta\\cos\\theta(\\vec{w} \\cdot \\vec{v})}, \\\\ ' +
          '\\hl{-\\sin^2\\theta(\\vec{n} \\times \\vec{v}) - \\sin\\theta\\cos\\theta(\\vec{w} \\times \\vec{v})} + 0(-\\sin\\theta\\vec{v}) + \\hl{\\sin\\theta\\cos\\theta\\vec{n} + \\cos^2\\theta\\vec{w}} \\end{pmatrix}',
        why: 'distribute; the slide writes $-\\sin\\theta\\cos\\theta(\\vec w \\cdot \\vec v)$, a sign slip in a term that is $0$',
        value: (v) => {
          const sc = s(v) * c(v);
          const s2 = s(v) ** 2;
          const scalar = s2 * V.dot(n(v), axis(v)) + sc * V.dot(w(v), axis(v));
          const vector = vsum(
            V.scale(V.cross(n(v), axis(v)), -s2),
            V.scale(V.cross(w(v), axis(v)), -sc),
            V.scale(msv(v), 0),
            V.scale(n(v), sc),
            V.scale(w(v), c(v) ** 2),
          );
          return qt(pq(scalar, vector));
        },
      },
      {
        id: 'basis-2',
        tex: '= (\\sin^2\\theta\\hl{(0)} + \\sin\\theta\\cos\\theta\\hl{(0)}, -\\sin^2\\theta\\hl{(\\vec{w})} - \\sin\\theta\\cos\\theta\\hl{(-\\vec{n})} + \\sin\\theta\\cos\\theta\\vec{n} + \\cos^2\\theta\\vec{w})',
        why: '$\\vec n \\cdot \\vec v = \\vec w \\cdot \\vec v = 0$, $\\vec n \\times \\vec v = \\vec w$, $\\vec w \\times \\vec v = -\\vec n$',
        value: (v) => {
          const sc = s(v) * c(v);
          const s2 = s(v) ** 2;
          const vector = vsum(
            V.scale(w(v), -s2),
            V.scale(V.scale(n(v), -1), -sc),
            V.scale(n(v), sc),
            V.scale(w(v), c(v) ** 2),
          );
          return qt(pq(s2 * 0 + sc * 0, vector));
        },
      },
      {
        id: 'collect',
        tex: '= (\\hl{0}, \\hl{(\\cos^2\\theta - \\sin^2\\theta)\\vec{w} + (2\\sin\\theta\\cos\\theta)\\vec{n}})',
        why: 'collect the $\\vec w$ and $\\vec n$ terms',
        value: (v) =>
          qt(pq(0, V.add(V.scale(w(v), c(v) ** 2 - s(v) ** 2), V.scale(n(v), 2 * s(v) * c(v))))),
      },
      {
        id: 'double-angle',
        tex: '= (0, \\hl{\\cos 2\\theta}\\vec{w} + \\hl{\\sin 2\\theta}\\vec{n})',
        why: 'double-angle formulas: $\\cos 2\\theta = \\cos^2\\theta - \\sin^2\\theta$, $\\sin 2\\theta = 2\\sin\\theta\\cos\\theta$',
        value: (v) =>
          qt(
            pq(
              0,
              V.add(V.scale(w(v), Math.cos(2 * theta(v))), V.scale(n(v), Math.sin(2 * theta(v)))),
            ),
          ),
      },
    ],
  ),
  edges: [
    { theta: 0, ...vecEdge('v', 0, 0, 1), ...vecEdge('w', 1, 0, 0) },
    { theta: Math.PI / 2, ...vecEdge('v', 0, 0, 1), ...vecEdge('w', 1, 0, 0) },
    { theta: Math.PI / 4, ...vecEdge('v', 1, 0, 0), ...vecEdge('w', 0, 0, 1) },
    { theta: -Math.PI, ...vecEdge('v', 0, 0.6, 0.8), ...vecEdge('w', 1, 0, 0) },
  ],
};
