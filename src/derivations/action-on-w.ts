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
import { axis, c, msv, q, qStar, s, sandwichLines, theta, THETA_INPUT } from './action-sandwich';
import { chain, qmul, qt, WXYZ } from './helpers';
import type { Derivation, Inputs } from './types';

const w = (v: Inputs): V.Vec3 => vecIn(v, 'w');
const n = (v: Inputs): V.Vec3 => V.cross(axis(v), w(v));
/** sin θ n + cos θ w, the vector part after the first product. */
const mid = (v: Inputs): V.Vec3 => V.add(V.scale(n(v), s(v)), V.scale(w(v), c(v)));

/** q w q⁻¹ = (0, cos 2θ w + sin 2θ n) ("Action on w"). */
export const actionOnW: Derivation = {
  id: 'action-on-w',
  title: 'The action on w, perpendicular to the axis',
  slide: 'Action on \\vec{w}',
  components: WXYZ,
  inputs: [THETA_INPUT, ...vecInputs('v', '\\vec{v}'), ...vecInputs('w', '\\vec{w}')],
  normalizeInputs: (v) => withUnitPerpendicular(withUnitVec(v, 'v'), 'w', 'v'),
  steps: chain(
    (v) => qt(qmul(q(v), Q.fromVector(w(v)), Q.inverse(q(v)))),
    [
      ...sandwichLines(w, '\\vec{w}', 'w'),
      {
        id: 'basis',
        name: '(−sin θ(0), sin θ(n) + cos θ w)q*',
        tex: '= (-\\sin\\theta\\hl{(0)}, \\sin\\theta\\hl{(\\vec{n})} + \\cos\\theta\\vec{w})(\\cos\\theta, -\\sin\\theta\\vec{v})',
        why: '$\\vec v \\cdot \\vec w = 0$ and $\\vec v \\times \\vec w = \\vec n$ ("Finding a Basis")',
        value: (v) =>
          qt(Q.multiply(pq(-s(v) * 0, V.add(V.scale(n(v), s(v)), V.scale(w(v), c(v)))), qStar(v))),
      },
      {
        id: 'simplify',
        name: '(0, sin θ n + cos θ w)q*',
        tex: '= (\\hl{0}, \\hl{\\sin\\theta\\vec{n} + \\cos\\theta\\vec{w}})(\\cos\\theta, -\\sin\\theta\\vec{v})',
        why: 'simplify',
        value: (v) => qt(Q.multiply(pq(0, mid(v)), qStar(v))),
      },
      {
        id: 'second-product',
        name: '(0 cos θ − (sin θ n + cos θ w)·(−sin θ v), …)',
        tex:
          '= \\hl{\\begin{pmatrix} 0\\cos\\theta - (\\sin\\theta\\vec{n} + \\cos\\theta\\vec{w}) \\cdot (-\\sin\\theta\\vec{v}), \\\\ ' +
          '(\\sin\\theta\\vec{n} + \\cos\\theta\\vec{w}) \\times (-\\sin\\theta\\vec{v}) + 0(-\\sin\\theta\\vec{v}) + \\cos\\theta(\\sin\\theta\\vec{n} + \\cos\\theta\\vec{w}) \\end{pmatrix}}',
        why: '"More Multiplication" again',
        value: (v) => qt(pairProduct(0, mid(v), c(v), msv(v))),
      },
      {
        id: 'expand',
        name: '(sin²θ(n·v) + sin θ cos θ(w·v), …)',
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
        name: '(sin²θ(0) + sin θ cos θ(0), −sin²θ(w) − …)',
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
        name: '(0, (cos²θ − sin²θ)w + (2 sin θ cos θ)n)',
        tex: '= (\\hl{0}, \\hl{(\\cos^2\\theta - \\sin^2\\theta)\\vec{w} + (2\\sin\\theta\\cos\\theta)\\vec{n}})',
        why: 'collect the $\\vec w$ and $\\vec n$ terms',
        value: (v) =>
          qt(pq(0, V.add(V.scale(w(v), c(v) ** 2 - s(v) ** 2), V.scale(n(v), 2 * s(v) * c(v))))),
      },
      {
        id: 'double-angle',
        name: '(0, cos 2θ w + sin 2θ n)',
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
    'qwq⁻¹',
  ),
  edgeNames: ['θ = 0', 'θ = π/2', 'θ = π/4', 'θ = −π'],
  edges: [
    { theta: 0, ...vecEdge('v', 0, 0, 1), ...vecEdge('w', 1, 0, 0) },
    { theta: Math.PI / 2, ...vecEdge('v', 0, 0, 1), ...vecEdge('w', 1, 0, 0) },
    { theta: Math.PI / 4, ...vecEdge('v', 1, 0, 0), ...vecEdge('w', 0, 0, 1) },
    { theta: -Math.PI, ...vecEdge('v', 0, 0.6, 0.8), ...vecEdge('w', 1, 0, 0) },
  ],
};
