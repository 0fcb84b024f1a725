// "Uniqueness": q and −q give the same rotation, so the unit quaternion of a rotation is unique only
// up to its sign (Erratum 4); −q turns by 2θ + 2π, one full turn more. Values are quaternions [w, x, y, z].
import * as Q from '../math/quaternion';
import * as V from '../math/vec3';
import { pair, quatEdge, quatIn, quatInputs, vecIn, withUnitQuat } from './action-common';
import { chain, qmul, qneg, qt, WXYZ } from './helpers';
import type { Derivation, Inputs } from './types';

const q = (v: Inputs): Q.Quat => quatIn(v, 'q');
const p = (v: Inputs): Q.Quat => Q.fromVector(vecIn(v, 'p'));
const MINUS_ONE = Q.fromScalar(-1);
/** θ = arccos(w) (clamped against rounding just past ±1). */
const theta = (v: Inputs): number => Math.acos(Math.max(-1, Math.min(1, q(v).w)));
/**
 * The axis v = (x, y, z)/sin θ, and any unit vector (here the x axis) where sin θ = 0, q = ±1
 * (Lemma 1 with Erratum 3): −q = (cos(θ + π), v sin(θ + π)) holds for every θ, q = ±1 included.
 */
const axis = (v: Inputs): V.Vec3 => {
  const s = Math.sin(theta(v));
  return Math.abs(s) > 1e-9 ? V.scale(Q.vectorPart(q(v)), 1 / s) : V.X_AXIS;
};

/** (−q) p (−q)⁻¹ = q p q⁻¹: q and −q are one rotation ("Uniqueness", with Erratum 4). */
export const minusQ: Derivation = {
  id: 'minus-q',
  title: 'Unique up to sign: $q$ and $-q$ give one rotation',
  slide: 'Uniqueness',
  components: WXYZ,
  inputs: [
    ...quatInputs('q', 'q'),
    ...['x', 'y', 'z'].map((c) => ({ name: `p${c}`, tex: `p_${c}`, min: -2, max: 2 })),
  ],
  normalizeInputs: (v) => withUnitQuat(v, 'q'),
  steps: chain(
    (v) => qt(qmul(qneg(q(v)), p(v), Q.inverse(qneg(q(v))))),
    [
      {
        id: 'minus-one',
        name: '(−1)qpq⁻¹(−1)⁻¹',
        tex: '(-q)\\,p\\,(-q)^{-1} = \\hl{(-1)\\,q\\,p\\,q^{-1}\\,(-1)^{-1}}',
        why: '$-q = (-1)q$, and $(ab)^{-1} = b^{-1}a^{-1}$',
        value: (v) => qt(qmul(MINUS_ONE, q(v), p(v), Q.inverse(q(v)), Q.inverse(MINUS_ONE))),
      },
      {
        id: 'cancel',
        name: 'qpq⁻¹',
        tex: '= qpq^{-1}',
        why: 'the scalar $-1$ commutes and cancels against its inverse (Lemma 2 with $s = -1$)',
        value: (v) => qt(qmul(q(v), p(v), Q.inverse(q(v)))),
      },
      {
        id: 'opposite',
        name: '(cos(θ + π), v sin(θ + π))',
        fromName: '−q',
        tex: '-q = \\hl{\\bigl(\\cos(\\theta + \\pi),\\ \\vec v\\sin(\\theta + \\pi)\\bigr)}',
        why: '$\\cos(\\theta + \\pi) = -\\cos\\theta$ and $\\sin(\\theta + \\pi) = -\\sin\\theta$: a second unit quaternion, opposite $q$ on the sphere',
        from: (v) => qt(qneg(q(v))),
        value: (v) =>
          pair(Math.cos(theta(v) + Math.PI), V.scale(axis(v), Math.sin(theta(v) + Math.PI))),
        slide: {
          name: 'q, as the slide has it',
          number: 4,
          slideTex: '-q = \\hl{q} \\quad \\text{(“the only unit quaternion”)}',
          note: 'The slide calls $q$ the *only* unit quaternion that gives its rotation; correct is that $-q \\ne q$ gives the same rotation, as the lines above show: every rotation has exactly two unit quaternions.',
          value: (v) => qt(q(v)),
          why: 'the slide: $q$ is the only unit quaternion of its rotation',
        },
      },
      {
        id: 'extra-turn',
        name: '2θ',
        fromName: '2(θ + π)',
        tex: '2(\\theta + \\pi) = \\hl{2\\theta + 2\\pi \\equiv 2\\theta}',
        why: '$-q$ turns by one full turn more than $q$, which ends in the same place',
        from: (v) => 2 * (theta(v) + Math.PI),
        value: (v) => 2 * theta(v),
        compare: 'angle',
      },
    ],
    '(−q)p(−q)⁻¹',
  ),
  edgeNames: ['q = 1', 'q = j', 'p = 0'],
  edges: [
    { ...quatEdge('q', 1, 0, 0, 0), px: 1, py: 2, pz: -1 },
    { ...quatEdge('q', 0, 0, 1, 0), px: 1, py: 0, pz: 0 },
    { ...quatEdge('q', 0.5, 0, 0, Math.sqrt(3) / 2), px: 0, py: 0, pz: 0 },
  ],
};
