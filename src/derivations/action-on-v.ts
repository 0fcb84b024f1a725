// "Action on v": q = (cos θ, sin θ v) keeps its axis v. Every line is evaluated as written: pairs
// (s, a) with the vector-form product of "More Multiplication". Values are quaternions [w, x, y, z].
import * as Q from '../math/quaternion';
import * as V from '../math/vec3';
import { pairProduct, pq, vecEdge, vecInputs, vsum, withUnitVec } from './action-common';
import { axis, c, msv, q, qStar, s, sandwichLines, THETA_INPUT } from './action-sandwich';
import { chain, qmul, qt, WXYZ } from './helpers';
import type { Derivation, Inputs } from './types';

/** (s, a) times (cos θ, −sin θ v), with the Hamilton product of src/math. */
const timesQStar = (v: Inputs, s0: number, a: V.Vec3): number[] =>
  qt(Q.multiply(pq(s0, a), qStar(v)));

/** q v q⁻¹ = (0, v): the axis is not moved ("Action on v"). */
export const actionOnV: Derivation = {
  id: 'action-on-v',
  title: 'The action on the axis v',
  slide: 'Action on \\vec{v}',
  components: WXYZ,
  inputs: [THETA_INPUT, ...vecInputs('v', '\\vec{v}')],
  normalizeInputs: (v) => withUnitVec(v, 'v'),
  steps: chain(
    (v) => qt(qmul(q(v), Q.fromVector(axis(v)), Q.inverse(q(v)))),
    [
      ...sandwichLines(axis, '\\vec{v}', 'v'),
      {
        id: 'unit-axis',
        name: '(−sin θ(1), sin θ(0) + cos θ v)q*',
        tex: '= (-\\sin\\theta\\hl{(1)}, \\sin\\theta\\hl{(\\vec{0})} + \\cos\\theta\\vec{v})(\\cos\\theta, -\\sin\\theta\\vec{v})',
        why: '$\\vec v \\cdot \\vec v = 1$, $\\vec v \\times \\vec v = \\vec 0$',
        value: (v) =>
          timesQStar(v, -s(v) * 1, V.add(V.scale(V.ZERO3, s(v)), V.scale(axis(v), c(v)))),
      },
      {
        id: 'simplify',
        name: '(−sin θ, cos θ v)q*',
        tex: '= (\\hl{-\\sin\\theta}, \\hl{\\cos\\theta\\vec{v}})(\\cos\\theta, -\\sin\\theta\\vec{v})',
        why: 'simplify',
        value: (v) => timesQStar(v, -s(v), V.scale(axis(v), c(v))),
      },
      {
        id: 'second-product',
        name: '(−sin θ cos θ − (cos θ v)·(−sin θ v), …)',
        // Two lines (scalar, then vector part), so that it fits the column at desktop widths.
        tex:
          '\\begin{aligned} &= \\hl{(-\\sin\\theta\\cos\\theta - (\\cos\\theta\\vec{v}) \\cdot (-\\sin\\theta\\vec{v}),} \\\\ ' +
          '&\\qquad \\hl{(\\cos\\theta\\vec{v}) \\times (-\\sin\\theta\\vec{v}) + (-\\sin\\theta)(-\\sin\\theta\\vec{v}) + \\cos\\theta(\\cos\\theta\\vec{v}))} \\end{aligned}',
        why: '"More Multiplication" again',
        value: (v) => qt(pairProduct(-s(v), V.scale(axis(v), c(v)), c(v), msv(v))),
      },
      {
        id: 'pull-out-2',
        name: '(−sin θ cos θ + sin θ cos θ(v·v), …)',
        tex: '= (-\\sin\\theta\\cos\\theta \\hl{+ \\sin\\theta\\cos\\theta(\\vec{v} \\cdot \\vec{v})}, (\\hl{-\\sin\\theta\\cos\\theta(\\vec{v} \\times \\vec{v}) + \\sin^2\\theta\\vec{v} + \\cos^2\\theta\\vec{v}}))',
        why: 'scalars come out of dot and cross products',
        value: (v) => {
          const a = axis(v);
          const sc = s(v) * c(v);
          return qt(
            pq(
              -sc + sc * V.dot(a, a),
              vsum(V.scale(V.cross(a, a), -sc), V.scale(a, s(v) ** 2), V.scale(a, c(v) ** 2)),
            ),
          );
        },
      },
      {
        id: 'unit-axis-2',
        name: '(−sin θ cos θ + sin θ cos θ(1), …)',
        tex: '= (-\\sin\\theta\\cos\\theta + \\sin\\theta\\cos\\theta\\hl{(1)}, (-\\sin\\theta\\cos\\theta\\hl{(\\vec{0})} + \\sin^2\\theta\\vec{v} + \\cos^2\\theta\\vec{v}))',
        why: '$\\vec v \\cdot \\vec v = 1$, $\\vec v \\times \\vec v = \\vec 0$',
        value: (v) => {
          const sc = s(v) * c(v);
          return qt(
            pq(
              -sc + sc * 1,
              vsum(V.scale(V.ZERO3, -sc), V.scale(axis(v), s(v) ** 2), V.scale(axis(v), c(v) ** 2)),
            ),
          );
        },
      },
      {
        id: 'collect',
        name: '(0, (sin²θ + cos²θ)v)',
        tex: '= (\\hl{0}, \\hl{(\\sin^2\\theta + \\cos^2\\theta)\\vec{v}})',
        why: 'the scalar terms cancel; collect the $\\vec v$ terms',
        value: (v) => qt(pq(0, V.scale(axis(v), s(v) ** 2 + c(v) ** 2))),
      },
      {
        id: 'pythagoras',
        name: '(0, 1v)',
        tex: '= (0, \\hl{1}\\vec{v})',
        why: '$\\sin^2\\theta + \\cos^2\\theta = 1$',
        value: (v) => qt(pq(0, V.scale(axis(v), 1))),
      },
      {
        id: 'result',
        name: '(0, v)',
        tex: '= (0, \\vec{v})',
        why: 'so $q$ leaves its axis where it is',
        value: (v) => qt(Q.fromVector(axis(v))),
      },
    ],
    'qvq⁻¹',
  ),
  edgeNames: ['θ = 0', 'θ = π/2', 'θ = π', 'θ = −π/4'],
  edges: [
    { theta: 0, ...vecEdge('v', 0, 0, 1) },
    { theta: Math.PI / 2, ...vecEdge('v', 1, 0, 0) },
    { theta: Math.PI, ...vecEdge('v', 0, 1, 0) },
    { theta: -Math.PI / 4, ...vecEdge('v', 0.6, 0, 0.8) },
  ],
};
