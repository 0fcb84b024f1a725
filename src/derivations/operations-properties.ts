// "Properties": a scalar commutes with every quaternion, two quaternions in general do not, and
// the conjugate of a product reverses the order, which the slide calls anti-commutativity
// (Erratum 2). Values are quaternions [w, x, y, z].
import * as Q from '../math/quaternion';
import * as V from '../math/vec3';
import { pair, quatEdge, quatIn, quatInputs } from './action-common';
import { chain, qmul, qneg, qt, WXYZ } from './helpers';
import type { Derivation, Inputs } from './types';

const p = (v: Inputs): Q.Quat => quatIn(v, 'p');
const q = (v: Inputs): Q.Quat => quatIn(v, 'q');
const s = (v: Inputs): Q.Quat => Q.fromScalar(v['s'] ?? 0);

/** sq = qs, pq − qp = (0, 2 v_p × v_q) and (pq)* = q*p* ("Properties", with Erratum 2). */
export const quaternionProperties: Derivation = {
  id: 'quaternion-properties',
  title: 'Properties: scalars commute, quaternions do not',
  slide: 'Properties',
  components: WXYZ,
  inputs: [
    { name: 's', tex: 's', min: -3, max: 3 },
    ...quatInputs('p', 'p', -2, 2),
    ...quatInputs('q', 'q', -2, 2),
  ],
  steps: chain(
    (v) => qt(qmul(s(v), q(v))),
    [
      {
        id: 'scalar-commutes',
        name: 'qs',
        tex: 'sq = \\hl{qs}',
        why: 'a scalar is $(s, \\vec 0)$, and the cross product with $\\vec 0$ vanishes',
        value: (v) => qt(qmul(q(v), s(v))),
      },
      {
        id: 'scalar-scales',
        name: '(s w(q), s v(q))',
        tex: '= \\hl{(sw_q, s\\vec v_q)}',
        why: 'multiply out: $(s w_q - \\vec 0 \\cdot \\vec v_q,\\ s\\vec v_q + w_q\\vec 0 + \\vec 0 \\times \\vec v_q)$',
        value: (v) => qt(Q.scale(q(v), v['s'] ?? 0)),
      },
      {
        id: 'commutator',
        name: '(0, 2 v(p) × v(q))',
        fromName: 'pq − qp',
        tex: 'pq - qp = \\hl{(0,\\ 2\\,\\vec v_p \\times \\vec v_q)}',
        why: 'in the product only $\\vec v_p \\times \\vec v_q$ depends on the order (More Multiplication)',
        from: (v) => qt(Q.subtract(qmul(p(v), q(v)), qmul(q(v), p(v)))),
        value: (v) => pair(0, V.scale(V.cross(Q.vectorPart(p(v)), Q.vectorPart(q(v))), 2)),
      },
      {
        id: 'conjugate-product',
        name: 'q*p*',
        fromName: '(pq)*',
        tex: '(pq)^* = \\hl{q^*p^*}',
        why: 'the conjugate of a product is the product of the conjugates, in reverse order',
        from: (v) => qt(Q.conjugate(qmul(p(v), q(v)))),
        value: (v) => qt(qmul(Q.conjugate(q(v)), Q.conjugate(p(v)))),
        slide: {
          name: '−qp',
          fromName: 'pq',
          number: 2,
          slideTex: 'pq = \\hl{-qp} \\quad \\text{(anti-commutativity)}',
          note: 'The slide calls $(pq)^* = q^*p^*$ anti-commutativity; correct is that anti-commutativity would mean $pq = -qp$, which fails for most $p$ and $q$: multiplication is non-commutative, and $(pq)^* = q^*p^*$ is the rule for the conjugate of a product.',
          from: (v) => qt(qmul(p(v), q(v))),
          value: (v) => qt(qneg(qmul(q(v), p(v)))),
          why: 'the slide calls $(pq)^* = q^*p^*$ anti-commutativity, and this is what anti-commutativity would mean',
        },
      },
    ],
    'sq',
  ),
  edgeNames: ['p = i, q = j', 'pq = qp', 's = 0, p = 0'],
  edges: [
    // Perpendicular pure quaternions, such as i and j, are the one case where pq = −qp does hold.
    { s: 1, ...quatEdge('p', 0, 1, 0, 0), ...quatEdge('q', 0, 0, 1, 0) },
    // Parallel vector parts: p and q commute, pq − qp = 0.
    { s: -1, ...quatEdge('p', 1, 1, 0, 0), ...quatEdge('q', 2, 3, 0, 0) },
    { s: 0, ...quatEdge('p', 0, 0, 0, 0), ...quatEdge('q', 1, -1, 2, 0.5) },
  ],
};
