// "Lemma 4" and "Lemma 5": the action takes vectors to vectors, keeps w, and keeps the length of
// the vector part. Values are quaternions as tuples [w, x, y, z], norms as numbers.
import * as Q from '../math/quaternion';
import * as V from '../math/vec3';
import {
  pair,
  quatEdge,
  quatIn,
  quatInputs,
  vecEdge,
  vecIn,
  vecInputs,
  withUnitQuat,
} from './action-common';
import { chain, qmul, qsum, qt, WXYZ } from './helpers';
import type { Derivation, Inputs } from './types';

const q = (v: Inputs): Q.Quat => quatIn(v, 'q');
const qStar = (v: Inputs): Q.Quat => Q.conjugate(q(v));
const qInv = (v: Inputs): Q.Quat => Q.inverse(q(v));
/** The vector u as the pure quaternion (0, u). */
const U = (v: Inputs): Q.Quat => Q.fromVector(vecIn(v, 'u'));
/** p = q u q⁻¹, computed with src/math. */
const pOfU = (v: Inputs): Q.Quat => qmul(q(v), U(v), qInv(v));
/** p + p*, as a tuple: (2p_w, 0) ("Conjugation"). */
const plusConjugate = (p: Q.Quat): number[] => qt(Q.add(p, Q.conjugate(p)));

const EDGES_4 = [
  { ...quatEdge('q', 1, 0, 0, 0), ...vecEdge('u', 1, 2, 3) },
  { ...quatEdge('q', -1, 0, 0, 0), ...vecEdge('u', 0, 0, 1) },
  { ...quatEdge('q', 0, 1, 0, 0), ...vecEdge('u', 0, 0, 0) },
  { ...quatEdge('q', Math.SQRT1_2, 0, 0, Math.SQRT1_2), ...vecEdge('u', 0, 0, 1) },
];

/** q u q⁻¹ has scalar part 0, so the action takes vectors to vectors ("Lemma 4"). */
export const lemma4: Derivation = {
  id: 'lemma-4',
  title: 'Lemma 4: the action on a vector is a vector',
  slide: 'Lemma 4',
  components: WXYZ,
  inputs: [...quatInputs('q', 'q'), ...vecInputs('u', '\\vec{u}')],
  normalizeInputs: (v) => withUnitQuat(v, 'q'),
  steps: chain(
    (v) => [2 * pOfU(v).w, 0, 0, 0],
    [
      {
        id: 'conjugate-sum',
        name: 'p + p*',
        tex: '2p_w = p + p^*',
        why: '$(w, \\vec v) + (w, \\vec v)^* = (2w, \\vec 0)$ ("Conjugation"), with $p = q\\vec u q^{-1}$',
        value: (v) => plusConjugate(pOfU(v)),
      },
      {
        id: 'substitute',
        name: 'quq⁻¹ + (quq⁻¹)*',
        tex: '= \\hl{q\\vec{u}q^{-1} + (q\\vec{u}q^{-1})^*}',
        why: '$p = q\\vec u q^{-1}$',
        value: (v) => plusConjugate(qmul(q(v), U(v), qInv(v))),
      },
      {
        id: 'unit-inverse',
        name: 'quq* + (quq*)*',
        tex: '= q\\vec{u}\\hl{q^*} + (q\\vec{u}\\hl{q^*})^*',
        why: '$q^{-1} = q^*/N(q) = q^*$ for a unit $q$',
        value: (v) => plusConjugate(qmul(q(v), U(v), qStar(v))),
      },
      {
        id: 'conjugate-product',
        name: 'quq* + q**u*q*',
        tex: '= q\\vec{u}q^* + \\hl{q^{**}\\vec{u}^*q^*}',
        why: '$(abc)^* = c^*b^*a^*$ ("Properties": $(pq)^* = q^*p^*$)',
        value: (v) =>
          qt(
            Q.add(
              qmul(q(v), U(v), qStar(v)),
              qmul(Q.conjugate(qStar(v)), Q.conjugate(U(v)), qStar(v)),
            ),
          ),
      },
      {
        id: 'double-conjugate',
        name: 'quq* + qu*q*',
        tex: '= q\\vec{u}q^* + \\hl{q}\\vec{u}^*q^*',
        why: '$q^{**} = q$',
        value: (v) =>
          qt(Q.add(qmul(q(v), U(v), qStar(v)), qmul(q(v), Q.conjugate(U(v)), qStar(v)))),
      },
      {
        id: 'factor',
        name: 'q(u + u*)q*',
        tex: '= q\\hl{(\\vec{u} + \\vec{u}^*)}q^*',
        why: 'distributivity: $p(q + r) = pq + pr$',
        value: (v) => qt(qmul(q(v), Q.add(U(v), Q.conjugate(U(v))), qStar(v))),
      },
      {
        id: 'vector-conjugate',
        name: 'q0q*',
        tex: '= q\\hl{0}q^*',
        why: '$\\vec u^* = (0, -\\vec u) = -\\vec u$ for a vector',
        value: (v) => qt(qmul(q(v), Q.fromScalar(0), qStar(v))),
      },
      {
        id: 'zero',
        name: '0',
        tex: '= \\hl{0}',
        why: 'anything times 0 is 0; so $p_w = 0$ and $p$ is a vector',
        value: () => [0, 0, 0, 0],
      },
    ],
    '2w of p = quq⁻¹, as (2w, 0)',
  ),
  edgeNames: ['q = 1', 'q = −1', 'u = 0', 'u on the axis'],
  edges: EDGES_4,
};

/** p = (w, u) as a quaternion. */
const P = (v: Inputs): Q.Quat => Q.add(Q.fromScalar(v['pw'] ?? 0), U(v));
const pPrime = (v: Inputs): Q.Quat => qmul(q(v), P(v), qInv(v));
const w = (v: Inputs): number => v['pw'] ?? 0;

/** q (w, u) q⁻¹ = (w, v) with N(v) = N(u) ("Lemma 5"), both columns of the slide's proof. */
export const lemma5: Derivation = {
  id: 'lemma-5',
  title: 'Lemma 5: the action keeps w and the length of the vector part',
  slide: 'Lemma 5',
  components: WXYZ,
  inputs: [
    ...quatInputs('q', 'q'),
    { name: 'pw', tex: 'w', min: -2, max: 2 },
    ...vecInputs('u', '\\vec{u}'),
  ],
  normalizeInputs: (v) => withUnitQuat(v, 'q'),
  steps: [
    ...chain(
      (v) => qt(Q.multiply(Q.multiply(q(v), P(v)), qInv(v))),
      [
        {
          id: 'action',
          name: 'qpq⁻¹',
          tex: "p' = qpq^{-1}",
          why: 'the action of $q$ on $p = (w, \\vec u)$',
          value: (v) => qt(pPrime(v)),
        },
        {
          id: 'split',
          name: 'q(w + u)q⁻¹',
          tex: '= q(\\hl{w + \\vec{u}})q^{-1}',
          why: '$p = (w, \\vec u) = w + \\vec u$ ("Notation")',
          value: (v) => qt(qmul(q(v), Q.add(Q.fromScalar(w(v)), U(v)), qInv(v))),
        },
        {
          id: 'distribute',
          name: 'qwq⁻¹ + quq⁻¹',
          tex: '= \\hl{qwq^{-1} + q\\vec{u}q^{-1}}',
          why: 'distributivity',
          value: (v) =>
            qt(qsum(qmul(q(v), Q.fromScalar(w(v)), qInv(v)), qmul(q(v), U(v), qInv(v)))),
        },
        {
          id: 'lemmas-3-4',
          name: 'w + v',
          tex: '= \\hl{w + \\vec{v}}',
          why: 'Lemma 3: $qwq^{-1} = w$; Lemma 4: $q\\vec u q^{-1}$ is a vector $\\vec v$',
          value: (v) => pair(w(v), Q.vectorPart(pOfU(v))),
        },
      ],
      'p′',
    ),
    ...chain(
      (v) => V.dot(Q.vectorPart(pPrime(v)), Q.vectorPart(pPrime(v))),
      [
        {
          id: 'norm-split',
          name: 'N(p′) − w²',
          tex: "N(\\vec{v}) = N(p') - w^2",
          why: "$p' = (w, \\vec v)$, so $N(p') = w^2 + \\vec v \\cdot \\vec v$",
          value: (v) => Q.squaredNorm(pPrime(v)) - w(v) ** 2,
        },
        {
          id: 'norm-product',
          name: 'N(q)N(p)N(q⁻¹) − w²',
          tex: '= \\hl{N(q)N(p)N(q^{-1})} - w^2',
          why: '$N(pq) = N(p)N(q)$',
          value: (v) =>
            Q.squaredNorm(q(v)) * Q.squaredNorm(P(v)) * Q.squaredNorm(qInv(v)) - w(v) ** 2,
        },
        {
          id: 'unit-norm',
          name: 'N(p) − w²',
          tex: '= \\hl{N(p)} - w^2',
          why: '$N(q) = N(q^{-1}) = 1$ for a unit $q$',
          value: (v) => Q.squaredNorm(P(v)) - w(v) ** 2,
        },
        {
          id: 'norm-u',
          name: 'N(u)',
          tex: '= \\hl{N(\\vec{u})}',
          why: '$N(p) = w^2 + \\vec u \\cdot \\vec u$',
          value: (v) => V.dot(vecIn(v, 'u'), vecIn(v, 'u')),
        },
      ],
      'N(v) = v·v',
    ),
  ],
  edgeNames: ['q = 1', 'q = −1', 'u = 0, w = 0', 'u on the axis'],
  edges: EDGES_4.map((e, k) => ({ ...e, pw: [1, -2, 0, 0.5][k] ?? 0 })),
};
