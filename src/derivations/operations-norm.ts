// "Norm & Inverse": N(q) = qq* = q*q = w² + x² + y² + z², N(pq) = N(p)N(q), N(q*) = N(q),
// q⁻¹ = q*/N(q) and qq⁻¹ = 1. Values are quaternions [w, x, y, z] (a scalar s is (s, 0, 0, 0)).
import * as Q from '../math/quaternion';
import * as V from '../math/vec3';
import { chain, edge, inputs, num, qt, WXYZ } from './helpers';
import type { Assumption, Derivation, Inputs } from './types';

const NAMES = ['w', 'x', 'y', 'z', 'pw', 'px', 'py', 'pz'] as const;
const q = (v: Inputs): Q.Quat => Q.quat(num(v, 'w'), num(v, 'x'), num(v, 'y'), num(v, 'z'));
const p = (v: Inputs): Q.Quat => Q.quat(num(v, 'pw'), num(v, 'px'), num(v, 'py'), num(v, 'pz'));
/** N(q) as the slide writes it out: w² + x² + y² + z². */
const normOf = (v: Inputs): number => {
  const { w, x, y, z } = v;
  return w * w + x * x + y * y + z * z;
};
const nonZero: Assumption = { tex: 'q \\neq 0', holds: (v) => Q.squaredNorm(q(v)) > 0 };

/** N(q) = qq* and q⁻¹ = q* / N(q) ("Norm & Inverse"). */
export const normAndInverse: Derivation = {
  id: 'norm-and-inverse',
  title: 'The norm $N(q)$ and the inverse $q^{-1}$',
  slide: 'Norm & Inverse',
  components: WXYZ,
  inputs: inputs(
    -2,
    2,
    ['w', 'w'], ['x', 'x'], ['y', 'y'], ['z', 'z'],
    ['pw', 'p_w'], ['px', 'p_x'], ['py', 'p_y'], ['pz', 'p_z'],
  ), // prettier-ignore
  steps: chain(
    (v) => qt(Q.fromScalar(Q.squaredNorm(q(v)))),
    [
      {
        id: 'definition',
        name: 'qq*',
        tex: 'N(q) = \\hl{qq^*}',
        why: 'the norm is $q$ times its conjugate, as for complex numbers',
        value: (v) => qt(Q.multiply(q(v), Q.conjugate(q(v)))),
      },
      {
        id: 'commute',
        name: 'q*q',
        tex: '= \\hl{q^*q}',
        why: '$q$ and $q^*$ commute: both products are $(w^2 + \\vec v \\cdot \\vec v, \\vec 0)$',
        value: (v) => qt(Q.multiply(Q.conjugate(q(v)), q(v))),
      },
      {
        id: 'components',
        name: 'w² + x² + y² + z²',
        tex: '= \\hl{w^2 + x^2 + y^2 + z^2}',
        why: 'the cross terms cancel (With Quaternions)',
        value: (v) => qt(Q.fromScalar(normOf(v))),
      },
      {
        id: 'dot',
        name: 'w² + v·v',
        tex: '= w^2 + \\hl{\\vec v \\cdot \\vec v}',
        why: '$x^2 + y^2 + z^2 = \\vec v \\cdot \\vec v$',
        value: (v) => {
          const a = Q.vectorPart(q(v));
          return qt(Q.fromScalar(num(v, 'w') ** 2 + V.dot(a, a)));
        },
      },
      {
        id: 'product',
        name: 'N(p)N(q)',
        fromName: 'N(pq)',
        tex: 'N(pq) = \\hl{N(p)N(q)}',
        why: '$N(pq) = pq\\,q^*p^* = p\\,N(q)\\,p^* = N(p)N(q)$, as $(pq)^* = q^*p^*$ and $N(q)$ is a scalar',
        from: (v) => Q.squaredNorm(Q.multiply(p(v), q(v))),
        value: (v) => Q.squaredNorm(p(v)) * Q.squaredNorm(q(v)),
      },
      {
        id: 'conjugate',
        name: 'N(q)',
        fromName: 'N(q*)',
        tex: 'N(q^*) = \\hl{N(q)}',
        why: 'flipping the signs of $x, y, z$ leaves their squares',
        from: (v) => Q.squaredNorm(Q.conjugate(q(v))),
        value: (v) => Q.squaredNorm(q(v)),
      },
      {
        id: 'inverse',
        name: 'q*/N(q)',
        fromName: 'q⁻¹',
        tex: 'q^{-1} = \\hl{q^*/N(q)}',
        why: 'the inverse: the conjugate divided by the norm, which must not be $0$',
        assumes: nonZero,
        from: (v) => qt(Q.inverse(q(v))),
        value: (v) => qt(Q.scale(Q.conjugate(q(v)), 1 / normOf(v))),
      },
      {
        id: 'check',
        name: 'qq*/N(q)',
        fromName: 'qq⁻¹',
        tex: 'qq^{-1} = \\hl{qq^*/N(q)}',
        why: 'substitute $q^{-1}$; $N(q)$ is a scalar, so it can move out',
        assumes: nonZero,
        from: (v) => qt(Q.multiply(q(v), Q.inverse(q(v)))),
        value: (v) => qt(Q.scale(Q.multiply(q(v), Q.conjugate(q(v))), 1 / normOf(v))),
      },
      {
        id: 'ratio',
        name: 'N(q)/N(q)',
        tex: '= \\hl{N(q)}/N(q)',
        why: '$qq^* = N(q)$',
        assumes: nonZero,
        value: (v) => qt(Q.fromScalar(Q.squaredNorm(q(v)) / normOf(v))),
      },
      {
        id: 'one',
        name: '1',
        tex: '= \\hl{1}',
        why: 'a non-zero number divided by itself',
        assumes: nonZero,
        value: () => qt(Q.IDENTITY),
      },
    ],
    'N(q)',
  ),
  edgeNames: ['q = 0', 'q = 1', 'q = −1.5', 'w = 0, p = 0', '|q| = 1'],
  edges: [
    edge(NAMES, { pw: 1, px: 2 }), // q = 0: no inverse
    edge(NAMES, { w: 1, pw: 0.5, py: -1 }), // q = 1
    edge(NAMES, { w: -1.5, px: 1 }), // q real
    edge(NAMES, { x: 1, y: -1, z: 0.5 }), // q pure, p = 0
    edge(NAMES, { w: 0.5, x: 0.5, y: 0.5, z: 0.5, pw: 0.5, px: -0.5, py: 0.5, pz: -0.5 }), // unit q and p
  ],
};
