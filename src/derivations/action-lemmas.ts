// "Lemma 1" to "Lemma 3": every unit quaternion is (cos θ, v sin θ); q and sq act alike; the
// action leaves scalars alone. Values are quaternions as tuples [w, x, y, z].
import * as Q from '../math/quaternion';
import * as V from '../math/vec3';
import { assume, pq, quatEdge, quatIn, quatInputs, vt, withUnitQuat } from './action-common';
import { chain, qmul, qt, WXYZ } from './helpers';
import type { Derivation, Inputs } from './types';

const q = (v: Inputs): Q.Quat => quatIn(v, 'q');
/** θ = arccos(w) (clamped against rounding just past ±1, which −1 ≤ w ≤ 1 rules out). */
const theta = (v: Inputs): number => Math.acos(Math.max(-1, Math.min(1, q(v).w)));
const sinTheta = (v: Inputs): number => Math.sin(theta(v));
/** The slide's v = (x, y, z)/sin θ, which is undefined at sin θ = 0 (ERRATA #3). */
const slideAxis = (v: Inputs): V.Vec3 => V.scale(Q.vectorPart(q(v)), 1 / sinTheta(v));
/** The corrected v: the slide's where sin θ ≠ 0, any unit vector (here the x axis) where sin θ = 0. */
const axis = (v: Inputs): V.Vec3 => (sinOk(v) ? slideAxis(v) : V.X_AXIS);
/**
 * sin θ ≠ 0. At q = −1, sin(arccos(−1)) = sin π is 1.2e-16, not 0, so "≠ 0" is taken as |sin θ| > 1e-9
 * (below that, x/sin θ is rounding noise over rounding noise).
 */
const sinOk = (v: Inputs): boolean => Math.abs(sinTheta(v)) > 1e-9;
const SIN_NONZERO = assume('\\sin\\theta \\neq 0', sinOk);
/** Both sides of "v is a unit axis and v sin θ = (x, y, z)", for the axis `a`. */
const axisCheck = (a: V.Vec3, v: Inputs): [number[], number[]] => [
  [V.length(a), ...vt(V.scale(a, sinTheta(v)))],
  [1, ...vt(Q.vectorPart(q(v)))],
];

const Q_EDGES = [
  quatEdge('q', 1, 0, 0, 0),
  quatEdge('q', -1, 0, 0, 0),
  quatEdge('q', 0, 1, 0, 0),
  quatEdge('q', 0, 0, 0, 1),
  quatEdge('q', Math.SQRT1_2, 0, Math.SQRT1_2, 0),
];

/** Every unit quaternion is (cos θ, v sin θ) with a unit v ("Lemma 1", with ERRATA #3 at q = ±1). */
export const lemma1: Derivation = {
  id: 'lemma-1',
  title: 'Lemma 1: every unit quaternion is (cos θ, v sin θ)',
  slide: 'Lemma 1',
  components: WXYZ,
  inputs: quatInputs('q', 'q'),
  normalizeInputs: (v) => withUnitQuat(v, 'q'),
  steps: [
    {
      id: 'unit',
      sides: ['w² + x² + y² + z²', '1'],
      tex: 'N(q) = w^2 + x^2 + y^2 + z^2 = 1',
      why: '$q$ is a unit quaternion',
      check: (v) => {
        const { w, x, y, z } = q(v);
        return [w * w + x * x + y * y + z * z, 1];
      },
    },
    {
      id: 'w-range',
      sides: ['w clamped to [−1, 1]', 'w'],
      tex: '-1 \\leq w \\leq 1',
      why: '$w^2 \\leq N(q) = 1$; the check: clamping $w$ to $[-1, 1]$ leaves it as it is',
      check: (v) => [Math.max(-1, Math.min(1, q(v).w)), q(v).w],
    },
    {
      id: 'theta',
      sides: ['cos θ', 'w'],
      tex: '\\theta = \\arccos(w), \\quad w = \\cos(\\theta)',
      why: '$\\arccos$ is defined on $[-1, 1]$',
      check: (v) => [Math.cos(theta(v)), q(v).w],
    },
    {
      id: 'axis',
      sides: ['|v| and v sin θ', '1 and (x, y, z)'],
      tex:
        '\\vec{v} = \\begin{cases} \\left(\\frac{x}{\\sin \\theta}, \\frac{y}{\\sin \\theta}, \\frac{z}{\\sin \\theta} \\right) & \\sin\\theta \\neq 0 \\\\ ' +
        '\\text{any unit vector} & \\sin\\theta = 0 \\ (q = \\pm 1) \\end{cases}',
      why: '$\\sin^2\\theta = 1 - w^2 = x^2 + y^2 + z^2$, so $\\vec v$ is a unit vector; the slide always divides by $\\sin\\theta$, undefined at $q = \\pm 1$ (Erratum 3)',
      // Not a quaternion: the length of v, then v sin θ against q's vector part (x, y, z).
      components: ['|v⃗|', 'x', 'y', 'z'],
      check: (v) => axisCheck(axis(v), v),
      erratum: {
        sides: ['the slide’s |v| and v sin θ', '1 and (x, y, z)'],
        number: 3,
        slideTex:
          '\\vec{v} = \\left(\\frac{x}{\\sin \\theta}, \\frac{y}{\\sin \\theta}, \\frac{z}{\\sin \\theta} \\right)',
        note: 'The slide divides by $\\sin\\theta$ with no condition; correct is that this needs $\\sin\\theta \\neq 0$: at $q = \\pm 1$ (edge cases 1 and 2) the slide’s $\\vec v$ is $0/0$, and any unit axis will do.',
        check: (v) => axisCheck(slideAxis(v), v),
        failsAt: 'edges',
      },
    },
    ...chain(
      (v) => qt(pq(Math.cos(theta(v)), V.scale(axis(v), sinTheta(v)))),
      [
        {
          id: 'substitute',
          name: '(cos θ, (x/sin θ) sin θ, …)',
          tex: '(\\cos \\theta, \\vec{v} \\sin \\theta) = \\left(\\cos \\theta, \\hl{\\frac{x}{\\sin \\theta} \\sin \\theta, \\frac{y}{\\sin \\theta} \\sin \\theta, \\frac{z}{\\sin \\theta} \\sin \\theta} \\right)',
          why: 'substitute the definition of $\\vec v$ (this divides by $\\sin\\theta$)',
          value: (v) => {
            const { x, y, z } = q(v);
            const s = sinTheta(v);
            return [Math.cos(theta(v)), (x / s) * s, (y / s) * s, (z / s) * s];
          },
          assumes: SIN_NONZERO,
        },
        {
          id: 'cancel',
          name: '(w, x, y, z)',
          tex: '= (\\hl{w, x, y, z})',
          why: '$\\cos\\theta = w$, and $\\sin\\theta$ cancels',
          value: (v) => qt(q(v)),
          assumes: SIN_NONZERO,
        },
        { id: 'q', name: 'q', tex: '= \\hl{q}', why: 'that is $q$', value: (v) => qt(q(v)) },
      ],
      '(cos θ, v sin θ)',
    ),
  ],
  edgeNames: ['q = 1', 'q = −1', 'q = i', 'q = k', 'θ = π/4'],
  edges: Q_EDGES,
};

const S_NONZERO = assume('s \\neq 0', (v) => (v['s'] ?? 0) !== 0);
const scalar = (v: Inputs): Q.Quat => Q.fromScalar(v['s'] ?? 0);
const pIn = (v: Inputs): Q.Quat => quatIn(v, 'p');

/** (sq) p (sq)⁻¹ = q p q⁻¹ for any s ≠ 0 ("Lemma 2": quaternions are homogeneous). */
export const lemma2: Derivation = {
  id: 'lemma-2',
  title: 'Lemma 2: q and sq have the same action',
  slide: 'Lemma 2',
  components: WXYZ,
  inputs: [
    { name: 's', tex: 's', min: -3, max: 3 },
    ...quatInputs('q', 'q'),
    ...quatInputs('p', 'p', -2, 2),
  ],
  steps: chain(
    (v) => {
      const sq = Q.scale(q(v), v['s'] ?? 0);
      return qt(Q.multiply(Q.multiply(sq, pIn(v)), Q.inverse(sq)));
    },
    [
      {
        id: 'action',
        name: '(sq)p(sq)⁻¹ with s as a quaternion',
        tex: "p' = (sq) p (sq)^{-1}",
        why: 'the action of $sq$ on $p$',
        value: (v) => {
          const sq = qmul(scalar(v), q(v));
          return qt(qmul(sq, pIn(v), Q.inverse(sq)));
        },
        assumes: S_NONZERO,
      },
      {
        id: 'inverse',
        name: 'sqpq⁻¹s⁻¹',
        tex: '= \\hl{sqpq^{-1}s^{-1}}',
        why: '$(ab)^{-1} = b^{-1}a^{-1}$',
        value: (v) => qt(qmul(scalar(v), q(v), pIn(v), Q.inverse(q(v)), Q.inverse(scalar(v)))),
        assumes: S_NONZERO,
      },
      {
        id: 'commute',
        name: 'ss⁻¹qpq⁻¹',
        tex: '= \\hl{ss^{-1}}qpq^{-1}',
        why: 'a scalar commutes with every quaternion ($sq = qs$)',
        value: (v) => qt(qmul(scalar(v), Q.inverse(scalar(v)), q(v), pIn(v), Q.inverse(q(v)))),
        assumes: S_NONZERO,
      },
      {
        id: 'cancel',
        name: 'qpq⁻¹',
        tex: '= qpq^{-1}',
        why: '$ss^{-1} = 1$',
        value: (v) => qt(qmul(q(v), pIn(v), Q.inverse(q(v)))),
        assumes: S_NONZERO,
      },
    ],
    'p′ = (sq)p(sq)⁻¹',
  ),
  edgeNames: ['s = 0', 's = −1', 'q = 1, p = i', 's = 0.001'],
  edges: [
    { s: 0, ...quatEdge('q', 0.5, 0.5, -0.5, 0.5), ...quatEdge('p', 1, 2, -1, 0.5) },
    { s: -1, ...quatEdge('q', 0.5, 0.5, -0.5, 0.5), ...quatEdge('p', 1, 2, -1, 0.5) },
    { s: 1, ...quatEdge('q', 1, 0, 0, 0), ...quatEdge('p', 0, 1, 0, 0) },
    { s: 1e-3, ...quatEdge('q', 0, 0, 2, 0), ...quatEdge('p', -1, 0, 0, 3) },
  ],
};

/** q s q⁻¹ = s: the action leaves a scalar unchanged ("Lemma 3"). */
export const lemma3: Derivation = {
  id: 'lemma-3',
  title: 'Lemma 3: the action on a scalar',
  slide: 'Lemma 3',
  components: WXYZ,
  inputs: [...quatInputs('q', 'q'), { name: 's', tex: 's', min: -3, max: 3 }],
  normalizeInputs: (v) => withUnitQuat(v, 'q'),
  steps: chain(
    (v) => qt(qmul(q(v), scalar(v), Q.inverse(q(v)))),
    [
      {
        id: 'commute',
        name: 'sqq⁻¹',
        tex: 'qsq^{-1} = \\hl{s}qq^{-1}',
        why: 'a scalar commutes with every quaternion ($sq = qs$)',
        value: (v) => qt(qmul(scalar(v), q(v), Q.inverse(q(v)))),
      },
      { id: 'cancel', name: 's', tex: '= s', why: '$qq^{-1} = 1$', value: (v) => qt(scalar(v)) },
    ],
    'qsq⁻¹',
  ),
  edgeNames: ['q = 1', 'q = −1', 'q = j, s = 0'],
  edges: [
    { ...quatEdge('q', 1, 0, 0, 0), s: 2 },
    { ...quatEdge('q', -1, 0, 0, 0), s: -1 },
    { ...quatEdge('q', 0, 0, 1, 0), s: 0 },
  ],
};
